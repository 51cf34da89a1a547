//! STL, binary and ASCII.
//!
//! Read (our own parser: `stl_io`'s reader decides binary vs ASCII differently from
//! PyMesh, gives errors without positions and welds without normalising -0.0):
//! binary when the size is exactly 84 + 50·n for the header's n (even when the
//! header starts with `solid`); else ASCII when the file starts with `solid` and
//! looks like text; else binary, which then fails as truncated. ASCII allows several
//! `solid ... endsolid` blocks, any case for keywords, exponent floats and CRLF;
//! `facet normal` values are ignored. Coordinates are `f32` (STL's precision: ASCII
//! values are rounded to the nearest `f32`). Corners are welded by exact position
//! (bit patterns of the `f32`s, -0.0 taken as 0.0), indices in first-appearance
//! order. Degenerate and duplicate triangles are kept.
//!
//! Write: binary through `stl_io::write_stl` (its 80-byte header of zeros is replaced
//! on the fly by one starting "Generated with pymesh", never "solid"), or ASCII by hand
//! ("solid pymesh", real unit facet normals, "endsolid pymesh"). Quads are split
//! (0,1,2),(0,2,3); 2D meshes get z = 0; voxels are not written.

use std::io::Write;

use pymesh_core::Mesh;
use rayon::prelude::*;

use crate::error::{IoError, quote};
use crate::obj::write_num;
use crate::text::{Lexer, number, parse_f32, strip_bom};
use crate::{ReadInfo, ReadOptions, WriteOptions};
use pymesh_core::weld::{Corners, Key, key, weld_map};

const HEADER: usize = 84;
const RECORD: usize = 50;

/// Whether the size is exactly that of a binary STL with the header's facet count.
pub(crate) fn is_binary_by_size(b: &[u8]) -> bool {
    if b.len() < HEADER {
        return false;
    }
    let n = u32::from_le_bytes([b[80], b[81], b[82], b[83]]) as u64;
    b.len() as u64 == HEADER as u64 + RECORD as u64 * n
}

fn starts_with_solid(b: &[u8]) -> bool {
    let t = b.trim_ascii_start();
    t.len() >= 5 && t[..5].eq_ignore_ascii_case(b"solid")
}

/// `solid` at the start, text (no NUL) in the first kilobyte.
fn is_ascii(b: &[u8]) -> bool {
    starts_with_solid(b) && !b[..b.len().min(1024)].contains(&0)
}

/// For sniffing: `solid` followed by `facet` or `endsolid` in the first 8 KiB.
pub(crate) fn looks_ascii(b: &[u8]) -> bool {
    if !is_ascii(b) {
        return false;
    }
    let head = &b[..b.len().min(8192)];
    head.windows(5)
        .skip(5)
        .any(|w| w.eq_ignore_ascii_case(b"facet"))
        || head.windows(8).any(|w| w.eq_ignore_ascii_case(b"endsolid"))
}

/// Welded corners: the mesh and what the report says about it.
fn welded(keys: &(impl Corners<Key> + ?Sized), info: &mut ReadInfo) -> Result<Mesh, IoError> {
    let corners = keys.len();
    if corners > u32::MAX as usize {
        return Err(IoError::malformed(format!(
            "{corners} corners: more than 32-bit vertex ids can index"
        )));
    }
    let (vertices, faces) = weld_map(keys, |k| k.map(|b| f64::from(f32::from_bits(b))));
    let vertices = vertices.into_flattened();
    info.num_input_faces = corners / 3;
    if corners > 0 {
        info.face_arities.insert(3, corners / 3);
    }
    info.welded = Some((corners, vertices.len() / 3));
    Ok(Mesh {
        vertices,
        faces,
        ..Mesh::empty(3)
    })
}

pub(crate) fn read(bytes: &[u8], opts: &ReadOptions, info: &mut ReadInfo) -> Result<Mesh, IoError> {
    let any = opts.allow_non_finite;
    if is_binary_by_size(bytes) || !is_ascii(strip_bom(bytes)) {
        info.encoding = "binary";
        read_binary(bytes, info, any)
    } else {
        info.encoding = "ascii";
        read_ascii(strip_bom(bytes), info, any)
    }
}

