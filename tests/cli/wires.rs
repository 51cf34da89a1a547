//! `wire`, `inflate`, `tile`: PyMesh's wire oracles through the CLI, validity of the
//! inflated meshes (closed, manifold, oriented, no self-intersections — the exact
//! detector), genus = E − V + 1, errors.

use std::path::{Path, PathBuf};

use pymesh_core::topology::EdgeTable;
use serde_json::Value;

use crate::common::{corpus, ok, pymesh, read, report};

fn wire(name: &str) -> Option<PathBuf> {
    Some(corpus()?.join("wire").join(name))
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

fn json_out(args: &[&str]) -> Value {
    let out = pymesh().args(args).output().unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

fn assert_solid(path: &Path) {
    let m = read(path);
    let t = EdgeTable::new(&m);
    assert!(t.boundary_edges().is_empty(), "{path:?} not closed");
    assert!(
        t.is_edge_manifold() && t.is_oriented(),
        "{path:?} not manifold/oriented"
    );
    let si = pymesh_boolean::detect_self_intersection(&m).unwrap();
    assert!(
        si.pairs.is_empty(),
        "{path:?}: {} intersecting pairs",
        si.pairs.len()
    );
    assert!(pymesh_core::geometry::enclosed_volume(&m) > 0.0);
}

#[test]
fn wire_info_symmetry_trim_scale_center() {
    let Some(b) = wire("brick5.wire") else {
        return;
    };
    let i = json_out(&["wire", "info", s(&b)]);
    assert_eq!(i["num_vertices"], 20);
    assert_eq!(i["num_edges"], 30);
    assert_eq!(i["bbox_min"], serde_json::json!([-1.5, -1.5, -1.5]));
    assert_eq!(i["valence_histogram"]["5"], 6);
    let o = json_out(&["wire", "symmetry", s(&b)]);
    assert_eq!(o["num_vertex_orbits"], 7);
    assert_eq!(o["num_vertex_cubic_orbits"], 3);
    assert_eq!(o["num_edge_orbits"], 6);
    assert_eq!(o["num_edge_cubic_orbits"], 2);
    assert_eq!(o["dofs"]["orthotropic_vertex"]["total"], 13);
    assert_eq!(o["dofs"]["orthotropic_edge"]["total"], 12);
    assert_eq!(o["dofs"]["isotropic_vertex"]["total"], 5);
    assert_eq!(o["dofs"]["isotropic_edge"]["total"], 4);
    let dir = tempfile::tempdir().unwrap();
    let t = dir.path().join("t.wire");
    let r = report(&["wire", "trim", s(&b), "-o", s(&t)]);
    assert_eq!(
        (r["num_vertices"].as_u64(), r["num_edges"].as_u64()),
        (Some(14), Some(24))
    );
    let sc = dir.path().join("s.wire");
    ok(&[
        "wire",
        "scale",
        s(&b),
        "-o",
        s(&sc),
        "--factor",
        "2",
        "1",
        "1",
    ]);
    let i = json_out(&["wire", "info", s(&sc)]);
    assert_eq!(i["bbox_max"], serde_json::json!([3.0, 1.5, 1.5]));
    let star = wire("star_2D.wire").unwrap();
    let c = dir.path().join("c.wire");
    ok(&["wire", "center", s(&star), "-o", s(&c)]);
    let i = json_out(&["wire", "info", s(&c)]);
    assert_eq!(i["bbox_center"], serde_json::json!([0.0, 0.0]));
    assert!((i["total_wire_length"].as_f64().unwrap() - 2.0 * 2f64.sqrt()).abs() < 1e-12);
}

#[test]
fn from_mesh_primal_and_dual() {
    let dir = tempfile::tempdir().unwrap();
    let boxm = dir.path().join("box.obj");
    ok(&["generate", "box", "-o", s(&boxm)]);
    let w = dir.path().join("b.wire");
    let r = report(&["wire", "from-mesh", s(&boxm), "-o", s(&w)]);
    // 8 corners, 12 triangles: 18 distinct edges; dual: 12 faces, 18 adjacencies.
    assert_eq!(
        (r["num_vertices"].as_u64(), r["num_edges"].as_u64()),
        (Some(8), Some(18))
    );
    let r = report(&["wire", "from-mesh", s(&boxm), "-o", s(&w), "--dual"]);
    assert_eq!(
        (r["num_vertices"].as_u64(), r["num_edges"].as_u64()),
        (Some(12), Some(18))
    );
}

#[test]
fn inflate_every_corpus_wire() {
    let Some(c) = corpus() else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    for (name, t) in [
        ("brick5.wire", "0.2"),
        ("diamond.wire", "0.2"),
        ("pattern0746.wire", "0.03"),
        ("star_3D.wire", "0.3"),
        ("invalid.wire", "0.04"),
    ] {
        let out = dir.path().join(format!("{name}.ply"));
        let p = c.join("wire").join(name);
        let r = report(&[
            "inflate",
            s(&p),
            "-o",
            s(&out),
            "-t",
            t,
            "--refine-order",
            "1",
        ]);
        assert_eq!(r["closed"], true, "{name}");
        let i = json_out(&["wire", "info", s(&p)]);
        if i["num_components"] == 1 {
            let genus = i["num_edges"].as_i64().unwrap() - i["num_vertices"].as_i64().unwrap() + 1;
            assert_eq!(r["genus"].as_i64(), Some(genus), "{name}");
        }
        assert_solid(&out);
    }
    // 2D: a planar region.
    let out = dir.path().join("star2.obj");
    let r = report(&[
        "inflate",
        s(&c.join("wire/star_2D.wire")),
        "-o",
        s(&out),
        "-t",
        "0.1",
    ]);
    assert!(r["num_faces"].as_u64().unwrap() > 0);
}

#[test]
fn thickness_from_file_and_parameters() {
    let Some(b) = wire("brick5.wire") else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let vals = dir.path().join("t.txt");
    let text: String = (0..20)
        .map(|i| format!("{}\n", 0.1 + 0.01 * i as f64))
        .collect();
    std::fs::write(&vals, text).unwrap();
    let out = dir.path().join("v.ply");
    ok(&[
        "inflate",
        s(&b),
        "-o",
        s(&out),
        "--thickness-file",
        s(&vals),
        "--per-vertex",
    ]);
    assert_solid(&out);
    let e = pymesh()
        .args([
            "inflate",
            s(&b),
            "-o",
            s(&out),
            "--thickness-file",
            s(&vals),
            "--per-edge",
        ])
        .output()
        .unwrap();
    assert_eq!(e.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&e.stderr).contains("20 values for 30 edges"));
    // PyMesh's brick5 modifier shape: orbit thicknesses and offsets.
    let params = dir.path().join("p.json");
    std::fs::write(
        &params,
        r#"{"orbit_type": "orthotropic",
            "thickness": {"type": "vertex_orbit", "default": 0.2, "effective_orbits": [0, 1],
                          "thickness": [0.3, 0.15]},
            "vertex_offset": {"type": "vertex_orbit", "effective_orbits": [0],
                              "offset_percentages": [[0.1, 0.1, 0.1]]}}"#,
    )
    .unwrap();
    let out = dir.path().join("p.ply");
    let r = report(&["inflate", s(&b), "-o", s(&out), "--parameters", s(&params)]);
    assert_eq!(r["closed"], true);
    assert_solid(&out);
}

