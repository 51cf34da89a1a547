//! Triangulations of generated PSLGs, checked by measurement: every segment is a union
//! of output edges, holes are empty, regions carry their attributes and bounds, the
//! minimum angle holds away from small input angles, and refinement ends.

use std::collections::HashSet;

use pymesh_triangle::pred::min_angle_deg;
use pymesh_triangle::{Region, Triangle, TriangleOutput};

type P = [f64; 2];

fn on_segment(a: P, b: P, q: P) -> Option<f64> {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let l2 = dx * dx + dy * dy;
    let t = ((q[0] - a[0]) * dx + (q[1] - a[1]) * dy) / l2;
    let cross = ((q[0] - a[0]) * dy - (q[1] - a[1]) * dx).abs() / l2.sqrt();
    (cross <= 1e-9 * l2.sqrt() && t > -1e-12 && t < 1.0 + 1e-12).then_some(t)
}

/// Every input segment is a chain of output edges through the output vertices on it.
pub fn assert_conforms(input: &Triangle, out: &TriangleOutput) {
    let edges: HashSet<(u32, u32)> = out
        .faces
        .iter()
        .flat_map(|f| (0..3).map(move |k| (f[k].min(f[(k + 1) % 3]), f[k].max(f[(k + 1) % 3]))))
        .collect();
    for (s, &[a, b]) in input.segments.iter().enumerate() {
        let (pa, pb) = (input.points[a as usize], input.points[b as usize]);
        if pa == pb {
            continue;
        }
        let mut on: Vec<(f64, u32)> = out
            .vertices
            .iter()
            .enumerate()
            .filter_map(|(i, &q)| on_segment(pa, pb, q).map(|t| (t, i as u32)))
            .collect();
        on.sort_by(|x, y| x.0.total_cmp(&y.0));
        assert!(
            on.len() >= 2,
            "segment {s}: its ends are not output vertices"
        );
        assert!(
            on[0].0.abs() < 1e-12 && (on[on.len() - 1].0 - 1.0).abs() < 1e-12,
            "segment {s}: ends missing"
        );
        for w in on.windows(2) {
            let e = (w[0].1.min(w[1].1), w[0].1.max(w[1].1));
            assert!(
                edges.contains(&e),
                "segment {s}: piece {:?} is not an output edge",
                e
            );
        }
    }
}

fn centroid(out: &TriangleOutput, f: &[u32; 3]) -> P {
    let p = f.map(|i| out.vertices[i as usize]);
    [
        (p[0][0] + p[1][0] + p[2][0]) / 3.0,
        (p[0][1] + p[1][1] + p[2][1]) / 3.0,
    ]
}

fn inside_polygon(poly: &[P], q: P) -> bool {
    let mut c = false;
    for i in 0..poly.len() {
        let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
        if (a[1] > q[1]) != (b[1] > q[1])
            && q[0] < a[0] + (q[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0])
        {
            c = !c;
        }
    }
    c
}

fn area(out: &TriangleOutput, f: &[u32; 3]) -> f64 {
    let p = f.map(|i| out.vertices[i as usize]);
    0.5 * ((p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]))
}

fn min_angle(out: &TriangleOutput) -> f64 {
    out.faces
        .iter()
        .map(|f| {
            min_angle_deg(
                out.vertices[f[0] as usize],
                out.vertices[f[1] as usize],
                out.vertices[f[2] as usize],
            )
        })
        .fold(f64::INFINITY, f64::min)
}

fn add_loop(t: &mut Triangle, pts: &[P]) {
    let base = t.points.len() as u32;
    t.points.extend_from_slice(pts);
    let n = pts.len() as u32;
    for i in 0..n {
        t.segments.push([base + i, base + (i + 1) % n]);
    }
}

fn square(c: P, h: f64) -> Vec<P> {
    vec![
        [c[0] - h, c[1] - h],
        [c[0] + h, c[1] - h],
        [c[0] + h, c[1] + h],
        [c[0] - h, c[1] + h],
    ]
}

