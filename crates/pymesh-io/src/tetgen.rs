//! TetGen and Triangle text formats: `.node` (with its `.ele` and `.face` siblings),
//! `.poly` (Triangle's 2D PSLG or TetGen's 3D PLC) and `.smesh` (TetGen's surface PLC).
//!
//! Common rules: `#` starts a comment anywhere; records are lines. A node section is a
//! header `n dim [nattr [nmarker]]` and lines `id x y [z] attrs... [marker]`; the first
//! id sets the numbering base (0 or 1 in practice) for every index of the dataset.
//! Later ids are not checked against it: TetGen and Triangle take points in file order,
//! and so does this reader (non-consecutive ids get a note). Coordinates and attributes
//! must be on their record's line; a missing marker is 0; extra values on a line are
//! ignored with a note. Polygon corner lists (`.poly` facets, `.smesh` facets) may wrap
//! over lines. Header counts are checked against the bytes left before any allocation.
//!
//! `.node` → mesh: points (`vertex_attribute`, width nattr, and `vertex_marker`), then
//! the siblings: `.ele` (`n nodes_per [nattr]`; 3 or 6 nodes = triangles, 4 or 10 =
//! tets, quadratic elements keep their corners with a note; attributes become
//! `face_region`/`voxel_region`) and, in 3D, `.face` (`n [nmarker]`, triangles, markers
//! → `face_marker`). Tets bring their boundary as faces (PyMesh's rule); a `.face` that
//! is exactly that boundary lends its markers to it, any other `.face` is ignored with
//! a note. A `.face` without `.ele` gives a surface mesh. Without siblings: points only.
//!
//! `.poly` → PLC: node section (n = 0: points from the `.node` sibling), then 2D:
//! segments `m [nmarker]` / `id a b [marker]`; 3D: facets `m [nmarker]`, each
//! `npolygons [nholes [marker]]`, its polygons `k i1 .. ik` and its hole points; then the
//! hole list and the optional region list (`id x y [z] attribute [max size]`). A
//! missing hole list at the end of the file counts as none. `.smesh`: the same with
//! facets `k i1 .. ik [marker]` (one polygon each, no facet holes).
//!
//! Writers: `.node` (0-based ids, `vertex_attribute` and `vertex_marker` kept), `.ele`
//! (tets, or the triangles of a 2D mesh; regions kept), `.face` (the triangles of a 3D
//! mesh, `face_marker` kept); `.poly` from a PLC, or from a mesh through
//! [`mesh_to_plc`].

use std::io::Write;

use pymesh_core::volume::boundary_faces;
use pymesh_core::{Domain, Facet, Mesh, Plc, Region};

use crate::error::{IoError, quote};
use crate::text::{
    Lexer, Tok, check_no_nul, coord, number, parse_i64, push_int, push_num, push_uint, strip_bom,
    write_rows,
};
use crate::{Part, ReadInfo, ReadOptions, Siblings, WriteOptions};

/// A line-aware record reader over one file; `file` prefixes its error messages
/// (`".ele"` for a sibling, empty for the main file).
struct Rd<'a> {
    lx: Lexer<'a>,
    file: &'static str,
}

impl<'a> Rd<'a> {
    fn new(b: &'a [u8], file: &'static str) -> Self {
        Rd {
            lx: Lexer::new(b, true),
            file,
        }
    }

    /// An error at `line`; in a sibling it is marked as such, so the CLI names that file.
    fn err(&self, line: usize, msg: impl Into<String>) -> IoError {
        self.pfx(IoError::parse(line, msg))
    }

    fn pfx(&self, e: IoError) -> IoError {
        match self.file.strip_prefix('.') {
            Some(ext) if !matches!(e, IoError::Sibling { .. }) => e.in_sibling(ext),
            _ => e,
        }
    }

