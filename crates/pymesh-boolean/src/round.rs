//! Rounding the exact output to doubles, verified, and repaired where it breaks.
//!
//! Each point is rounded to its nearest doubles. Rounding moves a point by at most
//! half an ulp, which cannot matter except where the exact result has features below
//! that size (slivers between faces an ulp apart, which no doubles can represent).
//! There the rounded faces can cross. The exact detector checks every face that has a
//! rounded (implicit) corner against its neighbours; while it finds crossings, the
//! shortest edge of each crossing face is collapsed (an input vertex is kept over a
//! constructed one), faces that lose their area go, and opposite duplicates cancel.
//! Nothing changes where rounding broke nothing.

use crate::bvh::{Aabb, Bvh};
use crate::pair::{Contact, Soup, classify};
use crate::store::Points;
use pymesh_predicates::collinear3d;
use rayon::prelude::*;
use std::collections::HashMap;

/// A rounded mesh.
pub struct Rounded {
    pub coords: Vec<[f64; 3]>,
    pub faces: Vec<[u32; 3]>,
    /// For each output face, its index in the faces given to [`round_faces`].
    pub kept: Vec<usize>,
    /// Edges collapsed by the repair.
    pub num_collapsed: usize,
    /// Crossing face pairs the repair could not remove (0 unless it gave up).
    pub num_left: usize,
}

const ROUNDS: usize = 16;

/// Rounds `faces` (on point ids of `points`) and repairs what rounding breaks.
pub fn round_faces(points: &Points, faces: &[[u32; 3]]) -> Rounded {
    let mut remap = vec![u32::MAX; points.len()];
    let mut used: Vec<u32> = Vec::new();
    let mut f: Vec<[u32; 3]> = faces
        .iter()
        .map(|t| {
            t.map(|v| {
                if remap[v as usize] == u32::MAX {
                    remap[v as usize] = used.len() as u32;
                    used.push(v);
                }
                remap[v as usize]
            })
        })
        .collect();
    let coords: Vec<[f64; 3]> = used.par_iter().map(|&v| points.get(v).to_f64()).collect();
    let explicit: Vec<bool> = used.iter().map(|&v| points.is_explicit(v)).collect();
    let mut kept: Vec<usize> = (0..f.len()).collect();
    let mut num_collapsed = 0;
    // Distinct exact points closer than an ulp round to the same doubles: they become one
    // vertex (an input vertex when the group has one; input vertices are distinct).
    let mut by_coords: HashMap<[u64; 3], u32> = HashMap::new();
    let mut parent: Vec<u32> = (0..coords.len() as u32).collect();
    let mut merged = false;
    for v in 0..coords.len() as u32 {
        if explicit[v as usize] {
            continue;
        }
        let k = pymesh_core::weld::key64(coords[v as usize]);
        match by_coords.get(&k) {
            None => {
                by_coords.insert(k, v);
            }
            Some(&w) => {
                merged = true;
                num_collapsed += 1;
                parent[v as usize] = w;
            }
        }
    }
    if !by_coords.is_empty() {
        for v in 0..coords.len() as u32 {
            if !explicit[v as usize] {
                continue;
            }
            if let Some(&w) = by_coords.get(&pymesh_core::weld::key64(coords[v as usize])) {
                // The implicit group joins the input vertex.
                merged = true;
                num_collapsed += 1;
                parent[w as usize] = v;
            }
        }
    }
    if merged {
        for v in 0..coords.len() {
            let mut r = parent[v];
            while parent[r as usize] != r {
                r = parent[r as usize];
            }
            parent[v] = r;
        }
        let (nf, nk) = cleanup(&f, &kept, &parent);
        f = nf;
        kept = nk;
    }
    let mut num_left = 0;
    for round in 0..=ROUNDS {
        let bad = crossings(&coords, &f, &explicit);
        if bad.is_empty() {
            num_left = 0;
            break;
        }
        num_left = bad.len();
        if round == ROUNDS {
            break;
        }
        // The shortest edge of every face in a crossing pair, shortest first.
        let mut edges: Vec<(f64, u32, u32)> = Vec::new();
        let mut seen = vec![false; f.len()];
        for &(i, j) in &bad {
            for g in [i, j] {
                if std::mem::replace(&mut seen[g as usize], true) {
                    continue;
                }
                let t = f[g as usize];
                let e = (0..3)
                    .map(|k| {
                        let (a, b) = (t[k], t[(k + 1) % 3]);
                        let d = dist2(coords[a as usize], coords[b as usize]);
                        (d, a.min(b), a.max(b))
                    })
                    .min_by(|x, y| x.0.total_cmp(&y.0).then((x.1, x.2).cmp(&(y.1, y.2))))
                    .expect("three edges");
                edges.push(e);
            }
        }
        edges.sort_by(|x, y| x.0.total_cmp(&y.0).then((x.1, x.2).cmp(&(y.1, y.2))));
        let mut parent: Vec<u32> = (0..coords.len() as u32).collect();
        let find = |p: &mut Vec<u32>, mut x: u32| {
            while p[x as usize] != x {
                let g = p[p[x as usize] as usize];
                p[x as usize] = g;
                x = g;
            }
            x
        };
        for (_, a, b) in edges {
            let (ra, rb) = (find(&mut parent, a), find(&mut parent, b));
            if ra == rb {
                continue;
            }
            // Keep an input vertex over a constructed one, then the lower id.
            let keep_a = match (explicit[ra as usize], explicit[rb as usize]) {
                (true, false) => true,
                (false, true) => false,
                _ => ra < rb,
            };
            let (k, gone) = if keep_a { (ra, rb) } else { (rb, ra) };
            parent[gone as usize] = k;
            num_collapsed += 1;
        }
        for x in 0..coords.len() as u32 {
            let r = find(&mut parent, x);
            parent[x as usize] = r;
        }
        let (nf, nk) = cleanup(&f, &kept, &parent);
        f = nf;
        kept = nk;
    }
    // Compact the vertices.
    let mut id = vec![u32::MAX; coords.len()];
    let mut out_coords = Vec::new();
    for t in &mut f {
        for v in t.iter_mut() {
            if id[*v as usize] == u32::MAX {
                id[*v as usize] = out_coords.len() as u32;
                out_coords.push(coords[*v as usize]);
            }
            *v = id[*v as usize];
        }
    }
    Rounded {
        coords: out_coords,
        faces: f,
        kept,
        num_collapsed,
        num_left,
    }
}

