//! Shared helpers of the text formats: BOM, a line-aware tokenizer, number parsing.

use crate::error::{IoError, quote};

/// The bytes without a leading UTF-8 byte-order mark.
pub(crate) fn strip_bom(b: &[u8]) -> &[u8] {
    b.strip_prefix(b"\xEF\xBB\xBF").unwrap_or(b)
}

#[inline]
pub(crate) fn is_space(c: u8) -> bool {
    matches!(c, b' ' | b'\t' | b'\r' | b'\n' | b'\x0b' | b'\x0c')
}

/// The whitespace-separated tokens of `s` (spaces as [`is_space`]).
#[inline]
pub(crate) fn tokens(s: &[u8]) -> Tokens<'_> {
    Tokens { s }
}

/// Iterator of [`tokens`].
pub(crate) struct Tokens<'a> {
    s: &'a [u8],
}

impl<'a> Iterator for Tokens<'a> {
    type Item = &'a [u8];

    #[inline]
    fn next(&mut self) -> Option<&'a [u8]> {
        let s = self.s;
        let start = s.iter().position(|&c| !is_space(c))?;
        let len = s[start..]
            .iter()
            .position(|&c| is_space(c))
            .unwrap_or(s.len() - start);
        self.s = &s[start + len..];
        Some(&s[start..start + len])
    }
}

/// Parses a token as the nearest `f64` (correctly rounded, the grammar of Rust's
/// `f64::from_str`). Accepts `nan`/`inf` spellings; callers check finiteness where it
/// matters.
#[inline]
pub(crate) fn parse_f64(tok: &[u8]) -> Option<f64> {
    fast_float2::parse(tok).ok()
}

/// Parses a token as the nearest `f32`.
#[inline]
pub(crate) fn parse_f32(tok: &[u8]) -> Option<f32> {
    fast_float2::parse(tok).ok()
}

/// Parses an optionally signed decimal integer.
#[inline]
pub(crate) fn parse_i64(tok: &[u8]) -> Option<i64> {
    let (neg, digits) = match tok.first()? {
        b'-' => (true, &tok[1..]),
        b'+' => (false, &tok[1..]),
        _ => (false, tok),
    };
    if digits.is_empty() {
        return None;
    }
    let mut v: i64 = 0;
    for &c in digits {
        if !c.is_ascii_digit() {
            return None;
        }
        v = v.checked_mul(10)?.checked_add(i64::from(c - b'0'))?;
    }
    Some(if neg { -v } else { v })
}

/// An unsigned decimal of 1 to 9 digits at `b[*i]` (advancing `*i` past its
/// digits), for the readers' fast paths; `None` for anything else (longer numbers
/// go to the tokenizing parse).
#[inline]
pub(crate) fn short_uint(b: &[u8], i: &mut usize) -> Option<u64> {
    let start = *i;
    let mut v = 0u64;
    while let Some(&c) = b.get(*i) {
        let d = c.wrapping_sub(b'0');
        if d > 9 {
            break;
        }
        // Wrapping: more than 9 digits is refused below, whatever the value.
        v = v.wrapping_mul(10).wrapping_add(u64::from(d));
        *i += 1;
    }
    (*i > start && *i - start <= 9).then_some(v)
}

/// `out.len()` blank-separated numbers from `line[*i..]` (finite unless `any`),
/// each ended by whitespace or the line's end, for the readers' fast paths; `None`
/// for anything else (the tokenizing parse then takes the record).
#[inline]
pub(crate) fn blank_floats(line: &[u8], i: &mut usize, out: &mut [f64], any: bool) -> Option<()> {
    for o in out.iter_mut() {
        skip_blanks(line, i);
        let (x, used) = fast_float2::parse_partial::<f64, _>(&line[(*i).min(line.len())..]).ok()?;
        *i += used;
        if !(x.is_finite() || any) || line.get(*i).is_some_and(|c| !c.is_ascii_whitespace()) {
            return None;
        }
        *o = x;
    }
    Some(())
}

