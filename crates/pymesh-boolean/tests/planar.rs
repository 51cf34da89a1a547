//! Exact 2D booleans: closed-form areas, fill rules, holes, self-intersecting and
//! touching inputs, degenerate overlaps, triangulated output.

use pymesh_boolean::CsgTree;
use pymesh_boolean::planar::{FillRule, Loops, boolean_2d, triangulate_contours};

fn poly(points: &[[f64; 2]]) -> Loops {
    Loops {
        points: points.to_vec(),
        loops: vec![(0..points.len() as u32).collect()],
    }
}

fn square(x0: f64, y0: f64, s: f64) -> Vec<[f64; 2]> {
    vec![[x0, y0], [x0 + s, y0], [x0 + s, y0 + s], [x0, y0 + s]]
}

fn op(name: &str) -> CsgTree {
    let (a, b) = (CsgTree::Operand(0), CsgTree::Operand(1));
    match name {
        "union" => CsgTree::Union(vec![a, b]),
        "intersection" => CsgTree::Intersection(vec![a, b]),
        "difference" => CsgTree::Difference(Box::new(a), Box::new(b)),
        _ => CsgTree::SymmetricDifference(Box::new(a), Box::new(b)),
    }
}

fn area_of(a: &Loops, b: &Loops, name: &str, fill: FillRule) -> f64 {
    let c = boolean_2d(&[a, b], &[fill, fill], &op(name)).unwrap();
    let m = triangulate_contours(&c).unwrap();
    // The triangulation covers exactly the contours' area.
    let tri: f64 = m
        .faces
        .chunks(3)
        .map(|t| {
            let p = |i: usize| {
                [
                    m.vertices[2 * t[i] as usize],
                    m.vertices[2 * t[i] as usize + 1],
                ]
            };
            let (a, b, c) = (p(0), p(1), p(2));
            ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) / 2.0
        })
        .sum();
    assert!(tri > 0.0 || c.contours.is_empty());
    assert!(
        (tri - c.area()).abs() <= 1e-12 * c.area().abs().max(1e-300),
        "{tri} vs {}",
        c.area()
    );
    c.area()
}

#[test]
fn overlapping_squares() {
    let a = poly(&square(0.0, 0.0, 2.0));
    let b = poly(&square(1.0, 1.0, 2.0));
    let f = FillRule::NonZero;
    assert_eq!(area_of(&a, &b, "union", f), 7.0);
    assert_eq!(area_of(&a, &b, "intersection", f), 1.0);
    assert_eq!(area_of(&a, &b, "difference", f), 3.0);
    assert_eq!(area_of(&a, &b, "xor", f), 6.0);
    let c = boolean_2d(&[&a, &b], &[f, f], &op("union")).unwrap();
    assert_eq!(c.contours.len(), 1);
    assert_eq!(c.contours[0].len(), 8);
    assert_eq!(
        c.num_new_points, 0,
        "the crossings (2, 1) and (1, 2) are doubles"
    );
}

#[test]
fn rotated_square_exact_areas() {
    // A unit square rotated by 0.3 about (t, t): the crossings are not doubles; the
    // areas add up as inclusion–exclusion says, to rounding of the output points.
    let a = poly(&square(0.0, 0.0, 1.0));
    let (t, (s, c)) = (0.123_456_789_012_3, 0.3f64.sin_cos());
    let b = poly(
        &square(0.0, 0.0, 1.0)
            .iter()
            .map(|p| [t + c * p[0] - s * p[1], t + s * p[0] + c * p[1]])
            .collect::<Vec<_>>(),
    );
    let f = FillRule::NonZero;
    let (u, i) = (
        area_of(&a, &b, "union", f),
        area_of(&a, &b, "intersection", f),
    );
    let (d, x) = (area_of(&a, &b, "difference", f), area_of(&a, &b, "xor", f));
    let ab = 1.0 + 1.0;
    assert!((u + i - ab).abs() < 1e-15);
    assert!((d - (1.0 - i)).abs() < 1e-15);
    assert!((x - (u - i)).abs() < 1e-15);
    // Input corners are kept exactly: (0, 0) and (1, 0) are corners of the union.
    let cu = boolean_2d(&[&a, &b], &[f, f], &op("union")).unwrap();
    assert!(cu.points.contains(&[0.0, 0.0]) && cu.points.contains(&[1.0, 0.0]));
    assert!(cu.num_new_points > 0);
}

