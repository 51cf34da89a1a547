//! `pymesh highlight KIND MESH -o OUT`: PyMesh's highlight_*.py analyses as attributes.

use std::time::Instant;

use anyhow::{Result, bail};
use pymesh_algo::highlight::Highlighted;
use pymesh_algo::highlight::{Kind, highlight};
use pymesh_core::{Attribute, Domain, Mesh};
use pymesh_io::Data;
use serde_json::{Map, Value, json};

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
    // None: self-intersections, from the boolean engine's detector.
    let kind = match a.kind {
        HighlightKind::BoundaryEdges => Some(Kind::BoundaryEdges),
        HighlightKind::BoundaryVertices => Some(Kind::BoundaryVertices),
        HighlightKind::DegenerateFaces => Some(Kind::DegenerateFaces),
        HighlightKind::NonManifold => Some(Kind::NonManifold),
        HighlightKind::NonOrientedEdges => Some(Kind::NonOrientedEdges),
        HighlightKind::ZeroAreaFaces => Some(Kind::ZeroAreaFaces),
        HighlightKind::InvertedTets => Some(Kind::InvertedTets),
        HighlightKind::Delaunay => Some(Kind::Delaunay),
        HighlightKind::SelfIntersections => None,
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
    let h = match kind {
        Some(kind) => highlight(&mesh, kind)
            .map_err(|e| anyhow::anyhow!("highlight {}: {e}", name(a.kind)))?,
        None => self_intersections(&mesh)?,
    };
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

/// PyMesh's highlight_self_intersection.py: `is_self_intersecting` (1 for a face in
/// some intersecting pair) and `intersecting_faces` (the 1-based index of the first
/// pair the face is in, 0 for none), from the exact detector of the boolean engine.
fn self_intersections(mesh: &Mesh) -> Result<Highlighted> {
    let d = pymesh_boolean::detect_self_intersection(mesh)
        .map_err(|e| anyhow::anyhow!("highlight self-intersections: {e}"))?;
    let nf = mesh.num_faces();
    let mut flag = vec![0.0; nf];
    let mut first = vec![0.0; nf];
    for (k, pair) in d.pairs.iter().enumerate() {
        for &f in pair {
            flag[f as usize] = 1.0;
            if first[f as usize] == 0.0 {
                first[f as usize] = (k + 1) as f64;
            }
        }
    }
    let faces = flag.iter().filter(|&&x| x == 1.0).count();
    let attr = |values| Attribute {
        domain: Domain::Face,
        width: 1,
        values,
    };
    let mut counts = Map::new();
    counts.insert("num_self_intersections".into(), json!(d.pairs.len()));
    counts.insert("num_self_intersecting_faces".into(), json!(faces));
    counts.insert(
        "num_coplanar_intersecting_faces".into(),
        json!(d.num_coplanar_faces()),
    );
    Ok(Highlighted {
        attributes: vec![
            ("is_self_intersecting", attr(flag)),
            ("intersecting_faces", attr(first)),
        ],
        counts,
    })
}
