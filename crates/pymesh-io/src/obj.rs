//! Wavefront OBJ.
//!
//! Our own parser, not the `tobj` crate: tobj (4.x) requires three coordinates per
//! `v` line (PyMesh reads 2-coordinate lines as a 2D mesh), reports errors as bare
//! enum values without line numbers, and folds `l` polylines into its face lists
//! instead of letting us count and drop them. Parsing OBJ's geometry subset is small
//! and lets every error carry its line.
//!
//! Read: `v` (2 coordinates → 2D, 3 or more → 3D, extra values such as vertex
//! colours dropped and never checked), `f` corners `v`, `v/vt`, `v/vt/vn`, `v//vn`
//! with 1-based or negative (relative) indices; `vt`/`vn` references are range-checked
//! but not kept. `vt`, `vn`, `vp`, `l`, `p`, `g`, `o`, `s`, `usemtl`, `mtllib` and the
//! free-form statements are counted in `ReadInfo::dropped`; unknown lines are skipped
//! with a note. Faces with fewer than 3 corners are dropped with a note.
//! Write: a comment line, `v` lines (2 coordinates for 2D meshes), 1-based `f` lines.

use std::borrow::Cow;
use std::io::Write;

use pymesh_core::Mesh;

use crate::error::{IoError, quote};
use crate::poly::Polygons;
use crate::text::{
    check_no_nul, coord, coord_or_any, is_space, parse_i64, push_num, push_uint, short_uint,
    strip_bom, tokens, write_rows,
};
use crate::{ReadInfo, ReadOptions, WriteOptions};

const FREEFORM: &[&[u8]] = &[
    b"cstype",
    b"deg",
    b"bmat",
    b"step",
    b"curv",
    b"curv2",
    b"surf",
    b"parm",
    b"trim",
    b"hole",
    b"scrv",
    b"sp",
    b"end",
    b"con",
    b"mg",
    b"lod",
    b"usemap",
    b"maplib",
    b"shadow_obj",
    b"trace_obj",
    b"ctech",
    b"stech",
    b"bevel",
    b"c_interp",
    b"d_interp",
];

const STATEMENTS: &[&[u8]] = &[
    b"v", b"vt", b"vn", b"vp", b"f", b"l", b"p", b"o", b"g", b"s", b"usemtl", b"mtllib",
];

/// Whether the first statement of the text looks like OBJ.
pub(crate) fn sniff(b: &[u8]) -> bool {
    let head = &b[..b.len().min(8192)];
    let mut comments = 0;
    for line in head.split(|&c| c == b'\n').take(64) {
        let t = trim(line);
        if t.is_empty() {
            continue;
        }
        if t[0] == b'#' {
            comments += 1;
            continue;
        }
        let kw = t.split(|&c| is_space(c)).next().unwrap_or(b"");
        return STATEMENTS.contains(&kw) && t.len() > kw.len();
    }
    comments > 0
}

fn trim(mut s: &[u8]) -> &[u8] {
    while let [first, rest @ ..] = s {
        if is_space(*first) {
            s = rest;
        } else {
            break;
        }
    }
    while let [rest @ .., last] = s {
        if is_space(*last) {
            s = rest;
        } else {
            break;
        }
    }
    s
}

/// Lines with `\r` stripped and `\`-continuations joined; yields (first line number, text).
struct Lines<'a> {
    b: &'a [u8],
    pos: usize,
    line: usize,
}

impl<'a> Lines<'a> {
    fn raw(&mut self) -> Option<&'a [u8]> {
        if self.pos >= self.b.len() {
            return None;
        }
        let rest = &self.b[self.pos..];
        let end = memchr::memchr(b'\n', rest).unwrap_or(rest.len());
        self.pos += end + 1;
        self.line += 1;
        Some(trim(&rest[..end]))
    }

    fn next_line(&mut self) -> Option<(usize, Cow<'a, [u8]>)> {
        let first = self.raw()?;
        let start = self.line;
        if !first.ends_with(b"\\") {
            return Some((start, Cow::Borrowed(first)));
        }
        let mut buf = first[..first.len() - 1].to_vec();
        while let Some(next) = self.raw() {
            buf.push(b' ');
            if let Some(body) = next.strip_suffix(b"\\") {
                buf.extend_from_slice(body);
            } else {
                buf.extend_from_slice(next);
                break;
            }
        }
        Some((start, Cow::Owned(buf)))
    }
}

/// Cuts a `#` comment that starts a token.
fn strip_comment(s: &[u8]) -> &[u8] {
    if memchr::memchr(b'#', s).is_none() {
        return s;
    }
    let mut prev_space = true;
    for (i, &c) in s.iter().enumerate() {
        if c == b'#' && prev_space {
            return &s[..i];
        }
        prev_space = is_space(c);
    }
    s
}

#[derive(Clone, Copy)]
enum Kind {
    Vertex,
    Texture,
    Normal,
}

