//! `pymesh winding`, `distance`, `slice`, `diff`: PyMesh's box oracle, fast against
//! exact, distances against brute force, sphere sections against circles, the
//! symmetric difference of two boxes, point-list parsing, determinism.

use std::path::{Path, PathBuf};

use pymesh_algo::spatial::closest_point_on_triangle;

use crate::common::{ok, pymesh, read, report, s, tmp};

/// Reproducible numbers in [0, 1) (SplitMix64).
struct Rng(u64);

impl Rng {
    fn unit(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn point(&mut self, lo: f64, hi: f64) -> [f64; 3] {
        [0, 1, 2].map(|_| lo + (hi - lo) * self.unit())
    }
}

fn write_points(dir: &Path, name: &str, pts: &[[f64; 3]]) -> PathBuf {
    let mut t = String::from("x,y,z\n");
    for p in pts {
        t.push_str(&format!("{:?},{:?},{:?}\n", p[0], p[1], p[2]));
    }
    let p = dir.join(name);
    std::fs::write(&p, t).unwrap();
    p
}

/// Rows of a CSV written by pymesh (header skipped).
fn csv(path: &Path) -> Vec<Vec<f64>> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect()
}

fn unit_box(dir: &Path) -> PathBuf {
    let p = dir.join("box.ply");
    ok(&["generate", "box", "-o", s(&p)]);
    p
}

fn ball(dir: &Path, order: &str) -> PathBuf {
    let p = dir.join(format!("ball{order}.ply"));
    ok(&[
        "generate",
        "icosphere",
        "--refinement-order",
        order,
        "-o",
        s(&p),
    ]);
    p
}

#[test]
fn winding_numbers_of_the_unit_box_pymesh_oracle() {
    // tests/test_winding_number.py: outside, corner, edge midpoint, face centre, centre.
    let d = tmp();
    let b = unit_box(d.path());
    let q = write_points(
        d.path(),
        "q.csv",
        &[
            [-1.0, 0.0, 0.0],
            [0.0, 0.0, 0.0],
            [0.5, 0.0, 0.0],
            [0.5, 0.5, 0.0],
            [0.5, 0.5, 0.5],
        ],
    );
    let want = [0.0, 0.125, 0.25, 0.5, 1.0];
    for extra in [&["--exact"][..], &[][..]] {
        let out = d.path().join("w.csv");
        let mut args = vec!["winding", s(&b), s(&q), "-o", s(&out)];
        args.extend_from_slice(extra);
        let r = report(&args);
        let w: Vec<f64> = csv(&out).into_iter().map(|r| r[0]).collect();
        for (g, e) in w.iter().zip(want) {
            assert!((g - e).abs() < 1e-12, "{extra:?}: {w:?}");
        }
        assert_eq!(r["num_queries"], 5);
        assert!((r["max"].as_f64().unwrap() - 1.0).abs() < 1e-12);
    }
}

#[test]
fn fast_winding_numbers_are_within_their_accuracy_and_deterministic() {
    let d = tmp();
    let b = ball(d.path(), "4");
    let mut rng = Rng(3);
    let pts: Vec<[f64; 3]> = (0..4000).map(|_| rng.point(-1.4, 1.4)).collect();
    let q = write_points(d.path(), "q.xyz", &pts);
    let (fast, exact) = (d.path().join("f.csv"), d.path().join("e.csv"));
    ok(&["winding", s(&b), s(&q), "-o", s(&fast)]);
    ok(&["winding", s(&b), s(&q), "-o", s(&exact), "--exact"]);
    let (f, e) = (csv(&fast), csv(&exact));
    for ((p, f), e) in pts.iter().zip(&f).zip(&e) {
        assert!((f[0] - e[0]).abs() < 5e-3, "{p:?}: {} vs {}", f[0], e[0]);
        let r = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
        // The icosphere lies between the inscribed radius and 1.
        if r < 0.98 {
            assert!((e[0] - 1.0).abs() < 1e-9);
        } else if r > 1.0 {
            assert!(e[0].abs() < 1e-9);
        }
    }
    let one = d.path().join("one.csv");
    ok(&["-j", "1", "winding", s(&b), s(&q), "-o", s(&one)]);
    assert_eq!(std::fs::read(&one).unwrap(), std::fs::read(&fast).unwrap());
}

