//! The command line: global options and one variant per subcommand.

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Args, CommandFactory, Parser, Subcommand, ValueEnum};

use crate::cli_boolean as cb;
use crate::cli_cleanup as cc;
use crate::cli_query as cq;
use crate::cli_tet as ctet;
use crate::cli_triangle as ct;

const ABOUT: &str = "PyMesh's geometry-processing toolkit in one binary: mesh files in and out, \
a JSON report per command.";

const AFTER: &str = "\
Examples:
  pymesh generate icosphere --refinement-order 3 -o ball.ply
  pymesh info ball.ply --extended --pretty
  pymesh generate box -o - --format ply | pymesh convert - --input-format ply -o box.obj
  pymesh check box.obj --closed --manifold --oriented
  pymesh attribute box.obj -o box.ply --add vertex_normal,face_area
  pymesh highlight boundary-edges scan.obj -o scan.ply

Exit codes: 0 success, 1 a check answered no, 2 error.
Use `-` for stdin/stdout; formats come from --format/--input-format, the extension, or (stdin) the content.";

/// The whole command line.
#[derive(Debug, Parser)]
#[command(name = "pymesh", version, about = ABOUT, after_help = AFTER, propagate_version = true, max_term_width = 100)]
pub struct Cli {
    /// Global options.
    #[command(flatten)]
    pub global: Global,
    /// The command.
    #[command(subcommand)]
    pub command: Command,
}

/// Options every command takes.
#[derive(Debug, Args, Clone)]
#[command(next_help_heading = "Global options")]
pub struct Global {
    /// Print less (no warnings, no progress, no check summary).
    #[arg(short, long, global = true)]
    pub quiet: bool,
    /// Print more about what is done (repeatable).
    #[arg(short, long, global = true, action = clap::ArgAction::Count)]
    pub verbose: u8,
    /// Worker threads (default: all cores). Output is identical for any value.
    #[arg(short = 'j', long, global = true, value_name = "N")]
    pub threads: Option<usize>,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Generate a procedural mesh (box, icosphere, cylinder, tube, tetrahedron, dodecahedron).
    #[command(subcommand)]
    Generate(Generate),
    /// Print PyMesh's meshstat report of each mesh as JSON.
    #[command(after_help = INFO_AFTER)]
    Info(InfoArgs),
    /// Check mesh properties; exit 0 when all hold, 1 when one fails.
    #[command(after_help = CHECK_AFTER)]
    Check(CheckArgs),
    /// Convert between formats, keeping attributes where the output format can hold them.
    #[command(after_help = CONVERT_AFTER)]
    Convert(ConvertArgs),
    /// Add, convert, import, rename and remove attributes; --list the predefined ones.
    #[command(after_help = ATTRIBUTE_AFTER, allow_negative_numbers = true)]
    Attribute(AttributeArgs),
    /// Mark what is wrong with a mesh as per-element attributes (PyMesh's highlight_*.py).
    #[command(after_help = HIGHLIGHT_AFTER)]
    Highlight(HighlightArgs),
    /// Replace NaN/infinite vertex coordinates by their neighbours' mean.
    #[command(after_help = cc::REMOVE_NAN_AFTER)]
    RemoveNan(cc::RemoveNanArgs),
    /// Remove vertices no face or voxel uses.
    #[command(after_help = cc::REMOVE_ISOLATED_AFTER)]
    RemoveIsolatedVertices(cc::RemoveIsolatedArgs),
    /// Merge vertices at the same place (or within --tol), keeping the most important.
    #[command(after_help = cc::REMOVE_DUPLICATED_VERTICES_AFTER)]
    RemoveDuplicatedVertices(cc::RemoveDuplicatedVerticesArgs),
    /// Remove duplicated faces by PyMesh's dominant-orientation rule (or fins only).
    #[command(after_help = cc::REMOVE_DUPLICATED_FACES_AFTER)]
    RemoveDuplicatedFaces(cc::RemoveDuplicatedFacesArgs),
    /// Split a mesh into its connected components (one file each, or --highlight).
    #[command(after_help = cc::SEPARATE_AFTER)]
    Separate(cc::SeparateArgs),
    /// Concatenate meshes, recording which input each element came from.
    #[command(after_help = cc::MERGE_AFTER)]
    Merge(cc::MergeArgs),
    /// Extract listed faces (or voxels) grown by rings of neighbours.
    #[command(after_help = cc::SUBMESH_AFTER)]
    Submesh(cc::SubmeshArgs),
    /// The boundary surface of a tet or hex mesh.
    #[command(after_help = cc::TET_BOUNDARY_AFTER)]
    TetBoundary(cc::TetBoundaryArgs),
    /// Scale, rotate (about the bounding-box centre) and translate.
    #[command(after_help = cc::TRANSFORM_AFTER)]
    Transform(cc::TransformArgs),
    /// Collapse short edges, shortest first, keeping the surface manifold (and features).
    #[command(after_help = cc::COLLAPSE_AFTER)]
    Collapse(cc::CollapseArgs),
    /// Repair a scanned or CAD surface: PyMesh's fix_mesh.py pipeline.
    #[command(after_help = cc::FIX_AFTER)]
    Fix(cc::FixArgs),
    /// Isotropic remeshing to a target edge length, projected onto the input.
    #[command(after_help = cc::REMESH_AFTER)]
    Remesh(cc::RemeshArgs),
    /// Remove exactly degenerate triangles (no new vertices, exact predicates).
    #[command(after_help = cc::REMOVE_DEGENERATED_AFTER)]
    RemoveDegeneratedTriangles(cc::RemoveDegeneratedArgs),
    /// Split triangles with a corner above a maximum angle.
    #[command(after_help = cc::REMOVE_OBTUSE_AFTER)]
    RemoveObtuseTriangles(cc::RemoveObtuseArgs),
    /// Split edges longer than a length until none is left.
    #[command(after_help = cc::SPLIT_AFTER)]
    Split(cc::SplitArgs),
    /// Subdivide triangles 1-to-4, simple or Loop.
    #[command(after_help = cc::SUBDIVIDE_AFTER)]
    Subdivide(cc::SubdivideArgs),
    /// Split quads into triangles.
    #[command(after_help = cc::QUAD_TO_TRI_AFTER)]
    QuadToTri(cc::QuadToTriArgs),
    /// Split hexes into tets (6 or 24 per hex).
    #[command(after_help = cc::HEX_TO_TET_AFTER)]
    HexToTet(cc::HexToTetArgs),
    /// Split tets into hexes (4 per tet).
    #[command(after_help = cc::TET_TO_HEX_AFTER)]
    TetToHex(cc::TetToHexArgs),
    /// List the pairs of faces that intersect (exact; touching at shared elements is not).
    #[command(after_help = cb::SELF_INTERSECTIONS_AFTER)]
    SelfIntersections(cb::SelfIntersectionsArgs),
    /// Split faces along their intersections so they meet only at vertices and edges.
    #[command(after_help = cb::RESOLVE_AFTER)]
    ResolveSelfIntersection(cb::ResolveArgs),
    /// Union, intersection, difference or symmetric difference of two meshes, exactly.
    #[command(after_help = cb::BOOLEAN_AFTER)]
    Boolean(cb::BooleanArgs),
    /// Evaluate a CSG tree of meshes (PyMesh's CSGTree JSON) in one arrangement.
    #[command(after_help = cb::CSG_AFTER)]
    Csg(cb::CsgArgs),
    /// Union of a mesh with itself: resolve self-intersections and overlapping shells.
    #[command(after_help = cb::SELF_UNION_AFTER)]
    SelfUnion(cb::SelfUnionArgs),
    /// The outer hull of a mesh (its outermost layer, or every layer), exactly.
    #[command(after_help = cb::OUTER_HULL_AFTER)]
    OuterHull(cb::OuterHullArgs),
    /// Partition space into the cells a mesh's faces bound, with winding numbers.
    #[command(after_help = cb::CELLS_AFTER)]
    Cells(cb::CellsArgs),
    /// Offset a 2D region by a distance (round joins), through the exact 2D engine.
    #[command(after_help = cb::OFFSET_AFTER)]
    Offset(cb::OffsetArgs),
    /// Mesh a 2D domain (PSLG, points, polylines, a mesh) with Triangle's options, exactly.
    #[command(after_help = ct::TRIANGULATE_AFTER, allow_negative_numbers = true)]
    Triangulate(ct::TriangulateArgs),
    /// Refine a planar triangle mesh under an area bound (PyMesh's retriangulate.py).
    #[command(after_help = ct::RETRIANGULATE_AFTER)]
    Retriangulate(ct::RetriangulateArgs),
    /// Tetrahedralize a point set: the exact Delaunay tetrahedralization.
    #[command(after_help = ctet::TETRAHEDRALIZE_AFTER)]
    Tetrahedralize(ctet::TetrahedralizeArgs),
    /// Minkowski sum of a closed mesh with a polyline, exactly.
    #[command(after_help = cb::MINKOWSKI_AFTER)]
    Minkowski(cb::MinkowskiArgs),
    /// Exact convex hull (2D or 3D) of a mesh's vertices or a point set.
    #[command(after_help = HULL_AFTER)]
    Hull(HullArgs),
    /// Wire networks: info, trim, scale, center, symmetry orbits, from-mesh.
    #[command(subcommand, after_help = crate::commands::wires::WIRE_AFTER)]
    Wire(crate::commands::wires::Wire),
    /// Inflate a wire network into a closed triangle mesh (Hart's joints and pipes).
    #[command(after_help = crate::commands::wires::INFLATE_AFTER)]
    Inflate(crate::commands::wires::InflateArgs),
    /// Tile a wire pattern over a box or a guide mesh; --inflate to get the mesh.
    #[command(after_help = crate::commands::wires::TILE_AFTER, allow_negative_numbers = true)]
    Tile(crate::commands::wires::TileArgs),
    /// Generalised winding numbers of a mesh at query points (fast or --exact).
    #[command(after_help = cq::WINDING_AFTER)]
    Winding(cq::WindingArgs),
    /// Squared distance, closest face and closest point of a mesh per query point.
    #[command(after_help = cq::DISTANCE_AFTER)]
    Distance(cq::DistanceArgs),
    /// Planar cross-sections of a mesh as closed polylines.
    #[command(after_help = cq::SLICE_AFTER, allow_negative_numbers = true)]
    Slice(cq::SliceArgs),
    /// Volume of the symmetric difference of two solids (sampled and exact).
    #[command(after_help = cq::DIFF_AFTER)]
    Diff(cq::DiffArgs),
    /// Assemble a FEM matrix (PyMesh's Assembler) to Matrix Market, .npz or .dmat.
    #[command(after_help = ASSEMBLE_AFTER)]
    Assemble(AssembleArgs),
    /// Solve a sparse linear system A X = B (PyMesh's SparseSolver).
    #[command(after_help = SOLVE_AFTER)]
    Solve(SolveArgs),
    /// Geodesic distance from a vertex by the heat method (PyMesh's geodesic.py).
    #[command(after_help = GEODESIC_AFTER)]
    Geodesic(GeodesicArgs),
    /// Implicit mean-curvature flow (PyMesh's mean_curvature_flow.py).
    #[command(after_help = SMOOTH_AFTER)]
    Smooth(SmoothArgs),
    /// Print a shell completion script (generates completions/).
    #[command(hide = true)]
    Completions(CompletionsArgs),
    /// Write man pages into a directory (generates man/).
    #[command(hide = true)]
    Man(ManArgs),
}