fn read_binary(b: &[u8], info: &mut ReadInfo, any: bool) -> Result<Mesh, IoError> {
    if b.len() < HEADER {
        return Err(IoError::binary(
            b.len() as u64,
            format!(
                "truncated: a binary STL needs at least {HEADER} bytes, the file has {} \
                 (and it is not an ASCII STL: it does not start with 'solid')",
                b.len()
            ),
        ));
    }
    let n = u32::from_le_bytes([b[80], b[81], b[82], b[83]]) as usize;
    let holds = (b.len() - HEADER) / RECORD;
    if holds < n {
        return Err(IoError::binary(
            HEADER as u64,
            format!("truncated: header says {n} facets, file holds {holds}"),
        ));
    }
    let trailing = b.len() - HEADER - n * RECORD;
    if trailing > 0 {
        info.notes
            .push(format!("ignored {trailing} bytes after the last facet"));
    }
    const FACETS: usize = 1 << 14;
    let recs = &b[HEADER..HEADER + n * RECORD];
    let attr: usize = recs
        .par_chunks(RECORD * FACETS)
        .map(|recs| {
            recs.chunks_exact(RECORD)
                .filter(|r| r[48] | r[49] != 0)
                .count()
        })
        .sum();
    if attr > 0 {
        info.dropped
            .push(format!("facet attribute bytes (nonzero on {attr} facets)"));
    }
    let mesh = welded(&BinaryCorners(recs), info)?;
    // Non-finite coordinates are rare: looked for among the welded vertices, and only
    // then located in the file (the first in file order is reported).
    if !any
        && mesh
            .vertices
            .par_chunks(1 << 16)
            .any(|v| v.iter().any(|x| !x.is_finite()))
    {
        return Err(first_non_finite(recs));
    }
    Ok(mesh)
}

/// The error for the first non-finite coordinate of the records (there is one).
fn first_non_finite(recs: &[u8]) -> IoError {
    for (i, rec) in recs.chunks_exact(RECORD).enumerate() {
        for k in 0..9 {
            let at = 12 + 4 * k;
            let x = f32::from_le_bytes([rec[at], rec[at + 1], rec[at + 2], rec[at + 3]]);
            if !x.is_finite() {
                return IoError::binary(
                    (HEADER + i * RECORD + at) as u64,
                    format!("facet {i} has a non-finite coordinate ({x})"),
                );
            }
        }
    }
    IoError::malformed("a non-finite coordinate".to_string())
}

/// The corners of binary STL records, read where they lie.
struct BinaryCorners<'a>(&'a [u8]);

impl Corners<Key> for BinaryCorners<'_> {
    fn len(&self) -> usize {
        self.0.len() / RECORD * 3
    }

    #[inline]
    fn key(&self, c: usize) -> Key {
        let at = c / 3 * RECORD + 12 + c % 3 * 12;
        let r = &self.0[at..at + 12];
        let f = |k: usize| f32::from_le_bytes([r[k], r[k + 1], r[k + 2], r[k + 3]]);
        key([f(0), f(4), f(8)])
    }
}

fn keyword(lx: &mut Lexer, kw: &str) -> Result<usize, IoError> {
    let t = lx.expect(&format!("'{kw}'"))?;
    if !t.s.eq_ignore_ascii_case(kw.as_bytes()) {
        return Err(IoError::parse(
            t.line,
            format!("expected '{kw}', found {}", quote(t.s)),
        ));
    }
    Ok(t.line)
}

