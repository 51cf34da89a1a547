//! Remeshing: refinement by subdivision ([`subdivide()`]), by splitting long edges
//! ([`split_long_edges`]), and conversions between element kinds ([`quad_to_tri`],
//! [`hex_to_tet`], [`tet_to_hex`]), and isotropic remeshing to a target edge length
//! ([`remesh()`]).
//!
//! Every function returns the new mesh and, per output element, the input element
//! it came from (PyMesh's `ori_face_index` / `ori_voxel_index`), and carries the
//! input's attributes where the operation defines where they go.

pub mod elements;
pub mod isotropic;
pub mod split;
pub mod subdivide;

pub use elements::{hex_to_tet, quad_to_tri, tet_to_hex};
pub use isotropic::{RemeshInfo, RemeshParams, remesh};
pub use split::split_long_edges;
pub use subdivide::{SubdivisionMethod, subdivide};

use pymesh_core::{Attribute, Domain, Mesh};

use crate::AlgoError;

/// Largest number of vertices or elements an operation here will build.
pub const MAX_OUTPUT: u64 = 1 << 31;

/// Validates `mesh`, mapping a failure to [`AlgoError::InvalidMesh`].
pub(crate) fn check(mesh: &Mesh) -> Result<(), AlgoError> {
    mesh.validate()
        .map_err(|e| AlgoError::InvalidMesh(e.to_string()))
}

/// `mesh` without voxels, without voxel attributes and without face attributes:
/// the start of an operation that rebuilds the faces.
pub(crate) fn surface_part(mesh: &Mesh) -> Mesh {
    let mut out = Mesh {
        dim: mesh.dim,
        vertices: mesh.vertices.clone(),
        faces: mesh.faces.clone(),
        vertex_per_face: mesh.vertex_per_face,
        ..Mesh::empty(mesh.dim)
    };
    for (name, a) in &mesh.attributes {
        if a.domain == Domain::Vertex {
            out.attributes.insert(name.clone(), a.clone());
        }
    }
    out
}

/// New rows, each the unweighted mean of a few existing rows (flat CSR lists).
#[derive(Debug, Default)]
pub(crate) struct Means {
    offsets: Vec<usize>,
    rows: Vec<u32>,
}

impl Means {
    pub(crate) fn new() -> Self {
        Means {
            offsets: vec![0],
            rows: Vec::new(),
        }
    }

    /// Adds one new row: the mean of `rows`.
    pub(crate) fn push(&mut self, rows: &[u32]) {
        self.rows.extend_from_slice(rows);
        self.offsets.push(self.rows.len());
    }

    /// Number of new rows.
    pub(crate) fn len(&self) -> usize {
        self.offsets.len() - 1
    }

    /// `values` (rows of `width`) followed by the new rows. The mean is a sum in
    /// list order divided by the count, the same for coordinates and attributes.
    pub(crate) fn extend(&self, values: &[f64], width: usize) -> Vec<f64> {
        let mut out = Vec::with_capacity(values.len() + self.len() * width);
        out.extend_from_slice(values);
        for r in 0..self.len() {
            let rows = &self.rows[self.offsets[r]..self.offsets[r + 1]];
            for c in 0..width {
                let mut s = 0.0;
                for &i in rows {
                    s += values[i as usize * width + c];
                }
                out.push(s / rows.len() as f64);
            }
        }
        out
    }

    /// Vertex attributes of `src` extended by the new rows, into `dst`.
    pub(crate) fn carry_vertices(&self, src: &Mesh, dst: &mut Mesh) {
        let n = src.num_vertices();
        for (name, a) in &src.attributes {
            if a.domain == Domain::Vertex && a.rows() == n {
                dst.attributes.insert(
                    name.clone(),
                    Attribute::new(Domain::Vertex, a.width, self.extend(&a.values, a.width)),
                );
            }
        }
    }
}

/// The unique edges of a triangle mesh and how its face sides use them (see
/// [`side_edges`]).
pub(crate) struct SideEdges {
    /// The edges `[min, max]`, sorted.
    pub edges: Vec<[u32; 2]>,
    /// How many face sides use each edge.
    pub uses: Vec<u32>,
    /// The edge of each side (side k of face f, from corner k to k+1, at `3f + k`;
    /// sides of inactive faces point at edge 0 and must not be read).
    pub side_edge: Vec<u32>,
    /// The edges whose smaller end is `v` are `first[v]..first[v + 1]` (#V + 1).
    pub first: Vec<u32>,
    /// The first two sides of each edge in side order (`u32::MAX` where there is
    /// only one).
    pub first_sides: Vec<[u32; 2]>,
}

