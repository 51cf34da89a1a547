//! Arguments of the 2D meshing commands (`triangulate`).

use std::path::PathBuf;

use clap::{Args, ValueEnum};

use crate::cli::{InputFormat, OutputArgs};

pub const TRIANGULATE_AFTER: &str = "\
Meshes a 2D domain with PyMesh's `triangle` options (a clean-room kernel, not Shewchuk's
Triangle). INPUT is a .poly PSLG (points, segments, holes, regional attributes and area
bounds), a point set (.node without .ele, .dmat of n×2 or n×3, a mesh without faces), a
.wire (its edges become segments), or a 2D / planar 3D mesh: its triangles are refined
(the boundary is kept, the region it covers is the domain; with --max-areas every input
edge is kept and each input triangle gets its own bound).

Guarantees: every input segment is a union of output edges (split only when splitting is
allowed); holes are empty; every decision is an exact predicate; refinement always ends
(concentric-shell splitting at small input angles, Shewchuk's and Miller-Pav-Walkington's
rules for the triangles there, a Steiner budget last). The measured minimum angle is at
least --min-angle for any bound up to 20.7 degrees, except in triangles at input angles
under 60 degrees (counted: num_small_angle_skips; listed: small_input_angles); 30-33 degrees
work on typical inputs. Points alone are meshed over their convex hull.

Output attributes: `region` (face: the regional attribute) when the input has regions,
`vertex_marker` and `face_edge_marker` (face x 3, side k = edge (f[k], f[k+1])) when it has
boundary markers. --voronoi writes the Voronoi diagram of the output vertices: .json
(voronoi_vertices, voronoi_edges with -1 for the far end of an infinite ray, as PyMesh,
ray_directions) or .wire/.obj (finite edges only).
Report: num_vertices, num_faces, num_steiner_points, num_segment_splits, min_angle (achieved),
num_triangles_below_min_angle, num_small_angle_skips, small_input_angles, num_holes_removed,
num_regions_applied, num_segment_crossings, num_duplicated_points, steiner_cap_reached.

Examples:
  pymesh triangulate A.poly -o A.ply --min-angle 30 --report -
  pymesh triangulate square_circle_hole.poly -o mesh.msh --max-area 0.05
  pymesh triangulate outline.wire -o fill.obj --auto-hole-detection
  pymesh triangulate points.dmat -o delaunay.ply --min-angle 0 --voronoi cells.json
  pymesh triangulate part.ply -o finer.ply --max-area 0.001 --no-split-boundary";

/// Triangle's Delaunay algorithms (accepted for compatibility; one kernel serves all).
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum AlgorithmArg {
    DivideAndConquer,
    Sweepline,
    Incremental,
}

/// Options of `triangulate`.
#[derive(Debug, Args)]
pub struct TriangulateArgs {
    /// The domain (`-` = stdin).
    #[arg(value_name = "INPUT")]
    pub input: PathBuf,
    /// Lower bound on triangle angles, degrees (0: no quality refinement).
    #[arg(long, default_value_t = 20.0, value_name = "DEGREES")]
    pub min_angle: f64,
    /// Maximum triangle area (default: unbounded).
    #[arg(long, value_name = "AREA")]
    pub max_area: Option<f64>,
    /// Per-triangle area bounds from this face attribute of an input mesh (<= 0: none).
    #[arg(long, value_name = "ATTR")]
    pub max_areas: Option<String>,
    /// Hole seed points, as x y pairs (`--holes 0.5 0.5 2 2`).
    #[arg(long, num_args = 2.., value_name = "X Y", allow_negative_numbers = true)]
    pub holes: Vec<f64>,
    /// Holes from the winding numbers of the oriented segments (winding 0 = hole).
    #[arg(long)]
    pub auto_hole_detection: bool,
    /// Keep every triangle of the convex hull (the hull becomes a boundary).
    #[arg(long)]
    pub keep_convex_hull: bool,
    /// Conforming Delaunay: split segments until every triangle is Delaunay.
    #[arg(long)]
    pub conforming_delaunay: bool,
    /// Never split segments on the domain's boundary (the angle bound may then fail there).
    #[arg(long)]
    pub no_split_boundary: bool,
    /// Maximum number of Steiner points (default: unbounded).
    #[arg(long, visible_alias = "max-num-steiner-points", value_name = "N")]
    pub max_steiner: Option<usize>,
    /// Triangle's Delaunay algorithm (accepted for compatibility).
    #[arg(long, value_enum, default_value = "divide-and-conquer")]
    pub algorithm: AlgorithmArg,
    /// PyMesh's verbosity (0-4); the report says what happened, so it only adds -v output.
    #[arg(long, default_value_t = 0, value_name = "LEVEL")]
    pub verbosity: u8,
    /// Also write the Voronoi diagram of the output vertices (.json, .wire or .obj).
    #[arg(long, value_name = "PATH")]
    pub voronoi: Option<PathBuf>,
    /// Input format override.
    #[command(flatten)]
    pub format: InputFormat,
    /// Output.
    #[command(flatten)]
    pub out: OutputArgs,
}

