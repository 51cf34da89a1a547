//! Fast shortest round-trip formatting of floats for the text writers, byte-identical
//! to Rust's `{}` (Display) and `{:e}` (LowerExp).
//!
//! std's formatter (Grisu with a Dragon fallback, through `fmt::Write`) took about a
//! fifth of a text write. `zmij` finds the same shortest digits several times faster
//! but lays them out its own way (`1.0`, `1e+16`), so we take only its digits and
//! exponent from its output and lay them out as std does. Both pick the shortest
//! digit string that reads back to the value and, among those, the closest one; they
//! differ only when the value lies exactly halfway between the two closest (zmij
//! rounds to even, std up: 2^-12 as f32 is 0.00024414062 for zmij, ...063 for std),
//! which [`round_ties_up`] detects exactly and fixes. The tests compare with std over
//! many values of every kind.

use std::io::Write;

/// Appends `x` exactly as `format!("{x}")` (`exp` false) or `format!("{x:e}")`
/// (`exp` true) would.
#[inline]
pub(crate) fn push_f64(buf: &mut Vec<u8>, x: f64, exp: bool) {
    if !x.is_finite() || x == 0.0 {
        push_special(buf, x.is_nan(), x.is_sign_negative(), x == 0.0, exp);
        return;
    }
    let mut z = zmij::Buffer::new();
    let s = z.format_finite(x).as_bytes();
    let (m, k) = odd_significand64(x);
    // See round_ties_up: with 2D + 1 < 2·10^17 and m < 2^53, a tie needs
    // -24 ≤ k + 1 ≤ 22 (5^25 > 2·10^17, 5^23 > 2^53).
    if !(-24..=22).contains(&(k + 1)) && restyle(buf, s, exp) {
        return;
    }
    if !layout(buf, s, exp, m, k) {
        fallback(buf, format_args!("{x}"), format_args!("{x:e}"), exp);
    }
}

/// As [`push_f64`] for an `f32` (its own shortest digits, as `{}` of an `f32`).
#[inline]
pub(crate) fn push_f32(buf: &mut Vec<u8>, x: f32, exp: bool) {
    if !x.is_finite() || x == 0.0 {
        push_special(buf, x.is_nan(), x.is_sign_negative(), x == 0.0, exp);
        return;
    }
    let mut z = zmij::Buffer::new();
    let s = z.format_finite(x).as_bytes();
    let (m, k) = odd_significand32(x);
    // As for f64 with 2D + 1 < 2·10^9 and m < 2^24: -13 ≤ k + 1 ≤ 10.
    if !(-13..=10).contains(&(k + 1)) && restyle(buf, s, exp) {
        return;
    }
    if !layout(buf, s, exp, m, k) {
        fallback(buf, format_args!("{x}"), format_args!("{x:e}"), exp);
    }
}

/// The common case, no tie possible: zmij wrote the digits std would, in the same
/// style (plain inside 1e-5 ≤ |x| < 1e16, where push_num wants plain), and only its
/// marks differ: `1234.0` for `1234`, `1e+16` for `1e16`. False (nothing appended)
/// when zmij chose the other style.
#[inline]
fn restyle(buf: &mut Vec<u8>, s: &[u8], exp: bool) -> bool {
    match (s.iter().position(|&c| c == b'e'), exp) {
        (Some(e), true) => {
            let (mant, rest) = s.split_at(e + 1);
            buf.extend_from_slice(mant);
            buf.extend_from_slice(rest.strip_prefix(b"+").unwrap_or(rest));
            true
        }
        (None, false) => {
            buf.extend_from_slice(s.strip_suffix(b".0").unwrap_or(s));
            true
        }
        _ => false,
    }
}

/// Zeros, NaN and infinities as std prints them (NaN without a sign, either style).
#[inline]
fn push_special(buf: &mut Vec<u8>, nan: bool, neg: bool, zero: bool, exp: bool) {
    if nan {
        buf.extend_from_slice(b"NaN");
        return;
    }
    if neg {
        buf.push(b'-');
    }
    buf.extend_from_slice(match (zero, exp) {
        (true, false) => b"0",
        (true, true) => b"0e0",
        (false, _) => b"inf",
    });
}

/// `|x| = m · 2^k` with `m` odd (any `k` for zero).
#[inline]
fn odd_significand64(x: f64) -> (u64, i32) {
    let bits = x.to_bits();
    let biased = ((bits >> 52) & 0x7ff) as i32;
    let frac = bits & ((1 << 52) - 1);
    let (m, k) = if biased == 0 {
        (frac, -1074)
    } else {
        (frac | (1 << 52), biased - 1075)
    };
    odd(m, k)
}

