//! Remeshing: PyMesh's oracles (pymesh-anchor §3.1, §3.2) and the guarantees of
//! subdivide, split_long_edges and the element conversions.

use pymesh_algo::AlgoError;
use pymesh_algo::generate::{BoxParams, generate_box_mesh, generate_icosphere};
use pymesh_algo::remesh::{
    SubdivisionMethod, hex_to_tet, quad_to_tri, split_long_edges, subdivide, tet_to_hex,
};
use pymesh_core::geometry::voxel_volumes;
use pymesh_core::predicates::orient2d;
use pymesh_core::topology::{EdgeTable, surface_checks};
use pymesh_core::volume::{boundary_faces, tet_orientations};
use pymesh_core::{Domain, Mesh};

fn tri_mesh(dim: usize, vertices: Vec<f64>, faces: Vec<u32>) -> Mesh {
    Mesh::from_faces(dim, vertices, faces, 3).unwrap()
}

fn box_mesh(dim: usize, simplex: bool, samples: usize, sym: bool) -> Mesh {
    generate_box_mesh(&BoxParams {
        box_min: vec![0.0; dim],
        box_max: vec![1.0; dim],
        num_samples: vec![samples],
        using_simplex: simplex,
        keep_symmetry: sym,
        ..BoxParams::default()
    })
    .unwrap()
}

/// The boundary of the unit cube: 8 vertices, 12 outward triangles.
fn cube() -> Mesh {
    let mut m = box_mesh(3, true, 1, false);
    m.voxels.clear();
    m.attributes.clear();
    m
}

/// Two triangles of the unit square, counter-clockwise.
fn square() -> Mesh {
    tri_mesh(
        2,
        vec![0., 0., 1., 0., 1., 1., 0., 1.],
        vec![0, 1, 2, 0, 2, 3],
    )
}

fn right_triangle() -> Mesh {
    tri_mesh(2, vec![0., 0., 1., 0., 0., 1.], vec![0, 1, 2])
}

fn with_x_attribute(mut m: Mesh) -> Mesh {
    let x: Vec<f64> = (0..m.num_vertices()).map(|i| m.vertex(i)[0]).collect();
    m.set_attribute("vertex_x", Domain::Vertex, 1, x).unwrap();
    m
}

fn assert_x_attribute(m: &Mesh) {
    let a = m.attribute("vertex_x").expect("vertex_x carried");
    assert_eq!(a.rows(), m.num_vertices());
    for i in 0..m.num_vertices() {
        assert_eq!(a.values[i], m.vertex(i)[0], "vertex {i}");
    }
}

fn max_edge(m: &Mesh) -> f64 {
    let t = EdgeTable::new(m);
    t.edges
        .iter()
        .map(|&[a, b]| {
            let (p, q) = (m.vertex(a as usize), m.vertex(b as usize));
            p.iter()
                .zip(q)
                .map(|(x, y)| (x - y) * (x - y))
                .sum::<f64>()
                .sqrt()
        })
        .fold(0.0, f64::max)
}

fn closed_manifold(m: &Mesh) -> bool {
    let c = surface_checks(m);
    c.closed && c.edge_manifold && c.vertex_manifold && c.oriented
}

fn euler(m: &Mesh) -> i64 {
    surface_checks(m).euler_characteristic
}

