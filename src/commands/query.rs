//! The spatial queries: `winding` (compute_winding_number), `distance`
//! (distance_to_mesh), `slice` (slice_mesh) and `diff` (mesh_diff.py).

use std::io::{IsTerminal, Read, Write};
use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Result, anyhow, bail};
use pymesh_algo::spatial::{self, Bvh, FastWinding, Slice};
use pymesh_core::{Domain, Matrix, Mesh, WireNetwork};
use pymesh_io::{Data, Format, IoError, Kind, ReadOptions};
use rayon::prelude::*;
use serde_json::{Map, Value, json};

use crate::Status;
use crate::cli::{Global, OutputArgs};
use crate::cli_query::{DiffArgs, DistanceArgs, SliceArgs, WindingArgs};
use crate::io_plan::{Loaded, OutputPlan, read_input, write_atomically};
use crate::report::{envelope, to_text, write_report};

/// The mesh, checked to be made of triangles.
fn read_triangles(path: &Path, format: Option<&str>) -> Result<Loaded> {
    let l = read_input(path, format)?;
    if l.mesh.num_faces() > 0 && l.mesh.vertex_per_face != 3 {
        bail!(
            "{}: the faces are quads; split them first (pymesh quad-to-tri)",
            l.path
        );
    }
    Ok(l)
}

/// The tree over a mesh's triangles (the reader validated the mesh; the tree
/// checks indices and coordinates of what it uses again).
fn tree(l: &Loaded) -> Result<Bvh> {
    let m = &l.mesh;
    Bvh::new(&m.vertices, m.dim, &m.faces).map_err(|e| anyhow!("{}: {e}", l.path))
}

/// The mesh as triangles, checked, with its tree.
fn read_surface(path: &Path, format: Option<&str>) -> Result<(Loaded, Bvh)> {
    let l = read_triangles(path, format)?;
    let bvh = tree(&l)?;
    Ok((l, bvh))
}

fn located(name: &str, e: IoError) -> anyhow::Error {
    match e {
        IoError::Parse { line, msg } => anyhow!("{name}:{line}: {msg}"),
        other => anyhow!("{name}: {other}"),
    }
}

/// Query points from `path`: a point list (.xyz/.csv/.txt), a .dmat, any mesh's
/// vertices; `-` = stdin (sniffed, else a point list).
fn read_points(path: &Path) -> Result<(Vec<[f64; 3]>, Value)> {
    let stdin = path.as_os_str() == "-";
    let name = if stdin {
        "<stdin>".to_string()
    } else {
        path.display().to_string()
    };
    let bytes = if stdin {
        let mut b = Vec::new();
        std::io::stdin()
            .lock()
            .read_to_end(&mut b)
            .map_err(|e| anyhow!("<stdin>: cannot read: {e}"))?;
        b
    } else {
        std::fs::read(path).map_err(|e| anyhow!("{name}: cannot read: {e}"))?
    };
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    let list = matches!(ext.as_deref(), Some("xyz" | "csv" | "txt" | "pts"));
    let format = if list {
        None
    } else if stdin {
        Format::sniff(&bytes)
    } else {
        Some(Format::from_path(path).ok_or_else(|| {
            anyhow!("{name}: cannot tell the points' format from the extension (.xyz, .csv, .txt, .dmat or a mesh)")
        })?)
    };
    let (coords, dim) = match format {
        None => {
            let m = pymesh_io::read_point_list(&bytes).map_err(|e| located(&name, e))?;
            (m.data, m.cols)
        }
        Some(f) => {
            let (data, _) = pymesh_io::read(&bytes, f, &ReadOptions::default(), &|_| None)
                .map_err(|e| located(&name, e))?;
            match data {
                Data::Mesh(m) => (m.vertices, m.dim),
                Data::Wire(w) => (w.vertices, w.dim),
                Data::Plc(p) => (p.points, p.dim),
                Data::Matrix(m) => (m.data, m.cols),
            }
        }
    };
    if dim != 2 && dim != 3 && !coords.is_empty() {
        bail!("{name}: points need 2 or 3 coordinates, the rows have {dim}");
    }
    if coords.iter().any(|x| !x.is_finite()) {
        bail!("{name}: a point has a non-finite coordinate");
    }
    let pts: Vec<[f64; 3]> = coords
        .chunks_exact(dim.max(1))
        .map(|c| [c[0], c[1], if dim == 3 { c[2] } else { 0.0 }])
        .collect();
    let info = json!({"path": path.display().to_string(), "num_points": pts.len(), "dim": dim});
    Ok((pts, info))
}

