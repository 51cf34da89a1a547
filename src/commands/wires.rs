//! The wire commands: `wire info|trim|scale|center|symmetry|from-mesh`, `inflate`, `tile`
//! (PyMesh's wires package, inflate.py, mesh_to_wire.py, microstructure_gen.py).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, Result, anyhow, bail};
use clap::{Args, Subcommand, ValueEnum};
use pymesh_algo::remesh::SubdivisionMethod;
use pymesh_core::Mesh;
use pymesh_core::topology::EdgeTable;
use pymesh_io::{Data, Kind};
use pymesh_wires::parameters::{
    Layout, OffsetParam, OrbitType, Parameters, ThicknessType, Value as PValue, layout,
};
use pymesh_wires::symmetry::count;
use pymesh_wires::tile::{Cell, bbox_cells, guide_cells, tile};
use pymesh_wires::{InflateInfo, InflateOptions, Network, Thickness, compute_symmetry_orbits};
use serde_json::{Map, Value, json};

use crate::Status;
use crate::cli::{Global, InputFormat, OutputArgs};
use crate::io_plan::{OutputPlan, kind_name, read_data};
use crate::report::{envelope, output_entry, read_entry, to_text, write_report};

pub const WIRE_AFTER: &str = "\
Wire networks are PyMesh's .wire files (OBJ `v` and `l` lines; an .obj of `l` lines reads the
same with --input-format wire). Every subcommand reads one network; the editing ones write one.

Examples:
  pymesh wire info brick5.wire --pretty
  pymesh wire trim brick5.wire -o core.wire
  pymesh wire scale brick5.wire -o big.wire --factor 5
  pymesh wire center pattern.wire -o centred.wire
  pymesh wire symmetry brick5.wire --pretty
  pymesh wire from-mesh cube.obj -o cube.wire --dual";

pub const INFLATE_AFTER: &str = "\
George Hart's method, as PyMesh's Inflator: a convex joint (exact convex hull) at each vertex,
a pipe of regular N-gon cross-section per edge. The thickness is a diameter: the profile's
circumscribed circle has radius thickness/2 (PyMesh's convention). Per-vertex thickness tapers
each pipe between its ends; per-edge thickness gives each pipe its own, joints the largest.

Unlike PyMesh, joints never fail: each pipe end gets its own offset (from its neighbouring
struts, not the vertex's smallest angle, so high valence makes no blob); an edge too short for
its joints merges its two vertices into one joint whose hull holds the short strut; repeated
edges and self-loops are dropped (counted in the report). Output: a closed, manifold, outward-
oriented triangle mesh (2D network: a planar region), face attribute source_wire_id = +(v+1)
for joint faces of vertex v, -(e+1) for pipe faces of edge e (0: the cell box, --periodic).

--periodic treats the network as a unit cell: it is tiled 3x3x3, inflated, and clipped to its
bounding box exactly; a cell with an edge lying in a face of the box is refused with the reason.
--parameters takes PyMesh's modifier JSON or DOF JSON (thickness per symmetry orbit, vertex
offsets per orbit, default_thickness); `wire symmetry` lists the orbits and DOF counts.
Report: num_vertices, num_faces, genus (closed output), num_joints, num_pipes,
num_short_edges, num_merged_vertices, num_duplicated_edges, num_self_loops; --timings adds
struts_per_second.

Examples:
  pymesh inflate brick5.wire -o brick5.ply --thickness 0.3
  pymesh inflate lattice.wire -o lattice.stl --thickness 0.1 --profile 6 --refine-order 2 --refine-method loop
  pymesh inflate star.wire -o star.ply --thickness-file radii.txt --per-vertex
  pymesh inflate cell.wire -o cell.ply --thickness 0.05 --periodic
  pymesh inflate brick5.wire -o brick5.ply --parameters brick5.modifier --report -";

pub const TILE_AFTER: &str = "\
PyMesh's Tiler: the pattern (first centred, then scaled to fill one cell) is copied into every
cell, vertices closer than 1e-6 of the guide's diagonal are merged, repeated edges removed.
  --bbox MIN.. MAX.. --reps N..   tile_with_guide_bbox (2 or 3 numbers each)
  --guide-mesh MESH               tile_with_guide_mesh: hexes (trilinear warping), tets (each
                                  split into 4 hexes), in 2D quads and triangles (3 quads each)
  --config FILE.json              PyMesh's microstructure_gen.py config (wire_network or
                                  wire_list_file, bbox_min/bbox_max/repeats or guide_mesh,
                                  thickness, modifier_file / dof_file, dof_type, thickness_type,
                                  trim, periodic, subdiv, subdiv_method, output_wire_network);
                                  always inflates, paths relative to the config file
Parameters (--parameters, or the config's files) are evaluated per cell; a value \"{name}\"
reads the guide's cell attribute `name` (e.g. dof_0), and `pattern_id` picks the pattern of a
cell in mixed mode. Without --inflate the tiled network is written (.wire); with --inflate T
the inflated mesh (T is the thickness where no parameter applies).

Examples:
  pymesh tile brick5.wire -o lattice.wire --bbox 0 0 0 10 10 10 --reps 3 3 3
  pymesh tile brick5.wire -o lattice.ply --bbox 0 0 0 8 8 8 --reps 8 8 8 --inflate 0.1
  pymesh tile brick5.wire -o part.ply --guide-mesh L_hex.msh --inflate 0.1 --refine-order 1
  pymesh tile brick5.wire -o graded.ply --guide-mesh hex.msh --parameters graded.json --inflate 0.1
  pymesh tile --config microstructure.json -o part.ply";

const WINFO_AFTER: &str = "\
Keys: dim, num_vertices, num_edges, bbox_min, bbox_max, bbox_center, centroid (PyMesh's
WireNetwork attributes), total_wire_length, min/max_wire_length, valence_histogram,
num_components, num_isolated_vertices, min_vertex_angle_degrees, periodic_cell_problem (why the
network cannot be inflated with --periodic, or null).

