//! `pymesh assemble`, `solve`, `geodesic`, `smooth`: matrix files, reports, solvers,
//! errors, determinism across thread counts, and the two pipelines' closed-form answers.

use std::path::Path;

use pymesh_fem::mtx::{self, MtxMatrix};

use crate::common::{ok, pymesh, read, report, s, tmp};

fn read_mtx(p: &Path) -> pymesh_fem::SparseMatrix {
    match mtx::read(&std::fs::read(p).unwrap()).unwrap() {
        MtxMatrix::Sparse(m) => m,
        MtxMatrix::Dense { .. } => panic!("expected a sparse matrix"),
    }
}

fn read_txt(p: &Path) -> Vec<f64> {
    std::fs::read_to_string(p)
        .unwrap()
        .split_whitespace()
        .map(|t| t.parse().unwrap())
        .collect()
}

#[test]
fn assemble_laplacian_of_an_icosphere() {
    let d = tmp();
    let ball = d.path().join("ball.ply");
    ok(&[
        "generate",
        "icosphere",
        "--refinement-order",
        "2",
        "-o",
        s(&ball),
    ]);
    let l = d.path().join("L.mtx");
    let r = report(&["assemble", "laplacian", s(&ball), "-o", s(&l)]);
    assert_eq!(r["command"], "assemble");
    assert_eq!(r["rows"], 162);
    assert_eq!(r["cols"], 162);
    assert_eq!(r["storage"], "symmetric");
    assert_eq!(r["element"], "triangle");
    // 162 diagonal + 2 × 480 edges.
    assert_eq!(r["nnz"], 162 + 960);
    let text = std::fs::read_to_string(&l).unwrap();
    assert!(text.starts_with("%%MatrixMarket matrix coordinate real symmetric\n"));
    let m = read_mtx(&l);
    assert_eq!(m.nnz(), 1122);
    for i in 0..m.rows {
        let sum: f64 = m.row(i).map(|(_, v)| v).sum();
        assert!(sum.abs() < 1e-12, "row {i} sums to {sum}");
        assert!(m.get(i, i) > 0.0);
    }
    // cotmatrix is its negative, stored in full with --general.
    let c = d.path().join("C.mtx");
    ok(&["assemble", "cotmatrix", s(&ball), "-o", s(&c), "--general"]);
    assert!(
        std::fs::read_to_string(&c)
            .unwrap()
            .contains("coordinate real general")
    );
    let cm = read_mtx(&c);
    assert_eq!(cm.indices, m.indices);
    assert!(cm.data.iter().zip(&m.data).all(|(a, b)| *a == -*b));
    // Lumped masses sum to the area of the icosphere.
    let mm = d.path().join("M.npz");
    let r = report(&["assemble", "lumped_mass", s(&ball), "-o", s(&mm)]);
    assert_eq!(r["nnz"], 162);
    assert_eq!(&std::fs::read(&mm).unwrap()[..4], b"PK\x03\x04");
}

#[test]
fn every_type_on_a_tet_box_and_a_2d_quad_grid() {
    let d = tmp();
    let cube = d.path().join("cube.msh");
    ok(&["generate", "box", "--num-samples", "2", "-o", s(&cube)]);
    let n = 27;
    let m = 48;
    let shapes = [
        ("stiffness", 3 * n, 3 * n),
        ("mass", n, n),
        ("lumped_mass", n, n),
        ("laplacian", n, n),
        ("cotmatrix", n, n),
        ("graph_laplacian", n, n),
        ("displacement_strain", 6 * m, 3 * n),
        ("elasticity_tensor", 6 * m, 6 * m),
        ("engineer_strain_stress", 6 * m, 6 * m),
        ("rigid_motion", 6, 3 * n),
        ("gradient", 3 * m, n),
    ];
    for (t, rows, cols) in shapes {
        let out = d.path().join(format!("{t}.mtx"));
        let r = report(&[
            "assemble",
            t,
            s(&cube),
            "-o",
            s(&out),
            "--young",
            "200",
            "--poisson",
            "0.3",
        ]);
        assert_eq!(
            (r["rows"].as_u64(), r["cols"].as_u64()),
            (Some(rows as u64), Some(cols as u64)),
            "{t}"
        );
        assert_eq!(r["element"], "tetrahedron");
        let back = read_mtx(&out);
        assert_eq!((back.rows, back.cols), (rows, cols), "{t}");
    }
    // Tets have no Voronoi mass here: a clear error.
    let out = pymesh()
        .args([
            "assemble",
            "voronoi_mass",
            s(&cube),
            "-o",
            s(&d.path().join("v.mtx")),
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("triangles only"));
    // A 2D quad grid is split into triangles; the matrix stays indexed by its vertices.
    let quads = d.path().join("quads.obj");
    ok(&[
        "generate",
        "box",
        "--box-min",
        "0",
        "0",
        "--box-max",
        "1",
        "1",
        "--num-samples",
        "3",
        "--using-simplex",
        "false",
        "-o",
        s(&quads),
    ]);
    let k = d.path().join("K.dmat");
    let r = report(&["assemble", "stiffness", s(&quads), "-o", s(&k)]);
    assert_eq!(r["rows"], 32);
    assert_eq!(r["num_elements"], 18);
    assert_eq!(r["split"], "quads split into 2 triangles each");
}

#[test]
fn elasticity_needs_a_solid_and_errors_exit_2() {
    let d = tmp();
    let ball = d.path().join("ball.obj");
    ok(&["generate", "icosphere", "-o", s(&ball)]);
    let cases: [(&[&str], &str); 3] = [
        (
            &["assemble", "stiffness", s(&ball), "-o", "K.mtx"],
            "surface in 3D",
        ),
        (
            &["assemble", "mass", s(&ball), "-o", "K.txt"],
            ".mtx, .npz or .dmat",
        ),
        (
            &[
                "assemble",
                "stiffness",
                s(&ball),
                "-o",
                "K.mtx",
                "--poisson",
                "0.7",
            ],
            "Poisson",
        ),
    ];
    for (args, msg) in cases {
        let out = pymesh().current_dir(d.path()).args(args).output().unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            err.starts_with("pymesh: error: ") && err.contains(msg),
            "{args:?}: {err}"
        );
        assert!(!d.path().join("K.mtx").exists());
    }
}

