//! `boolean` on 2D inputs: the exact planar engine (PyMesh's "clipper").

use std::time::Instant;

use anyhow::{Result, anyhow, bail};
use pymesh_boolean::planar::{Contours, FillRule, Loops, boolean_2d as planar_boolean};
use pymesh_boolean::{BooleanOp, CsgTree};
use pymesh_core::{Mesh, WireNetwork};
use pymesh_io::{Data, Kind};
use serde_json::{Map, json};

use crate::Status;
use crate::cli::Global;
use crate::cli_boolean::{BooleanArgs, EngineArg, FillRuleArg, OffsetArgs};
use crate::io_plan::{LoadedData, OutputPlan, kind_name};
use crate::report::{envelope, output_entry, read_entry, write_report};

/// Whether a mesh lies in the plane z = 0 (or is 2D).
fn flat(m: &Mesh) -> bool {
    m.dim == 2 || (m.dim == 3 && m.vertices.chunks_exact(3).all(|p| p[2] == 0.0))
}

/// Whether the inputs go to the 2D engine: `--engine clipper`, or both flat under
/// `auto` (a mesh with faces, a 2D PSLG or a 2D wire network).
pub fn wants_2d(engine: EngineArg, a: &Data, b: &Data) -> bool {
    let planar = |d: &Data| match d {
        Data::Mesh(m) => flat(m) && m.num_faces() > 0,
        Data::Plc(p) => p.dim == 2,
        Data::Wire(w) => w.dim == 2,
        Data::Matrix(_) => false,
    };
    match engine {
        EngineArg::Clipper => true,
        EngineArg::Auto => planar(a) && planar(b),
        _ => false,
    }
}

/// Closed loops from edges (each vertex must have an even degree): walks unused
/// edges, at each vertex preferring one stored as leaving it, so loops written in
/// order keep their direction (which the non-zero rule depends on).
fn loops_of_edges(n: usize, edges: &[u32], name: &str) -> Result<Vec<Vec<u32>>> {
    // Per vertex: (other end, edge, whether the edge is stored leaving the vertex).
    let mut adj: Vec<Vec<(u32, usize, bool)>> = vec![Vec::new(); n];
    for (i, e) in edges.chunks_exact(2).enumerate() {
        if e[0] == e[1] {
            continue;
        }
        adj[e[0] as usize].push((e[1], i, true));
        adj[e[1] as usize].push((e[0], i, false));
    }
    if let Some(v) = adj.iter().position(|a| a.len() % 2 == 1) {
        bail!("{name}: the edges do not close into loops (vertex {v} ends one)");
    }
    let mut used = vec![false; edges.len() / 2];
    let pick = |adj: &[(u32, usize, bool)], used: &[bool]| {
        adj.iter()
            .find(|(_, e, out)| *out && !used[*e])
            .or_else(|| adj.iter().find(|(_, e, _)| !used[*e]))
            .map(|&(to, e, _)| (to, e))
    };
    let mut loops = Vec::new();
    for start in 0..n {
        while let Some((mut to, mut e)) = pick(&adj[start], &used) {
            let mut lp = vec![start as u32];
            loop {
                used[e] = true;
                if to as usize == start {
                    break;
                }
                lp.push(to);
                match pick(&adj[to as usize], &used) {
                    Some((t, x)) => (to, e) = (t, x),
                    None => break,
                }
            }
            loops.push(lp);
        }
    }
    Ok(loops)
}

