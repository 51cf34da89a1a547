//! PyMesh's `subdivide(mesh, order, method)`: 1 → 4 triangle refinement, with
//! midpoint ("simple") or Loop positions.

use pymesh_core::{Domain, Mesh};
use rayon::prelude::*;

use super::{Means, check, check_count, surface_part};
use crate::carry::carry;
use crate::{AlgoError, invalid};

/// How [`subdivide`] places the vertices of each refinement.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SubdivisionMethod {
    /// New vertices at edge midpoints; old vertices stay (PyMesh's `"simple"`).
    #[default]
    Simple,
    /// Loop's approximating scheme (PyMesh's `"loop"`).
    Loop,
}

/// Subdivides a triangle mesh `order` times; each time every triangle splits
/// into four through its edge midpoints.
///
/// Vertex numbering: the input's #V vertices keep their indices and positions
/// (for [`SubdivisionMethod::Simple`]), then one new vertex per unique edge, in
/// `(min, max)` endpoint order (an edge joining a vertex to itself gets one too).
/// Face `f` = `(a, b, c)` becomes faces `4f .. 4f+3`:
/// `(a, ab, ca)`, `(ab, b, bc)`, `(ca, bc, c)`, `(ab, bc, ca)`, all oriented as `f`.
/// So each order gives #F·4 faces and #V + #E vertices, and keeps the Euler
/// characteristic and the closed / manifold / oriented status.
///
/// Loop (C. Loop, "Smooth subdivision surfaces based on triangles", 1987):
/// an edge used by exactly two faces gets `3/8 (a + b) + 1/8 (c + d)`
/// (c, d the opposite vertices), an old vertex of valence n with no crease edge
/// gets `(1 − nβ) v + β Σ neighbours` with Loop's original
/// `β = (5/8 − (3/8 + cos(2π/n)/4)²) / n` (3/16 for n = 3, 1/16 for n = 6).
/// Boundary edges (one face) and non-manifold edges (three faces or more) are
/// creases, as in Hoppe et al. 1994 / Biermann et al. 2000: their new vertex is the
/// midpoint, an old vertex on exactly two crease edges gets
/// `3/4 v + 1/8 (n₁ + n₂)` (the cubic B-spline rule along the crease), and one on
/// one or on three or more crease edges is a corner and stays put. Vertices used by
/// no face stay put. Every position is a convex combination of old positions, so
/// the result lies in the convex hull of the input.
///
/// Returns the mesh and `ori_face_index` (#F·4^order): the input face each output
/// face came from (`i / 4^order`).
///
/// Attributes: face rows are copied from the source face; vertex rows of old
/// vertices are kept and each new edge vertex gets the mean of its endpoints'
/// rows, for both methods (attributes are interpolated linearly, not smoothed).
/// The output is a surface: voxels and voxel attributes are dropped (a subdivided
/// boundary no longer bounds the voxels). `order == 0` returns the mesh unchanged
/// with the identity map.
///
/// # Errors
/// [`AlgoError::InvalidMesh`] for an invalid mesh or quad faces (triangulate them
/// first, e.g. with [`super::quad_to_tri`]); [`AlgoError::InvalidParameter`]
/// (`order`) when the result would exceed [`super::MAX_OUTPUT`] faces or vertices.
pub fn subdivide(
    mesh: &Mesh,
    order: usize,
    method: SubdivisionMethod,
) -> Result<(Mesh, Vec<u32>), AlgoError> {
    check(mesh)?;
    let nf = mesh.num_faces();
    if order == 0 {
        return Ok((mesh.clone(), (0..nf as u32).collect()));
    }
    if mesh.vertex_per_face != 3 {
        return Err(AlgoError::InvalidMesh(
            "subdivide needs triangles, the faces are quads (use quad_to_tri first)".into(),
        ));
    }
    let mut count = nf as u64;
    if nf > 0 {
        for _ in 0..order {
            count = count.saturating_mul(4);
            if count > super::MAX_OUTPUT {
                return Err(invalid(
                    "order",
                    format!("{nf} faces subdivided {order} times is too many faces"),
                ));
            }
        }
    }
    let mut cur = surface_part(mesh);
    let mut map: Vec<u32> = (0..nf as u32).collect();
    if nf > 0 {
        for _ in 0..order {
            cur = refine(&cur, method)?;
            map = (0..4 * map.len())
                .into_par_iter()
                .with_min_len(1 << 14)
                .map(|i| map[i / 4])
                .collect();
        }
    }
    carry(mesh, &mut cur, Domain::Face, &map);
    Ok((cur, map))
}

