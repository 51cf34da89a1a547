//! The one integration-test binary of the CLI (one module per concern).

mod attribute;
mod boolean;
mod cleanup;
mod common;
mod corpus;
mod errors;
mod fem;
mod generate;
mod generated;
mod help;
mod highlight;
mod hull;
mod info;
mod pipelines;
mod planar;
mod quality;
mod query;
mod roundtrip;
mod solid;
mod tetrahedralize;
mod triangulate;
mod wires;
