//! The cleanup commands (PyMesh's meshutils): one mesh in, one mesh out, and the
//! operation's info in the report. `separate` and `merge`, which have several
//! outputs or inputs, are here too.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Result, anyhow, bail};
use pymesh_algo::cleanup::{self, Connectivity};
use pymesh_core::{Domain, Mesh};
use pymesh_io::{Data, ReadOptions};
use serde_json::{Map, Value, json};

use crate::Status;
use crate::cli::{Global, InputFormat, OutputArgs};
use crate::cli_cleanup::*;
use crate::io_plan::{LoadedData, OutputPlan, kind_name, read_data_with};
use crate::report::{envelope, output_entry, read_entry, write_report};

/// What an operation gives back: the mesh, its info (counts) and its index maps
/// (only turned into JSON with --maps: a map has one entry per element).
pub(crate) struct Outcome {
    pub mesh: Mesh,
    pub info: Map<String, Value>,
    pub maps: Vec<(&'static str, Vec<u32>)>,
}

/// Reads a mesh (refusing files that hold something else).
pub(crate) fn read_mesh(input: &Path, format: &InputFormat) -> Result<(Mesh, LoadedData)> {
    read_mesh_with(input, format, &ReadOptions::default())
}

fn read_mesh_with(
    input: &Path,
    format: &InputFormat,
    opts: &ReadOptions,
) -> Result<(Mesh, LoadedData)> {
    let mut loaded = read_data_with(input, format.input_format.as_deref(), opts)?;
    let data = std::mem::replace(&mut loaded.data, Data::Mesh(Mesh::empty(3)));
    match data {
        Data::Mesh(m) => Ok((m, loaded)),
        _ => bail!(
            "{}: a {} file holds a {}, not a mesh",
            loaded.path,
            loaded.format,
            kind_name(loaded.format.kind())
        ),
    }
}

/// The output plan, checked before anything is computed: a mesh format, and no
/// report on stdout when the mesh goes there.
pub(crate) fn plan_for(out: &OutputArgs, default: pymesh_io::Format) -> Result<OutputPlan> {
    let plan = OutputPlan::new(out, Some(default))?;
    anyhow::ensure!(
        plan.format.kind() == pymesh_io::Kind::Mesh,
        "cannot write a mesh as {}",
        plan.format
    );
    anyhow::ensure!(
        !(plan.is_stdout() && out.report.as_deref().is_some_and(|r| r.as_os_str() == "-")),
        "--report - needs the mesh to go to a file (-o PATH)"
    );
    Ok(plan)
}

/// Drops what the output format cannot hold (warning), writes the mesh.
pub(crate) fn fit_and_write(g: &Global, plan: &OutputPlan, mesh: &mut Mesh) -> Result<Vec<String>> {
    let dropped = plan.fit(mesh);
    if !dropped.is_empty() && !g.quiet {
        eprintln!(
            "pymesh: warning: {} cannot hold {}; dropped",
            plan.format.name().to_uppercase(),
            dropped.join(", ")
        );
    }
    plan.write(mesh)?;
    Ok(dropped)
}

/// The counts every mesh-writing report holds.
pub(crate) fn counts(mesh: &Mesh, fields: &mut Map<String, Value>) {
    fields.insert("num_vertices".into(), json!(mesh.num_vertices()));
    fields.insert("num_faces".into(), json!(mesh.num_faces()));
    fields.insert("num_voxels".into(), json!(mesh.num_voxels()));
}

/// Reads `io.input`, applies `op`, writes the result and the report.
pub(crate) fn run_op(
    g: &Global,
    command: &str,
    io: &MeshIo,
    op: impl FnOnce(&Mesh) -> Result<Outcome>,
) -> Result<Status> {
    run_op_with(g, command, io, &ReadOptions::default(), op)
}

/// [`run_op`] with reader options.
fn run_op_with(
    g: &Global,
    command: &str,
    io: &MeshIo,
    opts: &ReadOptions,
    op: impl FnOnce(&Mesh) -> Result<Outcome>,
) -> Result<Status> {
    let start = Instant::now();
    let (mesh, loaded) = read_mesh_with(&io.input, &io.format, opts)?;
    let plan = plan_for(&io.out, loaded.format)?;
    let read_time = start.elapsed().as_secs_f64();
    let mut outcome = op(&mesh).map_err(|e| anyhow!("{command}: {e:#}"))?;
    drop_in_background(mesh);
    let compute_time = start.elapsed().as_secs_f64() - read_time;
    let dropped = fit_and_write(g, &plan, &mut outcome.mesh)?;
    let write_time = start.elapsed().as_secs_f64() - read_time - compute_time;
    if let Some(path) = &io.out.report {
        let mut fields = outcome.info;
        counts(&outcome.mesh, &mut fields);
        fields.insert("dropped".into(), json!(dropped));
        if io.maps {
            for (name, map) in outcome.maps {
                fields.insert(name.into(), json!(map));
            }
        }
        if io.out.timings {
            fields.insert(
                "timings".into(),
                json!({"read": read_time, "compute": compute_time, "write": write_time,
                       "total": start.elapsed().as_secs_f64()}),
            );
        }
        let inputs = vec![read_entry(&loaded.info, &loaded.path)];
        let report = envelope(command, inputs, Some(output_entry(&plan)), fields);
        write_report(path, report, io.out.pretty)?;
    }
    Ok(Status::Success)
}

/// Frees `mesh` on another thread: unmapping a large input's pages then overlaps the
/// write of the output instead of delaying it (dropped here if no thread starts).
pub(crate) fn drop_in_background(mesh: Mesh) {
    let _ = std::thread::Builder::new()
        .name("pymesh-free".into())
        .spawn(move || drop(mesh));
}

fn info(pairs: &[(&str, Value)]) -> Map<String, Value> {
    pairs
        .iter()
        .map(|(k, v)| (k.to_string(), v.clone()))
        .collect()
}

/// Comma-separated numbers (`what` names the option in errors).
pub(crate) fn numbers(text: &str, what: &str) -> Result<Vec<f64>> {
    text.split(',')
        .map(|t| {
            let t = t.trim();
            t.parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| anyhow!("{what}: '{t}' is not a finite number"))
        })
        .collect()
}

