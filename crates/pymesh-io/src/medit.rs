//! MEDIT `.mesh` (ASCII) and `.meshb` (binary): the Gamma Mesh Format of libMeshb.
//!
//! Read (both encodings): `MeshVersionFormatted` (1-4), `Dimension` (2 or 3),
//! `Vertices` (coordinates + reference), `Triangles`, `Quadrilaterals`, `Tetrahedra`
//! and `Hexahedra` (1-based indices + reference), `End` (optional). References become
//! attributes whenever their section exists: `vertex_ref`, `face_ref`, `voxel_ref`.
//! PyMesh's rules then apply: one voxel type is kept (tets before hexes, the other is
//! dropped with a note); a mesh with voxels gets its faces recomputed as the voxels'
//! boundary (the file's triangles/quads and their refs are dropped with a note);
//! without voxels, a mix of triangles and quads is triangulated (quads split
//! (0,1,2),(0,2,3)). The other libMeshb keywords whose record layout is known
//! (`Edges`, `Corners`, `Ridges`, `Required*`, `Normals`, `Tangents`, `NormalAt*`,
//! `Prisms`, `Pyramids`, P2/Q2 elements, `BoundingBox`, ...) are skipped and listed in
//! `ReadInfo::dropped`, as are old MEDIT's `Identifier`/`Geometry` strings. In ASCII an
//! unknown keyword is an error (its layout, hence its extent, is unknown); in binary it
//! is skipped through its next-keyword position. ASCII coordinates are parsed as
//! doubles whatever the version (libMeshb and meshio read version 1 text as float32).
//! Counts are checked against the bytes left before anything is allocated.
//!
//! Binary layout (libMeshb): int32 code word 1 (gives the endianness), int32 version,
//! then keyword records `int32 code, next-keyword position, [count], data`. Version 1:
//! float32 reals, int32 ints and positions; 2: float64 reals; 3: 64-bit positions;
//! 4: 64-bit ints and counts too. The last keyword has next position 0.
//!
//! Write ASCII: `MeshVersionFormatted 2` (1 with `float`), `Dimension`, `Vertices`,
//! the faces section, the voxels section, `End`; references from the attributes above
//! (0 when absent; PyMesh writes -1). Write binary: version 2 little-endian (1 with `float`; 3 or 4 only
//! when the file or the counts outgrow 32 bits), same sections.

use std::io::Write;

use pymesh_core::volume::boundary_faces;
use pymesh_core::{Domain, Mesh};
use rayon::prelude::*;

use crate::error::{IoError, quote};
use crate::poly::{Polygons, spread_rows};
use crate::text::{
    Lexer, blank_floats, blank_rest, blank_uint, check_no_nul, coord_or_any, parse_f64, parse_i64,
    push_int, push_num, push_uint, strip_bom, write_rows,
};
use crate::{ReadInfo, ReadOptions, WriteOptions};

const KW_DIMENSION: i64 = 3;
const KW_VERTICES: i64 = 4;
const KW_TRIANGLES: i64 = 6;
const KW_QUADS: i64 = 7;
const KW_TETS: i64 = 8;
const KW_HEXES: i64 = 10;
const KW_END: i64 = 54;

/// A keyword this reader skips: its name, libMeshb code, whether a count follows it,
/// and its record layout (integers, reals, groups of `dim` reals).
struct Skipped {
    name: &'static str,
    code: i64,
    counted: bool,
    ints: usize,
    reals: usize,
    dim_reals: usize,
}

const fn sk(name: &'static str, code: i64, ints: usize, reals: usize, dim_reals: usize) -> Skipped {
    Skipped {
        name,
        code,
        counted: true,
        ints,
        reals,
        dim_reals,
    }
}

const fn sk1(
    name: &'static str,
    code: i64,
    ints: usize,
    reals: usize,
    dim_reals: usize,
) -> Skipped {
    Skipped {
        name,
        code,
        counted: false,
        ints,
        reals,
        dim_reals,
    }
}

/// Record layouts from libMeshb's keyword table (`GmfKwdFmt`).
const SKIPPED: &[Skipped] = &[
    sk("Edges", 5, 3, 0, 0),
    sk("Prisms", 9, 7, 0, 0),
    sk("Pentahedra", 9, 7, 0, 0),
    sk1("IterationsAll", 11, 1, 0, 0),
    sk1("TimesAll", 12, 0, 1, 0),
    sk("Corners", 13, 1, 0, 0),
    sk("Ridges", 14, 1, 0, 0),
    sk("RequiredVertices", 15, 1, 0, 0),
    sk("RequiredEdges", 16, 1, 0, 0),
    sk("RequiredTriangles", 17, 1, 0, 0),
    sk("RequiredQuadrilaterals", 18, 1, 0, 0),
    sk("TangentAtEdgeVertices", 19, 3, 0, 0),
    sk("NormalAtVertices", 20, 2, 0, 0),
    sk("NormalAtTriangleVertices", 21, 3, 0, 0),
    sk("NormalAtQuadrilateralVertices", 22, 4, 0, 0),
    sk1("AngleOfCornerBound", 23, 0, 1, 0),
    sk("TrianglesP2", 24, 7, 0, 0),
    sk("EdgesP2", 25, 4, 0, 0),
    sk("QuadrilateralsQ2", 27, 10, 0, 0),
    sk("TetrahedraP2", 30, 11, 0, 0),
    sk("HexahedraQ2", 33, 28, 0, 0),
    sk("VerticesOnGeometricVertices", 40, 2, 0, 0),
    sk("VerticesOnGeometricEdges", 41, 2, 2, 0),
    sk("VerticesOnGeometricTriangles", 42, 2, 3, 0),
    sk("VerticesOnGeometricQuadrilaterals", 43, 2, 3, 0),
    sk("EdgesOnGeometricEdges", 44, 2, 0, 0),
    sk("Pyramids", 49, 6, 0, 0),
    sk1("BoundingBox", 50, 0, 0, 2),
    sk("TrianglesOnGeometricTriangles", 55, 2, 0, 0),
    sk("TrianglesOnGeometricQuadrilaterals", 56, 2, 0, 0),
    sk("QuadrilateralsOnGeometricTriangles", 57, 2, 0, 0),
    sk("QuadrilateralsOnGeometricQuadrilaterals", 58, 2, 0, 0),
    sk("Tangents", 59, 0, 0, 1),
    sk("Normals", 60, 0, 0, 1),
    sk("TangentAtVertices", 61, 2, 0, 0),
    sk1("Iterations", 77, 1, 0, 0),
    sk1("Time", 78, 0, 1, 0),
    sk("PeriodicVertices", 82, 2, 0, 0),
    sk("PeriodicEdges", 83, 2, 0, 0),
    sk("PeriodicTriangles", 84, 2, 0, 0),
    sk("PeriodicQuadrilaterals", 85, 2, 0, 0),
];

