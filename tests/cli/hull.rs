//! `pymesh hull`: exact convex hulls of meshes and point sets, degenerate inputs, the
//! report, engine aliases, `.wire` output, errors, determinism across thread counts.

use std::path::{Path, PathBuf};

use crate::common::{info, ok, pymesh, read, report, s, tmp};

/// `n × cols` points as an ASCII .dmat (libigl: `cols rows`, then column-major values).
fn dmat(dir: &Path, name: &str, cols: usize, rows: &[Vec<f64>]) -> PathBuf {
    let mut text = format!("{cols} {}\n", rows.len());
    for c in 0..cols {
        for r in rows {
            text.push_str(&format!("{:?}\n", r[c]));
        }
    }
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// Reproducible points in the unit cube (SplitMix64).
fn random_points(n: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut state = seed;
    let mut unit = || {
        state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..n).map(|_| vec![unit(), unit(), unit()]).collect()
}

fn source_vertex(m: &pymesh_core::Mesh) -> Vec<f64> {
    m.attributes
        .iter()
        .find(|(k, _)| k.ends_with("source_vertex"))
        .map(|(_, a)| a.values.clone())
        .expect("source_vertex attribute")
}

#[test]
fn icosphere_hull_is_the_sphere() {
    let d = tmp();
    let ball = d.path().join("ball.ply");
    let out = d.path().join("hull.ply");
    ok(&[
        "generate",
        "icosphere",
        "--refinement-order",
        "2",
        "-o",
        s(&ball),
    ]);
    let r = report(&["hull", s(&ball), "-o", s(&out)]);
    assert_eq!(r["command"], "hull");
    assert_eq!(r["num_vertices"], 162);
    assert_eq!(r["num_faces"], 320);
    assert_eq!(r["dim"], 3);
    assert_eq!(r["degeneracy"], "none");
    assert_eq!(r["notes"], serde_json::json!([]));
    assert_eq!(r["num_input_points"], 162);
    let i = info(&[s(&out), "--extended"]);
    assert_eq!(i["closed"], true);
    assert_eq!(i["oriented"], true);
    assert_eq!(i["euler_characteristic"], 2);
    // Outward: the enclosed volume is positive.
    assert!(i["volume_estimation"].as_f64().unwrap() > 4.0);
}

#[test]
fn grid_box_gives_eight_corners_with_their_sources() {
    let d = tmp();
    let grid = d.path().join("grid.ply");
    let out = d.path().join("hull.ply");
    ok(&["generate", "box", "--num-samples", "3", "-o", s(&grid)]);
    let r = report(&["hull", s(&grid), "-o", s(&out), "--maps"]);
    assert_eq!(
        (r["num_vertices"].as_u64(), r["num_faces"].as_u64()),
        (Some(8), Some(12))
    );
    assert_eq!(r["num_facets"], 6);
    let hull = read(&out);
    let input = read(&grid);
    let src = source_vertex(&hull);
    assert_eq!(
        serde_json::json!(src.iter().map(|&x| x as u64).collect::<Vec<_>>()),
        r["source_vertex"]
    );
    for (k, &i) in src.iter().enumerate() {
        assert_eq!(hull.vertex(k), input.vertex(i as usize));
    }
}

#[test]
fn dmat_points_2d_square_with_boundary_points() {
    let d = tmp();
    let rows: Vec<Vec<f64>> = [
        [0.5, 0.5],
        [0.0, 0.0],
        [1.0, 0.0],
        [0.5, 0.0],
        [1.0, 1.0],
        [0.0, 1.0],
    ]
    .iter()
    .map(|r| r.to_vec())
    .collect();
    let pts = dmat(d.path(), "pts.dmat", 2, &rows);
    let out = d.path().join("hull.ply");
    let r = report(&["hull", s(&pts), "-o", s(&out), "--maps"]);
    assert_eq!(r["dim"], 2);
    assert_eq!(r["source_vertex"], serde_json::json!([1, 2, 4, 5]));
    assert_eq!(r["num_faces"], 2);
    assert_eq!(read(&out).dim, 2);
}

#[test]
fn coplanar_and_collinear_inputs_are_reported() {
    let d = tmp();
    let flat: Vec<Vec<f64>> = random_points(50, 3)
        .into_iter()
        .map(|p| vec![p[0], p[1], 2.0])
        .collect();
    let pts = dmat(d.path(), "flat.dmat", 3, &flat);
    let out = d.path().join("flat.ply");
    let r = report(&["hull", s(&pts), "-o", s(&out)]);
    assert_eq!(r["degeneracy"], "coplanar");
    assert_eq!(r["notes"].as_array().unwrap().len(), 1);
    assert_eq!(
        r["num_faces"].as_u64().unwrap() + 2,
        r["num_vertices"].as_u64().unwrap()
    );
    let line: Vec<Vec<f64>> = (0..7)
        .map(|i| vec![i as f64, 2.0 * i as f64, -(i as f64)])
        .collect();
    let pts = dmat(d.path(), "line.dmat", 3, &line);
    let out = d.path().join("line.ply");
    let r = report(&["hull", s(&pts), "-o", s(&out), "--maps"]);
    assert_eq!(r["degeneracy"], "collinear");
    assert_eq!(r["source_vertex"], serde_json::json!([0, 6]));
    assert_eq!(r["num_faces"], 0);
}

#[test]
fn engines_are_aliases_and_give_the_same_bytes() {
    let d = tmp();
    let pts = dmat(d.path(), "pts.dmat", 3, &random_points(500, 5));
    let mut outputs = Vec::new();
    for engine in ["auto", "qhull", "cgal", "triangle", "tetgen"] {
        let out = d.path().join(format!("{engine}.ply"));
        let r = report(&["hull", s(&pts), "-o", s(&out), "--engine", engine]);
        assert_eq!(r["engine"], engine);
        outputs.push(std::fs::read(&out).unwrap());
    }
    assert!(outputs.windows(2).all(|w| w[0] == w[1]));
    let bad = pymesh()
        .args(["hull", s(&pts), "-o", "x.ply", "--engine", "joggle"])
        .output()
        .unwrap();
    assert_eq!(bad.status.code(), Some(2));
}

#[test]
fn same_bytes_for_any_thread_count() {
    let d = tmp();
    let pts = dmat(d.path(), "pts.dmat", 3, &random_points(30_000, 7));
    let mut outputs = Vec::new();
    for j in ["1", "2", "3"] {
        let out = d.path().join(format!("j{j}.ply"));
        ok(&["-j", j, "hull", s(&pts), "-o", s(&out)]);
        outputs.push(std::fs::read(&out).unwrap());
    }
    assert_eq!(outputs[0], outputs[1]);
    assert_eq!(outputs[0], outputs[2]);
}

#[test]
fn wire_output_holds_the_hull_edges() {
    let d = tmp();
    let ball = d.path().join("ball.ply");
    let out = d.path().join("edges.wire");
    ok(&[
        "generate",
        "icosphere",
        "--refinement-order",
        "1",
        "-o",
        s(&ball),
    ]);
    let r = report(&["hull", s(&ball), "-o", s(&out)]);
    assert_eq!(r["num_edges"], 120);
    let text = std::fs::read_to_string(&out).unwrap();
    assert_eq!(text.lines().filter(|l| l.starts_with("l ")).count(), 120);
}

#[test]
fn bad_inputs_exit_2_with_the_file_named() {
    let d = tmp();
    let wide = dmat(d.path(), "wide.dmat", 4, &[vec![0.0; 4], vec![1.0; 4]]);
    let out = pymesh()
        .args(["hull", s(&wide), "-o", s(&d.path().join("x.ply"))])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.starts_with("pymesh: error: ") && err.contains("wide.dmat") && err.contains("2×4"),
        "{err}"
    );
    let nan = dmat(
        d.path(),
        "nan.dmat",
        3,
        &[vec![0.0; 3], vec![f64::NAN, 0.0, 0.0]],
    );
    let out = pymesh()
        .args(["hull", s(&nan), "-o", s(&d.path().join("y.ply"))])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("nan.dmat") && err.contains("point 1"), "{err}");
    assert!(!d.path().join("y.ply").exists());
    let empty = dmat(d.path(), "empty.dmat", 3, &[]);
    let out = pymesh()
        .args(["hull", s(&empty), "-o", s(&d.path().join("z.ply"))])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let matrix_out = pymesh()
        .args(["hull", s(&wide), "-o", s(&d.path().join("z.dmat"))])
        .output()
        .unwrap();
    assert_eq!(matrix_out.status.code(), Some(2));
}