const INFO_AFTER: &str = "\
Keys follow PyMesh's meshstat.py: num_vertices, num_faces, num_voxels, bbox_min, bbox_max,
edge length / area / volume statistics (ave_, min_, p25_, median_, p75_, p90_, p95_, max_,
bad_ counts non-finite values), total_area, volume_estimation; with --extended components,
isolated/duplicated vertices, duplicated and degenerate faces, boundary edges and loops,
inverted elements, oriented, closed, vertex/edge manifold, Euler characteristic.
With --quality, `quality` holds for the voxels of a volume mesh, else the faces, the statistics
(min, max, mean, p5, p50, p95 of the finite values, count, undefined) of each quality measure
of PyMesh's distortion.py defined there: face_aspect_ratio, face_edge_ratio,
face_radius_edge_ratio, face_radius_ratio, face_min_angle, face_max_angle, face_amips,
face_symmetric_dirichlet; voxel_edge_ratio, voxel_radius_edge_ratio, voxel_radius_ratio,
voxel_min/max_dihedral_angle, voxel_amips, voxel_symmetric_dirichlet (null where not defined,
e.g. triangle measures on quads).
Flat 3D meshes (every z exactly 0) are reported as 2D, as PyMesh's meshstat does.
Files that hold no mesh get their own counts (`kind`: plc for .poly/.smesh, wire for .wire,
matrix for .dmat). One input prints one object, several print an array.

Examples:
  pymesh info bunny.obj
  pymesh info bunny.obj --extended --pretty
  pymesh info brain.1.node --quality --pretty          # tet quality statistics
  pymesh info brain.1.node                             # reads brain.1.ele/.face too
  cat part.stl | pymesh info - --input-format stl
  pymesh info a.ply b.ply --require closed,manifold   # exit 1 unless both hold";