#[test]
fn periodic_and_the_invalid_cell() {
    let Some(bad) = wire("invalid.wire") else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("x.ply");
    let e = pymesh()
        .args([
            "inflate",
            s(&bad),
            "-o",
            s(&out),
            "-t",
            "0.05",
            "--periodic",
        ])
        .output()
        .unwrap();
    assert_eq!(e.status.code(), Some(2));
    let msg = String::from_utf8_lossy(&e.stderr);
    assert!(
        msg.contains("not a periodic unit cell: 96 edge(s) lie in a face of the cell"),
        "{msg}"
    );
    assert!(!out.exists());
    let cell = wire("pattern0746.wire").unwrap();
    let r = report(&[
        "inflate",
        s(&cell),
        "-o",
        s(&out),
        "-t",
        "0.05",
        "--periodic",
    ]);
    assert_eq!(r["closed"], true);
    assert!(r["num_boundary_faces"].as_u64().unwrap() > 0);
    assert_solid(&out);
}

#[test]
fn tiling_oracles() {
    let Some(c) = corpus() else {
        return;
    };
    let b = c.join("wire/brick5.wire");
    let dir = tempfile::tempdir().unwrap();
    let t = dir.path().join("t.wire");
    // PyMesh's test_tiler: 2×2×2 in [0,10]³ → 8·30 edges, 8·20 − 12 vertices.
    let r = report(&[
        "tile",
        s(&b),
        "-o",
        s(&t),
        "--bbox",
        "0",
        "0",
        "0",
        "10",
        "10",
        "10",
        "--reps",
        "2",
        "2",
        "2",
    ]);
    assert_eq!(r["num_edges"], 240);
    assert_eq!(r["num_vertices"], 148);
    let i = json_out(&["wire", "info", s(&t)]);
    assert_eq!(i["bbox_max"], serde_json::json!([10.0, 10.0, 10.0]));
    // The same through the corpus's 2×2×2 hex guide.
    let g = c.join("volume/hex_s1_v22_binary.msh");
    let r = report(&["tile", s(&b), "-o", s(&t), "--guide-mesh", s(&g)]);
    assert_eq!(
        (r["num_edges"].as_u64(), r["num_vertices"].as_u64()),
        (Some(240), Some(148))
    );
    // Inflated lattice: genus = E − V + 1.
    let m = dir.path().join("l.ply");
    let r = report(&[
        "tile",
        s(&b),
        "-o",
        s(&m),
        "--bbox",
        "0",
        "0",
        "0",
        "3",
        "3",
        "3",
        "--reps",
        "3",
        "3",
        "3",
        "--inflate",
        "0.08",
    ]);
    let (e, v) = (
        r["num_wire_edges"].as_i64().unwrap(),
        r["num_wire_vertices"].as_i64().unwrap(),
    );
    assert_eq!(r["genus"].as_i64(), Some(e - v + 1));
    assert_solid(&m);
}

