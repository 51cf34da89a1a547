//! `remove_duplicated_vertices`: merge vertices at the same position (tol = 0) or
//! within `tol` of each other, keeping the most important vertex of each group.

use std::collections::HashMap;

use pymesh_core::Mesh;
use rayon::prelude::*;

use super::{from_raw, like};
use crate::carry;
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
    // keep[v]: the vertex whose place v takes.
    let keep = if tol == 0.0 {
        exact_groups(mesh, importance)
    } else {
        grid_groups(mesh, tol, importance)
    };
    // Output order: by the smallest member of each group.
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
    let index_map: Vec<u32> = (0..nv).map(|v| out_index[keep[v] as usize]).collect();
    let d = mesh.dim;
    let mut out = like(mesh);
    out.vertices = kept
        .iter()
        .flat_map(|&v| {
            mesh.vertices[v as usize * d..(v as usize + 1) * d]
                .iter()
                .copied()
        })
        .collect();
    out.faces = mesh.faces.iter().map(|&i| index_map[i as usize]).collect();
    out.voxels = mesh.voxels.iter().map(|&i| index_map[i as usize]).collect();
    carry::carry_all(mesh, &mut out, Some(&kept), None, None);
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

/// Coordinates as bits, −0 folded onto +0, zero-padded to three.
fn key(mesh: &Mesh, v: usize) -> [u64; 3] {
    let d = mesh.dim;
    let mut k = [0u64; 3];
    for (slot, &x) in k.iter_mut().zip(&mesh.vertices[v * d..(v + 1) * d]) {
        *slot = (x + 0.0).to_bits();
    }
    k
}

/// Groups of bitwise-equal positions: sorted by (position, index) in parallel;
/// each run keeps its first vertex in visiting order.
fn exact_groups(mesh: &Mesh, importance: Option<&[f64]>) -> Vec<u32> {
    let nv = mesh.num_vertices();
    let mut sorted: Vec<([u64; 3], u32)> = (0..nv)
        .into_par_iter()
        .map(|v| (key(mesh, v), v as u32))
        .collect();
    sorted.par_sort_unstable();
    let mut keep = vec![0u32; nv];
    let mut start = 0;
    while start < sorted.len() {
        let mut end = start + 1;
        while end < sorted.len() && sorted[end].0 == sorted[start].0 {
            end += 1;
        }
        let run = &sorted[start..end];
        let mut best = run[0].1;
        for &(_, v) in &run[1..] {
            if before(importance, v, best) {
                best = v;
            }
        }
        for &(_, v) in run {
            keep[v as usize] = best;
        }
        start = end;
    }
    keep
}

/// Greedy clustering within `tol` over a hash grid (see [`remove_duplicated_vertices`]).
fn grid_groups(mesh: &Mesh, tol: f64, importance: Option<&[f64]>) -> Vec<u32> {
    let (nv, d) = (mesh.num_vertices(), mesh.dim);
    // Slightly larger cells, so that rounding in x / cell never puts two points
    // within tol more than one cell apart.
    let cell = tol * (1.0 + 1e-6);
    let cell_of = |v: usize| -> [i64; 3] {
        let mut c = [0i64; 3];
        for (slot, &x) in c.iter_mut().zip(&mesh.vertices[v * d..(v + 1) * d]) {
            // `as` saturates: far-out cells merge, which only adds candidates.
            *slot = (x / cell).floor() as i64;
        }
        c
    };
    let mut grid: HashMap<[i64; 3], Vec<u32>> = HashMap::new();
    for v in 0..nv {
        grid.entry(cell_of(v)).or_default().push(v as u32);
    }
    let mut visit: Vec<u32> = (0..nv as u32).collect();
    if let Some(imp) = importance {
        visit.sort_by(|&a, &b| imp[b as usize].total_cmp(&imp[a as usize]).then(a.cmp(&b)));
    }
    let p = |v: usize| &mesh.vertices[v * d..(v + 1) * d];
    let tol2 = tol * tol;
    let mut keep = vec![u32::MAX; nv];
    let offsets: &[i64] = if d == 2 { &[0] } else { &[-1, 0, 1] };
    for &v in &visit {
        if keep[v as usize] != u32::MAX {
            continue;
        }
        keep[v as usize] = v;
        let c = cell_of(v as usize);
        for dx in [-1i64, 0, 1] {
            for dy in [-1i64, 0, 1] {
                for &dz in offsets {
                    let n = [
                        c[0].saturating_add(dx),
                        c[1].saturating_add(dy),
                        c[2].saturating_add(dz),
                    ];
                    let Some(members) = grid.get(&n) else {
                        continue;
                    };
                    for &u in members {
                        if keep[u as usize] != u32::MAX {
                            continue;
                        }
                        let dist2: f64 = p(u as usize)
                            .iter()
                            .zip(p(v as usize))
                            .map(|(a, b)| (a - b) * (a - b))
                            .sum();
                        if dist2 <= tol2 {
                            keep[u as usize] = v;
                        }
                    }
                }
            }
        }
    }
    keep
}