/// The loops of a loaded operand and its automatic fill rule.
fn loops_of(loaded: &LoadedData) -> Result<(Loops, FillRule)> {
    let name = &loaded.path;
    let xy = |v: &[f64], dim: usize| -> Vec<[f64; 2]> {
        v.chunks_exact(dim).map(|p| [p[0], p[1]]).collect()
    };
    match &loaded.data {
        Data::Mesh(m) => {
            anyhow::ensure!(
                flat(m),
                "{name}: the 2D engine needs a flat mesh (dim 2, or every z = 0)"
            );
            let k = m.vertex_per_face;
            Ok((
                Loops {
                    points: xy(&m.vertices, m.dim),
                    loops: m.faces.chunks_exact(k.max(1)).map(|f| f.to_vec()).collect(),
                },
                FillRule::NonZero,
            ))
        }
        Data::Plc(p) if p.dim == 2 => Ok((
            Loops {
                points: xy(&p.points, 2),
                loops: loops_of_edges(p.points.len() / 2, &p.segments, name)?,
            },
            FillRule::EvenOdd,
        )),
        Data::Wire(w) if w.dim == 2 || w.vertices.chunks_exact(3).all(|p| p[2] == 0.0) => Ok((
            Loops {
                points: xy(&w.vertices, w.dim),
                loops: loops_of_edges(w.vertices.len() / w.dim, &w.edges, name)?,
            },
            FillRule::EvenOdd,
        )),
        _ => bail!(
            "{name}: the 2D engine takes flat meshes, 2D .poly files or wire networks, not a {}",
            kind_name(loaded.format.kind())
        ),
    }
}

fn fill_of(arg: FillRuleArg, auto: FillRule) -> FillRule {
    match arg {
        FillRuleArg::Auto => auto,
        FillRuleArg::EvenOdd => FillRule::EvenOdd,
        FillRuleArg::NonZero => FillRule::NonZero,
        FillRuleArg::Positive => FillRule::Positive,
        FillRuleArg::Negative => FillRule::Negative,
    }
}

/// The contours as a 2D wire network (each contour's edges in order).
fn wire_of(c: &Contours) -> WireNetwork {
    let mut edges = Vec::new();
    for cont in &c.contours {
        let n = cont.len();
        for i in 0..n {
            edges.extend([cont[i], cont[(i + 1) % n]]);
        }
    }
    WireNetwork {
        dim: 2,
        vertices: c.points.iter().flat_map(|p| [p[0], p[1]]).collect(),
        edges,
    }
}

/// Signed area of one contour.
fn contour_area(c: &Contours, cont: &[u32]) -> f64 {
    let n = cont.len();
    (0..n)
        .map(|i| {
            let a = c.points[cont[i] as usize];
            let b = c.points[cont[(i + 1) % n] as usize];
            a[0] * b[1] - a[1] * b[0]
        })
        .sum::<f64>()
        / 2.0
}

/// `pymesh boolean A B --op OP` on 2D inputs.
pub fn boolean_2d(
    g: &Global,
    a: &BooleanArgs,
    op: BooleanOp,
    da: LoadedData,
    db: LoadedData,
    start: Instant,
) -> Result<Status> {
    let (la, fa) = loops_of(&da)?;
    let (lb, fb) = loops_of(&db)?;
    let fills = [fill_of(a.fill_rule, fa), fill_of(a.fill_rule, fb)];
    let plan = plan_2d(&a.out, da.format, "boolean")?;
    let read_time = start.elapsed().as_secs_f64();
    let c = planar_boolean(&[&la, &lb], &fills, &CsgTree::binary(op))
        .map_err(|e| anyhow!("boolean: {e}"))?;
    let mut fields = result_fields(&c);
    let fill_name = |f: FillRule| match f {
        FillRule::EvenOdd => "even-odd",
        FillRule::NonZero => "non-zero",
        FillRule::Positive => "positive",
        FillRule::Negative => "negative",
    };
    fields.insert(
        "fill_rules".into(),
        json!([fill_name(fills[0]), fill_name(fills[1])]),
    );
    let compute = start.elapsed().as_secs_f64() - read_time;
    let more = write_result(&plan, &c, &mut fields, "boolean")?;
    let inputs = vec![
        read_entry(&da.info, &da.path),
        read_entry(&db.info, &db.path),
    ];
    finish(
        g,
        &a.out,
        &plan,
        "boolean",
        inputs,
        fields,
        start,
        read_time,
        compute + more,
    )
}

/// The report fields of a 2D result.
fn result_fields(c: &Contours) -> Map<String, serde_json::Value> {
    let holes = c
        .contours
        .iter()
        .filter(|cont| contour_area(c, cont) < 0.0)
        .count();
    let mut fields = Map::new();
    fields.insert("engine".into(), json!("exact-2d"));
    fields.insert("area".into(), json!(c.area()));
    fields.insert("num_contours".into(), json!(c.contours.len()));
    fields.insert("num_holes".into(), json!(holes));
    fields.insert(
        "num_intersecting_pairs".into(),
        json!(c.num_intersecting_pairs),
    );
    fields.insert("num_new_vertices".into(), json!(c.num_new_points));
    fields
}

