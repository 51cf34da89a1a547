//! Where meshes come from and go to: paths or `-`, format resolution (override,
//! extension, content sniffing), atomic writes.

use std::fs::File;
use std::io::{BufWriter, IsTerminal, Read, Write};
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, anyhow, bail};
use pymesh_core::Mesh;
use pymesh_io::{
    Data, Format, IoError, Kind, MshVersion, Part, ReadInfo, ReadOptions, WriteOptions,
};

use crate::cli::OutputArgs;
use crate::mapped::{Bytes, read_file};

/// A mesh read from a file or stdin.
pub struct Loaded {
    /// The mesh.
    pub mesh: Mesh,
    /// The path as given (`-` for stdin).
    pub path: String,
}

/// Any data read from a file or stdin (mesh, PLC, wire network, matrix).
pub struct LoadedData {
    /// The data.
    pub data: Data,
    /// What the reader did.
    pub info: ReadInfo,
    /// The path as given (`-` for stdin).
    pub path: String,
    /// The format it was read as.
    pub format: Format,
}

fn is_stdio(p: &Path) -> bool {
    p.as_os_str() == "-"
}

fn format_names() -> String {
    Format::all()
        .iter()
        .map(|f| f.name())
        .collect::<Vec<_>>()
        .join(", ")
}

fn parse_format(name: &str) -> Result<Format> {
    Format::from_name(name)
        .ok_or_else(|| anyhow!("unknown format '{name}' (known: {})", format_names()))
}

/// Reads the mesh in `path` (`-` = stdin); see [`read_data`].
///
/// # Errors
/// As [`read_data`], and when the file holds no mesh (a PLC, a wire network, a matrix).
pub fn read_input(path: &Path, format: Option<&str>) -> Result<Loaded> {
    let l = read_data(path, format)?;
    match l.data {
        Data::Mesh(mesh) => Ok(Loaded { mesh, path: l.path }),
        _ => bail!(
            "{}: a {} file holds a {}, not a mesh",
            l.path,
            l.format,
            kind_name(l.format.kind())
        ),
    }
}

/// What a kind of data is called in messages.
pub fn kind_name(k: Kind) -> &'static str {
    match k {
        Kind::Mesh => "mesh",
        Kind::Plc => "piecewise linear complex",
        Kind::Wire => "wire network",
        Kind::Matrix => "matrix",
    }
}

/// Reads `path` (`-` = stdin) in `format` if given, else by extension, else (stdin)
/// by sniffing its content. Formats made of several files (TetGen's `.node`, `.ele`,
/// `.face`) read the siblings beside the path; naming any of them reads the set.
///
/// Errors name the file and, for text formats, the line: `a.obj:12: ...`.
pub fn read_data(path: &Path, format: Option<&str>) -> Result<LoadedData> {
    read_data_with(path, format, &ReadOptions::default())
}

/// [`read_data`] with reader options (`remove-nan` reads non-finite coordinates).
pub fn read_data_with(path: &Path, format: Option<&str>, opts: &ReadOptions) -> Result<LoadedData> {
    let shown = path.display().to_string();
    let stdin = is_stdio(path);
    let mut bytes = if stdin {
        let mut buf = Vec::new();
        std::io::stdin()
            .lock()
            .read_to_end(&mut buf)
            .context("<stdin>: cannot read")?;
        Bytes::Owned(buf)
    } else {
        read_file(path).map_err(|e| anyhow!("{shown}: cannot read: {e}"))?
    };
    let format = match format {
        Some(name) => parse_format(name)?,
        None if stdin => Format::sniff(&bytes).ok_or_else(|| {
            anyhow!(
                "<stdin>: cannot tell the format from the content; give --input-format ({})",
                format_names()
            )
        })?,
        None => Format::from_path(path).ok_or_else(|| {
            anyhow!(
                "{shown}: cannot tell the format from the extension; give --input-format ({})",
                format_names()
            )
        })?,
    };
    let mut name = if stdin {
        "<stdin>".to_string()
    } else {
        shown.clone()
    };
    // TetGen: `x.ele` or `x.face` names the set whose main file is `x.node`.
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    if format == Format::Node && !stdin && matches!(ext.as_deref(), Some("ele" | "face")) {
        let node = path.with_extension("node");
        bytes = read_file(&node).map_err(|e| anyhow!("{}: cannot read: {e}", node.display()))?;
        name = node.display().to_string();
    }
    let base = path.to_path_buf();
    let siblings = |e: &str| -> Option<Vec<u8>> {
        if stdin {
            return None;
        }
        std::fs::read(base.with_extension(e)).ok()
    };
    let (data, info) =
        pymesh_io::read(&bytes, format, opts, &siblings).map_err(|e| located(&name, e))?;
    Ok(LoadedData {
        data,
        info,
        path: shown,
        format,
    })
}

