//! `remove_degenerated_triangles` (PyMesh's `DegeneratedTriangleRemoval`,
//! anchor §8.2): get rid of the exactly degenerate triangles by changing the
//! connectivity only. No vertex is added and no position changes.
//!
//! Faces with a repeated vertex index are dropped first. Then each iteration
//! 1. merges the two ends of every edge whose end positions are equal (`==` on
//!    each coordinate, so −0 equals +0: an exactly zero-length edge); the faces
//!    with both ends vanish, the others are renumbered (the lower index stays);
//! 2. for every triangle whose corners are exactly collinear (exact predicates),
//!    finds the corner c strictly inside the opposite edge ab (decided exactly,
//!    by comparing coordinates along an axis where a and b differ), splits every
//!    other face on ab at c, in its own orientation (face (a, b, d) becomes
//!    (a, c, d) and (c, b, d)), and removes the triangle. On a boundary edge the
//!    triangle is just removed. A face on ab whose third vertex is c is the
//!    same degenerate triangle again and is removed too.
//!
//! Iterations repeat while one changed something and the limit allows. The
//! split halves of a face keep its source face. Splitting keeps the area (the
//! halves tile the face) and the orientation, and where each short edge of the
//! removed triangle had one other face, a closed manifold stays one (the
//! removed triangle's edges ac and cb now lie against the split halves).
//!
//! The new edges run from c to the third vertices d of the split faces; where
//! an edge cd existed already, that edge gets more than two faces (flipping
//! edge ab, PyMesh's way of doing the same, has the same limit).

use pymesh_core::Mesh;

use super::from_raw;
use super::surface::{P3, Surface, mesh_points, passes_through};
use crate::AlgoError;
use rayon::prelude::*;

/// What [`remove_degenerated_triangles`] did.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DegenerateInfo {
    /// #F_out: the input face each output face lies in (PyMesh's name).
    pub ori_face_indices: Vec<u32>,
    /// Iterations that changed something.
    pub num_iterations: usize,
    /// Exactly degenerate triangles in the output (0 unless the iterations ran out).
    pub num_degenerate_left: usize,
    /// Input faces with a repeated vertex index, dropped.
    pub num_repeated_index_faces: usize,
    /// Zero-length edges merged.
    pub num_vertex_merged: usize,
    /// Faces split at the middle vertex of a degenerate neighbour.
    pub num_face_split: usize,
}

/// The corner of an exactly collinear triangle with three distinct points that
/// lies strictly between the other two.
fn middle(p: [P3; 3]) -> usize {
    // Along any axis where two of the points differ the line is not orthogonal
    // to the axis, so the three coordinates are distinct and ordered as the
    // points are along the line.
    let k = (0..3)
        .find(|&k| p[0][k] != p[1][k] || p[0][k] != p[2][k])
        .expect("the points are distinct");
    (0..3)
        .find(|&i| {
            let (x, y, z) = (p[i][k], p[(i + 1) % 3][k], p[(i + 2) % 3][k]);
            (y < x && x < z) || (z < x && x < y)
        })
        .expect("one of three distinct collinear points is between the others")
}

fn find(rep: &mut [u32], mut x: u32) -> u32 {
    while rep[x as usize] != x {
        let up = rep[rep[x as usize] as usize];
        rep[x as usize] = up;
        x = up;
    }
    x
}

/// Step 1: merges the ends of every zero-length edge; returns how many merges.
fn merge_zero_edges(s: &mut Surface) -> usize {
    let mut edges: Vec<(u32, u32)> = Vec::new();
    for (i, f) in s.faces.iter().enumerate() {
        if !s.alive[i] {
            continue;
        }
        for j in 0..3 {
            let (a, b) = (f[j], f[(j + 1) % 3]);
            if s.pos[a as usize] == s.pos[b as usize] {
                edges.push((a.min(b), a.max(b)));
            }
        }
    }
    edges.sort_unstable();
    edges.dedup();
    let mut rep: Vec<u32> = (0..s.pos.len() as u32).collect();
    let mut merged = 0;
    for (a, b) in edges {
        let (ra, rb) = (find(&mut rep, a), find(&mut rep, b));
        if ra == rb {
            continue;
        }
        let (keep, gone) = (ra.min(rb), ra.max(rb));
        rep[gone as usize] = keep;
        s.merge_into(gone, keep);
        merged += 1;
    }
    merged
}

