//! Arguments of the tetrahedral meshing commands (`tetrahedralize`).

use std::path::PathBuf;

use clap::Args;

use crate::cli::{InputFormat, OutputArgs};

pub const TETRAHEDRALIZE_AFTER: &str = "\
Tetrahedralizes a point set exactly (PyMesh's tetrahedralize / tetgen on points, a
clean-room kernel: neither TetGen nor CGAL): the Delaunay tetrahedralization of the points,
built by Bowyer-Watson insertion in a biased randomized Hilbert order. Every decision is an
exact predicate; cospherical and coplanar points (lattices, spheres, flat hulls) are decided
by symbolic perturbation, so there is no tolerance and no failure on degenerate input.
Duplicated points are inserted once (the others stay in the output unreferenced, so vertex
indices match the input).

INPUT is a point set: a mesh file without faces (PLY/OBJ/OFF vertices, .node without .ele),
a .dmat of n x 3, or, with --points, any mesh (its vertices). Surface meshes and .poly/.smesh
PLCs (constrained tetrahedralization) are not supported yet: give --points to tetrahedralize
their vertices.

Output: the tets (positively oriented) and the convex hull as the boundary faces; .msh,
.mesh, .node/.ele, .vtk, .ply. Report: num_vertices, num_tets, num_hull_faces,
num_duplicated_points, volume (sum of tet volumes) and hull_volume (from the hull faces),
min/max dihedral angle (degrees), radius_edge_ratio (min, mean, max).

Examples:
  pymesh tetrahedralize cloud.ply -o cloud.msh --report -
  pymesh tetrahedralize bunny.obj --points -o bunny_delaunay.mesh
  pymesh tetrahedralize points.dmat -o cells.node";

/// Options of `tetrahedralize`.
#[derive(Debug, Args)]
pub struct TetrahedralizeArgs {
    /// The point set (`-` = stdin).
    #[arg(value_name = "INPUT")]
    pub input: PathBuf,
    /// Tetrahedralize the input's vertices, ignoring its faces and cells.
    #[arg(long)]
    pub points: bool,
    /// Input format override.
    #[command(flatten)]
    pub format: InputFormat,
    /// Output.
    #[command(flatten)]
    pub out: OutputArgs,
}
