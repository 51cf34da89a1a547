use std::collections::{BTreeSet, HashMap};

use pymesh_predicates::{collinear3d, orient2d, orient3d};

use super::*;

/// SplitMix64: reproducible test inputs without a dependency.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }

    fn int(&mut self, n: u64) -> f64 {
        (self.next() % n) as f64
    }
}

fn cube(n: usize, rng: &mut Rng) -> Vec<f64> {
    (0..3 * n).map(|_| rng.unit()).collect()
}

fn sphere(n: usize, rng: &mut Rng) -> Vec<f64> {
    let mut out = Vec::with_capacity(3 * n);
    while out.len() < 3 * n {
        let p = [
            2.0 * rng.unit() - 1.0,
            2.0 * rng.unit() - 1.0,
            2.0 * rng.unit() - 1.0,
        ];
        let r = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
        if r > 0.1 && r <= 1.0 {
            out.extend(p.map(|x| x / r));
        }
    }
    out
}

fn p3(points: &[f64], i: u32) -> [f64; 3] {
    let i = i as usize;
    [points[3 * i], points[3 * i + 1], points[3 * i + 2]]
}

/// Every property a full-dimensional 3D hull must have, checked exactly.
fn check_3d(points: &[f64], h: &Hull) {
    assert_eq!(h.dim, 3);
    assert_eq!(h.degeneracy, Degeneracy::None);
    let nv = h.num_vertices();
    let v = |i: u32| p3(&h.vertices, i);
    // Vertices are input points, in input order.
    for (k, &s) in h.source_vertex.iter().enumerate() {
        assert_eq!(v(k as u32), p3(points, s));
    }
    assert!(h.source_vertex.windows(2).all(|w| w[0] < w[1]));
    // Closed, oriented, manifold: every directed edge once, with its reverse.
    let mut edges: HashMap<(u32, u32), usize> = HashMap::new();
    for f in h.faces.chunks_exact(3) {
        assert!(!collinear3d(v(f[0]), v(f[1]), v(f[2])), "degenerate face");
        for e in 0..3 {
            *edges.entry((f[e], f[(e + 1) % 3])).or_default() += 1;
        }
    }
    for (&(a, b), &c) in &edges {
        assert_eq!(c, 1, "edge ({a}, {b}) used {c} times");
        assert!(edges.contains_key(&(b, a)), "edge ({a}, {b}) has no twin");
    }
    let used: BTreeSet<u32> = h.faces.iter().copied().collect();
    assert_eq!(used.len(), nv, "isolated hull vertex");
    let chi = nv as i64 - (edges.len() / 2) as i64 + h.num_faces() as i64;
    assert_eq!(chi, 2, "Euler characteristic");
    // Every input point is inside or on every face's plane.
    for f in h.faces.chunks_exact(3) {
        for i in 0..(points.len() / 3) as u32 {
            assert!(orient3d(v(f[0]), v(f[1]), v(f[2]), p3(points, i)) <= 0);
        }
    }
}

/// Each hull vertex is extreme: strictly outside the hull of the input without it.
fn check_extreme(points: &[f64], h: &Hull) {
    for k in 0..h.num_vertices() as u32 {
        let q = p3(&h.vertices, k);
        let rest: Vec<f64> = points
            .chunks_exact(3)
            .filter(|p| *p != q)
            .flatten()
            .copied()
            .collect();
        let r = convex_hull(&rest, 3).unwrap();
        let rv = |i: u32| p3(&r.vertices, i);
        let outside = r.degeneracy != Degeneracy::None
            || r.faces
                .chunks_exact(3)
                .any(|f| orient3d(rv(f[0]), rv(f[1]), rv(f[2]), q) > 0);
        assert!(outside, "hull vertex {k} is not extreme");
    }
}

fn corners() -> Vec<f64> {
    (0..8)
        .flat_map(|b| [(b & 1) as f64, ((b >> 1) & 1) as f64, ((b >> 2) & 1) as f64])
        .collect()
}

#[test]
fn cube_with_interior_face_and_edge_points() {
    let mut pts = vec![0.5, 0.5, 0.5, 0.25, 0.75, 0.5];
    pts.extend(corners());
    // Face centres, edge midpoints, points on faces.
    pts.extend([0.5, 0.5, 0.0, 0.5, 0.5, 1.0, 0.0, 0.5, 0.5, 1.0, 0.3, 0.7]);
    pts.extend([0.5, 0.0, 0.0, 1.0, 1.0, 0.5, 0.0, 0.25, 1.0, 0.75, 1.0, 1.0]);
    let h = convex_hull(&pts, 3).unwrap();
    assert_eq!(h.num_vertices(), 8);
    assert_eq!(h.num_faces(), 12);
    assert_eq!(h.num_facets, 6);
    assert_eq!(h.source_vertex, (2..10).collect::<Vec<u32>>());
    check_3d(&pts, &h);
}

