//! `boolean` on 2D inputs: the exact planar engine, from 2D meshes, .wire loops and
//! .poly files; triangulated and contour outputs; fill rules.

use std::path::Path;

use crate::common::{ok, pymesh, read, report, s, tmp};

fn write(dir: &Path, name: &str, text: &str) -> std::path::PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn tri_area(m: &pymesh_core::Mesh) -> f64 {
    assert_eq!(m.dim, 2);
    m.faces
        .chunks(3)
        .map(|t| {
            let p = |i: usize| {
                let v = 2 * t[i] as usize;
                [m.vertices[v], m.vertices[v + 1]]
            };
            let (a, b, c) = (p(0), p(1), p(2));
            ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) / 2.0
        })
        .sum()
}

#[test]
fn two_d_meshes_use_the_planar_engine() {
    let d = tmp();
    let a = d.path().join("a.ply");
    let b = d.path().join("b.ply");
    ok(&[
        "generate",
        "box",
        "--box-min",
        "0",
        "0",
        "--box-max",
        "2",
        "2",
        "--num-samples",
        "3",
        "-o",
        s(&a),
    ]);
    ok(&[
        "generate",
        "box",
        "--box-min",
        "1",
        "1",
        "--box-max",
        "3",
        "3",
        "-o",
        s(&b),
    ]);
    for (op, area) in [
        ("union", 7.0),
        ("intersection", 1.0),
        ("difference", 3.0),
        ("symmetric-difference", 6.0),
    ] {
        let o = d.path().join(format!("{op}.ply"));
        let r = report(&["boolean", s(&a), s(&b), "--op", op, "-o", s(&o)]);
        assert_eq!(r["engine"], "exact-2d");
        assert_eq!(r["area"], area, "{op}");
        let m = read(&o);
        assert!(
            (tri_area(&m) - area).abs() < 1e-12,
            "{op}: {}",
            tri_area(&m)
        );
    }
    // Contours to a .wire: one loop of 8 edges for the union.
    let w = d.path().join("u.wire");
    let r = report(&["boolean", s(&a), s(&b), "--op", "union", "-o", s(&w)]);
    assert_eq!(r["num_contours"], 1);
    assert_eq!(r["num_edges"], 8);
}

#[test]
fn loops_and_fill_rules() {
    let d = tmp();
    // A frame (outer square, inner square the same way round) and a bow-tie.
    let frame = write(
        d.path(),
        "frame.wire",
        "v 0 0\nv 4 0\nv 4 4\nv 0 4\nv 1 1\nv 3 1\nv 3 3\nv 1 3\n\
         l 1 2\nl 2 3\nl 3 4\nl 4 1\nl 5 6\nl 6 7\nl 7 8\nl 8 5\n",
    );
    let bow = write(
        d.path(),
        "bow.wire",
        "v 0 0\nv 2 2\nv 2 0\nv 0 2\nl 1 2\nl 2 3\nl 3 4\nl 4 1\n",
    );
    let far = write(
        d.path(),
        "far.wire",
        "v 10 10\nv 11 10\nv 11 11\nl 1 2\nl 2 3\nl 3 1\n",
    );
    let o = d.path().join("o.ply");
    let area = |a: &Path, fill: &str| {
        let r = report(&[
            "boolean",
            s(a),
            s(&far),
            "--op",
            "union",
            "--fill-rule",
            fill,
            "-o",
            s(&o),
        ]);
        r["area"].as_f64().unwrap() - 0.5
    };
    assert_eq!(area(&frame, "even-odd"), 12.0);
    assert_eq!(area(&frame, "non-zero"), 16.0);
    assert_eq!(area(&bow, "non-zero"), 2.0);
    assert_eq!(area(&bow, "positive"), 1.0);
    // auto: even-odd for loops.
    let r = report(&["boolean", s(&frame), s(&far), "--op", "union", "-o", s(&o)]);
    assert_eq!(r["fill_rules"][0], "even-odd");
    assert_eq!(r["num_holes"], 1);
    // Open chains are refused with a clear message.
    let open = write(d.path(), "open.wire", "v 0 0\nv 1 0\nv 1 1\nl 1 2\nl 2 3\n");
    let out = pymesh()
        .args(["boolean", s(&open), s(&far), "--op", "union", "-o", s(&o)])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("do not close into loops"));
}