fn face_area(m: &Mesh, f: &[u32]) -> f64 {
    let p = |i: u32| m.point3(i as usize);
    let (a, b, c) = (p(f[0]), p(f[1]), p(f[2]));
    let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    let v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    let n = [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ];
    0.5 * (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt()
}

fn total_area(m: &Mesh) -> f64 {
    m.face_iter().map(|f| face_area(m, f)).sum()
}

/// Deterministic pseudo-random numbers in [0, 1).
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

// ---------------------------------------------------------------- subdivide

#[test]
fn subdivide_counts_match_pymesh() {
    // PyMesh C++ tests: 2D square 4 v / 2 f → 9 v / 8 f; cube 8 / 12 → 26 / 48.
    for method in [SubdivisionMethod::Simple, SubdivisionMethod::Loop] {
        let (m, map) = subdivide(&square(), 1, method).unwrap();
        assert_eq!((m.num_vertices(), m.num_faces()), (9, 8));
        assert_eq!(map, vec![0, 0, 0, 0, 1, 1, 1, 1]);
        let (m, map) = subdivide(&cube(), 1, method).unwrap();
        assert_eq!((m.num_vertices(), m.num_faces()), (26, 48));
        assert!(map.iter().enumerate().all(|(i, &f)| f as usize == i / 4));
        m.validate().unwrap();
    }
}

#[test]
fn subdivide_counts_per_order_and_euler() {
    let ico = generate_icosphere(1.0, &[0.0; 3], 0).unwrap();
    for method in [SubdivisionMethod::Simple, SubdivisionMethod::Loop] {
        let mut v = ico.num_vertices();
        let mut f = ico.num_faces();
        for order in 0..4 {
            let (m, map) = subdivide(&ico, order, method).unwrap();
            assert_eq!((m.num_vertices(), m.num_faces()), (v, f), "order {order}");
            assert_eq!(map.len(), f);
            let step = 4usize.pow(order as u32);
            assert!(map.iter().enumerate().all(|(i, &p)| p as usize == i / step));
            assert_eq!(euler(&m), 2);
            assert!(closed_manifold(&m));
            let e = EdgeTable::new(&m).len();
            v += e;
            f *= 4;
        }
    }
    // An icosphere of order 2, subdivided twice: 4² times the faces.
    let s = generate_icosphere(1.0, &[0.0; 3], 2).unwrap();
    let (m, _) = subdivide(&s, 2, SubdivisionMethod::Simple).unwrap();
    assert_eq!(m.num_faces(), 16 * s.num_faces());
    assert_eq!(m.num_faces(), 20 * 4usize.pow(4));
    assert_eq!(m.num_vertices(), 10 * 4usize.pow(4) + 2);
}

#[test]
fn simple_subdivision_places_midpoints() {
    let tri = tri_mesh(
        3,
        vec![0.0, 0.0, 0.0, 3.0, 0.5, 0.0, 1.0, 2.0, 7.0],
        vec![0, 1, 2],
    );
    let (m, map) = subdivide(&tri, 1, SubdivisionMethod::Simple).unwrap();
    assert_eq!(map, vec![0; 4]);
    // Old vertices first, unchanged; then edges (0,1), (0,2), (1,2) in sorted order.
    assert_eq!(&m.vertices[..9], &tri.vertices[..]);
    let mid = |a: usize, b: usize| -> Vec<f64> {
        (0..3)
            .map(|c| (tri.vertex(a)[c] + tri.vertex(b)[c]) / 2.0)
            .collect()
    };
    assert_eq!(m.vertex(3), &mid(0, 1)[..]);
    assert_eq!(m.vertex(4), &mid(0, 2)[..]);
    assert_eq!(m.vertex(5), &mid(1, 2)[..]);
    // (a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca).
    assert_eq!(m.faces, vec![0, 3, 4, 3, 1, 5, 4, 5, 2, 3, 5, 4]);
    // Exact area: 4 children of a quarter each.
    let a = face_area(&tri, &[0, 1, 2]);
    for f in m.face_iter() {
        assert!((face_area(&m, f) - a / 4.0).abs() <= 1e-12 * a);
    }
}

#[test]
fn simple_subdivision_interpolates_attributes() {
    let mut m = with_x_attribute(cube());
    let ids: Vec<f64> = (0..12).map(f64::from).collect();
    m.set_attribute("face_id", Domain::Face, 1, ids).unwrap();
    let (out, map) = subdivide(&m, 2, SubdivisionMethod::Simple).unwrap();
    assert_x_attribute(&out);
    let f = out.attribute("face_id").unwrap();
    assert_eq!(f.rows(), out.num_faces());
    for (i, &p) in map.iter().enumerate() {
        assert_eq!(f.values[i], f64::from(p));
    }
    // Loop interpolates attributes linearly too: the old rows are unchanged.
    let (out, _) = subdivide(&m, 1, SubdivisionMethod::Loop).unwrap();
    let a = out.attribute("vertex_x").unwrap();
    assert_eq!(&a.values[..8], &m.attribute("vertex_x").unwrap().values[..]);
}

#[test]
fn loop_subdivision_stays_closed_and_inside() {
    for (name, mesh) in [
        ("cube", cube()),
        (
            "icosahedron",
            generate_icosphere(1.0, &[0.0; 3], 0).unwrap(),
        ),
    ] {
        let (lo, hi) = mesh.bbox().unwrap();
        let (m, _) = subdivide(&mesh, 3, SubdivisionMethod::Loop).unwrap();
        assert!(closed_manifold(&m), "{name}");
        assert_eq!(euler(&m), 2);
        for v in m.vertices.chunks_exact(3) {
            for k in 0..3 {
                assert!(v[k] >= lo[k] && v[k] <= hi[k], "{name}: {v:?}");
            }
        }
        // It shrinks: the unit sphere's icosahedron moves strictly inside.
        if name == "icosahedron" {
            let r = m
                .vertices
                .chunks_exact(3)
                .map(|v| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt())
                .fold(0.0, f64::max);
            assert!(r < 1.0 - 1e-3, "{r}");
        }
    }
}

#[test]
fn loop_weights_on_a_regular_vertex() {
    // A regular hexagon fan around the origin: the centre (valence 6) stays put
    // (β = 1/16 over a symmetric ring), a rim edge midpoint is exact.
    let mut v = vec![0.0, 0.0];
    for k in 0..6 {
        let t = std::f64::consts::PI / 3.0 * k as f64;
        v.extend_from_slice(&[t.cos(), t.sin()]);
    }
    let faces: Vec<u32> = (0..6).flat_map(|k| [0, 1 + k, 1 + (k + 1) % 6]).collect();
    let m = tri_mesh(2, v, faces);
    let (out, _) = subdivide(&m, 1, SubdivisionMethod::Loop).unwrap();
    assert!(out.vertex(0).iter().all(|x| x.abs() < 1e-15));
    // The spoke (0,1) is interior: 3/8 (p0 + p1) + 1/8 (p2 + p6).
    let t = EdgeTable::new(&m);
    let e = t.edges.binary_search(&[0, 1]).unwrap();
    let want_x = 0.375 * 1.0 + 0.125 * (m.vertex(2)[0] + m.vertex(6)[0]);
    assert!((out.vertex(7 + e)[0] - want_x).abs() < 1e-15);
    // The rim vertex 1 has two boundary edges: 3/4 p1 + 1/8 (p2 + p6).
    let want = [
        0.75 * 1.0 + 0.125 * (m.vertex(2)[0] + m.vertex(6)[0]),
        0.125 * (m.vertex(2)[1] + m.vertex(6)[1]),
    ];
    assert!((out.vertex(1)[0] - want[0]).abs() < 1e-15);
    assert!((out.vertex(1)[1] - want[1]).abs() < 1e-15);
}

#[test]
fn loop_boundary_stays_on_the_square() {
    // A flat square of two triangles (in 3D, z = 0): everything stays in the plane;
    // boundary edge vertices are midpoints on the square's sides, and the corners,
    // each on two boundary edges, follow the B-spline rule 1/8, 3/4, 1/8.
    let sq = tri_mesh(
        3,
        vec![0., 0., 0., 1., 0., 0., 1., 1., 0., 0., 1., 0.],
        vec![0, 1, 2, 0, 2, 3],
    );
    let (m, _) = subdivide(&sq, 1, SubdivisionMethod::Loop).unwrap();
    assert!(m.vertices.chunks_exact(3).all(|v| v[2] == 0.0));
    assert_eq!(m.vertex(0), &[0.125, 0.125, 0.0]);
    assert_eq!(m.vertex(1), &[0.875, 0.125, 0.0]);
    let t = EdgeTable::new(&sq);
    for (e, &[a, b]) in t.edges.iter().enumerate() {
        let p = m.vertex(4 + e);
        if t.uses[e] == 1 {
            let on_side = p[0] == 0.0 || p[0] == 1.0 || p[1] == 0.0 || p[1] == 1.0;
            assert!(on_side, "edge ({a},{b}) -> {p:?}");
        } else {
            // The diagonal (0, 2): 3/8 (p0 + p2) + 1/8 (p1 + p3) = (1/2, 1/2).
            assert_eq!(p, &[0.5, 0.5, 0.0]);
        }
    }
    // The boundary of the output stays inside the square and the output is a disc.
    let c = surface_checks(&m);
    assert_eq!((c.num_boundary_loops, c.euler_characteristic), (1, 1));
    assert!(
        m.vertices
            .chunks_exact(3)
            .all(|v| (0.0..=1.0).contains(&v[0]) && (0.0..=1.0).contains(&v[1]))
    );
}

#[test]
fn loop_crease_corners_stay_fixed() {
    // Three triangles on one edge (non-manifold): its endpoints are on one crease
    // edge each plus boundary edges: vertex 0 has crease edges (0,1),(0,2),(0,3),(0,4)
    // — four — so it is a corner and stays put.
    let m = tri_mesh(
        3,
        vec![0., 0., 0., 1., 0., 0., 0., 1., 0., 0., -1., 0., 0., 0., 1.],
        vec![0, 1, 2, 1, 0, 3, 0, 1, 4],
    );
    let (out, _) = subdivide(&m, 1, SubdivisionMethod::Loop).unwrap();
    assert_eq!(out.vertex(0), m.vertex(0));
    assert_eq!(out.vertex(1), m.vertex(1));
    // The non-manifold edge's vertex is its midpoint.
    let t = EdgeTable::new(&m);
    let e = t.edges.binary_search(&[0, 1]).unwrap();
    assert_eq!(out.vertex(5 + e), &[0.5, 0.0, 0.0]);
}

#[test]
fn subdivide_edge_cases() {
    // Order 0: unchanged, identity.
    let m = cube();
    assert_eq!(
        subdivide(&m, 0, SubdivisionMethod::Loop).unwrap(),
        (m.clone(), (0..12).collect())
    );
    // Empty mesh, any order.
    let (e, map) = subdivide(&Mesh::empty(3), 1000, SubdivisionMethod::Loop).unwrap();
    assert_eq!((e.num_vertices(), e.num_faces(), map.len()), (0, 0, 0));
    // Quads are refused, as are absurd orders.
    let q = box_mesh(2, false, 1, false);
    assert!(matches!(
        subdivide(&q, 1, SubdivisionMethod::Simple),
        Err(AlgoError::InvalidMesh(_))
    ));
    assert!(matches!(
        subdivide(&m, 40, SubdivisionMethod::Simple),
        Err(AlgoError::InvalidParameter { name: "order", .. })
    ));
    // A degenerate face (repeated index) and an isolated vertex: no panic, counts hold.
    let d = tri_mesh(
        3,
        vec![0., 0., 0., 1., 0., 0., 0., 1., 0., 5., 5., 5.],
        vec![0, 1, 2, 0, 0, 1],
    );
    for method in [SubdivisionMethod::Simple, SubdivisionMethod::Loop] {
        let (out, map) = subdivide(&d, 2, method).unwrap();
        out.validate().unwrap();
        assert_eq!(out.num_faces(), 32);
        assert_eq!(map.len(), 32);
        assert_eq!(out.vertex(3), &[5., 5., 5.]);
        assert!(out.vertices.iter().all(|x| x.is_finite()));
    }
    // Voxels are dropped with their attributes.
    let tets = box_mesh(3, true, 1, false);
    let (s, _) = subdivide(&tets, 1, SubdivisionMethod::Simple).unwrap();
    assert!(s.voxels.is_empty() && s.attribute("cell_index").is_none());
}

#[test]
fn subdivide_is_deterministic() {
    let s = generate_icosphere(1.0, &[0.0; 3], 1).unwrap();
    for method in [SubdivisionMethod::Simple, SubdivisionMethod::Loop] {
        assert_eq!(
            subdivide(&s, 2, method).unwrap(),
            subdivide(&s, 2, method).unwrap()
        );
    }
}

#[test]
fn subdivide_2d_keeps_area_and_orientation() {
    let (m, _) = subdivide(&square(), 3, SubdivisionMethod::Simple).unwrap();
    assert_eq!(m.num_faces(), 2 * 64);
    assert!((total_area(&m) - 1.0).abs() < 1e-12);
    for f in m.face_iter() {
        let p = |i: u32| [m.vertex(i as usize)[0], m.vertex(i as usize)[1]];
        assert_eq!(orient2d(p(f[0]), p(f[1]), p(f[2])), 1);
    }
}

// ---------------------------------------------------------------- split_long_edges

#[test]
fn split_right_triangle_oracles() {
    // PyMesh test_split_long_edges: max 2.0 → unchanged; 1.4 → 2 faces; 0.9 → > 2.
    let t = right_triangle();
    let (m, map) = split_long_edges(&t, 2.0).unwrap();
    assert_eq!(
        (m.vertices.clone(), m.faces.clone()),
        (t.vertices.clone(), t.faces.clone())
    );
    assert_eq!(map, vec![0]);
    let (m, map) = split_long_edges(&t, 1.4).unwrap();
    assert_eq!((m.num_vertices(), m.num_faces()), (4, 2));
    assert_eq!(m.vertex(3), &[0.5, 0.5]);
    assert_eq!(map, vec![0, 0]);
    let (m, map) = split_long_edges(&t, 0.9).unwrap();
    assert!(m.num_faces() > 2);
    assert!(max_edge(&m) <= 0.9);
    assert!(map.iter().all(|&f| f == 0));
    assert!((total_area(&m) - 0.5).abs() < 1e-15);
}

#[test]
fn split_pymesh_cpp_oracles() {
    // LongEdgeRemoval: a right triangle at its own max length → 4 v / 2 f.
    let t = right_triangle();
    let (m, _) = split_long_edges(&t, 1.0).unwrap();
    assert_eq!((m.num_vertices(), m.num_faces()), (4, 2));
}

/// Every output triangle has the orientation of its source face and positive area.
fn assert_split_valid(input: &Mesh, out: &Mesh, map: &[u32], limit: f64) {
    out.validate().unwrap();
    assert_eq!(map.len(), out.num_faces());
    let longest = max_edge(out);
    assert!(longest <= limit * (1.0 + 1e-12), "{longest} > {limit}");
    let normal = |m: &Mesh, f: &[u32]| {
        let p = |i: u32| m.point3(i as usize);
        let (a, b, c) = (p(f[0]), p(f[1]), p(f[2]));
        let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        let v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
        [
            u[1] * v[2] - u[2] * v[1],
            u[2] * v[0] - u[0] * v[2],
            u[0] * v[1] - u[1] * v[0],
        ]
    };
    let mut area = vec![0.0; input.num_faces()];
    for (f, &src) in out.face_iter().zip(map) {
        let n = normal(out, f);
        let n0 = normal(input, input.face(src as usize));
        let dot: f64 = (0..3).map(|k| n[k] * n0[k]).sum();
        assert!(dot > 0.0, "face {f:?} of {src} flipped or flat");
        area[src as usize] += face_area(out, f);
    }
    for (s, f) in input.face_iter().enumerate() {
        let a0 = face_area(input, f);
        assert!(
            (area[s] - a0).abs() <= 1e-9 * a0,
            "face {s}: {} vs {a0}",
            area[s]
        );
    }
}

#[test]
fn split_guarantee_on_random_triangles() {
    let mut rng = Rng(7);
    for round in 0..200 {
        let dim = if round % 2 == 0 { 2 } else { 3 };
        let v: Vec<f64> = (0..3 * dim).map(|_| 10.0 * rng.next() - 5.0).collect();
        let mut m = tri_mesh(dim, v, vec![0, 1, 2]);
        if dim == 2 && face_area(&m, &[0, 1, 2]) == 0.0 {
            continue;
        }
        if dim == 2 {
            let p = |i: usize| [m.vertex(i)[0], m.vertex(i)[1]];
            if orient2d(p(0), p(1), p(2)) < 0 {
                m.faces = vec![0, 2, 1];
            }
        }
        let limit = 0.05 + 3.0 * rng.next();
        let m = with_x_attribute(m);
        let (out, map) = split_long_edges(&m, limit).unwrap();
        assert_split_valid(&m, &out, &map, limit);
        assert_x_attribute(&out);
    }
}

#[test]
fn split_large_thin_and_obtuse_triangles() {
    // Faces many times the limit in both directions need chords split again.
    for (name, v, limit) in [
        ("equilateral", vec![0., 0., 10., 0., 5., 8.660254], 0.1),
        ("needle", vec![0., 0., 10., 0., 5., 0.001], 0.1),
        ("cap", vec![0., 0., 10., 0., 5., 0.5], 0.05),
        ("obtuse", vec![0., 0., 10., 0., 9.9, 0.2], 0.01),
        ("right", vec![0., 0., 3., 0., 0., 3.], 0.02),
    ] {
        let m = tri_mesh(2, v, vec![0, 1, 2]);
        let (out, map) = split_long_edges(&m, limit).unwrap();
        assert!(out.num_faces() > 100, "{name}");
        assert_split_valid(&m, &out, &map, limit);
        let c = surface_checks(&out);
        assert_eq!(
            (c.num_boundary_loops, c.euler_characteristic),
            (1, 1),
            "{name}"
        );
    }
}

#[test]
fn split_keeps_an_icosphere_closed() {
    let s = generate_icosphere(1.0, &[0.0; 3], 1).unwrap();
    for limit in [0.5, 0.2, 0.07] {
        let (out, map) = split_long_edges(&s, limit).unwrap();
        assert!(closed_manifold(&out), "{limit}");
        assert_eq!(euler(&out), 2);
        assert_split_valid(&s, &out, &map, limit);
    }
}

#[test]
fn split_keeps_short_faces_untouched() {
    // Two triangles: a small one far away stays as it is, in place.
    let m = tri_mesh(
        2,
        vec![0., 0., 10., 0., 0., 1., 20., 0., 20.1, 0., 20., 0.1],
        vec![0, 1, 2, 3, 4, 5],
    );
    let (out, map) = split_long_edges(&m, 1.0).unwrap();
    let last = out.num_faces() - 1;
    assert_eq!(out.face(last), &[3, 4, 5]);
    assert_eq!(map[last], 1);
    assert!(map[..last].iter().all(|&f| f == 0));
    assert_split_valid(&m, &out, &map, 1.0);
    // PyMesh C++: the 10-long edge needs 10 pieces.
    let t = EdgeTable::new(&out);
    let on_axis = t
        .edges
        .iter()
        .filter(|&&[a, b]| {
            out.vertex(a as usize)[1] == 0.0
                && out.vertex(b as usize)[1] == 0.0
                && out.vertex(a as usize)[0] <= 10.0
                && out.vertex(b as usize)[0] <= 10.0
        })
        .count();
    assert_eq!(on_axis, 10);
}

#[test]
fn split_carries_attributes_and_is_deterministic() {
    let mut s = with_x_attribute(generate_icosphere(2.0, &[0.0; 3], 0).unwrap());
    let ids: Vec<f64> = (0..20).map(f64::from).collect();
    s.set_attribute("face_id", Domain::Face, 1, ids).unwrap();
    let (a, map) = split_long_edges(&s, 0.3).unwrap();
    assert_x_attribute(&a);
    let f = a.attribute("face_id").unwrap();
    for (i, &p) in map.iter().enumerate() {
        assert_eq!(f.values[i], f64::from(p));
    }
    assert_eq!((a.clone(), map.clone()), split_long_edges(&s, 0.3).unwrap());
}

#[test]
fn split_edge_cases() {
    let t = right_triangle();
    for bad in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            split_long_edges(&t, bad),
            Err(AlgoError::InvalidParameter {
                name: "max_edge_length",
                ..
            })
        ));
    }
    assert!(matches!(
        split_long_edges(&t, 1e-300),
        Err(AlgoError::InvalidParameter { .. })
    ));
    let (e, map) = split_long_edges(&Mesh::empty(3), 1.0).unwrap();
    assert_eq!((e.num_faces(), map.len()), (0, 0));
    assert!(matches!(
        split_long_edges(&box_mesh(2, false, 1, false), 1.0),
        Err(AlgoError::InvalidMesh(_))
    ));
    // Degenerate faces: a repeated index, and three collinear corners.
    let d = tri_mesh(
        2,
        vec![0., 0., 5., 0., 2., 0., 0., 3.],
        vec![0, 0, 1, 0, 1, 2, 0, 1, 3],
    );
    let (out, map) = split_long_edges(&d, 0.7).unwrap();
    out.validate().unwrap();
    assert_eq!(map.len(), out.num_faces());
    assert!(max_edge(&out) <= 0.7 * (1.0 + 1e-12));
    // The non-degenerate face keeps its area and orientation.
    let kept: f64 = out
        .face_iter()
        .zip(&map)
        .filter(|(_, s)| **s == 2)
        .map(|(f, _)| face_area(&out, f))
        .sum();
    assert!((kept - 7.5).abs() < 1e-12);
}