#[test]
fn tetrahedron() {
    let pts = [
        0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.1, 0.1, 0.1,
    ];
    let h = convex_hull(&pts, 3).unwrap();
    assert_eq!((h.num_vertices(), h.num_faces()), (4, 4));
    assert_eq!(h.source_vertex, [0, 1, 2, 3]);
    check_3d(&pts, &h);
    // Outward: the origin's opposite face is (1, 2, 3) with the normal (1, 1, 1).
    let f: BTreeSet<[u32; 3]> = h.faces.chunks_exact(3).map(canonical).collect();
    assert!(f.contains(&canonical(&[1, 2, 3])));
}

/// A triangle rotated to start at its smallest index (orientation kept).
fn canonical(f: &[u32]) -> [u32; 3] {
    let k = (0..3).min_by_key(|&k| f[k]).unwrap();
    [f[k], f[(k + 1) % 3], f[(k + 2) % 3]]
}

#[test]
fn regular_icosahedron() {
    let t = (1.0 + 5f64.sqrt()) / 2.0;
    let mut pts = Vec::new();
    for &(a, b) in &[(1.0, t), (-1.0, t), (1.0, -t), (-1.0, -t)] {
        pts.extend([0.0, a, b, a, b, 0.0, b, 0.0, a]);
    }
    pts.extend([0.0, 0.0, 0.0, 0.3, -0.2, 0.1]);
    let h = convex_hull(&pts, 3).unwrap();
    assert_eq!(
        (h.num_vertices(), h.num_faces(), h.num_facets),
        (12, 20, 20)
    );
    check_3d(&pts, &h);
}

#[test]
fn integer_grid_gives_the_box() {
    let mut pts = Vec::new();
    for x in 0..5 {
        for y in 0..4 {
            for z in 0..3 {
                pts.extend([x as f64, y as f64, z as f64]);
            }
        }
    }
    let h = convex_hull(&pts, 3).unwrap();
    assert_eq!((h.num_vertices(), h.num_faces(), h.num_facets), (8, 12, 6));
    check_3d(&pts, &h);
}

#[test]
fn duplicates_resolve_to_the_smallest_index() {
    let c = corners();
    let mut pts = Vec::new();
    for _ in 0..50 {
        pts.extend(&c);
        pts.extend([0.5, 0.5, 0.5]);
    }
    let h = convex_hull(&pts, 3).unwrap();
    assert_eq!((h.num_vertices(), h.num_faces()), (8, 12));
    assert_eq!(h.source_vertex, (0..8).collect::<Vec<u32>>());
    check_3d(&pts, &h);
}

#[test]
fn many_duplicates_with_the_prefilter() {
    let mut rng = Rng(7);
    let base = sphere(300, &mut rng);
    let mut pts = Vec::new();
    for _ in 0..40 {
        pts.extend(&base);
    }
    let h = convex_hull(&pts, 3).unwrap();
    assert_eq!(h.num_vertices(), 300);
    assert_eq!(h.source_vertex, (0..300).collect::<Vec<u32>>());
}

#[test]
fn coplanar_points_give_a_one_sided_polygon() {
    let mut rng = Rng(3);
    let mut pts = Vec::new();
    let mut flat = Vec::new();
    for _ in 0..200 {
        let (x, y) = (rng.unit(), rng.unit());
        pts.extend([x, y, 0.5]);
        flat.extend([x, y]);
    }
    let h = convex_hull(&pts, 3).unwrap();
    assert_eq!(h.degeneracy, Degeneracy::Coplanar);
    let h2 = convex_hull(&flat, 2).unwrap();
    assert_eq!(h.source_vertex, h2.source_vertex);
    assert_eq!(h.faces, h2.faces);
    assert_eq!(h.segments.len(), 2 * h.num_vertices());
    // Facing +z.
    let v = |i: u32| p3(&h.vertices, i);
    for f in h.faces.chunks_exact(3) {
        assert_eq!(orient3d(v(f[0]), v(f[1]), v(f[2]), [0.0, 0.0, 1.0]), 1);
    }
}

#[test]
fn tilted_coplanar_square_with_edge_points() {
    // The plane x + 2y + 3z = 6 through a square's corners and points on its sides.
    let q = |s: f64, t: f64| [s, t, (6.0 - s - 2.0 * t) / 3.0];
    let mut pts = Vec::new();
    for (s, t) in [
        (0.0, 0.0),
        (3.0, 0.0),
        (3.0, 3.0),
        (0.0, 3.0),
        (1.5, 0.0),
        (3.0, 1.5),
    ] {
        pts.extend(q(s, t));
    }
    pts.extend(q(1.5, 1.5));
    // (6 - s - 2t) / 3 is exact for these values.
    let h = convex_hull(&pts, 3).unwrap();
    assert_eq!(h.degeneracy, Degeneracy::Coplanar);
    assert_eq!(h.num_vertices(), 4);
    assert_eq!(h.num_faces(), 2);
    let set: BTreeSet<u32> = h.source_vertex.iter().copied().collect();
    assert_eq!(set, BTreeSet::from([0, 1, 2, 3]));
}

