//! Gmsh MSH, versions 2.2 and 4.1, ASCII and binary: read and write.
//!
//! # Reading
//!
//! `$MeshFormat` must come first: version 2.x (read as 2.2) or 4.1 (4.0 and others are
//! refused), file type 0 (ASCII) or 1 (binary). Binary files must be little-endian
//! (the int 1 after the format line; a big-endian or any other mark is an error); MSH
//! 2.2 binary needs data size 8, MSH 4.1 binary takes data size 8 or 4 as the width
//! of its `size_t` fields. Then the sections, in any order and possibly repeated:
//!
//! - `$Nodes`: node tags may be sparse and unordered; the nodes become the vertices
//!   in file order (tags are mapped to 0..n; a repeated tag is an error). Every node is
//!   kept, used or not. Coordinates must be finite. 4.1 entity blocks with parametric
//!   coordinates are read (the `u v w` values are skipped).
//! - `$Elements`: every element is checked (known type, node tags defined earlier in
//!   `$Nodes`). PyMesh's rule picks what is kept: tets if there are any, else hexes —
//!   the faces are then the voxels' boundary ([`boundary_faces`]) — else triangles,
//!   else quads. One deviation: a surface with both triangles and quads keeps both, the
//!   quads split (0,1,2),(0,2,3) after the triangles, so that no face is lost.
//!   Higher-order elements (tet10, triangle6, quad8/9, hex20/27, …) are reduced to
//!   their corner nodes (Gmsh numbers corners first); lines, points, prisms, pyramids
//!   and the element types not kept are dropped, named with their counts. Element tags
//!   (physical and elementary entities) are not kept.
//! - `$NodeData` / `$ElementData`: one attribute each, named by the first string tag,
//!   width = the component count (second integer tag: 1, 3 or 9, kept as in the file:
//!   a padded 2D vector stays 3 wide, a tensor stays 9 wide). Node data is on
//!   vertices; element data on voxels for volume meshes, on faces otherwise (a split
//!   quad's value goes to both its triangles). Data that does not cover every kept
//!   element, or whose name was already used (later time steps), is dropped with a note.
//! - `$PhysicalNames`, `$Entities` and `$ElementNodeData` (both parsed through in
//!   binary files, to skip them exactly), `$Periodic`, `$PartitionedEntities`,
//!   `$GhostElements`, `$Parametrizations`, `$InterpolationScheme` and unknown
//!   sections (skipped to their `$End…` line) are noted, not kept.
//!
//! `num_input_faces` is the number of elements of every type in the file (MANIFEST's
//! element count); `face_arities` counts the triangle (3) and quad (4) elements. The
//! mesh is always 3D (a planar file has z = 0; the caller may drop it). Counts are
//! checked against the bytes left before anything is allocated from them; every error
//! names the line (ASCII) or the byte offset (binary). The tokenizer is local (binary
//! and text interleave in one file, and a line number is only computed for an error);
//! numbers are parsed by `text.rs`.
//!
//! # Writing
//!
//! PyMesh's layout: MSH 2.2 binary by default (`2.2 1 8` and the int 1), ASCII with
//! `ascii`, MSH 4.1 (one entity holding every node and element) with
//! `msh_version = V41`. Nodes have tags 1..n, 2D meshes get z = 0. `$Elements` holds
//! one type: the voxels (4 tet, 5 hex) of a volume mesh, else the faces (2 triangle,
//! 3 quad), with tags 1..m and no element tags. Attributes follow as `$NodeData`
//! (vertex attributes) and `$ElementData` (voxel attributes of a volume mesh, face
//! attributes of a surface mesh — like PyMesh, data of the element kind not written
//! is left out), each with one string tag (the quoted name), one real tag (time 0.0)
//! and three integer tags (step 0, components, count). Widths (PyMesh's length rule):
//! 1 → scalar; dim → vector of 3 (a 2D vector padded with 0), and 3 in 3D; dim(dim+1)/2
//! → a symmetric tensor (Voigt order xx yy zz yz xz xy, 2D xx yy xy) expanded to 9
//! components — read back, it stays 9 wide; 9 → written as is (what a reader gives).
//! So width 3 is a tensor on 2D faces/voxels but a vector on 2D vertices (PyMesh has
//! no per-node tensors). Any other width is an [`IoError::Unsupported`] naming the
//! attribute (PyMesh skips those silently).
//!
//! ASCII numbers are printed shortest-round-trip (exponent notation outside
//! 1e-5..1e16, so 1e-300 is not 300 digits). `float` prints ASCII values as `f32`;
//! binary MSH always holds doubles (Gmsh wants data size 8), which then hold the
//! `f32`-rounded values. Binary blocks end with a newline, as Gmsh writes them
//! (PyMesh writes none; the reader takes both).

use std::collections::hash_map::Entry;
use std::collections::{BTreeMap, HashMap};
use std::io::Write;

use pymesh_core::volume::boundary_faces;
use pymesh_core::{Attribute, Domain, Mesh};

use crate::error::{IoError, quote};
use crate::text::{
    coord, is_space, number, parse_f64, parse_i64, push_int, push_num, push_uint, strip_bom,
    write_rows,
};
use crate::{MshVersion, ReadInfo, ReadOptions, WriteOptions};

/// Whether the file starts (after whitespace) with `$MeshFormat`.
pub(crate) fn sniff(b: &[u8]) -> bool {
    let head = &b[..b.len().min(4096)];
    let i = head
        .iter()
        .position(|&c| !is_space(c))
        .unwrap_or(head.len());
    b[i..].starts_with(b"$MeshFormat")
}

// ---------------------------------------------------------------------------------
// Element types.

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Shape {
    Point,
    Line,
    Tri,
    Quad,
    Tet,
    Hex,
    Prism,
    Pyramid,
}

impl Shape {
    fn corners(self) -> usize {
        match self {
            Shape::Point => 1,
            Shape::Line => 2,
            Shape::Tri => 3,
            Shape::Quad | Shape::Tet => 4,
            Shape::Pyramid => 5,
            Shape::Prism => 6,
            Shape::Hex => 8,
        }
    }

    /// The group that collects elements of this shape (those PyMesh may keep).
    fn group(self) -> Option<usize> {
        match self {
            Shape::Tet => Some(TET),
            Shape::Hex => Some(HEX),
            Shape::Tri => Some(TRI),
            Shape::Quad => Some(QUAD),
            _ => None,
        }
    }
}

const TET: usize = 0;
const HEX: usize = 1;
const TRI: usize = 2;
const QUAD: usize = 3;
const GROUP_NAMES: [&str; 4] = ["tetrahedron", "hexahedron", "triangle", "quad"];

/// The most nodes of an accepted element type (hexahedron125).
const MAX_NODES: usize = 125;

#[derive(Debug, Clone, Copy)]
struct ElemType {
    /// The Gmsh type number.
    code: usize,
    nodes: usize,
    shape: Shape,
    name: &'static str,
}

/// The Gmsh element types read (those of the MSH 4.1 documentation).
fn elem_type(t: i64) -> Option<ElemType> {
    use Shape::*;
    let (nodes, shape, name) = match t {
        1 => (2, Line, "line"),
        2 => (3, Tri, "triangle"),
        3 => (4, Quad, "quad"),
        4 => (4, Tet, "tetrahedron"),
        5 => (8, Hex, "hexahedron"),
        6 => (6, Prism, "prism"),
        7 => (5, Pyramid, "pyramid"),
        8 => (3, Line, "line3"),
        9 => (6, Tri, "triangle6"),
        10 => (9, Quad, "quad9"),
        11 => (10, Tet, "tetrahedron10"),
        12 => (27, Hex, "hexahedron27"),
        13 => (18, Prism, "prism18"),
        14 => (14, Pyramid, "pyramid14"),
        15 => (1, Point, "point"),
        16 => (8, Quad, "quad8"),
        17 => (20, Hex, "hexahedron20"),
        18 => (15, Prism, "prism15"),
        19 => (13, Pyramid, "pyramid13"),
        20 => (9, Tri, "triangle9"),
        21 => (10, Tri, "triangle10"),
        22 => (12, Tri, "triangle12"),
        23 => (15, Tri, "triangle15"),
        24 => (15, Tri, "triangle15i"),
        25 => (21, Tri, "triangle21"),
        26 => (4, Line, "line4"),
        27 => (5, Line, "line5"),
        28 => (6, Line, "line6"),
        29 => (20, Tet, "tetrahedron20"),
        30 => (35, Tet, "tetrahedron35"),
        31 => (56, Tet, "tetrahedron56"),
        92 => (64, Hex, "hexahedron64"),
        93 => (125, Hex, "hexahedron125"),
        _ => return None,
    };
    Some(ElemType {
        code: t as usize,
        nodes,
        shape,
        name,
    })
}

// ---------------------------------------------------------------------------------
// Tags → indices.

/// Tags in file order; stored only once they stop being consecutive.
#[derive(Debug, Default)]
struct Ids {
    first: u64,
    n: usize,
    list: Option<Vec<u64>>,
}

impl Ids {
    #[inline]
    fn push(&mut self, id: u64) {
        match &mut self.list {
            Some(l) => l.push(id),
            None => {
                if self.n == 0 {
                    self.first = id;
                } else if id != self.first.wrapping_add(self.n as u64) {
                    let mut l = Vec::with_capacity(self.n * 2 + 16);
                    l.extend((0..self.n as u64).map(|k| self.first.wrapping_add(k)));
                    l.push(id);
                    self.list = Some(l);
                }
            }
        }
        self.n += 1;
    }

    /// Adds the tags of `other` after these (a consecutive continuation stays a run).
    fn append(&mut self, other: Ids) {
        if other.n == 0 {
            return;
        }
        if self.n == 0 {
            *self = other;
            return;
        }
        if self.list.is_none()
            && other.list.is_none()
            && other.first == self.first.wrapping_add(self.n as u64)
        {
            self.n += other.n;
            return;
        }
        let l = self.list.get_or_insert_with(|| {
            (0..self.n as u64)
                .map(|k| self.first.wrapping_add(k))
                .collect()
        });
        match other.list {
            Some(o) => l.extend(o),
            None => l.extend((0..other.n as u64).map(|k| other.first.wrapping_add(k))),
        }
        self.n += other.n;
    }

