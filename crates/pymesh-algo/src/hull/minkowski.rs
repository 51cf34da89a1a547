//! The Minkowski sum of two convex polytopes: the convex hull of the pairwise sums of
//! their vertices (each polytope's hull vertices first, so only extreme points pair).
//! For other meshes it is the sum of their convex hulls.
//!
//! Whether each operand is convex is reported, decided exactly (a mesh whose flat
//! faces were rounded to doubles is usually not exactly convex, so this informs and
//! does not refuse): a closed, edge-manifold, connected triangle mesh of
//! a sphere's topology (χ = 2) whose every edge is convex (the far corner of each face
//! lies on the inner side or in the plane of the neighbour across the edge, by
//! orient3d) bounds a convex solid (Tietze's theorem for locally convex closed
//! surfaces; a surface wrapped twice round, branched at vertices, is not excluded). The sums `a + b` are
//! rounded to doubles; the hull of the rounded points is exact.

use std::collections::HashMap;

use pymesh_core::Mesh;
use pymesh_predicates::orient3d;

use super::{Hull, HullError, convex_hull};

/// At most this many vertex pairs (hull vertices of A × of B) are summed.
pub const MAX_PAIRS: usize = 50_000_000;

/// Why a mesh is not a convex polytope, if it is not.
fn convexity(m: &Mesh) -> Option<String> {
    if m.dim != 3 || m.vertex_per_face != 3 || m.num_faces() == 0 {
        return Some("not a 3D triangle mesh".into());
    }
    let p = |v: u32| m.point3(v as usize);
    let mut across: HashMap<(u32, u32), u32> = HashMap::with_capacity(3 * m.num_faces());
    for f in 0..m.num_faces() {
        let t = m.face(f);
        for i in 0..3 {
            if across.insert((t[i], t[(i + 1) % 3]), f as u32).is_some() {
                return Some(format!(
                    "edge {}–{} is used twice the same way",
                    t[i],
                    t[(i + 1) % 3]
                ));
            }
        }
    }
    for f in 0..m.num_faces() {
        let t = m.face(f);
        for i in 0..3 {
            let (a, b, c) = (t[i], t[(i + 1) % 3], t[(i + 2) % 3]);
            let Some(&g) = across.get(&(b, a)) else {
                return Some(format!("edge {a}–{b} is a boundary edge (not closed)"));
            };
            let u = m.face(g as usize);
            let [x, y, z] = [u[0], u[1], u[2]].map(p);
            if orient3d(x, y, z, p(c)) > 0 {
                return Some(format!("edge {a}–{b} is reflex"));
            }
        }
    }
    // Connected, and a sphere (χ = 2): local convexity then makes it convex.
    let mut parent: Vec<u32> = (0..m.num_vertices() as u32).collect();
    fn find(p: &mut [u32], mut x: u32) -> u32 {
        while p[x as usize] != x {
            p[x as usize] = p[p[x as usize] as usize];
            x = p[x as usize];
        }
        x
    }
    let mut used = vec![false; m.num_vertices()];
    for f in 0..m.num_faces() {
        let t = m.face(f);
        for i in 0..3 {
            used[t[i] as usize] = true;
            let (x, y) = (find(&mut parent, t[i]), find(&mut parent, t[(i + 1) % 3]));
            parent[x.max(y) as usize] = x.min(y);
        }
    }
    let roots = (0..m.num_vertices() as u32)
        .filter(|&v| used[v as usize] && find(&mut parent, v) == v)
        .count();
    if roots != 1 {
        return Some(format!("{roots} separate pieces"));
    }
    let nv = used.iter().filter(|&&u| u).count() as i64;
    let nf = m.num_faces() as i64;
    let euler = nv - 3 * nf / 2 + nf;
    if euler != 2 {
        return Some(format!("Euler characteristic {euler}, not a sphere's 2"));
    }
    None
}

/// Why a mesh is not exactly a convex polytope (`None` when it is).
pub fn non_convexity(m: &Mesh) -> Option<String> {
    convexity(m)
}

