//! `triangulate`: corpus and generated PSLGs, checked by measurement — segments are
//! unions of output edges, holes are empty, regions carry their attributes and bounds,
//! the minimum angle holds away from small input angles; Voronoi output; errors.

use std::collections::HashSet;
use std::path::Path;

use crate::common::{corpus, pymesh, read, report, s, tmp};

type P = [f64; 2];

fn pts(m: &pymesh_core::Mesh) -> Vec<P> {
    m.vertices.chunks(m.dim).map(|c| [c[0], c[1]]).collect()
}

fn faces(m: &pymesh_core::Mesh) -> Vec<[u32; 3]> {
    m.faces.chunks(3).map(|f| [f[0], f[1], f[2]]).collect()
}

fn min_angle(p: [P; 3]) -> f64 {
    let ang = |a: P, b: P, c: P| {
        let (u, v) = ([b[0] - a[0], b[1] - a[1]], [c[0] - a[0], c[1] - a[1]]);
        let cr = (u[0] * v[1] - u[1] * v[0]).abs();
        cr.atan2(u[0] * v[0] + u[1] * v[1]).to_degrees()
    };
    ang(p[0], p[1], p[2])
        .min(ang(p[1], p[2], p[0]))
        .min(ang(p[2], p[0], p[1]))
}

fn area(p: [P; 3]) -> f64 {
    0.5 * ((p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]))
}

fn contains(p: [P; 3], q: P) -> bool {
    let o = |a: P, b: P| (b[0] - a[0]) * (q[1] - a[1]) - (b[1] - a[1]) * (q[0] - a[0]);
    o(p[0], p[1]) > 0.0 && o(p[1], p[2]) > 0.0 && o(p[2], p[0]) > 0.0
}

/// Every segment `a → b` of `plc` is a chain of output edges through the output
/// vertices lying on it.
fn assert_conforms(plc: &pymesh_core::Plc, m: &pymesh_core::Mesh) {
    let v = pts(m);
    let edges: HashSet<(u32, u32)> = faces(m)
        .iter()
        .flat_map(|f| (0..3).map(move |k| (f[k].min(f[(k + 1) % 3]), f[k].max(f[(k + 1) % 3]))))
        .collect();
    for (k, sg) in plc.segments.chunks(2).enumerate() {
        let a = [
            plc.points[2 * sg[0] as usize],
            plc.points[2 * sg[0] as usize + 1],
        ];
        let b = [
            plc.points[2 * sg[1] as usize],
            plc.points[2 * sg[1] as usize + 1],
        ];
        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
        let l2 = dx * dx + dy * dy;
        if l2 == 0.0 {
            continue;
        }
        let mut on: Vec<(f64, u32)> = v
            .iter()
            .enumerate()
            .filter_map(|(i, q)| {
                let t = ((q[0] - a[0]) * dx + (q[1] - a[1]) * dy) / l2;
                let d = ((q[0] - a[0]) * dy - (q[1] - a[1]) * dx).abs() / l2.sqrt();
                (d <= 1e-9 * l2.sqrt() && t > -1e-12 && t < 1.0 + 1e-12).then_some((t, i as u32))
            })
            .collect();
        on.sort_by(|x, y| x.0.total_cmp(&y.0));
        assert!(
            on.len() >= 2 && on[0].0.abs() < 1e-12 && (on[on.len() - 1].0 - 1.0).abs() < 1e-12,
            "segment {k}: ends"
        );
        for w in on.windows(2) {
            assert!(
                edges.contains(&(w[0].1.min(w[1].1), w[0].1.max(w[1].1))),
                "segment {k} is not a union of edges"
            );
        }
    }
}

fn read_plc(path: &Path) -> pymesh_core::Plc {
    let bytes = std::fs::read(path).unwrap();
    match pymesh_io::read(
        &bytes,
        pymesh_io::Format::Poly,
        &Default::default(),
        &pymesh_io::no_siblings,
    )
    .unwrap()
    .0
    {
        pymesh_io::Data::Plc(p) => p,
        _ => panic!("not a PLC"),
    }
}