/// A short unsigned decimal (see [`short_uint`]) after blanks, ended by whitespace or
/// the line's end.
#[inline]
pub(crate) fn blank_uint(line: &[u8], i: &mut usize) -> Option<u64> {
    skip_blanks(line, i);
    let v = short_uint(line, i)?;
    line.get(*i)
        .is_none_or(|c| c.is_ascii_whitespace())
        .then_some(v)
}

/// Whether only whitespace follows `line[i..]`.
#[inline]
pub(crate) fn blank_rest(line: &[u8], i: usize) -> bool {
    line[i.min(line.len())..]
        .iter()
        .all(u8::is_ascii_whitespace)
}

/// Advances `*i` past spaces and tabs.
#[inline]
pub(crate) fn skip_blanks(b: &[u8], i: &mut usize) {
    while b.get(*i).is_some_and(|c| matches!(c, b' ' | b'\t')) {
        *i += 1;
    }
}

/// A coordinate: a number that must be finite. `what` names it in the message.
pub(crate) fn coord(tok: &[u8], line: usize) -> Result<f64, IoError> {
    match parse_f64(tok) {
        Some(v) if v.is_finite() => Ok(v),
        Some(_) => Err(IoError::parse(
            line,
            format!("coordinate {} is not a finite number", quote(tok)),
        )),
        None => Err(IoError::parse(
            line,
            format!("expected a number, found {}", quote(tok)),
        )),
    }
}

/// A coordinate, finite unless `any` (then NaN and infinities are accepted).
pub(crate) fn coord_or_any(tok: &[u8], line: usize, any: bool) -> Result<f64, IoError> {
    if any {
        number(tok, line)
    } else {
        coord(tok, line)
    }
}

/// A number that may be anything `f64` can hold (colours, normals...).
pub(crate) fn number(tok: &[u8], line: usize) -> Result<f64, IoError> {
    parse_f64(tok)
        .ok_or_else(|| IoError::parse(line, format!("expected a number, found {}", quote(tok))))
}

/// Error when a text file holds NUL bytes (it is binary data, not text).
pub(crate) fn check_no_nul(b: &[u8], what: &str) -> Result<(), IoError> {
    // memchr (SIMD): a byte loop here took 8% of an OBJ read.
    if let Some(pos) = memchr::memchr(0, b) {
        let line = 1 + memchr::memchr_iter(b'\n', &b[..pos]).count();
        return Err(IoError::parse(
            line,
            format!("binary data (NUL byte) in a text {what} file"),
        ));
    }
    Ok(())
}

/// A token and where it is.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Tok<'a> {
    pub s: &'a [u8],
    pub line: usize,
    /// No other token precedes it on its line.
    pub first_on_line: bool,
}

/// Whitespace tokenizer over bytes that tracks lines and (optionally) `#` comments.
pub(crate) struct Lexer<'a> {
    b: &'a [u8],
    pos: usize,
    line: usize,
    comments: bool,
    tokens_on_line: usize,
    last_line: usize,
}

impl<'a> Lexer<'a> {
    pub(crate) fn new(b: &'a [u8], comments: bool) -> Self {
        Lexer {
            b,
            pos: 0,
            line: 1,
            comments,
            tokens_on_line: 0,
            last_line: 1,
        }
    }

    /// The current line (of the last token returned, or where the scan stopped).
    pub(crate) fn line(&self) -> usize {
        self.line
    }

    /// The line of the last token returned (where an "unexpected end" is reported).
    pub(crate) fn last_line(&self) -> usize {
        self.last_line
    }

    /// Bytes not yet consumed.
    pub(crate) fn remaining(&self) -> usize {
        self.b.len() - self.pos
    }

    fn skip_space(&mut self) {
        while self.pos < self.b.len() {
            let c = self.b[self.pos];
            if c == b'\n' {
                self.line += 1;
                self.tokens_on_line = 0;
                self.pos += 1;
            } else if is_space(c) {
                self.pos += 1;
            } else if self.comments && c == b'#' {
                while self.pos < self.b.len() && self.b[self.pos] != b'\n' {
                    self.pos += 1;
                }
            } else {
                break;
            }
        }
    }