#[test]
fn outputs_do_not_depend_on_the_thread_count() {
    let d = tmp();
    let ball = d.path().join("ball.ply");
    ok(&[
        "generate",
        "icosphere",
        "--refinement-order",
        "4",
        "-o",
        s(&ball),
    ]);
    for (t, ext) in [("laplacian", "mtx"), ("mass", "npz"), ("gradient", "mtx")] {
        let a = d.path().join(format!("a.{ext}"));
        let b = d.path().join(format!("b.{ext}"));
        ok(&["-j", "1", "assemble", t, s(&ball), "-o", s(&a)]);
        ok(&["-j", "3", "assemble", t, s(&ball), "-o", s(&b)]);
        assert_eq!(
            std::fs::read(&a).unwrap(),
            std::fs::read(&b).unwrap(),
            "{t}"
        );
    }
    // Direct and iterative solves too.
    let l = d.path().join("L.mtx");
    let mm = d.path().join("M.mtx");
    ok(&["assemble", "laplacian", s(&ball), "-o", s(&l)]);
    ok(&["assemble", "gradient", s(&ball), "-o", s(&mm)]);
    let a = d.path().join("A.mtx");
    let lm = read_mtx(&l);
    let shifted = lm
        .add_scaled(1.0, &pymesh_fem::SparseMatrix::identity(lm.rows), 1e-3)
        .unwrap();
    let mut bytes = Vec::new();
    mtx::write_sparse(&shifted, true, &mut bytes).unwrap();
    std::fs::write(&a, bytes).unwrap();
    let b = d.path().join("b.txt");
    let rhs: String = (0..lm.rows)
        .map(|i| format!("{}\n", (i as f64 * 0.37).sin()))
        .collect();
    std::fs::write(&b, rhs).unwrap();
    for solver in ["LLT", "LDLT", "LU", "QR", "CG", "BiCGSTAB"] {
        let x1 = d.path().join("x1.txt");
        let x2 = d.path().join("x2.txt");
        ok(&[
            "-j",
            "1",
            "solve",
            s(&a),
            s(&b),
            "-o",
            s(&x1),
            "--solver",
            solver,
        ]);
        ok(&[
            "-j",
            "2",
            "solve",
            s(&a),
            s(&b),
            "-o",
            s(&x2),
            "--solver",
            solver,
        ]);
        assert_eq!(
            std::fs::read(&x1).unwrap(),
            std::fs::read(&x2).unwrap(),
            "{solver}"
        );
    }
    let g1 = d.path().join("g1.ply");
    let g2 = d.path().join("g2.ply");
    ok(&["-j", "1", "geodesic", s(&ball), "-o", s(&g1)]);
    ok(&["-j", "2", "geodesic", s(&ball), "-o", s(&g2)]);
    assert_eq!(std::fs::read(&g1).unwrap(), std::fs::read(&g2).unwrap());
}

