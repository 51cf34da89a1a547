//! `pymesh triangulate`: PyMesh's `triangle` on a PSLG, points, polylines or a mesh.

use std::path::Path;
use std::time::Instant;

use anyhow::{Result, anyhow, bail};
use pymesh_core::{Domain, Mesh, WireNetwork};
use pymesh_io::{Data, Kind};
use pymesh_triangle::{Algorithm, Frame, Triangle, TriangleOutput, Voronoi};
use serde_json::{Map, Value, json};

use crate::Status;
use crate::cli::Global;
use crate::cli_triangle::{AlgorithmArg, RetriangulateArgs, TriangulateArgs};
use crate::io_plan::{LoadedData, OutputPlan, kind_name, read_data, write_atomically};
use crate::report::{envelope, output_entry, read_entry, write_report};

/// The `Triangle` of the loaded input, and the plane frame of a planar 3D mesh.
fn triangle_of(loaded: &LoadedData, max_areas: Option<&str>) -> Result<(Triangle, Option<Frame>)> {
    let name = &loaded.path;
    let e = |err: pymesh_triangle::TriangleError| anyhow!("{name}: {err}");
    let points_of = |v: &[f64], dim: usize| -> Result<(Vec<[f64; 2]>, Option<Frame>)> {
        if dim == 2 {
            Ok((v.chunks_exact(2).map(|c| [c[0], c[1]]).collect(), None))
        } else if v.chunks_exact(3).all(|c| c[2] == 0.0) {
            Ok((v.chunks_exact(3).map(|c| [c[0], c[1]]).collect(), None))
        } else {
            let f = Frame::of(v).map_err(e)?;
            Ok((v.chunks_exact(3).map(|c| f.to_2d(c)).collect(), Some(f)))
        }
    };
    if max_areas.is_some() && !matches!(&loaded.data, Data::Mesh(m) if m.num_faces() > 0) {
        bail!("--max-areas needs a mesh with faces (the triangles to refine)");
    }
    match &loaded.data {
        Data::Plc(p) => Ok((pymesh_triangle::triangle_from_plc(p).map_err(e)?, None)),
        Data::Mesh(m) if m.num_faces() == 0 => {
            let (points, frame) = points_of(&m.vertices, m.dim)?;
            Ok((
                Triangle {
                    points,
                    ..Triangle::default()
                },
                frame,
            ))
        }
        Data::Mesh(m) => {
            let (mut t, frame) = pymesh_triangle::triangle_from_mesh(m).map_err(e)?;
            if let Some(attr) = max_areas {
                t.max_areas = face_values(m, attr)?;
            }
            Ok((t, frame))
        }
        Data::Matrix(m) if m.cols == 2 || m.cols == 3 => {
            let (points, frame) = points_of(&m.data, m.cols)?;
            Ok((
                Triangle {
                    points,
                    ..Triangle::default()
                },
                frame,
            ))
        }
        Data::Matrix(m) => bail!("{name}: a point set has 2 or 3 columns, not {}", m.cols),
        Data::Wire(w) => wire_triangle(w).map_err(|err| anyhow!("{name}: {err}")),
    }
}

fn wire_triangle(w: &WireNetwork) -> Result<(Triangle, Option<Frame>)> {
    let (points, frame) = if w.dim == 2 {
        (
            w.vertices.chunks_exact(2).map(|c| [c[0], c[1]]).collect(),
            None,
        )
    } else if w.vertices.chunks_exact(3).all(|c| c[2] == 0.0) {
        (
            w.vertices.chunks_exact(3).map(|c| [c[0], c[1]]).collect(),
            None,
        )
    } else {
        let f = Frame::of(&w.vertices)?;
        (
            w.vertices.chunks_exact(3).map(|c| f.to_2d(c)).collect(),
            Some(f),
        )
    };
    let segments = w.edges.chunks_exact(2).map(|e| [e[0], e[1]]).collect();
    Ok((
        Triangle {
            points,
            segments,
            ..Triangle::default()
        },
        frame,
    ))
}

/// One value per triangle of `m` (quads give two) from face attribute `name`.
fn face_values(m: &Mesh, name: &str) -> Result<Vec<f64>> {
    let a = m
        .attribute(name)
        .ok_or_else(|| anyhow!("--max-areas: the mesh has no attribute '{name}'"))?;
    if a.domain != Domain::Face || a.width != 1 {
        bail!("--max-areas: '{name}' must be a face attribute of width 1");
    }
    let k = m.vertex_per_face;
    Ok(a.values
        .iter()
        .flat_map(|&v| std::iter::repeat_n(v, if k == 4 { 2 } else { 1 }))
        .collect())
}

