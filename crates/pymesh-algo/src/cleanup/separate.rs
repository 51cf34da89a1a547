//! `separate_mesh`: split a mesh into its connected components.

use pymesh_core::topology::{UnionFind, face_components, voxel_components};
use pymesh_core::{Domain, Mesh};

use super::extract;
use crate::carry::index_attribute;
use crate::{AlgoError, invalid};

/// How elements connect (PyMesh's `connectivity_type`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Connectivity {
    /// `face` for a surface mesh, `voxel` for a volume mesh.
    Auto,
    /// Elements sharing a vertex.
    Vertex,
    /// Faces sharing an edge.
    Face,
    /// Voxels sharing a face.
    Voxel,
}

/// One component: the mesh and its maps into the input.
#[derive(Debug, Clone)]
pub struct Component {
    /// The component, with attributes `ori_vertex_index` and `ori_elem_index`.
    pub mesh: Mesh,
    /// #V: input index of each vertex (increasing).
    pub ori_vertex_index: Vec<u32>,
    /// #elements: input index of each face (surface) or voxel (volume), increasing.
    pub ori_elem_index: Vec<u32>,
}

/// The elements components are made of: voxels when the mesh has any, else faces.
fn element_domain(mesh: &Mesh) -> Domain {
    if mesh.voxels.is_empty() {
        Domain::Face
    } else {
        Domain::Voxel
    }
}

/// Per-element component labels (numbered by first element) and their count, and
/// which elements they label (faces of a surface, voxels of a volume mesh).
///
/// # Errors
/// [`AlgoError::InvalidParameter`] for `Voxel` on a mesh without voxels or `Face`
/// on a volume mesh.
pub fn component_index(
    mesh: &Mesh,
    connectivity: Connectivity,
) -> Result<(Vec<u32>, usize, Domain), AlgoError> {
    let domain = element_domain(mesh);
    let c = match connectivity {
        Connectivity::Auto if domain == Domain::Voxel => Connectivity::Voxel,
        Connectivity::Auto => Connectivity::Face,
        other => other,
    };
    let (labels, n) = match (c, domain) {
        (Connectivity::Vertex, _) => {
            let (elements, k) = match domain {
                Domain::Voxel => (&mesh.voxels, mesh.vertex_per_voxel),
                _ => (&mesh.faces, mesh.vertex_per_face),
            };
            let mut uf = UnionFind::new(mesh.num_vertices());
            for el in elements.chunks_exact(k) {
                for w in el.windows(2) {
                    uf.union(w[0], w[1]);
                }
            }
            let mut map = vec![u32::MAX; mesh.num_vertices()];
            let mut n = 0u32;
            let labels = elements
                .chunks_exact(k)
                .map(|el| {
                    let r = uf.find(el[0]) as usize;
                    if map[r] == u32::MAX {
                        map[r] = n;
                        n += 1;
                    }
                    map[r]
                })
                .collect();
            (labels, n as usize)
        }
        (Connectivity::Face, Domain::Face) => face_components(mesh),
        (Connectivity::Voxel, Domain::Voxel) => voxel_components(mesh),
        (Connectivity::Face, _) => {
            return Err(invalid(
                "connectivity_type",
                "face connectivity is for surface meshes; this mesh has voxels (use voxel or vertex)",
            ));
        }
        _ => {
            return Err(invalid(
                "connectivity_type",
                "voxel connectivity needs voxels; this mesh has none (use face or vertex)",
            ));
        }
    };
    Ok((labels, n, domain))
}

/// Splits the mesh into connected components (PyMesh's `separate_mesh`), in the
/// order of their first element. Each component keeps the vertices its elements
/// use (in input order) and its elements (in input order); vertex and element
/// attributes follow their rows. A volume component's faces are the boundary of
/// its own voxels (so face attributes of a volume mesh are dropped).
///
/// # Errors
/// As [`component_index`].
pub fn separate_mesh(mesh: &Mesh, connectivity: Connectivity) -> Result<Vec<Component>, AlgoError> {
    let (labels, n, domain) = component_index(mesh, connectivity)?;
    let mut members: Vec<Vec<u32>> = vec![Vec::new(); n];
    for (e, &l) in labels.iter().enumerate() {
        members[l as usize].push(e as u32);
    }
    let mut scratch = vec![u32::MAX; mesh.num_vertices()];
    let mut out = Vec::with_capacity(n);
    for elems in members {
        let (mut m, used) = extract(mesh, domain, &elems, &mut scratch);
        m.attributes.insert(
            "ori_vertex_index".into(),
            index_attribute(Domain::Vertex, &used),
        );
        m.attributes
            .insert("ori_elem_index".into(), index_attribute(domain, &elems));
        out.push(Component {
            mesh: m,
            ori_vertex_index: used,
            ori_elem_index: elems,
        });
    }
    Ok(out)
}