fn read_ascii(b: &[u8], info: &mut ReadInfo, any: bool) -> Result<Mesh, IoError> {
    let mut lx = Lexer::new(b, false);
    let mut keys: Vec<Key> = Vec::new();
    let mut solids = 0usize;
    while let Some(t) = lx.next_tok() {
        if !t.s.eq_ignore_ascii_case(b"solid") {
            return Err(IoError::parse(
                t.line,
                format!("expected 'solid', found {}", quote(t.s)),
            ));
        }
        solids += 1;
        let start = t.line;
        lx.skip_line(); // the solid's name
        loop {
            let t = lx.next_tok().ok_or_else(|| {
                IoError::parse(
                    lx.last_line(),
                    format!(
                        "unexpected end of file: the solid started on line {start} has no 'endsolid'"
                    ),
                )
            })?;
            if t.s.eq_ignore_ascii_case(b"endsolid") {
                lx.skip_line();
                break;
            }
            if !t.s.eq_ignore_ascii_case(b"facet") {
                return Err(IoError::parse(
                    t.line,
                    format!("expected 'facet' or 'endsolid', found {}", quote(t.s)),
                ));
            }
            let facet_line = t.line;
            keyword(&mut lx, "normal")?;
            for _ in 0..3 {
                let t = lx.expect("a normal component")?;
                number(t.s, t.line)?;
            }
            keyword(&mut lx, "outer")?;
            keyword(&mut lx, "loop")?;
            let mut k = 0usize;
            loop {
                let t = lx.expect("'vertex' or 'endloop'")?;
                if t.s.eq_ignore_ascii_case(b"endloop") {
                    break;
                }
                if !t.s.eq_ignore_ascii_case(b"vertex") {
                    return Err(IoError::parse(
                        t.line,
                        format!("expected 'vertex' or 'endloop', found {}", quote(t.s)),
                    ));
                }
                let mut p = [0.0f32; 3];
                for c in &mut p {
                    let t = lx.expect("a vertex coordinate")?;
                    *c = match parse_f32(t.s) {
                        Some(v) if v.is_finite() || any => v,
                        Some(_) => {
                            return Err(IoError::parse(
                                t.line,
                                format!("coordinate {} is not a finite 32-bit number", quote(t.s)),
                            ));
                        }
                        None => {
                            return Err(IoError::parse(
                                t.line,
                                format!("expected a number, found {}", quote(t.s)),
                            ));
                        }
                    };
                }
                k += 1;
                if k <= 3 {
                    keys.push(key(p));
                }
            }
            if k != 3 {
                return Err(IoError::parse(
                    facet_line,
                    format!("facet has {k} vertices, expected 3"),
                ));
            }
            keyword(&mut lx, "endfacet")?;
        }
    }
    if solids == 0 {
        return Err(IoError::malformed("no 'solid' in the file"));
    }
    if solids > 1 {
        info.notes
            .push(format!("{solids} solids merged into one mesh"));
    }
    welded(&keys[..], info)
}

/// Triangles to write: quads split (0,1,2),(0,2,3).
fn triangles(mesh: &Mesh) -> impl ExactSizeIterator<Item = [[f64; 3]; 3]> + '_ {
    let k = mesh.vertex_per_face;
    let per = if k == 4 { 2 } else { 1 };
    let n = mesh.num_faces() * per;
    (0..n).map(move |t| {
        let f = mesh.face(t / per);
        let idx = if k == 4 && t % 2 == 1 {
            [f[0], f[2], f[3]]
        } else {
            [f[0], f[1], f[2]]
        };
        idx.map(|i| mesh.point3(i as usize))
    })
}

fn unit_normal(t: &[[f64; 3]; 3]) -> [f64; 3] {
    let u = [t[1][0] - t[0][0], t[1][1] - t[0][1], t[1][2] - t[0][2]];
    let v = [t[2][0] - t[0][0], t[2][1] - t[0][1], t[2][2] - t[0][2]];
    let n = [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ];
    let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
    if len > 0.0 && len.is_finite() {
        n.map(|x| x / len)
    } else {
        [0.0; 3]
    }
}

/// Replaces the first 80 bytes written (stl_io's zero header) by ours.
struct HeaderPatch<'a> {
    inner: &'a mut dyn Write,
    written: usize,
}

pub(crate) const BINARY_HEADER: &[u8] = b"Generated with pymesh";

impl Write for HeaderPatch<'_> {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        if self.written >= 80 {
            let n = self.inner.write(buf)?;
            self.written += n;
            return Ok(n);
        }
        let take = buf.len().min(80 - self.written);
        let mut head = [b' '; 80];
        head[..BINARY_HEADER.len()].copy_from_slice(BINARY_HEADER);
        self.inner
            .write_all(&head[self.written..self.written + take])?;
        self.written += take;
        Ok(take)
    }

    fn flush(&mut self) -> std::io::Result<()> {
        self.inner.flush()
    }
}

