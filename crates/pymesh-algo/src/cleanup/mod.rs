//! PyMesh's local cleanup operations (anchor §8.2), one module each. Every
//! operation returns the new mesh and the info PyMesh returns (index maps named
//! as PyMesh names them), and carries the input's attributes to the output
//! wherever the operation defines where each element came from.

pub mod collapse;
pub mod degenerate;
pub mod duplicated_faces;
pub mod duplicated_vertices;
pub mod fix;
pub mod isolated;
pub mod merge;
pub mod obtuse;
pub mod separate;
pub mod submesh;
mod surface;
pub mod transform;

pub use collapse::{CollapseParams, collapse_short_edges};
pub use degenerate::{
    DegenerateInfo, remove_degenerated_triangles, remove_degenerated_triangles_raw,
};
pub use duplicated_faces::remove_duplicated_faces;
pub use duplicated_vertices::{remove_duplicated_vertices, remove_duplicated_vertices_raw};
pub use fix::{Detail, fix_mesh};
pub use isolated::{remove_isolated_vertices, remove_isolated_vertices_raw, tet_boundary};
pub use merge::merge_meshes;
pub use obtuse::{ObtuseInfo, remove_obtuse_triangles, remove_obtuse_triangles_raw};
pub use separate::{Connectivity, separate_mesh};
pub use submesh::submesh;
pub use transform::{rigid_transform, scale_mesh};

use pymesh_core::Mesh;

/// An empty mesh with the same dimension and element arities as `mesh`.
pub(crate) fn like(mesh: &Mesh) -> Mesh {
    Mesh {
        vertex_per_face: mesh.vertex_per_face,
        vertex_per_voxel: mesh.vertex_per_voxel,
        ..Mesh::empty(mesh.dim)
    }
}

/// `mesh` with its vertices renumbered: output vertex j is input vertex `kept[j]`,
/// every face and voxel index i becomes `index_map[i]`; vertex attribute rows
/// follow `kept`, face and voxel attributes are unchanged.
pub(crate) fn renumber_vertices(mesh: &Mesh, kept: &[u32], index_map: &[u32]) -> Mesh {
    let mut out = like(mesh);
    out.vertices = pick_vertices(mesh, kept);
    out.faces = mesh.faces.iter().map(|&i| index_map[i as usize]).collect();
    out.voxels = mesh.voxels.iter().map(|&i| index_map[i as usize]).collect();
    crate::carry::carry_all(mesh, &mut out, Some(kept), None, None);
    out
}

/// The coordinates of vertices `kept` of `mesh`, in that order: #kept × dim.
pub(crate) fn pick_vertices(mesh: &Mesh, kept: &[u32]) -> Vec<f64> {
    let d = mesh.dim;
    kept.iter()
        .flat_map(|&v| {
            mesh.vertices[v as usize * d..(v as usize + 1) * d]
                .iter()
                .copied()
        })
        .collect()
}

/// The mesh built from raw arrays (#V × dim vertices, #F × k faces), checked.
pub(crate) fn from_raw(
    dim: usize,
    vertices: &[f64],
    faces: &[u32],
    vertex_per_face: usize,
) -> Result<Mesh, crate::AlgoError> {
    let mesh = Mesh {
        vertices: vertices.to_vec(),
        faces: faces.to_vec(),
        vertex_per_face,
        ..Mesh::empty(dim)
    };
    mesh.validate()
        .map_err(|e| crate::AlgoError::InvalidMesh(e.to_string()))?;
    Ok(mesh)
}
