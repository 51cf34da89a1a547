//! Exact dyadic numbers `m · 2^e` (big-integer mantissa): the exact fallback.
//!
//! Every double is a dyadic number, and sums, differences and products of dyadic
//! numbers are dyadic, so the polynomials behind every predicate evaluate exactly
//! with no division, no rounding and no overflow.

use dashu_int::IBig;
use dashu_int::ops::{BitTest, UnsignedAbs};
use std::cmp::Ordering;
use std::ops::{Add, Mul, Neg, Sub};

/// The exact value `mantissa · 2^exp`.
#[derive(Clone, Debug)]
pub struct Dyadic {
    mantissa: IBig,
    exp: i64,
}

impl Dyadic {
    /// Zero.
    pub fn zero() -> Self {
        Dyadic {
            mantissa: IBig::ZERO,
            exp: 0,
        }
    }

    /// The exact value of a finite double (`None` for NaN or an infinity).
    pub fn from_f64(x: f64) -> Option<Self> {
        if !x.is_finite() {
            return None;
        }
        if x == 0.0 {
            return Some(Self::zero());
        }
        let bits = x.to_bits();
        let biased = ((bits >> 52) & 0x7ff) as i64;
        let frac = bits & ((1u64 << 52) - 1);
        let (m, e) = if biased == 0 {
            (frac, -1074)
        } else {
            (frac | (1u64 << 52), biased - 1075)
        };
        // Strip trailing zeros so that small integers stay small.
        let tz = m.trailing_zeros();
        let m = IBig::from(m >> tz);
        let mantissa = if x < 0.0 { -m } else { m };
        Some(Dyadic {
            mantissa,
            exp: e + tz as i64,
        })
    }

    /// -1, 0 or +1.
    pub fn signum(&self) -> i8 {
        match self.mantissa.cmp(&IBig::ZERO) {
            Ordering::Less => -1,
            Ordering::Equal => 0,
            Ordering::Greater => 1,
        }
    }

    /// The double nearest to `self / den` (ties to even), or `None` when `den` is zero.
    ///
    /// The quotient is taken to at least 66 bits with a sticky last bit ("round to
    /// odd"), so the one rounding to 53 bits that follows is the correct rounding of
    /// the exact quotient. (Results in the subnormal range may be rounded twice.)
    pub fn ratio_to_f64(&self, den: &Dyadic) -> Option<f64> {
        if den.signum() == 0 {
            return None;
        }
        if self.signum() == 0 {
            return Some(0.0);
        }
        let negative = self.signum() != den.signum();
        let n = (&self.mantissa).unsigned_abs();
        let d = (&den.mantissa).unsigned_abs();
        let shift = (66 + d.bit_len() as i64 - n.bit_len() as i64).max(0) as usize;
        let (q, r) = dashu_int::ops::DivRem::div_rem(n << shift, &d);
        let q = if r.is_zero() {
            q
        } else {
            q | dashu_int::UBig::ONE
        };
        let f = q.to_f64().value();
        let e = self.exp - den.exp - shift as i64;
        let v = scale_by_power_of_two(f, e);
        Some(if negative { -v } else { v })
    }

    fn align(a: &Dyadic, b: &Dyadic) -> (IBig, IBig, i64) {
        match a.exp.cmp(&b.exp) {
            Ordering::Equal => (a.mantissa.clone(), b.mantissa.clone(), a.exp),
            Ordering::Less => (
                a.mantissa.clone(),
                &b.mantissa << (b.exp - a.exp) as usize,
                a.exp,
            ),
            Ordering::Greater => (
                &a.mantissa << (a.exp - b.exp) as usize,
                b.mantissa.clone(),
                b.exp,
            ),
        }
    }
}

/// `f · 2^e` for a double `f`, exact unless the result leaves the normal range.
fn scale_by_power_of_two(mut f: f64, mut e: i64) -> f64 {
    // Steps of at most 2^±600 keep every intermediate finite and normal when the
    // final value is.
    while e > 600 {
        f *= 2f64.powi(600);
        e -= 600;
    }
    while e < -600 {
        f *= 2f64.powi(-600);
        e += 600;
    }
    f * 2f64.powi(e as i32)
}

impl PartialEq for Dyadic {
    fn eq(&self, other: &Self) -> bool {
        (self.clone() - other.clone()).signum() == 0
    }
}

impl Add for Dyadic {
    type Output = Dyadic;
    fn add(self, o: Dyadic) -> Dyadic {
        if o.mantissa.is_zero() {
            return self;
        }
        if self.mantissa.is_zero() {
            return o;
        }
        let (a, b, exp) = Dyadic::align(&self, &o);
        Dyadic {
            mantissa: a + b,
            exp,
        }
    }
}

impl Sub for Dyadic {
    type Output = Dyadic;
    fn sub(self, o: Dyadic) -> Dyadic {
        self + (-o)
    }
}

impl Neg for Dyadic {
    type Output = Dyadic;
    fn neg(self) -> Dyadic {
        Dyadic {
            mantissa: -self.mantissa,
            exp: self.exp,
        }
    }
}

impl Mul for Dyadic {
    type Output = Dyadic;
    fn mul(self, o: Dyadic) -> Dyadic {
        if self.mantissa.is_zero() || o.mantissa.is_zero() {
            return Dyadic::zero();
        }
        Dyadic {
            mantissa: self.mantissa * o.mantissa,
            exp: self.exp + o.exp,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn d(x: f64) -> Dyadic {
        Dyadic::from_f64(x).unwrap()
    }

    #[test]
    fn exact_sums_and_products() {
        // 0.1 + 0.2 - 0.3 is not zero in exact arithmetic on the doubles either.
        let s = d(0.1) + d(0.2) - d(0.3);
        assert_eq!(s.signum(), 1);
        assert_eq!((d(0.5) * d(4.0) - d(2.0)).signum(), 0);
        assert_eq!((d(1e300) * d(1e300) - d(1e300) * d(1e300)).signum(), 0);
        assert_eq!((d(5e-324) * d(5e-324)).signum(), 1);
        assert_eq!(d(-0.0).signum(), 0);
        assert!(Dyadic::from_f64(f64::NAN).is_none());
    }

    #[test]
    fn ratios_round_correctly() {
        for &(a, b) in &[
            (1.0, 3.0),
            (2.0, 3.0),
            (-7.0, 9.0),
            (1e300, 1e-300),
            (0.1, 0.7),
            (123456789.0, 1e-5),
            (5e-324, 1.0),
        ] {
            let r = d(a).ratio_to_f64(&d(b)).unwrap();
            assert_eq!(r, a / b, "{a} / {b}");
        }
        // 1/3 + 1/3 as a single ratio: (2/3) exactly.
        assert_eq!(d(2.0).ratio_to_f64(&d(3.0)).unwrap(), 2.0 / 3.0);
        assert!(d(1.0).ratio_to_f64(&d(0.0)).is_none());
    }
}
