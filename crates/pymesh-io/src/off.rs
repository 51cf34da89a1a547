//! Object File Format (OFF), text only.
//!
//! Read: the header keyword `[ST][C][N]OFF` (4OFF/nOFF and binary OFF are refused),
//! the counts `nv nf [ne]` on the keyword's line or the next, then the records,
//! token-based with `#` comments, so that records may wrap over lines. A record that
//! starts a line takes the whole line (extra values are vertex/face colours); one
//! that does not fit on its line is read over the following lines with exactly the
//! values it needs. Vertex colours (C, or extra values on every vertex line of a `C`
//! file) become `vertex_red/green/blue[/alpha]`; face colours after the indices become
//! `face_red/green/blue[/alpha]` when every face has the same number of them; normals
//! and texture coordinates are dropped with a note. Header counts are checked against
//! the bytes left before anything is allocated from them.
//! Write: `OFF`, a comment, `nv nf 0`, vertex lines (2D padded with z = 0), `k i j ...`.

use std::io::Write;

use pymesh_core::{Domain, Mesh};

use crate::error::{IoError, quote};
use crate::poly::{Polygons, spread_rows};
use crate::text::strip_bom;
use crate::text::{Lexer, blank_floats, blank_rest, blank_uint, coord_or_any, number, parse_i64};
use crate::text::{push_num, push_uint, write_rows};
use crate::{ReadInfo, ReadOptions, WriteOptions};

#[derive(Debug, Default, Clone, Copy)]
struct Flags {
    st: bool,
    c: bool,
    n: bool,
    four: bool,
    ndim: bool,
}

fn keyword(tok: &[u8]) -> Option<Flags> {
    let mut f = Flags::default();
    let mut t = tok;
    if let Some(r) = t.strip_prefix(b"ST") {
        f.st = true;
        t = r;
    }
    if let Some(r) = t.strip_prefix(b"C") {
        f.c = true;
        t = r;
    }
    if let Some(r) = t.strip_prefix(b"N") {
        f.n = true;
        t = r;
    }
    if let Some(r) = t.strip_prefix(b"4") {
        f.four = true;
        t = r;
    }
    if let Some(r) = t.strip_prefix(b"n") {
        f.ndim = true;
        t = r;
    }
    (t == b"OFF").then_some(f)
}

/// Whether the first token (after comments) is an OFF keyword.
pub(crate) fn sniff(b: &[u8]) -> bool {
    let head = &b[..b.len().min(4096)];
    Lexer::new(head, true)
        .next_tok()
        .is_some_and(|t| keyword(t.s).is_some())
}

fn count(lx: &mut Lexer, what: &str) -> Result<usize, IoError> {
    let t = lx.expect(what)?;
    parse_i64(t.s)
        .and_then(|v| usize::try_from(v).ok())
        .ok_or_else(|| IoError::parse(t.line, format!("expected {what}, found {}", quote(t.s))))
}

/// Colour channel names for 3 or 4 values.
const RGBA: [&str; 4] = ["red", "green", "blue", "alpha"];

/// A vertex record of exactly three numbers (finite unless `any`) alone on its line,
/// into `out`: the fast path of plain `OFF` files. `None` leaves it to the tokens.
#[inline]
fn plain_vertex(line: &[u8], any: bool, out: &mut [f64; 3]) -> Option<usize> {
    let mut i = 0;
    blank_floats(line, &mut i, out, any)?;
    blank_rest(line, i).then_some(3)
}

/// A face record alone on its line, a count `k` and `k` indices below `nv` (short
/// unsigned decimals) and nothing else, into `out`: its token count. `None` leaves it
/// to the tokens (colours, wrapped records, signs, errors).
#[inline]
fn plain_face(line: &[u8], nv: usize, out: &mut Vec<u32>) -> Option<usize> {
    let mut i = 0;
    let k = blank_uint(line, &mut i)? as usize;
    out.clear();
    for _ in 0..k {
        let v = blank_uint(line, &mut i)?;
        if v >= nv as u64 {
            return None;
        }
        out.push(v as u32);
    }
    blank_rest(line, i).then_some(1 + k)
}

