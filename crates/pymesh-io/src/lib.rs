//! `pymesh-io`: the file formats of pymesh — detect, read, write.
//!
//! Every reader takes the whole file as bytes (plus, for TetGen's sets, a closure that
//! supplies sibling files) and returns [`Data`] — a validated [`Mesh`], a [`Plc`], a
//! [`WireNetwork`] or a [`Matrix`] — and a [`ReadInfo`] telling what it did (encoding,
//! face arities found, triangulation, welding, what was dropped). Writers return the
//! bytes of each file ([`Part`]). Nothing here prints; failures are [`IoError`]s whose
//! `Display` is one line, with the line (text) or byte offset (binary) of the problem.
//!
//! The formats are a small registry ([`Format`]): each lives in its own module (`obj`,
//! `off`, `stl`, `ply`, `msh`, `medit`, `tetgen`, `dmat`, `wire`, `drc`) reached through
//! the `match`es in this file, so adding a format is a variant, a module and one arm
//! per `match`.
//!
//! Semantics follow PyMesh's `load_mesh`/`save_mesh`: triangle-only and quad-only
//! files keep their face type, anything else is triangulated; STL vertices are
//! welded; PLY properties and MSH data sections become attributes; a volume mesh
//! carries the boundary of its voxels as faces. Every count in a header is checked
//! against the bytes that can hold it before anything is allocated.

use std::collections::BTreeMap;
use std::io::Write;
use std::path::Path;

pub use pymesh_core::Mesh;
use serde::Serialize;

mod dmat;
mod drc;
mod error;
mod medit;
mod msh;
mod numfmt;
mod obj;
mod off;
mod ply;
mod ply_fast;
mod points;
mod poly;
mod stl;
mod tetgen;
mod text;
mod wire;

pub use error::IoError;
pub use points::{read_point_list, write_csv, write_npy};
pub use pymesh_core::{Matrix, Plc, WireNetwork};

/// A file format.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Format {
    /// Wavefront OBJ (text).
    Obj,
    /// Object File Format (text).
    Off,
    /// STL, binary or ASCII.
    Stl,
    /// Stanford PLY, ASCII or binary (either endianness).
    Ply,
    /// MEDIT `.mesh` (ASCII).
    Medit,
    /// MEDIT `.meshb` (binary).
    Meshb,
    /// Gmsh `.msh`, 2.2 (read, write) and 4.1 (read, write with `--msh-version 4.1`).
    Msh,
    /// TetGen/Triangle `.node` with its `.ele` and `.face` siblings.
    Node,
    /// TetGen/Triangle `.poly`: a piecewise linear complex.
    Poly,
    /// TetGen `.smesh`: a surface PLC (its points may live in a sibling `.node`).
    Smesh,
    /// libigl's dense matrix `.dmat` (ASCII or binary).
    Dmat,
    /// PyMesh's wire network `.wire`.
    Wire,
    /// Google Draco `.drc` (compressed triangle meshes and point clouds).
    Drc,
}

const ALL: &[Format] = &[
    Format::Obj,
    Format::Off,
    Format::Stl,
    Format::Ply,
    Format::Medit,
    Format::Meshb,
    Format::Msh,
    Format::Node,
    Format::Poly,
    Format::Smesh,
    Format::Dmat,
    Format::Wire,
    Format::Drc,
];

/// What a format holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Kind {
    /// A [`Mesh`].
    Mesh,
    /// A [`Plc`] (input of triangulate/tetrahedralize).
    Plc,
    /// A [`WireNetwork`].
    Wire,
    /// A [`Matrix`].
    Matrix,
}

/// The data a file holds.
#[derive(Debug, Clone, PartialEq)]
pub enum Data {
    /// A mesh.
    Mesh(Mesh),
    /// A piecewise linear complex.
    Plc(Plc),
    /// A wire network.
    Wire(WireNetwork),
    /// A dense matrix.
    Matrix(Matrix),
}

/// Files beside the input that a format also reads (TetGen's `.ele` and `.face`
/// beside a `.node`, the `.node` of a `.smesh`): given an extension, the bytes of
/// `<base>.<ext>` if that file exists. Readers of single files never call it.
pub type Siblings<'a> = &'a dyn Fn(&str) -> Option<Vec<u8>>;

/// No siblings (stdin).
pub fn no_siblings(_: &str) -> Option<Vec<u8>> {
    None
}

