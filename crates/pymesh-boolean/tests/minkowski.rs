//! Minkowski sums: PyMesh's test_minkowski_sum cases and closed-form volumes.

mod common;
use common::*;
use pymesh_boolean::{BooleanError, detect_self_intersection, minkowski_sum};
use pymesh_core::Mesh;
use pymesh_core::topology::surface_checks;

fn check_solid(m: &Mesh) {
    let c = surface_checks(m);
    assert!(c.closed && c.oriented, "not a closed oriented surface");
    assert_eq!(detect_self_intersection(m).unwrap().pairs.len(), 0);
}

/// Volume of the unit cube swept along `d`: 1 + |d_x| + |d_y| + |d_z| (a zonotope).
fn swept_cube_volume(d: [f64; 3]) -> f64 {
    1.0 + d[0].abs() + d[1].abs() + d[2].abs()
}

#[test]
fn box_plus_segment() {
    let b = cube([0.0; 3], [1.0; 3]);
    let (m, info) = minkowski_sum(&b, &[[0.0; 3], [1.0, 1.0, 1.0]]).unwrap();
    check_solid(&m);
    assert_eq!(bbox(&m), ([0.0; 3], [2.0; 3]));
    assert_eq!(vertex_components(&m), 1);
    assert!((volume(&m) - 4.0).abs() <= 1e-12 * 4.0);
    assert_eq!(info.num_thin_prisms_skipped, 0);
    // Other directions, negative components too.
    for d in [[0.5, -0.25, 2.0], [-3.0, 0.0, 0.0], [0.3, 0.7, -0.1]] {
        let (m, _) = minkowski_sum(&b, &[[0.0; 3], d]).unwrap();
        check_solid(&m);
        let v = swept_cube_volume(d);
        assert!((volume(&m) - v).abs() <= 1e-12 * v, "{d:?}: {}", volume(&m));
        let lo = [0, 1, 2].map(|k| d[k].min(0.0));
        let hi = [0, 1, 2].map(|k| 1.0 + d[k].max(0.0));
        assert_eq!(bbox(&m), (lo, hi));
    }
}

#[test]
fn degenerate_segments() {
    let b = cube([0.0; 3], [1.0; 3]);
    // PyMesh: a 1e-12 segment and a (100, 1e-3, 0) one stay closed and oriented, the
    // box grows by exactly the segment.
    for d in [[1e-12, 1e-12, 1e-12], [100.0, 1e-3, 0.0]] {
        let (m, _) = minkowski_sum(&b, &[[0.0; 3], d]).unwrap();
        check_solid(&m);
        assert_eq!(bbox(&m), ([0.0; 3], [1.0 + d[0], 1.0 + d[1], 1.0 + d[2]]));
        let v = swept_cube_volume(d);
        assert!((volume(&m) - v).abs() <= 1e-12 * v);
    }
}

#[test]
fn chain_paths() {
    let b = cube([0.0; 3], [1.0; 3]);
    let path = [[0.0; 3], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [1.0, 1.0, 1.0]];
    let (m, _) = minkowski_sum(&b, &path).unwrap();
    check_solid(&m);
    assert_eq!(vertex_components(&m), 1);
    // Three unit sweeps along the axes, each adding 1: a staircase of volume 4.
    assert!((volume(&m) - 4.0).abs() <= 1e-12 * 4.0);
    // A sphere along a bent path: closed, no self-intersections, one component.
    let s = icosphere(0.5, [0.0; 3], 2);
    let (m, _) = minkowski_sum(&s, &[[0.0; 3], [1.0, 0.2, 0.0], [1.3, 1.0, 0.4]]).unwrap();
    check_solid(&m);
    assert_eq!(vertex_components(&m), 1);
    // A single node translates.
    let (m, _) = minkowski_sum(&b, &[[2.0, 0.0, 0.0]]).unwrap();
    assert_eq!(bbox(&m), ([2.0, 0.0, 0.0], [3.0, 1.0, 1.0]));
}

#[test]
fn inside_out_and_bad_inputs() {
    let mut b = cube([0.0; 3], [1.0; 3]);
    for f in b.faces.chunks_mut(3) {
        f.swap(1, 2);
    }
    let (m, info) = minkowski_sum(&b, &[[0.0; 3], [1.0, 0.0, 0.0]]).unwrap();
    assert!(info.flipped_input);
    assert!((volume(&m) - 2.0).abs() < 1e-12);
    b.faces.truncate(b.faces.len() - 3);
    assert!(matches!(
        minkowski_sum(&b, &[[0.0; 3]]),
        Err(BooleanError::NotClosed(_))
    ));
    let c = cube([0.0; 3], [1.0; 3]);
    assert_eq!(minkowski_sum(&c, &[]).unwrap_err(), BooleanError::EmptyPath);
}