    /// The first token of the next record, or an end-of-file error naming `what`.
    fn start(&mut self, what: &dyn Fn() -> String) -> Result<Tok<'a>, IoError> {
        match self.lx.next_tok() {
            Some(t) => Ok(t),
            None => Err(self.err(
                self.lx.last_line(),
                format!("unexpected end of file: expected {}", what()),
            )),
        }
    }

    /// A required value of the record begun on `line`: on that line, or (`wrap`)
    /// anywhere after it.
    fn value(&mut self, line: usize, wrap: bool, what: &str) -> Result<Tok<'a>, IoError> {
        if !wrap && self.lx.tokens_left_on_line() == 0 {
            return Err(self.err(line, format!("missing {what}")));
        }
        match self.lx.next_tok() {
            Some(t) => Ok(t),
            None => Err(self.err(
                self.lx.last_line(),
                format!("unexpected end of file: expected {what}"),
            )),
        }
    }

    /// The next value if it is on the current line.
    fn optional(&mut self) -> Option<Tok<'a>> {
        if self.lx.tokens_left_on_line() > 0 {
            self.lx.next_tok()
        } else {
            None
        }
    }

    /// Skips the rest of the line; returns how many values it held.
    fn finish(&mut self) -> usize {
        let n = self.lx.tokens_left_on_line();
        self.lx.skip_line();
        n
    }

    fn int(&self, t: Tok, what: &str) -> Result<i64, IoError> {
        parse_i64(t.s)
            .ok_or_else(|| self.err(t.line, format!("expected {what}, found {}", quote(t.s))))
    }

    fn count(&self, t: Tok, what: &str) -> Result<usize, IoError> {
        let v = self.int(t, what)?;
        usize::try_from(v).map_err(|_| self.err(t.line, format!("{what} {v} is negative")))
    }

    fn coord(&self, t: Tok) -> Result<f64, IoError> {
        coord(t.s, t.line).map_err(|e| self.pfx(e))
    }

    fn number(&self, t: Tok) -> Result<f64, IoError> {
        number(t.s, t.line).map_err(|e| self.pfx(e))
    }

    /// Rejects `n` records of `tokens` values each when the bytes left cannot hold them.
    fn check_count(&self, n: usize, tokens: usize, line: usize, what: &str) -> Result<(), IoError> {
        let left = self.lx.remaining() as u128;
        if (n as u128) * (tokens.max(1) as u128) * 2 > left + 1 {
            return Err(self.err(
                line,
                format!("header says {n} {what}, more than the {left} bytes left can hold"),
            ));
        }
        Ok(())
    }

    /// Errors when anything but comments follows.
    fn expect_end(&mut self, after: &str) -> Result<(), IoError> {
        match self.lx.next_tok() {
            None => Ok(()),
            Some(t) => Err(self.err(
                t.line,
                format!("unexpected data {} after {after}", quote(t.s)),
            )),
        }
    }

    /// The count of an optional trailing section: `None` at the end of the file.
    fn section_count(&mut self, what: &str) -> Result<Option<(usize, usize)>, IoError> {
        let Some(t) = self.lx.next_tok() else {
            return Ok(None);
        };
        let n = self.count(t, what)?;
        self.finish();
        Ok(Some((n, t.line)))
    }
}

/// A node section (or `.node` file).
#[derive(Debug, Default)]
struct Nodes {
    /// 2 or 3; 0 when the section is empty and says no dimension.
    dim: usize,
    n: usize,
    nattr: usize,
    markers: bool,
    points: Vec<f64>,
    attrs: Vec<f64>,
    marks: Vec<i64>,
    /// The first id: the numbering base of every index.
    base: i64,
}

impl Nodes {
    /// Index `v` of the file as a 0-based point index, if in range.
    fn index(&self, v: i64) -> Option<u32> {
        let i = v.checked_sub(self.base)?;
        (i >= 0 && (i as u64) < self.n as u64).then_some(i as u32)
    }

    fn range(&self) -> String {
        format!("{} points numbered from {}", self.n, self.base)
    }
}

fn read_nodes(rd: &mut Rd, info: &mut ReadInfo) -> Result<Nodes, IoError> {
    let t = rd.start(&|| "the node header (number of points)".into())?;
    let hline = t.line;
    let n = rd.count(t, "the number of points")?;
    let field = |rd: &mut Rd, what: &str| -> Result<Option<usize>, IoError> {
        match rd.optional() {
            Some(t) => rd.count(t, what).map(Some),
            None => Ok(None),
        }
    };
    let dim = field(rd, "the dimension")?;
    let nattr = field(rd, "the number of attributes")?.unwrap_or(0);
    let nmark = field(rd, "the number of boundary markers")?.unwrap_or(0);
    rd.finish();
    let dim = match dim {
        Some(d @ (2 | 3)) => d,
        Some(d) => return Err(rd.err(hline, format!("dimension {d}: only 2 and 3 are supported"))),
        None if n == 0 => 0,
        None => return Err(rd.err(hline, "the node header gives no dimension")),
    };
    if nmark > 1 {
        return Err(rd.err(
            hline,
            format!("{nmark} boundary markers per point: 0 or 1 are allowed"),
        ));
    }
    rd.check_count(n, 1 + dim + nattr, hline, "points")?;
    let mut nodes = Nodes {
        dim,
        n,
        nattr,
        markers: nmark == 1,
        points: Vec::with_capacity(n * dim),
        attrs: Vec::with_capacity(n * nattr),
        marks: Vec::with_capacity(if nmark == 1 { n } else { 0 }),
        base: 0,
    };
    let mut extra = 0usize;
    let mut renumbered = false;
    for i in 0..n {
        let t = rd.start(&|| format!("point {} of {n}", i + 1))?;
        let line = t.line;
        let id = rd.int(t, "a point id")?;
        if i == 0 {
            if id < 0 {
                return Err(rd.err(line, format!("negative first point id {id}")));
            }
            nodes.base = id;
        } else if id != nodes.base + i as i64 && !renumbered {
            renumbered = true;
            info.notes.push(format!(
                "point ids are not consecutive (line {line}: id {id}, expected {}); points are taken in file order, as TetGen does",
                nodes.base + i as i64
            ));
        }
        for _ in 0..dim {
            let t = rd.value(line, false, &format!("a coordinate of point {id}"))?;
            nodes.points.push(rd.coord(t)?);
        }
        for _ in 0..nattr {
            let t = rd.value(line, false, &format!("an attribute of point {id}"))?;
            nodes.attrs.push(rd.number(t)?);
        }
        if nodes.markers {
            let m = match rd.optional() {
                Some(t) => rd.int(t, "a boundary marker")?,
                None => 0,
            };
            nodes.marks.push(m);
        }
        extra += rd.finish();
    }
    if extra > 0 {
        info.notes.push(format!(
            "{extra} extra value(s) after the point records ignored"
        ));
    }
    Ok(nodes)
}