/// A named column group of a result table (width 1 or 3).
struct Column {
    name: &'static str,
    width: usize,
    values: Vec<f64>,
}

/// The names of a table's scalar columns (`closest_point` → `closest_x` ...).
fn headers(cols: &[Column]) -> Vec<String> {
    let mut h = Vec::new();
    for c in cols {
        if c.width == 1 {
            h.push(c.name.to_string());
        } else {
            let base = c.name.strip_suffix("_point").unwrap_or(c.name);
            for k in ["x", "y", "z"].iter().take(c.width) {
                h.push(format!("{base}_{k}"));
            }
        }
    }
    h
}

fn to_matrix(rows: usize, cols: &[Column]) -> Matrix {
    let w: usize = cols.iter().map(|c| c.width).sum();
    let mut data = Vec::with_capacity(rows * w);
    for r in 0..rows {
        for c in cols {
            data.extend_from_slice(&c.values[r * c.width..(r + 1) * c.width]);
        }
    }
    Matrix {
        rows,
        cols: w,
        data,
    }
}

/// Writes the table as .csv/.npy (own writers), .dmat, or the query points as a
/// point cloud with one vertex attribute per column; returns the report's output
/// entry.
fn write_table(out: &OutputArgs, points: &[[f64; 3]], cols: Vec<Column>) -> Result<Value> {
    let ext = out
        .output
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    let name = out
        .format
        .clone()
        .map(|f| f.to_ascii_lowercase())
        .or(ext)
        .unwrap_or_default();
    let stdout = out.output.as_os_str() == "-";
    let path = out.output.display().to_string();
    if name == "csv" || name == "npy" {
        let m = to_matrix(points.len(), &cols);
        let bytes = if name == "csv" {
            let h = headers(&cols);
            let h: Vec<&str> = h.iter().map(String::as_str).collect();
            pymesh_io::write_csv(&m, &h)
        } else {
            pymesh_io::write_npy(&m)
        };
        if stdout {
            if name == "npy" && std::io::stdout().is_terminal() {
                bail!("refusing to write binary NPY to a terminal; use -o FILE");
            }
            let mut o = std::io::stdout().lock();
            o.write_all(&bytes)?;
            o.flush()?;
        } else {
            write_atomically(&out.output, |w| Ok(w.write_all(&bytes)?))?;
        }
        return Ok(json!({"path": path, "format": name}));
    }
    let plan = OutputPlan::new(out, Some(Format::Dmat))?;
    match plan.format.kind() {
        Kind::Matrix => plan.write_data(&Data::Matrix(to_matrix(points.len(), &cols)))?,
        Kind::Mesh if plan.format.holds_attributes() => {
            let mut m = Mesh::empty(3);
            m.vertices = points.iter().flatten().copied().collect();
            for c in cols {
                m.set_attribute(c.name, Domain::Vertex, c.width, c.values)
                    .map_err(|e| anyhow!("{e}"))?;
            }
            plan.write(&m)?;
        }
        _ => bail!(
            "cannot write query results as {} (.dmat, .npy, .csv, or .ply for a point cloud with attributes)",
            plan.format
        ),
    }
    Ok(crate::report::output_entry(&plan))
}

fn check_report_target(out: &OutputArgs) -> Result<()> {
    anyhow::ensure!(
        !(out.output.as_os_str() == "-"
            && out.report.as_deref().is_some_and(|r| r.as_os_str() == "-")),
        "--report - needs the results to go to a file (-o PATH)"
    );
    Ok(())
}

fn check_beta(beta: f64) -> Result<()> {
    anyhow::ensure!(
        beta.is_finite() && beta >= 1.0,
        "--beta must be a finite number ≥ 1, got {beta}"
    );
    Ok(())
}

fn mesh_entry(l: &Loaded) -> Value {
    json!({"path": l.path, "num_vertices": l.mesh.num_vertices(), "num_faces": l.mesh.num_faces()})
}

