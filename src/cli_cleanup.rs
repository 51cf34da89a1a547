//! Arguments of the cleanup and element-conversion commands (PyMesh's
//! meshutils, anchor §8.2); options are named after PyMesh's parameters.

use std::path::PathBuf;

use clap::{Args, ValueEnum};

use crate::cli::{InputFormat, OutputArgs};

/// One mesh in, one mesh out.
#[derive(Debug, Args)]
pub struct MeshIo {
    /// Input mesh (`-` = stdin).
    #[arg(value_name = "MESH")]
    pub input: PathBuf,
    /// Input format override.
    #[command(flatten)]
    pub format: InputFormat,
    /// Output.
    #[command(flatten)]
    pub out: OutputArgs,
    /// Also put the index maps (ori_*, index_map, *_sources: one entry per element) in the
    /// report; without it the report holds the counts.
    #[arg(long)]
    pub maps: bool,
}

pub const REMOVE_ISOLATED_AFTER: &str = "\
Drops the vertices no face or voxel uses; the others keep their order. Report:
num_vertex_removed (and ori_vertex_index with --maps).

Examples:
  pymesh remove-isolated-vertices scan.obj -o clean.obj
  pymesh remove-isolated-vertices scan.ply -o clean.ply --report - --maps";

pub const REMOVE_NAN_AFTER: &str = "\
PyMesh's remove_nan.py: every vertex with a NaN or infinite coordinate gets the mean of its
finite neighbours (vertices sharing a face or voxel), in passes from the border of a bad
region inward (each pass uses only the previous pass's values, so vertex order does not
matter). Vertices that never reach a finite neighbour (an all-NaN component, an unused bad
vertex) are removed with the faces and voxels that use them. Non-finite corner_texture UVs
take the mean of their face's finite corners. The input may hold NaN/inf (other commands
reject them at their line). Report: num_vertex_fixed, num_iterations, num_vertex_removed,
num_face_removed, num_uv_fixed (and ori_vertex_index with --maps).

Examples:
  pymesh remove-nan scan.ply -o clean.ply --report -
  pymesh remove-nan broken.obj -o fixed.obj --maps --report fixed.json";

/// Options of `remove-nan`.
#[derive(Debug, Args)]
pub struct RemoveNanArgs {
    /// Input and output.
    #[command(flatten)]
    pub io: MeshIo,
}

/// Options of `remove-isolated-vertices`.
#[derive(Debug, Args)]
pub struct RemoveIsolatedArgs {
    /// Input and output.
    #[command(flatten)]
    pub io: MeshIo,
}

pub const REMOVE_DUPLICATED_VERTICES_AFTER: &str = "\
--tol 0 merges vertices with identical coordinates; --tol > 0 merges greedily within that
Euclidean distance (vertices visited by decreasing --importance, then index; each vertex not
yet merged absorbs the unmerged ones within tol), so afterwards no two vertices are within tol.
Faces are renumbered and may become degenerate (PyMesh does the same; follow with
remove-degenerated-triangles or remove-duplicated-faces). Report: num_vertex_merged (and
index_map with --maps).

Examples:
  pymesh remove-duplicated-vertices soup.stl -o welded.ply
  pymesh remove-duplicated-vertices scan.ply -o merged.ply --tol 1e-4
  pymesh remove-duplicated-vertices scan.ply -o merged.ply --tol 0.01 --importance vertex_weight";

/// Options of `remove-duplicated-vertices`.
#[derive(Debug, Args)]
pub struct RemoveDuplicatedVerticesArgs {
    /// Merge distance (0 = identical coordinates only).
    #[arg(long, default_value_t = 1e-12, value_name = "TOL")]
    pub tol: f64,
    /// A vertex attribute of the input: within a group, the vertex with the largest value stays.
    #[arg(long, value_name = "ATTR")]
    pub importance: Option<String>,
    /// Input and output.
    #[command(flatten)]
    pub io: MeshIo,
}

pub const REMOVE_DUPLICATED_FACES_AFTER: &str = "\
Faces over the same polygon (same vertices in the same cyclic order, either direction) are
resolved by orientation: one face of the dominant orientation stays, none when they cancel
(a fin [0,1,2]+[2,1,0] vanishes; three copies 2:1 leave one). --fins-only removes only
opposite pairs and keeps same-orientation copies. Report: num_face_removed (and
ori_face_index with --maps).