/// A face record token by token (wrapped over lines, with colours after the
/// indices): `(k, how many colour values)`, the indices in `corners`, the first four
/// colours in `col`.
fn face_tokens(
    lx: &mut Lexer,
    nv: usize,
    i: usize,
    nf: usize,
    corners: &mut Vec<u32>,
    col: &mut [f64; 4],
) -> Result<(usize, usize), IoError> {
    let t0 = lx.next_tok().ok_or_else(|| {
        IoError::parse(
            lx.last_line(),
            format!("unexpected end of file: header says {nf} faces, found {i}"),
        )
    })?;
    let line = t0.line;
    let k = parse_i64(t0.s)
        .and_then(|v| usize::try_from(v).ok())
        .ok_or_else(|| {
            IoError::parse(
                line,
                format!("expected a face's vertex count, found {}", quote(t0.s)),
            )
        })?;
    let on_line = lx.tokens_left_on_line();
    let extra = if t0.first_on_line && on_line >= k {
        on_line - k
    } else {
        0
    };
    corners.clear();
    for _ in 0..k {
        let t = lx.expect("a face index")?;
        let v = parse_i64(t.s)
            .ok_or_else(|| IoError::parse(t.line, format!("bad face index {}", quote(t.s))))?;
        if v < 0 || v as u64 >= nv as u64 {
            return Err(IoError::parse(
                t.line,
                format!("face index {v} out of range ({nv} vertices)"),
            ));
        }
        corners.push(v as u32);
    }
    for e in 0..extra {
        let t = lx.expect("a face colour")?;
        let v = number(t.s, t.line)?;
        if let Some(c) = col.get_mut(e) {
            *c = v;
        }
    }
    Ok((k, extra))
}