Examples:
  pymesh wire info brick5.wire --pretty
  pymesh wire info lines.obj --input-format wire";

const WTRIM_AFTER: &str = "\
Repeatedly removes every edge with an end of valence 1 (PyMesh's trim), then the vertices
left without edges; a network without cycles trims to nothing, which is an error.

Examples:
  pymesh wire trim brick5.wire -o core.wire --report -";

const WSCALE_AFTER: &str = "\
Examples:
  pymesh wire scale brick5.wire -o big.wire --factor 5
  pymesh wire scale brick5.wire -o flat.wire --factor 1 1 0.5";

const WCENTER_AFTER: &str = "\
Translates the network so that its bounding-box centre is the origin (center_at_origin).

Examples:
  pymesh wire center pattern.wire -o centred.wire";

const WSYM_AFTER: &str = "\
Orbits under the bounding box's reflective symmetries (axis-plane reflections, half-turns,
point reflection) and cubic symmetries (all 48 signed axis permutations; 8 in 2D), as
PyMesh's compute_symmetry_orbits: vertex_symmetry_orbit, vertex_cubic_symmetry_orbit,
edge_symmetry_orbit, edge_cubic_symmetry_orbit (ids 0.. by smallest member), their counts,
and the parameter DOF counts (thickness + offset) of the four layouts of PyMesh's
ParameterManager. Coordinates are snapped to 1e-7 of the box and compared exactly.

Examples:
  pymesh wire symmetry brick5.wire --pretty";

const WFROM_AFTER: &str = "\
PyMesh's mesh_to_wire.py: the mesh's vertices and distinct element edges (voxel edges for a
volume mesh), or with --dual one vertex per face (voxel) at its centroid joined across shared
edges (faces).

Examples:
  pymesh wire from-mesh cube.obj -o cube.wire
  pymesh wire from-mesh cube.obj -o dual.wire --dual";

/// `pymesh wire ...`
#[derive(Debug, Subcommand)]
pub enum Wire {
    /// Counts, bbox, centroid, lengths, valences and components as JSON on stdout.
    #[command(after_help = WINFO_AFTER)]
    Info(WireInfoArgs),
    /// Remove dangling edges repeatedly (PyMesh's trim), then unused vertices.
    #[command(after_help = WTRIM_AFTER)]
    Trim(WireIo),
    /// Scale by one factor or one per axis.
    #[command(after_help = WSCALE_AFTER, allow_negative_numbers = true)]
    Scale(WireScaleArgs),
    /// Translate the bounding-box centre to the origin.
    #[command(after_help = WCENTER_AFTER)]
    Center(WireIo),
    /// Symmetry orbits (reflective and cubic, vertex and edge) and DOF counts as JSON.
    #[command(after_help = WSYM_AFTER)]
    Symmetry(WireInfoArgs),
    /// A mesh's edge graph, or with --dual its element adjacency graph (mesh_to_wire.py).
    #[command(after_help = WFROM_AFTER)]
    FromMesh(FromMeshArgs),
}

/// One network in, one out.
#[derive(Debug, Args)]
pub struct WireIo {
    /// Input network (`-` = stdin).
    #[arg(value_name = "WIRE")]
    pub input: PathBuf,
    /// Input format override.
    #[command(flatten)]
    pub format: InputFormat,
    /// Output.
    #[command(flatten)]
    pub out: OutputArgs,
}

/// Options of `wire info` / `wire symmetry`.
#[derive(Debug, Args)]
pub struct WireInfoArgs {
    /// Input network (`-` = stdin).
    #[arg(value_name = "WIRE")]
    pub input: PathBuf,
    /// Input format override.
    #[command(flatten)]
    pub format: InputFormat,
    /// Pretty-print the JSON.
    #[arg(long)]
    pub pretty: bool,
}

/// Options of `wire scale`.
#[derive(Debug, Args)]
pub struct WireScaleArgs {
    /// Input and output.
    #[command(flatten)]
    pub io: WireIo,
    /// One factor, or one per axis.
    #[arg(long, num_args = 1..=3, required = true, value_name = "F")]
    pub factor: Vec<f64>,
}

/// Options of `wire from-mesh`.
#[derive(Debug, Args)]
pub struct FromMeshArgs {
    /// Input mesh (`-` = stdin).
    #[arg(value_name = "MESH")]
    pub input: PathBuf,
    /// Input format override.
    #[command(flatten)]
    pub format: InputFormat,
    /// Output.
    #[command(flatten)]
    pub out: OutputArgs,
    /// The dual graph: element centroids joined across shared sides.
    #[arg(short, long)]
    pub dual: bool,
}

/// Subdivision schemes for --refine-method.
#[derive(Debug, Clone, Copy, ValueEnum)]
pub enum RefineMethod {
    /// Midpoint subdivision (PyMesh's "simple").
    Simple,
    /// Loop subdivision (smooth).
    Loop,
}

