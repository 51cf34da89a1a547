//! The fast path of binary PLY: fixed-size records decoded in parallel, straight into
//! the mesh's arrays.
//!
//! Most binary PLY files are one `vertex` element of scalars and one `face` element
//! whose only list is its index list, every list of the same length (3 or 4). Their
//! records then all have one size, so chunks of records can be decoded independently
//! (in parallel) into `vertices` and `faces`, with no per-value `f64` column in
//! between. Any file of another shape (or with an error to report) goes through the
//! general record loop of `ply.rs`, and the tests check that both give the same mesh,
//! report and errors.

use ply_rs_bw::ply::{Encoding, Header, PropertyType, ScalarType};
use pymesh_core::{Domain, Mesh};
use rayon::prelude::*;

use crate::ReadInfo;

/// Records per parallel chunk.
const CHUNK: usize = 1 << 14;

/// Where one scalar lies in a record, and how to decode it.
#[derive(Clone, Copy)]
struct Field {
    offset: usize,
    ty: Ty,
}

#[derive(Clone, Copy, PartialEq)]
enum Ty {
    I8,
    U8,
    I16,
    U16,
    I32,
    U32,
    F32,
    F64,
}

impl Ty {
    fn of(t: &ScalarType) -> Ty {
        match t {
            ScalarType::Char => Ty::I8,
            ScalarType::UChar => Ty::U8,
            ScalarType::Short => Ty::I16,
            ScalarType::UShort => Ty::U16,
            ScalarType::Int => Ty::I32,
            ScalarType::UInt => Ty::U32,
            ScalarType::Float => Ty::F32,
            ScalarType::Double => Ty::F64,
        }
    }

    fn size(self) -> usize {
        match self {
            Ty::I8 | Ty::U8 => 1,
            Ty::I16 | Ty::U16 => 2,
            Ty::I32 | Ty::U32 | Ty::F32 => 4,
            Ty::F64 => 8,
        }
    }

    fn is_int(self) -> bool {
        !matches!(self, Ty::F32 | Ty::F64)
    }
}

/// Decodes a scalar of type `ty` from the front of `b` (which holds enough bytes).
#[inline(always)]
fn get(b: &[u8], ty: Ty, big: bool) -> f64 {
    macro_rules! num {
        ($t:ty, $n:expr) => {{
            let raw: [u8; $n] = b[..$n].try_into().expect("record size checked");
            f64::from(if big {
                <$t>::from_be_bytes(raw)
            } else {
                <$t>::from_le_bytes(raw)
            })
        }};
    }
    match ty {
        Ty::I8 => num!(i8, 1),
        Ty::U8 => num!(u8, 1),
        Ty::I16 => num!(i16, 2),
        Ty::U16 => num!(u16, 2),
        Ty::I32 => num!(i32, 4),
        Ty::U32 => num!(u32, 4),
        Ty::F32 => num!(f32, 4),
        Ty::F64 => num!(f64, 8),
    }
}

/// Decodes an index (an integer type) exactly, widened to `i64` (every PLY integer
/// type is exact in `f64`); -1 for a float type, which the fast path never indexes by.
#[inline(always)]
fn get_index(b: &[u8], ty: Ty, big: bool) -> i64 {
    if ty.is_int() {
        get(b, ty, big) as i64
    } else {
        -1
    }
}

/// The record layout of an element of scalars: `(fields by name, record size)`.
fn scalar_layout(e: &ply_rs_bw::ply::ElementDef) -> Option<(Vec<(String, Field)>, usize)> {
    let mut at = 0;
    let mut fields = Vec::new();
    for p in e.properties.values() {
        let PropertyType::Scalar(t) = &p.data_type else {
            return None;
        };
        let ty = Ty::of(t);
        fields.push((p.name.clone(), Field { offset: at, ty }));
        at += ty.size();
    }
    Some((fields, at))
}

