//! Stanford PLY: ASCII, binary little- and big-endian.
//!
//! `ply-rs-bw` parses the header and decodes each record (ASCII tokens, every scalar
//! type, list counts including negative ones, both byte orders) and writes the header
//! and records. Around it, this module does what that crate leaves to its caller and
//! that we need for safety and for line numbers:
//! - the magic line is checked first, and header errors are turned into one-line
//!   messages naming the offending header line;
//! - duplicate element/property names are refused (the crate's maps would silently
//!   merge them and then misread the body);
//! - element counts are checked against the body size before any record is read
//!   (binary: the exact minimum size of each record from its property types; ASCII:
//!   at least one byte per value), so no count can make us allocate or loop;
//! - the record loop is ours (`read_ascii_element` / `read_*_endian_element` per
//!   record), so errors carry the record's line (ASCII) or byte offset (binary),
//!   an ASCII record with too many values is an error (the crate ignores extras),
//!   data after the last record is an error (ASCII) or a note (binary), and
//!   elements without properties are skipped (the crate would loop over them).
//!
//! Read: positions from `vertex` `x, y[, z]` (dim 2 without `z`); faces from the
//! `face` list `vertex_indices` (or `vertex_index`); voxels (tets/hexes) from the
//! `voxel` list `vertex_indices`, whose boundary then gives the faces (PyMesh); a
//! `tristrips` list with -1 restarts gives triangles (orientation alternating along
//! each strip, triangles with a repeated index skipped). Every other property `p` of
//! `vertex`/`face`/`voxel` becomes attribute `<element>_p` (lists of one length k:
//! width k). Other elements are dropped with a note.
//!
//! Write: binary little-endian unless `ascii`, comment "Generated with pymesh",
//! `vertex` x y [z] (double, or float), `face` `list uchar int vertex_indices`, `voxel`
//! likewise when there are voxels, then each attribute of the domain with its domain
//! prefix stripped: width 1 a scalar, wider a list; `red/green/blue/alpha` as uchar when
//! their values are integers in 0..=255, everything else double (or float).

use std::collections::{BTreeSet, HashSet};
use std::io::{Cursor, Write};

use ply_rs_bw::parser::{Parser, Reader};
use ply_rs_bw::ply::{
    Addable, ElementDef, Encoding, Header, Property, PropertyAccess, PropertyAccessResult,
    PropertyDef, PropertyType, ScalarType, Version,
};
use ply_rs_bw::writer::Writer;
use pymesh_core::{Domain, Mesh};

use crate::error::{IoError, one_line, quote};
use crate::poly::{Polygons, spread_rows};
use crate::text::{is_space, parse_f64, push_num, push_uint, strip_bom, write_rows};
use crate::{ReadInfo, ReadOptions, WriteOptions};

// ---------------------------------------------------------------------------------
// Reading
// ---------------------------------------------------------------------------------

/// One decoded value: every PLY scalar type converts to `f64` exactly.
#[derive(Debug)]
enum Val {
    S(f64),
    L(Vec<f64>),
}

/// A record as the parser fills it: values in property order.
#[derive(Debug)]
struct Rec {
    vals: Vec<Val>,
}

fn to_f64s<T: Copy + Into<f64>>(v: &[T]) -> Vec<f64> {
    v.iter().map(|&x| x.into()).collect()
}

impl PropertyAccess for Rec {
    fn new() -> Self {
        Rec {
            vals: Vec::with_capacity(4),
        }
    }

    fn set_property(&mut self, _name: &str, p: Property) -> PropertyAccessResult {
        let v = match p {
            Property::Char(x) => Val::S(x.into()),
            Property::UChar(x) => Val::S(x.into()),
            Property::Short(x) => Val::S(x.into()),
            Property::UShort(x) => Val::S(x.into()),
            Property::Int(x) => Val::S(x.into()),
            Property::UInt(x) => Val::S(x.into()),
            Property::Float(x) => Val::S(x.into()),
            Property::Double(x) => Val::S(x),
            Property::ListChar(v) => Val::L(to_f64s(&v)),
            Property::ListUChar(v) => Val::L(to_f64s(&v)),
            Property::ListShort(v) => Val::L(to_f64s(&v)),
            Property::ListUShort(v) => Val::L(to_f64s(&v)),
            Property::ListInt(v) => Val::L(to_f64s(&v)),
            Property::ListUInt(v) => Val::L(to_f64s(&v)),
            Property::ListFloat(v) => Val::L(to_f64s(&v)),
            Property::ListDouble(v) => Val::L(v),
        };
        self.vals.push(v);
        PropertyAccessResult::Set
    }
}

/// The values of one property over all records of an element.
#[derive(Debug, Default)]
struct Column {
    name: String,
    is_list: bool,
    /// Scalars, or all list entries concatenated.
    values: Vec<f64>,
    /// List lengths (lists only).
    lens: Vec<u32>,
}

impl Column {
    fn list(&self, r: usize, offsets: &[usize]) -> &[f64] {
        &self.values[offsets[r]..offsets[r + 1]]
    }

    fn offsets(&self) -> Vec<usize> {
        let mut o = Vec::with_capacity(self.lens.len() + 1);
        o.push(0);
        let mut acc = 0usize;
        for &l in &self.lens {
            acc += l as usize;
            o.push(acc);
        }
        o
    }

    /// The common length of every list, if they all have the same.
    fn uniform_len(&self) -> Option<usize> {
        let first = *self.lens.first()?;
        self.lens
            .iter()
            .all(|&l| l == first)
            .then_some(first as usize)
    }
}

/// Where a record is, for error messages.
#[derive(Debug, Clone, Copy)]
enum Pos {
    Line(usize),
}

impl Pos {
    fn err(self, msg: impl Into<String>) -> IoError {
        match self {
            Pos::Line(l) => IoError::parse(l, msg),
        }
    }
}

fn scalar_size(t: &ScalarType) -> u128 {
    match t {
        ScalarType::Char | ScalarType::UChar => 1,
        ScalarType::Short | ScalarType::UShort => 2,
        ScalarType::Int | ScalarType::UInt | ScalarType::Float => 4,
        ScalarType::Double => 8,
    }
}

fn min_record_size(e: &ElementDef) -> u128 {
    e.properties
        .values()
        .map(|p| match &p.data_type {
            PropertyType::Scalar(t) => scalar_size(t),
            PropertyType::List(c, _) => scalar_size(c),
        })
        .sum()
}

/// Checks the header text for duplicate names; returns the line of each `element`.
fn scan_header(text: &[u8]) -> Result<Vec<usize>, IoError> {
    let mut lines = Vec::new();
    let mut elements: HashSet<&[u8]> = HashSet::new();
    let mut props: HashSet<&[u8]> = HashSet::new();
    let mut current: &[u8] = b"";
    for (i, line) in text.split(|&c| c == b'\n').enumerate() {
        let mut toks = line.split(|&c| is_space(c)).filter(|t| !t.is_empty());
        match toks.next() {
            Some(b"element") => {
                let name = toks.next().unwrap_or(b"");
                if !elements.insert(name) {
                    return Err(IoError::parse(
                        i + 1,
                        format!("duplicate PLY element {}", quote(name)),
                    ));
                }
                lines.push(i + 1);
                current = name;
                props.clear();
            }
            Some(b"property") => {
                let name = toks.next_back().unwrap_or(b"");
                if !props.insert(name) {
                    return Err(IoError::parse(
                        i + 1,
                        format!(
                            "duplicate property {} in PLY element {}",
                            quote(name),
                            quote(current)
                        ),
                    ));
                }
            }
            _ => {}
        }
    }
    Ok(lines)
}