/// Triangulates `poly` at `angle`, checks conformity, empty holes and the angle bound.
fn check_poly(poly: &Path, angle: f64, extra: &[&str]) -> serde_json::Value {
    let d = tmp();
    let out = d.path().join("out.ply");
    let a = angle.to_string();
    let mut args = vec!["triangulate", s(poly), "-o", s(&out), "--min-angle", &a];
    args.extend_from_slice(extra);
    let r = report(&args);
    let m = read(&out);
    let plc = read_plc(poly);
    assert_conforms(&plc, &m);
    let v = pts(&m);
    for f in faces(&m) {
        let p = f.map(|i| v[i as usize]);
        assert!(area(p) > 0.0, "inverted or flat triangle");
        for h in plc.holes.chunks(2) {
            assert!(
                !contains(p, [h[0], h[1]]),
                "a triangle covers hole seed {h:?}"
            );
        }
    }
    let below = faces(&m)
        .iter()
        .filter(|f| min_angle(f.map(|i| v[i as usize])) < angle - 1e-9)
        .count();
    assert_eq!(r["num_triangles_below_min_angle"], below);
    if r["small_input_angles"].as_array().unwrap().is_empty() {
        assert_eq!(below, 0, "{}: angle {angle}", poly.display());
    }
    assert!(r["min_angle"].as_f64().unwrap() >= angle || below > 0);
    assert_eq!(r["steiner_cap_reached"], false);
    r
}

#[test]
fn corpus_pslgs_conform_and_hold_20_and_33_degrees() {
    let Some(dir) = corpus() else { return };
    for name in ["A.poly", "square_circle_hole.poly"] {
        let p = dir.join("planar_2d").join(name);
        for angle in [20.0, 33.0] {
            let r = check_poly(&p, angle, &[]);
            assert!(r["num_faces"].as_u64().unwrap() > 0);
            assert_eq!(r["num_holes_removed"], 1, "{name}");
        }
        check_poly(&p, 20.7, &["--max-area", "0.01"]);
    }
}

fn write(dir: &Path, name: &str, text: &str) -> std::path::PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// Nested squares: outer region (attribute 1, bound 0.1), a hole ring, an island
/// (attribute 2, bound 0.01); collinear points on the outer sides, a duplicated point.
const NESTED: &str = "\
# nested holes and regions
15 2 0 1
1 -4 -4 1
2 4 -4 1
3 4 4 1
4 -4 4 1
5 -3 -3 0
6 3 -3 0
7 3 3 0
8 -3 3 0
9 -2 -2 0
10 2 -2 0
11 2 2 0
12 -2 2 0
13 0 -4 1
14 4 0 1
15 4 0 1
12 1
1 1 13 5
2 13 2 5
3 2 14 5
4 15 3 5
5 3 4 5
6 4 1 5
7 5 6 0
8 6 7 0
9 7 8 0
10 8 5 0
11 9 10 0
12 10 11 0
1
1 2.5 0
2
1 3.5 0 1 0.1
2 0 0 2 0.01
";