/// Reads the body when the file has the common shape; `None` sends it to the general
/// loop (which also reports every error the fast path would meet: a bad record is
/// detected here and the general loop then names it).
pub(crate) fn read(
    b: &[u8],
    body_start: usize,
    header: &Header,
    info: &mut ReadInfo,
    any: bool,
) -> Option<Mesh> {
    let big = match header.encoding {
        Encoding::BinaryLittleEndian => false,
        Encoding::BinaryBigEndian => true,
        Encoding::Ascii => return read_ascii(&b[body_start..], header, info, any),
    };
    let elements: Vec<_> = header.elements.values().collect();
    let (ve, fe) = match elements.as_slice() {
        [v] if v.name == "vertex" => (*v, None),
        [v, f] if v.name == "vertex" && f.name == "face" => (*v, Some(*f)),
        _ => return None,
    };
    if ve.properties.is_empty() {
        return None;
    }
    let (vfields, vsize) = scalar_layout(ve)?;
    let field = |n: &str| vfields.iter().find(|(name, _)| name == n).map(|f| f.1);
    let (x, y, z) = (field("x")?, field("y")?, field("z"));
    let nv = ve.count;
    let body = &b[body_start..];
    let vbytes = nv.checked_mul(vsize)?;
    if body.len() < vbytes {
        return None;
    }
    let dim = if z.is_some() { 3 } else { 2 };
    let coords: Vec<Field> = [Some(x), Some(y), z].into_iter().flatten().collect();

    // Vertices: decode and check every coordinate in parallel chunks.
    let mut vertices = vec![0f64; nv * dim];
    // The common layout — little-endian float x, y[, z] first — gets a loop without a
    // type dispatch per value; any other goes through `get`.
    let plain_f32 = !big
        && coords
            .iter()
            .enumerate()
            .all(|(k, f)| f.ty == Ty::F32 && f.offset == 4 * k);
    let ok = vertices
        .par_chunks_mut(CHUNK * dim)
        .zip(body[..vbytes].par_chunks(CHUNK * vsize))
        .all(|(out, recs)| {
            if plain_f32 {
                let mut finite = true;
                for (o, r) in out.chunks_exact_mut(dim).zip(recs.chunks_exact(vsize)) {
                    for (k, o) in o.iter_mut().enumerate() {
                        let raw: [u8; 4] = r[4 * k..4 * k + 4].try_into().expect("record size");
                        let v = f64::from(f32::from_le_bytes(raw));
                        finite &= v.is_finite();
                        *o = v;
                    }
                }
                return finite || any;
            }
            for (o, r) in out.chunks_exact_mut(dim).zip(recs.chunks_exact(vsize)) {
                for (o, f) in o.iter_mut().zip(&coords) {
                    let v = get(&r[f.offset..], f.ty, big);
                    if !v.is_finite() && !any {
                        return false;
                    }
                    *o = v;
                }
            }
            true
        });
    if !ok {
        return None;
    }
    let mut attrs: Vec<(String, Domain, usize, Vec<f64>)> = Vec::new();
    for (name, f) in &vfields {
        if matches!(name.as_str(), "x" | "y" | "z") {
            continue;
        }
        attrs.push((
            format!("vertex_{name}"),
            Domain::Vertex,
            1,
            column(&body[..vbytes], vsize, *f, big),
        ));
    }

    // Faces: one index list of a fixed length, other properties scalars.
    let mut faces = Vec::new();
    let mut vertex_per_face = 3;
    let mut face_counts = None;
    let mut rest = &body[vbytes..];
    if let Some(fe) = fe {
        let mut at = 0;
        let mut list = None;
        let mut ffields = Vec::new();
        for p in fe.properties.values() {
            match &p.data_type {
                PropertyType::Scalar(t) => {
                    let ty = Ty::of(t);
                    ffields.push((p.name.clone(), Field { offset: at, ty }));
                    at += ty.size();
                }
                PropertyType::List(c, t) => {
                    if list.is_some()
                        || !matches!(p.name.as_str(), "vertex_indices" | "vertex_index")
                    {
                        return None;
                    }
                    let (c, t) = (Ty::of(c), Ty::of(t));
                    if !c.is_int() || !t.is_int() {
                        return None;
                    }
                    // The list length is only known from the first record.
                    list = Some((at, c, t));
                    at += c.size();
                }
            }
        }
        let (count_at, count_ty, index_ty) = list?;
        let nf = fe.count;
        if nf == 0 {
            return None;
        }
        let first = rest.get(count_at..count_at + count_ty.size())?;
        let k = get_index(first, count_ty, big);
        if k != 3 && k != 4 {
            return None;
        }
        let k = k as usize;
        // Fields after the list move by the list's bytes.
        let list_bytes = k * index_ty.size();
        for (_, f) in &mut ffields {
            if f.offset > count_at {
                f.offset += list_bytes;
            }
        }
        let fsize = at + list_bytes;
        let fbytes = nf.checked_mul(fsize)?;
        if rest.len() < fbytes {
            return None;
        }
        let recs = &rest[..fbytes];
        let first_index = count_at + count_ty.size();
        faces = vec![0u32; nf * k];
        // The common layout — a uchar count then little-endian (u)int indices — gets a
        // loop without a type dispatch per value.
        let plain =
            !big && count_ty == Ty::U8 && matches!(index_ty, Ty::I32 | Ty::U32) && count_at == 0;
        let signed = index_ty == Ty::I32;
        let ok = faces
            .par_chunks_mut(CHUNK * k)
            .zip(recs.par_chunks(CHUNK * fsize))
            .all(|(out, recs)| {
                if plain {
                    let mut good = true;
                    for (o, r) in out.chunks_exact_mut(k).zip(recs.chunks_exact(fsize)) {
                        good &= r[0] as usize == k;
                        for (j, o) in o.iter_mut().enumerate() {
                            let raw: [u8; 4] =
                                r[1 + 4 * j..5 + 4 * j].try_into().expect("record size");
                            let u = u32::from_le_bytes(raw);
                            // A negative int is ≥ 2³¹ as u32, beyond any vertex count here.
                            good &= (u as u64) < nv as u64 && !(signed && u > i32::MAX as u32);
                            *o = u;
                        }
                    }
                    return good;
                }
                for (o, r) in out.chunks_exact_mut(k).zip(recs.chunks_exact(fsize)) {
                    if get_index(&r[count_at..], count_ty, big) != k as i64 {
                        return false;
                    }
                    for (j, o) in o.iter_mut().enumerate() {
                        let v = get_index(&r[first_index + j * index_ty.size()..], index_ty, big);
                        if v < 0 || v as u64 >= nv as u64 {
                            return false;
                        }
                        *o = v as u32;
                    }
                }
                true
            });
        if !ok {
            return None;
        }
        for (name, f) in &ffields {
            attrs.push((
                format!("face_{name}"),
                Domain::Face,
                1,
                column(recs, fsize, *f, big),
            ));
        }
        vertex_per_face = k;
        face_counts = Some((k, nf));
        rest = &rest[fbytes..];
    }
    let mut mesh = Mesh {
        vertices,
        faces,
        vertex_per_face,
        ..Mesh::empty(dim)
    };
    for (name, dom, width, vals) in attrs {
        mesh.set_attribute(&name, dom, width, vals).ok()?;
    }
    #[cfg(test)]
    HITS.with(|h| h.set(h.get() + 1));
    // The report, only once the fast path cannot fail any more.
    if let Some((k, nf)) = face_counts {
        info.num_input_faces += nf;
        info.face_arities.insert(k, nf);
    }
    if !rest.is_empty() {
        info.notes.push(format!(
            "ignored {} bytes after the last record",
            rest.len()
        ));
    }
    Some(mesh)
}

