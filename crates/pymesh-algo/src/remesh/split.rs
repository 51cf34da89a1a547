//! PyMesh's `split_long_edges(mesh, max_edge_length)` (`LongEdgeRemoval`).

use pymesh_core::topology::EdgeTable;
use pymesh_core::{Attribute, Domain, Mesh};

use super::{check, check_count, surface_part};
use crate::carry::carry;
use crate::{AlgoError, invalid};

/// Passes [`split_long_edges`] makes at most. Each pass leaves every edge of the
/// previous pass at most `max_edge_length` long; the new edges are chords of the
/// previous faces, and after two or three passes they are as well (see the
/// function's notes). The bound is never reached on the inputs we know of.
pub const MAX_SPLIT_PASSES: usize = 64;

/// Splits every edge longer than `max_edge_length` and re-triangulates the faces
/// around it, until no edge of the mesh is longer than `max_edge_length`.
///
/// One pass: every unique edge of length `len > max_edge_length` is split into
/// `m = ceil(len / max_edge_length)` equal pieces (the fewest pieces no longer than
/// the limit); the new vertices sit at `a + (b − a)·k/m` from the edge's smaller
/// endpoint `a` and are shared by every face using the edge, so the mesh stays
/// conforming (closed manifold in, closed manifold out; orientation kept). A face
/// without a long edge is kept untouched (same indices and orientation). A face
/// with one becomes a polygon with extra vertices on its sides, re-triangulated
/// without interior vertices by a *zipper*: with `AB` its longest side (split, as it
/// is longer than the limit) and `C` the third corner, the chain `A → B` along `AB`
/// and the chain `A → C → B` along the two other sides are merged in the order of
/// their points' projections onto `AB` (C projects strictly inside `AB`, since the
/// angles at A and B are acute), each step adding the triangle between the current
/// chord and the next point of the chain that comes first. No triangle has three
/// vertices on one side, so none is degenerate for a non-degenerate face, and all
/// keep the face's orientation. A zero-area face (collinear or repeated corners)
/// gives zero-area triangles whose edges are no longer than the split pieces.
///
/// Passes repeat until no edge is too long (the chords of a large face can be:
/// they are split in the next pass, whose faces are thin slivers whose zipper
/// chords are short). Output faces are numbered in face order, the pieces of a
/// face together, and new vertices follow the old ones in sorted-edge order.
///
/// Returns the mesh and `ori_face_indices`: per output face, its input face.
/// Attributes: face rows copied from the source face; vertex rows of new vertices
/// interpolated between the edge's endpoints like the positions
/// (`r_a + (r_b − r_a)·t`). Voxels and voxel attributes are dropped (the output is
/// a surface).
///
/// # Errors
/// [`AlgoError::InvalidParameter`] for a `max_edge_length` that is not positive
/// and finite or so small that the result would exceed [`super::MAX_OUTPUT`]
/// vertices; [`AlgoError::InvalidMesh`] for an invalid mesh, quad faces, or (never
/// seen) no convergence within [`MAX_SPLIT_PASSES`] passes.
pub fn split_long_edges(mesh: &Mesh, max_edge_length: f64) -> Result<(Mesh, Vec<u32>), AlgoError> {
    if !(max_edge_length.is_finite() && max_edge_length > 0.0) {
        return Err(invalid(
            "max_edge_length",
            format!("must be positive and finite, got {max_edge_length}"),
        ));
    }
    check(mesh)?;
    if mesh.vertex_per_face != 3 {
        return Err(AlgoError::InvalidMesh(
            "split_long_edges needs triangles, the faces are quads (use quad_to_tri first)".into(),
        ));
    }
    let mut cur = surface_part(mesh);
    let mut map: Vec<u32> = (0..mesh.num_faces() as u32).collect();
    let mut converged = false;
    for _ in 0..MAX_SPLIT_PASSES {
        match split_pass(&cur, max_edge_length)? {
            None => {
                converged = true;
                break;
            }
            Some((next, parent)) => {
                map = parent.iter().map(|&p| map[p as usize]).collect();
                cur = next;
            }
        }
    }
    if !converged {
        return Err(AlgoError::InvalidMesh(format!(
            "split_long_edges did not converge in {MAX_SPLIT_PASSES} passes"
        )));
    }
    carry(mesh, &mut cur, Domain::Face, &map);
    Ok((cur, map))
}

fn dist(m: &Mesh, a: u32, b: u32) -> f64 {
    let (pa, pb) = (m.vertex(a as usize), m.vertex(b as usize));
    pa.iter()
        .zip(pb)
        .map(|(x, y)| (x - y) * (x - y))
        .sum::<f64>()
        .sqrt()
}