/// The unique edges of the triangles (of the `active` ones, when given), their
/// uses, and the edge of each side: a [`SideEdges`].
///
/// A bucket sort by the smaller end, not a sort of every side: each face range (one
/// per thread) buckets its sides (larger end, side) by their smaller end; each vertex
/// then sorts its few entries (its edges, in order, each with its sides in order) and
/// each side finds its edge among those of its smaller end. Every pass writes
/// disjoint outputs, so the result does not depend on the thread count.
pub(crate) fn side_edges(m: &Mesh, active: Option<&[bool]>) -> SideEdges {
    use rayon::prelude::*;
    let nf = m.num_faces();
    let n = m.num_vertices();
    let side = |s: usize| -> Option<(u32, u32)> {
        if active.is_some_and(|a| !a[s / 3]) {
            return None;
        }
        let (f, k) = (s / 3, s % 3);
        let (a, b) = (m.faces[3 * f + k], m.faces[3 * f + (k + 1) % 3]);
        Some((a.min(b), a.max(b)))
    };
    // 1. (larger end, side) bucketed by smaller end.
    let parts = range_buckets(n, 3 * nf, |s| {
        side(s).map(|(a, b)| (a, u64::from(b) << 32 | s as u64))
    });
    // 2. Per vertex, its distinct larger ends in order (its edges), their uses and
    // first two sides.
    const CHUNK: usize = 4096;
    let per_chunk: Vec<VertexEdges> = (0..n.div_ceil(CHUNK))
        .into_par_iter()
        .map(|c| {
            let vs = c * CHUNK..((c + 1) * CHUNK).min(n);
            // At most one edge per entry: sized once.
            let most: usize = parts
                .iter()
                .map(|(start, _)| (start[vs.end] - start[vs.start]) as usize)
                .sum();
            let mut out = VertexEdges {
                counts: Vec::with_capacity(vs.len()),
                edges: Vec::with_capacity(most),
                uses: Vec::with_capacity(most),
                first_sides: Vec::with_capacity(most),
            };
            let mut ends: Vec<u64> = Vec::new();
            for v in vs {
                ends.clear();
                for (start, larger) in &parts {
                    ends.extend_from_slice(&larger[start[v] as usize..start[v + 1] as usize]);
                }
                ends.sort_unstable();
                let before = out.edges.len();
                for &x in &ends {
                    let (b, s) = ((x >> 32) as u32, x as u32);
                    if out.edges.len() > before && out.edges[out.edges.len() - 1][1] == b {
                        let u = out.uses.last_mut().expect("an edge was pushed");
                        if *u == 1 {
                            out.first_sides.last_mut().expect("pushed with it")[1] = s;
                        }
                        *u += 1;
                    } else {
                        out.edges.push([v as u32, b]);
                        out.uses.push(1);
                        out.first_sides.push([s, u32::MAX]);
                    }
                }
                out.counts.push((out.edges.len() - before) as u32);
            }
            out
        })
        .collect();
    drop(parts);
    let mut first = Vec::with_capacity(n + 1);
    first.push(0u32);
    for &k in per_chunk.iter().flat_map(|c| &c.counts) {
        first.push(first[first.len() - 1] + k);
    }
    let edges = concat(&per_chunk, |c| &c.edges);
    let uses = concat(&per_chunk, |c| &c.uses);
    let first_sides = concat(&per_chunk, |c| &c.first_sides);
    drop(per_chunk);
    // 3. Each side's edge, among those of its smaller end.
    let side_edge: Vec<u32> = (0..3 * nf)
        .into_par_iter()
        .with_min_len(1 << 14)
        .map(|s| match side(s) {
            None => 0,
            Some((a, b)) => {
                let lo = first[a as usize] as usize;
                let own = &edges[lo..first[a as usize + 1] as usize];
                (lo + own
                    .iter()
                    .position(|e| e[1] == b)
                    .expect("bucketed in step 2")) as u32
            }
        })
        .collect();
    SideEdges {
        edges,
        uses,
        side_edge,
        first,
        first_sides,
    }
}

/// Items `0..len` bucketed by key, in parallel: one CSR per contiguous range of items
/// (a range per thread), bucket `k` of a range holding `values[start[k]..start[k + 1]]`
/// in item order; `item(i)` is `(key < buckets, value)`, or `None` to leave `i` out.
/// Bucket `k` of the first range, then of the next, … lists its items in item order,
/// whatever the number of ranges.
pub(crate) fn range_buckets<T: Copy + Default + Send>(
    buckets: usize,
    len: usize,
    item: impl Fn(usize) -> Option<(u32, T)> + Sync,
) -> Vec<(Vec<u32>, Vec<T>)> {
    use rayon::prelude::*;
    let ranges = rayon::current_num_threads().clamp(1, len.max(1));
    let bound = |r: usize| r * len / ranges;
    (0..ranges)
        .into_par_iter()
        .map(|r| {
            let items = bound(r)..bound(r + 1);
            let mut start = vec![0u32; buckets + 1];
            for (k, _) in items.clone().filter_map(&item) {
                start[k as usize + 1] += 1;
            }
            for k in 0..buckets {
                start[k + 1] += start[k];
            }
            let mut next = start[..buckets].to_vec();
            let mut values = vec![T::default(); start[buckets] as usize];
            for (k, v) in items.filter_map(&item) {
                let at = &mut next[k as usize];
                values[*at as usize] = v;
                *at += 1;
            }
            (start, values)
        })
        .collect()
}

