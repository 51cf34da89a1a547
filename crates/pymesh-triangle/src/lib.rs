//! `pymesh-triangle`: 2D meshing — PyMesh's `triangle` class, written from the papers.
//!
//! [`Triangle`] takes a planar straight line graph (points, segments, hole seeds, region
//! seeds with attributes and area bounds), a point set, or an existing triangulation to
//! refine, and returns a triangle mesh ([`TriangleOutput`]) with the report
//! ([`TriangleInfo`]) and optionally the Voronoi diagram ([`Voronoi`]).
//!
//! - Delaunay triangulation ([`cdt::delaunay`]): Bowyer–Watson insertion along a Hilbert
//!   curve over flat triangle arrays with ghost triangles ([`tri`]).
//! - Constrained Delaunay triangulation ([`cdt::insert_segment`]): segments inserted by
//!   re-triangulating the pseudo-polygons they cross (Anglada 1997); crossing segments
//!   meet at a new vertex.
//! - Domain ([`domain`]): exterior, hole seeds, regions, or holes from winding numbers.
//! - Quality refinement ([`refine`]): Ruppert 1995 and Shewchuk 1997/2002, concentric
//!   shells and the small-angle rules of Miller, Pav & Walkington 2003 and Shewchuk's
//!   "Terminator", so refinement always ends; the minimum angle holds for any bound up
//!   to 20.7° except at input angles under 60° (those triangles are counted), and 30°–33°
//!   work on typical inputs.
//!
//! - Sizing ([`sizing`]): PyMesh's refine_triangulation.py rule, triangles small near
//!   the boundary and growing away from it.
//!
//! Every topological decision is an exact predicate ([`pred`]: Shewchuk's adaptive
//! orient2d and incircle); Steiner points are rounded constructions. Output is
//! deterministic (one thread, fixed order).
//!
//! Why not spade (the design card's crate): refinement here needs hole seeds and region
//! bounds applied before refining, per-region area limits, a no-boundary-split mode,
//! Shewchuk's small-angle rules with the skipped triangles reported, and segment markers
//! carried through splits; spade has one global area bound and parity-based holes. Own
//! flat arrays also meet the speed targets (1M-point Delaunay, refinement at 1M
//! triangles/s). Triangle itself is not free software and is neither wrapped nor ported.

pub mod angles;
pub mod cdt;
pub mod domain;
pub mod mesh;
pub mod pred;
pub mod refine;
pub mod sizing;
pub mod sort;
pub mod tri;
pub mod triangle;

pub use angles::SmallAngle;
pub use mesh::{Frame, to_mesh, triangle_from_mesh, triangle_from_plc};
pub use sizing::{BoundarySizing, SizingInfo, boundary_sizing, refine_by_boundary_distance};
pub use triangle::{Algorithm, Region, Triangle, TriangleInfo, TriangleOutput, Voronoi};

/// Why a triangulation cannot be made.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TriangleError {
    /// The input spans no area.
    #[error("degenerate input: {0}")]
    Degenerate(String),
    /// The input is malformed.
    #[error("invalid input: {0}")]
    Invalid(String),
    /// A broken invariant (a bug): reported, never a wrong mesh.
    #[error("internal error of the triangulation: {0}")]
    Internal(String),
}
