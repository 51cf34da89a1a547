//! Predefined attributes: PyMesh's oracles (pymesh-anchor §3, §6) and the
//! invariants every attribute must keep on every kind of mesh.

use std::f64::consts::PI;

use pymesh_algo::AlgoError;
use pymesh_algo::attributes::{
    Computed, add_attribute, attribute_names, compute_all, compute_attribute, convert_attribute,
    convert_attribute_counted, formula_attribute, remove_attribute, rename_attribute,
};
use pymesh_algo::generate::{
    BoxParams, generate_box_mesh, generate_icosphere, generate_regular_tetrahedron,
};
use pymesh_core::{Domain, Mesh};

fn get(mesh: &Mesh, name: &str) -> Computed {
    compute_attribute(mesh, name).unwrap_or_else(|e| panic!("{name}: {e}"))
}

fn values(mesh: &Mesh, name: &str) -> Vec<f64> {
    get(mesh, name).attribute.values
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * (1.0 + b.abs())
}

fn box_mesh(dim: usize, simplex: bool, samples: usize) -> Mesh {
    generate_box_mesh(&BoxParams {
        box_min: vec![0.0; dim],
        box_max: vec![1.0; dim],
        num_samples: vec![samples],
        using_simplex: simplex,
        ..BoxParams::default()
    })
    .unwrap()
}

fn surface_of(mut m: Mesh) -> Mesh {
    m.voxels.clear();
    m.attributes.clear();
    m
}

/// Unit cube's triangulated surface (8 vertices, 12 triangles).
fn cube() -> Mesh {
    surface_of(box_mesh(3, true, 1))
}

fn regular_tet() -> Mesh {
    generate_regular_tetrahedron(1.0, &[0.0, 0.0, 0.0]).unwrap()
}

fn one_triangle(dim: usize, pts: [[f64; 2]; 3]) -> Mesh {
    let vertices = pts
        .iter()
        .flat_map(|p| {
            if dim == 2 {
                vec![p[0], p[1]]
            } else {
                vec![p[0], p[1], 0.0]
            }
        })
        .collect();
    Mesh::from_faces(dim, vertices, vec![0, 1, 2], 3).unwrap()
}

fn equilateral(dim: usize) -> Mesh {
    one_triangle(dim, [[0.0, 0.0], [1.0, 0.0], [0.5, 3f64.sqrt() / 2.0]])
}

/// A 3D triangle mesh with trouble: a collinear triangle, a triangle with a
/// repeated index, an obtuse one, a normal one, and an unreferenced vertex.
fn troubled() -> Mesh {
    let v = vec![
        0.0, 0.0, 0.0, // 0
        1.0, 0.0, 0.0, // 1
        2.0, 0.0, 0.0, // 2 (collinear with 0, 1)
        0.0, 1.0, 0.0, // 3
        5.0, 0.2, 1.0, // 4
        9.0, 9.0, 9.0, // 5 unreferenced
    ];
    let f = vec![0, 1, 2, 0, 1, 3, 1, 1, 3, 1, 4, 3];
    Mesh::from_faces(3, v, f, 3).unwrap()
}

/// Every kind of mesh the attributes must survive.
fn zoo() -> Vec<(&'static str, Mesh)> {
    let mut clockwise = box_mesh(2, true, 2);
    for f in clockwise.faces.chunks_exact_mut(3) {
        f.swap(1, 2);
    }
    vec![
        ("2D tri", box_mesh(2, true, 2)),
        ("2D tri clockwise", clockwise),
        ("2D quad", box_mesh(2, false, 2)),
        ("3D tri", generate_icosphere(1.0, &[0.0; 3], 1).unwrap()),
        ("3D quad", surface_of(box_mesh(3, false, 2))),
        ("tet", box_mesh(3, true, 2)),
        ("hex", box_mesh(3, false, 2)),
        ("regular tet", regular_tet()),
        ("troubled", troubled()),
        ("empty 3D", Mesh::empty(3)),
        ("empty 2D", Mesh::empty(2)),
        (
            "point cloud",
            Mesh {
                vertices: vec![0.0, 1.0, 2.0, 3.0, 4.0, 5.0],
                ..Mesh::empty(3)
            },
        ),
    ]
}

// ---------------------------------------------------------------- oracles

#[test]
fn cube_corner_angle_defect_is_half_pi() {
    let m = cube();
    let k = values(&m, "vertex_gaussian_curvature");
    let a = values(&m, "vertex_voronoi_area");
    assert_eq!(k.len(), 8);
    for (k, a) in k.iter().zip(&a) {
        assert!(close(k * a, PI / 2.0, 1e-12), "{}", k * a);
    }
    // Voronoi areas of the cube's surface sum to its area.
    assert!(close(a.iter().sum(), 6.0, 1e-12));
}