/// `0,5,10-20` → indices (ranges inclusive), in the order given.
pub(crate) fn index_list(text: &str, what: &str) -> Result<Vec<u32>> {
    let mut out = Vec::new();
    for part in text.split(',').map(str::trim).filter(|p| !p.is_empty()) {
        let parse = |t: &str| -> Result<u32> {
            t.trim()
                .parse::<u32>()
                .map_err(|_| anyhow!("{what}: '{t}' is not an index (0-based, below 2^32)"))
        };
        match part.split_once('-') {
            Some((a, b)) => {
                let (a, b) = (parse(a)?, parse(b)?);
                anyhow::ensure!(a <= b, "{what}: range {part} runs backwards");
                anyhow::ensure!(
                    (b - a) as usize + out.len() <= 1 << 28,
                    "{what}: more than 2^28 indices"
                );
                out.extend(a..=b);
            }
            None => out.push(parse(part)?),
        }
    }
    anyhow::ensure!(!out.is_empty(), "{what}: give at least one index");
    Ok(out)
}

pub fn remove_nan(g: &Global, a: RemoveNanArgs) -> Result<Status> {
    let opts = ReadOptions {
        allow_non_finite: true,
    };
    run_op_with(g, "remove-nan", &a.io, &opts, |m| {
        let (mesh, i, ori) = cleanup::remove_nan(m);
        Ok(Outcome {
            mesh,
            info: info(&[
                ("num_vertex_fixed", json!(i.num_vertex_fixed)),
                ("num_iterations", json!(i.num_iterations)),
                ("num_vertex_removed", json!(i.num_vertex_removed)),
                ("num_face_removed", json!(i.num_face_removed)),
                ("num_uv_fixed", json!(i.num_uv_fixed)),
            ]),
            maps: vec![("ori_vertex_index", ori)],
        })
    })
}

pub fn remove_isolated(g: &Global, a: RemoveIsolatedArgs) -> Result<Status> {
    run_op(g, "remove-isolated-vertices", &a.io, |m| {
        let (mesh, i) = cleanup::remove_isolated_vertices(m);
        Ok(Outcome {
            mesh,
            info: info(&[("num_vertex_removed", json!(i.num_vertex_removed))]),
            maps: vec![("ori_vertex_index", i.ori_vertex_index)],
        })
    })
}

