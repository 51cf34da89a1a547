//! Input preparation shared by every operation: exact welding and degenerate faces.

use crate::BooleanError;
use crate::bvh::{Aabb, Bvh};
use crate::pair::{Contact, Soup, classify};
use pymesh_core::Mesh;
use pymesh_core::weld::{key64, weld};
use pymesh_predicates::collinear3d;
use rayon::prelude::*;

/// A triangle mesh ready for the arrangement: coincident vertices welded (exactly equal
/// coordinates, −0 = +0), and faces with a repeated vertex or three collinear corners
/// set aside (they bound no area).
#[derive(Clone, Debug)]
pub struct Prepared {
    /// Distinct positions.
    pub points: Vec<[f64; 3]>,
    /// Each input vertex's position id.
    pub vertex_ids: Vec<u32>,
    /// The non-degenerate faces, on position ids.
    pub faces: Vec<[u32; 3]>,
    /// The input index of each face of `faces`.
    pub original: Vec<u32>,
    /// The input indices of the degenerate faces.
    pub degenerate: Vec<u32>,
}

impl Prepared {
    /// Prepares a 3D triangle mesh.
    pub fn new(mesh: &Mesh) -> Result<Prepared, BooleanError> {
        if mesh.dim != 3 {
            return Err(BooleanError::NotThreeD(mesh.dim));
        }
        if mesh.num_faces() > 0 && mesh.vertex_per_face != 3 {
            return Err(BooleanError::NotTriangles(mesh.vertex_per_face));
        }
        let nv = mesh.num_vertices();
        let keys: Vec<[u64; 3]> = (0..nv)
            .into_par_iter()
            .map(|i| key64(mesh.point3(i)))
            .collect();
        let (unique, vertex_ids) = weld(&keys[..]);
        let points: Vec<[f64; 3]> = unique.iter().map(|k| k.map(f64::from_bits)).collect();
        let mut faces = Vec::with_capacity(mesh.num_faces());
        let mut original = Vec::with_capacity(mesh.num_faces());
        let mut degenerate = Vec::new();
        for (i, f) in mesh.face_iter().enumerate() {
            let t = [0, 1, 2].map(|k| vertex_ids[f[k] as usize]);
            let [a, b, c] = t.map(|v| points[v as usize]);
            if t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || collinear3d(a, b, c) {
                degenerate.push(i as u32);
            } else {
                faces.push(t);
                original.push(i as u32);
            }
        }
        Ok(Prepared {
            points,
            vertex_ids,
            faces,
            original,
            degenerate,
        })
    }

    pub fn soup(&self) -> Soup<'_> {
        Soup {
            points: &self.points,
            faces: &self.faces,
        }
    }

    /// Every pair of faces `(i, j)`, `i < j`, that meets other than at shared vertices
    /// or a shared edge, with how, in increasing `(i, j)` order. Parallel over faces;
    /// the order of the result does not depend on the thread count.
    pub fn contacts(&self) -> Vec<(u32, u32, Contact)> {
        let soup = self.soup();
        let boxes: Vec<Aabb> = self
            .faces
            .par_iter()
            .map(|f| Aabb::of(&f.map(|v| self.points[v as usize])))
            .collect();
        let bvh = Bvh::new(boxes);
        let n = self.faces.len();
        let chunks: Vec<Vec<(u32, u32, Contact)>> = (0..n.div_ceil(512))
            .into_par_iter()
            .map(|c| {
                let mut out = Vec::new();
                let mut near = Vec::new();
                for i in c * 512..((c + 1) * 512).min(n) {
                    near.clear();
                    bvh.for_each_overlap(&bvh.boxes()[i], |j| {
                        if j as usize > i {
                            near.push(j);
                        }
                    });
                    near.sort_unstable();
                    for &j in &near {
                        let c = classify(&soup, i as u32, j);
                        if c != Contact::None {
                            out.push((i as u32, j, c));
                        }
                    }
                }
                out
            })
            .collect();
        chunks.concat()
    }
}