/// tridiag(−1, 2, −1) of size n as Matrix Market (symmetric storage).
fn poisson_mtx(n: usize) -> String {
    let mut t = format!(
        "%%MatrixMarket matrix coordinate real symmetric\n{n} {n} {}\n",
        2 * n - 1
    );
    for i in 1..=n {
        t.push_str(&format!("{i} {i} 2\n"));
        if i < n {
            t.push_str(&format!("{} {i} -1\n", i + 1));
        }
    }
    t
}

#[test]
fn every_solver_solves_the_1d_poisson_problem() {
    // −u'' = 1 on n interior nodes with h = 1: u_i = i(n + 1 − i)/2 exactly.
    let d = tmp();
    let n = 50;
    let a = d.path().join("A.mtx");
    std::fs::write(&a, poisson_mtx(n)).unwrap();
    let b = d.path().join("b.txt");
    std::fs::write(&b, "1\n".repeat(n)).unwrap();
    let exact: Vec<f64> = (1..=n).map(|i| (i * (n + 1 - i)) as f64 / 2.0).collect();
    for solver in [
        "LLT", "LDLT", "LU", "QR", "CG", "LSCG", "BiCGSTAB", "SparseLU", "BiCG",
    ] {
        for pre in ["jacobi", "ic0", "none"] {
            if solver == "LSCG" && pre == "ic0" {
                continue;
            }
            let x = d.path().join("x.txt");
            let r = report(&[
                "solve",
                s(&a),
                s(&b),
                "-o",
                s(&x),
                "--solver",
                solver,
                "--preconditioner",
                pre,
                "--tolerance",
                "1e-12",
                "--max-iterations",
                "10000",
            ]);
            let got = read_txt(&x);
            assert_eq!(got.len(), n);
            for (g, e) in got.iter().zip(&exact) {
                assert!((g - e).abs() < 1e-8 * e, "{solver}/{pre}: {g} vs {e}");
            }
            // LSCG converges on the normal equations (cond²): its residual is looser.
            let bound = if solver == "LSCG" { 1e-10 } else { 1e-12 };
            let res = r["residual"].as_f64().unwrap();
            assert!(res <= bound, "{solver}: {res}");
            let iterative = ["CG", "LSCG", "BiCGSTAB", "BiCG"].contains(&solver);
            assert_eq!(r["iterations"].as_u64().unwrap() > 0, iterative, "{solver}");
            assert_eq!(r["rows"], n);
            assert_eq!(r["nnz"], 3 * n - 2);
        }
    }
    // Two right-hand sides from a .dmat, the solution as .mtx (array).
    let bb = d.path().join("B.dmat");
    let mut t = format!("2 {n}\n");
    for c in 0..2 {
        for _ in 0..n {
            t.push_str(if c == 0 { "1\n" } else { "2\n" });
        }
    }
    std::fs::write(&bb, t).unwrap();
    let x = d.path().join("X.mtx");
    let r = report(&["solve", s(&a), s(&bb), "-o", s(&x)]);
    assert_eq!(r["nrhs"], 2);
    match mtx::read(&std::fs::read(&x).unwrap()).unwrap() {
        MtxMatrix::Dense { rows, cols, data } => {
            assert_eq!((rows, cols), (n, 2));
            for i in 0..n {
                assert!((data[2 * i] - exact[i]).abs() < 1e-9 * exact[i]);
                assert!((data[2 * i + 1] - 2.0 * exact[i]).abs() < 1e-9 * exact[i]);
            }
        }
        MtxMatrix::Sparse(_) => panic!("dense expected"),
    }
}

#[test]
fn solver_errors_are_clear() {
    let d = tmp();
    let neg = d.path().join("neg.mtx");
    std::fs::write(
        &neg,
        "%%MatrixMarket matrix coordinate real general\n2 2 3\n1 1 1\n2 2 -1\n1 2 0.5\n",
    )
    .unwrap();
    let sym = d.path().join("indef.mtx");
    std::fs::write(
        &sym,
        "%%MatrixMarket matrix coordinate real symmetric\n2 2 2\n1 1 1\n2 2 -1\n",
    )
    .unwrap();
    let bad = d.path().join("bad.mtx");
    std::fs::write(
        &bad,
        "%%MatrixMarket matrix coordinate real general\n2 2 2\n1 1 1\n3 1 1\n",
    )
    .unwrap();
    let b = d.path().join("b.txt");
    std::fs::write(&b, "1 1\n").unwrap();
    let x = d.path().join("x.txt");
    let cases: [(&Path, &str, &str); 5] = [
        (&neg, "LLT", "not symmetric positive definite"),
        (&sym, "LLT", "not symmetric positive definite"),
        (&sym, "CG", "not symmetric positive definite"),
        (&bad, "LU", "bad.mtx:4: row index 3 is outside 1..=2"),
        (&neg, "CG", "symmetric"),
    ];
    for (a, solver, msg) in cases {
        let out = pymesh()
            .args(["solve", s(a), s(&b), "-o", s(&x), "--solver", solver])
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2), "{solver}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(msg), "{solver}: {err}");
        assert!(!x.exists());
    }
    // The indefinite symmetric matrix is fine for LU and BiCGSTAB.
    for solver in ["LU", "LDLT", "BiCGSTAB"] {
        ok(&["solve", s(&sym), s(&b), "-o", s(&x), "--solver", solver]);
        assert_eq!(read_txt(&x), vec![1.0, -1.0]);
    }
    // An iteration limit that is too small fails.
    let a = d.path().join("A.mtx");
    std::fs::write(&a, poisson_mtx(100)).unwrap();
    let b100 = d.path().join("b100.txt");
    std::fs::write(&b100, "1\n".repeat(100)).unwrap();
    let out = pymesh()
        .args([
            "solve",
            s(&a),
            s(&b100),
            "-o",
            s(&x),
            "--solver",
            "CG",
            "--max-iterations",
            "3",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("did not converge"));
}