#[test]
fn regular_tetrahedron_oracles() {
    let m = regular_tet();
    let k = values(&m, "vertex_gaussian_curvature");
    let a = values(&m, "vertex_voronoi_area");
    for (k, a) in k.iter().zip(&a) {
        assert!(close(k * a, PI, 1e-12), "defect {}", k * a);
    }
    for d in values(&m, "voxel_dihedral_angle") {
        assert!(close(d, (1.0f64 / 3.0).acos(), 1e-12), "{d}");
    }
    let ed = values(&m, "edge_dihedral_angle");
    assert_eq!(ed.len(), 12);
    for d in ed {
        assert!(close(d, PI - (2.0 * 2f64.sqrt()).atan(), 1e-12), "{d}");
    }
    for d in values(&m, "vertex_dihedral_angle") {
        assert!(close(d, PI - (2.0 * 2f64.sqrt()).atan(), 1e-12));
    }
    assert!(close(values(&m, "voxel_radius_ratio")[0], 1.0, 1e-12));
    assert!(close(values(&m, "voxel_amips")[0], 3.0, 1e-12));
    assert!(close(
        values(&m, "voxel_symmetric_dirichlet")[0],
        6.0,
        1e-12
    ));
    assert!(close(values(&m, "voxel_edge_ratio")[0], 1.0, 1e-12));
    assert!(close(
        values(&m, "voxel_radius_edge_ratio")[0],
        6f64.sqrt() / 4.0,
        1e-12
    ));
    assert!(close(
        values(&m, "voxel_min_dihedral_angle")[0],
        (1.0f64 / 3.0).acos(),
        1e-12
    ));
    assert!(close(
        values(&m, "voxel_max_dihedral_angle")[0],
        (1.0f64 / 3.0).acos(),
        1e-12
    ));
    // Circumcentre = incentre = centroid = the origin; R = √6/4, r = 1/(2√6).
    for name in ["voxel_circumcenter", "voxel_incenter", "voxel_centroid"] {
        for x in values(&m, name) {
            assert!(x.abs() < 1e-12, "{name} {x}");
        }
    }
    assert!(close(
        values(&m, "voxel_circumradius")[0],
        6f64.sqrt() / 4.0,
        1e-12
    ));
    assert!(close(
        values(&m, "voxel_inradius")[0],
        1.0 / (2.0 * 6f64.sqrt()),
        1e-12
    ));
    assert!(close(
        values(&m, "voxel_volume")[0],
        1.0 / (6.0 * 2f64.sqrt()),
        1e-12
    ));
    // The four boundary faces, each opposite the vertex it lacks.
    let fi = values(&m, "voxel_face_index");
    let mut sorted = fi.clone();
    sorted.sort_by(f64::total_cmp);
    assert_eq!(sorted, vec![0.0, 1.0, 2.0, 3.0]);
    for (k, &f) in fi.iter().enumerate() {
        assert!(!m.face(f as usize).contains(&(k as u32)));
    }
}

/// Max relative error over the vertices of the curvatures of an icosphere of
/// radius 2 against 1/r and 1/r², orders 1..4. Gaussian: decreasing from order 1.
/// Mean: exact to rounding at order 1 (every 1-ring there is a regular polygon on
/// the sphere), then decreasing. Both below 1% at order 4 (measured: 1.6e-6 and
/// 1.4e-3).
#[test]
fn icosphere_curvature_converges() {
    let r = 2.0;
    let mut errors = Vec::new();
    for order in 1..=4 {
        let m = generate_icosphere(r, &[0.0; 3], order).unwrap();
        let h = get(&m, "vertex_mean_curvature");
        let k = get(&m, "vertex_gaussian_curvature");
        assert_eq!((h.undefined, k.undefined), (0, 0));
        let max_rel =
            |v: &[f64], want: f64| v.iter().map(|x| (x / want - 1.0).abs()).fold(0.0, f64::max);
        errors.push((
            max_rel(&h.attribute.values, 1.0 / r),
            max_rel(&k.attribute.values, 1.0 / (r * r)),
        ));
    }
    assert!(errors[0].0 < 1e-12, "{errors:?}");
    for w in errors.windows(2) {
        assert!(w[1].1 < w[0].1, "Gaussian: {errors:?}");
    }
    for w in errors[1..].windows(2) {
        assert!(w[1].0 < w[0].0, "mean: {errors:?}");
    }
    let (h4, k4) = errors[3];
    assert!(h4 < 0.01 && k4 < 0.01, "{errors:?}");
}

#[test]
fn areas_and_volumes_sum_to_closed_forms() {
    for samples in [1, 3] {
        for simplex in [true, false] {
            let m = box_mesh(3, simplex, samples);
            let vol: f64 = values(&m, "voxel_volume").iter().sum();
            assert!(close(vol, 1.0, 1e-12), "{samples} {simplex}: {vol}");
            let lumped: f64 = values(&m, "vertex_volume").iter().sum();
            assert!(close(lumped, 1.0, 1e-12));
            let area: f64 = values(&m, "face_area").iter().sum();
            assert!(close(area, 6.0, 1e-12));
            let vertex_area: f64 = values(&m, "vertex_area").iter().sum();
            assert!(close(vertex_area, 6.0, 1e-12));
            let m2 = box_mesh(2, simplex, samples);
            let area2: f64 = values(&m2, "face_area").iter().sum();
            assert!(close(area2, 1.0, 1e-12));
        }
    }
    // Sphere: the inscribed polyhedron's area approaches 4πr² from below.
    let r = 2.0;
    let mut last = f64::INFINITY;
    for order in 0..=4 {
        let m = generate_icosphere(r, &[1.0, 2.0, 3.0], order).unwrap();
        let a: f64 = values(&m, "face_area").iter().sum();
        let err = 4.0 * PI * r * r - a;
        assert!(err > 0.0 && err < last, "order {order}: {err}");
        last = err;
    }
    assert!(last / (4.0 * PI * r * r) < 2e-3);
}