#[test]
fn holes_and_fill_rules() {
    // An outer square with an inner one: even-odd makes a hole whatever the
    // orientation; non-zero only when the inner loop runs the other way.
    let mut l = poly(&square(0.0, 0.0, 4.0));
    let n = l.points.len() as u32;
    l.points.extend(square(1.0, 1.0, 2.0));
    l.loops.push((n..n + 4).collect());
    let empty = Loops::default();
    let area = |l: &Loops, f| area_of(l, &empty, "union", f);
    assert_eq!(area(&l, FillRule::EvenOdd), 12.0);
    assert_eq!(area(&l, FillRule::NonZero), 16.0);
    assert_eq!(area(&l, FillRule::Positive), 16.0);
    assert_eq!(area(&l, FillRule::Negative), 0.0);
    l.loops[1].reverse();
    assert_eq!(area(&l, FillRule::NonZero), 12.0);
    let c = boolean_2d(&[&l, &empty], &[FillRule::NonZero; 2], &op("union")).unwrap();
    assert_eq!(c.contours.len(), 2, "an outer contour and a hole");
    // A square crossing the hole: union fills part of it.
    let b = poly(&square(2.0, 2.0, 4.0));
    assert_eq!(
        area_of(&l, &b, "union", FillRule::NonZero),
        16.0 - 4.0 + 16.0 - 4.0 + 1.0
    );
}

#[test]
fn self_intersecting_bowtie_and_star() {
    // A bow-tie: two triangles of opposite orientation; non-zero and even-odd both
    // fill both, positive only one.
    let bow = poly(&[[0.0, 0.0], [2.0, 2.0], [2.0, 0.0], [0.0, 2.0]]);
    let empty = Loops::default();
    assert_eq!(area_of(&bow, &empty, "union", FillRule::NonZero), 2.0);
    assert_eq!(area_of(&bow, &empty, "union", FillRule::EvenOdd), 2.0);
    assert_eq!(area_of(&bow, &empty, "union", FillRule::Positive), 1.0);
    // A pentagram: the centre pentagon has winding number 2.
    let star: Vec<[f64; 2]> = (0..5)
        .map(|i| {
            let a = std::f64::consts::FRAC_PI_2 + (2 * i) as f64 * 2.0 * std::f64::consts::PI / 5.0;
            [a.cos(), a.sin()]
        })
        .collect();
    let s = poly(&star);
    let nz = area_of(&s, &empty, "union", FillRule::NonZero);
    let eo = area_of(&s, &empty, "union", FillRule::EvenOdd);
    assert!(nz > eo && eo > 0.0);
    // The pentagon's area is the difference.
    let inner_r = (0.2 * std::f64::consts::PI).cos() / (0.4 * std::f64::consts::PI).cos();
    let pent = 2.5 * (1.0 / inner_r).powi(2) * (0.4 * std::f64::consts::PI).sin();
    assert!(((nz - eo) - pent).abs() < 1e-12, "{} vs {pent}", nz - eo);
}