Examples:
  pymesh remove-duplicated-faces soup.obj -o clean.obj
  pymesh remove-duplicated-faces arrangement.ply -o out.ply --fins-only";

/// Options of `remove-duplicated-faces`.
#[derive(Debug, Args)]
pub struct RemoveDuplicatedFacesArgs {
    /// Remove only pairs of opposite orientation.
    #[arg(long)]
    pub fins_only: bool,
    /// Input and output.
    #[command(flatten)]
    pub io: MeshIo,
}

/// How elements connect, as given on the command line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ConnectivityArg {
    /// face for a surface, voxel for a volume mesh.
    Auto,
    /// Elements sharing a vertex.
    Vertex,
    /// Faces sharing an edge.
    Face,
    /// Voxels sharing a face.
    Voxel,
}

pub const SEPARATE_AFTER: &str = "\
Writes one file per connected component, named after the output: -o part.ply gives
part_cc0.ply, part_cc1.ply, ... (PyMesh's separate.py), each with the attributes
ori_vertex_index and ori_elem_index; components are numbered by their first element.
--highlight writes one file instead, with the per-element attribute component_index.
Report: num_components, and each component's counts (and maps with --maps).

Examples:
  pymesh separate parts.obj -o part.ply
  pymesh separate bowtie.obj -o cc.obj --connectivity vertex
  pymesh separate parts.obj -o parts.ply --highlight";

/// Options of `separate`.
#[derive(Debug, Args)]
pub struct SeparateArgs {
    /// What connects elements.
    #[arg(long, short = 'c', value_enum, default_value = "auto")]
    pub connectivity: ConnectivityArg,
    /// One output with a component_index attribute instead of one file per component.
    #[arg(long)]
    pub highlight: bool,
    /// Input and output.
    #[command(flatten)]
    pub io: MeshIo,
}

pub const MERGE_AFTER: &str = "\
Concatenates the meshes in order (PyMesh's merge_meshes): vertices, faces and voxels, with
the attributes vertex_sources, face_sources and voxel_sources (the input each element came
from, 0-based). Attributes present in every input with the same element and width are
concatenated; others are dropped with a warning. All inputs must have the same dimension
and element kinds. Nothing is welded (use remove-duplicated-vertices).

Examples:
  pymesh merge a.obj b.obj c.obj -o all.ply
  pymesh merge left.msh right.msh -o both.msh --report -";

/// Options of `merge`.
#[derive(Debug, Args)]
pub struct MergeArgs {
    /// Input meshes (`-` = stdin, once).
    #[arg(value_name = "MESH", required = true, num_args = 1..)]
    pub inputs: Vec<PathBuf>,
    /// Input format override (for every input).
    #[command(flatten)]
    pub format: InputFormat,
    /// Output.
    #[command(flatten)]
    pub out: OutputArgs,
    /// Also put the source maps in the report.
    #[arg(long)]
    pub maps: bool,
}

pub const SUBMESH_AFTER: &str = "\
Keeps the listed elements (faces of a surface, voxels of a volume mesh; 0-based) and
--rings rings of neighbours around them (ring r: elements sharing a vertex with rings < r),
with the vertices they use. The output has ori_face_index (or ori_voxel_index) and ring.
LIST is comma-separated indices and ranges: 0,5,10-20.

Examples:
  pymesh submesh bunny.obj -o patch.ply --faces 100 --rings 3
  pymesh submesh brain.1.node -o few.msh --faces 0-9";

/// Options of `submesh`.
#[derive(Debug, Args)]
pub struct SubmeshArgs {
    /// Elements to keep: comma-separated indices and ranges (a-b, inclusive).
    #[arg(long, visible_alias = "elements", value_name = "LIST", required = true)]
    pub faces: String,
    /// Rings of neighbours to add.
    #[arg(long, short = 'n', default_value_t = 0, value_name = "N")]
    pub rings: usize,
    /// Input and output.
    #[command(flatten)]
    pub io: MeshIo,
}

pub const TET_BOUNDARY_AFTER: &str = "\
The boundary surface of a tet (or hex) mesh: faces used by one voxel, oriented outward,
without the voxels and without interior vertices (PyMesh's tet_boundary.py). Vertex
attributes follow their vertices.

Examples:
  pymesh tet-boundary brain.1.node -o brain_surface.obj";

/// Options of `tet-boundary`.
#[derive(Debug, Args)]
pub struct TetBoundaryArgs {
    /// Input and output.
    #[command(flatten)]
    pub io: MeshIo,
}

pub const TRANSFORM_AFTER: &str = "\
Applied in this order: --scale about the origin (PyMesh's scale_mesh.py; a negative factor
mirrors, and faces are re-oriented so the surface keeps facing out), then --rotate about the
bounding-box centre (rigid_transform.py; AXIS is x, y, z or three numbers, then degrees),
then --translate. Vector attributes (normals) are not transformed; recompute them.

Examples:
  pymesh transform part.obj -o big.obj --scale 2
  pymesh transform part.obj -o squashed.obj --scale 1,1,0.5
  pymesh transform part.obj -o turned.obj --rotate z,90 --translate 10,0,0
  pymesh transform part.obj -o tilted.obj --rotate 1,1,0,45";

/// Options of `transform`.
#[derive(Debug, Args)]
#[command(allow_negative_numbers = true)]
pub struct TransformArgs {
    /// One factor, or one per axis (S or SX,SY[,SZ]).
    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    pub scale: Option<String>,
    /// AXIS,DEGREES with AXIS x, y, z or three numbers.
    #[arg(long, value_name = "AXIS,DEG", allow_hyphen_values = true)]
    pub rotate: Option<String>,
    /// Offset (X,Y[,Z]).
    #[arg(long, value_name = "X,Y,Z", allow_hyphen_values = true)]
    pub translate: Option<String>,
    /// Input and output.
    #[command(flatten)]
    pub io: MeshIo,
}

pub const COLLAPSE_AFTER: &str = "\
Collapses every edge at or below the threshold, shortest first (PyMesh's collapse_short_edges):
--abs-threshold L, or --rel-threshold R times the average edge length. A collapse is refused
when it would make the surface non-manifold (link condition), duplicate a face, make a face
exactly degenerate or turn it by more than 60 degrees; with --preserve-feature, feature edges
(boundary, non-manifold, dihedral angle above --feature-angle) keep their corners and lines.
Refused edges are retried while anything changes; a component whose edges are all below the
threshold is removed. The output has face_sources. Report: threshold, num_edge_collapsed,
num_short_edges_left, num_components_removed, num_degenerate_faces_removed.

Examples:
  pymesh collapse scan.ply -o coarse.ply --rel-threshold 0.5
  pymesh collapse fandisk.off -o fandisk_coarse.off --abs-threshold 0.02 --preserve-feature";

/// Options of `collapse`.
#[derive(Debug, Args)]
pub struct CollapseArgs {
    /// Absolute length threshold.
    #[arg(long, value_name = "L", conflicts_with = "rel_threshold")]
    pub abs_threshold: Option<f64>,
    /// Threshold as a multiple of the average edge length.
    #[arg(long, value_name = "R")]
    pub rel_threshold: Option<f64>,
    /// Keep feature edges and corners.
    #[arg(long)]
    pub preserve_feature: bool,
    /// Dihedral angle in degrees above which an edge is a feature.
    #[arg(long, default_value_t = 30.0, value_name = "DEG")]
    pub feature_angle: f64,
    /// Input and output.
    #[command(flatten)]
    pub io: MeshIo,
}

pub const SPLIT_AFTER: &str = "\
Splits every edge longer than --max-edge-length into equal pieces shared by its faces and
re-triangulates the faces around it without interior vertices, until no edge is longer
(PyMesh's split_long_edges / refine_mesh.py). Faces without a long edge are kept as they are;
a closed manifold stays closed and manifold. New vertices interpolate vertex attributes;
faces copy their source's. Report: num_input_faces, num_output_faces (and ori_face_index with
--maps).

Examples:
  pymesh split part.obj -o fine.obj --max-edge-length 0.05";

/// Options of `split`.
#[derive(Debug, Args)]
pub struct SplitArgs {
    /// Longest edge allowed.
    #[arg(long, short = 'l', value_name = "L")]
    pub max_edge_length: f64,
    /// Input and output.
    #[command(flatten)]
    pub io: MeshIo,
}

/// Subdivision scheme.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum SubdivisionArg {
    /// Midpoints; old vertices stay (PyMesh's "simple").
    Simple,
    /// Loop 1987 with crease rules on boundary and non-manifold edges.
    Loop,
}