/// The ASCII form of the common shape: one record per non-blank line, vertex
/// scalars then faces whose index list has one length (3 or 4). Line-aligned chunks
/// are parsed in parallel into the final arrays; any anomaly (a bad token, a wrong
/// count, extra lines) sends the file to the general loop, which names the line.
fn read_ascii(body: &[u8], header: &Header, info: &mut ReadInfo, any: bool) -> Option<Mesh> {
    let elements: Vec<_> = header.elements.values().collect();
    let (ve, fe) = match elements.as_slice() {
        [v] if v.name == "vertex" => (*v, None),
        [v, f] if v.name == "vertex" && f.name == "face" => (*v, Some(*f)),
        _ => return None,
    };
    let vtypes: Vec<(String, Ty)> = ve
        .properties
        .values()
        .map(|p| match &p.data_type {
            PropertyType::Scalar(t) => Some((p.name.clone(), Ty::of(t))),
            PropertyType::List(..) => None,
        })
        .collect::<Option<_>>()?;
    let at = |n: &str| vtypes.iter().position(|(name, _)| name == n);
    let coords: Vec<usize> = [at("x")?, at("y")?].into_iter().chain(at("z")).collect();
    let dim = coords.len();
    // Face properties: scalars, and the index list at `list`.
    let mut ftypes: Vec<(String, Ty)> = Vec::new();
    let mut list: Option<(usize, Ty, Ty)> = None;
    if let Some(fe) = fe {
        for p in fe.properties.values() {
            match &p.data_type {
                PropertyType::Scalar(t) => ftypes.push((p.name.clone(), Ty::of(t))),
                PropertyType::List(c, t) => {
                    if list.is_some()
                        || !matches!(p.name.as_str(), "vertex_indices" | "vertex_index")
                    {
                        return None;
                    }
                    let (c, t) = (Ty::of(c), Ty::of(t));
                    if !c.is_int() || !t.is_int() {
                        return None;
                    }
                    list = Some((ftypes.len(), c, t));
                }
            }
        }
        list?;
    }
    let (nv, nf) = (ve.count, fe.map_or(0, |f| f.count));
    if fe.is_some() && nf == 0 {
        return None;
    }

    // Line-aligned chunks and their record (non-blank line) counts.
    #[cfg(not(test))]
    let size = ASCII_CHUNK;
    #[cfg(test)]
    let size = CHUNK_OVERRIDE.with(|c| c.get()).unwrap_or(ASCII_CHUNK);
    let mut ends = Vec::new();
    let mut start = 0;
    while body.len() - start > size {
        match body[start + size..].iter().position(|&c| c == b'\n') {
            Some(p) => {
                start += size + p + 1;
                ends.push(start);
            }
            None => break,
        }
    }
    ends.push(body.len());
    let mut texts = Vec::with_capacity(ends.len());
    let mut from = 0;
    for &e in &ends {
        texts.push(&body[from..e]);
        from = e;
    }
    let records: Vec<usize> = texts.par_iter().map(|t| records_in(t).count()).collect();
    if records.iter().sum::<usize>() != nv + nf {
        return None;
    }
    // The list length, from the first face record.
    let k = match list {
        None => 0,
        Some((pos, count_ty, _)) => {
            let mut seen = 0;
            let chunk = records.iter().position(|&r| {
                seen += r;
                seen > nv
            })?;
            let skip = nv - (seen - records[chunk]);
            let line = records_in(texts[chunk]).nth(skip)?;
            let tok = tokens(line).nth(pos)?;
            let k = int_token(tok, count_ty)?;
            if k != 3 && k != 4 {
                return None;
            }
            k as usize
        }
    };
    let nscalar_v = vtypes.len();
    let nattr_f = ftypes.len();
    // Per chunk: its first record, and so its share of vertices and faces.
    let mut firsts = Vec::with_capacity(records.len());
    let mut acc = 0;
    for &r in &records {
        firsts.push(acc);
        acc += r;
    }
    let share = |first: usize, n: usize| -> (usize, usize) {
        let v = nv.saturating_sub(first).min(n);
        (v, n - v)
    };
    let mut vertices = vec![0f64; nv * dim];
    let mut faces = vec![0u32; nf * k];
    let mut vattr = vec![0f64; nv * (nscalar_v - dim)];
    let mut fattr = vec![0f64; nf * nattr_f];
    let (mut vs, mut fs, mut vas, mut fas) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    {
        let (mut v, mut f, mut va, mut fa) = (
            &mut vertices[..],
            &mut faces[..],
            &mut vattr[..],
            &mut fattr[..],
        );
        for (&first, &n) in firsts.iter().zip(&records) {
            let (a, b) = share(first, n);
            let (x, r) = v.split_at_mut(a * dim);
            vs.push(x);
            v = r;
            let (x, r) = va.split_at_mut(a * (nscalar_v - dim));
            vas.push(x);
            va = r;
            let (x, r) = f.split_at_mut(b * k);
            fs.push(x);
            f = r;
            let (x, r) = fa.split_at_mut(b * nattr_f);
            fas.push(x);
            fa = r;
        }
    }
    // The commonest layout, parsed without tokenizing: vertices of float coordinates
    // only (x, y[, z] in order), faces of the index list only.
    let plain_v = nscalar_v == dim
        && coords.iter().enumerate().all(|(i, &c)| c == i)
        && vtypes.iter().all(|(_, t)| matches!(t, Ty::F32 | Ty::F64))
        && vtypes.iter().all(|(_, t)| *t == vtypes[0].1);
    let plain_f = nattr_f == 0;
    // Indices below the vertex count and within the index type.
    let limit = list.map_or(0, |(_, _, t)| {
        let top = int_token(b"4294967295", t).or(int_token(b"2147483647", t));
        let top = top.or(int_token(b"65535", t)).or(int_token(b"32767", t));
        let top = top.or(int_token(b"255", t)).unwrap_or(127);
        (nv as u64).min(top as u64 + 1)
    });
    let f32_coords = vtypes.first().is_some_and(|(_, t)| *t == Ty::F32);
    let plain_floats = |line: &[u8], v: &mut [f64], any: bool| {
        if f32_coords {
            plain_numbers::<f32>(line, v, any)
        } else {
            plain_numbers::<f64>(line, v, any)
        }
    };
    let ok = texts
        .par_iter()
        .zip(vs.into_par_iter().zip(vas))
        .zip(fs.into_par_iter().zip(fas))
        .all(|((text, (v, va)), (f, fa))| {
            let mut lines = records_in(text);
            let wv = nscalar_v - dim;
            for i in 0..v.len() / dim {
                let v = &mut v[i * dim..(i + 1) * dim];
                let va = &mut va[i * wv..(i + 1) * wv];
                let Some(line) = lines.next() else {
                    return false;
                };
                if plain_v && plain_floats(line, v, any) {
                    continue;
                }
                let mut toks = tokens(line);
                let mut extra = 0;
                for (j, (_, ty)) in vtypes.iter().enumerate() {
                    let Some(x) = toks.next().and_then(|t| num_token(t, *ty)) else {
                        return false;
                    };
                    if let Some(c) = coords.iter().position(|&c| c == j) {
                        if !x.is_finite() && !any {
                            return false;
                        }
                        v[c] = x;
                    } else {
                        va[extra] = x;
                        extra += 1;
                    }
                }
                if toks.next().is_some() {
                    return false;
                }
            }
            let Some((pos, count_ty, index_ty)) = list else {
                return lines.next().is_none();
            };
            for i in 0..f.len() / k {
                let f = &mut f[i * k..(i + 1) * k];
                let fa = &mut fa[i * nattr_f..(i + 1) * nattr_f];
                let Some(line) = lines.next() else {
                    return false;
                };
                if plain_f && plain_list(line, k, limit, f) {
                    continue;
                }
                let mut toks = tokens(line);
                for (j, (_, ty)) in ftypes.iter().enumerate() {
                    if j == pos && !face_list(&mut toks, count_ty, index_ty, k, nv, f) {
                        return false;
                    }
                    let Some(x) = toks.next().and_then(|t| num_token(t, *ty)) else {
                        return false;
                    };
                    fa[j] = x;
                }
                if pos == ftypes.len() && !face_list(&mut toks, count_ty, index_ty, k, nv, f) {
                    return false;
                }
                if toks.next().is_some() {
                    return false;
                }
            }
            lines.next().is_none()
        });
    if !ok {
        return None;
    }
    let mut mesh = Mesh {
        vertices,
        faces,
        vertex_per_face: if k == 0 { 3 } else { k },
        ..Mesh::empty(dim)
    };
    let vnames: Vec<&String> = vtypes
        .iter()
        .enumerate()
        .filter(|(j, _)| !coords.contains(j))
        .map(|(_, (n, _))| n)
        .collect();
    let w = vnames.len();
    for (j, name) in vnames.iter().enumerate() {
        let col = vattr.iter().skip(j).step_by(w).copied().collect();
        mesh.set_attribute(&format!("vertex_{name}"), Domain::Vertex, 1, col)
            .ok()?;
    }
    for (j, (name, _)) in ftypes.iter().enumerate() {
        let col = fattr.iter().skip(j).step_by(nattr_f).copied().collect();
        mesh.set_attribute(&format!("face_{name}"), Domain::Face, 1, col)
            .ok()?;
    }
    #[cfg(test)]
    HITS.with(|h| h.set(h.get() + 1));
    if list.is_some() {
        info.num_input_faces += nf;
        info.face_arities.insert(k, nf);
    }
    Some(mesh)
}