/// One file of a written dataset: the main file (`extension: None`) or a sibling
/// written beside it with the given extension (TetGen's `.ele`, `.face`).
#[derive(Debug, Clone, PartialEq)]
pub struct Part {
    /// `None` for the file named by the user; `Some("ele")` for `<base>.ele`.
    pub extension: Option<&'static str>,
    /// The bytes.
    pub bytes: Vec<u8>,
}

impl Format {
    /// The lower-case name, as given to `--format`.
    pub fn name(self) -> &'static str {
        match self {
            Format::Obj => "obj",
            Format::Off => "off",
            Format::Stl => "stl",
            Format::Ply => "ply",
            Format::Medit => "mesh",
            Format::Meshb => "meshb",
            Format::Msh => "msh",
            Format::Node => "node",
            Format::Poly => "poly",
            Format::Smesh => "smesh",
            Format::Dmat => "dmat",
            Format::Wire => "wire",
            Format::Drc => "drc",
        }
    }

    /// File extensions of the format (lower case); the first is the canonical one.
    pub fn extensions(self) -> &'static [&'static str] {
        match self {
            Format::Node => &["node", "ele", "face"],
            Format::Medit => &["mesh"],
            Format::Meshb => &["meshb"],
            _ => std::slice::from_ref(match self {
                Format::Obj => &"obj",
                Format::Off => &"off",
                Format::Stl => &"stl",
                Format::Ply => &"ply",
                Format::Msh => &"msh",
                Format::Poly => &"poly",
                Format::Smesh => &"smesh",
                Format::Dmat => &"dmat",
                Format::Drc => &"drc",
                _ => &"wire",
            }),
        }
    }

    /// What the format holds.
    pub fn kind(self) -> Kind {
        match self {
            Format::Poly | Format::Smesh => Kind::Plc,
            Format::Wire => Kind::Wire,
            Format::Dmat => Kind::Matrix,
            _ => Kind::Mesh,
        }
    }

    /// The format called `s` (case-insensitive), as given to `--format`; also accepts
    /// any of its extensions (`ele`, `medit`).
    pub fn from_name(s: &str) -> Option<Format> {
        let s = s.trim().trim_start_matches('.');
        if s.eq_ignore_ascii_case("medit") {
            return Some(Format::Medit);
        }
        if s.eq_ignore_ascii_case("gmsh") {
            return Some(Format::Msh);
        }
        if s.eq_ignore_ascii_case("tetgen") || s.eq_ignore_ascii_case("triangle") {
            return Some(Format::Node);
        }
        ALL.iter().copied().find(|f| {
            f.name().eq_ignore_ascii_case(s)
                || f.extensions().iter().any(|e| e.eq_ignore_ascii_case(s))
        })
    }

    /// The format of a path by its extension (case-insensitive: `.STL` too).
    pub fn from_path(p: &Path) -> Option<Format> {
        let ext = p.extension()?.to_str()?;
        ALL.iter()
            .copied()
            .find(|f| f.extensions().iter().any(|e| e.eq_ignore_ascii_case(ext)))
    }

    /// Guesses the format from the first bytes of a file (for stdin).
    ///
    /// PLY by its magic line; binary STL by its size (84 + 50·n); MSH by `$MeshFormat`;
    /// MEDIT by `MeshVersionFormatted`, `.meshb` by its binary code word; Draco by its
    /// `DRACO` magic; OFF by its header keyword; ASCII STL by `solid` followed later by
    /// `facet`/`endsolid`; OBJ by its first statement. A UTF-8 byte-order mark is skipped. Formats without a
    /// signature (TetGen, dmat, wire) need `--input-format`.
    pub fn sniff(bytes: &[u8]) -> Option<Format> {
        let b = text::strip_bom(bytes);
        if b.starts_with(b"ply\n") || b.starts_with(b"ply\r\n") {
            return Some(Format::Ply);
        }
        if msh::sniff(b) {
            return Some(Format::Msh);
        }
        if medit::sniff_binary(bytes) {
            return Some(Format::Meshb);
        }
        if medit::sniff(b) {
            return Some(Format::Medit);
        }
        // Before binary STL: a signature beats a size that happens to fit.
        if drc::sniff(bytes) {
            return Some(Format::Drc);
        }
        if stl::is_binary_by_size(bytes) {
            return Some(Format::Stl);
        }
        if stl::looks_ascii(b) {
            return Some(Format::Stl);
        }
        if off::sniff(b) {
            return Some(Format::Off);
        }
        if obj::sniff(b) {
            return Some(Format::Obj);
        }
        None
    }

    /// Every supported format.
    pub fn all() -> &'static [Format] {
        ALL
    }

    /// Whether the format has a binary encoding (and so honours `--ascii`).
    pub fn has_binary(self) -> bool {
        matches!(self, Format::Stl | Format::Ply | Format::Msh | Format::Dmat)
    }

    /// Whether the format is binary only.
    pub fn is_binary_only(self) -> bool {
        matches!(self, Format::Meshb | Format::Drc)
    }

    /// Whether the format can hold arbitrary named attributes (see [`keeps_attribute`]
    /// for the per-attribute answer, which also covers MEDIT references and TetGen markers).
    pub fn holds_attributes(self) -> bool {
        matches!(self, Format::Ply | Format::Msh)
    }

    /// Whether the format can hold voxels (tets, hexes).
    pub fn holds_voxels(self) -> bool {
        matches!(
            self,
            Format::Ply | Format::Msh | Format::Medit | Format::Meshb | Format::Node
        )
    }
}

