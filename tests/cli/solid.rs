//! outer-hull, cells and minkowski end to end: counts, winding numbers, layers,
//! closed-form volumes, path formats, errors.

use std::path::{Path, PathBuf};

use crate::common::{info, ok, pymesh, read, report, s, tmp, volume};

fn sphere(dir: &Path, name: &str, r: f64, c: [f64; 3], order: u32) -> PathBuf {
    let p = dir.join(name);
    let (r, c, o) = (r.to_string(), c.map(|x| x.to_string()), order.to_string());
    ok(&[
        "generate",
        "icosphere",
        "--radius",
        &r,
        "--center",
        &c[0],
        &c[1],
        &c[2],
        "--refinement-order",
        &o,
        "-o",
        s(&p),
    ]);
    p
}

#[test]
fn cells_of_two_overlapping_spheres() {
    let d = tmp();
    let a = sphere(d.path(), "a.ply", 1.0, [0.0; 3], 2);
    let b = sphere(d.path(), "b.ply", 1.0, [0.7, 0.1, 0.05], 2);
    let ab = d.path().join("ab.ply");
    ok(&["merge", s(&a), s(&b), "-o", s(&ab)]);
    let out = d.path().join("cells.ply");
    let r = report(&["cells", s(&ab), "-o", s(&out), "--cell-meshes", "--maps"]);
    assert_eq!(r["num_cells"], 4);
    let mut w: Vec<i64> = r["cell_winding_numbers"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_i64().unwrap())
        .collect();
    assert_eq!(w[0], 0, "the ambient cell is cell 0");
    w.sort_unstable();
    assert_eq!(w, vec![0, 1, 1, 2]);
    // Attributes as PyMesh documents them, one per face (PLY face properties read
    // back with PyMesh's face_ prefix).
    let m = read(&out);
    for name in [
        "face_source_face",
        "face_patches",
        "face_cells",
        "face_winding_number",
    ] {
        let a = m.attribute(name).unwrap_or_else(|| panic!("{name}"));
        assert_eq!(a.values.len(), m.num_faces());
    }
    assert_eq!(r["cells"].as_array().unwrap().len(), m.num_faces());
    // Each cell's boundary: closed; the bounded ones enclose positive volume, and the
    // bounded cells' volumes add up to the union's.
    let mut total = 0.0;
    for k in 0..4 {
        let c = read(&d.path().join(format!("cells_cell{k}.ply")));
        let v = volume(&c);
        if k == 0 {
            assert!(v < 0.0);
        } else {
            assert!(v > 0.0);
            total += v;
        }
    }
    let u = d.path().join("u.ply");
    ok(&["boolean", s(&a), s(&b), "--op", "union", "-o", s(&u)]);
    assert!((total - volume(&read(&u))).abs() < 1e-12);
}

#[test]
fn outer_hull_and_layers() {
    let d = tmp();
    let shells: Vec<PathBuf> = [3.0, 2.0, 1.0]
        .iter()
        .enumerate()
        .map(|(i, &r)| sphere(d.path(), &format!("s{i}.ply"), r, [0.05 * r, 0.0, 0.0], 2))
        .collect();
    let all = d.path().join("all.ply");
    let mut args = vec!["merge"];
    args.extend(shells.iter().map(|p| s(p)));
    args.extend(["-o", s(&all)]);
    ok(&args);
    // The outer hull is the outermost shell.
    let hull = d.path().join("hull.ply");
    let r = report(&["outer-hull", s(&all), "-o", s(&hull)]);
    assert_eq!(r["num_layers"], 1);
    assert_eq!(r["num_cells"], 4);
    let h = read(&hull);
    assert!((volume(&h) - volume(&read(&shells[0]))).abs() < 1e-12);
    let i = info(&[s(&hull), "--extended", "--self-intersection", "--json"]);
    assert_eq!(i["closed"], true);
    assert_eq!(i["num_self_intersections"], 0);
    assert!(
        h.attribute("face_flipped")
            .unwrap()
            .values
            .iter()
            .all(|&x| x == 0.0)
    );
    assert_eq!(
        h.attribute("face_sources").unwrap().values.len(),
        h.num_faces()
    );
    // All layers, outermost first, PyMesh's outer_hull.py names.
    let layer = d.path().join("layer.ply");
    let r = report(&["outer-hull", s(&all), "-o", s(&layer), "--all-layers"]);
    assert_eq!(r["num_layers"], 3);
    for (k, shell) in shells.iter().enumerate() {
        let l = read(&d.path().join(format!("layer_{k}.ply")));
        assert!(
            (volume(&l) - volume(&read(shell))).abs() < 1e-12,
            "layer {k}"
        );
    }
    // To stdout, all layers cannot go.
    let out = pymesh()
        .args(["outer-hull", s(&all), "-o", "-", "--all-layers"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn minkowski_of_a_box_and_paths() {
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
        "1",
        "1",
        "1",
        "-o",
        s(&b),
    ]);
    // A segment as a .wire, as .obj lines, as a .dmat: the same solid, volume
    // 1 + |dx| + |dy| + |dz|.
    let wire = d.path().join("seg.wire");
    std::fs::write(&wire, "v 0 0 0\nv 1 1 1\nl 1 2\n").unwrap();
    let obj = d.path().join("seg.obj");
    std::fs::write(&obj, "v 0 0 0\nv 1 1 1\nl 1 2\n").unwrap();
    let dmat = d.path().join("seg.dmat");
    std::fs::write(&dmat, "3 2\n0 1\n0 1\n0 1\n").unwrap();
    for p in [&wire, &obj, &dmat] {
        let out = d.path().join("sum.ply");
        let r = report(&["minkowski", s(&b), s(p), "-o", s(&out)]);
        assert_eq!(r["num_path_points"], 2, "{}", p.display());
        let m = read(&out);
        assert!((volume(&m) - 4.0).abs() < 4e-12);
        let i = info(&[s(&out), "--extended", "--self-intersection", "--json"]);
        assert_eq!(i["closed"], true);
        assert_eq!(i["oriented"], true);
        assert_eq!(i["num_self_intersections"], 0);
        assert_eq!(i["bbox_min"], serde_json::json!([0.0, 0.0, 0.0]));
        assert_eq!(i["bbox_max"], serde_json::json!([2.0, 2.0, 2.0]));
    }
    // A chain given out of order: l lines chain into one path.
    let chain = d.path().join("chain.wire");
    std::fs::write(&chain, "v 1 1 0\nv 0 0 0\nv 1 0 0\nl 3 1\nl 2 3\n").unwrap();
    let out = d.path().join("chain.ply");
    let r = report(&["minkowski", s(&b), s(&chain), "-o", s(&out)]);
    assert_eq!(r["num_path_points"], 3);
    assert!((volume(&read(&out)) - 3.0).abs() < 3e-12);
    // A branching network is refused.
    let y = d.path().join("y.wire");
    std::fs::write(
        &y,
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nl 1 2\nl 1 3\nl 1 4\n",
    )
    .unwrap();
    let out = pymesh()
        .args(["minkowski", s(&b), s(&y), "-o", s(&d.path().join("y.ply"))])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("branches"), "{err}");
    assert!(!d.path().join("y.ply").exists());
}

