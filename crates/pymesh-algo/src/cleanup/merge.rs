//! `merge_meshes`: concatenate meshes, recording where each element came from.

use pymesh_core::{Attribute, Domain, Mesh};

use crate::carry::index_attribute;
use crate::{AlgoError, invalid};

/// Where each element of [`merge_meshes`]'s output came from: the index of its
/// input mesh (PyMesh's `vertex_sources`, `face_sources`, `voxel_sources`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct MergeInfo {
    /// #V_out.
    pub vertex_sources: Vec<u32>,
    /// #F_out.
    pub face_sources: Vec<u32>,
    /// #C_out.
    pub voxel_sources: Vec<u32>,
}

/// Concatenates the vertices, faces and voxels of `meshes` in order (indices
/// offset by the vertices before). The output also holds the attributes
/// `vertex_sources`, and `face_sources` / `voxel_sources` when it has faces /
/// voxels; an attribute present in every input with the same domain and width
/// is concatenated, others are dropped (their names are returned).
///
/// # Errors
/// [`AlgoError::InvalidParameter`] for no meshes, meshes of different dimension,
/// or faces (voxels) of different arities.
pub fn merge_meshes(meshes: &[&Mesh]) -> Result<(Mesh, MergeInfo, Vec<String>), AlgoError> {
    let Some(first) = meshes.first() else {
        return Err(invalid("input_meshes", "give at least one mesh"));
    };
    let dim = first.dim;
    let arity = |of: fn(&Mesh) -> Option<usize>, what: &str| -> Result<Option<usize>, AlgoError> {
        let mut k = None;
        for (i, m) in meshes.iter().enumerate() {
            if let Some(x) = of(m) {
                match k {
                    None => k = Some(x),
                    Some(y) if y != x => {
                        return Err(invalid(
                            "input_meshes",
                            format!("mesh {i} has {what} of {x} vertices, an earlier one of {y}"),
                        ));
                    }
                    _ => {}
                }
            }
        }
        Ok(k)
    };
    if let Some((i, m)) = meshes.iter().enumerate().find(|(_, m)| m.dim != dim) {
        return Err(invalid(
            "input_meshes",
            format!("mesh {i} is {}D, mesh 0 is {dim}D", m.dim),
        ));
    }
    let kf = arity(
        |m| (!m.faces.is_empty()).then_some(m.vertex_per_face),
        "faces",
    )?;
    let kc = arity(
        |m| (!m.voxels.is_empty()).then_some(m.vertex_per_voxel),
        "voxels",
    )?;
    let mut out = Mesh {
        vertex_per_face: kf.unwrap_or(first.vertex_per_face),
        vertex_per_voxel: kc.unwrap_or(first.vertex_per_voxel),
        ..Mesh::empty(dim)
    };
    let mut info = MergeInfo {
        vertex_sources: Vec::new(),
        face_sources: Vec::new(),
        voxel_sources: Vec::new(),
    };
    let total: usize = meshes.iter().map(|m| m.num_vertices()).sum();
    if total > u32::MAX as usize {
        return Err(invalid(
            "input_meshes",
            format!("{total} vertices in all, more than 2^32 - 1"),
        ));
    }
    for (i, m) in meshes.iter().enumerate() {
        let offset = out.num_vertices() as u32;
        out.vertices.extend_from_slice(&m.vertices);
        out.faces.extend(m.faces.iter().map(|&v| v + offset));
        out.voxels.extend(m.voxels.iter().map(|&v| v + offset));
        let i = i as u32;
        info.vertex_sources
            .extend(std::iter::repeat_n(i, m.num_vertices()));
        info.face_sources
            .extend(std::iter::repeat_n(i, m.num_faces()));
        info.voxel_sources
            .extend(std::iter::repeat_n(i, m.num_voxels()));
    }
    let mut dropped = Vec::new();
    let mut names: Vec<&String> = meshes.iter().flat_map(|m| m.attributes.keys()).collect();
    names.sort();
    names.dedup();
    for name in names {
        let a0 = first.attributes.get(name);
        let same = a0.is_some_and(|a0| {
            meshes.iter().all(|m| {
                m.attributes.get(name).is_some_and(|a| {
                    a.domain == a0.domain && a.width == a0.width && a.rows() == m.count(a.domain)
                })
            })
        });
        match (same, a0) {
            (true, Some(a0)) => {
                let values = meshes
                    .iter()
                    .flat_map(|m| m.attributes[name].values.iter().copied())
                    .collect();
                out.attributes
                    .insert(name.clone(), Attribute::new(a0.domain, a0.width, values));
            }
            _ => dropped.push(name.clone()),
        }
    }
    out.attributes.insert(
        "vertex_sources".into(),
        index_attribute(Domain::Vertex, &info.vertex_sources),
    );
    if !out.faces.is_empty() {
        out.attributes.insert(
            "face_sources".into(),
            index_attribute(Domain::Face, &info.face_sources),
        );
    }
    if !out.voxels.is_empty() {
        out.attributes.insert(
            "voxel_sources".into(),
            index_attribute(Domain::Voxel, &info.voxel_sources),
        );
    }
    Ok((out, info, dropped))
}
