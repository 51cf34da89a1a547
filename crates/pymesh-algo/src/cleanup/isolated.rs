//! `remove_isolated_vertices`: drop the vertices no face or voxel uses; and
//! `tet_boundary`, the boundary surface of a volume mesh without its interior.

use pymesh_core::topology::referenced_vertices;
use pymesh_core::{Domain, Mesh, volume};

use super::{from_raw, like, renumber_vertices};
use crate::AlgoError;

/// What [`remove_isolated_vertices`] did.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct IsolatedInfo {
    /// #V_out: the input index of each output vertex (increasing).
    pub ori_vertex_index: Vec<u32>,
    /// #V_in − #V_out.
    pub num_vertex_removed: usize,
}

/// Removes every vertex used by no face and no voxel, keeping the others in
/// order; faces and voxels are renumbered. Vertex attributes follow their
/// vertices; face and voxel attributes are unchanged.
pub fn remove_isolated_vertices(mesh: &Mesh) -> (Mesh, IsolatedInfo) {
    let used = referenced_vertices(mesh);
    let mut new_index = vec![u32::MAX; used.len()];
    let mut ori = Vec::new();
    for (v, &u) in used.iter().enumerate() {
        if u {
            new_index[v] = ori.len() as u32;
            ori.push(v as u32);
        }
    }
    let out = renumber_vertices(mesh, &ori, &new_index);
    let info = IsolatedInfo {
        num_vertex_removed: used.len() - ori.len(),
        ori_vertex_index: ori,
    };
    (out, info)
}

/// [`remove_isolated_vertices`] on raw arrays: #V × dim vertices and #F × k faces.
/// Returns the vertices, the faces and the info.
///
/// # Errors
/// [`AlgoError::InvalidMesh`] when the arrays do not form a valid mesh.
pub fn remove_isolated_vertices_raw(
    dim: usize,
    vertices: &[f64],
    faces: &[u32],
    vertex_per_face: usize,
) -> Result<(Vec<f64>, Vec<u32>, IsolatedInfo), AlgoError> {
    let (m, info) = remove_isolated_vertices(&from_raw(dim, vertices, faces, vertex_per_face)?);
    Ok((m.vertices, m.faces, info))
}

/// PyMesh's `tet_boundary.py`: the boundary surface of the voxels (faces used by
/// one voxel, oriented outward for positive voxels), without the voxels and
/// without the interior vertices. Vertex attributes follow their vertices; voxel
/// and face attributes are dropped (the faces are new).
///
/// # Errors
/// [`AlgoError::Undefined`] when the mesh has no voxels.
pub fn tet_boundary(mesh: &Mesh) -> Result<(Mesh, IsolatedInfo), AlgoError> {
    if mesh.voxels.is_empty() {
        return Err(AlgoError::Undefined {
            name: "tet_boundary".into(),
            why: "the mesh has no voxels".into(),
        });
    }
    let mut surface = like(mesh);
    surface.vertices = mesh.vertices.clone();
    surface.faces = volume::boundary_faces(&mesh.voxels, mesh.vertex_per_voxel);
    surface.vertex_per_face = if mesh.vertex_per_voxel == 4 { 3 } else { 4 };
    for (name, a) in &mesh.attributes {
        if a.domain == Domain::Vertex {
            surface.attributes.insert(name.clone(), a.clone());
        }
    }
    Ok(remove_isolated_vertices(&surface))
}