const CHECK_AFTER: &str = "\
With no property flags the mesh is only read and validated.
Each failed property is printed as `<property>: no (...)` on stdout.

Examples:
  pymesh check part.stl --closed --manifold --oriented
  pymesh check scan.ply --no-degenerated-faces -q && echo clean";

const CONVERT_AFTER: &str = "\
Binary and double precision by default where the format has both (as PyMesh's save_mesh);
--ascii and --float change that. Attributes survive in PLY and MSH; MEDIT keeps references,
TetGen markers and regions; what the output cannot hold is dropped with a warning.

Examples:
  pymesh convert bunny.obj -o bunny.ply
  pymesh convert part.stl -o part.ply --ascii --float
  pymesh convert flat.obj -o flat.ply --drop-zero-dim
  pymesh convert box.ply -o box.msh --msh-version 4.1
  pymesh convert brain.1.ele -o brain.mesh             # reads brain.1.node/.ele/.face
  cat a.off | pymesh convert - --input-format off -o - --format stl > a.stl";

const ATTRIBUTE_AFTER: &str = "\
Operations run in this order, whatever the order on the command line:
  1. --import FILE --name N --domain D   a .dmat (any width) or .csv/.txt of numbers, one row
                                          per element (comma or whitespace separated, # comments)
  2. --add NAME[,NAME...] / --all        predefined attributes (--list shows them); --all
                                          skips, with a note, those not defined on this mesh
  3. --formula EXPR --name N --domain D  per-element formula over x, y, z (vertex position or
                                          element centroid), index, pi, e, attributes by name
                                          or name[k]; + - * / ^, sin cos tan asin acos atan
                                          atan2 sqrt abs exp log floor ceil pow min max
  4. --convert NAME --to D [--as NEW]    move an attribute (stored or predefined) to vertices,
                                          faces or voxels by PyMesh's averaging; the result is
                                          NAME with its domain prefix replaced (vertex_x ->
                                          face_x), else <D>_NAME, unless --as names it
  5. --rename OLD=NEW (repeatable)
  6. --remove NAME (repeatable)
--import and --formula share --name and --domain, so one run takes one of them (pipe two runs
to use both). Attributes are saved by PLY and MSH; other formats drop them with a warning. PLY
stores each as a property of its element without the element's prefix (vertex_w as vertex
property w), so give names their prefix (vertex_, face_, voxel_) to read them back unchanged.
The report (--report) lists every attribute of the output with its domain, width, the number
of elements where it is undefined (NaN/infinite, or a zero unit vector), and the min, max and
mean of its finite values.

Examples:
  pymesh attribute --list
  pymesh attribute bunny.obj -o bunny.ply --add vertex_normal,vertex_mean_curvature
  pymesh attribute part.ply -o part.ply --all --report -
  pymesh attribute ball.ply -o ball.ply --convert vertex_gaussian_curvature --to face
  pymesh attribute ball.ply -o ball.ply --formula 'x^2 + y^2' --name vertex_r2 --domain vertex
  pymesh attribute ball.ply -o ball.ply --import weights.csv --name face_weight --domain face
  pymesh attribute ball.ply -o ball.ply --rename vertex_r2=vertex_rr --remove vertex_normal";

const HIGHLIGHT_AFTER: &str = "\
Each kind writes flags (1 or 0) or signs under the attribute names of PyMesh's scripts:
  boundary-edges      boundary_vertices (vertex), boundary_faces (face: has a boundary edge)
  boundary-vertices   boundary_vertices (vertex)
  degenerate-faces    degenerated_faces (face: repeated index or exactly collinear points),
                      degenerated (vertex)
  non-manifold        faces_adj_nonmanifold_edge, faces_adj_nonmanifold_vertex (face),
                      vertex_manifold (vertex, 1 = manifold), edge_manifold (face x corners,
                      1 = side (i, i+1) has at most two faces)
  non-oriented-edges  non_oriented (vertex: end of an edge two faces traverse the same way)
  zero-area-faces     zero_faces (vertex of a face of area exactly 0), zero_area_faces (face)
  inverted-tets       orientation (voxel: +1 positive volume, 0 flat, -1 inverted)
  delaunay            delaunay (voxel: +1 strictly locally Delaunay, 0 cospherical, -1 not:
                      a neighbour's opposite vertex is inside the circumsphere, or the tet is flat)
  self-intersections  is_self_intersecting (face: in some intersecting pair), intersecting_faces
                      (face: 1-based index of its first pair in `self-intersections`' list, 0 none)
Every decision is exact (orient3d, insphere, collinearity); no tolerance. Surface kinds look at
the faces (a volume mesh's boundary surface). The report (--report) gives the counts, and
percentages for delaunay; -v prints them on stderr. PLY and MSH keep the attributes; PLY stores
each as a property of its element, so reading it back adds the element's prefix
(vertex_boundary_vertices), as PyMesh's loader does.

Examples:
  pymesh highlight boundary-edges scan.obj -o scan.ply
  pymesh highlight non-manifold part.stl -o part.ply --report -
  pymesh highlight delaunay brain.1.node -o brain.msh -v";

/// The mesh input of a command: a path or `-`, and an optional format override.
#[derive(Debug, Args, Clone)]
pub struct InputFormat {
    /// Input format (default: from the extension; for stdin, sniffed from the content).
    #[arg(long, value_name = "FORMAT")]
    pub input_format: Option<String>,
}

/// Where and how a command writes its mesh.
#[derive(Debug, Args, Clone)]
#[command(next_help_heading = "Output")]
pub struct OutputArgs {
    /// Output file, `-` for stdout. Written atomically.
    #[arg(short, long, value_name = "PATH")]
    pub output: PathBuf,
    /// Output format (default: from the output extension; required for stdout).
    #[arg(short = 'f', long, value_name = "FORMAT")]
    pub format: Option<String>,
    /// Write the text encoding of a format that has a binary one (PLY, STL).
    #[arg(long)]
    pub ascii: bool,
    /// Write 32-bit floats instead of doubles.
    #[arg(long)]
    pub float: bool,
    /// Draco (.drc) position quantization in bits (default: none, positions stored losslessly).
    #[arg(long, value_name = "BITS", value_parser = clap::value_parser!(u32).range(1..=30))]
    pub quantization: Option<u32>,
    /// Gmsh version for .msh output: 2.2 (PyMesh's) or 4.1.
    #[arg(long, default_value = "2.2", value_name = "VERSION", value_parser = ["2.2", "4.1"])]
    pub msh_version: String,
    /// Write the JSON report of the command to PATH (`-` = stdout, when the mesh goes to a file).
    #[arg(long, value_name = "PATH")]
    pub report: Option<PathBuf>,
    /// Pretty-print the report.
    #[arg(long)]
    pub pretty: bool,
    /// Add timings (seconds) to the report; off by default so reports are reproducible.
    #[arg(long)]
    pub timings: bool,
}

/// `pymesh generate ...`
#[derive(Debug, Subcommand)]
pub enum Generate {
    /// Axis-aligned box of cells, split into triangles/tets (or quads/hexes); adds `cell_index`.
    #[command(
        allow_negative_numbers = true,
        after_help = "\
2D when --box-min/--box-max have two numbers. Counts for m = num_samples·2^subdiv_order per axis:
3D tets 6m³ (24m³ with --keep-symmetry), hexes m³; 2D triangles 2m² (4m² symmetric), quads m².

Examples:
  pymesh generate box -o cube.ply
  pymesh generate box --box-min 0 0 0 --box-max 2 2 2 --num-samples 4 --keep-symmetry -o grid.ply
  pymesh generate box --box-min 0 0 --box-max 1 1 --num-samples 8 --using-simplex false -o quads.obj"
    )]
    Box(BoxArgs),
    /// Icosphere: a subdivided icosahedron projected to the sphere (10·4^r+2 vertices).
    #[command(
        allow_negative_numbers = true,
        after_help = "\
Examples:
  pymesh generate icosphere --refinement-order 3 -o ball.ply
  pymesh generate icosphere --radius 2 --center 0.3 0.2 0.1 --refinement-order 2 -o ball.obj"
    )]
    Icosphere(IcosphereArgs),
    /// Cylinder, or conical frustum, from p0 to p1.
    #[command(
        allow_negative_numbers = true,
        after_help = "\
Examples:
  pymesh generate cylinder --p0 0 0 0 --p1 0 0 2 --r0 1 --r1 1 -o rod.stl
  pymesh generate cylinder --p0 0 0 0 --p1 1 1 1 --r0 1 --r1 0.5 --num-segments 64 -o cone.ply"
    )]
    Cylinder(CylinderArgs),
    /// Tube: a frustum with an axial hole.
    #[command(
        allow_negative_numbers = true,
        after_help = "\
Examples:
  pymesh generate tube --p0 0 0 0 --p1 0 0 1 --r0-out 1 --r1-out 1 --r0-in 0.5 --r1-in 0.5 -o pipe.obj
  pymesh generate tube --p0 0 0 0 --p1 0 0 1 --r0-out 1 --r1-out 1 --r0-in 0.5 --r1-in 0.5 --with-quad -o pipe.ply"
    )]
    Tube(TubeArgs),
    /// Regular tetrahedron (one tet and its four faces).
    #[command(
        allow_negative_numbers = true,
        after_help = "\
Examples:
  pymesh generate tetrahedron -o tet.ply
  pymesh generate tetrahedron --edge-length 2 --center 1 1 1 -o tet.ply"
    )]
    Tetrahedron(TetrahedronArgs),
    /// Regular dodecahedron (pentagons fanned into 36 triangles).
    #[command(
        allow_negative_numbers = true,
        after_help = "\
Examples:
  pymesh generate dodecahedron -o d.obj
  pymesh generate dodecahedron --radius 2 --center 0 0 1 -o d.stl"
    )]
    Dodecahedron(DodecahedronArgs),
}

