//! `compute_symmetry_orbits`: vertex and edge orbits under the reflective
//! ("orthotropic") and cubic symmetries of the bounding box (reference
//! pymesh-anchor.md §4.6).
//!
//! The operators act on coordinates reduced to the bbox centre. Reflective: every sign
//! flip of the axes (2D: 4 elements — the two mirror lines, the point reflection and
//! the identity; 3D: 8 — the three mirror planes, the three half-turns, the point
//! reflection, the identity), the group PyMesh's operators generate. Cubic: every
//! signed permutation of the axes (2D: 8, 3D: 48), the group of the square / cube that
//! PyMesh's reflections and quarter turns generate.
//!
//! Exact decisions: each reduced coordinate is snapped once to an integer grid of
//! [`SNAP`] × the largest bbox extent; a signed permutation maps snapped integers to
//! snapped integers exactly, so "vertex j is the image of vertex i" is an integer
//! equality, symmetric and transitive — orbits never depend on the order vertices are
//! visited or on rounding in a transform. (PyMesh matches with a 1e−6 hash grid.)
//! Orbits are the classes of the group action, numbered 0.. in order of their smallest
//! vertex (edge) index.

use std::collections::HashMap;

use crate::network::Network;

/// Snapping step relative to the largest bbox extent.
pub const SNAP: f64 = 1e-7;

/// The four orbit labelings of a network.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Orbits {
    /// #V reflective orbit ids (`vertex_symmetry_orbit`).
    pub vertex: Vec<u32>,
    /// #V cubic orbit ids (`vertex_cubic_symmetry_orbit`).
    pub vertex_cubic: Vec<u32>,
    /// #E reflective orbit ids (`edge_symmetry_orbit`).
    pub edge: Vec<u32>,
    /// #E cubic orbit ids (`edge_cubic_symmetry_orbit`).
    pub edge_cubic: Vec<u32>,
}

/// Number of distinct labels of an orbit labeling (labels are 0..k−1).
pub fn count(labels: &[u32]) -> usize {
    labels.iter().max().map_or(0, |&m| m as usize + 1)
}

/// A signed permutation: output axis k takes `sign[k] · input[perm[k]]`.
#[derive(Debug, Clone, Copy)]
struct Op {
    perm: [usize; 3],
    sign: [i64; 3],
}

fn ops(dim: usize, cubic: bool) -> Vec<Op> {
    let perms: Vec<[usize; 3]> = match (dim, cubic) {
        (2, false) | (3, false) => vec![[0, 1, 2]],
        (2, true) => vec![[0, 1, 2], [1, 0, 2]],
        _ => vec![
            [0, 1, 2],
            [0, 2, 1],
            [1, 0, 2],
            [1, 2, 0],
            [2, 0, 1],
            [2, 1, 0],
        ],
    };
    let mut out = Vec::new();
    for p in perms {
        for s in 0..(1u32 << dim) {
            let mut sign = [1i64; 3];
            for (k, sk) in sign.iter_mut().enumerate().take(dim) {
                if s & (1 << k) != 0 {
                    *sk = -1;
                }
            }
            out.push(Op { perm: p, sign });
        }
    }
    out
}

/// Snapped coordinates reduced to the bbox centre (z = 0 in 2D).
fn keys(n: &Network) -> Vec<[i64; 3]> {
    let Some((lo, hi)) = n.bbox() else {
        return Vec::new();
    };
    let d = n.dim;
    let extent = lo
        .iter()
        .zip(&hi)
        .map(|(a, b)| b - a)
        .fold(0.0f64, f64::max);
    let h = if extent > 0.0 { extent * SNAP } else { 1.0 };
    (0..n.num_vertices())
        .map(|i| {
            let mut k = [0i64; 3];
            for a in 0..d {
                // Reduce with (2x − lo − hi)/2, which is exact up to one rounding and
                // treats x and its mirror image alike.
                let r = (n.vertices[d * i + a] - lo[a]) - (hi[a] - n.vertices[d * i + a]);
                k[a] = (0.5 * r / h).round() as i64;
            }
            k
        })
        .collect()
}

fn apply(op: &Op, k: [i64; 3]) -> [i64; 3] {
    [
        op.sign[0] * k[op.perm[0]],
        op.sign[1] * k[op.perm[1]],
        op.sign[2] * k[op.perm[2]],
    ]
}

/// Labels the classes of a union-find, 0.. by smallest member.
fn label(uf: &mut pymesh_core::topology::UnionFind, n: usize) -> Vec<u32> {
    let mut first: HashMap<u32, u32> = HashMap::new();
    let mut out = Vec::with_capacity(n);
    for i in 0..n as u32 {
        let r = uf.find(i);
        let next = first.len() as u32;
        out.push(*first.entry(r).or_insert(next));
    }
    out
}