/// Elements of a `.ele` file.
struct Ele {
    /// 0-based corners, stride `k`.
    idx: Vec<u32>,
    /// 3 (triangles) or 4 (tets).
    k: usize,
    nattr: usize,
    attrs: Vec<f64>,
}

fn read_ele(b: &[u8], nodes: &Nodes, info: &mut ReadInfo) -> Result<Ele, IoError> {
    let b = strip_bom(b);
    check_no_nul(b, ".ele").map_err(|e| Rd::new(b"", ".ele").pfx(e))?;
    let mut rd = Rd::new(b, ".ele");
    let t = rd.start(&|| "the element header".into())?;
    let hline = t.line;
    let n = rd.count(t, "the number of elements")?;
    let t = rd.value(hline, false, "the number of nodes per element")?;
    let per = rd.count(t, "the number of nodes per element")?;
    let nattr = match rd.optional() {
        Some(t) => rd.count(t, "the number of attributes")?,
        None => 0,
    };
    rd.finish();
    let k = match per {
        3 | 6 => 3,
        4 | 10 => 4,
        _ => {
            return Err(rd.err(
                hline,
                format!(
                    "{per} nodes per element: 3 or 6 (triangles), 4 or 10 (tets) are supported"
                ),
            ));
        }
    };
    if k == 4 && nodes.dim == 2 {
        return Err(rd.err(hline, "tetrahedra over 2D points"));
    }
    if per > k {
        info.notes.push(format!(
            "quadratic elements ({per} nodes): only the {k} corners are kept"
        ));
    }
    rd.check_count(n, 1 + per + nattr, hline, "elements")?;
    let mut e = Ele {
        idx: Vec::with_capacity(n * k),
        k,
        nattr,
        attrs: Vec::with_capacity(n * nattr),
    };
    let mut extra = 0;
    for i in 0..n {
        let t = rd.start(&|| format!("element {} of {n}", i + 1))?;
        let line = t.line;
        let id = rd.int(t, "an element id")?;
        for c in 0..per {
            let t = rd.value(line, false, &format!("node {} of element {id}", c + 1))?;
            let v = rd.int(t, "a node index")?;
            let Some(j) = nodes.index(v) else {
                return Err(rd.err(
                    t.line,
                    format!("element {id}: node {v} out of range ({})", nodes.range()),
                ));
            };
            if c < k {
                e.idx.push(j);
            }
        }
        for _ in 0..nattr {
            let t = rd.value(line, false, &format!("an attribute of element {id}"))?;
            e.attrs.push(rd.number(t)?);
        }
        extra += rd.finish();
    }
    rd.expect_end(&format!("the {n} elements the header announces"))?;
    if extra > 0 {
        info.notes.push(format!(
            ".ele: {extra} extra value(s) after the element records ignored"
        ));
    }
    Ok(e)
}

/// Triangles of a `.face` file, with their markers when the file has them.
fn read_face(
    b: &[u8],
    nodes: &Nodes,
    info: &mut ReadInfo,
) -> Result<(Vec<u32>, Option<Vec<f64>>), IoError> {
    let b = strip_bom(b);
    check_no_nul(b, ".face").map_err(|e| Rd::new(b"", ".face").pfx(e))?;
    let mut rd = Rd::new(b, ".face");
    let t = rd.start(&|| "the face header".into())?;
    let hline = t.line;
    let n = rd.count(t, "the number of faces")?;
    let markers = match rd.optional() {
        Some(t) => rd.count(t, "the number of boundary markers")? > 0,
        None => false,
    };
    rd.finish();
    rd.check_count(n, 4, hline, "faces")?;
    let mut idx = Vec::with_capacity(n * 3);
    let mut marks = Vec::with_capacity(if markers { n } else { 0 });
    let mut extra = 0;
    for i in 0..n {
        let t = rd.start(&|| format!("face {} of {n}", i + 1))?;
        let line = t.line;
        let id = rd.int(t, "a face id")?;
        for c in 0..3 {
            let t = rd.value(line, false, &format!("corner {} of face {id}", c + 1))?;
            let v = rd.int(t, "a node index")?;
            let Some(j) = nodes.index(v) else {
                return Err(rd.err(
                    t.line,
                    format!("face {id}: node {v} out of range ({})", nodes.range()),
                ));
            };
            idx.push(j);
        }
        if markers {
            let m = match rd.optional() {
                Some(t) => rd.int(t, "a boundary marker")?,
                None => 0,
            };
            marks.push(m as f64);
        }
        extra += rd.finish();
    }
    rd.expect_end(&format!("the {n} faces the header announces"))?;
    if extra > 0 {
        info.notes.push(format!(
            ".face: {extra} extra value(s) after the face records ignored"
        ));
    }
    Ok((idx, markers.then_some(marks)))
}

fn sorted3(f: &[u32]) -> [u32; 3] {
    let mut k = [f[0], f[1], f[2]];
    k.sort_unstable();
    k
}

