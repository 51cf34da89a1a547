//! `remove_degenerated_triangles` and `remove_obtuse_triangles`: PyMesh's oracles
//! (pymesh-anchor §3.1) and the guarantees the operations promise.

use pymesh_algo::AlgoError;
use pymesh_algo::cleanup::{
    DegenerateInfo, remove_degenerated_triangles, remove_degenerated_triangles_raw,
    remove_obtuse_triangles, remove_obtuse_triangles_raw,
};
use pymesh_algo::generate::{BoxParams, generate_box_mesh, generate_icosphere};
use pymesh_core::geometry::face_areas;
use pymesh_core::predicates::collinear3d;
use pymesh_core::topology::{num_inverted_triangles, surface_checks};
use pymesh_core::{Attribute, Domain, Mesh};

fn tri_mesh(vertices: &[[f64; 3]], faces: &[[u32; 3]]) -> Mesh {
    Mesh {
        vertices: vertices.iter().flatten().copied().collect(),
        faces: faces.iter().flatten().copied().collect(),
        ..Mesh::empty(3)
    }
}

fn tri_mesh_2d(vertices: &[[f64; 2]], faces: &[[u32; 3]]) -> Mesh {
    Mesh {
        vertices: vertices.iter().flatten().copied().collect(),
        faces: faces.iter().flatten().copied().collect(),
        ..Mesh::empty(2)
    }
}

/// Surface of the box [0, size]³ with `n` cells per axis (coordinates are
/// multiples of size / n, exact for the sizes used).
fn cube_surface(size: f64, n: usize) -> Mesh {
    let mut m = generate_box_mesh(&BoxParams {
        box_min: vec![0.0; 3],
        box_max: vec![size; 3],
        num_samples: vec![n],
        ..BoxParams::default()
    })
    .unwrap();
    m.voxels.clear();
    m.attributes.clear();
    m
}