pub const SUBDIVIDE_AFTER: &str = "\
Each order splits every triangle into 4 through its edge midpoints (PyMesh's subdivide):
--method simple keeps the points on the input; --method loop smooths (Loop 1987: Loop's beta
for even vertices, 3/8-1/8 for odd; boundary and non-manifold edges are creases with the
1/8-3/4-1/8 rule, vertices with other than two crease edges stay). Face f's children are
4f..4f+3; vertex attributes interpolate linearly, face attributes copy; voxels are dropped.

Examples:
  pymesh subdivide ball.ply -o fine.ply --order 2
  pymesh subdivide cage.obj -o smooth.obj --method loop --order 3";

/// Options of `subdivide`.
#[derive(Debug, Args)]
pub struct SubdivideArgs {
    /// Scheme.
    #[arg(long, value_enum, default_value = "simple")]
    pub method: SubdivisionArg,
    /// Number of 1-to-4 steps.
    #[arg(long, default_value_t = 1, value_name = "N")]
    pub order: usize,
    /// Input and output.
    #[command(flatten)]
    pub io: MeshIo,
}

pub const QUAD_TO_TRI_AFTER: &str = "\
Splits each quad along its diagonal (corner 0 to 2), or with --keep-symmetry into 4 triangles
around its centroid (PyMesh's quad_to_tri.py). Triangles pass through; face attributes copy.

Examples:
  pymesh quad-to-tri quads.obj -o tris.obj
  pymesh quad-to-tri quads.obj -o tris.obj --keep-symmetry";

/// Options of `quad-to-tri`.
#[derive(Debug, Args)]
pub struct QuadToTriArgs {
    /// Four triangles per quad around a new centre vertex.
    #[arg(long, short = 's')]
    pub keep_symmetry: bool,
    /// Input and output.
    #[command(flatten)]
    pub io: MeshIo,
}

pub const HEX_TO_TET_AFTER: &str = "\
Splits hexes into tets (PyMesh's hex_to_tet): --subdiv-order N first splits each hex into 8^N;
then 6 tets per hex (conforming between neighbours: every quad is cut along the diagonal
through its smallest-index vertex), or 24 with --keep-symmetry (face and cell centres). The
faces are the new boundary; voxel attributes copy, vertex attributes interpolate.

Examples:
  pymesh hex-to-tet hexes.msh -o tets.msh
  pymesh hex-to-tet hexes.msh -o tets.msh --keep-symmetry --subdiv-order 1";

/// Options of `hex-to-tet`.
#[derive(Debug, Args)]
pub struct HexToTetArgs {
    /// 24 tets per hex around face and cell centres.
    #[arg(long, short = 's')]
    pub keep_symmetry: bool,
    /// Split each hex into 8 this many times first.
    #[arg(long, default_value_t = 0, value_name = "N")]
    pub subdiv_order: usize,
    /// Input and output.
    #[command(flatten)]
    pub io: MeshIo,
}

pub const TET_TO_HEX_AFTER: &str = "\
Splits each tet into 4 hexes through its edge midpoints, face centroids and centroid
(PyMesh's tet_to_hex.py), shared between neighbours; the faces are the boundary quads.

Examples:
  pymesh tet-to-hex brain.1.node -o brain_hex.msh";

/// Options of `tet-to-hex`.
#[derive(Debug, Args)]
pub struct TetToHexArgs {
    /// Input and output.
    #[command(flatten)]
    pub io: MeshIo,
}

pub const REMOVE_DEGENERATED_AFTER: &str = "\
Removes every exactly degenerate triangle without adding vertices or moving any (PyMesh's
remove_degenerated_triangles): faces with a repeated index go; each iteration merges the ends
of zero-length edges, then for every triangle whose corners are exactly collinear splits the
faces on its long edge at its middle vertex and drops it. Every decision uses exact
predicates. Report: num_degenerate_left (0 unless --num-iterations ran out), num_vertex_merged,
num_face_split, num_repeated_index_faces (and ori_face_indices with --maps).

Examples:
  pymesh remove-degenerated-triangles scan.stl -o clean.ply
  pymesh remove-degenerated-triangles cad.obj -o clean.obj --num-iterations 100";

/// Options of `remove-degenerated-triangles`.
#[derive(Debug, Args)]
pub struct RemoveDegeneratedArgs {
    /// Rounds of merging and splitting at most.
    #[arg(long, default_value_t = 5, value_name = "N")]
    pub num_iterations: usize,
    /// Input and output.
    #[command(flatten)]
    pub io: MeshIo,
}

pub const REMOVE_OBTUSE_AFTER: &str = "\
Splits triangles with a corner above --max-angle degrees (> 90) at the foot of that corner
on the opposite edge, splitting every face of that edge (PyMesh's remove_obtuse_triangles),
corners visited by decreasing angle, each edge's faces split once per iteration. Vertex
attributes interpolate along the edge. Report: num_triangle_split, num_obtuse_left (and
ori_face_indices with --maps).

Examples:
  pymesh remove-obtuse-triangles scan.ply -o better.ply --max-angle 150
  pymesh remove-obtuse-triangles part.obj -o part2.obj --max-angle 120 --max-iterations 20";

/// Options of `remove-obtuse-triangles`.
#[derive(Debug, Args)]
pub struct RemoveObtuseArgs {
    /// Largest corner angle allowed, in degrees (over 90, under 180).
    #[arg(long, default_value_t = 120.0, value_name = "DEG")]
    pub max_angle: f64,
    /// Rounds of splitting at most.
    #[arg(long, default_value_t = 5, value_name = "N")]
    pub max_iterations: usize,
    /// Input and output.
    #[command(flatten)]
    pub io: MeshIo,
}

/// How fine `fix` makes the mesh.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum DetailArg {
    /// Target edge length 1% of the bbox diagonal.
    Low,
    /// 0.5%.
    Normal,
    /// 0.25%.
    High,
}

pub const FIX_AFTER: &str = "\
PyMesh's fix_mesh.py, step by step: target length L = bbox diagonal x 1e-2 / 5e-3 / 2.5e-3
(--detail low / normal / high); remove degenerated triangles; split edges longer than L; up to
10 rounds of collapsing edges <= 1e-6 and <= L (features kept) and splitting triangles above
150 degrees; resolve self-intersections (exact, only when there are some); remove duplicated
faces; keep the outer hull (see outer-hull --help; a mesh with boundary edges is kept as it
is, having no inside of its own); remove duplicated faces; split triangles above 179
degrees; remove isolated vertices. The report lists every step with the counts after it, and
the output's self_intersect / num_self_intersections.

Examples:
  pymesh fix scan.obj -o fixed.ply
  pymesh fix scan.obj -o fixed.ply --detail high --report fix.json --pretty";

/// Options of `fix`.
#[derive(Debug, Args)]
pub struct FixArgs {
    /// Target resolution.
    #[arg(long, value_enum, default_value = "normal")]
    pub detail: DetailArg,
    /// Input and output.
    #[command(flatten)]
    pub io: MeshIo,
}

pub const REMESH_AFTER: &str = "\
Isotropic remeshing (Botsch & Kobbelt 2004): each iteration splits edges longer than 4/3 L,
collapses edges shorter than 4/5 L (link condition, no flips), flips edges toward valence 6
(4 on the boundary), smooths tangentially and projects every vertex back onto the input
surface (an AABB tree of the input). Boundary and non-manifold edges, and with
--feature-angle edges sharper than it, are feature lines: their vertices slide along them and
corners stay. Attributes are not carried (the vertices are new). Report: num_split,
num_collapsed, num_flipped, hausdorff_distance (vertex-sampled, both ways, to the input).

Examples:
  pymesh remesh scan.ply -o even.ply --target-edge-length 0.01
  pymesh remesh part.obj -o even.obj --target-edge-length 0.5 --feature-angle 40 --iterations 10";

/// Options of `remesh`.
#[derive(Debug, Args)]
pub struct RemeshArgs {
    /// Target edge length L.
    #[arg(long, short = 'l', value_name = "L")]
    pub target_edge_length: f64,
    /// Rounds of split, collapse, flip, smooth, project.
    #[arg(long, default_value_t = 5, value_name = "N")]
    pub iterations: usize,
    /// Dihedral angle in degrees above which an edge is a feature (default: none).
    #[arg(long, value_name = "DEG")]
    pub feature_angle: Option<f64>,
    /// Do not project onto the input surface after smoothing.
    #[arg(long)]
    pub no_project: bool,
    /// Input and output.
    #[command(flatten)]
    pub io: MeshIo,
}