/// Options of `generate box` (PyMesh's `generate_box_mesh`).
#[derive(Debug, Args)]
pub struct BoxArgs {
    /// Min corner (2 numbers for 2D, 3 for 3D).
    #[arg(long, num_args = 2..=3, value_name = "X", allow_negative_numbers = true, default_values_t = [0.0, 0.0, 0.0])]
    pub box_min: Vec<f64>,
    /// Max corner.
    #[arg(long, num_args = 2..=3, value_name = "X", allow_negative_numbers = true, default_values_t = [1.0, 1.0, 1.0])]
    pub box_max: Vec<f64>,
    /// Cells per axis: one number for all axes, or one per axis.
    #[arg(long, num_args = 1..=3, value_name = "N", default_values_t = [1])]
    pub num_samples: Vec<usize>,
    /// Split cells so the connectivity keeps the box's reflective symmetries.
    #[arg(long)]
    pub keep_symmetry: bool,
    /// Subdivide each cell into 2^(dim·order) sub-cells first.
    #[arg(long, default_value_t = 0, value_name = "ORDER")]
    pub subdiv_order: u32,
    /// true: triangles/tets; false: quads/hexes.
    #[arg(long, default_value_t = true, action = clap::ArgAction::Set, value_name = "BOOL")]
    pub using_simplex: bool,
    /// Output.
    #[command(flatten)]
    pub out: OutputArgs,
}

/// Options of `generate icosphere`.
#[derive(Debug, Args)]
pub struct IcosphereArgs {
    /// Sphere radius.
    #[arg(long, default_value_t = 1.0)]
    pub radius: f64,
    /// Sphere centre.
    #[arg(long, num_args = 3, value_name = "X", allow_negative_numbers = true, default_values_t = [0.0, 0.0, 0.0])]
    pub center: Vec<f64>,
    /// Number of midpoint subdivisions of the icosahedron.
    #[arg(long, default_value_t = 0, value_name = "R")]
    pub refinement_order: u32,
    /// Output.
    #[command(flatten)]
    pub out: OutputArgs,
}

/// Options of `generate cylinder`.
#[derive(Debug, Args)]
pub struct CylinderArgs {
    /// Bottom centre.
    #[arg(long, num_args = 3, value_name = "X", allow_negative_numbers = true, default_values_t = [0.0, 0.0, 0.0])]
    pub p0: Vec<f64>,
    /// Top centre.
    #[arg(long, num_args = 3, value_name = "X", allow_negative_numbers = true, default_values_t = [0.0, 0.0, 1.0])]
    pub p1: Vec<f64>,
    /// Bottom radius.
    #[arg(long, default_value_t = 1.0)]
    pub r0: f64,
    /// Top radius.
    #[arg(long, default_value_t = 1.0)]
    pub r1: f64,
    /// Segments of each circle.
    #[arg(long, default_value_t = 16)]
    pub num_segments: usize,
    /// Output.
    #[command(flatten)]
    pub out: OutputArgs,
}

