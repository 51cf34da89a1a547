//! `pymesh attribute`: values that must hold (closed-form areas, PyMesh's curvature
//! oracle, conversions), imports, errors, and bitwise round trips of saved attributes.

use std::f64::consts::PI;
use std::path::Path;

use pymesh_core::{Domain, Matrix, Mesh};
use serde_json::Value;

use crate::common::{ok, pymesh, read, report, s, tmp};

/// Runs a command that must fail with exit 2; returns its one-line stderr.
fn fails(args: &[&str]) -> String {
    let out = pymesh().args(args).output().unwrap();
    assert_eq!(
        out.status.code(),
        Some(2),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.starts_with("pymesh: error: "), "{err}");
    err
}

fn attr<'m>(m: &'m Mesh, name: &str) -> &'m pymesh_core::Attribute {
    m.attribute(name)
        .unwrap_or_else(|| panic!("no attribute {name} in {:?}", m.attributes.keys()))
}

fn box_mesh(dir: &Path) -> std::path::PathBuf {
    let p = dir.join("box.ply");
    ok(&["generate", "box", "--num-samples", "2", "-o", s(&p)]);
    p
}

#[test]
fn face_area_of_a_box_sums_to_6() {
    let d = tmp();
    let b = box_mesh(d.path());
    let o = d.path().join("o.ply");
    let r = report(&["attribute", s(&b), "-o", s(&o), "--add", "face_area"]);
    let m = read(&o);
    let a = attr(&m, "face_area");
    assert_eq!((a.domain, a.width, a.values.len()), (Domain::Face, 1, 48));
    let total: f64 = a.values.iter().sum();
    assert!((total - 6.0).abs() < 1e-12, "{total}");
    let e = &r["attributes"]["face_area"];
    assert_eq!(e["domain"], "face");
    assert_eq!(e["width"], 1);
    assert_eq!(e["undefined"], 0);
    assert_eq!(e["operation"], "add");
    assert!((e["mean"].as_f64().unwrap() * 48.0 - 6.0).abs() < 1e-12);
    assert_eq!(e["min"], 0.125);
    assert_eq!(e["max"], 0.125);
    assert_eq!(r["command"], "attribute");
    assert_eq!(r["schema_version"], 1);
    // The box's own attribute passes through and is listed too.
    assert_eq!(r["attributes"]["voxel_cell_index"]["operation"], "input");
}

#[test]
fn gaussian_curvature_times_voronoi_area_at_cube_corners() {
    let d = tmp();
    let cube = d.path().join("cube.ply");
    ok(&["generate", "box", "-o", s(&cube)]);
    let o = d.path().join("o.ply");
    ok(&[
        "attribute",
        s(&cube),
        "-o",
        s(&o),
        "--add",
        "vertex_gaussian_curvature,vertex_voronoi_area",
    ]);
    let m = read(&o);
    let k = &attr(&m, "vertex_gaussian_curvature").values;
    let a = &attr(&m, "vertex_voronoi_area").values;
    assert_eq!(k.len(), 8);
    for (k, a) in k.iter().zip(a) {
        assert!((k * a - PI / 2.0).abs() < 1e-12, "{k} x {a}");
    }
}