fn stats(v: &[f64]) -> (Value, Value, Value) {
    let f: Vec<f64> = v.iter().copied().filter(|x| x.is_finite()).collect();
    if f.is_empty() {
        return (Value::Null, Value::Null, Value::Null);
    }
    let min = f.iter().copied().fold(f64::INFINITY, f64::min);
    let max = f.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let mean = f.iter().sum::<f64>() / f.len() as f64;
    (json!(min), json!(max), json!(mean))
}

/// `pymesh winding MESH POINTS -o OUT`.
pub fn winding(_g: &Global, a: WindingArgs) -> Result<Status> {
    anyhow::ensure!(
        !(a.mesh.as_os_str() == "-" && a.points.as_os_str() == "-"),
        "stdin (-) can be read once"
    );
    check_beta(a.beta)?;
    check_report_target(&a.out)?;
    let start = Instant::now();
    let l = read_triangles(&a.mesh, a.format.input_format.as_deref())?;
    let (pts, pinfo) = read_points(&a.points)?;
    let read = start.elapsed().as_secs_f64();
    let bvh = tree(&l)?;
    let build = start.elapsed().as_secs_f64() - read;
    let w = if a.exact {
        spatial::winding_number_exact(bvh.triangles(), &pts)
    } else {
        FastWinding::new(&bvh, a.beta).winding_numbers(&pts)
    };
    let compute = start.elapsed().as_secs_f64() - read;
    let inside = w.iter().filter(|&&x| x > 0.5).count();
    let (min, max, _) = stats(&w);
    let output = write_table(
        &a.out,
        &pts,
        vec![Column {
            name: "winding_number",
            width: 1,
            values: w,
        }],
    )?;
    if let Some(path) = &a.out.report {
        let mut f = Map::new();
        f.insert("num_queries".into(), json!(pts.len()));
        f.insert("num_faces".into(), json!(bvh.len()));
        f.insert(
            "method".into(),
            json!(if a.exact { "exact" } else { "fast" }),
        );
        f.insert(
            "beta".into(),
            if a.exact { Value::Null } else { json!(a.beta) },
        );
        f.insert("num_inside".into(), json!(inside));
        f.insert("min".into(), min);
        f.insert("max".into(), max);
        if a.out.timings {
            f.insert(
                "timings".into(),
                json!({"read": read, "build": build, "compute": compute,
                       "total": start.elapsed().as_secs_f64()}),
            );
        }
        let report = envelope("winding", vec![mesh_entry(&l), pinfo], Some(output), f);
        write_report(path, report, a.out.pretty)?;
    }
    Ok(Status::Success)
}

/// `pymesh distance MESH POINTS -o OUT`.
pub fn distance(_g: &Global, a: DistanceArgs) -> Result<Status> {
    anyhow::ensure!(
        !(a.mesh.as_os_str() == "-" && a.points.as_os_str() == "-"),
        "stdin (-) can be read once"
    );
    check_beta(a.beta)?;
    check_report_target(&a.out)?;
    let start = Instant::now();
    let l = read_triangles(&a.mesh, a.format.input_format.as_deref())?;
    let (pts, pinfo) = read_points(&a.points)?;
    let read = start.elapsed().as_secs_f64();
    let bvh = tree(&l)?;
    anyhow::ensure!(!bvh.is_empty(), "{}: the mesh has no face", l.path);
    let build = start.elapsed().as_secs_f64() - read;
    let (closest, signed) = if a.signed {
        let fw = FastWinding::new(&bvh, a.beta);
        let (c, s) = spatial::signed_distance_to_mesh(&bvh, &fw, &pts);
        (c, Some(s))
    } else {
        (spatial::distance_to_mesh(&bvh, &pts), None)
    };
    let compute = start.elapsed().as_secs_f64() - read;
    let mut d2 = Vec::with_capacity(pts.len());
    let mut face = Vec::with_capacity(pts.len());
    let mut cp = Vec::with_capacity(3 * pts.len());
    for c in &closest {
        let c = c.expect("finite points and a non-empty mesh have a closest point");
        d2.push(c.squared_distance);
        face.push(f64::from(c.face));
        cp.extend_from_slice(&c.point);
    }
    let dist: Vec<f64> = d2.iter().map(|x| x.sqrt()).collect();
    let (min, max, mean) = stats(&dist);
    let mut cols = vec![
        Column {
            name: "squared_distance",
            width: 1,
            values: d2,
        },
        Column {
            name: "face_index",
            width: 1,
            values: face,
        },
        Column {
            name: "closest_point",
            width: 3,
            values: cp,
        },
    ];
    let mut num_inside = None;
    if let Some(s) = signed {
        num_inside = Some(s.iter().filter(|&&x| x < 0.0).count());
        cols.push(Column {
            name: "signed_distance",
            width: 1,
            values: s,
        });
    }
    let output = write_table(&a.out, &pts, cols)?;
    if let Some(path) = &a.out.report {
        let mut f = Map::new();
        f.insert("num_queries".into(), json!(pts.len()));
        f.insert("num_faces".into(), json!(bvh.len()));
        f.insert("min_distance".into(), min);
        f.insert("max_distance".into(), max);
        f.insert("mean_distance".into(), mean);
        f.insert("signed".into(), json!(a.signed));
        if let Some(n) = num_inside {
            f.insert("num_inside".into(), json!(n));
        }
        if a.out.timings {
            f.insert(
                "timings".into(),
                json!({"read": read, "build": build, "compute": compute,
                       "total": start.elapsed().as_secs_f64()}),
            );
        }
        let report = envelope("distance", vec![mesh_entry(&l), pinfo], Some(output), f);
        write_report(path, report, a.out.pretty)?;
    }
    Ok(Status::Success)
}

