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
    bvh: std::sync::OnceLock<Bvh>,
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
        let kinds: Vec<([u32; 3], bool)> = (0..mesh.num_faces())
            .into_par_iter()
            .map(|i| {
                let f = mesh.face(i);
                let t = [0, 1, 2].map(|k| vertex_ids[f[k] as usize]);
                let [a, b, c] = t.map(|v| points[v as usize]);
                let bad = t[0] == t[1] || t[1] == t[2] || t[0] == t[2] || collinear3d(a, b, c);
                (t, bad)
            })
            .collect();
        let mut faces = Vec::with_capacity(kinds.len());
        let mut original = Vec::with_capacity(kinds.len());
        let mut degenerate = Vec::new();
        for (i, (t, bad)) in kinds.into_iter().enumerate() {
            if bad {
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
            bvh: std::sync::OnceLock::new(),
        })
    }

    pub fn soup(&self) -> Soup<'_> {
        Soup {
            points: &self.points,
            faces: &self.faces,
        }
    }

    /// The BVH over the faces' boxes (built once).
    pub fn bvh(&self) -> &Bvh {
        self.bvh.get_or_init(|| {
            let boxes: Vec<Aabb> = self
                .faces
                .par_iter()
                .map(|f| Aabb::of(&f.map(|v| self.points[v as usize])))
                .collect();
            Bvh::new(boxes)
        })
    }

    /// Every pair of faces `(i, j)`, `i < j`, that meets other than at shared vertices
    /// or a shared edge, with how, in increasing `(i, j)` order. Parallel over faces;
    /// the order of the result does not depend on the thread count.
    pub fn contacts(&self) -> Vec<(u32, u32, Contact)> {
        let soup = self.soup();
        let classify_pair = |i: u32, j: u32| {
            let c = classify(&soup, i, j);
            (c != Contact::None).then_some((i, j, c))
        };
        let mut all = self.bvh().self_join(&classify_pair);
        all.sort_unstable_by_key(|&(i, j, _)| (i, j));
        all
    }
}
