//! PyMesh's `mesh_to_wire.py`: the edge graph of a mesh (`mesh_to_graph`) or its dual
//! (`mesh_to_dual_graph`: element centroids joined across shared sides).
//!
//! Primal: the mesh's vertices and each distinct edge of its faces (of its voxels for a
//! volume mesh), sorted by (min, max) endpoint. Dual: one vertex per face (voxel) at its
//! centroid, one edge per pair of faces sharing an edge (voxels sharing a face), sorted.

use std::collections::BTreeSet;

use pymesh_core::Mesh;

use crate::WireError;
use crate::network::Network;

/// Local sides (vertex pairs) of a face or voxel.
fn element_edges(per: usize, voxel: bool) -> Vec<[usize; 2]> {
    match (voxel, per) {
        (false, k) => (0..k).map(|i| [i, (i + 1) % k]).collect(),
        (true, 4) => vec![[0, 1], [0, 2], [0, 3], [1, 2], [1, 3], [2, 3]],
        (true, _) => vec![
            [0, 1],
            [1, 2],
            [2, 3],
            [3, 0],
            [4, 5],
            [5, 6],
            [6, 7],
            [7, 4],
            [0, 4],
            [1, 5],
            [2, 6],
            [3, 7],
        ],
    }
}

/// Local facets (vertex sets) of a voxel, for dual adjacency.
fn voxel_facets(per: usize) -> Vec<Vec<usize>> {
    if per == 4 {
        vec![vec![1, 2, 3], vec![0, 2, 3], vec![0, 1, 3], vec![0, 1, 2]]
    } else {
        vec![
            vec![0, 1, 2, 3],
            vec![4, 5, 6, 7],
            vec![0, 1, 5, 4],
            vec![1, 2, 6, 5],
            vec![2, 3, 7, 6],
            vec![3, 0, 4, 7],
        ]
    }
}

/// The elements a graph is made of: voxels if any, else faces.
fn elements(m: &Mesh) -> (&[u32], usize, bool) {
    if !m.voxels.is_empty() {
        (&m.voxels, m.vertex_per_voxel, true)
    } else {
        (&m.faces, m.vertex_per_face, false)
    }
}

/// `mesh_to_graph`: the mesh's vertices and element edges.
///
/// # Errors
/// [`WireError::Invalid`] for a mesh without faces or voxels.
pub fn mesh_to_graph(m: &Mesh) -> Result<Network, WireError> {
    let (el, per, voxel) = elements(m);
    if el.is_empty() {
        return Err(WireError::Invalid("the mesh has no faces or voxels".into()));
    }
    let mut set = BTreeSet::new();
    let local = element_edges(per, voxel);
    for e in el.chunks_exact(per) {
        for [a, b] in &local {
            let (x, y) = (e[*a], e[*b]);
            if x != y {
                set.insert((x.min(y), x.max(y)));
            }
        }
    }
    let edges = set.into_iter().flat_map(|(a, b)| [a, b]).collect();
    Network::new(m.dim, m.vertices.clone(), edges)
}

/// `mesh_to_dual_graph`: element centroids, joined across shared sides.
///
/// # Errors
/// [`WireError::Invalid`] for a mesh without faces or voxels.
pub fn mesh_to_dual_graph(m: &Mesh) -> Result<Network, WireError> {
    let (el, per, voxel) = elements(m);
    if el.is_empty() {
        return Err(WireError::Invalid("the mesh has no faces or voxels".into()));
    }
    let d = m.dim;
    let mut vertices = Vec::with_capacity(el.len() / per * d);
    for e in el.chunks_exact(per) {
        for a in 0..d {
            let s: f64 = e.iter().map(|&i| m.vertices[i as usize * d + a]).sum();
            vertices.push(s / per as f64);
        }
    }
    // Side key → elements using it.
    let mut sides: Vec<(Vec<u32>, u32)> = Vec::new();
    for (ei, e) in el.chunks_exact(per).enumerate() {
        let keys: Vec<Vec<usize>> = if voxel {
            voxel_facets(per)
        } else {
            element_edges(per, false)
                .iter()
                .map(|s| s.to_vec())
                .collect()
        };
        for k in keys {
            let mut key: Vec<u32> = k.iter().map(|&i| e[i]).collect();
            key.sort_unstable();
            sides.push((key, ei as u32));
        }
    }
    sides.sort();
    let mut set = BTreeSet::new();
    let mut i = 0;
    while i < sides.len() {
        let mut j = i + 1;
        while j < sides.len() && sides[j].0 == sides[i].0 {
            j += 1;
        }
        for a in i..j {
            for b in a + 1..j {
                let (x, y) = (sides[a].1, sides[b].1);
                if x != y {
                    set.insert((x.min(y), x.max(y)));
                }
            }
        }
        i = j;
    }
    let edges = set.into_iter().flat_map(|(a, b)| [a, b]).collect();
    Network::new(d, vertices, edges)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tetrahedron_surface() {
        let mut m = Mesh::empty(3);
        m.vertices = vec![0., 0., 0., 1., 0., 0., 0., 1., 0., 0., 0., 1.];
        m.faces = vec![0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3];
        let g = mesh_to_graph(&m).unwrap();
        assert_eq!((g.num_vertices(), g.num_edges()), (4, 6));
        let d = mesh_to_dual_graph(&m).unwrap();
        assert_eq!((d.num_vertices(), d.num_edges()), (4, 6));
    }
}