/// Turns a header error of ply-rs-bw into a one-line message naming the header line.
fn header_error(e: &ply_rs_bw::parser::ParseError, b: &[u8]) -> IoError {
    let raw = e.to_string();
    if e.kind() == std::io::ErrorKind::UnexpectedEof {
        let line = e
            .line()
            .unwrap_or_else(|| b.iter().filter(|&&c| c == b'\n').count());
        return IoError::parse(
            line,
            "unexpected end of file in the PLY header (no 'end_header' line)",
        );
    }
    let Some(line) = e.line() else {
        return IoError::malformed(format!("bad PLY header: {}", one_line(&raw)));
    };
    let text = b
        .split(|&c| c == b'\n')
        .nth(line.saturating_sub(1))
        .unwrap_or(b"");
    let text = text.trim_ascii();
    let first = text.split(|&c| is_space(c)).next().unwrap_or(b"").to_vec();
    let msg = match &first[..] {
        b"format" => format!(
            "unknown PLY format {} (expected ascii, binary_little_endian or binary_big_endian, version 1.0)",
            quote(text.get(6..).unwrap_or(b"").trim_ascii())
        ),
        b"property" => format!(
            "bad PLY property declaration {} (unknown type or missing name)",
            quote(text)
        ),
        b"element" => format!("bad PLY element declaration {}", quote(text)),
        [c, ..] if c.is_ascii_digit() || *c == b'-' || *c == b'+' || *c == b'.' => format!(
            "bad PLY header line {}: data before 'end_header' (is the 'end_header' line missing?)",
            quote(text)
        ),
        _ => format!("bad PLY header line {}", quote(text)),
    };
    IoError::parse(line, msg)
}

/// The element's columns after reading, by name.
struct Element {
    name: String,
    count: usize,
    cols: Vec<Column>,
}

impl Element {
    fn col(&self, name: &str) -> Option<&Column> {
        self.cols.iter().find(|c| c.name == name)
    }
}

/// The per-record checks that need positions: finite coordinates, index ranges.
struct Checks {
    /// Column indices of x, y, z in the vertex element.
    coords: Vec<usize>,
    /// Column index of the index list (face, voxel, tristrips).
    indices: Option<usize>,
    /// Vertex count when already known.
    nv: Option<usize>,
    what: &'static str,
    strips: bool,
}

impl Checks {
    fn check(&self, rec: &Rec, r: usize, pos: Pos) -> Result<(), IoError> {
        for &c in &self.coords {
            if let Some(Val::S(v)) = rec.vals.get(c)
                && !v.is_finite()
            {
                return Err(pos.err(format!("vertex {r} has a non-finite coordinate ({v})")));
            }
        }
        if let (Some(c), Some(nv)) = (self.indices, self.nv)
            && let Some(Val::L(list)) = rec.vals.get(c)
        {
            for &v in list {
                check_index(v, nv, self.what, self.strips).map_err(|m| pos.err(m))?;
            }
        }
        Ok(())
    }
}

fn check_index(v: f64, nv: usize, what: &str, strips: bool) -> Result<(), String> {
    if strips && v == -1.0 {
        return Ok(());
    }
    if v.fract() != 0.0 || v < 0.0 || v >= nv as f64 {
        return Err(format!("{what} index {v} out of range ({nv} vertices)"));
    }
    Ok(())
}

fn index_list_name(e: &ElementDef) -> Option<&'static str> {
    ["vertex_indices", "vertex_index"].into_iter().find(|n| {
        e.properties
            .get(*n)
            .is_some_and(|p| matches!(p.data_type, PropertyType::List(..)))
    })
}

fn checks_for(e: &ElementDef, nv: Option<usize>) -> Checks {
    let pos = |n: &str| e.properties.get_index_of(n);
    match e.name.as_str() {
        "vertex" => Checks {
            coords: ["x", "y", "z"].iter().filter_map(|n| pos(n)).collect(),
            indices: None,
            nv: None,
            what: "",
            strips: false,
        },
        "face" | "voxel" | "tristrips" => Checks {
            coords: Vec::new(),
            indices: index_list_name(e).and_then(pos),
            nv,
            what: match e.name.as_str() {
                "face" => "face",
                "voxel" => "voxel",
                _ => "tristrips",
            },
            strips: e.name == "tristrips",
        },
        _ => Checks {
            coords: Vec::new(),
            indices: None,
            nv: None,
            what: "",
            strips: false,
        },
    }
}

fn empty_columns(e: &ElementDef) -> Vec<Column> {
    e.properties
        .values()
        .map(|p| Column {
            name: p.name.clone(),
            is_list: matches!(p.data_type, PropertyType::List(..)),
            ..Column::default()
        })
        .collect()
}

fn push_rec(cols: &mut [Column], rec: Rec) {
    for (c, v) in cols.iter_mut().zip(rec.vals) {
        match v {
            Val::S(x) => c.values.push(x),
            Val::L(l) => {
                c.lens.push(l.len() as u32);
                c.values.extend_from_slice(&l);
            }
        }
    }
}

/// Whether the element's records are worth keeping (the rest is parsed and dropped).
fn keep(name: &str) -> bool {
    matches!(name, "vertex" | "face" | "voxel" | "tristrips")
}

/// Number of values a record took: scalars plus, per list, its count and entries.
fn values_in(rec: &Rec) -> usize {
    rec.vals
        .iter()
        .map(|v| match v {
            Val::S(_) => 1,
            Val::L(l) => 1 + l.len(),
        })
        .sum()
}

/// Lines of the ASCII body: (line number, text), blank lines skipped.
struct BodyLines<'a> {
    b: &'a [u8],
    pos: usize,
    line: usize,
}

impl<'a> BodyLines<'a> {
    fn next_nonblank(&mut self) -> Option<(usize, &'a [u8])> {
        while self.pos < self.b.len() {
            let rest = &self.b[self.pos..];
            let end = rest.iter().position(|&c| c == b'\n').unwrap_or(rest.len());
            self.pos += end + 1;
            self.line += 1;
            let text = &rest[..end];
            if !text.trim_ascii().is_empty() {
                return Some((self.line, text));
            }
        }
        None
    }
}

fn ascii_record_error(
    e: &ply_rs_bw::parser::ParseError,
    line: usize,
    text: &[u8],
    name: &str,
) -> IoError {
    for tok in text.split(|&c| is_space(c)).filter(|t| !t.is_empty()) {
        match parse_f64(tok) {
            Some(v) if v.is_finite() => {}
            _ => {
                return IoError::parse(
                    line,
                    format!(
                        "invalid number {} in a {} record",
                        quote(tok),
                        quote(name.as_bytes())
                    ),
                );
            }
        }
    }
    let raw = e.to_string();
    let why = if raw.contains("ParseIntError") {
        "a value does not fit its integer property type (negative list count, fraction or out of range)".to_string()
    } else if raw.contains("found nothing") || raw.contains("found only") {
        "too few values for its properties".to_string()
    } else {
        let tail = raw.split("Error:").last().unwrap_or(&raw);
        one_line(tail.trim_end_matches([',', ' ']))
    };
    IoError::parse(
        line,
        format!("bad {} record: {why}", quote(name.as_bytes())),
    )
}

pub(crate) fn read(bytes: &[u8], opts: &ReadOptions, info: &mut ReadInfo) -> Result<Mesh, IoError> {
    read_with(bytes, info, true, opts.allow_non_finite)
}