#[test]
fn minkowski_of_two_convex_meshes() {
    let d = tmp();
    let a = d.path().join("a.ply");
    let b = d.path().join("b.ply");
    ok(&[
        "generate",
        "box",
        "--box-min",
        "0",
        "0",
        "0",
        "--box-max",
        "1",
        "2",
        "3",
        "-o",
        s(&a),
    ]);
    ok(&[
        "generate",
        "box",
        "--box-min",
        "-1",
        "-1",
        "-1",
        "--box-max",
        "0.5",
        "0.5",
        "0.5",
        "-o",
        s(&b),
    ]);
    let o = d.path().join("sum.ply");
    let r = report(&["minkowski", s(&a), s(&b), "-o", s(&o)]);
    assert_eq!(r["convex_inputs"], serde_json::json!([true, true]));
    let m = read(&o);
    assert_eq!(m.num_vertices(), 8);
    assert!((volume(&m) - 2.5 * 3.5 * 4.5).abs() < 1e-12);
    // A non-convex operand (two overlapping boxes): the sum of its hull, with a
    // warning and the reason in the report.
    let c = d.path().join("c.ply");
    ok(&["merge", s(&a), s(&b), "-o", s(&c)]);
    let x = d.path().join("x.ply");
    let out = pymesh()
        .args(["minkowski", s(&a), s(&c), "-o", s(&x), "--report", "-"])
        .output()
        .unwrap();
    assert!(out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("not exactly convex"));
    let r: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(r["convex_inputs"], serde_json::json!([true, false]));
    assert!(r["non_convexity"][1].as_str().unwrap().contains("pieces"));
    // The hull of all pairwise vertex sums, computed directly.
    let (ma, mc) = (read(&a), read(&c));
    let mut sums = Vec::new();
    for p in ma.vertices.chunks(3) {
        for q in mc.vertices.chunks(3) {
            sums.extend([p[0] + q[0], p[1] + q[1], p[2] + q[2]]);
        }
    }
    let direct = pymesh_algo::hull::convex_hull(&sums, 3).unwrap().to_mesh();
    assert!((volume(&read(&x)) - volume(&direct)).abs() < 1e-12);
    assert_eq!(read(&x).num_vertices(), direct.num_vertices());
}

#[test]
fn outputs_are_identical_for_any_thread_count() {
    let d = tmp();
    let a = sphere(d.path(), "a.ply", 1.0, [0.0; 3], 3);
    let b = sphere(d.path(), "b.ply", 1.0, [0.3, 0.2, 0.1], 3);
    let ab = d.path().join("ab.ply");
    ok(&["merge", s(&a), s(&b), "-o", s(&ab)]);
    for cmd in ["cells", "outer-hull"] {
        let outs: Vec<Vec<u8>> = ["1", "2", "3"]
            .iter()
            .map(|j| {
                let o = d.path().join(format!("{cmd}_{j}.ply"));
                ok(&["-j", j, cmd, s(&ab), "-o", s(&o)]);
                std::fs::read(&o).unwrap()
            })
            .collect();
        assert!(outs.windows(2).all(|w| w[0] == w[1]), "{cmd}");
    }
}