fn skipped_by_name(name: &[u8]) -> Option<&'static Skipped> {
    SKIPPED.iter().find(|s| s.name.as_bytes() == name)
}

fn skipped_by_code(code: i64) -> Option<&'static Skipped> {
    SKIPPED.iter().find(|s| s.code == code)
}

/// Element sections: name, code, corners.
const ELEMENTS: [(&str, i64, usize); 4] = [
    ("Triangles", KW_TRIANGLES, 3),
    ("Quadrilaterals", KW_QUADS, 4),
    ("Tetrahedra", KW_TETS, 4),
    ("Hexahedra", KW_HEXES, 8),
];

/// Whether the first token (after comments) is `MeshVersionFormatted`.
pub(crate) fn sniff(b: &[u8]) -> bool {
    let head = &b[..b.len().min(4096)];
    Lexer::new(head, true)
        .next_tok()
        .is_some_and(|t| t.s == b"MeshVersionFormatted")
}

/// Whether the bytes start like a `.meshb`: code word 1 (either endianness), a
/// version 1..=4 and the `Dimension` keyword (libMeshb writes it first).
pub(crate) fn sniff_binary(b: &[u8]) -> bool {
    if b.len() < 12 {
        return false;
    }
    let w = |i: usize, be: bool| {
        let a = [b[i], b[i + 1], b[i + 2], b[i + 3]];
        if be {
            u32::from_be_bytes(a)
        } else {
            u32::from_le_bytes(a)
        }
    };
    [false, true]
        .into_iter()
        .any(|be| w(0, be) == 1 && (1..=4).contains(&w(4, be)) && w(8, be) == KW_DIMENSION as u32)
}

/// One element section as read: 0-based indices and references.
#[derive(Default)]
struct Elems {
    idx: Vec<u32>,
    refs: Vec<f64>,
    present: bool,
    /// Every index was checked against the vertex count while reading.
    checked: bool,
}

impl Elems {
    fn count(&self, k: usize) -> usize {
        self.refs.len().min(self.idx.len() / k)
    }
}

/// What a MEDIT file holds, before PyMesh's rules make a mesh of it.
#[derive(Default)]
struct Sections {
    dim: Option<usize>,
    verts: Vec<f64>,
    vrefs: Vec<f64>,
    has_vertices: bool,
    elems: [Elems; 4],
}

impl Sections {
    fn num_vertices(&self) -> Option<usize> {
        let d = self.dim?;
        self.has_vertices.then(|| self.verts.len() / d)
    }
}