/// [`read`], with the binary fast path allowed or not (the tests compare both); `any`
/// accepts non-finite coordinates (the fast path, which rejects them, then falls back).
fn read_with(bytes: &[u8], info: &mut ReadInfo, fast: bool, any: bool) -> Result<Mesh, IoError> {
    let b = strip_bom(bytes);
    let first = b.split(|&c| c == b'\n').next().unwrap_or(b"");
    if first.trim_ascii_end() != b"ply" {
        return Err(IoError::parse(
            1,
            format!(
                "not a PLY file: the first line is {}, expected 'ply'",
                quote(first.trim_ascii_end())
            ),
        ));
    }
    let parser = Parser::<Rec>::new();
    let mut reader = Reader::new(Cursor::new(b));
    let header = parser
        .read_header(&mut reader)
        .map_err(|e| header_error(&e, b))?;
    let body_start = reader.get_ref().position() as usize;
    let decl_lines = scan_header(&b[..body_start])?;
    let header_lines = b[..body_start].iter().filter(|&&c| c == b'\n').count();
    info.encoding = match header.encoding {
        Encoding::Ascii => "ascii",
        Encoding::BinaryLittleEndian => "binary_little_endian",
        Encoding::BinaryBigEndian => "binary_big_endian",
    };

    // Counts against the body size, before reading anything.
    let body_len = (b.len() - body_start) as u128;
    let mut need: u128 = 0;
    for (i, e) in header.elements.values().enumerate() {
        let decl = decl_lines.get(i).copied().unwrap_or(1);
        if header.encoding == Encoding::Ascii {
            need += e.count as u128 * e.properties.len() as u128;
            if need > body_len {
                return Err(IoError::parse(
                    decl,
                    format!(
                        "header says {} {} records of {} values, more than the {body_len} bytes after the header can hold",
                        e.count,
                        quote(e.name.as_bytes()),
                        e.properties.len()
                    ),
                ));
            }
        } else {
            need += e.count as u128 * min_record_size(e);
            if need > body_len {
                return Err(IoError::binary(
                    body_start as u64,
                    format!(
                        "truncated: header says {} {} records (at least {} bytes each), file holds {body_len} bytes after the header",
                        e.count,
                        quote(e.name.as_bytes()),
                        min_record_size(e)
                    ),
                ));
            }
        }
    }

    if fast && let Some(mesh) = crate::ply_fast::read(b, body_start, &header, info, any) {
        return Ok(mesh);
    }
    let mut elements: Vec<Element> = Vec::new();
    let mut nv_known: Option<usize> = None;
    let mut lines = BodyLines {
        b: &b[body_start..],
        pos: 0,
        line: header_lines,
    };
    // Offset of the next binary record, relative to the body.
    let mut pos = 0usize;
    for e in header.elements.values() {
        if e.properties.is_empty() {
            if e.count > 0 {
                info.dropped.push(format!(
                    "PLY element {} ({} records without properties)",
                    quote(e.name.as_bytes()),
                    e.count
                ));
            }
            continue;
        }
        let keep_it = keep(&e.name);
        let mut cols = if keep_it {
            empty_columns(e)
        } else {
            Vec::new()
        };
        let mut checks = checks_for(e, nv_known);
        if any {
            checks.coords.clear();
        }
        if header.encoding == Encoding::Ascii {
            for r in 0..e.count {
                let (line, text) = lines.next_nonblank().ok_or_else(|| {
                    IoError::parse(
                        lines.line,
                        format!(
                            "unexpected end of file: header says {} {} records, found {r}",
                            e.count,
                            quote(e.name.as_bytes())
                        ),
                    )
                })?;
                let s = std::str::from_utf8(text)
                    .map_err(|_| IoError::parse(line, "invalid UTF-8 in an ASCII PLY record"))?;
                let rec = parser
                    .read_ascii_element(s, e)
                    .map_err(|err| ascii_record_error(&err, line, text, &e.name))?;
                let found = text
                    .split(|&c| is_space(c))
                    .filter(|t| !t.is_empty())
                    .count();
                let used = values_in(&rec);
                if found != used {
                    return Err(IoError::parse(
                        line,
                        format!(
                            "{} record has {found} values, its properties take {used} (wrong counts in the header?)",
                            quote(e.name.as_bytes())
                        ),
                    ));
                }
                checks.check(&rec, r, Pos::Line(line))?;
                if keep_it {
                    push_rec(&mut cols, rec);
                }
            }
        } else {
            let big = header.encoding == Encoding::BinaryBigEndian;
            let plan: Vec<(Option<ScalarType>, ScalarType)> = e
                .properties
                .values()
                .map(|p| match &p.data_type {
                    PropertyType::Scalar(t) => (None, t.clone()),
                    PropertyType::List(c, t) => (Some(c.clone()), t.clone()),
                })
                .collect();
            let sink = if keep_it { Some(&mut cols) } else { None };
            pos = decode_binary(b, body_start + pos, e, &plan, big, &checks, sink)? - body_start;
        }
        if e.name == "vertex" {
            nv_known = Some(e.count);
        }
        if keep_it {
            elements.push(Element {
                name: e.name.clone(),
                count: e.count,
                cols,
            });
        } else {
            info.dropped.push(format!(
                "PLY element {} ({})",
                quote(e.name.as_bytes()),
                e.count
            ));
        }
    }
    if header.encoding == Encoding::Ascii {
        if let Some((line, text)) = lines.next_nonblank() {
            return Err(IoError::parse(
                line,
                format!(
                    "unexpected data {} after the last record (header counts too small?)",
                    quote(text.trim_ascii())
                ),
            ));
        }
    } else {
        let left = b.len() - body_start - pos;
        if left > 0 {
            info.notes
                .push(format!("ignored {left} bytes after the last record"));
        }
    }
    build(elements, info)
}

/// Reads one binary scalar of type `t` at `at`; `None` past the end.
#[inline]
fn read_scalar(b: &[u8], at: usize, t: &ScalarType, big: bool) -> Option<(f64, usize)> {
    macro_rules! num {
        ($ty:ty, $n:expr) => {{
            let raw: [u8; $n] = b.get(at..at + $n)?.try_into().ok()?;
            let v = if big {
                <$ty>::from_be_bytes(raw)
            } else {
                <$ty>::from_le_bytes(raw)
            };
            Some((f64::from(v), at + $n))
        }};
    }
    match t {
        ScalarType::Char => num!(i8, 1),
        ScalarType::UChar => num!(u8, 1),
        ScalarType::Short => num!(i16, 2),
        ScalarType::UShort => num!(u16, 2),
        ScalarType::Int => num!(i32, 4),
        ScalarType::UInt => num!(u32, 4),
        ScalarType::Float => num!(f32, 4),
        ScalarType::Double => num!(f64, 8),
    }
}

/// Decodes the `e.count` binary records of one element starting at byte `start`
/// straight from the slice (no per-record allocation), checking coordinates and
/// indices as it goes; values go to `cols` when the element is kept. Returns the
/// offset after the last record.
///
/// ply-rs-bw decodes a record into a property map and is used for the header and
/// for ASCII; this loop is the fast path for binary bodies.
fn decode_binary(
    b: &[u8],
    start: usize,
    e: &ElementDef,
    plan: &[(Option<ScalarType>, ScalarType)],
    big: bool,
    checks: &Checks,
    mut cols: Option<&mut Vec<Column>>,
) -> Result<usize, IoError> {
    let truncated = |r: usize| {
        IoError::binary(
            b.len() as u64,
            format!(
                "truncated: file ends inside {} record {r} of {}",
                quote(e.name.as_bytes()),
                e.count
            ),
        )
    };
    if let Some(cols) = cols.as_deref_mut() {
        for (c, (list, _)) in cols.iter_mut().zip(plan) {
            let n = e.count.min(b.len() - start.min(b.len()));
            c.values.reserve(if list.is_some() { 3 * n } else { n });
            if list.is_some() {
                c.lens.reserve(n);
            }
        }
    }
    let mut at = start;
    for r in 0..e.count {
        let rec_at = at as u64;
        for (k, (list, t)) in plan.iter().enumerate() {
            match list {
                None => {
                    let (v, next) = read_scalar(b, at, t, big).ok_or_else(|| truncated(r))?;
                    at = next;
                    if checks.coords.contains(&k) && !v.is_finite() {
                        return Err(IoError::binary(
                            rec_at,
                            format!("vertex {r} has a non-finite coordinate ({v})"),
                        ));
                    }
                    if let Some(cols) = cols.as_deref_mut() {
                        cols[k].values.push(v);
                    }
                }
                Some(ct) => {
                    let (n, next) = read_scalar(b, at, ct, big).ok_or_else(|| truncated(r))?;
                    at = next;
                    if n < 0.0 {
                        return Err(IoError::binary(
                            rec_at,
                            format!(
                                "bad {} record {r}: negative list length {n}",
                                quote(e.name.as_bytes())
                            ),
                        ));
                    }
                    let n = n as usize;
                    let size = scalar_size(t) as usize;
                    if b.len().saturating_sub(at) / size < n {
                        return Err(truncated(r));
                    }
                    let check = checks.indices == Some(k);
                    for _ in 0..n {
                        let (v, next) = read_scalar(b, at, t, big).ok_or_else(|| truncated(r))?;
                        at = next;
                        if check && let Some(nv) = checks.nv {
                            check_index(v, nv, checks.what, checks.strips)
                                .map_err(|m| IoError::binary(rec_at, m))?;
                        }
                        if let Some(cols) = cols.as_deref_mut() {
                            cols[k].values.push(v);
                        }
                    }
                    if let Some(cols) = cols.as_deref_mut() {
                        cols[k].lens.push(n as u32);
                    }
                }
            }
        }
    }
    Ok(at)
}

