//! `--help` of every command, snapshotted: the CLI's documentation is reviewed like code.

use crate::common::pymesh;

/// Every command path; `every_command_is_listed` keeps this list complete.
const COMMANDS: &[&[&str]] = &[
    &[],
    &["generate"],
    &["generate", "box"],
    &["generate", "icosphere"],
    &["generate", "cylinder"],
    &["generate", "tube"],
    &["generate", "tetrahedron"],
    &["generate", "dodecahedron"],
    &["info"],
    &["check"],
    &["convert"],
    &["attribute"],
    &["highlight"],
    &["remove-nan"],
    &["remove-isolated-vertices"],
    &["remove-duplicated-vertices"],
    &["remove-duplicated-faces"],
    &["separate"],
    &["merge"],
    &["submesh"],
    &["tet-boundary"],
    &["transform"],
    &["collapse"],
    &["split"],
    &["fix"],
    &["remesh"],
    &["remove-degenerated-triangles"],
    &["remove-obtuse-triangles"],
    &["subdivide"],
    &["quad-to-tri"],
    &["hex-to-tet"],
    &["tet-to-hex"],
    &["self-intersections"],
    &["resolve-self-intersection"],
    &["boolean"],
    &["csg"],
    &["self-union"],
    &["outer-hull"],
    &["cells"],
    &["minkowski"],
    &["offset"],
    &["hull"],
    &["assemble"],
    &["solve"],
    &["geodesic"],
    &["smooth"],
    &["triangulate"],
    &["tetrahedralize"],
    &["retriangulate"],
    &["wire"],
    &["wire", "info"],
    &["wire", "trim"],
    &["wire", "scale"],
    &["wire", "center"],
    &["wire", "symmetry"],
    &["wire", "from-mesh"],
    &["inflate"],
    &["tile"],
    &["winding"],
    &["distance"],
    &["slice"],
    &["diff"],
    &["completions"],
    &["man"],
];

fn help(path: &[&str]) -> String {
    let out = pymesh().args(path).arg("--help").output().unwrap();
    assert!(out.status.success(), "{path:?} --help");
    String::from_utf8(out.stdout).unwrap()
}

#[test]
fn help_snapshots() {
    for path in COMMANDS {
        let name = if path.is_empty() {
            "pymesh".to_string()
        } else {
            format!("pymesh_{}", path.join("_"))
        };
        let text = help(path);
        if !path.is_empty() && !["completions", "man"].contains(&path[0]) && path != &["generate"] {
            assert!(text.contains("Examples:"), "{name} --help shows examples");
        }
        insta::assert_snapshot!(name, text);
    }
}

/// Subcommand names listed under "Commands:" in a help text.
fn listed(text: &str) -> Vec<String> {
    text.lines()
        .skip_while(|l| !l.starts_with("Commands:"))
        .skip(1)
        .take_while(|l| l.starts_with("  ") || l.is_empty())
        .filter(|l| l.len() > 2 && !l[2..].starts_with(' '))
        .filter_map(|l| l.split_whitespace().next().map(str::to_string))
        .filter(|n| n != "help")
        .collect()
}

#[test]
fn every_command_is_listed() {
    for parent in [&[][..], &["generate"][..], &["wire"][..]] {
        for name in listed(&help(parent)) {
            let mut path = parent.to_vec();
            path.push(name.as_str());
            assert!(
                COMMANDS.contains(&path.as_slice()),
                "{path:?} missing from COMMANDS"
            );
        }
    }
}
