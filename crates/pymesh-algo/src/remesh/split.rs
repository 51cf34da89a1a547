//! PyMesh's `split_long_edges(mesh, max_edge_length)` (`LongEdgeRemoval`).

use std::cmp::Ordering;
use std::collections::{BinaryHeap, HashMap};

use pymesh_core::topology::EdgeTable;
use pymesh_core::{Domain, Mesh};
use rayon::prelude::*;

use super::{check, check_count, split_lengths, surface_part};
use crate::carry::carry;
use crate::{AlgoError, invalid};

/// Split-and-re-triangulate passes [`split_long_edges`] makes before it finishes
/// with longest-edge bisection. Two or three passes suffice on every input we
/// tried (large fat triangles, needles, caps), so the bisection is a safety net.
pub const MAX_SPLIT_PASSES: usize = 8;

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
/// Passes repeat while an edge is too long (the chords of a large face can be:
/// they are split in the next pass, whose faces are thin slivers whose zipper
/// chords are short; two or three passes in practice). Should
/// [`MAX_SPLIT_PASSES`] passes not suffice, the remaining long edges are bisected
/// at their midpoints, globally longest first, splitting each face on the edge
/// into two through its opposite corner (Rivara's longest-edge bisection). That
/// terminates on any input: the bisected edge is the longest of the mesh, hence of
/// its faces, so the new edges (its halves and the medians, ≤ √3/2 of it by the
/// parallelogram law) are all shorter than √3/2 of the current maximum; once the
/// finitely many edges above that bound are bisected, the maximum has shrunk by
/// √3/2.
///
/// Output faces are numbered in face order, the pieces of a face together, and new
/// vertices follow the old ones in sorted-edge order, pass after pass (should the
/// bisection run, each bisected face keeps its slot and its second half is
/// appended, and midpoints come last, in bisection order).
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
/// vertices; [`AlgoError::InvalidMesh`] for an invalid mesh or quad faces.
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
    // After a pass, only the faces it made with a long edge need the next one: the
    // faces it kept had only short edges, and an edge keeps its length, so every
    // long edge is on a face it made (and flagged).
    let mut active = vec![true; mesh.num_faces()];
    let mut converged = false;
    for _ in 0..MAX_SPLIT_PASSES {
        if !active.par_iter().any(|&a| a) {
            converged = true;
            break;
        }
        match split_pass(&mut cur, &active, max_edge_length)? {
            None => {
                converged = true;
                break;
            }
            Some((mut parent, long)) => {
                parent.par_iter_mut().for_each(|p| *p = map[*p as usize]);
                map = parent;
                active = long;
            }
        }
    }
    if !converged {
        bisect_long_edges(&mut cur, &mut map, max_edge_length)?;
    }
    carry(mesh, &mut cur, Domain::Face, &map);
    Ok((cur, map))
}

/// The length of `a`–`b` over the flat positions `v` of dimension `d`.
fn dist_in(v: &[f64], d: usize, a: u32, b: u32) -> f64 {
    let (pa, pb) = (
        &v[a as usize * d..(a as usize + 1) * d],
        &v[b as usize * d..(b as usize + 1) * d],
    );
    pa.iter()
        .zip(pb)
        .map(|(x, y)| (x - y) * (x - y))
        .sum::<f64>()
        .sqrt()
}

fn dist(m: &Mesh, a: u32, b: u32) -> f64 {
    dist_in(&m.vertices, m.dim, a, b)
}