/// `file:line: what` for text formats, `file: byte N: what` for binary ones.
/// Errors in a sibling name the sibling: `x.ele:3: ...`.
fn located(name: &str, e: IoError) -> anyhow::Error {
    match e {
        IoError::Parse { line, msg } => anyhow!("{name}:{line}: {msg}"),
        IoError::Sibling { ext, source } => {
            let sibling = Path::new(name).with_extension(ext);
            located(&sibling.display().to_string(), *source)
        }
        other => anyhow!("{name}: {other}"),
    }
}

/// A resolved output: destination, format, encoding.
pub struct OutputPlan {
    /// Destination (`-` = stdout).
    pub path: PathBuf,
    /// Format to write.
    pub format: Format,
    /// Writer options.
    pub options: WriteOptions,
}

impl OutputPlan {
    /// Resolves `--output`/`--format`, falling back to `default` (the input's format) for stdout.
    pub fn new(out: &OutputArgs, default: Option<Format>) -> Result<Self> {
        let format = match &out.format {
            Some(name) => parse_format(name)?,
            None if is_stdio(&out.output) => default
                .ok_or_else(|| anyhow!("writing to stdout needs --format ({})", format_names()))?,
            None => Format::from_path(&out.output).ok_or_else(|| {
                anyhow!(
                    "{}: cannot tell the output format from the extension; give --format ({})",
                    out.output.display(),
                    format_names()
                )
            })?,
        };
        Ok(OutputPlan {
            path: out.output.clone(),
            format,
            options: WriteOptions {
                ascii: out.ascii,
                float: out.float,
                quantization: out.quantization,
                msh_version: match out.msh_version.as_str() {
                    "2.2" => MshVersion::V22,
                    "4.1" => MshVersion::V41,
                    other => bail!("--msh-version must be 2.2 or 4.1, not {other}"),
                },
            },
        })
    }

    /// The encoding that will be written, for reports.
    pub fn encoding(&self) -> &'static str {
        if self.format.is_binary_only() {
            return "binary";
        }
        match (self.format.has_binary(), self.options.ascii, self.format) {
            (true, false, Format::Ply) => "binary_little_endian",
            (true, false, _) => "binary",
            _ => "ascii",
        }
    }

    /// Drops what the output format cannot hold (voxels, attributes) and says what.
    pub fn fit(&self, mesh: &mut Mesh) -> Vec<String> {
        let mut dropped = Vec::new();
        if !self.format.holds_voxels() && !mesh.voxels.is_empty() {
            dropped.push(format!("{} voxels", mesh.num_voxels()));
            mesh.voxels.clear();
            mesh.attributes
                .retain(|_, a| a.domain != pymesh_core::Domain::Voxel);
        }
        let lost: Vec<String> = mesh
            .attributes
            .keys()
            .filter(|k| !pymesh_io::keeps_attribute(self.format, mesh, k))
            .cloned()
            .collect();
        for k in lost {
            mesh.attributes.remove(&k);
            dropped.push(format!("attribute {k}"));
        }
        dropped
    }

    /// Whether the mesh goes to stdout.
    pub fn is_stdout(&self) -> bool {
        is_stdio(&self.path)
    }

    /// Writes the mesh: to stdout in one piece, or atomically to file(s).
    pub fn write(&self, mesh: &Mesh) -> Result<()> {
        let parts = pymesh_io::write_mesh_parts(mesh, self.format, &self.options)
            .map_err(|e| anyhow!("cannot write {}: {e}", self.format))?;
        self.write_parts(parts)
    }

    /// Writes any data (mesh, PLC, wire network, matrix).
    pub fn write_data(&self, data: &Data) -> Result<()> {
        let parts = pymesh_io::write_data(data, self.format, &self.options)
            .map_err(|e| anyhow!("cannot write {}: {e}", self.format))?;
        self.write_parts(parts)
    }

    /// Writes serialised parts: the main one to the output, siblings beside it
    /// (`<base>.<ext>`); files are written atomically, all or none.
    fn write_parts(&self, parts: Vec<Part>) -> Result<()> {
        if self.is_stdout() {
            anyhow::ensure!(
                parts.len() == 1,
                "{} writes several files; give -o PATH",
                self.format
            );
            let stdout = std::io::stdout();
            if self.encoding() != "ascii" && stdout.is_terminal() {
                bail!(
                    "refusing to write binary {} to a terminal; use --ascii or -o FILE",
                    self.format.name().to_uppercase()
                );
            }
            let mut lock = stdout.lock();
            lock.write_all(&parts[0].bytes)?;
            lock.flush()?;
            return Ok(());
        }
        let files: Vec<(PathBuf, &[u8])> = parts
            .iter()
            .map(|p| match p.extension {
                None => (self.path.clone(), p.bytes.as_slice()),
                Some(e) => (self.path.with_extension(e), p.bytes.as_slice()),
            })
            .collect();
        write_files_atomically(&files)
    }
}

