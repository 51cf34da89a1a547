//! Options and help of the spatial queries: `winding`, `distance`, `slice`, `diff`.

use std::path::PathBuf;

use clap::Args;

use crate::cli::{InputFormat, OutputArgs};

pub const WINDING_AFTER: &str = "\
PyMesh's compute_winding_number: the generalised winding number of the mesh's triangles
at each query point (Jacobson et al. 2013): 1 inside a closed outward-oriented surface, 0
outside, ½ on a face, fractional for open surfaces and soups. A query in the plane of a
triangle (decided exactly) gets 0 from it, so points on a surface get the mean of both sides.
Default: fast winding numbers (Barill et al. 2018): a BVH whose nodes carry order-2
expansions of their dipole field; a node farther than --beta × its radius is approximated,
near triangles are summed exactly. Measured error on a sphere: 5e-3 at --beta 2 (libigl's
default accuracy, within 4e-3 of exact on the corpus), 2e-4 at 4, 8e-6 at 8. --exact sums
every triangle (cost #queries × #faces).
POINTS: .dmat (n×3 or n×2), .xyz/.csv/.txt (one point per line, numbers separated by spaces
or commas, # comments, an optional header line), any mesh file (its vertices), `-` = stdin
(a point list unless the content is a known format).
Output by extension (or --format): .dmat, .npy, .csv (column winding_number), or a mesh
format that holds attributes (.ply: the query points as a point cloud with the vertex
attribute winding_number).
Report: num_queries, num_faces, method, beta, num_inside (winding number > ½), min, max.

Examples:
  pymesh winding bunny.obj queries.xyz -o w.npy --report -
  pymesh winding scan.ply grid.dmat -o inside.ply --exact
  cat pts.csv | pymesh winding part.stl - -o - --format csv";

pub const DISTANCE_AFTER: &str = "\
PyMesh's distance_to_mesh: per query point, the squared distance to the closest point of
the mesh's triangles, the index of the face it lies on (the lowest one at equal distance) and
the point itself, through one BVH. With --signed also signed_distance: the distance,
negative where the (fast) winding number is above ½ (inside).
POINTS as for `winding`. Output by extension (or --format): .dmat/.npy/.csv with the columns
squared_distance, face_index, closest_x, closest_y, closest_z[, signed_distance]; or .ply (the
query points with the vertex attributes squared_distance, face_index, closest_point and
signed_distance).
Report: num_queries, num_faces, min/max/mean of the distance, signed.

Examples:
  pymesh distance bunny.obj queries.xyz -o d.csv
  pymesh distance part.stl samples.dmat -o sdf.npy --signed --report -";

pub const SLICE_AFTER: &str = "\
PyMesh's slice_mesh: cross-sections of the mesh by --n planes orthogonal to --direction,
evenly spaced strictly inside the mesh's extent along it (offset min + (i+1)(max−min)/(n+1)
along the unit direction), or at the offsets --heights. Which side of a plane a vertex lies on
is decided exactly; a vertex on a plane counts as above it (symbolic perturbation), so the
sections of a closed oriented surface are closed loops, counter-clockwise seen from the
direction.
Output: .wire (all slices in one wire network), .obj (polylines as `l` lines, one group
`slice_<i>` per slice), or one file per slice when the path holds `{}` (replaced by the
slice index: `cut_{}.wire`).
Report: direction, per slice its index, height, num_vertices, num_edges, num_loops (closed),
num_open, length; totals.

Examples:
  pymesh slice bunny.obj --direction 0 0 1 --n 10 -o rings.wire
  pymesh slice part.stl --direction 1 1 0 --heights 0.1 0.2 -o cut_{}.obj --report -";

pub const DIFF_AFTER: &str = "\
PyMesh's mesh_diff.py: how much two solids differ. --num-samples points uniform in the
joint bounding box (a fixed pseudo-random sequence from --seed) are classified inside each
mesh by fast winding numbers (> ½); the volume of the symmetric difference is the
fraction of points where the two disagree times the box volume, reported with its standard
error. Unless --no-exact, the symmetric difference is also computed exactly with the boolean
engine and its enclosed volume reported (null with the reason when the engine refuses).
The report is printed on stdout (or --report PATH); exit 0.

Examples:
  pymesh diff before.stl after.stl --pretty
  pymesh diff a.obj b.obj --num-samples 1000000 --no-exact";

/// Options of `winding`.
#[derive(Debug, Args)]
pub struct WindingArgs {
    /// The mesh (triangles; `-` = stdin).
    pub mesh: PathBuf,
    /// The query points (see below; `-` = stdin).
    pub points: PathBuf,
    /// Input format override of MESH.
    #[command(flatten)]
    pub format: InputFormat,
    /// The direct sum over every triangle instead of the fast approximation.
    #[arg(long)]
    pub exact: bool,
    /// Accuracy of the fast method: nodes nearer than beta × their radius are opened.
    #[arg(long, default_value_t = 2.0, value_name = "BETA")]
    pub beta: f64,
    /// Output.
    #[command(flatten)]
    pub out: OutputArgs,
}

/// Options of `distance`.
#[derive(Debug, Args)]
pub struct DistanceArgs {
    /// The mesh (triangles; `-` = stdin).
    pub mesh: PathBuf,
    /// The query points (see below; `-` = stdin).
    pub points: PathBuf,
    /// Input format override of MESH.
    #[command(flatten)]
    pub format: InputFormat,
    /// Also the signed distance (negative inside, by the winding number).
    #[arg(long)]
    pub signed: bool,
    /// Accuracy of the fast winding numbers that decide the sign.
    #[arg(long, default_value_t = 2.0, value_name = "BETA")]
    pub beta: f64,
    /// Output.
    #[command(flatten)]
    pub out: OutputArgs,
}

/// Options of `slice`.
#[derive(Debug, Args)]
pub struct SliceArgs {
    /// The mesh (triangles; `-` = stdin).
    pub mesh: PathBuf,
    /// Input format override.
    #[command(flatten)]
    pub format: InputFormat,
    /// Direction orthogonal to the slices (PyMesh's --axis).
    #[arg(long, alias = "axis", num_args = 3, value_names = ["X", "Y", "Z"], default_values_t = [0.0, 0.0, 1.0])]
    pub direction: Vec<f64>,
    /// Number of slices, evenly spaced inside the mesh's extent.
    #[arg(short = 'N', long = "n", value_name = "N", conflicts_with = "heights")]
    pub n: Option<usize>,
    /// Explicit plane offsets along the unit direction.
    #[arg(long, num_args = 1.., value_name = "H")]
    pub heights: Vec<f64>,
    /// Output.
    #[command(flatten)]
    pub out: OutputArgs,
}

/// Options of `diff`.
#[derive(Debug, Args)]
pub struct DiffArgs {
    /// The first mesh.
    pub a: PathBuf,
    /// The second mesh.
    pub b: PathBuf,
    /// Input format override.
    #[command(flatten)]
    pub format: InputFormat,
    /// Sample points in the joint bounding box.
    #[arg(short = 'n', long, default_value_t = 100_000, value_name = "N")]
    pub num_samples: usize,
    /// Seed of the sample sequence.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Accuracy of the fast winding numbers.
    #[arg(long, default_value_t = 2.0, value_name = "BETA")]
    pub beta: f64,
    /// Skip the exact boolean symmetric difference.
    #[arg(long)]
    pub no_exact: bool,
    /// Write the report to PATH instead of stdout.
    #[arg(long, value_name = "PATH")]
    pub report: Option<PathBuf>,
    /// Pretty-print the report.
    #[arg(long)]
    pub pretty: bool,
    /// Add timings (seconds) to the report.
    #[arg(long)]
    pub timings: bool,
}
