//! Exact predicates on double-precision points, re-exported from `pymesh-predicates`
//! (Shewchuk's adaptive arithmetic through the `robust` crate).

pub use pymesh_predicates::explicit::{collinear3d, incircle, insphere, orient2d, orient3d};