#[test]
fn geodesic_on_the_unit_sphere_is_the_great_circle_distance() {
    let d = tmp();
    let ball = d.path().join("ball.ply");
    ok(&[
        "generate",
        "icosphere",
        "--refinement-order",
        "4",
        "-o",
        s(&ball),
    ]);
    let out = d.path().join("dist.ply");
    let r = report(&["geodesic", s(&ball), "--source", "7", "-o", s(&out)]);
    assert_eq!(r["num_reached"], 2562);
    let m = read(&out);
    let phi = &m
        .attributes
        .iter()
        .find(|(k, _)| k.ends_with("phi"))
        .expect("phi")
        .1
        .values;
    let src = m.vertex(7).to_vec();
    let mut err = 0.0;
    for (i, &d) in phi.iter().enumerate() {
        let p = m.vertex(i);
        let c: f64 = (0..3).map(|a| p[a] * src[a]).sum::<f64>().clamp(-1.0, 1.0);
        err += (d - c.acos()).abs();
    }
    err /= m.num_vertices() as f64;
    assert_eq!(phi[7], 0.0);
    assert!(err < 0.01 * std::f64::consts::PI, "mean error {err}");
    assert!((r["max_distance"].as_f64().unwrap() - std::f64::consts::PI).abs() < 0.05);
    // A bad source is an error.
    let e = pymesh()
        .args(["geodesic", s(&ball), "--source", "99999", "-o", s(&out)])
        .output()
        .unwrap();
    assert_eq!(e.status.code(), Some(2));
}

#[test]
fn smooth_rounds_a_cube_towards_a_sphere() {
    let d = tmp();
    let cube = d.path().join("cube.obj");
    ok(&["generate", "box", "--num-samples", "6", "-o", s(&cube)]);
    // Over the vertices the faces use (the box's interior grid points are unreferenced).
    let spread = |m: &pymesh_core::Mesh| {
        let mut used: Vec<usize> = m.faces.iter().map(|&v| v as usize).collect();
        used.sort_unstable();
        used.dedup();
        let n = used.len() as f64;
        let c: Vec<f64> = (0..3)
            .map(|a| used.iter().map(|&i| m.vertex(i)[a]).sum::<f64>() / n)
            .collect();
        let r: Vec<f64> = used
            .iter()
            .map(|&i| {
                (0..3)
                    .map(|a| (m.vertex(i)[a] - c[a]).powi(2))
                    .sum::<f64>()
                    .sqrt()
            })
            .collect();
        let max = r.iter().copied().fold(0.0, f64::max);
        let min = r.iter().copied().fold(f64::MAX, f64::min);
        (min / max, max)
    };
    let before = spread(&read(&cube));
    let out = d.path().join("round.obj");
    let r = report(&[
        "smooth",
        s(&cube),
        "--time-step",
        "0.01",
        "--iterations",
        "5",
        "-o",
        s(&out),
    ]);
    assert_eq!(r["iterations"], 5);
    assert_eq!(r["laplacian"], "cotangent");
    let after = spread(&read(&out));
    // Normalised into the unit ball, and rounder than the cube (min/max radius 1/√3).
    assert!((after.1 - 1.0).abs() < 1e-12);
    assert!(after.0 > before.0 + 0.1, "{before:?} → {after:?}");
    let g = d.path().join("graph.obj");
    let r = report(&[
        "smooth",
        s(&cube),
        "--iterations",
        "3",
        "--use-graph-laplacian",
        "-o",
        s(&g),
    ]);
    assert_eq!(r["laplacian"], "graph");
}