/// Builds the mesh: index check for sections read before `Vertices`, one voxel type,
/// boundary faces for volume meshes, triangulation of a triangle/quad mix.
fn assemble(s: Sections, info: &mut ReadInfo) -> Result<Mesh, IoError> {
    let dim = s
        .dim
        .ok_or_else(|| IoError::malformed("MEDIT: no Dimension keyword"))?;
    let nv = s.verts.len() / dim;
    for (slot, ((name, _, k), e)) in ELEMENTS.iter().zip(&s.elems).enumerate() {
        if !e.checked
            && let Some(&bad) = e.idx.iter().find(|&&i| i as usize >= nv)
        {
            return Err(IoError::malformed(format!(
                "MEDIT {name}: vertex index {} out of range ({nv} vertices)",
                u64::from(bad) + 1
            )));
        }
        let n = e.count(*k);
        info.num_input_faces += n;
        if slot < 2 && n > 0 {
            *info.face_arities.entry(*k).or_insert(0) += n;
        }
    }
    let [tris, quads, tets, hexes] = s.elems;
    let mut mesh = Mesh {
        dim,
        vertices: s.verts,
        ..Mesh::empty(dim)
    };
    if s.has_vertices {
        mesh.set_attribute("vertex_ref", Domain::Vertex, 1, s.vrefs)?;
    }
    let (nt, nh) = (tets.count(4), hexes.count(8));
    let voxels = if nt > 0 {
        if nh > 0 {
            info.dropped.push(format!(
                "hexahedra ({nh}): the file also has tetrahedra, which are kept (PyMesh keeps one voxel type, tets first)"
            ));
        }
        Some((tets, 4))
    } else if nh > 0 {
        Some((hexes, 8))
    } else {
        None
    };
    let (nf3, nf4) = (tris.count(3), quads.count(4));
    if let Some((v, k)) = voxels {
        mesh.voxels = v.idx;
        mesh.vertex_per_voxel = k;
        mesh.faces = boundary_faces(&mesh.voxels, k);
        mesh.vertex_per_face = if k == 4 { 3 } else { 4 };
        mesh.set_attribute("voxel_ref", Domain::Voxel, 1, v.refs)?;
        if nf3 + nf4 > 0 {
            info.dropped.push(format!(
                "the file's {} triangle(s) and {} quad(s) with their refs: a volume mesh's faces are the boundary of its voxels ({} faces), as PyMesh computes them",
                nf3,
                nf4,
                mesh.num_faces()
            ));
        }
        return Ok(mesh);
    }
    if nf3 > 0 && nf4 > 0 {
        let mut polys = Polygons::new();
        polys.reserve(nf3 + nf4, 3 * nf3 + 4 * nf4);
        for f in tris.idx.chunks_exact(3) {
            polys.push(f);
        }
        for f in quads.idx.chunks_exact(4) {
            polys.push(f);
        }
        let faces = polys.finish(&mesh.vertices, dim, info);
        let mut refs = tris.refs;
        refs.extend_from_slice(&quads.refs);
        if let Some(src) = &faces.source {
            refs = spread_rows(&refs, 1, src);
        }
        info.notes.push(format!(
            "the file mixes {nf3} triangles and {nf4} quads: quads split into two triangles each"
        ));
        mesh.faces = faces.faces;
        mesh.vertex_per_face = faces.vertex_per_face;
        mesh.set_attribute("face_ref", Domain::Face, 1, refs)?;
    } else if nf4 > 0 || (quads.present && !tris.present) {
        mesh.faces = quads.idx;
        mesh.vertex_per_face = 4;
        mesh.set_attribute("face_ref", Domain::Face, 1, quads.refs)?;
    } else if tris.present || quads.present {
        mesh.faces = tris.idx;
        mesh.vertex_per_face = 3;
        mesh.set_attribute("face_ref", Domain::Face, 1, tris.refs)?;
    }
    Ok(mesh)
}

// ---------------------------------------------------------------------------------
// ASCII

fn int_tok(lx: &mut Lexer, what: &str) -> Result<(i64, usize), IoError> {
    let t = lx.expect(what)?;
    parse_i64(t.s)
        .map(|v| (v, t.line))
        .ok_or_else(|| IoError::parse(t.line, format!("expected {what}, found {}", quote(t.s))))
}

/// A section's record count, checked against the bytes left (each record holds
/// `tokens` values of at least one character and a separator).
fn ascii_count(lx: &mut Lexer, kw: &str, tokens: usize) -> Result<usize, IoError> {
    let (n, line) = int_tok(lx, &format!("the number of {kw}"))?;
    let n = usize::try_from(n)
        .map_err(|_| IoError::parse(line, format!("{kw}: negative count {n}")))?;
    let left = lx.remaining() as u128;
    if (n as u128) * (tokens as u128) * 2 > left + 1 {
        return Err(IoError::parse(
            line,
            format!("{kw}: count {n} is more than the {left} bytes left can hold"),
        ));
    }
    Ok(n)
}

/// A row of `out.len()` numbers (finite unless `any`) and a short unsigned reference,
/// alone on its line: the fast path of `Vertices`. `None` leaves it to the tokens.
#[inline]
fn plain_vertex_row(line: &[u8], out: &mut [f64], any: bool, r: &mut f64) -> Option<usize> {
    let mut i = 0;
    blank_floats(line, &mut i, out, any)?;
    *r = blank_uint(line, &mut i)? as f64;
    blank_rest(line, i).then_some(out.len() + 1)
}

/// A row of `out.len()` vertex indices in `1..=limit` and a short unsigned reference,
/// alone on its line, as 0-based indices: the fast path of element sections.
#[inline]
fn plain_element_row(line: &[u8], out: &mut [u32], limit: u64, r: &mut f64) -> Option<usize> {
    let mut i = 0;
    for o in out.iter_mut() {
        let v = blank_uint(line, &mut i)?;
        if v < 1 || v > limit {
            return None;
        }
        *o = (v - 1) as u32;
    }
    *r = blank_uint(line, &mut i)? as f64;
    blank_rest(line, i).then_some(out.len() + 1)
}

fn ascii_ref(lx: &mut Lexer, kw: &str) -> Result<f64, IoError> {
    let t = lx.expect("a reference")?;
    match parse_i64(t.s) {
        Some(v) => Ok(v as f64),
        None => Err(IoError::parse(
            t.line,
            format!("{kw}: expected an integer reference, found {}", quote(t.s)),
        )),
    }
}

