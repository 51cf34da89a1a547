//! Spatial queries over triangle surfaces: an axis-aligned bounding-box tree
//! ([`AabbTree`]) answering closest-point queries, and the exact closest point on
//! one triangle ([`closest_point_on_triangle`]).
//!
//! Points are `[f64; 3]`; a 2D mesh is read with z = 0.

pub mod aabb;
pub mod hausdorff;

pub use aabb::{AabbTree, ClosestPoint, closest_point_on_triangle};
pub use hausdorff::vertex_hausdorff;
