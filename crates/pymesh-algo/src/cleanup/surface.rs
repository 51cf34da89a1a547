//! An editable triangle surface for the local operations (collapse, flips,
//! splits): positions, faces with an alive flag, and per-vertex incident-face
//! lists kept up to date by every edit. Faces keep their slot (and their source
//! face) until the surface is turned back into a [`Mesh`].

use pymesh_core::predicates::{collinear3d, orient2d};
use pymesh_core::{Attribute, Domain, Mesh};

use crate::carry;

pub(crate) type P3 = [f64; 3];

pub(crate) struct Surface {
    /// 2 or 3; 2D points have z = 0.
    pub dim: usize,
    pub pos: Vec<P3>,
    pub faces: Vec<[u32; 3]>,
    pub alive: Vec<bool>,
    /// Input face each face slot came from.
    pub source: Vec<u32>,
    /// Alive faces incident to each vertex, in no particular order.
    pub vf: Vec<Vec<u32>>,
    /// Input vertex whose attribute rows each input vertex takes.
    pub vsource: Vec<u32>,
    /// Vertices added by an edit, from index `vsource.len()` on: `(u, w, t)` means
    /// the point (and attribute rows) `(1 − t)·u + t·w`.
    pub mix: Vec<(u32, u32, f64)>,
}

impl Surface {
    /// The triangles of `mesh`; faces with a repeated index are left out (they are
    /// no triangles), and counted in the second value.
    pub fn new(mesh: &Mesh) -> (Self, usize) {
        let d = mesh.dim;
        let pos: Vec<P3> = mesh
            .vertices
            .chunks_exact(d)
            .map(|p| [p[0], p[1], if d == 3 { p[2] } else { 0.0 }])
            .collect();
        let nv = pos.len();
        let mut s = Surface {
            dim: d,
            pos,
            faces: Vec::new(),
            alive: Vec::new(),
            source: Vec::new(),
            vf: vec![Vec::new(); nv],
            vsource: (0..nv as u32).collect(),
            mix: Vec::new(),
        };
        let mut dropped = 0;
        for (i, f) in mesh.faces.chunks_exact(3).enumerate() {
            let f = [f[0], f[1], f[2]];
            if f[0] == f[1] || f[1] == f[2] || f[0] == f[2] {
                dropped += 1;
                continue;
            }
            s.push_face(f, i as u32);
        }
        (s, dropped)
    }

    /// Adds a vertex at `p` on the segment uw (`p ≈ (1 − t)·u + t·w`, which is how
    /// its attributes are interpolated).
    pub fn add_vertex(&mut self, p: P3, u: u32, w: u32, t: f64) -> u32 {
        let id = self.pos.len() as u32;
        self.pos.push(p);
        self.vf.push(Vec::new());
        self.mix.push((u, w, t));
        id
    }

    pub fn push_face(&mut self, f: [u32; 3], source: u32) -> u32 {
        let id = self.faces.len() as u32;
        self.faces.push(f);
        self.alive.push(true);
        self.source.push(source);
        for &v in &f {
            self.vf[v as usize].push(id);
        }
        id
    }

    pub fn kill_face(&mut self, f: u32) {
        if !self.alive[f as usize] {
            return;
        }
        self.alive[f as usize] = false;
        for v in self.faces[f as usize] {
            let list = &mut self.vf[v as usize];
            if let Some(i) = list.iter().position(|&x| x == f) {
                list.swap_remove(i);
            }
        }
    }

    /// Merges vertex `b` into `a`: the faces with both die, the others use `a`
    /// where they used `b` (`b` is left without faces).
    pub fn merge_into(&mut self, b: u32, a: u32) {
        for f in self.edge_faces(a, b) {
            self.kill_face(f);
        }
        let moved = std::mem::take(&mut self.vf[b as usize]);
        for &f in &moved {
            for v in &mut self.faces[f as usize] {
                if *v == b {
                    *v = a;
                }
            }
        }
        self.vf[a as usize].extend(moved);
    }

    /// Splits alive face `f`, which has the edge ab, at vertex `c` (a vertex on
    /// that edge): `f` dies and its two halves, in `f`'s orientation and with its
    /// source, are pushed. Returns them.
    pub fn split_face(&mut self, f: u32, a: u32, b: u32, c: u32) -> [u32; 2] {
        let face = self.faces[f as usize];
        // Rotate so that the edge comes first, as (x, y) in the face's order.
        let i = (0..3)
            .find(|&i| {
                let (x, y) = (face[i], face[(i + 1) % 3]);
                (x == a && y == b) || (x == b && y == a)
            })
            .expect("the face has the edge");
        let (x, y, d) = (face[i], face[(i + 1) % 3], face[(i + 2) % 3]);
        let source = self.source[f as usize];
        self.kill_face(f);
        [
            self.push_face([x, c, d], source),
            self.push_face([c, y, d], source),
        ]
    }

    /// Vertices sharing a face with `v` (sorted, without `v`).
    pub fn neighbours(&self, v: u32) -> Vec<u32> {
        let mut n: Vec<u32> = self.vf[v as usize]
            .iter()
            .flat_map(|&f| self.faces[f as usize])
            .filter(|&w| w != v)
            .collect();
        n.sort_unstable();
        n.dedup();
        n
    }

