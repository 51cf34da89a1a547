//! The cleanup commands end to end: outputs read back with the library, reports
//! parsed, PyMesh's oracles on small meshes, errors.

use std::path::{Path, PathBuf};

use pymesh_core::Mesh;

use crate::common::{ok, pymesh, read, report, s, tmp};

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

/// `pymesh generate icosphere --refinement-order ORDER -o PATH`.
fn icosphere(path: &Path, order: u32) {
    ok(&[
        "generate",
        "icosphere",
        "--refinement-order",
        &order.to_string(),
        "-o",
        s(path),
    ]);
}

/// The length of every face side of a 3D triangle mesh (an interior edge twice).
fn side_lengths(m: &Mesh) -> Vec<f64> {
    let p = |v: u32| &m.vertices[3 * v as usize..3 * v as usize + 3];
    m.faces
        .chunks_exact(3)
        .flat_map(|f| (0..3).map(move |j| (f[j], f[(j + 1) % 3])))
        .map(|(a, b)| {
            p(a).iter()
                .zip(p(b))
                .map(|(x, y)| (x - y) * (x - y))
                .sum::<f64>()
                .sqrt()
        })
        .collect()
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
    icosphere(&b, 1);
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

/// Total length of the edges whose two faces meet at a dihedral angle above
/// `deg` degrees (boundary edges count too) and whose ends are both at a position
/// `keep` accepts; and those ends' positions.
fn sharp_length(m: &Mesh, deg: f64, keep: &dyn Fn([f64; 3]) -> bool) -> (f64, Vec<[u64; 3]>) {
    use std::collections::HashMap;
    let p = |v: u32| -> [f64; 3] {
        let i = 3 * v as usize;
        [m.vertices[i], m.vertices[i + 1], m.vertices[i + 2]]
    };
    let normal = |f: usize| -> [f64; 3] {
        let t = &m.faces[3 * f..3 * f + 3];
        let (a, b, c) = (p(t[0]), p(t[1]), p(t[2]));
        let (u, w) = (
            [b[0] - a[0], b[1] - a[1], b[2] - a[2]],
            [c[0] - a[0], c[1] - a[1], c[2] - a[2]],
        );
        let n = [
            u[1] * w[2] - u[2] * w[1],
            u[2] * w[0] - u[0] * w[2],
            u[0] * w[1] - u[1] * w[0],
        ];
        let l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
        [n[0] / l, n[1] / l, n[2] / l]
    };
    let mut faces_of: HashMap<(u32, u32), Vec<usize>> = HashMap::new();
    for f in 0..m.num_faces() {
        let t = &m.faces[3 * f..3 * f + 3];
        for j in 0..3 {
            let (a, b) = (t[j], t[(j + 1) % 3]);
            faces_of.entry((a.min(b), a.max(b))).or_default().push(f);
        }
    }
    let cos = deg.to_radians().cos();
    let mut total = 0.0;
    let mut ends = Vec::new();
    for ((a, b), fs) in &faces_of {
        let sharp = match fs.as_slice() {
            [f, g] => {
                let (n, k) = (normal(*f), normal(*g));
                n[0] * k[0] + n[1] * k[1] + n[2] * k[2] < cos
            }
            _ => true,
        };
        let (x, y) = (p(*a), p(*b));
        if sharp && keep(x) && keep(y) {
            total += ((x[0] - y[0]).powi(2) + (x[1] - y[1]).powi(2) + (x[2] - y[2]).powi(2)).sqrt();
            ends.push(x.map(f64::to_bits));
            ends.push(y.map(f64::to_bits));
        }
    }
    (total, ends)
}

#[test]
fn collapse_preserves_the_features_of_fandisk() {
    let Some(corpus) = crate::common::corpus() else {
        return;
    };
    let input = corpus.join("surface_clean/fandisk.off");
    let m = read(&input);
    let (lo, hi) = m.bbox().expect("vertices");
    let diagonal = lo
        .iter()
        .zip(&hi)
        .map(|(a, b)| (b - a) * (b - a))
        .sum::<f64>()
        .sqrt();
    let d = tmp();
    let o = d.path().join("coarse.ply");
    let t = format!("{}", 0.05 * diagonal);
    let r = report(&[
        "collapse",
        s(&input),
        "-o",
        s(&o),
        "--abs-threshold",
        &t,
        "--preserve-feature",
    ]);
    let out = read(&o);
    // The input's feature network, and the output's sharp edges between input
    // feature vertices (where preserve_feature keeps every feature vertex).
    let (before, ends) = sharp_length(&m, 30.0, &|_| true);
    let on_feature: std::collections::HashSet<[u64; 3]> = ends.into_iter().collect();
    let (after, _) = sharp_length(&out, 30.0, &|q| on_feature.contains(&q.map(f64::to_bits)));
    eprintln!(
        "fandisk: {} -> {} faces, {} collapsed, sharp length {before:.4} -> {after:.4} ({:+.3}%), {} short edges left",
        m.num_faces(),
        out.num_faces(),
        r["num_edge_collapsed"],
        100.0 * (after - before) / before,
        r["num_short_edges_left"]
    );
    assert!(out.num_faces() < m.num_faces() / 4, "it did collapse");
    assert!(
        (after - before).abs() <= 0.01 * before,
        "{before} -> {after}"
    );
    let c = pymesh_core::topology::surface_checks(&out);
    assert!(c.closed && c.edge_manifold && c.vertex_manifold);
}

#[test]
fn element_conversions_and_refinement() {
    let d = tmp();
    let hex = d.path().join("hex.msh");
    ok(&["generate", "box", "--using-simplex", "false", "-o", s(&hex)]);
    let tets = d.path().join("tets.msh");
    let r = report(&["hex-to-tet", s(&hex), "-o", s(&tets), "--keep-symmetry"]);
    assert_eq!(r["num_output_voxels"], 24);
    let r = report(&["hex-to-tet", s(&hex), "-o", s(&tets)]);
    assert_eq!(r["num_output_voxels"], 6);
    let m = read(&tets);
    assert!(
        pymesh_core::volume::tet_orientations(&m)
            .iter()
            .all(|&o| o > 0)
    );
    let back = d.path().join("back.msh");
    let r = report(&["tet-to-hex", s(&tets), "-o", s(&back)]);
    assert_eq!(r["num_output_voxels"], 24);

    let quads = d.path().join("q.obj");
    ok(&[
        "generate",
        "box",
        "--box-min",
        "0",
        "0",
        "--box-max",
        "1",
        "1",
        "--using-simplex",
        "false",
        "-o",
        s(&quads),
    ]);
    let tris = d.path().join("t.obj");
    let r = report(&["quad-to-tri", s(&quads), "-o", s(&tris), "--keep-symmetry"]);
    assert_eq!(
        (
            r["num_input_faces"].as_u64(),
            r["num_output_faces"].as_u64()
        ),
        (Some(1), Some(4))
    );

    let ball = d.path().join("ball.ply");
    icosphere(&ball, 1);
    let fine = d.path().join("fine.ply");
    let r = report(&[
        "subdivide",
        s(&ball),
        "-o",
        s(&fine),
        "--order",
        "2",
        "--method",
        "loop",
    ]);
    assert_eq!(r["num_output_faces"], 80 * 16);
    let c = pymesh_core::topology::surface_checks(&read(&fine));
    assert!(c.closed && c.edge_manifold && c.oriented);
    let r = report(&[
        "split",
        s(&ball),
        "-o",
        s(&fine),
        "--max-edge-length",
        "0.2",
    ]);
    assert!(r["num_output_faces"].as_u64().unwrap() > 80);
    for l in side_lengths(&read(&fine)) {
        assert!(l <= 0.2 * (1.0 + 1e-12), "edge {l}");
    }
    let out = pymesh()
        .args(["tet-to-hex", s(&ball), "-o", s(&back)])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let out = pymesh()
        .args(["split", s(&ball), "-o", s(&fine), "--max-edge-length", "-1"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn degenerate_and_obtuse_removal() {
    let d = tmp();
    // A square of two triangles plus a sliver whose middle vertex lies exactly on the
    // diagonal's extension... here: vertex 4 exactly on edge 0-1, with the sliver (0,1,4).
    let m = Mesh::from_faces(
        3,
        vec![
            0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 2.0, 2.0, 0.0, 0.0, 2.0, 0.0, 1.0, 0.0, 0.0,
        ],
        vec![0, 4, 3, 4, 1, 3, 1, 2, 3, 0, 1, 4],
        3,
    )
    .unwrap();
    let input = write(d.path(), "sliver.ply", &m);
    let o = d.path().join("o.ply");
    let r = report(&["remove-degenerated-triangles", s(&input), "-o", s(&o)]);
    assert_eq!(r["num_degenerate_left"], 0);
    assert_eq!(r["num_faces"], 3);
    let out = read(&o);
    assert_eq!(pymesh_core::topology::degenerate_faces(&out).total(), 0);

    let obtuse = Mesh::from_faces(
        3,
        vec![0.0, 0.0, 0.0, 1.0, 0.1, 0.0, -1.0, 0.1, 0.0],
        vec![0, 1, 2],
        3,
    )
    .unwrap();
    let input = write(d.path(), "obtuse.ply", &obtuse);
    let r = report(&["remove-obtuse-triangles", s(&input), "-o", s(&o)]);
    assert_eq!(r["num_faces"], 2);
    assert_eq!(r["num_triangle_split"], 1);
    assert_eq!(r["num_obtuse_left"], 0);
    let out = pymesh()
        .args([
            "remove-obtuse-triangles",
            s(&input),
            "-o",
            s(&o),
            "--max-angle",
            "80",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn fix_keeps_closed_manifolds_and_their_genus() {
    let Some(corpus) = crate::common::corpus() else {
        return;
    };
    let d = tmp();
    // fertility: genus 4 (χ = −6); armadillo: a sphere (χ = 2).
    for (name, chi) in [("fertility.off", -6), ("armadillo.obj", 2)] {
        let input = corpus.join("surface_clean").join(name);
        let o = d.path().join("fixed.ply");
        let r = report(&["fix", s(&input), "-o", s(&o), "--detail", "low"]);
        let m = read(&o);
        let c = pymesh_core::topology::surface_checks(&m);
        assert!(
            c.closed && c.edge_manifold && c.vertex_manifold && c.oriented,
            "{name}"
        );
        assert_eq!(c.euler_characteristic, chi, "{name}: genus kept");
        assert_eq!(
            pymesh_core::topology::degenerate_faces(&m).total(),
            0,
            "{name}"
        );
        // Step 5 ran (and found nothing to resolve), step 7 too: nothing skipped.
        assert_eq!(r["skipped"].as_array().unwrap().len(), 0);
        assert!(
            r["steps"]
                .as_array()
                .unwrap()
                .iter()
                .any(|s| s["step"] == "compute_outer_hull")
        );
        assert_eq!(r["num_self_intersections"], 0, "{name}");
        assert!(
            r["steps"]
                .as_array()
                .unwrap()
                .iter()
                .any(|s| s["step"] == "resolve_self_intersection"
                    && s["num_intersecting_pairs"] == 0)
        );
        let h = r["hausdorff_relative"].as_f64().unwrap();
        eprintln!("fix --detail low {name}: hausdorff {h:.5} of the diagonal");
        assert!(h <= 0.01, "{name}: Hausdorff {h} of the diagonal");
        assert!(r["steps"].as_array().unwrap().len() >= 7);
    }
}

#[test]
fn remesh_reaches_the_target_length_on_the_input_surface() {
    let d = tmp();
    let ball = d.path().join("ball.ply");
    icosphere(&ball, 3);
    let o = d.path().join("even.ply");
    let r = report(&[
        "remesh",
        s(&ball),
        "-o",
        s(&o),
        "--target-edge-length",
        "0.1",
    ]);
    let m = read(&o);
    let c = pymesh_core::topology::surface_checks(&m);
    assert!(c.closed && c.edge_manifold && c.oriented);
    assert_eq!(c.euler_characteristic, 2);
    assert!(
        r["hausdorff_output_to_input"].as_f64().unwrap() < 1e-9,
        "on the input"
    );
    assert!(r["hausdorff_distance"].as_f64().unwrap() < 0.05);
    let sides = side_lengths(&m);
    let mean = sides.iter().sum::<f64>() / sides.len() as f64;
    assert!((mean - 0.1).abs() < 0.015, "mean edge {mean}");
}

#[test]
fn outputs_are_identical_for_any_thread_count() {
    let d = tmp();
    let ball = d.path().join("ball.ply");
    icosphere(&ball, 3);
    let runs: &[&[&str]] = &[
        &["remove-duplicated-vertices", "--tol", "0"],
        &["remove-duplicated-vertices", "--tol", "0.05"],
        &["remove-duplicated-faces"],
        &["collapse", "--rel-threshold", "0.8"],
        &["split", "--max-edge-length", "0.05"],
        &["subdivide", "--method", "loop", "--order", "2"],
        &["remove-obtuse-triangles", "--max-angle", "95"],
        &["remesh", "--target-edge-length", "0.08"],
        &["fix", "--detail", "low"],
    ];
    for args in runs {
        let mut outputs = Vec::new();
        for j in ["1", "2", "3"] {
            // The same paths each time: the report names its output.
            let o = d.path().join("out.ply");
            let r = d.path().join("r.json");
            let out = pymesh()
                .args(["-j", j, args[0], s(&ball), "-o", s(&o), "--report", s(&r)])
                .args(&args[1..])
                .output()
                .unwrap();
            assert!(
                out.status.success(),
                "{args:?}: {}",
                String::from_utf8_lossy(&out.stderr)
            );
            outputs.push((std::fs::read(&o).unwrap(), std::fs::read(&r).unwrap()));
        }
        assert!(
            outputs.windows(2).all(|w| w[0] == w[1]),
            "{args:?} differs between -j 1, 2, 3"
        );
    }
}

#[test]
fn fix_keeps_the_outer_hull_only() {
    // fix_mesh.py step 7: an inner shell goes, overlapping shells become their union.
    let d = tmp();
    let outer = d.path().join("outer.ply");
    let inner = d.path().join("inner.ply");
    let side = d.path().join("side.ply");
    ok(&[
        "generate",
        "icosphere",
        "--radius",
        "2",
        "--refinement-order",
        "2",
        "-o",
        s(&outer),
    ]);
    ok(&[
        "generate",
        "icosphere",
        "--radius",
        "1",
        "--refinement-order",
        "2",
        "-o",
        s(&inner),
    ]);
    ok(&[
        "generate",
        "icosphere",
        "--radius",
        "1",
        "--center",
        "2",
        "0",
        "0",
        "--refinement-order",
        "2",
        "-o",
        s(&side),
    ]);
    let all = d.path().join("all.ply");
    ok(&["merge", s(&outer), s(&inner), s(&side), "-o", s(&all)]);
    let o = d.path().join("fixed.ply");
    let r = report(&["fix", s(&all), "-o", s(&o), "--detail", "low"]);
    assert_eq!(r["skipped"].as_array().unwrap().len(), 0);
    assert_eq!(r["num_self_intersections"], 0);
    let parts = report(&["separate", s(&o), "-o", s(&d.path().join("part.ply"))]);
    assert_eq!(parts["num_components"], 1, "the inner shell is gone");
    let c = pymesh_core::topology::surface_checks(&read(&o));
    assert!(c.closed && c.edge_manifold && c.vertex_manifold && c.oriented);
    assert_eq!(c.euler_characteristic, 2);
}

#[test]
fn remove_nan_fills_from_neighbours() {
    let d = tmp();
    let (inp, out) = (d.path().join("nan.obj"), d.path().join("ok.obj"));
    // A 3 × 3 grid whose centre is NaN, plus a triangle made only of NaN/inf vertices.
    let mut t = String::new();
    for y in 0..3 {
        for x in 0..3 {
            if (x, y) == (1, 1) {
                t += "v nan 1 inf\n";
            } else {
                t += &format!("v {x} {y} 0\n");
            }
        }
    }
    t += "v nan nan nan\nv inf 0 0\nv 0 -inf 0\n";
    for y in 0..2 {
        for x in 0..2 {
            let a = y * 3 + x + 1;
            t += &format!("f {a} {} {}\nf {a} {} {}\n", a + 1, a + 4, a + 4, a + 3);
        }
    }
    t += "f 10 11 12\n";
    std::fs::write(&inp, t).unwrap();
    // Every other command rejects the file at the NaN's line.
    let a = pymesh().args(["info", s(&inp)]).assert().code(2);
    let err = String::from_utf8_lossy(&a.get_output().stderr).to_string();
    assert!(err.contains("nan.obj:5:"), "{err}");
    let r = report(&["remove-nan", s(&inp), "-o", s(&out), "--maps"]);
    assert_eq!(r["num_vertex_fixed"], 1);
    assert_eq!(r["num_vertex_removed"], 3);
    assert_eq!(r["num_face_removed"], 1);
    assert_eq!(r["ori_vertex_index"].as_array().unwrap().len(), 9);
    let m = read(&out);
    assert_eq!(m.num_faces(), 8);
    assert_eq!(&m.vertices[12..15], &[1.0, 1.0, 0.0]);
}
