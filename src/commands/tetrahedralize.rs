//! `pymesh tetrahedralize`: PyMesh's tetrahedralize on a point set (exact Delaunay).

use std::time::Instant;

use anyhow::{Result, anyhow, bail};
use pymesh_core::Mesh;
use pymesh_io::{Data, Kind};
use pymesh_tet::quality::{dihedral_angles, radius_edge_ratio, volume};
use rayon::prelude::*;
use serde_json::{Map, json};

use crate::Status;
use crate::cli::Global;
use crate::cli_tet::TetrahedralizeArgs;
use crate::io_plan::{LoadedData, OutputPlan, kind_name, read_data};
use crate::report::{envelope, output_entry, read_entry, write_report};

/// The points to tetrahedralize (#P × 3).
fn points_of(loaded: &LoadedData, points: bool) -> Result<Vec<[f64; 3]>> {
    let name = &loaded.path;
    let rows = |v: &[f64], dim: usize| -> Result<Vec<[f64; 3]>> {
        match dim {
            3 => Ok(v.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect()),
            _ => bail!("{name}: tetrahedralize needs 3D points, not {dim}D"),
        }
    };
    match &loaded.data {
        Data::Mesh(m) if points || (m.num_faces() == 0 && m.num_voxels() == 0) => {
            rows(&m.vertices, m.dim)
        }
        Data::Mesh(_) | Data::Plc(_) => bail!(
            "{name}: constrained tetrahedralization of a surface or PLC is not supported yet; \
             --points tetrahedralizes its vertices"
        ),
        Data::Matrix(m) => rows(&m.data, m.cols),
        Data::Wire(w) if points => rows(&w.vertices, w.dim),
        Data::Wire(_) => bail!("{name}: a wire network is not a point set (give --points)"),
    }
}

/// Quality statistics over the tets: (min, max dihedral °, min/mean/max radius–edge).
fn quality(points: &[[f64; 3]], tets: &[[u32; 4]]) -> (f64, f64, [f64; 3]) {
    // Fixed chunks and an ordered reduction: the same numbers for any thread count.
    let per: Vec<(f64, f64, f64, f64, f64)> = tets
        .par_chunks(4096)
        .map(|c| {
            let (mut lo, mut hi, mut rmin, mut rmax, mut rsum) =
                (f64::INFINITY, 0.0f64, f64::INFINITY, 0.0f64, 0.0);
            for t in c {
                let p = t.map(|i| points[i as usize]);
                for a in dihedral_angles(p) {
                    lo = lo.min(a);
                    hi = hi.max(a);
                }
                let r = radius_edge_ratio(p);
                rmin = rmin.min(r);
                rmax = rmax.max(r);
                rsum += r;
            }
            (lo, hi, rmin, rmax, rsum)
        })
        .collect();
    let mut out = (f64::INFINITY, 0.0f64, [f64::INFINITY, 0.0, 0.0f64]);
    let mut sum = 0.0;
    for (lo, hi, rmin, rmax, rsum) in per {
        out.0 = out.0.min(lo);
        out.1 = out.1.max(hi);
        out.2[0] = out.2[0].min(rmin);
        out.2[2] = out.2[2].max(rmax);
        sum += rsum;
    }
    out.2[1] = sum / tets.len().max(1) as f64;
    (out.0.to_degrees(), out.1.to_degrees(), out.2)
}

/// `pymesh tetrahedralize INPUT -o OUT`.
pub fn run(g: &Global, a: TetrahedralizeArgs) -> Result<Status> {
    let start = Instant::now();
    let loaded = read_data(&a.input, a.format.input_format.as_deref())?;
    let points = points_of(&loaded, a.points)?;
    let plan = OutputPlan::new(&a.out, Some(pymesh_io::Format::Msh))?;
    anyhow::ensure!(
        plan.format.kind() == Kind::Mesh,
        "cannot write a tetrahedralization as {}: give a mesh output",
        plan.format
    );
    let read_time = start.elapsed().as_secs_f64();
    let t = pymesh_tet::delaunay_tetrahedralize(&points)
        .map_err(|e| anyhow!("tetrahedralize: {}: {e}", loaded.path))?;
    let compute = start.elapsed().as_secs_f64() - read_time;
    let vols: Vec<f64> = t
        .tets
        .iter()
        .map(|q| {
            let [a, b, c, d] = q.map(|i| points[i as usize]);
            volume(a, b, c, d)
        })
        .collect();
    let vol = pymesh_core::geometry::accurate_sum(&vols);
    let hull_terms: Vec<f64> = t
        .hull
        .iter()
        .map(|f| {
            volume(
                [0.0; 3],
                points[f[0] as usize],
                points[f[1] as usize],
                points[f[2] as usize],
            )
        })
        .collect();
    let hull_volume = pymesh_core::geometry::accurate_sum(&hull_terms);
    let (dmin, dmax, rer) = quality(&points, &t.tets);
    let mut mesh = Mesh {
        dim: 3,
        vertices: points.iter().flatten().copied().collect(),
        faces: t.hull.iter().flatten().copied().collect(),
        voxels: t.tets.iter().flatten().copied().collect(),
        ..Mesh::empty(3)
    };
    let dropped = plan.fit(&mut mesh);
    if g.verbose > 0 {
        eprintln!(
            "tetrahedralize: {} points, {} tets, {} hull faces, dihedral angles {dmin:.2}°..{dmax:.2}°",
            points.len(),
            t.tets.len(),
            t.hull.len()
        );
    }
    plan.write(&mesh)?;
    if let Some(path) = &a.out.report {
        let mut f = Map::new();
        f.insert("input_kind".into(), json!(kind_name(loaded.format.kind())));
        f.insert("mode".into(), json!("delaunay"));
        f.insert("num_vertices".into(), json!(points.len()));
        f.insert("num_tets".into(), json!(t.tets.len()));
        f.insert("num_hull_faces".into(), json!(t.hull.len()));
        f.insert("num_duplicated_points".into(), json!(t.duplicates));
        f.insert("volume".into(), json!(vol));
        f.insert("hull_volume".into(), json!(hull_volume));
        f.insert("min_dihedral_angle".into(), json!(dmin));
        f.insert("max_dihedral_angle".into(), json!(dmax));
        f.insert(
            "radius_edge_ratio".into(),
            json!({"min": rer[0], "mean": rer[1], "max": rer[2]}),
        );
        f.insert("dropped".into(), json!(dropped));
        if a.out.timings {
            f.insert(
                "timings".into(),
                json!({"read": read_time, "compute": compute, "total": start.elapsed().as_secs_f64()}),
            );
        }
        let report = envelope(
            "tetrahedralize",
            vec![read_entry(&loaded.info, &loaded.path)],
            Some(output_entry(&plan)),
            f,
        );
        write_report(path, report, a.out.pretty)?;
    }
    Ok(Status::Success)
}