/// The markers of `.face` triangles carried onto `faces` when both are the same set
/// of triangles (whatever their orientation); `None` otherwise.
fn match_faces(faces: &[u32], tri: &[u32], marks: &[f64]) -> Option<Vec<f64>> {
    if faces.len() != tri.len() {
        return None;
    }
    let mut keyed: Vec<([u32; 3], f64)> = tri
        .chunks_exact(3)
        .enumerate()
        .map(|(i, f)| (sorted3(f), marks.get(i).copied().unwrap_or(0.0)))
        .collect();
    keyed.sort_unstable_by_key(|a| a.0);
    if keyed.windows(2).any(|w| w[0].0 == w[1].0) {
        return None;
    }
    faces
        .chunks_exact(3)
        .map(|f| {
            let key = sorted3(f);
            keyed
                .binary_search_by(|p| p.0.cmp(&key))
                .ok()
                .map(|i| keyed[i].1)
        })
        .collect()
}

fn nodes_to_mesh(nodes: &mut Nodes) -> Result<Mesh, IoError> {
    let dim = if nodes.dim == 0 { 3 } else { nodes.dim };
    let mut mesh = Mesh {
        dim,
        vertices: std::mem::take(&mut nodes.points),
        ..Mesh::empty(dim)
    };
    if nodes.nattr > 0 {
        mesh.set_attribute(
            "vertex_attribute",
            Domain::Vertex,
            nodes.nattr,
            std::mem::take(&mut nodes.attrs),
        )?;
    }
    if nodes.markers {
        let m = nodes.marks.iter().map(|&v| v as f64).collect();
        mesh.set_attribute("vertex_marker", Domain::Vertex, 1, m)?;
    }
    Ok(mesh)
}

pub(crate) fn read_node(
    bytes: &[u8],
    _opts: &ReadOptions,
    info: &mut ReadInfo,
    siblings: Siblings,
) -> Result<Mesh, IoError> {
    let b = strip_bom(bytes);
    check_no_nul(b, "TetGen .node")?;
    let mut rd = Rd::new(b, "");
    let mut nodes = read_nodes(&mut rd, info)?;
    rd.expect_end(&format!("the {} points the header announces", nodes.n))?;
    let mut mesh = nodes_to_mesh(&mut nodes)?;
    let ele = siblings("ele");
    let face = if mesh.dim == 3 {
        siblings("face")
    } else {
        None
    };
    match (ele, face) {
        (Some(eb), face) => {
            let e = read_ele(&eb, &nodes, info)?;
            let n = e.idx.len() / e.k;
            info.num_input_faces = n;
            if e.k == 4 {
                mesh.voxels = e.idx;
                mesh.vertex_per_voxel = 4;
                mesh.faces = boundary_faces(&mesh.voxels, 4);
                mesh.vertex_per_face = 3;
                if e.nattr > 0 {
                    mesh.set_attribute("voxel_region", Domain::Voxel, e.nattr, e.attrs)?;
                }
                if let Some(fb) = face {
                    let (tri, marks) = read_face(&fb, &nodes, info)?;
                    match match_faces(&mesh.faces, &tri, marks.as_deref().unwrap_or(&[])) {
                        Some(m) => {
                            if marks.is_some() {
                                mesh.set_attribute("face_marker", Domain::Face, 1, m)?;
                            }
                        }
                        None => info.dropped.push(format!(
                            "the .face triangles ({}): not exactly the boundary of the tets ({} faces), which PyMesh keeps as faces",
                            tri.len() / 3,
                            mesh.num_faces()
                        )),
                    }
                }
            } else {
                mesh.faces = e.idx;
                mesh.vertex_per_face = 3;
                info.face_arities.insert(3, n);
                if e.nattr > 0 {
                    mesh.set_attribute("face_region", Domain::Face, e.nattr, e.attrs)?;
                }
                if face.is_some() {
                    info.dropped.push(
                        "the .face beside a triangle .ele (the .ele's triangles are kept)".into(),
                    );
                }
            }
        }
        (None, Some(fb)) => {
            let (tri, marks) = read_face(&fb, &nodes, info)?;
            info.num_input_faces = tri.len() / 3;
            info.face_arities.insert(3, tri.len() / 3);
            mesh.faces = tri;
            if let Some(m) = marks {
                mesh.set_attribute("face_marker", Domain::Face, 1, m)?;
            }
        }
        (None, None) => info.notes.push(if mesh.dim == 3 {
            "no .ele or .face beside the .node: points only".into()
        } else {
            "no .ele beside the .node: points only".into()
        }),
    }
    Ok(mesh)
}

/// The node section of a `.poly`/`.smesh`, or, when it lists no points, the `.node`
/// beside it.
fn plc_nodes(
    rd: &mut Rd,
    info: &mut ReadInfo,
    siblings: Siblings,
    ext: &str,
) -> Result<Nodes, IoError> {
    let nodes = read_nodes(rd, info)?;
    if nodes.n > 0 {
        return Ok(nodes);
    }
    let Some(nb) = siblings("node") else {
        return Err(IoError::malformed(format!(
            "the .{ext} lists no points and there is no .node beside it"
        )));
    };
    let nb = strip_bom(&nb);
    check_no_nul(nb, ".node").map_err(|e| Rd::new(b"", ".node").pfx(e))?;
    let mut nrd = Rd::new(nb, ".node");
    let nodes = read_nodes(&mut nrd, info)?;
    nrd.expect_end(&format!("the {} points the header announces", nodes.n))?;
    if nodes.n == 0 {
        return Err(IoError::malformed(format!(
            "neither the .{ext} nor the .node beside it lists any point"
        )));
    }
    info.notes
        .push(format!("points read from the .node beside the .{ext}"));
    Ok(nodes)
}