impl Kind {
    fn what(self) -> (&'static str, &'static str) {
        match self {
            Kind::Vertex => ("face index", "vertices"),
            Kind::Texture => ("texture index", "texture coordinates"),
            Kind::Normal => ("normal index", "normals"),
        }
    }
}

struct Pending {
    index: i64,
    line: usize,
    kind: Kind,
}

fn out_of_range(line: usize, kind: Kind, index: i64, count: usize) -> IoError {
    let (what, noun) = kind.what();
    IoError::parse(
        line,
        format!("{what} {index} out of range ({count} {noun})"),
    )
}

/// Resolves a 1-based or negative OBJ index against the `count` elements seen so far.
fn resolve(
    tok: &[u8],
    count: usize,
    line: usize,
    kind: Kind,
    pending: &mut Vec<Pending>,
) -> Result<u32, IoError> {
    let (what, _) = kind.what();
    let i =
        parse_i64(tok).ok_or_else(|| IoError::parse(line, format!("bad {what} {}", quote(tok))))?;
    let r = match i {
        0 => {
            return Err(IoError::parse(
                line,
                format!("{what} 0 is invalid (OBJ indices start at 1)"),
            ));
        }
        i if i > 0 => {
            if i as u64 > count as u64 {
                // Possibly a forward reference: checked against the final count.
                pending.push(Pending {
                    index: i,
                    line,
                    kind,
                });
            }
            i - 1
        }
        i => {
            let r = count as i64 + i;
            if r < 0 {
                return Err(out_of_range(line, kind, i, count));
            }
            r
        }
    };
    u32::try_from(r).map_err(|_| out_of_range(line, kind, i, count))
}

#[derive(Default)]
struct Counts {
    vt: usize,
    vn: usize,
    vp: usize,
    l: usize,
    p: usize,
    g: usize,
    o: usize,
    s: usize,
    usemtl: usize,
    mtllib: usize,
    freeform: usize,
    extra_values: usize,
    small_faces: usize,
    unknown: usize,
    first_unknown: Option<(usize, String)>,
    recognised: usize,
}

impl Counts {
    /// Counts a statement other than `v` and `f` (`line`, `text` name an unknown one).
    fn count(&mut self, kw: &[u8], line: usize, text: &[u8]) {
        match kw {
            b"vt" => self.vt += 1,
            b"vn" => self.vn += 1,
            b"vp" => self.vp += 1,
            b"l" => self.l += 1,
            b"p" => self.p += 1,
            b"g" => self.g += 1,
            b"o" => self.o += 1,
            b"s" => self.s += 1,
            b"usemtl" => self.usemtl += 1,
            b"mtllib" => self.mtllib += 1,
            kw if FREEFORM.contains(&kw) => self.freeform += 1,
            _ => {
                self.recognised -= 1;
                self.unknown += 1;
                if self.first_unknown.is_none() {
                    self.first_unknown = Some((line, quote(text)));
                }
            }
        }
    }

    /// Adds the counts of a later chunk.
    fn merge(&mut self, o: Counts) {
        self.vt += o.vt;
        self.vn += o.vn;
        self.vp += o.vp;
        self.l += o.l;
        self.p += o.p;
        self.g += o.g;
        self.o += o.o;
        self.s += o.s;
        self.usemtl += o.usemtl;
        self.mtllib += o.mtllib;
        self.freeform += o.freeform;
        self.extra_values += o.extra_values;
        self.small_faces += o.small_faces;
        self.unknown += o.unknown;
        self.first_unknown = self.first_unknown.take().or(o.first_unknown);
        self.recognised += o.recognised;
    }
}

/// Bytes per chunk of the parallel parse (the result does not depend on it).
#[cfg(not(fuzzing))]
const CHUNK_BYTES: usize = 1 << 20;
#[cfg(fuzzing)]
const CHUNK_BYTES: usize = 64;

/// Ends of chunks of about [`CHUNK_BYTES`], each just after a newline that ends a
/// logical line (the physical line before it does not end with a `\` continuation).
fn chunk_ends(b: &[u8], size: usize) -> Vec<usize> {
    let mut ends = Vec::new();
    let mut at = 0;
    while b.len() - at > size {
        let mut nl = at + size;
        let end = loop {
            match memchr::memchr(b'\n', &b[nl..]) {
                None => break b.len(),
                Some(p) => {
                    let e = nl + p;
                    let line_start = b[..e]
                        .iter()
                        .rposition(|&c| c == b'\n')
                        .map_or(0, |q| q + 1);
                    if !trim(&b[line_start..e]).ends_with(b"\\") {
                        break e + 1;
                    }
                    nl = e + 1;
                }
            }
        };
        if end >= b.len() {
            break;
        }
        ends.push(end);
        at = end;
    }
    ends.push(b.len());
    ends
}