    /// The tag → index map, and a tag that occurs twice (the first occurrence wins).
    fn map(&self) -> (IdMap, Option<u64>) {
        let Some(list) = &self.list else {
            return (
                IdMap::Seq {
                    first: self.first,
                    n: self.n as u64,
                },
                None,
            );
        };
        let mut dup = None;
        let max = list.iter().copied().max().unwrap_or(0);
        if max <= 4 * list.len() as u64 + 1024 {
            let mut t = vec![u32::MAX; max as usize + 1];
            for (i, &id) in list.iter().enumerate() {
                let slot = &mut t[id as usize];
                if *slot == u32::MAX {
                    *slot = i as u32;
                } else {
                    dup.get_or_insert(id);
                }
            }
            (IdMap::Dense(t), dup)
        } else {
            let mut h = HashMap::with_capacity(list.len());
            for (i, &id) in list.iter().enumerate() {
                match h.entry(id) {
                    Entry::Vacant(e) => {
                        e.insert(i as u32);
                    }
                    Entry::Occupied(_) => {
                        dup.get_or_insert(id);
                    }
                }
            }
            (IdMap::Hash(h), dup)
        }
    }
}

#[derive(Debug)]
enum IdMap {
    Seq { first: u64, n: u64 },
    Dense(Vec<u32>),
    Hash(HashMap<u64, u32>),
}

impl IdMap {
    #[inline]
    fn get(&self, id: u64) -> Option<u32> {
        match self {
            IdMap::Seq { first, n } => {
                let k = id.wrapping_sub(*first);
                (k < *n).then_some(k as u32)
            }
            IdMap::Dense(t) => t
                .get(usize::try_from(id).ok()?)
                .copied()
                .filter(|&v| v != u32::MAX),
            IdMap::Hash(h) => h.get(&id).copied(),
        }
    }
}

// ---------------------------------------------------------------------------------
// The cursor: ASCII tokens and binary slices over the same bytes.

struct Cur<'a> {
    b: &'a [u8],
    pos: usize,
    /// Errors give byte offsets (binary files) or lines (ASCII files).
    binary: bool,
    /// Accept non-finite node coordinates ([`ReadOptions::allow_non_finite`]).
    any: bool,
}

#[inline]
fn le_i32(c: &[u8], o: usize) -> i32 {
    let mut a = [0u8; 4];
    a.copy_from_slice(&c[o..o + 4]);
    i32::from_le_bytes(a)
}

#[inline]
fn le_f64(c: &[u8], o: usize) -> f64 {
    let mut a = [0u8; 8];
    a.copy_from_slice(&c[o..o + 8]);
    f64::from_le_bytes(a)
}

/// An unsigned `size_t` of `sz` (4 or 8) bytes.
#[inline]
fn le_size(c: &[u8], o: usize, sz: usize) -> u64 {
    if sz == 8 {
        let mut a = [0u8; 8];
        a.copy_from_slice(&c[o..o + 8]);
        u64::from_le_bytes(a)
    } else {
        let mut a = [0u8; 4];
        a.copy_from_slice(&c[o..o + 4]);
        u64::from(u32::from_le_bytes(a))
    }
}

impl<'a> Cur<'a> {
    fn left(&self) -> usize {
        self.b.len() - self.pos
    }

    fn line_of(&self, at: usize) -> usize {
        1 + self.b[..at.min(self.b.len())]
            .iter()
            .filter(|&&c| c == b'\n')
            .count()
    }

    fn err(&self, at: usize, msg: impl Into<String>) -> IoError {
        if self.binary {
            IoError::binary(at as u64, msg)
        } else {
            IoError::parse(self.line_of(at), msg)
        }
    }

    /// Where an "unexpected end of file" is reported: the last non-blank byte.
    fn end_pos(&self) -> usize {
        if self.binary {
            self.b.len()
        } else {
            self.b.iter().rposition(|&c| !is_space(c)).unwrap_or(0)
        }
    }

    fn skip_ws(&mut self) {
        while let Some(&c) = self.b.get(self.pos) {
            if !is_space(c) {
                break;
            }
            self.pos += 1;
        }
    }

    /// The next whitespace-delimited token and its offset.
    #[inline]
    fn tok(&mut self) -> Option<(&'a [u8], usize)> {
        self.skip_ws();
        let start = self.pos;
        while let Some(&c) = self.b.get(self.pos) {
            if is_space(c) {
                break;
            }
            self.pos += 1;
        }
        (self.pos > start).then(|| (&self.b[start..self.pos], start))
    }

    fn expect(&mut self, what: &str) -> Result<(&'a [u8], usize), IoError> {
        self.tok().ok_or_else(|| {
            self.err(
                self.end_pos(),
                format!("unexpected end of file: expected {what}"),
            )
        })
    }

    fn int(&mut self, what: &str) -> Result<(i64, usize), IoError> {
        let (t, at) = self.expect(what)?;
        parse_i64(t)
            .map(|v| (v, at))
            .ok_or_else(|| self.err(at, format!("expected {what}, found {}", quote(t))))
    }

    /// A non-negative integer (a count or a tag).
    #[inline]
    fn uint(&mut self, what: &str) -> Result<(u64, usize), IoError> {
        let (t, at) = self.expect(what)?;
        match parse_i64(t) {
            Some(v) if v >= 0 => Ok((v as u64, at)),
            _ => Err(self.err(
                at,
                format!("expected {what} (an integer >= 0), found {}", quote(t)),
            )),
        }
    }

    fn count(&mut self, what: &str) -> Result<(usize, usize), IoError> {
        let (v, at) = self.uint(what)?;
        usize::try_from(v)
            .map(|v| (v, at))
            .map_err(|_| self.err(at, format!("{what} {v} is too large")))
    }

    #[inline]
    fn coord(&mut self) -> Result<f64, IoError> {
        let (t, at) = self.expect("a node coordinate")?;
        match parse_f64(t) {
            Some(v) if v.is_finite() || self.any => Ok(v),
            _ => coord(t, self.line_of(at)),
        }
    }

    fn number(&mut self, what: &str) -> Result<f64, IoError> {
        let (t, at) = self.expect(what)?;
        match parse_f64(t) {
            Some(v) => Ok(v),
            None => number(t, self.line_of(at)),
        }
    }

    /// Errors unless `count` records of at least `min` bytes each fit in what is left.
    fn check_room(&self, count: usize, min: usize, at: usize, what: &str) -> Result<(), IoError> {
        let left = self.left();
        if count.checked_mul(min).is_none_or(|n| n > left) {
            return Err(self.err(
                at,
                format!("{what}: {count} declared, more than the {left} bytes left can hold"),
            ));
        }
        Ok(())
    }

    /// The next token must be `name` (a section end).
    fn end(&mut self, name: &str) -> Result<(), IoError> {
        match self.tok() {
            Some((t, _)) if t == name.as_bytes() => Ok(()),
            Some((t, at)) => Err(self.err(at, format!("expected {name}, found {}", quote(t)))),
            None => Err(self.err(
                self.end_pos(),
                format!("unexpected end of file: expected {name}"),
            )),
        }
    }

    /// Skips blanks up to and including the newline that ends an ASCII line before
    /// binary data (no more: binary data may start with whitespace bytes).
    fn line_end(&mut self) -> Result<(), IoError> {
        while matches!(self.b.get(self.pos), Some(b' ' | b'\t' | b'\r')) {
            self.pos += 1;
        }
        if self.b.get(self.pos) == Some(&b'\n') {
            self.pos += 1;
            Ok(())
        } else {
            Err(IoError::binary(
                self.pos as u64,
                "expected a newline before the binary data",
            ))
        }
    }

    /// `n` raw bytes.
    fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8], IoError> {
        let left = self.left();
        if n > left {
            return Err(IoError::binary(
                self.pos as u64,
                format!("truncated {what}: needs {n} bytes, {left} left"),
            ));
        }
        let s = &self.b[self.pos..self.pos + n];
        self.pos += n;
        Ok(s)
    }

    /// `count` records of `size` bytes.
    fn take_n(&mut self, count: usize, size: usize, what: &str) -> Result<&'a [u8], IoError> {
        match count.checked_mul(size) {
            Some(n) => self.take(n, what),
            None => Err(IoError::binary(
                self.pos as u64,
                format!("truncated {what}: {count} records of {size} bytes"),
            )),
        }
    }

    fn size(&mut self, sz: usize, what: &str) -> Result<(usize, usize), IoError> {
        let at = self.pos;
        let c = self.take(sz, what)?;
        let v = le_size(c, 0, sz);
        usize::try_from(v)
            .map(|v| (v, at))
            .map_err(|_| IoError::binary(at as u64, format!("{what} {v} is too large")))
    }

    /// A string tag: `"quoted"` (to the closing quote, on one line) or a bare token.
    fn string_tag(&mut self) -> Result<String, IoError> {
        self.skip_ws();
        let at = self.pos;
        if self.b.get(at) == Some(&b'"') {
            let rest = &self.b[at + 1..];
            let stop = rest
                .iter()
                .position(|&c| c == b'"' || c == b'\n')
                .unwrap_or(rest.len());
            if rest.get(stop) != Some(&b'"') {
                return Err(self.err(at, "unterminated string tag"));
            }
            self.pos = at + 1 + stop + 1;
            Ok(String::from_utf8_lossy(&rest[..stop]).into_owned())
        } else {
            let (t, _) = self.expect("a string tag")?;
            Ok(String::from_utf8_lossy(t).into_owned())
        }
    }

    /// Skips to just after the `$End<name>` that closes a section opened at `at`.
    fn skip_section(&mut self, name: &[u8], at: usize) -> Result<(), IoError> {
        let mut pat = b"$End".to_vec();
        pat.extend_from_slice(name);
        let hay = &self.b[self.pos..];
        let mut i = 0;
        while let Some(k) = hay[i..].iter().position(|&c| c == b'$') {
            let s = i + k;
            if hay[s..].starts_with(&pat) && hay.get(s + pat.len()).is_none_or(|&c| is_space(c)) {
                self.pos += s + pat.len();
                return Ok(());
            }
            i = s + 1;
        }
        Err(self.err(
            at,
            format!(
                "section ${} has no {}",
                String::from_utf8_lossy(name),
                String::from_utf8_lossy(&pat)
            ),
        ))
    }
}