/// Options shared by `inflate` and `tile --inflate`.
#[derive(Debug, Args, Clone)]
#[command(next_help_heading = "Inflation")]
pub struct InflateOpts {
    /// Sides of the regular cross-section polygon (3D networks).
    #[arg(long, default_value_t = 4, value_name = "N")]
    pub profile: usize,
    /// Subdivision steps after inflation.
    #[arg(long, default_value_t = 0, value_name = "K")]
    pub refine_order: usize,
    /// Subdivision scheme.
    #[arg(long, value_enum, default_value = "simple")]
    pub refine_method: RefineMethod,
    /// Pipe segments are about ASPECT × thickness long (PyMesh's aspect_max; 0: one segment).
    #[arg(long, default_value_t = 1.0, value_name = "ASPECT")]
    pub pipe_aspect: f64,
}

impl InflateOpts {
    fn options(&self) -> InflateOptions {
        InflateOptions {
            profile: self.profile,
            refine_order: self.refine_order,
            refine_method: match self.refine_method {
                RefineMethod::Simple => SubdivisionMethod::Simple,
                RefineMethod::Loop => SubdivisionMethod::Loop,
            },
            pipe_aspect: self.pipe_aspect,
        }
    }
}

/// Options of `inflate`.
#[derive(Debug, Args)]
pub struct InflateArgs {
    /// Input network (`-` = stdin).
    #[arg(value_name = "WIRE")]
    pub input: PathBuf,
    /// Input format override.
    #[command(flatten)]
    pub format: InputFormat,
    /// Output mesh.
    #[command(flatten)]
    pub out: OutputArgs,
    /// Uniform thickness (a diameter).
    #[arg(help_heading = "Thickness", short, long, value_name = "T", required_unless_present_any = ["thickness_file", "parameters"])]
    pub thickness: Option<f64>,
    /// One thickness per vertex (or per edge with --per-edge): .txt/.csv numbers or .dmat.
    #[arg(
        help_heading = "Thickness",
        long,
        value_name = "FILE",
        conflicts_with = "thickness"
    )]
    pub thickness_file: Option<PathBuf>,
    /// --thickness-file holds one value per vertex (the default).
    #[arg(help_heading = "Thickness", long, conflicts_with = "per_edge")]
    pub per_vertex: bool,
    /// --thickness-file holds one value per edge.
    #[arg(help_heading = "Thickness", long)]
    pub per_edge: bool,
    /// PyMesh's parameters: a modifier or DOF JSON (thickness/offset per symmetry orbit).
    #[arg(
        help_heading = "Thickness",
        long,
        value_name = "JSON",
        conflicts_with = "thickness_file"
    )]
    pub parameters: Option<PathBuf>,
    /// Inflate a periodic unit cell and clip it to its bounding box.
    #[arg(help_heading = "Inflation", long)]
    pub periodic: bool,
    /// Inflation options.
    #[command(flatten)]
    pub opts: InflateOpts,
}

/// Options of `tile`.
#[derive(Debug, Args)]
pub struct TileArgs {
    /// The unit pattern (not with --config).
    #[arg(value_name = "WIRE", required_unless_present = "config")]
    pub input: Option<PathBuf>,
    /// Input format override of the pattern.
    #[command(flatten)]
    pub format: InputFormat,
    /// Output: a .wire network, or a mesh with --inflate / --config.
    #[command(flatten)]
    pub out: OutputArgs,
    /// The box: MIN then MAX corner (4 or 6 numbers).
    #[arg(help_heading = "Tiling", long, num_args = 4..=6, value_name = "MIN MAX", conflicts_with_all = ["guide_mesh", "config"])]
    pub bbox: Vec<f64>,
    /// Cells per axis (with --bbox).
    #[arg(help_heading = "Tiling", long, num_args = 2..=3, value_name = "N", requires = "bbox")]
    pub reps: Vec<usize>,
    /// A guide mesh: hexes or tets (3D), quads or triangles (2D).
    #[arg(
        help_heading = "Tiling",
        long,
        value_name = "MESH",
        conflicts_with = "config"
    )]
    pub guide_mesh: Option<PathBuf>,
    /// PyMesh's parameters (modifier or DOF JSON) for the pattern.
    #[arg(help_heading = "Tiling", long, value_name = "JSON")]
    pub parameters: Option<PathBuf>,
    /// A microstructure_gen.py config.
    #[arg(help_heading = "Tiling", long, value_name = "JSON")]
    pub config: Option<PathBuf>,
    /// Inflate the tiling with this thickness (where no parameter applies).
    #[arg(help_heading = "Tiling", long, value_name = "T")]
    pub inflate: Option<f64>,
    /// Inflation options.
    #[command(flatten)]
    pub opts: InflateOpts,
}

fn read_network(path: &Path, format: &InputFormat) -> Result<(Network, Value)> {
    let loaded = read_data(path, format.input_format.as_deref())?;
    let entry = read_entry(&loaded.info, &loaded.path);
    match loaded.data {
        Data::Wire(w) => Ok((
            Network::from_wire(w).map_err(|e| anyhow!("{}: {e}", loaded.path))?,
            entry,
        )),
        _ => bail!(
            "{}: a {} file holds a {}, not a wire network (give --input-format wire for an \
             .obj of `l` lines)",
            loaded.path,
            loaded.format,
            kind_name(loaded.format.kind())
        ),
    }
}