#[inline]
fn dist2(a: [f64; 3], b: [f64; 3]) -> f64 {
    (0..3).map(|k| (a[k] - b[k]) * (a[k] - b[k])).sum()
}

/// Faces after merging vertices by `parent`: those with a repeated vertex go, and a
/// face and an oppositely oriented copy cancel.
fn cleanup(f: &[[u32; 3]], kept: &[usize], parent: &[u32]) -> (Vec<[u32; 3]>, Vec<usize>) {
    let mapped: Vec<[u32; 3]> = f.iter().map(|t| t.map(|v| parent[v as usize])).collect();
    let mut by_set: HashMap<[u32; 3], Vec<usize>> = HashMap::new();
    for (i, t) in mapped.iter().enumerate() {
        if t[0] == t[1] || t[1] == t[2] || t[0] == t[2] {
            continue;
        }
        let mut k = *t;
        k.sort_unstable();
        by_set.entry(k).or_default().push(i);
    }
    let mut keep = vec![false; f.len()];
    for ids in by_set.values() {
        // Orientation of each copy relative to the first.
        let r = mapped[ids[0]];
        let same = |t: [u32; 3]| (0..3).any(|k| t[k] == r[0] && t[(k + 1) % 3] == r[1]);
        let (mut pos, mut neg): (Vec<usize>, Vec<usize>) = (Vec::new(), Vec::new());
        for &i in ids {
            if same(mapped[i]) {
                pos.push(i);
            } else {
                neg.push(i);
            }
        }
        let n = pos.len().min(neg.len());
        for &i in pos[n..].iter().chain(&neg[n..]) {
            keep[i] = true;
        }
    }
    let mut nf = Vec::new();
    let mut nk = Vec::new();
    for i in 0..f.len() {
        if keep[i] {
            nf.push(mapped[i]);
            nk.push(kept[i]);
        }
    }
    (nf, nk)
}

/// Pairs of rounded faces that cross, among those with a constructed corner and their
/// neighbours (faces with the same three vertices are not counted).
fn crossings(coords: &[[f64; 3]], f: &[[u32; 3]], explicit: &[bool]) -> Vec<(u32, u32)> {
    // Faces with a rounded corner; the others are pieces of input faces, exact.
    let suspects: Vec<u32> = (0..f.len() as u32)
        .filter(|&i| f[i as usize].iter().any(|&v| !explicit[v as usize]))
        .filter(|&i| {
            let [a, b, c] = f[i as usize].map(|v| coords[v as usize]);
            !collinear3d(a, b, c)
        })
        .collect();
    if suspects.is_empty() {
        return Vec::new();
    }
    let flat = |i: u32| {
        let [a, b, c] = f[i as usize].map(|v| coords[v as usize]);
        collinear3d(a, b, c)
    };
    let soup = Soup {
        points: coords,
        faces: f,
    };
    let face_box = |i: u32| Aabb::of(&f[i as usize].map(|v| coords[v as usize]));
    // A small tree over the suspects; every face is queried against it (no tree over
    // the whole output).
    let sbvh = Bvh::new(suspects.iter().map(|&i| face_box(i)).collect());
    let is_suspect: std::collections::HashSet<u32> = suspects.iter().copied().collect();
    let mut out: Vec<(u32, u32)> = (0..f.len() as u32)
        .into_par_iter()
        .flat_map_iter(|j| {
            let mut hits = Vec::new();
            let mut near = Vec::new();
            sbvh.for_each_overlap(&face_box(j), |k| near.push(suspects[k as usize]));
            if near.is_empty() {
                return hits;
            }
            let j_suspect = is_suspect.contains(&j);
            // Flat faces bound nothing (a suspect is never flat).
            if !j_suspect && !explicit_face(f, explicit, j) && flat(j) {
                return hits;
            }
            near.sort_unstable();
            let mut s2 = f[j as usize];
            s2.sort_unstable();
            for i in near {
                // Each suspect pair once.
                if i == j || (j_suspect && j < i) {
                    continue;
                }
                let mut s1 = f[i as usize];
                s1.sort_unstable();
                if s1 == s2 {
                    continue;
                }
                if classify(&soup, i, j) != Contact::None {
                    hits.push((i.min(j), i.max(j)));
                }
            }
            hits
        })
        .collect();
    out.sort_unstable();
    out.dedup();
    out
}

#[inline]
fn explicit_face(f: &[[u32; 3]], explicit: &[bool], i: u32) -> bool {
    f[i as usize].iter().all(|&v| explicit[v as usize])
}