#[test]
fn hex_volume_of_a_sheared_hex() {
    // A parallelepiped: unit square base, top shifted by (0.5, 0.25); volume 1.
    let mut m = box_mesh(3, false, 1);
    for v in m.vertices.chunks_exact_mut(3) {
        v[0] += 0.5 * v[2];
        v[1] += 0.25 * v[2];
    }
    assert!(close(values(&m, "voxel_volume")[0], 1.0, 1e-12));
}

#[test]
fn normals_of_closed_convex_meshes_point_outward() {
    let c = [1.0, -2.0, 0.5];
    for (m, center) in [
        (generate_icosphere(2.0, &c, 3).unwrap(), c),
        (cube(), [0.5; 3]),
        (surface_of(box_mesh(3, false, 2)), [0.5; 3]),
        (box_mesh(3, true, 2), [0.5; 3]),
    ] {
        let fc = values(&m, "face_centroid");
        let fnorm = values(&m, "face_normal");
        for (n, p) in fnorm.chunks_exact(3).zip(fc.chunks_exact(3)) {
            let d: f64 = (0..3).map(|i| n[i] * (p[i] - center[i])).sum();
            assert!(d > 0.0);
            assert!(close(n.iter().map(|x| x * x).sum::<f64>(), 1.0, 1e-12));
        }
        let vn = get(&m, "vertex_normal");
        assert_eq!(vn.undefined, 0);
        let used = pymesh_core::topology::referenced_vertices(&Mesh {
            voxels: vec![],
            ..m.clone()
        });
        for (i, n) in vn.attribute.values.chunks_exact(3).enumerate() {
            let p = m.vertex(i);
            let d: f64 = (0..3).map(|k| n[k] * (p[k] - center[k])).sum();
            if used[i] {
                assert!(d > 0.0, "vertex {i}");
            } else {
                // Interior vertex of a volume mesh: PyMesh's zero.
                assert_eq!(n, [0.0; 3]);
            }
        }
        // The cotangent Laplacian points outward too.
        if m.vertex_per_face == 3 && m.voxels.is_empty() {
            let lap = values(&m, "vertex_laplacian");
            for (i, l) in lap.chunks_exact(3).enumerate() {
                let p = m.vertex(i);
                let d: f64 = (0..3).map(|k| l[k] * (p[k] - center[k])).sum();
                assert!(d > 0.0);
            }
            assert!(values(&m, "vertex_mean_curvature").iter().all(|&h| h > 0.0));
        }
    }
}

#[test]
fn two_d_normals_are_outward_boundary_normals() {
    let m = box_mesh(2, true, 2); // 3 × 3 grid of vertices on the unit square
    let n = get(&m, "vertex_normal");
    assert_eq!(n.attribute.width, 2);
    for (i, n) in n.attribute.values.chunks_exact(2).enumerate() {
        let p = m.vertex(i);
        let on_x = p[0] == 0.0 || p[0] == 1.0;
        let on_y = p[1] == 0.0 || p[1] == 1.0;
        let want = [
            if on_x { p[0] * 2.0 - 1.0 } else { 0.0 },
            if on_y { p[1] * 2.0 - 1.0 } else { 0.0 },
        ];
        let len = (want[0] * want[0] + want[1] * want[1]).sqrt();
        for k in 0..2 {
            let w = if len > 0.0 { want[k] / len } else { 0.0 };
            assert!((n[k] - w).abs() < 1e-12, "vertex {i}: {n:?} vs {want:?}");
        }
    }
    // Face normals are ±z, face areas signed.
    let mut cw = m.clone();
    for f in cw.faces.chunks_exact_mut(3) {
        f.swap(1, 2);
    }
    assert!(
        values(&m, "face_normal")
            .chunks_exact(3)
            .all(|n| n == [0.0, 0.0, 1.0])
    );
    assert!(
        values(&cw, "face_normal")
            .chunks_exact(3)
            .all(|n| n == [0.0, 0.0, -1.0])
    );
    assert!(values(&cw, "face_area").iter().all(|&a| a < 0.0));
    // Same outward normals with clockwise faces.
    let a = values(&m, "vertex_normal");
    let b = values(&cw, "vertex_normal");
    for (x, y) in a.iter().zip(&b) {
        assert!((x - y).abs() < 1e-12);
    }
}

#[test]
fn voronoi_corners_sum_to_the_face_area() {
    let mut meshes = vec![
        generate_icosphere(1.0, &[0.0; 3], 2).unwrap(),
        troubled(),
        box_mesh(2, true, 3),
    ];
    // Stretched, so that many triangles are obtuse.
    let mut stretched = box_mesh(2, true, 3);
    for v in stretched.vertices.chunks_exact_mut(2) {
        v[0] *= 7.0;
        v[1] += 0.3 * v[0] * v[0];
    }
    meshes.push(stretched);
    for m in &meshes {
        let area = values(m, "face_area");
        let corners = get(m, "face_voronoi_area");
        assert_eq!(corners.attribute.width, 3);
        for (a, c) in area.iter().zip(corners.attribute.values.chunks_exact(3)) {
            assert!(close(c.iter().sum(), a.abs(), 1e-12), "{c:?} vs {a}");
            assert!(c.iter().all(|&x| x >= 0.0));
        }
        let total: f64 = values(m, "vertex_voronoi_area").iter().sum();
        assert!(close(total, area.iter().map(|a| a.abs()).sum(), 1e-12));
    }
    // An obtuse triangle: its obtuse corner gets half the area.
    let t = one_triangle(3, [[0.0, 0.0], [4.0, 0.0], [2.0, 0.5]]);
    let c = values(&t, "face_voronoi_area");
    let a = values(&t, "face_area")[0];
    assert!(close(c[2], a / 2.0, 1e-12) && close(c[0], a / 4.0, 1e-12));
}