/// Bytes per chunk of the ASCII fast path.
#[cfg(not(fuzzing))]
const ASCII_CHUNK: usize = 1 << 20;
#[cfg(fuzzing)]
const ASCII_CHUNK: usize = 64;

/// The whitespace-separated tokens of a record line.
fn tokens(line: &[u8]) -> crate::text::Tokens<'_> {
    crate::text::tokens(line)
}

/// The non-blank lines of `text` (blank as the record loop's `trim_ascii`), found
/// with memchr rather than a byte-at-a-time split.
fn records_in(text: &[u8]) -> impl Iterator<Item = &[u8]> {
    let mut start = 0;
    memchr::memchr_iter(b'\n', text)
        .chain(std::iter::once(text.len()))
        .filter_map(move |end| {
            if start > text.len() {
                return None;
            }
            let line = &text[start..end];
            start = end + 1;
            let blank = match line.first() {
                Some(c) if !c.is_ascii_whitespace() => false,
                _ => line.trim_ascii().is_empty(),
            };
            (!blank).then_some(line)
        })
}

/// An integer token of type `ty`, in its range.
fn int_token(t: &[u8], ty: Ty) -> Option<i64> {
    let v = crate::text::parse_i64(t)?;
    let (lo, hi) = match ty {
        Ty::I8 => (i64::from(i8::MIN), i64::from(i8::MAX)),
        Ty::U8 => (0, i64::from(u8::MAX)),
        Ty::I16 => (i64::from(i16::MIN), i64::from(i16::MAX)),
        Ty::U16 => (0, i64::from(u16::MAX)),
        Ty::I32 => (i64::from(i32::MIN), i64::from(i32::MAX)),
        Ty::U32 => (0, i64::from(u32::MAX)),
        Ty::F32 | Ty::F64 => return None,
    };
    (lo..=hi).contains(&v).then_some(v)
}

