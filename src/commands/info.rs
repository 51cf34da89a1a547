//! `pymesh info MESH...`: PyMesh's meshstat report as JSON.

use std::io::{IsTerminal, Write};
use std::time::Instant;

use anyhow::Result;
use pymesh_algo::meshstat::{MeshStatOptions, meshstat};
use pymesh_io::Data;
use serde_json::{Map, Value, json};

use crate::Status;
use crate::cli::{Global, InfoArgs};
use crate::commands::check;
use crate::io_plan::{kind_name, read_data};
use crate::progress::Bar;
use crate::report::{SCHEMA_VERSION, read_entry, to_text};

/// Reads each mesh and prints its report; exits 1 when a `--require`d property fails.
pub fn run(g: &Global, a: InfoArgs) -> Result<Status> {
    let bar = Bar::new(g.quiet, g.verbose);
    let mut reports = Vec::new();
    let mut status = Status::Success;
    for path in &a.inputs {
        let start = Instant::now();
        let loaded = read_data(path, a.input.input_format.as_deref())?;
        let read_time = start.elapsed().as_secs_f64();
        let mut m = match loaded.data {
            Data::Mesh(mut mesh) => {
                // meshstat loads with drop_zero_dim=True: flat 3D meshes are reported as 2D.
                mesh.drop_zero_dim();
                let opts = MeshStatOptions {
                    extended: a.extended,
                };
                let mut m = meshstat(&mesh, &opts, &bar);
                bar.finish();
                if a.self_intersection {
                    m.extend(crate::commands::boolean::self_intersection_keys(&mesh));
                }
                if a.quality {
                    m.insert("quality".into(), quality(&mesh)?);
                }
                if !a.require.is_empty() {
                    let mut failed = Vec::new();
                    for &p in &a.require {
                        let (ok, why) = check::evaluate(&mesh, p);
                        if !ok {
                            failed.push(json!(format!("{}: {why}", check::name(p))));
                            status = Status::Failure;
                        }
                    }
                    m.insert("failed_requirements".into(), Value::Array(failed));
                }
                m
            }
            other => {
                anyhow::ensure!(
                    !a.self_intersection,
                    "{}: --self-intersection needs a mesh; a {} file holds a {}",
                    loaded.path,
                    loaded.format,
                    kind_name(loaded.format.kind())
                );
                anyhow::ensure!(
                    !a.quality,
                    "{}: --quality needs a mesh; a {} file holds a {}",
                    loaded.path,
                    loaded.format,
                    kind_name(loaded.format.kind())
                );
                anyhow::ensure!(
                    a.require.is_empty(),
                    "{}: --require needs a mesh; a {} file holds a {}",
                    loaded.path,
                    loaded.format,
                    kind_name(loaded.format.kind())
                );
                data_stat(&other)
            }
        };
        m.insert("schema_version".into(), json!(SCHEMA_VERSION));
        m.insert("command".into(), json!("info"));
        m.insert("kind".into(), json!(loaded.format.kind()));
        m.insert("input".into(), read_entry(&loaded.info, &loaded.path));
        if a.timings {
            m.insert(
                "timings".into(),
                json!({"read": read_time, "total": start.elapsed().as_secs_f64()}),
            );
        }
        reports.push(Value::Object(m));
    }
    let value = if reports.len() == 1 {
        reports.pop().expect("one report")
    } else {
        Value::Array(reports)
    };
    let mut out = std::io::stdout().lock();
    if out.is_terminal() && !a.json && !a.pretty {
        write_table(&mut out, &value)?;
    } else {
        out.write_all(to_text(&value, a.pretty).as_bytes())?;
    }
    out.flush()?;
    Ok(status)
}

/// The quality measures `info --quality` summarises (PyMesh's distortion.py), by the
/// part of their attribute name after the domain prefix.
const QUALITY: &[&str] = &[
    "aspect_ratio",
    "edge_ratio",
    "radius_edge_ratio",
    "radius_ratio",
    "min_angle",
    "max_angle",
    "min_dihedral_angle",
    "max_dihedral_angle",
    "amips",
    "symmetric_dirichlet",
];

/// `quality`: for the voxels of a volume mesh, else the faces, the statistics of
/// every predefined quality attribute of that element kind: `min, max, mean, p5,
/// p50, p95` (numpy's linear percentiles) of the finite values, `count` of them and
/// `undefined` (elements where the measure has no value). A measure not defined on
/// this mesh (a triangle measure on quads) is `null`.
fn quality(mesh: &pymesh_core::Mesh) -> Result<Value> {
    use pymesh_algo::AlgoError;
    use pymesh_algo::attributes::{attribute_names, compute_attributes_each};
    use pymesh_core::Domain;
    let domain = if mesh.num_voxels() > 0 {
        Domain::Voxel
    } else {
        Domain::Face
    };
    let mut q = Map::new();
    q.insert("element".into(), json!(domain.name()));
    q.insert("num_elements".into(), json!(mesh.count(domain)));
    let names: Vec<&str> = attribute_names()
        .iter()
        .filter(|i| {
            i.domain == domain
                && i.name
                    .strip_prefix(domain.name())
                    .and_then(|r| r.strip_prefix('_'))
                    .is_some_and(|r| QUALITY.contains(&r))
        })
        .map(|i| i.name)
        .collect();
    // One shared computation: the measures reuse edge lengths, areas and angles.
    let each =
        compute_attributes_each(mesh, &names).map_err(|e| anyhow::anyhow!("--quality: {e}"))?;
    for (name, r) in each {
        let v = match r {
            Ok(c) => measure_stats(&c.attribute.values, c.undefined),
            Err(AlgoError::Undefined { .. }) => Value::Null,
            Err(e) => anyhow::bail!("--quality: {name}: {e}"),
        };
        q.insert(name.into(), v);
    }
    Ok(Value::Object(q))
}