/// What the first pass learns of a chunk: its newlines and its `v`, `vt`, `vn`
/// statements (so the second pass knows every index's base), and the first vertex's
/// value count.
#[derive(Default, Clone, Copy)]
struct Scan {
    newlines: usize,
    v: usize,
    vt: usize,
    vn: usize,
    /// (line, values) of the first `v`.
    first_v: Option<(usize, usize)>,
}

fn keyword(text: &[u8]) -> (&[u8], &[u8]) {
    let text = strip_comment(text);
    (tokens(text).next().unwrap_or(b""), text)
}

fn scan(text: &[u8], line0: usize) -> Scan {
    let mut s = Scan {
        newlines: memchr::memchr_iter(b'\n', text).count(),
        ..Scan::default()
    };
    let mut lines = Lines {
        b: text,
        pos: 0,
        line: line0,
    };
    while let Some((line, text)) = lines.next_line() {
        let (kw, body) = keyword(&text);
        match kw {
            b"v" => {
                if s.first_v.is_none() {
                    let n = tokens(body).count() - 1;
                    s.first_v = Some((line, n));
                }
                s.v += 1;
            }
            b"vt" => s.vt += 1,
            b"vn" => s.vn += 1,
            _ => {}
        }
    }
    s
}

/// What the second pass gives for a chunk.
#[derive(Default)]
struct Part {
    polys: Polygons,
    pending: Vec<Pending>,
    counts: Counts,
    faces: usize,
    arities: std::collections::BTreeMap<usize, usize>,
}

/// Parses one chunk. `before` holds the `v`/`vt`/`vn` counts and the line number
/// before it, `dim` the first vertex's (dim, line), `verts` the chunk's share of the
/// vertex array (exactly its `v` statements).
fn parse_chunk(
    text: &[u8],
    before: Scan,
    dim: Option<(usize, usize)>,
    verts: &mut [f64],
    any: bool,
) -> Result<Part, IoError> {
    let mut lines = Lines {
        b: text,
        pos: 0,
        line: before.newlines,
    };
    let mut part = Part {
        polys: Polygons::new(),
        ..Part::default()
    };
    let c = &mut part.counts;
    c.vt = before.vt;
    c.vn = before.vn;
    let d = dim.map_or(3, |d| d.0);
    let mut filled = 0usize;
    let mut corners: Vec<u32> = Vec::new();
    while let Some((line, text)) = lines.next_line() {
        let text = strip_comment(&text);
        let mut toks = tokens(text);
        let Some(kw) = toks.next() else { continue };
        c.recognised += 1;
        match kw {
            b"v" => {
                let mut n = 0usize;
                let mut xyz = [0.0f64; 3];
                for t in toks {
                    if n < 3 {
                        xyz[n] = coord_or_any(t, line, any)?;
                    }
                    n += 1;
                }
                if n < 2 {
                    return Err(IoError::parse(
                        line,
                        format!("vertex has {n} coordinate(s), expected 2 or 3"),
                    ));
                }
                let dn = n.min(3);
                if let Some((d0, l0)) = dim
                    && d0 != dn
                {
                    return Err(IoError::parse(
                        line,
                        format!("vertex has {dn} coordinates but the vertex on line {l0} has {d0}"),
                    ));
                }
                if n > 3 {
                    c.extra_values += 1;
                }
                let out = verts
                    .get_mut(filled..filled + d)
                    .ok_or_else(|| IoError::malformed("internal: vertex count changed"))?;
                out.copy_from_slice(&xyz[..d]);
                filled += d;
            }
            b"f" | b"fo" => {
                let nv = before.v + filled / d;
                corners.clear();
                for t in toks {
                    let mut parts = t.split(|&ch| ch == b'/');
                    let v = parts.next().unwrap_or(b"");
                    let vt = parts.next();
                    let vn = parts.next();
                    if parts.next().is_some() {
                        return Err(IoError::parse(
                            line,
                            format!("bad face corner {}", quote(t)),
                        ));
                    }
                    corners.push(resolve(v, nv, line, Kind::Vertex, &mut part.pending)?);
                    if let Some(vt) = vt.filter(|s| !s.is_empty()) {
                        resolve(vt, c.vt, line, Kind::Texture, &mut part.pending)?;
                    }
                    if let Some(vn) = vn.filter(|s| !s.is_empty()) {
                        resolve(vn, c.vn, line, Kind::Normal, &mut part.pending)?;
                    }
                }
                part.faces += 1;
                *part.arities.entry(corners.len()).or_insert(0) += 1;
                if corners.len() < 3 {
                    c.small_faces += 1;
                } else {
                    part.polys.push(&corners);
                }
            }
            kw => c.count(kw, line, text),
        }
    }
    // Counts of this chunk only (the bases were for resolving).
    c.vt -= before.vt;
    c.vn -= before.vn;
    Ok(part)
}