/// Options of `generate tube`.
#[derive(Debug, Args)]
pub struct TubeArgs {
    /// Bottom centre.
    #[arg(long, num_args = 3, value_name = "X", allow_negative_numbers = true, default_values_t = [0.0, 0.0, 0.0])]
    pub p0: Vec<f64>,
    /// Top centre.
    #[arg(long, num_args = 3, value_name = "X", allow_negative_numbers = true, default_values_t = [0.0, 0.0, 1.0])]
    pub p1: Vec<f64>,
    /// Bottom outer radius.
    #[arg(long, default_value_t = 1.0)]
    pub r0_out: f64,
    /// Top outer radius.
    #[arg(long, default_value_t = 1.0)]
    pub r1_out: f64,
    /// Bottom inner radius.
    #[arg(long, default_value_t = 0.5)]
    pub r0_in: f64,
    /// Top inner radius.
    #[arg(long, default_value_t = 0.5)]
    pub r1_in: f64,
    /// Segments of each circle.
    #[arg(long, default_value_t = 16)]
    pub num_segments: usize,
    /// Quads instead of triangles.
    #[arg(long)]
    pub with_quad: bool,
    /// Output.
    #[command(flatten)]
    pub out: OutputArgs,
}

/// Options of `generate tetrahedron`.
#[derive(Debug, Args)]
pub struct TetrahedronArgs {
    /// Edge length.
    #[arg(long, default_value_t = 1.0)]
    pub edge_length: f64,
    /// Centre.
    #[arg(long, num_args = 3, value_name = "X", allow_negative_numbers = true, default_values_t = [0.0, 0.0, 0.0])]
    pub center: Vec<f64>,
    /// Output.
    #[command(flatten)]
    pub out: OutputArgs,
}

/// Options of `generate dodecahedron`.
#[derive(Debug, Args)]
pub struct DodecahedronArgs {
    /// Circumradius.
    #[arg(long, default_value_t = 1.0)]
    pub radius: f64,
    /// Centre.
    #[arg(long, num_args = 3, value_name = "X", allow_negative_numbers = true, default_values_t = [0.0, 0.0, 0.0])]
    pub center: Vec<f64>,
    /// Output.
    #[command(flatten)]
    pub out: OutputArgs,
}

/// Options of `info`.
#[derive(Debug, Args)]
pub struct InfoArgs {
    /// Mesh files (`-` = stdin).
    #[arg(required = true, value_name = "MESH")]
    pub inputs: Vec<PathBuf>,
    /// Input format override.
    #[command(flatten)]
    pub input: InputFormat,
    /// Add connectivity, duplicates, degeneracies, manifoldness, orientation.
    #[arg(short = 'x', long)]
    pub extended: bool,
    /// Pretty-print the JSON.
    #[arg(long)]
    pub pretty: bool,
    /// Print JSON even when stdout is a terminal (which otherwise gets a table).
    #[arg(long)]
    pub json: bool,
    /// Add `quality`: statistics of the element quality measures (aspect ratio, edge ratio,
    /// radius ratios, angles, AMIPS, symmetric Dirichlet) of the faces, or of the tets.
    #[arg(long)]
    pub quality: bool,
    /// Add self_intersect, num_self_intersections, num_coplanar_intersecting_faces (exact;
    /// 3D triangle meshes, else null).
    #[arg(long)]
    pub self_intersection: bool,
    /// Exit 1 unless every listed property holds (comma-separated check names, e.g. closed,manifold).
    #[arg(long, value_delimiter = ',', value_name = "PROPS")]
    pub require: Vec<Property>,
    /// Add read and compute timings (seconds).
    #[arg(long)]
    pub timings: bool,
}

/// A property `check` can test.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Property {
    /// No boundary edges.
    Closed,
    /// Edge- and vertex-manifold.
    Manifold,
    /// Every edge has at most two faces.
    EdgeManifold,
    /// Every vertex's faces form one fan.
    VertexManifold,
    /// Consistently oriented faces.
    Oriented,
    /// One connected component.
    SingleComponent,
    /// No exactly degenerate faces.
    NoDegeneratedFaces,
    /// No faces with the same vertex set.
    NoDuplicatedFaces,
    /// No vertices with equal coordinates.
    NoDuplicatedVertices,
    /// No unreferenced vertices.
    NoIsolatedVertices,
    /// No inverted or flat tets.
    NoInvertedTets,
}

/// Options of `check`.
#[derive(Debug, Args)]
pub struct CheckArgs {
    /// Mesh file (`-` = stdin).
    #[arg(value_name = "MESH")]
    pub input: PathBuf,
    /// Input format override.
    #[command(flatten)]
    pub format: InputFormat,
    /// No boundary edges.
    #[arg(long)]
    pub closed: bool,
    /// Edge- and vertex-manifold.
    #[arg(long)]
    pub manifold: bool,
    /// Every edge has at most two faces.
    #[arg(long)]
    pub edge_manifold: bool,
    /// Every vertex's faces form a single fan.
    #[arg(long)]
    pub vertex_manifold: bool,
    /// Consistently oriented faces.
    #[arg(long)]
    pub oriented: bool,
    /// One connected component.
    #[arg(long)]
    pub single_component: bool,
    /// No exactly degenerate faces.
    #[arg(long)]
    pub no_degenerated_faces: bool,
    /// No faces with the same vertex set.
    #[arg(long)]
    pub no_duplicated_faces: bool,
    /// No vertices with equal coordinates.
    #[arg(long)]
    pub no_duplicated_vertices: bool,
    /// No vertices unused by faces and voxels.
    #[arg(long)]
    pub no_isolated_vertices: bool,
    /// No inverted or flat tets.
    #[arg(long)]
    pub no_inverted_tets: bool,
    /// Print the results as a JSON object instead of lines.
    #[arg(long)]
    pub json: bool,
}

impl CheckArgs {
    /// The properties asked for, in a fixed order.
    pub fn properties(&self) -> Vec<Property> {
        use Property::*;
        [
            (self.closed, Closed),
            (self.manifold, Manifold),
            (self.edge_manifold, EdgeManifold),
            (self.vertex_manifold, VertexManifold),
            (self.oriented, Oriented),
            (self.single_component, SingleComponent),
            (self.no_degenerated_faces, NoDegeneratedFaces),
            (self.no_duplicated_faces, NoDuplicatedFaces),
            (self.no_duplicated_vertices, NoDuplicatedVertices),
            (self.no_isolated_vertices, NoIsolatedVertices),
            (self.no_inverted_tets, NoInvertedTets),
        ]
        .into_iter()
        .filter(|(on, _)| *on)
        .map(|(_, p)| p)
        .collect()
    }
}

/// Options of `convert`.
#[derive(Debug, Args)]
pub struct ConvertArgs {
    /// Input mesh (`-` = stdin).
    #[arg(value_name = "MESH")]
    pub input: PathBuf,
    /// Input format override.
    #[command(flatten)]
    pub format: InputFormat,
    /// Turn a flat 3D mesh (every z exactly 0) into a 2D one, as load_mesh(drop_zero_dim=True).
    #[arg(long)]
    pub drop_zero_dim: bool,
    /// Output.
    #[command(flatten)]
    pub out: OutputArgs,
}