// ---------------------------------------------------------------- quad_to_tri

#[test]
fn quad_to_tri_oracles() {
    // PyMesh test_quad_to_tri: 1 quad → 2 tris (4 with keep_symmetry), cell_index
    // all 0, bbox preserved.
    let q = box_mesh(2, false, 1, false);
    for (sym, n, nv) in [(false, 2, 4), (true, 4, 5)] {
        let (m, map) = quad_to_tri(&q, sym).unwrap();
        assert_eq!((m.num_faces(), m.num_vertices()), (n, nv));
        assert_eq!(m.vertex_per_face, 3);
        assert_eq!(map, vec![0; n]);
        assert_eq!(m.attribute("cell_index").unwrap().values, vec![0.0; n]);
        assert_eq!(m.bbox(), q.bbox());
        assert!((total_area(&m) - 1.0).abs() < 1e-15);
        for f in m.face_iter() {
            let p = |i: u32| [m.vertex(i as usize)[0], m.vertex(i as usize)[1]];
            assert_eq!(orient2d(p(f[0]), p(f[1]), p(f[2])), 1);
        }
    }
    let (m, _) = quad_to_tri(&q, false).unwrap();
    // The diagonal from corner 0 to corner 2.
    let f = &q.faces;
    assert_eq!(m.faces, vec![f[0], f[1], f[2], f[0], f[2], f[3]]);
}