fn into_plc(nodes: Nodes) -> Plc {
    Plc {
        dim: nodes.dim,
        points: nodes.points,
        num_point_attributes: nodes.nattr,
        point_attributes: nodes.attrs,
        point_markers: nodes.marks,
        ..Plc::default()
    }
}

/// `count` point records `id x y [z]` (hole lists).
fn read_points(
    rd: &mut Rd,
    count: usize,
    dim: usize,
    line: usize,
    what: &str,
) -> Result<Vec<f64>, IoError> {
    rd.check_count(count, 1 + dim, line, what)?;
    let mut out = Vec::with_capacity(count * dim);
    for i in 0..count {
        let t = rd.start(&|| format!("{what} {} of {count}", i + 1))?;
        let l = t.line;
        rd.int(t, &format!("a {what} id"))?;
        for _ in 0..dim {
            let t = rd.value(l, false, &format!("a coordinate of the {what}"))?;
            out.push(rd.coord(t)?);
        }
        rd.finish();
    }
    Ok(out)
}

/// The optional region list: `id x y [z] attribute [max size]`.
fn read_regions(rd: &mut Rd, dim: usize) -> Result<Vec<Region>, IoError> {
    let Some((r, line)) = rd.section_count("the number of regions")? else {
        return Ok(Vec::new());
    };
    rd.check_count(r, 2 + dim, line, "regions")?;
    let mut out = Vec::with_capacity(r);
    for i in 0..r {
        let t = rd.start(&|| format!("region {} of {r}", i + 1))?;
        let l = t.line;
        rd.int(t, "a region id")?;
        let mut point = Vec::with_capacity(dim);
        for _ in 0..dim {
            let t = rd.value(l, false, "a coordinate of the region point")?;
            point.push(rd.coord(t)?);
        }
        let t = rd.value(l, false, "the region attribute")?;
        let attribute = rd.number(t)?;
        let max_size = match rd.optional() {
            Some(t) => Some(rd.number(t)?).filter(|v| *v >= 0.0),
            None => None,
        };
        rd.finish();
        out.push(Region {
            point,
            attribute,
            max_size,
        });
    }
    Ok(out)
}

/// The volume/PSLG hole list, taken as empty when the file ends before it.
fn read_holes(rd: &mut Rd, dim: usize, info: &mut ReadInfo) -> Result<Vec<f64>, IoError> {
    match rd.section_count("the number of holes")? {
        Some((h, line)) => read_points(rd, h, dim, line, "hole"),
        None => {
            info.notes.push("no hole list (taken as no holes)".into());
            Ok(Vec::new())
        }
    }
}

/// A polygon `k i1 .. ik` (corners may wrap over lines); 0-based indices.
fn read_polygon(
    rd: &mut Rd,
    nodes: &Nodes,
    out: &mut Vec<u32>,
    what: &str,
) -> Result<usize, IoError> {
    let t = rd.start(&|| what.to_string())?;
    let line = t.line;
    let k = rd.count(t, "a polygon's number of corners")?;
    if k == 0 {
        return Err(rd.err(line, format!("{what} has no corners")));
    }
    rd.check_count(k, 1, line, "corners")?;
    for _ in 0..k {
        let t = rd.value(line, true, &format!("a corner of {what}"))?;
        let v = rd.int(t, "a point index")?;
        let Some(j) = nodes.index(v) else {
            return Err(rd.err(
                t.line,
                format!("{what}: point {v} out of range ({})", nodes.range()),
            ));
        };
        out.push(j);
    }
    Ok(k)
}