#[test]
fn cotangent_laplacian_sums_to_zero() {
    for m in [
        generate_icosphere(1.5, &[0.3, 0.0, 0.0], 3).unwrap(),
        box_mesh(2, true, 4),
        cube(),
    ] {
        let d = m.dim;
        let lap = values(&m, "vertex_laplacian");
        let scale: f64 = lap.iter().map(|x| x.abs()).sum::<f64>().max(1.0);
        for k in 0..d {
            let s: f64 = lap.iter().skip(k).step_by(d).sum();
            assert!(s.abs() < 1e-12 * scale, "component {k}: {s}");
        }
    }
    // Flat interior vertices have a zero Laplacian, zero curvatures.
    let m = box_mesh(2, true, 2);
    let center = (0..m.num_vertices())
        .find(|&i| m.vertex(i) == [0.5, 0.5])
        .unwrap();
    let lap = values(&m, "vertex_laplacian");
    assert!(lap[2 * center].abs() < 1e-14 && lap[2 * center + 1].abs() < 1e-14);
    assert!(values(&m, "vertex_gaussian_curvature")[center].abs() < 1e-12);
}

#[test]
fn dihedral_angles_of_boxes() {
    // Hex box surface (quads): every edge of the one-cell cube is a right angle.
    let m = box_mesh(3, false, 1);
    for d in values(&m, "edge_dihedral_angle") {
        assert!(close(d, PI / 2.0, 1e-12), "{d}");
    }
    // Triangulated cube: cube edges π/2, face diagonals 0.
    let m = cube();
    let ed = values(&m, "edge_dihedral_angle");
    let len = values(&m, "edge_length");
    for (d, l) in ed.iter().zip(&len) {
        let want = if close(*l, 1.0, 1e-12) { PI / 2.0 } else { 0.0 };
        assert!((d - want).abs() < 1e-12, "{d} at length {l}");
    }
    // An open mesh: a boundary edge has angle 0.
    let t = equilateral(3);
    assert_eq!(values(&t, "edge_dihedral_angle"), vec![0.0; 3]);
    // Non-manifold: three half-planes on one edge at 0, 90 and 135 degrees.
    let s = std::f64::consts::FRAC_1_SQRT_2;
    let fin = Mesh::from_faces(
        3,
        vec![0., 0., 0., 0., 0., 1., 1., 0., 0., 0., 1., 0., -s, -s, 0.0],
        vec![0, 1, 2, 1, 0, 3, 0, 1, 4],
        3,
    )
    .unwrap();
    let normals = values(&fin, "face_normal");
    let angle = |a: usize, b: usize| {
        let (na, nb) = (&normals[3 * a..3 * a + 3], &normals[3 * b..3 * b + 3]);
        let dot: f64 = (0..3).map(|i| na[i] * nb[i]).sum();
        dot.clamp(-1.0, 1.0).acos()
    };
    let want = angle(0, 1).max(angle(0, 2)).max(angle(1, 2));
    let ed = values(&fin, "edge_dihedral_angle");
    for f in 0..3 {
        assert!(close(ed[3 * f], want, 1e-9), "{} vs {want}", ed[3 * f]);
    }
}

