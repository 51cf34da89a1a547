//! From quickhull's triangles to the hull: coplanar neighbours merged into planar facets,
//! points that are not corners of any facet (inside a flat facet, or on an edge between
//! two) dropped, each merged facet re-triangulated as a fan of its corners.
//!
//! Two neighbouring triangles are coplanar when the far corner of one is exactly in the
//! plane of the other (exact `orient3d == 0`). On a convex polytope the triangles of one
//! plane form one convex polygon, bounded by one cycle of edges; a boundary vertex is a
//! corner unless it is exactly collinear with its two neighbours on the cycle. A vertex of
//! a facet is a vertex of the polytope, so the corners are exactly the extreme points.

use std::collections::HashMap;

use rayon::prelude::*;

use super::filter::{Points, internal};
use super::quickhull::Tri;
use super::{Degeneracy, Hull, HullError};

struct Sets {
    parent: Vec<u32>,
}

impl Sets {
    fn find(&mut self, mut x: u32) -> u32 {
        while self.parent[x as usize] != x {
            let p = self.parent[x as usize];
            self.parent[x as usize] = self.parent[p as usize];
            x = p;
        }
        x
    }

    fn union(&mut self, a: u32, b: u32) {
        let (a, b) = (self.find(a), self.find(b));
        if a != b {
            // The smaller index is the root: deterministic.
            let (lo, hi) = if a < b { (a, b) } else { (b, a) };
            self.parent[hi as usize] = lo;
        }
    }
}

/// The corner of `u` opposite its edge `(w, x)` (which `t` has as `(x, w)`).
fn opposite(u: &Tri, x: u32, w: u32) -> Option<u32> {
    (0..3)
        .find(|&j| u.v[j] == w && u.v[(j + 1) % 3] == x)
        .map(|j| u.v[(j + 2) % 3])
}

/// The hull's triangles (local point indices) with coplanar facets merged and
/// re-triangulated, and the number of planar facets.
pub(crate) fn merge_coplanar(
    pts: &Points,
    faces: &[Tri],
) -> Result<(Vec<[u32; 3]>, usize), HullError> {
    let n = faces.len();
    let mut sets = Sets {
        parent: (0..n as u32).collect(),
    };
    // Per face, a bit per edge whose neighbour (of larger index) is coplanar; in
    // parallel, the flags do not depend on the split.
    let flags: Vec<u8> = faces
        .par_iter()
        .enumerate()
        .map(|(t, f)| {
            let pl = pts.plane(f.v);
            let mut bits = 0u8;
            for e in 0..3 {
                let u = f.nb[e];
                if (u as usize) <= t {
                    continue;
                }
                let (x, w) = (f.v[e], f.v[(e + 1) % 3]);
                // A missing shared edge is caught below (as a broken invariant).
                let far = opposite(&faces[u as usize], x, w).unwrap_or(u32::MAX);
                if far == u32::MAX || pts.side(f.v, &pl, far).0 == 0 {
                    bits |= 1 << e;
                }
            }
            bits
        })
        .collect();
    let mut any = false;
    for (t, f) in faces.iter().enumerate() {
        for e in 0..3 {
            if flags[t] & (1 << e) != 0 {
                let (x, w) = (f.v[e], f.v[(e + 1) % 3]);
                opposite(&faces[f.nb[e] as usize], x, w)
                    .ok_or(internal("neighbours share no edge"))?;
                sets.union(t as u32, f.nb[e]);
                any = true;
            }
        }
    }
    if !any {
        return Ok((faces.iter().map(|f| f.v).collect(), n));
    }
    let roots: Vec<u32> = (0..n as u32).map(|t| sets.find(t)).collect();
    let mut groups: HashMap<u32, Vec<u32>> = HashMap::new();
    for (t, &r) in roots.iter().enumerate() {
        groups.entry(r).or_default().push(t as u32);
    }
    let mut out = Vec::with_capacity(n);
    let mut num_facets = 0;
    // Facets in order of their first triangle: deterministic.
    for (t, &r) in roots.iter().enumerate() {
        if r != t as u32 {
            continue;
        }
        num_facets += 1;
        let group = &groups[&r];
        if group.len() == 1 {
            out.push(faces[t].v);
            continue;
        }
        fan_of_facet(pts, faces, group, &roots, r, &mut out)?;
    }
    Ok((out, num_facets))
}

/// The boundary cycle of one merged facet, its corners, and their fan.
fn fan_of_facet(
    pts: &Points,
    faces: &[Tri],
    group: &[u32],
    roots: &[u32],
    r: u32,
    out: &mut Vec<[u32; 3]>,
) -> Result<(), HullError> {
    let mut next: HashMap<u32, u32> = HashMap::new();
    let mut first = u32::MAX;
    for &t in group {
        let f = &faces[t as usize];
        for e in 0..3 {
            if roots[f.nb[e] as usize] != r {
                let (a, b) = (f.v[e], f.v[(e + 1) % 3]);
                if next.insert(a, b).is_some() {
                    return Err(internal("facet boundary passes a vertex twice"));
                }
                first = first.min(a);
            }
        }
    }
    let mut cycle = vec![first];
    let mut cur = next[&first];
    while cur != first {
        if cycle.len() > next.len() {
            return Err(internal("facet boundary is not a cycle"));
        }
        cycle.push(cur);
        cur = *next
            .get(&cur)
            .ok_or(internal("facet boundary is not closed"))?;
    }
    if cycle.len() != next.len() {
        return Err(internal("facet boundary is not one cycle"));
    }
    let m = cycle.len();
    let o = |i: u32| pts.orig[i as usize];
    let corners: Vec<u32> = (0..m)
        .filter(|&i| {
            let (p, c, q) = (cycle[(i + m - 1) % m], cycle[i], cycle[(i + 1) % m]);
            !pymesh_predicates::collinear3d(o(p), o(c), o(q))
        })
        .map(|i| cycle[i])
        .collect();
    if corners.len() < 3 {
        return Err(internal("a flat facet has fewer than three corners"));
    }
    // Fan from the corner of smallest input index.
    let k = corners.len();
    let s = (0..k)
        .min_by_key(|&i| pts.ids[corners[i] as usize])
        .unwrap_or(0);
    for i in 1..k - 1 {
        out.push([corners[s], corners[(s + i) % k], corners[(s + i + 1) % k]]);
    }
    Ok(())
}

/// The [`Hull`] of full-dimensional 3D input from its triangles (local indices):
/// vertices in input order.
pub(crate) fn assemble(points: &[f64], pts: &Points, tris: &[[u32; 3]], num_facets: usize) -> Hull {
    const NONE: u32 = u32::MAX;
    // The local point at each input index, for the points the triangles use.
    let mut at_input = vec![NONE; points.len() / 3];
    for &l in tris.iter().flatten() {
        at_input[pts.ids[l as usize] as usize] = l;
    }
    let mut map = vec![NONE; pts.len()];
    let mut source_vertex = Vec::new();
    for (i, &l) in at_input.iter().enumerate() {
        if l != NONE {
            map[l as usize] = source_vertex.len() as u32;
            source_vertex.push(i as u32);
        }
    }
    let mut vertices = Vec::with_capacity(3 * source_vertex.len());
    for &i in &source_vertex {
        vertices.extend_from_slice(&points[3 * i as usize..3 * i as usize + 3]);
    }
    let faces = tris
        .iter()
        .flat_map(|t| t.map(|l| map[l as usize]))
        .collect();
    Hull {
        dim: 3,
        vertices,
        faces,
        segments: Vec::new(),
        source_vertex,
        degeneracy: Degeneracy::None,
        num_facets,
    }
}