fn circle(c: P, r: f64, n: usize) -> Vec<P> {
    (0..n)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / n as f64;
            [c[0] + r * a.cos(), c[1] + r * a.sin()]
        })
        .collect()
}

#[test]
fn pymesh_test_triangle_cases() {
    // tests/test_triangle.py: 4 corner points → 4 v / 2 f.
    let t = Triangle {
        points: square([0.5, 0.5], 0.5),
        min_angle: 0.0,
        ..Triangle::default()
    };
    let o = t.run().unwrap();
    assert_eq!((o.vertices.len(), o.faces.len()), (4, 2));
    // Unit square with 2 crossing diagonal segments → 5 v / 4 f.
    let mut t = Triangle {
        points: square([0.5, 0.5], 0.5),
        min_angle: 0.0,
        ..Triangle::default()
    };
    t.segments = vec![[0, 2], [1, 3]];
    t.keep_convex_hull = true; // no segment bounds the square: its hull is the domain
    let o = t.run().unwrap();
    assert_eq!((o.vertices.len(), o.faces.len()), (5, 4));
    assert_eq!(o.info.num_segment_crossings, 1);
    // (0,0),(1,0),(0.1,0.1),(0,1): the hull → 4 v / 3 f.
    let t = Triangle {
        points: vec![[0.0, 0.0], [1.0, 0.0], [0.1, 0.1], [0.0, 1.0]],
        min_angle: 0.0,
        ..Triangle::default()
    };
    let o = t.run().unwrap();
    assert_eq!((o.vertices.len(), o.faces.len()), (4, 3));
}

#[test]
fn square_with_hole_by_seed_and_by_winding() {
    for auto in [false, true] {
        let mut t = Triangle::default();
        add_loop(&mut t, &square([0.0, 0.0], 2.0));
        let mut hole = square([0.0, 0.0], 1.0);
        hole.reverse(); // clockwise: winding 0 inside
        add_loop(&mut t, &hole);
        if auto {
            t.auto_hole_detection = true;
        } else {
            t.holes = vec![[0.0, 0.0]];
        }
        t.max_area = Some(0.05);
        let o = t.run().unwrap();
        assert_conforms(&t, &o);
        for f in &o.faces {
            let c = centroid(&o, f);
            assert!(
                !inside_polygon(&square([0.0, 0.0], 1.0), c),
                "triangle in the hole"
            );
            assert!(area(&o, f) <= 0.05 + 1e-15);
            assert!(area(&o, f) > 0.0);
        }
        let total: f64 = o.faces.iter().map(|f| area(&o, f)).sum();
        assert!((total - 12.0).abs() < 1e-9, "{total}");
        assert!(min_angle(&o) >= 20.0, "{}", min_angle(&o));
    }
}

#[test]
fn nested_holes_and_regions_with_bounds() {
    // Outer square, a hole ring (square 3 minus square 2), an island inside it with its own region.
    let mut t = Triangle::default();
    add_loop(&mut t, &square([0.0, 0.0], 4.0));
    add_loop(&mut t, &square([0.0, 0.0], 3.0));
    add_loop(&mut t, &square([0.0, 0.0], 2.0));
    add_loop(&mut t, &circle([0.0, 0.0], 1.0, 24));
    t.holes = vec![[2.5, 0.0]];
    t.regions = vec![
        Region {
            point: [3.5, 0.0],
            attribute: 1.0,
            max_area: Some(0.2),
        },
        Region {
            point: [1.5, 0.0],
            attribute: 2.0,
            max_area: Some(0.02),
        },
        Region {
            point: [0.0, 0.0],
            attribute: 3.0,
            max_area: None,
        },
    ];
    t.min_angle = 30.0;
    let o = t.run().unwrap();
    assert_conforms(&t, &o);
    let regions = o.regions.as_ref().unwrap();
    for (f, &r) in o.faces.iter().zip(regions) {
        let c = centroid(&o, f);
        let outer = !inside_polygon(&square([0.0, 0.0], 3.0), c);
        let ring = inside_polygon(&square([0.0, 0.0], 3.0), c)
            && !inside_polygon(&square([0.0, 0.0], 2.0), c);
        let disk = inside_polygon(&circle([0.0, 0.0], 1.0, 24), c);
        assert!(!ring, "a triangle in the hole");
        let want = if outer {
            1.0
        } else if disk {
            3.0
        } else {
            2.0
        };
        assert_eq!(r, want, "centroid {c:?}");
        let bound = if outer {
            0.2
        } else if disk {
            f64::INFINITY
        } else {
            0.02
        };
        assert!(area(&o, f) <= bound);
    }
    assert!(min_angle(&o) >= 30.0, "{}", min_angle(&o));
    assert_eq!(o.info.num_triangles_below_min_angle, 0);
}

