//! One polynomial code for both number types: [`Interval`] (the filter) and [`Dyadic`]
//! (the exact fallback) are rings, and every construction and determinant is written
//! once over [`Ring`].

use crate::dyadic::Dyadic;
use crate::interval::Interval;
use std::ops::{Add, Mul, Neg, Sub};

/// What the predicates need of a number: exact or enclosing ring operations on values
/// lifted from doubles.
pub trait Ring:
    Clone + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Neg<Output = Self>
{
    /// The (exact or enclosing) value of a finite double.
    fn lift(x: f64) -> Self;
}

impl Ring for Interval {
    #[inline]
    fn lift(x: f64) -> Self {
        Interval::point(x)
    }
}

impl Ring for Dyadic {
    fn lift(x: f64) -> Self {
        // Inputs are finite by contract (every reader rejects NaN and infinities).
        Dyadic::from_f64(x).unwrap_or_else(Dyadic::zero)
    }
}

/// A 3-vector over a ring.
pub type V3<T> = [T; 3];

pub fn lift3<T: Ring>(p: [f64; 3]) -> V3<T> {
    [T::lift(p[0]), T::lift(p[1]), T::lift(p[2])]
}

pub fn sub3<T: Ring>(a: &V3<T>, b: &V3<T>) -> V3<T> {
    [
        a[0].clone() - b[0].clone(),
        a[1].clone() - b[1].clone(),
        a[2].clone() - b[2].clone(),
    ]
}

pub fn dot3<T: Ring>(a: &V3<T>, b: &V3<T>) -> T {
    a[0].clone() * b[0].clone() + a[1].clone() * b[1].clone() + a[2].clone() * b[2].clone()
}

pub fn cross3<T: Ring>(a: &V3<T>, b: &V3<T>) -> V3<T> {
    [
        a[1].clone() * b[2].clone() - a[2].clone() * b[1].clone(),
        a[2].clone() * b[0].clone() - a[0].clone() * b[2].clone(),
        a[0].clone() * b[1].clone() - a[1].clone() * b[0].clone(),
    ]
}

/// `det [a; b; c]` (rows).
pub fn det3<T: Ring>(a: &V3<T>, b: &V3<T>, c: &V3<T>) -> T {
    dot3(a, &cross3(b, c))
}

/// `det [[a0, a1], [b0, b1]]`.
pub fn det2<T: Ring>(a0: &T, a1: &T, b0: &T, b1: &T) -> T {
    a0.clone() * b1.clone() - a1.clone() * b0.clone()
}

/// `det` of a 4×4 matrix given by rows.
pub fn det4<T: Ring>(m: &[[T; 4]; 4]) -> T {
    // Laplace expansion along the first two rows (2×2 minors): 12 + 18 products.
    let minor = |r: usize, i: usize, j: usize| det2(&m[r][i], &m[r][j], &m[r + 1][i], &m[r + 1][j]);
    let s01 = minor(0, 0, 1);
    let s02 = minor(0, 0, 2);
    let s03 = minor(0, 0, 3);
    let s12 = minor(0, 1, 2);
    let s13 = minor(0, 1, 3);
    let s23 = minor(0, 2, 3);
    let c01 = minor(2, 0, 1);
    let c02 = minor(2, 0, 2);
    let c03 = minor(2, 0, 3);
    let c12 = minor(2, 1, 2);
    let c13 = minor(2, 1, 3);
    let c23 = minor(2, 2, 3);
    s01 * c23 - s02 * c13 + s03 * c12 + s12 * c03 - s13 * c02 + s23 * c01
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    #[allow(clippy::needless_range_loop)]
    fn det4_matches_cofactor_expansion() {
        let m = [
            [2.0, -1.0, 0.5, 3.0],
            [1.0, 4.0, -2.0, 0.0],
            [0.0, 1.5, 1.0, -1.0],
            [3.0, 0.0, 2.0, 1.0],
        ];
        let md: [[Dyadic; 4]; 4] = m.map(|r| r.map(Dyadic::lift));
        // Cofactor expansion along the first row with 3×3 determinants.
        let sub = |skip: usize| -> [[f64; 3]; 3] {
            let mut out = [[0.0; 3]; 3];
            for r in 0..3 {
                let mut k = 0;
                for c in 0..4 {
                    if c != skip {
                        out[r][k] = m[r + 1][c];
                        k += 1;
                    }
                }
            }
            out
        };
        let mut expect = 0.0;
        for c in 0..4 {
            let s = sub(c);
            let d = det3::<Dyadic>(
                &s[0].map(Dyadic::lift),
                &s[1].map(Dyadic::lift),
                &s[2].map(Dyadic::lift),
            );
            let d = d.ratio_to_f64(&Dyadic::lift(1.0)).unwrap();
            expect += if c % 2 == 0 { 1.0 } else { -1.0 } * m[0][c] * d;
        }
        let got = det4(&md).ratio_to_f64(&Dyadic::lift(1.0)).unwrap();
        assert_eq!(got, expect);
    }
}