#[test]
fn regular_elements_score_best() {
    for dim in [2, 3] {
        let t = equilateral(dim);
        for (name, want) in [
            ("face_aspect_ratio", 1.0),
            ("face_edge_ratio", 1.0),
            ("face_radius_ratio", 1.0),
            ("face_amips", 2.0),
            ("face_symmetric_dirichlet", 4.0),
            ("face_min_angle", PI / 3.0),
            ("face_max_angle", PI / 3.0),
            ("face_radius_edge_ratio", 1.0 / 3f64.sqrt()),
            ("face_circumradius", 1.0 / 3f64.sqrt()),
            ("face_incircle_radius", 1.0 / (2.0 * 3f64.sqrt())),
            ("face_area", 3f64.sqrt() / 4.0),
        ] {
            let v = values(&t, name)[0];
            assert!(close(v, want, 1e-12), "{dim}D {name}: {v} vs {want}");
        }
        // Circumcentre = incentre = centroid.
        let c = values(&t, "face_centroid");
        for name in ["face_circumcenter", "face_incircle_center"] {
            let x = values(&t, name);
            assert_eq!(x.len(), dim);
            for k in 0..dim {
                assert!(close(x[k], c[k], 1e-12), "{name}");
            }
        }
    }
    // Closed forms on a right isosceles triangle (legs 1): amips = (a²+b²+c²)/(2√3 A).
    let t = one_triangle(3, [[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]);
    let amips = values(&t, "face_amips")[0];
    assert!(close(amips, 4.0 / 3f64.sqrt(), 1e-12));
    assert!(close(
        values(&t, "face_symmetric_dirichlet")[0],
        2.0 * amips,
        1e-12
    ));
    assert!(close(
        values(&t, "face_aspect_ratio")[0],
        1.0 / (2.0 * (2.0 - 2f64.sqrt())) * 2f64.sqrt(),
        1e-12
    ));
    assert!(close(values(&t, "face_max_angle")[0], PI / 2.0, 1e-12));
    assert!(close(values(&t, "face_min_angle")[0], PI / 4.0, 1e-12));
    // The energies are minimal at the regular elements: perturbations only raise them.
    let mut tet = regular_tet();
    let base: Vec<f64> = tet.vertices.clone();
    let mut seed = 12345u64;
    for _ in 0..50 {
        for (x, b) in tet.vertices.iter_mut().zip(&base) {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            *x = b + 0.2 * ((seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5);
        }
        assert!(values(&tet, "voxel_amips")[0] > 3.0);
        assert!(values(&tet, "voxel_symmetric_dirichlet")[0] > 6.0);
        assert!(values(&tet, "voxel_radius_ratio")[0] < 1.0);
        let mut tri = equilateral(3);
        for (x, b) in tri.vertices.iter_mut().zip(&tet.vertices) {
            *x += 0.3 * (b - b.round());
        }
        assert!(values(&tri, "face_amips")[0] >= 2.0);
        assert!(values(&tri, "face_radius_ratio")[0] <= 1.0);
    }
    // Scale invariance of the energies (same-size reference).
    let mut big = regular_tet();
    big.vertices.iter_mut().for_each(|x| *x *= 10.0);
    assert!(close(
        values(&big, "voxel_symmetric_dirichlet")[0],
        6.0,
        1e-12
    ));
}

#[test]
fn degenerate_faces_are_counted() {
    let m = troubled();
    for (name, at_least) in [
        ("face_circumradius", 2),
        ("face_circumcenter", 2),
        ("face_aspect_ratio", 2),
        ("face_radius_edge_ratio", 2),
        ("face_amips", 2),
        ("face_normal", 2),
        ("face_edge_ratio", 1), // the repeated index makes a zero-length edge
        ("face_min_angle", 1),
        ("vertex_mean_curvature", 1), // the unreferenced vertex
        ("vertex_gaussian_curvature", 1),
        ("vertex_laplacian", 1),
        ("edge_dihedral_angle", 1),
    ] {
        let c = get(&m, name);
        assert!(c.undefined >= at_least, "{name}: {}", c.undefined);
    }
    assert_eq!(values(&m, "face_circumradius")[0], f64::INFINITY);
    assert!(values(&m, "vertex_gaussian_curvature")[5].is_nan());
    assert_eq!(values(&m, "face_area")[0], 0.0);
    assert_eq!(values(&m, "face_radius_ratio")[0], 0.0);
}

/// Rows holding a non-finite value, which must all be counted as undefined.
fn non_finite_rows(c: &Computed) -> usize {
    c.attribute
        .values
        .chunks_exact(c.attribute.width)
        .filter(|r| r.iter().any(|x| !x.is_finite()))
        .count()
}

#[test]
fn every_name_computes_or_errors_on_every_mesh() {
    for (kind, m) in zoo() {
        let all = compute_all(&m);
        assert_eq!(all.len(), attribute_names().len());
        for ((name, result), info) in all.into_iter().zip(attribute_names()) {
            assert_eq!(name, info.name);
            // compute_all and compute_attribute agree exactly.
            let single = compute_attribute(&m, name);
            assert_eq!(single.is_ok(), result.is_ok(), "{kind} {name}");
            match result {
                Ok(c) => {
                    let single = single.unwrap();
                    assert_eq!(single.undefined, c.undefined, "{kind} {name}");
                    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                    assert_eq!(bits(&single.attribute.values), bits(&c.attribute.values));
                    assert_eq!(c.attribute.domain, info.domain, "{kind} {name}");
                    assert!(c.attribute.width > 0);
                    assert_eq!(
                        c.attribute.values.len(),
                        m.count(info.domain) * c.attribute.width,
                        "{kind} {name}"
                    );
                    assert!(
                        non_finite_rows(&c) <= c.undefined,
                        "{kind} {name}: {} non-finite rows, {} counted",
                        non_finite_rows(&c),
                        c.undefined
                    );
                    assert!(c.undefined <= m.count(info.domain));
                }
                Err(e) => {
                    assert!(
                        matches!(e, AlgoError::Undefined { .. }),
                        "{kind} {name}: {e}"
                    );
                    assert!(e.to_string().contains(name), "{e}");
                }
            }
        }
    }
}

#[test]
fn attributes_not_defined_here_say_why() {
    let undefined = |m: &Mesh, name: &str| match compute_attribute(m, name) {
        Err(AlgoError::Undefined { why, .. }) => why,
        other => panic!("{name}: {other:?}"),
    };
    assert!(undefined(&cube(), "voxel_volume").contains("voxels"));
    assert!(undefined(&cube(), "vertex_volume").contains("voxels"));
    assert!(undefined(&box_mesh(2, false, 1), "vertex_laplacian").contains("triangle"));
    assert!(
        undefined(&surface_of(box_mesh(3, false, 1)), "vertex_mean_curvature").contains("triangle")
    );
    assert!(undefined(&box_mesh(3, false, 1), "voxel_dihedral_angle").contains("tets"));
    assert!(undefined(&box_mesh(2, true, 1), "edge_dihedral_angle").contains("3D"));
    // Hexes keep volume, centroid, edge ratio.
    let hex = box_mesh(3, false, 1);
    assert!(close(values(&hex, "voxel_edge_ratio")[0], 1.0, 1e-12));
    assert_eq!(values(&hex, "vertex_valance"), vec![3.0; 8]);
    // Unknown names suggest the closest one.
    let e = compute_attribute(&cube(), "face_aera").unwrap_err();
    assert_eq!(
        e.to_string(),
        "unknown attribute 'face_aera'; did you mean 'face_area'?"
    );
    // Broken meshes are errors, not panics.
    let mut bad = cube();
    bad.faces[4] = 99;
    assert!(matches!(
        compute_attribute(&bad, "face_area"),
        Err(AlgoError::InvalidMesh(_))
    ));
    assert!(
        compute_all(&bad)
            .iter()
            .all(|(_, r)| matches!(r, Err(AlgoError::InvalidMesh(_))))
    );
    let mut nan = cube();
    nan.vertices[0] = f64::NAN;
    assert!(matches!(
        compute_attribute(&nan, "vertex_normal"),
        Err(AlgoError::InvalidMesh(_))
    ));
}

#[test]
fn valance_counts_distinct_edges() {
    // Cube surface: 18 edges; tet box: 19 (12 + 6 face diagonals + 1 main diagonal).
    assert_eq!(values(&cube(), "vertex_valance").iter().sum::<f64>(), 36.0);
    assert_eq!(
        values(&box_mesh(3, true, 1), "vertex_valance")
            .iter()
            .sum::<f64>(),
        38.0
    );
    assert_eq!(
        values(&troubled(), "vertex_valance"),
        vec![3.0, 4.0, 2.0, 3.0, 2.0, 0.0]
    );
}

#[test]
fn voxel_face_index_marks_interior_faces() {
    let m = box_mesh(3, true, 2);
    let fi = values(&m, "voxel_face_index");
    let mut boundary: Vec<f64> = fi.iter().copied().filter(|&f| f >= 0.0).collect();
    boundary.sort_by(f64::total_cmp);
    let want: Vec<f64> = (0..m.num_faces()).map(|f| f as f64).collect();
    assert_eq!(boundary, want, "each boundary face once");
    assert!(fi.contains(&-1.0));
}

#[test]
fn thread_count_does_not_change_a_bit() {
    let meshes = [
        generate_icosphere(1.0, &[0.1, 0.2, 0.3], 5).unwrap(),
        box_mesh(3, true, 8),
        box_mesh(3, false, 6),
        troubled(),
    ];
    let run = |threads: usize, m: &Mesh| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| compute_all(m))
            .into_iter()
            .map(|(name, r)| {
                let r = r.map(|c| {
                    (
                        c.undefined,
                        c.attribute
                            .values
                            .iter()
                            .map(|x| x.to_bits())
                            .collect::<Vec<_>>(),
                    )
                });
                (name, r)
            })
            .collect::<Vec<_>>()
    };
    for m in &meshes {
        assert_eq!(run(1, m), run(2, m));
        assert_eq!(run(1, m), run(3, m));
    }
}