pub(crate) fn read(bytes: &[u8], opts: &ReadOptions, info: &mut ReadInfo) -> Result<Mesh, IoError> {
    let b = strip_bom(bytes);
    check_no_nul(b, "MEDIT")?;
    let mut lx = Lexer::new(b, true);
    let mut s = Sections::default();
    let mut version = None;
    let mut ended = false;
    while let Some(t) = lx.next_tok() {
        match t.s {
            b"MeshVersionFormatted" => {
                let (v, line) = int_tok(&mut lx, "the MEDIT version")?;
                if !(1..=4).contains(&v) {
                    return Err(IoError::parse(
                        line,
                        format!("MeshVersionFormatted {v}: versions 1 to 4 exist"),
                    ));
                }
                version = Some(v);
            }
            b"Dimension" => {
                let (d, line) = int_tok(&mut lx, "the dimension")?;
                if d != 2 && d != 3 {
                    return Err(IoError::parse(
                        line,
                        format!("Dimension {d}: only 2 and 3 are supported"),
                    ));
                }
                if s.dim.is_some_and(|d0| d0 != d as usize) {
                    return Err(IoError::parse(line, "a second, different Dimension"));
                }
                s.dim = Some(d as usize);
            }
            b"Vertices" => {
                let dim = s.dim.ok_or_else(|| {
                    IoError::parse(
                        t.line,
                        "Vertices before Dimension: the coordinates' count is unknown",
                    )
                })?;
                if s.has_vertices {
                    return Err(IoError::parse(t.line, "a second Vertices section"));
                }
                let n = ascii_count(&mut lx, "Vertices", dim + 1)?;
                s.verts.reserve(n * dim);
                s.vrefs.reserve(n);
                let mut row = [0.0f64; 3];
                let mut r = 0.0;
                for i in 0..n {
                    let any = opts.allow_non_finite;
                    if lx.whole_line_record(|l| plain_vertex_row(l, &mut row[..dim], any, &mut r)) {
                        s.verts.extend_from_slice(&row[..dim]);
                        s.vrefs.push(r);
                        continue;
                    }
                    for _ in 0..dim {
                        let c = lx.next_tok().ok_or_else(|| {
                            IoError::parse(
                                lx.last_line(),
                                format!("unexpected end of file: Vertices says {n}, found {i}"),
                            )
                        })?;
                        s.verts
                            .push(coord_or_any(c.s, c.line, opts.allow_non_finite)?);
                    }
                    s.vrefs.push(ascii_ref(&mut lx, "Vertices")?);
                }
                s.has_vertices = true;
            }
            b"Triangles" | b"Quadrilaterals" | b"Tetrahedra" | b"Hexahedra" => {
                let slot = ELEMENTS
                    .iter()
                    .position(|(name, _, _)| name.as_bytes() == t.s)
                    .unwrap_or(0);
                let (name, _, k) = ELEMENTS[slot];
                let nv = s.num_vertices();
                let n = ascii_count(&mut lx, name, k + 1)?;
                let e = &mut s.elems[slot];
                if !e.present {
                    e.checked = true;
                }
                e.present = true;
                e.checked &= nv.is_some();
                e.idx.reserve(n * k);
                e.refs.reserve(n);
                let limit = nv.map_or(u64::from(u32::MAX), |nv| nv as u64);
                let mut row = [0u32; 8];
                let mut r = 0.0;
                for i in 0..n {
                    if lx.whole_line_record(|l| plain_element_row(l, &mut row[..k], limit, &mut r))
                    {
                        e.idx.extend_from_slice(&row[..k]);
                        e.refs.push(r);
                        continue;
                    }
                    for _ in 0..k {
                        let c = lx.next_tok().ok_or_else(|| {
                            IoError::parse(
                                lx.last_line(),
                                format!("unexpected end of file: {name} says {n}, found {i}"),
                            )
                        })?;
                        let v = parse_i64(c.s).ok_or_else(|| {
                            IoError::parse(
                                c.line,
                                format!("{name}: expected a vertex index, found {}", quote(c.s)),
                            )
                        })?;
                        let limit = nv.map_or(u64::from(u32::MAX), |nv| nv as u64);
                        if v < 1 || v as u64 > limit {
                            let of = nv.map_or(String::new(), |nv| format!(" ({nv} vertices)"));
                            return Err(IoError::parse(
                                c.line,
                                format!("{name}: vertex index {v} out of range{of}"),
                            ));
                        }
                        e.idx.push((v - 1) as u32);
                    }
                    e.refs.push(ascii_ref(&mut lx, name)?);
                }
            }
            b"End" => {
                ended = true;
                break;
            }
            b"Identifier" | b"Geometry" => {
                // Old MEDIT: a (quoted) string on the same or the next line.
                if lx.tokens_left_on_line() == 0 {
                    lx.next_tok();
                }
                lx.skip_line();
                info.dropped.push(String::from_utf8_lossy(t.s).into_owned());
            }
            kw => {
                if let Some(sk) = skipped_by_name(kw) {
                    skip_ascii(&mut lx, sk, s.dim, t.line, info)?;
                } else if parse_f64(kw).is_some() {
                    return Err(IoError::parse(
                        t.line,
                        format!(
                            "unexpected number {}: more values than the previous section's count",
                            quote(kw)
                        ),
                    ));
                } else {
                    return Err(IoError::parse(
                        t.line,
                        format!("unknown MEDIT keyword {}", quote(kw)),
                    ));
                }
            }
        }
    }
    if ended && lx.next_tok().is_some() {
        info.notes.push("data after End ignored".into());
    }
    if version.is_none() {
        info.notes.push("no MeshVersionFormatted keyword".into());
    }
    assemble(s, info)
}

fn skip_ascii(
    lx: &mut Lexer,
    sk: &Skipped,
    dim: Option<usize>,
    line: usize,
    info: &mut ReadInfo,
) -> Result<(), IoError> {
    let d = if sk.dim_reals > 0 {
        dim.ok_or_else(|| IoError::parse(line, format!("{} before Dimension", sk.name)))?
    } else {
        0
    };
    let per = sk.ints + sk.reals + sk.dim_reals * d;
    let n = if sk.counted {
        ascii_count(lx, sk.name, per)?
    } else {
        1
    };
    for _ in 0..n * per {
        let t = lx.expect(&format!("a value of {}", sk.name))?;
        if parse_f64(t.s).is_none() {
            return Err(IoError::parse(
                t.line,
                format!("{}: expected a number, found {}", sk.name, quote(t.s)),
            ));
        }
    }
    info.dropped.push(if sk.counted {
        format!("{} ({n})", sk.name)
    } else {
        sk.name.to_string()
    });
    Ok(())
}

