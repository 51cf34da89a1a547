//! The [`Mesh`]: PyMesh's plain-array mesh.

use std::collections::BTreeMap;

use crate::attribute::{Attribute, Domain};
use crate::error::MeshError;

/// A 2D or 3D mesh of vertices, faces (triangles or quads) and voxels (tets or hexes).
///
/// Shapes (libigl style, all flat and row-major):
/// - `vertices`: #V × `dim`
/// - `faces`: #F × `vertex_per_face` (3 or 4)
/// - `voxels`: #C × `vertex_per_voxel` (4 or 8)
///
/// Any of the three may be empty. A volume mesh carries its boundary surface in
/// `faces` (see [`crate::volume::boundary_faces`]), as PyMesh does.
#[derive(Debug, Clone, PartialEq)]
pub struct Mesh {
    /// Embedding dimension, 2 or 3.
    pub dim: usize,
    /// #V × dim coordinates.
    pub vertices: Vec<f64>,
    /// #F × vertex_per_face indices.
    pub faces: Vec<u32>,
    /// 3 (triangles) or 4 (quads).
    pub vertex_per_face: usize,
    /// #C × vertex_per_voxel indices.
    pub voxels: Vec<u32>,
    /// 4 (tets) or 8 (hexes).
    pub vertex_per_voxel: usize,
    /// Named attributes, in name order.
    pub attributes: BTreeMap<String, Attribute>,
}

impl Default for Mesh {
    fn default() -> Self {
        Mesh::empty(3)
    }
}

impl Mesh {
    /// An empty mesh of dimension `dim` (triangles, tets).
    pub fn empty(dim: usize) -> Self {
        Mesh {
            dim,
            vertices: Vec::new(),
            faces: Vec::new(),
            vertex_per_face: 3,
            voxels: Vec::new(),
            vertex_per_voxel: 4,
            attributes: BTreeMap::new(),
        }
    }

    /// A validated surface mesh (no voxels).
    ///
    /// # Errors
    /// Any [`MeshError`] of [`Mesh::validate`].
    pub fn from_faces(
        dim: usize,
        vertices: Vec<f64>,
        faces: Vec<u32>,
        vertex_per_face: usize,
    ) -> Result<Self, MeshError> {
        let mesh = Mesh {
            dim,
            vertices,
            faces,
            vertex_per_face,
            ..Mesh::empty(dim)
        };
        mesh.validate()?;
        Ok(mesh)
    }

    /// Number of vertices.
    pub fn num_vertices(&self) -> usize {
        self.vertices.len().checked_div(self.dim).unwrap_or(0)
    }

    /// Number of faces.
    pub fn num_faces(&self) -> usize {
        self.faces.len() / self.vertex_per_face.max(1)
    }

    /// Number of voxels.
    pub fn num_voxels(&self) -> usize {
        self.voxels.len() / self.vertex_per_voxel.max(1)
    }

    /// Number of elements in `domain`.
    pub fn count(&self, domain: Domain) -> usize {
        match domain {
            Domain::Vertex => self.num_vertices(),
            Domain::Face => self.num_faces(),
            Domain::Voxel => self.num_voxels(),
        }
    }

    /// Vertex `i` as a slice of `dim` coordinates.
    pub fn vertex(&self, i: usize) -> &[f64] {
        &self.vertices[i * self.dim..(i + 1) * self.dim]
    }

    /// Vertex `i` as a 3D point (z = 0 for 2D meshes).
    pub fn point3(&self, i: usize) -> [f64; 3] {
        let v = self.vertex(i);
        if self.dim == 2 {
            [v[0], v[1], 0.0]
        } else {
            [v[0], v[1], v[2]]
        }
    }

    /// Face `i` as a slice of `vertex_per_face` indices.
    pub fn face(&self, i: usize) -> &[u32] {
        let k = self.vertex_per_face;
        &self.faces[i * k..(i + 1) * k]
    }