/// One chunk parsed on its own, indices left relative where they depend on what
/// came before (the common case of a well-formed file: one parallel pass).
struct FastPart {
    verts: Vec<f64>,
    dim: Option<usize>,
    polys: Polygons,
    /// (corner position in `polys`, index relative to the chunk's first vertex).
    fix: Vec<(usize, i64)>,
    max_v: u64,
    max_vt: u64,
    max_vn: u64,
    /// Smallest negative-index target relative to the chunk's first vt / vn.
    min_vt: i64,
    min_vn: i64,
    counts: Counts,
    faces: usize,
    arities: Arities,
    /// Lines in the chunk (line numbers in `counts` count from the chunk's start).
    lines: usize,
}

/// Keeps a `v` line of [`fast_chunk`]: the first `min(n, 3)` of its `n ≥ 2` values;
/// `None` (left to the exact two-pass parse) when that dimension differs from the
/// first vertex's.
fn add_vertex(
    dim: &mut Option<usize>,
    verts: &mut Vec<f64>,
    counts: &mut Counts,
    xyz: &[f64; 3],
    n: usize,
) -> Option<()> {
    let d = n.min(3);
    if *dim.get_or_insert(d) != d {
        return None;
    }
    if n > 3 {
        counts.extra_values += 1;
    }
    verts.extend_from_slice(&xyz[..d]);
    Some(())
}

/// Faces per arity: small arities in an array (a map lookup per face took a tenth
/// of the one-pass parse), larger ones in a map.
#[derive(Default)]
struct Arities {
    small: [usize; 8],
    large: std::collections::BTreeMap<usize, usize>,
}

impl Arities {
    #[inline]
    fn add(&mut self, k: usize) {
        match self.small.get_mut(k) {
            Some(n) => *n += 1,
            None => *self.large.entry(k).or_insert(0) += 1,
        }
    }

    /// Adds the counts into `map` (only arities that occurred).
    fn add_to(&self, map: &mut std::collections::BTreeMap<usize, usize>) {
        let small = self.small.iter().enumerate().filter(|(_, n)| **n > 0);
        for (k, &n) in small.chain(self.large.iter().map(|(k, n)| (*k, n))) {
            *map.entry(k).or_insert(0) += n;
        }
    }
}

/// Whether `c` ends a number on a fast line (the generic path takes any other).
#[inline]
fn ends_number(c: u8) -> bool {
    matches!(c, b' ' | b'\t' | b'\r' | b'\n')
}

/// Skips blanks; at a line end, returns the length of the line with its newline.
#[inline]
fn blanks_to_end(b: &[u8], i: &mut usize) -> Option<usize> {
    while *i < b.len() && matches!(b[*i], b' ' | b'\t') {
        *i += 1;
    }
    match b.get(*i) {
        None => Some(*i),
        Some(b'\n') => Some(*i + 1),
        Some(b'\r') if b.get(*i + 1) == Some(&b'\n') => Some(*i + 2),
        _ => None,
    }
}

/// The plainest `v` line (`v` and a blank at `b[0]`; finite numbers, blanks, no
/// comment or continuation): (the first three values, how many, the line's length).
/// `None` sends the line to the generic parse.
#[inline]
fn fast_v(b: &[u8]) -> Option<([f64; 3], usize, usize)> {
    let mut i = 2;
    let mut n = 0;
    let mut xyz = [0.0f64; 3];
    loop {
        if let Some(len) = blanks_to_end(b, &mut i) {
            return Some((xyz, n, len));
        }
        let (x, used) = fast_float2::parse_partial::<f64, _>(&b[i..]).ok()?;
        i += used;
        if (i < b.len() && !ends_number(b[i])) || !x.is_finite() {
            return None;
        }
        if n < 3 {
            xyz[n] = x;
        }
        n += 1;
    }
}

/// A positive index of at most 9 digits at `b[*i]`.
#[inline]
fn fast_index(b: &[u8], i: &mut usize) -> Option<u64> {
    short_uint(b, i).filter(|&v| v > 0)
}

/// The plainest `f` line (`f` and a blank at `b[0]`; corners `v`, `v/t`, `v//n` or
/// `v/t/n` of positive indices): the corners (0-based) into `corners`, the largest
/// `v`, `vt`, `vn` into `max`, and the line's length. `None` sends the line to the
/// generic parse.
#[inline]
fn fast_f(b: &[u8], corners: &mut Vec<u32>, max: &mut [u64; 3]) -> Option<usize> {
    corners.clear();
    let mut i = 2;
    loop {
        if let Some(len) = blanks_to_end(b, &mut i) {
            return Some(len);
        }
        let v = fast_index(b, &mut i)?;
        max[0] = max[0].max(v);
        corners.push((v - 1) as u32);
        if b.get(i) == Some(&b'/') {
            i += 1;
            if b.get(i) != Some(&b'/') {
                max[1] = max[1].max(fast_index(b, &mut i)?);
            }
            if b.get(i) == Some(&b'/') {
                i += 1;
                max[2] = max[2].max(fast_index(b, &mut i)?);
            }
        }
        if i < b.len() && !ends_number(b[i]) {
            return None;
        }
    }
}