/// One 1 → 4 refinement of a triangle mesh (vertex attributes carried).
fn refine(m: &Mesh, method: SubdivisionMethod) -> Result<Mesh, AlgoError> {
    let se = super::side_edges(m, None);
    let nv = m.num_vertices();
    let ne = se.edges.len();
    check_count("order", "vertices", (nv + ne) as u64)?;
    let mut faces = vec![0u32; 4 * m.faces.len()];
    faces
        .par_chunks_mut(12)
        .zip(m.faces.par_chunks_exact(3))
        .enumerate()
        .for_each(|(fi, (out, f))| {
            let e = |k: usize| nv as u32 + se.side_edge[3 * fi + k];
            let (a, b, c) = (f[0], f[1], f[2]);
            let (ab, bc, ca) = (e(0), e(1), e(2));
            out.copy_from_slice(&[a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca]);
        });
    // Edge vertices are the means of their ends: Simple's positions, and every
    // method's vertex attributes (built only when there is one to carry).
    let means = || {
        let mut means = Means::new();
        for e in &se.edges {
            means.push(e);
        }
        means
    };
    let carries = m
        .attributes
        .values()
        .any(|a| a.domain == Domain::Vertex && a.rows() == nv);
    let (vertices, means) = match method {
        SubdivisionMethod::Simple => {
            let means = means();
            (means.extend(&m.vertices, m.dim), Some(means))
        }
        SubdivisionMethod::Loop => (loop_positions(m, &se), carries.then(means)),
    };
    let mut out = Mesh {
        dim: m.dim,
        vertices,
        faces,
        vertex_per_face: 3,
        ..Mesh::empty(m.dim)
    };
    if let Some(means) = means {
        means.carry_vertices(m, &mut out);
    }
    Ok(out)
}

/// Loop's smoothing weight for an interior vertex of valence `n ≥ 1`.
fn loop_beta(n: usize) -> f64 {
    let n = n as f64;
    let c = 3.0 / 8.0 + (2.0 * std::f64::consts::PI / n).cos() / 4.0;
    (5.0 / 8.0 - c * c) / n
}

/// Positions of the old vertices (moved) then of the edge vertices, for Loop.
///
/// In parallel over vertices and edges. A vertex sums its neighbours in increasing
/// index order (its smaller neighbours from a transpose of the sorted edges, then
/// its larger ones), which is the order a pass over the sorted edges gives, so the
/// result does not depend on the thread count.
fn loop_positions(m: &Mesh, se: &super::SideEdges) -> Vec<f64> {
    let d = m.dim;
    let nv = m.num_vertices();
    let (edges, uses) = (&se.edges, &se.uses);
    let ne = edges.len();
    let p = |i: u32| &m.vertices[i as usize * d..(i as usize + 1) * d];
    // Edges by larger end (their smaller ends increasing).
    let by_larger = super::range_buckets(nv, ne, |e| {
        let [a, b] = edges[e];
        (a != b).then_some((b, e as u32))
    });
    let mut out = vec![0.0; (nv + ne) * d];
    let (moved, inserted) = out.split_at_mut(nv * d);
    moved
        .par_chunks_mut(d)
        .with_min_len(1 << 10)
        .enumerate()
        .for_each(|(v, o)| {
            // Neighbour sums over all edges and over crease edges.
            let (mut n, mut sum) = (0usize, [0.0f64; 3]);
            let (mut creases, mut crease_sum) = (0usize, [0.0f64; 3]);
            let mut add = |w: u32, e: usize| {
                let pw = p(w);
                n += 1;
                for c in 0..d {
                    sum[c] += pw[c];
                }
                if uses[e] != 2 {
                    creases += 1;
                    for c in 0..d {
                        crease_sum[c] += pw[c];
                    }
                }
            };
            for (start, list) in &by_larger {
                for &e in &list[start[v] as usize..start[v + 1] as usize] {
                    add(edges[e as usize][0], e as usize);
                }
            }
            let own = se.first[v] as usize..se.first[v + 1] as usize;
            for (e, &[a, b]) in own.clone().zip(&edges[own]) {
                if a != b {
                    add(b, e);
                }
            }
            let pv = p(v as u32);
            for c in 0..d {
                o[c] = if n == 0 {
                    pv[c]
                } else if creases == 0 {
                    let beta = loop_beta(n);
                    (1.0 - n as f64 * beta) * pv[c] + beta * sum[c]
                } else if creases == 2 {
                    0.75 * pv[c] + 0.125 * crease_sum[c]
                } else {
                    pv[c]
                };
            }
        });
    // The vertex opposite a side, for the first two uses of each edge (all a smooth
    // edge has).
    let opposite = |s: u32| m.faces[3 * (s as usize / 3) + (s as usize % 3 + 2) % 3];
    inserted
        .par_chunks_mut(d)
        .with_min_len(1 << 10)
        .enumerate()
        .for_each(|(e, o)| {
            let [a, b] = edges[e];
            let (pa, pb) = (p(a), p(b));
            let [s0, s1] = se.first_sides[e];
            let smooth = uses[e] == 2 && a != b && s1 != u32::MAX;
            for c in 0..d {
                o[c] = if smooth {
                    let (pc, pd) = (p(opposite(s0)), p(opposite(s1)));
                    0.375 * (pa[c] + pb[c]) + 0.125 * (pc[c] + pd[c])
                } else {
                    (pa[c] + pb[c]) / 2.0
                };
            }
        });
    out
}