/// Turns the elements read into a mesh.
fn build(elements: Vec<Element>, info: &mut ReadInfo) -> Result<Mesh, IoError> {
    let find = |n: &str| elements.iter().find(|e| e.name == n);
    let mut mesh = Mesh::empty(3);
    let mut attrs: Vec<(String, Domain, usize, Vec<f64>)> = Vec::new();

    // Vertices.
    let nv = find("vertex").map_or(0, |e| e.count);
    if let Some(v) = find("vertex") {
        let (x, y) = (v.col("x"), v.col("y"));
        let (Some(x), Some(y)) = (x, y) else {
            return Err(IoError::malformed(
                "PLY element 'vertex' has no 'x' and 'y' properties",
            ));
        };
        let z = v.col("z");
        for c in [Some(x), Some(y), z].into_iter().flatten() {
            if c.is_list {
                return Err(IoError::malformed(format!(
                    "PLY vertex property '{}' is a list, expected a number",
                    c.name
                )));
            }
        }
        mesh.dim = if z.is_some() { 3 } else { 2 };
        let mut verts = Vec::with_capacity(nv * mesh.dim);
        for i in 0..nv {
            verts.push(x.values[i]);
            verts.push(y.values[i]);
            if let Some(z) = z {
                verts.push(z.values[i]);
            }
        }
        mesh.vertices = verts;
        collect_attrs(v, Domain::Vertex, &["x", "y", "z"], None, &mut attrs, info);
    }

    // Faces (polygons, then triangle strips).
    let mut polys = Polygons::new();
    let mut kept_faces: Option<Vec<bool>> = None;
    let mut face_elem: Option<&Element> = None;
    if let Some(f) = find("face") {
        let list = ["vertex_indices", "vertex_index"]
            .into_iter()
            .find_map(|n| f.col(n).filter(|c| c.is_list));
        match list {
            None => {
                if f.count > 0 {
                    info.dropped.push(format!(
                        "PLY element 'face' without a vertex_indices list ({})",
                        f.count
                    ));
                }
            }
            Some(list) => {
                let offs = list.offsets();
                let mut kept = Vec::with_capacity(f.count);
                let mut corners: Vec<u32> = Vec::new();
                let mut small = 0usize;
                for r in 0..f.count {
                    let l = list.list(r, &offs);
                    corners.clear();
                    for &v in l {
                        check_index(v, nv, "face", false)
                            .map_err(|m| IoError::malformed(format!("face {r}: {m}")))?;
                        corners.push(v as u32);
                    }
                    info.num_input_faces += 1;
                    *info.face_arities.entry(l.len()).or_insert(0) += 1;
                    if l.len() < 3 {
                        small += 1;
                        kept.push(false);
                    } else {
                        polys.push(&corners);
                        kept.push(true);
                    }
                }
                if small > 0 {
                    info.dropped
                        .push(format!("faces with fewer than 3 vertices ({small})"));
                }
                kept_faces = Some(kept);
                face_elem = Some(f);
            }
        }
    }
    let mut strip_tris = 0usize;
    if let Some(s) = find("tristrips") {
        if let Some(list) = ["vertex_indices", "vertex_index"]
            .into_iter()
            .find_map(|n| s.col(n).filter(|c| c.is_list))
        {
            let offs = list.offsets();
            let mut degenerate = 0usize;
            for r in 0..s.count {
                let l = list.list(r, &offs);
                for &v in l {
                    check_index(v, nv, "tristrips", true)
                        .map_err(|m| IoError::malformed(format!("tristrips {r}: {m}")))?;
                }
                for strip in l.split(|&v| v == -1.0) {
                    for k in 2..strip.len() {
                        let (a, b, c) = (strip[k - 2] as u32, strip[k - 1] as u32, strip[k] as u32);
                        if a == b || b == c || a == c {
                            degenerate += 1;
                            continue;
                        }
                        if k % 2 == 0 {
                            polys.push(&[a, b, c]);
                        } else {
                            polys.push(&[b, a, c]);
                        }
                        strip_tris += 1;
                    }
                }
            }
            info.num_input_faces += strip_tris;
            if strip_tris > 0 {
                *info.face_arities.entry(3).or_insert(0) += strip_tris;
            }
            info.notes.push(format!(
                "triangle strips ({} records) gave {strip_tris} triangles ({degenerate} with a repeated vertex skipped)",
                s.count
            ));
            if s.cols.len() > 1 {
                info.dropped
                    .push("properties of PLY element 'tristrips' other than its index list".into());
            }
        } else if s.count > 0 {
            info.dropped.push(format!(
                "PLY element 'tristrips' without a vertex_indices list ({})",
                s.count
            ));
        }
    }
    let faces = polys.finish(&mesh.vertices, mesh.dim, info);
    mesh.faces = faces.faces;
    mesh.vertex_per_face = faces.vertex_per_face;
    if let (Some(f), Some(kept)) = (face_elem, &kept_faces) {
        let mut face_attrs = Vec::new();
        collect_attrs(
            f,
            Domain::Face,
            &["vertex_indices", "vertex_index"],
            Some(kept),
            &mut face_attrs,
            info,
        );
        for (name, dom, width, mut vals) in face_attrs {
            if strip_tris > 0 {
                // Strip triangles have no face properties.
                info.dropped.push(format!(
                    "face attribute '{name}' (the file also has triangle strips)"
                ));
                continue;
            }
            if let Some(src) = &faces.source {
                vals = spread_rows(&vals, width, src);
            }
            attrs.push((name, dom, width, vals));
        }
    }

    // Voxels: tets or hexes; their boundary is the surface.
    if let Some(c) = find("voxel") {
        if let Some(list) = ["vertex_indices", "vertex_index"]
            .into_iter()
            .find_map(|n| c.col(n).filter(|col| col.is_list))
        {
            if c.count > 0 {
                let offs = list.offsets();
                let k = list.lens[0] as usize;
                let mut voxels = Vec::with_capacity(list.values.len());
                for r in 0..c.count {
                    let l = list.list(r, &offs);
                    if l.len() != k || (k != 4 && k != 8) {
                        return Err(IoError::malformed(format!(
                            "voxel {r} has {} vertices (voxels must all be tets (4) or all hexes (8))",
                            l.len()
                        )));
                    }
                    for &v in l {
                        check_index(v, nv, "voxel", false)
                            .map_err(|m| IoError::malformed(format!("voxel {r}: {m}")))?;
                        voxels.push(v as u32);
                    }
                }
                mesh.voxels = voxels;
                mesh.vertex_per_voxel = k;
                let boundary = pymesh_core::volume::boundary_faces(&mesh.voxels, k);
                let bvpf = if k == 4 { 3 } else { 4 };
                let same = (mesh.vertex_per_face == bvpf || mesh.faces.is_empty())
                    && mesh.faces == boundary;
                if !same {
                    if !mesh.faces.is_empty() {
                        info.notes.push(format!(
                            "the file's {} faces were replaced by the {} boundary faces of its voxels",
                            mesh.num_faces(),
                            boundary.len() / bvpf
                        ));
                        let before = attrs.len();
                        attrs.retain(|a| a.1 != Domain::Face);
                        if attrs.len() < before {
                            info.dropped
                                .push("face attributes (faces rebuilt from the voxels)".into());
                        }
                    }
                    mesh.faces = boundary;
                    mesh.vertex_per_face = bvpf;
                    info.triangulated = false;
                    info.num_triangles_made = 0;
                }
                collect_attrs(
                    c,
                    Domain::Voxel,
                    &["vertex_indices", "vertex_index"],
                    None,
                    &mut attrs,
                    info,
                );
            }
        } else if c.count > 0 {
            info.dropped.push(format!(
                "PLY element 'voxel' without a vertex_indices list ({})",
                c.count
            ));
        }
    }

    for (name, dom, width, vals) in attrs {
        if mesh.attributes.contains_key(&name) {
            info.dropped
                .push(format!("attribute '{name}' (its name is used twice)"));
            continue;
        }
        mesh.set_attribute(&name, dom, width, vals)?;
    }
    Ok(mesh)
}

