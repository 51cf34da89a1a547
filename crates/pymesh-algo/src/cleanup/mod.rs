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
pub mod nan;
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
pub use fix::{Detail, FixHooks, fix_mesh, fix_mesh_with};
pub use isolated::{remove_isolated_vertices, remove_isolated_vertices_raw, tet_boundary};
pub use merge::merge_meshes;
pub use nan::{RemoveNanInfo, remove_nan};
pub use obtuse::{ObtuseInfo, remove_obtuse_triangles, remove_obtuse_triangles_raw};
pub use separate::{Connectivity, separate_mesh};
pub use submesh::submesh;
pub use transform::{rigid_transform, scale_mesh};

use pymesh_core::Mesh;
use rayon::prelude::*;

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
    let remap = |e: &[u32]| -> Vec<u32> {
        e.par_iter()
            .with_min_len(1 << 14)
            .map(|&i| index_map[i as usize])
            .collect()
    };
    out.faces = remap(&mesh.faces);
    out.voxels = remap(&mesh.voxels);
    crate::carry::carry_all(mesh, &mut out, Some(kept), None, None);
    out
}

/// The elements `elems` of `mesh` (its voxels when `domain` is `Voxel`, else its
/// faces) with the vertices they use, in index order (returned beside the mesh).
/// Vertex and element attribute rows follow; a volume part's faces are the
/// boundary of its own voxels (face attributes are then dropped). `scratch` holds
/// `u32::MAX` for every vertex on entry and again on return, so many small parts
/// cost their own size, not #V each.
pub(crate) fn extract(
    mesh: &Mesh,
    domain: pymesh_core::Domain,
    elems: &[u32],
    scratch: &mut [u32],
) -> (Mesh, Vec<u32>) {
    use pymesh_core::{Domain, volume};
    let (all, k) = match domain {
        Domain::Voxel => (&mesh.voxels, mesh.vertex_per_voxel),
        _ => (&mesh.faces, mesh.vertex_per_face),
    };
    let element = |e: u32| &all[e as usize * k..(e as usize + 1) * k];
    let mut used: Vec<u32> = elems
        .iter()
        .flat_map(|&e| element(e).iter().copied())
        .collect();
    used.sort_unstable();
    used.dedup();
    for (j, &v) in used.iter().enumerate() {
        scratch[v as usize] = j as u32;
    }
    let mut m = like(mesh);
    m.vertices = pick_vertices(mesh, &used);
    let remapped: Vec<u32> = elems
        .iter()
        .flat_map(|&e| element(e).iter().map(|&v| scratch[v as usize]))
        .collect();
    for &v in &used {
        scratch[v as usize] = u32::MAX;
    }
    if domain == Domain::Voxel {
        m.voxels = remapped;
        m.faces = volume::boundary_faces(&m.voxels, m.vertex_per_voxel);
        m.vertex_per_face = if m.vertex_per_voxel == 4 { 3 } else { 4 };
        crate::carry::carry(mesh, &mut m, Domain::Vertex, &used);
        crate::carry::carry(mesh, &mut m, Domain::Voxel, elems);
    } else {
        m.faces = remapped;
        crate::carry::carry_all(mesh, &mut m, Some(&used), Some(elems), None);
    }
    (m, used)
}

/// The coordinates of vertices `kept` of `mesh`, in that order: #kept × dim.
pub(crate) fn pick_vertices(mesh: &Mesh, kept: &[u32]) -> Vec<f64> {
    fn pick<const D: usize>(vertices: &[f64], kept: &[u32]) -> Vec<f64> {
        // Rows of a constant width: copied inline, not by a memcpy call per vertex.
        let rows: &[[f64; D]] = vertices.as_chunks().0;
        kept.par_iter()
            .with_min_len(1 << 12)
            .map(|&v| rows[v as usize])
            .collect::<Vec<[f64; D]>>()
            .into_flattened()
    }
    match mesh.dim {
        2 => pick::<2>(&mesh.vertices, kept),
        3 => pick::<3>(&mesh.vertices, kept),
        d => kept
            .iter()
            .flat_map(|&v| {
                mesh.vertices[v as usize * d..(v as usize + 1) * d]
                    .iter()
                    .copied()
            })
            .collect(),
    }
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