/// As [`odd_significand64`] for an `f32`.
#[inline]
fn odd_significand32(x: f32) -> (u64, i32) {
    let bits = x.to_bits();
    let biased = ((bits >> 23) & 0xff) as i32;
    let frac = u64::from(bits & ((1 << 23) - 1));
    let (m, k) = if biased == 0 {
        (frac, -149)
    } else {
        (frac | (1 << 23), biased - 150)
    };
    odd(m, k)
}

#[inline]
fn odd(m: u64, k: i32) -> (u64, i32) {
    if m == 0 {
        return (0, 0);
    }
    let tz = m.trailing_zeros();
    (m >> tz, k + tz as i32)
}

/// std's own formatting, should zmij ever print something [`layout`] does not expect.
#[cold]
fn fallback(
    buf: &mut Vec<u8>,
    plain: std::fmt::Arguments,
    exp_form: std::fmt::Arguments,
    exp: bool,
) {
    // Writing to a Vec cannot fail.
    let _ = buf.write_fmt(if exp { exp_form } else { plain });
}

/// The significant digits of a number and its decimal exponent:
/// value = d[0].d[1..n] × 10^exp (n = 0 for zero).
struct Decimal {
    neg: bool,
    d: [u8; 32],
    n: usize,
    exp: i32,
}

/// Reads zmij's output (`-`? digits with an optional `.`, then `e±N`?) into a
/// [`Decimal`], without leading or trailing zeros; `None` if it is not of that form.
#[inline]
fn parse(s: &[u8]) -> Option<Decimal> {
    let (neg, s) = match s.split_first() {
        Some((b'-', rest)) => (true, rest),
        _ => (false, s),
    };
    let mut dec = Decimal {
        neg,
        d: [0; 32],
        n: 0,
        exp: 0,
    };
    // Digits before the point (leading zeros excluded), less zeros right after it.
    let mut point: i32 = 0;
    let mut after_point = false;
    let mut i = 0;
    while let Some(&c) = s.get(i) {
        match c {
            b'0' if dec.n == 0 => point -= i32::from(after_point),
            b'0'..=b'9' => {
                *dec.d.get_mut(dec.n)? = c;
                dec.n += 1;
                point += i32::from(!after_point);
            }
            b'.' if !after_point => after_point = true,
            b'e' | b'E' => break,
            _ => return None,
        }
        i += 1;
    }
    let e = match s.get(i..) {
        Some([_, rest @ ..]) if !rest.is_empty() => parse_exp(rest)?,
        Some([_]) => return None,
        _ => 0,
    };
    while dec.n > 0 && dec.d[dec.n - 1] == b'0' {
        dec.n -= 1;
    }
    dec.exp = point - 1 + e;
    Some(dec)
}

/// An exponent `[+-]?digits` (small: floats have at most 3 exponent digits).
fn parse_exp(s: &[u8]) -> Option<i32> {
    let (neg, digits) = match s.split_first()? {
        (b'-', r) => (true, r),
        (b'+', r) => (false, r),
        _ => (false, s),
    };
    if digits.is_empty() || digits.len() > 4 {
        return None;
    }
    let mut v: i32 = 0;
    for &c in digits {
        if !c.is_ascii_digit() {
            return None;
        }
        v = v * 10 + i32::from(c - b'0');
    }
    Some(if neg { -v } else { v })
}

/// Where std and zmij part: when the value `m · 2^k` (m odd) is exactly halfway
/// between the digits found, D, and D + 1 in the last place, std takes D + 1 and
/// zmij the even one. Halfway means 2·m·2^k = (2D + 1)·10^q (q the exponent of the
/// last digit): as 2D + 1 is odd this needs k + 1 = q and m = (2D + 1)·5^q (q ≥ 0)
/// or m·5^-q = 2D + 1 (q < 0), checked exactly in integers.
#[inline]
fn round_ties_up(dec: &mut Decimal, m: u64, k: i32) {
    let n = dec.n;
    let q = dec.exp - n as i32 + 1;
    if n == 0 || k + 1 != q || (dec.d[n - 1] - b'0') % 2 == 1 {
        return;
    }
    // At most 17 significant digits (9 for f32): D fits in a u64.
    let d = dec.d[..n]
        .iter()
        .fold(0u128, |acc, &c| acc * 10 + u128::from(c - b'0'));
    let two_d_1 = 2 * d + 1;
    let m = u128::from(m);
    let tie = match 5u128.checked_pow(q.unsigned_abs()) {
        Some(p) if q >= 0 => p.checked_mul(two_d_1) == Some(m),
        Some(p) => m.checked_mul(p) == Some(two_d_1),
        None => false,
    };
    if tie {
        // An even last digit, so no carry.
        dec.d[n - 1] += 1;
    }
}

