//! `info --quality`: the element quality statistics on elements whose measures are
//! known in closed form (the regular tet, the equilateral triangle), and their shape.

use serde_json::Value;

use crate::common::{info, ok, pymesh, s, tmp};

fn close(v: &Value, want: f64) {
    let x = v.as_f64().unwrap_or_else(|| panic!("{v} is not a number"));
    assert!((x - want).abs() < 1e-12, "{x} vs {want}");
}

/// Every statistic of a single element equals its value.
fn all_equal(q: &Value, name: &str, want: f64) {
    let m = &q[name];
    for k in ["min", "max", "mean", "p5", "p50", "p95"] {
        close(&m[k], want);
    }
    assert_eq!(m["count"], 1, "{name}");
    assert_eq!(m["undefined"], 0, "{name}");
}

#[test]
fn regular_tet() {
    let d = tmp();
    let p = d.path().join("tet.ply");
    ok(&[
        "generate",
        "tetrahedron",
        "--edge-length",
        "2",
        "--center",
        "1",
        "2",
        "3",
        "-o",
        s(&p),
    ]);
    let j = info(&[s(&p), "--quality"]);
    let q = &j["quality"];
    assert_eq!(q["element"], "voxel");
    assert_eq!(q["num_elements"], 1);
    all_equal(q, "voxel_radius_ratio", 1.0);
    all_equal(q, "voxel_amips", 3.0);
    all_equal(q, "voxel_symmetric_dirichlet", 6.0);
    all_equal(q, "voxel_edge_ratio", 1.0);
    // The regular tet's circumradius / edge is sqrt(6)/4.
    all_equal(q, "voxel_radius_edge_ratio", 6f64.sqrt() / 4.0);
    let dihedral = (1.0f64 / 3.0).acos();
    all_equal(q, "voxel_min_dihedral_angle", dihedral);
    all_equal(q, "voxel_max_dihedral_angle", dihedral);
    // Only the voxel measures (no face_ keys) when the mesh has voxels.
    assert!(
        q.as_object()
            .unwrap()
            .keys()
            .all(|k| !k.starts_with("face_"))
    );
}

#[test]
fn equilateral_triangle() {
    let d = tmp();
    let p = d.path().join("tri.obj");
    std::fs::write(
        &p,
        "v 0 0 0\nv 1 0 0\nv 0.5 0.8660254037844386 0\nf 1 2 3\n",
    )
    .unwrap();
    let j = info(&[s(&p), "--quality"]);
    let q = &j["quality"];
    assert_eq!(q["element"], "face");
    assert_eq!(q["num_elements"], 1);
    all_equal(q, "face_aspect_ratio", 1.0);
    all_equal(q, "face_radius_ratio", 1.0);
    all_equal(q, "face_edge_ratio", 1.0);
    all_equal(q, "face_amips", 2.0);
    all_equal(q, "face_symmetric_dirichlet", 4.0);
    all_equal(q, "face_min_angle", std::f64::consts::FRAC_PI_3);
    all_equal(q, "face_max_angle", std::f64::consts::FRAC_PI_3);
    all_equal(q, "face_radius_edge_ratio", 1.0 / 3f64.sqrt());
}

#[test]
fn statistics_follow_numpy_and_count_undefined() {
    // Faces: a right isosceles triangle, an equilateral one, a flat one (collinear).
    let d = tmp();
    let p = d.path().join("mix.obj");
    std::fs::write(
        &p,
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 3 0 0\nv 4 0 0\nv 3.5 0.8660254037844386 0\n\
         v 5 0 0\nv 6 0 0\nv 7 0 0\nf 1 2 3\nf 4 5 6\nf 7 8 9\n",
    )
    .unwrap();
    let j = info(&[s(&p), "--quality"]);
    let q = &j["quality"];
    let max_angle = &q["face_max_angle"];
    // pi/2, pi/3 and pi (the flat triangle's largest angle): all finite.
    assert_eq!(max_angle["count"], 3);
    close(&max_angle["max"], std::f64::consts::PI);
    close(&max_angle["p50"], std::f64::consts::FRAC_PI_2);
    // numpy.percentile([pi/3, pi/2, pi], 5) = pi/3 + 0.1 (pi/2 - pi/3).
    let p5 = std::f64::consts::FRAC_PI_3
        + 0.1 * (std::f64::consts::FRAC_PI_2 - std::f64::consts::FRAC_PI_3);
    close(&max_angle["p5"], p5);
    // The flat triangle's aspect ratio diverges: undefined, left out of the statistics.
    let ar = &q["face_aspect_ratio"];
    assert_eq!(ar["undefined"], 1);
    assert_eq!(ar["count"], 2);
}

#[test]
fn quads_have_no_triangle_measures() {
    let d = tmp();
    let p = d.path().join("q.obj");
    ok(&[
        "generate",
        "box",
        "--box-min",
        "0",
        "0",
        "--box-max",
        "1",
        "1",
        "--num-samples",
        "2",
        "--using-simplex",
        "false",
        "-o",
        s(&p),
    ]);
    let j = info(&[s(&p), "--quality"]);
    let q = &j["quality"];
    assert_eq!(q["num_elements"], 4);
    close(&q["face_edge_ratio"]["max"], 1.0);
    assert!(q["face_radius_ratio"].is_null(), "{q}");
}

#[test]
fn quality_needs_a_mesh() {
    let d = tmp();
    let p = d.path().join("m.dmat");
    std::fs::write(&p, "1 1\n0.5\n").unwrap();
    let out = pymesh()
        .args(["info", s(&p), "--quality"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--quality needs a mesh"));
}