// ---------------------------------------------------------------------------------
// What the reader collects.

#[derive(Debug, Default)]
struct Group {
    /// Corner nodes, `corners` per element.
    conn: Vec<u32>,
    ids: Ids,
}

#[derive(Debug, Default)]
struct Elems {
    groups: [Group; 4],
    /// Gmsh element type → count.
    counts: Vec<usize>,
    total: usize,
    /// Elements (2.2) that carried tags.
    tagged: usize,
}

impl Elems {
    #[inline]
    fn push(&mut self, et: ElemType, id: u64, corners: &[u32]) {
        self.total += 1;
        if let Some(c) = self.counts.get_mut(et.code) {
            *c += 1;
        }
        if let Some(g) = et.shape.group() {
            let grp = &mut self.groups[g];
            grp.conn.extend_from_slice(corners);
            grp.ids.push(id);
        }
    }
}

#[derive(Debug, Default)]
struct Nodes {
    verts: Vec<f64>,
    ids: Ids,
    map: Option<IdMap>,
}

impl Nodes {
    /// Rebuilds the tag map after a `$Nodes` section.
    fn finish_section(&mut self, c: &Cur, at: usize) -> Result<(), IoError> {
        if self.ids.n > u32::MAX as usize {
            return Err(c.err(at, format!("{} nodes: too many", self.ids.n)));
        }
        let (map, dup) = self.ids.map();
        if let Some(id) = dup {
            return Err(c.err(at, format!("node tag {id} is defined twice")));
        }
        self.map = Some(map);
        Ok(())
    }
}

/// A `$NodeData` or `$ElementData` section as read.
#[derive(Debug)]
struct Raw {
    node: bool,
    name: String,
    comps: usize,
    ids: Vec<u64>,
    values: Vec<f64>,
}

struct Reader<'a> {
    c: Cur<'a>,
    v41: bool,
    /// Bytes of a binary 4.1 `size_t`.
    sz: usize,
    nodes: Nodes,
    elems: Elems,
    data: Vec<Raw>,
    physical_names: usize,
    notes: Vec<String>,
    /// Sections skipped by name → times.
    skipped: BTreeMap<String, usize>,
}

fn node_error(c: &Cur, at: usize, elem: i128, node: i128, have_nodes: bool) -> IoError {
    if have_nodes {
        c.err(
            at,
            format!("element {elem} refers to node {node}, which $Nodes does not define"),
        )
    } else {
        c.err(
            at,
            format!("element {elem} refers to node {node} before any $Nodes section"),
        )
    }
}

/// A tag of a binary element record: a 32-bit int (`SIGNED`, MSH 2.2; negative
/// gives `u64::MAX`, which no node has) or an unsigned `size_t` of `W` bytes.
#[inline(always)]
fn tag_at<const W: usize, const SIGNED: bool>(r: &[u8], o: usize) -> u64 {
    if W == 8 {
        le_size(r, o, 8)
    } else if SIGNED {
        u64::try_from(le_i32(r, o)).unwrap_or(u64::MAX)
    } else {
        le_size(r, o, 4)
    }
}

/// The tag as written, for messages.
fn tag_shown<const W: usize, const SIGNED: bool>(r: &[u8], o: usize) -> i128 {
    if SIGNED && W == 4 {
        i128::from(le_i32(r, o))
    } else {
        i128::from(tag_at::<W, SIGNED>(r, o))
    }
}

/// Decodes a block of binary element records (`per` bytes each: the element tag,
/// then the node tags from byte `head`), specialised on the node map's kind.
#[allow(clippy::too_many_arguments)]
fn decode_block<const W: usize, const SIGNED: bool>(
    map: Option<&IdMap>,
    data: &[u8],
    start: usize,
    per: usize,
    head: usize,
    et: ElemType,
    elems: &mut Elems,
    c: &Cur,
) -> Result<(), IoError> {
    let args = (data, start, per, head, et, map.is_some());
    match map {
        Some(&IdMap::Seq { first, n }) => decode_with::<W, SIGNED>(
            |id| {
                let k = id.wrapping_sub(first);
                (k < n).then_some(k as u32)
            },
            args,
            elems,
            c,
        ),
        Some(m) => decode_with::<W, SIGNED>(|id| m.get(id), args, elems, c),
        None => decode_with::<W, SIGNED>(|_| None, args, elems, c),
    }
}

/// Elements per task of the parallel block decode.
#[cfg(not(fuzzing))]
const DECODE_CHUNK: usize = 1 << 14;
#[cfg(fuzzing)]
const DECODE_CHUNK: usize = 3;

#[inline(always)]
fn decode_with<const W: usize, const SIGNED: bool>(
    resolve: impl Fn(u64) -> Option<u32> + Sync,
    (data, start, per, head, et, have): (&[u8], usize, usize, usize, ElemType, bool),
    elems: &mut Elems,
    c: &Cur,
) -> Result<(), IoError> {
    use rayon::prelude::*;
    let count = data.len() / per.max(1);
    let corners = et.shape.corners();
    // Rows `k0..` of the block: corner nodes straight into the group's connectivity
    // (sized once; a runtime-length row copy per element was a libc memmove call
    // each), the other nodes (higher order) checked and dropped, tags kept as a run.
    let rows = |k0: usize, d: &[u8], mut conn: Option<&mut [u32]>| -> Result<Ids, IoError> {
        let mut ids = Ids::default();
        for (k, r) in d.chunks_exact(per).enumerate() {
            for j in 0..et.nodes {
                let o = head + W * j;
                let Some(v) = resolve(tag_at::<W, SIGNED>(r, o)) else {
                    return Err(node_error(
                        c,
                        start + (k0 + k) * per + o,
                        tag_shown::<W, SIGNED>(r, 0),
                        tag_shown::<W, SIGNED>(r, o),
                        have,
                    ));
                };
                if j < corners
                    && let Some(conn) = conn.as_deref_mut()
                {
                    conn[k * corners + j] = v;
                }
            }
            ids.push(tag_at::<W, SIGNED>(r, 0));
        }
        Ok(ids)
    };
    // Chunks in parallel; the first error in file order is reported.
    let step = DECODE_CHUNK * per;
    let runs: Vec<Result<Ids, IoError>> = match et.shape.group() {
        Some(g) => {
            let g = &mut elems.groups[g];
            let base = g.conn.len();
            g.conn.resize(base + count * corners, 0);
            data.par_chunks(step)
                .zip(g.conn[base..].par_chunks_mut((DECODE_CHUNK * corners).max(1)))
                .enumerate()
                .map(|(i, (d, conn))| rows(i * DECODE_CHUNK, d, Some(conn)))
                .collect()
        }
        None => data
            .par_chunks(step)
            .enumerate()
            .map(|(i, d)| rows(i * DECODE_CHUNK, d, None))
            .collect(),
    };
    for run in runs {
        let run = run?;
        if let Some(g) = et.shape.group() {
            elems.groups[g].ids.append(run);
        }
    }
    elems.total += count;
    if let Some(n) = elems.counts.get_mut(et.code) {
        *n += count;
    }
    Ok(())
}

impl<'a> Reader<'a> {
    fn header(&mut self) -> Result<(), IoError> {
        let c = &mut self.c;
        match c.tok() {
            Some((b"$MeshFormat", _)) => {}
            Some((t, at)) => {
                return Err(c.err(
                    at,
                    format!(
                        "not a Gmsh MSH file: expected $MeshFormat, found {}",
                        quote(t)
                    ),
                ));
            }
            None => return Err(IoError::malformed("not a Gmsh MSH file: no $MeshFormat")),
        }
        let (vt, vat) = c.expect("the MSH version")?;
        let version = parse_f64(vt).unwrap_or(f64::NAN);
        if version == 4.1 {
            self.v41 = true;
        } else if !(2.0..3.0).contains(&version) {
            return Err(c.err(
                vat,
                format!(
                    "unsupported MSH version {} (versions 2.x and 4.1 are read)",
                    quote(vt)
                ),
            ));
        }
        let (ft, fat) = c.int("the file type")?;
        if ft != 0 && ft != 1 {
            return Err(c.err(
                fat,
                format!("file type {ft}: expected 0 (ASCII) or 1 (binary)"),
            ));
        }
        let (ds, dat) = c.int("the data size")?;
        if ft == 1 {
            let ok = if self.v41 {
                ds == 4 || ds == 8
            } else {
                ds == 8
            };
            if !ok {
                return Err(c.err(
                    dat,
                    format!(
                        "binary MSH {} with data size {ds} is not supported (expected {})",
                        String::from_utf8_lossy(vt),
                        if self.v41 { "8 or 4" } else { "8" }
                    ),
                ));
            }
            self.sz = ds as usize;
            c.binary = true;
            c.line_end()?;
            let at = c.pos;
            let one = c.take(4, "endianness mark")?;
            match le_i32(one, 0) {
                1 => {}
                0x0100_0000 => {
                    return Err(IoError::binary(
                        at as u64,
                        "big-endian binary MSH files are not supported",
                    ));
                }
                v => {
                    return Err(IoError::binary(
                        at as u64,
                        format!("bad endianness mark {v} (expected the int 1)"),
                    ));
                }
            }
        }
        c.end("$EndMeshFormat")?;
        Ok(())
    }

    fn sections(&mut self) -> Result<(), IoError> {
        while let Some((name, at)) = self.c.tok() {
            match name {
                b"$Nodes" => {
                    if self.v41 {
                        self.nodes41(at)?;
                    } else {
                        self.nodes22(at)?;
                    }
                }
                b"$Elements" => {
                    if self.v41 {
                        self.elements41()?;
                    } else {
                        self.elements22()?;
                    }
                }
                b"$NodeData" => self.data(true)?,
                b"$ElementData" => self.data(false)?,
                b"$ElementNodeData" => self.element_node_data()?,
                b"$PhysicalNames" => {
                    let (n, _) = self.c.count("the number of physical names")?;
                    self.physical_names += n;
                    self.c.skip_section(b"PhysicalNames", at)?;
                }
                b"$Entities" if self.v41 => self.entities(at)?,
                _ if name.starts_with(b"$End") || !name.starts_with(b"$") => {
                    return Err(self.c.err(
                        at,
                        format!("expected a section ($Name), found {}", quote(name)),
                    ));
                }
                _ => {
                    self.c.skip_section(&name[1..], at)?;
                    *self
                        .skipped
                        .entry(String::from_utf8_lossy(name).into_owned())
                        .or_insert(0) += 1;
                }
            }
        }
        Ok(())
    }

