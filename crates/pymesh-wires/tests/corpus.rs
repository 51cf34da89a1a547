//! PyMesh's wire oracles (reference pymesh-anchor.md §3.1, §3.2, §4) on the corpus
//! patterns, and the validity of every inflation (closed, manifold, oriented, free of
//! self-intersections by the exact detector). Skipped when ../shared/corpus is absent.

use std::path::PathBuf;

use pymesh_core::Mesh;
use pymesh_core::topology::EdgeTable;
use pymesh_wires::parameters::{OrbitType, Parameters, ThicknessType, layout};
use pymesh_wires::symmetry::count;
use pymesh_wires::tile::{tile_with_guide_bbox, tile_with_guide_mesh};
use pymesh_wires::{InflateOptions, Network, Thickness, compute_symmetry_orbits, inflate};

fn corpus() -> Option<PathBuf> {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../../shared/corpus");
    if p.is_dir() {
        Some(p)
    } else {
        eprintln!("skipping: ../shared/corpus not found");
        None
    }
}

fn read(name: &str) -> Option<Network> {
    let path = corpus()?.join("wire").join(name);
    let bytes = std::fs::read(path).unwrap();
    let (data, _) = pymesh_io::read(
        &bytes,
        pymesh_io::Format::Wire,
        &Default::default(),
        &|_: &str| None,
    )
    .unwrap();
    match data {
        pymesh_io::Data::Wire(w) => Some(Network::from_wire(w).unwrap()),
        _ => unreachable!(),
    }
}

fn read_mesh(rel: &str) -> Option<Mesh> {
    let path = corpus()?.join(rel);
    let bytes = std::fs::read(&path).unwrap();
    let f = pymesh_io::Format::from_path(&path).unwrap();
    Some(
        pymesh_io::read_mesh(&bytes, f, &Default::default())
            .unwrap()
            .0,
    )
}

/// Closed, edge-manifold, oriented, vertex-manifold and without self-intersections.
fn assert_valid(m: &Mesh, what: &str) {
    let t = EdgeTable::new(m);
    assert!(t.boundary_edges().is_empty(), "{what}: not closed");
    assert!(t.is_edge_manifold(), "{what}: not edge-manifold");
    assert!(t.is_oriented(), "{what}: not oriented");
    assert!(vertex_manifold(m), "{what}: not vertex-manifold");
    let si = pymesh_boolean::detect_self_intersection(m).unwrap();
    assert!(
        si.pairs.is_empty(),
        "{what}: {} self-intersecting pairs",
        si.pairs.len()
    );
    assert!(
        si.degenerate.is_empty(),
        "{what}: {} degenerate faces",
        si.degenerate.len()
    );
    assert!(
        pymesh_core::geometry::enclosed_volume(m) > 0.0,
        "{what}: inside out"
    );
}

/// Each vertex's faces form one fan (its link is a single cycle).
fn vertex_manifold(m: &Mesh) -> bool {
    let nv = m.num_vertices();
    // Fans: faces around v connected through edges incident to v.
    let mut fans = vec![Vec::<u32>::new(); nv];
    for (f, t) in m.faces.chunks_exact(3).enumerate() {
        for &v in t {
            fans[v as usize].push(f as u32);
        }
    }
    for (v, faces) in fans.iter().enumerate() {
        if faces.is_empty() {
            continue;
        }
        let mut local = pymesh_core::topology::UnionFind::new(faces.len());
        for (i, &f) in faces.iter().enumerate() {
            for (j, &g) in faces.iter().enumerate().skip(i + 1) {
                let tf = &m.faces[3 * f as usize..3 * f as usize + 3];
                let tg = &m.faces[3 * g as usize..3 * g as usize + 3];
                let shared = tf
                    .iter()
                    .filter(|&&x| x != v as u32 && tg.contains(&x))
                    .count();
                if shared > 0 {
                    local.union(i as u32, j as u32);
                }
            }
        }
        if local.labels().1 != 1 {
            return false;
        }
    }
    true
}