#[test]
fn open_halves_give_one_half_on_their_cut() {
    // The lower half of the unit box's surface (bottom and the lower side
    // halves): open, its rim the square z = ½. On the disk it bounds the number
    // is ½ (the cap closing it contributes 0 in its own plane); outside, 0.
    let d = tmp();
    let mut obj = String::new();
    let v = [
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [1.0, 1.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 0.5],
        [1.0, 0.0, 0.5],
        [1.0, 1.0, 0.5],
        [0.0, 1.0, 0.5],
    ];
    for p in v {
        obj.push_str(&format!("v {} {} {}\n", p[0], p[1], p[2]));
    }
    for f in [
        [1, 3, 2],
        [1, 4, 3],
        [1, 2, 6],
        [1, 6, 5],
        [2, 3, 7],
        [2, 7, 6],
        [3, 4, 8],
        [3, 8, 7],
        [4, 1, 5],
        [4, 5, 8],
    ] {
        obj.push_str(&format!("f {} {} {}\n", f[0], f[1], f[2]));
    }
    let m = d.path().join("half.obj");
    std::fs::write(&m, obj).unwrap();
    let mut rng = Rng(9);
    let inside: Vec<[f64; 3]> = (0..300)
        .map(|_| {
            let p = rng.point(0.01, 0.99);
            [p[0], p[1], 0.5]
        })
        .collect();
    let q = write_points(d.path(), "q.csv", &inside);
    for extra in [&["--exact"][..], &["--beta", "4"][..]] {
        let out = d.path().join("w.csv");
        let mut args = vec!["winding", s(&m), s(&q), "-o", s(&out)];
        args.extend_from_slice(extra);
        ok(&args);
        let w = csv(&out);
        let avg = w.iter().map(|r| r[0]).sum::<f64>() / w.len() as f64;
        assert!((avg - 0.5).abs() < 1e-4, "{extra:?}: average {avg}");
        if extra == ["--exact"] {
            assert!(w.iter().all(|r| (r[0] - 0.5).abs() < 1e-12));
        }
    }
}

/// A soup of random triangles as OBJ, and its triangles.
fn soup(dir: &Path, n: usize, seed: u64) -> (PathBuf, Vec<[[f64; 3]; 3]>) {
    let mut rng = Rng(seed);
    let mut t = Vec::new();
    let mut obj = String::new();
    for i in 0..n {
        let c = rng.point(-5.0, 5.0);
        let tri: [[f64; 3]; 3] = [0, 1, 2].map(|_| {
            let e = rng.point(-0.7, 0.7);
            [c[0] + e[0], c[1] + e[1], c[2] + e[2]]
        });
        for p in tri {
            obj.push_str(&format!("v {:?} {:?} {:?}\n", p[0], p[1], p[2]));
        }
        obj.push_str(&format!("f {} {} {}\n", 3 * i + 1, 3 * i + 2, 3 * i + 3));
        t.push(tri);
    }
    let p = dir.join("soup.obj");
    std::fs::write(&p, obj).unwrap();
    (p, t)
}

fn d2(a: [f64; 3], b: [f64; 3]) -> f64 {
    (0..3).map(|k| (a[k] - b[k]).powi(2)).sum()
}