fn wire_plan(out: &OutputArgs) -> Result<OutputPlan> {
    let plan = OutputPlan::new(out, Some(pymesh_io::Format::Wire))?;
    anyhow::ensure!(
        plan.format.kind() == Kind::Wire,
        "cannot write a wire network as {} (use .wire)",
        plan.format
    );
    no_report_on_stdout(&plan, out)?;
    Ok(plan)
}

fn mesh_plan(out: &OutputArgs) -> Result<OutputPlan> {
    let plan = OutputPlan::new(out, Some(pymesh_io::Format::Ply))?;
    anyhow::ensure!(
        plan.format.kind() == Kind::Mesh,
        "cannot write an inflated mesh as {}",
        plan.format
    );
    no_report_on_stdout(&plan, out)?;
    Ok(plan)
}

fn no_report_on_stdout(plan: &OutputPlan, out: &OutputArgs) -> Result<()> {
    anyhow::ensure!(
        !(plan.is_stdout() && out.report.as_deref().is_some_and(|r| r.as_os_str() == "-")),
        "--report - needs the output to go to a file (-o PATH)"
    );
    Ok(())
}

fn print_json(v: Value, pretty: bool) -> Result<Status> {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    out.write_all(to_text(&v, pretty).as_bytes())?;
    out.flush()?;
    Ok(Status::Success)
}

/// The `wire info` fields.
fn network_info(n: &Network) -> Map<String, Value> {
    let mut m = Map::new();
    let (lo, hi) = n.bbox().unwrap_or((vec![], vec![]));
    let lengths = n.wire_lengths();
    let val = n.valences();
    let mut hist: BTreeMap<u32, usize> = BTreeMap::new();
    for &v in &val {
        *hist.entry(v).or_insert(0) += 1;
    }
    m.insert("dim".into(), json!(n.dim));
    m.insert("num_vertices".into(), json!(n.num_vertices()));
    m.insert("num_edges".into(), json!(n.num_edges()));
    m.insert("bbox_min".into(), json!(lo));
    m.insert("bbox_max".into(), json!(hi));
    m.insert("bbox_center".into(), json!(n.bbox_center()));
    m.insert("centroid".into(), json!(n.centroid()));
    m.insert("total_wire_length".into(), json!(n.total_wire_length()));
    m.insert(
        "min_wire_length".into(),
        json!(lengths.iter().cloned().reduce(f64::min)),
    );
    m.insert(
        "max_wire_length".into(),
        json!(lengths.iter().cloned().reduce(f64::max)),
    );
    m.insert(
        "valence_histogram".into(),
        Value::Object(
            hist.iter()
                .map(|(k, v)| (k.to_string(), json!(v)))
                .collect(),
        ),
    );
    m.insert("num_components".into(), json!(n.num_components()));
    m.insert(
        "num_isolated_vertices".into(),
        json!(val.iter().filter(|&&d| d == 0).count()),
    );
    let min_angle = n
        .vertex_min_angles()
        .iter()
        .zip(&val)
        .filter(|(_, d)| **d >= 2)
        .map(|(a, _)| a.to_degrees())
        .reduce(f64::min);
    m.insert("min_vertex_angle_degrees".into(), json!(min_angle));
    m.insert(
        "periodic_cell_problem".into(),
        json!(
            pymesh_wires::periodic::check_periodic(n)
                .err()
                .map(|e| e.to_string())
        ),
    );
    m
}

/// Runs `wire ...`.
pub fn wire(g: &Global, w: Wire) -> Result<Status> {
    match w {
        Wire::Info(a) => {
            let (n, entry) = read_network(&a.input, &a.format)?;
            let r = envelope("wire info", vec![entry], None, network_info(&n));
            print_json(Value::Object(r), a.pretty)
        }
        Wire::Symmetry(a) => {
            let (n, entry) = read_network(&a.input, &a.format)?;
            let o = compute_symmetry_orbits(&n);
            let mut m = Map::new();
            m.insert("num_vertex_orbits".into(), json!(count(&o.vertex)));
            m.insert(
                "num_vertex_cubic_orbits".into(),
                json!(count(&o.vertex_cubic)),
            );
            m.insert("num_edge_orbits".into(), json!(count(&o.edge)));
            m.insert("num_edge_cubic_orbits".into(), json!(count(&o.edge_cubic)));
            m.insert("vertex_symmetry_orbit".into(), json!(o.vertex));
            m.insert("vertex_cubic_symmetry_orbit".into(), json!(o.vertex_cubic));
            m.insert("edge_symmetry_orbit".into(), json!(o.edge));
            m.insert("edge_cubic_symmetry_orbit".into(), json!(o.edge_cubic));
            let dofs = |ot, tt| {
                let l: Layout = layout(&n, &o, ot, tt);
                json!({"thickness": l.num_thickness, "offset": l.offsets.len(), "total": l.num_dofs()})
            };
            m.insert(
                "dofs".into(),
                json!({
                    "orthotropic_vertex": dofs(OrbitType::Orthotropic, ThicknessType::Vertex),
                    "orthotropic_edge": dofs(OrbitType::Orthotropic, ThicknessType::Edge),
                    "isotropic_vertex": dofs(OrbitType::Isotropic, ThicknessType::Vertex),
                    "isotropic_edge": dofs(OrbitType::Isotropic, ThicknessType::Edge),
                }),
            );
            let r = envelope("wire symmetry", vec![entry], None, m);
            print_json(Value::Object(r), a.pretty)
        }
        Wire::Trim(a) => edit(g, "wire trim", &a, |n, m| {
            let (v, e) = n.trim().map_err(|e| anyhow!("{e}"))?;
            m.insert("num_vertices_removed".into(), json!(v));
            m.insert("num_edges_removed".into(), json!(e));
            Ok(())
        }),
        Wire::Center(a) => edit(g, "wire center", &a, |n, m| {
            let c = n.bbox_center();
            n.center_at_origin();
            m.insert(
                "translation".into(),
                json!(c.iter().map(|x| -x).collect::<Vec<_>>()),
            );
            Ok(())
        }),
        Wire::Scale(a) => {
            let f = a.factor.clone();
            edit(g, "wire scale", &a.io, move |n, m| {
                n.scale(&f).map_err(|e| anyhow!("{e}"))?;
                m.insert("factors".into(), json!(f));
                Ok(())
            })
        }
        Wire::FromMesh(a) => {
            let plan = wire_plan(&a.out)?;
            let loaded = read_data(&a.input, a.format.input_format.as_deref())?;
            let entry = read_entry(&loaded.info, &loaded.path);
            let Data::Mesh(mesh) = &loaded.data else {
                bail!("{}: holds no mesh", loaded.path);
            };
            let n = if a.dual {
                pymesh_wires::from_mesh::mesh_to_dual_graph(mesh)
            } else {
                pymesh_wires::from_mesh::mesh_to_graph(mesh)
            }
            .map_err(|e| anyhow!("{}: {e}", loaded.path))?;
            plan.write_data(&Data::Wire(n.to_wire()))?;
            if let Some(path) = &a.out.report {
                let mut m = Map::new();
                m.insert("num_vertices".into(), json!(n.num_vertices()));
                m.insert("num_edges".into(), json!(n.num_edges()));
                m.insert("dual".into(), json!(a.dual));
                let r = envelope("wire from-mesh", vec![entry], Some(output_entry(&plan)), m);
                write_report(path, r, a.out.pretty)?;
            }
            Ok(Status::Success)
        }
    }
}