pub(crate) fn read(bytes: &[u8], opts: &ReadOptions, info: &mut ReadInfo) -> Result<Mesh, IoError> {
    let b = strip_bom(bytes);
    let mut lx = Lexer::new(b, true);
    let head = lx
        .next_tok()
        .ok_or_else(|| IoError::malformed("no OFF header (the file holds only comments)"))?;
    let flags = keyword(head.s).ok_or_else(|| {
        IoError::parse(
            head.line,
            format!("not an OFF file: expected 'OFF', found {}", quote(head.s)),
        )
    })?;
    if flags.four || flags.ndim {
        return Err(IoError::unsupported(format!(
            "line {}: {} files (4D or n-dimensional vertices)",
            head.line,
            String::from_utf8_lossy(head.s)
        )));
    }
    let nv = count(&mut lx, "the vertex count")?;
    let nf_line = lx.line();
    let nf = count(&mut lx, "the face count")?;
    if lx.tokens_left_on_line() > 0 && lx.line() == nf_line {
        // The edge count is optional in practice.
        let ne = lx.expect("the edge count")?;
        if parse_i64(ne.s).is_none_or(|v| v < 0) {
            if ne.s.eq_ignore_ascii_case(b"BINARY") {
                return Err(IoError::unsupported("binary OFF"));
            }
            return Err(IoError::parse(
                ne.line,
                format!("expected the edge count, found {}", quote(ne.s)),
            ));
        }
    }
    // Every vertex needs at least 3 numbers ("0 0 0\n": 6 bytes), every face at least
    // its count ("0\n"): reject counts the rest of the file cannot hold.
    let left = lx.remaining() as u128;
    if (nv as u128) * 6 + (nf as u128) * 2 > left + 2 {
        return Err(IoError::parse(
            nf_line,
            format!(
                "header says {nv} vertices and {nf} faces, more than the {left} bytes left can hold"
            ),
        ));
    }

    let need = 3 + if flags.n { 3 } else { 0 };
    let wrapped = need + if flags.c { 3 } else { 0 } + if flags.st { 2 } else { 0 };
    let mut verts: Vec<f64> = Vec::with_capacity(nv * 3);
    let mut vcolour: Vec<f64> = Vec::new();
    let mut vcolour_width: Option<usize> = None; // None = not yet seen; Some(0) = inconsistent
    let mut extras_seen = 0usize;
    let plain = !flags.c && !flags.n && !flags.st;
    for i in 0..nv {
        let mut xyz = [0.0f64; 3];
        if plain && lx.whole_line_record(|line| plain_vertex(line, opts.allow_non_finite, &mut xyz))
        {
            verts.extend_from_slice(&xyz);
            continue;
        }
        let t0 = lx.next_tok().ok_or_else(|| {
            IoError::parse(
                lx.last_line(),
                format!("unexpected end of file: header says {nv} vertices, found {i}"),
            )
        })?;
        let total = if t0.first_on_line && 1 + lx.tokens_left_on_line() >= need {
            1 + lx.tokens_left_on_line()
        } else {
            wrapped
        };
        let line = t0.line;
        verts.push(coord_or_any(t0.s, line, opts.allow_non_finite)?);
        let mut rest = [0.0f64; 16];
        for k in 1..total {
            let t = lx.expect("a vertex coordinate")?;
            let v = if k < 3 {
                coord_or_any(t.s, t.line, opts.allow_non_finite)?
            } else {
                number(t.s, t.line)?
            };
            if k < 3 {
                verts.push(v);
            } else if k - 3 < rest.len() {
                rest[k - 3] = v;
            }
        }
        let extra = total - need;
        if extra > 0 {
            extras_seen += 1;
        }
        if flags.c {
            let w = match (extra, flags.st) {
                (3, false) | (5, true) => 3,
                (4, false) | (6, true) => 4,
                _ => 0,
            };
            match vcolour_width {
                None => vcolour_width = Some(w),
                Some(w0) if w0 != w => vcolour_width = Some(0),
                _ => {}
            }
            if w > 0 {
                let off = need - 3;
                vcolour.extend_from_slice(&rest[off..off + w]);
            }
        }
    }

    let mut polys = Polygons::new();
    polys.reserve(nf.min(lx.remaining() / 2), 0);
    let mut corners: Vec<u32> = Vec::new();
    let mut fcolour: Vec<f64> = Vec::new();
    let mut fextra: Option<usize> = None; // Some(usize::MAX) = inconsistent
    let mut small = 0usize;
    for i in 0..nf {
        let mut col = [0.0f64; 4];
        let (k, extra) = if lx.whole_line_record(|line| plain_face(line, nv, &mut corners)) {
            (corners.len(), 0)
        } else {
            face_tokens(&mut lx, nv, i, nf, &mut corners, &mut col)?
        };
        info.num_input_faces += 1;
        *info.face_arities.entry(k).or_insert(0) += 1;
        if k < 3 {
            small += 1;
            continue;
        }
        polys.push(&corners);
        match fextra {
            None => fextra = Some(extra),
            Some(e0) if e0 != extra => fextra = Some(usize::MAX),
            _ => {}
        }
        fcolour.extend_from_slice(&col[..extra.min(4)]);
    }
    if let Some(t) = lx.next_tok() {
        return Err(IoError::parse(
            t.line,
            format!(
                "unexpected data {} after the last face (header says {nv} vertices and {nf} faces)",
                quote(t.s)
            ),
        ));
    }

    if flags.n {
        info.dropped.push(format!("vertex normals ({nv})"));
    }
    if flags.st {
        info.dropped.push(format!("texture coordinates ({nv})"));
    }
    if small > 0 {
        info.dropped
            .push(format!("faces with fewer than 3 vertices ({small})"));
    }
    let vw = if flags.c {
        match vcolour_width {
            Some(w) if w > 0 => w,
            _ => {
                if nv > 0 {
                    info.dropped
                        .push("vertex colours (not 3 or 4 values on every vertex)".into());
                }
                0
            }
        }
    } else {
        if extras_seen > 0 {
            info.dropped.push(format!(
                "extra values on {extras_seen} vertex line(s) of a file without 'C' in its keyword"
            ));
        }
        0
    };
    let fw = match fextra {
        Some(w @ (3 | 4)) => w,
        Some(0) | None => 0,
        Some(_) => {
            info.dropped.push(
                "face colours (not the same 3 or 4 values after every face's indices)".into(),
            );
            0
        }
    };

    let faces = polys.finish(&verts, 3, info);
    let mut mesh = Mesh {
        dim: 3,
        vertices: verts,
        faces: faces.faces,
        vertex_per_face: faces.vertex_per_face,
        ..Mesh::empty(3)
    };
    for (ch, channel) in RGBA.iter().enumerate().take(vw) {
        let vals: Vec<f64> = vcolour.iter().skip(ch).step_by(vw).copied().collect();
        mesh.set_attribute(&format!("vertex_{channel}"), Domain::Vertex, 1, vals)?;
    }
    for (ch, channel) in RGBA.iter().enumerate().take(fw) {
        let mut vals: Vec<f64> = fcolour.iter().skip(ch).step_by(fw).copied().collect();
        if let Some(src) = &faces.source {
            vals = spread_rows(&vals, 1, src);
        }
        mesh.set_attribute(&format!("face_{channel}"), Domain::Face, 1, vals)?;
    }
    Ok(mesh)
}