#[test]
fn touching_and_coincident() {
    let a = poly(&square(0.0, 0.0, 1.0));
    let f = FillRule::NonZero;
    // Sharing an edge: union is one square of area 2, intersection empty.
    let b = poly(&square(1.0, 0.0, 1.0));
    assert_eq!(area_of(&a, &b, "union", f), 2.0);
    let cu = boolean_2d(&[&a, &b], &[f, f], &op("union")).unwrap();
    assert_eq!(cu.contours.len(), 1);
    assert_eq!(area_of(&a, &b, "intersection", f), 0.0);
    // Touching at a corner: two contours meeting at one point.
    let b = poly(&square(1.0, 1.0, 1.0));
    let cu = boolean_2d(&[&a, &b], &[f, f], &op("union")).unwrap();
    assert_eq!(cu.contours.len(), 2);
    assert_eq!(cu.area(), 2.0);
    // Identical squares: union = intersection = the square, xor empty.
    assert_eq!(area_of(&a, &a, "union", f), 1.0);
    assert_eq!(area_of(&a, &a, "intersection", f), 1.0);
    assert_eq!(area_of(&a, &a, "xor", f), 0.0);
    // Partly overlapping edges and a T-junction.
    let b = poly(&[[0.5, 1.0], [0.75, 1.0], [0.75, 2.0], [0.5, 2.0]]);
    assert_eq!(area_of(&a, &b, "union", f), 1.25);
    // One ulp of overlap.
    let e = f64::EPSILON;
    let b = poly(&square(1.0 - e, 0.0, 1.0));
    let i = area_of(&a, &b, "intersection", f);
    assert!(i > 0.0 && i <= 2.0 * e);
}

#[test]
fn nested_pieces_find_their_face() {
    // A square inside the hole of a frame inside a bigger square: windings 1, 0, 1.
    let mut l = poly(&square(0.0, 0.0, 10.0));
    let mut add = |pts: Vec<[f64; 2]>, rev: bool| {
        let n = l.points.len() as u32;
        l.points.extend(pts);
        let mut lp: Vec<u32> = (n..n + 4).collect();
        if rev {
            lp.reverse();
        }
        l.loops.push(lp);
    };
    add(square(2.0, 2.0, 6.0), true);
    add(square(4.0, 4.0, 2.0), false);
    let empty = Loops::default();
    assert_eq!(
        area_of(&l, &empty, "union", FillRule::NonZero),
        100.0 - 36.0 + 4.0
    );
    // Intersect with a square covering the middle only.
    let b = poly(&square(3.0, 3.0, 4.0));
    assert_eq!(area_of(&l, &b, "intersection", FillRule::NonZero), 4.0);
    assert_eq!(
        area_of(&l, &b, "union", FillRule::NonZero),
        100.0 - 36.0 + 16.0
    );
}

#[test]
fn offsets_of_a_square() {
    use pymesh_boolean::planar::offset;
    let sq = poly(&square(0.0, 0.0, 2.0));
    let pi = std::f64::consts::PI;
    // Outwards by d: s² + 4sd + πd² (the disk's inscribed polygon loses at most
    // tol × its perimeter); inwards: (s − 2d)².
    for (d, tol) in [(0.5, 1e-3), (0.1, 1e-5)] {
        let c = offset(&sq, FillRule::NonZero, d, Some(tol)).unwrap();
        let exact = 4.0 + 8.0 * d + pi * d * d;
        assert!(
            c.area() <= exact && exact - c.area() <= 2.0 * pi * d * tol * 1.01,
            "{d}"
        );
        assert_eq!(c.contours.len(), 1);
        let c = offset(&sq, FillRule::NonZero, -d, Some(tol)).unwrap();
        assert!(
            (c.area() - (2.0 - 2.0 * d).powi(2)).abs() < 1e-12,
            "{d}: {}",
            c.area()
        );
    }
    // Inwards past the middle: nothing left.
    assert!(
        offset(&sq, FillRule::NonZero, -1.5, None)
            .unwrap()
            .contours
            .is_empty()
    );
    // Zero: the region itself.
    assert_eq!(
        offset(&sq, FillRule::NonZero, 0.0, None).unwrap().area(),
        4.0
    );
}