    /// Alive faces with both `a` and `b`.
    pub fn edge_faces(&self, a: u32, b: u32) -> Vec<u32> {
        self.vf[a as usize]
            .iter()
            .copied()
            .filter(|&f| self.faces[f as usize].contains(&b))
            .collect()
    }

    /// Whether `v` has an incident edge with one face (or is non-manifold there).
    pub fn is_boundary_vertex(&self, v: u32) -> bool {
        self.neighbours(v)
            .into_iter()
            .any(|w| self.edge_faces(v, w).len() != 2)
    }

    pub fn len2(&self, a: u32, b: u32) -> f64 {
        let (p, q) = (self.pos[a as usize], self.pos[b as usize]);
        (0..3).map(|i| (p[i] - q[i]) * (p[i] - q[i])).sum()
    }

    /// Whether the triangle's corners are exactly collinear (exact predicates).
    pub fn degenerate(&self, p: [P3; 3]) -> bool {
        if self.dim == 2 {
            orient2d([p[0][0], p[0][1]], [p[1][0], p[1][1]], [p[2][0], p[2][1]]) == 0
        } else {
            collinear3d(p[0], p[1], p[2])
        }
    }

    pub fn points(&self, f: [u32; 3]) -> [P3; 3] {
        f.map(|v| self.pos[v as usize])
    }

    /// Back to a mesh: alive faces in slot order, the vertices they use (in index
    /// order); face attributes copied from each face's source face, vertex
    /// attributes from each vertex's source vertex (interpolated for added ones).
    /// Returns the mesh and the source face of each output face.
    pub fn to_mesh(&self, input: &Mesh) -> (Mesh, Vec<u32>) {
        let nv = self.pos.len();
        let mut used = vec![false; nv];
        let mut kept = Vec::new();
        for (i, f) in self.faces.iter().enumerate() {
            if self.alive[i] {
                kept.push(i);
                for &v in f {
                    used[v as usize] = true;
                }
            }
        }
        let mut index = vec![u32::MAX; nv];
        let mut out_vertices: Vec<u32> = Vec::new();
        let mut vertices = Vec::new();
        for v in 0..nv {
            if used[v] {
                index[v] = out_vertices.len() as u32;
                out_vertices.push(v as u32);
                vertices.extend_from_slice(&self.pos[v][..self.dim]);
            }
        }
        let faces: Vec<u32> = kept
            .iter()
            .flat_map(|&f| self.faces[f].map(|v| index[v as usize]))
            .collect();
        let fsrc: Vec<u32> = kept.iter().map(|&f| self.source[f]).collect();
        let mut out = Mesh {
            vertices,
            faces,
            ..Mesh::empty(self.dim)
        };
        let n_input = self.vsource.len();
        if self.mix.is_empty() {
            let vsrc: Vec<u32> = out_vertices
                .iter()
                .map(|&v| self.vsource[v as usize])
                .collect();
            carry::carry(input, &mut out, Domain::Vertex, &vsrc);
        } else {
            let rows = input.num_vertices();
            for (name, a) in &input.attributes {
                if a.domain != Domain::Vertex || a.rows() != rows {
                    continue;
                }
                let w = a.width;
                // Rows of every surface vertex, added ones after the ones they mix.
                let mut all: Vec<f64> = Vec::with_capacity(nv * w);
                for &s in &self.vsource {
                    all.extend_from_slice(&a.values[s as usize * w..(s as usize + 1) * w]);
                }
                for &(u, v, t) in &self.mix {
                    for c in 0..w {
                        let (x, y) = (all[u as usize * w + c], all[v as usize * w + c]);
                        all.push((1.0 - t) * x + t * y);
                    }
                }
                debug_assert_eq!(all.len(), (n_input + self.mix.len()) * w);
                let values = out_vertices
                    .iter()
                    .flat_map(|&v| all[v as usize * w..(v as usize + 1) * w].iter().copied())
                    .collect();
                out.attributes
                    .insert(name.clone(), Attribute::new(Domain::Vertex, w, values));
            }
        }
        carry::carry(input, &mut out, Domain::Face, &fsrc);
        (out, fsrc)
    }
}

/// Whether an operation that finds nothing to change in `mesh` may return it as
/// it is: [`Surface::to_mesh`] of an untouched surface is the mesh itself exactly
/// when every vertex is used and there are no voxels (which it drops).
pub(crate) fn passes_through(mesh: &Mesh) -> bool {
    mesh.voxels.is_empty() && pymesh_core::topology::num_isolated_vertices(mesh) == 0
}

/// The triangle corners of face `f` of `mesh` as [`Surface`] sees them (z = 0 in 2D).
pub(crate) fn mesh_points(mesh: &Mesh, f: usize) -> [P3; 3] {
    let d = mesh.dim;
    let t = [
        mesh.faces[3 * f],
        mesh.faces[3 * f + 1],
        mesh.faces[3 * f + 2],
    ];
    t.map(|v| {
        let p = &mesh.vertices[v as usize * d..(v as usize + 1) * d];
        [p[0], p[1], if d == 3 { p[2] } else { 0.0 }]
    })
}

pub(crate) fn sub(a: P3, b: P3) -> P3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

pub(crate) fn cross(a: P3, b: P3) -> P3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

pub(crate) fn dot(a: P3, b: P3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Unnormalised normal of a triangle.
pub(crate) fn normal(p: [P3; 3]) -> P3 {
    cross(sub(p[1], p[0]), sub(p[2], p[0]))
}