/// Whether writing `mesh` as `format` keeps its attribute `name`: PLY keeps every
/// attribute, MSH those of the vertices and of the elements it writes with a width it
/// can store (1, dim, dim(dim+1)/2, 9), MEDIT its references and TetGen its markers,
/// regions and point attributes, Draco its vertex attributes (width 1..=127). The CLI
/// drops the others with a warning.
pub fn keeps_attribute(format: Format, mesh: &Mesh, name: &str) -> bool {
    let Some(attr) = mesh.attributes.get(name) else {
        return false;
    };
    match format {
        Format::Ply => ply::keeps(mesh, name),
        Format::Msh => msh::keeps(mesh, name, attr),
        Format::Drc => drc::keeps(mesh, name, attr),
        Format::Medit | Format::Meshb => matches!(name, "vertex_ref" | "face_ref" | "voxel_ref"),
        Format::Node => matches!(
            name,
            "vertex_attribute" | "vertex_marker" | "face_marker" | "face_region" | "voxel_region"
        ),
        _ => false,
    }
}

impl std::fmt::Display for Format {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Options of [`read_mesh`].
#[derive(Default, Clone, Debug)]
pub struct ReadOptions {
    /// Accept NaN and infinite vertex coordinates (for `remove-nan`); by default they
    /// are an error at their line.
    pub allow_non_finite: bool,
}

/// Options of [`write_mesh`], as PyMesh's `save_mesh`.
///
/// The default is binary and double precision wherever the format has both.
#[derive(Default, Clone, Debug)]
pub struct WriteOptions {
    /// Write the text encoding of a format that has a binary one (STL, PLY, MSH, dmat).
    pub ascii: bool,
    /// Write coordinates (and attributes) as 32-bit floats.
    pub float: bool,
    /// Gmsh version to write (2.2 by default, as PyMesh).
    pub msh_version: MshVersion,
    /// Draco: quantize positions to this many bits (1..=30), lossy. `None` (the
    /// default, as PyMesh's engine and `draco-core`'s defaults) stores them as 64-bit
    /// floats, losslessly.
    pub quantization: Option<u32>,
}

/// The Gmsh file format version written.
#[derive(Default, Clone, Copy, Debug, PartialEq, Eq)]
pub enum MshVersion {
    /// MSH 2.2, PyMesh's layout.
    #[default]
    V22,
    /// MSH 4.1.
    V41,
}

/// What a reader did, for the CLI's report.
#[derive(Default, Clone, Debug, PartialEq, Serialize)]
pub struct ReadInfo {
    /// The format's name (`obj`, `off`, `stl`, `ply`).
    pub format: &'static str,
    /// `ascii`, `binary`, `binary_little_endian` or `binary_big_endian`.
    pub encoding: &'static str,
    /// Polygon/facet records in the file (PLY triangle strips count the triangles they give).
    pub num_input_faces: usize,
    /// Face arity → number of faces of that arity, as found in the file.
    pub face_arities: BTreeMap<usize, usize>,
    /// Whether polygons (or a mix of triangles and quads) were split into triangles.
    pub triangulated: bool,
    /// Number of faces after triangulation, when `triangulated`.
    pub num_triangles_made: usize,
    /// STL: (corners read, unique vertices kept).
    pub welded: Option<(usize, usize)>,
    /// What the file held that the mesh does not keep.
    pub dropped: Vec<String>,
    /// Anything else worth knowing.
    pub notes: Vec<String>,
}

/// Reads the data of `format` from the whole file `bytes`; `siblings` supplies the
/// files a format reads beside its main one (see [`Siblings`]).
///
/// A mesh returned has passed [`Mesh::validate`]; a PLC or wire network has indices in
/// range and finite coordinates.
///
/// # Errors
/// [`IoError::Empty`] for a zero-byte input; a parse error (with line or byte offset
/// where that means something) for a malformed one; [`IoError::Invalid`] when the
/// data does not form a valid mesh.
pub fn read(
    bytes: &[u8],
    format: Format,
    opts: &ReadOptions,
    siblings: Siblings,
) -> Result<(Data, ReadInfo), IoError> {
    if bytes.is_empty() {
        return Err(IoError::Empty);
    }
    let mut info = ReadInfo {
        format: format.name(),
        encoding: "ascii",
        ..ReadInfo::default()
    };
    let i = &mut info;
    let data = match format {
        Format::Obj => Data::Mesh(obj::read(bytes, opts, i)?),
        Format::Off => Data::Mesh(off::read(bytes, opts, i)?),
        Format::Stl => Data::Mesh(stl::read(bytes, opts, i)?),
        Format::Ply => Data::Mesh(ply::read(bytes, opts, i)?),
        Format::Medit => Data::Mesh(medit::read(bytes, opts, i)?),
        Format::Meshb => Data::Mesh(medit::read_binary(bytes, opts, i)?),
        Format::Msh => Data::Mesh(msh::read(bytes, opts, i)?),
        Format::Node => Data::Mesh(tetgen::read_node(bytes, opts, i, siblings)?),
        Format::Poly => Data::Plc(tetgen::read_poly(bytes, opts, i, siblings)?),
        Format::Smesh => Data::Plc(tetgen::read_smesh(bytes, opts, i, siblings)?),
        Format::Dmat => Data::Matrix(dmat::read(bytes, opts, i)?),
        Format::Wire => Data::Wire(wire::read(bytes, opts, i)?),
        Format::Drc => Data::Mesh(drc::read(bytes, opts, i)?),
    };
    if let Data::Mesh(m) = &data {
        if opts.allow_non_finite {
            m.validate_allowing_non_finite()?;
        } else {
            m.validate()?;
        }
    }
    Ok((data, info))
}

/// Reads a mesh of `format` from the whole file `bytes` (no sibling files).
///
/// # Errors
/// As [`read`]; [`IoError::Unsupported`] when the format holds no mesh.
pub fn read_mesh(
    bytes: &[u8],
    format: Format,
    opts: &ReadOptions,
) -> Result<(Mesh, ReadInfo), IoError> {
    match read(bytes, format, opts, &no_siblings)? {
        (Data::Mesh(m), info) => Ok((m, info)),
        _ => Err(IoError::unsupported(format!(
            "{} files hold no mesh",
            format.name()
        ))),
    }
}

fn check_f32_range(mesh: &Mesh) -> Result<(), IoError> {
    // 32-bit output: coordinates beyond f32's range would become infinities.
    if let Some(i) = mesh.vertices.iter().position(|&x| !(x as f32).is_finite()) {
        return Err(IoError::unsupported(format!(
            "vertex {} has coordinate {}, beyond the range of 32-bit floats",
            i / mesh.dim,
            mesh.vertices[i]
        )));
    }
    Ok(())
}

fn to_part(fill: impl FnOnce(&mut dyn Write) -> Result<(), IoError>) -> Result<Vec<Part>, IoError> {
    let mut bytes = Vec::new();
    fill(&mut bytes)?;
    Ok(vec![Part {
        extension: None,
        bytes,
    }])
}

/// Serialises `mesh` as `format`: the main file and any siblings (TetGen writes
/// `.node`, `.ele` and `.face`).
///
/// Voxels are written only by formats that hold them; attributes as [`keeps_attribute`] says.
///
/// # Errors
/// [`IoError::Invalid`] when `mesh` fails validation, [`IoError::Unsupported`] when the
/// format cannot represent something the mesh needs (an attribute name that is not
/// a PLY identifier, a mesh for a format that holds none).
pub fn write_mesh_parts(
    mesh: &Mesh,
    format: Format,
    opts: &WriteOptions,
) -> Result<Vec<Part>, IoError> {
    mesh.validate()?;
    if opts.float || format == Format::Stl {
        check_f32_range(mesh)?;
    }
    match format {
        Format::Obj => to_part(|w| obj::write(w, mesh, opts)),
        Format::Off => to_part(|w| off::write(w, mesh, opts)),
        Format::Stl => to_part(|w| stl::write(w, mesh, opts)),
        Format::Ply => to_part(|w| ply::write(w, mesh, opts)),
        Format::Medit => to_part(|w| medit::write(w, mesh, opts)),
        Format::Meshb => to_part(|w| medit::write_binary(w, mesh, opts)),
        Format::Msh => to_part(|w| msh::write(w, mesh, opts)),
        Format::Node => tetgen::write_node(mesh, opts),
        Format::Poly => to_part(|w| tetgen::write_poly(w, &tetgen::mesh_to_plc(mesh), opts)),
        Format::Drc => to_part(|w| drc::write(w, mesh, opts)),
        Format::Smesh | Format::Dmat | Format::Wire => Err(IoError::unsupported(format!(
            "a mesh cannot be written as {}",
            format.name()
        ))),
    }
}

/// Serialises any [`Data`] as `format`.
///
/// # Errors
/// As [`write_mesh_parts`]; [`IoError::Unsupported`] when the format holds another kind.
pub fn write_data(data: &Data, format: Format, opts: &WriteOptions) -> Result<Vec<Part>, IoError> {
    match (data, format) {
        (Data::Mesh(m), _) => write_mesh_parts(m, format, opts),
        (Data::Plc(p), Format::Poly) => to_part(|w| tetgen::write_poly(w, p, opts)),
        (Data::Wire(n), Format::Wire) => to_part(|w| wire::write(w, n, opts)),
        (Data::Matrix(m), Format::Dmat) => to_part(|w| dmat::write(w, m, opts)),
        _ => Err(IoError::unsupported(format!(
            "this data cannot be written as {}",
            format.name()
        ))),
    }
}

/// Writes `mesh` as a single-file `format` to `w`.
///
/// # Errors
/// As [`write_mesh_parts`]; [`IoError::Unsupported`] for multi-file formats (TetGen).
pub fn write_mesh(
    w: &mut dyn Write,
    mesh: &Mesh,
    format: Format,
    opts: &WriteOptions,
) -> Result<(), IoError> {
    let parts = write_mesh_parts(mesh, format, opts)?;
    if parts.len() != 1 {
        return Err(IoError::unsupported(format!(
            "{} writes several files; give an output path",
            format.name()
        )));
    }
    w.write_all(&parts[0].bytes)?;
    w.flush()?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_paths() {
        for &f in Format::all() {
            assert_eq!(Format::from_name(f.name()), Some(f));
            assert_eq!(Format::from_name(&f.name().to_uppercase()), Some(f));
        }
        assert_eq!(Format::from_path(Path::new("a/b.STL")), Some(Format::Stl));
        assert_eq!(Format::from_path(Path::new("x.Ply")), Some(Format::Ply));
        assert_eq!(Format::from_path(Path::new("x.msh")), Some(Format::Msh));
        assert_eq!(Format::from_path(Path::new("x.ele")), Some(Format::Node));
        assert_eq!(Format::from_path(Path::new("x.xyz")), None);
        assert_eq!(Format::from_path(Path::new("x")), None);
        assert!(Format::Ply.holds_attributes() && Format::Ply.holds_voxels());
        assert!(Format::Stl.has_binary() && !Format::Obj.has_binary());
    }

    #[test]
    fn sniffing() {
        assert_eq!(Format::sniff(b"ply\nformat ascii 1.0\n"), Some(Format::Ply));
        assert_eq!(
            Format::sniff(b"ply\r\nformat ascii 1.0\n"),
            Some(Format::Ply)
        );
        assert_eq!(Format::sniff(b"OFF\n3 1 0\n"), Some(Format::Off));
        assert_eq!(Format::sniff(b"# c\nCOFF 3 1 0\n"), Some(Format::Off));
        assert_eq!(Format::sniff(b"STOFF\n"), Some(Format::Off));
        assert_eq!(Format::sniff(b"CNOFF\n"), Some(Format::Off));
        assert_eq!(
            Format::sniff(b"solid x\n facet normal 0 0 1\n"),
            Some(Format::Stl)
        );
        assert_eq!(
            Format::sniff(b"\xEF\xBB\xBFv 0 0 0\r\nf 1 2 3\r\n"),
            Some(Format::Obj)
        );
        assert_eq!(Format::sniff(b"# hello\nvn 0 0 1\n"), Some(Format::Obj));
        let mut bin = vec![0u8; 84 + 50];
        bin[..5].copy_from_slice(b"solid");
        bin[80] = 1;
        assert_eq!(Format::sniff(&bin), Some(Format::Stl));
        assert_eq!(Format::sniff(b"\x00\x01\x02garbage"), None);
        assert_eq!(Format::sniff(b""), None);
    }

    #[test]
    fn empty_input_is_an_error_for_every_format() {
        for &f in Format::all() {
            let e = read(b"", f, &ReadOptions::default(), &no_siblings).unwrap_err();
            assert_eq!(e.to_string(), "empty file");
        }
    }
}

#[cfg(test)]
mod non_finite_tests {
    use super::*;

