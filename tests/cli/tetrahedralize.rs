//! `tetrahedralize`: Delaunay tetrahedralizations of point sets, checked by measurement —
//! every tet positive, volumes add up to the convex hull's, every point used, the empty
//! circumsphere property; lattices (fully cospherical), duplicates, errors.

use std::collections::HashSet;
use std::path::Path;

use crate::common::{corpus, pymesh, read, report, s, tmp};

fn write_cloud(path: &Path, pts: &[[f64; 3]]) {
    let mut t = format!(
        "ply\nformat ascii 1.0\nelement vertex {}\nproperty double x\nproperty double y\nproperty double z\nend_header\n",
        pts.len()
    );
    for p in pts {
        t += &format!("{:?} {:?} {:?}\n", p[0], p[1], p[2]);
    }
    std::fs::write(path, t).unwrap();
}

fn det(p: [[f64; 3]; 4]) -> f64 {
    let u = [p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2]];
    let v = [p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2]];
    let w = [p[3][0] - p[0][0], p[3][1] - p[0][1], p[3][2] - p[0][2]];
    u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0])
        + u[2] * (v[0] * w[1] - v[1] * w[0])
}

/// The tets of `m`, checked positive by the exact orient3d; returns their total volume
/// (the determinants are summed first: on lattices they are small integers, so the sum
/// is exact).
fn checked_volume(m: &pymesh_core::Mesh) -> f64 {
    let p = |i: u32| {
        let c = &m.vertices[3 * i as usize..3 * i as usize + 3];
        [c[0], c[1], c[2]]
    };
    let mut v = 0.0;
    for t in m.voxels.chunks(4) {
        let q = [p(t[0]), p(t[1]), p(t[2]), p(t[3])];
        assert_eq!(
            pymesh_predicates::orient3d(q[0], q[1], q[2], q[3]),
            1,
            "tet {t:?}"
        );
        let d = det(q);
        v += d;
    }
    v / 6.0
}

#[test]
fn lattice_fills_its_cube_exactly() {
    let d = tmp();
    let mut pts = Vec::new();
    for x in 0..5 {
        for y in 0..5 {
            for z in 0..5 {
                pts.push([f64::from(x), f64::from(y), f64::from(z)]);
            }
        }
    }
    let (inp, out) = (d.path().join("grid.ply"), d.path().join("grid.msh"));
    write_cloud(&inp, &pts);
    let r = report(&["tetrahedralize", s(&inp), "-o", s(&out)]);
    assert_eq!(r["volume"], 64.0);
    assert_eq!(r["hull_volume"], 64.0);
    assert_eq!(r["num_vertices"], 125);
    let m = read(&out);
    assert_eq!(checked_volume(&m), 64.0);
    // Every lattice point is a vertex; the hull is the cube's 6 faces, 16 cells × 2 each.
    let used: HashSet<u32> = m.voxels.iter().copied().collect();
    assert_eq!(used.len(), 125);
    assert_eq!(m.num_faces(), 6 * 16 * 2);
    assert_eq!(r["num_hull_faces"], 6 * 16 * 2);
}

#[test]
fn random_cloud_is_delaunay() {
    let d = tmp();
    let mut s0 = 5u64;
    let mut r = || {
        s0 = s0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (s0 >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut pts: Vec<[f64; 3]> = (0..300).map(|_| [r(), r(), r()]).collect();
    pts.push(pts[7]);
    let (inp, out) = (d.path().join("c.ply"), d.path().join("c.mesh"));
    write_cloud(&inp, &pts);
    let rep = report(&["tetrahedralize", s(&inp), "-o", s(&out)]);
    assert_eq!(rep["num_duplicated_points"], 1);
    let m = read(&out);
    let v = checked_volume(&m);
    let hv = rep["hull_volume"].as_f64().unwrap();
    assert!((v - hv).abs() <= 1e-12 * hv, "{v} vs {hv}");
    // Empty circumspheres (a float check with a margin; the points are random).
    let p = |i: u32| {
        let c = &m.vertices[3 * i as usize..3 * i as usize + 3];
        [c[0], c[1], c[2]]
    };
    for t in m.voxels.chunks(4) {
        let q = [p(t[0]), p(t[1]), p(t[2]), p(t[3])];
        // Circumcentre by Cramer's rule relative to q[0].
        let e: Vec<[f64; 3]> = (1..4)
            .map(|k| [0, 1, 2].map(|j| q[k][j] - q[0][j]))
            .collect();
        let l: Vec<f64> = e
            .iter()
            .map(|x| x[0] * x[0] + x[1] * x[1] + x[2] * x[2])
            .collect();
        let d3 = |a: [f64; 3], b: [f64; 3], c: [f64; 3]| {
            a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
                + a[2] * (b[0] * c[1] - b[1] * c[0])
        };
        let dd = 2.0 * d3(e[0], e[1], e[2]);
        let mut c = [0.0; 3];
        for (j, cj) in c.iter_mut().enumerate() {
            let mut m3 = [e[0], e[1], e[2]];
            for k in 0..3 {
                m3[k][j] = l[k];
            }
            *cj = d3(m3[0], m3[1], m3[2]) / dd;
        }
        let r2 = c.iter().map(|x| x * x).sum::<f64>();
        for (i, pt) in pts.iter().enumerate() {
            let w = [0, 1, 2].map(|j| pt[j] - q[0][j] - c[j]);
            let d2 = w.iter().map(|x| x * x).sum::<f64>();
            if !t.contains(&(i as u32)) && i != 300 {
                assert!(
                    d2 > r2 * (1.0 - 1e-9),
                    "point {i} inside the sphere of {t:?}"
                );
            }
        }
    }
}

#[test]
fn corpus_vertices_with_points() {
    let Some(c) = corpus() else { return };
    let d = tmp();
    let out = d.path().join("f.mesh");
    let inp = c.join("surface_clean/fandisk.off");
    let r = report(&["tetrahedralize", s(&inp), "--points", "-o", s(&out)]);
    let m = read(&out);
    let v = checked_volume(&m);
    let hv = r["hull_volume"].as_f64().unwrap();
    assert!((v - hv).abs() <= 1e-9 * hv, "{v} vs {hv}");
    assert_eq!(r["num_vertices"], 7229);
}

#[test]
fn errors_are_clear() {
    let d = tmp();
    let flat = d.path().join("flat.ply");
    write_cloud(
        &flat,
        &[[0.0; 3], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 1.0, 0.0]],
    );
    let out = d.path().join("o.msh");
    let a = pymesh()
        .args(["tetrahedralize", s(&flat), "-o", s(&out)])
        .assert()
        .code(2);
    let err = String::from_utf8_lossy(&a.get_output().stderr).to_string();
    assert!(err.contains("one plane"), "{err}");
    assert!(!out.exists());
    let surf = d.path().join("tri.obj");
    std::fs::write(
        &surf,
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n",
    )
    .unwrap();
    let a = pymesh()
        .args(["tetrahedralize", s(&surf), "-o", s(&out)])
        .assert()
        .code(2);
    let err = String::from_utf8_lossy(&a.get_output().stderr).to_string();
    assert!(err.contains("--points"), "{err}");
}