/// Appends zmij's number `s` (of the value `m · 2^k`, m odd) in std's layout; false
/// (nothing appended) if `s` is not of the expected form.
#[inline]
fn layout(buf: &mut Vec<u8>, s: &[u8], exp: bool, m: u64, k: i32) -> bool {
    let Some(mut dec) = parse(s) else {
        return false;
    };
    round_ties_up(&mut dec, m, k);
    if dec.neg {
        buf.push(b'-');
    }
    let d = &dec.d[..dec.n];
    if d.is_empty() {
        buf.extend_from_slice(if exp { b"0e0" } else { b"0" });
    } else if exp {
        push_exp_form(buf, d, dec.exp);
    } else {
        push_plain(buf, d, dec.exp);
    }
    true
}

/// `{:e}`: `d.ddde-N`, no `+`, no point for one digit.
#[inline]
fn push_exp_form(buf: &mut Vec<u8>, d: &[u8], e: i32) {
    buf.push(d[0]);
    if d.len() > 1 {
        buf.push(b'.');
        buf.extend_from_slice(&d[1..]);
    }
    buf.push(b'e');
    if e < 0 {
        buf.push(b'-');
    }
    crate::text::push_uint(buf, u64::from(e.unsigned_abs()));
}

/// `{}`: every digit written out, a point only when there is a fraction.
#[inline]
fn push_plain(buf: &mut Vec<u8>, d: &[u8], e: i32) {
    let n = d.len() as i64;
    let e = i64::from(e);
    if e < 0 {
        buf.extend_from_slice(b"0.");
        push_zeros(buf, (-e - 1) as usize);
        buf.extend_from_slice(d);
    } else if e + 1 >= n {
        buf.extend_from_slice(d);
        push_zeros(buf, (e + 1 - n) as usize);
    } else {
        let (int, frac) = d.split_at(e as usize + 1);
        buf.extend_from_slice(int);
        buf.push(b'.');
        buf.extend_from_slice(frac);
    }
}