    /// Every mesh format accepts NaN/infinite coordinates only when asked to. Files are
    /// written with sentinel coordinates (12345.5, 23456.5) whose text or bytes are then
    /// replaced by NaN and infinity (writers refuse non-finite meshes).
    #[test]
    fn allow_non_finite_reads_them_back() {
        let mut m = Mesh::from_faces(
            3,
            vec![0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0],
            vec![0, 2, 1, 0, 1, 3, 1, 2, 3, 0, 3, 2],
            3,
        )
        .unwrap();
        m.vertices[4] = 12345.5;
        m.vertices[9] = 23456.5;
        let lenient = ReadOptions {
            allow_non_finite: true,
        };
        fn replace(b: &[u8], from: &[u8], to: &[u8]) -> Vec<u8> {
            let mut out = Vec::new();
            let mut i = 0;
            while i < b.len() {
                if b[i..].starts_with(from) {
                    out.extend_from_slice(to);
                    i += from.len();
                } else {
                    out.push(b[i]);
                    i += 1;
                }
            }
            out
        }
        for (format, ascii, float) in [
            (Format::Obj, true, false),
            (Format::Off, true, false),
            (Format::Ply, true, false),
            (Format::Ply, false, false),
            (Format::Stl, true, true),
            (Format::Stl, false, true),
            (Format::Msh, true, false),
            (Format::Msh, false, false),
            (Format::Medit, true, false),
            (Format::Meshb, false, false),
        ] {
            let opts = WriteOptions {
                ascii,
                float,
                ..WriteOptions::default()
            };
            let mut bytes = Vec::new();
            write_mesh(&mut bytes, &m, format, &opts).unwrap();
            let bytes = if ascii {
                let b = replace(&bytes, b"12345.5", b"nan");
                replace(&b, b"23456.5", b"inf")
            } else if float {
                let b = replace(&bytes, &12345.5f32.to_le_bytes(), &f32::NAN.to_le_bytes());
                replace(&b, &23456.5f32.to_le_bytes(), &f32::INFINITY.to_le_bytes())
            } else {
                let b = replace(&bytes, &12345.5f64.to_le_bytes(), &f64::NAN.to_le_bytes());
                replace(&b, &23456.5f64.to_le_bytes(), &f64::INFINITY.to_le_bytes())
            };
            assert!(
                read_mesh(&bytes, format, &ReadOptions::default()).is_err(),
                "{format} {ascii}: strict read accepted a NaN"
            );
            let (back, _) = read_mesh(&bytes, format, &lenient)
                .unwrap_or_else(|e| panic!("{format} {ascii}: {e}"));
            let nan = back.vertices.iter().filter(|x| x.is_nan()).count();
            let inf = back.vertices.iter().filter(|x| x.is_infinite()).count();
            assert!(
                nan >= 1 && inf >= 1,
                "{format} {ascii}: {:?}",
                back.vertices
            );
            assert_eq!(back.num_faces(), 4, "{format} {ascii}");
        }
    }
}
