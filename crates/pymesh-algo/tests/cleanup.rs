//! Cleanup operations: PyMesh's oracles (pymesh-anchor §3.1 meshutils tests) and
//! the guarantees each operation's name promises.

use pymesh_algo::cleanup::duplicated_faces::remove_duplicated_faces;
use pymesh_algo::cleanup::separate::component_index;
use pymesh_algo::cleanup::{
    Connectivity, merge_meshes, remove_duplicated_vertices, remove_duplicated_vertices_raw,
    remove_isolated_vertices, remove_isolated_vertices_raw, rigid_transform, scale_mesh,
    separate_mesh, submesh, tet_boundary,
};
use pymesh_algo::generate::{BoxParams, generate_box_mesh, generate_icosphere};
use pymesh_core::geometry::enclosed_volume;
use pymesh_core::{Attribute, Domain, Mesh};

fn tri_mesh(vertices: &[[f64; 3]], faces: &[[u32; 3]]) -> Mesh {
    Mesh {
        vertices: vertices.iter().flatten().copied().collect(),
        faces: faces.iter().flatten().copied().collect(),
        ..Mesh::empty(3)
    }
}

fn cube_at(lo: f64, hi: f64) -> Mesh {
    let mut m = generate_box_mesh(&BoxParams {
        box_min: vec![lo; 3],
        box_max: vec![hi; 3],
        ..BoxParams::default()
    })
    .unwrap();
    m.voxels.clear();
    m.attributes.clear();
    m
}

fn tet_box() -> Mesh {
    generate_box_mesh(&BoxParams {
        box_min: vec![0.0; 3],
        box_max: vec![1.0; 3],
        num_samples: vec![2],
        ..BoxParams::default()
    })
    .unwrap()
}

/// A deterministic pseudo-random stream in [0, 1).
fn lcg(state: &mut u64) -> f64 {
    *state = state
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    (*state >> 11) as f64 / (1u64 << 53) as f64
}

// ------------------------------------------------------------ isolated vertices