/// The n × n integer grid [0, n]², two counter-clockwise triangles per square.
fn grid_2d(n: u32) -> Mesh {
    let mut vertices = Vec::new();
    for j in 0..=n {
        for i in 0..=n {
            vertices.extend([f64::from(i), f64::from(j)]);
        }
    }
    let id = |i: u32, j: u32| j * (n + 1) + i;
    let mut faces = Vec::new();
    for j in 0..n {
        for i in 0..n {
            let (a, b, c, d) = (id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
            faces.extend([a, b, c, a, c, d]);
        }
    }
    Mesh {
        vertices,
        faces,
        ..Mesh::empty(2)
    }
}

/// A deterministic pseudo-random stream in [0, 1).
fn lcg(state: &mut u64) -> f64 {
    *state = state
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    (*state >> 11) as f64 / (1u64 << 53) as f64
}

fn total_area(m: &Mesh) -> f64 {
    face_areas(m).iter().map(|a| a.abs()).sum()
}

fn num_degenerate(m: &Mesh) -> usize {
    m.face_iter()
        .filter(|f| {
            let p = |i: usize| m.point3(f[i] as usize);
            f[0] == f[1] || f[1] == f[2] || f[0] == f[2] || collinear3d(p(0), p(1), p(2))
        })
        .count()
}

/// Each input face's area equals the total area of the output faces that name
/// it as their source, and the face attribute "id" follows the source.
fn check_sources(input: &Mesh, out: &Mesh, sources: &[u32], rel: f64) {
    assert_eq!(sources.len(), out.num_faces());
    let (ain, aout) = (face_areas(input), face_areas(out));
    let mut per = vec![0.0; input.num_faces()];
    for (f, &s) in sources.iter().enumerate() {
        per[s as usize] += aout[f].abs();
    }
    let scale = total_area(input).max(f64::MIN_POSITIVE);
    for (s, (&a, &b)) in ain.iter().zip(&per).enumerate() {
        // A zero-area source (a degenerate input face) keeps no area.
        assert!(
            (a.abs() - b).abs() <= rel * scale,
            "source {s}: {a} in, {b} out"
        );
    }
    if let Some(id) = out.attributes.get("id") {
        let want: Vec<f64> = sources.iter().map(|&s| f64::from(s)).collect();
        assert_eq!(id.values, want);
    }
}

fn with_face_ids(mut m: Mesh) -> Mesh {
    let ids = (0..m.num_faces()).map(|f| f as f64).collect();
    m.attributes
        .insert("id".into(), Attribute::new(Domain::Face, 1, ids));
    m
}

// ------------------------------------------------------ degenerated triangles

#[test]
fn degenerate_oracles() {
    // The box is left alone.
    let cube = cube_surface(1.0, 1);
    assert_eq!((cube.num_vertices(), cube.num_faces()), (8, 12));
    let (out, info) = remove_degenerated_triangles(&cube, 5).unwrap();
    assert_eq!(out, cube);
    assert_eq!(info.ori_face_indices, (0..12).collect::<Vec<u32>>());
    assert_eq!((info.num_iterations, info.num_degenerate_left), (0, 0));

    // Face [2, 1, 3] is degenerate with 3 on the hypotenuse of face 0.
    let v = [
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.5, 0.5, 0.0],
    ];
    let (out, info) =
        remove_degenerated_triangles(&tri_mesh(&v, &[[0, 1, 2], [2, 1, 3]]), 5).unwrap();
    assert_eq!((out.num_vertices(), out.num_faces()), (4, 2));
    assert_eq!(info.ori_face_indices, vec![0, 0]);
    assert_eq!(num_degenerate(&out), 0);
    // Face 0 = (0, 1, 2) has the edge 1 → 2: it becomes (1, 3, 0), (3, 2, 0).
    assert_eq!(out.faces, vec![1, 3, 0, 3, 2, 0]);
    assert_eq!(info.num_face_split, 1);
    // The same degenerate face twice.
    let (out, info) =
        remove_degenerated_triangles(&tri_mesh(&v, &[[0, 1, 2], [2, 1, 3], [2, 1, 3]]), 5).unwrap();
    assert_eq!((out.num_vertices(), out.num_faces()), (4, 2));
    assert_eq!(info.ori_face_indices, vec![0, 0]);

    // A zero-length edge: vertices 3 and 4 coincide.
    let v5 = [v[0], v[1], v[2], v[3], v[3]];
    let (out, info) =
        remove_degenerated_triangles(&tri_mesh(&v5, &[[0, 1, 2], [2, 1, 3], [2, 1, 4]]), 5)
            .unwrap();
    assert_eq!((out.num_vertices(), out.num_faces()), (4, 2));
    assert_eq!(info.ori_face_indices, vec![0, 0]);
    assert_eq!(num_degenerate(&out), 0);

    // Three degenerate faces along the x-axis under one good face.
    let line = |xs: &[f64]| -> Vec<[f64; 3]> { xs.iter().map(|&x| [x, 0.0, 0.0]).collect() };
    let mut v6 = line(&[0.0, 1.0, 2.0, 3.0, 4.0]);
    v6.push([2.0, 1.0, 0.0]);
    let faces = [[0, 1, 4], [1, 2, 4], [2, 3, 4], [0, 4, 5]];
    let m = tri_mesh(&v6, &faces);
    let (out, info) = remove_degenerated_triangles(&m, 5).unwrap();
    assert_eq!((out.num_vertices(), out.num_faces()), (6, 4));
    assert_eq!(info.ori_face_indices, vec![3; 4]);
    assert_eq!(num_degenerate(&out), 0);
    assert!((total_area(&out) - total_area(&m)).abs() < 1e-15);

    // A single degenerate triangle, all-degenerate input, two coincident corners,
    // a repeated index: all removed.
    let single = tri_mesh(&line(&[0.0, 1.0, 2.0]), &[[0, 1, 2]]);
    let all = tri_mesh(&line(&[0.0, 1.0, 2.0, 3.0, 4.0, 2.5]), &faces);
    let coincident = tri_mesh(
        &[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 0.0, 0.0]],
        &[[0, 1, 2]],
    );
    let repeated = tri_mesh(&v, &[[0, 1, 1]]);
    for m in [single, all, coincident, repeated] {
        let (out, info) = remove_degenerated_triangles(&m, 5).unwrap();
        assert_eq!((out.num_vertices(), out.num_faces()), (0, 0));
        assert!(info.ori_face_indices.is_empty());
    }

    // Raw arrays give the same.
    let (rv, rf, rinfo) = remove_degenerated_triangles_raw(3, &m.vertices, &m.faces, 5).unwrap();
    let (out, info) = remove_degenerated_triangles(&m, 5).unwrap();
    assert_eq!((rv, rf, rinfo), (out.vertices, out.faces, info));
}

