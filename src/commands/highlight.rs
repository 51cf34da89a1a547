//! `pymesh highlight KIND MESH -o OUT`: PyMesh's highlight_*.py analyses as attributes.

use std::time::Instant;

use anyhow::{Result, bail};
use pymesh_algo::highlight::{Kind, highlight};
use pymesh_io::Data;
use serde_json::{Value, json};

use crate::Status;
use crate::cli::{Global, HighlightArgs, HighlightKind};
use crate::io_plan::{OutputPlan, kind_name, read_data};
use crate::report::{envelope, output_entry, read_entry, write_report};

/// The kind as the user spells it.
fn name(k: HighlightKind) -> &'static str {
    use HighlightKind::*;
    match k {
        BoundaryEdges => "boundary-edges",
        BoundaryVertices => "boundary-vertices",
        DegenerateFaces => "degenerate-faces",
        NonManifold => "non-manifold",
        NonOrientedEdges => "non-oriented-edges",
        ZeroAreaFaces => "zero-area-faces",
        InvertedTets => "inverted-tets",
        Delaunay => "delaunay",
        SelfIntersections => "self-intersections",
    }
}

/// Reads, analyses, stores the flags as attributes, writes.
pub fn run(g: &Global, a: HighlightArgs) -> Result<Status> {
    let start = Instant::now();
    let kind = match a.kind {
        HighlightKind::BoundaryEdges => Kind::BoundaryEdges,
        HighlightKind::BoundaryVertices => Kind::BoundaryVertices,
        HighlightKind::DegenerateFaces => Kind::DegenerateFaces,
        HighlightKind::NonManifold => Kind::NonManifold,
        HighlightKind::NonOrientedEdges => Kind::NonOrientedEdges,
        HighlightKind::ZeroAreaFaces => Kind::ZeroAreaFaces,
        HighlightKind::InvertedTets => Kind::InvertedTets,
        HighlightKind::Delaunay => Kind::Delaunay,
        HighlightKind::SelfIntersections => bail!(
            "highlight self-intersections: not available yet: it needs the exact \
             intersection detector of the boolean engine (issue 6), which is not built yet"
        ),
    };
    let loaded = read_data(&a.input, a.format.input_format.as_deref())?;
    let mut mesh = match loaded.data {
        Data::Mesh(m) => m,
        _ => bail!(
            "{}: a {} file holds a {}, not a mesh",
            loaded.path,
            loaded.format,
            kind_name(loaded.format.kind())
        ),
    };
    let plan = OutputPlan::new(&a.out, Some(loaded.format))?;
    anyhow::ensure!(
        plan.format.kind() == pymesh_io::Kind::Mesh,
        "cannot write a mesh as {}",
        plan.format
    );
    anyhow::ensure!(
        !(plan.is_stdout()
            && a.out
                .report
                .as_deref()
                .is_some_and(|r| r.as_os_str() == "-")),
        "--report - needs the mesh to go to a file (-o PATH)"
    );
    let read_time = start.elapsed().as_secs_f64();
    let h =
        highlight(&mesh, kind).map_err(|e| anyhow::anyhow!("highlight {}: {e}", name(a.kind)))?;
    let written: Vec<&str> = h.attributes.iter().map(|(n, _)| *n).collect();
    for (n, attr) in h.attributes {
        mesh.attributes.insert(n.to_string(), attr);
    }
    let dropped = plan.fit(&mut mesh);
    if !dropped.is_empty() && !g.quiet {
        eprintln!(
            "pymesh: warning: {} cannot hold {}; dropped",
            plan.format.name().to_uppercase(),
            dropped.join(", ")
        );
    }
    if g.verbose > 0 && !g.quiet {
        let parts: Vec<String> = h.counts.iter().map(|(k, v)| format!("{k} {v}")).collect();
        eprintln!("pymesh: {}: {}", name(a.kind), parts.join(", "));
    }
    let compute_time = start.elapsed().as_secs_f64() - read_time;
    plan.write(&mesh)?;
    let write_time = start.elapsed().as_secs_f64() - read_time - compute_time;
    if let Some(path) = &a.out.report {
        let mut fields = h.counts;
        fields.insert("kind".into(), json!(name(a.kind)));
        fields.insert("attributes".into(), json!(written));
        fields.insert("dropped".into(), json!(dropped));
        fields.insert("num_vertices".into(), json!(mesh.num_vertices()));
        fields.insert("num_faces".into(), json!(mesh.num_faces()));
        fields.insert("num_voxels".into(), json!(mesh.num_voxels()));
        if a.out.timings {
            fields.insert(
                "timings".into(),
                json!({"read": read_time, "compute": compute_time, "write": write_time,
                       "total": start.elapsed().as_secs_f64()}),
            );
        }
        let inputs: Vec<Value> = vec![read_entry(&loaded.info, &loaded.path)];
        let report = envelope("highlight", inputs, Some(output_entry(&plan)), fields);
        write_report(path, report, a.out.pretty)?;
    }
    Ok(Status::Success)
}