#[inline]
fn push_zeros(buf: &mut Vec<u8>, k: usize) {
    buf.resize(buf.len() + k, b'0');
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A small deterministic generator (splitmix64): the same values on every run.
    struct Rng(u64);

    impl Rng {
        fn next(&mut self) -> u64 {
            self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^ (z >> 31)
        }
    }

    fn check64(x: f64) {
        for exp in [false, true] {
            let mut got = Vec::new();
            push_f64(&mut got, x, exp);
            let want = if exp {
                format!("{x:e}")
            } else {
                format!("{x}")
            };
            assert_eq!(
                String::from_utf8(got).unwrap(),
                want,
                "{:#x} exp={exp}",
                x.to_bits()
            );
        }
    }

    fn check32(x: f32) {
        for exp in [false, true] {
            let mut got = Vec::new();
            push_f32(&mut got, x, exp);
            let want = if exp {
                format!("{x:e}")
            } else {
                format!("{x}")
            };
            assert_eq!(
                String::from_utf8(got).unwrap(),
                want,
                "{:#x} exp={exp}",
                x.to_bits()
            );
        }
    }

    /// Values where layouts differ: zeros, integers, powers of ten and their
    /// neighbours, the ends of every range, subnormals, non-finite values.
    fn specials64() -> Vec<f64> {
        let mut v = vec![
            0.0,
            -0.0,
            1.0,
            -1.0,
            0.1,
            0.3,
            1.5,
            123.456,
            1e15,
            1e16,
            1e17,
            1e21,
            1e22,
            1e23,
            1e300,
            1e-5,
            1e-6,
            1e-7,
            1.5e-7,
            9007199254740992.0,
            9007199254740993.0,
            f64::MAX,
            f64::MIN,
            f64::MIN_POSITIVE,
            f64::EPSILON,
            5e-324,
            -5e-324,
            2.225073858507201e-308,
            f64::NAN,
            -f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ];
        for k in -325..=309 {
            let p: f64 = format!("1e{k}").parse().unwrap();
            for x in [
                p,
                -p,
                p.next_up(),
                p.next_down(),
                2.5 * p,
                9.999999999999999 * p,
            ] {
                v.push(x);
            }
        }
        for k in -1074..=1023 {
            let p = 2f64.powi(k);
            v.extend([p, p.next_up(), p.next_down(), 3.0 * p]);
        }
        for i in 0..2000u32 {
            v.push(f64::from(i));
            v.push(-f64::from(i) * 1e12);
            v.push(f64::from_bits(u64::from(i))); // subnormals
            v.push(f64::from_bits(0x000F_FFFF_FFFF_FFFF - u64::from(i))); // largest subnormals
        }
        v
    }

    #[test]
    fn f64_specials_match_std() {
        for x in specials64() {
            check64(x);
        }
    }

    /// Values with short exact decimal expansions, m·2^k (m odd), around the range
    /// of k where halfway cases (ties) exist: where zmij and std round differently.
    #[test]
    fn near_ties_match_std() {
        let mut ms: Vec<u64> = (0..4000).map(|j| 2 * j + 1).collect();
        ms.extend((0..4000).map(|j| (1u64 << 53) - 1 - 2 * j));
        ms.extend((0..3).map(|j| 5u64.pow(22) * (2 * j + 1)));
        for &m in &ms {
            for k in -60..60 {
                let x = m as f64 * 2f64.powi(k);
                check64(x);
                check64(-x);
            }
        }
        for m in (1..1u32 << 24)
            .step_by(2)
            .filter(|m| m % 64 == 1 || *m < 20_000)
        {
            for k in -30..30 {
                let x = m as f32 * 2f32.powi(k);
                check32(x);
            }
        }
    }

    #[test]
    fn f32_specials_match_std() {
        for x in specials64() {
            check32(x as f32);
        }
        for i in 0..100_000u32 {
            check32(f32::from_bits(i)); // subnormals
            check32(i as f32);
            check32(f32::from_bits(0x3F80_0000 + i)); // just above 1
        }
    }

    /// Random bit patterns (every exponent), random coordinates of a typical mesh
    /// (few digits, many digits), random integers.
    #[test]
    fn random_values_match_std() {
        let n = if cfg!(debug_assertions) {
            200_000
        } else {
            2_000_000
        };
        let mut r = Rng(0x5EED);
        for _ in 0..n {
            let bits = r.next();
            check64(f64::from_bits(bits));
            check32(f32::from_bits(bits as u32));
            let unit = (bits >> 11) as f64 / (1u64 << 53) as f64;
            let coord = (unit - 0.5) * 20.0;
            check64(coord);
            check32(coord as f32);
            check64((coord * 1000.0).round() / 1000.0);
            check64((bits >> 12) as f64);
            check64(((bits >> 40) as f64) * 1e20);
        }
    }

    /// Every f32, and many more random f64 bit patterns than the quick test (half an
    /// hour of CPU in release: `cargo test -p pymesh-io --release -- --ignored exhaustive`).
    #[test]
    #[ignore = "long; run by hand after changing numfmt"]
    fn exhaustive_f32_and_many_f64() {
        use rayon::prelude::*;
        fn same<T: std::fmt::Display + std::fmt::LowerExp + Copy>(
            x: T,
            ours: fn(&mut Vec<u8>, T, bool),
            (a, b): (&mut Vec<u8>, &mut Vec<u8>),
        ) {
            for exp in [false, true] {
                a.clear();
                b.clear();
                ours(a, x, exp);
                let _ = if exp {
                    write!(b, "{x:e}")
                } else {
                    write!(b, "{x}")
                };
                assert_eq!(a, b, "{x} exp={exp}");
            }
        }
        (0..=u32::MAX >> 16).into_par_iter().for_each(|hi| {
            let (mut a, mut b) = (Vec::new(), Vec::new());
            for lo in 0..=0xFFFFu32 {
                same(f32::from_bits(hi << 16 | lo), push_f32, (&mut a, &mut b));
            }
        });
        (0..1u64 << 12).into_par_iter().for_each(|s| {
            let (mut a, mut b) = (Vec::new(), Vec::new());
            let mut r = Rng(s);
            for _ in 0..50_000 {
                same(f64::from_bits(r.next()), push_f64, (&mut a, &mut b));
            }
        });
    }

    #[test]
    fn unexpected_zmij_output_is_refused() {
        let mut b = Vec::new();
        for s in [&b"1x"[..], b"1e", b"1e+", b"1.2.3", b"1e99999", b""] {
            // The empty string reads as zero; the others are refused untouched.
            let ok = layout(&mut b, s, false, 0, 0);
            assert_eq!(ok, s.is_empty(), "{s:?}");
        }
        assert_eq!(b, b"0");
    }
}