/// An element kind, as given on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum DomainArg {
    /// One row per vertex.
    Vertex,
    /// One row per face.
    Face,
    /// One row per voxel (tet or hex).
    Voxel,
}

impl From<DomainArg> for pymesh_core::Domain {
    fn from(d: DomainArg) -> Self {
        match d {
            DomainArg::Vertex => pymesh_core::Domain::Vertex,
            DomainArg::Face => pymesh_core::Domain::Face,
            DomainArg::Voxel => pymesh_core::Domain::Voxel,
        }
    }
}

fn parse_rename(s: &str) -> Result<(String, String), String> {
    match s.split_once('=') {
        Some((a, b)) if !a.is_empty() && !b.is_empty() => Ok((a.to_string(), b.to_string())),
        _ => Err(format!("expected OLD=NEW, got '{s}'")),
    }
}

/// Options of `attribute`.
#[derive(Debug, Args)]
#[command(mut_arg("output", |a| a.required(false).required_unless_present("list")))]
pub struct AttributeArgs {
    /// Input mesh (`-` = stdin); not needed with --list.
    #[arg(value_name = "MESH", required_unless_present = "list")]
    pub input: Option<PathBuf>,
    /// Input format override.
    #[command(flatten)]
    pub format: InputFormat,
    /// Print every predefined attribute: name, domain and meaning.
    #[arg(long, conflicts_with_all = ["input", "output", "add", "all", "convert", "rename", "remove", "import", "formula"])]
    pub list: bool,
    /// With --list: print a JSON array instead of lines.
    #[arg(long, requires = "list")]
    pub json: bool,
    /// Predefined attributes to compute (comma-separated, repeatable; see --list).
    #[arg(long, value_delimiter = ',', value_name = "NAME")]
    pub add: Vec<String>,
    /// Compute every predefined attribute defined on this mesh.
    #[arg(long)]
    pub all: bool,
    /// Attribute to move to another element kind (stored, or predefined and computed).
    #[arg(long, value_name = "NAME", requires = "to")]
    pub convert: Option<String>,
    /// The element kind --convert moves to.
    #[arg(long, value_name = "DOMAIN", requires = "convert")]
    pub to: Option<DomainArg>,
    /// Name of the --convert result (default: NAME with its domain prefix replaced).
    #[arg(long = "as", value_name = "NEW", requires = "convert")]
    pub as_name: Option<String>,
    /// Rename attribute OLD to NEW (repeatable).
    #[arg(long, value_name = "OLD=NEW", value_parser = parse_rename)]
    pub rename: Vec<(String, String)>,
    /// Remove an attribute (comma-separated, repeatable).
    #[arg(long, value_delimiter = ',', value_name = "NAME")]
    pub remove: Vec<String>,
    /// Attribute values from a .dmat, .csv or .txt file: one row per element of --domain.
    #[arg(long, value_name = "FILE", requires_all = ["name", "domain"], conflicts_with = "formula")]
    pub import: Option<PathBuf>,
    /// Attribute values from a formula evaluated for every element of --domain.
    #[arg(long, value_name = "EXPR", requires_all = ["name", "domain"], allow_hyphen_values = true)]
    pub formula: Option<String>,
    /// Name of the --import or --formula attribute.
    #[arg(long, value_name = "NAME")]
    pub name: Option<String>,
    /// Element kind of the --import or --formula attribute.
    #[arg(long, value_name = "DOMAIN")]
    pub domain: Option<DomainArg>,
    /// Output (required unless --list).
    #[command(flatten)]
    pub out: Option<OutputArgs>,
}

/// What `highlight` marks.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum HighlightKind {
    /// Vertices and faces on boundary edges.
    BoundaryEdges,
    /// Vertices on boundary edges.
    BoundaryVertices,
    /// Faces with a repeated index or exactly collinear points.
    DegenerateFaces,
    /// Faces at non-manifold edges and vertices.
    NonManifold,
    /// Vertices of edges whose faces disagree in orientation.
    NonOrientedEdges,
    /// Faces of area exactly zero and their vertices.
    ZeroAreaFaces,
    /// Tet orientation (+1, 0, -1).
    InvertedTets,
    /// Local Delaunay-ness of tets (+1, 0, -1).
    Delaunay,
    /// Self-intersecting faces (not available yet).
    SelfIntersections,
}

/// Options of `highlight`.
#[derive(Debug, Args)]
pub struct HighlightArgs {
    /// What to highlight.
    #[arg(value_name = "KIND")]
    pub kind: HighlightKind,
    /// Input mesh (`-` = stdin).
    #[arg(value_name = "MESH")]
    pub input: PathBuf,
    /// Input format override.
    #[command(flatten)]
    pub format: InputFormat,
    /// Output.
    #[command(flatten)]
    pub out: OutputArgs,
}

const HULL_AFTER: &str = "\
PyMesh's convex_hull, exact: every decision is an exact predicate (no tolerance, no
joggle). The hull's vertices are the extreme input points only: points on a facet or an
edge are not vertices, duplicates count once (the smallest index); flat facets are
triangulated as fans of their corners. Output: a triangle mesh (3D: outward faces; 2D: the
polygon, counter-clockwise, as a fan) with the vertex attribute source_vertex (the input
index of each vertex); with a .wire output, the hull's edges instead.
Input: any mesh file (its vertices), a .dmat matrix of n×2 or n×3 points, .poly/.smesh
points, .wire vertices.
Degenerate inputs: 3D points all in one plane give the convex polygon in that plane,
one-sided, facing the positive side of the axis most aligned with its normal; collinear
points give the two end points and no faces; identical points one vertex. The report
says which (degeneracy: none, coplanar, collinear, point).
Report: num_vertices, num_faces, dim, degeneracy, num_facets (3D planar facets before
triangulation), num_input_points, engine; source_vertex with --maps.

Examples:
  pymesh hull bunny.obj -o bunny_hull.ply --report -
  pymesh hull points.dmat -o hull.obj --engine qhull
  pymesh hull outline.obj -o outline_hull.wire        # the boundary polygon's edges";

/// The hull engines PyMesh names; all run pymesh's exact hull.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum HullEngine {
    Auto,
    Qhull,
    Cgal,
    Triangle,
    Tetgen,
}