fn apply(t: &mut Triangle, a: &TriangulateArgs) -> Result<()> {
    if !a.holes.len().is_multiple_of(2) {
        bail!("--holes takes x y pairs ({} numbers given)", a.holes.len());
    }
    t.holes
        .extend(a.holes.chunks_exact(2).map(|c| [c[0], c[1]]));
    t.min_angle = a.min_angle;
    t.max_area = a.max_area;
    t.auto_hole_detection |= a.auto_hole_detection;
    t.keep_convex_hull = a.keep_convex_hull;
    t.conforming_delaunay = a.conforming_delaunay;
    t.split_boundary = !a.no_split_boundary;
    t.max_num_steiner_points = a.max_steiner;
    t.verbosity = a.verbosity;
    t.voronoi = a.voronoi.is_some();
    t.algorithm = match a.algorithm {
        AlgorithmArg::DivideAndConquer => Algorithm::DivideAndConquer,
        AlgorithmArg::Sweepline => Algorithm::Sweepline,
        AlgorithmArg::Incremental => Algorithm::Incremental,
    };
    Ok(())
}

/// The report fields of a run.
fn fields_of(out: &TriangleOutput, t: &Triangle) -> Map<String, Value> {
    let i = &out.info;
    let mut f = Map::new();
    f.insert("num_vertices".into(), json!(i.num_vertices));
    f.insert("num_faces".into(), json!(i.num_faces));
    f.insert("num_input_points".into(), json!(i.num_input_points));
    f.insert("num_input_segments".into(), json!(i.num_input_segments));
    f.insert(
        "num_duplicated_points".into(),
        json!(i.num_duplicated_points),
    );
    f.insert(
        "num_segment_crossings".into(),
        json!(i.num_segment_crossings),
    );
    f.insert("num_steiner_points".into(), json!(i.num_steiner_points));
    f.insert("num_segment_splits".into(), json!(i.num_segment_splits));
    f.insert("min_angle".into(), json!(i.min_angle));
    f.insert("min_angle_bound".into(), json!(t.min_angle));
    f.insert("max_area_bound".into(), json!(t.max_area));
    f.insert(
        "num_triangles_below_min_angle".into(),
        json!(i.num_triangles_below_min_angle),
    );
    f.insert(
        "num_small_angle_skips".into(),
        json!(i.num_small_angle_skips),
    );
    f.insert("num_unrefinable".into(), json!(i.num_unrefinable));
    f.insert("steiner_cap_reached".into(), json!(i.steiner_cap_reached));
    f.insert(
        "small_input_angles".into(),
        Value::Array(
            i.small_input_angles
                .iter()
                .map(|s| json!({"vertex": s.vertex, "point": s.point, "angle": s.angle}))
                .collect(),
        ),
    );
    f.insert("num_components".into(), json!(i.num_components));
    f.insert("num_holes_removed".into(), json!(i.num_holes_removed));
    f.insert("num_regions_applied".into(), json!(i.num_regions_applied));
    f.insert("refined".into(), json!(i.refined));
    f
}

fn write_voronoi(path: &Path, v: &Voronoi, frame: Option<&Frame>) -> Result<usize> {
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .unwrap_or("")
        .to_ascii_lowercase();
    let pt = |p: [f64; 2]| -> Vec<f64> {
        match frame {
            None => p.to_vec(),
            Some(f) => f.to_3d(p).to_vec(),
        }
    };
    match ext.as_str() {
        "json" => {
            let doc = json!({
                "voronoi_vertices": v.vertices.iter().map(|p| pt(*p)).collect::<Vec<_>>(),
                "voronoi_edges": v.edges,
                "ray_directions": v.ray_directions,
                "sites": v.sites,
            });
            let text = serde_json::to_string(&doc)? + "\n";
            write_atomically(path, |w| Ok(w.write_all(text.as_bytes())?))?;
        }
        "wire" | "obj" => {
            let dim = if frame.is_some() { 3 } else { 2 };
            let wire = WireNetwork {
                dim,
                vertices: v.vertices.iter().flat_map(|p| pt(*p)).collect(),
                edges: v
                    .edges
                    .iter()
                    .filter(|e| e[1] >= 0)
                    .flat_map(|e| [e[0] as u32, e[1] as u32])
                    .collect(),
            };
            let format = pymesh_io::Format::Wire;
            let parts = pymesh_io::write_data(
                &Data::Wire(wire),
                format,
                &pymesh_io::WriteOptions::default(),
            )?;
            let bytes = parts
                .into_iter()
                .next()
                .map(|p| p.bytes)
                .unwrap_or_default();
            write_atomically(path, |w| Ok(w.write_all(&bytes)?))?;
        }
        _ => bail!(
            "--voronoi {}: give a .json, .wire or .obj path",
            path.display()
        ),
    }
    Ok(v.edges.len())
}

/// `pymesh triangulate INPUT -o OUT`.
pub fn run(g: &Global, a: TriangulateArgs) -> Result<Status> {
    run_as(g, a, "triangulate", None)
}