/// Parses a chunk without knowing what precedes it; `None` on anything unusual
/// (an error, an index 0, ...), which the exact two-pass parse then reports.
/// Line numbers count from the chunk's start.
fn fast_chunk(text: &[u8]) -> Option<FastPart> {
    let mut lines = Lines {
        b: text,
        pos: 0,
        line: 0,
    };
    let mut p = FastPart {
        verts: Vec::new(),
        dim: None,
        polys: Polygons::new(),
        fix: Vec::new(),
        max_v: 0,
        max_vt: 0,
        max_vn: 0,
        min_vt: 0,
        min_vn: 0,
        counts: Counts::default(),
        faces: 0,
        arities: Default::default(),
        lines: 0,
    };
    let c = &mut p.counts;
    let mut corners: Vec<u32> = Vec::new();
    let mut rel: Vec<(usize, i64)> = Vec::new();
    let mut max = [0u64; 3];
    loop {
        // The plainest `v` and `f` lines without tokenizing (most lines of most files).
        let rest = &text[lines.pos.min(text.len())..];
        if rest.len() > 2 && matches!(rest[1], b' ' | b'\t') {
            if rest[0] == b'v'
                && let Some((xyz, n, len)) = fast_v(rest)
                && n >= 2
            {
                add_vertex(&mut p.dim, &mut p.verts, c, &xyz, n)?;
                c.recognised += 1;
                lines.pos += len;
                lines.line += 1;
                continue;
            }
            if rest[0] == b'f'
                && let Some(len) = fast_f(rest, &mut corners, &mut max)
            {
                p.faces += 1;
                p.arities.add(corners.len());
                if corners.len() < 3 {
                    c.small_faces += 1;
                } else {
                    p.polys.push(&corners);
                }
                c.recognised += 1;
                lines.pos += len;
                lines.line += 1;
                continue;
            }
        }
        let Some((line, text)) = lines.next_line() else {
            break;
        };
        let text = strip_comment(&text);
        let mut toks = tokens(text);
        let Some(kw) = toks.next() else { continue };
        c.recognised += 1;
        match kw {
            b"v" => {
                let mut n = 0usize;
                let mut xyz = [0.0f64; 3];
                for t in toks {
                    if n < 3 {
                        xyz[n] = coord(t, line).ok()?;
                    }
                    n += 1;
                }
                if n < 2 {
                    return None;
                }
                add_vertex(&mut p.dim, &mut p.verts, c, &xyz, n)?;
            }
            b"f" | b"fo" => {
                let nv = (p.verts.len() / p.dim.unwrap_or(3)) as i64;
                corners.clear();
                rel.clear();
                for t in toks {
                    let mut parts = t.split(|&ch| ch == b'/');
                    let v = parse_i64(parts.next().unwrap_or(b""))?;
                    let vt = parts.next();
                    let vn = parts.next();
                    if parts.next().is_some() {
                        return None;
                    }
                    match v {
                        0 => return None,
                        v if v > 0 => {
                            p.max_v = p.max_v.max(v as u64);
                            corners.push(u32::try_from(v - 1).ok()?);
                        }
                        v => {
                            rel.push((corners.len(), nv + v));
                            corners.push(0);
                        }
                    }
                    for (r, count, max, min) in [
                        (vt, c.vt as i64, &mut p.max_vt, &mut p.min_vt),
                        (vn, c.vn as i64, &mut p.max_vn, &mut p.min_vn),
                    ] {
                        if let Some(r) = r.filter(|s| !s.is_empty()) {
                            match parse_i64(r)? {
                                0 => return None,
                                i if i > 0 => *max = (*max).max(i as u64),
                                i => *min = (*min).min(count + i),
                            }
                        }
                    }
                }
                p.faces += 1;
                p.arities.add(corners.len());
                if corners.len() < 3 {
                    c.small_faces += 1;
                } else {
                    let at = p.polys.len();
                    p.fix.extend(rel.iter().map(|&(j, r)| (at + j, r)));
                    p.polys.push(&corners);
                }
            }
            kw => c.count(kw, line, text),
        }
    }
    p.max_v = p.max_v.max(max[0]);
    p.max_vt = p.max_vt.max(max[1]);
    p.max_vn = p.max_vn.max(max[2]);
    p.lines = lines.line;
    Some(p)
}