#[test]
fn quad_to_tri_on_a_hex_mesh_gives_its_surface() {
    // The boundary quads of a hex mesh become triangles; the hexes are dropped.
    let h = hexes(2);
    let (m, map) = quad_to_tri(&h, false).unwrap();
    assert_eq!(m.num_faces(), 2 * h.num_faces());
    assert!(m.voxels.is_empty() && m.attribute("cell_index").is_none());
    assert_eq!(map.len(), m.num_faces());
    assert!(closed_manifold(&m));
    assert!((pymesh_core::geometry::enclosed_volume(&m) - 1.0).abs() < 1e-12);
    assert_x_attribute(&m);
}

#[test]
fn quad_to_tri_grid_and_passthrough() {
    let q = with_x_attribute(box_mesh(2, false, 3, false));
    let (m, map) = quad_to_tri(&q, true).unwrap();
    assert_eq!((m.num_faces(), m.num_vertices()), (36, 16 + 9));
    assert_x_attribute(&m);
    let cell = m.attribute("cell_index").unwrap();
    for (i, &p) in map.iter().enumerate() {
        assert_eq!(p as usize, i / 4);
        assert_eq!(
            cell.values[i],
            q.attribute("cell_index").unwrap().values[p as usize]
        );
    }
    assert!(surface_checks(&m).oriented);
    let t = square();
    assert_eq!(quad_to_tri(&t, true).unwrap(), (t.clone(), vec![0, 1]));
    assert_eq!(
        quad_to_tri(&Mesh::empty(2), false).unwrap().1,
        Vec::<u32>::new()
    );
}

