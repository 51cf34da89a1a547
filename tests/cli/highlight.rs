//! `pymesh highlight KIND`: every kind on small hand-made meshes whose defects are
//! known by construction (so a fresh clone covers them), and on corpus files whose
//! defects MANIFEST.tsv records (skipped when the corpus is absent).

use std::path::{Path, PathBuf};

use pymesh_core::Mesh;
use serde_json::Value;

use crate::common::{corpus, ok, pymesh, read, report, s, tmp};

/// Writes `mesh` as ASCII PLY with the library.
fn write(dir: &Path, name: &str, mesh: &Mesh) -> PathBuf {
    let p = dir.join(name);
    let opts = pymesh_io::WriteOptions {
        ascii: true,
        ..Default::default()
    };
    let mut bytes = Vec::new();
    pymesh_io::write_mesh(&mut bytes, mesh, pymesh_io::Format::Ply, &opts).unwrap();
    std::fs::write(&p, bytes).unwrap();
    p
}

fn surface(vertices: &[f64], faces: &[u32]) -> Mesh {
    Mesh::from_faces(3, vertices.to_vec(), faces.to_vec(), 3).unwrap()
}

fn tets(vertices: &[f64], voxels: &[u32]) -> Mesh {
    Mesh {
        vertices: vertices.to_vec(),
        voxels: voxels.to_vec(),
        ..Mesh::empty(3)
    }
}

/// Runs `highlight KIND input -o out.ply --report -`; returns the output mesh and report.
fn run(kind: &str, input: &Path) -> (Mesh, Value) {
    let d = tmp();
    let o = d.path().join("out.ply");
    let out = pymesh()
        .args(["highlight", kind, s(input), "-o", s(&o), "--report", "-"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{kind} {}: {}",
        input.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    let r: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(r["command"], "highlight");
    assert_eq!(r["kind"], kind);
    (read(&o), r)
}

/// The attribute `name` read back from PLY, which names it by element and property
/// (`boundary_vertices` of the vertices reads back as `vertex_boundary_vertices`;
/// `vertex_manifold` is written as property `manifold` and reads back as itself).
fn attribute<'m>(m: &'m Mesh, name: &str) -> Option<&'m pymesh_core::Attribute> {
    m.attribute(name).or_else(|| {
        ["vertex", "face", "voxel"]
            .iter()
            .find_map(|d| m.attribute(&format!("{d}_{name}")))
    })
}

fn values(m: &Mesh, name: &str) -> Vec<f64> {
    attribute(m, name)
        .unwrap_or_else(|| panic!("no {name} in {:?}", m.attributes.keys()))
        .values
        .clone()
}

fn ones(v: &[f64]) -> usize {
    v.iter().filter(|&&x| x == 1.0).count()
}

/// Unit cube surface, outward.
const CUBE_V: [f64; 24] = [
    0., 0., 0., 1., 0., 0., 1., 1., 0., 0., 1., 0., 0., 0., 1., 1., 0., 1., 1., 1., 1., 0., 1., 1.,
];
const CUBE_F: [u32; 36] = [
    0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4, 1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0,
    4, 3, 4, 7,
];

#[test]
fn boundary_of_a_cube_without_one_side() {
    let d = tmp();
    // Without the two triangles of the side x = 0 (vertices 0, 3, 4, 7).
    let p = write(d.path(), "open.ply", &surface(&CUBE_V, &CUBE_F[..30]));
    let (m, r) = run("boundary-edges", &p);
    assert_eq!(r["num_boundary_edges"], 4);
    assert_eq!(r["num_boundary_loops"], 1);
    assert_eq!(r["num_boundary_vertices"], 4);
    assert_eq!(r["num_boundary_faces"], 4);
    assert_eq!(
        values(&m, "boundary_vertices"),
        vec![1., 0., 0., 1., 1., 0., 0., 1.]
    );
    let faces = values(&m, "boundary_faces");
    assert_eq!(ones(&faces), 4);
    for (i, f) in m.faces.chunks(3).enumerate() {
        let on_hole = f.iter().filter(|&&v| [0, 3, 4, 7].contains(&v)).count() == 2;
        assert_eq!(faces[i] == 1.0, on_hole, "face {i} {f:?}");
    }
    let (m, r) = run("boundary-vertices", &p);
    assert_eq!(ones(&values(&m, "boundary_vertices")), 4);
    assert!(attribute(&m, "boundary_faces").is_none());
    assert_eq!(r["num_boundary_edges"], 4);
    // Closed: nothing flagged.
    let c = write(d.path(), "cube.ply", &surface(&CUBE_V, &CUBE_F));
    let (m, r) = run("boundary-edges", &c);
    assert_eq!(r["num_boundary_edges"], 0);
    assert_eq!(ones(&values(&m, "boundary_vertices")), 0);
}