// ---------------------------------------------------------------------------------
// Binary

struct Bin<'a> {
    b: &'a [u8],
    be: bool,
    ver: i64,
}

impl Bin<'_> {
    fn isz(&self) -> usize {
        if self.ver >= 4 { 8 } else { 4 }
    }
    fn rsz(&self) -> usize {
        if self.ver <= 1 { 4 } else { 8 }
    }
    fn psz(&self) -> usize {
        if self.ver >= 3 { 8 } else { 4 }
    }

    fn word<const N: usize>(&self, pos: usize) -> Result<[u8; N], IoError> {
        self.b
            .get(pos..pos + N)
            .and_then(|s| s.try_into().ok())
            .ok_or_else(|| IoError::binary(pos as u64, "unexpected end of file"))
    }

    fn i32_at(&self, pos: usize) -> Result<i64, IoError> {
        let w = self.word::<4>(pos)?;
        Ok(i64::from(if self.be {
            i32::from_be_bytes(w)
        } else {
            i32::from_le_bytes(w)
        }))
    }

    fn i64_at(&self, pos: usize) -> Result<i64, IoError> {
        let w = self.word::<8>(pos)?;
        Ok(if self.be {
            i64::from_be_bytes(w)
        } else {
            i64::from_le_bytes(w)
        })
    }

    fn int_at(&self, pos: usize) -> Result<i64, IoError> {
        if self.isz() == 8 {
            self.i64_at(pos)
        } else {
            self.i32_at(pos)
        }
    }

    fn pos_at(&self, pos: usize) -> Result<i64, IoError> {
        if self.psz() == 8 {
            self.i64_at(pos)
        } else {
            self.i32_at(pos)
        }
    }

    fn real_at(&self, pos: usize) -> Result<f64, IoError> {
        if self.rsz() == 4 {
            let w = self.word::<4>(pos)?;
            Ok(f64::from(if self.be {
                f32::from_be_bytes(w)
            } else {
                f32::from_le_bytes(w)
            }))
        } else {
            let w = self.word::<8>(pos)?;
            Ok(if self.be {
                f64::from_be_bytes(w)
            } else {
                f64::from_le_bytes(w)
            })
        }
    }

    /// The record count at `pos` (an int, 64-bit from version 4), checked against the
    /// `avail` bytes of the keyword: returns (count, first record offset).
    fn count_at(
        &self,
        pos: usize,
        end: usize,
        rec: usize,
        name: &str,
    ) -> Result<(usize, usize), IoError> {
        let n = self.int_at(pos)?;
        let data = pos + self.isz();
        let n = usize::try_from(n)
            .map_err(|_| IoError::binary(pos as u64, format!("{name}: negative count {n}")))?;
        let avail = end.saturating_sub(data);
        if (n as u128) * (rec as u128) > avail as u128 {
            return Err(IoError::binary(
                pos as u64,
                format!(
                    "{name}: count {n} needs {} bytes, the keyword holds {avail}",
                    (n as u128) * (rec as u128)
                ),
            ));
        }
        Ok((n, data))
    }
}

/// Records per parallel chunk of the binary reader.
const CHUNK: usize = 1 << 14;

