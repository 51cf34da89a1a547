//! `submesh`: extract chosen elements, grown by rings of neighbours.

use pymesh_core::{Domain, Mesh};

use super::extract;
use crate::carry::index_attribute;
use crate::{AlgoError, invalid};

/// What [`submesh`] kept.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SubmeshInfo {
    /// Faces (surface) or voxels (volume mesh) the submesh is made of.
    pub domain: Domain,
    /// #elements: input index of each output element (increasing).
    pub ori_elem_index: Vec<u32>,
    /// #elements: 0 for a chosen element, r for one added by ring r.
    pub ring: Vec<u32>,
}

/// PyMesh's `submesh(mesh, element_indices, num_rings)`: the chosen faces (of a
/// surface) or voxels (of a volume mesh), plus `num_rings` rings: ring r holds the
/// elements sharing a vertex with rings < r that are not in them yet. Output
/// elements are in input order, with the vertices they use (in input order).
/// Attributes follow their rows; the output gets `ori_face_index` (or
/// `ori_voxel_index`) and `ring`. A volume submesh's faces are the boundary of its
/// voxels.
///
/// # Errors
/// [`AlgoError::InvalidParameter`] for an element index out of range.
pub fn submesh(
    mesh: &Mesh,
    element_indices: &[u32],
    num_rings: usize,
) -> Result<(Mesh, SubmeshInfo), AlgoError> {
    let volume = !mesh.voxels.is_empty();
    let (domain, all, k) = if volume {
        (Domain::Voxel, &mesh.voxels, mesh.vertex_per_voxel)
    } else {
        (Domain::Face, &mesh.faces, mesh.vertex_per_face)
    };
    let n = all.len() / k.max(1);
    if let Some(&bad) = element_indices.iter().find(|&&e| e as usize >= n) {
        return Err(invalid(
            "element_indices",
            format!("{} {bad} does not exist; the mesh has {n}", domain.name()),
        ));
    }
    let nv = mesh.num_vertices();
    let element = |e: usize| &all[e * k..(e + 1) * k];
    let mut ring = vec![u32::MAX; n];
    for &e in element_indices {
        ring[e as usize] = 0;
    }
    // Vertex → elements, to grow the rings.
    let (offsets, index) = if num_rings > 0 {
        let mut offsets = vec![0usize; nv + 1];
        for &v in all.iter() {
            offsets[v as usize + 1] += 1;
        }
        for i in 0..nv {
            offsets[i + 1] += offsets[i];
        }
        let mut fill = offsets.clone();
        let mut index = vec![0u32; all.len()];
        for e in 0..n {
            for &v in element(e) {
                index[fill[v as usize]] = e as u32;
                fill[v as usize] += 1;
            }
        }
        (offsets, index)
    } else {
        (Vec::new(), Vec::new())
    };
    let mut frontier: Vec<u32> = (0..n as u32).filter(|&e| ring[e as usize] == 0).collect();
    for r in 1..=num_rings as u32 {
        let mut next = Vec::new();
        for &e in &frontier {
            for &v in element(e as usize) {
                for &nb in &index[offsets[v as usize]..offsets[v as usize + 1]] {
                    if ring[nb as usize] == u32::MAX {
                        ring[nb as usize] = r;
                        next.push(nb);
                    }
                }
            }
        }
        if next.is_empty() {
            break;
        }
        frontier = next;
    }
    let kept: Vec<u32> = (0..n as u32)
        .filter(|&e| ring[e as usize] != u32::MAX)
        .collect();
    let mut scratch = vec![u32::MAX; nv];
    let (mut out, _) = extract(mesh, domain, &kept, &mut scratch);
    let rings: Vec<u32> = kept.iter().map(|&e| ring[e as usize]).collect();
    let ori_name = if volume {
        "ori_voxel_index"
    } else {
        "ori_face_index"
    };
    out.attributes
        .insert(ori_name.into(), index_attribute(domain, &kept));
    out.attributes
        .insert("ring".into(), index_attribute(domain, &rings));
    Ok((
        out,
        SubmeshInfo {
            domain,
            ori_elem_index: kept,
            ring: rings,
        },
    ))
}