/// One pass; `None` when no edge is longer than `limit`. Returns the new mesh
/// (vertex attributes carried) and each new face's parent.
fn split_pass(m: &Mesh, limit: f64) -> Result<Option<(Mesh, Vec<u32>)>, AlgoError> {
    let table = EdgeTable::new(m);
    let nv = m.num_vertices();
    let d = m.dim;
    // Pieces per edge: (first new vertex, number of pieces).
    let mut pieces = vec![(0u32, 1u64); table.len()];
    let mut total = nv as u64;
    for (e, &[a, b]) in table.edges.iter().enumerate() {
        let len = dist(m, a, b);
        if len > limit {
            let k = (len / limit).ceil();
            let k = if k.is_finite() && k < 1e18 {
                (k as u64).max(2)
            } else {
                u64::MAX
            };
            pieces[e] = (total.min(u32::MAX as u64) as u32, k);
            total = total.saturating_add(k - 1);
            check_count("max_edge_length", "vertices", total)?;
        }
    }
    if total == nv as u64 {
        return Ok(None);
    }
    // New vertices: positions and vertex attributes interpolated alike.
    let mut params: Vec<(u32, u32, f64)> = Vec::with_capacity((total as usize) - nv);
    for (e, &[a, b]) in table.edges.iter().enumerate() {
        let k = pieces[e].1;
        for i in 1..k {
            params.push((a, b, i as f64 / k as f64));
        }
    }
    let lerp = |values: &[f64], w: usize| -> Vec<f64> {
        let mut out = Vec::with_capacity(values.len() + params.len() * w);
        out.extend_from_slice(values);
        for &(a, b, t) in &params {
            for c in 0..w {
                let (x, y) = (values[a as usize * w + c], values[b as usize * w + c]);
                out.push(x + (y - x) * t);
            }
        }
        out
    };
    let vertices = lerp(&m.vertices, d);
    // The interior points of side u → v, in that direction.
    let side = |u: u32, v: u32| -> Vec<u32> {
        let Ok(e) = table.edges.binary_search(&[u.min(v), u.max(v)]) else {
            return Vec::new();
        };
        let (first, k) = pieces[e];
        let mut pts: Vec<u32> = (0..k.saturating_sub(1) as u32).map(|i| first + i).collect();
        if u > v {
            pts.reverse();
        }
        pts
    };
    let mut faces = Vec::with_capacity(m.faces.len());
    let mut parent = Vec::with_capacity(m.num_faces());
    for (fi, f) in m.face_iter().enumerate() {
        let sides: [Vec<u32>; 3] = std::array::from_fn(|k| side(f[k], f[(k + 1) % 3]));
        if sides.iter().all(|s| s.is_empty()) {
            faces.extend_from_slice(f);
            parent.push(fi as u32);
            continue;
        }
        let before = faces.len();
        zipper(f, &sides, &vertices, d, &mut faces);
        parent.extend(std::iter::repeat_n(fi as u32, (faces.len() - before) / 3));
    }
    let mut out = Mesh {
        dim: d,
        vertices,
        faces,
        vertex_per_face: 3,
        ..Mesh::empty(d)
    };
    for (name, a) in &m.attributes {
        if a.domain == Domain::Vertex && a.rows() == nv {
            out.attributes.insert(
                name.clone(),
                Attribute::new(Domain::Vertex, a.width, lerp(&a.values, a.width)),
            );
        }
    }
    Ok(Some((out, parent)))
}

/// Triangulates face `f` whose side `k` (from `f[k]` to `f[k+1]`) carries the
/// interior points `sides[k]` (see [`split_long_edges`]).
fn zipper(f: &[u32], sides: &[Vec<u32>; 3], vertices: &[f64], d: usize, out: &mut Vec<u32>) {
    let p = |i: u32| &vertices[i as usize * d..(i as usize + 1) * d];
    let len2 =
        |a: u32, b: u32| -> f64 { p(a).iter().zip(p(b)).map(|(x, y)| (x - y) * (x - y)).sum() };
    // Longest side AB (the first of equals): the one with most pieces wins ties.
    let mut k = 0;
    for j in 1..3 {
        let (lj, lk) = (len2(f[j], f[(j + 1) % 3]), len2(f[k], f[(k + 1) % 3]));
        if lj > lk || (lj == lk && sides[j].len() > sides[k].len()) {
            k = j;
        }
    }
    let (a, b, c) = (f[k], f[(k + 1) % 3], f[(k + 2) % 3]);
    let mut chain1 = vec![a];
    chain1.extend_from_slice(&sides[k]);
    chain1.push(b);
    let mut chain2 = vec![a];
    chain2.extend(sides[(k + 2) % 3].iter().rev());
    chain2.push(c);
    chain2.extend(sides[(k + 1) % 3].iter().rev());
    chain2.push(b);
    let (n1, n2) = (chain1.len() - 1, chain2.len() - 1);
    if n1 < 2 {
        // Only when the longest side is not split, which the callers exclude; keep a
        // valid (if not short-edged) triangulation anyway: a fan from A.
        for w in chain2[1..].windows(2).rev() {
            out.extend_from_slice(&[a, w[1], w[0]]);
        }
        return;
    }
    let (pa, pb) = (p(a), p(b));
    let ab2: f64 = pa.iter().zip(pb).map(|(x, y)| (y - x) * (y - x)).sum();
    let s = |i: u32| -> f64 {
        let q = p(i);
        let dot: f64 = (0..d).map(|c| (q[c] - pa[c]) * (pb[c] - pa[c])).sum();
        dot / ab2
    };
    out.extend_from_slice(&[a, chain1[1], chain2[1]]);
    let (mut i, mut j) = (1, 1);
    while i < n1 - 1 || j < n2 - 1 {
        let advance1 = if i == n1 - 1 {
            false
        } else if j == n2 - 1 {
            true
        } else {
            s(chain1[i + 1]) <= s(chain2[j + 1])
        };
        if advance1 {
            out.extend_from_slice(&[chain1[i], chain1[i + 1], chain2[j]]);
            i += 1;
        } else {
            out.extend_from_slice(&[chain1[i], chain2[j + 1], chain2[j]]);
            j += 1;
        }
    }
    out.extend_from_slice(&[chain1[n1 - 1], b, chain2[n2 - 1]]);
}