/// The slices as one wire network (vertices of slice 0 first).
fn slices_wire(slices: &[Slice]) -> WireNetwork {
    let mut w = WireNetwork {
        dim: 3,
        vertices: Vec::new(),
        edges: Vec::new(),
    };
    for s in slices {
        let base = (w.vertices.len() / 3) as u32;
        w.vertices.extend(s.vertices.iter().flatten());
        w.edges
            .extend(s.edges().into_iter().flatten().map(|i| i + base));
    }
    w
}

/// OBJ with one `l` line per polyline (closed ones repeat their first vertex) and
/// one group `slice_<index>` per slice.
fn slices_obj(slices: &[(usize, &Slice)]) -> Vec<u8> {
    let mut s = String::from("# pymesh slice\n");
    let mut base = 1usize;
    for (_, sl) in slices {
        for p in &sl.vertices {
            s.push_str(&format!("v {} {} {}\n", p[0], p[1], p[2]));
        }
    }
    for (i, sl) in slices {
        s.push_str(&format!("g slice_{i}\n"));
        for l in &sl.polylines {
            s.push('l');
            for &v in &l.vertices {
                s.push_str(&format!(" {}", v as usize + base));
            }
            if l.closed {
                s.push_str(&format!(" {}", l.vertices[0] as usize + base));
            }
            s.push('\n');
        }
        base += sl.vertices.len();
    }
    s.into_bytes()
}

/// Writes `slices` to `path` as .wire or .obj.
fn write_slices(out: &OutputArgs, path: &Path, slices: &[(usize, &Slice)]) -> Result<Value> {
    let ext = out
        .format
        .clone()
        .map(|f| f.to_ascii_lowercase())
        .or_else(|| {
            path.extension()
                .and_then(|e| e.to_str())
                .map(str::to_ascii_lowercase)
        });
    let shown = path.display().to_string();
    let bytes: Vec<u8> = match ext.as_deref() {
        Some("obj") => slices_obj(slices),
        Some("wire") => {
            let owned: Vec<Slice> = slices.iter().map(|(_, s)| (*s).clone()).collect();
            let mut parts = pymesh_io::write_data(
                &Data::Wire(slices_wire(&owned)),
                Format::Wire,
                &pymesh_io::WriteOptions::default(),
            )
            .map_err(|e| anyhow!("cannot write wire: {e}"))?;
            parts.remove(0).bytes
        }
        _ => bail!("{shown}: slices are written as .wire or .obj (give --format wire|obj)"),
    };
    if path.as_os_str() == "-" {
        let mut o = std::io::stdout().lock();
        o.write_all(&bytes)?;
        o.flush()?;
    } else {
        write_atomically(path, |w| Ok(w.write_all(&bytes)?))?;
    }
    Ok(json!({"path": shown, "format": ext}))
}

