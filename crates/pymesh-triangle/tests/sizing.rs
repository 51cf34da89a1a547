//! PyMesh's refine_triangulation.py rule: small triangles at the boundary, larger inside.

use pymesh_triangle::sizing::{BoundarySizing, boundary_edges};
use pymesh_triangle::{Triangle, refine_by_boundary_distance};

fn area(p: &[[f64; 2]], f: &[u32; 3]) -> f64 {
    let (a, b, c) = (p[f[0] as usize], p[f[1] as usize], p[f[2] as usize]);
    0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]))
}

/// An L-shaped domain of 6 triangles (a non-convex boundary).
fn l_shape() -> Triangle {
    Triangle {
        points: vec![
            [0.0, 0.0],
            [2.0, 0.0],
            [2.0, 1.0],
            [1.0, 1.0],
            [1.0, 2.0],
            [0.0, 2.0],
            [1.0, 0.0],
            [0.0, 1.0],
        ],
        triangles: vec![
            [0, 6, 3],
            [0, 3, 7],
            [6, 1, 2],
            [6, 2, 3],
            [7, 3, 4],
            [7, 4, 5],
        ],
        ..Triangle::default()
    }
}

#[test]
fn sizing_grades_from_the_boundary_and_keeps_the_domain() {
    let t = l_shape();
    let (out, info) = refine_by_boundary_distance(&t, None).unwrap();
    let tol = 8f64.sqrt() / 20.0;
    assert_eq!(info.tolerance, tol);
    assert_eq!(info.num_oversized, 0, "{info:?}");
    assert_eq!(info.num_boundary_edges, 8);
    // The area is kept, every triangle is counter-clockwise.
    let total: f64 = out.faces.iter().map(|f| area(&out.vertices, f)).sum();
    assert!((total - 3.0).abs() < 1e-12, "{total}");
    assert!(out.faces.iter().all(|f| area(&out.vertices, f) > 0.0));
    // Every triangle meets the bound of the metric at its centroid.
    let edges = boundary_edges(&t.triangles);
    let sizing = BoundarySizing::new(
        edges
            .iter()
            .map(|e| [t.points[e[0] as usize], t.points[e[1] as usize]])
            .collect(),
        tol,
    );
    let eq = |l: f64| 0.25 * 3f64.sqrt() * l * l;
    let mut near_max: f64 = 0.0;
    let mut far_max: f64 = 0.0;
    for f in &out.faces {
        let [p, q, r] = f.map(|v| out.vertices[v as usize]);
        let b = sizing.triangle_bound(p, q, r);
        let a = area(&out.vertices, f);
        assert!(a <= b, "area {a} > bound {b}");
        if b == eq(0.1 * tol) {
            near_max = near_max.max(a);
        } else if b == eq(tol) {
            far_max = far_max.max(a);
        }
    }
    // Graded: triangles at the boundary are bounded by the 0.1·tol edge, those a tol
    // away from it are larger by far.
    assert!(near_max > 0.0 && near_max <= eq(0.1 * tol));
    assert!(far_max > 10.0 * near_max, "{far_max} vs {near_max}");
    // The minimum-angle bound still holds (no input angle is below 20°... the L's
    // reflex corner is 270°, its others 90°).
    assert!(out.info.min_angle >= 20.0, "{}", out.info.min_angle);
    // Input points are kept, in order.
    assert_eq!(&out.source_vertex[..8], &[0, 1, 2, 3, 4, 5, 6, 7]);
    assert_eq!(
        out.info.num_steiner_points,
        out.vertices.len() - t.points.len()
    );
}

#[test]
fn sizing_errors_are_typed() {
    let mut t = l_shape();
    assert!(refine_by_boundary_distance(&t, Some(0.0)).is_err());
    assert!(refine_by_boundary_distance(&t, Some(f64::NAN)).is_err());
    t.triangles.clear();
    assert!(refine_by_boundary_distance(&t, None).is_err());
}

/// Refining with per-triangle bounds twice keeps the domain: every edge of the input
/// becomes a segment, interior ones in both directions, so no winding number flips and
/// no triangle is taken for a hole (a second pass lost a quarter of the L before).
#[test]
fn per_triangle_bounds_keep_the_domain_over_passes() {
    let mut t = l_shape();
    t.max_areas = vec![0.01; 6];
    let out = t.run().unwrap();
    let a1: f64 = out.faces.iter().map(|f| area(&out.vertices, f)).sum();
    let mut t2 = l_shape();
    t2.max_areas = vec![0.001; out.faces.len()];
    t2.points = out.vertices;
    t2.triangles = out.faces;
    let out2 = t2.run().unwrap();
    let a2: f64 = out2.faces.iter().map(|f| area(&out2.vertices, f)).sum();
    assert!(
        (a1 - 3.0).abs() < 1e-12 && (a2 - 3.0).abs() < 1e-12,
        "{a1} {a2}"
    );
    assert!(out2.faces.iter().all(|f| area(&out2.vertices, f) <= 0.001));
}