/// A value token of type `ty` as `f64`: floats parsed at their own precision.
fn num_token(t: &[u8], ty: Ty) -> Option<f64> {
    match ty {
        Ty::F32 => crate::text::parse_f32(t).map(f64::from),
        Ty::F64 => crate::text::parse_f64(t),
        _ => int_token(t, ty).map(|v| v as f64),
    }
}

/// A record of exactly `out.len()` numbers parsed as `T` (blank-separated), into
/// `out`; `false` (and `out` unspecified) for anything else, which the tokenizing
/// parse then takes.
#[inline]
fn plain_numbers<T: fast_float2::FastFloat + Into<f64>>(
    line: &[u8],
    out: &mut [f64],
    any: bool,
) -> bool {
    let mut i = 0;
    for o in out.iter_mut() {
        while line.get(i).is_some_and(|c| matches!(c, b' ' | b'\t')) {
            i += 1;
        }
        let Ok((x, used)) = fast_float2::parse_partial::<T, _>(&line[i.min(line.len())..]) else {
            return false;
        };
        let x: f64 = x.into();
        i += used;
        if !(x.is_finite() || any) || line.get(i).is_some_and(|c| !c.is_ascii_whitespace()) {
            return false;
        }
        *o = x;
    }
    line[i.min(line.len())..]
        .iter()
        .all(u8::is_ascii_whitespace)
}

