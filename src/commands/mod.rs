//! One module per subcommand; `run` dispatches.

mod attribute;
mod boolean;
mod check;
mod cleanup;
mod convert;
mod fem;
mod generate;
mod generated;
mod highlight;
mod hull;
mod info;
mod planar;
mod query;
mod solid;
mod tetrahedralize;
mod triangulate;
pub(crate) mod wires;

use anyhow::{Context, Result};

use crate::Status;
use crate::cli::{Cli, Command};

/// Runs the parsed command line.
pub fn run(cli: Cli) -> Result<Status> {
    if let Some(n) = cli.global.threads {
        anyhow::ensure!(n >= 1, "--threads must be at least 1");
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build_global()
            .context("cannot start the thread pool")?;
    }
    let g = &cli.global;
    match cli.command {
        Command::Generate(args) => generate::run(g, args),
        Command::Info(args) => info::run(g, args),
        Command::Check(args) => check::run(g, args),
        Command::Convert(args) => convert::run(g, args),
        Command::Attribute(args) => attribute::run(g, args),
        Command::Highlight(args) => highlight::run(g, args),
        Command::RemoveNan(args) => cleanup::remove_nan(g, args),
        Command::RemoveIsolatedVertices(args) => cleanup::remove_isolated(g, args),
        Command::RemoveDuplicatedVertices(args) => cleanup::remove_duplicated_vertices(g, args),
        Command::RemoveDuplicatedFaces(args) => cleanup::remove_duplicated_faces(g, args),
        Command::Separate(args) => cleanup::separate(g, args),
        Command::Merge(args) => cleanup::merge(g, args),
        Command::SelfIntersections(args) => boolean::self_intersections(g, args),
        Command::ResolveSelfIntersection(args) => boolean::resolve(g, args),
        Command::Boolean(args) => boolean::boolean(g, args),
        Command::Csg(args) => boolean::csg_tree(g, args),
        Command::SelfUnion(args) => boolean::self_union(g, args),
        Command::OuterHull(args) => solid::outer_hull(g, args),
        Command::Cells(args) => solid::cells(g, args),
        Command::Minkowski(args) => solid::minkowski(g, args),
        Command::Offset(args) => planar::offset(g, args),
        Command::Hull(args) => hull::run(g, args),
        Command::Winding(args) => query::winding(g, args),
        Command::Distance(args) => query::distance(g, args),
        Command::Slice(args) => query::slice(g, args),
        Command::Diff(args) => query::diff(g, args),
        Command::Assemble(args) => fem::assemble(g, args),
        Command::Solve(args) => fem::solve(g, args),
        Command::Geodesic(args) => fem::geodesic(g, args),
        Command::Smooth(args) => fem::smooth(g, args),
        Command::Triangulate(args) => triangulate::run(g, args),
        Command::Tetrahedralize(args) => tetrahedralize::run(g, args),
        Command::Retriangulate(args) => triangulate::retriangulate(g, args),
        Command::Submesh(args) => cleanup::submesh(g, args),
        Command::TetBoundary(args) => cleanup::tet_boundary(g, args),
        Command::Transform(args) => cleanup::transform(g, args),
        Command::Collapse(args) => cleanup::collapse(g, args),
        Command::RemoveDegeneratedTriangles(args) => cleanup::remove_degenerated(g, args),
        Command::RemoveObtuseTriangles(args) => cleanup::remove_obtuse(g, args),
        Command::Fix(args) => cleanup::fix(g, args),
        Command::Remesh(args) => cleanup::remesh(g, args),
        Command::Split(args) => cleanup::split(g, args),
        Command::Subdivide(args) => cleanup::subdivide(g, args),
        Command::QuadToTri(args) => cleanup::quad_to_tri(g, args),
        Command::HexToTet(args) => cleanup::hex_to_tet(g, args),
        Command::TetToHex(args) => cleanup::tet_to_hex(g, args),
        Command::Wire(w) => wires::wire(g, w),
        Command::Inflate(args) => wires::inflate(g, args),
        Command::Tile(args) => wires::tile_cmd(g, args),
        Command::Completions(args) => generated::completions(args),
        Command::Man(args) => generated::man(args),
    }
}
