//! The linear (P1) elements of a mesh: triangles of a 2D mesh or a 3D surface, or tets,
//! with the per-element geometry every matrix is built from.
//!
//! PyMesh's FEMeshAdaptor: a mesh with voxels is a volume (its tets are the elements),
//! otherwise its faces are. Quads and hexes are not P1 elements; callers split them
//! first (`quad-to-tri`, `hex-to-tet`).

use pymesh_core::Mesh;

use crate::FemError;

/// The shape of the elements.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ElementKind {
    /// Triangles (in a 2D mesh, or a surface in 3D).
    Triangle,
    /// Tetrahedra.
    Tetrahedron,
}

/// Borrowed element view: `vertices` (#V × dim, flat) and `nodes` (#E × per, flat).
#[derive(Clone, Copy, Debug)]
pub struct Elements<'a> {
    /// 2 or 3.
    pub dim: usize,
    /// Vertex coordinates, `dim` per vertex.
    pub vertices: &'a [f64],
    /// Element node indices, 3 (triangle) or 4 (tet) per element.
    pub nodes: &'a [u32],
    /// Triangle or tetrahedron.
    pub kind: ElementKind,
}

impl<'a> Elements<'a> {
    /// The elements of `mesh`: its tets when it has voxels, else its triangles.
    ///
    /// # Errors
    /// [`FemError::Unsupported`] for quads, hexes, a mesh with no elements, or tets in a
    /// 2D mesh; [`FemError::InvalidMesh`] for an index out of range.
    pub fn from_mesh(mesh: &'a Mesh) -> Result<Self, FemError> {
        let (nodes, kind) = if mesh.num_voxels() > 0 {
            if mesh.vertex_per_voxel != 4 {
                return Err(FemError::Unsupported(
                    "hexahedra are not linear elements: split them into tets first \
                     (pymesh hex-to-tet)"
                        .into(),
                ));
            }
            if mesh.dim != 3 {
                return Err(FemError::Unsupported("tets in a 2D mesh".into()));
            }
            (&mesh.voxels[..], ElementKind::Tetrahedron)
        } else if mesh.num_faces() > 0 {
            if mesh.vertex_per_face != 3 {
                return Err(FemError::Unsupported(
                    "quads are not linear elements: split them into triangles first \
                     (pymesh quad-to-tri)"
                        .into(),
                ));
            }
            (&mesh.faces[..], ElementKind::Triangle)
        } else {
            return Err(FemError::Unsupported(
                "the mesh has no triangles or tets to assemble over".into(),
            ));
        };
        let e = Self {
            dim: mesh.dim,
            vertices: &mesh.vertices,
            nodes,
            kind,
        };
        if e.num_elements() >= 1 << 30 {
            // The node→element incidence packs (element, corner) into a u32.
            return Err(FemError::Unsupported(format!(
                "{} elements: fewer than 2^30 are supported",
                e.num_elements()
            )));
        }
        let nv = e.num_vertices();
        if let Some(&bad) = nodes.iter().find(|&&i| i as usize >= nv) {
            return Err(FemError::InvalidMesh(format!(
                "element node {bad} is out of range ({nv} vertices)"
            )));
        }
        Ok(e)
    }

    /// Nodes per element: 3 or 4.
    pub fn per(&self) -> usize {
        match self.kind {
            ElementKind::Triangle => 3,
            ElementKind::Tetrahedron => 4,
        }
    }

    /// Number of vertices (nodes).
    pub fn num_vertices(&self) -> usize {
        self.vertices.len() / self.dim
    }

    /// Number of elements.
    pub fn num_elements(&self) -> usize {
        self.nodes.len() / self.per()
    }

    /// Node indices of element `e`.
    pub fn element(&self, e: usize) -> &'a [u32] {
        let k = self.per();
        &self.nodes[e * k..(e + 1) * k]
    }

    /// Vertex `i` as a 3D point (z = 0 in 2D).
    pub fn point(&self, i: u32) -> [f64; 3] {
        let i = i as usize;
        let d = self.dim;
        let v = &self.vertices[i * d..(i + 1) * d];
        [v[0], v[1], if d == 3 { v[2] } else { 0.0 }]
    }

    /// Unsigned area (triangle) or volume (tet) of element `e`.
    pub fn measure(&self, e: usize) -> f64 {
        let n = self.element(e);
        let p = |k: usize| self.point(n[k]);
        match self.kind {
            ElementKind::Triangle => 0.5 * norm(cross(sub(p(1), p(0)), sub(p(2), p(0)))),
            ElementKind::Tetrahedron => {
                let (a, b, c) = (sub(p(1), p(0)), sub(p(2), p(0)), sub(p(3), p(0)));
                dot(a, cross(b, c)).abs() / 6.0
            }
        }
    }

    /// Gradients of the element's hat functions (constant over a P1 element), one 3-vector
    /// per node, and the element's measure. In 2D the z components are 0.
    ///
    /// # Errors
    /// [`FemError::DegenerateElement`] when the element has zero area or volume (its
    /// gradients are unbounded).
    pub fn gradients(&self, e: usize) -> Result<([[f64; 3]; 4], f64), FemError> {
        let n = self.element(e);
        let p = |k: usize| self.point(n[k]);
        let mut g = [[0.0; 3]; 4];
        match self.kind {
            ElementKind::Triangle => {
                let nrm = cross(sub(p(1), p(0)), sub(p(2), p(0)));
                let a2 = norm(nrm);
                if a2 == 0.0 || !a2.is_finite() {
                    return Err(FemError::DegenerateElement(e));
                }
                let nh = scale(nrm, 1.0 / a2);
                // ∇φ_i = n̂ × (edge opposite i, counter-clockwise) / (2A).
                for (i, gi) in g.iter_mut().enumerate().take(3) {
                    let (j, k) = ((i + 1) % 3, (i + 2) % 3);
                    *gi = scale(cross(nh, sub(p(k), p(j))), 1.0 / a2);
                }
                Ok((g, 0.5 * a2))
            }
            ElementKind::Tetrahedron => {
                let (c, det) = self.tet_cofactors(e)?;
                for k in 0..3 {
                    g[k + 1] = scale(c[k], 1.0 / det);
                }
                g[0] = std::array::from_fn(|x| -(g[1][x] + g[2][x] + g[3][x]));
                Ok((g, det.abs() / 6.0))
            }
        }
    }

    /// Of tet `e` with edges a, b, c from its node 0: the rows of det·J⁻¹ for J = [a b c],
    /// (b×c, c×a, a×b), and det = a·(b×c). Node k's hat gradient is row k−1 / det.
    ///
    /// # Errors
    /// [`FemError::DegenerateElement`] when det is 0 or not finite.
    pub fn tet_cofactors(&self, e: usize) -> Result<([[f64; 3]; 3], f64), FemError> {
        let n = self.element(e);
        let p0 = self.point(n[0]);
        let (a, b, c) = (
            sub(self.point(n[1]), p0),
            sub(self.point(n[2]), p0),
            sub(self.point(n[3]), p0),
        );
        let rows = [cross(b, c), cross(c, a), cross(a, b)];
        let det = dot(a, rows[0]);
        if det == 0.0 || !det.is_finite() {
            return Err(FemError::DegenerateElement(e));
        }
        Ok((rows, det))
    }
}

pub(crate) fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

pub(crate) fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

pub(crate) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

pub(crate) fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}

pub(crate) fn scale(a: [f64; 3], s: f64) -> [f64; 3] {
    [a[0] * s, a[1] * s, a[2] * s]
}
