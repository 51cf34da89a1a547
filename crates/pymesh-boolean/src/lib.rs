//! `pymesh-boolean`: exact mesh arrangements.
//!
//! Self-intersection detection ([`detect`]) and resolution ([`resolve`]), booleans and
//! CSG with winding-number semantics, cells and outer hulls ([`outer_hull`]), on one engine: a BVH broad phase ([`bvh`]), an
//! exact narrow phase ([`pair`]), implicit intersection points kept exact
//! (`pymesh-predicates`), each cut triangle re-triangulated by a constrained
//! triangulation of its intersection segments with exact predicates
//! ([`triangulate`]). Zhou, Grinspun, Zorin & Jacobson 2016 ("Mesh arrangements for
//! solid geometry") give the structure; Cherchi, Livesu, Scateni & Attene 2020 ("Fast
//! and robust mesh arrangements using floating-point arithmetic") the implicit points.

pub mod boolean;
pub mod bvh;
pub mod cells;
pub mod detect;
pub mod minkowski;
pub mod outer_hull;
pub mod pair;
pub mod planar;
pub mod prepare;
pub mod resolve;
pub mod round;
pub mod store;
pub mod triangulate;
mod union_find;
pub mod winding;

pub use boolean::{BooleanInfo, BooleanOp, CsgTree, boolean, csg};
pub use detect::{SelfIntersections, detect_self_intersection};
pub use minkowski::{MinkowskiInfo, minkowski_sum};
pub use outer_hull::{CellsInfo, Partition, compute_outer_hull, partition_into_cells};
pub use prepare::Prepared;
pub use resolve::{ResolveInfo, resolve_self_intersection};

/// Why an arrangement cannot be built.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum BooleanError {
    #[error("the mesh is {0}D; booleans and self-intersections need a 3D mesh")]
    NotThreeD(usize),
    #[error("the mesh has {0} vertices per face; booleans and self-intersections need triangles")]
    NotTriangles(usize),
    #[error("the mesh is not closed ({0} boundary edges): a Minkowski sum needs a solid")]
    NotClosed(usize),
    #[error(
        "coordinates beyond ±{0:.1e} are out of range (the engine's far points, 8× the largest coordinate, would overflow); scale the input"
    )]
    OutOfRange(f64),
    #[error("the path has no points")]
    EmptyPath,
    /// A broken invariant of the engine (a bug): reported, never a wrong mesh.
    #[error("internal error of the arrangement: {0}")]
    Internal(String),
}
