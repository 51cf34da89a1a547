//! The solid-modelling commands on the arrangement: outer-hull, cells, minkowski.

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Result, anyhow, bail};
use pymesh_boolean::{CellsInfo, compute_outer_hull, minkowski_sum, partition_into_cells};
use pymesh_core::{Mesh, WireNetwork};
use pymesh_io::Data;
use serde_json::{Map, Value, json};

use crate::Status;
use crate::cli::{Global, OutputArgs};
use crate::cli_boolean::{CellsArgs, MinkowskiArgs, OuterHullArgs};
use crate::commands::cleanup::{Outcome, counts, fit_and_write, plan_for, read_mesh, run_op};
use crate::io_plan::{OutputPlan, kind_name, read_data};
use crate::report::{envelope, output_entry, read_entry, write_report};

/// `OUT` with `suffix` before its extension: `hull.ply` → `hull_0.ply`.
fn suffixed(out: &Path, suffix: &str) -> PathBuf {
    let stem = out
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    let name = match out.extension() {
        Some(e) => format!("{stem}{suffix}.{}", e.to_string_lossy()),
        None => format!("{stem}{suffix}"),
    };
    out.with_file_name(name)
}

fn cells_fields(i: &CellsInfo) -> Map<String, Value> {
    let mut m = Map::new();
    m.insert("num_cells".into(), json!(i.num_cells));
    m.insert("num_patches".into(), json!(i.num_patches));
    m.insert("num_components".into(), json!(i.num_components));
    m.insert("num_open_patches".into(), json!(i.num_open_patches));
    m.insert(
        "num_intersecting_pairs".into(),
        json!(i.num_intersecting_pairs),
    );
    m.insert(
        "num_new_vertices".into(),
        json!(i.rounding.num_new_vertices),
    );
    m.insert(
        "num_degenerate_faces_removed".into(),
        json!(i.num_degenerate_faces_removed),
    );
    m.insert(
        "num_rounding_collapses".into(),
        json!(i.rounding.num_collapsed),
    );
    m.insert(
        "num_rounding_intersections_left".into(),
        json!(i.rounding.num_left),
    );
    m
}

/// Writes `meshes` to `OUT` + suffix(i), each atomically; their report entries.
fn write_numbered(
    g: &Global,
    out: &OutputArgs,
    default: pymesh_io::Format,
    meshes: &mut [Mesh],
    suffix: impl Fn(usize) -> String,
) -> Result<Vec<Value>> {
    let mut entries = Vec::new();
    for (i, m) in meshes.iter_mut().enumerate() {
        let o = OutputArgs {
            output: suffixed(&out.output, &suffix(i)),
            ..out.clone()
        };
        let plan = OutputPlan::new(&o, Some(default))?;
        let dropped = fit_and_write(g, &plan, m)?;
        let mut e = Map::new();
        e.insert("path".into(), json!(plan.path.display().to_string()));
        counts(m, &mut e);
        e.insert("dropped".into(), json!(dropped));
        entries.push(Value::Object(e));
    }
    Ok(entries)
}

fn timings(start: Instant, read: f64, compute: f64) -> Value {
    json!({"read": read, "compute": compute, "total": start.elapsed().as_secs_f64()})
}