fn edit(
    _g: &Global,
    command: &str,
    a: &WireIo,
    op: impl FnOnce(&mut Network, &mut Map<String, Value>) -> Result<()>,
) -> Result<Status> {
    let plan = wire_plan(&a.out)?;
    let (mut n, entry) = read_network(&a.input, &a.format)?;
    let mut m = Map::new();
    op(&mut n, &mut m).with_context(|| a.input.display().to_string())?;
    plan.write_data(&Data::Wire(n.to_wire()))?;
    if let Some(path) = &a.out.report {
        m.insert("num_vertices".into(), json!(n.num_vertices()));
        m.insert("num_edges".into(), json!(n.num_edges()));
        let r = envelope(command, vec![entry], Some(output_entry(&plan)), m);
        write_report(path, r, a.out.pretty)?;
    }
    Ok(Status::Success)
}

/// One value per row of a .txt/.csv (numbers separated by whitespace or commas, `#`
/// comments) or the single column of a .dmat.
fn read_values(path: &Path) -> Result<Vec<f64>> {
    let shown = path.display();
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    if ext.as_deref() == Some("dmat") {
        let l = read_data(path, Some("dmat"))?;
        let Data::Matrix(m) = l.data else {
            bail!("{shown}: not a matrix");
        };
        anyhow::ensure!(
            m.cols == 1 || m.rows == 1,
            "{shown}: expected one column of values, found {}×{}",
            m.rows,
            m.cols
        );
        return Ok(m.data);
    }
    let text = std::fs::read_to_string(path).map_err(|e| anyhow!("{shown}: cannot read: {e}"))?;
    let mut v = Vec::new();
    for (no, line) in text.lines().enumerate() {
        let line = line.split('#').next().unwrap_or("");
        for w in line
            .split(|c: char| c == ',' || c.is_whitespace())
            .filter(|w| !w.is_empty())
        {
            v.push(
                w.parse::<f64>()
                    .map_err(|_| anyhow!("{shown}:{}: {w:?} is not a number", no + 1))?,
            );
        }
    }
    Ok(v)
}

fn read_parameters(path: &Path, n: &Network) -> Result<Parameters> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| anyhow!("{}: cannot read: {e}", path.display()))?;
    Parameters::from_json(&text, n).map_err(|e| anyhow!("{}: {e}", path.display()))
}

/// The thickness a network carries from parameters (`thickness` attribute of a tiling).
fn thickness_of(n: &Network, fallback: f64) -> Result<Thickness> {
    match n.attribute("thickness") {
        Some(a) => {
            let mut v = a.values.clone();
            for x in v.iter_mut().filter(|x| !x.is_finite()) {
                *x = fallback;
            }
            Ok(if a.vertex_wise {
                Thickness::PerVertex(v)
            } else {
                Thickness::PerEdge(v)
            })
        }
        None => Ok(Thickness::Uniform(fallback)),
    }
}

/// Genus of a closed mesh from its Euler characteristic and components.
fn topology_fields(m: &Mesh, f: &mut Map<String, Value>) {
    f.insert("num_vertices".into(), json!(m.num_vertices()));
    f.insert("num_faces".into(), json!(m.num_faces()));
    if m.dim != 3 {
        return;
    }
    let t = EdgeTable::new(m);
    let closed = t.boundary_edges().is_empty();
    let chi = m.num_vertices() as i64 - t.len() as i64 + m.num_faces() as i64;
    let comps = pymesh_core::topology::num_vertex_components(m) as i64;
    f.insert("closed".into(), json!(closed));
    f.insert("euler_characteristic".into(), json!(chi));
    f.insert("num_components".into(), json!(comps));
    f.insert(
        "genus".into(),
        if closed {
            json!((2 * comps - chi) / 2)
        } else {
            Value::Null
        },
    );
}