/// `pymesh slice MESH --direction X Y Z --n N -o OUT`.
pub fn slice(_g: &Global, a: SliceArgs) -> Result<Status> {
    check_report_target(&a.out)?;
    let start = Instant::now();
    let l = read_input(&a.mesh, a.format.input_format.as_deref())?;
    if l.mesh.num_faces() > 0 && l.mesh.vertex_per_face != 3 {
        bail!(
            "{}: the faces are quads; split them first (pymesh quad-to-tri)",
            l.path
        );
    }
    let dir = [a.direction[0], a.direction[1], a.direction[2]];
    let d = spatial::unit_direction(dir).map_err(|e| anyhow!("--direction: {e}"))?;
    let dim = l.mesh.dim;
    let verts: Vec<[f64; 3]> = l
        .mesh
        .vertices
        .chunks_exact(dim)
        .map(|c| [c[0], c[1], if dim == 3 { c[2] } else { 0.0 }])
        .collect();
    let heights = match a.n {
        Some(n) => {
            anyhow::ensure!(n >= 1, "--n must be at least 1");
            anyhow::ensure!(
                n <= 1_000_000,
                "--n {n} is more slices than pymesh makes (10⁶)"
            );
            spatial::slice_heights(&verts, d, n)
        }
        None => {
            anyhow::ensure!(!a.heights.is_empty(), "give --n N or --heights H...");
            a.heights.clone()
        }
    };
    let slices =
        spatial::slice_mesh(&verts, &l.mesh.faces, d, &heights).map_err(|e| anyhow!("{e}"))?;
    let compute = start.elapsed().as_secs_f64();
    let pattern = a.out.output.to_string_lossy().contains("{}");
    let output = if pattern {
        let mut files = Vec::new();
        for (i, s) in slices.iter().enumerate() {
            let p = PathBuf::from(a.out.output.to_string_lossy().replace("{}", &i.to_string()));
            files.push(write_slices(&a.out, &p, &[(i, s)])?);
        }
        json!({"pattern": a.out.output.display().to_string(), "files": files})
    } else {
        let all: Vec<(usize, &Slice)> = slices.iter().enumerate().collect();
        write_slices(&a.out, &a.out.output, &all)?
    };
    if let Some(path) = &a.out.report {
        let mut per = Vec::new();
        let (mut tl, mut tv, mut te) = (0.0, 0, 0);
        for (i, s) in slices.iter().enumerate() {
            let loops = s.polylines.iter().filter(|p| p.closed).count();
            let ne = s.edges().len();
            let len = s.length();
            tl += len;
            tv += s.vertices.len();
            te += ne;
            per.push(
                json!({"index": i, "height": s.height, "num_vertices": s.vertices.len(),
                "num_edges": ne, "num_loops": loops, "num_open": s.polylines.len() - loops,
                "length": len}),
            );
        }
        let mut f = Map::new();
        f.insert("direction".into(), json!(d));
        f.insert("num_slices".into(), json!(slices.len()));
        f.insert("slices".into(), Value::Array(per));
        f.insert("total_length".into(), json!(tl));
        f.insert("num_vertices".into(), json!(tv));
        f.insert("num_edges".into(), json!(te));
        if a.out.timings {
            f.insert(
                "timings".into(),
                json!({"compute": compute, "total": start.elapsed().as_secs_f64()}),
            );
        }
        let report = envelope("slice", vec![mesh_entry(&l)], Some(output), f);
        write_report(path, report, a.out.pretty)?;
    }
    Ok(Status::Success)
}

/// The `i`-th point of the sample sequence in the box (splitmix64 per coordinate).
fn sample(seed: u64, i: u64, lo: [f64; 3], hi: [f64; 3]) -> [f64; 3] {
    std::array::from_fn(|k| {
        let mut z = seed
            .wrapping_add((3 * i + k as u64).wrapping_mul(0x9E3779B97F4A7C15))
            .wrapping_add(0x9E3779B97F4A7C15);
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58476D1CE4E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D049BB133111EB);
        z ^= z >> 31;
        let u = (z >> 11) as f64 / (1u64 << 53) as f64;
        lo[k] + u * (hi[k] - lo[k])
    })
}