/// `pymesh outer-hull MESH -o OUT [--all-layers]`.
pub fn outer_hull(g: &Global, a: OuterHullArgs) -> Result<Status> {
    if !a.all_layers {
        return run_op(g, "outer-hull", &a.io, |m| {
            let (mut layers, info) = compute_outer_hull(m, false)?;
            let mut fields = cells_fields(&info);
            fields.insert("num_layers".into(), json!(layers.len()));
            let mesh = layers.pop().unwrap_or_else(|| Mesh::empty(3));
            let sources = mesh
                .attribute("face_sources")
                .map(|x| x.values.iter().map(|&v| v as u32).collect())
                .unwrap_or_default();
            Ok(Outcome {
                mesh,
                info: fields,
                maps: vec![("face_sources", sources)],
            })
        });
    }
    let start = Instant::now();
    let (mesh, loaded) = read_mesh(&a.io.input, &a.io.format)?;
    let plan = plan_for(&a.io.out, loaded.format)?;
    anyhow::ensure!(
        !plan.is_stdout(),
        "outer-hull --all-layers writes one file per layer; give -o PATH"
    );
    let read = start.elapsed().as_secs_f64();
    let (mut layers, info) =
        compute_outer_hull(&mesh, true).map_err(|e| anyhow!("outer-hull: {e}"))?;
    drop(mesh);
    let compute = start.elapsed().as_secs_f64() - read;
    let entries = write_numbered(g, &a.io.out, loaded.format, &mut layers, |i| {
        format!("_{i}")
    })?;
    if let Some(path) = &a.io.out.report {
        let mut fields = cells_fields(&info);
        fields.insert("num_layers".into(), json!(entries.len()));
        fields.insert("layers".into(), Value::Array(entries));
        if a.io.out.timings {
            fields.insert("timings".into(), timings(start, read, compute));
        }
        let inputs = vec![read_entry(&loaded.info, &loaded.path)];
        write_report(
            path,
            envelope("outer-hull", inputs, None, fields),
            a.io.out.pretty,
        )?;
    }
    Ok(Status::Success)
}

/// `pymesh cells MESH -o OUT [--cell-meshes]`.
pub fn cells(g: &Global, a: CellsArgs) -> Result<Status> {
    let start = Instant::now();
    let (mesh, loaded) = read_mesh(&a.io.input, &a.io.format)?;
    let plan = plan_for(&a.io.out, loaded.format)?;
    anyhow::ensure!(
        !(a.cell_meshes && plan.is_stdout()),
        "cells --cell-meshes writes one file per cell; give -o PATH"
    );
    let read = start.elapsed().as_secs_f64();
    let mut p = partition_into_cells(&mesh, a.cell_meshes).map_err(|e| anyhow!("cells: {e}"))?;
    drop(mesh);
    let compute = start.elapsed().as_secs_f64() - read;
    let dropped = fit_and_write(g, &plan, &mut p.mesh)?;
    let cell_entries = write_numbered(g, &a.io.out, loaded.format, &mut p.cells, |i| {
        format!("_cell{i}")
    })?;
    if let Some(path) = &a.io.out.report {
        let mut fields = cells_fields(&p.info);
        fields.insert("cell_winding_numbers".into(), json!(p.cell_winding));
        counts(&p.mesh, &mut fields);
        fields.insert("dropped".into(), json!(dropped));
        if a.cell_meshes {
            fields.insert("cell_meshes".into(), Value::Array(cell_entries));
        }
        if a.io.maps {
            for name in ["source_face", "patches", "cells", "winding_number"] {
                let v: Vec<i64> = p
                    .mesh
                    .attribute(name)
                    .map(|x| x.values.iter().map(|&v| v as i64).collect())
                    .unwrap_or_default();
                fields.insert(name.into(), json!(v));
            }
        }
        if a.io.out.timings {
            fields.insert("timings".into(), timings(start, read, compute));
        }
        let inputs = vec![read_entry(&loaded.info, &loaded.path)];
        let report = envelope("cells", inputs, Some(output_entry(&plan)), fields);
        write_report(path, report, a.io.out.pretty)?;
    }
    Ok(Status::Success)
}