#[test]
fn degenerate_in_2d_keeps_the_orientation() {
    // A fan of three counter-clockwise triangles over the segment (0,0)-(4,0)
    // with vertices at x = 1, 3 on it, and the slivers along the segment.
    let m = tri_mesh_2d(
        &[[0.0, 0.0], [1.0, 0.0], [3.0, 0.0], [4.0, 0.0], [2.0, 2.0]],
        &[[0, 3, 4], [0, 1, 3], [1, 2, 3]],
    );
    // Faces 1 and 2 are clockwise-degenerate slivers (zero area) under face 0.
    let (out, info) = remove_degenerated_triangles(&m, 5).unwrap();
    assert_eq!(num_degenerate(&out), 0);
    assert_eq!(num_inverted_triangles(&out), 0);
    assert_eq!(out.num_faces(), 3);
    assert_eq!(info.ori_face_indices, vec![0; 3]);
    assert_eq!(out.dim, 2);
    assert!((total_area(&out) - 4.0).abs() < 1e-15);
    let quads = Mesh {
        vertices: vec![0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0],
        faces: vec![0, 1, 2, 3],
        vertex_per_face: 4,
        ..Mesh::empty(2)
    };
    assert!(matches!(
        remove_degenerated_triangles(&quads, 5),
        Err(AlgoError::InvalidMesh(_))
    ));
}

/// Replaces face `f` = (a, b, c), edge ab at `j`, by (a, m, c), (m, b, c) with m
/// at a + t·(b − a) (a new vertex), and adds the degenerate (a, b, m) that keeps
/// the surface closed and oriented.
fn insert_on_edge(m: &mut Mesh, f: usize, j: usize, t: f64) {
    let face = [m.faces[3 * f], m.faces[3 * f + 1], m.faces[3 * f + 2]];
    let (a, b, c) = (face[j], face[(j + 1) % 3], face[(j + 2) % 3]);
    let (pa, pb) = (m.point3(a as usize), m.point3(b as usize));
    let p: Vec<f64> = (0..m.dim).map(|k| pa[k] + t * (pb[k] - pa[k])).collect();
    let id = m.num_vertices() as u32;
    m.vertices.extend(p);
    m.faces[3 * f..3 * f + 3].copy_from_slice(&[a, id, c]);
    m.faces.extend([id, b, c, a, b, id]);
}

/// The faces around `v`, and one link edge (x, y) of them.
fn star(m: &Mesh, v: u32) -> Vec<usize> {
    (0..m.num_faces())
        .filter(|&f| m.face(f).contains(&v))
        .collect()
}

fn neighbours(m: &Mesh, v: u32) -> Vec<u32> {
    let mut n: Vec<u32> = star(m, v)
        .into_iter()
        .flat_map(|f| m.face(f).to_vec())
        .filter(|&w| w != v)
        .collect();
    n.sort_unstable();
    n.dedup();
    n
}

/// Moves each of up to `count` vertices, chosen with stars far apart, exactly
/// onto the midpoint of one of its link edges (its star is convex, so the other
/// faces of the star keep their orientation or become degenerate too).
fn move_onto_link_edges(m: &mut Mesh, movable: &[u32], count: usize, state: &mut u64) {
    let mut blocked = vec![false; m.num_vertices()];
    let mut moved = 0;
    for &v in movable {
        if moved == count {
            break;
        }
        if blocked[v as usize] || lcg(state) < 0.3 {
            continue;
        }
        let ring = neighbours(m, v);
        for &w in &ring {
            blocked[w as usize] = true;
            for x in neighbours(m, w) {
                blocked[x as usize] = true;
            }
        }
        let faces = star(m, v);
        let f = faces[(lcg(state) * faces.len() as f64) as usize];
        let others: Vec<u32> = m.face(f).iter().copied().filter(|&w| w != v).collect();
        let (px, py) = (m.point3(others[0] as usize), m.point3(others[1] as usize));
        for k in 0..m.dim {
            m.vertices[v as usize * m.dim + k] = 0.5 * (px[k] + py[k]);
        }
        moved += 1;
    }
}