/// Attributes `<element>_<property>` from every column not in `skip`.
fn collect_attrs(
    e: &Element,
    dom: Domain,
    skip: &[&str],
    kept: Option<&[bool]>,
    out: &mut Vec<(String, Domain, usize, Vec<f64>)>,
    info: &mut ReadInfo,
) {
    for c in &e.cols {
        if skip.contains(&c.name.as_str()) {
            continue;
        }
        let name = format!("{}_{}", dom.name(), c.name);
        let width = if c.is_list {
            match c.uniform_len() {
                Some(w) if w > 0 => w,
                Some(_) => {
                    info.dropped.push(format!(
                        "PLY list property '{}.{}' (empty lists)",
                        e.name, c.name
                    ));
                    continue;
                }
                None => {
                    if e.count > 0 {
                        info.dropped.push(format!(
                            "PLY list property '{}.{}' (lists of varying length)",
                            e.name, c.name
                        ));
                    }
                    continue;
                }
            }
        } else {
            1
        };
        let vals = match kept {
            Some(kept) if kept.iter().any(|k| !k) => c
                .values
                .chunks_exact(width)
                .zip(kept)
                .filter(|(_, k)| **k)
                .flat_map(|(row, _)| row.iter().copied())
                .collect(),
            _ => c.values.clone(),
        };
        out.push((name, dom, width, vals));
    }
}

// ---------------------------------------------------------------------------------
// Writing
// ---------------------------------------------------------------------------------

/// The record type ply-rs-bw's writer is instantiated with; it writes only the
/// header (records are ours, see [`write_element`]).
struct Row;

impl PropertyAccess for Row {
    fn new() -> Self {
        Row
    }
}

/// Where a written property's values come from.
enum Src<'a> {
    Coord(usize),
    Indices(&'a [u32], usize),
    Attr(&'a [f64], usize),
}

/// A property to write: name, PLY type, source.
struct Prop<'a> {
    name: String,
    ty: PropertyType,
    src: Src<'a>,
}

fn is_ident(s: &str) -> bool {
    let mut it = s.bytes();
    it.next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == b'_')
        && it.all(|c| c.is_ascii_alphanumeric() || c == b'_' || c == b'-')
}

fn value_type(name: &str, values: &[f64], float: bool) -> ScalarType {
    let colour = matches!(name, "red" | "green" | "blue" | "alpha");
    if colour
        && values
            .iter()
            .all(|&v| v.fract() == 0.0 && (0.0..=255.0).contains(&v))
    {
        ScalarType::UChar
    } else if float {
        ScalarType::Float
    } else {
        ScalarType::Double
    }
}

/// The PLY property an attribute becomes: its name without the `vertex_`/`face_`/`voxel_` prefix.
fn property_name(name: &str, dom: Domain) -> &str {
    name.strip_prefix(dom.name())
        .and_then(|r| r.strip_prefix('_'))
        .unwrap_or(name)
}

/// Whether the writer can store attribute `name`: its property name is a PLY identifier,
/// is not one the writer uses itself (coordinates, index lists), and no attribute that
/// sorts before it claims the same property.
pub(crate) fn keeps(mesh: &Mesh, name: &str) -> bool {
    let Some(a) = mesh.attributes.get(name) else {
        return false;
    };
    let p = property_name(name, a.domain);
    let reserved: &[&str] = match a.domain {
        Domain::Vertex => &["x", "y", "z"],
        _ => &["vertex_indices"],
    };
    is_ident(p)
        && !reserved.contains(&p)
        && !mesh
            .attributes
            .iter()
            .take_while(|(n, _)| n.as_str() < name)
            .any(|(n, b)| b.domain == a.domain && property_name(n, b.domain) == p)
}

fn attr_props<'a>(
    mesh: &'a Mesh,
    dom: Domain,
    taken: &mut BTreeSet<String>,
    float: bool,
) -> Result<Vec<Prop<'a>>, IoError> {
    let prefix = format!("{}_", dom.name());
    let mut out = Vec::new();
    for (name, a) in mesh.attributes.iter().filter(|(_, a)| a.domain == dom) {
        let p = name.strip_prefix(&prefix).unwrap_or(name);
        if !is_ident(p) {
            return Err(IoError::unsupported(format!(
                "attribute '{name}': '{p}' is not a valid PLY property name"
            )));
        }
        if !taken.insert(p.to_string()) {
            return Err(IoError::unsupported(format!(
                "attribute '{name}' would be PLY property '{p}' of element '{}', which is already taken",
                dom.name()
            )));
        }
        let t = value_type(p, &a.values, float);
        let ty = if a.width == 1 {
            PropertyType::Scalar(t)
        } else {
            let count = if a.width <= 255 {
                ScalarType::UChar
            } else {
                ScalarType::UInt
            };
            PropertyType::List(count, t)
        };
        out.push(Prop {
            name: p.to_string(),
            ty,
            src: Src::Attr(&a.values, a.width),
        });
    }
    Ok(out)
}

fn index_prop<'a>(data: &'a [u32], k: usize, nv: usize) -> Prop<'a> {
    let t = if nv <= i32::MAX as usize {
        ScalarType::Int
    } else {
        ScalarType::UInt
    };
    Prop {
        name: "vertex_indices".into(),
        ty: PropertyType::List(ScalarType::UChar, t),
        src: Src::Indices(data, k),
    }
}

fn element_def(name: &str, count: usize, props: &[Prop]) -> ElementDef {
    let mut e = ElementDef::new(name.to_string());
    e.count = count;
    for p in props {
        e.properties
            .add(PropertyDef::new(p.name.clone(), p.ty.clone()));
    }
    e
}

/// Appends one value of scalar type `t`: text (ASCII) or little-endian bytes.
#[inline]
fn put(b: &mut Vec<u8>, ascii: bool, t: &ScalarType, x: f64) {
    match (t, ascii) {
        (ScalarType::UChar, true) => push_uint(b, u64::from(x as u8)),
        (ScalarType::UChar, false) => b.push(x as u8),
        (ScalarType::Float, true) => push_num(b, x, true),
        (ScalarType::Float, false) => b.extend_from_slice(&(x as f32).to_le_bytes()),
        (_, true) => push_num(b, x, false),
        (_, false) => b.extend_from_slice(&x.to_le_bytes()),
    }
}

/// Appends a list length or a vertex index of integer type `t`.
#[inline]
fn put_int(b: &mut Vec<u8>, ascii: bool, t: &ScalarType, v: u32) {
    match (t, ascii) {
        (_, true) => push_uint(b, u64::from(v)),
        (ScalarType::UChar, false) => b.push(v as u8),
        (ScalarType::Int, false) => b.extend_from_slice(&(v as i32).to_le_bytes()),
        (_, false) => b.extend_from_slice(&v.to_le_bytes()),
    }
}