// ---------------------------------------------------------------- hex_to_tet

fn hexes(samples: usize) -> Mesh {
    let mut m = box_mesh(3, false, samples, false);
    let x: Vec<f64> = (0..m.num_vertices()).map(|i| m.vertex(i)[0]).collect();
    m.set_attribute("vertex_x", Domain::Vertex, 1, x).unwrap();
    m
}

fn assert_tets_fill(m: &Mesh, volume: f64) {
    m.validate().unwrap();
    assert!(tet_orientations(m).iter().all(|&o| o == 1));
    let total: f64 = voxel_volumes(m).iter().sum();
    assert!((total - volume).abs() < 1e-12, "{total}");
    // Conforming: the boundary of the tets is a closed oriented surface whose
    // enclosed volume is the tets' volume, and `faces` is that boundary.
    assert_eq!(m.faces, boundary_faces(&m.voxels, 4));
    assert!(closed_manifold(m));
    let enclosed = pymesh_core::geometry::enclosed_volume(m);
    assert!((enclosed - volume).abs() < 1e-12);
}

#[test]
fn hex_to_tet_oracles() {
    // PyMesh test_hex_to_tet: 1 hex, keep_symmetry → 24 tets; 2³ hexes → 192 tets;
    // bbox preserved.
    let h = hexes(1);
    let (m, map) = hex_to_tet(&h, true, 0).unwrap();
    assert_eq!((m.num_voxels(), m.num_vertices()), (24, 8 + 6 + 1));
    assert_eq!(map, vec![0; 24]);
    assert_eq!(m.bbox(), h.bbox());
    assert_tets_fill(&m, 1.0);
    let h2 = hexes(2);
    let (m, map) = hex_to_tet(&h2, true, 0).unwrap();
    assert_eq!(m.num_voxels(), 192);
    assert_eq!(m.num_vertices(), 27 + 36 + 8);
    assert_eq!(m.bbox(), h2.bbox());
    assert!(map.iter().enumerate().all(|(i, &p)| p as usize == i / 24));
    assert_tets_fill(&m, 1.0);
    assert_x_attribute(&m);
    let cell = m.attribute("cell_index").unwrap();
    assert!(
        map.iter()
            .enumerate()
            .all(|(i, &p)| cell.values[i] == f64::from(p))
    );
}

