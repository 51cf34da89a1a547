//! Winding numbers of the cells of an arrangement, per operand.
//!
//! Identical output triangles (coplanar overlaps, one per source face) form one
//! *group*; groups joined by edges that exactly two groups use form *patches*, across
//! which the cells on either side do not change. For each patch one exact ray decides
//! everything: a segment from a point far outside the mesh (winding number 0 for every
//! operand) to the centroid of one of its triangles, counting signed crossings of the
//! other triangles with exact predicates (a segment that grazes an edge, a vertex or
//! a plane is replaced by one in another direction). The winding numbers then
//! propagate over the patch. This gives Zhou et al. 2016's labelling with rays in
//! place of their cell propagation.

use crate::BooleanError;
use crate::bvh::{Aabb, Bvh};
use crate::resolve::Arrangement;
use pymesh_predicates::implicit::orient3d;
use pymesh_predicates::{Construction, ImplicitPoint, PointRef};
use rayon::prelude::*;
use std::collections::HashMap;

/// Winding numbers on both sides of every group.
pub struct Labels {
    /// Faces of the arrangement per group (first = the group's representative).
    pub groups: Vec<Vec<u32>>,
    /// Per group: winding numbers (one per operand) on the side the representative's
    /// normal points to, then on the other side.
    pub front: Vec<Vec<i32>>,
    pub back: Vec<Vec<i32>>,
}

/// Fixed, irregular ray directions (tried in turn when a ray is degenerate).
fn direction(k: usize) -> [f64; 3] {
    let g = 0.618_033_988_749_894_9_f64;
    let a = (k as f64 + 1.0) * g * std::f64::consts::TAU;
    let z = 1.0 - 2.0 * ((k as f64 * g + 0.377_123) % 1.0);
    let r = (1.0 - z * z).max(0.0).sqrt();
    [r * a.cos(), r * a.sin(), z]
}

fn enclosure(p: PointRef) -> ([f64; 3], [f64; 3]) {
    match p {
        PointRef::Explicit(x) => (x, x),
        PointRef::Implicit(q) => match q.approx() {
            Some(a) => (a.map(|i| i.lo), a.map(|i| i.hi)),
            None => {
                let r = q.to_f64();
                (r.map(f64::next_down), r.map(f64::next_up))
            }
        },
    }
}