#[test]
fn collinear_and_duplicated_points() {
    let mut t = Triangle::default();
    // A square whose sides carry collinear points, plus duplicates of corners and of a mid point.
    let mut pts = Vec::new();
    for i in 0..10 {
        pts.push([i as f64 / 10.0, 0.0]);
    }
    for i in 0..10 {
        pts.push([1.0, i as f64 / 10.0]);
    }
    for i in 0..10 {
        pts.push([1.0 - i as f64 / 10.0, 1.0]);
    }
    for i in 0..10 {
        pts.push([0.0, 1.0 - i as f64 / 10.0]);
    }
    add_loop(&mut t, &pts);
    t.points
        .extend([[0.0, 0.0], [1.0, 1.0], [0.5, 0.5], [0.5, 0.5]]);
    // A segment over collinear vertices and through a duplicate.
    t.segments.push([0, 20]);
    t.segments.push([42, 43]);
    let o = t.run().unwrap();
    assert_conforms(&t, &o);
    assert_eq!(o.info.num_duplicated_points, 3);
    assert!(min_angle(&o) >= 20.0);
}

/// Two segments from the origin at `deg` degrees, closed by an arc-like polyline.
fn wedge(deg: f64) -> Triangle {
    let a = deg.to_radians();
    let mut pts = vec![[0.0, 0.0], [1.0, 0.0]];
    for k in 1..8 {
        let b = a * k as f64 / 8.0;
        pts.push([b.cos(), b.sin()]);
    }
    pts.push([a.cos(), a.sin()]);
    let mut t = Triangle::default();
    add_loop(&mut t, &pts);
    // A box around it, so the wedge's apex is interior to the domain too.
    add_loop(&mut t, &square([0.0, 0.0], 2.0));
    t
}

#[test]
fn small_input_angles_terminate_and_keep_the_bound_elsewhere() {
    for deg in [1.0, 5.0, 10.0] {
        for min in [20.0, 20.7] {
            let mut t = wedge(deg);
            t.min_angle = min;
            let o = t.run().unwrap();
            assert_conforms(&t, &o);
            assert!(!o.info.steiner_cap_reached, "{deg}° at {min}: cap reached");
            assert!(
                o.info
                    .small_input_angles
                    .iter()
                    .any(|s| (s.angle - deg).abs() < 1e-6),
                "{:?}",
                o.info.small_input_angles
            );
            // Triangles below the bound sit at the apex's two segments.
            let apex_segs = [
                [0.0, 0.0, 1.0, 0.0],
                [0.0, 0.0, deg.to_radians().cos(), deg.to_radians().sin()],
            ];
            for f in &o.faces {
                let p = f.map(|i| o.vertices[i as usize]);
                if min_angle_deg(p[0], p[1], p[2]) >= min {
                    continue;
                }
                let on = p
                    .iter()
                    .filter(|q| {
                        apex_segs
                            .iter()
                            .any(|s| on_segment([s[0], s[1]], [s[2], s[3]], **q).is_some())
                    })
                    .count();
                assert!(
                    on >= 2,
                    "{deg}°/{min}: a bad triangle {p:?} away from the small angle"
                );
            }
        }
    }
}

