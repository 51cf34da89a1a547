//! The arrangement commands end to end: booleans (PyMesh's box oracles), the CSG
//! tutorial and the corpus pairs (closed, oriented, no self-intersection, volumes
//! consistent), self-intersections, resolve, self-union, errors, thread-count identity.

use std::path::{Path, PathBuf};

use serde_json::Value;

use crate::common::{corpus, info, ok, pymesh, read, report, s, tmp, volume};

fn cube(dir: &Path, name: &str, lo: [f64; 3], hi: [f64; 3]) -> PathBuf {
    let p = dir.join(name);
    let (lo, hi) = (lo.map(|x| x.to_string()), hi.map(|x| x.to_string()));
    let mut args = vec!["generate", "box", "--box-min"];
    args.extend(lo.iter().map(String::as_str));
    args.push("--box-max");
    args.extend(hi.iter().map(String::as_str));
    args.extend(["-o", s(&p)]);
    ok(&args);
    p
}

/// A boolean output is a valid solid: closed, manifold, oriented, and our exact
/// detector finds no intersecting pair.
fn assert_valid_solid(path: &Path) {
    let i = info(&[s(path), "--extended", "--self-intersection", "--json"]);
    for k in ["closed", "edge_manifold", "vertex_manifold", "oriented"] {
        assert_eq!(i[k], true, "{}: {k}", path.display());
    }
    assert_eq!(i["num_self_intersections"], 0, "{}", path.display());
}

#[test]
fn box_booleans_match_pymesh() {
    let d = tmp();
    let a = cube(d.path(), "a.ply", [0.0; 3], [2.0; 3]);
    let b = cube(d.path(), "b.ply", [1.0; 3], [3.0; 3]);
    for (op, v, f, vol) in [
        ("intersection", 8, 12, 1.0),
        ("union", 20, 36, 15.0),
        ("difference", 14, 24, 7.0),
        ("symmetric-difference", 22, 48, 14.0),
    ] {
        let out = d.path().join(format!("{op}.ply"));
        let r = report(&["boolean", s(&a), s(&b), "--op", op, "-o", s(&out)]);
        assert_eq!(
            (r["num_vertices"].as_u64(), r["num_faces"].as_u64()),
            (Some(v), Some(f)),
            "{op}"
        );
        assert_eq!(r["num_intersecting_pairs"], 18);
        let m = read(&out);
        assert!((volume(&m) - vol).abs() < 1e-12, "{op}");
        // PLY face properties come back with PyMesh's `face_` prefix.
        let src = m.attribute("face_source").unwrap();
        let sf = m.attribute("face_source_face").unwrap();
        for (s, f) in src.values.iter().zip(&sf.values) {
            assert_eq!(*s, if *f < 12.0 { 0.0 } else { 1.0 });
        }
    }
}