#[test]
fn hex_to_tet_six_tets_are_conforming() {
    for samples in [1, 2, 3] {
        let h = hexes(samples);
        let (m, map) = hex_to_tet(&h, false, 0).unwrap();
        let n = samples * samples * samples;
        assert_eq!(
            (m.num_voxels(), m.num_vertices()),
            (6 * n, h.num_vertices())
        );
        assert!(map.iter().enumerate().all(|(i, &p)| p as usize == i / 6));
        assert_tets_fill(&m, 1.0);
        assert_eq!(m.faces.len() / 3, 2 * 6 * samples * samples);
    }
    // Renumbered vertices (a reversed order) still give a conforming split.
    let mut h = hexes(2);
    let nv = h.num_vertices() as u32;
    let mut v = vec![0.0; h.vertices.len()];
    for i in 0..nv as usize {
        let j = nv as usize - 1 - i;
        v[3 * j..3 * j + 3].copy_from_slice(&h.vertices[3 * i..3 * i + 3]);
    }
    h.vertices = v;
    for x in h.voxels.iter_mut() {
        *x = nv - 1 - *x;
    }
    h.attributes.clear();
    let (m, _) = hex_to_tet(&h, false, 0).unwrap();
    assert_tets_fill(&m, 1.0);
}

#[test]
fn hex_to_tet_conforms_under_any_numbering() {
    // Random vertex numberings of a 3×3×3 hex grid: each hex's cone apex and face
    // diagonals change, the split stays conforming and positive.
    let base = hexes(3);
    let nv = base.num_vertices();
    let mut rng = Rng(11);
    for _ in 0..10 {
        let mut perm: Vec<u32> = (0..nv as u32).collect();
        for i in (1..nv).rev() {
            let j = (rng.next() * (i + 1) as f64) as usize;
            perm.swap(i, j);
        }
        let mut h = base.clone();
        h.attributes.clear();
        for (i, &p) in perm.iter().enumerate() {
            let p = p as usize;
            h.vertices[3 * p..3 * p + 3].copy_from_slice(base.vertex(i));
        }
        for x in h.voxels.iter_mut() {
            *x = perm[*x as usize];
        }
        let (m, _) = hex_to_tet(&h, false, 0).unwrap();
        assert_eq!(m.num_voxels(), 6 * 27);
        assert_tets_fill(&m, 1.0);
    }
}

