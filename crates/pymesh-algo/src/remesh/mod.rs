//! Remeshing: refinement by subdivision ([`subdivide()`]), by splitting long edges
//! ([`split_long_edges`]), and conversions between element kinds ([`quad_to_tri`],
//! [`hex_to_tet`], [`tet_to_hex`]), and isotropic remeshing to a target edge length
//! ([`remesh()`]).
//!
//! Every function returns the new mesh and, per output element, the input element
//! it came from (PyMesh's `ori_face_index` / `ori_voxel_index`), and carries the
//! input's attributes where the operation defines where they go.

pub mod elements;
pub mod isotropic;
pub mod split;
pub mod subdivide;

pub use elements::{hex_to_tet, quad_to_tri, tet_to_hex};
pub use isotropic::{RemeshInfo, RemeshParams, remesh};
pub use split::split_long_edges;
pub use subdivide::{SubdivisionMethod, subdivide};

use pymesh_core::{Attribute, Domain, Mesh};

use crate::AlgoError;

/// Largest number of vertices or elements an operation here will build.
pub const MAX_OUTPUT: u64 = 1 << 31;

/// Validates `mesh`, mapping a failure to [`AlgoError::InvalidMesh`].
pub(crate) fn check(mesh: &Mesh) -> Result<(), AlgoError> {
    mesh.validate()
        .map_err(|e| AlgoError::InvalidMesh(e.to_string()))
}

/// `mesh` without voxels, without voxel attributes and without face attributes:
/// the start of an operation that rebuilds the faces.
pub(crate) fn surface_part(mesh: &Mesh) -> Mesh {
    let mut out = Mesh {
        dim: mesh.dim,
        vertices: mesh.vertices.clone(),
        faces: mesh.faces.clone(),
        vertex_per_face: mesh.vertex_per_face,
        ..Mesh::empty(mesh.dim)
    };
    for (name, a) in &mesh.attributes {
        if a.domain == Domain::Vertex {
            out.attributes.insert(name.clone(), a.clone());
        }
    }
    out
}

/// New rows, each the unweighted mean of a few existing rows (flat CSR lists).
#[derive(Debug, Default)]
pub(crate) struct Means {
    offsets: Vec<usize>,
    rows: Vec<u32>,
}

impl Means {
    pub(crate) fn new() -> Self {
        Means {
            offsets: vec![0],
            rows: Vec::new(),
        }
    }

    /// Adds one new row: the mean of `rows`.
    pub(crate) fn push(&mut self, rows: &[u32]) {
        self.rows.extend_from_slice(rows);
        self.offsets.push(self.rows.len());
    }

    /// Number of new rows.
    pub(crate) fn len(&self) -> usize {
        self.offsets.len() - 1
    }

    /// `values` (rows of `width`) followed by the new rows. The mean is a sum in
    /// list order divided by the count, the same for coordinates and attributes.
    pub(crate) fn extend(&self, values: &[f64], width: usize) -> Vec<f64> {
        let mut out = Vec::with_capacity(values.len() + self.len() * width);
        out.extend_from_slice(values);
        for r in 0..self.len() {
            let rows = &self.rows[self.offsets[r]..self.offsets[r + 1]];
            for c in 0..width {
                let mut s = 0.0;
                for &i in rows {
                    s += values[i as usize * width + c];
                }
                out.push(s / rows.len() as f64);
            }
        }
        out
    }

    /// Vertex attributes of `src` extended by the new rows, into `dst`.
    pub(crate) fn carry_vertices(&self, src: &Mesh, dst: &mut Mesh) {
        let n = src.num_vertices();
        for (name, a) in &src.attributes {
            if a.domain == Domain::Vertex && a.rows() == n {
                dst.attributes.insert(
                    name.clone(),
                    Attribute::new(Domain::Vertex, a.width, self.extend(&a.values, a.width)),
                );
            }
        }
    }
}

/// The unique edges `[min, max]` of the triangles (of the `active` ones, when
/// given), sorted; how many face sides use each; and the edge of each side (side k
/// of face f, from corner k to k+1, at `3f + k`; sides of inactive faces point at
/// edge 0 and must not be read). One parallel sort of the side keys: the result
/// does not depend on the thread count.
pub(crate) fn side_edges(m: &Mesh, active: Option<&[bool]>) -> (Vec<[u32; 2]>, Vec<u32>, Vec<u32>) {
    use rayon::prelude::*;
    let nf = m.num_faces();
    let mut keyed: Vec<(u64, u32)> = (0..3 * nf)
        .into_par_iter()
        .filter(|s| active.is_none_or(|a| a[s / 3]))
        .map(|s| {
            let (f, k) = (s / 3, s % 3);
            let (a, b) = (m.faces[3 * f + k], m.faces[3 * f + (k + 1) % 3]);
            ((u64::from(a.min(b)) << 32) | u64::from(a.max(b)), s as u32)
        })
        .collect();
    keyed.par_sort_unstable();
    let mut edges: Vec<[u32; 2]> = Vec::new();
    let mut uses: Vec<u32> = Vec::new();
    let mut side_edge = vec![0u32; 3 * nf];
    let mut last = u64::MAX;
    for &(key, s) in &keyed {
        if key != last {
            edges.push([(key >> 32) as u32, key as u32]);
            uses.push(0);
            last = key;
        }
        *uses.last_mut().expect("pushed above") += 1;
        side_edge[s as usize] = (edges.len() - 1) as u32;
    }
    (edges, uses, side_edge)
}

/// Fails when `n` vertices do not fit the index type or the output cap.
pub(crate) fn check_count(name: &'static str, what: &str, n: u64) -> Result<(), AlgoError> {
    if n > MAX_OUTPUT || n > u32::MAX as u64 {
        return Err(crate::invalid(
            name,
            format!("the result would have {n} {what}, more than {MAX_OUTPUT}"),
        ));
    }
    Ok(())
}