    /// The next token, or `None` at the end.
    pub(crate) fn next_tok(&mut self) -> Option<Tok<'a>> {
        self.skip_space();
        if self.pos >= self.b.len() {
            return None;
        }
        let start = self.pos;
        while self.pos < self.b.len() && !is_space(self.b[self.pos]) {
            if self.comments && self.b[self.pos] == b'#' {
                break;
            }
            self.pos += 1;
        }
        let first_on_line = self.tokens_on_line == 0;
        self.tokens_on_line += 1;
        self.last_line = self.line;
        Some(Tok {
            s: &self.b[start..self.pos],
            line: self.line,
            first_on_line,
        })
    }

    /// The next token, or an "unexpected end of file" error saying what was expected.
    pub(crate) fn expect(&mut self, what: &str) -> Result<Tok<'a>, IoError> {
        self.next_tok().ok_or_else(|| {
            IoError::parse(
                self.last_line,
                format!("unexpected end of file: expected {what}"),
            )
        })
    }

    /// How many tokens follow on the current line (not consuming them).
    pub(crate) fn tokens_left_on_line(&self) -> usize {
        let mut n = 0;
        let mut i = self.pos;
        let b = self.b;
        loop {
            while i < b.len() && b[i] != b'\n' && is_space(b[i]) {
                i += 1;
            }
            if i >= b.len() || b[i] == b'\n' || (self.comments && b[i] == b'#') {
                return n;
            }
            n += 1;
            while i < b.len() && !is_space(b[i]) && !(self.comments && b[i] == b'#') {
                i += 1;
            }
        }
    }

    /// Parses the next record with `parse` when it starts a line: `parse` gets that
    /// line (without its newline) and returns how many tokens it took, or `None` to
    /// leave the record to the token-by-token parse (then nothing is consumed).
    pub(crate) fn whole_line_record(
        &mut self,
        parse: impl FnOnce(&'a [u8]) -> Option<usize>,
    ) -> bool {
        self.skip_space();
        if self.tokens_on_line != 0 || self.pos >= self.b.len() {
            return false;
        }
        let rest = &self.b[self.pos..];
        let end = memchr::memchr(b'\n', rest).unwrap_or(rest.len());
        match parse(&rest[..end]) {
            Some(n) => {
                self.pos += end;
                self.tokens_on_line = n;
                self.last_line = self.line;
                true
            }
            None => false,
        }
    }

    /// Skips the rest of the current line.
    pub(crate) fn skip_line(&mut self) {
        while self.pos < self.b.len() && self.b[self.pos] != b'\n' {
            self.pos += 1;
        }
    }
}

/// Rows per chunk of [`write_rows`].
const ROWS: usize = 1 << 13;

/// Writes `rows` text rows, `row(i, buf)` appending row `i` to `buf`: chunks of rows
/// are formatted in parallel, a window at a time (bounded memory), and written in
/// order, so the output is the same for any thread count. With several threads the
/// calling thread writes one window out while the pool formats the next, and the
/// two windows' buffers are reused (no fresh pages to fault in for every window).
pub(crate) fn write_rows(
    w: &mut dyn std::io::Write,
    rows: usize,
    row: impl Fn(usize, &mut Vec<u8>) + Sync,
) -> std::io::Result<()> {
    let threads = rayon::current_num_threads().max(1);
    let chunks = 4 * threads;
    let window = ROWS * chunks;
    let fill = |bufs: &mut [Vec<u8>], start: usize| fill_window(bufs, start, rows, &row);
    let mut ready = vec![Vec::new(); chunks];
    let mut spare = vec![Vec::new(); chunks];
    fill(&mut ready, 0);
    let mut start = window;
    while start < rows {
        if threads == 1 {
            // -j 1: one thread, no overlap.
            write_all(w, &ready)?;
            fill(&mut ready, start);
        } else {
            let mut written = Ok(());
            rayon::in_place_scope(|s| {
                s.spawn(|_| fill(&mut spare, start));
                written = write_all(w, &ready);
            });
            written?;
            std::mem::swap(&mut ready, &mut spare);
        }
        start += window;
    }
    write_all(w, &ready)
}