#[test]
fn wire_network_oracles() {
    let Some(brick5) = read("brick5.wire") else {
        return;
    };
    assert_eq!((brick5.num_vertices(), brick5.num_edges()), (20, 30));
    let mut t = brick5.clone();
    t.trim().unwrap();
    assert_eq!((t.num_vertices(), t.num_edges()), (14, 24));
    let star2 = read("star_2D.wire").unwrap();
    assert_eq!(star2.dim, 2);
    assert!((star2.total_wire_length() - 2.0 * 2f64.sqrt()).abs() < 1e-12);
    assert_eq!(star2.bbox_center(), vec![0.5, 0.5]);
    let star3 = read("star_3D.wire").unwrap();
    let mut nb = star3.get_vertex_neighbors(8);
    nb.sort_unstable();
    assert_eq!(nb, (0..8).collect::<Vec<u32>>());
    assert_eq!(star3.get_vertex_neighbors(0), vec![8]);
}

#[test]
fn brick5_symmetry_orbits() {
    let Some(b) = read("brick5.wire") else {
        return;
    };
    let o = compute_symmetry_orbits(&b);
    assert_eq!(count(&o.vertex), 7);
    assert_eq!(count(&o.vertex_cubic), 3);
    assert_eq!(count(&o.edge), 6);
    assert_eq!(count(&o.edge_cubic), 2);
    // PyMesh's C++ test: labels 0..6 with these pairs equal.
    for (a, b2) in [(8, 10), (9, 13), (11, 12), (14, 15), (16, 17), (18, 19)] {
        assert_eq!(o.vertex[a], o.vertex[b2], "vertices {a} and {b2}");
    }
    assert_eq!(*o.vertex.iter().max().unwrap(), 6);
}

#[test]
fn parameter_dof_counts() {
    let Some(b) = read("brick5.wire") else {
        return;
    };
    let o = compute_symmetry_orbits(&b);
    let n = |ot, tt| {
        let l = layout(&b, &o, ot, tt);
        (l.num_thickness, l.offsets.len())
    };
    // PyMesh: brick5 orthotropic 7 thickness + 6 offset = 13 (edge: 12); isotropic 3 + 2
    // = 5 (edge: 4).
    assert_eq!(n(OrbitType::Orthotropic, ThicknessType::Vertex), (7, 6));
    assert_eq!(n(OrbitType::Orthotropic, ThicknessType::Edge), (6, 6));
    assert_eq!(n(OrbitType::Isotropic, ThicknessType::Vertex), (3, 2));
    assert_eq!(n(OrbitType::Isotropic, ThicknessType::Edge), (2, 2));
}

#[test]
fn brick5_tilings() {
    let Some(b) = read("brick5.wire") else {
        return;
    };
    let p = Parameters::uniform(0.5);
    let (t, _) = tile_with_guide_bbox(&b, &[0.0; 3], &[10.0; 3], &[2, 2, 2], Some(&p)).unwrap();
    // PyMesh's test_tiler: 8×30 edges, 8×20 − 12 vertices, exact bbox, thickness 0.5.
    assert_eq!(t.num_edges(), 8 * 30);
    assert_eq!(t.num_vertices(), 8 * 20 - 12);
    assert_eq!(t.bbox(), Some((vec![0.0; 3], vec![10.0; 3])));
    let th = &t.attribute("thickness").unwrap().values;
    assert!(th.iter().all(|&x| x == 0.5));
    assert!(t.attribute("vertex_offset").is_some());
    // The same through the 2×2×2 hex guide mesh of the corpus.
    let guide = read_mesh("volume/hex_s1_v22_binary.msh").unwrap();
    let (g, info) = tile_with_guide_mesh(&b, &guide, Some(&p)).unwrap();
    assert_eq!(info.num_cells, 8);
    assert_eq!((g.num_vertices(), g.num_edges()), (8 * 20 - 12, 8 * 30));
    let (lo, hi) = guide.bbox().unwrap();
    let (glo, ghi) = g.bbox().unwrap();
    for a in 0..3 {
        assert!((glo[a] - lo[a]).abs() < 1e-12 && (ghi[a] - hi[a]).abs() < 1e-12);
    }
}

