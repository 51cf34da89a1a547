//! `pymesh-core`: the mesh data model shared by every pymesh crate.
//!
//! A [`Mesh`] is PyMesh's model — plain arrays, one element per row:
//! `vertices` (#V×dim, flat), `faces` (#F×3 triangles or #F×4 quads, flat),
//! `voxels` (#C×4 tets or #C×8 hexes, flat) and named [`Attribute`]s kept in a
//! `BTreeMap` so that every iteration order that reaches an output is deterministic.
//!
//! Connectivity (edges, adjacency, components) is never stored in the mesh; the
//! functions of [`topology`] compute it on demand into flat arrays.
//!
//! Geometric decisions (is this face degenerate? is this tet inverted?) use exact
//! predicates ([`predicates`]): adaptive floating point with an exact fallback,
//! never an epsilon.

pub mod attribute;
pub mod data;
pub mod error;
pub mod geometry;
pub mod mesh;
pub mod predicates;
pub mod progress;
pub mod stats;
pub mod topology;
pub mod volume;
pub mod weld;

pub use attribute::{Attribute, Domain};
pub use data::{Facet, Matrix, Plc, Region, WireNetwork};
pub use error::MeshError;
pub use mesh::Mesh;
pub use progress::Progress;