#[test]
fn refinement_reaches_33_degrees_on_a_disk_with_a_hole() {
    let mut t = Triangle::default();
    add_loop(&mut t, &circle([0.0, 0.0], 1.0, 64));
    let mut h = circle([0.3, 0.1], 0.3, 32);
    h.reverse();
    add_loop(&mut t, &h);
    t.auto_hole_detection = true;
    t.min_angle = 33.0;
    let o = t.run().unwrap();
    assert_conforms(&t, &o);
    assert!(min_angle(&o) >= 33.0, "{}", min_angle(&o));
}

#[test]
fn no_boundary_split_keeps_segments_whole() {
    let mut t = Triangle::default();
    add_loop(&mut t, &square([0.0, 0.0], 1.0));
    t.split_boundary = false;
    t.max_area = Some(0.01);
    let o = t.run().unwrap();
    assert_eq!(o.info.num_segment_splits, 0);
    assert_conforms(&t, &o);
    let on_boundary = o
        .vertices
        .iter()
        .filter(|p| p[0].abs() == 1.0 || p[1].abs() == 1.0)
        .count();
    assert_eq!(on_boundary, 4);
}

#[test]
fn steiner_cap_is_honoured() {
    let mut t = Triangle::default();
    add_loop(&mut t, &square([0.0, 0.0], 1.0));
    t.max_area = Some(1e-4);
    t.max_num_steiner_points = Some(50);
    let o = t.run().unwrap();
    assert_eq!(o.info.num_steiner_points, 50);
    assert!(o.info.steiner_cap_reached);
}

#[test]
fn refining_an_existing_triangulation_keeps_its_area() {
    let t = Triangle {
        points: vec![[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [0.0, 1.0], [1.0, 0.5]],
        triangles: vec![[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4]],
        max_areas: vec![0.01, 1.0, 1.0, 1.0],
        ..Triangle::default()
    };
    let o = t.run().unwrap();
    let total: f64 = o.faces.iter().map(|f| area(&o, f)).sum();
    assert!((total - 2.0).abs() < 1e-12);
    // The first input triangle got the fine bound.
    let small = o.faces.iter().filter(|f| {
        let c = centroid(&o, f);
        c[1] < 0.5 * c[0].min(2.0 - c[0])
    });
    assert!(small.clone().count() > 20);
    assert!(small.into_iter().all(|f| area(&o, f) <= 0.01));
}

#[test]
fn voronoi_of_points() {
    let mut s = 11u64;
    let mut r = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    let pts: Vec<P> = (0..200).map(|_| [r(), r()]).collect();
    let t = Triangle {
        points: pts,
        min_angle: 0.0,
        voronoi: true,
        ..Triangle::default()
    };
    let o = t.run().unwrap();
    let v = o.voronoi.unwrap();
    assert_eq!(v.vertices.len(), o.faces.len());
    let rays = v.edges.iter().filter(|e| e[1] < 0).count();
    let finite = v.edges.len() - rays;
    // Euler: edges = 3n - 3 - h, of which h are hull (rays).
    assert_eq!(finite + 2 * rays, 3 * 200 - 3);
}

#[test]
fn bad_input_is_an_error() {
    let t = Triangle {
        points: vec![[0.0, 0.0], [1.0, 0.0]],
        segments: vec![[0, 5]],
        ..Triangle::default()
    };
    assert!(t.run().is_err());
    let t = Triangle {
        points: vec![[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]],
        ..Triangle::default()
    };
    assert!(matches!(
        t.run(),
        Err(pymesh_triangle::TriangleError::Degenerate(_))
    ));
    let t = Triangle {
        points: vec![[0.0, f64::NAN], [1.0, 0.0], [2.0, 1.0]],
        ..Triangle::default()
    };
    assert!(t.run().is_err());
}