#[test]
fn collinear_points_give_the_two_ends() {
    let mut pts = Vec::new();
    for i in [3, 1, 4, 1, 5, 9, 2, 6] {
        let t = i as f64;
        pts.extend([1.0 + t, 2.0 - 2.0 * t, 0.5 * t]);
    }
    let h = convex_hull(&pts, 3).unwrap();
    assert_eq!(h.degeneracy, Degeneracy::Collinear);
    assert_eq!(h.source_vertex, [1, 5]);
    assert!(h.faces.is_empty());
    assert_eq!(h.segments, [0, 1]);
    let h2 = convex_hull(&[0.0, 0.0, 2.0, 2.0, 1.0, 1.0], 2).unwrap();
    assert_eq!(h2.degeneracy, Degeneracy::Collinear);
    assert_eq!(h2.source_vertex, [0, 1]);
}

#[test]
fn single_points_and_small_inputs() {
    let h = convex_hull(&[1.0, 2.0, 3.0], 3).unwrap();
    assert_eq!(h.degeneracy, Degeneracy::Point);
    assert_eq!(h.source_vertex, [0]);
    let h = convex_hull(&[1.0, 2.0, 3.0, 1.0, 2.0, 3.0], 3).unwrap();
    assert_eq!(
        (h.degeneracy, h.source_vertex.clone()),
        (Degeneracy::Point, vec![0])
    );
    let h = convex_hull(&[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0], 3).unwrap();
    assert_eq!(h.degeneracy, Degeneracy::Coplanar);
    assert_eq!(h.num_faces(), 1);
    let h = convex_hull(&[5.0, 5.0], 2).unwrap();
    assert_eq!(h.degeneracy, Degeneracy::Point);
}

#[test]
fn square_with_collinear_boundary_points_2d() {
    let pts = [
        0.5, 0.5, 0.0, 0.0, 1.0, 0.0, 0.5, 0.0, 1.0, 1.0, 1.0, 0.5, 0.0, 1.0, 0.0, 0.25, 0.0, 0.0,
    ];
    let h = convex_hull(&pts, 2).unwrap();
    assert_eq!(h.degeneracy, Degeneracy::None);
    // Counter-clockwise from the lexicographically smallest point (0, 0).
    assert_eq!(h.source_vertex, [1, 2, 4, 6]);
    assert_eq!(h.faces, [0, 1, 2, 0, 2, 3]);
    assert_eq!(h.segments, [0, 1, 1, 2, 2, 3, 3, 0]);
    assert_eq!(h.to_mesh().dim, 2);
}

#[test]
fn random_2d_hulls_are_convex_and_contain_everything() {
    let mut rng = Rng(11);
    for trial in 0..20 {
        let n = 50 + 40 * trial;
        let pts: Vec<f64> = (0..2 * n)
            .map(|_| {
                if trial % 2 == 0 {
                    rng.unit()
                } else {
                    rng.int(12)
                }
            })
            .collect();
        let h = convex_hull(&pts, 2).unwrap();
        let m = h.num_vertices();
        let v = |i: usize| [h.vertices[2 * (i % m)], h.vertices[2 * (i % m) + 1]];
        for i in 0..m {
            assert_eq!(orient2d(v(i), v(i + 1), v(i + 2)), 1, "not strictly convex");
            for p in pts.chunks_exact(2) {
                assert!(orient2d(v(i), v(i + 1), [p[0], p[1]]) >= 0);
            }
        }
    }
}

#[test]
fn random_3d_hulls_satisfy_every_property() {
    let mut rng = Rng(5);
    for trial in 0..12 {
        let n = 100 + 150 * trial;
        let pts = match trial % 3 {
            0 => cube(n, &mut rng),
            1 => sphere(n, &mut rng),
            // Small integers: many coplanar facets, points on edges, duplicates.
            _ => (0..3 * n).map(|_| rng.int(6)).collect(),
        };
        let h = convex_hull(&pts, 3).unwrap();
        check_3d(&pts, &h);
        if trial < 6 {
            check_extreme(&pts, &h);
        }
    }
}

#[test]
fn integer_points_have_no_vertex_on_a_facet_or_edge() {
    let mut rng = Rng(9);
    for _ in 0..5 {
        let pts: Vec<f64> = (0..3 * 400).map(|_| rng.int(4)).collect();
        let h = convex_hull(&pts, 3).unwrap();
        check_3d(&pts, &h);
        check_extreme(&pts, &h);
    }
}