#[test]
fn corpus_polys() {
    let Some(corpus) = crate::common::corpus() else {
        return;
    };
    let d = tmp();
    let a = corpus.join("planar_2d/A.poly");
    let b = corpus.join("planar_2d/square_circle_hole.poly");
    let o = d.path().join("o.ply");
    let mut areas = Vec::new();
    for op in [
        "union",
        "intersection",
        "difference",
        "symmetric-difference",
    ] {
        let r = report(&["boolean", s(&a), s(&b), "--op", op, "-o", s(&o)]);
        let x = r["area"].as_f64().unwrap();
        assert!(
            (tri_area(&read(&o)) - x).abs() <= 1e-12 * x.abs().max(1.0),
            "{op}"
        );
        areas.push(x);
    }
    // |A ∪ B| + |A ∩ B| = |A| + |B| with |A| = |A − B| + |A ∩ B|; xor = union − intersection.
    let (u, i, dif, x) = (areas[0], areas[1], areas[2], areas[3]);
    assert!((x - (u - i)).abs() <= 1e-12 * u);
    assert!(dif <= u && i <= u);
}

#[test]
fn offset_a_square() {
    let d = tmp();
    let sq = write(
        d.path(),
        "sq.wire",
        "v 0 0\nv 2 0\nv 2 2\nv 0 2\nl 1 2\nl 2 3\nl 3 4\nl 4 1\n",
    );
    let o = d.path().join("o.ply");
    // Outwards: 4 + 8d + πd², less the inscribed disk's shortfall (≤ tol × 2πd).
    let r = report(&[
        "offset",
        s(&sq),
        "-o",
        s(&o),
        "--distance",
        "0.5",
        "--arc-tolerance",
        "1e-4",
    ]);
    let a = r["area"].as_f64().unwrap();
    let exact = 4.0 + 4.0 + std::f64::consts::PI * 0.25;
    assert!(a <= exact && exact - a < 1e-3, "{a}");
    assert!((tri_area(&read(&o)) - a).abs() < 1e-12);
    // Inwards: (2 − 2d)², exactly; to a .wire.
    let w = d.path().join("o.wire");
    let r = report(&["offset", s(&sq), "-o", s(&w), "--distance", "-0.25"]);
    assert!((r["area"].as_f64().unwrap() - 2.25).abs() < 1e-12);
    assert_eq!(r["num_contours"], 1);
}

#[test]
fn two_d_outputs_are_identical_for_any_thread_count() {
    let d = tmp();
    // Two random self-intersecting 300-gons.
    let mut seed = 0x2545_f491_4f6c_dd1du64;
    let mut next = || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut polys = Vec::new();
    for k in 0..2 {
        let mut t = String::new();
        for _ in 0..300 {
            t += &format!("v {} {}\n", next() + 0.3 * k as f64, next());
        }
        for i in 0..300 {
            t += &format!("l {} {}\n", i + 1, (i + 1) % 300 + 1);
        }
        polys.push(write(d.path(), &format!("p{k}.wire"), &t));
    }
    let outs: Vec<Vec<u8>> = ["1", "2"]
        .iter()
        .map(|j| {
            let o = d.path().join(format!("u{j}.ply"));
            ok(&[
                "-j",
                j,
                "boolean",
                s(&polys[0]),
                s(&polys[1]),
                "--op",
                "union",
                "--fill-rule",
                "non-zero",
                "-o",
                s(&o),
            ]);
            std::fs::read(&o).unwrap()
        })
        .collect();
    assert_eq!(outs[0], outs[1]);
}