#[test]
fn degenerate_and_zero_area_faces() {
    let d = tmp();
    // 0: a fine triangle; 1: collinear points; 2: a repeated index; 3: two distinct
    // vertices at the same position; vertex 5 is in no face.
    let v = [
        0., 0., 0., 1., 0., 0., 2., 0., 0., 0., 1., 0., 0., 0., 0., 5., 5., 5.,
    ];
    let p = write(
        d.path(),
        "degen.ply",
        &surface(&v, &[0, 1, 3, 0, 1, 2, 1, 1, 3, 0, 4, 3]),
    );
    let (m, r) = run("degenerate-faces", &p);
    assert_eq!(values(&m, "degenerated_faces"), vec![0., 1., 1., 1.]);
    assert_eq!(values(&m, "degenerated"), vec![1., 1., 1., 1., 1., 0.]);
    assert_eq!(r["num_degenerated_faces"], 3);
    assert_eq!(r["num_combinatorial_degenerated_faces"], 1);
    assert_eq!(r["num_geometrical_degenerated_faces"], 2);
    assert_eq!(r["num_degenerated_vertices"], 5);
    // The same count as info --extended.
    let j = crate::common::info(&[s(&p), "--extended"]);
    assert_eq!(j["num_degenerated_faces"], 3);
    let (m, r) = run("zero-area-faces", &p);
    assert_eq!(values(&m, "zero_area_faces"), vec![0., 1., 1., 1.]);
    assert_eq!(values(&m, "zero_faces"), vec![1., 1., 1., 1., 1., 0.]);
    assert_eq!(r["num_zero_area_faces"], 3);
    assert_eq!(r["num_flagged_vertices"], 5);
    // Exact, not rounded: a sliver of area ~1e-17 is not zero.
    let p = write(
        d.path(),
        "sliver.ply",
        &surface(&[0., 0., 0., 1., 0., 0., 0.5, 1e-17, 0.], &[0, 1, 2]),
    );
    let (_, r) = run("zero-area-faces", &p);
    assert_eq!(r["num_zero_area_faces"], 0);
}

#[test]
fn non_manifold_vertex_and_edge() {
    let d = tmp();
    // A bowtie: two triangles sharing only vertex 0.
    let bowtie = surface(
        &[0., 0., 0., 1., 0., 0., 0., 1., 0., -1., 0., 0., 0., -1., 0.],
        &[0, 1, 2, 0, 3, 4],
    );
    let (m, r) = run("non-manifold", &write(d.path(), "bowtie.ply", &bowtie));
    assert_eq!(r["num_non_manifold_vertices"], 1);
    assert_eq!(r["num_non_manifold_edges"], 0);
    assert_eq!(values(&m, "vertex_manifold"), vec![0., 1., 1., 1., 1.]);
    assert_eq!(values(&m, "faces_adj_nonmanifold_vertex"), vec![1., 1.]);
    assert_eq!(values(&m, "faces_adj_nonmanifold_edge"), vec![0., 0.]);
    // A fin: three triangles on edge (0, 1), plus one away from it.
    let fin = surface(
        &[
            0., 0., 0., 1., 0., 0., 0., 1., 0., 0., -1., 0., 0., 0., 1., 5., 5., 5., 6., 5., 5.,
        ],
        &[0, 1, 2, 1, 0, 3, 0, 1, 4, 2, 6, 5],
    );
    let (m, r) = run("non-manifold", &write(d.path(), "fin.ply", &fin));
    assert_eq!(r["num_non_manifold_edges"], 1);
    assert_eq!(r["num_faces_adj_nonmanifold_edge"], 3);
    assert_eq!(
        values(&m, "faces_adj_nonmanifold_edge"),
        vec![1., 1., 1., 0.]
    );
    let em = attribute(&m, "edge_manifold").unwrap();
    assert_eq!(em.width, 3);
    assert_eq!(
        em.values,
        vec![0., 1., 1., 0., 1., 1., 0., 1., 1., 1., 1., 1.]
    );
}