#[test]
fn converting_a_linear_field_to_faces_gives_it_at_the_centroids() {
    let d = tmp();
    let ball = d.path().join("ball.ply");
    ok(&[
        "generate",
        "icosphere",
        "--refinement-order",
        "2",
        "--center",
        "0.3",
        "-0.2",
        "0.1",
        "-o",
        s(&ball),
    ]);
    let o = d.path().join("o.ply");
    let r = report(&[
        "attribute",
        s(&ball),
        "-o",
        s(&o),
        "--formula",
        "2*x + 3*y - z + 1",
        "--name",
        "lin",
        "--domain",
        "vertex",
        "--convert",
        "lin",
        "--to",
        "face",
    ]);
    assert_eq!(r["attributes"]["face_lin"]["operation"], "convert");
    assert_eq!(r["attributes"]["lin"]["operation"], "formula");
    let m = read(&o);
    let f = &attr(&m, "face_lin").values;
    assert_eq!(f.len(), m.num_faces());
    for (i, face) in m.faces.chunks(3).enumerate() {
        let c = |k: usize| face.iter().map(|&v| m.point3(v as usize)[k]).sum::<f64>() / 3.0;
        let want = 2.0 * c(0) + 3.0 * c(1) - c(2) + 1.0;
        assert!((f[i] - want).abs() < 1e-13, "face {i}: {} vs {want}", f[i]);
    }
    // --as names the result; the domain prefix rule otherwise (vertex_x -> face_x).
    let o2 = d.path().join("o2.ply");
    ok(&[
        "attribute",
        s(&ball),
        "-o",
        s(&o2),
        "--convert",
        "vertex_normal",
        "--to",
        "face",
    ]);
    assert_eq!(attr(&read(&o2), "face_normal").width, 3);
    ok(&[
        "attribute",
        s(&ball),
        "-o",
        s(&o2),
        "--convert",
        "face_area",
        "--to",
        "vertex",
        "--as",
        "vertex_a",
    ]);
    assert_eq!(attr(&read(&o2), "vertex_a").domain, Domain::Vertex);
}

#[test]
fn operations_run_in_the_documented_order() {
    // formula (3) sees the added attribute (2); convert (4) the formula; rename (5)
    // the converted one; remove (6) the renamed source.
    let d = tmp();
    let b = box_mesh(d.path());
    let o = d.path().join("o.ply");
    let r = report(&[
        "attribute",
        s(&b),
        "-o",
        s(&o),
        "--remove",
        "twice",
        "--rename",
        "face_twice=face_t",
        "--convert",
        "twice",
        "--to",
        "face",
        "--formula",
        "2 * vertex_valance",
        "--name",
        "twice",
        "--domain",
        "vertex",
        "--add",
        "vertex_valance",
    ]);
    let m = read(&o);
    assert!(m.attribute("twice").is_none());
    assert!(m.attribute("face_twice").is_none());
    let t = attr(&m, "face_t");
    assert_eq!(t.domain, Domain::Face);
    assert_eq!(r["removed"], serde_json::json!(["twice"]));
    assert_eq!(r["renamed"], serde_json::json!([["face_twice", "face_t"]]));
    assert_eq!(r["attributes"]["face_t"]["operation"], "convert");
}

#[test]
fn all_skips_what_is_not_defined_and_says_why() {
    let d = tmp();
    let ball = d.path().join("ball.ply");
    ok(&["generate", "icosphere", "-o", s(&ball)]);
    let o = d.path().join("o.ply");
    let out = pymesh()
        .args(["attribute", s(&ball), "-o", s(&o), "--all", "--report", "-"])
        .output()
        .unwrap();
    assert!(out.status.success());
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.contains("pymesh: note: --all skipped"), "{err}");
    let r: Value = serde_json::from_slice(&out.stdout).unwrap();
    let skipped = r["skipped"].as_array().unwrap();
    assert!(
        skipped
            .iter()
            .any(|x| x["name"] == "voxel_volume" && x["why"].as_str().unwrap().contains("voxel"))
    );
    let attrs = r["attributes"].as_object().unwrap();
    for name in [
        "vertex_normal",
        "vertex_mean_curvature",
        "face_area",
        "edge_length",
    ] {
        assert!(attrs.contains_key(name), "{name}");
    }
    let total = attrs.len() + skipped.len();
    assert_eq!(total, pymesh_algo::attributes::attribute_names().len());
    // On the icosphere every vertex area is positive: nothing undefined.
    assert_eq!(r["attributes"]["vertex_gaussian_curvature"]["undefined"], 0);
}

#[test]
fn undefined_values_are_counted() {
    // A triangle with collinear points: its circumradius is infinite.
    let d = tmp();
    let p = d.path().join("flat.obj");
    std::fs::write(&p, "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 4\n").unwrap();
    let o = d.path().join("o.ply");
    let r = report(&[
        "attribute",
        s(&p),
        "-o",
        s(&o),
        "--add",
        "face_circumradius",
    ]);
    let e = &r["attributes"]["face_circumradius"];
    assert_eq!(e["undefined"], 1);
    // min/max/mean are over the finite values only.
    assert_eq!(e["min"], e["max"]);
}