#[test]
fn generated_nested_holes_regions_and_markers() {
    let d = tmp();
    // The island needs its last side.
    let text = NESTED
        .replace("12 1\n", "13 1\n")
        .replace("1\n1 2.5 0\n", "13 11 12 0\n1\n1 2.5 0\n");
    let text = text
        .replace("13 11 12 0\n", "13 11 12 0\n14 12 9 0\n")
        .replace("13 1\n", "14 1\n");
    let poly = write(d.path(), "nested.poly", &text);
    let out = d.path().join("nested.ply");
    let r = report(&["triangulate", s(&poly), "-o", s(&out), "--min-angle", "25"]);
    assert_eq!(r["num_duplicated_points"], 1);
    assert_eq!(r["num_regions_applied"], 2);
    let m = read(&out);
    let region = m
        .attribute("face_region")
        .or(m.attribute("region"))
        .expect("region attribute")
        .values
        .clone();
    let markers = m.attribute("face_edge_marker").expect("edge markers");
    assert_eq!(markers.width, 3);
    let v = pts(&m);
    let plc = read_plc(&poly);
    assert_conforms(&plc, &m);
    let mut outer_marker_edges = 0;
    for (k, f) in faces(&m).iter().enumerate() {
        let p = f.map(|i| v[i as usize]);
        let c = [
            (p[0][0] + p[1][0] + p[2][0]) / 3.0,
            (p[0][1] + p[1][1] + p[2][1]) / 3.0,
        ];
        let r = c[0].abs().max(c[1].abs());
        assert!(
            !(2.0..3.0).contains(&r),
            "a triangle in the hole ring at {c:?}"
        );
        let (want, bound) = if r > 3.0 { (1.0, 0.1) } else { (2.0, 0.01) };
        assert_eq!(region[k], want);
        assert!(area(p) <= bound * (1.0 + 1e-12));
        assert!(min_angle(p) >= 25.0);
        outer_marker_edges += (0..3).filter(|&j| markers.values[3 * k + j] == 5.0).count();
    }
    assert!(outer_marker_edges >= 6, "outer segments carry marker 5");
}

/// A wedge of `deg` degrees at the origin inside a box, as a .poly.
fn wedge(deg: f64) -> String {
    let a = deg.to_radians();
    let mut p = vec![[0.0, 0.0], [1.0, 0.0]];
    for k in 1..8 {
        let b = a * f64::from(k) / 8.0;
        p.push([b.cos(), b.sin()]);
    }
    p.push([a.cos(), a.sin()]);
    let n = p.len();
    p.extend([[-2.0, -2.0], [2.0, -2.0], [2.0, 2.0], [-2.0, 2.0]]);
    let mut t = format!("{} 2 0 0\n", p.len());
    for (i, q) in p.iter().enumerate() {
        t += &format!("{} {} {}\n", i + 1, q[0], q[1]);
    }
    t += &format!("{} 0\n", n + 4);
    for i in 0..n {
        t += &format!("{} {} {}\n", i + 1, i + 1, (i + 1) % n + 1);
    }
    for i in 0..4 {
        t += &format!("{} {} {}\n", n + i + 1, n + i + 1, n + (i + 1) % 4 + 1);
    }
    t + "0\n"
}

#[test]
fn segments_at_1_5_10_degrees_terminate() {
    let d = tmp();
    for deg in [1.0, 5.0, 10.0] {
        let poly = write(d.path(), &format!("w{deg}.poly"), &wedge(deg));
        for angle in [20.0, 20.7] {
            let r = check_poly(&poly, angle, &[]);
            let small = r["small_input_angles"].as_array().unwrap();
            assert!(
                small
                    .iter()
                    .any(|s| (s["angle"].as_f64().unwrap() - deg).abs() < 1e-6),
                "{small:?}"
            );
        }
    }
}