/// The one-pass parallel read of a well-formed file (see [`fast_chunk`]); `None`
/// sends the file to the exact two-pass read.
fn read_one_pass(texts: &[&[u8]], info: &mut ReadInfo) -> Option<Mesh> {
    use rayon::prelude::*;
    let parts: Vec<Option<FastPart>> = texts.par_iter().map(|t| fast_chunk(t)).collect();
    let parts: Vec<FastPart> = parts.into_iter().collect::<Option<_>>()?;
    let dim = parts.iter().find_map(|p| p.dim);
    if parts.iter().any(|p| p.dim.is_some() && p.dim != dim) {
        return None;
    }
    let d = dim.unwrap_or(3);
    let (mut nv, mut nvt, mut nvn) = (0i64, 0i64, 0i64);
    let mut polys = Polygons::new();
    let mut c = Counts::default();
    let mut faces = 0usize;
    let mut arities = std::collections::BTreeMap::new();
    let mut verts = Vec::with_capacity(parts.iter().map(|p| p.verts.len()).sum());
    let (mut max_v, mut max_vt, mut max_vn) = (0u64, 0u64, 0u64);
    let mut line_base = 0;
    for mut p in parts {
        if let Some((line, _)) = &mut p.counts.first_unknown {
            *line += line_base;
        }
        line_base += p.lines;
        // Negative references must land at or after the first element of the file.
        if nvt + p.min_vt < 0 || nvn + p.min_vn < 0 {
            return None;
        }
        for &(at, r) in &p.fix {
            let v = u32::try_from(nv + r).ok()?;
            p.polys.set(at, v);
        }
        nv += (p.verts.len() / d) as i64;
        nvt += p.counts.vt as i64;
        nvn += p.counts.vn as i64;
        max_v = max_v.max(p.max_v);
        max_vt = max_vt.max(p.max_vt);
        max_vn = max_vn.max(p.max_vn);
        verts.extend_from_slice(&p.verts);
        polys.append(p.polys);
        faces += p.faces;
        p.arities.add_to(&mut arities);
        c.merge(p.counts);
    }
    // Positive references are checked against the final counts (forward references
    // are allowed, as in the sequential parse).
    if max_v > nv as u64 || max_vt > nvt as u64 || max_vn > nvn as u64 {
        return None;
    }
    if c.recognised == 0 && c.first_unknown.is_some() {
        return None;
    }
    info.num_input_faces += faces;
    for (k, n) in arities {
        *info.face_arities.entry(k).or_insert(0) += n;
    }
    #[cfg(test)]
    ONE_PASS.with(|h| h.set(h.get() + 1));
    Some(finish(verts, d, polys, c, info))
}

#[cfg(test)]
thread_local! {
    /// Reads that took the one-pass path on this thread (the tests check it ran).
    static ONE_PASS: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
}

/// Reads OBJ in two parallel passes over line-aligned chunks: the first counts each
/// chunk's `v`/`vt`/`vn` statements and lines, so that the second can parse every
/// chunk on its own with the exact indices, line numbers and vertex slots a
/// sequential parse would have. The first error in file order is reported.
pub(crate) fn read(bytes: &[u8], opts: &ReadOptions, info: &mut ReadInfo) -> Result<Mesh, IoError> {
    read_chunked(bytes, info, CHUNK_BYTES, opts.allow_non_finite)
}

/// [`read`] with chunks of about `chunk` bytes (the tests vary it).
fn read_chunked(
    bytes: &[u8],
    info: &mut ReadInfo,
    chunk: usize,
    any: bool,
) -> Result<Mesh, IoError> {
    use rayon::prelude::*;
    let b = strip_bom(bytes);
    check_no_nul(b, "OBJ")?;
    let ends = chunk_ends(b, chunk);
    let texts: Vec<&[u8]> = ends
        .iter()
        .scan(0, |start, &end| {
            let t = &b[*start..end];
            *start = end;
            Some(t)
        })
        .collect();
    if texts.len() > 1
        && let Some(mesh) = read_one_pass(&texts, info)
    {
        return Ok(mesh);
    }
    // Pass 1, then the bases of each chunk: line, v, vt, vn before it.
    let line_bases: Vec<usize> = texts
        .iter()
        .scan(0, |acc, t| {
            let l = *acc;
            *acc += memchr::memchr_iter(b'\n', t).count();
            Some(l)
        })
        .collect();
    let scans: Vec<Scan> = texts
        .par_iter()
        .zip(&line_bases)
        .map(|(t, &l)| scan(t, l))
        .collect();
    let mut befores = Vec::with_capacity(scans.len());
    let mut acc = Scan::default();
    let mut first_v = None;
    for s in &scans {
        befores.push(acc);
        acc.newlines += s.newlines;
        acc.v += s.v;
        acc.vt += s.vt;
        acc.vn += s.vn;
        first_v = first_v.or(s.first_v);
    }
    let dim = first_v.map(|(line, n)| (n.clamp(2, 3), line));
    let d = dim.map_or(3, |d| d.0);
    let mut verts = vec![0f64; acc.v * d];
    let parts: Vec<Result<Part, IoError>> = {
        let mut slices = Vec::with_capacity(scans.len());
        let mut rest = &mut verts[..];
        for s in &scans {
            let (a, r) = rest.split_at_mut(s.v * d);
            slices.push(a);
            rest = r;
        }
        texts
            .par_iter()
            .zip(befores)
            .zip(slices)
            .map(|((t, before), slice)| parse_chunk(t, before, dim, slice, any))
            .collect()
    };
    let mut polys = Polygons::new();
    let mut pending = Vec::new();
    let mut c = Counts::default();
    for part in parts {
        let p = part?;
        polys.append(p.polys);
        pending.extend(p.pending);
        info.num_input_faces += p.faces;
        for (k, n) in p.arities {
            *info.face_arities.entry(k).or_insert(0) += n;
        }
        c.merge(p.counts);
    }

    if let (0, Some((line, text))) = (c.recognised, &c.first_unknown) {
        return Err(IoError::parse(
            *line,
            format!("not an OBJ file: unrecognised statement {text}"),
        ));
    }
    let dim = d;
    let nv = verts.len() / dim;
    for p in &pending {
        let count = match p.kind {
            Kind::Vertex => nv,
            Kind::Texture => c.vt,
            Kind::Normal => c.vn,
        };
        if p.index as u64 > count as u64 {
            return Err(out_of_range(p.line, p.kind, p.index, count));
        }
    }

    Ok(finish(verts, dim, polys, c, info))
}