/// Labels the cells of `arr` for operands given per arrangement face.
pub fn label(
    arr: &Arrangement,
    operand: &[u32],
    num_operands: usize,
) -> Result<Labels, BooleanError> {
    let faces = &arr.faces;
    let pts = &arr.points;
    // Groups of identical triangles.
    let mut by_set: HashMap<[u32; 3], u32> = HashMap::new();
    let mut groups: Vec<Vec<u32>> = Vec::new();
    let mut group_of = vec![0u32; faces.len()];
    for (f, t) in faces.iter().enumerate() {
        let mut k = *t;
        k.sort_unstable();
        let g = *by_set.entry(k).or_insert_with(|| {
            groups.push(Vec::new());
            (groups.len() - 1) as u32
        });
        groups[g as usize].push(f as u32);
        group_of[f] = g;
    }
    let ng = groups.len();
    // Same orientation as the representative?
    let same_way = |g: usize, f: u32| -> bool {
        let r = faces[groups[g][0] as usize];
        let t = faces[f as usize];
        (0..3).any(|i| t[i] == r[0] && t[(i + 1) % 3] == r[1])
    };
    // Jump of the winding numbers from the front of the representative to its back.
    let jump = |g: usize| -> Vec<i32> {
        let mut j = vec![0i32; num_operands];
        for &f in &groups[g] {
            j[operand[f as usize] as usize] += if same_way(g, f) { 1 } else { -1 };
        }
        j
    };
    // Edges → groups using them (with direction in the representative).
    let mut edge_groups: HashMap<(u32, u32), Vec<(u32, bool)>> = HashMap::new();
    for g in 0..ng {
        let r = faces[groups[g][0] as usize];
        for i in 0..3 {
            let (a, b) = (r[i], r[(i + 1) % 3]);
            edge_groups
                .entry((a.min(b), a.max(b)))
                .or_default()
                .push((g as u32, a < b));
        }
    }
    // Patches: components over edges with exactly two groups; `flip[g]` says whether g
    // is oriented against its patch's first group.
    let mut patch = vec![u32::MAX; ng];
    let mut flip = vec![false; ng];
    let mut patches: Vec<Vec<u32>> = Vec::new();
    let mut neighbours: Vec<Vec<(u32, bool)>> = vec![Vec::new(); ng];
    let mut keys: Vec<&(u32, u32)> = edge_groups.keys().collect();
    keys.sort_unstable();
    for k in keys {
        let us = &edge_groups[k];
        if us.len() == 2 && us[0].0 != us[1].0 {
            let ((g, dg), (h, dh)) = (us[0], us[1]);
            // Consistent when they use the edge in opposite directions.
            let consistent = dg != dh;
            neighbours[g as usize].push((h, !consistent));
            neighbours[h as usize].push((g, !consistent));
        }
    }
    for n in &mut neighbours {
        n.sort_unstable();
    }
    for start in 0..ng {
        if patch[start] != u32::MAX {
            continue;
        }
        let id = patches.len() as u32;
        let mut members = vec![start as u32];
        patch[start] = id;
        let mut i = 0;
        while i < members.len() {
            let g = members[i] as usize;
            i += 1;
            for &(h, flipped) in &neighbours[g] {
                if patch[h as usize] == u32::MAX {
                    patch[h as usize] = id;
                    flip[h as usize] = flip[g] ^ flipped;
                    members.push(h);
                }
            }
        }
        patches.push(members);
    }
    // The BVH over the triangles, on boxes that enclose their exact corners.
    let boxes: Vec<Aabb> = faces
        .par_iter()
        .map(|t| {
            let mut b = Aabb::EMPTY;
            for &v in t {
                let (lo, hi) = enclosure(pts.get(v));
                b.grow(lo);
                b.grow(hi);
            }
            b
        })
        .collect();
    let mut scene = Aabb::EMPTY;
    for b in &boxes {
        scene = scene.union(b);
    }
    let bvh = Bvh::new(boxes);
    let diag = (0..3)
        .map(|k| (scene.hi[k] - scene.lo[k]).max(0.0))
        .fold(0.0f64, f64::max)
        .max(1.0);
    // One ray per patch, in parallel.
    let fronts: Vec<Result<Vec<i32>, BooleanError>> = patches
        .par_iter()
        .map(|members| {
            let g = members[0] as usize;
            let rep = groups[g][0];
            let t = faces[rep as usize];
            let c = ImplicitPoint::new(Construction::Centroid(Box::new(
                t.map(|v| pts.get(v).construction()),
            )))
            .ok_or_else(|| BooleanError::Internal("degenerate centroid".into()))?;
            let cref = PointRef::Implicit(&c);
            let corners = t.map(|v| pts.get(v));
            let cf = cref.to_f64();
            'rays: for k in 0..64 {
                let d = direction(k);
                let len = 2.0 * diag
                    + scene
                        .lo
                        .iter()
                        .chain(&scene.hi)
                        .map(|x| x.abs())
                        .fold(0.0, f64::max);
                let q = [0, 1, 2].map(|i| cf[i] + d[i] * len);
                let qref = PointRef::Explicit(q);
                let s = orient3d(corners[0], corners[1], corners[2], qref);
                if s == 0 {
                    continue;
                }
                let mut w = vec![0i32; num_operands];
                let mut hits = Vec::new();
                bvh.for_each_on_segment(q, cf, |h| hits.push(h));
                hits.sort_unstable();
                for h in hits {
                    if group_of[h as usize] as usize == g {
                        continue;
                    }
                    let [h0, h1, h2] = faces[h as usize].map(|v| pts.get(v));
                    let oq = orient3d(h0, h1, h2, qref);
                    let oc = orient3d(h0, h1, h2, cref);
                    if oq == 0 {
                        continue 'rays;
                    }
                    if oc == 0 || oq == oc {
                        continue;
                    }
                    let e = [
                        orient3d(qref, cref, h0, h1),
                        orient3d(qref, cref, h1, h2),
                        orient3d(qref, cref, h2, h0),
                    ];
                    let pos = e.iter().filter(|&&x| x > 0).count();
                    let neg = e.iter().filter(|&&x| x < 0).count();
                    if pos == 3 || neg == 3 {
                        // Front to back enters the operand's solid.
                        w[operand[h as usize] as usize] += if oq > 0 { 1 } else { -1 };
                    } else if pos == 0 || neg == 0 {
                        // Through an edge or a vertex: try another direction.
                        continue 'rays;
                    }
                }
                // Arrived on the side of the representative where q is.
                if s > 0 {
                    return Ok(w);
                }
                let j = jump(g);
                return Ok(w.iter().zip(&j).map(|(a, b)| a - b).collect());
            }
            Err(BooleanError::Internal("no non-degenerate ray found".into()))
        })
        .collect();
    let mut front = vec![Vec::new(); ng];
    let mut back = vec![Vec::new(); ng];
    for (members, f0) in patches.iter().zip(fronts) {
        let f0 = f0?;
        let g0 = members[0] as usize;
        let b0: Vec<i32> = f0.iter().zip(jump(g0)).map(|(a, b)| a + b).collect();
        for &g in members {
            let g = g as usize;
            let fr = if flip[g] { b0.clone() } else { f0.clone() };
            let bk: Vec<i32> = fr.iter().zip(jump(g)).map(|(a, b)| a + b).collect();
            front[g] = fr;
            back[g] = bk;
        }
    }
    Ok(Labels {
        groups,
        front,
        back,
    })
}