pub(crate) fn read_binary(
    bytes: &[u8],
    opts: &ReadOptions,
    info: &mut ReadInfo,
) -> Result<Mesh, IoError> {
    if bytes.len() < 8 {
        return Err(IoError::binary(0, "too short for a .meshb header"));
    }
    let head = [bytes[0], bytes[1], bytes[2], bytes[3]];
    let be = if u32::from_le_bytes(head) == 1 {
        false
    } else if u32::from_be_bytes(head) == 1 {
        true
    } else {
        return Err(IoError::binary(
            0,
            "not a .meshb file: the first word is not the code 1 in either byte order",
        ));
    };
    let mut r = Bin {
        b: bytes,
        be,
        ver: 1,
    };
    let ver = r.i32_at(4)?;
    if !(1..=4).contains(&ver) {
        return Err(IoError::binary(4, format!("unknown .meshb version {ver}")));
    }
    r.ver = ver;
    info.encoding = if be {
        "binary_big_endian"
    } else {
        "binary_little_endian"
    };
    let len = bytes.len();
    let (isz, rsz, psz) = (r.isz(), r.rsz(), r.psz());
    let mut s = Sections::default();
    let mut pos = 8usize;
    let mut ended = false;
    while pos < len {
        let code = r.i32_at(pos)?;
        let next = r.pos_at(pos + 4)?;
        let body = pos + 4 + psz;
        let end = if next == 0 {
            len
        } else {
            match usize::try_from(next) {
                Ok(n) if n > pos && n <= len => n,
                _ => {
                    return Err(IoError::binary(
                        (pos + 4) as u64,
                        format!(
                            "keyword {code}: next-keyword position {next} is not between this keyword ({pos}) and the end of the file ({len})"
                        ),
                    ));
                }
            }
        };
        if body > end {
            return Err(IoError::binary(pos as u64, "truncated keyword header"));
        }
        match code {
            KW_DIMENSION => {
                let d = r.i32_at(body)?;
                if d != 2 && d != 3 {
                    return Err(IoError::binary(
                        body as u64,
                        format!("Dimension {d}: only 2 and 3 are supported"),
                    ));
                }
                s.dim = Some(d as usize);
            }
            KW_VERTICES => {
                let dim = s
                    .dim
                    .ok_or_else(|| IoError::binary(pos as u64, "Vertices before Dimension"))?;
                if s.has_vertices {
                    return Err(IoError::binary(pos as u64, "a second Vertices section"));
                }
                let rec = dim * rsz + isz;
                let (n, at0) = r.count_at(body, end, rec, "Vertices")?;
                // Fixed-size records: decoded in parallel chunks; the first error in file
                // order is reported.
                let mut verts = vec![0f64; n * dim];
                let mut vrefs = vec![0f64; n];
                let r = &r;
                let done: Vec<Result<(), IoError>> = verts
                    .par_chunks_mut(CHUNK * dim.max(1))
                    .zip(vrefs.par_chunks_mut(CHUNK))
                    .enumerate()
                    .map(|(c, (vs, rs))| {
                        let mut at = at0 + c * CHUNK * rec;
                        for (j, (v, rf)) in vs.chunks_exact_mut(dim).zip(rs.iter_mut()).enumerate()
                        {
                            for o in v.iter_mut() {
                                let x = r.real_at(at)?;
                                if !x.is_finite() && !opts.allow_non_finite {
                                    return Err(IoError::binary(
                                        at as u64,
                                        format!(
                                            "vertex {}: coordinate {x} is not a finite number",
                                            c * CHUNK + j
                                        ),
                                    ));
                                }
                                *o = x;
                                at += rsz;
                            }
                            *rf = r.int_at(at)? as f64;
                            at += isz;
                        }
                        Ok(())
                    })
                    .collect();
                for d in done {
                    d?;
                }
                s.verts = verts;
                s.vrefs = vrefs;
                s.has_vertices = true;
            }
            KW_TRIANGLES | KW_QUADS | KW_TETS | KW_HEXES => {
                let slot = ELEMENTS
                    .iter()
                    .position(|&(_, c, _)| c == code)
                    .unwrap_or(0);
                let (name, _, k) = ELEMENTS[slot];
                let nv = s.num_vertices();
                let (n, at) = r.count_at(body, end, (k + 1) * isz, name)?;
                let e = &mut s.elems[slot];
                if !e.present {
                    e.checked = true;
                }
                e.present = true;
                e.checked &= nv.is_some();
                let limit = nv.map_or(i64::from(u32::MAX), |nv| nv as i64);
                let rec = (k + 1) * isz;
                let mut idx = vec![0u32; n * k];
                let mut refs = vec![0f64; n];
                let r = &r;
                let done: Vec<Result<(), IoError>> = idx
                    .par_chunks_mut(CHUNK * k)
                    .zip(refs.par_chunks_mut(CHUNK))
                    .enumerate()
                    .map(|(c, (is, rs))| {
                        let mut at = at + c * CHUNK * rec;
                        for (el, rf) in is.chunks_exact_mut(k).zip(rs.iter_mut()) {
                            for o in el.iter_mut() {
                                let v = r.int_at(at)?;
                                if v < 1 || v > limit {
                                    let of =
                                        nv.map_or(String::new(), |nv| format!(" ({nv} vertices)"));
                                    return Err(IoError::binary(
                                        at as u64,
                                        format!("{name}: vertex index {v} out of range{of}"),
                                    ));
                                }
                                *o = (v - 1) as u32;
                                at += isz;
                            }
                            *rf = r.int_at(at)? as f64;
                            at += isz;
                        }
                        Ok(())
                    })
                    .collect();
                for d in done {
                    d?;
                }
                if e.idx.is_empty() {
                    e.idx = idx;
                    e.refs = refs;
                } else {
                    e.idx.extend_from_slice(&idx);
                    e.refs.extend_from_slice(&refs);
                }
            }
            KW_END => {
                ended = true;
                break;
            }
            _ => {
                if let Some(sk) = skipped_by_code(code) {
                    let d = if sk.dim_reals > 0 {
                        s.dim.ok_or_else(|| {
                            IoError::binary(pos as u64, format!("{} before Dimension", sk.name))
                        })?
                    } else {
                        0
                    };
                    let rec = sk.ints * isz + (sk.reals + sk.dim_reals * d) * rsz;
                    if sk.counted {
                        let (n, _) = r.count_at(body, end, rec, sk.name)?;
                        info.dropped.push(format!("{} ({n})", sk.name));
                    } else {
                        info.dropped.push(sk.name.to_string());
                    }
                } else {
                    info.dropped
                        .push(format!("keyword code {code} (unknown, skipped)"));
                }
            }
        }
        if next == 0 {
            break;
        }
        pos = end;
    }
    if !ended {
        info.notes.push("no End keyword".into());
    }
    assemble(s, info)
}

// ---------------------------------------------------------------------------------
// Writers

/// The integer references of `name` (width 1, on `domain`), if the mesh has them.
fn refs(mesh: &Mesh, name: &str, domain: Domain) -> Result<Option<Vec<i32>>, IoError> {
    let Some(a) = mesh.attribute(name) else {
        return Ok(None);
    };
    if a.domain != domain || a.width != 1 {
        return Ok(None);
    }
    a.values
        .iter()
        .map(|&v| {
            if v.fract() == 0.0 && v >= f64::from(i32::MIN) && v <= f64::from(i32::MAX) {
                Ok(v as i32)
            } else {
                Err(IoError::unsupported(format!(
                    "MEDIT references are 32-bit integers; {name} holds {v}"
                )))
            }
        })
        .collect::<Result<Vec<_>, _>>()
        .map(Some)
}