// ---------------------------------------------------------------- formulas

#[test]
fn formulas_evaluate_per_element() {
    let mut m = box_mesh(3, true, 2);
    let v = formula_attribute(&m, Domain::Vertex, "x + 2*y - z^2 + index").unwrap();
    assert_eq!((v.domain, v.width), (Domain::Vertex, 1));
    for (i, val) in v.values.iter().enumerate() {
        let p = m.vertex(i);
        assert!(close(
            *val,
            p[0] + 2.0 * p[1] - p[2] * p[2] + i as f64,
            1e-12
        ));
    }
    // Faces: centroids, predefined attributes computed on demand, components.
    let f = formula_attribute(&m, Domain::Face, "face_area * 2 + face_normal[2] + x").unwrap();
    let area = values(&m, "face_area");
    let normal = values(&m, "face_normal");
    let cen = values(&m, "face_centroid");
    for i in 0..m.num_faces() {
        let want = area[i] * 2.0 + normal[3 * i + 2] + cen[3 * i];
        assert!(close(f.values[i], want, 1e-12));
    }
    // Stored attributes, functions, constants.
    add_attribute(&mut m, "voxel_volume").unwrap();
    let c = formula_attribute(
        &m,
        Domain::Voxel,
        "max(voxel_volume, 0) * 48 + sin(pi/2) + atan2(1, 1) * 4 / pi - e^0",
    )
    .unwrap();
    for x in c.values {
        assert!(close(x, 2.0, 1e-12), "{x}");
    }
    let s = formula_attribute(&m, Domain::Vertex, "sqrt(abs(-16)) + floor(2.7) + ceil(0.2) + min(3, 1, 2) + pow(2, 3) + log(exp(1)) + cos(0) + tan(0) + asin(0) + acos(1) + atan(0)").unwrap();
    assert!(
        s.values
            .iter()
            .all(|&x| close(x, 4.0 + 2.0 + 1.0 + 1.0 + 8.0 + 1.0 + 1.0, 1e-12))
    );
    // Empty domains give empty results.
    assert!(
        formula_attribute(&cube(), Domain::Voxel, "x + 1")
            .unwrap()
            .values
            .is_empty()
    );
}

