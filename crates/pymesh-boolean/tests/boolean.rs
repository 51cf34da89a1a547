//! Booleans: PyMesh's test_boolean oracles (counts, flags, bounding boxes) and
//! closed-form volumes.

mod common;
use common::*;
use pymesh_boolean::{BooleanOp, boolean};
use pymesh_core::Mesh;
use pymesh_core::topology::surface_checks;

use BooleanOp::*;

struct Flags {
    v: usize,
    f: usize,
    closed: bool,
    manifold: bool,
    components: usize,
}

fn flags(m: &Mesh) -> Flags {
    let c = surface_checks(m);
    Flags {
        v: m.num_vertices(),
        f: m.num_faces(),
        closed: c.closed,
        manifold: c.edge_manifold && c.vertex_manifold,
        components: vertex_components(m),
    }
}

fn run(a: &Mesh, b: &Mesh, op: BooleanOp) -> Mesh {
    let (m, _) = boolean(a, b, op).unwrap();
    // Every output face is oriented and attributed.
    let src = m.attribute("source").unwrap();
    let sf = m.attribute("source_face").unwrap();
    for (s, f) in src.values.iter().zip(&sf.values) {
        let expect = if (*f as usize) < a.num_faces() {
            0.0
        } else {
            1.0
        };
        assert_eq!(*s, expect);
    }
    m
}

fn check(m: &Mesh, v: usize, f: usize, closed: bool, manifold: bool, comps: usize) {
    let x = flags(m);
    assert_eq!(
        (x.v, x.f, x.closed, x.manifold, x.components),
        (v, f, closed, manifold, comps)
    );
}

#[test]
fn simple_intersection() {
    let a = cube([0.0; 3], [2.0; 3]);
    let b = cube([1.0; 3], [3.0; 3]);
    let i = run(&a, &b, Intersection);
    check(&i, 8, 12, true, true, 1);
    assert_eq!(bbox(&i), ([1.0; 3], [2.0; 3]));
    assert!((volume(&i) - 1.0).abs() < 1e-12);
    let u = run(&a, &b, Union);
    check(&u, 20, 36, true, true, 1);
    assert!((volume(&u) - 15.0).abs() < 1e-12);
    let d = run(&a, &b, Difference);
    check(&d, 14, 24, true, true, 1);
    assert!((volume(&d) - 7.0).abs() < 1e-12);
    let s = run(&a, &b, SymmetricDifference);
    let x = flags(&s);
    assert_eq!(
        (x.v, x.f, x.closed, x.manifold, x.components),
        (22, 48, true, false, 1)
    );
    assert!((volume(&s) - 14.0).abs() < 1e-12);
}

#[test]
fn separated_shapes() {
    let a = cube([0.0; 3], [1.0; 3]);
    let b = cube([2.0; 3], [3.0; 3]);
    check(&run(&a, &b, Intersection), 0, 0, true, true, 0);
    check(&run(&a, &b, Union), 16, 24, true, true, 2);
    let d = run(&a, &b, Difference);
    assert_eq!(bbox(&d), ([0.0; 3], [1.0; 3]));
    assert_eq!(flags(&d).components, 1);
    check(&run(&a, &b, SymmetricDifference), 16, 24, true, true, 2);
}