pub const RETRIANGULATE_AFTER: &str = "\
Retriangulates a planar mesh (PyMesh's retriangulate.py): the mesh's triangles (a 2D mesh,
or a 3D mesh whose vertices lie exactly in one plane, returned in that plane) are refined
until none is larger than --max-area, with triangulate's exact kernel; the boundary is
kept (split only where --no-split-boundary allows), the area covered does not change.

--boundary-sizing is PyMesh's refine_triangulation.py: small triangles at the boundary,
growing away from it. The target edge length at distance d from the boundary is
clamp(d/tol, 0.1, 1)·tol (tol = --tolerance, default the bounding-box diagonal / 20), and
each triangle is refined until its area is at most that of the equilateral triangle of
the target edge at its centroid. With --max-area too, both bounds hold.

Report as triangulate's, plus `sizing` (tolerance, num_boundary_edges, num_oversized:
triangles left above their bound, 0 unless the Steiner budget ran out).

Examples:
  pymesh retriangulate plate.ply -o fine.ply --max-area 0.01
  pymesh retriangulate face.obj -o fine.obj -a 0.5 --no-split-boundary --no-steiner-points
  pymesh retriangulate plate.ply -o graded.ply --boundary-sizing
  pymesh retriangulate plate.ply -o graded.ply --boundary-sizing --tolerance 0.05";

/// Options of `retriangulate`.
#[derive(Debug, Args)]
pub struct RetriangulateArgs {
    /// The planar triangle mesh (`-` = stdin).
    #[arg(value_name = "MESH")]
    pub input: PathBuf,
    /// Largest triangle area.
    #[arg(
        long,
        short = 'a',
        value_name = "AREA",
        required_unless_present = "boundary_sizing"
    )]
    pub max_area: Option<f64>,
    /// Grade the triangles by their distance to the boundary (refine_triangulation.py).
    #[arg(long)]
    pub boundary_sizing: bool,
    /// The sizing tolerance: target edge lengths lie in [0.1·TOL, TOL] (default: the
    /// bounding-box diagonal / 20).
    #[arg(long, value_name = "TOL", requires = "boundary_sizing")]
    pub tolerance: Option<f64>,
    /// Lower bound on triangle angles, degrees (0: no quality refinement).
    #[arg(long, default_value_t = 20.0, value_name = "DEGREES")]
    pub min_angle: f64,
    /// Never split the boundary's segments.
    #[arg(long)]
    pub no_split_boundary: bool,
    /// Add no Steiner points (only the mesh's own vertices are used).
    #[arg(long)]
    pub no_steiner_points: bool,
    /// Input format override.
    #[command(flatten)]
    pub format: InputFormat,
    /// Output.
    #[command(flatten)]
    pub out: OutputArgs,
}