/// Options of `hull`.
#[derive(Debug, Args)]
pub struct HullArgs {
    /// Input mesh or point set (`-` = stdin).
    #[arg(value_name = "MESH|POINTS")]
    pub input: PathBuf,
    /// Input format override.
    #[command(flatten)]
    pub format: InputFormat,
    /// Output.
    #[command(flatten)]
    pub out: OutputArgs,
    /// PyMesh's engine names, accepted for compatibility: every one is pymesh's exact hull.
    #[arg(long, value_enum, default_value = "auto")]
    pub engine: HullEngine,
    /// Also put source_vertex (one input index per hull vertex) in the report.
    #[arg(long)]
    pub maps: bool,
}

// ---- FEM: assemble, solve, geodesic, smooth -------------------------------------------

const ASSEMBLE_AFTER: &str = "\
PyMesh's Assembler on linear elements: the tets of a mesh with voxels, else its triangles
(2D, or a surface in 3D); quads and hexes are split first (as quad-to-tri / hex-to-tet).
Material: isotropic, --young E --poisson NU (plane stress in 2D), --density RHO (scales
stiffness, mass, lumped_mass and laplacian, as PyMesh). Unknowns of vector fields are
node-major (component a of vertex i is row i*dim + a).
TYPE: stiffness (nd x nd), mass (n x n, consistent), lumped_mass (diagonal, = libigl's
barycentric), voronoi_mass (libigl's MASSMATRIX_TYPE_VORONOI, mixed Voronoi areas,
triangles only), laplacian (PyMesh's sign: positive semidefinite), cotmatrix (libigl's sign:
negative semidefinite, = -laplacian at density 1), graph_laplacian (-1 diagonal, 1/deg
off), displacement_strain, elasticity_tensor, engineer_strain_stress, rigid_motion,
gradient. Voigt order: 2D (xx, yy, xy), 3D (xx, yy, zz, yz, xz, xy).
Output by extension: .mtx (Matrix Market coordinate; symmetric storage of the lower
triangle for symmetric types unless --general), .npz (scipy.sparse.save_npz layout, CSR,
uncompressed; scipy.sparse.load_npz reads it), .dmat (dense; at most 10^8 entries).
Report: type, rows, cols, nnz, symmetric, num_vertices, num_elements, element,
material; timings with --timings (assembly rate in nnz_per_second).

Examples:
  pymesh assemble laplacian bunny.obj -o L.mtx --report -
  pymesh assemble stiffness part.msh -o K.npz --young 210e9 --poisson 0.3
  pymesh assemble voronoi_mass bunny.obj -o M.mtx
  pymesh assemble gradient square.obj -o G.dmat";

/// FEM matrix types (PyMesh's names; `-` and `_` both accepted).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
#[value(rename_all = "snake_case")]
pub enum FemMatrix {
    Stiffness,
    Mass,
    #[value(alias = "lumped-mass")]
    LumpedMass,
    #[value(alias = "voronoi-mass")]
    VoronoiMass,
    Laplacian,
    Cotmatrix,
    #[value(alias = "graph-laplacian")]
    GraphLaplacian,
    #[value(alias = "displacement-strain")]
    DisplacementStrain,
    #[value(alias = "elasticity-tensor")]
    ElasticityTensor,
    #[value(alias = "engineer-strain-stress")]
    EngineerStrainStress,
    #[value(alias = "rigid-motion")]
    RigidMotion,
    Gradient,
}

/// Where a command writes its matrix and report.
#[derive(Debug, Args, Clone)]
#[command(next_help_heading = "Output")]
pub struct MatrixOutput {
    /// Output file: .mtx, .npz, .dmat (or .txt for solve). Written atomically.
    #[arg(short, long, value_name = "PATH")]
    pub output: PathBuf,
    /// Output format: mtx, npz, dmat, txt (default: from the extension).
    #[arg(short = 'f', long, value_name = "FORMAT")]
    pub format: Option<String>,
    /// Write the JSON report of the command to PATH (`-` = stdout).
    #[arg(long, value_name = "PATH")]
    pub report: Option<PathBuf>,
    /// Pretty-print the report.
    #[arg(long)]
    pub pretty: bool,
    /// Add timings (seconds) to the report.
    #[arg(long)]
    pub timings: bool,
}

/// The material options.
#[derive(Debug, Args, Clone)]
#[command(next_help_heading = "Material")]
pub struct MaterialArgs {
    /// Young's modulus E.
    #[arg(long, default_value_t = 1.0, value_name = "E")]
    pub young: f64,
    /// Poisson's ratio (3D: below 0.5; 2D plane stress: below 1).
    #[arg(
        long,
        default_value_t = 0.0,
        value_name = "NU",
        allow_negative_numbers = true
    )]
    pub poisson: f64,
    /// Mass density.
    #[arg(long, default_value_t = 1.0, value_name = "RHO")]
    pub density: f64,
}

/// Options of `assemble`.
#[derive(Debug, Args)]
pub struct AssembleArgs {
    /// Matrix type.
    #[arg(value_enum, value_name = "TYPE")]
    pub matrix: FemMatrix,
    /// Input mesh (`-` = stdin).
    #[arg(value_name = "MESH")]
    pub input: PathBuf,
    /// Input format override.
    #[command(flatten)]
    pub format: InputFormat,
    /// Output.
    #[command(flatten)]
    pub out: MatrixOutput,
    /// Material.
    #[command(flatten)]
    pub material: MaterialArgs,
    /// Store symmetric matrices in full ("general") in Matrix Market.
    #[arg(long)]
    pub general: bool,
}

const SOLVE_AFTER: &str = "\
PyMesh's SparseSolver. A: Matrix Market (.mtx coordinate or array). B: .mtx, .dmat or .txt
(whitespace-separated numbers, one row per line; a single line or column is a vector);
one column per right-hand side. X is written as .dmat, .txt or .mtx (array) by extension.
Solvers: LLT (sparse Cholesky, SPD only; a non-symmetric or non-positive-definite A is an
error), LDLT (symmetric, no pivoting), LU (SparseLU, partial pivoting), QR (SparseQR,
least squares for tall A), CG (SPD), LSCG (least-squares CG on the normal equations), and
BiCGSTAB (also BiCG). Iterative solvers stop when |b - Ax| <= tolerance |b| (LSCG:
|A'(b - Ax)| <= tolerance |A'b|) and fail (exit 2) after --max-iterations (default twice
the number of columns, as PyMesh); preconditioner: jacobi (default), ic0 (incomplete
Cholesky, CG and BiCGSTAB) or none. Direct solves by faer.
Report: solver, rows, cols, nnz, nrhs, residual (max over columns of |b - Ax|/|b|),
normal_residual (QR, LSCG: |A'(b - Ax)|/|A'b|), iterations, preconditioner, tolerance; timings with
--timings.