#[test]
fn hex_to_tet_subdivides_first() {
    let h = hexes(1);
    let (m, map) = hex_to_tet(&h, false, 1).unwrap();
    assert_eq!((m.num_voxels(), m.num_vertices()), (48, 27));
    assert_eq!(map, vec![0; 48]);
    assert_tets_fill(&m, 1.0);
    assert_x_attribute(&m);
    let (m, _) = hex_to_tet(&hexes(2), true, 2).unwrap();
    assert_eq!(m.num_voxels(), 8 * 64 * 24);
    assert_tets_fill(&m, 1.0);
    assert_x_attribute(&m);
}

#[test]
fn hex_to_tet_edge_cases_and_determinism() {
    let t = box_mesh(3, true, 1, false);
    assert_eq!(
        hex_to_tet(&t, true, 3).unwrap(),
        (t.clone(), (0..6).collect())
    );
    let (e, map) = hex_to_tet(
        &Mesh {
            vertex_per_voxel: 8,
            ..Mesh::empty(3)
        },
        true,
        99,
    )
    .unwrap();
    assert_eq!((e.num_voxels(), map.len()), (0, 0));
    // A 2D quad mesh declaring hexes but holding none: its vertices pass through.
    let q = Mesh {
        vertex_per_voxel: 8,
        ..box_mesh(2, false, 1, false)
    };
    let (e, _) = hex_to_tet(&q, false, 0).unwrap();
    e.validate().unwrap();
    assert_eq!((e.dim, e.num_vertices(), e.num_voxels()), (2, 4, 0));
    let mut bad = hexes(1);
    bad.dim = 2;
    bad.vertices.truncate(16);
    assert!(matches!(
        hex_to_tet(&bad, false, 0),
        Err(AlgoError::InvalidMesh(_))
    ));
    assert!(matches!(
        hex_to_tet(&hexes(1), false, 30),
        Err(AlgoError::InvalidParameter {
            name: "subdiv_order",
            ..
        })
    ));
    // A degenerate hex (repeated corners): no panic.
    let mut d = hexes(1);
    d.voxels[6] = d.voxels[0];
    d.attributes.clear();
    for sym in [false, true] {
        let (m, _) = hex_to_tet(&d, sym, 1).unwrap();
        m.validate().unwrap();
    }
    let h = hexes(2);
    assert_eq!(
        hex_to_tet(&h, false, 1).unwrap(),
        hex_to_tet(&h, false, 1).unwrap()
    );
}