fn inflate_fields(i: &InflateInfo, f: &mut Map<String, Value>) {
    f.insert("num_joints".into(), json!(i.num_joints));
    f.insert("num_pipes".into(), json!(i.num_pipes));
    f.insert("num_short_edges".into(), json!(i.num_short_edges));
    f.insert("num_merged_vertices".into(), json!(i.num_merged_vertices));
    f.insert("num_duplicated_edges".into(), json!(i.num_duplicated_edges));
    f.insert("num_self_loops".into(), json!(i.num_self_loops));
    f.insert(
        "num_isolated_vertices".into(),
        json!(i.num_isolated_vertices),
    );
}

/// Inflates (plain or periodic), writes the mesh and the report.
#[allow(clippy::too_many_arguments)]
fn inflate_and_write(
    g: &Global,
    command: &str,
    n: &Network,
    t: &Thickness,
    opts: &InflateOptions,
    periodic: bool,
    plan: &OutputPlan,
    out: &OutputArgs,
    inputs: Vec<Value>,
    mut f: Map<String, Value>,
    start: Instant,
) -> Result<Status> {
    let t0 = Instant::now();
    let (mut mesh, info) = if periodic {
        let (m, p) = pymesh_wires::periodic::inflate_periodic(n, t, opts)?;
        f.insert("phantom_vertices".into(), json!(p.phantom_vertices));
        f.insert("phantom_edges".into(), json!(p.phantom_edges));
        f.insert("num_boundary_faces".into(), json!(p.num_boundary_faces));
        (m, p.inflate)
    } else {
        pymesh_wires::inflate(n, t, opts)?
    };
    let compute = t0.elapsed().as_secs_f64();
    if g.verbose > 0 && !g.quiet {
        eprintln!(
            "pymesh: {command}: {} joints, {} pipes → {} vertices, {} faces ({} short edges merged)",
            info.num_joints,
            info.num_pipes,
            mesh.num_vertices(),
            mesh.num_faces(),
            info.num_short_edges
        );
    }
    if info.num_short_edges > 0 && !g.quiet {
        eprintln!(
            "pymesh: warning: {} edge(s) too short for their joints at this thickness were \
             absorbed into merged joints (their holes may close); a smaller thickness keeps them",
            info.num_short_edges
        );
    }
    let dropped = plan.fit(&mut mesh);
    if !dropped.is_empty() && !g.quiet {
        eprintln!(
            "pymesh: warning: {} cannot hold {}; dropped",
            plan.format.name().to_uppercase(),
            dropped.join(", ")
        );
    }
    plan.write(&mesh)?;
    if let Some(path) = &out.report {
        topology_fields(&mesh, &mut f);
        inflate_fields(&info, &mut f);
        f.insert("profile".into(), json!(opts.profile));
        f.insert("refine_order".into(), json!(opts.refine_order));
        f.insert("periodic".into(), json!(periodic));
        f.insert("dropped".into(), json!(dropped));
        if out.timings {
            f.insert(
                "timings".into(),
                json!({"inflate": compute, "total": start.elapsed().as_secs_f64(),
                       "struts_per_second": n.num_edges() as f64 / compute.max(1e-9)}),
            );
        }
        let r = envelope(command, inputs, Some(output_entry(plan)), f);
        write_report(path, r, out.pretty)?;
    }
    Ok(Status::Success)
}

/// Runs `inflate`.
pub fn inflate(g: &Global, a: InflateArgs) -> Result<Status> {
    let start = Instant::now();
    let plan = mesh_plan(&a.out)?;
    let (mut n, entry) = read_network(&a.input, &a.format)?;
    let shown = a.input.display().to_string();
    let mut f = Map::new();
    let t = if let Some(p) = &a.parameters {
        let params = read_parameters(p, &n)?;
        anyhow::ensure!(
            params.variables().is_empty(),
            "{}: variables ({}) need a guide mesh's cell attributes: use `pymesh tile --guide-mesh`",
            p.display(),
            params.variables().join(", ")
        );
        let default = a.thickness.unwrap_or(params.default_thickness);
        let mut params = params;
        params.default_thickness = default;
        let o = compute_symmetry_orbits(&n);
        let (th, off) = params
            .evaluate(&n, &o, &BTreeMap::new())
            .map_err(|e| anyhow!("{}: {e}", p.display()))?;
        n.offset(&off).map_err(|e| anyhow!("{e}"))?;
        f.insert("parameters".into(), json!(p.display().to_string()));
        match params.thickness_type {
            ThicknessType::Vertex => Thickness::PerVertex(th),
            ThicknessType::Edge => Thickness::PerEdge(th),
        }
    } else if let Some(file) = &a.thickness_file {
        let v = read_values(file)?;
        let per_edge = a.per_edge && !a.per_vertex;
        let (rows, what) = if per_edge {
            (n.num_edges(), "edges")
        } else {
            (n.num_vertices(), "vertices")
        };
        anyhow::ensure!(
            v.len() == rows,
            "{}: {} values for {rows} {what} of {shown}",
            file.display(),
            v.len()
        );
        if per_edge {
            Thickness::PerEdge(v)
        } else {
            Thickness::PerVertex(v)
        }
    } else {
        Thickness::Uniform(a.thickness.expect("clap requires one"))
    };
    let opts = a.opts.options();
    inflate_and_write(
        g,
        "inflate",
        &n,
        &t,
        &opts,
        a.periodic,
        &plan,
        &a.out,
        vec![entry],
        f,
        start,
    )
    .map_err(|e| anyhow!("{shown}: {e:#}"))
}