#[test]
fn non_oriented_edges_of_a_flipped_face() {
    let d = tmp();
    let mut f = CUBE_F;
    f.swap(0, 1); // face (0, 2, 1) becomes (2, 0, 1): reversed
    let (m, r) = run(
        "non-oriented-edges",
        &write(d.path(), "flip.ply", &surface(&CUBE_V, &f)),
    );
    assert_eq!(r["num_non_oriented_edges"], 3);
    assert_eq!(r["num_flagged_vertices"], 3);
    assert_eq!(
        values(&m, "non_oriented"),
        vec![1., 1., 1., 0., 0., 0., 0., 0.]
    );
    // Boundary edges are not non-oriented (PyMesh's script flags them; see the docs).
    let (_, r) = run(
        "non-oriented-edges",
        &write(d.path(), "open.ply", &surface(&CUBE_V, &CUBE_F[..30])),
    );
    assert_eq!(r["num_non_oriented_edges"], 0);
}

#[test]
fn tet_orientation_signs() {
    let d = tmp();
    let v = [0., 0., 0., 1., 0., 0., 0., 1., 0., 0., 0., 1., 1., 1., 0.];
    // positive, inverted (two vertices swapped), flat (vertex 4 in the plane z = 0).
    let p = write(
        d.path(),
        "t.ply",
        &tets(&v, &[0, 1, 2, 3, 1, 0, 2, 3, 0, 1, 2, 4]),
    );
    let (m, r) = run("inverted-tets", &p);
    assert_eq!(values(&m, "orientation"), vec![1., -1., 0.]);
    assert_eq!(r["num_positive_tets"], 1);
    assert_eq!(r["num_inverted_tets"], 1);
    assert_eq!(r["num_degenerated_tets"], 1);
    // The same counts as info --extended.
    let j = crate::common::info(&[s(&p), "--extended"]);
    assert_eq!(j["num_inverted_tets"], 1);
}

#[test]
fn delaunay_classification() {
    let d = tmp();
    // Two tets on the face (0, 1, 2), apex 3 above; apex 4 below, far (both strictly
    // Delaunay) or just under the face (inside the other's circumsphere: neither).
    let base = [0., 0., 0., 1., 0., 0., 0., 1., 0., 0.2, 0.2, 1.];
    for (apex, want) in [([0.2, 0.2, -1.], 1.0), ([0.3, 0.3, -0.01], -1.0)] {
        let mut v = base.to_vec();
        v.extend(apex);
        let p = write(d.path(), "pair.ply", &tets(&v, &[0, 1, 2, 3, 0, 2, 1, 4]));
        let (m, r) = run("delaunay", &p);
        assert_eq!(values(&m, "delaunay"), vec![want, want], "{apex:?}");
        let key = if want > 0.0 {
            "percent_strictly_delaunay"
        } else {
            "percent_not_delaunay"
        };
        assert_eq!(r[key], 100.0);
    }
    // A box grid: the 8 corners of each cell are cospherical and no other grid point
    // is inside their sphere, so every tet is Delaunay, cospherical with a neighbour
    // in its own cell.
    let grid = d.path().join("grid.ply");
    ok(&["generate", "box", "--num-samples", "2", "-o", s(&grid)]);
    let (m, r) = run("delaunay", &grid);
    assert_eq!(r["num_cospherical"], 48);
    assert_eq!(r["num_not_delaunay"], 0);
    assert_eq!(r["percent_cospherical"], 100.0);
    assert_eq!(values(&m, "delaunay"), vec![0.0; 48]);
}