    fn nodes22(&mut self, at: usize) -> Result<(), IoError> {
        let c = &mut self.c;
        let (n, nat) = c.count("the number of nodes")?;
        let nodes = &mut self.nodes;
        if c.binary {
            c.line_end()?;
            let start = c.pos;
            let data = c.take_n(n, 28, "$Nodes data")?;
            let any = c.any;
            let base = nodes.verts.len();
            nodes.verts.resize(base + 3 * n, 0.0);
            // Chunks in parallel; the first bad node in file order is reported.
            use rayon::prelude::*;
            let runs: Vec<Result<Ids, IoError>> = data
                .par_chunks(28 * DECODE_CHUNK)
                .zip(nodes.verts[base..].par_chunks_mut(3 * DECODE_CHUNK))
                .enumerate()
                .map(|(i, (data, verts))| {
                    let mut ids = Ids::default();
                    for (k, (r, v)) in data
                        .chunks_exact(28)
                        .zip(verts.chunks_exact_mut(3))
                        .enumerate()
                    {
                        let id = le_i32(r, 0);
                        let (x, y, z) = (le_f64(r, 4), le_f64(r, 12), le_f64(r, 20));
                        if id < 0 || !(any || x.is_finite() & y.is_finite() & z.is_finite()) {
                            let off = (start + (i * DECODE_CHUNK + k) * 28) as u64;
                            return Err(IoError::binary(
                                off,
                                if id < 0 {
                                    format!("negative node tag {id}")
                                } else {
                                    format!("node {id} has a non-finite coordinate ({x}, {y}, {z})")
                                },
                            ));
                        }
                        ids.push(id as u64);
                        v.copy_from_slice(&[x, y, z]);
                    }
                    Ok(ids)
                })
                .collect();
            for run in runs {
                nodes.ids.append(run?);
            }
        } else {
            // "1 0 0 0\n": every node needs at least 8 bytes.
            c.check_room(n, 8, nat, "$Nodes")?;
            nodes.verts.reserve(n * 3);
            for _ in 0..n {
                let (id, _) = c.uint("a node tag")?;
                let x = c.coord()?;
                let y = c.coord()?;
                let z = c.coord()?;
                nodes.ids.push(id);
                nodes.verts.extend_from_slice(&[x, y, z]);
            }
        }
        c.end("$EndNodes")?;
        nodes.finish_section(c, at)
    }

    fn nodes41(&mut self, at: usize) -> Result<(), IoError> {
        let c = &mut self.c;
        let nodes = &mut self.nodes;
        let sz = self.sz;
        let (blocks, n, hat) = if c.binary {
            c.line_end()?;
            let hat = c.pos;
            let h = c.take(4 * sz, "$Nodes header")?;
            let (b, n) = (le_size(h, 0, sz), le_size(h, sz, sz));
            let (Ok(b), Ok(n)) = (usize::try_from(b), usize::try_from(n)) else {
                return Err(IoError::binary(hat as u64, "node counts too large"));
            };
            (b, n, hat)
        } else {
            let (b, hat) = c.count("the number of node blocks")?;
            let (n, _) = c.count("the number of nodes")?;
            c.uint("the smallest node tag")?;
            c.uint("the largest node tag")?;
            (b, n, hat)
        };
        let (block_min, node_min) = if c.binary { (12 + sz, sz + 24) } else { (8, 8) };
        c.check_room(blocks, block_min, hat, "$Nodes entity blocks")?;
        c.check_room(n, node_min, hat, "$Nodes nodes")?;
        nodes.verts.reserve(n * 3);
        let mut done = 0usize;
        for _ in 0..blocks {
            if !c.binary {
                c.skip_ws();
            }
            let bat = c.pos;
            let (dim, param, count) = if c.binary {
                let h = c.take(12, "node block header")?;
                let (dim, param) = (le_i32(h, 0), le_i32(h, 8));
                let (count, _) = c.size(sz, "node block size")?;
                (i64::from(dim), i64::from(param), count)
            } else {
                let (dim, _) = c.int("the entity dimension")?;
                c.int("the entity tag")?;
                let (param, _) = c.int("the parametric flag")?;
                let (count, _) = c.count("the number of nodes in the block")?;
                (dim, param, count)
            };
            if !(0..=3).contains(&dim) {
                return Err(c.err(bat, format!("node block of entity dimension {dim}")));
            }
            if param != 0 && param != 1 {
                return Err(c.err(bat, format!("node block parametric flag {param}")));
            }
            if count > n - done {
                return Err(c.err(
                    bat,
                    format!("node blocks hold more than the {n} nodes $Nodes declares"),
                ));
            }
            let extra = if param == 1 { dim as usize } else { 0 };
            let per = 3 + extra;
            if c.binary {
                let tags = c.take_n(count, sz, "node tags")?;
                let cstart = c.pos;
                let xyz = c.take_n(count, per * 8, "node coordinates")?;
                for (k, (t, r)) in tags
                    .chunks_exact(sz)
                    .zip(xyz.chunks_exact(per * 8))
                    .enumerate()
                {
                    let id = le_size(t, 0, sz);
                    let (x, y, z) = (le_f64(r, 0), le_f64(r, 8), le_f64(r, 16));
                    if !(c.any || x.is_finite() & y.is_finite() & z.is_finite()) {
                        return Err(IoError::binary(
                            (cstart + k * per * 8) as u64,
                            format!("node {id} has a non-finite coordinate ({x}, {y}, {z})"),
                        ));
                    }
                    nodes.ids.push(id);
                    nodes.verts.extend_from_slice(&[x, y, z]);
                }
            } else {
                for _ in 0..count {
                    let (id, _) = c.uint("a node tag")?;
                    nodes.ids.push(id);
                }
                for _ in 0..count {
                    let x = c.coord()?;
                    let y = c.coord()?;
                    let z = c.coord()?;
                    nodes.verts.extend_from_slice(&[x, y, z]);
                    for _ in 0..extra {
                        c.number("a parametric coordinate")?;
                    }
                }
            }
            done += count;
        }
        if done != n {
            return Err(c.err(
                hat,
                format!("$Nodes declares {n} nodes, its blocks hold {done}"),
            ));
        }
        c.end("$EndNodes")?;
        nodes.finish_section(c, at)
    }

    fn elements22(&mut self) -> Result<(), IoError> {
        let c = &mut self.c;
        let (m, mat) = c.count("the number of elements")?;
        // An element has at least a tag, a type, a tag count and one node.
        c.check_room(m, 8, mat, "$Elements")?;
        let map = self.nodes.map.as_ref();
        let have = map.is_some();
        let elems = &mut self.elems;
        let mut buf = [0u32; MAX_NODES];
        if c.binary {
            c.line_end()?;
            let mut done = 0usize;
            while done < m {
                let hat = c.pos;
                let h = c.take(12, "element block header")?;
                let (t, count, ntags) = (le_i32(h, 0), le_i32(h, 4), le_i32(h, 8));
                let et = elem_type(i64::from(t)).ok_or_else(|| {
                    IoError::binary(hat as u64, format!("unknown element type {t}"))
                })?;
                if count < 0 || count as usize > m - done {
                    return Err(IoError::binary(
                        hat as u64,
                        format!(
                            "element block of {count} elements; {} of the {m} declared are left",
                            m - done
                        ),
                    ));
                }
                if ntags < 0 {
                    return Err(IoError::binary(hat as u64, format!("{ntags} element tags")));
                }
                let (count, ntags) = (count as usize, ntags as usize);
                let per = (1 + ntags + et.nodes) as u64 * 4;
                let per = usize::try_from(per)
                    .map_err(|_| IoError::binary(hat as u64, format!("{ntags} element tags")))?;
                let start = c.pos;
                let data = c.take_n(count, per, "element block")?;
                if ntags > 0 {
                    elems.tagged += count;
                }
                decode_block::<4, true>(map, data, start, per, 4 * (1 + ntags), et, elems, c)?;
                done += count;
            }
        } else {
            for _ in 0..m {
                let (id, _) = c.uint("an element tag")?;
                let (t, tat) = c.int("an element type")?;
                let et =
                    elem_type(t).ok_or_else(|| c.err(tat, format!("unknown element type {t}")))?;
                let (ntags, nat) = c.count("the number of element tags")?;
                c.check_room(ntags, 2, nat, "element tags")?;
                if ntags > 0 {
                    elems.tagged += 1;
                }
                for _ in 0..ntags {
                    c.int("an element tag")?;
                }
                for slot in &mut buf[..et.nodes] {
                    let (nid, at) = c.uint("an element node")?;
                    *slot = map
                        .and_then(|m| m.get(nid))
                        .ok_or_else(|| node_error(c, at, i128::from(id), i128::from(nid), have))?;
                }
                elems.push(et, id, &buf[..et.shape.corners()]);
            }
        }
        c.end("$EndElements")
    }

