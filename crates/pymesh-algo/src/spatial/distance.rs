//! Distances from points to a triangle surface (PyMesh's `distance_to_mesh` and
//! `signed_distance_to_mesh`).

use rayon::prelude::*;

use super::bvh::{Bvh, ClosestPoint};
use super::winding::FastWinding;

/// Per query: squared distance, closest face and closest point (`None` for an
/// empty surface or a non-finite query); see [`Bvh::closest_points`].
pub fn distance_to_mesh(bvh: &Bvh, queries: &[[f64; 3]]) -> Vec<Option<ClosestPoint>> {
    bvh.closest_points(queries)
}

/// Signed distances: the distance to the surface, negative where the winding
/// number exceeds ½ (inside), with the closest points. `winding` gives the sign
/// (fast winding numbers over the same tree); a query with a NaN winding number
/// counts as outside.
pub fn signed_distance_to_mesh(
    bvh: &Bvh,
    winding: &FastWinding<'_>,
    queries: &[[f64; 3]],
) -> (Vec<Option<ClosestPoint>>, Vec<f64>) {
    let closest = bvh.closest_points(queries);
    let signed = queries
        .par_iter()
        .zip(&closest)
        .with_min_len(64)
        .map(|(&q, c)| match c {
            None => f64::NAN,
            Some(c) => {
                let d = c.squared_distance.sqrt();
                if winding.winding_number(q) > 0.5 {
                    -d
                } else {
                    d
                }
            }
        })
        .collect();
    (closest, signed)
}