pub(crate) fn write(w: &mut dyn Write, mesh: &Mesh, opts: &WriteOptions) -> Result<(), IoError> {
    writeln!(
        w,
        "OFF\n# Generated with pymesh\n{} {} 0",
        mesh.num_vertices(),
        mesh.num_faces()
    )?;
    let dim = mesh.dim;
    write_rows(w, mesh.num_vertices(), |i, b| {
        for (k, &x) in mesh.vertices[i * dim..(i + 1) * dim].iter().enumerate() {
            if k > 0 {
                b.push(b' ');
            }
            push_num(b, x, opts.float);
        }
        if dim == 2 {
            b.extend_from_slice(b" 0");
        }
        b.push(b'\n');
    })?;
    write_rows(w, mesh.num_faces(), |i, b| {
        let f = mesh.face(i);
        push_uint(b, f.len() as u64);
        for &v in f {
            b.push(b' ');
            push_uint(b, u64::from(v));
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
        read_mesh(s.as_bytes(), Format::Off, &ReadOptions::default())
    }

    /// The whole-line fast path gives what the token-by-token parse gives: the same
    /// records, once one per line and once each wrapped over two lines (which only
    /// the token parse takes), read bitwise equal.
    #[test]
    fn plain_lines_read_as_wrapped_records() {
        let mut state = 7u64;
        let mut rnd = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            state >> 11
        };
        let nv = 50;
        let (mut plain, mut wrapped) = (String::new(), String::new());
        for s in [&mut plain, &mut wrapped] {
            s.push_str(&format!("OFF\n{nv} 40 0\n"));
        }
        for i in 0..nv {
            let x = [rnd(), rnd(), rnd()].map(|r| f64::from_bits(r >> 2) * 1e-300);
            let x = [x[0], -(i as f64) * 0.1, x[2] * 1e290];
            plain.push_str(&format!("{} {:e}\t{}\r\n", x[0], x[1], x[2]));
            wrapped.push_str(&format!("{}\n {:e} {}\n", x[0], x[1], x[2]));
        }
        for _ in 0..40 {
            let k = 3 + (rnd() % 3) as usize;
            let idx: Vec<String> = (0..k).map(|_| (rnd() % nv as u64).to_string()).collect();
            plain.push_str(&format!("{k} {}  \n", idx.join(" ")));
            wrapped.push_str(&format!("{k} {}\n{}\n", idx[0], idx[1..].join(" ")));
        }
        let (a, _) = rd(&plain).unwrap();
        let (b, _) = rd(&wrapped).unwrap();
        assert_eq!(a.faces, b.faces);
        let bits = |m: &Mesh| m.vertices.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&a), bits(&b));
    }

    #[test]
    fn counts_on_keyword_line_and_wrapped_records() {
        let (m, _) = rd("OFF 4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1\n 2 3\n").unwrap();
        assert_eq!((m.vertex_per_face, m.faces.clone()), (4, vec![0, 1, 2, 3]));
        let (m, _) = rd("OFF\n3 1\n0 0\n 0\n1 0 0\n0 1 0\n3\n0 1 2\n").unwrap();
        assert_eq!(m.vertices, vec![0., 0., 0., 1., 0., 0., 0., 1., 0.]);
        assert_eq!(m.num_faces(), 1);
    }

    #[test]
    fn colours_become_attributes() {
        let s = "COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n3 0 1 2 10 20 30\n";
        let (m, info) = rd(s).unwrap();
        assert_eq!(
            m.attribute("vertex_red").unwrap().values,
            vec![255., 0., 0.]
        );
        assert_eq!(m.attribute("vertex_alpha").unwrap().values, vec![255.; 3]);
        assert_eq!(m.attribute("face_blue").unwrap().values, vec![30.]);
        assert!(info.dropped.is_empty());
        // Face colours survive triangulation of a mixed file.
        let s = "OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 0 0\n4 0 1 2 3 1 2 3\n3 1 4 2 4 5 6\n";
        let (m, _) = rd(s).unwrap();
        assert_eq!(m.attribute("face_red").unwrap().values, vec![1., 1., 4.]);
        let (_, info) =
            rd("NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n").unwrap();
        assert_eq!(info.dropped, vec!["vertex normals (3)".to_string()]);
    }

    #[test]
    fn bad_files() {
        for (s, line) in [
            ("OFX\n3 1 0\n", Some(1)),
            (
                "OFF\n8 12 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n",
                Some(2),
            ),
            ("OFF\n2000000000 1 0\n0 0 0\n", Some(2)),
            ("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", Some(6)),
            ("OFF\n3 1 0\nnan 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", Some(3)),
            ("OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n", Some(4)),
            (
                "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n",
                Some(7),
            ),
            ("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", Some(6)),
            ("OFF\n-3 1 0\n", Some(2)),
            ("# only a comment\n", None),
        ] {
            let e = rd(s).unwrap_err();
            assert_eq!(e.line(), line, "{s:?}: {e}");
        }
        assert!(rd("4OFF\n").is_err());
    }
}