/// Writes the records of one element (rows formatted in parallel, in order).
fn write_element(
    w: &mut dyn Write,
    ascii: bool,
    mesh: &Mesh,
    count: usize,
    props: &[Prop],
) -> Result<(), IoError> {
    let dim = mesh.dim;
    write_rows(w, count, |r, b| {
        for (j, p) in props.iter().enumerate() {
            if ascii && j > 0 {
                b.push(b' ');
            }
            match (&p.ty, &p.src) {
                (PropertyType::Scalar(t), Src::Coord(k)) => {
                    put(b, ascii, t, mesh.vertices[r * dim + k])
                }
                (PropertyType::Scalar(t), Src::Attr(v, w)) => put(b, ascii, t, v[r * w]),
                (PropertyType::List(c, t), Src::Indices(d, k)) => {
                    put_int(b, ascii, c, *k as u32);
                    for &v in &d[r * k..(r + 1) * k] {
                        if ascii {
                            b.push(b' ');
                        }
                        put_int(b, ascii, t, v);
                    }
                }
                (PropertyType::List(c, t), Src::Attr(v, w)) => {
                    put_int(b, ascii, c, *w as u32);
                    for &x in &v[r * w..(r + 1) * w] {
                        if ascii {
                            b.push(b' ');
                        }
                        put(b, ascii, t, x);
                    }
                }
                // Not built by `write`: coordinates are scalars, indices lists.
                _ => {}
            }
        }
        if ascii {
            b.push(b'\n');
        }
    })?;
    Ok(())
}