pub fn remove_duplicated_vertices(g: &Global, a: RemoveDuplicatedVerticesArgs) -> Result<Status> {
    let (tol, importance) = (a.tol, a.importance.clone());
    run_op(g, "remove-duplicated-vertices", &a.io, |m| {
        let imp = match &importance {
            Some(name) => {
                let attr = m
                    .attribute(name)
                    .ok_or_else(|| anyhow!("--importance: the mesh has no attribute '{name}'"))?;
                anyhow::ensure!(
                    attr.domain == Domain::Vertex && attr.width == 1,
                    "--importance: '{name}' must be a vertex scalar (it is {} x {})",
                    attr.domain.name(),
                    attr.width
                );
                Some(attr.values.as_slice())
            }
            None => None,
        };
        let (mesh, i) = cleanup::remove_duplicated_vertices(m, tol, imp)?;
        Ok(Outcome {
            mesh,
            info: info(&[("num_vertex_merged", json!(i.num_vertex_merged))]),
            maps: vec![("index_map", i.index_map)],
        })
    })
}

pub fn remove_duplicated_faces(g: &Global, a: RemoveDuplicatedFacesArgs) -> Result<Status> {
    let fins_only = a.fins_only;
    run_op(g, "remove-duplicated-faces", &a.io, |m| {
        let (mesh, i) = cleanup::remove_duplicated_faces(m, fins_only);
        Ok(Outcome {
            info: info(&[("num_face_removed", json!(m.num_faces() - mesh.num_faces()))]),
            mesh,
            maps: vec![("ori_face_index", i.ori_face_index)],
        })
    })
}

pub fn submesh(g: &Global, a: SubmeshArgs) -> Result<Status> {
    let chosen = index_list(&a.faces, "--faces")?;
    let rings = a.rings;
    run_op(g, "submesh", &a.io, |m| {
        let (mesh, i) = cleanup::submesh(m, &chosen, rings)?;
        let key = if i.domain == Domain::Voxel {
            "ori_voxel_index"
        } else {
            "ori_face_index"
        };
        Ok(Outcome {
            mesh,
            info: info(&[
                (
                    "num_selected",
                    json!(i.ring.iter().filter(|&&r| r == 0).count()),
                ),
                ("rings", json!(rings)),
            ]),
            maps: vec![(key, i.ori_elem_index), ("ring", i.ring)],
        })
    })
}

pub fn tet_boundary(g: &Global, a: TetBoundaryArgs) -> Result<Status> {
    run_op(g, "tet-boundary", &a.io, |m| {
        let (mesh, i) = cleanup::tet_boundary(m)?;
        Ok(Outcome {
            mesh,
            info: info(&[("num_vertex_removed", json!(i.num_vertex_removed))]),
            maps: vec![("ori_vertex_index", i.ori_vertex_index)],
        })
    })
}

/// `x`, `y`, `z` or three numbers, then degrees.
fn rotation(text: &str) -> Result<([f64; 3], f64)> {
    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
    let (axis, deg) = match parts.as_slice() {
        [axis, deg] => {
            let a = match axis.to_ascii_lowercase().as_str() {
                "x" => [1.0, 0.0, 0.0],
                "y" => [0.0, 1.0, 0.0],
                "z" => [0.0, 0.0, 1.0],
                other => bail!("--rotate: axis '{other}' is not x, y, z or three numbers"),
            };
            (a, *deg)
        }
        [x, y, z, deg] => {
            let v = numbers(&format!("{x},{y},{z}"), "--rotate")?;
            ([v[0], v[1], v[2]], *deg)
        }
        _ => bail!("--rotate: give AXIS,DEGREES (AXIS x, y, z or three numbers)"),
    };
    let deg = numbers(deg, "--rotate")?[0];
    Ok((axis, deg))
}

