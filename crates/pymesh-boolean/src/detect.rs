//! `detect_self_intersection`: which faces of a mesh intersect.

use crate::BooleanError;
use crate::pair::Contact;
use crate::prepare::Prepared;
use pymesh_core::Mesh;

/// The intersecting face pairs of a mesh.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SelfIntersections {
    /// `#pairs × 2` input face indices, `i < j`, sorted: faces whose closures share a
    /// point other than their shared vertices and shared edge (touching across a shared
    /// edge or vertex is not an intersection, as in PyMesh).
    pub pairs: Vec<[u32; 2]>,
    /// For each pair, whether the two faces are coplanar (overlapping in one plane).
    pub coplanar: Vec<bool>,
    /// Input faces left out: a repeated vertex or collinear corners.
    pub degenerate: Vec<u32>,
}

impl SelfIntersections {
    /// Number of faces in at least one coplanar intersecting pair (meshstat's
    /// `num_coplanar_intersecting_faces`).
    pub fn num_coplanar_faces(&self) -> usize {
        let mut f: Vec<u32> = self
            .pairs
            .iter()
            .zip(&self.coplanar)
            .filter(|(_, c)| **c)
            .flat_map(|(p, _)| *p)
            .collect();
        f.sort_unstable();
        f.dedup();
        f.len()
    }
}

/// Detects the self-intersections of a 3D triangle mesh (PyMesh's
/// `detect_self_intersection`), exactly. Vertices with identical coordinates count as
/// one vertex; degenerate faces are left out and listed.
///
/// Errors: a mesh that is not 3D or not made of triangles.
pub fn detect_self_intersection(mesh: &Mesh) -> Result<SelfIntersections, BooleanError> {
    let prep = Prepared::new(mesh)?;
    let contacts = prep.contacts();
    let mut out = SelfIntersections {
        degenerate: prep.degenerate.clone(),
        ..Default::default()
    };
    let mut rows: Vec<([u32; 2], bool)> = contacts
        .iter()
        .map(|&(i, j, c)| {
            let (a, b) = (prep.original[i as usize], prep.original[j as usize]);
            ([a.min(b), a.max(b)], c == Contact::Coplanar)
        })
        .collect();
    rows.sort_unstable();
    for (p, c) in rows {
        out.pairs.push(p);
        out.coplanar.push(c);
    }
    Ok(out)
}