#[test]
fn points_voronoi_and_determinism() {
    let d = tmp();
    let mut text = String::from("200 2 0 0\n");
    let mut x = 1u64;
    for i in 0..200 {
        x = x
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let a = (x >> 11) as f64 / (1u64 << 53) as f64;
        x = x
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        let b = (x >> 11) as f64 / (1u64 << 53) as f64;
        text += &format!("{} {a} {b}\n", i + 1);
    }
    let node = write(d.path(), "p.node", &text);
    let (o1, o2) = (d.path().join("a.ply"), d.path().join("b.ply"));
    let vor = d.path().join("v.json");
    let r = report(&[
        "triangulate",
        s(&node),
        "-o",
        s(&o1),
        "--min-angle",
        "0",
        "--voronoi",
        s(&vor),
        "-j",
        "1",
    ]);
    report(&[
        "triangulate",
        s(&node),
        "-o",
        s(&o2),
        "--min-angle",
        "0",
        "-j",
        "2",
    ]);
    assert_eq!(std::fs::read(&o1).unwrap(), std::fs::read(&o2).unwrap());
    assert_eq!(r["num_vertices"], 200);
    let v: serde_json::Value = serde_json::from_slice(&std::fs::read(&vor).unwrap()).unwrap();
    let nf = r["num_faces"].as_u64().unwrap() as usize;
    assert_eq!(v["voronoi_vertices"].as_array().unwrap().len(), nf);
    let edges = v["voronoi_edges"].as_array().unwrap();
    let rays = edges.iter().filter(|e| e[1] == -1).count();
    assert_eq!(edges.len() - rays + 2 * rays, 3 * 200 - 3);
}

#[test]
fn bad_input_exits_2_with_the_line() {
    let d = tmp();
    let poly = write(
        d.path(),
        "bad.poly",
        "3 2 0 0\n1 0 0\n2 1 0\n3 0 x\n0 0\n0\n",
    );
    let out = pymesh()
        .args(["triangulate", s(&poly), "-o", s(&d.path().join("o.ply"))])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.starts_with("pymesh: error: ") && err.contains(":4:"),
        "{err}"
    );
    let line = write(
        d.path(),
        "line.poly",
        "3 2 0 0\n1 0 0\n2 1 0\n3 2 0\n0 0\n0\n",
    );
    let out = pymesh()
        .args(["triangulate", s(&line), "-o", s(&d.path().join("o.ply"))])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("collinear"));
    assert!(!d.path().join("o.ply").exists());
}