/// The nodes of a wire network whose edges chain into one path or one loop, in order.
fn chain(w: &WireNetwork, name: &str) -> Result<Vec<[f64; 3]>> {
    let nv = w.vertices.len() / w.dim.max(1);
    let mut adj: Vec<Vec<u32>> = vec![Vec::new(); nv];
    for e in w.edges.chunks_exact(2) {
        if e[0] == e[1] {
            continue;
        }
        adj[e[0] as usize].push(e[1]);
        adj[e[1] as usize].push(e[0]);
    }
    let point = |v: usize| {
        let p = &w.vertices[v * w.dim..(v + 1) * w.dim];
        [p[0], p[1], if w.dim == 3 { p[2] } else { 0.0 }]
    };
    if let Some(v) = adj.iter().position(|a| a.len() > 2) {
        bail!(
            "{name}: the path branches at vertex {v} ({} edges meet there); minkowski needs one chain",
            adj[v].len()
        );
    }
    let used: Vec<usize> = (0..nv).filter(|&v| !adj[v].is_empty()).collect();
    let Some(&first_used) = used.first() else {
        // No edges: the vertices themselves, in order (a single point translates).
        return Ok((0..nv).map(point).collect());
    };
    let start = used
        .iter()
        .copied()
        .find(|&v| adj[v].len() == 1)
        .unwrap_or(first_used);
    let mut order = vec![start];
    let mut prev = usize::MAX;
    let mut cur = start;
    loop {
        let next = adj[cur].iter().map(|&x| x as usize).find(|&x| x != prev);
        match next {
            Some(n) if n == start => {
                order.push(n);
                break;
            }
            Some(n) => {
                prev = cur;
                cur = n;
                order.push(n);
            }
            None => break,
        }
        if order.len() > nv + 1 {
            break;
        }
    }
    let visited = {
        let mut o = order.clone();
        o.sort_unstable();
        o.dedup();
        o.len()
    };
    if visited != used.len() {
        bail!(
            "{name}: the path's edges form {} pieces; minkowski needs one chain",
            if visited < used.len() {
                "several"
            } else {
                "tangled"
            }
        );
    }
    Ok(order.into_iter().map(point).collect())
}

/// Reads a path file: a wire network (or .obj lines), a matrix, or a point set.
fn read_path(path: &Path) -> Result<Vec<[f64; 3]>> {
    let is_obj = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("obj"));
    let loaded = read_data(path, if is_obj { Some("wire") } else { None })?;
    let name = &loaded.path;
    match loaded.data {
        Data::Wire(w) => chain(&w, name),
        Data::Matrix(m) => {
            anyhow::ensure!(
                m.cols == 3 || m.cols == 2,
                "{name}: a path matrix has 3 (or 2) columns, this one has {}",
                m.cols
            );
            Ok(m.data
                .chunks_exact(m.cols)
                .map(|r| [r[0], r[1], if m.cols == 3 { r[2] } else { 0.0 }])
                .collect())
        }
        Data::Mesh(m) if m.num_faces() == 0 && m.num_voxels() == 0 => Ok((0..m.num_vertices())
            .map(|v| {
                let p = m.vertex(v);
                [p[0], p[1], if m.dim == 3 { p[2] } else { 0.0 }]
            })
            .collect()),
        other => bail!(
            "{name}: a path is a wire network, a matrix or a point set, not a {}{}",
            kind_name(loaded.format.kind()),
            if matches!(other, Data::Mesh(_)) {
                " with faces"
            } else {
                ""
            }
        ),
    }
}

/// The second operand when it is a mesh with faces (a convex polytope to add).
fn second_mesh(path: &Path) -> Result<Option<(Mesh, crate::io_plan::LoadedData)>> {
    if path.as_os_str() == "-" {
        return Ok(None);
    }
    let is_obj = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("obj"));
    if is_obj
        && std::fs::read(path)
            .is_ok_and(|b| !b.split(|&c| c == b'\n').any(|l| l.starts_with(b"f ")))
    {
        // An .obj without faces is a path of `l` lines.
        return Ok(None);
    }
    let mut loaded = read_data(path, None)?;
    match std::mem::replace(&mut loaded.data, Data::Mesh(Mesh::empty(3))) {
        Data::Mesh(m) if m.num_faces() > 0 => Ok(Some((m, loaded))),
        _ => Ok(None),
    }
}