/// `pymesh diff A B`.
pub fn diff(_g: &Global, a: DiffArgs) -> Result<Status> {
    anyhow::ensure!(
        !(a.a.as_os_str() == "-" && a.b.as_os_str() == "-"),
        "stdin (-) can be read once"
    );
    check_beta(a.beta)?;
    anyhow::ensure!(a.num_samples >= 1, "--num-samples must be at least 1");
    anyhow::ensure!(
        a.num_samples <= 1 << 32,
        "--num-samples {} is more than pymesh samples (2³²)",
        a.num_samples
    );
    let start = Instant::now();
    let fmt = a.format.input_format.as_deref();
    let (la, ta) = read_surface(&a.a, fmt)?;
    let (lb, tb) = read_surface(&a.b, fmt)?;
    let (ba, bb) = (ta.bounds(), tb.bounds());
    let (lo, hi) = match (ba, bb) {
        (Some(x), Some(y)) => (
            std::array::from_fn(|k| x.0[k].min(y.0[k])),
            std::array::from_fn(|k| x.1[k].max(y.1[k])),
        ),
        (Some(x), None) | (None, Some(x)) => x,
        (None, None) => ([0.0; 3], [0.0; 3]),
    };
    let box_volume: f64 = (0..3).map(|k| hi[k] - lo[k]).product();
    let (fa, fb) = (FastWinding::new(&ta, a.beta), FastWinding::new(&tb, a.beta));
    let (mut only_a, mut only_b) = (0u64, 0u64);
    let counts: Vec<(u64, u64)> = (0..a.num_samples)
        .into_par_iter()
        .with_min_len(256)
        .map(|i| {
            let p = sample(a.seed, i as u64, lo, hi);
            let ia = fa.winding_number(p) > 0.5;
            let ib = fb.winding_number(p) > 0.5;
            (u64::from(ia && !ib), u64::from(ib && !ia))
        })
        .collect();
    for (x, y) in counts {
        only_a += x;
        only_b += y;
    }
    let n = a.num_samples as f64;
    let frac = (only_a + only_b) as f64 / n;
    let estimate = frac * box_volume;
    let stderr = (frac * (1.0 - frac) / n).sqrt() * box_volume;
    let sampled = start.elapsed().as_secs_f64();
    let mut f = Map::new();
    f.insert("num_samples".into(), json!(a.num_samples));
    f.insert("seed".into(), json!(a.seed));
    f.insert("beta".into(), json!(a.beta));
    f.insert("bbox_min".into(), json!(lo));
    f.insert("bbox_max".into(), json!(hi));
    f.insert("bbox_volume".into(), json!(box_volume));
    f.insert("num_disagree".into(), json!(only_a + only_b));
    f.insert("num_only_a".into(), json!(only_a));
    f.insert("num_only_b".into(), json!(only_b));
    f.insert("diff".into(), json!(frac));
    f.insert("volume_estimate".into(), json!(estimate));
    f.insert("volume_stderr".into(), json!(stderr));
    f.insert(
        "volume_a".into(),
        json!(pymesh_core::geometry::enclosed_volume(&la.mesh)),
    );
    f.insert(
        "volume_b".into(),
        json!(pymesh_core::geometry::enclosed_volume(&lb.mesh)),
    );
    if !a.no_exact {
        match pymesh_boolean::boolean(
            &la.mesh,
            &lb.mesh,
            pymesh_boolean::BooleanOp::SymmetricDifference,
        ) {
            Ok((m, _)) => {
                f.insert(
                    "volume_exact".into(),
                    json!(pymesh_core::geometry::enclosed_volume(&m)),
                );
                f.insert("exact_error".into(), Value::Null);
            }
            Err(e) => {
                f.insert("volume_exact".into(), Value::Null);
                f.insert("exact_error".into(), json!(e.to_string()));
            }
        }
    }
    if a.timings {
        f.insert(
            "timings".into(),
            json!({"sample": sampled, "total": start.elapsed().as_secs_f64()}),
        );
    }
    let report = envelope("diff", vec![mesh_entry(&la), mesh_entry(&lb)], None, f);
    match &a.report {
        Some(p) => write_report(p, report, a.pretty)?,
        None => {
            let mut o = std::io::stdout().lock();
            o.write_all(to_text(&Value::Object(report), a.pretty).as_bytes())?;
            o.flush()?;
        }
    }
    Ok(Status::Success)
}