/// The guarantees on one input: no degenerate triangle left, area kept (per
/// source face too), no new vertex, deterministic; returns the output.
fn check_degenerate_removal(m: &Mesh, what: &str) -> (Mesh, DegenerateInfo) {
    let (out, info) = remove_degenerated_triangles(m, 100).unwrap();
    assert_eq!(info.num_degenerate_left, 0, "{what}");
    assert_eq!(num_degenerate(&out), 0, "{what}");
    let (a0, a1) = (total_area(m), total_area(&out));
    assert!((a0 - a1).abs() <= 1e-12 * a0, "{what}: area {a0} → {a1}");
    check_sources(m, &out, &info.ori_face_indices, 1e-12);
    // Positions never change: every output vertex is an input vertex.
    let d = m.dim;
    let inputs: Vec<&[f64]> = m.vertices.chunks_exact(d).collect();
    for p in out.vertices.chunks_exact(d) {
        assert!(inputs.contains(&p), "{what}: new vertex {p:?}");
    }
    let again = remove_degenerated_triangles(m, 100).unwrap();
    assert_eq!(
        again,
        (out.clone(), info.clone()),
        "{what}: not deterministic"
    );
    (out, info)
}

#[test]
fn slivers_and_needles_on_a_closed_cube_are_removed() {
    let mut state = 11u64;
    let (mut merged, mut split, mut iterations) = (0, 0, 0);
    for round in 0..12 {
        let mut m = cube_surface(4.0, 4);
        let n0 = m.num_faces();
        // Vertices inside the square faces of the box, to move.
        if round % 3 == 2 {
            let movable: Vec<u32> = (0..m.num_vertices() as u32)
                .filter(|&v| {
                    let p = m.point3(v as usize);
                    let inside = p.iter().filter(|&&x| x > 0.0 && x < 4.0).count();
                    inside == 2 && !star(&m, v).is_empty()
                })
                .collect();
            move_onto_link_edges(&mut m, &movable, 6, &mut state);
            assert!(num_degenerate(&m) >= 6, "round {round}: too few moved");
        }
        // T-junctions covered by slivers (t in (0, 1)) and needles (t = 0, a
        // zero-length edge), each on a different input face.
        let mut used = vec![false; n0];
        for _ in 0..(2 + round) {
            let f = (lcg(&mut state) * n0 as f64) as usize;
            if used[f] {
                continue;
            }
            used[f] = true;
            let j = (lcg(&mut state) * 3.0) as usize;
            let t = [0.0, 0.25, 0.5, 0.75][(lcg(&mut state) * 4.0) as usize];
            insert_on_edge(&mut m, f, j, t);
        }
        let m = with_face_ids(m);
        assert!(num_degenerate(&m) > 0, "round {round}");
        let c = surface_checks(&m);
        assert!(
            c.closed && c.edge_manifold && c.oriented,
            "round {round} input"
        );
        let (out, info) = check_degenerate_removal(&m, &format!("round {round}"));
        merged += info.num_vertex_merged;
        split += info.num_face_split;
        iterations = iterations.max(info.num_iterations);
        let c = surface_checks(&out);
        assert!(
            c.closed && c.edge_manifold && c.vertex_manifold && c.oriented,
            "round {round}: {c:?}"
        );
        assert_eq!(c.euler_characteristic, 2, "round {round}");
    }
    // Both steps were exercised, and chains needing more than one iteration.
    assert!(
        merged > 0 && split > 0 && iterations > 1,
        "{merged} {split} {iterations}"
    );
}