#[test]
fn import_dmat_round_trip() {
    let d = tmp();
    let b = box_mesh(d.path());
    let n = read(&b).num_vertices();
    // Awkward values: all 53 bits, negative zero, tiny and huge.
    let data: Vec<f64> = (0..n * 2)
        .map(|i| match i % 4 {
            0 => (i as f64 + 0.1) / 7.0,
            1 => -0.0,
            2 => 1e-300 * i as f64,
            _ => -1.7e300,
        })
        .collect();
    for ascii in [false, true] {
        let m = pymesh_io::Data::Matrix(Matrix {
            rows: n,
            cols: 2,
            data: data.clone(),
        });
        let opts = pymesh_io::WriteOptions {
            ascii,
            ..Default::default()
        };
        let parts = pymesh_io::write_data(&m, pymesh_io::Format::Dmat, &opts).unwrap();
        let dm = d.path().join("w.dmat");
        std::fs::write(&dm, &parts[0].bytes).unwrap();
        let o = d.path().join("o.ply");
        let r = report(&[
            "attribute",
            s(&b),
            "-o",
            s(&o),
            "--import",
            s(&dm),
            "--name",
            "vertex_w",
            "--domain",
            "vertex",
        ]);
        assert_eq!(r["attributes"]["vertex_w"]["width"], 2);
        assert_eq!(r["attributes"]["vertex_w"]["operation"], "import");
        let back = read(&o);
        let got = &attr(&back, "vertex_w").values;
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(got), bits(&data), "ascii={ascii}");
    }
}

#[test]
fn import_csv_and_its_errors() {
    let d = tmp();
    let b = box_mesh(d.path());
    let nf = read(&b).num_faces();
    let csv = d.path().join("w.csv");
    let mut text = String::from("# weight per face\n");
    for i in 0..nf {
        text.push_str(&format!("{i}, {}\n", i as f64 / 4.0));
    }
    std::fs::write(&csv, &text).unwrap();
    let o = d.path().join("o.ply");
    ok(&[
        "attribute",
        s(&b),
        "-o",
        s(&o),
        "--import",
        s(&csv),
        "--name",
        "face_w",
        "--domain",
        "face",
    ]);
    let back = read(&o);
    let w = attr(&back, "face_w");
    assert_eq!((w.domain, w.width), (Domain::Face, 2));
    assert_eq!(w.values[2 * 5 + 1], 1.25);
    let txt = d.path().join("w.txt");
    std::fs::write(&txt, "1 2\n3 x\n").unwrap();
    let err = fails(&[
        "attribute",
        s(&b),
        "-o",
        s(&o),
        "--import",
        s(&txt),
        "--name",
        "w",
        "--domain",
        "face",
    ]);
    assert!(
        err.contains(&format!("{}:2: 'x' is not a number", s(&txt))),
        "{err}"
    );
    std::fs::write(&txt, "1 2\n3\n").unwrap();
    let err = fails(&[
        "attribute",
        s(&b),
        "-o",
        s(&o),
        "--import",
        s(&txt),
        "--name",
        "w",
        "--domain",
        "face",
    ]);
    assert!(
        err.contains(":2: 1 values, but the first row has 2"),
        "{err}"
    );
    // Wrong row count for the domain.
    let err = fails(&[
        "attribute",
        s(&b),
        "-o",
        s(&o),
        "--import",
        s(&csv),
        "--name",
        "w",
        "--domain",
        "vertex",
    ]);
    assert!(
        err.contains(&format!("{nf} rows, but the mesh has 27 vertices")),
        "{err}"
    );
}