fn orbits_under(n: &Network, keys: &[[i64; 3]], cubic: bool) -> (Vec<u32>, Vec<u32>) {
    let nv = n.num_vertices();
    let ne = n.num_edges();
    let mut at: HashMap<[i64; 3], u32> = HashMap::with_capacity(nv);
    for (i, k) in keys.iter().enumerate() {
        at.entry(*k).or_insert(i as u32);
    }
    let mut edge_at: HashMap<[u32; 2], u32> = HashMap::with_capacity(ne);
    for e in 0..ne {
        let [a, b] = n.edge(e);
        let (a, b) = (at[&keys[a]], at[&keys[b]]);
        edge_at.entry([a.min(b), a.max(b)]).or_insert(e as u32);
    }
    let mut vuf = pymesh_core::topology::UnionFind::new(nv);
    let mut euf = pymesh_core::topology::UnionFind::new(ne);
    // Coincident vertices are one point: same orbit.
    for (i, k) in keys.iter().enumerate() {
        vuf.union(i as u32, at[k]);
    }
    for op in ops(n.dim, cubic) {
        let image: Vec<Option<u32>> = keys
            .iter()
            .map(|&k| at.get(&apply(&op, k)).copied())
            .collect();
        for (i, im) in image.iter().enumerate() {
            if let Some(j) = im {
                vuf.union(i as u32, *j);
            }
        }
        for e in 0..ne {
            let [a, b] = n.edge(e);
            if let (Some(ia), Some(ib)) = (image[a], image[b])
                && let Some(&f) = edge_at.get(&[ia.min(ib), ia.max(ib)])
            {
                euf.union(e as u32, f);
            }
        }
    }
    (label(&mut vuf, nv), label(&mut euf, ne))
}

/// `compute_symmetry_orbits`: the four orbit labelings.
pub fn compute_symmetry_orbits(n: &Network) -> Orbits {
    let k = keys(n);
    let (vertex, edge) = orbits_under(n, &k, false);
    let (vertex_cubic, edge_cubic) = orbits_under(n, &k, true);
    Orbits {
        vertex,
        vertex_cubic,
        edge,
        edge_cubic,
    }
}

/// Adds the four orbit attributes to `n` (PyMesh's names).
pub fn add_orbit_attributes(n: &mut Network, o: &Orbits) {
    let f = |v: &[u32]| v.iter().map(|&x| f64::from(x)).collect::<Vec<f64>>();
    let _ = n.set_attribute("vertex_symmetry_orbit", true, 1, f(&o.vertex));
    let _ = n.set_attribute("vertex_cubic_symmetry_orbit", true, 1, f(&o.vertex_cubic));
    let _ = n.set_attribute("edge_symmetry_orbit", false, 1, f(&o.edge));
    let _ = n.set_attribute("edge_cubic_symmetry_orbit", false, 1, f(&o.edge_cubic));
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// The unit cube's 8 corners and 12 edges (shared by the crate's tests).
    pub(crate) fn cube() -> Network {
        let mut v = Vec::new();
        for i in 0..8 {
            v.extend_from_slice(&[(i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64]);
        }
        let mut e = Vec::new();
        for i in 0u32..8 {
            for b in 0..3 {
                let j = i | (1 << b);
                if j != i {
                    e.extend_from_slice(&[i, j]);
                }
            }
        }
        Network::new(3, v, e).unwrap()
    }

    #[test]
    fn cube_orbits() {
        // PyMesh's C++ test: cube.wire has 1 vertex orbit and 3 edge orbits.
        let o = compute_symmetry_orbits(&cube());
        assert_eq!(count(&o.vertex), 1);
        assert_eq!(count(&o.edge), 3);
        assert_eq!(count(&o.vertex_cubic), 1);
        assert_eq!(count(&o.edge_cubic), 1);
    }

    #[test]
    fn square_2d() {
        let n = Network::new(
            2,
            vec![0., 0., 1., 0., 1., 1., 0., 1.],
            vec![0, 1, 1, 2, 2, 3, 3, 0],
        )
        .unwrap();
        let o = compute_symmetry_orbits(&n);
        assert_eq!((count(&o.vertex), count(&o.edge)), (1, 2));
        assert_eq!((count(&o.vertex_cubic), count(&o.edge_cubic)), (1, 1));
    }

    #[test]
    fn asymmetric_points_are_alone() {
        let n = Network::new(2, vec![0., 0., 1., 0., 0.3, 1.], vec![0, 1, 1, 2]).unwrap();
        let o = compute_symmetry_orbits(&n);
        assert_eq!(o.vertex, vec![0, 0, 1]);
    }
}