#[test]
fn moved_vertices_on_a_2d_grid_are_resolved() {
    let mut state = 5u64;
    for round in 0..6 {
        let mut m = grid_2d(9);
        // Interior vertices: their stars are convex polygons, so moving one onto
        // its link keeps the area.
        let movable: Vec<u32> = (0..m.num_vertices() as u32)
            .filter(|v| (1..9).contains(&(v % 10)) && (1..9).contains(&(v / 10)))
            .collect();
        move_onto_link_edges(&mut m, &movable, 8, &mut state);
        for _ in 0..round {
            let f = (lcg(&mut state) * m.num_faces() as f64) as usize;
            insert_on_edge(&mut m, f, 0, 0.5);
        }
        let m = with_face_ids(m);
        assert!(num_degenerate(&m) > 0);
        assert_eq!(num_inverted_triangles(&m), 0);
        let (out, info) = check_degenerate_removal(&m, &format!("2d round {round}"));
        assert!(info.num_face_split > 0);
        assert_eq!(num_inverted_triangles(&out), 0, "2d round {round}");
        assert!((total_area(&out) - 81.0).abs() < 1e-12);
        let c = surface_checks(&out);
        assert!(c.edge_manifold && c.oriented, "2d round {round}: {c:?}");
    }
}

#[test]
fn too_few_iterations_are_reported() {
    // Degenerate faces created by splitting one degenerate face's neighbour wait
    // for the next iteration: a stack of slivers needs several.
    let mut m = cube_surface(1.0, 1);
    for t in [0.5, 0.5, 0.5] {
        insert_on_edge(&mut m, 0, 0, t);
    }
    // Innermost sliver first: splitting its neighbour, the next sliver, leaves
    // two degenerate halves for the next iteration.
    let mut tris: Vec<u32> = m.faces.chunks_exact(3).rev().flatten().copied().collect();
    std::mem::swap(&mut m.faces, &mut tris);
    let (one, info1) = remove_degenerated_triangles(&m, 1).unwrap();
    let (_, info) = remove_degenerated_triangles(&m, 100).unwrap();
    assert!(info.num_iterations > 1);
    assert_eq!(info.num_degenerate_left, 0);
    assert_eq!(info1.num_iterations, 1);
    assert_eq!(info1.num_degenerate_left, num_degenerate(&one));
    assert!(info1.num_degenerate_left > 0);
    let (zero, info0) = remove_degenerated_triangles(&m, 0).unwrap();
    assert_eq!(zero.num_faces(), m.num_faces());
    assert_eq!(info0.num_degenerate_left, num_degenerate(&m));
}

// ---------------------------------------------------------- obtuse triangles