#[test]
fn errors_exit_2_with_reasons() {
    let d = tmp();
    let b = box_mesh(d.path());
    let o = d.path().join("o.ply");
    let err = fails(&["attribute", s(&b), "-o", s(&o), "--add", "face_aera"]);
    assert!(err.contains("did you mean 'face_area'?"), "{err}");
    assert_eq!(err.lines().count(), 1);
    let ball = d.path().join("ball.ply");
    ok(&["generate", "icosphere", "-o", s(&ball)]);
    let err = fails(&["attribute", s(&ball), "-o", s(&o), "--add", "voxel_volume"]);
    assert!(
        err.contains("'voxel_volume' is not defined on this mesh"),
        "{err}"
    );
    let err = fails(&[
        "attribute",
        s(&b),
        "-o",
        s(&o),
        "--formula",
        "x * (2 +",
        "--name",
        "f",
        "--domain",
        "vertex",
    ]);
    assert!(err.contains("--formula 'x * (2 +': column 9:"), "{err}");
    let err = fails(&[
        "attribute",
        s(&b),
        "-o",
        s(&o),
        "--formula",
        "x + frob",
        "--name",
        "f",
        "--domain",
        "vertex",
    ]);
    assert!(err.contains("column 5"), "{err}");
    let err = fails(&[
        "attribute",
        s(&b),
        "-o",
        s(&o),
        "--remove",
        "voxel_cell_indx",
    ]);
    assert!(err.contains("did you mean 'voxel_cell_index'?"), "{err}");
    let err = fails(&[
        "attribute",
        s(&b),
        "-o",
        s(&o),
        "--convert",
        "face_area",
        "--to",
        "face",
    ]);
    assert!(err.contains("already a face attribute"), "{err}");
    fails(&["attribute", s(&b), "-o", s(&o)]); // nothing to do
    fails(&["attribute", s(&b), "--add", "face_area"]); // no -o
    fails(&["attribute", "--list", s(&b)]);
    fails(&["attribute", s(&b), "-o", s(&o), "--name", "x"]);
    // Report and mesh cannot both go to stdout; nothing is written.
    let out = pymesh()
        .args([
            "attribute",
            s(&b),
            "-o",
            "-",
            "-f",
            "ply",
            "--add",
            "face_area",
            "--report",
            "-",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(out.stdout.is_empty());
    assert!(!o.exists(), "failed commands write nothing");
}

#[test]
fn list_names_every_attribute() {
    let out = pymesh().args(["attribute", "--list"]).output().unwrap();
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let names = pymesh_algo::attributes::attribute_names();
    assert_eq!(text.lines().count(), names.len());
    let line = text.lines().find(|l| l.starts_with("face_area ")).unwrap();
    assert!(line.contains(" face ") && line.contains("area"), "{line}");
    let out = pymesh()
        .args(["attribute", "--list", "--json"])
        .output()
        .unwrap();
    let j: Value = serde_json::from_slice(&out.stdout).unwrap();
    let a = j.as_array().unwrap();
    assert_eq!(a.len(), names.len());
    assert_eq!(a[0]["name"], "vertex_index");
    assert_eq!(a[0]["domain"], "vertex");
    assert!(a.iter().all(|x| !x["meaning"].as_str().unwrap().is_empty()));
}

/// Writes `src` with the attributes into each format, reads each back with the
/// library and compares every attribute bitwise with the first (binary PLY) copy,
/// itself compared with the library's computation.
#[test]
fn saved_attributes_round_trip_bitwise() {
    let d = tmp();
    let ball = d.path().join("ball.ply");
    ok(&[
        "generate",
        "icosphere",
        "--refinement-order",
        "2",
        "--center",
        "0.1",
        "0.2",
        "0.3",
        "-o",
        s(&ball),
    ]);
    let grid = d.path().join("grid.ply");
    ok(&["generate", "box", "--num-samples", "2", "-o", s(&grid)]);
    let cases: [(&Path, &str); 2] = [
        (
            &ball,
            "vertex_normal,vertex_mean_curvature,face_area,face_normal",
        ),
        (
            &grid,
            "vertex_index,voxel_volume,voxel_centroid,voxel_circumradius",
        ),
    ];
    for (src, names) in cases {
        let mesh = read(src);
        let outs = [
            ("a.ply", vec![]),
            ("b.ply", vec!["--ascii"]),
            ("c.msh", vec![]),
            ("d.msh", vec!["--ascii"]),
        ];
        for (file, flags) in &outs {
            let o = d.path().join(file);
            let mut args = vec!["attribute", s(src), "-o", s(&o), "--add", names];
            args.extend(flags.iter().copied());
            let out = pymesh().args(&args).output().unwrap();
            assert!(out.status.success());
            // Nothing of these is dropped by PLY or MSH.
            assert!(
                out.stderr.is_empty(),
                "{file}: {}",
                String::from_utf8_lossy(&out.stderr)
            );
            let back = read(&o);
            for name in names.split(',') {
                let want = pymesh_algo::attributes::compute_attribute(&mesh, name)
                    .unwrap()
                    .attribute;
                let got = attr(&back, name);
                assert_eq!(
                    (got.domain, got.width),
                    (want.domain, want.width),
                    "{file} {name}"
                );
                let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                assert!(
                    bits(&got.values) == bits(&want.values),
                    "{file} {flags:?}: {name} differs"
                );
            }
        }
    }
}

#[test]
fn formats_without_attributes_drop_them_with_a_warning() {
    let d = tmp();
    let b = box_mesh(d.path());
    let o = d.path().join("o.obj");
    let out = pymesh()
        .args([
            "attribute",
            s(&b),
            "-o",
            s(&o),
            "--add",
            "vertex_normal",
            "--report",
            "-",
        ])
        .output()
        .unwrap();
    assert!(out.status.success());
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.contains("pymesh: warning: OBJ cannot hold"), "{err}");
    assert!(err.contains("attribute vertex_normal"), "{err}");
    let r: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(r["attributes"].as_object().unwrap().is_empty());
    assert!(
        r["dropped"]
            .as_array()
            .unwrap()
            .contains(&Value::from("attribute vertex_normal"))
    );
}

#[test]
fn ply_names_properties_by_element() {
    // PLY stores attribute `w` of the vertices as vertex property `w`, which reads
    // back as `vertex_w`: the command says so.
    let d = tmp();
    let b = box_mesh(d.path());
    let o = d.path().join("o.ply");
    let out = pymesh()
        .args([
            "attribute",
            s(&b),
            "-o",
            s(&o),
            "--formula",
            "x",
            "--name",
            "w",
            "--domain",
            "vertex",
        ])
        .output()
        .unwrap();
    assert!(out.status.success());
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.contains("reads back as 'vertex_w'"), "{err}");
    assert!(read(&o).attribute("vertex_w").is_some());
    // MSH keeps the name as it is.
    let o = d.path().join("o.msh");
    ok(&[
        "attribute",
        s(&b),
        "-o",
        s(&o),
        "--formula",
        "x",
        "--name",
        "w",
        "--domain",
        "vertex",
    ]);
    assert!(read(&o).attribute("w").is_some());
}

#[test]
fn timings_only_when_asked() {
    let d = tmp();
    let b = box_mesh(d.path());
    let o = d.path().join("o.ply");
    let r = report(&["attribute", s(&b), "-o", s(&o), "--add", "face_area"]);
    assert!(r.get("timings").is_none());
    let r = report(&[
        "attribute",
        s(&b),
        "-o",
        s(&o),
        "--add",
        "face_area",
        "--timings",
    ]);
    for k in ["read", "compute", "write", "total"] {
        assert!(r["timings"][k].as_f64().unwrap() >= 0.0, "{k}");
    }
}

#[test]
fn same_output_for_any_thread_count() {
    let d = tmp();
    let ball = d.path().join("ball.ply");
    ok(&[
        "generate",
        "icosphere",
        "--refinement-order",
        "3",
        "-o",
        s(&ball),
    ]);
    let mut outs = Vec::new();
    for j in ["1", "2", "3"] {
        let o = d.path().join(format!("o{j}.ply"));
        ok(&["-j", j, "attribute", s(&ball), "-o", s(&o), "--all", "-q"]);
        outs.push(std::fs::read(&o).unwrap());
    }
    assert!(outs.windows(2).all(|w| w[0] == w[1]));
}