pub fn transform(g: &Global, a: TransformArgs) -> Result<Status> {
    anyhow::ensure!(
        a.scale.is_some() || a.rotate.is_some() || a.translate.is_some(),
        "nothing to do: give --scale, --rotate or --translate"
    );
    let scale = a
        .scale
        .as_deref()
        .map(|s| numbers(s, "--scale"))
        .transpose()?;
    let rotate = a.rotate.as_deref().map(rotation).transpose()?;
    let translate = a
        .translate
        .as_deref()
        .map(|s| numbers(s, "--translate"))
        .transpose()?;
    run_op(g, "transform", &a.io, |m| {
        let d = m.dim;
        let mut mesh = m.clone();
        let mut fields = Map::new();
        if let Some(s) = &scale {
            let factors = if s.len() == 1 {
                vec![s[0]; d]
            } else {
                s.clone()
            };
            mesh = cleanup::scale_mesh(&mesh, &factors)?;
            fields.insert("scale".into(), json!(factors));
        }
        let offset = translate.clone().unwrap_or_else(|| vec![0.0; d]);
        anyhow::ensure!(
            offset.len() == d,
            "--translate: give {d} numbers for a {d}D mesh, not {}",
            offset.len()
        );
        let (axis, deg) = rotate.unwrap_or(([0.0, 0.0, 1.0], 0.0));
        mesh = cleanup::rigid_transform(&mesh, axis, deg, &offset)?;
        if rotate.is_some() {
            fields.insert("rotation_axis".into(), json!(axis));
            fields.insert("rotation_angle".into(), json!(deg));
        }
        fields.insert("translate".into(), json!(offset));
        Ok(Outcome {
            mesh,
            info: fields,
            maps: Vec::new(),
        })
    })
}

/// `part.ply` → `part_cc3.ply`.
fn component_path(out: &Path, i: usize) -> PathBuf {
    let stem = out
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let name = match out.extension() {
        Some(e) => format!("{stem}_cc{i}.{}", e.to_string_lossy()),
        None => format!("{stem}_cc{i}"),
    };
    out.with_file_name(name)
}

pub fn separate(g: &Global, a: SeparateArgs) -> Result<Status> {
    let start = Instant::now();
    let connectivity = match a.connectivity {
        ConnectivityArg::Auto => Connectivity::Auto,
        ConnectivityArg::Vertex => Connectivity::Vertex,
        ConnectivityArg::Face => Connectivity::Face,
        ConnectivityArg::Voxel => Connectivity::Voxel,
    };
    if a.highlight {
        return run_op(g, "separate", &a.io, |m| {
            let (labels, n, domain) =
                pymesh_algo::cleanup::separate::component_index(m, connectivity)?;
            let mut mesh = m.clone();
            mesh.attributes.insert(
                "component_index".into(),
                pymesh_algo::carry::index_attribute(domain, &labels),
            );
            Ok(Outcome {
                mesh,
                info: info(&[("num_components", json!(n))]),
                maps: Vec::new(),
            })
        });
    }
    let (mesh, loaded) = read_mesh(&a.io.input, &a.io.format)?;
    let plan = plan_for(&a.io.out, loaded.format)?;
    anyhow::ensure!(
        !plan.is_stdout(),
        "separate writes one file per component; give -o PATH (or --highlight for one output)"
    );
    let parts =
        cleanup::separate_mesh(&mesh, connectivity).map_err(|e| anyhow!("separate: {e}"))?;
    drop(mesh);
    let mut entries = Vec::new();
    for (i, mut part) in parts.into_iter().enumerate() {
        let out = OutputArgs {
            output: component_path(&a.io.out.output, i),
            ..a.io.out.clone()
        };
        let plan_i = OutputPlan::new(&out, Some(loaded.format))?;
        let dropped = fit_and_write(g, &plan_i, &mut part.mesh)?;
        let mut e = Map::new();
        e.insert("path".into(), json!(plan_i.path.display().to_string()));
        counts(&part.mesh, &mut e);
        e.insert("dropped".into(), json!(dropped));
        if a.io.maps {
            e.insert("ori_vertex_index".into(), json!(part.ori_vertex_index));
            e.insert("ori_elem_index".into(), json!(part.ori_elem_index));
        }
        entries.push(Value::Object(e));
    }
    if let Some(path) = &a.io.out.report {
        let mut fields = Map::new();
        fields.insert("num_components".into(), json!(entries.len()));
        fields.insert("components".into(), Value::Array(entries));
        if a.io.out.timings {
            fields.insert(
                "timings".into(),
                json!({"total": start.elapsed().as_secs_f64()}),
            );
        }
        let inputs = vec![read_entry(&loaded.info, &loaded.path)];
        let report = envelope("separate", inputs, None, fields);
        write_report(path, report, a.io.out.pretty)?;
    }
    Ok(Status::Success)
}