/// One pass over the `active` faces, in place; `None` (and `m` untouched) when none
/// has an edge longer than `limit`. The new vertices are appended (vertex attributes
/// interpolated alike), the faces replaced; returns each new face's parent and which
/// new faces were re-triangulated with an edge still longer than `limit` (a zipper
/// chord).
///
/// Every output array is sized from counts first and filled in parallel blocks in
/// place: fresh memory is what such a pass pays most for.
type Pass = (Vec<u32>, Vec<bool>);
fn split_pass(m: &mut Mesh, active: &[bool], limit: f64) -> Result<Option<Pass>, AlgoError> {
    let super::SideEdges {
        edges, side_edge, ..
    } = super::side_edges(m, Some(active));
    let nv = m.num_vertices();
    let d = m.dim;
    // Pieces per edge (1: not split), then the first new vertex of each split edge.
    let mut pieces: Vec<(u32, u64)> = edges
        .par_iter()
        .with_min_len(1 << 12)
        .map(|&[a, b]| {
            let len = dist(m, a, b);
            let k = if len > limit {
                let k = (len / limit).ceil();
                if k.is_finite() && k < 1e18 {
                    (k as u64).max(2)
                } else {
                    u64::MAX
                }
            } else {
                1
            };
            (0, k)
        })
        .collect();
    let mut total = nv as u64;
    for p in pieces.iter_mut() {
        if p.1 > 1 {
            p.0 = total.min(u32::MAX as u64) as u32;
            total = total.saturating_add(p.1 - 1);
            check_count("max_edge_length", "vertices", total)?;
        }
    }
    if total == nv as u64 {
        return Ok(None);
    }
    // New vertices: positions and vertex attributes interpolated alike, in edge order,
    // appended in place (edge blocks write disjoint ranges).
    const EDGE_BLOCK: usize = 1 << 12;
    let block_new: Vec<usize> = pieces
        .par_chunks(EDGE_BLOCK)
        .map(|b| b.iter().map(|&(_, k)| (k - 1) as usize).sum())
        .collect();
    let lerp = |values: &mut Vec<f64>, w: usize| {
        values.resize(total as usize * w, 0.0);
        let (old, new) = values.split_at_mut(nv * w);
        let old = &*old;
        split_lengths(new, block_new.iter().map(|&n| n * w))
            .into_par_iter()
            .zip(
                edges
                    .par_chunks(EDGE_BLOCK)
                    .zip(pieces.par_chunks(EDGE_BLOCK)),
            )
            .for_each(|(out, (es, ps))| {
                let mut at = 0;
                for (&[a, b], &(_, k)) in es.iter().zip(ps) {
                    for i in 1..k {
                        let t = i as f64 / k as f64;
                        for c in 0..w {
                            let (x, y) = (old[a as usize * w + c], old[b as usize * w + c]);
                            out[at + c] = x + (y - x) * t;
                        }
                        at += w;
                    }
                }
            });
    };
    lerp(&mut m.vertices, d);
    // Face attributes would no longer match the faces (the caller carries them from
    // the input); vertex attributes are interpolated like the positions.
    m.attributes
        .retain(|_, a| a.domain == Domain::Vertex && a.rows() == nv);
    for a in m.attributes.values_mut() {
        let w = a.width;
        lerp(&mut a.values, w);
    }
    let vertices = &m.vertices;
    // The interior points of side u → v (side `s` of the faces), in that direction.
    let side = |s: usize, u: u32, v: u32, pts: &mut Vec<u32>| {
        let (first, k) = pieces[side_edge[s] as usize];
        pts.clear();
        pts.extend((0..k.saturating_sub(1) as u32).map(|i| first + i));
        if u > v {
            pts.reverse();
        }
    };
    let faces = &m.faces;
    let nf = m.num_faces();
    // A kept face stays one triangle; a split polygon of 3 + s corners becomes 1 + s.
    let split = |fi: usize| -> Option<usize> {
        if !active[fi] {
            return None;
        }
        let s: u64 = (0..3)
            .map(|k| pieces[side_edge[3 * fi + k] as usize].1 - 1)
            .sum();
        (s > 0).then_some(s as usize)
    };
    // Faces in blocks, each block's pieces in face order, written in place.
    const BLOCK: usize = 4096;
    let block_faces: Vec<usize> = (0..nf.div_ceil(BLOCK))
        .into_par_iter()
        .map(|blk| {
            (blk * BLOCK..((blk + 1) * BLOCK).min(nf))
                .map(|fi| 1 + split(fi).unwrap_or(0))
                .sum()
        })
        .collect();
    let out_faces: usize = block_faces.iter().sum();
    check_count("max_edge_length", "faces", out_faces as u64)?;
    let mut new_faces = vec![0u32; 3 * out_faces];
    let mut parent = vec![0u32; out_faces];
    let mut long = vec![false; out_faces];
    split_lengths(&mut new_faces, block_faces.iter().map(|&n| 3 * n))
        .into_par_iter()
        .zip(split_lengths(&mut parent, block_faces.iter().copied()))
        .zip(split_lengths(&mut long, block_faces.iter().copied()))
        .enumerate()
        .for_each(|(blk, ((fs, ps), ls))| {
            let mut sides: [Vec<u32>; 3] = Default::default();
            let mut chains = (Vec::new(), Vec::new());
            let mut tris = Vec::new();
            let mut at = 0;
            for fi in blk * BLOCK..((blk + 1) * BLOCK).min(nf) {
                let f = &faces[3 * fi..3 * fi + 3];
                if split(fi).is_none() {
                    fs[3 * at..3 * at + 3].copy_from_slice(f);
                    ps[at] = fi as u32;
                    at += 1;
                    continue;
                }
                for (k, pts) in sides.iter_mut().enumerate() {
                    side(3 * fi + k, f[k], f[(k + 1) % 3], pts);
                }
                tris.clear();
                zipper(f, &sides, vertices, d, &mut tris, &mut chains);
                let n = tris.len() / 3;
                fs[3 * at..3 * (at + n)].copy_from_slice(&tris);
                ps[at..at + n].fill(fi as u32);
                for (l, t) in ls[at..at + n].iter_mut().zip(tris.chunks_exact(3)) {
                    *l = (0..3).any(|k| dist_in(vertices, d, t[k], t[(k + 1) % 3]) > limit);
                }
                at += n;
            }
            debug_assert_eq!(at, ps.len());
        });
    m.faces = new_faces;
    Ok(Some((parent, long)))
}