#[test]
fn isolated_vertices_oracles() {
    let m = tri_mesh(
        &[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        &[[0, 1, 2]],
    );
    let (out, info) = remove_isolated_vertices(&m);
    assert_eq!(out, m);
    assert_eq!(info.num_vertex_removed, 0);
    assert_eq!(info.ori_vertex_index, vec![0, 1, 2]);

    let mut m = tri_mesh(
        &[
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [5.0, 5.0, 5.0],
            [6.0, 6.0, 6.0],
            [0.0, 1.0, 0.0],
        ],
        &[[0, 1, 4]],
    );
    m.attributes.insert(
        "w".into(),
        Attribute::new(Domain::Vertex, 1, vec![10.0, 11.0, 12.0, 13.0, 14.0]),
    );
    let (out, info) = remove_isolated_vertices(&m);
    assert_eq!(out.num_vertices(), 3);
    assert_eq!(info.num_vertex_removed, 2);
    assert_eq!(info.ori_vertex_index, vec![0, 1, 4]);
    assert_eq!(out.faces, vec![0, 1, 2]);
    assert_eq!(out.vertices[6..9], [0.0, 1.0, 0.0]);
    assert_eq!(out.attributes["w"].values, vec![10.0, 11.0, 14.0]);
    let (v, f, _) = remove_isolated_vertices_raw(3, &m.vertices, &m.faces, 3).unwrap();
    assert_eq!((v, f), (out.vertices, out.faces));
}

#[test]
fn tet_boundary_is_the_closed_surface() {
    let m = tet_box();
    let (s, _) = tet_boundary(&m).unwrap();
    assert!(s.voxels.is_empty());
    assert_eq!(s.num_vertices(), 26, "the centre vertex is interior");
    assert_eq!(s.num_faces(), 48);
    assert!((enclosed_volume(&s) - 1.0).abs() < 1e-12);
    assert!(tet_boundary(&cube_at(0.0, 1.0)).is_err());
}

// ---------------------------------------------------------- duplicated vertices

#[test]
fn duplicated_vertices_oracles() {
    let m = tri_mesh(
        &[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        &[[0, 1, 2]],
    );
    let (out, info) = remove_duplicated_vertices(&m, 1e-12, None).unwrap();
    assert_eq!(out, m);
    assert_eq!((info.num_vertex_merged, info.index_map), (0, vec![0, 1, 2]));

    let m = tri_mesh(
        &[
            [0.0, 0.0, 0.0],
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
        ],
        &[[0, 2, 3], [1, 2, 3]],
    );
    for tol in [0.0, 1e-12] {
        let (out, info) = remove_duplicated_vertices(&m, tol, None).unwrap();
        assert_eq!(out.num_vertices(), 3);
        assert_eq!(out.faces, vec![0, 1, 2, 0, 1, 2]);
        assert_eq!(info.num_vertex_merged, 1);
        assert_eq!(info.index_map, vec![0, 0, 1, 2]);
    }

    let m = tri_mesh(
        &[[0.0, 0.0, 0.0], [0.1, 0.0, 0.0], [0.0, 0.1, 0.0]],
        &[[0, 1, 2]],
    );
    let (out, _) = remove_duplicated_vertices(&m, 1.0, None).unwrap();
    assert_eq!(out.num_vertices(), 1);
    assert_eq!(out.faces, vec![0, 0, 0]);
    let (v, f, _) = remove_duplicated_vertices_raw(3, &m.vertices, &m.faces, 3, 1.0, None).unwrap();
    assert_eq!((v, f), (out.vertices, out.faces));
}

#[test]
fn importance_decides_which_vertex_stays() {
    let m = tri_mesh(
        &[[0.0, 0.0, 0.0], [0.05, 0.0, 0.0], [1.0, 0.0, 0.0]],
        &[[0, 1, 2]],
    );
    let (out, info) = remove_duplicated_vertices(&m, 0.1, Some(&[0.0, 1.0, 0.0])).unwrap();
    assert_eq!(out.vertices, vec![0.05, 0.0, 0.0, 1.0, 0.0, 0.0]);
    assert_eq!(info.index_map, vec![0, 0, 1]);
    assert!(remove_duplicated_vertices(&m, 0.1, Some(&[1.0])).is_err());
    assert!(remove_duplicated_vertices(&m, -1.0, None).is_err());
    assert!(remove_duplicated_vertices(&m, f64::NAN, None).is_err());
}

#[test]
fn exact_merging_keeps_the_most_important_copy() {
    // Equal positions (−0 = +0): without importance the first copy stays (its −0.0
    // sign too), with importance the most important one, then the lowest index.
    let m = tri_mesh(
        &[
            [-0.0, 1.0, 0.0],
            [0.0, 1.0, 0.0],
            [2.0, 0.0, 0.0],
            [0.0, 1.0, -0.0],
        ],
        &[[0, 2, 1], [2, 3, 1]],
    );
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    let (out, info) = remove_duplicated_vertices(&m, 0.0, None).unwrap();
    assert_eq!(bits(&out.vertices), bits(&[-0.0, 1.0, 0.0, 2.0, 0.0, 0.0]));
    assert_eq!(info.index_map, vec![0, 0, 1, 0]);
    assert_eq!(out.faces, vec![0, 1, 0, 1, 0, 0]);
    for (imp, kept) in [([0.0, 0.0, 5.0, 3.0], 3), ([0.0, 1.0, 0.0, 1.0], 1)] {
        let (out, info) = remove_duplicated_vertices(&m, 0.0, Some(&imp)).unwrap();
        assert_eq!(info.index_map, vec![0, 0, 1, 0]);
        assert_eq!(
            bits(&out.vertices[..3]),
            bits(&m.vertices[3 * kept..3 * kept + 3])
        );
    }
}

#[test]
fn no_two_vertices_stay_within_tol() {
    let mut state = 7u64;
    for dim in [2usize, 3] {
        for tol in [0.0, 0.01, 0.05, 0.2] {
            let n = 600;
            let mut vertices: Vec<f64> = (0..n * dim).map(|_| lcg(&mut state)).collect();
            // Exact duplicates too, with -0 against +0: vertex 1 is vertex 0 with
            // x = -0, and the last 50 vertices copy the first 50.
            vertices[0] = 0.0;
            vertices[dim] = -0.0;
            for c in 1..dim {
                vertices[dim + c] = vertices[c];
            }
            for i in 0..50 {
                let (a, b) = (i * dim, (n - 1 - i) * dim);
                let src: Vec<f64> = vertices[a..a + dim].to_vec();
                vertices[b..b + dim].copy_from_slice(&src);
            }
            let faces: Vec<u32> = (0..n as u32 - 2).flat_map(|i| [i, i + 1, i + 2]).collect();
            let m = Mesh {
                vertices,
                faces,
                ..Mesh::empty(dim)
            };
            let (out, info) = remove_duplicated_vertices(&m, tol, None).unwrap();
            let p = |mm: &Mesh, i: usize| mm.vertices[i * dim..(i + 1) * dim].to_vec();
            let dist2 = |a: &[f64], b: &[f64]| -> f64 {
                a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum()
            };
            for i in 0..out.num_vertices() {
                for j in 0..i {
                    let d2 = dist2(&p(&out, i), &p(&out, j));
                    assert!(
                        d2 > tol * tol && (tol > 0.0 || d2 > 0.0),
                        "dim {dim} tol {tol}: {i} and {j} stayed"
                    );
                }
            }
            // Every input vertex is within tol of the vertex it became, and the
            // faces are the input's renumbered.
            for v in 0..n {
                let w = info.index_map[v] as usize;
                assert!(dist2(&p(&m, v), &p(&out, w)) <= tol * tol, "vertex {v}");
            }
            let renumbered: Vec<u32> = m
                .faces
                .iter()
                .map(|&v| info.index_map[v as usize])
                .collect();
            assert_eq!(out.faces, renumbered);
            assert_eq!(info.num_vertex_merged, n - out.num_vertices());
            if tol == 0.0 {
                assert_eq!(info.num_vertex_merged, 51, "50 copies and -0 = +0");
            }
        }
    }
}

// ------------------------------------------------------------- duplicated faces

#[test]
fn duplicated_faces_oracles() {
    let v = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
    let fin = tri_mesh(&v, &[[0, 1, 2], [2, 1, 0]]);
    assert_eq!(remove_duplicated_faces(&fin, false).0.num_faces(), 0);
    assert_eq!(remove_duplicated_faces(&fin, true).0.num_faces(), 0);

    let three = tri_mesh(&v, &[[0, 1, 2], [1, 2, 0], [2, 1, 0]]);
    let (out, info) = remove_duplicated_faces(&three, false);
    assert_eq!(out.faces, vec![0, 1, 2]);
    assert_eq!(info.ori_face_index, vec![0]);
    let (out, info) = remove_duplicated_faces(&three, true);
    assert_eq!(info.ori_face_index, vec![0], "one opposite pair removed");
    assert_eq!(out.num_faces(), 1);

    let same = tri_mesh(&v, &[[0, 1, 2], [1, 2, 0]]);
    assert_eq!(remove_duplicated_faces(&same, false).0.num_faces(), 1);
    assert_eq!(
        remove_duplicated_faces(&same, true).0.num_faces(),
        2,
        "no fin"
    );

    // A clean mesh is untouched; face attributes follow.
    let mut cube = cube_at(0.0, 1.0);
    let ids: Vec<f64> = (0..12).map(f64::from).collect();
    cube.attributes
        .insert("id".into(), Attribute::new(Domain::Face, 1, ids.clone()));
    let (out, info) = remove_duplicated_faces(&cube, false);
    assert_eq!(out, cube);
    assert_eq!(info.ori_face_index, (0..12).collect::<Vec<u32>>());

    // Quads: the same vertices in another cyclic order are another polygon.
    let q = Mesh {
        vertices: vec![0.0; 12],
        faces: vec![0, 1, 2, 3, 0, 2, 1, 3, 3, 2, 1, 0],
        vertex_per_face: 4,
        ..Mesh::empty(3)
    };
    let (out, _) = remove_duplicated_faces(&q, false);
    assert_eq!(out.faces, vec![0, 2, 1, 3]);
}

// ------------------------------------------------------------ separate / merge

#[test]
fn separate_oracles() {
    let (a, b) = (cube_at(0.0, 1.0), cube_at(2.0, 3.0));
    let (both, info, dropped) = merge_meshes(&[&a, &b]).unwrap();
    assert!(dropped.is_empty());
    assert_eq!((both.num_vertices(), both.num_faces()), (16, 24));
    assert_eq!(info.vertex_sources, [vec![0; 8], vec![1; 8]].concat());
    assert_eq!(info.face_sources, [vec![0; 12], vec![1; 12]].concat());
    let parts = separate_mesh(&both, Connectivity::Auto).unwrap();
    assert_eq!(parts.len(), 2);
    for (i, p) in parts.iter().enumerate() {
        assert_eq!((p.mesh.num_vertices(), p.mesh.num_faces()), (8, 12));
        assert_eq!(
            p.ori_vertex_index,
            (8 * i as u32..8 * i as u32 + 8).collect::<Vec<_>>()
        );
        assert_eq!(
            p.ori_elem_index,
            (12 * i as u32..12 * i as u32 + 12).collect::<Vec<_>>()
        );
    }
    assert_eq!(parts[1].mesh.vertices, b.vertices);
    assert_eq!(parts[1].mesh.faces, b.faces);

    let bow = tri_mesh(
        &[
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [-1.0, 0.0, 0.0],
            [0.0, -1.0, 0.0],
        ],
        &[[0, 1, 2], [0, 3, 4]],
    );
    assert_eq!(separate_mesh(&bow, Connectivity::Vertex).unwrap().len(), 1);
    assert_eq!(separate_mesh(&bow, Connectivity::Face).unwrap().len(), 2);
    assert!(separate_mesh(&bow, Connectivity::Voxel).is_err());
    assert_eq!(
        component_index(&bow, Connectivity::Face).unwrap().0,
        vec![0, 1]
    );

    // Volume: two tet boxes side by side → two components with their surfaces.
    let t = tet_box();
    let mut far = t.clone();
    for p in far.vertices.chunks_exact_mut(3) {
        p[0] += 5.0;
    }
    let (two, _, _) = merge_meshes(&[&t, &far]).unwrap();
    let parts = separate_mesh(&two, Connectivity::Auto).unwrap();
    assert_eq!(parts.len(), 2);
    for p in &parts {
        assert_eq!(p.mesh.num_voxels(), t.num_voxels());
        assert_eq!(p.mesh.num_faces(), t.num_faces());
    }
}

#[test]
fn merge_counts_add_up_and_refuses_mixtures() {
    let a = cube_at(0.0, 1.0);
    let s = generate_icosphere(1.0, &[0.0; 3], 1).unwrap();
    let (m, info, _) = merge_meshes(&[&a, &s, &a]).unwrap();
    assert_eq!(m.num_vertices(), 8 + s.num_vertices() + 8);
    assert_eq!(m.num_faces(), 24 + s.num_faces());
    assert_eq!(
        m.attributes["vertex_sources"].values.len(),
        m.num_vertices()
    );
    assert_eq!(info.face_sources.len(), m.num_faces());
    assert!(m.validate().is_ok());
    let square = Mesh {
        vertices: vec![0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0],
        faces: vec![0, 1, 2, 0, 2, 3],
        ..Mesh::empty(2)
    };
    let (m, _, _) = merge_meshes(&[&square, &square, &square]).unwrap();
    assert_eq!((m.num_vertices(), m.num_faces()), (12, 6));
    assert!(merge_meshes(&[&a, &square]).is_err());
    assert!(merge_meshes(&[]).is_err());
    let quads = Mesh {
        vertices: vec![0.0; 12],
        faces: vec![0, 1, 2, 3],
        vertex_per_face: 4,
        ..Mesh::empty(3)
    };
    assert!(merge_meshes(&[&a, &quads]).is_err());
}

// ----------------------------------------------------------------- submesh

#[test]
fn submesh_grows_rings() {
    let s = generate_icosphere(1.0, &[0.0; 3], 2).unwrap();
    let (one, info) = submesh(&s, &[7], 0).unwrap();
    assert_eq!((one.num_faces(), one.num_vertices()), (1, 3));
    assert_eq!(info.ori_elem_index, vec![7]);
    assert_eq!(one.attributes["ori_face_index"].values, vec![7.0]);
    let (grown, info) = submesh(&s, &[7], 1).unwrap();
    // The faces sharing a vertex with face 7: valences 5 or 6 → 10 to 13 faces.
    assert!(grown.num_faces() > 1);
    for (&f, &r) in info.ori_elem_index.iter().zip(&info.ring) {
        let shares = s.faces[3 * f as usize..3 * f as usize + 3]
            .iter()
            .any(|v| s.faces[21..24].contains(v));
        assert_eq!(r, if f == 7 { 0 } else { 1 });
        assert!(shares, "face {f}");
    }
    let (all, _) = submesh(&s, &[7], 100).unwrap();
    assert_eq!(all.num_faces(), s.num_faces());
    assert!(submesh(&s, &[100_000], 0).is_err());
    let t = tet_box();
    let (one, info) = submesh(&t, &[0], 0).unwrap();
    assert_eq!((one.num_voxels(), one.num_faces()), (1, 4));
    assert_eq!(info.domain, Domain::Voxel);
}

// ---------------------------------------------------------------- transforms

#[test]
fn transforms_move_points_as_promised() {
    let c = cube_at(0.0, 2.0);
    let r = rigid_transform(&c, [0.0, 0.0, 1.0], 90.0, &[1.0, 0.0, 0.0]).unwrap();
    // About the bbox centre (1,1,1): the box maps onto itself, then moves by x+1.
    for (p, q) in c.vertices.chunks_exact(3).zip(r.vertices.chunks_exact(3)) {
        let want = [1.0 - (p[1] - 1.0) + 1.0, 1.0 + (p[0] - 1.0), p[2]];
        for a in 0..3 {
            assert!((q[a] - want[a]).abs() < 1e-12, "{p:?} -> {q:?}");
        }
    }
    assert!((enclosed_volume(&r) - 8.0).abs() < 1e-12);
    let s = scale_mesh(&c, &[2.0, 1.0, 0.5]).unwrap();
    assert!((enclosed_volume(&s) - 8.0).abs() < 1e-12);
    let mirrored = scale_mesh(&c, &[-1.0, 1.0, 1.0]).unwrap();
    assert!(
        (enclosed_volume(&mirrored) - 8.0).abs() < 1e-12,
        "re-oriented"
    );
    let t = scale_mesh(&tet_box(), &[-1.0, 1.0, 1.0]).unwrap();
    assert!(
        pymesh_core::volume::tet_orientations(&t)
            .iter()
            .all(|&o| o > 0),
        "tets stay positive"
    );
    assert!(scale_mesh(&c, &[0.0, 1.0, 1.0]).is_err());
    assert!(scale_mesh(&c, &[1.0, 1.0]).is_err());
    assert!(rigid_transform(&c, [0.0; 3], 10.0, &[0.0; 3]).is_err());
}

// ------------------------------------------------------------------ collapse

use pymesh_algo::cleanup::{CollapseParams, collapse_short_edges};
use pymesh_core::topology::surface_checks;

fn collapse(m: &Mesh, t: f64) -> (Mesh, pymesh_algo::cleanup::collapse::CollapseInfo) {
    collapse_short_edges(
        m,
        &CollapseParams {
            abs_threshold: t,
            ..CollapseParams::default()
        },
    )
    .unwrap()
}

fn slim() -> Mesh {
    tri_mesh(
        &[
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.0, 1.0, 0.0],
            [-0.1, -0.1, -0.1],
        ],
        &[[0, 1, 2], [0, 3, 1], [0, 2, 3]],
    )
}

#[test]
fn collapse_oracles() {
    let t = tri_mesh(
        &[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        &[[0, 1, 2]],
    );
    let (out, info) = collapse(&t, 0.1);
    assert_eq!(
        (out.vertices.clone(), out.faces.clone()),
        (t.vertices.clone(), t.faces.clone())
    );
    assert_eq!(info.num_edge_collapsed, 0);
    assert_eq!(info.face_sources, vec![0]);

    let (out, info) = collapse(&t, 1.1);
    assert_eq!((out.num_vertices(), out.num_faces()), (0, 0));
    assert_eq!(info.num_edge_collapsed, 1);
    assert!(info.face_sources.is_empty());

    let (out, info) = collapse(&slim(), 0.5);
    assert_eq!((out.num_vertices(), out.num_faces()), (3, 1));
    assert_eq!(info.num_edge_collapsed, 1);
    assert_eq!(info.face_sources, vec![0]);

    let mut with_degenerate = slim();
    with_degenerate.faces.extend([0, 0, 1, 2, 3, 3]);
    let (out, info) = collapse(&with_degenerate, 0.5);
    assert_eq!((out.num_vertices(), out.num_faces()), (3, 1));
    assert_eq!(info.num_edge_collapsed, 1);
    assert_eq!(info.face_sources, vec![0]);
    assert_eq!(info.num_degenerate_faces_removed, 2);

    let flat = Mesh {
        vertices: vec![0.0, 0.0, 1.0, 0.0, 0.0, 1.0],
        faces: vec![0, 1, 2],
        ..Mesh::empty(2)
    };
    let (out, info) = collapse(&flat, 0.1);
    assert_eq!(out.vertices, flat.vertices);
    assert_eq!(info.num_edge_collapsed, 0);

    let tiny = generate_icosphere(1e-6, &[0.0; 3], 0).unwrap();
    let (out, info) = collapse(&tiny, 0.1);
    assert_eq!((out.num_vertices(), out.num_faces()), (0, 0));
    assert!(out.attributes.contains_key("face_sources"));
    assert_eq!(info.num_components_removed, 1);
}

/// An icosphere with its vertices jittered tangentially, so edge lengths vary.
fn bumpy_sphere(order: u32, seed: u64) -> Mesh {
    let mut m = generate_icosphere(1.0, &[0.0; 3], order).unwrap();
    let mut state = seed;
    let h = 0.3 / 2f64.powi(order as i32);
    for p in m.vertices.chunks_exact_mut(3) {
        for x in p.iter_mut() {
            *x += h * (lcg(&mut state) - 0.5);
        }
    }
    m
}

fn edge_lengths(m: &Mesh) -> Vec<f64> {
    let mut e: Vec<(u32, u32)> = m
        .faces
        .chunks_exact(3)
        .flat_map(|f| [(f[0], f[1]), (f[1], f[2]), (f[2], f[0])])
        .map(|(a, b)| (a.min(b), a.max(b)))
        .collect();
    e.sort_unstable();
    e.dedup();
    let p = |v: u32| &m.vertices[3 * v as usize..3 * v as usize + 3];
    e.iter()
        .map(|&(a, b)| {
            p(a).iter()
                .zip(p(b))
                .map(|(x, y)| (x - y) * (x - y))
                .sum::<f64>()
                .sqrt()
        })
        .collect()
}

#[test]
fn after_collapse_no_short_edge_and_still_a_closed_manifold() {
    for (order, seed) in [(2, 1u64), (3, 2), (3, 3), (4, 4)] {
        let m = bumpy_sphere(order, seed);
        for rel in [0.3, 0.6, 0.9] {
            let (out, info) = collapse_short_edges(
                &m,
                &CollapseParams {
                    rel_threshold: Some(rel),
                    ..CollapseParams::default()
                },
            )
            .unwrap();
            let had_short = edge_lengths(&m).iter().any(|&l| l <= info.threshold);
            assert_eq!(
                info.num_edge_collapsed > 0,
                had_short,
                "order {order} rel {rel}"
            );
            assert_eq!(info.num_short_edges_left, 0, "order {order} rel {rel}");
            let shortest = edge_lengths(&out).into_iter().fold(f64::INFINITY, f64::min);
            assert!(
                shortest > info.threshold,
                "order {order} rel {rel}: {shortest}"
            );
            let c = surface_checks(&out);
            assert!(c.closed && c.edge_manifold && c.vertex_manifold && c.oriented);
            assert_eq!(c.euler_characteristic, 2, "genus kept");
            assert_eq!(info.face_sources.len(), out.num_faces());
            // Every output face has its source's attributes.
            assert!(
                info.face_sources
                    .iter()
                    .all(|&f| (f as usize) < m.num_faces())
            );
        }
    }
}

#[test]
fn preserve_feature_keeps_the_cube_edges() {
    let mut cube = generate_box_mesh(&BoxParams {
        box_min: vec![0.0; 3],
        box_max: vec![1.0; 3],
        num_samples: vec![6],
        ..BoxParams::default()
    })
    .unwrap();
    cube.voxels.clear();
    cube.attributes.clear();
    let (out, info) = collapse_short_edges(
        &cube,
        &CollapseParams {
            abs_threshold: 0.3,
            preserve_feature: true,
            ..CollapseParams::default()
        },
    )
    .unwrap();
    assert!(info.num_edge_collapsed > 0);
    assert!(
        (enclosed_volume(&out) - 1.0).abs() < 1e-12,
        "faces stay on the cube"
    );
    // All 8 corners survive exactly.
    for corner in 0..8u32 {
        let c = [
            f64::from(corner & 1),
            f64::from((corner >> 1) & 1),
            f64::from((corner >> 2) & 1),
        ];
        assert!(
            out.vertices.chunks_exact(3).any(|p| p == c),
            "corner {c:?} kept"
        );
    }
    let c = surface_checks(&out);
    assert!(c.closed && c.edge_manifold && c.oriented);
    // Without preserve_feature the same collapse rounds the cube off.
    let (plain, _) = collapse(&cube, 0.3);
    assert!(plain.num_faces() <= out.num_faces());
}

#[test]
fn collapse_refuses_bad_parameters() {
    let m = slim();
    assert!(
        collapse_short_edges(
            &m,
            &CollapseParams {
                abs_threshold: -1.0,
                ..Default::default()
            }
        )
        .is_err()
    );
    assert!(
        collapse_short_edges(
            &m,
            &CollapseParams {
                rel_threshold: Some(f64::NAN),
                ..Default::default()
            }
        )
        .is_err()
    );
    let quads = Mesh {
        vertices: vec![0.0; 12],
        faces: vec![0, 1, 2, 3],
        vertex_per_face: 4,
        ..Mesh::empty(3)
    };
    assert!(collapse_short_edges(&quads, &CollapseParams::default()).is_err());
}

#[test]
fn collapse_carries_attributes_from_the_surviving_elements() {
    let mut m = bumpy_sphere(3, 9);
    let ids: Vec<f64> = (0..m.num_faces()).map(|f| f as f64).collect();
    let vids: Vec<f64> = (0..m.num_vertices()).map(|v| v as f64).collect();
    m.attributes
        .insert("fid".into(), Attribute::new(Domain::Face, 1, ids));
    m.attributes
        .insert("vid".into(), Attribute::new(Domain::Vertex, 1, vids));
    let (out, info) = collapse_short_edges(
        &m,
        &CollapseParams {
            rel_threshold: Some(0.8),
            ..CollapseParams::default()
        },
    )
    .unwrap();
    assert!(info.num_edge_collapsed > 0);
    // Face rows are their source face's.
    let fid = &out.attributes["fid"].values;
    let want: Vec<f64> = info.face_sources.iter().map(|&f| f64::from(f)).collect();
    assert_eq!(fid, &want);
    // Vertex rows are an input vertex's, each used once.
    let vid = &out.attributes["vid"].values;
    assert_eq!(vid.len(), out.num_vertices());
    let mut seen = vid.clone();
    seen.sort_by(f64::total_cmp);
    seen.dedup();
    assert_eq!(seen.len(), vid.len());
    assert!(
        vid.iter()
            .all(|&v| v >= 0.0 && (v as usize) < m.num_vertices())
    );
}
