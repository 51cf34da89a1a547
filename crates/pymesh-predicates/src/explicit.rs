//! Exact predicates on doubles (Shewchuk's adaptive arithmetic, via the `robust` crate).
//!
//! Each returns the exact sign of a determinant of the input doubles: adaptive
//! floating point that falls back to exact expansions when the fast result is
//! not certain. No epsilon is involved.

use crate::dyadic::Dyadic;
use crate::ring::{Ring, det3, det4, lift3, sub3};
use robust::{Coord, Coord3D};

/// Shewchuk's expansions are exact only while no product overflows or underflows.
/// Inputs whose nonzero magnitudes lie in `[2^-100, 2^101)` keep every product of up
/// to five coordinate differences (and its error terms) inside the double range;
/// others are decided in exact dyadic arithmetic instead (slower, and rare: a mesh
/// in metres at 1e30 or 1e-31).
#[inline]
pub fn in_range(v: &[f64]) -> bool {
    // Branch-free on the biased exponents (923 = 1023 − 100): this runs before
    // every predicate, so it must cost a few integer operations per coordinate.
    let bad = v.iter().fold(0u64, |acc, &x| {
        let bits = x.to_bits() & !(1 << 63);
        let e = bits >> 52;
        acc | (u64::from(bits != 0) & u64::from(e.wrapping_sub(923) > 200))
    });
    bad == 0
}

/// `det` of the rows `p_i − q` (3×3) for exact fallbacks.
fn exact_det3(rows: [[f64; 3]; 3], q: [f64; 3]) -> i8 {
    let q = lift3::<Dyadic>(q);
    let [a, b, c] = rows.map(|r| sub3(&lift3::<Dyadic>(r), &q));
    det3(&a, &b, &c).signum()
}

/// The lifted determinant of incircle (`dim` 2: rows `[p − q, |p − q|²]`, 3×3) or
/// insphere (`dim` 3: 4×4), exactly.
fn exact_lifted(points: &[[f64; 3]], q: [f64; 3], dim: usize) -> i8 {
    let q = lift3::<Dyadic>(q);
    let rows: Vec<[Dyadic; 4]> = points
        .iter()
        .map(|p| {
            let d = sub3(&lift3::<Dyadic>(*p), &q);
            let n = d[0].clone() * d[0].clone()
                + d[1].clone() * d[1].clone()
                + d[2].clone() * d[2].clone();
            if dim == 2 {
                [d[0].clone(), d[1].clone(), n, Dyadic::lift(0.0)]
            } else {
                [d[0].clone(), d[1].clone(), d[2].clone(), n]
            }
        })
        .collect();
    if dim == 2 {
        let r = |i: usize| [rows[i][0].clone(), rows[i][1].clone(), rows[i][2].clone()];
        det3(&r(0), &r(1), &r(2)).signum()
    } else {
        det4(&[
            rows[0].clone(),
            rows[1].clone(),
            rows[2].clone(),
            rows[3].clone(),
        ])
        .signum()
    }
}

/// Sign of the signed area of triangle `(a, b, c)`: +1 counter-clockwise, -1 clockwise, 0 collinear.
pub fn orient2d(a: [f64; 2], b: [f64; 2], c: [f64; 2]) -> i8 {
    if !in_range(&[a[0], a[1], b[0], b[1], c[0], c[1]]) {
        let l = |p: [f64; 2]| [p[0], p[1], 0.0];
        // det [b − a, c − a, e_z] = the 2D orientation.
        return exact_det3([l(b), l(c), [a[0], a[1], 1.0]], l(a));
    }
    let d = robust::orient2d(
        Coord { x: a[0], y: a[1] },
        Coord { x: b[0], y: b[1] },
        Coord { x: c[0], y: c[1] },
    );
    sign(d)
}