#[test]
fn formula_errors_name_the_column() {
    let m = cube();
    let msg = |d: Domain, f: &str| formula_attribute(&m, d, f).unwrap_err().to_string();
    assert_eq!(msg(Domain::Vertex, "(x + 1"), "formula:7: expected ')'");
    assert_eq!(msg(Domain::Vertex, "sin(x"), "formula:6: expected ')'");
    assert!(msg(Domain::Vertex, "x +").starts_with("formula:4: expected a number"));
    assert!(msg(Domain::Vertex, "x + * 2").starts_with("formula:5:"));
    assert!(msg(Domain::Vertex, "2 + foo").contains("formula:5: unknown name 'foo'"));
    assert!(msg(Domain::Vertex, "face_area").contains("per face, not per vertex"));
    assert!(msg(Domain::Face, "face_normal + 1").contains("write face_normal[k]"));
    assert!(msg(Domain::Face, "face_normal[3]").contains("out of range"));
    assert!(msg(Domain::Face, "face_normal[x]").starts_with("formula:13: expected a component"));
    assert!(msg(Domain::Face, "atan2(1)").contains("atan2 takes 2 arguments, got 1"));
    assert!(msg(Domain::Face, "x[0]").contains("takes no [k]"));
    assert!(msg(Domain::Face, "1..2").contains("malformed number"));
    // A predefined attribute not defined here reports its own reason.
    assert!(matches!(
        formula_attribute(&m, Domain::Voxel, "voxel_volume"),
        Err(AlgoError::Undefined { .. })
    ));
}

// ---------------------------------------------------------------- conversions

#[test]
fn conversions_keep_constants_constant() {
    for (kind, mut m) in [
        ("tet", box_mesh(3, true, 2)),
        ("hex", box_mesh(3, false, 2)),
        ("tri", generate_icosphere(1.0, &[0.0; 3], 1).unwrap()),
        ("quad2d", box_mesh(2, false, 2)),
    ] {
        for from in [Domain::Vertex, Domain::Face, Domain::Voxel] {
            let n = m.count(from);
            let vals: Vec<f64> = (0..n).flat_map(|_| [2.5, -1.0]).collect();
            m.set_attribute("c", from, 2, vals).unwrap();
            for to in [Domain::Vertex, Domain::Face, Domain::Voxel] {
                let c = convert_attribute_counted(&m, "c", to).unwrap();
                assert_eq!((c.attribute.domain, c.attribute.width), (to, 2));
                assert_eq!(c.attribute.values.len(), 2 * m.count(to));
                let mut bad = 0;
                for r in c.attribute.values.chunks_exact(2) {
                    if r[0].is_nan() {
                        bad += 1;
                    } else {
                        assert!(
                            close(r[0], 2.5, 1e-12) && close(r[1], -1.0, 1e-12),
                            "{kind} {from:?}->{to:?}"
                        );
                    }
                }
                assert_eq!(bad, c.undefined, "{kind} {from:?}->{to:?}");
            }
        }
    }
}

#[test]
fn conversions_follow_pymesh_weighting() {
    let mut m = box_mesh(3, true, 2);
    let x: Vec<f64> = (0..m.num_vertices()).map(|i| m.vertex(i)[0]).collect();
    m.set_attribute("x", Domain::Vertex, 1, x).unwrap();
    let f = convert_attribute(&m, "x", Domain::Face).unwrap();
    let cen = values(&m, "face_centroid");
    for (i, v) in f.values.iter().enumerate() {
        assert!(close(*v, cen[3 * i], 1e-12));
    }
    let c = convert_attribute(&m, "x", Domain::Voxel).unwrap();
    let vc = values(&m, "voxel_centroid");
    for (i, v) in c.values.iter().enumerate() {
        assert!(close(*v, vc[3 * i], 1e-12));
    }
    // Face → vertex weights by area: two triangles of areas 1 and 3 at vertex 0.
    let mut t = Mesh::from_faces(
        2,
        vec![0.0, 0.0, 1.0, 0.0, 0.0, 2.0, -3.0, 0.0, 0.0, -2.0],
        vec![0, 1, 2, 0, 3, 4],
        3,
    )
    .unwrap();
    t.set_attribute("a", Domain::Face, 1, vec![1.0, 5.0])
        .unwrap();
    let v = convert_attribute_counted(&t, "a", Domain::Vertex).unwrap();
    assert!(close(v.attribute.values[0], (1.0 + 3.0 * 5.0) / 4.0, 1e-12));
    assert_eq!(v.undefined, 0);
    // Voxel → face copies the voxel a face belongs to.
    let mut tet = box_mesh(3, true, 1);
    let ids: Vec<f64> = (0..tet.num_voxels()).map(|i| i as f64).collect();
    tet.set_attribute("id", Domain::Voxel, 1, ids).unwrap();
    let per_face = convert_attribute(&tet, "id", Domain::Face).unwrap();
    for (f, id) in per_face.values.iter().enumerate() {
        let voxel = tet.voxel(*id as usize);
        assert!(tet.face(f).iter().all(|v| voxel.contains(v)));
    }
    // Predefined names convert without being stored.
    let va = convert_attribute(&cube(), "face_area", Domain::Vertex).unwrap();
    assert!(va.values.iter().all(|&a| close(a, 0.5, 1e-12)));
    // Isolated vertices have nothing to average.
    let iso = convert_attribute_counted(&troubled(), "face_index", Domain::Vertex).unwrap();
    assert_eq!(iso.undefined, 1);
    assert!(iso.attribute.values[5].is_nan());
}

