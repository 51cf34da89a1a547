//! Arguments of the arrangement commands: self-intersections, resolve, booleans, CSG.

use std::path::PathBuf;

use clap::{Args, ValueEnum};

use crate::cli::{InputFormat, OutputArgs};
use crate::cli_cleanup::MeshIo;

pub const SELF_INTERSECTIONS_AFTER: &str = "\
Finds every pair of faces that intersect (PyMesh's detect_self_intersection), with exact
predicates: faces that only touch at the vertices or the edge they share do not count;
coplanar overlapping faces and duplicated faces do. Vertices with identical coordinates
count as one; degenerate faces (a repeated vertex, collinear corners) are left out and
listed. The JSON report (stdout) holds self_intersect, num_self_intersections,
num_coplanar_intersecting_faces, the pairs (#pairs×2 face indices, sorted) and the
degenerate faces; --output writes the pairs as an n×2 matrix (.dmat).

Examples:
  pymesh self-intersections scan.obj --pretty
  pymesh self-intersections scan.obj --output pairs.dmat";

/// Options of `self-intersections`.
#[derive(Debug, Args)]
pub struct SelfIntersectionsArgs {
    /// Input mesh (`-` = stdin).
    #[arg(value_name = "MESH")]
    pub input: PathBuf,
    /// Input format override.
    #[command(flatten)]
    pub format: InputFormat,
    /// Also write the pairs as an n×2 matrix (.dmat), atomically.
    #[arg(short, long, value_name = "PATH")]
    pub output: Option<PathBuf>,
    /// Pretty-print the report.
    #[arg(long)]
    pub pretty: bool,
    /// Add timings (seconds) to the report.
    #[arg(long)]
    pub timings: bool,
}

pub const RESOLVE_AFTER: &str = "\
Splits every face along its intersections with the others (PyMesh's
resolve_self_intersection), so that faces meet only at shared vertices and edges; the
output is in general non-manifold. Intersection points are computed exactly (implicit
points) and rounded to the nearest doubles at the end. Output attribute face_sources
gives each face's input face; the input's face attributes are copied through it.
Degenerate input faces are dropped. Report: num_intersecting_pairs, num_new_vertices,
num_degenerate_faces_removed, num_rounding_collapses (edges below an ulp collapsed where
rounding made faces cross) and num_rounding_intersections_left (0 unless that repair
gave up).

Examples:
  pymesh resolve-self-intersection soup.obj -o resolved.ply
  pymesh merge a.obj b.obj -o both.ply && pymesh resolve-self-intersection both.ply -o cut.ply";

/// Options of `resolve-self-intersection`.
#[derive(Debug, Args)]
pub struct ResolveArgs {
    /// Input and output.
    #[command(flatten)]
    pub io: MeshIo,
}

/// A boolean operation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum OpArg {
    Union,
    Intersection,
    Difference,
    #[value(alias = "symmetric_difference", alias = "xor")]
    SymmetricDifference,
}

pub const BOOLEAN_AFTER: &str = "\
Computes A op B exactly, with winding-number semantics (a point is inside a mesh when its
winding number is positive), like PyMesh's default engine (libigl): inputs may be
self-intersecting, non-manifold, nested or touching. Output attributes: source (0 for a
face of A, 1 for B) and source_face (index into A's faces followed by B's). Report:
num_intersecting_pairs, num_new_vertices, num_degenerate_faces_removed,
num_rounding_collapses and num_rounding_intersections_left (see
resolve-self-intersection --help).

2D inputs (dim 2, or every z exactly 0; or --engine clipper) go to the exact 2D engine,
PyMesh's \"clipper\": each face of a mesh, and each loop of a .poly's segments or a .wire's
edges, is a closed path; a point is inside an operand when its winding number passes
--fill-rule (non-zero, even-odd, positive, negative; auto = non-zero for meshes, even-odd for
loops). Crossings are exact and rounded only in the output. The output is the result's
constrained Delaunay triangulation as a 2D mesh, or, to a .wire file, its contours (outer
boundaries counter-clockwise, holes clockwise). Report: engine, area, num_contours,
num_holes, num_intersecting_pairs, num_new_vertices.

Examples:
  pymesh boolean a.obj b.obj --op difference -o a-minus-b.ply
  pymesh boolean ball.stl box.stl --op intersection -o lens.stl --report -
  pymesh boolean shape.poly cut.poly --op difference -o rest.ply --fill-rule even-odd";

/// Boolean engines: PyMesh's names are accepted; every 3D name is the exact
/// arrangement engine, `clipper` the exact 2D one.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum EngineArg {
    /// 2D for flat inputs (dim 2, or every z = 0), else 3D.
    Auto,
    Igl,
    Cgal,
    Corefinement,
    Cork,
    Carve,
    #[value(alias = "quick-csg")]
    QuickCsg,
    Bsp,
    /// The 2D engine (flat inputs).
    Clipper,
}