pub fn merge(g: &Global, a: MergeArgs) -> Result<Status> {
    let start = Instant::now();
    anyhow::ensure!(
        a.inputs.iter().filter(|p| p.as_os_str() == "-").count() <= 1,
        "stdin (-) can be read once"
    );
    let mut meshes = Vec::new();
    let mut inputs = Vec::new();
    let mut first_format = None;
    for p in &a.inputs {
        let (m, loaded) = read_mesh(p, &a.format)?;
        first_format.get_or_insert(loaded.format);
        inputs.push(read_entry(&loaded.info, &loaded.path));
        meshes.push(m);
    }
    let plan = plan_for(&a.out, first_format.expect("at least one input"))?;
    let refs: Vec<&Mesh> = meshes.iter().collect();
    let (mut mesh, i, dropped_attrs) =
        cleanup::merge_meshes(&refs).map_err(|e| anyhow!("merge: {e}"))?;
    drop(meshes);
    if !dropped_attrs.is_empty() && !g.quiet {
        eprintln!(
            "pymesh: warning: attributes not in every input (or of different shapes) dropped: {}",
            dropped_attrs.join(", ")
        );
    }
    let dropped = fit_and_write(g, &plan, &mut mesh)?;
    if let Some(path) = &a.out.report {
        let mut fields = Map::new();
        counts(&mesh, &mut fields);
        fields.insert("num_inputs".into(), json!(a.inputs.len()));
        fields.insert("dropped".into(), json!([dropped, dropped_attrs].concat()));
        if a.maps {
            fields.insert("vertex_sources".into(), json!(i.vertex_sources));
            fields.insert("face_sources".into(), json!(i.face_sources));
            fields.insert("voxel_sources".into(), json!(i.voxel_sources));
        }
        if a.out.timings {
            fields.insert(
                "timings".into(),
                json!({"total": start.elapsed().as_secs_f64()}),
            );
        }
        let report = envelope("merge", inputs, Some(output_entry(&plan)), fields);
        write_report(path, report, a.out.pretty)?;
    }
    Ok(Status::Success)
}

pub fn collapse(g: &Global, a: CollapseArgs) -> Result<Status> {
    anyhow::ensure!(
        a.abs_threshold.is_some() || a.rel_threshold.is_some(),
        "give --abs-threshold or --rel-threshold"
    );
    let params = cleanup::CollapseParams {
        abs_threshold: a.abs_threshold.unwrap_or(0.0),
        rel_threshold: a.rel_threshold,
        preserve_feature: a.preserve_feature,
        feature_angle: a.feature_angle,
    };
    run_op(g, "collapse", &a.io, |m| {
        let (mesh, i) = cleanup::collapse_short_edges(m, &params)?;
        Ok(Outcome {
            mesh,
            info: info(&[
                ("threshold", json!(i.threshold)),
                ("num_edge_collapsed", json!(i.num_edge_collapsed)),
                ("num_short_edges_left", json!(i.num_short_edges_left)),
                ("num_components_removed", json!(i.num_components_removed)),
                (
                    "num_degenerate_faces_removed",
                    json!(i.num_degenerate_faces_removed),
                ),
            ]),
            maps: vec![("face_sources", i.face_sources)],
        })
    })
}

/// The counts of an operation that maps each output element to an input one.
fn element_map_outcome(
    input: &Mesh,
    mesh: Mesh,
    map: Vec<u32>,
    name: &'static str,
    volume: bool,
) -> Outcome {
    let (n_in, n_out) = if volume {
        (input.num_voxels(), mesh.num_voxels())
    } else {
        (input.num_faces(), mesh.num_faces())
    };
    let what = if volume { "voxels" } else { "faces" };
    Outcome {
        info: info(&[
            (&format!("num_input_{what}"), json!(n_in)),
            (&format!("num_output_{what}"), json!(n_out)),
        ]),
        mesh,
        maps: vec![(name, map)],
    }
}

pub fn split(g: &Global, a: SplitArgs) -> Result<Status> {
    let l = a.max_edge_length;
    run_op(g, "split", &a.io, |m| {
        let (mesh, map) = pymesh_algo::remesh::split_long_edges(m, l)?;
        let mut o = element_map_outcome(m, mesh, map, "ori_face_index", false);
        o.info.insert("max_edge_length".into(), json!(l));
        Ok(o)
    })
}

pub fn subdivide(g: &Global, a: SubdivideArgs) -> Result<Status> {
    use pymesh_algo::remesh::SubdivisionMethod;
    let (method, name) = match a.method {
        SubdivisionArg::Simple => (SubdivisionMethod::Simple, "simple"),
        SubdivisionArg::Loop => (SubdivisionMethod::Loop, "loop"),
    };
    let order = a.order;
    run_op(g, "subdivide", &a.io, |m| {
        let (mesh, map) = pymesh_algo::remesh::subdivide(m, order, method)?;
        let mut o = element_map_outcome(m, mesh, map, "ori_face_index", false);
        o.info.insert("method".into(), json!(name));
        o.info.insert("order".into(), json!(order));
        Ok(o)
    })
}