pub(crate) fn read_poly(
    bytes: &[u8],
    _opts: &ReadOptions,
    info: &mut ReadInfo,
    siblings: Siblings,
) -> Result<Plc, IoError> {
    let b = strip_bom(bytes);
    check_no_nul(b, ".poly")?;
    let mut rd = Rd::new(b, "");
    let nodes = plc_nodes(&mut rd, info, siblings, "poly")?;
    let dim = nodes.dim;
    let mut segments = Vec::new();
    let mut segment_markers = Vec::new();
    let mut facets = Vec::new();
    if dim == 2 {
        let t = rd.start(&|| "the segment header".into())?;
        let hline = t.line;
        let m = rd.count(t, "the number of segments")?;
        let markers = match rd.optional() {
            Some(t) => rd.count(t, "the number of boundary markers")? > 0,
            None => false,
        };
        rd.finish();
        rd.check_count(m, 3, hline, "segments")?;
        segments.reserve(m * 2);
        for i in 0..m {
            let t = rd.start(&|| format!("segment {} of {m}", i + 1))?;
            let line = t.line;
            let id = rd.int(t, "a segment id")?;
            for _ in 0..2 {
                let t = rd.value(line, false, &format!("an endpoint of segment {id}"))?;
                let v = rd.int(t, "a point index")?;
                let Some(j) = nodes.index(v) else {
                    return Err(rd.err(
                        t.line,
                        format!(
                            "segment {id}: endpoint {v} out of range ({})",
                            nodes.range()
                        ),
                    ));
                };
                segments.push(j);
            }
            if markers {
                segment_markers.push(match rd.optional() {
                    Some(t) => rd.int(t, "a boundary marker")?,
                    None => 0,
                });
            }
            rd.finish();
        }
        info.num_input_faces = m;
    } else {
        let t = rd.start(&|| "the facet header".into())?;
        let hline = t.line;
        let m = rd.count(t, "the number of facets")?;
        let markers = match rd.optional() {
            Some(t) => rd.count(t, "the number of boundary markers")? > 0,
            None => false,
        };
        rd.finish();
        rd.check_count(m, 2, hline, "facets")?;
        facets.reserve(m);
        let mut corners = Vec::new();
        for i in 0..m {
            let t = rd.start(&|| format!("facet {} of {m}", i + 1))?;
            let line = t.line;
            let np = rd.count(t, "a facet's number of polygons")?;
            let nh = match rd.optional() {
                Some(t) => rd.count(t, "a facet's number of holes")?,
                None => 0,
            };
            let marker = match (markers, rd.optional()) {
                (true, Some(t)) => rd.int(t, "a boundary marker")?,
                _ => 0,
            };
            rd.finish();
            rd.check_count(np + nh, 2, line, "polygons and holes")?;
            let mut facet = Facet {
                polygons: Vec::with_capacity(np),
                holes: Vec::new(),
                marker,
            };
            for p in 0..np {
                corners.clear();
                read_polygon(
                    &mut rd,
                    &nodes,
                    &mut corners,
                    &format!("polygon {} of facet {}", p + 1, i + 1),
                )?;
                rd.finish();
                facet.polygons.push(corners.clone());
            }
            facet.holes = read_points(&mut rd, nh, 3, line, "facet hole")?;
            facets.push(facet);
        }
        info.num_input_faces = m;
    }
    let holes = read_holes(&mut rd, dim, info)?;
    let regions = read_regions(&mut rd, dim)?;
    rd.expect_end("the region list")?;
    Ok(Plc {
        segments,
        segment_markers,
        facets,
        holes,
        regions,
        ..into_plc(nodes)
    })
}

pub(crate) fn read_smesh(
    bytes: &[u8],
    _opts: &ReadOptions,
    info: &mut ReadInfo,
    siblings: Siblings,
) -> Result<Plc, IoError> {
    let b = strip_bom(bytes);
    check_no_nul(b, ".smesh")?;
    let mut rd = Rd::new(b, "");
    let nodes = plc_nodes(&mut rd, info, siblings, "smesh")?;
    if nodes.dim != 3 {
        return Err(IoError::unsupported(format!(
            "a {}D .smesh (TetGen's .smesh is 3D)",
            nodes.dim
        )));
    }
    let t = rd.start(&|| "the facet header".into())?;
    let hline = t.line;
    let m = rd.count(t, "the number of facets")?;
    let markers = match rd.optional() {
        Some(t) => rd.count(t, "the number of boundary markers")? > 0,
        None => false,
    };
    rd.finish();
    rd.check_count(m, 2, hline, "facets")?;
    let mut facets = Vec::with_capacity(m);
    let mut corners = Vec::new();
    for i in 0..m {
        corners.clear();
        read_polygon(&mut rd, &nodes, &mut corners, &format!("facet {}", i + 1))?;
        let marker = match (markers, rd.optional()) {
            (true, Some(t)) => rd.int(t, "a boundary marker")?,
            _ => 0,
        };
        rd.finish();
        facets.push(Facet {
            polygons: vec![corners.clone()],
            holes: Vec::new(),
            marker,
        });
    }
    info.num_input_faces = m;
    let holes = read_holes(&mut rd, 3, info)?;
    let regions = read_regions(&mut rd, 3)?;
    rd.expect_end("the region list")?;
    Ok(Plc {
        facets,
        holes,
        regions,
        ..into_plc(nodes)
    })
}

// ---------------------------------------------------------------------------------
// Writers

/// An integer attribute (`name` on `domain`, width 1) as i64, if the mesh has it.
fn int_attr(mesh: &Mesh, name: &str, domain: Domain) -> Result<Option<Vec<i64>>, IoError> {
    let Some(a) = mesh.attribute(name) else {
        return Ok(None);
    };
    if a.domain != domain || a.width != 1 {
        return Ok(None);
    }
    a.values
        .iter()
        .map(|&v| {
            if v.fract() == 0.0 && v.abs() < 9.0e15 {
                Ok(v as i64)
            } else {
                Err(IoError::unsupported(format!(
                    "TetGen markers are integers; {name} holds {v}"
                )))
            }
        })
        .collect::<Result<Vec<_>, _>>()
        .map(Some)
}

/// A real attribute on `domain` (any width), if the mesh has it.
fn real_attr<'m>(mesh: &'m Mesh, name: &str, domain: Domain) -> Option<(usize, &'m [f64])> {
    let a = mesh.attribute(name)?;
    (a.domain == domain).then_some((a.width, a.values.as_slice()))
}

fn write_nums(w: &mut dyn Write, vals: &[f64], float: bool) -> std::io::Result<()> {
    let mut b = Vec::new();
    push_nums(&mut b, vals, float);
    w.write_all(&b)
}

fn push_nums(b: &mut Vec<u8>, vals: &[f64], float: bool) {
    for &x in vals {
        b.push(b' ');
        push_num(b, x, float);
    }
}