/// `pymesh minkowski A B -o OUT` for two convex meshes: the hull of the vertex sums.
fn minkowski_convex(
    g: &Global,
    a: &MinkowskiArgs,
    ma: Mesh,
    la: crate::io_plan::LoadedData,
    (mb, lb): (Mesh, crate::io_plan::LoadedData),
    start: Instant,
) -> Result<Status> {
    let plan = plan_for(&a.out, la.format)?;
    let read = start.elapsed().as_secs_f64();
    use pymesh_algo::hull::minkowski::{minkowski_sum_convex, non_convexity};
    let why: Vec<Option<String>> = [&ma, &mb].iter().map(|m| non_convexity(m)).collect();
    for (w, l) in why.iter().zip([&la, &lb]) {
        if let (Some(w), false) = (w, g.quiet) {
            eprintln!(
                "pymesh: warning: {} is not exactly convex ({w}): the sum is of its convex hull",
                l.path
            );
        }
    }
    let hull = minkowski_sum_convex(&ma, &mb).map_err(|e| anyhow!("minkowski: {e}"))?;
    let mut out = hull.into_mesh();
    out.attributes.remove("source_vertex");
    let compute = start.elapsed().as_secs_f64() - read;
    let dropped = fit_and_write(g, &plan, &mut out)?;
    if let Some(rp) = &a.out.report {
        let mut fields = Map::new();
        fields.insert(
            "convex_inputs".into(),
            json!(why.iter().map(|w| w.is_none()).collect::<Vec<_>>()),
        );
        fields.insert("non_convexity".into(), json!(why));
        counts(&out, &mut fields);
        fields.insert("dropped".into(), json!(dropped));
        if a.out.timings {
            fields.insert("timings".into(), timings(start, read, compute));
        }
        let inputs = vec![
            read_entry(&la.info, &la.path),
            read_entry(&lb.info, &lb.path),
        ];
        let report = envelope("minkowski", inputs, Some(output_entry(&plan)), fields);
        write_report(rp, report, a.out.pretty)?;
    }
    Ok(Status::Success)
}

/// `pymesh minkowski MESH PATH -o OUT`.
pub fn minkowski(g: &Global, a: MinkowskiArgs) -> Result<Status> {
    let start = Instant::now();
    let (mesh, loaded) = read_mesh(&a.input, &a.format)?;
    if let Some(other) = second_mesh(&a.path)? {
        return minkowski_convex(g, &a, mesh, loaded, other, start);
    }
    let path = read_path(&a.path)?;
    let plan = plan_for(&a.out, loaded.format)?;
    let read = start.elapsed().as_secs_f64();
    let (mut out, info) = minkowski_sum(&mesh, &path).map_err(|e| anyhow!("minkowski: {e}"))?;
    drop(mesh);
    out.attributes.remove("source");
    let compute = start.elapsed().as_secs_f64() - read;
    let dropped = fit_and_write(g, &plan, &mut out)?;
    if let Some(rp) = &a.out.report {
        let mut fields = Map::new();
        fields.insert("num_path_points".into(), json!(path.len()));
        fields.insert("num_prisms".into(), json!(info.num_prisms));
        fields.insert(
            "num_thin_prisms_skipped".into(),
            json!(info.num_thin_prisms_skipped),
        );
        fields.insert("flipped_input".into(), json!(info.flipped_input));
        let b = &info.boolean;
        fields.insert(
            "num_intersecting_pairs".into(),
            json!(b.num_intersecting_pairs),
        );
        fields.insert("num_new_vertices".into(), json!(b.num_new_vertices));
        fields.insert(
            "num_rounding_collapses".into(),
            json!(b.rounding.num_collapsed),
        );
        fields.insert(
            "num_rounding_intersections_left".into(),
            json!(b.rounding.num_left),
        );
        counts(&out, &mut fields);
        fields.insert("dropped".into(), json!(dropped));
        if a.out.timings {
            fields.insert("timings".into(), timings(start, read, compute));
        }
        let inputs = vec![
            read_entry(&loaded.info, &loaded.path),
            json!({"path": a.path.display().to_string(), "num_points": path.len()}),
        ];
        let report = envelope("minkowski", inputs, Some(output_entry(&plan)), fields);
        write_report(rp, report, a.out.pretty)?;
    }
    Ok(Status::Success)
}