#[test]
fn kinds_that_need_tets_say_so() {
    let d = tmp();
    let c = write(d.path(), "cube.ply", &surface(&CUBE_V, &CUBE_F));
    let o = d.path().join("o.ply");
    for kind in ["delaunay", "inverted-tets"] {
        let out = pymesh()
            .args(["highlight", kind, s(&c), "-o", s(&o)])
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2));
        let err = String::from_utf8(out.stderr).unwrap();
        assert!(err.contains("needs tets; this mesh has no voxels"), "{err}");
    }
    assert!(!o.exists());
}

#[test]
fn self_intersections_flag_the_intersecting_faces() {
    let d = tmp();
    // A unit cube and a copy shifted by (0.5, 0.5, 0.5): the copy's three faces at
    // x, y, z = 0.5 (two triangles each) cross the cube, as do the cube's three faces
    // at 1; the far faces of both stay clear.
    let mut v = CUBE_V.to_vec();
    v.extend(CUBE_V.iter().map(|x| x + 0.5));
    let mut f = CUBE_F.to_vec();
    f.extend(CUBE_F.iter().map(|i| i + 8));
    let c = write(d.path(), "two.ply", &surface(&v, &f));
    let o = d.path().join("o.ply");
    let r = report(&["highlight", "self-intersections", s(&c), "-o", s(&o)]);
    let pairs = r["num_self_intersections"].as_u64().unwrap();
    assert!(pairs > 0);
    assert_eq!(r["num_self_intersecting_faces"], 12);
    assert_eq!(r["num_coplanar_intersecting_faces"], 0);
    let m = read(&o);
    let flag = &m.attribute("face_is_self_intersecting").unwrap().values;
    let first = &m.attribute("face_intersecting_faces").unwrap().values;
    for (i, (&x, &p)) in flag.iter().zip(first).enumerate() {
        // The crossing faces: the cube's at x, y or z = 1, the copy's at 0.5.
        let face = &f[3 * i..3 * i + 3];
        let on = |k: usize, val: f64| face.iter().all(|&j| v[3 * j as usize + k] == val);
        let crossing = if i < 12 {
            (0..3).any(|k| on(k, 1.0))
        } else {
            (0..3).any(|k| on(k, 0.5))
        };
        assert_eq!(x, if crossing { 1.0 } else { 0.0 }, "face {i}");
        assert_eq!(p > 0.0, crossing);
        assert!(p <= pairs as f64);
    }
    // A clean cube: nothing flagged.
    let c = write(d.path(), "cube.ply", &surface(&CUBE_V, &CUBE_F));
    let r = report(&["highlight", "self-intersections", s(&c), "-o", s(&o)]);
    assert_eq!(r["num_self_intersections"], 0);
    assert_eq!(r["num_self_intersecting_faces"], 0);
}

/// A highlight kind, a corpus file and the report counts MANIFEST.tsv implies.
type Case = (&'static str, &'static str, &'static [(&'static str, u64)]);

