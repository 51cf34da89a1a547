//! Isotropic remeshing (`remesh::remesh`) and the AABB tree it projects with.

use pymesh_algo::AlgoError;
use pymesh_algo::generate::{BoxParams, generate_box_mesh, generate_icosphere};
use pymesh_algo::remesh::{RemeshInfo, RemeshParams, remesh};
use pymesh_algo::spatial::AabbTree;
use pymesh_core::Mesh;
use pymesh_core::geometry::enclosed_volume;
use pymesh_core::predicates::orient2d;
use pymesh_core::topology::{EdgeTable, surface_checks};

fn params(l: f64) -> RemeshParams {
    RemeshParams {
        target_edge_length: l,
        ..RemeshParams::default()
    }
}

fn run(m: &Mesh, p: &RemeshParams) -> (Mesh, RemeshInfo) {
    let (out, info) = remesh(m, p).unwrap();
    out.validate().unwrap();
    (out, info)
}

fn edge_lengths(m: &Mesh) -> Vec<f64> {
    EdgeTable::new(m)
        .edges
        .iter()
        .map(|&[a, b]| {
            let (p, q) = (m.point3(a as usize), m.point3(b as usize));
            ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt()
        })
        .collect()
}

fn closed_manifold(m: &Mesh) -> bool {
    let c = surface_checks(m);
    c.closed && c.edge_manifold && c.vertex_manifold && c.oriented
}

/// Largest distance from an output vertex to the input surface.
fn max_distance(input: &Mesh, out: &Mesh) -> f64 {
    let tree = AabbTree::from_mesh(input).unwrap();
    (0..out.num_vertices())
        .map(|i| tree.squared_distance(out.point3(i)).sqrt())
        .fold(0.0, f64::max)
}

fn surface_only(mut m: Mesh) -> Mesh {
    m.voxels.clear();
    m.attributes.clear();
    m
}

/// Unit cube surface (its vertices include the unused interior grid points).
fn cube(samples: usize) -> Mesh {
    surface_only(
        generate_box_mesh(&BoxParams {
            num_samples: vec![samples],
            ..BoxParams::default()
        })
        .unwrap(),
    )
}