/// `pymesh retriangulate MESH -o OUT --max-area A` (PyMesh's retriangulate.py): the
/// mesh's triangles refined under the area bound, its boundary kept.
pub fn retriangulate(g: &Global, r: RetriangulateArgs) -> Result<Status> {
    let a = TriangulateArgs {
        input: r.input,
        min_angle: r.min_angle,
        max_area: r.max_area,
        max_areas: None,
        holes: Vec::new(),
        auto_hole_detection: false,
        keep_convex_hull: false,
        conforming_delaunay: false,
        no_split_boundary: r.no_split_boundary,
        max_steiner: r.no_steiner_points.then_some(0),
        algorithm: AlgorithmArg::DivideAndConquer,
        verbosity: 0,
        voronoi: None,
        format: r.format,
        out: r.out,
    };
    let sizing = r.boundary_sizing.then_some(r.tolerance);
    run_as(g, a, "retriangulate", sizing)
}

/// `sizing`: the boundary-distance rule with this tolerance (None inside: the default).
fn run_as(
    g: &Global,
    a: TriangulateArgs,
    command: &str,
    sizing: Option<Option<f64>>,
) -> Result<Status> {
    let start = Instant::now();
    let loaded = read_data(&a.input, a.format.input_format.as_deref())?;
    if command == "retriangulate" {
        anyhow::ensure!(
            matches!(&loaded.data, pymesh_io::Data::Mesh(m) if m.num_faces() > 0),
            "{}: retriangulate takes a 2D or planar 3D triangle mesh",
            loaded.path
        );
    }
    let (mut t, frame) = triangle_of(&loaded, a.max_areas.as_deref())?;
    apply(&mut t, &a)?;
    if let Some(tol) = sizing {
        let s = pymesh_triangle::boundary_sizing(&t, tol)
            .map_err(|e| anyhow!("{command}: {}: {e}", loaded.path))?;
        t.sizing = Some(std::sync::Arc::new(s));
    }
    let plan = OutputPlan::new(&a.out, Some(pymesh_io::Format::Ply))?;
    anyhow::ensure!(
        plan.format.kind() == Kind::Mesh,
        "cannot write a triangulation as {}: give a mesh output",
        plan.format
    );
    anyhow::ensure!(
        !(plan.is_stdout()
            && a.out
                .report
                .as_deref()
                .is_some_and(|r| r.as_os_str() == "-")),
        "--report - needs the output to go to a file (-o PATH)"
    );
    if let Some(v) = &a.voronoi {
        let ext = v
            .extension()
            .and_then(|e| e.to_str())
            .unwrap_or("")
            .to_ascii_lowercase();
        anyhow::ensure!(
            matches!(ext.as_str(), "json" | "wire" | "obj"),
            "--voronoi {}: give a .json, .wire or .obj path",
            v.display()
        );
    }
    let read_time = start.elapsed().as_secs_f64();
    let out = t
        .run()
        .map_err(|e| anyhow!("{command}: {}: {e}", loaded.path))?;
    let compute = start.elapsed().as_secs_f64() - read_time;
    let mut mesh =
        pymesh_triangle::to_mesh(&out, frame.as_ref()).map_err(|e| anyhow!("{command}: {e}"))?;
    let dropped = plan.fit(&mut mesh);
    let mut fields = fields_of(&out, &t);
    fields.insert("input_kind".into(), json!(kind_name(loaded.format.kind())));
    fields.insert("dropped".into(), json!(dropped));
    if let Some(s) = &t.sizing {
        let i = s.info(&out);
        fields.insert(
            "sizing".into(),
            json!({"rule": "boundary_distance", "tolerance": i.tolerance,
                   "num_boundary_edges": i.num_boundary_edges, "num_oversized": i.num_oversized}),
        );
    }
    if g.verbose > 0 || t.verbosity > 0 {
        let i = &out.info;
        eprintln!(
            "{command}: {} vertices, {} triangles, {} Steiner points, minimum angle {:.3}°",
            i.num_vertices, i.num_faces, i.num_steiner_points, i.min_angle
        );
    }
    if !g.quiet && out.info.steiner_cap_reached {
        eprintln!("pymesh: warning: the Steiner point budget ran out before refinement finished");
    }
    plan.write(&mesh)?;
    if let (Some(path), Some(v)) = (&a.voronoi, &out.voronoi) {
        let n = write_voronoi(path, v, frame.as_ref())?;
        fields.insert("voronoi".into(), json!({"path": path.display().to_string(), "num_vertices": v.vertices.len(), "num_edges": n}));
    }
    if let Some(path) = &a.out.report {
        if a.out.timings {
            fields.insert(
                "timings".into(),
                json!({"read": read_time, "compute": compute, "total": start.elapsed().as_secs_f64()}),
            );
        }
        let report = envelope(
            command,
            vec![read_entry(&loaded.info, &loaded.path)],
            Some(output_entry(&plan)),
            fields,
        );
        write_report(path, report, a.out.pretty)?;
    }
    Ok(Status::Success)
}
