//! Shared helpers: the binary, temp dirs, fixtures, the corpus.

use std::path::{Path, PathBuf};

use assert_cmd::Command;
use serde_json::Value;

/// A `pymesh` command.
pub fn pymesh() -> Command {
    Command::cargo_bin("pymesh").expect("binary built")
}

/// The repository root.
pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// A file under `fixtures/`.
pub fn fixture(rel: &str) -> PathBuf {
    root().join("fixtures").join(rel)
}

/// `../shared/corpus`, when present (a fresh clone has none: tests then skip).
pub fn corpus() -> Option<PathBuf> {
    let dir = std::env::var_os("PYMESH_CORPUS")
        .map(PathBuf::from)
        .unwrap_or_else(|| root().join("../shared/corpus"));
    if dir.join("MANIFEST.tsv").is_file() {
        Some(dir)
    } else {
        eprintln!("corpus not found at {}; skipping", dir.display());
        None
    }
}

/// Runs `pymesh info ARGS` and parses its JSON.
pub fn info(args: &[&str]) -> Value {
    let out = pymesh().arg("info").args(args).output().unwrap();
    assert!(
        out.status.success(),
        "info {args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("info prints JSON")
}

/// Runs `pymesh ARGS --report -` (which must succeed, the mesh going to a file) and
/// parses the report.
pub fn report(args: &[&str]) -> Value {
    let out = pymesh()
        .args(args)
        .args(["--report", "-"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("the report is JSON")
}

/// Runs a pymesh command that must succeed.
pub fn ok(args: &[&str]) {
    let out = pymesh().args(args).output().unwrap();
    assert!(
        out.status.success(),
        "pymesh {args:?} failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// Reads a mesh file with the library, as the tests' independent check of outputs.
pub fn read(path: &Path) -> pymesh_core::Mesh {
    let bytes = std::fs::read(path).unwrap();
    let format = pymesh_io::Format::from_path(path).unwrap();
    pymesh_io::read_mesh(&bytes, format, &Default::default())
        .unwrap()
        .0
}

/// A temporary directory.
pub fn tmp() -> tempfile::TempDir {
    tempfile::tempdir().unwrap()
}

/// `path` as &str.
pub fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// Signed volume of a closed triangle mesh.
pub fn volume(m: &pymesh_core::Mesh) -> f64 {
    m.faces
        .chunks(3)
        .map(|f| {
            let p = |i: usize| {
                let v = f[i] as usize * 3;
                [m.vertices[v], m.vertices[v + 1], m.vertices[v + 2]]
            };
            let (a, b, c) = (p(0), p(1), p(2));
            (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
                + a[2] * (b[0] * c[1] - b[1] * c[0]))
                / 6.0
        })
        .sum()
}