pub(crate) fn write(w: &mut dyn Write, mesh: &Mesh, opts: &WriteOptions) -> Result<(), IoError> {
    if !opts.ascii {
        let n = mesh.num_faces() * if mesh.vertex_per_face == 4 { 2 } else { 1 };
        if u32::try_from(n).is_err() {
            return Err(IoError::unsupported(format!(
                "{n} triangles do not fit a binary STL's 32-bit count"
            )));
        }
        let tris = triangles(mesh).map(|t| {
            let nn = unit_normal(&t);
            stl_io::Triangle {
                normal: stl_io::Normal::new(nn.map(|x| x as f32)),
                vertices: t.map(|p| stl_io::Vertex::new(p.map(|x| x as f32))),
            }
        });
        let mut patch = HeaderPatch {
            inner: w,
            written: 0,
        };
        stl_io::write_stl(&mut patch, tris)?;
        return Ok(());
    }
    w.write_all(b"solid pymesh\n")?;
    for t in triangles(mesh) {
        let n = unit_normal(&t);
        writeln!(
            w,
            "facet normal {} {} {}\n  outer loop",
            n[0] as f32, n[1] as f32, n[2] as f32
        )?;
        for p in &t {
            w.write_all(b"    vertex")?;
            for &x in p {
                w.write_all(b" ")?;
                write_num(w, x, opts.float)?;
            }
            w.write_all(b"\n")?;
        }
        w.write_all(b"  endloop\nendfacet\n")?;
    }
    w.write_all(b"endsolid pymesh\n")?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Format, read_mesh};

    fn rd(b: &[u8]) -> Result<(Mesh, ReadInfo), IoError> {
        read_mesh(b, Format::Stl, &ReadOptions::default())
    }

    const TWO: &str = "solid a\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 0 1 0\n  endloop\n endfacet\nendsolid a\n\
        SOLID b\r\nfacet normal 0 0 0\r\nouter loop\r\nvertex -0.0 1.0E0 0\r\nvertex 1 0 0\r\nvertex 1 1e-0 0\r\nendloop\r\nendfacet\r\nendsolid\r\n";

    #[test]
    fn ascii_multi_solid_welded() {
        let (m, info) = rd(TWO.as_bytes()).unwrap();
        assert_eq!(m.num_vertices(), 4);
        assert_eq!(m.faces, vec![0, 1, 2, 2, 1, 3]);
        assert_eq!(info.welded, Some((6, 4)));
        assert_eq!(info.encoding, "ascii");
    }

    #[test]
    fn binary_with_solid_header() {
        let (m, _) = rd(TWO.as_bytes()).unwrap();
        let mut out = Vec::new();
        write(&mut out, &m, &WriteOptions::default()).unwrap();
        assert!(out.starts_with(BINARY_HEADER));
        assert_eq!(out.len(), 84 + 2 * 50);
        out[..5].copy_from_slice(b"solid");
        let (m2, info) = rd(&out).unwrap();
        assert_eq!(info.encoding, "binary");
        assert_eq!(m2, m);
    }

    #[test]
    fn errors() {
        let mut bin = vec![0u8; 84 + 50];
        bin[80] = 3;
        let e = rd(&bin).unwrap_err();
        assert_eq!(
            e.to_string(),
            "byte 84: truncated: header says 3 facets, file holds 1"
        );
        let four = TWO.replacen("   vertex 0 1 0\n", "   vertex 0 1 0\n   vertex 0 1 1\n", 1);
        assert_eq!(rd(four.as_bytes()).unwrap_err().line(), Some(2));
        let nan = TWO.replacen("vertex 1 0 0", "vertex 1 nan 0", 1);
        assert_eq!(rd(nan.as_bytes()).unwrap_err().line(), Some(5));
        let word = TWO.replacen("vertex 1 0 0", "vertex 1 zero 0", 1);
        assert_eq!(rd(word.as_bytes()).unwrap_err().line(), Some(5));
        let cut = &TWO[..90];
        assert!(rd(cut.as_bytes()).is_err());
        assert!(rd(b"solid x\n").is_err());
        assert!(rd(b"abc").is_err());
        let big = 1e39_f64.to_string();
        let over = TWO.replacen("vertex 1 0 0", &format!("vertex {big} 0 0"), 1);
        assert!(rd(over.as_bytes()).is_err());
    }

    #[test]
    fn quads_split_and_2d_padded() {
        let m =
            Mesh::from_faces(2, vec![0., 0., 1., 0., 1., 1., 0., 1.], vec![0, 1, 2, 3], 4).unwrap();
        for ascii in [false, true] {
            let mut out = Vec::new();
            let opts = WriteOptions {
                ascii,
                float: false,
                ..WriteOptions::default()
            };
            write(&mut out, &m, &opts).unwrap();
            let (r, _) = rd(&out).unwrap();
            assert_eq!(r.faces, vec![0, 1, 2, 0, 2, 3]);
            assert_eq!(
                r.vertices,
                vec![0., 0., 0., 1., 0., 0., 1., 1., 0., 0., 1., 0.]
            );
        }
    }
}
