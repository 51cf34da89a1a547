//! `pymesh-predicates`: exact geometric predicates.
//!
//! - [`explicit`]: orient2d, orient3d, incircle, insphere on doubles (Shewchuk 1997,
//!   "Adaptive precision floating-point arithmetic and fast robust geometric
//!   predicates", through the `robust` crate).
//! - [`implicit`]: the same decisions on implicit points — line–plane and three-plane
//!   intersections of input points, and centroids of those — as in Attene 2020
//!   ("Indirect predicates for geometric constructions"): an [`interval`] filter first,
//!   then exact [`dyadic`] arithmetic on homogeneous coordinates when the filter cannot
//!   decide. No epsilon decides anything.
//!
//! Sign conventions follow PyMesh: `orient3d(a, b, c, d) > 0` when `d` lies on the side
//! the normal `(b − a) × (c − a)` points to; `orient2d > 0` for counter-clockwise.

pub mod dyadic;
pub mod explicit;
pub mod implicit;
pub mod interval;
pub mod ring;

pub use dyadic::Dyadic;
pub use explicit::{collinear3d, in_range, incircle, insphere, orient2d, orient3d};
pub use implicit::{Construction, ImplicitPoint, Plane, PointRef};
pub use interval::Interval;
