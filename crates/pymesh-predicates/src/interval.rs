//! Interval arithmetic on doubles with outward rounding: the floating-point filter.
//!
//! Every operation rounds to nearest and then steps one ulp outward (`next_down` /
//! `next_up`), which contains the exact result because round-to-nearest errs by at most
//! half an ulp. An interval that excludes zero decides a sign for certain; one that
//! contains zero (or became NaN through overflow) decides nothing and the caller falls
//! back to exact arithmetic.

use std::ops::{Add, Mul, Neg, Sub};

/// A closed interval `[lo, hi]` known to contain an exact real value.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interval {
    pub lo: f64,
    pub hi: f64,
}

impl Interval {
    /// The exact value `x` (a double is exactly representable).
    #[inline]
    pub const fn point(x: f64) -> Self {
        Interval { lo: x, hi: x }
    }

    /// Everything: the result of an operation that overflowed into NaN.
    pub const ALL: Interval = Interval {
        lo: f64::NEG_INFINITY,
        hi: f64::INFINITY,
    };

    /// The sign of every value of the interval, when they all share one: `Some(+1)` or
    /// `Some(-1)`; `Some(0)` only for the exact point zero; `None` when undecided.
    #[inline]
    pub fn sign(self) -> Option<i8> {
        if self.lo > 0.0 {
            Some(1)
        } else if self.hi < 0.0 {
            Some(-1)
        } else if self.lo == 0.0 && self.hi == 0.0 {
            Some(0)
        } else {
            None
        }
    }

    /// `self / other`, or `None` when `other` contains zero.
    pub fn checked_div(self, other: Interval) -> Option<Interval> {
        if !(other.lo > 0.0 || other.hi < 0.0) {
            return None;
        }
        let q = [
            self.lo / other.lo,
            self.lo / other.hi,
            self.hi / other.lo,
            self.hi / other.hi,
        ];
        Some(hull(q))
    }

    /// Whether the two intervals share a value.
    #[inline]
    pub fn overlaps(self, other: Interval) -> bool {
        self.lo <= other.hi && other.lo <= self.hi
    }

    /// The midpoint (a representative value).
    #[inline]
    pub fn mid(self) -> f64 {
        0.5 * self.lo + 0.5 * self.hi
    }
}

#[inline]
fn hull(v: [f64; 4]) -> Interval {
    if v.iter().any(|x| x.is_nan()) {
        return Interval::ALL;
    }
    let lo = v[0].min(v[1]).min(v[2].min(v[3]));
    let hi = v[0].max(v[1]).max(v[2].max(v[3]));
    Interval {
        lo: lo.next_down(),
        hi: hi.next_up(),
    }
}

impl Add for Interval {
    type Output = Interval;
    #[inline]
    fn add(self, o: Interval) -> Interval {
        let (lo, hi) = (self.lo + o.lo, self.hi + o.hi);
        if lo.is_nan() || hi.is_nan() {
            return Interval::ALL;
        }
        Interval {
            lo: lo.next_down(),
            hi: hi.next_up(),
        }
    }
}

impl Sub for Interval {
    type Output = Interval;
    #[inline]
    fn sub(self, o: Interval) -> Interval {
        self + (-o)
    }
}

impl Neg for Interval {
    type Output = Interval;
    #[inline]
    fn neg(self) -> Interval {
        Interval {
            lo: -self.hi,
            hi: -self.lo,
        }
    }
}

impl Mul for Interval {
    type Output = Interval;
    #[inline]
    fn mul(self, o: Interval) -> Interval {
        hull([
            self.lo * o.lo,
            self.lo * o.hi,
            self.hi * o.lo,
            self.hi * o.hi,
        ])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn contains_the_exact_result() {
        let a = Interval::point(0.1);
        let b = Interval::point(0.2);
        let s = a + b;
        // 0.1 + 0.2 is not 0.3 in doubles, but the exact sum lies inside.
        assert!(s.lo < 0.30000000000000004 && s.hi > 0.3);
        assert_eq!((a - a).sign(), None);
        assert_eq!(Interval::point(0.0).sign(), Some(0));
        assert_eq!((a * b).sign(), Some(1));
        assert_eq!((-(a * b)).sign(), Some(-1));
        let big = Interval::point(f64::MAX);
        assert_eq!((big * big - big * big).sign(), None);
        assert!(Interval::point(1.0).checked_div(a - a).is_none());
    }
}