/// The parts `part(c)` of `chunks` back to back, copied in parallel.
pub(crate) fn concat<C: Sync, T: Copy + Default + Send + Sync>(
    chunks: &[C],
    part: impl Fn(&C) -> &Vec<T> + Sync,
) -> Vec<T> {
    use rayon::prelude::*;
    let mut out = vec![T::default(); chunks.iter().map(|c| part(c).len()).sum()];
    split_lengths(&mut out, chunks.iter().map(|c| part(c).len()))
        .into_par_iter()
        .zip(chunks)
        .for_each(|(o, c)| o.copy_from_slice(part(c)));
    out
}

/// Splits `v` into consecutive mutable slices of the given lengths (for parallel
/// writers of disjoint, counted ranges).
pub(crate) fn split_lengths<T>(
    mut v: &mut [T],
    lens: impl Iterator<Item = usize>,
) -> Vec<&mut [T]> {
    let mut out = Vec::new();
    for n in lens {
        let (a, b) = std::mem::take(&mut v).split_at_mut(n);
        out.push(a);
        v = b;
    }
    out
}

/// A chunk of vertices' edges in [`side_edges`].
struct VertexEdges {
    /// The edge count of each vertex.
    counts: Vec<u32>,
    /// The edges `[v, larger end]` in order.
    edges: Vec<[u32; 2]>,
    /// The sides using each.
    uses: Vec<u32>,
    /// The first two sides of each.
    first_sides: Vec<[u32; 2]>,
}

/// Fails when `n` vertices do not fit the index type or the output cap.
pub(crate) fn check_count(name: &'static str, what: &str, n: u64) -> Result<(), AlgoError> {
    if n > MAX_OUTPUT || n > u32::MAX as u64 {
        return Err(crate::invalid(
            name,
            format!("the result would have {n} {what}, more than {MAX_OUTPUT}"),
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The definition: every side's key sorted, equal keys one edge.
    fn reference(m: &Mesh, active: Option<&[bool]>) -> (Vec<[u32; 2]>, Vec<u32>, Vec<u32>) {
        let nf = m.num_faces();
        let mut keyed: Vec<([u32; 2], usize)> = (0..3 * nf)
            .filter(|s| active.is_none_or(|a| a[s / 3]))
            .map(|s| {
                let (a, b) = (m.faces[s], m.faces[3 * (s / 3) + (s % 3 + 1) % 3]);
                ([a.min(b), a.max(b)], s)
            })
            .collect();
        keyed.sort();
        let (mut edges, mut uses, mut side_edge) = (Vec::new(), Vec::new(), vec![0; 3 * nf]);
        for (key, s) in keyed {
            if edges.last() != Some(&key) {
                edges.push(key);
                uses.push(0);
            }
            *uses.last_mut().unwrap() += 1;
            side_edge[s] = (edges.len() - 1) as u32;
        }
        (edges, uses, side_edge)
    }

    #[test]
    fn side_edges_match_the_definition() {
        // A random soup-like mesh over 9000 vertices (more than two vertex chunks),
        // with repeated and reversed sides, every third face inactive in one run.
        let mut state = 12345u64;
        let mut next = |k: u64| {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((state >> 33) % k) as u32
        };
        let n = 9000;
        let mut m = Mesh::empty(3);
        m.vertices = vec![0.0; 3 * n];
        for _ in 0..20_000 {
            let a = next(n as u64);
            let b = (a + 1 + next(5)) % n as u32;
            let c = (b + 1 + next(5)) % n as u32;
            m.faces.extend([a, b, c]);
        }
        let active: Vec<bool> = (0..m.num_faces()).map(|f| f % 3 != 0).collect();
        for threads in [1, 2, 3] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            for mask in [None, Some(&active[..])] {
                let got = pool.install(|| side_edges(&m, mask));
                let (re, ru, rse) = reference(&m, mask);
                assert_eq!((&got.edges, &got.uses), (&re, &ru), "{threads} threads");
                let mut sides = vec![Vec::new(); re.len()];
                for s in 0..3 * m.num_faces() {
                    if mask.is_none_or(|a| a[s / 3]) {
                        assert_eq!(got.side_edge[s], rse[s], "side {s}, {threads} threads");
                        sides[rse[s] as usize].push(s as u32);
                    }
                }
                for (e, ss) in sides.iter().enumerate() {
                    let want = [ss[0], ss.get(1).copied().unwrap_or(u32::MAX)];
                    assert_eq!(got.first_sides[e], want, "edge {e}");
                    let v = re[e][0] as usize;
                    assert!((got.first[v]..got.first[v + 1]).contains(&(e as u32)));
                }
            }
        }
    }
}