    /// Voxel `i` as a slice of `vertex_per_voxel` indices.
    pub fn voxel(&self, i: usize) -> &[u32] {
        let k = self.vertex_per_voxel;
        &self.voxels[i * k..(i + 1) * k]
    }

    /// Iterates over faces.
    pub fn face_iter(&self) -> std::slice::ChunksExact<'_, u32> {
        self.faces.chunks_exact(self.vertex_per_face.max(1))
    }

    /// Iterates over voxels.
    pub fn voxel_iter(&self) -> std::slice::ChunksExact<'_, u32> {
        self.voxels.chunks_exact(self.vertex_per_voxel.max(1))
    }

    /// Adds (or replaces) an attribute after checking its size.
    ///
    /// # Errors
    /// [`MeshError::AttributeSize`] when `values.len() != count(domain) × width`.
    pub fn set_attribute(
        &mut self,
        name: &str,
        domain: Domain,
        width: usize,
        values: Vec<f64>,
    ) -> Result<(), MeshError> {
        let count = self.count(domain);
        if width == 0 || values.len() != count * width {
            return Err(MeshError::AttributeSize {
                name: name.to_string(),
                len: values.len(),
                width,
                domain: domain.name(),
                count,
            });
        }
        self.attributes
            .insert(name.to_string(), Attribute::new(domain, width, values));
        Ok(())
    }

    /// The attribute called `name`, if any.
    pub fn attribute(&self, name: &str) -> Option<&Attribute> {
        self.attributes.get(name)
    }

    /// Checks every invariant: dimension, strides, arities, finite coordinates,
    /// indices in range, attribute sizes.
    ///
    /// # Errors
    /// The first [`MeshError`] found, scanning in index order.
    pub fn validate(&self) -> Result<(), MeshError> {
        self.validate_impl(true)
    }

    /// [`Mesh::validate`] without the finiteness check: NaN and infinite coordinates
    /// are accepted (the input of `remove-nan`); every structural check still holds.
    ///
    /// # Errors
    /// As [`Mesh::validate`], except [`MeshError::NonFiniteVertex`].
    pub fn validate_allowing_non_finite(&self) -> Result<(), MeshError> {
        self.validate_impl(false)
    }

    fn validate_impl(&self, finite: bool) -> Result<(), MeshError> {
        if self.dim != 2 && self.dim != 3 {
            return Err(MeshError::BadDimension(self.dim));
        }
        if !self.vertices.len().is_multiple_of(self.dim) {
            return Err(MeshError::WrongStride {
                what: "vertex",
                len: self.vertices.len(),
                stride: self.dim,
            });
        }
        if self.vertex_per_face != 3 && self.vertex_per_face != 4 {
            return Err(MeshError::BadArity {
                what: "faces",
                arity: self.vertex_per_face,
            });
        }
        if self.vertex_per_voxel != 4 && self.vertex_per_voxel != 8 {
            return Err(MeshError::BadArity {
                what: "voxels",
                arity: self.vertex_per_voxel,
            });
        }
        if !self.faces.len().is_multiple_of(self.vertex_per_face) {
            return Err(MeshError::WrongStride {
                what: "face",
                len: self.faces.len(),
                stride: self.vertex_per_face,
            });
        }
        if !self.voxels.len().is_multiple_of(self.vertex_per_voxel) {
            return Err(MeshError::WrongStride {
                what: "voxel",
                len: self.voxels.len(),
                stride: self.vertex_per_voxel,
            });
        }
        let nv = self.num_vertices();
        if nv > u32::MAX as usize {
            return Err(MeshError::TooManyVertices(nv));
        }
        // Branch-free folds (vectorised) over large chunks in parallel decide whether
        // there is an offender; only then is the first one looked for, in index order.
        // (A short-circuiting `position_first` per element was ~30x slower.)
        use rayon::prelude::*;
        const CHUNK: usize = 1 << 16;
        let all_finite = !finite
            || self
                .vertices
                .par_chunks(CHUNK)
                .all(|c| c.iter().fold(true, |ok, x| ok & x.is_finite()));
        if finite && !all_finite {
            let pos = self
                .vertices
                .iter()
                .position(|x| !x.is_finite())
                .unwrap_or(0);
            return Err(MeshError::NonFiniteVertex {
                vertex: pos / self.dim,
                value: self.vertices[pos],
            });
        }
        for (what, data, k) in [
            ("face", &self.faces, self.vertex_per_face),
            ("voxel", &self.voxels, self.vertex_per_voxel),
        ] {
            let max = data
                .par_chunks(CHUNK)
                .map(|c| c.iter().fold(0u32, |m, &i| m.max(i)))
                .max();
            if max.is_some_and(|m| m as usize >= nv) {
                let pos = data.iter().position(|&i| i as usize >= nv).unwrap_or(0);
                return Err(MeshError::IndexOutOfBounds {
                    what,
                    element: pos / k,
                    index: data[pos] as u64,
                    num_vertices: nv,
                });
            }
        }
        for (name, attr) in &self.attributes {
            let count = self.count(attr.domain);
            if attr.width == 0 || attr.values.len() != count * attr.width {
                return Err(MeshError::AttributeSize {
                    name: name.clone(),
                    len: attr.values.len(),
                    width: attr.width,
                    domain: attr.domain.name(),
                    count,
                });
            }
        }
        Ok(())
    }

    /// Axis-aligned bounding box `(min, max)`, each of length `dim`;
    /// `None` for a mesh without vertices.
    pub fn bbox(&self) -> Option<(Vec<f64>, Vec<f64>)> {
        let d = self.dim;
        let mut it = self.vertices.chunks_exact(d);
        let first = it.next()?;
        let mut lo = first.to_vec();
        let mut hi = first.to_vec();
        for v in it {
            for k in 0..d {
                lo[k] = lo[k].min(v[k]);
                hi[k] = hi[k].max(v[k]);
            }
        }
        Some((lo, hi))
    }

    /// Replaces a flat 3D mesh by its 2D projection when every z is exactly 0
    /// (PyMesh's `load_mesh(drop_zero_dim=True)`). Returns whether it did.
    pub fn drop_zero_dim(&mut self) -> bool {
        if self.dim != 3 || self.vertices.chunks_exact(3).any(|v| v[2] != 0.0) {
            return false;
        }
        if !self.voxels.is_empty() {
            return false;
        }
        self.vertices = self
            .vertices
            .chunks_exact(3)
            .flat_map(|v| [v[0], v[1]])
            .collect();
        self.dim = 2;
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tri() -> Mesh {
        Mesh::from_faces(
            3,
            vec![0., 0., 0., 1., 0., 0., 0., 1., 0.],
            vec![0, 1, 2],
            3,
        )
        .unwrap()
    }

    #[test]
    fn counts_and_bbox() {
        let m = tri();
        assert_eq!((m.num_vertices(), m.num_faces(), m.num_voxels()), (3, 1, 0));
        assert_eq!(m.bbox().unwrap(), (vec![0., 0., 0.], vec![1., 1., 0.]));
    }

    #[test]
    fn validation_errors() {
        let mut m = tri();
        m.faces[2] = 7;
        assert!(matches!(
            m.validate(),
            Err(MeshError::IndexOutOfBounds { index: 7, .. })
        ));
        let mut m = tri();
        m.vertices[4] = f64::NAN;
        assert!(matches!(
            m.validate(),
            Err(MeshError::NonFiniteVertex { vertex: 1, .. })
        ));
        let mut m = tri();
        assert!(m.set_attribute("x", Domain::Vertex, 1, vec![1.0]).is_err());
        m.set_attribute("x", Domain::Vertex, 1, vec![1.0, 2.0, 3.0])
            .unwrap();
        assert_eq!(m.attribute("x").unwrap().rows(), 3);
    }

    #[test]
    fn zero_dim_dropped() {
        let mut m = tri();
        assert!(m.drop_zero_dim());
        assert_eq!(m.dim, 2);
        assert_eq!(m.vertices, vec![0., 0., 1., 0., 0., 1.]);
    }
}
