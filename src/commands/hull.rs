//! `pymesh hull MESH|POINTS -o OUT`: PyMesh's convex_hull, exact.

use std::time::Instant;

use anyhow::{Result, anyhow, bail};
use pymesh_algo::carry;
use pymesh_algo::hull::{Degeneracy, Hull, convex_hull};
use pymesh_core::{Domain, Mesh, WireNetwork};
use pymesh_io::{Data, Kind};
use serde_json::{Map, Value, json};

use crate::Status;
use crate::cli::{Global, HullArgs, HullEngine};
use crate::io_plan::{OutputPlan, read_data};
use crate::report::{envelope, output_entry, read_entry, write_report};

fn engine_name(e: HullEngine) -> &'static str {
    match e {
        HullEngine::Auto => "auto",
        HullEngine::Qhull => "qhull",
        HullEngine::Cgal => "cgal",
        HullEngine::Triangle => "triangle",
        HullEngine::Tetgen => "tetgen",
    }
}

/// What a degenerate hull is, for the report and `-v`.
fn note(d: Degeneracy) -> Option<&'static str> {
    match d {
        Degeneracy::None => None,
        Degeneracy::Coplanar => Some(
            "all points lie in one plane: the hull is the convex polygon in that plane, \
             one-sided",
        ),
        Degeneracy::Collinear => {
            Some("all points lie on one line: the hull is its two end points, without faces")
        }
        Degeneracy::Point => Some("all points are identical: the hull is one vertex"),
    }
}

/// The hull's edges: the polygon's (2D, coplanar, collinear), else every face edge once
/// (sorted).
fn wire_of(h: &Hull) -> WireNetwork {
    let edges = if h.faces.is_empty() || !h.segments.is_empty() {
        h.segments.clone()
    } else {
        let mut e: Vec<[u32; 2]> = h
            .faces
            .chunks_exact(3)
            .flat_map(|f| [[f[0], f[1]], [f[1], f[2]], [f[2], f[0]]])
            .filter(|e| e[0] < e[1])
            .collect();
        e.sort_unstable();
        e.into_iter().flatten().collect()
    };
    WireNetwork {
        dim: h.dim,
        vertices: h.vertices.clone(),
        edges,
    }
}

/// Reads, computes the hull, writes the mesh (or its edges) and the report.
pub fn run(g: &Global, a: HullArgs) -> Result<Status> {
    let start = Instant::now();
    let loaded = read_data(&a.input, a.format.input_format.as_deref())?;
    let plan = OutputPlan::new(&a.out, Some(pymesh_io::Format::Ply))?;
    anyhow::ensure!(
        matches!(plan.format.kind(), Kind::Mesh | Kind::Wire),
        "cannot write a hull as {} (a mesh format, or .wire for its edges)",
        plan.format
    );
    anyhow::ensure!(
        !(plan.is_stdout()
            && a.out
                .report
                .as_deref()
                .is_some_and(|r| r.as_os_str() == "-")),
        "--report - needs the hull to go to a file (-o PATH)"
    );
    let (points, dim, mesh): (&[f64], usize, Option<&Mesh>) = match &loaded.data {
        Data::Mesh(m) => (&m.vertices, m.dim, Some(m)),
        Data::Wire(w) => (&w.vertices, w.dim, None),
        Data::Plc(p) => (&p.points, p.dim, None),
        Data::Matrix(m) => {
            if m.cols != 2 && m.cols != 3 {
                bail!(
                    "{}: a {}×{} matrix is not a point set: give n×2 or n×3 coordinates",
                    loaded.path,
                    m.rows,
                    m.cols
                );
            }
            (&m.data, m.cols, None)
        }
    };
    let num_input_points = points.len() / dim.max(1);
    let read_time = start.elapsed().as_secs_f64();
    let mut hull = convex_hull(points, dim).map_err(|e| anyhow!("hull: {}: {e}", loaded.path))?;
    let (hull_vertices, hull_faces) = (hull.num_vertices(), hull.num_faces());
    let hull_time = start.elapsed().as_secs_f64() - read_time;
    let mut dropped = Vec::new();
    let mut num_edges = None;
    if plan.format.kind() == Kind::Wire {
        let wire = wire_of(&hull);
        num_edges = Some(wire.edges.len() / 2);
        plan.write_data(&Data::Wire(wire))?;
    } else {
        // The arrays move into the mesh (a 1M-vertex hull would copy ~50 MB).
        let mut out = Mesh {
            vertices: std::mem::take(&mut hull.vertices),
            faces: std::mem::take(&mut hull.faces),
            ..Mesh::empty(hull.dim)
        };
        let src = hull.source_vertex.iter().map(|&i| f64::from(i)).collect();
        out.set_attribute("source_vertex", Domain::Vertex, 1, src)
            .map_err(|e| anyhow!("hull: {e}"))?;
        if let Some(m) = mesh {
            // The input's vertex attributes follow their vertices; ours stays.
            let own = out.attributes.remove("source_vertex");
            carry::carry(m, &mut out, Domain::Vertex, &hull.source_vertex);
            if let Some(s) = own {
                out.attributes.insert("source_vertex".into(), s);
            }
        }
        dropped = plan.fit(&mut out);
        if !dropped.is_empty() && !g.quiet {
            eprintln!(
                "pymesh: warning: {} cannot hold {}; dropped",
                plan.format.name().to_uppercase(),
                dropped.join(", ")
            );
        }
        plan.write(&out)?;
    }
    let compute_time = start.elapsed().as_secs_f64() - read_time;
    let write_time = compute_time - hull_time;
    if g.verbose > 0 && !g.quiet {
        eprintln!(
            "pymesh: hull: {} vertices, {} faces from {} points{}",
            hull_vertices,
            hull_faces,
            num_input_points,
            note(hull.degeneracy)
                .map(|n| format!(" ({n})"))
                .unwrap_or_default()
        );
    }
    if let Some(path) = &a.out.report {
        let mut fields = Map::new();
        fields.insert("num_vertices".into(), json!(hull_vertices));
        fields.insert("num_faces".into(), json!(hull_faces));
        fields.insert("num_voxels".into(), json!(0));
        if let Some(e) = num_edges {
            fields.insert("num_edges".into(), json!(e));
        }
        fields.insert("dim".into(), json!(hull.dim));
        fields.insert("degeneracy".into(), json!(hull.degeneracy.name()));
        fields.insert(
            "notes".into(),
            json!(note(hull.degeneracy).into_iter().collect::<Vec<_>>()),
        );
        fields.insert("num_facets".into(), json!(hull.num_facets));
        fields.insert("num_input_points".into(), json!(num_input_points));
        fields.insert("engine".into(), json!(engine_name(a.engine)));
        fields.insert("dropped".into(), json!(dropped));
        if a.maps {
            fields.insert("source_vertex".into(), json!(hull.source_vertex));
        }
        if a.out.timings {
            fields.insert(
                "timings".into(),
                json!({"read": read_time, "compute": hull_time, "write": write_time,
                       "total": start.elapsed().as_secs_f64()}),
            );
        }
        let inputs: Vec<Value> = vec![read_entry(&loaded.info, &loaded.path)];
        let report = envelope("hull", inputs, Some(output_entry(&plan)), fields);
        write_report(path, report, a.out.pretty)?;
    }
    Ok(Status::Success)
}