/// A mesh read for a guide.
fn read_guide(path: &Path) -> Result<(Mesh, Value)> {
    let l = read_data(path, None)?;
    let entry = read_entry(&l.info, &l.path);
    match l.data {
        Data::Mesh(m) => Ok((m, entry)),
        _ => bail!("{}: a guide must be a mesh", l.path),
    }
}

/// Runs `tile`.
pub fn tile_cmd(g: &Global, a: TileArgs) -> Result<Status> {
    let start = Instant::now();
    if let Some(cfg) = &a.config {
        return microstructure(g, &a, cfg, start);
    }
    let input = a
        .input
        .as_ref()
        .expect("clap requires WIRE without --config");
    let (pattern, entry) = read_network(input, &a.format)?;
    let mut inputs = vec![entry];
    let cells = if let Some(gm) = &a.guide_mesh {
        let (guide, ge) = read_guide(gm)?;
        inputs.push(ge);
        guide_cells(&guide).map_err(|e| anyhow!("{}: {e}", gm.display()))?
    } else {
        anyhow::ensure!(
            !a.bbox.is_empty(),
            "give --bbox MIN MAX with --reps, --guide-mesh MESH or --config FILE"
        );
        anyhow::ensure!(
            a.bbox.len() == 2 * pattern.dim,
            "--bbox takes {} numbers for a {}D pattern (MIN then MAX)",
            2 * pattern.dim,
            pattern.dim
        );
        anyhow::ensure!(
            a.reps.len() == pattern.dim,
            "--reps takes {} counts for a {}D pattern",
            pattern.dim,
            pattern.dim
        );
        let d = pattern.dim;
        bbox_cells(&a.bbox[..d], &a.bbox[d..], &a.reps)?
    };
    let mut params = a
        .parameters
        .as_ref()
        .map(|p| read_parameters(p, &pattern))
        .transpose()?;
    if let (Some(p), Some(t)) = (params.as_mut(), a.inflate) {
        // T is the thickness where no parameter applies.
        p.default_thickness = t;
    }
    let (tiled, info) = tile(std::slice::from_ref(&pattern), &[params.clone()], &cells)?;
    let mut f = Map::new();
    f.insert("num_cells".into(), json!(info.num_cells));
    f.insert(
        "num_merged_vertices".into(),
        json!(info.num_merged_vertices),
    );
    f.insert("num_removed_edges".into(), json!(info.num_removed_edges));
    f.insert("num_wire_vertices".into(), json!(tiled.num_vertices()));
    f.insert("num_wire_edges".into(), json!(tiled.num_edges()));
    match a.inflate {
        Some(t) => {
            let plan = mesh_plan(&a.out)?;
            let th = thickness_of(&tiled, t)?;
            inflate_and_write(
                g,
                "tile",
                &tiled,
                &th,
                &a.opts.options(),
                false,
                &plan,
                &a.out,
                inputs,
                f,
                start,
            )
        }
        None => {
            let plan = wire_plan(&a.out)?;
            plan.write_data(&Data::Wire(tiled.to_wire()))?;
            if let Some(path) = &a.out.report {
                f.insert("num_vertices".into(), json!(tiled.num_vertices()));
                f.insert("num_edges".into(), json!(tiled.num_edges()));
                let r = envelope("tile", inputs, Some(output_entry(&plan)), f);
                write_report(path, r, a.out.pretty)?;
            }
            Ok(Status::Success)
        }
    }
}