/// Triangulates face `f` whose side `k` (from `f[k]` to `f[k+1]`) carries the
/// interior points `sides[k]` (see [`split_long_edges`]).
/// `chains` is scratch space, reused from face to face.
fn zipper(
    f: &[u32],
    sides: &[Vec<u32>; 3],
    vertices: &[f64],
    d: usize,
    out: &mut Vec<u32>,
    chains: &mut (Vec<u32>, Vec<u32>),
) {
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
    let (chain1, chain2) = chains;
    chain1.clear();
    chain1.push(a);
    chain1.extend_from_slice(&sides[k]);
    chain1.push(b);
    chain2.clear();
    chain2.push(a);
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

/// An edge length ordered by `total_cmp` (lengths are finite and non-negative).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Length(f64);

impl Eq for Length {}

impl PartialOrd for Length {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Length {
    fn cmp(&self, other: &Self) -> Ordering {
        self.0.total_cmp(&other.0)
    }
}

/// Longest-edge bisection of every edge longer than `limit`, globally longest
/// first (ties: larger endpoint key first), in place; `map` follows the faces.
/// A no-op when no edge is too long.
fn bisect_long_edges(m: &mut Mesh, map: &mut Vec<u32>, limit: f64) -> Result<(), AlgoError> {
    let d = m.dim;
    // Usually the passes left nothing long: one parallel scan says so.
    let any_long = m
        .faces
        .par_chunks_exact(3)
        .any(|f| (0..3).any(|k| dist(m, f[k], f[(k + 1) % 3]) > limit));
    if !any_long {
        return Ok(());
    }
    let sorted = |a: u32, b: u32| [a.min(b), a.max(b)];
    let mut heap: BinaryHeap<(Length, [u32; 2])> = BinaryHeap::new();
    let table = EdgeTable::new(m);
    for &[a, b] in &table.edges {
        let len = dist(m, a, b);
        if len > limit {
            heap.push((Length(len), [a, b]));
        }
    }
    if heap.is_empty() {
        return Ok(());
    }
    let mut faces: Vec<[u32; 3]> = m.face_iter().map(|f| [f[0], f[1], f[2]]).collect();
    // Faces on each edge (lookups only; the lists are filled in a fixed order).
    let mut on_edge: HashMap<[u32; 2], Vec<u32>> = HashMap::new();
    for (i, f) in faces.iter().enumerate() {
        for k in 0..3 {
            on_edge
                .entry(sorted(f[k], f[(k + 1) % 3]))
                .or_default()
                .push(i as u32);
        }
    }
    let vertex_attrs: Vec<String> = m
        .attributes
        .iter()
        .filter(|(_, a)| a.domain == Domain::Vertex && a.rows() == m.num_vertices())
        .map(|(n, _)| n.clone())
        .collect();
    while let Some((_, key)) = heap.pop() {
        let Some(list) = on_edge.get(&key) else {
            continue;
        };
        let mut work = list.clone();
        work.dedup();
        // The midpoint, for positions and vertex attributes alike.
        let mid = m.num_vertices() as u32;
        check_count("max_edge_length", "vertices", mid as u64 + 1)?;
        let (a, b) = (key[0] as usize, key[1] as usize);
        for c in 0..d {
            let (x, y) = (m.vertices[a * d + c], m.vertices[b * d + c]);
            m.vertices.push(x + (y - x) * 0.5);
        }
        for name in &vertex_attrs {
            if let Some(attr) = m.attributes.get_mut(name) {
                let w = attr.width;
                for c in 0..w {
                    let (x, y) = (attr.values[a * w + c], attr.values[b * w + c]);
                    attr.values.push(x + (y - x) * 0.5);
                }
            }
        }
        while let Some(fi) = work.pop() {
            let f = faces[fi as usize];
            let Some(k) = (0..3).find(|&k| sorted(f[k], f[(k + 1) % 3]) == key) else {
                continue;
            };
            let (x, y, c) = (f[k], f[(k + 1) % 3], f[(k + 2) % 3]);
            for j in 0..3 {
                if let Some(l) = on_edge.get_mut(&sorted(f[j], f[(j + 1) % 3])) {
                    l.retain(|&g| g != fi);
                }
            }
            let ni = faces.len() as u32;
            faces[fi as usize] = [x, mid, c];
            faces.push([mid, y, c]);
            map.push(map[fi as usize]);
            for g in [fi, ni] {
                let f = faces[g as usize];
                for j in 0..3 {
                    let (p, q) = (f[j], f[(j + 1) % 3]);
                    on_edge.entry(sorted(p, q)).or_default().push(g);
                    let len = dist(m, p, q);
                    if len > limit {
                        heap.push((Length(len), sorted(p, q)));
                    }
                }
                // A face with repeated corners can hold the edge twice.
                work.push(g);
            }
        }
        on_edge.remove(&key);
    }
    m.faces = faces.concat();
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bisection_alone_meets_the_limit() {
        // The fallback on its own: random triangles, a repeated-index face and a
        // collinear one, all edges end up short and the area is kept.
        let mut state = 3u64;
        let mut rnd = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut v: Vec<f64> = (0..18).map(|_| 4.0 * rnd()).collect();
        v.extend_from_slice(&[0.0, 0.0, 0.0, 3.0, 0.0, 0.0, 1.0, 0.0, 0.0]);
        let faces = vec![0, 1, 2, 3, 4, 5, 0, 0, 1, 6, 7, 8];
        let mut m = Mesh::from_faces(3, v, faces, 3).unwrap();
        let area = |m: &Mesh| -> f64 { pymesh_core::geometry::face_areas(m).iter().sum() };
        let before = area(&m);
        let mut map: Vec<u32> = (0..4).collect();
        bisect_long_edges(&mut m, &mut map, 0.3).unwrap();
        m.validate().unwrap();
        assert_eq!(map.len(), m.num_faces());
        let t = EdgeTable::new(&m);
        assert!(t.edges.iter().all(|&[a, b]| dist(&m, a, b) <= 0.3));
        assert!((area(&m) - before).abs() < 1e-9 * before);
        assert!(m.num_faces() > 40);
    }
}