#[test]
fn rename_remove_and_add() {
    let mut m = cube();
    assert_eq!(add_attribute(&mut m, "face_area").unwrap(), 0);
    assert_eq!(m.attribute("face_area").unwrap().values.len(), 12);
    rename_attribute(&mut m, "face_area", "area").unwrap();
    assert!(m.attribute("face_area").is_none() && m.attribute("area").is_some());
    assert!(matches!(
        rename_attribute(&mut m, "nope", "x"),
        Err(AlgoError::MissingAttribute { .. })
    ));
    add_attribute(&mut m, "vertex_index").unwrap();
    assert!(rename_attribute(&mut m, "area", "vertex_index").is_err());
    assert_eq!(remove_attribute(&mut m, "area").unwrap().values.len(), 12);
    assert!(matches!(
        remove_attribute(&mut m, "area"),
        Err(AlgoError::MissingAttribute { .. })
    ));
    assert!(matches!(
        convert_attribute(&m, "nope", Domain::Face),
        Err(AlgoError::MissingAttribute { .. })
    ));
    assert!(add_attribute(&mut m, "bogus").is_err());
    m.validate().unwrap();
}

// ---------------------------------------------------------------- timing

/// Process CPU time (user, system) in seconds, from /proc (Linux); zeros elsewhere.
fn cpu_seconds() -> (f64, f64) {
    let stat = std::fs::read_to_string("/proc/self/stat").unwrap_or_default();
    let after = stat.rsplit_once(')').map_or("", |(_, r)| r);
    let f: Vec<f64> = after
        .split_whitespace()
        .map(|x| x.parse().unwrap_or(0.0))
        .collect();
    // Fields 14 and 15 of stat (utime, stime), in clock ticks of 1/100 s.
    (
        f.get(11).copied().unwrap_or(0.0) / 100.0,
        f.get(12).copied().unwrap_or(0.0) / 100.0,
    )
}

/// `cargo test --release -p pymesh-algo --test attributes -- --ignored --nocapture`
#[test]
#[ignore = "timing; run in release"]
fn timing_compute_all_on_a_million_faces() {
    let m = generate_icosphere(1.0, &[0.0; 3], 8).unwrap();
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(2)
        .build()
        .unwrap();
    for _ in 0..5 {
        let (u0, s0) = cpu_seconds();
        let t = std::time::Instant::now();
        let all = pool.install(|| compute_all(&m));
        let dt = t.elapsed();
        let (u1, s1) = cpu_seconds();
        let ok = all.iter().filter(|(_, r)| r.is_ok()).count();
        drop(all);
        eprintln!(
            "compute_all on {} faces, 2 threads: wall {:.3} s, cpu user {:.2} s + sys {:.2} s ({ok} attributes)",
            m.num_faces(),
            dt.as_secs_f64(),
            u1 - u0,
            s1 - s0
        );
    }
    if std::env::var_os("PER_ATTRIBUTE").is_some() {
        for name in attribute_names().iter().map(|a| a.name) {
            let t = std::time::Instant::now();
            let _ = pool.install(|| compute_attribute(&m, name));
            eprintln!("  {name}: {:.3} s", t.elapsed().as_secs_f64());
        }
    }
}

#[test]
fn several_at_once_equal_one_at_a_time() {
    let m = generate_icosphere(2.0, &[0.5, 0.0, -1.0], 3).unwrap();
    let names = [
        "vertex_mean_curvature",
        "vertex_gaussian_curvature",
        "face_area",
        "vertex_mean_curvature",
        "edge_length",
    ];
    let many = pymesh_algo::attributes::compute_attributes(&m, &names).unwrap();
    let got: Vec<&str> = many.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(
        got,
        [
            "vertex_mean_curvature",
            "vertex_gaussian_curvature",
            "face_area",
            "edge_length"
        ]
    );
    for (name, c) in &many {
        let one = compute_attribute(&m, name).unwrap();
        assert_eq!(c.attribute, one.attribute, "{name}");
        assert_eq!(c.undefined, one.undefined, "{name}");
    }
    assert!(matches!(
        pymesh_algo::attributes::compute_attributes(&m, &["face_area", "face_aera"]),
        Err(AlgoError::UnknownAttribute { .. })
    ));
}

#[test]
fn compute_all_equals_one_at_a_time_on_every_mesh() {
    // --all fills the face kernels in one fused pass and builds the shared
    // structures side by side; each value must be the single computation's, bit
    // for bit, and each undefined count and error the same.
    for (what, m) in zoo() {
        for (name, all) in compute_all(&m) {
            match (all, compute_attribute(&m, name)) {
                (Ok(a), Ok(b)) => {
                    let bits = |c: &Computed| -> Vec<u64> {
                        c.attribute.values.iter().map(|x| x.to_bits()).collect()
                    };
                    assert_eq!(bits(&a), bits(&b), "{what}: {name}");
                    assert_eq!(
                        (a.attribute.width, a.undefined),
                        (b.attribute.width, b.undefined),
                        "{what}: {name}"
                    );
                }
                (Err(a), Err(b)) => assert_eq!(a.to_string(), b.to_string(), "{what}: {name}"),
                (a, b) => panic!("{what}: {name}: all {:?} vs one {:?}", a.is_ok(), b.is_ok()),
            }
        }
    }
}