Examples:
  pymesh solve A.mtx b.txt -o x.txt --solver LLT --report -
  pymesh solve A.mtx B.dmat -o X.dmat --solver CG --tolerance 1e-12 --preconditioner ic0
  pymesh solve A.mtx b.mtx -o x.mtx --solver QR";

/// The solvers of `solve`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum FemSolver {
    #[value(name = "LLT", alias = "llt", alias = "cholmod")]
    Llt,
    #[value(name = "LDLT", alias = "ldlt")]
    Ldlt,
    #[value(name = "LU", alias = "lu", alias = "SparseLU", alias = "sparse-lu")]
    Lu,
    #[value(name = "QR", alias = "qr", alias = "SparseQR", alias = "sparse-qr")]
    Qr,
    #[value(name = "CG", alias = "cg")]
    Cg,
    #[value(name = "LSCG", alias = "lscg")]
    Lscg,
    #[value(name = "BiCGSTAB", alias = "bicgstab", alias = "BiCG", alias = "bicg")]
    Bicgstab,
}

/// Preconditioners of the iterative solvers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum FemPreconditioner {
    None,
    Jacobi,
    Ic0,
}

/// Options of `solve`.
#[derive(Debug, Args)]
pub struct SolveArgs {
    /// The matrix A (.mtx).
    #[arg(value_name = "A")]
    pub a: PathBuf,
    /// The right-hand side(s) B (.mtx, .dmat, .txt).
    #[arg(value_name = "B")]
    pub b: PathBuf,
    /// Output.
    #[command(flatten)]
    pub out: MatrixOutput,
    /// The solver.
    #[arg(long, value_enum, default_value = "LLT")]
    pub solver: FemSolver,
    /// Relative residual at which iterative solvers stop.
    #[arg(long, default_value_t = 1e-10)]
    pub tolerance: f64,
    /// Iteration limit of iterative solvers (default: 2 x columns).
    #[arg(long, value_name = "N")]
    pub max_iterations: Option<usize>,
    /// Preconditioner of iterative solvers.
    #[arg(long, value_enum, default_value = "jacobi")]
    pub preconditioner: FemPreconditioner,
}

const GEODESIC_AFTER: &str = "\
Geodesics in heat (Crane, Weischedel & Wardetzky 2013), as PyMesh's geodesic.py: solve
(M + tL) u = delta_source with t = (time factor) x (mean edge length)^2, normalise
X = -grad u / |grad u| per element, then solve L phi = div X with phi(source) = 0 (sparse
Cholesky for both). Triangles (surfaces or 2D) or tets. Output: the mesh with the vertex
attributes phi (the distance) and u (the heat); vertices not connected to the source get
phi = -1. Formats without attributes (OBJ, STL, OFF) drop them with a warning: use PLY or MSH.
Report: num_vertices, num_reached, source, time_step, max_distance, residual.

Examples:
  pymesh geodesic bunny.obj --source 0 -o bunny_dist.ply --report -
  pymesh geodesic ball.msh --source 12 --time-factor 4 -o ball_dist.msh";

/// Options of `geodesic`.
#[derive(Debug, Args)]
pub struct GeodesicArgs {
    /// Input mesh (`-` = stdin).
    #[arg(value_name = "MESH")]
    pub input: PathBuf,
    /// Input format override.
    #[command(flatten)]
    pub format: InputFormat,
    /// Output.
    #[command(flatten)]
    pub out: OutputArgs,
    /// Source vertex.
    #[arg(long, default_value_t = 0, value_name = "V")]
    pub source: usize,
    /// Heat time in units of the squared mean edge length (Crane et al.'s m; 1 = t = h^2).
    #[arg(long, default_value_t = 1.0, value_name = "M")]
    pub time_factor: f64,
}

const SMOOTH_AFTER: &str = "\
Implicit mean-curvature flow as PyMesh's mean_curvature_flow.py, in the conformalized form
of Kazhdan, Solomon & Ben-Chen 2012: the cotangent Laplacian L of the input is kept and
only the lumped mass M is updated, each step solving (M + dt L) v' = M v (sparse
Cholesky); --use-graph-laplacian uses the graph Laplacian instead (LU). After every step
the vertices are normalised into the unit ball (centroid at the origin, farthest vertex at
distance 1), as the script does; a failed step is retried with half the time step.
Triangles only (a surface or 2D mesh); connectivity and attributes are kept.
Report: num_vertices, num_faces, iterations, time_step (of the last step), num_halvings,
residual.

Examples:
  pymesh smooth bunny.obj --time-step 0.001 --iterations 10 -o smooth.ply
  pymesh smooth scan.ply --iterations 5 --use-graph-laplacian -o scan_smooth.ply";

/// Options of `smooth`.
#[derive(Debug, Args)]
pub struct SmoothArgs {
    /// Input mesh (`-` = stdin).
    #[arg(value_name = "MESH")]
    pub input: PathBuf,
    /// Input format override.
    #[command(flatten)]
    pub format: InputFormat,
    /// Output.
    #[command(flatten)]
    pub out: OutputArgs,
    /// Time step.
    #[arg(long, default_value_t = 0.001, value_name = "DT")]
    pub time_step: f64,
    /// Number of steps (PyMesh's --num-itrs).
    #[arg(long, default_value_t = 1, value_name = "N", alias = "num-itrs")]
    pub iterations: usize,
    /// Use the graph Laplacian instead of the cotangent Laplacian.
    #[arg(long)]
    pub use_graph_laplacian: bool,
}

/// Options of `completions`.
#[derive(Debug, Args)]
pub struct CompletionsArgs {
    /// The shell.
    pub shell: clap_complete::Shell,
}

/// Options of `man`.
#[derive(Debug, Args)]
pub struct ManArgs {
    /// Directory to write pymesh.1 and pymesh-<command>.1 into.
    pub dir: PathBuf,
}

/// The clap command, for completions and man pages.
pub fn command() -> clap::Command {
    Cli::command()
}

/// Parses the command line; help and version exit 0, usage errors exit 2.
pub fn parse() -> Result<Cli, ExitCode> {
    match Cli::try_parse() {
        Ok(cli) => Ok(cli),
        Err(e) => {
            use clap::error::ErrorKind;
            match e.kind() {
                ErrorKind::DisplayHelp
                | ErrorKind::DisplayVersion
                | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
                    let _ = e.print();
                    if e.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand {
                        Err(ExitCode::from(2))
                    } else {
                        Err(ExitCode::SUCCESS)
                    }
                }
                _ => {
                    let rendered = e.render().to_string();
                    eprint!("pymesh: {rendered}");
                    Err(ExitCode::from(2))
                }
            }
        }
    }
}
