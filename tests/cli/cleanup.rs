//! The cleanup commands end to end: outputs read back with the library, reports
//! parsed, PyMesh's oracles on small meshes, errors.

use std::path::{Path, PathBuf};

use pymesh_core::Mesh;
use serde_json::Value;

use crate::common::{ok, pymesh, read, s, tmp};

fn write(dir: &Path, name: &str, mesh: &Mesh) -> PathBuf {
    let p = dir.join(name);
    let mut bytes = Vec::new();
    pymesh_io::write_mesh(
        &mut bytes,
        mesh,
        pymesh_io::Format::Ply,
        &Default::default(),
    )
    .unwrap();
    std::fs::write(&p, bytes).unwrap();
    p
}

/// Runs `pymesh ARGS --report -` (which must succeed) and parses the report.
fn report(args: &[&str]) -> Value {
    let out = pymesh()
        .args(args)
        .args(["--report", "-"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("report is JSON")
}

fn soup() -> Mesh {
    // Two triangles sharing an edge, stored as a soup: 6 vertices, 2 coincide pairs.
    Mesh::from_faces(
        3,
        vec![
            0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, //
            1.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0, 0.0, //
            9.0, 9.0, 9.0,
        ],
        vec![0, 1, 2, 3, 4, 5],
        3,
    )
    .unwrap()
}

#[test]
fn isolated_and_duplicated_vertices() {
    let d = tmp();
    let input = write(d.path(), "soup.ply", &soup());
    let o = d.path().join("a.ply");
    let r = report(&["remove-isolated-vertices", s(&input), "-o", s(&o), "--maps"]);
    assert_eq!(r["num_vertex_removed"], 1);
    assert_eq!(r["ori_vertex_index"], serde_json::json!([0, 1, 2, 3, 4, 5]));
    assert_eq!(read(&o).num_vertices(), 6);

    let w = d.path().join("w.ply");
    let r = report(&[
        "remove-duplicated-vertices",
        s(&o),
        "-o",
        s(&w),
        "--tol",
        "0",
        "--maps",
    ]);
    assert_eq!(r["num_vertex_merged"], 2);
    assert_eq!(r["index_map"], serde_json::json!([0, 1, 2, 1, 3, 2]));
    let m = read(&w);
    assert_eq!(m.faces, vec![0, 1, 2, 1, 3, 2]);
    assert_eq!(r["num_vertices"], 4);
    // Without --maps the report holds counts only.
    let r = report(&["remove-duplicated-vertices", s(&o), "-o", s(&w)]);
    assert!(r.get("index_map").is_none());

    // --importance must name a vertex scalar.
    let out = pymesh()
        .args([
            "remove-duplicated-vertices",
            s(&o),
            "-o",
            s(&w),
            "--importance",
            "nope",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("no attribute 'nope'"));
}

#[test]
fn duplicated_faces_fin_rule() {
    let d = tmp();
    let fin = Mesh::from_faces(
        3,
        vec![0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0],
        vec![0, 1, 2, 2, 1, 0, 1, 2, 0],
        3,
    )
    .unwrap();
    let input = write(d.path(), "fin.ply", &fin);
    let o = d.path().join("o.ply");
    let r = report(&["remove-duplicated-faces", s(&input), "-o", s(&o), "--maps"]);
    assert_eq!(r["num_face_removed"], 2);
    assert_eq!(r["ori_face_index"], serde_json::json!([0]));
    let r = report(&[
        "remove-duplicated-faces",
        s(&input),
        "-o",
        s(&o),
        "--fins-only",
    ]);
    assert_eq!(r["num_faces"], 1);
}

#[test]
fn merge_then_separate_round_trips() {
    let d = tmp();
    // OBJ keeps the surfaces only (a generated box also has tets).
    let a = d.path().join("a.obj");
    let b = d.path().join("b.obj");
    ok(&["generate", "box", "-o", s(&a)]);
    ok(&[
        "generate",
        "icosphere",
        "--refinement-order",
        "1",
        "-o",
        s(&b),
    ]);
    let both = d.path().join("both.ply");
    let r = report(&["merge", s(&a), s(&b), "-o", s(&both)]);
    let (ma, mb) = (read(&a), read(&b));
    assert_eq!(r["num_vertices"], ma.num_vertices() + mb.num_vertices());
    assert_eq!(r["num_faces"], ma.num_faces() + mb.num_faces());
    let m = read(&both);
    assert!(
        m.attributes.contains_key("vertex_vertex_sources")
            || m.attributes.contains_key("vertex_sources")
    );
    let part = d.path().join("part.ply");
    let r = report(&["separate", s(&both), "-o", s(&part)]);
    assert_eq!(r["num_components"], 2);
    let p0 = read(&d.path().join("part_cc0.ply"));
    let p1 = read(&d.path().join("part_cc1.ply"));
    assert_eq!(p0.vertices, ma.vertices);
    assert_eq!(p1.vertices, mb.vertices);
    assert_eq!(p1.faces, mb.faces);
    // --highlight: one file with component_index.
    let h = d.path().join("h.ply");
    let r = report(&["separate", s(&both), "-o", s(&h), "--highlight"]);
    assert_eq!(r["num_components"], 2);
    let hm = read(&h);
    let ci = hm
        .attributes
        .iter()
        .find(|(k, _)| k.ends_with("component_index"))
        .map(|(_, a)| a.values.clone())
        .expect("component_index stored");
    let want: Vec<f64> = (0..hm.num_faces())
        .map(|f| if f < ma.num_faces() { 0.0 } else { 1.0 })
        .collect();
    assert_eq!(ci, want);
    // Mixed element kinds are refused.
    let q = d.path().join("q.obj");
    ok(&["generate", "box", "--using-simplex", "false", "-o", s(&q)]);
    let out = pymesh()
        .args(["merge", s(&a), s(&q), "-o", s(&both)])
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn submesh_and_tet_boundary() {
    let d = tmp();
    let b = d.path().join("box.msh");
    ok(&["generate", "box", "--num-samples", "2", "-o", s(&b)]);
    let surf = d.path().join("surf.ply");
    let r = report(&["tet-boundary", s(&b), "-o", s(&surf)]);
    assert_eq!(
        (r["num_vertices"].as_u64(), r["num_faces"].as_u64()),
        (Some(26), Some(48))
    );
    assert_eq!(r["num_voxels"], 0);
    let sub = d.path().join("sub.ply");
    let r = report(&[
        "submesh",
        s(&surf),
        "-o",
        s(&sub),
        "--faces",
        "0,2-3",
        "--maps",
    ]);
    assert_eq!(r["num_faces"], 3);
    assert_eq!(r["ori_face_index"], serde_json::json!([0, 2, 3]));
    let r = report(&[
        "submesh",
        s(&b),
        "-o",
        s(&sub),
        "--faces",
        "0",
        "--rings",
        "1",
    ]);
    assert!(r["num_voxels"].as_u64().unwrap() > 1);
    let out = pymesh()
        .args(["submesh", s(&surf), "-o", s(&sub), "--faces", "4-1"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("runs backwards"));
    let out = pymesh()
        .args(["tet-boundary", s(&surf), "-o", s(&sub)])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn transform_moves_and_mirrors() {
    let d = tmp();
    let b = d.path().join("box.ply");
    ok(&[
        "generate",
        "box",
        "--box-min",
        "0",
        "0",
        "0",
        "--box-max",
        "2",
        "2",
        "2",
        "-o",
        s(&b),
    ]);
    let t = d.path().join("t.ply");
    ok(&[
        "transform",
        s(&b),
        "-o",
        s(&t),
        "--rotate",
        "z,90",
        "--translate",
        "1,0,0",
    ]);
    let (m0, m1) = (read(&b), read(&t));
    for (p, q) in m0.vertices.chunks_exact(3).zip(m1.vertices.chunks_exact(3)) {
        let want = [2.0 - p[1] + 1.0, p[0], p[2]];
        for a in 0..3 {
            assert!((q[a] - want[a]).abs() < 1e-12, "{p:?} -> {q:?}");
        }
    }
    ok(&["transform", s(&b), "-o", s(&t), "--scale", "-1,1,1"]);
    let v = pymesh_core::geometry::enclosed_volume(&read(&t));
    assert!((v - 8.0).abs() < 1e-12, "mirrored and re-oriented: {v}");
    let out = pymesh()
        .args(["transform", s(&b), "-o", s(&t)])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let out = pymesh()
        .args(["transform", s(&b), "-o", s(&t), "--rotate", "w,10"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
}