/// Formats rows `start..` (at most [`ROWS`] per buffer, and fewer than `rows`) into
/// `bufs`, in parallel.
fn fill_window(
    bufs: &mut [Vec<u8>],
    start: usize,
    rows: usize,
    row: &(impl Fn(usize, &mut Vec<u8>) + Sync),
) {
    use rayon::prelude::*;
    bufs.par_iter_mut().enumerate().for_each(|(j, b)| {
        b.clear();
        let a = start.saturating_add(j * ROWS);
        for r in a..rows.min(a.saturating_add(ROWS)) {
            row(r, b);
        }
    });
}

fn write_all(w: &mut dyn std::io::Write, bufs: &[Vec<u8>]) -> std::io::Result<()> {
    for b in bufs {
        w.write_all(b)?;
    }
    Ok(())
}

/// Appends `x` as the shortest decimal that reads back to the same value (`f64`, or
/// `f32` with `float`), in exponent form outside 1e-5 ≤ |x| < 1e16 so that extreme
/// values stay short (plain `{}` prints 1e300 with 301 digits, which numpy-based
/// readers reject). The bytes are those of `{}` / `{:e}` ([`crate::numfmt`]).
#[inline]
pub(crate) fn push_num(buf: &mut Vec<u8>, x: f64, float: bool) {
    use crate::numfmt::{push_f32, push_f64};
    // The range is that of the value printed (an f32 may round across 1e-5 or 1e16);
    // NaN and infinities print as `NaN`, `inf` either way.
    if float {
        let y = x as f32;
        let a = y.abs();
        push_f32(buf, y, !(a == 0.0 || (1e-5..1e16).contains(&a)));
    } else {
        let a = x.abs();
        push_f64(buf, x, !(a == 0.0 || (1e-5..1e16).contains(&a)));
    }
}

/// The two-digit strings "00" to "99", so that integers are written two digits per
/// division.
const PAIRS: &[u8; 200] = b"\
0001020304050607080910111213141516171819\
2021222324252627282930313233343536373839\
4041424344454647484950515253545556575859\
6061626364656667686970717273747576777879\
8081828384858687888990919293949596979899";

/// Appends a decimal integer (without the formatting machinery: indices dominate
/// the size of text meshes).
#[inline]
pub(crate) fn push_uint(buf: &mut Vec<u8>, v: u64) {
    match u32::try_from(v) {
        Ok(v) if v < 100_000_000 => push_small_uint(buf, v),
        _ => push_big_uint(buf, v),
    }
}

/// Up to 8 digits, built in one 64-bit word and stored at once: digits written one
/// pair at a time into a scratch array and copied out stalled on every number
/// (narrow stores read back by a wider load).
#[inline]
fn push_small_uint(buf: &mut Vec<u8>, v: u32) {
    let n = v.checked_ilog10().map_or(1, |l| l as usize + 1);
    // Little-endian: the first byte in memory is the most significant digit.
    let word = u64::from(four_digits(v / 10_000)) | u64::from(four_digits(v % 10_000)) << 32;
    // Drop the leading zeros; the 8 - n bytes past the number are cut off again.
    let bytes = (word >> (8 * (8 - n))).to_le_bytes();
    buf.extend_from_slice(&bytes);
    buf.truncate(buf.len() - (8 - n));
}

/// The four ASCII digits of `x` < 10000 (with leading zeros), first digit lowest.
#[inline]
fn four_digits(x: u32) -> u32 {
    let pair = |p: u32| {
        let i = p as usize * 2;
        u32::from(u16::from_le_bytes([PAIRS[i], PAIRS[i + 1]]))
    };
    pair(x / 100) | pair(x % 100) << 16
}