    fn elements41(&mut self) -> Result<(), IoError> {
        let c = &mut self.c;
        let sz = self.sz;
        let (blocks, m, hat) = if c.binary {
            c.line_end()?;
            let hat = c.pos;
            let h = c.take(4 * sz, "$Elements header")?;
            let (b, m) = (le_size(h, 0, sz), le_size(h, sz, sz));
            let (Ok(b), Ok(m)) = (usize::try_from(b), usize::try_from(m)) else {
                return Err(IoError::binary(hat as u64, "element counts too large"));
            };
            (b, m, hat)
        } else {
            let (b, hat) = c.count("the number of element blocks")?;
            let (m, _) = c.count("the number of elements")?;
            c.uint("the smallest element tag")?;
            c.uint("the largest element tag")?;
            (b, m, hat)
        };
        let (block_min, elem_min) = if c.binary { (12 + sz, 2 * sz) } else { (8, 4) };
        c.check_room(blocks, block_min, hat, "$Elements entity blocks")?;
        c.check_room(m, elem_min, hat, "$Elements elements")?;
        let map = self.nodes.map.as_ref();
        let have = map.is_some();
        let elems = &mut self.elems;
        let mut buf = [0u32; MAX_NODES];
        let mut done = 0usize;
        for _ in 0..blocks {
            if !c.binary {
                c.skip_ws();
            }
            let bat = c.pos;
            let (t, tat, count) = if c.binary {
                let h = c.take(12, "element block header")?;
                let t = le_i32(h, 8);
                let (count, _) = c.size(sz, "element block size")?;
                (i64::from(t), bat + 8, count)
            } else {
                c.int("the entity dimension")?;
                c.int("the entity tag")?;
                let (t, tat) = c.int("the element type")?;
                let (count, _) = c.count("the number of elements in the block")?;
                (t, tat, count)
            };
            let et = elem_type(t).ok_or_else(|| c.err(tat, format!("unknown element type {t}")))?;
            if count > m - done {
                return Err(c.err(
                    bat,
                    format!("element blocks hold more than the {m} elements $Elements declares"),
                ));
            }
            if c.binary {
                let per = (1 + et.nodes) * sz;
                let start = c.pos;
                let data = c.take_n(count, per, "element block")?;
                if sz == 8 {
                    decode_block::<8, false>(map, data, start, per, 8, et, elems, c)?;
                } else {
                    decode_block::<4, false>(map, data, start, per, 4, et, elems, c)?;
                }
            } else {
                for _ in 0..count {
                    let (id, _) = c.uint("an element tag")?;
                    for slot in &mut buf[..et.nodes] {
                        let (nid, at) = c.uint("an element node")?;
                        *slot = map.and_then(|m| m.get(nid)).ok_or_else(|| {
                            node_error(c, at, i128::from(id), i128::from(nid), have)
                        })?;
                    }
                    elems.push(et, id, &buf[..et.shape.corners()]);
                }
            }
            done += count;
        }
        if done != m {
            return Err(c.err(
                hat,
                format!("$Elements declares {m} elements, its blocks hold {done}"),
            ));
        }
        c.end("$EndElements")
    }

    /// `$Entities` of MSH 4.1: skipped (parsed through in binary files).
    fn entities(&mut self, at: usize) -> Result<(), IoError> {
        let c = &mut self.c;
        if !c.binary {
            c.skip_section(b"Entities", at)?;
            self.notes
                .push("skipped $Entities (geometric entities, physical groups)".into());
            return Ok(());
        }
        let sz = self.sz;
        c.line_end()?;
        let h = c.take(4 * sz, "$Entities header")?;
        let counts: Vec<u64> = (0..4).map(|k| le_size(h, k * sz, sz)).collect();
        for (dim, &n) in counts.iter().enumerate() {
            let n = usize::try_from(n).unwrap_or(usize::MAX);
            let fixed = 4 + if dim == 0 { 24 } else { 48 };
            c.check_room(n, fixed + sz, c.pos, "$Entities entities")?;
            for _ in 0..n {
                c.take(fixed, "entity")?;
                let (np, _) = c.size(sz, "entity physical tag count")?;
                c.take_n(np, 4, "entity physical tags")?;
                if dim > 0 {
                    let (nb, _) = c.size(sz, "entity bounding entity count")?;
                    c.take_n(nb, 4, "entity bounding entities")?;
                }
            }
        }
        c.end("$EndEntities")?;
        self.notes
            .push("skipped $Entities (geometric entities, physical groups)".into());
        Ok(())
    }

    /// The tags of a post-processing section: (name, components, count).
    fn data_tags(&mut self, what: &str) -> Result<(String, usize, usize), IoError> {
        let c = &mut self.c;
        let (ns, nat) = c.count("the number of string tags")?;
        c.check_room(ns, 2, nat, "string tags")?;
        let mut name = String::new();
        for k in 0..ns {
            let s = c.string_tag()?;
            if k == 0 {
                name = s;
            }
        }
        let (nr, rat) = c.count("the number of real tags")?;
        c.check_room(nr, 2, rat, "real tags")?;
        for _ in 0..nr {
            c.number("a real tag")?;
        }
        let (ni, iat) = c.count("the number of integer tags")?;
        c.check_room(ni, 2, iat, "integer tags")?;
        let mut ints = [0i64; 3];
        for k in 0..ni {
            let (v, _) = c.int("an integer tag")?;
            if let Some(s) = ints.get_mut(k) {
                *s = v;
            }
        }
        if ni < 3 {
            return Err(c.err(
                iat,
                format!("{what} needs 3 integer tags (time step, components, count), found {ni}"),
            ));
        }
        let comps = usize::try_from(ints[1]).ok().filter(|&n| n >= 1);
        let count = usize::try_from(ints[2]).ok();
        let (Some(comps), Some(count)) = (comps, count) else {
            return Err(c.err(
                iat,
                format!("{what} with {} components and {} values", ints[1], ints[2]),
            ));
        };
        Ok((name, comps, count))
    }

    fn data(&mut self, node: bool) -> Result<(), IoError> {
        let what = if node { "$NodeData" } else { "$ElementData" };
        let (mut name, comps, count) = self.data_tags(what)?;
        let c = &mut self.c;
        let at = c.pos;
        let mut ids = Vec::new();
        let mut values = Vec::new();
        if c.binary {
            c.line_end()?;
            let per = comps
                .checked_mul(8)
                .and_then(|n| n.checked_add(4))
                .ok_or_else(|| IoError::binary(at as u64, format!("{comps} components")))?;
            let data = c.take_n(count, per, "data values")?;
            ids.reserve(count);
            values.reserve(count * comps);
            for r in data.chunks_exact(per) {
                ids.push(le_i32(r, 0) as u32 as u64);
                values.extend((0..comps).map(|k| le_f64(r, 4 + 8 * k)));
            }
        } else {
            let room = comps.checked_add(1).and_then(|n| n.checked_mul(2));
            c.check_room(count, room.unwrap_or(usize::MAX), at, what)?;
            ids.reserve(count);
            values.reserve(count * comps);
            for _ in 0..count {
                let (id, _) = c.uint("a node or element tag")?;
                ids.push(id);
                for _ in 0..comps {
                    values.push(c.number("a data value")?);
                }
            }
        }
        c.end(&format!("$End{}", &what[1..]))?;
        if name.is_empty() {
            name = format!(
                "{}_data_{}",
                if node { "node" } else { "element" },
                self.data.len()
            );
        }
        self.data.push(Raw {
            node,
            name,
            comps,
            ids,
            values,
        });
        Ok(())
    }

    fn element_node_data(&mut self) -> Result<(), IoError> {
        let at = self.c.pos;
        let (name, comps, count) = self.data_tags("$ElementNodeData")?;
        let c = &mut self.c;
        if c.binary {
            c.line_end()?;
            c.check_room(count, 8, at, "$ElementNodeData")?;
            for _ in 0..count {
                let h = c.take(8, "element node data")?;
                let nn = le_i32(h, 4);
                let vals = usize::try_from(nn)
                    .ok()
                    .and_then(|n| n.checked_mul(comps))
                    .ok_or_else(|| {
                        IoError::binary(c.pos as u64, format!("{nn} nodes per element"))
                    })?;
                c.take_n(vals, 8, "element node data")?;
            }
            c.end("$EndElementNodeData")?;
        } else {
            c.skip_section(b"ElementNodeData", at)?;
        }
        self.notes.push(format!(
            "skipped $ElementNodeData '{name}' (per element corner)"
        ));
        Ok(())
    }

    fn finish(self, info: &mut ReadInfo) -> Result<Mesh, IoError> {
        let Reader {
            nodes,
            elems,
            data,
            physical_names,
            notes,
            skipped,
            v41,
            ..
        } = self;
        info.notes
            .push(format!("MSH {}", if v41 { "4.1" } else { "2.2" }));
        info.notes.extend(notes);
        for (name, n) in skipped {
            info.notes.push(if n == 1 {
                format!("skipped section {name}")
            } else {
                format!("skipped section {name} ({n} times)")
            });
        }
        info.num_input_faces = elems.total;
        let Elems {
            groups,
            counts,
            tagged,
            ..
        } = elems;
        let n = |g: usize| groups[g].ids.n;
        for (k, g) in [(3, TRI), (4, QUAD)] {
            if n(g) > 0 {
                *info.face_arities.entry(k).or_insert(0) += n(g);
            }
        }
        let keep: &[usize] = if n(TET) > 0 {
            &[TET]
        } else if n(HEX) > 0 {
            &[HEX]
        } else if n(TRI) > 0 && n(QUAD) > 0 {
            &[TRI, QUAD]
        } else if n(TRI) > 0 {
            &[TRI]
        } else if n(QUAD) > 0 {
            &[QUAD]
        } else {
            &[]
        };
        let volume = keep.first().is_some_and(|&g| g == TET || g == HEX);
        let mut reduced = Vec::new();
        for (code, &count) in counts.iter().enumerate() {
            let Some(et) = elem_type(code as i64).filter(|_| count > 0) else {
                continue;
            };
            match et.shape.group() {
                Some(g) if keep.contains(&g) => {
                    if et.nodes > et.shape.corners() {
                        reduced.push(format!("{} ({count})", et.name));
                    }
                }
                Some(_) => info.dropped.push(format!(
                    "{} elements ({count}): {}",
                    et.name,
                    if volume {
                        format!(
                            "a volume mesh keeps one element type ({}) and its boundary faces",
                            GROUP_NAMES[keep[0]]
                        )
                    } else {
                        "one element type is kept".into()
                    }
                )),
                None => info.dropped.push(format!("{} elements ({count})", et.name)),
            }
        }
        if !reduced.is_empty() {
            info.notes.push(format!(
                "higher-order elements reduced to their corner nodes: {}",
                reduced.join(", ")
            ));
        }
        if tagged > 0 {
            info.dropped.push(format!(
                "element tags (physical/elementary entities of {tagged} elements)"
            ));
        }
        if physical_names > 0 {
            info.dropped
                .push(format!("physical names ({physical_names})"));
        }

        // Element tag → (first row, rows) of the kept elements, when data needs it.
        let elem_data = data.iter().any(|r| !r.node);
        let elem_maps: Vec<(IdMap, usize, usize)> = if !elem_data {
            Vec::new()
        } else if keep == [TRI, QUAD] {
            vec![
                (groups[TRI].ids.map().0, 0, 1),
                (groups[QUAD].ids.map().0, n(TRI), 2),
            ]
        } else {
            keep.iter()
                .map(|&g| (groups[g].ids.map().0, 0, 1))
                .collect()
        };

        let mut mesh = Mesh {
            vertices: nodes.verts,
            ..Mesh::empty(3)
        };
        let [tet, hex, tri, quad] = groups;
        if volume {
            let (conn, k) = if keep[0] == TET {
                (tet.conn, 4)
            } else {
                (hex.conn, 8)
            };
            mesh.faces = boundary_faces(&conn, k);
            mesh.voxels = conn;
            mesh.vertex_per_voxel = k;
            mesh.vertex_per_face = if k == 4 { 3 } else { 4 };
        } else if keep == [TRI, QUAD] {
            let mut faces = tri.conn;
            faces.reserve(quad.conn.len() * 3 / 2);
            for q in quad.conn.chunks_exact(4) {
                faces.extend_from_slice(&[q[0], q[1], q[2], q[0], q[2], q[3]]);
            }
            mesh.faces = faces;
            info.triangulated = true;
            info.num_triangles_made = tri.ids.n + 2 * quad.ids.n;
            info.notes.push(format!(
                "{} quads split into triangles to go with the {} triangles (PyMesh would keep only the triangles)",
                quad.ids.n, tri.ids.n
            ));
        } else if keep == [TRI] {
            mesh.faces = tri.conn;
        } else if keep == [QUAD] {
            mesh.faces = quad.conn;
            mesh.vertex_per_face = 4;
        }

        let edomain = if volume { Domain::Voxel } else { Domain::Face };
        for raw in data {
            let (domain, noun) = if raw.node {
                (Domain::Vertex, "$NodeData")
            } else {
                (edomain, "$ElementData")
            };
            if mesh.attributes.contains_key(&raw.name) {
                info.dropped.push(format!(
                    "{noun} '{}': the name is already used (another time step?)",
                    raw.name
                ));
                continue;
            }
            let rows = mesh.count(domain);
            let filled = if raw.node {
                let map = nodes.map.as_ref();
                fill(raw, rows, |id| {
                    map.and_then(|m| m.get(id)).map(|i| (i as usize, 1))
                })
            } else {
                fill(raw, rows, |id| {
                    elem_maps
                        .iter()
                        .find_map(|(m, off, per)| m.get(id).map(|i| (off + i as usize * per, *per)))
                })
            };
            match filled {
                Ok((name, comps, values, stray)) => {
                    if stray > 0 {
                        info.dropped.push(format!(
                            "{noun} '{name}': {stray} values for {} not kept",
                            if domain == Domain::Vertex {
                                "unknown nodes"
                            } else {
                                "elements"
                            }
                        ));
                    }
                    mesh.set_attribute(&name, domain, comps, values)?;
                }
                Err((name, covered)) => info.dropped.push(format!(
                    "{noun} '{name}': values for {covered} of the {rows} {}s",
                    domain.name()
                )),
            }
        }
        Ok(mesh)
    }
}