/// The sections to write: keyword name, code, corners, flat indices, references.
struct Out<'a> {
    name: &'static str,
    code: i64,
    k: usize,
    idx: &'a [u32],
    refs: Option<Vec<i32>>,
}

fn sections(mesh: &Mesh) -> Result<Vec<Out<'_>>, IoError> {
    let mut out = Vec::new();
    if !mesh.faces.is_empty() {
        let (name, code) = if mesh.vertex_per_face == 4 {
            ("Quadrilaterals", KW_QUADS)
        } else {
            ("Triangles", KW_TRIANGLES)
        };
        out.push(Out {
            name,
            code,
            k: mesh.vertex_per_face,
            idx: &mesh.faces,
            refs: refs(mesh, "face_ref", Domain::Face)?,
        });
    }
    if !mesh.voxels.is_empty() {
        let (name, code) = if mesh.vertex_per_voxel == 8 {
            ("Hexahedra", KW_HEXES)
        } else {
            ("Tetrahedra", KW_TETS)
        };
        out.push(Out {
            name,
            code,
            k: mesh.vertex_per_voxel,
            idx: &mesh.voxels,
            refs: refs(mesh, "voxel_ref", Domain::Voxel)?,
        });
    }
    Ok(out)
}

pub(crate) fn write(w: &mut dyn Write, mesh: &Mesh, opts: &WriteOptions) -> Result<(), IoError> {
    let vrefs = refs(mesh, "vertex_ref", Domain::Vertex)?;
    let secs = sections(mesh)?;
    let mut buf = std::io::BufWriter::new(w);
    let w = &mut buf;
    writeln!(
        w,
        "MeshVersionFormatted {}\n\nDimension {}\n\nVertices\n{}",
        if opts.float { 1 } else { 2 },
        mesh.dim,
        mesh.num_vertices()
    )?;
    let dim = mesh.dim;
    write_rows(w, mesh.num_vertices(), |i, b| {
        for &x in &mesh.vertices[i * dim..(i + 1) * dim] {
            push_num(b, x, opts.float);
            b.push(b' ');
        }
        push_int(b, vrefs.as_ref().map_or(0, |r| i64::from(r[i])));
        b.push(b'\n');
    })?;
    for sec in &secs {
        writeln!(w, "\n{}\n{}", sec.name, sec.idx.len() / sec.k)?;
        write_rows(w, sec.idx.len() / sec.k, |i, b| {
            for &v in &sec.idx[i * sec.k..(i + 1) * sec.k] {
                push_uint(b, u64::from(v) + 1);
                b.push(b' ');
            }
            push_int(b, sec.refs.as_ref().map_or(0, |r| i64::from(r[i])));
            b.push(b'\n');
        })?;
    }
    w.write_all(b"\nEnd\n")?;
    buf.flush()?;
    Ok(())
}

pub(crate) fn write_binary(
    w: &mut dyn Write,
    mesh: &Mesh,
    opts: &WriteOptions,
) -> Result<(), IoError> {
    let vrefs = refs(mesh, "vertex_ref", Domain::Vertex)?;
    let secs = sections(mesh)?;
    let nv = mesh.num_vertices();
    let dim = mesh.dim;
    // The version: 1 (float) or 2 (double); 3 when positions outgrow 32 bits; 4 when
    // counts or indices do.
    let size = |isz: usize, rsz: usize, psz: usize| -> u128 {
        let kw = |data: u128| 4 + psz as u128 + data;
        let mut t = 8 + kw(4);
        t += kw(isz as u128 + nv as u128 * (dim * rsz + isz) as u128);
        for s in &secs {
            t += kw(isz as u128 + (s.idx.len() / s.k) as u128 * ((s.k + 1) * isz) as u128);
        }
        t + kw(0)
    };
    let big_counts =
        nv >= i32::MAX as usize || secs.iter().any(|s| s.idx.len() / s.k >= i32::MAX as usize);
    let mut ver: i64 = if opts.float { 1 } else { 2 };
    if big_counts {
        ver = 4;
    } else if size(4, if ver == 1 { 4 } else { 8 }, 4) > i32::MAX as u128 {
        ver = 3;
    }
    write_binary_version(w, mesh, ver, vrefs.as_deref(), &secs)
}

