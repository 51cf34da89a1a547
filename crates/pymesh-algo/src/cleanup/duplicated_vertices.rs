//! `remove_duplicated_vertices`: merge vertices at the same position (tol = 0) or
//! within `tol` of each other, keeping the most important vertex of each group.

use std::collections::HashMap;

use pymesh_core::Mesh;
use pymesh_core::weld::{Corners, Key64, key64, weld_map};
use rayon::prelude::*;

use super::{from_raw, renumber_vertices};
use crate::{AlgoError, invalid};

/// What [`remove_duplicated_vertices`] did.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DuplicatedVertexInfo {
    /// #V_in: the output vertex each input vertex became.
    pub index_map: Vec<u32>,
    /// #V_in − #V_out.
    pub num_vertex_merged: usize,
}

/// Merges duplicated vertices and renumbers faces and voxels (which may become
/// degenerate: a face whose corners merged keeps its repeated indices, as PyMesh).
///
/// - `tol = 0`: vertices with bitwise-equal coordinates merge (−0 equals +0).
/// - `tol > 0`: greedy clustering over a hash grid of cell ≈ tol: vertices are
///   visited by decreasing `importance` (then increasing index); each vertex not
///   yet merged keeps its place and absorbs every unmerged vertex within
///   Euclidean distance `tol`. Afterwards no two output vertices are within `tol`
///   (two kept vertices that close would have been merged by the first visited).
///
/// Output vertices are ordered by the smallest input index of their group; each
/// takes the position (and vertex attribute rows) of its kept vertex. Face and
/// voxel attributes are unchanged.
///
/// # Errors
/// [`AlgoError::InvalidParameter`] for a negative or non-finite `tol`, or an
/// `importance` that is not one finite value per vertex.
pub fn remove_duplicated_vertices(
    mesh: &Mesh,
    tol: f64,
    importance: Option<&[f64]>,
) -> Result<(Mesh, DuplicatedVertexInfo), AlgoError> {
    if !(tol >= 0.0 && tol.is_finite()) {
        return Err(invalid(
            "tol",
            format!("must be finite and >= 0, got {tol}"),
        ));
    }
    let nv = mesh.num_vertices();
    if let Some(imp) = importance {
        if imp.len() != nv {
            return Err(invalid(
                "importance",
                format!("{} values for {nv} vertices", imp.len()),
            ));
        }
        if let Some(i) = imp.iter().position(|x| !x.is_finite()) {
            return Err(invalid("importance", format!("vertex {i} has {}", imp[i])));
        }
    }
    // index_map: the output vertex of each input vertex, numbered by the smallest
    // input index of each group; kept: the input vertex each output vertex copies.
    let (index_map, kept) = if tol == 0.0 {
        exact_groups(mesh, importance)
    } else {
        number_groups(&grid_groups(mesh, tol, importance))
    };
    let out = renumber_vertices(mesh, &kept, &index_map);
    let info = DuplicatedVertexInfo {
        num_vertex_merged: nv - kept.len(),
        index_map,
    };
    Ok((out, info))
}

/// [`remove_duplicated_vertices`] on raw arrays (#V × dim vertices, #F × k faces):
/// the vertices, the faces and the info.
///
/// # Errors
/// As [`remove_duplicated_vertices`]; [`AlgoError::InvalidMesh`] for arrays that
/// do not form a mesh.
pub fn remove_duplicated_vertices_raw(
    dim: usize,
    vertices: &[f64],
    faces: &[u32],
    vertex_per_face: usize,
    tol: f64,
    importance: Option<&[f64]>,
) -> Result<(Vec<f64>, Vec<u32>, DuplicatedVertexInfo), AlgoError> {
    let mesh = from_raw(dim, vertices, faces, vertex_per_face)?;
    let (m, info) = remove_duplicated_vertices(&mesh, tol, importance)?;
    Ok((m.vertices, m.faces, info))
}

/// Whether `a` is visited before `b`: higher importance first, then lower index.
fn before(importance: Option<&[f64]>, a: u32, b: u32) -> bool {
    match importance {
        Some(imp) => {
            let (x, y) = (imp[a as usize], imp[b as usize]);
            x > y || (x == y && a < b)
        }
        None => a < b,
    }
}

/// Bitwise-equal positions: the parallel exact weld (ids by first appearance, which
/// is the smallest index of each group), each group keeping its first vertex in
/// visiting order.
fn exact_groups(mesh: &Mesh, importance: Option<&[f64]>) -> (Vec<u32>, Vec<u32>) {
    // Keys are read from the vertices as the weld visits them (no #V × 24-byte copy),
    // and the weld makes no vertices: the kept input vertex is copied later, sign of
    // zero included.
    let positions = Positions {
        vertices: &mesh.vertices,
        dim: mesh.dim,
    };
    let (_, index_map) = weld_map(&positions, |_| ());
    let kept = match importance {
        // Ids are numbered by first appearance: the first of each id is its smallest
        // member, which is the one visited first.
        None => {
            let mut kept = Vec::new();
            for (v, &g) in index_map.iter().enumerate() {
                if g as usize == kept.len() {
                    kept.push(v as u32);
                }
            }
            kept
        }
        Some(_) => {
            let groups = index_map.iter().max().map_or(0, |&g| g as usize + 1);
            let mut kept = vec![u32::MAX; groups];
            for (v, &g) in index_map.iter().enumerate() {
                let best = &mut kept[g as usize];
                if *best == u32::MAX || before(importance, v as u32, *best) {
                    *best = v as u32;
                }
            }
            kept
        }
    };
    (index_map, kept)
}