fn write_elements(
    elems: &[u32],
    k: usize,
    attrs: Option<(usize, &[f64])>,
    opts: &WriteOptions,
) -> Result<Vec<u8>, IoError> {
    let mut out = Vec::new();
    let n = elems.len() / k;
    let w = attrs.map_or(0, |a| a.0);
    writeln!(out, "{n} {k} {w}")?;
    write_rows(&mut out, n, |i, b| {
        push_uint(b, i as u64);
        for &v in &elems[i * k..(i + 1) * k] {
            b.push(b' ');
            push_uint(b, u64::from(v));
        }
        if let Some((w, a)) = attrs {
            push_nums(b, &a[i * w..(i + 1) * w], opts.float);
        }
        b.push(b'\n');
    })?;
    Ok(out)
}

pub(crate) fn write_node(mesh: &Mesh, opts: &WriteOptions) -> Result<Vec<Part>, IoError> {
    if !mesh.voxels.is_empty() && mesh.vertex_per_voxel != 4 {
        return Err(IoError::unsupported(
            "TetGen's .ele holds tetrahedra; the mesh has hexahedra",
        ));
    }
    if !mesh.voxels.is_empty() && mesh.dim != 3 {
        return Err(IoError::unsupported("tetrahedra in a 2D mesh"));
    }
    if !mesh.faces.is_empty() && mesh.vertex_per_face != 3 {
        return Err(IoError::unsupported(if mesh.dim == 2 {
            "Triangle's .ele holds triangles; the mesh has quads"
        } else {
            "TetGen's .face holds triangles; the mesh has quads"
        }));
    }
    let markers = int_attr(mesh, "vertex_marker", Domain::Vertex)?;
    let attrs = real_attr(mesh, "vertex_attribute", Domain::Vertex);
    let mut node = Vec::new();
    writeln!(
        node,
        "{} {} {} {}",
        mesh.num_vertices(),
        mesh.dim,
        attrs.map_or(0, |a| a.0),
        u8::from(markers.is_some())
    )?;
    let dim = mesh.dim;
    write_rows(&mut node, mesh.num_vertices(), |i, b| {
        push_uint(b, i as u64);
        push_nums(b, &mesh.vertices[i * dim..(i + 1) * dim], opts.float);
        if let Some((w, a)) = attrs {
            push_nums(b, &a[i * w..(i + 1) * w], opts.float);
        }
        if let Some(m) = &markers {
            b.push(b' ');
            push_int(b, m[i]);
        }
        b.push(b'\n');
    })?;
    let mut parts = vec![Part {
        extension: None,
        bytes: node,
    }];
    if !mesh.voxels.is_empty() {
        let bytes = write_elements(
            &mesh.voxels,
            4,
            real_attr(mesh, "voxel_region", Domain::Voxel),
            opts,
        )?;
        parts.push(Part {
            extension: Some("ele"),
            bytes,
        });
    } else if mesh.dim == 2 && !mesh.faces.is_empty() {
        let bytes = write_elements(
            &mesh.faces,
            3,
            real_attr(mesh, "face_region", Domain::Face),
            opts,
        )?;
        parts.push(Part {
            extension: Some("ele"),
            bytes,
        });
    }
    if mesh.dim == 3 && !mesh.faces.is_empty() {
        let fm = int_attr(mesh, "face_marker", Domain::Face)?;
        let mut out = Vec::new();
        writeln!(out, "{} {}", mesh.num_faces(), u8::from(fm.is_some()))?;
        write_rows(&mut out, mesh.num_faces(), |i, b| {
            push_uint(b, i as u64);
            for &v in mesh.face(i) {
                b.push(b' ');
                push_uint(b, u64::from(v));
            }
            if let Some(m) = &fm {
                b.push(b' ');
                push_int(b, m[i]);
            }
            b.push(b'\n');
        })?;
        parts.push(Part {
            extension: Some("face"),
            bytes: out,
        });
    }
    Ok(parts)
}

/// A mesh as a PLC: 3D, one facet per face (one polygon, no holes, marker 0);
/// 2D, the boundary edges of the faces (edges used by one face) as segments, in face
/// order and orientation. Vertex attributes and markers become point ones.
pub(crate) fn mesh_to_plc(mesh: &Mesh) -> Plc {
    let mut plc = Plc {
        dim: mesh.dim,
        points: mesh.vertices.clone(),
        ..Plc::default()
    };
    if let Some((w, a)) = real_attr(mesh, "vertex_attribute", Domain::Vertex) {
        plc.num_point_attributes = w;
        plc.point_attributes = a.to_vec();
    }
    if let Ok(Some(m)) = int_attr(mesh, "vertex_marker", Domain::Vertex) {
        plc.point_markers = m;
    }
    if mesh.dim == 3 {
        plc.facets = mesh
            .face_iter()
            .map(|f| Facet {
                polygons: vec![f.to_vec()],
                holes: Vec::new(),
                marker: 0,
            })
            .collect();
    } else {
        let mut edges: Vec<(u32, u32)> = mesh
            .face_iter()
            .flat_map(|f| (0..f.len()).map(move |i| (f[i], f[(i + 1) % f.len()])))
            .map(|(a, b)| (a.min(b), a.max(b)))
            .collect();
        edges.sort_unstable();
        let once = |key: (u32, u32)| {
            let lo = edges.partition_point(|e| *e < key);
            let hi = edges.partition_point(|e| *e <= key);
            hi - lo == 1
        };
        for f in mesh.face_iter() {
            for i in 0..f.len() {
                let (a, b) = (f[i], f[(i + 1) % f.len()]);
                if once((a.min(b), a.max(b))) {
                    plc.segments.extend_from_slice(&[a, b]);
                }
            }
        }
    }
    plc
}

