//! PyMesh's assembler oracles (test_assembler.py, tests/tools/Assembler) and closed-form
//! properties: patch tests, rigid motions, measures, linear precision of the Laplacian.

use pymesh_core::Mesh;
use pymesh_fem::assemble::{MatrixType, voronoi_mass};
use pymesh_fem::{Elements, Material, SparseMatrix, assemble};

/// An n×n grid of the unit square, split into triangles, interior vertices jittered.
fn grid2d(n: usize) -> Mesh {
    let mut v = Vec::new();
    for j in 0..=n {
        for i in 0..=n {
            let (mut x, mut y) = (i as f64 / n as f64, j as f64 / n as f64);
            if i > 0 && i < n && j > 0 && j < n {
                x += 0.21 / n as f64 * ((i * 7 + j * 3) as f64).sin();
                y += 0.19 / n as f64 * ((i * 5 + j * 11) as f64).cos();
            }
            v.extend([x, y]);
        }
    }
    let id = |i: usize, j: usize| (j * (n + 1) + i) as u32;
    let mut f = Vec::new();
    for j in 0..n {
        for i in 0..n {
            if (i + j) % 2 == 0 {
                f.extend([id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
                f.extend([id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
            } else {
                f.extend([id(i, j), id(i + 1, j), id(i, j + 1)]);
                f.extend([id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)]);
            }
        }
    }
    Mesh::from_faces(2, v, f, 3).unwrap()
}

/// An n³ grid of the unit cube, 6 tets per cell (Kuhn), interior vertices jittered.
fn grid3d(n: usize) -> Mesh {
    let mut v = Vec::new();
    for k in 0..=n {
        for j in 0..=n {
            for i in 0..=n {
                let mut p = [i as f64, j as f64, k as f64].map(|c| c / n as f64);
                if [i, j, k].iter().all(|&c| c > 0 && c < n) {
                    let s = (i * 7 + j * 3 + k * 13) as f64;
                    p[0] += 0.15 / n as f64 * s.sin();
                    p[1] += 0.15 / n as f64 * (1.3 * s).cos();
                    p[2] += 0.15 / n as f64 * (0.7 * s).sin();
                }
                v.extend(p);
            }
        }
    }
    let id = |i: usize, j: usize, k: usize| (k * (n + 1) * (n + 1) + j * (n + 1) + i) as u32;
    let mut t = Vec::new();
    for k in 0..n {
        for j in 0..n {
            for i in 0..n {
                let c = |b: usize| id(i + (b & 1), j + ((b >> 1) & 1), k + ((b >> 2) & 1));
                // The 6 monotone paths from corner 0 to corner 7.
                for (a, b) in [(1, 3), (1, 5), (2, 3), (2, 6), (4, 5), (4, 6)] {
                    t.extend([c(0), c(a), c(b), c(7)]);
                }
            }
        }
    }
    let mut m = Mesh::empty(3);
    m.vertices = v;
    m.voxels = t;
    m.validate().unwrap();
    m
}

fn interior(m: &Mesh) -> Vec<usize> {
    (0..m.num_vertices())
        .filter(|&i| m.vertex(i).iter().all(|&c| c > 1e-9 && c < 1.0 - 1e-9))
        .collect()
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |a, &b| a.max(b.abs()))
}

fn sum(m: &SparseMatrix) -> f64 {
    m.data.iter().sum()
}

const STEEL: Material = Material {
    density: 1.0,
    young: 1000.0,
    poisson: 0.3,
};

#[test]
fn pymesh_right_triangle() {
    // test_assembler.py: (0,0), (1,0), (0,1), E = 1, ν = 0, ρ = 1.
    let m = Mesh::from_faces(2, vec![0., 0., 1., 0., 0., 1.], vec![0, 1, 2], 3).unwrap();
    let el = Elements::from_mesh(&m).unwrap();
    let mat = Material::default();
    for t in [MatrixType::Mass, MatrixType::LumpedMass] {
        let a = assemble(&el, t, &mat).unwrap();
        assert!(a.is_symmetric());
        assert!((sum(&a) - 0.5).abs() < 1e-15, "{t:?}");
        // SPD: the consistent mass of a triangle is A/12·(I + 11ᵀ), eigenvalues > 0.
        assert!(a.diagonal_values().iter().all(|&d| d > 0.0));
    }
    let k = assemble(&el, MatrixType::Stiffness, &mat).unwrap();
    assert_eq!((k.rows, k.cols), (6, 6));
    assert!(k.is_symmetric());
    // PSD: xᵀKx ≥ 0 for a few vectors.
    for s in 0..20 {
        let x: Vec<f64> = (0..6).map(|i| ((i * 3 + s * 7) as f64).sin()).collect();
        let kx = k.mul_vec(&x);
        assert!(x.iter().zip(&kx).map(|(a, b)| a * b).sum::<f64>() >= -1e-15);
    }
    let c = assemble(&el, MatrixType::ElasticityTensor, &mat).unwrap();
    assert_eq!(c.to_dense(), vec![1., 0., 0., 0., 1., 0., 0., 0., 1.]);
    // Consistent mass entries: A/6 on the diagonal, A/12 off.
    let mm = assemble(&el, MatrixType::Mass, &mat).unwrap();
    assert!((mm.get(0, 0) - 0.5 / 6.0).abs() < 1e-16 && (mm.get(0, 1) - 0.5 / 12.0).abs() < 1e-16);
    // Laplacian of the right triangle: cot 90° = 0, cot 45° = 1.
    let l = assemble(&el, MatrixType::Laplacian, &mat).unwrap();
    let want = [1.0, -0.5, -0.5, -0.5, 0.5, 0.0, -0.5, 0.0, 0.5];
    for (a, b) in l.to_dense().iter().zip(want) {
        assert!((a - b).abs() < 1e-15);
    }
}

#[test]
fn sizes_match_pymesh() {
    let m2 = grid2d(3);
    let m3 = grid3d(2);
    for (m, d, s, r) in [(&m2, 2, 3, 1), (&m3, 3, 6, 3)] {
        let el = Elements::from_mesh(m).unwrap();
        let (n, e) = (el.num_vertices(), el.num_elements());
        let shape = |t| {
            let a = assemble(&el, t, &STEEL).unwrap();
            (a.rows, a.cols)
        };
        assert_eq!(shape(MatrixType::Stiffness), (n * d, n * d));
        assert_eq!(shape(MatrixType::Mass), (n, n));
        assert_eq!(shape(MatrixType::DisplacementStrain), (e * s, n * d));
        assert_eq!(shape(MatrixType::ElasticityTensor), (e * s, e * s));
        assert_eq!(shape(MatrixType::EngineerStrainStress), (e * s, e * s));
        assert_eq!(shape(MatrixType::RigidMotion), (d + r, n * d));
        assert_eq!(shape(MatrixType::Gradient), (e * d, n));
        assert_eq!(shape(MatrixType::GraphLaplacian), (n, n));
    }
}

#[test]
fn laplacian_is_exact_on_linear_functions() {
    for m in [grid2d(6), grid3d(3)] {
        let el = Elements::from_mesh(&m).unwrap();
        let l = assemble(&el, MatrixType::Laplacian, &STEEL).unwrap();
        let c = assemble(&el, MatrixType::Cotmatrix, &STEEL).unwrap();
        assert!(l.is_symmetric());
        // cotmatrix = −laplacian; rows sum to 0; the Laplacian is PSD on the diagonal.
        for (a, b) in l.data.iter().zip(&c.data) {
            assert_eq!(*a, -*b);
        }
        for i in 0..l.rows {
            let s: f64 = l.row(i).map(|(_, v)| v).sum();
            assert!(s.abs() < 1e-12, "row {i} sums to {s}");
            assert!(l.get(i, i) > 0.0);
        }
        let d = m.dim;
        let f: Vec<f64> = (0..m.num_vertices())
            .map(|i| {
                let p = m.vertex(i);
                0.3 + 1.7 * p[0] - 0.4 * p[1] + if d == 3 { 2.1 * p[2] } else { 0.0 }
            })
            .collect();
        let lf = l.mul_vec(&f);
        for i in interior(&m) {
            assert!(
                lf[i].abs() < 1e-12,
                "L·f at interior vertex {i} = {}",
                lf[i]
            );
        }
    }
}

#[test]
fn masses_sum_to_the_measure() {
    let m2 = grid2d(5);
    let m3 = grid3d(3);
    let rho = 2.5;
    let mat = Material {
        density: rho,
        ..STEEL
    };
    for m in [&m2, &m3] {
        let el = Elements::from_mesh(m).unwrap();
        let total: f64 = (0..el.num_elements()).map(|e| el.measure(e)).sum();
        assert!((total - 1.0).abs() < 1e-12);
        for t in [MatrixType::Mass, MatrixType::LumpedMass] {
            let a = assemble(&el, t, &mat).unwrap();
            assert!((sum(&a) - rho).abs() < 1e-12, "{t:?}: {}", sum(&a));
        }
        if el.kind == pymesh_fem::ElementKind::Triangle {
            let v = assemble(&el, MatrixType::VoronoiMass, &mat).unwrap();
            assert!((sum(&v) - 1.0).abs() < 1e-12);
        } else {
            assert!(assemble(&el, MatrixType::VoronoiMass, &mat).is_err());
        }
    }
}

#[test]
fn voronoi_mass_of_single_triangles() {
    // Equilateral: A/3 each. Obtuse at vertex 0: A/2 there, A/4 at the others.
    let s3 = 3f64.sqrt();
    let eq = Mesh::from_faces(2, vec![0., 0., 1., 0., 0.5, s3 / 2.], vec![0, 1, 2], 3).unwrap();
    let el = Elements::from_mesh(&eq).unwrap();
    let v = voronoi_mass(&el).unwrap();
    let a = s3 / 4.0;
    for i in 0..3 {
        assert!((v.get(i, i) - a / 3.0).abs() < 1e-15);
    }
    let ob = Mesh::from_faces(2, vec![0., 0.1, 1., 0., -1., 0.], vec![0, 2, 1], 3).unwrap();
    let el = Elements::from_mesh(&ob).unwrap();
    let v = voronoi_mass(&el).unwrap();
    let a = 0.1;
    assert!((v.get(0, 0) - a / 2.0).abs() < 1e-15);
    assert!((v.get(1, 1) - a / 4.0).abs() < 1e-15 && (v.get(2, 2) - a / 4.0).abs() < 1e-15);
}

#[test]
fn stiffness_patch_test_and_rigid_motions() {
    for m in [grid2d(5), grid3d(2)] {
        let el = Elements::from_mesh(&m).unwrap();
        let d = m.dim;
        let k = assemble(&el, MatrixType::Stiffness, &STEEL).unwrap();
        assert!(k.is_symmetric());
        let scale = max_abs(&k.data);
        // Linear displacement u = G x + c: zero force at interior nodes.
        let g = [
            [0.01, 0.02, -0.03],
            [0.015, -0.01, 0.02],
            [-0.02, 0.005, 0.01],
        ];
        let n = m.num_vertices();
        let mut u = vec![0.0; n * d];
        for i in 0..n {
            let p = m.vertex(i);
            for a in 0..d {
                u[i * d + a] = 0.1 * (a as f64 + 1.0) + (0..d).map(|b| g[a][b] * p[b]).sum::<f64>();
            }
        }
        let f = k.mul_vec(&u);
        for i in interior(&m) {
            for a in 0..d {
                assert!(
                    f[i * d + a].abs() < 1e-12 * scale,
                    "patch test, node {i}: {}",
                    f[i * d + a]
                );
            }
        }
        // Boundary forces are not all zero (the field is strained).
        assert!(max_abs(&f) > 1e-6 * scale);
        // K·Rᵀ = 0.
        let r = assemble(&el, MatrixType::RigidMotion, &STEEL).unwrap();
        let dense = r.to_dense();
        for q in 0..r.rows {
            let kr = k.mul_vec(&dense[q * r.cols..(q + 1) * r.cols]);
            assert!(
                max_abs(&kr) < 1e-11 * scale,
                "rigid motion {q}: {}",
                max_abs(&kr)
            );
        }
        // The strain of the linear field is sym(G) on every element.
        let b = assemble(&el, MatrixType::DisplacementStrain, &STEEL).unwrap();
        let eps = b.mul_vec(&u);
        let pairs: &[(usize, usize)] = if d == 2 {
            &[(0, 0), (1, 1), (0, 1)]
        } else {
            &[(0, 0), (1, 1), (2, 2), (1, 2), (0, 2), (0, 1)]
        };
        for e in 0..el.num_elements() {
            for (s, &(i, j)) in pairs.iter().enumerate() {
                let want = 0.5 * (g[i][j] + g[j][i]);
                assert!((eps[e * pairs.len() + s] - want).abs() < 1e-13);
            }
        }
        // Energy ½uᵀKu equals Σ|e| ½ σ:ε with σ = C ε.
        let c = STEEL.tensor_voigt(d);
        let sz = pairs.len();
        let mut energy = 0.0;
        for e in 0..el.num_elements() {
            let ev = &eps[e * sz..(e + 1) * sz];
            for r in 0..sz {
                let sigma: f64 = (0..sz).map(|q| c[r * sz + q] * ev[q]).sum();
                energy += el.measure(e) * sigma * ev[r] * if r < d { 1.0 } else { 2.0 };
            }
        }
        let ku: f64 = u.iter().zip(&f).map(|(a, b)| a * b).sum();
        assert!(
            (ku - energy).abs() < 1e-10 * energy.abs(),
            "{ku} vs {energy}"
        );
        // A gradient of a linear field is its coefficient vector on every element.
        let gm = assemble(&el, MatrixType::Gradient, &STEEL).unwrap();
        let lin: Vec<f64> = (0..n)
            .map(|i| (0..d).map(|a| g[0][a] * m.vertex(i)[a]).sum())
            .collect();
        let gl = gm.mul_vec(&lin);
        for e in 0..el.num_elements() {
            for a in 0..d {
                assert!((gl[e * d + a] - g[0][a]).abs() < 1e-13);
            }
        }
    }
}

#[test]
fn engineer_strain_stress_doubles_shear_columns() {
    let m = grid3d(1);
    let el = Elements::from_mesh(&m).unwrap();
    let c = assemble(&el, MatrixType::ElasticityTensor, &STEEL).unwrap();
    let e = assemble(&el, MatrixType::EngineerStrainStress, &STEEL).unwrap();
    for i in 0..6 {
        for j in 0..6 {
            let f = if j >= 3 { 2.0 } else { 1.0 };
            assert_eq!(e.get(i, j), f * c.get(i, j));
        }
    }
}

#[test]
fn graph_laplacian_rows() {
    let m = grid2d(3);
    let el = Elements::from_mesh(&m).unwrap();
    let g = assemble(&el, MatrixType::GraphLaplacian, &STEEL).unwrap();
    for i in 0..g.rows {
        assert_eq!(g.get(i, i), -1.0);
        let s: f64 = g.row(i).map(|(_, v)| v).sum();
        assert!(s.abs() < 1e-15);
    }
    // The corner (0,0) has 2 or 3 neighbours depending on the diagonal.
    assert!(g.row(0).count() >= 3);
}

/// The stiffness by its textbook definition: K_e = ρ|e|·Bᵀ W C B per tet with B the
/// tensor-strain operator, C the Voigt tensor, W doubling the shear slots; every entry of
/// every element block as a triplet.
fn stiffness_from_triplets(el: &Elements, mat: &Material) -> SparseMatrix {
    let c = mat.tensor_voigt(3);
    let pairs = [(0, 0), (1, 1), (2, 2), (1, 2), (0, 2), (0, 1)];
    let (mut ri, mut ci, mut vals) = (Vec::new(), Vec::new(), Vec::new());
    for e in 0..el.num_elements() {
        let (g, vol) = el.gradients(e).unwrap();
        let mut b = [[0.0; 12]; 6];
        for (v, &(x, y)) in pairs.iter().enumerate() {
            for j in 0..4 {
                if x == y {
                    b[v][j * 3 + x] = g[j][x];
                } else {
                    b[v][j * 3 + x] = 0.5 * g[j][y];
                    b[v][j * 3 + y] = 0.5 * g[j][x];
                }
            }
        }
        let nodes = el.element(e);
        for p in 0..12 {
            for q in 0..12 {
                let mut v = 0.0;
                for r in 0..6 {
                    let w = if r < 3 { 1.0 } else { 2.0 };
                    for t in 0..6 {
                        v += b[r][p] * w * c[r * 6 + t] * b[t][q];
                    }
                }
                ri.push(nodes[p / 3] * 3 + (p % 3) as u32);
                ci.push(nodes[q / 3] * 3 + (q % 3) as u32);
                vals.push(v * vol * mat.density);
            }
        }
    }
    let n = el.num_vertices() * 3;
    SparseMatrix::from_triplets(n, n, &ri, &ci, &vals).unwrap()
}

#[test]
fn assembly_is_independent_of_the_thread_count() {
    // 15³ nodes: more than one 2048-node chunk of the gather.
    let m = grid3d(14);
    let el = Elements::from_mesh(&m).unwrap();
    let run = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        pool.install(|| {
            MatrixType::ALL
                .into_iter()
                .filter(|&t| t != MatrixType::VoronoiMass)
                .map(|t| assemble(&el, t, &STEEL).unwrap())
                .collect::<Vec<_>>()
        })
    };
    let one = run(1);
    let three = run(3);
    // Against plain triplet sums of every element block (their own summation order).
    let stiff = &one[MatrixType::ALL
        .iter()
        .position(|&t| t == MatrixType::Stiffness)
        .unwrap()];
    let reference = stiffness_from_triplets(&el, &STEEL);
    assert_eq!(stiff.indptr, reference.indptr);
    assert_eq!(stiff.indices, reference.indices);
    let scale = max_abs(&reference.data);
    for (x, y) in stiff.data.iter().zip(&reference.data) {
        assert!((x - y).abs() <= 1e-13 * scale, "{x} vs {y}");
    }
    for (a, b) in one.iter().zip(&three) {
        assert_eq!(a.indptr, b.indptr);
        assert_eq!(a.indices, b.indices);
        assert!(
            a.data
                .iter()
                .zip(&b.data)
                .all(|(x, y)| x.to_bits() == y.to_bits())
        );
    }
}

#[test]
fn unused_vertices_get_empty_rows() {
    // A vertex no element uses (here the last, and one in the middle): every matrix
    // assembles, and its rows are empty where the others are those of the mesh
    // without it.
    for (m, unused) in [(grid2d(3), 5usize), (grid3d(2), 7)] {
        let d = m.dim;
        let mut holed = m.clone();
        holed
            .vertices
            .splice(unused * d..unused * d, std::iter::repeat_n(0.5, d));
        let shift = |v: &mut u32| *v += u32::from(*v as usize >= unused);
        holed.faces.iter_mut().for_each(shift);
        holed.voxels.iter_mut().for_each(shift);
        holed.vertices.extend(std::iter::repeat_n(0.25, d));
        let (el, hel) = (
            Elements::from_mesh(&m).unwrap(),
            Elements::from_mesh(&holed).unwrap(),
        );
        for t in [
            MatrixType::Laplacian,
            MatrixType::Mass,
            MatrixType::LumpedMass,
            MatrixType::GraphLaplacian,
            MatrixType::Stiffness,
        ] {
            let (a, b) = (
                assemble(&el, t, &STEEL).unwrap(),
                assemble(&hel, t, &STEEL).unwrap(),
            );
            let per = if t == MatrixType::Stiffness { d } else { 1 };
            let old = |r: usize| r - per * usize::from(r / per > unused);
            for r in 0..b.rows {
                let node = r / per;
                let row: Vec<(usize, f64)> = b.row(r).collect();
                if node == unused || node == holed.num_vertices() - 1 {
                    assert!(
                        row.iter().all(|&(_, v)| v == 0.0) || row.len() <= 1,
                        "{t:?} row {r}"
                    );
                    continue;
                }
                let want: Vec<(usize, f64)> = a.row(old(r)).collect();
                let got: Vec<(usize, f64)> = row.into_iter().map(|(c, v)| (old(c), v)).collect();
                assert_eq!(got, want, "{t:?} row {r}");
            }
        }
    }
}

#[test]
fn elements_repeating_a_node_sum_all_their_terms() {
    // A collapsed tet (nodes 0, 0, 1, 2) has zero volume, so its mass block is zero,
    // and a repeated node must not hide the other elements' terms: the consistent mass
    // of the mesh with it equals the mass without it.
    let m = grid3d(1);
    let mut with = m.clone();
    with.voxels.extend([0, 0, 1, 2]);
    let (a, b) = (
        assemble(&Elements::from_mesh(&m).unwrap(), MatrixType::Mass, &STEEL).unwrap(),
        assemble(
            &Elements::from_mesh(&with).unwrap(),
            MatrixType::Mass,
            &STEEL,
        )
        .unwrap(),
    );
    assert_eq!(a.to_dense(), b.to_dense());
    assert!(a.get(0, 0) > 0.0);
}

#[test]
fn errors_are_typed() {
    let mut q =
        Mesh::from_faces(2, vec![0., 0., 1., 0., 1., 1., 0., 1.], vec![0, 1, 2, 3], 4).unwrap();
    assert!(Elements::from_mesh(&q).is_err());
    q.faces.clear();
    assert!(Elements::from_mesh(&q).is_err());
    let deg = Mesh::from_faces(2, vec![0., 0., 1., 0., 2., 0.], vec![0, 1, 2], 3).unwrap();
    let el = Elements::from_mesh(&deg).unwrap();
    assert!(matches!(
        assemble(&el, MatrixType::Laplacian, &STEEL),
        Err(pymesh_fem::FemError::DegenerateElement(0))
    ));
    // Flattened tets 5 and 3: the first in element order is the one named, whatever the
    // schedule (stiffness computes its gradients inside the parallel gather).
    let mut flat = grid3d(2);
    for e in [5, 3] {
        flat.voxels[4 * e + 1] = flat.voxels[4 * e];
    }
    let el = Elements::from_mesh(&flat).unwrap();
    for t in [
        MatrixType::Stiffness,
        MatrixType::Laplacian,
        MatrixType::Gradient,
    ] {
        for _ in 0..20 {
            assert!(matches!(
                assemble(&el, t, &STEEL),
                Err(pymesh_fem::FemError::DegenerateElement(3))
            ));
        }
    }
    let bad = Material {
        poisson: 0.5,
        ..STEEL
    };
    let m = grid3d(1);
    let el = Elements::from_mesh(&m).unwrap();
    assert!(assemble(&el, MatrixType::Stiffness, &bad).is_err());
    // Stiffness is not defined on a surface in 3D.
    let s = Mesh::from_faces(
        3,
        vec![0., 0., 0., 1., 0., 0., 0., 1., 0.],
        vec![0, 1, 2],
        3,
    )
    .unwrap();
    let el = Elements::from_mesh(&s).unwrap();
    assert!(assemble(&el, MatrixType::Stiffness, &STEEL).is_err());
    assert!(assemble(&el, MatrixType::Laplacian, &STEEL).is_ok());
}