pub fn quad_to_tri(g: &Global, a: QuadToTriArgs) -> Result<Status> {
    let sym = a.keep_symmetry;
    run_op(g, "quad-to-tri", &a.io, |m| {
        let (mesh, map) = pymesh_algo::remesh::quad_to_tri(m, sym)?;
        Ok(element_map_outcome(m, mesh, map, "ori_face_index", false))
    })
}

pub fn hex_to_tet(g: &Global, a: HexToTetArgs) -> Result<Status> {
    let (sym, order) = (a.keep_symmetry, a.subdiv_order);
    run_op(g, "hex-to-tet", &a.io, |m| {
        anyhow::ensure!(
            m.num_voxels() > 0,
            "the mesh has no voxels (hex-to-tet splits hexes)"
        );
        let (mesh, map) = pymesh_algo::remesh::hex_to_tet(m, sym, order)?;
        Ok(element_map_outcome(m, mesh, map, "ori_voxel_index", true))
    })
}

pub fn tet_to_hex(g: &Global, a: TetToHexArgs) -> Result<Status> {
    run_op(g, "tet-to-hex", &a.io, |m| {
        anyhow::ensure!(
            m.num_voxels() > 0,
            "the mesh has no voxels (tet-to-hex splits tets)"
        );
        let (mesh, map) = pymesh_algo::remesh::tet_to_hex(m)?;
        Ok(element_map_outcome(m, mesh, map, "ori_voxel_index", true))
    })
}

pub fn remove_degenerated(g: &Global, a: RemoveDegeneratedArgs) -> Result<Status> {
    let n = a.num_iterations;
    run_op(g, "remove-degenerated-triangles", &a.io, |m| {
        let (mesh, i) = cleanup::remove_degenerated_triangles(m, n)?;
        if i.num_degenerate_left > 0 && !g.quiet {
            eprintln!(
                "pymesh: warning: {} degenerate triangles left after {n} iterations; \
                 give more --num-iterations",
                i.num_degenerate_left
            );
        }
        Ok(Outcome {
            mesh,
            info: info(&[
                ("num_degenerate_left", json!(i.num_degenerate_left)),
                ("num_iterations", json!(i.num_iterations)),
                ("num_vertex_merged", json!(i.num_vertex_merged)),
                ("num_face_split", json!(i.num_face_split)),
                (
                    "num_repeated_index_faces",
                    json!(i.num_repeated_index_faces),
                ),
            ]),
            maps: vec![("ori_face_indices", i.ori_face_indices)],
        })
    })
}

pub fn remove_obtuse(g: &Global, a: RemoveObtuseArgs) -> Result<Status> {
    let (angle, n) = (a.max_angle, a.max_iterations);
    run_op(g, "remove-obtuse-triangles", &a.io, |m| {
        let (mesh, i) = cleanup::remove_obtuse_triangles(m, angle, n)?;
        Ok(Outcome {
            mesh,
            info: info(&[
                ("num_triangle_split", json!(i.num_triangle_split)),
                ("num_obtuse_left", json!(i.num_obtuse_left)),
                ("num_iterations", json!(i.num_iterations)),
            ]),
            maps: vec![("ori_face_indices", i.ori_face_indices)],
        })
    })
}