fn max_angle(m: &Mesh) -> f64 {
    let mut worst: f64 = 0.0;
    for f in m.face_iter() {
        let p = |i: usize| m.point3(f[i] as usize);
        for i in 0..3 {
            let (o, a, b) = (p(i), p((i + 1) % 3), p((i + 2) % 3));
            let u = [a[0] - o[0], a[1] - o[1], a[2] - o[2]];
            let w = [b[0] - o[0], b[1] - o[1], b[2] - o[2]];
            let dot = u[0] * w[0] + u[1] * w[1] + u[2] * w[2];
            let c = [
                u[1] * w[2] - u[2] * w[1],
                u[2] * w[0] - u[0] * w[2],
                u[0] * w[1] - u[1] * w[0],
            ];
            let s = (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt();
            worst = worst.max(s.atan2(dot).to_degrees());
        }
    }
    worst
}

#[test]
fn obtuse_oracles() {
    // Nothing to remove.
    let right = tri_mesh(
        &[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        &[[0, 1, 2]],
    );
    let (out, info) = remove_obtuse_triangles(&right, 120.0, 5).unwrap();
    assert_eq!(out, right);
    assert_eq!((info.num_triangle_split, info.num_obtuse_left), (0, 0));
    assert_eq!(info.ori_face_indices, vec![0]);
    // PyMesh's C++ test: two good triangles at 135°.
    let good = tri_mesh(
        &[
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [0.5, 1.0, 0.0],
            [0.5, -1.0, 0.0],
        ],
        &[[0, 1, 2], [0, 3, 1]],
    );
    assert_eq!(remove_obtuse_triangles(&good, 135.0, 5).unwrap().0, good);

    // A single obtuse triangle: two faces.
    let v = [
        [0.0, 0.0, 0.0],
        [1.0, 0.1, 0.0],
        [-1.0, 0.1, 0.0],
        [0.0, 0.2, 0.0],
    ];
    let single = tri_mesh(&v[..3], &[[0, 1, 2]]);
    let (out, info) = remove_obtuse_triangles(&single, 120.0, 5).unwrap();
    assert_eq!(out.num_faces(), 2);
    assert_eq!(out.num_vertices(), 4);
    assert_eq!(info.num_triangle_split, 1);
    assert_eq!(info.ori_face_indices, vec![0, 0]);
    // The new vertex is the foot of the altitude from vertex 0.
    assert_eq!(out.vertices[9..12], [0.0, 0.1, 0.0]);

    // Two obtuse triangles sharing their longest edge: four faces.
    let double1 = tri_mesh(&v, &[[0, 1, 2], [2, 1, 3]]);
    let (out, info) = remove_obtuse_triangles(&double1, 120.0, 5).unwrap();
    assert_eq!(out.num_faces(), 4);
    assert_eq!(info.num_obtuse_left, 0);
    assert!(max_angle(&out) <= 90.0 + 1e-9);

    // Not sharing it: more than four.
    let mut v2 = v;
    v2[3] = [5.0, 0.2, 0.0];
    let double2 = tri_mesh(&v2, &[[0, 1, 2], [2, 1, 3]]);
    let (out, info) = remove_obtuse_triangles(&double2, 120.0, 5).unwrap();
    assert!(out.num_faces() > 4);
    assert_eq!(info.num_triangle_split, out.num_faces() - 2);

    let (rv, rf, rinfo) =
        remove_obtuse_triangles_raw(3, &double2.vertices, &double2.faces, 120.0, 5).unwrap();
    assert_eq!((rv, rf, rinfo), (out.vertices, out.faces, info));
}

#[test]
fn obtuse_refuses_bad_input() {
    let right = tri_mesh(
        &[[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]],
        &[[0, 1, 2]],
    );
    for a in [90.0, 45.0, 180.0, 200.0, f64::NAN] {
        assert!(matches!(
            remove_obtuse_triangles(&right, a, 5),
            Err(AlgoError::InvalidParameter { .. })
        ));
    }
    let quads = Mesh {
        vertices: vec![0.0, 0.0, 1.0, 0.0, 1.0, 1.0, 0.0, 1.0],
        faces: vec![0, 1, 2, 3],
        vertex_per_face: 4,
        ..Mesh::empty(2)
    };
    assert!(matches!(
        remove_obtuse_triangles(&quads, 120.0, 5),
        Err(AlgoError::InvalidMesh(_))
    ));
}

#[test]
fn obtuse_in_2d_stays_counter_clockwise() {
    let m = tri_mesh_2d(
        &[[0.0, 0.0], [1.0, 0.1], [-1.0, 0.1], [5.0, 0.2], [0.0, -3.0]],
        &[[0, 1, 2], [2, 1, 3], [2, 4, 0]],
    );
    let m = {
        // Make every face counter-clockwise.
        let mut m = m;
        let areas = face_areas(&m);
        for (f, a) in areas.iter().enumerate() {
            if *a < 0.0 {
                m.faces.swap(3 * f + 1, 3 * f + 2);
            }
        }
        m
    };
    let (out, info) = remove_obtuse_triangles(&m, 100.0, 50).unwrap();
    assert_eq!(out.dim, 2);
    assert_eq!(num_inverted_triangles(&out), 0);
    assert_eq!(info.num_obtuse_left, 0);
    assert!(max_angle(&out) <= 100.0);
    check_sources(&m, &out, &info.ori_face_indices, 1e-12);
}

/// An icosphere stretched along x: a closed surface with many obtuse triangles.
fn stretched_sphere(order: u32, sx: f64) -> Mesh {
    let mut m = generate_icosphere(1.0, &[0.0, 0.0, 0.0], order).unwrap();
    m.attributes.clear();
    for p in m.vertices.chunks_exact_mut(3) {
        p[0] *= sx;
    }
    m
}

#[test]
fn obtuse_splits_keep_area_manifold_and_attributes() {
    for (order, sx, limit, iterations) in [
        (1, 4.0, 120.0, 100),
        (2, 8.0, 150.0, 100),
        (2, 8.0, 120.0, 3),
        (0, 8.0, 100.0, 100),
    ] {
        let what = format!("order {order} sx {sx} limit {limit}");
        let mut m = with_face_ids(stretched_sphere(order, sx));
        let xs: Vec<f64> = m.vertices.chunks_exact(3).map(|p| p[0]).collect();
        m.attributes
            .insert("x".into(), Attribute::new(Domain::Vertex, 1, xs));
        assert!(max_angle(&m) > limit, "{what}: nothing to do");
        let (out, info) = remove_obtuse_triangles(&m, limit, iterations).unwrap();
        assert!(info.num_triangle_split > 0, "{what}");
        assert_eq!(
            out.num_faces(),
            m.num_faces() + info.num_triangle_split,
            "{what}"
        );
        let (a0, a1) = (total_area(&m), total_area(&out));
        assert!((a0 - a1).abs() <= 1e-12 * a0, "{what}: area {a0} → {a1}");
        check_sources(&m, &out, &info.ori_face_indices, 1e-12);
        let c = surface_checks(&out);
        assert!(
            c.closed && c.edge_manifold && c.vertex_manifold && c.oriented,
            "{what}: {c:?}"
        );
        assert_eq!(c.euler_characteristic, 2, "{what}");
        // Interpolated attributes: "x" is still the x coordinate.
        let x = &out.attributes["x"].values;
        for (v, p) in out.vertices.chunks_exact(3).enumerate() {
            assert!((x[v] - p[0]).abs() <= 1e-12 * sx, "{what}: vertex {v}");
        }
        // What is left is reported.
        let left = out
            .face_iter()
            .filter(|f| {
                let one = tri_mesh(
                    &[
                        out.point3(f[0] as usize),
                        out.point3(f[1] as usize),
                        out.point3(f[2] as usize),
                    ],
                    &[[0, 1, 2]],
                );
                max_angle(&one) > limit
            })
            .count();
        assert_eq!(info.num_obtuse_left, left, "{what}");
        if iterations == 100 {
            assert_eq!(left, 0, "{what}");
            assert!(max_angle(&out) <= limit, "{what}");
        } else {
            assert_eq!(info.num_iterations, iterations, "{what}");
            assert!(left > 0, "{what}: expected more iterations to be needed");
        }
        let again = remove_obtuse_triangles(&m, limit, iterations).unwrap();
        assert_eq!(again, (out, info), "{what}: not deterministic");
    }
}

#[test]
fn clean_meshes_pass_through_unchanged() {
    // The fast path (nothing to do) must give what the full pass gives: the mesh.
    use pymesh_algo::cleanup::{remove_degenerated_triangles, remove_obtuse_triangles};
    let m = pymesh_algo::generate::generate_icosphere(1.0, &[0.0; 3], 2).unwrap();
    let (a, i) = remove_degenerated_triangles(&m, 5).unwrap();
    assert_eq!(a, m);
    assert_eq!(
        i.ori_face_indices,
        (0..m.num_faces() as u32).collect::<Vec<_>>()
    );
    let (b, i) = remove_obtuse_triangles(&m, 150.0, 5).unwrap();
    assert_eq!(b, m);
    assert_eq!(i.num_triangle_split, 0);
    // One isolated vertex: the full pass runs and drops it.
    let mut iso = m.clone();
    iso.vertices.extend([5.0, 5.0, 5.0]);
    let (c, _) = remove_degenerated_triangles(&iso, 5).unwrap();
    assert_eq!(c, m);
    let (c, _) = remove_obtuse_triangles(&iso, 150.0, 5).unwrap();
    assert_eq!(c, m);
}