#[test]
fn mixed_patterns_from_a_config() {
    let Some(c) = corpus() else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    // cross_3D: the centre joined to the 6 face centres.
    let cross = dir.path().join("cross_3D.wire");
    std::fs::write(
        &cross,
        "v 0 0 0\nv 1 0 0\nv -1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\nv 0 0 -1\n\
         l 1 2\nl 1 3\nl 1 4\nl 1 5\nl 1 6\nl 1 7\n",
    )
    .unwrap();
    let list = dir.path().join("patterns.txt");
    std::fs::write(
        &list,
        format!(
            "{}\n{}\n",
            c.join("wire/brick5.wire").display(),
            cross.display()
        ),
    )
    .unwrap();
    // The 2×2×2 hex guide with pattern_id [0,1,1,0,1,0,0,1] and dof_i per cell.
    let mut guide = read(&c.join("volume/hex_s1_v22_binary.msh"));
    let ids = [0., 1., 1., 0., 1., 0., 0., 1.];
    guide
        .set_attribute("pattern_id", pymesh_core::Domain::Voxel, 1, ids.to_vec())
        .unwrap();
    for (k, v) in [0.1, 0.1, 0.1, 0.0, 0.0].iter().enumerate() {
        guide
            .set_attribute(
                &format!("dof_{k}"),
                pymesh_core::Domain::Voxel,
                1,
                vec![*v; 8],
            )
            .unwrap();
    }
    let gpath = dir.path().join("guide.msh");
    let mut bytes = Vec::new();
    pymesh_io::write_mesh(
        &mut bytes,
        &guide,
        pymesh_io::Format::Msh,
        &Default::default(),
    )
    .unwrap();
    std::fs::write(&gpath, bytes).unwrap();
    let cfg = dir.path().join("config.json");
    std::fs::write(
        &cfg,
        r#"{"wire_list_file": "patterns.txt", "guide_mesh": "guide.msh", "dof_type": "isotropic",
            "thickness_type": "vertex", "thickness": 0.1, "subdiv": 0,
            "output_wire_network": "tiled.wire"}"#,
    )
    .unwrap();
    let out = dir.path().join("mixed.ply");
    let r = report(&["tile", "--config", s(&cfg), "-o", s(&out)]);
    // PyMesh's test_tiler: edges 4·(30+6), vertices 4·(20+7) − 12.
    assert_eq!(r["num_wire_edges"], 4 * 36);
    assert_eq!(r["num_wire_vertices"], 4 * 27 - 12);
    assert!(dir.path().join("tiled.wire").is_file());
    assert_solid(&out);
}

#[test]
fn errors_are_clean() {
    let Some(b) = wire("brick5.wire") else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("x.ply");
    for args in [
        vec!["inflate", s(&b), "-o", s(&out), "-t", "0"],
        vec![
            "inflate",
            s(&b),
            "-o",
            s(&out),
            "-t",
            "0.1",
            "--profile",
            "2",
        ],
        vec!["inflate", s(&b), "-o", s(&out), "-t", "nan"],
        vec![
            "tile",
            s(&b),
            "-o",
            s(&out),
            "--bbox",
            "0",
            "0",
            "0",
            "1",
            "1",
            "1",
            "--reps",
            "0",
            "1",
            "1",
        ],
        vec!["wire", "info", "/nonexistent.wire"],
    ] {
        let e = pymesh().args(&args).output().unwrap();
        assert_eq!(e.status.code(), Some(2), "{args:?}");
        assert!(
            String::from_utf8_lossy(&e.stderr).starts_with("pymesh: "),
            "{args:?}"
        );
        assert!(!out.exists());
    }
    if let Some(c) = corpus() {
        let e = pymesh()
            .args(["wire", "info", s(&c.join("malformed/empty.wire"))])
            .output()
            .unwrap();
        assert_eq!(e.status.code(), Some(2));
    }
}

#[test]
fn output_is_identical_for_any_thread_count() {
    let Some(b) = wire("brick5.wire") else {
        return;
    };
    let dir = tempfile::tempdir().unwrap();
    let outs: Vec<Vec<u8>> = ["1", "2", "3"]
        .iter()
        .map(|j| {
            let out = dir.path().join(format!("j{j}.ply"));
            ok(&[
                "-j",
                j,
                "tile",
                s(&b),
                "-o",
                s(&out),
                "--bbox",
                "0",
                "0",
                "0",
                "2",
                "2",
                "2",
                "--reps",
                "2",
                "2",
                "2",
                "--inflate",
                "0.1",
                "--refine-order",
                "1",
            ]);
            std::fs::read(&out).unwrap()
        })
        .collect();
    assert!(outs.windows(2).all(|w| w[0] == w[1]));
}