/// An n × n grid of the unit square, lifted onto the plane z = 0.5x + 0.2y.
fn tilted_grid(n: usize) -> Mesh {
    let mut v = Vec::new();
    for j in 0..=n {
        for i in 0..=n {
            let (x, y) = (i as f64 / n as f64, j as f64 / n as f64);
            v.extend_from_slice(&[x, y, 0.5 * x + 0.2 * y]);
        }
    }
    let id = |i: usize, j: usize| (j * (n + 1) + i) as u32;
    let mut f = Vec::new();
    for j in 0..n {
        for i in 0..n {
            f.extend_from_slice(&[id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
            f.extend_from_slice(&[id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
        }
    }
    Mesh::from_faces(3, v, f, 3).unwrap()
}

#[test]
fn icosphere_keeps_topology_and_reaches_the_target_length() {
    let input = generate_icosphere(1.0, &[0.0, 0.0, 0.0], 3).unwrap();
    let l = 0.1;
    let (out, info) = run(&input, &params(l));
    assert!(closed_manifold(&out));
    assert_eq!(surface_checks(&out).euler_characteristic, 2);
    assert_eq!(info.iterations, 5);
    assert!(info.num_split > 0 && info.num_flipped > 0);
    let lens = edge_lengths(&out);
    let mean = lens.iter().sum::<f64>() / lens.len() as f64;
    let within = lens
        .iter()
        .filter(|&&e| (0.5 * l..=1.5 * l).contains(&e))
        .count();
    let frac = within as f64 / lens.len() as f64;
    let tight = lens
        .iter()
        .filter(|&&e| (0.8 * l..=4.0 / 3.0 * l).contains(&e))
        .count() as f64
        / lens.len() as f64;
    eprintln!(
        "icosphere: {} -> {} faces, mean {mean:.4}, in [L/2, 3L/2] {frac:.4}, in [4L/5, 4L/3] {tight:.4}, {info:?}",
        input.num_faces(),
        out.num_faces()
    );
    assert!((mean - l).abs() <= 0.15 * l, "mean edge length {mean}");
    assert!(frac >= 0.98, "{frac} of the edges in [L/2, 3L/2]");
    let d = max_distance(&input, &out);
    assert!(d <= 1e-9, "a vertex is {d} off the input");
    // Every face keeps pointing outwards.
    for f in out.face_iter() {
        let p = |k: usize| out.point3(f[k] as usize);
        let (a, b, c) = (p(0), p(1), p(2));
        let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        let v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
        let n = [
            u[1] * v[2] - u[2] * v[1],
            u[2] * v[0] - u[0] * v[2],
            u[0] * v[1] - u[1] * v[0],
        ];
        assert!(n[0] * a[0] + n[1] * a[1] + n[2] * a[2] > 0.0);
    }
}

#[test]
fn coarsening_an_icosphere() {
    let input = generate_icosphere(1.0, &[0.0, 0.0, 0.0], 4).unwrap();
    let l = 0.3;
    let (out, info) = run(&input, &params(l));
    assert!(closed_manifold(&out));
    assert_eq!(surface_checks(&out).euler_characteristic, 2);
    assert!(info.num_collapsed > 0);
    let lens = edge_lengths(&out);
    let mean = lens.iter().sum::<f64>() / lens.len() as f64;
    eprintln!("coarse: {} faces, mean {mean:.4}", out.num_faces());
    assert!((mean - l).abs() <= 0.15 * l, "mean edge length {mean}");
    assert!(max_distance(&input, &out) <= 1e-9);
}

#[test]
fn flat_grid_stays_in_its_plane_with_its_boundary_on_the_sides() {
    let input = tilted_grid(8);
    let l = 0.04;
    let (out, info) = run(&input, &params(l));
    let c = surface_checks(&out);
    assert!(c.edge_manifold && c.vertex_manifold && c.oriented);
    assert_eq!((c.num_boundary_loops, c.euler_characteristic), (1, 1));
    assert!(out.num_faces() > 4 * input.num_faces(), "{info:?}");
    for i in 0..out.num_vertices() {
        let p = out.point3(i);
        assert!((p[2] - 0.5 * p[0] - 0.2 * p[1]).abs() <= 1e-12, "{p:?}");
        assert!(p[0] >= 0.0 && p[0] <= 1.0 && p[1] >= 0.0 && p[1] <= 1.0);
    }
    let on_side = |p: [f64; 3]| {
        p[0].abs() <= 1e-12
            || (p[0] - 1.0).abs() <= 1e-12
            || p[1].abs() <= 1e-12
            || (p[1] - 1.0).abs() <= 1e-12
    };
    let t = EdgeTable::new(&out);
    for [a, b] in t.boundary_edges() {
        assert!(on_side(out.point3(a as usize)) && on_side(out.point3(b as usize)));
    }
    // The corners are kept, and the area (the projected square's) too.
    for corner in [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]] {
        assert!(
            (0..out.num_vertices()).any(|i| out.vertex(i)[..2] == corner),
            "corner {corner:?}"
        );
    }
    let area2: f64 = out
        .face_iter()
        .map(|f| {
            let p = |k: usize| out.point3(f[k] as usize);
            let (a, b, c) = (p(0), p(1), p(2));
            (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
        })
        .sum();
    assert!(
        (area2 - 2.0).abs() <= 1e-12,
        "projected area {}",
        area2 / 2.0
    );
    let lens = edge_lengths(&out);
    let mean = lens.iter().sum::<f64>() / lens.len() as f64;
    eprintln!(
        "grid: {} faces, mean {mean:.4} (L {l}), {info:?}",
        out.num_faces()
    );
    assert!((mean - l).abs() <= 0.2 * l);
}

#[test]
fn two_dimensional_square() {
    let input = surface_only(
        generate_box_mesh(&BoxParams {
            box_min: vec![0.0; 2],
            box_max: vec![2.0, 1.0],
            num_samples: vec![3],
            ..BoxParams::default()
        })
        .unwrap(),
    );
    let (out, _) = run(&input, &params(0.1));
    assert_eq!(out.dim, 2);
    assert!(out.num_faces() > 200);
    for f in out.face_iter() {
        let p = |k: usize| {
            let v = out.vertex(f[k] as usize);
            [v[0], v[1]]
        };
        assert_eq!(orient2d(p(0), p(1), p(2)), 1);
    }
    let c = surface_checks(&out);
    assert!(c.edge_manifold && c.vertex_manifold && c.oriented);
    assert_eq!(c.euler_characteristic, 1);
}

#[test]
fn box_keeps_corners_and_sharp_edges_with_a_feature_angle() {
    let input = cube(2);
    let p = RemeshParams {
        feature_angle: Some(45.0),
        ..params(0.12)
    };
    let (out, info) = run(&input, &p);
    assert!(closed_manifold(&out));
    assert_eq!(surface_checks(&out).euler_characteristic, 2);
    assert_eq!(info.num_feature_edges, 24, "{info:?}");
    for i in 0..8 {
        let corner = [(i & 1) as f64, ((i >> 1) & 1) as f64, ((i >> 2) & 1) as f64];
        assert!(
            (0..out.num_vertices()).any(|v| out.point3(v) == corner),
            "corner {corner:?}"
        );
    }
    // Every vertex on the cube's surface, the volume kept: no edge was cut.
    for v in 0..out.num_vertices() {
        let q = out.point3(v);
        assert!(q.iter().all(|&x| (-1e-12..=1.0 + 1e-12).contains(&x)));
        assert!(
            q.iter()
                .any(|&x| x.abs() <= 1e-12 || (x - 1.0).abs() <= 1e-12)
        );
    }
    let vol = enclosed_volume(&out);
    assert!((vol - 1.0).abs() <= 1e-9, "volume {vol}");
    let lens = edge_lengths(&out);
    let mean = lens.iter().sum::<f64>() / lens.len() as f64;
    eprintln!("box: {} faces, mean {mean:.4}, {info:?}", out.num_faces());
    assert!((mean - 0.12).abs() <= 0.15 * 0.12);
    // Without a feature angle the corners still stay (they are not smoothed away
    // onto a face since they project back onto the box), but edges may be cut.
    let (plain, _) = run(&input, &params(0.12));
    assert!(closed_manifold(&plain));
    assert!(max_distance(&input, &plain) <= 1e-9);
}

#[test]
fn deterministic_across_runs_and_thread_counts() {
    let input = generate_icosphere(1.0, &[0.0, 0.0, 0.0], 3).unwrap();
    let p = params(0.08);
    let (a, ia) = run(&input, &p);
    let (b, ib) = run(&input, &p);
    assert_eq!((&a, &ia), (&b, &ib));
    let pool = |n| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .unwrap()
    };
    let one = pool(1).install(|| run(&input, &p));
    let two = pool(2).install(|| run(&input, &p));
    assert_eq!(one, (a.clone(), ia.clone()));
    assert_eq!(two, (a, ia));
}

#[test]
fn bad_parameters_and_meshes() {
    let input = generate_icosphere(1.0, &[0.0, 0.0, 0.0], 1).unwrap();
    for l in [0.0, -1.0, f64::NAN, f64::INFINITY, 1e-7] {
        assert!(
            matches!(
                remesh(&input, &params(l)),
                Err(AlgoError::InvalidParameter {
                    name: "target_edge_length",
                    ..
                })
            ),
            "L = {l}"
        );
    }
    for a in [-1.0, 181.0, f64::NAN] {
        let p = RemeshParams {
            feature_angle: Some(a),
            ..params(0.1)
        };
        assert!(matches!(
            remesh(&input, &p),
            Err(AlgoError::InvalidParameter {
                name: "feature_angle",
                ..
            })
        ));
    }
    let p = RemeshParams {
        iterations: usize::MAX,
        ..params(0.1)
    };
    assert!(matches!(
        remesh(&input, &p),
        Err(AlgoError::InvalidParameter { .. })
    ));
    let quads =
        Mesh::from_faces(2, vec![0., 0., 1., 0., 1., 1., 0., 1.], vec![0, 1, 2, 3], 4).unwrap();
    assert!(matches!(
        remesh(&quads, &params(0.1)),
        Err(AlgoError::InvalidMesh(_))
    ));
    // Empty and zero iterations.
    let (out, _) = run(&Mesh::empty(3), &params(0.1));
    assert_eq!(out.num_faces(), 0);
    let p = RemeshParams {
        iterations: 0,
        ..params(0.1)
    };
    let (out, info) = run(&input, &p);
    assert_eq!((out.num_faces(), info.iterations), (input.num_faces(), 0));
}

#[test]
fn odd_inputs_do_not_panic() {
    // Three triangles on one edge (non-manifold), a bowtie vertex, a face with a
    // repeated index, a zero-area face, an isolated vertex, and a lone triangle.
    let v = vec![
        0., 0., 0., 1., 0., 0., 0.5, 1., 0., 0.5, -1., 0., 0.5, 0., 1., // fin: 0-4
        2., 0., 0., 3., 1., 0., 3., -1., 0., 4., 1., 0., 4., -1., 0., // bowtie at 6..: 5-9
        9., 9., 9., // isolated: 10
        5., 0., 0., 6., 0., 0., 7., 0., 0., // collinear: 11-13
        0., 5., 0., 1., 5., 0., 0., 6., 0., // lone: 14-16
    ];
    let f = vec![
        0, 1, 2, 1, 0, 3, 0, 1, 4, // three faces on edge 0-1
        5, 6, 7, 6, 8, 9, // bowtie: 6 is shared by two fans
        1, 1, 2, // repeated index
        11, 12, 13, // zero area
        14, 15, 16,
    ];
    let m = Mesh::from_faces(3, v, f, 3).unwrap();
    for l in [0.05, 0.3, 2.0] {
        for fa in [None, Some(30.0)] {
            let p = RemeshParams {
                feature_angle: fa,
                ..params(l)
            };
            let (out, info) = run(&m, &p);
            assert_eq!(info.num_degenerate_faces_removed, 1);
            assert_eq!(info.num_isolated_vertices_removed, 1);
            // The non-manifold edge and the bowtie vertex survive as they were.
            let c = surface_checks(&out);
            assert_eq!(c.num_non_manifold_edges, 1, "L {l}");
            assert!(c.num_non_manifold_vertices >= 1);
            assert!(max_distance(&m, &out) <= 1e-9);
        }
    }
    // A closed mesh coarsened far below its resolution (a tetrahedron stays one).
    let ico = generate_icosphere(1.0, &[0.0, 0.0, 0.0], 2).unwrap();
    let (out, _) = run(&ico, &params(10.0));
    assert!(closed_manifold(&out));
    assert_eq!(surface_checks(&out).euler_characteristic, 2);
    assert!(out.num_faces() >= 4);
    // Inconsistently oriented neighbours: edges left alone, no panic.
    let flipped = Mesh::from_faces(
        3,
        vec![0., 0., 0., 1., 0., 0., 0.5, 1., 0., 0.5, -1., 0.],
        vec![0, 1, 2, 0, 1, 3],
        3,
    )
    .unwrap();
    run(&flipped, &params(0.1));
}

/// `cargo test --release -p pymesh-algo --test isotropic -- --ignored --nocapture`
#[test]
#[ignore]
fn speed_on_a_large_icosphere() {
    let input = generate_icosphere(1.0, &[0.0, 0.0, 0.0], 7).unwrap();
    let lens = edge_lengths(&input);
    let l = lens.iter().sum::<f64>() / lens.len() as f64;
    let p = params(l);
    let t = std::time::Instant::now();
    let (out, info) = remesh(&input, &p).unwrap();
    let s = t.elapsed().as_secs_f64();
    let per = s * 1e6 / (input.num_faces() as f64 * p.iterations as f64);
    eprintln!(
        "{} faces -> {} in {s:.3} s: {per:.3} µs per triangle per iteration ({} threads), {info:?}",
        input.num_faces(),
        out.num_faces(),
        rayon::current_num_threads()
    );
    assert!(closed_manifold(&out));
}