#[test]
fn touching_boxes() {
    let a = cube([0.0; 3], [1.0; 3]);
    // Corner.
    let b = cube([1.0; 3], [3.0; 3]);
    assert_eq!(run(&a, &b, Intersection).num_faces(), 0);
    check(&run(&a, &b, Union), 15, 24, true, false, 1);
    let d = run(&a, &b, Difference);
    assert_eq!(bbox(&d), ([0.0; 3], [1.0; 3]));
    assert!(flags(&d).manifold);
    check(&run(&a, &b, SymmetricDifference), 15, 24, true, false, 1);
    // Edge.
    let b = cube([0.0, 1.0, 1.0], [1.0, 2.0, 2.0]);
    assert_eq!(run(&a, &b, Intersection).num_faces(), 0);
    check(&run(&a, &b, Union), 14, 24, true, false, 1);
    check(&run(&a, &b, SymmetricDifference), 14, 24, true, false, 1);
    assert_eq!(bbox(&run(&a, &b, Difference)), ([0.0; 3], [1.0; 3]));
    // Face.
    let b = cube([0.0, 0.0, 1.0], [1.0, 1.0, 2.0]);
    assert_eq!(run(&a, &b, Intersection).num_faces(), 0);
    let u = run(&a, &b, Union);
    check(&u, 12, 20, true, true, 1);
    assert!((volume(&u) - 2.0).abs() < 1e-12);
    check(&run(&a, &b, SymmetricDifference), 12, 20, true, true, 1);
    assert_eq!(bbox(&run(&a, &b, Difference)), ([0.0; 3], [1.0; 3]));
    // Touching boxes of different sizes: empty intersections, closed manifold unions.
    for b in [
        cube([0.0, 1.0, 1.0], [2.0, 2.0, 2.0]),
        cube([0.25, 0.25, 1.0], [0.75, 0.75, 2.0]),
    ] {
        let i = run(&a, &b, Intersection);
        assert_eq!(i.num_faces(), 0);
        let u = run(&a, &b, Union);
        let x = flags(&u);
        assert!(x.closed);
        assert!((volume(&u) - (1.0 + volume(&b))).abs() < 1e-12);
    }
}

#[test]
fn epsilon_overlaps_are_exact() {
    let a = cube([0.0; 3], [1.0; 3]);
    let e = f64::EPSILON;
    for lo in [
        [1.0 - e, 1.0 - e, 1.0 - e],
        [0.0, 1.0 - e, 1.0 - e],
        [0.0, 0.0, 1.0 - e],
    ] {
        let hi = [0, 1, 2].map(|k| if lo[k] == 0.0 { 1.0 } else { lo[k] + 1.0 });
        let b = cube(lo, hi);
        // PyMesh asserts non-empty, closed, manifold, one component and the bbox.
        let i = run(&a, &b, Intersection);
        let f = flags(&i);
        assert!(
            f.f > 0 && f.closed && f.manifold && f.components == 1,
            "{lo:?}"
        );
        let (blo, bhi) = bbox(&i);
        assert_eq!(blo, lo);
        assert_eq!(bhi, [1.0; 3]);
    }
}

#[test]
fn nested_boxes() {
    let inner = cube([0.0; 3], [1.0; 3]);
    let outer = cube([-1.0; 3], [2.0; 3]);
    assert_eq!(
        bbox(&run(&inner, &outer, Intersection)),
        ([0.0; 3], [1.0; 3])
    );
    assert_eq!(bbox(&run(&inner, &outer, Union)), ([-1.0; 3], [2.0; 3]));
    assert_eq!(run(&inner, &outer, Difference).num_faces(), 0);
    let d = run(&outer, &inner, Difference);
    check(&d, 16, 24, true, true, 2);
    assert!((volume(&d) - 26.0).abs() < 1e-12);
    check(
        &run(&inner, &outer, SymmetricDifference),
        16,
        24,
        true,
        true,
        2,
    );
}

#[test]
fn cross_union() {
    let x = cube([-2.0, -1.0, -1.0], [2.0, 1.0, 1.0]);
    let y = cube([-1.0, -2.0, -1.0], [1.0, 2.0, 1.0]);
    let z = cube([-1.0, -1.0, -2.0], [1.0, 1.0, 2.0]);
    let xy = run(&x, &y, Union);
    let xyz = boolean(&xy, &z, Union).unwrap().0;
    let f = flags(&xyz);
    assert!(f.closed && f.manifold);
    assert_eq!(f.components, 1);
    assert_eq!(bbox(&xyz), ([-2.0; 3], [2.0; 3]));
    // 3 bars of 16 minus the overlaps: 3·16 − 3·8 + 8 = 32.
    assert!((volume(&xyz) - 32.0).abs() < 1e-12);
}