fn write_binary_version(
    w: &mut dyn Write,
    mesh: &Mesh,
    ver: i64,
    vrefs: Option<&[i32]>,
    secs: &[Out],
) -> Result<(), IoError> {
    let nv = mesh.num_vertices();
    let dim = mesh.dim;
    let b = Bin {
        b: &[],
        be: false,
        ver,
    };
    let (isz, rsz, psz) = (b.isz(), b.rsz(), b.psz());
    let mut buf = std::io::BufWriter::new(w);
    let w = &mut buf;
    let mut pos: u64 = 0;
    let put_i32 = |w: &mut dyn Write, v: i32| w.write_all(&v.to_le_bytes());
    let put_int = |w: &mut dyn Write, v: i64| -> std::io::Result<()> {
        if isz == 8 {
            w.write_all(&v.to_le_bytes())
        } else {
            w.write_all(&(v as i32).to_le_bytes())
        }
    };
    let put_pos = |w: &mut dyn Write, v: u64| -> std::io::Result<()> {
        if psz == 8 {
            w.write_all(&(v as i64).to_le_bytes())
        } else {
            w.write_all(&(v as i32).to_le_bytes())
        }
    };
    put_i32(w, 1)?;
    put_i32(w, ver as i32)?;
    pos += 8;
    // Keyword header: code and the position of the next keyword (0 for End).
    let mut header = |w: &mut dyn Write, code: i64, data: u64, last: bool| -> std::io::Result<()> {
        let next = pos + 4 + psz as u64 + data;
        put_i32(w, code as i32)?;
        put_pos(w, if last { 0 } else { next })?;
        pos = next;
        Ok(())
    };
    header(w, KW_DIMENSION, 4, false)?;
    put_i32(w, dim as i32)?;
    let vdata = isz as u64 + nv as u64 * (dim * rsz + isz) as u64;
    header(w, KW_VERTICES, vdata, false)?;
    put_int(w, nv as i64)?;
    for (i, v) in mesh.vertices.chunks_exact(dim).enumerate() {
        for &x in v {
            if rsz == 4 {
                w.write_all(&(x as f32).to_le_bytes())?;
            } else {
                w.write_all(&x.to_le_bytes())?;
            }
        }
        put_int(w, i64::from(vrefs.map_or(0, |r| r[i])))?;
    }
    for s in secs {
        let n = s.idx.len() / s.k;
        header(w, s.code, isz as u64 + (n * (s.k + 1) * isz) as u64, false)?;
        put_int(w, n as i64)?;
        for (i, e) in s.idx.chunks_exact(s.k).enumerate() {
            for &v in e {
                put_int(w, i64::from(v) + 1)?;
            }
            put_int(w, i64::from(s.refs.as_ref().map_or(0, |r| r[i])))?;
        }
    }
    header(w, KW_END, 0, true)?;
    buf.flush()?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The whole-line fast path reads what the token parse reads: rows one per line
    /// and the same rows wrapped over two lines (token parse only), bitwise equal,
    /// references included.
    #[test]
    fn plain_rows_read_as_wrapped_rows() {
        let (mut plain, mut wrapped) = (String::new(), String::new());
        for s in [&mut plain, &mut wrapped] {
            s.push_str("MeshVersionFormatted 2\nDimension 3\nVertices\n30\n");
        }
        for i in 0..30u32 {
            let x = [
                f64::from(i) / 7.0,
                -1e-300 * f64::from(i),
                3.0e17 + f64::from(i),
            ];
            plain.push_str(&format!("{} {:e}\t{} {}\r\n", x[0], x[1], x[2], i % 3));
            wrapped.push_str(&format!("{} {:e}\n{} {}\n", x[0], x[1], x[2], i % 3));
        }
        for s in [&mut plain, &mut wrapped] {
            s.push_str("Tetrahedra\n20\n");
        }
        for i in 0..20u32 {
            let t = [1 + i, 2 + i, 3 + i, 11 + i];
            plain.push_str(&format!("{} {} {} {} {}\n", t[0], t[1], t[2], t[3], i % 2));
            wrapped.push_str(&format!("{} {}\n{} {} {}\n", t[0], t[1], t[2], t[3], i % 2));
        }
        for s in [&mut plain, &mut wrapped] {
            s.push_str("End\n");
        }
        let rd = |s: &str| {
            read(
                s.as_bytes(),
                &ReadOptions::default(),
                &mut ReadInfo::default(),
            )
        };
        let (a, b) = (rd(&plain).unwrap(), rd(&wrapped).unwrap());
        let bits = |m: &Mesh| m.vertices.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&a), bits(&b));
        assert_eq!(a.voxels, b.voxels);
        assert!(!a.attributes.is_empty());
        assert_eq!(a.attributes, b.attributes);
    }

    #[test]
    fn sniffing() {
        assert!(sniff(b"# c\nMeshVersionFormatted 1\n"));
        assert!(!sniff(b"Dimension 3\n"));
        let mut b = Vec::new();
        for w in [1u32, 2, 3, 16, 3] {
            b.extend_from_slice(&w.to_le_bytes());
        }
        assert!(sniff_binary(&b));
        let be: Vec<u8> = [1u32, 3, 3].iter().flat_map(|w| w.to_be_bytes()).collect();
        assert!(sniff_binary(&be));
        assert!(!sniff_binary(&[1, 0, 0, 0, 5, 0, 0, 0, 3, 0, 0, 0]));
    }

    #[test]
    fn every_binary_version_reads_back() {
        let mut m = Mesh {
            vertices: vec![0., 0., 0., 1., 0., 0., 0., 1., 0., 0., 0., 1.],
            voxels: vec![0, 1, 2, 3],
            ..Mesh::empty(3)
        };
        m.faces = boundary_faces(&m.voxels, 4);
        m.set_attribute("vertex_ref", Domain::Vertex, 1, vec![1., 2., 3., 4.])
            .unwrap();
        m.set_attribute("voxel_ref", Domain::Voxel, 1, vec![-9.])
            .unwrap();
        let vrefs = refs(&m, "vertex_ref", Domain::Vertex).unwrap();
        let secs = sections(&m).unwrap();
        for ver in 1..=4 {
            let mut out = Vec::new();
            write_binary_version(&mut out, &m, ver, vrefs.as_deref(), &secs).unwrap();
            assert!(sniff_binary(&out));
            let mut info = ReadInfo::default();
            let back = read_binary(&out, &ReadOptions::default(), &mut info).unwrap();
            assert_eq!(back, m, "version {ver}");
            assert!(info.notes.is_empty(), "{:?}", info.notes);
        }
    }
}