#[test]
fn distances_match_brute_force_and_lie_on_their_face() {
    let d = tmp();
    let (m, tris) = soup(d.path(), 700, 17);
    let mut rng = Rng(5);
    let pts: Vec<[f64; 3]> = (0..1500).map(|_| rng.point(-7.0, 7.0)).collect();
    let q = write_points(d.path(), "q.txt", &pts);
    let out = d.path().join("d.csv");
    let r = report(&["distance", s(&m), s(&q), "-o", s(&out)]);
    assert_eq!(r["num_queries"], 1500);
    let rows = csv(&out);
    for (p, row) in pts.iter().zip(&rows) {
        let (mut best, mut bf) = (f64::INFINITY, 0);
        for (i, t) in tris.iter().enumerate() {
            let e = d2(*p, closest_point_on_triangle(*p, t[0], t[1], t[2]));
            if e < best {
                (best, bf) = (e, i);
            }
        }
        assert_eq!(row[0], best, "squared distance of {p:?}");
        assert_eq!(row[1] as usize, bf, "face of {p:?}");
        // The closest point is on the reported face: in its plane and inside it.
        let t = tris[row[1] as usize];
        let c = [row[2], row[3], row[4]];
        assert!((d2(*p, c) - best).abs() <= 1e-12 * best.max(1.0));
        let e1: [f64; 3] = std::array::from_fn(|k| t[1][k] - t[0][k]);
        let e2: [f64; 3] = std::array::from_fn(|k| t[2][k] - t[0][k]);
        let w: [f64; 3] = std::array::from_fn(|k| c[k] - t[0][k]);
        let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
        let (a11, a12, a22) = (dot(e1, e1), dot(e1, e2), dot(e2, e2));
        let (b1, b2) = (dot(w, e1), dot(w, e2));
        let det = a11 * a22 - a12 * a12;
        let (u, v) = ((a22 * b1 - a12 * b2) / det, (a11 * b2 - a12 * b1) / det);
        let off: f64 = (0..3)
            .map(|k| (t[0][k] + u * e1[k] + v * e2[k] - c[k]).powi(2))
            .sum();
        assert!(off < 1e-20, "off the plane by {off}");
        assert!(u > -1e-9 && v > -1e-9 && u + v < 1.0 + 1e-9, "{u} {v}");
    }
    // Any thread count, the same bytes; .npy and .dmat hold the same numbers.
    let one = d.path().join("one.csv");
    ok(&["-j", "1", "distance", s(&m), s(&q), "-o", s(&one)]);
    assert_eq!(std::fs::read(&one).unwrap(), std::fs::read(&out).unwrap());
    let npy = d.path().join("d.npy");
    ok(&["distance", s(&m), s(&q), "-o", s(&npy)]);
    let b = std::fs::read(&npy).unwrap();
    let hl = u16::from_le_bytes([b[8], b[9]]) as usize;
    assert!(String::from_utf8_lossy(&b[10..10 + hl]).contains("'shape': (1500, 5)"));
    let first = f64::from_le_bytes(b[10 + hl..18 + hl].try_into().unwrap());
    assert_eq!(first, rows[0][0]);
}

#[test]
fn signed_distances_are_negative_inside_and_ply_holds_attributes() {
    let d = tmp();
    let b = ball(d.path(), "3");
    let q = write_points(
        d.path(),
        "q.csv",
        &[[0.0, 0.0, 0.0], [0.0, 0.0, 3.0], [0.1, 0.2, -0.3]],
    );
    let out = d.path().join("d.csv");
    let r = report(&["distance", s(&b), s(&q), "-o", s(&out), "--signed"]);
    assert_eq!(r["num_inside"], 2);
    let rows = csv(&out);
    for row in &rows {
        assert_eq!(row.len(), 6);
        assert!((row[5].abs() - row[0].sqrt()).abs() < 1e-15);
    }
    assert!(rows[0][5] < 0.0 && rows[1][5] > 0.0 && rows[2][5] < 0.0);
    assert_eq!(rows[1][0], 4.0); // (0, 0, 1) is a vertex
    let ply = d.path().join("d.ply");
    ok(&["distance", s(&b), s(&q), "-o", s(&ply), "--signed"]);
    let m = read(&ply);
    assert_eq!(m.num_vertices(), 3);
    for name in [
        "squared_distance",
        "face_index",
        "closest_point",
        "signed_distance",
    ] {
        assert!(
            m.attributes.keys().any(|k| k.ends_with(name)),
            "{name} in {:?}",
            m.attributes.keys()
        );
    }
}