/// A filled attribute (name, width, values, tags that matched no row), or
/// (name, rows covered) when some row got no value.
type Filled = Result<(String, usize, Vec<f64>, usize), (String, usize)>;

/// The rows of an attribute from the `(tag, values)` pairs of a data section;
/// `lookup` gives the rows of a tag (two for a split quad).
fn fill(raw: Raw, rows: usize, lookup: impl Fn(u64) -> Option<(usize, usize)>) -> Filled {
    let Raw {
        name,
        comps: w,
        ids,
        values,
        ..
    } = raw;
    // The usual case: one value per row, in row order.
    if ids.len() == rows
        && ids
            .iter()
            .enumerate()
            .all(|(k, &id)| lookup(id) == Some((k, 1)))
    {
        return Ok((name, w, values, 0));
    }
    if rows > 2 * ids.len() {
        // Cannot cover every row (and `rows × w` might not be a sane allocation).
        let covered = ids.iter().filter(|&&id| lookup(id).is_some()).count();
        return Err((name, covered.min(rows)));
    }
    let mut vals = vec![0.0; rows * w];
    let mut seen = vec![false; rows];
    let (mut covered, mut stray) = (0usize, 0usize);
    for (&id, src) in ids.iter().zip(values.chunks_exact(w)) {
        match lookup(id) {
            Some((r, per)) => {
                for j in r..r + per {
                    vals[j * w..(j + 1) * w].copy_from_slice(src);
                    if !seen[j] {
                        seen[j] = true;
                        covered += 1;
                    }
                }
            }
            None => stray += 1,
        }
    }
    if covered < rows {
        return Err((name, covered));
    }
    Ok((name, w, vals, stray))
}

pub(crate) fn read(bytes: &[u8], opts: &ReadOptions, info: &mut ReadInfo) -> Result<Mesh, IoError> {
    let b = strip_bom(bytes);
    let mut r = Reader {
        c: Cur {
            b,
            pos: 0,
            binary: false,
            any: opts.allow_non_finite,
        },
        v41: false,
        sz: 8,
        nodes: Nodes::default(),
        elems: Elems {
            counts: vec![0; 94],
            ..Elems::default()
        },
        data: Vec::new(),
        physical_names: 0,
        notes: Vec::new(),
        skipped: BTreeMap::new(),
    };
    r.header()?;
    info.encoding = if r.c.binary { "binary" } else { "ascii" };
    r.sections()?;
    r.finish(info)
}

// ---------------------------------------------------------------------------------
// Writing.

/// How an attribute's rows become MSH components.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Conv {
    /// Written as is (scalars, 3-vectors, 9-tensors).
    Same,
    /// A 2D vector padded with z = 0.
    Pad3,
    /// A 2D symmetric tensor (xx, yy, xy) → 9 components.
    Sym2,
    /// A 3D symmetric tensor (xx, yy, zz, yz, xz, xy) → 9 components.
    Sym3,
}

struct Plan<'m> {
    name: &'m str,
    node: bool,
    conv: Conv,
    comps: usize,
    attr: &'m Attribute,
}

/// How an attribute of width `w` is stored as MSH components, if it can be.
fn conversion(dim: usize, node: bool, w: usize) -> Option<Conv> {
    Some(match w {
        1 | 9 => Conv::Same,
        3 if dim == 3 || node => Conv::Same,
        2 if dim == 2 => Conv::Pad3,
        3 => Conv::Sym2,
        6 if dim == 3 => Conv::Sym3,
        _ => return None,
    })
}

/// Whether the writer stores attribute `attr` of `mesh` (the same rules as `plan`).
pub(crate) fn keeps(mesh: &Mesh, name: &str, attr: &Attribute) -> bool {
    let volume = !mesh.voxels.is_empty();
    let node = match attr.domain {
        Domain::Vertex => true,
        Domain::Voxel if volume => false,
        Domain::Face if !volume => false,
        _ => return false,
    };
    conversion(mesh.dim, node, attr.width).is_some()
        && !name.is_empty()
        && !name.chars().any(|ch| ch == '"' || ch.is_control())
}

fn plan<'m>(mesh: &'m Mesh, volume: bool) -> Result<Vec<Plan<'m>>, IoError> {
    let dim = mesh.dim;
    let mut out = Vec::new();
    for (name, attr) in &mesh.attributes {
        let node = match attr.domain {
            Domain::Vertex => true,
            // Like PyMesh, only data of the elements written ($Elements holds the
            // voxels of a volume mesh, the faces of a surface) is written: face
            // attributes of a volume mesh and voxel attributes without voxels are left out.
            Domain::Voxel if volume => false,
            Domain::Face if !volume => false,
            _ => continue,
        };
        let w = attr.width;
        let conv = match conversion(dim, node, w) {
            Some(c) => c,
            None => {
                return Err(IoError::unsupported(format!(
                    "attribute '{name}' ({} attribute of width {w}) cannot be written to MSH: \
                     widths are 1, {dim} (vector), {} (symmetric tensor) or 9",
                    attr.domain.name(),
                    dim * (dim + 1) / 2
                )));
            }
        };
        if name.is_empty() || name.chars().any(|ch| ch == '"' || ch.is_control()) {
            return Err(IoError::unsupported(format!(
                "attribute name {} cannot be an MSH view name (empty, or holds a quote or a control character)",
                quote(name.as_bytes())
            )));
        }
        let comps = if conv == Conv::Same {
            w.max(1)
        } else if conv == Conv::Pad3 {
            3
        } else {
            9
        };
        out.push(Plan {
            name,
            node,
            conv,
            comps,
            attr,
        });
    }
    Ok(out)
}

/// One row of an attribute as MSH components.
fn convert(conv: Conv, row: &[f64], out: &mut [f64; 9]) -> usize {
    match conv {
        Conv::Same => {
            let n = row.len().min(9);
            out[..n].copy_from_slice(&row[..n]);
            n
        }
        Conv::Pad3 => {
            *out = [row[0], row[1], 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
            3
        }
        Conv::Sym2 => {
            let (xx, yy, xy) = (row[0], row[1], row[2]);
            *out = [xx, xy, 0.0, xy, yy, 0.0, 0.0, 0.0, 0.0];
            9
        }
        Conv::Sym3 => {
            let (xx, yy, zz, yz, xz, xy) = (row[0], row[1], row[2], row[3], row[4], row[5]);
            *out = [xx, xy, xz, xy, yy, yz, xz, yz, zz];
            9
        }
    }
}

/// A value as binary MSH stores it: doubles, rounded through `f32` with `--float`.
#[inline]
fn bin_f64(x: f64, float: bool) -> f64 {
    if float { f64::from(x as f32) } else { x }
}

/// A buffered writer for text and little-endian binary.
struct Out<'w> {
    w: &'w mut dyn Write,
    buf: Vec<u8>,
    float: bool,
}

impl Out<'_> {
    fn text(&mut self, s: &str) {
        self.buf.extend_from_slice(s.as_bytes());
    }

    /// A number in ASCII: shortest round trip, exponent outside 1e-5..1e16.
    fn num(&mut self, x: f64) {
        push_num(&mut self.buf, x, self.float);
    }

    /// `n` rows formatted by `row` (in parallel, written in order).
    fn rows(&mut self, n: usize, row: impl Fn(usize, &mut Vec<u8>) + Sync) -> Result<(), IoError> {
        self.w.write_all(&self.buf)?;
        self.buf.clear();
        write_rows(self.w, n, row)?;
        Ok(())
    }

    fn i32(&mut self, v: i32) {
        self.buf.extend_from_slice(&v.to_le_bytes());
    }

    fn u64(&mut self, v: u64) {
        self.buf.extend_from_slice(&v.to_le_bytes());
    }

    fn finish(self) -> Result<(), IoError> {
        self.w.write_all(&self.buf)?;
        Ok(())
    }
}

