//! Bad input: exit 2, one line `pymesh: error: file[:line]: why`, never a panic,
//! never a partial output.

use std::time::{Duration, Instant};

use crate::common::{fixture, ok, pymesh, s, tmp};

#[test]
fn broken_fixtures_pin_their_messages() {
    let dir = fixture("broken");
    let mut names: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    names.sort();
    let mut lines = Vec::new();
    for name in names {
        let start = Instant::now();
        let out = pymesh()
            .current_dir(&dir)
            .args(["info", &name])
            .output()
            .unwrap();
        assert!(
            start.elapsed() < Duration::from_secs(1),
            "{name} took {:?}",
            start.elapsed()
        );
        assert_eq!(out.status.code(), Some(2), "{name}");
        let err = String::from_utf8(out.stderr).unwrap();
        assert_eq!(err.lines().count(), 1, "{name}: {err}");
        assert!(err.starts_with(&format!("pymesh: error: {name}")), "{err}");
        assert!(out.stdout.is_empty());
        lines.push(err.trim_end().to_string());
    }
    insta::assert_snapshot!("broken_fixture_errors", lines.join("\n"));
}

#[test]
fn failed_write_leaves_nothing() {
    let d = tmp();
    let target = d.path().join("keep.obj");
    std::fs::write(&target, "precious").unwrap();
    let out = pymesh()
        .args(["convert", s(&fixture("broken/nan.off")), "-o", s(&target)])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(std::fs::read_to_string(&target).unwrap(), "precious");
    let leftovers: Vec<_> = std::fs::read_dir(d.path()).unwrap().collect();
    assert_eq!(leftovers.len(), 1, "no temporary file left behind");
}

#[test]
fn usage_errors_exit_2() {
    pymesh().args(["info"]).assert().code(2);
    pymesh().args(["frobnicate"]).assert().code(2);
    pymesh().args(["generate", "box"]).assert().code(2); // -o is required
    let d = tmp();
    let out = pymesh()
        .args(["generate", "box", "-o", "-"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("needs --format"));
    let out = pymesh()
        .args([
            "convert",
            s(&fixture("surface/square.obj")),
            "-o",
            s(&d.path().join("x.xyz")),
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    pymesh()
        .args(["info", "-"])
        .write_stdin("garbage that is no mesh")
        .assert()
        .code(2);
    pymesh()
        .args(["info", s(&d.path().join("missing.obj"))])
        .assert()
        .code(2);
    ok(&["--version"]);
}

#[test]
fn report_to_stdout_with_the_mesh_on_stdout_writes_nothing() {
    let cube = fixture("surface").join("square.obj");
    for args in [
        vec![
            "convert",
            s(&cube),
            "-o",
            "-",
            "--format",
            "ply",
            "--report",
            "-",
        ],
        vec![
            "generate", "box", "-o", "-", "--format", "ply", "--report", "-",
        ],
    ] {
        let out = pymesh().args(&args).output().unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(out.stdout.is_empty(), "{args:?} wrote to stdout");
        let err = String::from_utf8(out.stderr).unwrap();
        assert!(
            err.contains("--report - needs the mesh to go to a file"),
            "{err}"
        );
    }
}
