//! `pymesh convert IN -o OUT`: change format, keep attributes where possible.

use std::time::Instant;

use anyhow::Result;
use pymesh_io::{Data, Kind};
use serde_json::{Map, json};

use crate::Status;
use crate::cli::{ConvertArgs, Global};
use crate::io_plan::{OutputPlan, kind_name, read_data};
use crate::report::{envelope, output_entry, read_entry, write_report};

/// Reads, optionally flattens, writes.
pub fn run(g: &Global, a: ConvertArgs) -> Result<Status> {
    let start = Instant::now();
    let mut loaded = read_data(&a.input, a.format.input_format.as_deref())?;
    let read_time = start.elapsed().as_secs_f64();
    let plan = OutputPlan::new(&a.out, Some(loaded.format))?;
    let (in_kind, out_kind) = (loaded.format.kind(), plan.format.kind());
    // A mesh may be written as a .poly (its faces become facets); otherwise kinds must match.
    anyhow::ensure!(
        in_kind == out_kind || (in_kind == Kind::Mesh && plan.format == pymesh_io::Format::Poly),
        "{}: a {} cannot be written as {} (which holds a {})",
        loaded.path,
        kind_name(in_kind),
        plan.format,
        kind_name(out_kind)
    );
    let mut dropped = Vec::new();
    let mut flattened = false;
    let mut fields = Map::new();
    match &mut loaded.data {
        Data::Mesh(mesh) => {
            flattened = a.drop_zero_dim && mesh.drop_zero_dim();
            dropped = plan.fit(mesh);
            fields.insert("num_vertices".into(), json!(mesh.num_vertices()));
            fields.insert("num_faces".into(), json!(mesh.num_faces()));
            fields.insert("num_voxels".into(), json!(mesh.num_voxels()));
            fields.insert("dim".into(), json!(mesh.dim));
        }
        Data::Plc(p) => {
            fields.insert("num_points".into(), json!(p.num_points()));
            fields.insert("dim".into(), json!(p.dim));
        }
        Data::Wire(w) => {
            fields.insert("num_vertices".into(), json!(w.num_vertices()));
            fields.insert("num_edges".into(), json!(w.num_edges()));
            fields.insert("dim".into(), json!(w.dim));
        }
        Data::Matrix(m) => {
            fields.insert("rows".into(), json!(m.rows));
            fields.insert("cols".into(), json!(m.cols));
        }
    }
    if !dropped.is_empty() && !g.quiet {
        eprintln!(
            "pymesh: warning: {} cannot hold {}; dropped",
            plan.format.name().to_uppercase(),
            dropped.join(", ")
        );
    }
    // Checked before writing: a refused report must leave no output behind.
    if let Some(path) = &a.out.report {
        anyhow::ensure!(
            !(plan.is_stdout() && path.as_os_str() == "-"),
            "--report - needs the mesh to go to a file (-o PATH)"
        );
    }
    plan.write_data(&loaded.data)?;
    if let Some(path) = &a.out.report {
        fields.insert("dropped".into(), json!(dropped));
        fields.insert("drop_zero_dim".into(), json!(flattened));
        if a.out.timings {
            fields.insert(
                "timings".into(),
                json!({"read": read_time, "total": start.elapsed().as_secs_f64()}),
            );
        }
        let inputs = vec![read_entry(&loaded.info, &loaded.path)];
        let report = envelope("convert", inputs, Some(output_entry(&plan)), fields);
        write_report(path, report, a.out.pretty)?;
    }
    Ok(Status::Success)
}