/// Removes the temporary file unless the write was committed.
struct TempGuard {
    path: PathBuf,
    armed: bool,
}

impl TempGuard {
    /// The file was renamed into place: keep it.
    fn disarm(mut self) {
        self.armed = false;
    }
}

impl Drop for TempGuard {
    fn drop(&mut self) {
        if self.armed {
            let _ = std::fs::remove_file(&self.path);
        }
    }
}

/// Writes several files all-or-none: each goes to a temporary sibling first; only
/// when all are complete are they renamed into place.
pub fn write_files_atomically(files: &[(PathBuf, &[u8])]) -> Result<()> {
    let mut staged = Vec::new();
    for (path, bytes) in files {
        let (tmp, guard) = stage(path, |w| Ok(w.write_all(bytes)?))?;
        staged.push((tmp, path, guard));
    }
    for (tmp, path, guard) in staged {
        std::fs::rename(&tmp, path)
            .map_err(|e| anyhow!("{}: cannot write: {e}", path.display()))?;
        guard.disarm();
    }
    Ok(())
}

/// Writes `path` through `fill` into a temporary sibling, then renames it into place;
/// on any failure the temporary file is removed and `path` is untouched.
pub fn write_atomically(
    path: &Path,
    fill: impl FnOnce(&mut dyn Write) -> Result<()>,
) -> Result<()> {
    let (tmp, guard) = stage(path, fill)?;
    std::fs::rename(&tmp, path).map_err(|e| anyhow!("{}: cannot write: {e}", path.display()))?;
    guard.disarm();
    Ok(())
}

/// Fills a temporary file beside `path`; the guard removes it unless disarmed.
fn stage(
    path: &Path,
    fill: impl FnOnce(&mut dyn Write) -> Result<()>,
) -> Result<(PathBuf, TempGuard)> {
    let shown = path.display();
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let name = path
        .file_name()
        .ok_or_else(|| anyhow!("{shown}: not a file path"))?
        .to_string_lossy()
        .into_owned();
    let tmp = dir.join(format!(".{name}.pymesh-{}.tmp", std::process::id()));
    let file = File::create(&tmp).map_err(|e| anyhow!("{shown}: cannot write: {e}"))?;
    let guard = TempGuard {
        path: tmp.clone(),
        armed: true,
    };
    let mut w = BufWriter::with_capacity(1 << 20, file);
    fill(&mut w).map_err(|e| anyhow!("{shown}: {e:#}"))?;
    w.flush()
        .map_err(|e| anyhow!("{shown}: cannot write: {e}"))?;
    drop(w);
    Ok((tmp, guard))
}