/// PyMesh's microstructure_gen.py config (reference pymesh-anchor.md §4.8).
fn microstructure(g: &Global, a: &TileArgs, cfg: &Path, start: Instant) -> Result<Status> {
    let shown = cfg.display().to_string();
    let text = std::fs::read_to_string(cfg).map_err(|e| anyhow!("{shown}: cannot read: {e}"))?;
    let j: Value = serde_json::from_str(&text).map_err(|e| anyhow!("{shown}: not JSON: {e}"))?;
    let c = j
        .as_object()
        .ok_or_else(|| anyhow!("{shown}: expected a JSON object"))?;
    let dir = cfg.parent().map(Path::to_path_buf).unwrap_or_default();
    let path_of = |k: &str| -> Option<PathBuf> {
        c.get(k).and_then(Value::as_str).map(|s| {
            let p = PathBuf::from(s);
            if p.is_absolute() { p } else { dir.join(p) }
        })
    };
    let nums = |k: &str| -> Result<Option<Vec<f64>>> {
        match c.get(k) {
            None => Ok(None),
            Some(v) => v
                .as_array()
                .and_then(|a| a.iter().map(Value::as_f64).collect::<Option<Vec<f64>>>())
                .map(Some)
                .ok_or_else(|| anyhow!("{shown}: {k} must be a list of numbers")),
        }
    };
    let thickness = c.get("thickness").and_then(Value::as_f64).unwrap_or(0.5);
    let subdiv = c.get("subdiv").and_then(Value::as_u64).unwrap_or(1) as usize;
    let method = match c
        .get("subdiv_method")
        .and_then(Value::as_str)
        .unwrap_or("simple")
    {
        "simple" => SubdivisionMethod::Simple,
        "loop" => SubdivisionMethod::Loop,
        m => bail!("{shown}: subdiv_method {m:?}: simple or loop"),
    };
    let trim = c.get("trim").and_then(Value::as_bool).unwrap_or(false);
    let periodic = c.get("periodic").and_then(Value::as_bool).unwrap_or(false);
    let mut inputs = Vec::new();
    // Patterns: one, or a list file (mixed mode).
    let mut patterns = Vec::new();
    if let Some(p) = path_of("wire_network") {
        let (n, e) = read_network(&p, &InputFormat { input_format: None })?;
        inputs.push(e);
        patterns.push(n);
    } else if let Some(list) = path_of("wire_list_file") {
        let t = std::fs::read_to_string(&list)
            .map_err(|e| anyhow!("{}: cannot read: {e}", list.display()))?;
        let base = list.parent().map(Path::to_path_buf).unwrap_or_default();
        for line in t
            .lines()
            .map(str::trim)
            .filter(|l| !l.is_empty() && !l.starts_with('#'))
        {
            let p = PathBuf::from(line);
            let p = if p.is_absolute() { p } else { base.join(p) };
            let (n, e) = read_network(&p, &InputFormat { input_format: None })?;
            inputs.push(e);
            patterns.push(n);
        }
    } else {
        bail!("{shown}: give wire_network or wire_list_file");
    }
    anyhow::ensure!(!patterns.is_empty(), "{shown}: no pattern");
    let mixed = path_of("wire_list_file").is_some() && path_of("wire_network").is_none();
    // Parameters per pattern.
    let mut params: Vec<Option<Parameters>> = Vec::new();
    for p in &patterns {
        let mut pp = if let Some(m) = path_of("modifier_file").or(path_of("dof_file")) {
            read_parameters(&m, p)?
        } else if mixed {
            // Cells give dof_0.. in the layout of dof_type / thickness_type.
            let ot = match c
                .get("dof_type")
                .and_then(Value::as_str)
                .unwrap_or("isotropic")
            {
                "isotropic" => OrbitType::Isotropic,
                "orthotropic" => OrbitType::Orthotropic,
                o => bail!("{shown}: dof_type {o:?}"),
            };
            let tt = match c
                .get("thickness_type")
                .and_then(Value::as_str)
                .unwrap_or("vertex")
            {
                "vertex" => ThicknessType::Vertex,
                "edge" => ThicknessType::Edge,
                o => bail!("{shown}: thickness_type {o:?}"),
            };
            let o = compute_symmetry_orbits(p);
            let l = layout(p, &o, ot, tt);
            let mut pp = Parameters::uniform(thickness);
            pp.orbit_type = ot;
            pp.thickness_type = tt;
            for i in 0..l.num_thickness {
                pp.thickness
                    .push((i as u32, PValue::Var(format!("dof_{i}"))));
            }
            for (k, (orbit, kind)) in l.offsets.iter().enumerate() {
                pp.offsets.push(OffsetParam {
                    orbit: *orbit,
                    kind: *kind,
                    value: PValue::Var(format!("dof_{}", l.num_thickness + k)),
                });
            }
            pp
        } else {
            Parameters::uniform(thickness)
        };
        if c.contains_key("thickness") {
            pp.default_thickness = thickness;
        }
        params.push(Some(pp));
    }
    let cells: Vec<Cell> = if let Some(gm) = path_of("guide_mesh") {
        let (guide, ge) = read_guide(&gm)?;
        inputs.push(ge);
        guide_cells(&guide).map_err(|e| anyhow!("{}: {e}", gm.display()))?
    } else {
        let (lo, hi, reps) = (nums("bbox_min")?, nums("bbox_max")?, nums("repeats")?);
        match (lo, hi, reps) {
            (Some(lo), Some(hi), Some(r)) => {
                let reps: Vec<usize> = r.iter().map(|&x| x.max(0.0) as usize).collect();
                bbox_cells(&lo, &hi, &reps)?
            }
            _ => bail!("{shown}: give guide_mesh, or bbox_min, bbox_max and repeats"),
        }
    };
    let (mut tiled, info) = tile(&patterns, &params, &cells)?;
    if trim {
        tiled.trim()?;
    }
    if let Some(w) = path_of("output_wire_network") {
        let out = OutputArgs {
            output: w,
            format: Some("wire".into()),
            ..a.out.clone()
        };
        OutputPlan::new(&out, None)?.write_data(&Data::Wire(tiled.to_wire()))?;
    }
    let plan = mesh_plan(&a.out)?;
    let th = thickness_of(&tiled, thickness)?;
    let opts = InflateOptions {
        refine_order: subdiv,
        refine_method: method,
        profile: a.opts.profile,
        pipe_aspect: a.opts.pipe_aspect,
    };
    let mut f = Map::new();
    f.insert("num_cells".into(), json!(info.num_cells));
    f.insert("num_wire_vertices".into(), json!(tiled.num_vertices()));
    f.insert("num_wire_edges".into(), json!(tiled.num_edges()));
    f.insert("config".into(), json!(shown));
    inflate_and_write(
        g, "tile", &tiled, &th, &opts, periodic, &plan, &a.out, inputs, f, start,
    )
}
