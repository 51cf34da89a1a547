//! Exact predicates on doubles (Shewchuk 1997, "Adaptive precision floating-point
//! arithmetic and fast robust geometric predicates", through the `robust` crate) and the
//! few exact comparisons the kernel needs. Inputs are checked beforehand to lie within
//! ±1e150 (see `crate::input`), where the adaptive predicates are exact.

use robust::Coord;

/// A 2D point.
pub type P2 = [f64; 2];

#[inline(always)]
fn c(p: P2) -> Coord<f64> {
    Coord { x: p[0], y: p[1] }
}

/// Twice the signed area of `(a, b, c)`, with an exact sign: > 0 counter-clockwise.
#[inline(always)]
pub fn orient(a: P2, b: P2, p: P2) -> f64 {
    robust::orient2d(c(a), c(b), c(p))
}

/// > 0 when `d` is strictly inside the circle through counter-clockwise `a, b, c`.
#[inline(always)]
pub fn incircle(a: P2, b: P2, cc: P2, d: P2) -> f64 {
    robust::incircle(c(a), c(b), c(cc), c(d))
}

/// Whether `p`, collinear with `a` and `b`, lies strictly between them (exact).
#[inline]
pub fn strictly_between(a: P2, b: P2, p: P2) -> bool {
    if a[0] != b[0] {
        (a[0] < p[0] && p[0] < b[0]) || (b[0] < p[0] && p[0] < a[0])
    } else {
        (a[1] < p[1] && p[1] < b[1]) || (b[1] < p[1] && p[1] < a[1])
    }
}

/// Squared distance.
#[inline(always)]
pub fn dist2(a: P2, b: P2) -> f64 {
    let (x, y) = (a[0] - b[0], a[1] - b[1]);
    x * x + y * y
}

/// The circumcentre of `(a, b, c)` (rounded; used only as a Steiner point).
#[inline]
pub fn circumcenter(a: P2, b: P2, c: P2) -> P2 {
    // Relative to a, for accuracy (Shewchuk's formulation).
    let (bx, by) = (b[0] - a[0], b[1] - a[1]);
    let (cx, cy) = (c[0] - a[0], c[1] - a[1]);
    let d = 2.0 * (bx * cy - by * cx);
    let b2 = bx * bx + by * by;
    let c2 = cx * cx + cy * cy;
    [
        a[0] + (cy * b2 - by * c2) / d,
        a[1] + (bx * c2 - cx * b2) / d,
    ]
}

/// The smallest angle of a triangle, in degrees (0 for a degenerate one).
pub fn min_angle_deg(a: P2, b: P2, c: P2) -> f64 {
    let l = [dist2(b, c), dist2(c, a), dist2(a, b)];
    let area2 = ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])).abs();
    // The smallest angle is opposite the shortest edge: sin = area2 / (|e1| |e2|).
    let (mut lo, mut i) = (l[0], 0);
    for (k, &x) in l.iter().enumerate().skip(1) {
        if x < lo {
            lo = x;
            i = k;
        }
    }
    let prod = (l[(i + 1) % 3] * l[(i + 2) % 3]).sqrt();
    if prod == 0.0 {
        return 0.0;
    }
    let s = (area2 / prod).min(1.0);
    // Opposite the shortest edge the angle is at most 60°, so asin is unambiguous.
    s.asin().to_degrees()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn signs() {
        assert!(orient([0.0, 0.0], [1.0, 0.0], [0.0, 1.0]) > 0.0);
        assert!(orient([0.0, 0.0], [1.0, 0.0], [2.0, 0.0]) == 0.0);
        assert!(incircle([0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [0.5, 0.5]) > 0.0);
        assert!(incircle([0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [1.0, 1.0]) == 0.0);
        assert!(strictly_between([0.0, 0.0], [2.0, 0.0], [1.0, 0.0]));
        assert!(!strictly_between([0.0, 0.0], [2.0, 0.0], [2.0, 0.0]));
        let cc = circumcenter([0.0, 0.0], [2.0, 0.0], [0.0, 2.0]);
        assert_eq!(cc, [1.0, 1.0]);
        assert!(
            (min_angle_deg([0.0, 0.0], [1.0, 0.0], [0.5, 3f64.sqrt() / 2.0]) - 60.0).abs() < 1e-9
        );
    }
}