/// Area of a triangle mesh (2D: signed; 3D: unsigned).
fn mesh_area(m: &pymesh_core::Mesh) -> f64 {
    m.faces
        .chunks(3)
        .map(|t| {
            let p = |i: usize| -> [f64; 3] {
                let v = m.dim * t[i] as usize;
                let z = if m.dim == 3 { m.vertices[v + 2] } else { 0.0 };
                [m.vertices[v], m.vertices[v + 1], z]
            };
            let (a, b, c) = (p(0), p(1), p(2));
            let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
            let w = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
            let n = [
                u[1] * w[2] - u[2] * w[1],
                u[2] * w[0] - u[0] * w[2],
                u[0] * w[1] - u[1] * w[0],
            ];
            if m.dim == 2 {
                n[2] / 2.0
            } else {
                (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt() / 2.0
            }
        })
        .sum()
}

/// The 2D box [0, 2] × [0, 1] (two triangles) as `dir/sq.ply`.
fn box_2x1(dir: &std::path::Path) -> std::path::PathBuf {
    let sq = dir.join("sq.ply");
    crate::common::ok(&[
        "generate",
        "box",
        "--box-min",
        "0",
        "0",
        "--box-max",
        "2",
        "1",
        "-o",
        crate::common::s(&sq),
    ]);
    sq
}

#[test]
fn retriangulate_keeps_the_area_and_refines() {
    let d = crate::common::tmp();
    let s = crate::common::s;
    // PyMesh's test: more triangles, same total area; a 2D box and a tilted planar
    // quad in 3D (x + y + z = 1), returned in its plane.
    let sq = box_2x1(d.path());
    let quad = d.path().join("quad.obj");
    std::fs::write(
        &quad,
        "v 1 0 0\nv 0 1 0\nv -1 2 0\nv 0 0 1\nf 1 2 4\nf 2 3 4\n",
    )
    .unwrap();
    for (input, bound) in [(&sq, 0.05), (&quad, 0.02)] {
        let before = crate::common::read(input);
        let o = d.path().join("o.ply");
        let r = crate::common::report(&[
            "retriangulate",
            s(input),
            "-o",
            s(&o),
            "--max-area",
            &bound.to_string(),
        ]);
        assert_eq!(r["command"], "retriangulate");
        let m = crate::common::read(&o);
        assert!(m.num_faces() > before.num_faces());
        let (a0, a1) = (mesh_area(&before), mesh_area(&m));
        assert!(
            (a0 - a1).abs() <= 1e-12 * a0,
            "{}: {a0} vs {a1}",
            input.display()
        );
        // Every triangle within the bound (area in the plane).
        let each = m.faces.len() / 3;
        assert!(a1 / each as f64 <= bound);
        if m.dim == 3 {
            for v in m.vertices.chunks(3) {
                assert!(
                    (v[0] + v[1] + v[2] - 1.0).abs() < 1e-12,
                    "off the plane: {v:?}"
                );
            }
        }
    }
    // No Steiner points: the vertices stay the input's.
    let o = d.path().join("n.ply");
    let r = crate::common::report(&[
        "retriangulate",
        s(&sq),
        "-o",
        s(&o),
        "-a",
        "0.05",
        "--no-steiner-points",
    ]);
    assert_eq!(r["num_steiner_points"], 0);
    // A point set is not a mesh to retriangulate.
    let pts = d.path().join("p.xyz.dmat");
    std::fs::write(&pts, "2 3\n0 1 0\n0 0 1\n").unwrap();
    let out = crate::common::pymesh()
        .args(["retriangulate", s(&pts), "-o", s(&o), "-a", "1"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn retriangulate_boundary_sizing_grades_the_triangles() {
    let d = crate::common::tmp();
    let s = crate::common::s;
    // refine_triangulation.py's rule on the 2 × 1 box: tol = √5 / 20, target edges
    // from 0.1·tol at the boundary to tol a tol away from it.
    let sq = box_2x1(d.path());
    let o = d.path().join("g.ply");
    let r = crate::common::report(&["retriangulate", s(&sq), "-o", s(&o), "--boundary-sizing"]);
    let tol = 5f64.sqrt() / 20.0;
    assert_eq!(r["sizing"]["tolerance"], tol);
    assert_eq!(r["sizing"]["num_boundary_edges"], 4);
    assert_eq!(r["sizing"]["num_oversized"], 0);
    let m = crate::common::read(&o);
    assert!((mesh_area(&m) - 2.0).abs() < 1e-12);
    let eq = |l: f64| 0.25 * 3f64.sqrt() * l * l;
    // Triangles whose centroid is within 0.1·tol of the boundary are at most the
    // smallest bound; some away from it are much larger.
    let (mut near, mut far): (f64, f64) = (0.0, 0.0);
    for t in m.faces.chunks(3) {
        let p = |i: usize| {
            [
                m.vertices[2 * t[i] as usize],
                m.vertices[2 * t[i] as usize + 1],
            ]
        };
        let (a, b, c) = (p(0), p(1), p(2));
        let area = 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])).abs();
        let g = [(a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0];
        let dist = g[0].min(2.0 - g[0]).min(g[1]).min(1.0 - g[1]);
        if dist <= 0.1 * tol {
            near = near.max(area);
            assert!(area <= eq(0.1 * tol) * (1.0 + 1e-12), "{area}");
        } else if dist >= tol {
            far = far.max(area);
        }
    }
    assert!(near > 0.0 && far > 20.0 * near, "{near} {far}");
    // --tolerance sets the scale; --max-area alone stays required otherwise.
    let r = crate::common::report(&[
        "retriangulate",
        s(&sq),
        "-o",
        s(&o),
        "--boundary-sizing",
        "--tolerance",
        "0.2",
    ]);
    assert_eq!(r["sizing"]["tolerance"], 0.2);
    let out = crate::common::pymesh()
        .args(["retriangulate", s(&sq), "-o", s(&o)])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let out = crate::common::pymesh()
        .args([
            "retriangulate",
            s(&sq),
            "-o",
            s(&o),
            "--boundary-sizing",
            "--tolerance",
            "-1",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
}