pub fn fix(g: &Global, a: FixArgs) -> Result<Status> {
    let detail = match a.detail {
        DetailArg::Low => cleanup::Detail::Low,
        DetailArg::Normal => cleanup::Detail::Normal,
        DetailArg::High => cleanup::Detail::High,
    };
    run_op(g, "fix", &a.io, |m| {
        // Step 5 through the arrangement engine: only when there is something to resolve.
        let resolve = |m: &Mesh| -> std::result::Result<(Mesh, usize), String> {
            let found = pymesh_boolean::detect_self_intersection(m).map_err(|e| e.to_string())?;
            if found.pairs.is_empty() {
                return Ok((m.clone(), 0));
            }
            let (out, info) =
                pymesh_boolean::resolve_self_intersection(m).map_err(|e| e.to_string())?;
            Ok((out, info.num_intersecting_pairs))
        };
        // Step 7: the outer hull of a closed mesh (an open one bounds no cell of its
        // own, so its outer hull would be empty: it is kept as it is).
        let hull = |m: &Mesh| -> std::result::Result<Mesh, String> {
            if !pymesh_core::topology::surface_checks(m).closed {
                return Ok(m.clone());
            }
            let (mut layers, _) =
                pymesh_boolean::compute_outer_hull(m, false).map_err(|e| e.to_string())?;
            Ok(layers.pop().unwrap_or_else(|| Mesh::empty(3)))
        };
        let hooks = cleanup::FixHooks {
            resolve_self_intersection: Some(&resolve),
            compute_outer_hull: Some(&hull),
        };
        let (mesh, i) = cleanup::fix_mesh_with(m, detail, &hooks)?;
        let steps: Vec<Value> = i
            .steps
            .iter()
            .map(|s| {
                let mut e = Map::new();
                e.insert("step".into(), json!(s.name));
                if s.round > 0 {
                    e.insert("round".into(), json!(s.round));
                }
                e.insert("num_vertices".into(), json!(s.num_vertices));
                e.insert("num_faces".into(), json!(s.num_faces));
                for (k, v) in &s.counts {
                    e.insert((*k).into(), json!(v));
                }
                Value::Object(e)
            })
            .collect();
        let skipped: Vec<Value> = i
            .skipped
            .iter()
            .map(|(n, why)| json!({"step": n, "why": why}))
            .collect();
        if g.verbose > 0 && !g.quiet {
            for s in &i.steps {
                eprintln!(
                    "pymesh: fix: {}{}: {} vertices, {} faces",
                    s.name,
                    if s.round > 0 {
                        format!(" (round {})", s.round)
                    } else {
                        String::new()
                    },
                    s.num_vertices,
                    s.num_faces
                );
            }
        }
        let mut fields = Map::new();
        hausdorff_fields(m, &mesh, &mut fields)?;
        // The output's own check, as meshstat reports it.
        fields.extend(crate::commands::boolean::self_intersection_keys(&mesh));
        fields.insert("target_length".into(), json!(i.target_length));
        fields.insert("steps".into(), Value::Array(steps));
        fields.insert("skipped".into(), Value::Array(skipped));
        Ok(Outcome {
            mesh,
            info: fields,
            maps: Vec::new(),
        })
    })
}

/// `hausdorff_distance` (and the two one-sided values, and the ratio to the input's
/// bbox diagonal) between the input and the output, into `fields`.
fn hausdorff_fields(input: &Mesh, output: &Mesh, fields: &mut Map<String, Value>) -> Result<()> {
    let (a, b) = pymesh_algo::spatial::vertex_hausdorff(input, output)?;
    let diagonal = input
        .bbox()
        .map(|(lo, hi)| {
            lo.iter()
                .zip(&hi)
                .map(|(x, y)| (y - x) * (y - x))
                .sum::<f64>()
                .sqrt()
        })
        .unwrap_or(0.0);
    let h = a.max(b);
    fields.insert("hausdorff_distance".into(), json!(h));
    fields.insert("hausdorff_input_to_output".into(), json!(a));
    fields.insert("hausdorff_output_to_input".into(), json!(b));
    if diagonal > 0.0 {
        fields.insert("hausdorff_relative".into(), json!(h / diagonal));
    }
    Ok(())
}

pub fn remesh(g: &Global, a: RemeshArgs) -> Result<Status> {
    let params = pymesh_algo::remesh::RemeshParams {
        target_edge_length: a.target_edge_length,
        iterations: a.iterations,
        feature_angle: a.feature_angle,
        project: !a.no_project,
    };
    run_op(g, "remesh", &a.io, |m| {
        let (mesh, i) = pymesh_algo::remesh::remesh(m, &params)?;
        let mut fields = info(&[
            ("target_edge_length", json!(params.target_edge_length)),
            ("iterations", json!(i.iterations)),
            ("num_split", json!(i.num_split)),
            ("num_collapsed", json!(i.num_collapsed)),
            ("num_flipped", json!(i.num_flipped)),
            ("num_feature_edges", json!(i.num_feature_edges)),
            ("num_fixed_vertices", json!(i.num_fixed_vertices)),
        ]);
        hausdorff_fields(m, &mesh, &mut fields)?;
        Ok(Outcome {
            mesh,
            info: fields,
            maps: Vec::new(),
        })
    })
}