#[test]
fn rotated_unions_are_closed_manifolds() {
    let b = cube([-1.0; 3], [1.0; 3]);
    for (axis, angle) in [
        ([0.0, 0.0, 1.0], std::f64::consts::FRAC_PI_4),
        ([1.0, 1.0, 0.0], 0.5),
        ([1.0, 2.0, 3.0], 1e-4),
    ] {
        let r = map(&b, rotate(axis, angle));
        let u = run(&b, &r, Union);
        let f = flags(&u);
        assert!(f.closed && f.manifold, "{axis:?} {angle}");
        assert_eq!(f.components, 1);
        let i = run(&b, &r, Intersection);
        let f = flags(&i);
        assert!(f.closed && f.manifold, "{axis:?} {angle}");
        let (vu, vi) = (volume(&u), volume(&i));
        // Inclusion–exclusion: |A ∪ B| + |A ∩ B| = |A| + |B|.
        assert!((vu + vi - 16.0).abs() < 1e-9, "{vu} + {vi}");
    }
}

#[test]
fn icosphere_difference() {
    let a = icosphere(1.0, [0.0; 3], 3);
    let b = icosphere(1.0, [0.3, 0.2, 0.1], 3);
    let d = run(&a, &b, Difference);
    let f = flags(&d);
    assert!(f.closed && f.manifold);
    let (va, vi) = (volume(&a), volume(&run(&a, &b, Intersection)));
    assert!((volume(&d) - (va - vi)).abs() < 1e-9);
}

#[test]
fn rotated_touches_match_pymesh() {
    let unit = cube([0.0; 3], [1.0; 3]);
    let place = |axis: [f64; 3], angle: f64| {
        let r = rotate(axis, angle);
        map(&unit, move |p| {
            let q = r(p);
            [q[0] + 0.5, q[1] + 0.5, q[2] + 1.0]
        })
    };
    // face_corner_touch: the copy turned so that its diagonal (1,1,1) points up, its
    // lowest corner on the top face at (0.5, 0.5, 1).
    let corner = place([1.0, -1.0, 0.0], (1.0 / 3f64.sqrt()).acos());
    let u = run(&unit, &corner, Union);
    let f = flags(&u);
    assert_eq!(
        (f.v, f.f, f.closed, f.manifold, f.components),
        (16, 26, true, false, 1)
    );
    // face_edge_touch: turned so that (1,0,1) points up, its lowest edge on the top face.
    let edge = place([0.0, -1.0, 0.0], std::f64::consts::FRAC_PI_4);
    let u = run(&unit, &edge, Union);
    let f = flags(&u);
    assert_eq!(
        (f.v, f.f, f.closed, f.manifold, f.components),
        (17, 30, true, false, 1)
    );
}

#[test]
fn huge_and_tiny_scales() {
    // Shewchuk's arithmetic overflows or underflows far from unit scale; the
    // predicates then decide exactly in big integers, and the results scale.
    for s in [1e200, 1e-200, 1e300] {
        let a = map(&cube([0.0; 3], [2.0; 3]), |p| p.map(|x| x * s));
        let b = map(&cube([1.0; 3], [3.0; 3]), |p| p.map(|x| x * s));
        let i = run(&a, &b, Intersection);
        check(&i, 8, 12, true, true, 1);
        assert_eq!(bbox(&i), ([s; 3], [2.0 * s; 3]));
        check(&run(&a, &b, Union), 20, 36, true, true, 1);
    }
    // Beyond ~1e307 the far points of the rays would overflow: a clear error.
    let a = map(&cube([0.0; 3], [1.0; 3]), |p| p.map(|x| x * 1.5e308));
    let b = cube([0.0; 3], [1.0; 3]);
    assert!(matches!(
        boolean(&a, &b, Union),
        Err(pymesh_boolean::BooleanError::OutOfRange(_))
    ));
}