/// Writes a 2D result (contours to a wire format, else its triangulation); returns
/// the seconds spent computing (triangulation included).
fn write_result(
    plan: &OutputPlan,
    c: &Contours,
    fields: &mut Map<String, serde_json::Value>,
    command: &str,
) -> Result<f64> {
    let t = Instant::now();
    if plan.format.kind() == Kind::Wire {
        let w = wire_of(c);
        fields.insert("num_vertices".into(), json!(w.vertices.len() / 2));
        fields.insert("num_edges".into(), json!(w.edges.len() / 2));
        plan.write_data(&Data::Wire(w))?;
        Ok(0.0)
    } else {
        let mut mesh = pymesh_boolean::planar::triangulate_contours(c)
            .map_err(|e| anyhow!("{command}: {e}"))?;
        let spent = t.elapsed().as_secs_f64();
        let dropped = plan.fit(&mut mesh);
        fields.insert("num_vertices".into(), json!(mesh.num_vertices()));
        fields.insert("num_faces".into(), json!(mesh.num_faces()));
        fields.insert("dropped".into(), json!(dropped));
        plan.write(&mesh)?;
        Ok(spent)
    }
}

/// Checks a 2D output plan: a mesh or wire format, no report on stdout with it.
fn plan_2d(
    out: &crate::cli::OutputArgs,
    default: pymesh_io::Format,
    what: &str,
) -> Result<OutputPlan> {
    let plan = OutputPlan::new(out, Some(default))?;
    anyhow::ensure!(
        matches!(plan.format.kind(), Kind::Mesh | Kind::Wire),
        "cannot write a 2D {what} as {}: give a mesh or a .wire output",
        plan.format
    );
    anyhow::ensure!(
        !(plan.is_stdout() && out.report.as_deref().is_some_and(|r| r.as_os_str() == "-")),
        "--report - needs the output to go to a file (-o PATH)"
    );
    Ok(plan)
}

/// `pymesh offset INPUT -o OUT --distance D`.
pub fn offset(g: &Global, a: OffsetArgs) -> Result<Status> {
    let start = Instant::now();
    let loaded = crate::io_plan::read_data(&a.input, a.format.input_format.as_deref())?;
    let (loops, auto) = loops_of(&loaded)?;
    let plan = plan_2d(&a.out, loaded.format, "offset")?;
    let read_time = start.elapsed().as_secs_f64();
    let fill = fill_of(a.fill_rule, auto);
    let c = pymesh_boolean::planar::offset(&loops, fill, a.distance, a.arc_tolerance)
        .map_err(|e| anyhow!("offset: {e}"))?;
    let mut fields = result_fields(&c);
    fields.insert("distance".into(), json!(a.distance));
    let compute = start.elapsed().as_secs_f64() - read_time;
    let more = write_result(&plan, &c, &mut fields, "offset")?;
    let inputs = vec![read_entry(&loaded.info, &loaded.path)];
    finish(
        g,
        &a.out,
        &plan,
        "offset",
        inputs,
        fields,
        start,
        read_time,
        compute + more,
    )
}

#[allow(clippy::too_many_arguments)]
fn finish(
    _g: &Global,
    out: &crate::cli::OutputArgs,
    plan: &OutputPlan,
    command: &str,
    inputs: Vec<serde_json::Value>,
    mut fields: Map<String, serde_json::Value>,
    start: Instant,
    read: f64,
    compute: f64,
) -> Result<Status> {
    if let Some(path) = &out.report {
        if out.timings {
            fields.insert(
                "timings".into(),
                json!({"read": read, "compute": compute, "total": start.elapsed().as_secs_f64()}),
            );
        }
        let report = envelope(command, inputs, Some(output_entry(plan)), fields);
        write_report(path, report, out.pretty)?;
    }
    Ok(Status::Success)
}