/// Step 2: removes the degenerate triangles alive at its start, splitting their
/// neighbours across the long edge. Returns (faces split, triangles removed).
fn split_degenerate(s: &mut Surface) -> (usize, usize) {
    let candidates: Vec<u32> = (0..s.faces.len() as u32)
        .filter(|&f| s.alive[f as usize] && s.degenerate(s.points(s.faces[f as usize])))
        .collect();
    let (mut split, mut removed) = (0, 0);
    for f in candidates {
        // A candidate split as an earlier one's neighbour left two degenerate
        // halves; they wait for the next iteration.
        if !s.alive[f as usize] {
            continue;
        }
        let face = s.faces[f as usize];
        let p = s.points(face);
        if p[0] == p[1] || p[1] == p[2] || p[0] == p[2] {
            continue; // a zero-length edge: the next merge step's
        }
        let m = middle(p);
        let (c, a, b) = (face[m], face[(m + 1) % 3], face[(m + 2) % 3]);
        s.kill_face(f);
        removed += 1;
        let mut across = s.edge_faces(a, b);
        across.sort_unstable();
        for g in across {
            if s.faces[g as usize].contains(&c) {
                s.kill_face(g);
                removed += 1;
            } else {
                s.split_face(g, a, b, c);
                split += 1;
            }
        }
    }
    (split, removed)
}

/// Removes the exactly degenerate triangles (see the module doc) of a triangle
/// mesh, 2D or 3D, in at most `num_iterations` iterations (PyMesh's default is
/// 5). Returns the mesh without isolated vertices (vertex attributes follow the
/// vertices, face attributes are copied from each face's source face) and the
/// info. An untouched face keeps its place in the order; split halves come after.
///
/// # Errors
/// [`AlgoError::InvalidMesh`] for quads.
pub fn remove_degenerated_triangles(
    mesh: &Mesh,
    num_iterations: usize,
) -> Result<(Mesh, DegenerateInfo), AlgoError> {
    if mesh.vertex_per_face != 3 && !mesh.faces.is_empty() {
        return Err(AlgoError::InvalidMesh(
            "remove_degenerated_triangles needs triangles (use quad-to-tri first)".into(),
        ));
    }
    // Most meshes have nothing to remove: one parallel exact scan says so.
    if passes_through(mesh) {
        let clean = (0..mesh.num_faces()).into_par_iter().all(|f| {
            let t = &mesh.faces[3 * f..3 * f + 3];
            t[0] != t[1] && t[1] != t[2] && t[0] != t[2] && !exactly_degenerate(mesh, f)
        });
        if clean {
            return Ok((
                mesh.clone(),
                DegenerateInfo {
                    ori_face_indices: (0..mesh.num_faces() as u32).collect(),
                    num_iterations: 0,
                    num_degenerate_left: 0,
                    num_repeated_index_faces: 0,
                    num_vertex_merged: 0,
                    num_face_split: 0,
                },
            ));
        }
    }
    let (mut s, dropped) = Surface::new(mesh);
    let (mut used, mut merged, mut split) = (0, 0, 0);
    for _ in 0..num_iterations {
        let m = merge_zero_edges(&mut s);
        let (k, removed) = split_degenerate(&mut s);
        if m + removed == 0 {
            break;
        }
        used += 1;
        merged += m;
        split += k;
    }
    let left = (0..s.faces.len())
        .filter(|&f| s.alive[f] && s.degenerate(s.points(s.faces[f])))
        .count();
    let (out, ori_face_indices) = s.to_mesh(mesh);
    Ok((
        out,
        DegenerateInfo {
            ori_face_indices,
            num_iterations: used,
            num_degenerate_left: left,
            num_repeated_index_faces: dropped,
            num_vertex_merged: merged,
            num_face_split: split,
        },
    ))
}

/// Whether face `f`'s corners are exactly collinear (as [`Surface::degenerate`]).
fn exactly_degenerate(mesh: &Mesh, f: usize) -> bool {
    let p = mesh_points(mesh, f);
    if mesh.dim == 2 {
        pymesh_core::predicates::orient2d(
            [p[0][0], p[0][1]],
            [p[1][0], p[1][1]],
            [p[2][0], p[2][1]],
        ) == 0
    } else {
        pymesh_core::predicates::collinear3d(p[0], p[1], p[2])
    }
}

/// [`remove_degenerated_triangles`] on raw arrays: #V × dim vertices and #F × 3
/// faces. Returns the vertices, the faces and the info.
///
/// # Errors
/// [`AlgoError::InvalidMesh`] when the arrays do not form a valid triangle mesh.
pub fn remove_degenerated_triangles_raw(
    dim: usize,
    vertices: &[f64],
    faces: &[u32],
    num_iterations: usize,
) -> Result<(Vec<f64>, Vec<u32>, DegenerateInfo), AlgoError> {
    let mesh = from_raw(dim, vertices, faces, 3)?;
    let (m, info) = remove_degenerated_triangles(&mesh, num_iterations)?;
    Ok((m.vertices, m.faces, info))
}