/// The vertices of a mesh as weld corners (2D positions get z = 0).
struct Positions<'a> {
    vertices: &'a [f64],
    dim: usize,
}

impl Corners<Key64> for Positions<'_> {
    fn len(&self) -> usize {
        self.vertices.len() / self.dim
    }

    #[inline]
    fn key(&self, v: usize) -> Key64 {
        let p = &self.vertices[v * self.dim..(v + 1) * self.dim];
        key64([p[0], p[1], if self.dim == 3 { p[2] } else { 0.0 }])
    }
}

/// From `keep` (the vertex whose place each vertex takes) to the output numbering:
/// groups ordered by their smallest member.
fn number_groups(keep: &[u32]) -> (Vec<u32>, Vec<u32>) {
    let nv = keep.len();
    let mut first = vec![u32::MAX; nv];
    for (v, &k) in keep.iter().enumerate() {
        if first[k as usize] == u32::MAX {
            first[k as usize] = v as u32;
        }
    }
    let mut order: Vec<(u32, u32)> = (0..nv)
        .filter(|&v| keep[v] as usize == v)
        .map(|v| (first[v], v as u32))
        .collect();
    order.sort_unstable();
    let mut out_index = vec![0u32; nv];
    let kept: Vec<u32> = order.iter().map(|&(_, k)| k).collect();
    for (j, &k) in kept.iter().enumerate() {
        out_index[k as usize] = j as u32;
    }
    let index_map = (0..nv).map(|v| out_index[keep[v] as usize]).collect();
    (index_map, kept)
}

/// Greedy clustering within `tol` (see [`remove_duplicated_vertices`]); returns
/// `keep`, the vertex whose place each vertex takes.
///
/// Exact duplicates are welded first (the first visited member of a group is the
/// one that absorbs, and what it absorbs depends only on its position, so
/// clustering the distinct positions gives the same groups). The distinct
/// positions go into a hash grid of cells at least 2·tol wide; each position's
/// candidates are the cells its tol-box touches (with a margin for the rounding
/// of x / cell), found in parallel; the greedy pass then runs over the (few)
/// candidate pairs in visiting order.
fn grid_groups(mesh: &Mesh, tol: f64, importance: Option<&[f64]>) -> Vec<u32> {
    let (index_map, best) = exact_groups(mesh, importance);
    let n = best.len();
    let d = mesh.dim;
    let pos = |u: usize| -> [f64; 3] {
        let v = best[u] as usize;
        let p = &mesh.vertices[v * d..(v + 1) * d];
        [p[0], p[1], if d == 3 { p[2] } else { 0.0 }]
    };
    let m = mesh.vertices.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    // Cells of at least 2·tol, and large enough that x / cell keeps 2^-5 of a cell
    // in precision everywhere (|x| / cell <= 2^46).
    let cell = (2.0 * tol).max(m * 2f64.powi(-46)).max(f64::MIN_POSITIVE);
    let slop = cell / 16.0;
    let cell_of = |x: f64| (x / cell).floor() as i64;
    let mut sorted: Vec<([i64; 3], u32)> = (0..n)
        .into_par_iter()
        .map(|u| (pos(u).map(cell_of), u as u32))
        .collect();
    sorted.par_sort_unstable();
    let mut runs: HashMap<[i64; 3], (u32, u32)> = HashMap::with_capacity(n);
    let mut start = 0;
    while start < n {
        let mut end = start + 1;
        while end < n && sorted[end].0 == sorted[start].0 {
            end += 1;
        }
        runs.insert(sorted[start].0, (start as u32, end as u32));
        start = end;
    }
    let tol2 = tol * tol;
    // Candidate pairs (u, w): w within tol of u, both distinct positions.
    let near: Vec<Vec<u32>> = (0..n)
        .into_par_iter()
        .map(|u| {
            let p = pos(u);
            let lo = p.map(|x| cell_of(x - tol - slop));
            let hi = p.map(|x| cell_of(x + tol + slop));
            let mut out = Vec::new();
            for cx in lo[0]..=hi[0] {
                for cy in lo[1]..=hi[1] {
                    for cz in lo[2]..=hi[2] {
                        let Some(&(a, b)) = runs.get(&[cx, cy, cz]) else {
                            continue;
                        };
                        for &(_, w) in &sorted[a as usize..b as usize] {
                            if w as usize == u {
                                continue;
                            }
                            let q = pos(w as usize);
                            let d2: f64 = (0..3).map(|k| (p[k] - q[k]) * (p[k] - q[k])).sum();
                            if d2 <= tol2 {
                                out.push(w);
                            }
                        }
                    }
                }
            }
            out.sort_unstable();
            out
        })
        .collect();
    drop(runs);
    drop(sorted);
    // Greedy pass over the distinct positions in visiting order (by their best
    // member).
    let mut visit: Vec<u32> = (0..n as u32).collect();
    if let Some(imp) = importance {
        visit.par_sort_unstable_by(|&a, &b| {
            let (va, vb) = (best[a as usize], best[b as usize]);
            imp[vb as usize]
                .total_cmp(&imp[va as usize])
                .then(va.cmp(&vb))
        });
    }
    let mut owner = vec![u32::MAX; n];
    for &u in &visit {
        if owner[u as usize] != u32::MAX {
            continue;
        }
        owner[u as usize] = u;
        for &w in &near[u as usize] {
            if owner[w as usize] == u32::MAX {
                owner[w as usize] = u;
            }
        }
    }
    index_map
        .iter()
        .map(|&g| best[owner[g as usize] as usize])
        .collect()
}