/// Any `u64`, two digits per division.
fn push_big_uint(buf: &mut Vec<u8>, mut v: u64) {
    let mut tmp = [0u8; 20];
    let mut i = tmp.len();
    while v >= 100 {
        let r = (v % 100) as usize * 2;
        v /= 100;
        i -= 2;
        tmp[i..i + 2].copy_from_slice(&PAIRS[r..r + 2]);
    }
    if v >= 10 {
        let r = v as usize * 2;
        i -= 2;
        tmp[i..i + 2].copy_from_slice(&PAIRS[r..r + 2]);
    } else {
        i -= 1;
        tmp[i] = b'0' + v as u8;
    }
    buf.extend_from_slice(&tmp[i..]);
}

/// Appends a signed decimal integer.
#[inline]
pub(crate) fn push_int(buf: &mut Vec<u8>, v: i64) {
    if v < 0 {
        buf.push(b'-');
    }
    push_uint(buf, v.unsigned_abs());
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `parse_f64`/`parse_f32` accept what std's `from_str` accepts, with the same value.
    #[test]
    fn float_parsing_is_std_parsing() {
        fn same<T: std::str::FromStr + Copy + PartialEq + std::fmt::Debug>(
            s: &str,
            ours: Option<T>,
            is_nan: impl Fn(T) -> bool,
        ) {
            let std: Option<T> = s.parse().ok();
            match (ours, std) {
                (Some(a), Some(b)) if is_nan(a) && is_nan(b) => {}
                (a, b) => assert_eq!(a, b, "{s:?}"),
            }
        }
        let mut cases: Vec<String> = [
            "0",
            "-0",
            "+0",
            "1",
            "1.",
            ".5",
            "-.5",
            "+1.5",
            "1e5",
            "1E-5",
            "1e+5",
            "1.5e",
            "e5",
            "",
            ".",
            "+",
            "-",
            "1e",
            "0x10",
            "1_0",
            "1.0.0",
            " 1",
            "1 ",
            "inf",
            "-inf",
            "+Infinity",
            "INF",
            "NaN",
            "nan",
            "-nan",
            "infinit",
            "1e400",
            "-1e400",
            "1e-400",
            "4.9e-324",
            "2.2250738585072011e-308",
            "2.2250738585072014e-308",
            "1.7976931348623157e308",
            "1.7976931348623159e308",
            "0.1",
            "1.3999698807356578",
            "00000000000000000000000000000001.5",
            "1.00000000000000011102230246251565404",
            "9007199254740993",
            "123456789012345678901234567890e-10",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        // Random bit patterns, shortest and exponent forms, and near-halfway digit strings.
        let mut state = 0x9E37_79B9_7F4A_7C15u64;
        for _ in 0..20_000 {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let x = f64::from_bits(state);
            cases.push(format!("{x}"));
            cases.push(format!("{x:e}"));
            cases.push(format!("{:.25e}", x));
            cases.push(format!("{}", f32::from_bits((state >> 32) as u32)));
        }
        for s in &cases {
            same(s, parse_f64(s.as_bytes()), f64::is_nan);
            same(s, parse_f32(s.as_bytes()), f32::is_nan);
        }
    }

    #[test]
    fn numbers() {
        assert_eq!(parse_i64(b"-12"), Some(-12));
        assert_eq!(parse_i64(b"+3"), Some(3));
        assert_eq!(parse_i64(b"3x"), None);
        assert_eq!(parse_i64(b"-"), None);
        assert_eq!(parse_i64(b"99999999999999999999"), None);
        assert_eq!(parse_f64(b"1e-3"), Some(1e-3));
        assert_eq!(parse_f64(b"0.1"), Some(0.1));
        assert!(coord(b"1e400", 2).is_err());
        assert!(coord(b"nan", 2).is_err());
        assert_eq!(
            coord(b"abc", 7).unwrap_err().to_string(),
            "line 7: expected a number, found 'abc'"
        );
    }

    /// `push_num` as it was, through std's formatter: the reference of the new one.
    fn push_num_std(buf: &mut Vec<u8>, x: f64, float: bool) {
        use std::io::Write;
        let _ = if float {
            let y = x as f32;
            let a = y.abs();
            if a == 0.0 || (1e-5..1e16).contains(&a) {
                write!(buf, "{y}")
            } else {
                write!(buf, "{y:e}")
            }
        } else {
            let a = x.abs();
            if a == 0.0 || (1e-5..1e16).contains(&a) {
                write!(buf, "{x}")
            } else {
                write!(buf, "{x:e}")
            }
        };
    }

    #[test]
    fn push_num_is_byte_identical_to_std() {
        let mut vals = vec![
            0.0,
            -0.0,
            1e-5,
            1e16,
            f64::NAN,
            f64::INFINITY,
            -f64::INFINITY,
        ];
        for k in -330..=310 {
            let p: f64 = format!("1e{k}").parse().unwrap();
            vals.extend([p, p.next_up(), p.next_down(), -p, 3.3 * p]);
        }
        // f32 rounding across the range ends.
        vals.extend([9.9999997e-6, 9.99999999e15, 1.0000000001e16, 0.99999999e-5]);
        let mut seed = 0x1234_5678_9ABC_DEF0u64;
        for _ in 0..100_000 {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            vals.push(f64::from_bits(seed));
            vals.push((seed >> 11) as f64 / (1u64 << 53) as f64 * 4.0 - 2.0);
        }
        for x in vals {
            for float in [false, true] {
                let (mut a, mut b) = (Vec::new(), Vec::new());
                push_num(&mut a, x, float);
                push_num_std(&mut b, x, float);
                assert_eq!(a, b, "{:#x} float={float}", x.to_bits());
            }
        }
    }

    #[test]
    fn integers_are_written_as_std_writes_them() {
        let mut vals = vec![0u64, 9, 10, 99, 100, 101, 999, 1000, u64::MAX, u64::MAX - 1];
        for k in 0..20 {
            let p = 10u64.pow(k);
            vals.extend([
                p - 1,
                p,
                p + 1,
                p.saturating_mul(3),
                p.saturating_mul(7).saturating_add(5),
            ]);
        }
        let mut seed = 0x9E37_79B9_7F4A_7C15u64;
        for _ in 0..100_000 {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            vals.extend([seed, seed >> 32, seed >> 45]);
        }
        for v in vals {
            let mut b = Vec::new();
            push_uint(&mut b, v);
            assert_eq!(b, v.to_string().as_bytes());
            for i in [v as i64, (v as i64).wrapping_neg(), i64::MIN, i64::MAX] {
                let mut b = Vec::new();
                push_int(&mut b, i);
                assert_eq!(b, i.to_string().as_bytes());
            }
        }
    }

    #[test]
    fn lexer_tracks_lines_and_comments() {
        let mut lx = Lexer::new(b"OFF # c\n 3 1 0\n\n1 2 #x\n3", true);
        let t = lx.next_tok().unwrap();
        assert_eq!((t.s, t.line, t.first_on_line), (&b"OFF"[..], 1, true));
        assert_eq!(lx.tokens_left_on_line(), 0);
        let t = lx.next_tok().unwrap();
        assert_eq!((t.s, t.line, t.first_on_line), (&b"3"[..], 2, true));
        assert_eq!(lx.tokens_left_on_line(), 2);
        lx.next_tok();
        let t = lx.next_tok().unwrap();
        assert!(!t.first_on_line);
        let t = lx.next_tok().unwrap();
        assert_eq!((t.s, t.line), (&b"1"[..], 4));
        assert_eq!(lx.tokens_left_on_line(), 1);
        lx.next_tok();
        let t = lx.next_tok().unwrap();
        assert_eq!((t.s, t.line, t.first_on_line), (&b"3"[..], 5, true));
        assert!(lx.next_tok().is_none());
        assert!(lx.expect("a face").is_err());
    }
}
