//! Spatial queries over triangle surfaces, all on one bounding-volume hierarchy
//! ([`Bvh`]; [`AabbTree`] is its older name): closest points and distances,
//! generalised and fast winding numbers, planar slices, and the exact closest
//! point on one triangle ([`closest_point_on_triangle`]).
//!
//! Points are `[f64; 3]`; a 2D mesh is read with z = 0.

pub mod aabb;
pub mod bvh;
pub mod distance;
pub mod hausdorff;
pub mod slice;
pub mod winding;

pub use aabb::{AabbTree, closest_point_on_triangle};
pub use bvh::{Bvh, ClosestPoint};
pub use distance::{distance_to_mesh, signed_distance_to_mesh};
pub use hausdorff::vertex_hausdorff;
pub use slice::{Polyline, Slice, slice_heights, slice_mesh, unit_direction};
pub use winding::{FastWinding, solid_angle, winding_number_exact};
