//! `pymesh-wires`: PyMesh's wires package (reference pymesh-docs.txt §2.1.5, §2.2.4;
//! algorithms in pymesh-anchor.md §4).
//!
//! - [`network`]: `WireNetwork` and its methods (bbox, centroid, lengths, neighbours,
//!   trim, filters, scale, offset, centring), attributes;
//! - [`symmetry`]: `compute_symmetry_orbits` (reflective and cubic, vertex and edge);
//! - [`inflate`]: Hart's inflation into a closed mesh, with robust joints;
//! - [`periodic`]: inflation of a periodic unit cell, clipped exactly to its box;
//! - [`tile`]: `tile_with_guide_bbox`, `tile_with_guide_mesh` (hex, quad, tet, triangle
//!   guides), mixed patterns;
//! - [`parameters`]: PyMesh's `Parameters` (thickness and offset per symmetry orbit,
//!   DOF layouts, modifier/DOF JSON files);
//! - [`from_mesh`]: `mesh_to_wire.py` (primal and dual graphs of a mesh).

pub mod from_mesh;
pub mod inflate;
pub mod network;
pub mod parameters;
pub mod periodic;
pub mod symmetry;
pub mod tile;

pub use inflate::{InflateInfo, InflateOptions, Thickness, inflate};
pub use network::{Network, WireAttribute};
pub use symmetry::{Orbits, compute_symmetry_orbits};

/// Why a wire operation failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum WireError {
    /// The input (network, thickness, option, guide mesh) is not valid.
    #[error("{0}")]
    Invalid(String),
    /// Nothing is left to work on.
    #[error("{0}")]
    Empty(String),
    /// A unit cell that cannot be inflated periodically, and why.
    #[error("not a periodic unit cell: {0}")]
    NotPeriodic(String),
    /// A parameter file or value that does not fit the network.
    #[error("parameters: {0}")]
    Parameters(String),
    /// A broken invariant (a bug: please report the input).
    #[error("internal error: {0}")]
    Internal(String),
}