/// Where `d` lies relative to the circle through `a, b, c`: +1 strictly inside, -1
/// strictly outside, 0 on it. Any orientation of `(a, b, c)` is accepted (the sign is
/// corrected by the exact [`orient2d`]); collinear `a, b, c` have no circle: `None`.
pub fn incircle(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> Option<i8> {
    let o = orient2d(a, b, c);
    if o == 0 {
        return None;
    }
    if !in_range(&[a[0], a[1], b[0], b[1], c[0], c[1], d[0], d[1]]) {
        let l = |p: [f64; 2]| [p[0], p[1], 0.0];
        // Positive inside for counter-clockwise (a, b, c), as Shewchuk's.
        return Some(o * exact_lifted(&[l(a), l(b), l(c)], l(d), 2));
    }
    let c2 = |p: [f64; 2]| Coord { x: p[0], y: p[1] };
    // Shewchuk's incircle is positive inside for counter-clockwise (a, b, c).
    Some(o * sign(robust::incircle(c2(a), c2(b), c2(c), c2(d))))
}

/// Sign of `det(b - a, c - a, d - a)`: +1 when tet `(a, b, c, d)` has positive
/// volume (PyMesh's orientation), -1 when inverted, 0 when the points are coplanar.
///
/// (Shewchuk's `orient3d` has the opposite sign convention; this flips it.)
pub fn orient3d(a: [f64; 3], b: [f64; 3], c: [f64; 3], d: [f64; 3]) -> i8 {
    if !in_range(&[a, b, c, d].concat()) {
        return exact_det3([b, c, d], a);
    }
    let c3 = |p: [f64; 3]| Coord3D {
        x: p[0],
        y: p[1],
        z: p[2],
    };
    -sign(robust::orient3d(c3(a), c3(b), c3(c), c3(d)))
}

/// Where `e` lies relative to the sphere through `a, b, c, d`: +1 strictly inside,
/// -1 strictly outside, 0 on it (the five points are cospherical). Exact.
///
/// Any orientation of `(a, b, c, d)` is accepted (the sign is corrected by the exact
/// [`orient3d`]); when the four points are coplanar they have no circumsphere and
/// the answer is `None`.
pub fn insphere(a: [f64; 3], b: [f64; 3], c: [f64; 3], d: [f64; 3], e: [f64; 3]) -> Option<i8> {
    let o = orient3d(a, b, c, d);
    if o == 0 {
        return None;
    }
    if !in_range(&[a, b, c, d, e].concat()) {
        // Rows p − e for p = a..d: positive when e is inside for positive (a, b, c, d)
        // in our orientation (det [b − a, c − a, d − a] > 0): the lifted determinant
        // is then negative, hence the sign flip.
        return Some(-o * exact_lifted(&[a, b, c, d], e, 3));
    }
    let c3 = |p: [f64; 3]| Coord3D {
        x: p[0],
        y: p[1],
        z: p[2],
    };
    // Shewchuk's insphere is positive inside for his positive orientation, which is
    // our negative one (see `orient3d`).
    Some(-o * sign(robust::insphere(c3(a), c3(b), c3(c), c3(d), c3(e))))
}

/// Whether three 3D points are exactly collinear.
///
/// Points are collinear in 3D iff their projections onto the three coordinate
/// planes are all collinear, so three exact 2D predicates decide it.
pub fn collinear3d(a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> bool {
    let p = |v: [f64; 3], i: usize, j: usize| [v[i], v[j]];
    [(0, 1), (1, 2), (0, 2)]
        .iter()
        .all(|&(i, j)| orient2d(p(a, i, j), p(b, i, j), p(c, i, j)) == 0)
}

fn sign(d: f64) -> i8 {
    if d > 0.0 {
        1
    } else if d < 0.0 {
        -1
    } else {
        0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pymesh_oracles() {
        // PyMesh test_predicates: orient_2D positive for CCW.
        assert_eq!(orient2d([0., 0.], [1., 0.], [0., 1.]), 1);
        assert_eq!(orient2d([0., 0.], [0., 1.], [1., 0.]), -1);
        assert_eq!(orient2d([0., 0.], [1., 1.], [2., 2.]), 0);
        let o = [0., 0., 0.];
        assert_eq!(orient3d(o, [1., 0., 0.], [0., 1., 0.], [0., 0., 1.]), 1);
        assert_eq!(orient3d(o, [0., 1., 0.], [1., 0., 0.], [0., 0., 1.]), -1);
        assert_eq!(orient3d(o, [1., 0., 0.], [0., 1., 0.], [1., 1., 0.]), 0);
    }

    #[test]
    fn incircle_either_orientation() {
        let (a, b, c) = ([0., 0.], [1., 0.], [0., 1.]);
        for (p, q) in [(b, c), (c, b)] {
            assert_eq!(incircle(a, p, q, [0.5, 0.4]), Some(1));
            assert_eq!(incircle(a, p, q, [2., 2.]), Some(-1));
            assert_eq!(incircle(a, p, q, [1., 1.]), Some(0));
        }
        assert_eq!(incircle(a, b, [2., 0.], c), None);
    }

    #[test]
    fn insphere_either_orientation() {
        let (a, b, c, d) = ([0., 0., 0.], [1., 0., 0.], [0., 1., 0.], [0., 0., 1.]);
        for (p, q) in [(b, c), (c, b)] {
            // Circumsphere: centre (0.5, 0.5, 0.5), radius^2 0.75.
            assert_eq!(insphere(a, p, q, d, [0.25, 0.25, 0.25]), Some(1));
            assert_eq!(insphere(a, p, q, d, [2., 2., 2.]), Some(-1));
            assert_eq!(insphere(a, p, q, d, [1., 1., 1.]), Some(0));
            assert_eq!(insphere(a, p, q, d, [1., 1., 0.]), Some(0));
        }
        assert_eq!(insphere(a, b, c, [1., 1., 0.], d), None);
    }

    #[test]
    fn exact_near_degenerate() {
        // 0.1 + 0.2 style rounding must not fool the predicate.
        let a = [0.1, 0.1, 0.1];
        let b = [0.2, 0.2, 0.2];
        let c = [
            0.30000000000000004,
            0.30000000000000004,
            0.30000000000000004,
        ];
        assert!(collinear3d(a, b, c));
        let c2 = [0.3, 0.30000000000000004, 0.3];
        assert!(!collinear3d(a, b, c2));
    }
}

#[cfg(test)]
mod range_tests {
    use super::*;

    /// Far outside Shewchuk's safe range (products overflow or underflow), the
    /// exact fallback gives the signs the same configurations have at unit scale.
    #[test]
    fn huge_and_tiny_coordinates() {
        for s in [1e300, 1e-300, 1e150, 1e-160, 1.0] {
            let p2 = |x: f64, y: f64| [x * s, y * s];
            assert_eq!(orient2d(p2(0., 0.), p2(1., 0.), p2(0., 1.)), 1, "{s}");
            assert_eq!(orient2d(p2(0., 0.), p2(1., 1.), p2(2., 2.)), 0, "{s}");
            assert_eq!(orient2d(p2(0., 0.), p2(0., 1.), p2(1., 0.)), -1, "{s}");
            let (a, b, c) = (p2(0., 0.), p2(1., 0.), p2(0., 1.));
            assert_eq!(incircle(a, b, c, p2(0.5, 0.4)), Some(1), "{s}");
            assert_eq!(incircle(a, c, b, p2(2., 2.)), Some(-1), "{s}");
            assert_eq!(incircle(a, b, c, p2(1., 1.)), Some(0), "{s}");
            let p3 = |x: f64, y: f64, z: f64| [x * s, y * s, z * s];
            let o = p3(0., 0., 0.);
            let (x, y, z) = (p3(1., 0., 0.), p3(0., 1., 0.), p3(0., 0., 1.));
            assert_eq!(orient3d(o, x, y, z), 1, "{s}");
            assert_eq!(orient3d(o, y, x, z), -1, "{s}");
            assert_eq!(orient3d(o, x, y, p3(1., 1., 0.)), 0, "{s}");
            assert_eq!(insphere(o, x, y, z, p3(0.2, 0.2, 0.2)), Some(1), "{s}");
            assert_eq!(insphere(o, y, x, z, p3(0.2, 0.2, 0.2)), Some(1), "{s}");
            assert_eq!(insphere(o, x, y, z, p3(2., 2., 2.)), Some(-1), "{s}");
            assert_eq!(insphere(o, x, y, z, p3(1., 1., 0.)), Some(0), "{s}");
        }
    }
}