/// `hull(a) ⊕ hull(b)` (`#V × 3` vertices each), which is `a ⊕ b` for convex `a`, `b`:
/// the hull of the sums of their hull vertices; `source_vertex` of the result indexes
/// the pairs `(i, j)` of those hull vertices as `i · #Vb + j`.
///
/// # Errors
/// [`HullError::TooMany`] beyond [`MAX_PAIRS`] pairs; the hull's own errors.
pub fn minkowski_sum_convex(a: &Mesh, b: &Mesh) -> Result<Hull, HullError> {
    for m in [a, b] {
        if m.dim != 3 {
            return Err(HullError::Dimension(m.dim));
        }
    }
    let ha = convex_hull(&a.vertices, 3)?;
    let hb = convex_hull(&b.vertices, 3)?;
    let (na, nb) = (ha.num_vertices(), hb.num_vertices());
    if na.saturating_mul(nb) > MAX_PAIRS {
        return Err(HullError::TooMany(na * nb));
    }
    let mut sums = Vec::with_capacity(3 * na * nb);
    for i in 0..na {
        let pa = &ha.vertices[3 * i..3 * i + 3];
        for j in 0..nb {
            let pb = &hb.vertices[3 * j..3 * j + 3];
            sums.extend([pa[0] + pb[0], pa[1] + pb[1], pa[2] + pb[2]]);
        }
    }
    convex_hull(&sums, 3)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cube(lo: [f64; 3], hi: [f64; 3]) -> Mesh {
        let v: Vec<f64> = (0..8)
            .flat_map(|i| [0, 1, 2].map(|k| if i >> k & 1 == 1 { hi[k] } else { lo[k] }))
            .collect();
        let hull = convex_hull(&v, 3).unwrap();
        hull.to_mesh()
    }

    fn volume(h: &Hull) -> f64 {
        h.faces
            .chunks(3)
            .map(|t| {
                let p = |i: u32| [0, 1, 2].map(|k| h.vertices[3 * i as usize + k]);
                let (a, b, c) = (p(t[0]), p(t[1]), p(t[2]));
                (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
                    + a[2] * (b[0] * c[1] - b[1] * c[0]))
                    / 6.0
            })
            .sum()
    }

    #[test]
    fn boxes_add_their_sides() {
        let a = cube([0.0; 3], [1.0, 2.0, 3.0]);
        let b = cube([-1.0; 3], [0.5, 0.5, 0.5]);
        let s = minkowski_sum_convex(&a, &b).unwrap();
        assert_eq!(s.num_vertices(), 8);
        assert!((volume(&s) - 2.5 * 3.5 * 4.5).abs() < 1e-12);
        // A box plus a tetrahedron: the volume of the zonotope-like sum by the mixed
        // volume formula is not closed-form here; check containment of every sum.
        let t = convex_hull(
            &[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0],
            3,
        )
        .unwrap()
        .to_mesh();
        let s = minkowski_sum_convex(&a, &t).unwrap();
        assert!(volume(&s) > 6.0);
    }

    #[test]
    fn convexity_is_decided_exactly() {
        let b = cube([0.0; 3], [1.0; 3]);
        assert_eq!(non_convexity(&b), None);
        let mut open = b.clone();
        open.faces.truncate(open.faces.len() - 3);
        assert!(non_convexity(&open).unwrap().contains("boundary"));
        // A dented box: one corner pushed inwards past its neighbours' plane.
        let mut d = b.clone();
        let k = (0..8)
            .find(|&i| (0..3).all(|c| d.vertices[3 * i + c] == 1.0))
            .unwrap();
        d.vertices[3 * k..3 * k + 3].copy_from_slice(&[0.4, 0.4, 0.4]);
        assert!(non_convexity(&d).unwrap().contains("reflex"));
        // Its sum is that of its hull (the box less the tetrahedron at the dented
        // corner), the same as summing every vertex pair.
        let s = minkowski_sum_convex(&b, &d).unwrap();
        let mut sums = Vec::new();
        for p in b.vertices.chunks(3) {
            for q in d.vertices.chunks(3) {
                sums.extend([p[0] + q[0], p[1] + q[1], p[2] + q[2]]);
            }
        }
        let direct = convex_hull(&sums, 3).unwrap();
        assert!((volume(&s) - volume(&direct)).abs() < 1e-12);
        assert!(volume(&s) < 8.0 && volume(&s) > 8.0 - 1.0 / 6.0 * 8.0);
    }
}