fn check_plc(plc: &Plc) -> Result<(), IoError> {
    let bad = |m: String| Err(IoError::malformed(format!("PLC: {m}")));
    let d = plc.dim;
    if d != 2 && d != 3 {
        return bad(format!("dimension {d}"));
    }
    if !plc.points.len().is_multiple_of(d) {
        return bad(format!(
            "{} coordinates for dimension {d}",
            plc.points.len()
        ));
    }
    let n = plc.points.len() / d;
    if let Some(x) = plc.points.iter().find(|x| !x.is_finite()) {
        return bad(format!("coordinate {x} is not finite"));
    }
    if plc.point_attributes.len() != n * plc.num_point_attributes {
        return bad("point attributes do not match the points".into());
    }
    if !plc.point_markers.is_empty() && plc.point_markers.len() != n {
        return bad("point markers do not match the points".into());
    }
    if !plc.segments.len().is_multiple_of(2)
        || (!plc.segment_markers.is_empty() && plc.segment_markers.len() * 2 != plc.segments.len())
    {
        return bad("segments or their markers are malformed".into());
    }
    let idx = plc
        .segments
        .iter()
        .chain(plc.facets.iter().flat_map(|f| f.polygons.iter().flatten()));
    if let Some(i) = idx.into_iter().find(|&&i| i as usize >= n) {
        return bad(format!("index {i} out of range ({n} points)"));
    }
    if plc
        .facets
        .iter()
        .any(|f| f.polygons.iter().any(Vec::is_empty) || !f.holes.len().is_multiple_of(3))
        || !plc.holes.len().is_multiple_of(d)
        || plc.regions.iter().any(|r| r.point.len() != d)
    {
        return bad("empty polygon, or holes/regions of the wrong dimension".into());
    }
    Ok(())
}

pub(crate) fn write_poly(w: &mut dyn Write, plc: &Plc, opts: &WriteOptions) -> Result<(), IoError> {
    check_plc(plc)?;
    let mut buf = std::io::BufWriter::new(w);
    let w = &mut buf;
    let d = plc.dim;
    let n = plc.points.len() / d;
    let na = plc.num_point_attributes;
    let pm = !plc.point_markers.is_empty();
    writeln!(w, "{n} {d} {na} {}", u8::from(pm))?;
    for (i, p) in plc.points.chunks_exact(d).enumerate() {
        write!(w, "{i}")?;
        write_nums(w, p, opts.float)?;
        write_nums(w, &plc.point_attributes[i * na..(i + 1) * na], opts.float)?;
        if pm {
            write!(w, " {}", plc.point_markers[i])?;
        }
        w.write_all(b"\n")?;
    }
    if d == 2 {
        let sm = !plc.segment_markers.is_empty();
        writeln!(w, "{} {}", plc.segments.len() / 2, u8::from(sm))?;
        for (i, s) in plc.segments.chunks_exact(2).enumerate() {
            write!(w, "{i} {} {}", s[0], s[1])?;
            if sm {
                write!(w, " {}", plc.segment_markers[i])?;
            }
            w.write_all(b"\n")?;
        }
    } else {
        writeln!(w, "{} 1", plc.facets.len())?;
        for f in &plc.facets {
            writeln!(w, "{} {} {}", f.polygons.len(), f.holes.len() / 3, f.marker)?;
            for p in &f.polygons {
                write!(w, "{}", p.len())?;
                for &v in p {
                    write!(w, " {v}")?;
                }
                w.write_all(b"\n")?;
            }
            for (j, h) in f.holes.chunks_exact(3).enumerate() {
                write!(w, "{j}")?;
                write_nums(w, h, opts.float)?;
                w.write_all(b"\n")?;
            }
        }
    }
    writeln!(w, "{}", plc.holes.len() / d)?;
    for (j, h) in plc.holes.chunks_exact(d).enumerate() {
        write!(w, "{j}")?;
        write_nums(w, h, opts.float)?;
        w.write_all(b"\n")?;
    }
    writeln!(w, "{}", plc.regions.len())?;
    for (j, r) in plc.regions.iter().enumerate() {
        write!(w, "{j}")?;
        write_nums(w, &r.point, opts.float)?;
        write_nums(w, &[r.attribute, r.max_size.unwrap_or(-1.0)], opts.float)?;
        w.write_all(b"\n")?;
    }
    buf.flush()?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::no_siblings;

    #[test]
    fn node_ids_and_markers() {
        let mut info = ReadInfo::default();
        let m = read_node(
            b"# c\n3 2 1 1\n1 0 0 5 7\n2 1 0 6\n3 0 1 7 9 # x\n",
            &ReadOptions::default(),
            &mut info,
            &no_siblings,
        )
        .unwrap();
        assert_eq!(m.vertices, vec![0., 0., 1., 0., 0., 1.]);
        assert_eq!(
            m.attribute("vertex_marker").unwrap().values,
            vec![7., 0., 9.]
        );
        assert_eq!(
            m.attribute("vertex_attribute").unwrap().values,
            vec![5., 6., 7.]
        );
    }
}