/// The report of what was dropped, the face policy, and the mesh.
fn finish(verts: Vec<f64>, dim: usize, polys: Polygons, c: Counts, info: &mut ReadInfo) -> Mesh {
    let d = &mut info.dropped;
    let mut drop = |n: usize, what: &str, key: &str| {
        if n > 0 {
            d.push(format!("{what} ({key}: {n})"));
        }
    };
    drop(c.vn, "vertex normals", "vn");
    drop(c.vt, "texture coordinates", "vt");
    drop(c.vp, "parameter-space vertices", "vp");
    drop(c.l, "lines", "l");
    drop(c.p, "points", "p");
    drop(c.g, "groups", "g");
    drop(c.o, "objects", "o");
    drop(c.s, "smoothing groups", "s");
    drop(c.usemtl, "materials", "usemtl");
    drop(c.mtllib, "material libraries", "mtllib");
    drop(c.freeform, "free-form geometry statements", "curv/surf/...");
    drop(
        c.extra_values,
        "extra values after the coordinates, e.g. vertex colours",
        "v lines",
    );
    if c.small_faces > 0 {
        info.dropped.push(format!(
            "faces with fewer than 3 vertices ({})",
            c.small_faces
        ));
    }
    if let Some((line, text)) = c.first_unknown {
        info.notes.push(format!(
            "skipped {} unrecognised line(s), the first at line {line}: {text}",
            c.unknown
        ));
    }

    let faces = polys.finish(&verts, dim, info);
    Mesh {
        dim,
        vertices: verts,
        faces: faces.faces,
        vertex_per_face: faces.vertex_per_face,
        ..Mesh::empty(dim)
    }
}

/// Writes a number as [`push_num`] formats it.
pub(crate) fn write_num(w: &mut dyn Write, x: f64, float: bool) -> std::io::Result<()> {
    let mut b = Vec::with_capacity(24);
    push_num(&mut b, x, float);
    w.write_all(&b)
}

