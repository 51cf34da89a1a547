//! `remove_obtuse_triangles` (PyMesh's `ObtuseTriangleRemoval`, anchor §8.2):
//! split the triangles with an angle above a limit at the foot of the altitude
//! from the obtuse corner.
//!
//! Each iteration visits the corners of the faces alive at its start, largest
//! angle first (ties by face, then corner). A corner v above the limit whose
//! face and whose opposite edge uw's faces were all left alone so far in this
//! iteration gets its orthogonal projection p = u + t·(w − u) onto uw as a new
//! vertex (strictly inside the edge, since the angle is obtuse; attributes
//! interpolated with t), and every face on uw is split in two at p, each half
//! in its face's orientation and with its source face. Iterations stop when one
//! splits nothing or the limit is reached.
//!
//! The obtuse face's halves are right triangles at p, so with enough
//! iterations the splitting only goes on where the neighbours' halves are
//! obtuse at p. Exactly degenerate triangles (straight angle) are not split
//! (projecting the middle vertex would duplicate it): that is
//! `remove_degenerated_triangles`' work; they are counted as left.
//!
//! Splitting at a point of an edge keeps the area (up to the rounding of p) and
//! keeps a closed manifold one.

use pymesh_core::Mesh;

use super::from_raw;
use super::surface::{P3, Surface, cross, dot, mesh_points, passes_through, sub};
use crate::{AlgoError, invalid};
use rayon::prelude::*;

/// What [`remove_obtuse_triangles`] did.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ObtuseInfo {
    /// Faces split (each split face becomes two).
    pub num_triangle_split: usize,
    /// #F_out: the input face each output face lies in.
    pub ori_face_indices: Vec<u32>,
    /// Faces with an angle above the limit in the output (degenerate ones included).
    pub num_obtuse_left: usize,
    /// Iterations that split something.
    pub num_iterations: usize,
}

/// The angle (radians) at corner `i` of triangle `p`.
fn angle(p: [P3; 3], i: usize) -> f64 {
    let u = sub(p[(i + 1) % 3], p[i]);
    let w = sub(p[(i + 2) % 3], p[i]);
    let c = cross(u, w);
    dot(c, c).sqrt().atan2(dot(u, w))
}

fn too_wide(s: &Surface, f: usize, max: f64) -> bool {
    let p = s.points(s.faces[f]);
    (0..3).any(|i| angle(p, i) > max)
}

/// One iteration; returns the faces split.
fn split_pass(s: &mut Surface, max: f64) -> usize {
    let first_new = s.faces.len() as u32;
    let mut corners: Vec<(f64, u32, usize)> = Vec::new();
    for f in 0..s.faces.len() {
        if !s.alive[f] {
            continue;
        }
        let p = s.points(s.faces[f]);
        if s.degenerate(p) {
            continue;
        }
        for i in 0..3 {
            let a = angle(p, i);
            if a > max {
                corners.push((a, f as u32, i));
            }
        }
    }
    corners.sort_by(|x, y| y.0.total_cmp(&x.0).then(x.1.cmp(&y.1)).then(x.2.cmp(&y.2)));
    let mut split = 0;
    for (_, f, i) in corners {
        // A face split in this iteration is dead; its halves are new.
        if !s.alive[f as usize] {
            continue;
        }
        let face = s.faces[f as usize];
        let (v, u, w) = (face[i], face[(i + 1) % 3], face[(i + 2) % 3]);
        let mut on_edge = s.edge_faces(u, w);
        if on_edge.iter().any(|&g| g >= first_new) {
            continue;
        }
        on_edge.sort_unstable();
        let (pu, pv, pw) = (s.pos[u as usize], s.pos[v as usize], s.pos[w as usize]);
        let e = sub(pw, pu);
        let t = dot(sub(pv, pu), e) / dot(e, e);
        if !(t > 0.0 && t < 1.0) {
            continue;
        }
        let p = [pu[0] + t * e[0], pu[1] + t * e[1], pu[2] + t * e[2]];
        if p == pu || p == pw {
            continue; // too close to an end to be a vertex of its own
        }
        let c = s.add_vertex(p, u, w, t);
        for g in on_edge {
            s.split_face(g, u, w, c);
            split += 1;
        }
    }
    split
}

/// Splits the triangles with an angle above `max_angle_degrees` (see the module
/// doc; PyMesh's defaults are 120° and 5 iterations), 2D or 3D. Returns the mesh
/// (vertex attributes interpolated on the new vertices, face attributes copied
/// from each face's source face; split halves come after the untouched faces)
/// and the info.
///
/// # Errors
/// [`AlgoError::InvalidParameter`] unless 90 < `max_angle_degrees` < 180;
/// [`AlgoError::InvalidMesh`] for quads.
pub fn remove_obtuse_triangles(
    mesh: &Mesh,
    max_angle_degrees: f64,
    max_iterations: usize,
) -> Result<(Mesh, ObtuseInfo), AlgoError> {
    if mesh.vertex_per_face != 3 && !mesh.faces.is_empty() {
        return Err(AlgoError::InvalidMesh(
            "remove_obtuse_triangles needs triangles (use quad-to-tri first)".into(),
        ));
    }
    if !(max_angle_degrees > 90.0 && max_angle_degrees < 180.0) {
        return Err(invalid(
            "max_angle",
            format!("must be in (90, 180) degrees, got {max_angle_degrees}"),
        ));
    }
    let max = max_angle_degrees.to_radians();
    // Most meshes have no corner above the limit: one parallel scan says so.
    if passes_through(mesh) {
        let fine = (0..mesh.num_faces()).into_par_iter().all(|f| {
            let t = &mesh.faces[3 * f..3 * f + 3];
            let p = mesh_points(mesh, f);
            t[0] != t[1] && t[1] != t[2] && t[0] != t[2] && (0..3).all(|i| angle(p, i) <= max)
        });
        if fine {
            return Ok((
                mesh.clone(),
                ObtuseInfo {
                    num_triangle_split: 0,
                    ori_face_indices: (0..mesh.num_faces() as u32).collect(),
                    num_obtuse_left: 0,
                    num_iterations: 0,
                },
            ));
        }
    }
    let (mut s, _) = Surface::new(mesh);
    let (mut used, mut split) = (0, 0);
    for _ in 0..max_iterations {
        let n = split_pass(&mut s, max);
        if n == 0 {
            break;
        }
        used += 1;
        split += n;
    }
    let left = (0..s.faces.len())
        .filter(|&f| s.alive[f] && too_wide(&s, f, max))
        .count();
    let (out, ori_face_indices) = s.to_mesh(mesh);
    Ok((
        out,
        ObtuseInfo {
            num_triangle_split: split,
            ori_face_indices,
            num_obtuse_left: left,
            num_iterations: used,
        },
    ))
}

/// [`remove_obtuse_triangles`] on raw arrays: #V × dim vertices and #F × 3
/// faces. Returns the vertices, the faces and the info.
///
/// # Errors
/// As [`remove_obtuse_triangles`], and [`AlgoError::InvalidMesh`] when the
/// arrays do not form a valid triangle mesh.
pub fn remove_obtuse_triangles_raw(
    dim: usize,
    vertices: &[f64],
    faces: &[u32],
    max_angle_degrees: f64,
    max_iterations: usize,
) -> Result<(Vec<f64>, Vec<u32>, ObtuseInfo), AlgoError> {
    let mesh = from_raw(dim, vertices, faces, 3)?;
    let (m, info) = remove_obtuse_triangles(&mesh, max_angle_degrees, max_iterations)?;
    Ok((m.vertices, m.faces, info))
}