#[test]
fn prefilter_does_not_change_the_hull() {
    let mut rng = Rng(13);
    for pts in [cube(30_000, &mut rng), sphere(6_000, &mut rng)] {
        let h = convex_hull(&pts, 3).unwrap();
        let frame = filter::Frame::of(&pts);
        let kept = prefilter::survivors(&pts, &frame).unwrap();
        assert!(kept.len() <= pts.len() / 3);
        let all = filter::Points::gather(&pts, (0..(pts.len() / 3) as u32).collect(), &frame);
        let quickhull::Start::Simplex(s) = quickhull::initial_simplex(&all) else {
            panic!("not degenerate");
        };
        let faces = quickhull::quickhull(&all, s).unwrap();
        let (tris, nf) = facets::merge_coplanar(&all, &faces).unwrap();
        let plain = facets::assemble(&pts, &all, &tris, nf);
        assert_eq!(h.source_vertex, plain.source_vertex);
        let a: BTreeSet<[u32; 3]> = h.faces.chunks_exact(3).map(canonical).collect();
        let b: BTreeSet<[u32; 3]> = plain.faces.chunks_exact(3).map(canonical).collect();
        assert_eq!(a, b);
    }
}

#[test]
fn prefilter_drops_interior_points() {
    let mut rng = Rng(17);
    let pts = cube(100_000, &mut rng);
    let frame = filter::Frame::of(&pts);
    let kept = prefilter::survivors(&pts, &frame).unwrap();
    assert!(kept.len() < 30_000, "{} of 100000 kept", kept.len());
}

#[test]
fn same_output_for_any_thread_count() {
    let mut rng = Rng(19);
    let pts = cube(50_000, &mut rng);
    let run = |threads| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| convex_hull(&pts, 3).unwrap())
    };
    let one = run(1);
    assert_eq!(one, run(2));
    assert_eq!(one, run(3));
}

#[test]
fn far_from_the_origin_and_tiny_scales() {
    let make = |scale: f64, offset: f64| {
        let mut pts: Vec<f64> = corners().iter().map(|x| x * scale + offset).collect();
        pts.extend([0.5 * scale + offset, 0.5 * scale + offset, offset]);
        pts
    };
    let unit = convex_hull(&make(1.0, 0.0), 3).unwrap();
    for (scale, offset) in [
        (1.0, 1e6),
        (1.0, 1e15),
        (1e-200, 0.0),
        (1e200, 0.0),
        (1e-310, 0.0),
    ] {
        let pts = make(scale, offset);
        let h = convex_hull(&pts, 3).unwrap();
        assert_eq!(
            h.source_vertex, unit.source_vertex,
            "scale {scale} offset {offset}"
        );
        assert_eq!(h.faces, unit.faces, "scale {scale} offset {offset}");
        assert_eq!(h.vertices, pts[..24], "the input's own coordinates");
        if scale == 1.0 {
            check_3d(&pts, &h);
        }
    }
}

#[test]
fn nearly_coplanar_is_not_coplanar() {
    // The fifth point is one ulp above the square's plane: a pyramid, not a square.
    let z = 1.0f64;
    let pts = [
        0.0,
        0.0,
        z,
        1.0,
        0.0,
        z,
        1.0,
        1.0,
        z,
        0.0,
        1.0,
        z,
        0.5,
        0.5,
        f64::from_bits(z.to_bits() + 1),
    ];
    let h = convex_hull(&pts, 3).unwrap();
    assert_eq!(h.degeneracy, Degeneracy::None);
    assert_eq!((h.num_vertices(), h.num_faces()), (5, 6));
    check_3d(&pts, &h);
}

#[test]
fn bad_input_is_a_typed_error() {
    assert_eq!(convex_hull(&[1.0; 4], 4), Err(HullError::Dimension(4)));
    assert_eq!(
        convex_hull(&[1.0; 4], 3),
        Err(HullError::Length { len: 4, dim: 3 })
    );
    assert_eq!(convex_hull(&[], 3), Err(HullError::Empty));
    assert_eq!(
        convex_hull(&[0.0, 0.0, 0.0, 1.0, f64::NAN, 0.0], 3),
        Err(HullError::NonFinite { index: 1 })
    );
}

#[test]
fn to_mesh_carries_source_vertex() {
    let h = convex_hull(&corners(), 3).unwrap();
    let m = h.to_mesh();
    assert_eq!(m.num_vertices(), 8);
    assert_eq!(m.num_faces(), 12);
    assert_eq!(
        m.attribute("source_vertex").unwrap().values,
        (0..8).map(f64::from).collect::<Vec<f64>>()
    );
    m.validate().unwrap();
}