#[test]
fn sphere_slices_are_closed_circles() {
    let d = tmp();
    let b = ball(d.path(), "4");
    let out = d.path().join("rings.wire");
    let r = report(&[
        "slice",
        s(&b),
        "--direction",
        "1",
        "2",
        "3",
        "--n",
        "9",
        "-o",
        s(&out),
    ]);
    assert_eq!(r["num_slices"], 9);
    // The icosphere's longest edge at order 4 is below 0.08: chords of the circle
    // of radius ρ through points within e²/2 of the sphere.
    let e: f64 = 0.08;
    for sl in r["slices"].as_array().unwrap() {
        assert_eq!(sl["num_loops"], 1, "{sl}");
        assert_eq!(sl["num_open"], 0);
        assert_eq!(sl["num_vertices"], sl["num_edges"]);
        let h = sl["height"].as_f64().unwrap();
        let rho = (1.0 - h * h).sqrt();
        let circle = 2.0 * std::f64::consts::PI * rho;
        let l = sl["length"].as_f64().unwrap();
        assert!(
            l < circle && l > circle * (1.0 - e * e) - e * e,
            "{l} vs {circle}"
        );
    }
    // One file per slice, OBJ lines with slice groups.
    let pat = d.path().join("cut_{}.obj");
    ok(&[
        "slice",
        s(&b),
        "--heights",
        "-0.5",
        "0",
        "0.5",
        "-o",
        s(&pat),
    ]);
    for i in 0..3 {
        let t = std::fs::read_to_string(d.path().join(format!("cut_{i}.obj"))).unwrap();
        assert!(t.contains(&format!("g slice_{i}")));
        let l = t.lines().find(|l| l.starts_with("l ")).unwrap();
        let idx: Vec<&str> = l.split_whitespace().skip(1).collect();
        assert_eq!(
            idx.first(),
            idx.last(),
            "closed loops repeat their first vertex"
        );
    }
    let w = std::fs::read_to_string(&out).unwrap();
    assert!(!w.is_empty());
}

#[test]
fn diff_of_two_boxes() {
    let d = tmp();
    let a = unit_box(d.path());
    let b = d.path().join("moved.ply");
    ok(&["transform", s(&a), "-o", s(&b), "--translate", "0.5,0.25,0"]);
    let out = pymesh()
        .args(["diff", s(&a), s(&b), "--num-samples", "200000"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let r: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    // Overlap 0.5 × 0.75 × 1: the symmetric difference is 2 − 2 · 0.375.
    let want = 1.25;
    let exact = r["volume_exact"].as_f64().unwrap();
    assert!((exact - want).abs() < 1e-12, "{exact}");
    let est = r["volume_estimate"].as_f64().unwrap();
    let se = r["volume_stderr"].as_f64().unwrap();
    assert!((est - want).abs() < 5.0 * se, "{est} ± {se}");
    // Same meshes: no difference.
    let out = pymesh()
        .args(["diff", s(&a), s(&a), "--no-exact"])
        .output()
        .unwrap();
    let r: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(r["num_disagree"], 0);
    assert!(r.get("volume_exact").is_none());
}

#[test]
fn bad_inputs_are_clean_errors() {
    let d = tmp();
    let b = unit_box(d.path());
    let bad = d.path().join("bad.xyz");
    std::fs::write(&bad, "1 2 3\n4 5 6\n7 x 9\n").unwrap();
    let out = d.path().join("o.csv");
    let e = pymesh()
        .args(["winding", s(&b), s(&bad), "-o", s(&out)])
        .output()
        .unwrap();
    assert_eq!(e.status.code(), Some(2));
    let msg = String::from_utf8_lossy(&e.stderr);
    assert!(msg.contains("bad.xyz:3:"), "{msg}");
    assert!(!out.exists());
    let q = write_points(d.path(), "q.csv", &[[0.0; 3]]);
    for args in [
        vec!["winding", s(&b), s(&q), "-o", s(&out), "--beta", "0.5"],
        vec![
            "slice",
            s(&b),
            "--direction",
            "0",
            "0",
            "0",
            "--n",
            "2",
            "-o",
            "x.wire",
        ],
        vec!["slice", s(&b), "--n", "2", "-o", "x.stl"],
        vec!["winding", s(&b), s(&q), "-o", "x.stl"],
    ] {
        let e = pymesh().args(&args).output().unwrap();
        assert_eq!(e.status.code(), Some(2), "{args:?}");
        assert!(String::from_utf8_lossy(&e.stderr).starts_with("pymesh: error:"));
    }
}