/// Corpus files whose defects MANIFEST.tsv records, with the counts it gives.
#[test]
fn corpus_defects_match_the_manifest() {
    let Some(dir) = corpus() else { return };
    let cases: &[Case] = &[
        // "open (56 boundary edges); manifold"
        (
            "boundary-edges",
            "surface_dirty/camelhead.off",
            &[("num_boundary_edges", 56)],
        ),
        // "open (223 boundary edges)"
        (
            "boundary-edges",
            "surface_dirty/stanford_bunny.obj",
            &[("num_boundary_edges", 223)],
        ),
        (
            "boundary-vertices",
            "surface_dirty/camelhead.off",
            &[("num_boundary_edges", 56)],
        ),
        // "NON-MANIFOLD (78 edges, 0 vertices)"
        (
            "non-manifold",
            "surface_dirty/thingi10k_138207.stl",
            &[
                ("num_non_manifold_edges", 78),
                ("num_non_manifold_vertices", 0),
            ],
        ),
        // "NON-MANIFOLD (0 edges, 5 vertices)"
        (
            "non-manifold",
            "surface_dirty/cgal_fused_vertices.off",
            &[
                ("num_non_manifold_edges", 0),
                ("num_non_manifold_vertices", 5),
            ],
        ),
        // "NON-MANIFOLD (0 edges, 33 vertices)"
        (
            "non-manifold",
            "stl/angle_block_binary_solid_header.STL",
            &[("num_non_manifold_vertices", 33)],
        ),
        // "every face degenerate", 7 faces
        (
            "degenerate-faces",
            "surface_dirty/cgal_all_degen.off",
            &[("num_degenerated_faces", 7)],
        ),
        // "10 faces with repeated index; 2 zero-area faces"
        (
            "degenerate-faces",
            "surface_dirty/thingi10k_68254.stl",
            &[
                ("num_combinatorial_degenerated_faces", 10),
                ("num_geometrical_degenerated_faces", 2),
            ],
        ),
        // "7 zero-area faces"
        (
            "zero-area-faces",
            "surface_dirty/cgal_all_degen.off",
            &[("num_zero_area_faces", 7)],
        ),
        (
            "zero-area-faces",
            "surface_dirty/cgal_fused_vertices.off",
            &[("num_zero_area_faces", 7)],
        ),
        // "INCONSISTENT ORIENTATION (3 edges)"
        (
            "non-oriented-edges",
            "surface_clean/schonhardt.off",
            &[("num_non_oriented_edges", 3)],
        ),
        // "INCONSISTENT ORIENTATION (12 edges)"
        (
            "non-oriented-edges",
            "stl/multibody_ascii.stl",
            &[("num_non_oriented_edges", 12)],
        ),
        // "tets: 34055 positive, 0 negative, 0 zero volume"
        (
            "inverted-tets",
            "volume/bunny_tet.mesh",
            &[
                ("num_positive_tets", 34055),
                ("num_inverted_tets", 0),
                ("num_degenerated_tets", 0),
            ],
        ),
        // "tets: 80 positive, 0 negative, 0 zero volume"
        (
            "inverted-tets",
            "volume/tetgen_example.2.node",
            &[("num_positive_tets", 80), ("num_inverted_tets", 0)],
        ),
    ];
    for (kind, file, want) in cases {
        let (m, r) = run(kind, &dir.join(file));
        for (key, n) in *want {
            assert_eq!(r[*key].as_u64(), Some(*n), "{kind} {file}: {key}");
        }
        // The flags agree with the counts.
        let flagged = match *kind {
            "boundary-edges" | "boundary-vertices" => {
                Some(("boundary_vertices", "num_boundary_vertices"))
            }
            "degenerate-faces" => Some(("degenerated_faces", "num_degenerated_faces")),
            "zero-area-faces" => Some(("zero_area_faces", "num_zero_area_faces")),
            "non-oriented-edges" => Some(("non_oriented", "num_flagged_vertices")),
            _ => None,
        };
        if let Some((attr, key)) = flagged {
            assert_eq!(
                Some(ones(&values(&m, attr)) as u64),
                r[key].as_u64(),
                "{file}"
            );
        }
    }
    // Delaunay on a tet mesh: the classes partition the tets; TetGen's example output
    // is Delaunay (checked independently with exact rational arithmetic).
    let (m, r) = run("delaunay", &dir.join("volume/tetgen_example.2.node"));
    let v = values(&m, "delaunay");
    assert_eq!(v.len(), 80);
    assert_eq!(r["num_not_delaunay"], 0);
    let n = |k: &str| r[k].as_u64().unwrap();
    assert_eq!(
        n("num_strictly_delaunay") + n("num_cospherical") + n("num_not_delaunay"),
        80
    );
    assert_eq!(ones(&v) as u64, n("num_strictly_delaunay"));
}
