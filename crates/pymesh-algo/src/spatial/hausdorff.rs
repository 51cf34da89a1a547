//! Distances between two surfaces, by their vertices: how far each vertex of one
//! mesh is from the other surface (closest points through an [`AabbTree`]).

use pymesh_core::Mesh;
use rayon::prelude::*;

use super::AabbTree;
use crate::AlgoError;

/// Largest distance from a vertex of `from` to the surface `to` (0 when `from` has
/// no vertex; ∞ when `to` has no face).
fn one_sided(from: &Mesh, to: &AabbTree) -> f64 {
    let d = from.dim;
    from.vertices
        .par_chunks_exact(d)
        .map(|p| {
            let q = [p[0], p[1], if d == 3 { p[2] } else { 0.0 }];
            to.squared_distance(q)
        })
        .reduce(|| 0.0, f64::max)
        .sqrt()
}

/// The symmetric vertex-sampled Hausdorff distance between the surfaces of `a`
/// and `b`: the larger of the two one-sided maxima of vertex-to-surface distance
/// (the exact Hausdorff distance can be larger only inside faces, by at most the
/// surfaces' sampling). Returns `(a → b, b → a)`.
///
/// # Errors
/// [`AlgoError::InvalidMesh`] for meshes the tree cannot hold (quads, bad indices).
pub fn vertex_hausdorff(a: &Mesh, b: &Mesh) -> Result<(f64, f64), AlgoError> {
    let (ta, tb) = rayon::join(|| AabbTree::from_mesh(a), || AabbTree::from_mesh(b));
    let (ta, tb) = (ta?, tb?);
    Ok(rayon::join(|| one_sided(a, &tb), || one_sided(b, &ta)))
}