#[test]
fn isotropic_offsets_on_the_hex_guide() {
    // PyMesh: hex_s1 with isotropic dofs → vertex_offset extremes ±0.2 (cells of size 1;
    // the offset value 0.4 of the half cell 0.5).
    let (Some(b), Some(guide)) = (
        read("brick5.wire"),
        read_mesh("volume/hex_s1_v22_binary.msh"),
    ) else {
        return;
    };
    let (lo, hi) = guide.bbox().unwrap();
    let cell = (hi[0] - lo[0]) / 2.0;
    let v = 0.2 / (0.5 * cell);
    let p = Parameters::from_json(
        &format!(r#"{{"dof_type": "isotropic", "thickness_type": "vertex", "dof": [0.5, 0.5, 0.5, {v}, {v}]}}"#),
        &b,
    )
    .unwrap();
    let (g, _) = tile_with_guide_mesh(&b, &guide, Some(&p)).unwrap();
    let off = &g.attribute("vertex_offset").unwrap().values;
    let max = off.iter().fold(0.0f64, |m, &x| m.max(x));
    let min = off.iter().fold(0.0f64, |m, &x| m.min(x));
    assert!((max - 0.2).abs() < 1e-9, "max offset {max}");
    assert!((min + 0.2).abs() < 1e-9, "min offset {min}");
}

fn inflate_ok(n: &Network, t: &Thickness, o: &InflateOptions, what: &str) -> Mesh {
    let (m, _) = inflate(n, t, o).unwrap_or_else(|e| panic!("{what}: {e}"));
    assert_valid(&m, what);
    m
}

/// A thickness that suits a pattern: a quarter of its shortest edge.
fn base_thickness(n: &Network) -> f64 {
    let l = n.wire_lengths();
    0.25 * l.iter().cloned().fold(f64::INFINITY, f64::min)
}

#[test]
fn every_corpus_wire_inflates_validly() {
    let Some(dir) = corpus() else {
        return;
    };
    let mut names: Vec<String> = std::fs::read_dir(dir.join("wire"))
        .unwrap()
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".wire"))
        .collect();
    names.sort();
    assert!(names.len() >= 6);
    for name in names {
        let n = read(&name).unwrap();
        if n.dim == 2 {
            // 2D: a planar region (checked in the unit tests); here in 3D, lifted to z = 0.
            let mut v = Vec::new();
            for p in n.vertices.chunks_exact(2) {
                v.extend_from_slice(&[p[0], p[1], 0.0]);
            }
            let n3 = Network::new(3, v, n.edges.clone()).unwrap();
            inflate_ok(
                &n3,
                &Thickness::Uniform(base_thickness(&n3)),
                &Default::default(),
                &name,
            );
            continue;
        }
        let t = base_thickness(&n);
        for profile in 3..=8 {
            let o = InflateOptions {
                profile,
                ..Default::default()
            };
            inflate_ok(
                &n,
                &Thickness::Uniform(t),
                &o,
                &format!("{name} profile {profile}"),
            );
        }
        // Variable thickness, per vertex and per edge.
        let pv: Vec<f64> = (0..n.num_vertices())
            .map(|i| t * (0.5 + (i % 5) as f64 / 8.0))
            .collect();
        inflate_ok(
            &n,
            &Thickness::PerVertex(pv),
            &Default::default(),
            &format!("{name} per-vertex"),
        );
        let pe: Vec<f64> = (0..n.num_edges())
            .map(|i| t * (0.5 + (i % 7) as f64 / 12.0))
            .collect();
        inflate_ok(
            &n,
            &Thickness::PerEdge(pe),
            &Default::default(),
            &format!("{name} per-edge"),
        );
        for order in 1..=2 {
            for method in [
                pymesh_algo::remesh::SubdivisionMethod::Simple,
                pymesh_algo::remesh::SubdivisionMethod::Loop,
            ] {
                let o = InflateOptions {
                    refine_order: order,
                    refine_method: method,
                    ..Default::default()
                };
                inflate_ok(
                    &n,
                    &Thickness::Uniform(t),
                    &o,
                    &format!("{name} refine {order} {method:?}"),
                );
            }
        }
    }
}