pub(crate) fn write(w: &mut dyn Write, mesh: &Mesh, opts: &WriteOptions) -> Result<(), IoError> {
    if opts.ascii {
        // ASCII PLY numbers have no spelling for NaN or infinity (readers reject them).
        for (name, a) in &mesh.attributes {
            if a.values.iter().any(|v| !v.is_finite()) {
                return Err(IoError::unsupported(format!(
                    "attribute '{name}' has non-finite values, which ASCII PLY cannot hold (write binary PLY)"
                )));
            }
        }
    }
    let enc = if opts.ascii {
        Encoding::Ascii
    } else {
        Encoding::BinaryLittleEndian
    };
    let ct = if opts.float {
        ScalarType::Float
    } else {
        ScalarType::Double
    };
    let nv = mesh.num_vertices();
    let axes = ["x", "y", "z"];
    let mut vprops: Vec<Prop> = (0..mesh.dim)
        .map(|k| Prop {
            name: axes[k].into(),
            ty: PropertyType::Scalar(ct.clone()),
            src: Src::Coord(k),
        })
        .collect();
    let mut taken: BTreeSet<String> = axes[..mesh.dim].iter().map(|s| s.to_string()).collect();
    vprops.extend(attr_props(mesh, Domain::Vertex, &mut taken, opts.float)?);

    let mut fprops = vec![index_prop(&mesh.faces, mesh.vertex_per_face, nv)];
    let mut taken: BTreeSet<String> = ["vertex_indices".to_string()].into();
    fprops.extend(attr_props(mesh, Domain::Face, &mut taken, opts.float)?);

    let mut cprops = vec![index_prop(&mesh.voxels, mesh.vertex_per_voxel, nv)];
    let mut taken: BTreeSet<String> = ["vertex_indices".to_string()].into();
    cprops.extend(attr_props(mesh, Domain::Voxel, &mut taken, opts.float)?);

    let mut header = Header::new();
    header.encoding = enc;
    header.version = Version { major: 1, minor: 0 };
    header.comments.push("Generated with pymesh".into());
    let vdef = element_def("vertex", nv, &vprops);
    let fdef = element_def("face", mesh.num_faces(), &fprops);
    let cdef = element_def("voxel", mesh.num_voxels(), &cprops);
    header.elements.add(vdef.clone());
    header.elements.add(fdef.clone());
    let with_voxels = !mesh.voxels.is_empty();
    if with_voxels {
        header.elements.add(cdef.clone());
    }
    let writer = Writer::<Row>::new();
    let mut out = &mut *w;
    writer.write_header(&mut out, &header)?;
    let ascii = opts.ascii;
    write_element(w, ascii, mesh, nv, &vprops)?;
    write_element(w, ascii, mesh, mesh.num_faces(), &fprops)?;
    if with_voxels {
        write_element(w, ascii, mesh, mesh.num_voxels(), &cprops)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Format, read_mesh, write_mesh};

    fn rd(b: &[u8]) -> Result<(Mesh, ReadInfo), IoError> {
        read_mesh(b, Format::Ply, &ReadOptions::default())
    }

    /// Both paths of the reader on the same bytes: the same mesh and report, or the
    /// same error.
    fn same_both_ways(b: &[u8]) -> bool {
        let (mut i1, mut i2) = (ReadInfo::default(), ReadInfo::default());
        let fast = read_with(b, &mut i1, true, false);
        let slow = read_with(b, &mut i2, false, false);
        match (fast, slow) {
            (Ok(f), Ok(s)) => {
                assert_eq!(f, s);
                assert_eq!(i1, i2);
                true
            }
            (Err(f), Err(s)) => {
                assert_eq!(f.to_string(), s.to_string());
                false
            }
            (f, s) => panic!("fast {f:?} vs general {s:?}"),
        }
    }

    /// A binary PLY with the given vertex and face property declarations and records.
    fn binary(big: bool, vprops: &str, nv: usize, fprops: &str, nf: usize, body: &[u8]) -> Vec<u8> {
        let enc = if big {
            "binary_big_endian"
        } else {
            "binary_little_endian"
        };
        let mut h = format!("ply\nformat {enc} 1.0\nelement vertex {nv}\n{vprops}");
        if !fprops.is_empty() {
            h += &format!("element face {nf}\n{fprops}");
        }
        h += "end_header\n";
        let mut b = h.into_bytes();
        b.extend_from_slice(body);
        b
    }

    #[test]
    fn binary_fast_path_agrees_with_the_record_loop() {
        // Layouts: types, property order, byte order, quads, 2D, extra properties.
        struct Case {
            vprops: &'static str,
            fprops: &'static str,
            vrec: fn(usize, bool) -> Vec<u8>,
            frec: fn(usize, bool) -> Vec<u8>,
            nv: usize,
            nf: usize,
        }
        fn e<const N: usize>(big: bool, x: [u8; N]) -> [u8; N] {
            let mut x = x;
            if big {
                x.reverse();
            }
            x
        }
        fn v_double(i: usize, big: bool) -> Vec<u8> {
            [i as f64 * 0.1, 1.0 / (i as f64 + 3.0), -(i as f64)]
                .iter()
                .flat_map(|x| e(big, x.to_le_bytes()))
                .collect()
        }
        fn v_float_extra(i: usize, big: bool) -> Vec<u8> {
            let mut r = vec![(i * 7 % 256) as u8];
            for x in [i as f32, 0.5, -2.25] {
                r.extend(e(big, x.to_le_bytes()));
            }
            r.extend(e(big, (i as i16 - 3).to_le_bytes()));
            r
        }
        fn v_float3_extra(i: usize, big: bool) -> Vec<u8> {
            let mut r: Vec<u8> = [i as f32 * 0.25, 1.0 / (i as f32 + 3.0), -(i as f32)]
                .iter()
                .flat_map(|x| e(big, x.to_le_bytes()))
                .collect();
            r.extend(e(big, (i as i32 * 3 - 2).to_le_bytes()));
            r
        }
        fn f_tri_uint(i: usize, big: bool) -> Vec<u8> {
            let mut r = vec![3u8];
            for v in [i % 5, (i + 2) % 5, (i + 4) % 5] {
                r.extend(e(big, (v as u32).to_le_bytes()));
            }
            r
        }
        fn v_2d(i: usize, big: bool) -> Vec<u8> {
            [i as f32, (i * i) as f32]
                .iter()
                .flat_map(|x| e(big, x.to_le_bytes()))
                .collect()
        }
        fn f_tri(i: usize, big: bool) -> Vec<u8> {
            let mut r = vec![3u8];
            for v in [i % 5, (i + 1) % 5, (i + 2) % 5] {
                r.extend(e(big, (v as i32).to_le_bytes()));
            }
            r
        }
        fn f_quad_props(i: usize, big: bool) -> Vec<u8> {
            let mut r = e(big, (i as f32 * 0.5).to_le_bytes()).to_vec();
            r.extend(e(big, 4u16.to_le_bytes()));
            for v in [i % 5, (i + 1) % 5, (i + 2) % 5, (i + 3) % 5] {
                r.extend(e(big, (v as u32).to_le_bytes()));
            }
            r.push(i as u8);
            r
        }
        let cases = [
            Case {
                vprops: "property double x\nproperty double y\nproperty double z\n",
                fprops: "property list uchar int vertex_indices\n",
                vrec: v_double,
                frec: f_tri,
                nv: 5,
                nf: 6,
            },
            Case {
                vprops: "property uchar red\nproperty float x\nproperty float y\nproperty float z\nproperty short q\n",
                fprops: "property float w\nproperty list ushort uint vertex_index\nproperty uchar label\n",
                vrec: v_float_extra,
                frec: f_quad_props,
                nv: 5,
                nf: 4,
            },
            // The common layout (float x y z first, uchar + uint lists): the fast path's
            // loops without a type dispatch.
            Case {
                vprops: "property float x\nproperty float y\nproperty float z\nproperty int s\n",
                fprops: "property list uchar uint vertex_indices\n",
                vrec: v_float3_extra,
                frec: f_tri_uint,
                nv: 5,
                nf: 5,
            },
            Case {
                vprops: "property float x\nproperty float y\n",
                fprops: "property list uchar int vertex_indices\n",
                vrec: v_2d,
                frec: f_tri,
                nv: 5,
                nf: 3,
            },
            Case {
                vprops: "property double x\nproperty double y\nproperty double z\n",
                fprops: "",
                vrec: v_double,
                frec: f_tri,
                nv: 5,
                nf: 0,
            },
        ];
        let mut fast_ok = 0;
        for c in &cases {
            for big in [false, true] {
                let mut body = Vec::new();
                for i in 0..c.nv {
                    body.extend((c.vrec)(i, big));
                }
                for i in 0..c.nf {
                    body.extend((c.frec)(i, big));
                }
                let good = binary(big, c.vprops, c.nv, c.fprops, c.nf, &body);
                let hits = crate::ply_fast::HITS.with(|h| h.get());
                assert!(same_both_ways(&good));
                // The fast path really ran on the good file.
                fast_ok += crate::ply_fast::HITS.with(|h| h.get()) - hits;
                let mut trailing = good.clone();
                trailing.extend_from_slice(b"xyz");
                assert!(same_both_ways(&trailing));
                // Every truncation and many single-byte changes of the body: NaNs,
                // out-of-range indices, wrong list counts, short files.
                let head = good.len() - body.len();
                for n in head..good.len() {
                    same_both_ways(&good[..n]);
                }
                let mut state = 7u64;
                for _ in 0..400 {
                    state = state
                        .wrapping_mul(6364136223846793005)
                        .wrapping_add(1442695040888963407);
                    let mut b = good.clone();
                    let at = head + (state >> 33) as usize % body.len();
                    b[at] = [0u8, 0xff, 0x7f, 0x80, 3, 4, 5, 0xc0][(state >> 20) as usize % 8];
                    same_both_ways(&b);
                }
            }
        }
        assert_eq!(fast_ok, 10);
    }

    #[test]
    fn ascii_fast_path_agrees_with_the_record_loop() {
        let head = |v: &str, f: &str, nv: usize, nf: usize| {
            let mut h = format!("ply\nformat ascii 1.0\nelement vertex {nv}\n{v}");
            if !f.is_empty() {
                h += &format!("element face {nf}\n{f}");
            }
            h + "end_header\n"
        };
        let tri = "property list uchar int vertex_indices\n";
        let xyz = "property float x\nproperty float y\nproperty float z\n";
        let dxyz = "property double x\nproperty double y\nproperty double z\n";
        let mut verts = String::new();
        for i in 0..40 {
            verts += &format!(
                "{} {} {}\n",
                i as f64 * 0.1,
                1.0 / (i as f64 + 3.0),
                -(i as f64)
            );
        }
        let mut faces = String::new();
        for i in 0..30 {
            faces += &format!("3 {} {} {}\n", i, i + 1, (i + 7) % 40);
        }
        let good = [
            head(xyz, tri, 40, 30) + &verts + &faces,
            head(dxyz, tri, 40, 30) + &verts + &faces,
            head(dxyz, tri, 40, 30)
                + &verts.replace(' ', "\t")
                + "\n\n"
                + &faces.replace('\n', "\r\n"),
            head(dxyz, "", 40, 0) + &verts,
            head(
                "property uchar red\nproperty double x\nproperty double y\nproperty short q\n",
                "property float w\nproperty list uchar uint vertex_index\nproperty int label\n",
                3,
                2,
            ) + "255 0 0 -3\n7 1 0 5\n9 0 1 -32768\n0.5 4 0 1 2 0 -1\n1e3 4 2 1 0 1 7\n",
        ];
        let bad = [
            ("1 2 29", "1 2 40"),
            ("1 2 29", "1 2 -1"),
            ("3 1 2 8", "4 1 2 8 9"),
            ("3 1 2 8", "3 1 2"),
            ("3 1 2 8", "3 1 2 8 9"),
            ("0.1 0.25", "0.1 nan"),
            ("0.1 0.25", "0.1 1e400"),
            ("0.1 0.25", "0.1 x"),
            ("3 4 5 11", "3 4 5 11\n3 4 5 11"),
            ("3 1 2 8", "3 1 2 8.5"),
            ("3 1 2 8", "256 1 2 8"),
        ];
        let mut hits = 0;
        for size in [1, 13, 100] {
            crate::ply_fast::CHUNK_OVERRIDE.with(|c| c.set(Some(size)));
            for g in &good {
                let before = crate::ply_fast::HITS.with(|h| h.get());
                assert!(same_both_ways(g.as_bytes()), "{g}");
                assert_eq!(crate::ply_fast::HITS.with(|h| h.get()), before + 1);
                for (from, to) in bad {
                    same_both_ways(g.replacen(from, to, 1).as_bytes());
                }
            }
        }
        crate::ply_fast::CHUNK_OVERRIDE.with(|c| c.set(None));
        for g in &good {
            let before = crate::ply_fast::HITS.with(|h| h.get());
            assert!(same_both_ways(g.as_bytes()), "{g}");
            hits += crate::ply_fast::HITS.with(|h| h.get()) - before;
            for n in (g.find("end_header").unwrap()..g.len()).step_by(7) {
                same_both_ways(&g.as_bytes()[..n]);
            }
            for (from, to) in bad {
                let b = g.replacen(from, to, 1);
                same_both_ways(b.as_bytes());
            }
        }
        assert_eq!(hits, good.len());
    }

    #[test]
    fn binary_fast_path_agrees_on_the_corpus() {
        let dir = std::path::Path::new(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../../shared/corpus"
        ));
        if !dir.join("MANIFEST.tsv").is_file() {
            println!("corpus not found at {}; skipping", dir.display());
            return;
        }
        let mut files = Vec::new();
        let mut dirs = vec![dir.to_path_buf()];
        while let Some(d) = dirs.pop() {
            for e in std::fs::read_dir(d).unwrap().flatten() {
                let p = e.path();
                if p.is_dir() {
                    dirs.push(p);
                } else {
                    files.push(p);
                }
            }
        }
        let hits = crate::ply_fast::HITS.with(|h| h.get());
        let mut n = 0;
        for f in files {
            if f.extension().is_some_and(|e| e.eq_ignore_ascii_case("ply")) {
                let b = std::fs::read(&f).unwrap();
                same_both_ways(&b);
                n += 1;
            }
        }
        assert!(n > 0);
        println!(
            "{n} corpus PLY files, {} through the fast path",
            crate::ply_fast::HITS.with(|h| h.get()) - hits
        );
    }

    const TET: &str = "ply\nformat ascii 1.0\ncomment x\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\n\
        element face 4\nproperty list uchar int vertex_indices\nproperty int label\nelement edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n\
        0 0 0 1\n1 0 0 2\n0 1 0 3\n0 0 1 4\n3 0 2 1 7\n3 0 1 3 7\n3 0 3 2 7\n3 1 2 3 8\n0 1\n";

    #[test]
    fn ascii_with_attributes_and_edges() {
        let (m, info) = rd(TET.as_bytes()).unwrap();
        assert_eq!((m.num_vertices(), m.num_faces(), m.dim), (4, 4, 3));
        assert_eq!(
            m.attribute("vertex_red").unwrap().values,
            vec![1., 2., 3., 4.]
        );
        assert_eq!(
            m.attribute("face_label").unwrap().values,
            vec![7., 7., 7., 8.]
        );
        assert_eq!(info.dropped, vec!["PLY element 'edge' (1)".to_string()]);
        assert_eq!(info.encoding, "ascii");
    }

    #[test]
    fn errors_with_lines() {
        let cases: Vec<(String, Option<usize>)> = vec![
            (TET.replace("3 1 2 3 8", "3 1 2 99 8"), Some(23)),
            (TET.replace("0 1 0 3", "0 nan 0 3"), Some(18)),
            (TET.replace("0 1 0 3", "0 1e400 0 3"), Some(18)),
            (TET.replace("0 1 0 3", "0 1 0 3 5"), Some(18)),
            (
                TET.replace("element vertex 4", "element vertex 9"),
                Some(20),
            ),
            (TET.replace("element face 4", "element face 3"), Some(23)),
            (
                TET.replace("format ascii", "format binary_middle_endian"),
                Some(2),
            ),
            (
                TET.replace("property int label", "property int128 label"),
                Some(11),
            ),
            (TET.replace("element edge 1", "element face 1"), Some(12)),
            (
                TET.replace("property int label", "property int vertex_indices"),
                Some(11),
            ),
            (TET.replace("end_header\n", ""), Some(15)),
            (TET.replace("ply\n", "plx\n"), Some(1)),
            (
                TET.replace("element edge 1", "element edge 1000000000000"),
                Some(12),
            ),
        ];
        for (s, line) in cases {
            let e = rd(s.as_bytes()).unwrap_err();
            assert_eq!(e.line(), line, "{e}");
            assert!(!e.to_string().contains('\n'));
        }
    }

    #[test]
    fn binary_huge_counts_and_negative_lists() {
        let head = "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000\nproperty float x\nproperty float y\nend_header\n";
        let mut b = head.as_bytes().to_vec();
        b.extend_from_slice(&[0u8; 16]);
        let e = rd(&b).unwrap_err();
        assert!(e.to_string().contains("truncated"), "{e}");
        let head = "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\nelement face 1\nproperty list char int vertex_indices\nend_header\n";
        let mut b = head.as_bytes().to_vec();
        b.extend_from_slice(&[0u8; 8]);
        b.push(0xFF); // -1 entries
        b.extend_from_slice(&[0u8; 8]);
        let e = rd(&b).unwrap_err();
        assert_eq!(e.offset(), Some(head.len() as u64 + 8), "{e}");
        // Elements without properties are skipped, whatever their count.
        let s = "ply\nformat binary_big_endian 1.0\nelement nothing 1000000000000\nend_header\n";
        let (m, info) = rd(s.as_bytes()).unwrap();
        assert_eq!(m.num_vertices(), 0);
        assert_eq!(info.dropped.len(), 1);
    }

    #[test]
    fn big_endian_and_ascii_negative_list() {
        let head = "ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty short q\n\
            element face 1\nproperty list uchar uint vertex_indices\nend_header\n";
        let mut b = head.as_bytes().to_vec();
        for (x, y, q) in [(0.0f32, 0.0f32, -3i16), (1.0, 0.0, 7), (0.0, 1.5, 9)] {
            b.extend_from_slice(&x.to_be_bytes());
            b.extend_from_slice(&y.to_be_bytes());
            b.extend_from_slice(&q.to_be_bytes());
        }
        b.push(3);
        for i in [0u32, 1, 2] {
            b.extend_from_slice(&i.to_be_bytes());
        }
        let (m, info) = rd(&b).unwrap();
        assert_eq!(info.encoding, "binary_big_endian");
        assert_eq!(
            (m.dim, m.vertices.clone()),
            (2, vec![0., 0., 1., 0., 0., 1.5])
        );
        assert_eq!(m.attribute("vertex_q").unwrap().values, vec![-3., 7., 9.]);
        let s = TET.replace("3 1 2 3 8", "-3 1 2 3 8");
        let e = rd(s.as_bytes()).unwrap_err();
        assert_eq!(e.line(), Some(23), "{e}");
        println!("{e}");
    }

    #[test]
    fn tristrips_and_voxels() {
        let s = "ply\nformat ascii 1.0\nelement vertex 5\nproperty double x\nproperty double y\nproperty double z\n\
            element tristrips 1\nproperty list int int vertex_indices\nend_header\n\
            0 0 0\n1 0 0\n0 1 0\n1 1 0\n2 2 0\n8 0 1 2 3 -1 1 3 4\n";
        let (m, info) = rd(s.as_bytes()).unwrap();
        assert_eq!(m.faces, vec![0, 1, 2, 2, 1, 3, 1, 3, 4]);
        assert_eq!(info.num_input_faces, 3);
        let v = vec![0., 0., 0., 1., 0., 0., 0., 1., 0., 0., 0., 1., 0., 0., -1.];
        let mut m = Mesh {
            vertices: v,
            voxels: vec![0, 1, 2, 3, 0, 2, 1, 4],
            ..Mesh::empty(3)
        };
        m.set_attribute("voxel_id", Domain::Voxel, 1, vec![5., 6.])
            .unwrap();
        let mut out = Vec::new();
        // Without faces in the mesh, the reader rebuilds the boundary.
        write_mesh(&mut out, &m, Format::Ply, &WriteOptions::default()).unwrap();
        let (r, _) = rd(&out).unwrap();
        assert_eq!(r.num_faces(), 6);
        assert_eq!(r.voxels, m.voxels);
        assert_eq!(r.attribute("voxel_id").unwrap().values, vec![5., 6.]);
        // With the boundary as faces, a round trip is exact, face attributes too.
        let mut m2 = r.clone();
        m2.set_attribute("face_q", Domain::Face, 2, (0..12).map(f64::from).collect())
            .unwrap();
        let mut out = Vec::new();
        write_mesh(&mut out, &m2, Format::Ply, &WriteOptions::default()).unwrap();
        assert_eq!(rd(&out).unwrap().0, m2);
    }

    #[test]
    fn write_rejects_bad_attribute_names() {
        let mut m = Mesh::from_faces(2, vec![0., 0., 1., 0., 0., 1.], vec![0, 1, 2], 3).unwrap();
        m.set_attribute("vertex_my attr", Domain::Vertex, 1, vec![0.; 3])
            .unwrap();
        let mut out = Vec::new();
        assert!(write_mesh(&mut out, &m, Format::Ply, &WriteOptions::default()).is_err());
        m.attributes.clear();
        m.set_attribute("vertex_x", Domain::Vertex, 1, vec![0.; 3])
            .unwrap();
        assert!(write_mesh(&mut out, &m, Format::Ply, &WriteOptions::default()).is_err());
    }
}