pub(crate) fn write(w: &mut dyn Write, mesh: &Mesh, opts: &WriteOptions) -> Result<(), IoError> {
    let v41 = opts.msh_version == MshVersion::V41;
    let binary = !opts.ascii;
    let volume = !mesh.voxels.is_empty();
    let (etype, k, conn) = if volume {
        let t = if mesh.vertex_per_voxel == 4 { 4 } else { 5 };
        (t, mesh.vertex_per_voxel, &mesh.voxels)
    } else {
        let t = if mesh.vertex_per_face == 3 { 2 } else { 3 };
        (t, mesh.vertex_per_face, &mesh.faces)
    };
    let nv = mesh.num_vertices();
    let ne = conn.len() / k.max(1);
    let plans = plan(mesh, volume)?;
    // Binary MSH 2.2 tags, and the tags of every binary data section, are ints.
    let int_tags = binary && (!v41 || !plans.is_empty());
    if int_tags && (nv > i32::MAX as usize || ne > i32::MAX as usize) {
        return Err(IoError::unsupported(format!(
            "{nv} nodes and {ne} elements: binary MSH tags are 32-bit ints (write ASCII)"
        )));
    }
    let dim = mesh.dim;
    let float = opts.float;
    let mut o = Out {
        w,
        buf: Vec::with_capacity(1 << 17),
        float: opts.float,
    };
    o.text(match (v41, binary) {
        (false, false) => "$MeshFormat\n2.2 0 8\n",
        (false, true) => "$MeshFormat\n2.2 1 8\n",
        (true, false) => "$MeshFormat\n4.1 0 8\n",
        (true, true) => "$MeshFormat\n4.1 1 8\n",
    });
    if binary {
        o.i32(1);
        o.text("\n");
    }
    o.text("$EndMeshFormat\n");

    let xyz = |i: usize| -> [f64; 3] {
        let v = &mesh.vertices[i * dim..(i + 1) * dim];
        [v[0], v[1], if dim == 3 { v[2] } else { 0.0 }]
    };
    let edim: i32 = if volume { 3 } else { 2 };
    if v41 {
        // One entity (a surface, or a volume) holding every node and element.
        let (lo, hi) = mesh.bbox().unwrap_or((vec![0.0; dim], vec![0.0; dim]));
        let pad = |v: &[f64], k: usize| v.get(k).copied().unwrap_or(0.0);
        let bb = [
            pad(&lo, 0),
            pad(&lo, 1),
            pad(&lo, 2),
            pad(&hi, 0),
            pad(&hi, 1),
            pad(&hi, 2),
        ];
        o.text("$Entities\n");
        let counts: [u64; 4] = if volume { [0, 0, 0, 1] } else { [0, 0, 1, 0] };
        if binary {
            counts.iter().for_each(|&n| o.u64(n));
            o.i32(1);
            bb.iter()
                .for_each(|&x| o.buf.extend_from_slice(&x.to_le_bytes()));
            o.u64(0);
            o.u64(0);
            o.text("\n");
        } else {
            o.text(if volume { "0 0 0 1\n1" } else { "0 0 1 0\n1" });
            for x in bb {
                o.text(" ");
                o.num(x);
            }
            o.text(" 0 0\n");
        }
        o.text("$EndEntities\n");

        o.text("$Nodes\n");
        let blocks = u64::from(nv > 0);
        let (lo_tag, hi_tag) = if nv > 0 { (1, nv as u64) } else { (0, 0) };
        if binary {
            for x in [blocks, nv as u64, lo_tag, hi_tag] {
                o.u64(x);
            }
            if nv > 0 {
                o.i32(edim);
                o.i32(1);
                o.i32(0);
                o.u64(nv as u64);
                o.rows(nv, |i, b| {
                    b.extend_from_slice(&(i as u64 + 1).to_le_bytes())
                })?;
                o.rows(nv, |i, b| {
                    for x in xyz(i) {
                        b.extend_from_slice(&bin_f64(x, float).to_le_bytes());
                    }
                })?;
            }
            o.text("\n");
        } else {
            let _ = writeln!(o.buf, "{blocks} {nv} {lo_tag} {hi_tag}");
            if nv > 0 {
                let _ = writeln!(o.buf, "{edim} 1 0 {nv}");
                o.rows(nv, |i, b| {
                    push_uint(b, i as u64 + 1);
                    b.push(b'\n');
                })?;
                o.rows(nv, |i, b| {
                    let [x, y, z] = xyz(i);
                    push_num(b, x, float);
                    b.push(b' ');
                    push_num(b, y, float);
                    b.push(b' ');
                    push_num(b, z, float);
                    b.push(b'\n');
                })?;
            }
        }
        o.text("$EndNodes\n$Elements\n");
        let blocks = u64::from(ne > 0);
        let (lo_tag, hi_tag) = if ne > 0 { (1, ne as u64) } else { (0, 0) };
        if binary {
            for x in [blocks, ne as u64, lo_tag, hi_tag] {
                o.u64(x);
            }
            if ne > 0 {
                o.i32(edim);
                o.i32(1);
                o.i32(etype);
                o.u64(ne as u64);
                o.rows(ne, |i, b| {
                    b.extend_from_slice(&(i as u64 + 1).to_le_bytes());
                    for &v in &conn[i * k..(i + 1) * k] {
                        b.extend_from_slice(&(u64::from(v) + 1).to_le_bytes());
                    }
                })?;
            }
            o.text("\n");
        } else {
            let _ = writeln!(o.buf, "{blocks} {ne} {lo_tag} {hi_tag}");
            if ne > 0 {
                let _ = writeln!(o.buf, "{edim} 1 {etype} {ne}");
                o.rows(ne, |i, b| {
                    push_uint(b, i as u64 + 1);
                    for &v in &conn[i * k..(i + 1) * k] {
                        b.push(b' ');
                        push_uint(b, u64::from(v) + 1);
                    }
                    b.push(b'\n');
                })?;
            }
        }
        o.text("$EndElements\n");
    } else {
        let _ = write!(o.buf, "$Nodes\n{nv}\n");
        o.rows(nv, |i, b| {
            let p = xyz(i);
            if binary {
                b.extend_from_slice(&(i as i32 + 1).to_le_bytes());
                for c in p {
                    b.extend_from_slice(&bin_f64(c, float).to_le_bytes());
                }
            } else {
                push_uint(b, i as u64 + 1);
                for c in p {
                    b.push(b' ');
                    push_num(b, c, float);
                }
                b.push(b'\n');
            }
        })?;
        if binary {
            o.text("\n");
        }
        let _ = write!(o.buf, "$EndNodes\n$Elements\n{ne}\n");
        if binary && ne > 0 {
            o.i32(etype);
            o.i32(ne as i32);
            o.i32(0);
        }
        o.rows(ne, |i, b| {
            let e = &conn[i * k..(i + 1) * k];
            if binary {
                b.extend_from_slice(&(i as i32 + 1).to_le_bytes());
                for &v in e {
                    b.extend_from_slice(&(v as i32 + 1).to_le_bytes());
                }
            } else {
                push_uint(b, i as u64 + 1);
                b.push(b' ');
                push_int(b, i64::from(etype));
                b.extend_from_slice(b" 0");
                for &v in e {
                    b.push(b' ');
                    push_uint(b, u64::from(v) + 1);
                }
                b.push(b'\n');
            }
        })?;
        if binary && ne > 0 {
            o.text("\n");
        }
        o.text("$EndElements\n");
    }

    for p in &plans {
        let section = if p.node { "NodeData" } else { "ElementData" };
        let rows = p.attr.rows();
        let _ = write!(
            o.buf,
            "${section}\n1\n\"{}\"\n1\n0.0\n3\n0\n{}\n{rows}\n",
            p.name, p.comps
        );
        let width = p.attr.width.max(1);
        o.rows(rows, |i, b| {
            let mut row_out = [0.0f64; 9];
            let n = convert(
                p.conv,
                &p.attr.values[i * width..(i + 1) * width],
                &mut row_out,
            );
            if binary {
                b.extend_from_slice(&(i as i32 + 1).to_le_bytes());
                for &x in &row_out[..n] {
                    b.extend_from_slice(&bin_f64(x, float).to_le_bytes());
                }
            } else {
                push_uint(b, i as u64 + 1);
                for &x in &row_out[..n] {
                    b.push(b' ');
                    push_num(b, x, float);
                }
                b.push(b'\n');
            }
        })?;
        if binary {
            o.text("\n");
        }
        let _ = writeln!(o.buf, "$End{section}");
    }
    o.finish()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Format, read_mesh};

    /// The tags of a block decoded in parallel chunks, appended, are the tags pushed
    /// one by one: runs, breaks inside a chunk and at a chunk's start.
    #[test]
    fn appended_id_runs_are_pushed_ids() {
        let seqs: [Vec<u64>; 5] = [
            (1..=10).collect(),
            (1..=5).chain(7..=10).collect(),
            (5..=9).chain(1..=4).collect(),
            vec![3, 3, 3, 4],
            (0..6).map(|i| 100 - i).collect(),
        ];
        for seq in &seqs {
            let mut want = Ids::default();
            for &id in seq {
                want.push(id);
            }
            for cut in [0, 1, 3, 5, seq.len()].map(|c| c.min(seq.len())) {
                for cut2 in [cut, (cut + 2).min(seq.len())] {
                    let mut got = Ids::default();
                    for part in [&seq[..cut], &seq[cut..cut2], &seq[cut2..]] {
                        let mut run = Ids::default();
                        for &id in part {
                            run.push(id);
                        }
                        got.append(run);
                    }
                    let tags = |i: &Ids| -> Vec<u64> {
                        match &i.list {
                            Some(l) => l.clone(),
                            None => (0..i.n as u64).map(|k| i.first + k).collect(),
                        }
                    };
                    assert_eq!(got.n, want.n, "{seq:?} cut {cut} {cut2}");
                    assert_eq!(tags(&got), tags(&want), "{seq:?} cut {cut} {cut2}");
                    assert_eq!(got.list.is_none(), want.list.is_none(), "{seq:?}");
                }
            }
        }
    }

    fn rd(b: &[u8]) -> Result<(Mesh, ReadInfo), IoError> {
        read_mesh(b, Format::Msh, &ReadOptions::default())
    }

    const TET22: &str = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n10 0 0 0\n20 1 0 0\n30 0 1 0\n40 0 0 1\n$EndNodes\n$Elements\n3\n1 15 2 0 1 10\n2 4 2 7 1 10 20 30 40\n3 2 0 10 30 20\n$EndElements\n";

    #[test]
    fn sniffs() {
        assert!(sniff(b"$MeshFormat\n2.2 0 8\n"));
        assert!(sniff(b" \n$MeshFormat\n"));
        assert!(!sniff(b"$MeshFormal\n"));
        assert_eq!(Format::sniff(b"$MeshFormat\n4.1 0 8\n"), Some(Format::Msh));
    }

    #[test]
    fn sparse_tags_and_priority() {
        let (m, info) = rd(TET22.as_bytes()).unwrap();
        assert_eq!(m.num_vertices(), 4);
        assert_eq!(m.voxels, vec![0, 1, 2, 3]);
        assert_eq!(m.num_faces(), 4);
        assert_eq!(info.num_input_faces, 3);
        assert_eq!(info.encoding, "ascii");
        assert!(
            info.dropped
                .iter()
                .any(|d| d.starts_with("point elements (1)"))
        );
        assert!(
            info.dropped
                .iter()
                .any(|d| d.starts_with("triangle elements (1)"))
        );
        assert!(info.dropped.iter().any(|d| d.starts_with("element tags")));
    }

    #[test]
    fn ids_map() {
        let mut ids = Ids::default();
        for id in [5, 6, 7] {
            ids.push(id);
        }
        assert!(ids.list.is_none());
        assert_eq!(ids.map().0.get(7), Some(2));
        assert_eq!(ids.map().0.get(8), None);
        assert_eq!(ids.map().0.get(4), None);
        ids.push(100);
        ids.push(6);
        let (m, dup) = ids.map();
        assert_eq!((m.get(100), m.get(6), dup), (Some(3), Some(1), Some(6)));
        let mut ids = Ids::default();
        for id in [u64::MAX - 1, 3, 1 << 40] {
            ids.push(id);
        }
        let (m, dup) = ids.map();
        assert!(matches!(m, IdMap::Hash(_)));
        assert_eq!(
            (m.get(1 << 40), m.get(3), m.get(4), dup),
            (Some(2), Some(1), None, None)
        );
    }

    #[test]
    fn errors_have_lines_and_offsets() {
        let bad = [
            ("$MeshFormat\n3.0 0 8\n$EndMeshFormat\n", 2),
            ("$MeshFormat\n5 0 8\n$EndMeshFormat\n", 2),
            (
                "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n1\n1 nan 0 0\n$EndNodes\n",
                6,
            ),
            (
                "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n1\n1 0 0 inf\n$EndNodes\n",
                6,
            ),
            (
                "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n99999999\n1 0 0 0\n",
                5,
            ),
            (
                "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n2\n1 0 0 0\n1 0 0 1\n$EndNodes\n",
                4,
            ),
            (
                "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n1\n1 0 0 0\n$EndNodes\n$Elements\n1\n1 2 0 1 1 2\n$EndElements\n",
                10,
            ),
            (
                "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Elements\n1\n1 15 0 1\n$EndElements\n",
                6,
            ),
            ("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Foo\nbar\n", 4),
            ("$MeshFormat\n2.2 0 8\n$EndMeshFormat\njunk\n", 4),
            (
                "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$NodeData\n1\n\"x\n",
                6,
            ),
            (
                "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$NodeData\n1\n\"x\"\n0\n2\n0 1\n$EndNodeData\n",
                8,
            ),
            (
                "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 1 1 1\n2 1 5 1\n1\n0 0 0\n$EndNodes\n",
                6,
            ),
            (
                "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 2 1 2\n2 1 0 1\n1\n0 0 0\n$EndNodes\n",
                5,
            ),
        ];
        for (s, line) in bad {
            let e = rd(s.as_bytes()).unwrap_err();
            assert_eq!(e.line(), Some(line), "{s:?}: {e}");
            assert!(!e.to_string().contains('\n'));
        }
        let e = rd(b"$MeshFormat\n4.0 0 8\n$EndMeshFormat\n").unwrap_err();
        assert!(e.to_string().contains("unsupported MSH version"), "{e}");
        // Binary: big-endian mark, bad mark, data size 4 in 2.2, truncated nodes.
        let mut b = b"$MeshFormat\n2.2 1 8\n".to_vec();
        b.extend_from_slice(&1i32.to_be_bytes());
        b.extend_from_slice(b"\n$EndMeshFormat\n");
        let e = rd(&b).unwrap_err();
        assert_eq!(e.offset(), Some(20), "{e}");
        assert!(e.to_string().contains("big-endian"));
        b[20] = 7;
        assert!(rd(&b).unwrap_err().to_string().contains("endianness"));
        assert!(rd(b"$MeshFormat\n2.2 1 4\n\x01\x00\x00\x00\n$EndMeshFormat\n").is_err());
        let mut b = b"$MeshFormat\n2.2 1 8\n\x01\x00\x00\x00\n$EndMeshFormat\n$Nodes\n3\n".to_vec();
        b.extend_from_slice(&[0u8; 40]);
        let e = rd(&b).unwrap_err();
        assert!(
            e.offset().is_some() && e.to_string().contains("truncated"),
            "{e}"
        );
    }

    #[test]
    fn data_sections_and_mixed_surfaces() {
        let s = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n5\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n5 2 0 0\n$EndNodes\n\
$Elements\n3\n1 1 0 1 2\n2 3 0 1 2 3 4\n3 2 0 2 5 3\n$EndElements\n\
$NodeData\n1\n\"a b\"\n1\n0.0\n3\n0\n1\n5\n1 1\n2 2\n3 3\n4 4\n5 5\n$EndNodeData\n\
$ElementData\n1\n\"e\"\n1\n0.0\n3\n0\n3\n3\n1 9 9 9\n2 1 2 3\n3 4 5 6\n$EndElementData\n\
$ElementData\n1\n\"partial\"\n1\n0.0\n3\n0\n1\n1\n2 1\n$EndElementData\n\
$Comments\nhello $EndNodes\n$EndComments\n";
        let (m, info) = rd(s.as_bytes()).unwrap();
        assert_eq!((m.vertex_per_face, m.num_faces()), (3, 3));
        assert_eq!(m.faces, vec![1, 4, 2, 0, 1, 2, 0, 2, 3]);
        assert!(info.triangulated);
        assert_eq!(m.attribute("a b").unwrap().values, vec![1., 2., 3., 4., 5.]);
        let e = m.attribute("e").unwrap();
        assert_eq!((e.domain, e.width), (Domain::Face, 3));
        assert_eq!(e.values, vec![4., 5., 6., 1., 2., 3., 1., 2., 3.]);
        assert!(m.attribute("partial").is_none());
        assert!(
            info.dropped.iter().any(|d| d.contains("'partial'")),
            "{:?}",
            info.dropped
        );
        assert!(
            info.dropped.iter().any(|d| d.contains("'e': 1 values")),
            "{:?}",
            info.dropped
        );
        assert!(info.notes.iter().any(|d| d.contains("$Comments")));
        assert_eq!(info.num_input_faces, 3);
    }

    #[test]
    fn v41_parametric_and_second_order() {
        let s = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n2 7 1 7\n2 1 1 3\n1\n2\n3\n0 0 0 0.1 0.2\n1 0 0 0.3 0.4\n0 1 0 0.5 0.6\n2 1 0 4\n4\n5\n6\n7\n0.5 0 0\n0.5 0.5 0\n0 0.5 0\n9 9 9\n$EndNodes\n\
$Elements\n1 1 1 1\n2 1 9 1\n1 1 2 3 4 5 6\n$EndElements\n";
        let (m, info) = rd(s.as_bytes()).unwrap();
        assert_eq!(m.num_vertices(), 7);
        assert_eq!(m.faces, vec![0, 1, 2]);
        assert_eq!(&m.vertices[18..], &[9., 9., 9.]);
        assert!(
            info.notes.iter().any(|n| n.contains("triangle6 (1)")),
            "{:?}",
            info.notes
        );
    }

    #[test]
    fn writer_rejects_bad_attributes() {
        let mut m = Mesh::from_faces(
            3,
            vec![0., 0., 0., 1., 0., 0., 0., 1., 0.],
            vec![0, 1, 2],
            3,
        )
        .unwrap();
        m.set_attribute("w5", Domain::Vertex, 5, vec![0.0; 15])
            .unwrap();
        let mut out = Vec::new();
        let e = write(&mut out, &m, &WriteOptions::default()).unwrap_err();
        assert!(e.to_string().contains("'w5'"), "{e}");
        m.attributes.clear();
        m.set_attribute("a\"b", Domain::Face, 1, vec![0.0]).unwrap();
        assert!(write(&mut Vec::new(), &m, &WriteOptions::default()).is_err());
    }

    #[test]
    fn tensors_expand_to_nine() {
        let mut m = Mesh::from_faces(2, vec![0., 0., 1., 0., 0., 1.], vec![0, 1, 2], 3).unwrap();
        m.set_attribute("s", Domain::Face, 3, vec![1., 2., 3.])
            .unwrap();
        m.set_attribute("v", Domain::Vertex, 2, vec![1., 2., 3., 4., 5., 6.])
            .unwrap();
        let o = WriteOptions {
            ascii: true,
            ..WriteOptions::default()
        };
        let mut out = Vec::new();
        write(&mut out, &m, &o).unwrap();
        let (r, _) = rd(&out).unwrap();
        assert_eq!(
            r.attribute("s").unwrap().values,
            vec![1., 3., 0., 3., 2., 0., 0., 0., 0.]
        );
        assert_eq!(
            r.attribute("v").unwrap().values,
            vec![1., 2., 0., 3., 4., 0., 5., 6., 0.]
        );
        assert_eq!(r.vertices, vec![0., 0., 0., 1., 0., 0., 0., 1., 0.]);
    }
}