#[test]
fn genus_of_lattices_is_the_cycle_rank() {
    let Some(b) = read("brick5.wire") else {
        return;
    };
    for reps in [[1, 1, 1], [2, 2, 2], [3, 2, 1]] {
        let (t, _) = tile_with_guide_bbox(
            &b,
            &[0.0; 3],
            &[reps[0] as f64, reps[1] as f64, reps[2] as f64],
            &reps,
            None,
        )
        .unwrap();
        assert_eq!(t.num_components(), 1);
        let (m, _) = inflate(&t, &Thickness::Uniform(0.05), &Default::default()).unwrap();
        assert_valid(&m, "brick5 lattice");
        let chi = m.num_vertices() as i64 - EdgeTable::new(&m).len() as i64 + m.num_faces() as i64;
        let genus = (2 - chi) / 2;
        assert_eq!(
            genus,
            t.num_edges() as i64 - t.num_vertices() as i64 + 1,
            "reps {reps:?}"
        );
    }
}

#[test]
fn pipe_radius_is_the_requested_thickness() {
    // Away from the joints every pipe vertex is at exactly the requested radius from its
    // segment (the profile's circumradius: thickness / 2), within 1%.
    let Some(b) = read("diamond.wire") else {
        return;
    };
    let (t, _) = tile_with_guide_bbox(&b, &[0.0; 3], &[2.0; 3], &[2, 2, 2], None).unwrap();
    let th = 0.06;
    for profile in [3, 4, 6, 8] {
        let o = InflateOptions {
            profile,
            pipe_aspect: 0.5,
            ..Default::default()
        };
        let (m, _) = inflate(&t, &Thickness::Uniform(th), &o).unwrap();
        let src = &m.attribute("source_wire_id").unwrap().values;
        let mut checked = 0;
        for (f, tri) in m.faces.chunks_exact(3).enumerate() {
            if src[f] >= 0.0 {
                continue;
            }
            let e = (-src[f]) as usize - 1;
            let [a, bb] = t.edge(e);
            let (pa, pb) = (t.point(a), t.point(bb));
            for &v in tri {
                let p = m.point3(v as usize);
                let d = seg_dist(p, pa, pb);
                assert!((d - th / 2.0).abs() <= 0.01 * th / 2.0, "distance {d}");
                checked += 1;
            }
        }
        assert!(checked > 0);
    }
}

fn seg_dist(p: [f64; 3], a: [f64; 3], b: [f64; 3]) -> f64 {
    let ab = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    let ap = [p[0] - a[0], p[1] - a[1], p[2] - a[2]];
    let l2 = ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2];
    let s = ((ap[0] * ab[0] + ap[1] * ab[1] + ap[2] * ab[2]) / l2).clamp(0.0, 1.0);
    let q = [
        a[0] + s * ab[0] - p[0],
        a[1] + s * ab[1] - p[1],
        a[2] + s * ab[2] - p[2],
    ];
    (q[0] * q[0] + q[1] * q[1] + q[2] * q[2]).sqrt()
}

#[test]
fn periodic_cells_inflate_and_invalid_is_rejected() {
    let Some(bad) = read("invalid.wire") else {
        return;
    };
    let e = pymesh_wires::periodic::inflate_periodic(
        &bad,
        &Thickness::Uniform(0.05),
        &Default::default(),
    )
    .unwrap_err();
    assert!(matches!(e, pymesh_wires::WireError::NotPeriodic(_)));
    assert!(
        e.to_string()
            .contains("96 edge(s) lie in a face of the cell"),
        "{e}"
    );
    for (name, t) in [
        ("brick5.wire", 0.3),
        ("pattern0746.wire", 0.04),
        ("diamond.wire", 0.2),
    ] {
        let n = read(name).unwrap();
        let (m, info) = pymesh_wires::periodic::inflate_periodic(
            &n,
            &Thickness::Uniform(t),
            &Default::default(),
        )
        .unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_valid(&m, name);
        assert!(info.num_boundary_faces > 0, "{name}");
        let (lo, hi) = n.bbox().unwrap();
        let (mlo, mhi) = m.bbox().unwrap();
        for a in 0..3 {
            assert!(
                mlo[a] >= lo[a] && mhi[a] <= hi[a],
                "{name}: outside the cell"
            );
        }
    }
}