/// 2D fill rules (Clipper's).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum FillRuleArg {
    /// Non-zero for meshes (their faces), even-odd for loops of .poly/.wire inputs.
    Auto,
    EvenOdd,
    NonZero,
    Positive,
    Negative,
}

/// Options of `boolean`.
#[derive(Debug, Args)]
pub struct BooleanArgs {
    /// First operand (`-` = stdin).
    #[arg(value_name = "A")]
    pub a: PathBuf,
    /// Second operand.
    #[arg(value_name = "B")]
    pub b: PathBuf,
    /// The operation.
    #[arg(long, value_enum)]
    pub op: OpArg,
    /// Engine (PyMesh's names; all 3D ones are the exact arrangement engine).
    #[arg(long, value_enum, default_value = "auto")]
    pub engine: EngineArg,
    /// 2D: which winding numbers are inside each operand.
    #[arg(long, value_enum, default_value = "auto")]
    pub fill_rule: FillRuleArg,
    /// Input format override (for both operands).
    #[command(flatten)]
    pub format: InputFormat,
    /// Output.
    #[command(flatten)]
    pub out: OutputArgs,
    /// Also put source and source_face (one entry per face) in the report.
    #[arg(long)]
    pub maps: bool,
}

pub const CSG_AFTER: &str = "\
Evaluates a CSG tree (PyMesh's CSGTree) in one arrangement. TREE is JSON in PyMesh's
grammar: a node is {\"mesh\": \"PATH\"} (any readable mesh file, relative to the tree
file), {\"union\": [NODE, ...]}, {\"intersection\": [NODE, ...]}, {\"difference\": [NODE,
NODE]} or {\"symmetric_difference\": [NODE, NODE]}. Output attributes: source (the
index of the leaf mesh, in the order the leaves appear) and source_face (index into the
leaves' faces, concatenated in that order).

Examples:
  pymesh csg tree.json -o out.ply
  echo '{\"difference\": [{\"intersection\": [{\"mesh\": \"box.stl\"}, {\"mesh\": \"ball.stl\"}]},
        {\"union\": [{\"mesh\": \"x.stl\"}, {\"mesh\": \"y.stl\"}, {\"mesh\": \"z.stl\"}]}]}' > tree.json";

/// Options of `csg`.
#[derive(Debug, Args)]
pub struct CsgArgs {
    /// The tree (JSON; `-` = stdin, with mesh paths relative to the working directory).
    #[arg(value_name = "TREE")]
    pub tree: PathBuf,
    /// Input format override (for every leaf).
    #[command(flatten)]
    pub format: InputFormat,
    /// Output.
    #[command(flatten)]
    pub out: OutputArgs,
    /// Also put source and source_face in the report.
    #[arg(long)]
    pub maps: bool,
}

pub const SELF_UNION_AFTER: &str = "\
The union of a mesh with itself: resolves self-intersections and nested or overlapping
shells of one solid, keeping the boundary of the region with positive winding number.
Output attribute source_face gives each face's input face.

Examples:
  pymesh self-union overlapping-parts.stl -o solid.stl";

/// Options of `self-union`.
#[derive(Debug, Args)]
pub struct SelfUnionArgs {
    /// Input and output.
    #[command(flatten)]
    pub io: MeshIo,
}

pub const OUTER_HULL_AFTER: &str = "\
The outer hull of a mesh (PyMesh's compute_outer_hull): the faces that separate the
outside (the unbounded cell of the space the faces divide) from the rest, oriented
outwards, after resolving every self-intersection exactly. For closed, outward-oriented
shells it is the boundary of their union; a face with the outside on both of its sides
(an open sheet, a fin) bounds nothing and is left out. Output attributes: flipped (1 where
a face runs against its input face) and face_sources (its input face). With --all-layers, the
hull is peeled again and again: layer k holds the faces between cells k - 1 and k faces
deep (the fewest faces a path to the outside crosses), oriented outwards, written to
OUT's name with _0, _1, ... before the extension, outermost first (PyMesh's
outer_hull.py naming). Report: num_layers, num_cells, num_patches, num_components and
the arrangement's counts (see resolve-self-intersection --help).

Examples:
  pymesh outer-hull soup.stl -o hull.ply
  pymesh outer-hull nested.ply -o layer.ply --all-layers   # layer_0.ply, layer_1.ply, ...";

/// Options of `outer-hull`.
#[derive(Debug, Args)]
pub struct OuterHullArgs {
    /// Peel every layer, one output file each.
    #[arg(long, short = 'R', alias = "recursive")]
    pub all_layers: bool,
    /// Engine name (PyMesh's `auto` and `igl` are this exact engine).
    #[arg(long, value_parser = ["auto", "igl"], default_value = "auto")]
    pub engine: String,
    /// Input and output.
    #[command(flatten)]
    pub io: MeshIo,
}

pub const CELLS_AFTER: &str = "\
Resolves every self-intersection of a mesh exactly and partitions space into the cells
its faces bound (PyMesh's partition_into_cells): two points are in one cell when a path
joins them without crossing a face. Cell 0 is the unbounded one. The output is the
resolved mesh with per-face attributes source_face (the input face), patches (faces
joined by manifold edges share a patch), cells (the cell on the face's positive side,
the one its normal points to) and winding_number (the winding number there). With
--cell-meshes, each cell's boundary is also written, normals out of the cell, to OUT's
name with _cell0, _cell1, ... before the extension (cell 0's boundary faces inwards into
the solid). Report: num_cells, cell_winding_numbers (per cell), num_patches,
num_components, num_open_patches (patches with a boundary edge, whose two sides are one
cell) and the arrangement's counts.

Examples:
  pymesh cells two-balls.ply -o cells.ply --report -
  pymesh cells overlap.stl -o cells.ply --cell-meshes   # cells_cell0.ply, cells_cell1.ply, ...";

/// Options of `cells`.
#[derive(Debug, Args)]
pub struct CellsArgs {
    /// Also write each cell's boundary as its own mesh.
    #[arg(long)]
    pub cell_meshes: bool,
    /// Input and output.
    #[command(flatten)]
    pub io: MeshIo,
}

pub const MINKOWSKI_AFTER: &str = "\
The Minkowski sum of a closed triangle mesh with a polyline (PyMesh's minkowski_sum):
the solid swept by the mesh as its origin moves along the path, computed exactly as the
union of the mesh at the path's first point and the prisms its faces sweep along each
segment (the translated copies are rounded to doubles, like any output). PATH is a .wire
network or an .obj of `l` lines (edges that chain into one path or loop), an n×3 .dmat
matrix (rows in order), or any mesh file without faces (its vertices in order). Output
attributes: source_face (into the concatenated swept pieces). Report: num_path_points,
num_prisms, num_thin_prisms_skipped (faces almost parallel to a segment whose sweep is
thinner than rounding can resolve), flipped_input (an inside-out input is used flipped)
and the arrangement's counts.

When the second file is a mesh with faces, the sum is of two convex solids: the exact
convex hull of the sums of the two meshes' hull vertices (each sum rounded to doubles),
which is the Minkowski sum when both are convex and the sum of their convex hulls
otherwise. Whether each is exactly convex (closed, one piece, a sphere's topology, every
edge convex by orient3d) is reported (convex_inputs, non_convexity) and warned about:
flat faces rounded to doubles are often not exactly convex.

Examples:
  pymesh minkowski part.stl path.wire -o swept.stl
  pymesh minkowski box.ply ball.ply -o rounded-box.ply
  pymesh minkowski ball.ply path.dmat -o tube.ply --report -";

/// Options of `minkowski`.
#[derive(Debug, Args)]
pub struct MinkowskiArgs {
    /// The mesh (`-` = stdin).
    #[arg(value_name = "MESH")]
    pub input: PathBuf,
    /// The path (.wire, .obj lines, .dmat, a point set), or a convex mesh.
    #[arg(value_name = "PATH")]
    pub path: PathBuf,
    /// Input format override (for the mesh).
    #[command(flatten)]
    pub format: InputFormat,
    /// Output.
    #[command(flatten)]
    pub out: OutputArgs,
}

pub const OFFSET_AFTER: &str = "\
Offsets a 2D region by --distance with round joins (Clipper's offset with jtRound; PyMesh's
2D engine): outwards the Minkowski sum with a disk, inwards (negative) the region less its
boundary's sum with the disk. Each vertex sweeps a disk, a regular polygon inscribed in the
circle straying at most --arc-tolerance from it (default |distance|/1000), each edge a
rectangle, and one exact 2D boolean joins them. The input is a flat mesh (its faces), or the
loops of a .poly's segments or a .wire's edges, filled by --fill-rule. Output: the
triangulated region as a 2D mesh, or its contours to a .wire. Report: area, num_contours,
num_holes.

Examples:
  pymesh offset outline.wire -o grown.ply --distance 0.1
  pymesh offset part.poly -o shrunk.wire --distance -0.05 --arc-tolerance 1e-4";

/// Options of `offset`.
#[derive(Debug, Args)]
pub struct OffsetArgs {
    /// The region (`-` = stdin).
    #[arg(value_name = "INPUT")]
    pub input: PathBuf,
    /// How far to move the boundary (negative: inwards).
    #[arg(long, short = 'd', allow_hyphen_values = true)]
    pub distance: f64,
    /// Largest distance between the rounded joins and the true arcs.
    #[arg(long)]
    pub arc_tolerance: Option<f64>,
    /// Which winding numbers are inside the input.
    #[arg(long, value_enum, default_value = "auto")]
    pub fill_rule: FillRuleArg,
    /// Input format override.
    #[command(flatten)]
    pub format: InputFormat,
    /// Output.
    #[command(flatten)]
    pub out: OutputArgs,
}