// ---------------------------------------------------------------- tet_to_hex

#[test]
fn tet_to_hex_splits_each_tet_in_four() {
    let t = box_mesh(3, true, 2, false);
    let nt = t.num_voxels();
    let mut t2 = t.clone();
    let x: Vec<f64> = (0..t.num_vertices()).map(|i| t.vertex(i)[0]).collect();
    t2.set_attribute("vertex_x", Domain::Vertex, 1, x).unwrap();
    let (m, map) = tet_to_hex(&t2).unwrap();
    m.validate().unwrap();
    assert_eq!(m.num_voxels(), 4 * nt);
    assert_eq!(m.vertex_per_voxel, 8);
    assert!(map.iter().enumerate().all(|(i, &p)| p as usize == i / 4));
    // Vertices: corners + one per unique edge, triangle and tet.
    let mut edges = std::collections::BTreeSet::new();
    let mut tris = std::collections::BTreeSet::new();
    for v in t.voxel_iter() {
        for a in 0..4 {
            for b in a + 1..4 {
                edges.insert([v[a].min(v[b]), v[a].max(v[b])]);
                for c in b + 1..4 {
                    let mut k = [v[a], v[b], v[c]];
                    k.sort();
                    tris.insert(k);
                }
            }
        }
    }
    assert_eq!(
        m.num_vertices(),
        t.num_vertices() + edges.len() + tris.len() + nt
    );
    let vols = voxel_volumes(&m);
    assert!(vols.iter().all(|&v| v > 0.0));
    assert!((vols.iter().sum::<f64>() - 1.0).abs() < 1e-12);
    // Boundary quads: closed, oriented, enclosing the unit cube.
    assert_eq!(m.vertex_per_face, 4);
    assert_eq!(m.faces, boundary_faces(&m.voxels, 8));
    assert!(closed_manifold(&m));
    assert!((pymesh_core::geometry::enclosed_volume(&m) - 1.0).abs() < 1e-12);
    let a = m.attribute("vertex_x").unwrap();
    for i in 0..m.num_vertices() {
        assert!((a.values[i] - m.vertex(i)[0]).abs() < 1e-15);
    }
    let cell = m.attribute("cell_index").unwrap();
    let src = t.attribute("cell_index").unwrap();
    assert!(
        map.iter()
            .enumerate()
            .all(|(i, &p)| cell.values[i] == src.values[p as usize])
    );
    assert_eq!(tet_to_hex(&t2).unwrap(), (m, map));
}

#[test]
fn tet_to_hex_edge_cases() {
    let h = hexes(1);
    assert_eq!(tet_to_hex(&h).unwrap(), (h.clone(), vec![0]));
    let (e, map) = tet_to_hex(&Mesh::empty(3)).unwrap();
    assert_eq!((e.num_voxels(), map.len()), (0, 0));
    // A flat tet: no panic.
    let flat = Mesh {
        vertices: vec![0., 0., 0., 1., 0., 0., 0., 1., 0., 1., 1., 0.],
        voxels: vec![0, 1, 2, 3, 0, 0, 1, 2],
        ..Mesh::empty(3)
    };
    let (m, _) = tet_to_hex(&flat).unwrap();
    m.validate().unwrap();
    assert_eq!(m.num_voxels(), 8);
    // Round trip: hexes of tets of hexes still fill the cube.
    let (t, _) = hex_to_tet(&hexes(1), false, 0).unwrap();
    let (m, _) = tet_to_hex(&t).unwrap();
    assert!(voxel_volumes(&m).iter().all(|&v| v > 0.0));
}