/// A face record that is only the list: `k` and `k` indices below `limit` (unsigned
/// decimals of at most 9 digits), into `out`; `false` for anything else, which the
/// tokenizing parse then takes (and checks the list's types).
#[inline]
fn plain_list(line: &[u8], k: usize, limit: u64, out: &mut [u32]) -> bool {
    let mut i = 0;
    if crate::text::blank_uint(line, &mut i) != Some(k as u64) {
        return false;
    }
    for o in out.iter_mut() {
        match crate::text::blank_uint(line, &mut i) {
            Some(v) if v < limit => *o = v as u32,
            _ => return false,
        }
    }
    line[i.min(line.len())..]
        .iter()
        .all(u8::is_ascii_whitespace)
}

/// The count and `k` indices of a face's list, into `out`.
fn face_list<'a>(
    toks: &mut impl Iterator<Item = &'a [u8]>,
    count_ty: Ty,
    index_ty: Ty,
    k: usize,
    nv: usize,
    out: &mut [u32],
) -> bool {
    if toks.next().and_then(|t| int_token(t, count_ty)) != Some(k as i64) {
        return false;
    }
    for o in out.iter_mut() {
        match toks.next().and_then(|t| int_token(t, index_ty)) {
            Some(v) if v >= 0 && (v as u64) < nv as u64 => *o = v as u32,
            _ => return false,
        }
    }
    true
}

#[cfg(test)]
thread_local! {
    /// Reads that took the fast path on this thread (the tests check it ran).
    pub(crate) static HITS: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
    /// A chunk size for the ASCII path other than [`ASCII_CHUNK`].
    pub(crate) static CHUNK_OVERRIDE: std::cell::Cell<Option<usize>> = const { std::cell::Cell::new(None) };
}

/// One scalar property of every record, as `f64`.
fn column(recs: &[u8], size: usize, f: Field, big: bool) -> Vec<f64> {
    let mut out = vec![0f64; recs.len() / size];
    out.par_chunks_mut(CHUNK)
        .zip(recs.par_chunks(CHUNK * size))
        .for_each(|(o, r)| {
            for (o, r) in o.iter_mut().zip(r.chunks_exact(size)) {
                *o = get(&r[f.offset..], f.ty, big);
            }
        });
    out
}