pub(crate) fn write(w: &mut dyn Write, mesh: &Mesh, opts: &WriteOptions) -> Result<(), IoError> {
    w.write_all(b"# Generated with pymesh\n")?;
    let dim = mesh.dim;
    write_rows(w, mesh.num_vertices(), |i, b| {
        b.push(b'v');
        for &x in &mesh.vertices[i * dim..(i + 1) * dim] {
            b.push(b' ');
            push_num(b, x, opts.float);
        }
        b.push(b'\n');
    })?;
    write_rows(w, mesh.num_faces(), |i, b| {
        b.push(b'f');
        for &v in mesh.face(i) {
            b.push(b' ');
            push_uint(b, u64::from(v) + 1);
        }
        b.push(b'\n');
    })?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Format, read_mesh};

    fn rd(s: &str) -> Result<(Mesh, ReadInfo), IoError> {
        read_mesh(s.as_bytes(), Format::Obj, &ReadOptions::default())
    }

    #[test]
    fn corners_negative_indices_and_drops() {
        let (m, info) = rd(
            "# c\nv 0 0 0\nv 1 0 0\nv 1 1 0 0.5 0.5 nan\nv 0 1 0\nvt 0 0\nvn 0 0 1\n\
             g a\nf 1/1/1 2/1/1 3//1\nf -4 -2 -1\nl 1 2\nusemtl x\n",
        )
        .unwrap();
        assert_eq!(m.faces, vec![0, 1, 2, 0, 2, 3]);
        assert_eq!(m.dim, 3);
        assert_eq!(info.num_input_faces, 2);
        assert!(info.dropped.contains(&"lines (l: 1)".to_string()));
        assert!(info.dropped.iter().any(|d| d.starts_with("extra values")));
        assert!(info.dropped.contains(&"groups (g: 1)".to_string()));
    }

    #[test]
    fn two_d_quads_kept() {
        let (m, _) = rd("v 0 0\nv 1 0\nv 1 1\nv 0 1\nf 1 2 3 4\n").unwrap();
        assert_eq!((m.dim, m.vertex_per_face, m.num_faces()), (2, 4, 1));
    }

    #[test]
    fn mixed_and_polygons_triangulated() {
        let (m, info) =
            rd("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nf 1 2 3 4\nf 2 5 3\n").unwrap();
        assert_eq!(m.num_faces(), 3);
        assert!(info.triangulated);
        assert_eq!(info.face_arities.get(&4), Some(&1));
        let (m, _) = rd("v 0 0\nv 1 0\nv 2 1\nv 1 2\nv 0 1\nf 1 2 3 4 5\n").unwrap();
        assert_eq!((m.num_faces(), m.vertex_per_face), (3, 3));
    }

    #[test]
    fn continuation_crlf_tabs_bom() {
        let (m, _) = rd("\u{feff}v\t0 0 0 \r\nv 1 0 0\r\nv 0 1 0\r\nf 1 \\\r\n 2 3\r\n").unwrap();
        assert_eq!(m.faces, vec![0, 1, 2]);
    }

    #[test]
    fn forward_references_allowed_but_checked() {
        let (m, _) = rd("f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n").unwrap();
        assert_eq!(m.num_faces(), 1);
        let e = rd("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 99\n").unwrap_err();
        assert_eq!(
            e.to_string(),
            "line 5: face index 99 out of range (3 vertices)"
        );
    }

    #[test]
    fn errors_have_lines() {
        let cases = [
            ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", 4),
            ("v 0 0 0\nv 1 abc 0\n", 2),
            ("v 0 0 0\nv 1e400 0 0\n", 2),
            ("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/5 2 3\n", 5),
            ("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//7 2 3\n", 5),
            ("v 0 0 0\nv 1 0\n", 2),
            ("v 0 0 0\nf 1 -2 1\n", 2),
            ("v 0\n", 1),
            ("v 0 0 0\nf 1 x 1\n", 2),
        ];
        for (s, line) in cases {
            let e = rd(s).unwrap_err();
            assert_eq!(e.line(), Some(line), "{s:?}: {e}");
        }
        assert!(rd("\x00\x01garbage").is_err());
        assert!(rd("hello world\nfoo bar\n").is_err());
    }

    /// Every chunk size gives the sequential result: mesh, report and first error.
    #[test]
    fn chunked_parse_is_the_sequential_parse() {
        let mut big = String::from("# header\nvt 0 0\nvn 0 0 1\n");
        for i in 0..60 {
            big += &format!("v {i} {} 0.5\n", i % 7);
            if i % 9 == 0 {
                big += "g part\nvt 1 1\n";
            }
            if i >= 3 {
                big += &format!("f -1 -2/-1 {}//1 \\\n  -3\n", i - 1);
            }
            if i % 13 == 0 {
                big += "usemtl m\nweird line\nf 1 2\n";
            }
        }
        big += "f 1 2 60\n";
        let texts = [
            big.clone(),
            big.replace("f 1 2 60", "f 1 2 99"),
            big.replace("v 30 2 0.5", "v 30 2"),
            big.replace("v 40 5 0.5", "v 40 x 0.5"),
            big.replace("f -1 -2/-1 44//1", "f -1 -2/-9 44//1"),
            big.replace("f -1 -2/-1 20//1", "f -1 -99 20//1"),
            "v 1\nv 1 2 3\n".into(),
            "f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n".into(),
            "nothing here\nat all\n".into(),
            String::new(),
        ];
        let before = ONE_PASS.with(|h| h.get());
        for t in &texts {
            let mut i0 = ReadInfo::default();
            let want = read_chunked(t.as_bytes(), &mut i0, usize::MAX, false);
            for size in [1, 5, 17, 64, 300] {
                let mut i1 = ReadInfo::default();
                let got = read_chunked(t.as_bytes(), &mut i1, size, false);
                match (&want, &got) {
                    (Ok(a), Ok(b)) => {
                        assert_eq!(a, b, "size {size}");
                        assert_eq!(i0, i1, "size {size}");
                    }
                    (Err(a), Err(b)) => assert_eq!(a.to_string(), b.to_string(), "size {size}"),
                    _ => panic!("size {size}: {want:?} vs {got:?}"),
                }
            }
        }
        // The one-pass path ran (on the well-formed texts, in several chunks).
        assert!(ONE_PASS.with(|h| h.get()) >= before + 5);
    }

    #[test]
    fn unknown_lines_noted() {
        let (m, info) = rd("v 0 0 0\nv 1 0 0\nv 0 1 0\n16/16/16\nf 1 2 3\n").unwrap();
        assert_eq!(m.num_faces(), 1);
        assert_eq!(info.notes.len(), 1);
    }
}