/// min, max, mean, p5, p50, p95 of the finite values (stats::Summary; p5 by the same
/// linear interpolation), their count and the undefined count.
fn measure_stats(values: &[f64], undefined: usize) -> Value {
    use pymesh_core::stats::Summary;
    let Some(s) = Summary::of(values) else {
        return json!({"count": 0, "undefined": undefined, "min": null, "max": null,
                      "mean": null, "p5": null, "p50": null, "p95": null});
    };
    let mut finite: Vec<f64> = values.iter().copied().filter(|x| x.is_finite()).collect();
    let n = finite.len();
    // numpy's linear percentile 5: between order statistics lo and lo + 1.
    let pos = (n - 1) as f64 * 0.05;
    let lo = pos.floor() as usize;
    let (_, &mut a, rest) = finite.select_nth_unstable_by(lo, f64::total_cmp);
    let b = rest.iter().copied().min_by(f64::total_cmp).unwrap_or(a);
    let p5 = a + (b - a) * (pos - lo as f64);
    json!({
        "count": s.count,
        "undefined": undefined,
        "min": s.min,
        "max": s.max,
        "mean": s.ave,
        "p5": p5,
        "p50": s.median,
        "p95": s.p95,
    })
}

/// A two-column table for people at a terminal.
fn write_table(out: &mut dyn Write, v: &Value) -> Result<()> {
    let items: Vec<&Value> = match v {
        Value::Array(a) => a.iter().collect(),
        other => vec![other],
    };
    for (i, item) in items.iter().enumerate() {
        if i > 0 {
            writeln!(out)?;
        }
        if let Value::Object(m) = item {
            for (k, val) in m {
                writeln!(out, "{k:<38} {val}")?;
            }
        }
    }
    Ok(())
}

/// Counts of a PLC, wire network or matrix (the non-mesh data of PyMesh's formats).
fn data_stat(data: &Data) -> Map<String, Value> {
    let mut m = Map::new();
    let bbox = |dim: usize, v: &[f64]| -> (Value, Value) {
        let mut it = v.chunks_exact(dim.max(1));
        let Some(first) = it.next() else {
            return (Value::Null, Value::Null);
        };
        let (mut lo, mut hi) = (first.to_vec(), first.to_vec());
        for p in it {
            for k in 0..dim {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        (json!(lo), json!(hi))
    };
    match data {
        Data::Plc(p) => {
            m.insert("dim".into(), json!(p.dim));
            m.insert("num_points".into(), json!(p.num_points()));
            m.insert("num_segments".into(), json!(p.segments.len() / 2));
            m.insert("num_facets".into(), json!(p.facets.len()));
            m.insert(
                "num_facet_polygons".into(),
                json!(p.facets.iter().map(|f| f.polygons.len()).sum::<usize>()),
            );
            m.insert(
                "num_holes".into(),
                json!(p.holes.len().checked_div(p.dim).unwrap_or(0)),
            );
            m.insert("num_regions".into(), json!(p.regions.len()));
            let (lo, hi) = bbox(p.dim, &p.points);
            m.insert("bbox_min".into(), lo);
            m.insert("bbox_max".into(), hi);
        }
        Data::Wire(w) => {
            m.insert("dim".into(), json!(w.dim));
            m.insert("num_vertices".into(), json!(w.num_vertices()));
            m.insert("num_edges".into(), json!(w.num_edges()));
            let (lo, hi) = bbox(w.dim, &w.vertices);
            m.insert("bbox_min".into(), lo);
            m.insert("bbox_max".into(), hi);
            let total: f64 = w
                .edges
                .chunks_exact(2)
                .map(|e| {
                    let (a, b) = (e[0] as usize * w.dim, e[1] as usize * w.dim);
                    (0..w.dim)
                        .map(|k| (w.vertices[a + k] - w.vertices[b + k]).powi(2))
                        .sum::<f64>()
                        .sqrt()
                })
                .sum();
            m.insert("total_wire_length".into(), json!(total));
        }
        Data::Matrix(x) => {
            m.insert("rows".into(), json!(x.rows));
            m.insert("cols".into(), json!(x.cols));
        }
        Data::Mesh(_) => unreachable!("meshes get meshstat"),
    }
    m
}