#[test]
fn csg_tutorial_and_corpus_pairs_are_valid_solids() {
    let Some(c) = corpus() else { return };
    let d = tmp();
    let leaf = |n: &str| c.join("boolean").join(n).display().to_string();
    let tree = |t: &str| {
        let p = d.path().join(format!("{}.json", t.len()));
        std::fs::write(&p, t).unwrap();
        p
    };
    let lens = format!(
        r#"{{"intersection": [{{"mesh": "{}"}}, {{"mesh": "{}"}}]}}"#,
        leaf("csg_box.stl"),
        leaf("csg_ball.stl")
    );
    let cross = format!(
        r#"{{"union": [{{"mesh": "{}"}}, {{"mesh": "{}"}}, {{"mesh": "{}"}}]}}"#,
        leaf("csg_x.stl"),
        leaf("csg_y.stl"),
        leaf("csg_z.stl")
    );
    let full = format!(r#"{{"difference": [{lens}, {cross}]}}"#);
    let both = format!(r#"{{"intersection": [{lens}, {cross}]}}"#);
    let mut vols = Vec::new();
    for (name, t) in [("full", &full), ("lens", &lens), ("both", &both)] {
        let out = d.path().join(format!("{name}.ply"));
        let r = report(&["csg", s(&tree(t)), "-o", s(&out)]);
        assert!(r["num_faces"].as_u64().unwrap() > 0);
        assert_valid_solid(&out);
        vols.push(volume(&read(&out)));
    }
    // (L − X) = L − (L ∩ X), in volume, to rounding.
    assert!(
        (vols[0] - (vols[1] - vols[2])).abs() < 1e-9 * vols[1],
        "{vols:?}"
    );
    // The corpus pairs: every operation valid, inclusion–exclusion holds.
    for (a, b) in [
        ("ballA.off", "ballB.off"),
        ("Cray_left.obj", "Cray_right.obj"),
    ] {
        let (pa, pb) = (leaf(a), leaf(b));
        let mut v = std::collections::HashMap::new();
        for op in ["union", "intersection", "difference"] {
            let out = d.path().join(format!("{a}-{op}.ply"));
            ok(&["boolean", &pa, &pb, "--op", op, "-o", s(&out)]);
            let m = read(&out);
            if m.num_faces() > 0 {
                assert_valid_solid(&out);
            }
            v.insert(op, volume(&m));
        }
        let (va, vb) = (volume(&read(Path::new(&pa))), volume(&read(Path::new(&pb))));
        let tol = 1e-9 * (va + vb);
        assert!(
            (v["union"] + v["intersection"] - va - vb).abs() < tol,
            "{a}: {v:?}"
        );
        assert!(
            (v["difference"] - (va - v["intersection"])).abs() < tol,
            "{a}: {v:?}"
        );
    }
}

#[test]
fn self_intersections_report_and_matrix() {
    let d = tmp();
    let a = cube(d.path(), "a.ply", [0.0; 3], [2.0; 3]);
    let b = cube(d.path(), "b.ply", [1.0; 3], [3.0; 3]);
    let ab = d.path().join("ab.ply");
    ok(&["merge", s(&a), s(&b), "-o", s(&ab)]);
    let dmat = d.path().join("pairs.dmat");
    let out = pymesh()
        .args(["self-intersections", s(&ab), "--output", s(&dmat)])
        .output()
        .unwrap();
    assert!(out.status.success());
    let r: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(r["self_intersect"], true);
    assert_eq!(r["num_self_intersections"], 18);
    assert_eq!(r["num_coplanar_intersecting_faces"], 0);
    let pairs = r["pairs"].as_array().unwrap();
    assert_eq!(pairs.len(), 18);
    // Every pair has one face of each box, in increasing order.
    for p in pairs {
        let (i, j) = (p[0].as_u64().unwrap(), p[1].as_u64().unwrap());
        assert!(i < 12 && (12..24).contains(&j));
    }
    let none = |_: &str| None;
    let m = pymesh_io::read(
        &std::fs::read(&dmat).unwrap(),
        pymesh_io::Format::Dmat,
        &Default::default(),
        &none,
    )
    .unwrap()
    .0;
    match m {
        pymesh_io::Data::Matrix(m) => assert_eq!((m.rows, m.cols), (18, 2)),
        _ => panic!("a matrix"),
    }
    // One box alone has none; info reports the same keys.
    let i = info(&[s(&a), "--self-intersection", "--json"]);
    assert_eq!(i["self_intersect"], false);
    assert_eq!(i["num_self_intersections"], 0);
    let i = info(&[s(&ab), "--self-intersection", "--json"]);
    assert_eq!(i["num_self_intersections"], 18);
}

#[test]
fn resolve_and_self_union() {
    let d = tmp();
    let a = cube(d.path(), "a.ply", [0.0; 3], [2.0; 3]);
    let b = cube(d.path(), "b.ply", [1.0; 3], [3.0; 3]);
    let ab = d.path().join("ab.ply");
    ok(&["merge", s(&a), s(&b), "-o", s(&ab)]);
    let r_out = d.path().join("r.ply");
    let r = report(&["resolve-self-intersection", s(&ab), "-o", s(&r_out)]);
    assert_eq!(
        (&r["num_vertices"], &r["num_new_vertices"]),
        (&22.into(), &6.into())
    );
    let i = info(&[s(&r_out), "--self-intersection", "--json"]);
    assert_eq!(i["num_self_intersections"], 0);
    // merge's face_sources (which box) came through as the face attribute of the
    // source face; the resolve's own face_sources index the input faces.
    let m = read(&r_out);
    assert!(m.attribute("face_sources").is_some());
    let u_out = d.path().join("u.ply");
    let r = report(&["self-union", s(&ab), "-o", s(&u_out)]);
    assert_eq!(
        (&r["num_vertices"], &r["num_faces"]),
        (&20.into(), &36.into())
    );
    assert_valid_solid(&u_out);
    assert!((volume(&read(&u_out)) - 15.0).abs() < 1e-12);
}

#[test]
fn errors_are_clean() {
    let d = tmp();
    let a = cube(d.path(), "a.ply", [0.0; 3], [1.0; 3]);
    let bad = d.path().join("bad.json");
    for (text, msg) in [
        ("{\"union\": [", "bad.json:1: not JSON"),
        ("{\"onion\": []}", "unknown operation \"onion\""),
        (
            "{\"difference\": [{\"mesh\": \"a.ply\"}]}",
            "exactly two nodes",
        ),
        ("{\"mesh\": 3}", "takes a file path"),
    ] {
        std::fs::write(&bad, text).unwrap();
        let out = pymesh()
            .args(["csg", s(&bad), "-o", "x.ply"])
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2), "{text}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            err.starts_with("pymesh: error: ") && err.contains(msg),
            "{text}: {err}"
        );
    }
    let sq = d.path().join("sq.obj");
    ok(&[
        "generate",
        "box",
        "--box-min",
        "0",
        "0",
        "--box-max",
        "1",
        "1",
        "-o",
        s(&sq),
    ]);
    let out = pymesh()
        .args([
            "boolean",
            s(&sq),
            s(&a),
            "--op",
            "union",
            "-o",
            s(&d.path().join("o.ply")),
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("need a 3D mesh"));
    assert!(!d.path().join("o.ply").exists());
}

#[test]
fn outputs_are_identical_for_any_thread_count() {
    let d = tmp();
    let a = d.path().join("a.ply");
    let b = d.path().join("b.ply");
    ok(&[
        "generate",
        "icosphere",
        "--refinement-order",
        "3",
        "-o",
        s(&a),
    ]);
    ok(&[
        "generate",
        "icosphere",
        "--refinement-order",
        "3",
        "--center",
        "0.3",
        "0.2",
        "0.1",
        "-o",
        s(&b),
    ]);
    let mut outs = Vec::new();
    for j in ["1", "2", "3"] {
        let o = d.path().join(format!("d{j}.ply"));
        ok(&[
            "-j",
            j,
            "boolean",
            s(&a),
            s(&b),
            "--op",
            "difference",
            "-o",
            s(&o),
        ]);
        outs.push(std::fs::read(&o).unwrap());
    }
    assert!(outs.windows(2).all(|w| w[0] == w[1]));
    assert_valid_solid(&d.path().join("d1.ply"));
}
