//! `pymesh assemble`, `solve`, `geodesic`, `smooth`: PyMesh's Assembler and SparseSolver
//! and the two scripts built on them (geodesic.py, mean_curvature_flow.py).

use std::path::Path;
use std::time::Instant;

use anyhow::{Result, anyhow, bail};
use pymesh_core::{Domain, Matrix, Mesh};
use pymesh_fem::mtx::{self, MtxMatrix};
use pymesh_fem::{
    ElementKind, Elements, FemError, Material, MatrixType, Preconditioner, Solver, SolverOptions,
    SparseMatrix,
};
use pymesh_io::{Data, Format, WriteOptions};
use serde_json::{Map, Value, json};

use crate::Status;
use crate::cli::{
    AssembleArgs, FemMatrix, FemPreconditioner, FemSolver, GeodesicArgs, Global, MatrixOutput,
    SmoothArgs, SolveArgs,
};
use crate::io_plan::{OutputPlan, read_data, write_atomically};
use crate::report::{envelope, output_entry, read_entry, write_report};

/// Dense outputs larger than this are refused (8 bytes each: 800 MB).
const MAX_DENSE: usize = 100_000_000;

fn matrix_type(m: FemMatrix) -> MatrixType {
    match m {
        FemMatrix::Stiffness => MatrixType::Stiffness,
        FemMatrix::Mass => MatrixType::Mass,
        FemMatrix::LumpedMass => MatrixType::LumpedMass,
        FemMatrix::VoronoiMass => MatrixType::VoronoiMass,
        FemMatrix::Laplacian => MatrixType::Laplacian,
        FemMatrix::Cotmatrix => MatrixType::Cotmatrix,
        FemMatrix::GraphLaplacian => MatrixType::GraphLaplacian,
        FemMatrix::DisplacementStrain => MatrixType::DisplacementStrain,
        FemMatrix::ElasticityTensor => MatrixType::ElasticityTensor,
        FemMatrix::EngineerStrainStress => MatrixType::EngineerStrainStress,
        FemMatrix::RigidMotion => MatrixType::RigidMotion,
        FemMatrix::Gradient => MatrixType::Gradient,
    }
}

/// The matrix file formats of `assemble` and `solve`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum MatFormat {
    Mtx,
    Npz,
    Dmat,
    Txt,
}

impl MatFormat {
    fn name(self) -> &'static str {
        match self {
            MatFormat::Mtx => "mtx",
            MatFormat::Npz => "npz",
            MatFormat::Dmat => "dmat",
            MatFormat::Txt => "txt",
        }
    }

    fn from_name(s: &str) -> Option<Self> {
        match s.to_ascii_lowercase().as_str() {
            "mtx" | "mm" => Some(MatFormat::Mtx),
            "npz" => Some(MatFormat::Npz),
            "dmat" => Some(MatFormat::Dmat),
            "txt" | "csv" => Some(MatFormat::Txt),
            _ => None,
        }
    }

    fn of(path: &Path, given: Option<&str>) -> Result<Self> {
        if let Some(g) = given {
            return Self::from_name(g)
                .ok_or_else(|| anyhow!("unknown matrix format '{g}' (mtx, npz, dmat, txt)"));
        }
        path.extension()
            .and_then(|e| e.to_str())
            .and_then(Self::from_name)
            .ok_or_else(|| {
                anyhow!(
                    "{}: cannot tell the matrix format from the extension (.mtx, .npz, .dmat, .txt); give --format",
                    path.display()
                )
            })
    }
}

/// A library error with the file it concerns (`file:line: what` for parse errors).
fn fem_err(path: &str, e: FemError) -> anyhow::Error {
    match e {
        FemError::Parse { line, msg } => anyhow!("{path}:{line}: {msg}"),
        other => anyhow!("{path}: {other}"),
    }
}

/// The mesh's P1 elements: quads split along (a, c), hexes into 6 tets (hex-to-tet), no
/// vertex added, so matrices stay indexed by the input's vertices.
fn split_elements(mesh: Mesh) -> Result<(Mesh, Option<&'static str>)> {
    if mesh.num_voxels() > 0 && mesh.vertex_per_voxel == 8 {
        let (m, _) = pymesh_algo::remesh::hex_to_tet(&mesh, false, 0)
            .map_err(|e| anyhow!("cannot split the hexes into tets: {e}"))?;
        return Ok((m, Some("hexes split into 6 tets each")));
    }
    if mesh.num_voxels() == 0 && mesh.num_faces() > 0 && mesh.vertex_per_face == 4 {
        let mut m = mesh;
        let faces: Vec<u32> = m
            .faces
            .chunks_exact(4)
            .flat_map(|q| [q[0], q[1], q[2], q[0], q[2], q[3]])
            .collect();
        m.faces = faces;
        m.vertex_per_face = 3;
        m.attributes.retain(|_, a| a.domain != Domain::Face);
        return Ok((m, Some("quads split into 2 triangles each")));
    }
    Ok((mesh, None))
}

fn element_name(k: ElementKind) -> &'static str {
    match k {
        ElementKind::Triangle => "triangle",
        ElementKind::Tetrahedron => "tetrahedron",
    }
}

/// Writes a sparse matrix in `fmt` (atomically).
fn write_sparse(path: &Path, fmt: MatFormat, m: &SparseMatrix, symmetric: bool) -> Result<()> {
    match fmt {
        MatFormat::Mtx => write_atomically(path, |w| Ok(mtx::write_sparse(m, symmetric, w)?)),
        MatFormat::Npz => write_atomically(path, |w| Ok(pymesh_fem::npz::write_csr(m, w)?)),
        MatFormat::Dmat | MatFormat::Txt => {
            let n = m.rows.saturating_mul(m.cols);
            if n > MAX_DENSE {
                bail!(
                    "a {}×{} matrix is too large to write densely; use .mtx or .npz",
                    m.rows,
                    m.cols
                );
            }
            write_dense(path, fmt, m.rows, m.cols, m.to_dense())
        }
    }
}

/// Writes a dense row-major matrix in `fmt` (atomically).
fn write_dense(
    path: &Path,
    fmt: MatFormat,
    rows: usize,
    cols: usize,
    data: Vec<f64>,
) -> Result<()> {
    match fmt {
        MatFormat::Mtx => write_atomically(path, |w| Ok(mtx::write_dense(rows, cols, &data, w)?)),
        MatFormat::Dmat => {
            let parts = pymesh_io::write_data(
                &Data::Matrix(Matrix { rows, cols, data }),
                Format::Dmat,
                &WriteOptions::default(),
            )
            .map_err(|e| anyhow!("cannot write dmat: {e}"))?;
            write_atomically(path, |w| Ok(w.write_all(&parts[0].bytes)?))
        }
        MatFormat::Txt => write_atomically(path, |w| {
            let mut s = String::new();
            for i in 0..rows {
                for j in 0..cols {
                    if j > 0 {
                        s.push(' ');
                    }
                    s.push_str(&format!("{:?}", data[i * cols + j]));
                }
                s.push('\n');
                if s.len() > 1 << 16 {
                    w.write_all(s.as_bytes())?;
                    s.clear();
                }
            }
            Ok(w.write_all(s.as_bytes())?)
        }),
        MatFormat::Npz => {
            bail!("a dense solution cannot be written as .npz; use .dmat, .txt or .mtx")
        }
    }
}

fn output_json(out: &MatrixOutput, fmt: MatFormat) -> Value {
    json!({"path": out.output.display().to_string(), "format": fmt.name()})
}

/// `pymesh assemble TYPE MESH -o M.mtx|.npz|.dmat`.
pub fn assemble(_g: &Global, a: AssembleArgs) -> Result<Status> {
    let start = Instant::now();
    let fmt = MatFormat::of(&a.out.output, a.out.format.as_deref())?;
    anyhow::ensure!(
        fmt != MatFormat::Txt,
        "assemble writes .mtx, .npz or .dmat, not text"
    );
    let loaded = read_data(&a.input, a.format.input_format.as_deref())?;
    let path = loaded.path.clone();
    let Data::Mesh(mesh) = loaded.data else {
        bail!("{path}: a {} file holds no mesh", loaded.format);
    };
    let read_time = start.elapsed().as_secs_f64();
    let (mesh, split) = split_elements(mesh)?;
    let el = Elements::from_mesh(&mesh).map_err(|e| fem_err(&path, e))?;
    let t = matrix_type(a.matrix);
    let material = Material {
        density: a.material.density,
        young: a.material.young,
        poisson: a.material.poisson,
    };
    let t0 = Instant::now();
    let m = pymesh_fem::assemble(&el, t, &material).map_err(|e| fem_err(&path, e))?;
    let assemble_time = t0.elapsed().as_secs_f64();
    let symmetric = t.is_symmetric() && !a.general;
    let t1 = Instant::now();
    write_sparse(&a.out.output, fmt, &m, symmetric)?;
    let write_time = t1.elapsed().as_secs_f64();
    if let Some(rp) = &a.out.report {
        let mut f = Map::new();
        f.insert("type".into(), json!(t.name()));
        f.insert("rows".into(), json!(m.rows));
        f.insert("cols".into(), json!(m.cols));
        f.insert("nnz".into(), json!(m.nnz()));
        f.insert("symmetric".into(), json!(t.is_symmetric()));
        f.insert(
            "storage".into(),
            json!(if fmt == MatFormat::Mtx && symmetric {
                "symmetric"
            } else {
                "general"
            }),
        );
        f.insert("num_vertices".into(), json!(el.num_vertices()));
        f.insert("num_elements".into(), json!(el.num_elements()));
        f.insert("element".into(), json!(element_name(el.kind)));
        f.insert("dim".into(), json!(el.dim));
        f.insert("split".into(), json!(split));
        f.insert(
            "material".into(),
            json!({"young": material.young, "poisson": material.poisson, "density": material.density}),
        );
        if a.out.timings {
            f.insert(
                "timings".into(),
                json!({"read": read_time, "assemble": assemble_time, "write": write_time,
                       "total": start.elapsed().as_secs_f64(),
                       "nnz_per_second": m.nnz() as f64 / assemble_time.max(1e-12)}),
            );
        }
        let report = envelope(
            "assemble",
            vec![read_entry(&loaded.info, &path)],
            Some(output_json(&a.out, fmt)),
            f,
        );
        write_report(rp, report, a.out.pretty)?;
    }
    Ok(Status::Success)
}

/// Reads A: a Matrix Market file (sparse, or dense array made sparse).
fn read_matrix(path: &Path) -> Result<SparseMatrix> {
    let shown = path.display().to_string();
    let fmt = MatFormat::of(path, None)?;
    anyhow::ensure!(
        fmt == MatFormat::Mtx,
        "{shown}: A must be a Matrix Market .mtx file"
    );
    let bytes = std::fs::read(path).map_err(|e| anyhow!("{shown}: cannot read: {e}"))?;
    match mtx::read(&bytes).map_err(|e| fem_err(&shown, e))? {
        MtxMatrix::Sparse(m) => Ok(m),
        MtxMatrix::Dense { rows, cols, data } => {
            let (mut ri, mut ci, mut v) = (Vec::new(), Vec::new(), Vec::new());
            for i in 0..rows {
                for j in 0..cols {
                    let x = data[i * cols + j];
                    if x != 0.0 {
                        ri.push(i as u32);
                        ci.push(j as u32);
                        v.push(x);
                    }
                }
            }
            SparseMatrix::from_triplets(rows, cols, &ri, &ci, &v).map_err(|e| fem_err(&shown, e))
        }
    }
}

/// Reads B as a dense row-major (rows, cols, values).
fn read_rhs(path: &Path) -> Result<(usize, usize, Vec<f64>)> {
    let shown = path.display().to_string();
    let bytes = std::fs::read(path).map_err(|e| anyhow!("{shown}: cannot read: {e}"))?;
    match MatFormat::of(path, None)? {
        MatFormat::Mtx => match mtx::read(&bytes).map_err(|e| fem_err(&shown, e))? {
            MtxMatrix::Dense { rows, cols, data } => Ok((rows, cols, data)),
            MtxMatrix::Sparse(m) => {
                anyhow::ensure!(
                    m.rows.saturating_mul(m.cols) <= MAX_DENSE,
                    "{shown}: a {}×{} right-hand side is too large",
                    m.rows,
                    m.cols
                );
                Ok((m.rows, m.cols, m.to_dense()))
            }
        },
        MatFormat::Dmat => {
            let l = read_data(path, Some("dmat"))?;
            match l.data {
                Data::Matrix(m) => Ok((m.rows, m.cols, m.data)),
                _ => bail!("{shown}: not a matrix"),
            }
        }
        MatFormat::Txt => {
            let text =
                std::str::from_utf8(&bytes).map_err(|_| anyhow!("{shown}: not UTF-8 text"))?;
            let mut rows = Vec::new();
            for (ln, line) in text.lines().enumerate() {
                let t = line.trim();
                if t.is_empty() || t.starts_with('#') {
                    continue;
                }
                let row: Vec<f64> = t
                    .split(|c: char| c.is_whitespace() || c == ',')
                    .filter(|s| !s.is_empty())
                    .map(|s| {
                        s.parse::<f64>().map_err(|_| {
                            anyhow!("{shown}:{}: expected a number, found '{s}'", ln + 1)
                        })
                    })
                    .collect::<Result<_>>()?;
                if let Some(first) = rows.first().map(|r: &(usize, Vec<f64>)| r.1.len()) {
                    anyhow::ensure!(
                        row.len() == first,
                        "{shown}:{}: {} values where the first row has {first}",
                        ln + 1,
                        row.len()
                    );
                }
                rows.push((ln + 1, row));
            }
            anyhow::ensure!(!rows.is_empty(), "{shown}: no numbers");
            let cols = rows[0].1.len();
            if rows.len() == 1 && cols > 1 {
                // A single line is a column vector.
                return Ok((cols, 1, rows.remove(0).1));
            }
            let n = rows.len();
            Ok((n, cols, rows.into_iter().flat_map(|r| r.1).collect()))
        }
        MatFormat::Npz => bail!("{shown}: B must be .mtx, .dmat or .txt"),
    }
}

/// `pymesh solve A B -o X`.
pub fn solve(_g: &Global, a: SolveArgs) -> Result<Status> {
    let start = Instant::now();
    let fmt = MatFormat::of(&a.out.output, a.out.format.as_deref())?;
    let am = read_matrix(&a.a)?;
    let (br, bc, mut bv) = read_rhs(&a.b)?;
    // A 1×n B for an n-row A is a row vector given as one line: make it a column.
    let (br, bc) = if br != am.rows && bc == am.rows && br == 1 {
        (bc, 1)
    } else {
        (br, bc)
    };
    anyhow::ensure!(
        br == am.rows,
        "{}: B has {br} rows but A ({}) has {} rows",
        a.b.display(),
        a.a.display(),
        am.rows
    );
    if bv.len() != br * bc {
        bv.truncate(br * bc);
    }
    let read_time = start.elapsed().as_secs_f64();
    let solver = match a.solver {
        FemSolver::Llt => Solver::Llt,
        FemSolver::Ldlt => Solver::Ldlt,
        FemSolver::Lu => Solver::Lu,
        FemSolver::Qr => Solver::Qr,
        FemSolver::Cg => Solver::Cg,
        FemSolver::Lscg => Solver::Lscg,
        FemSolver::Bicgstab => Solver::Bicgstab,
    };
    let pre = match a.preconditioner {
        FemPreconditioner::None => Preconditioner::None,
        FemPreconditioner::Jacobi => Preconditioner::Jacobi,
        FemPreconditioner::Ic0 => Preconditioner::Ic0,
    };
    let opts = SolverOptions {
        tolerance: a.tolerance,
        max_iterations: a.max_iterations,
        preconditioner: pre,
    };
    let t0 = Instant::now();
    let shown = a.a.display().to_string();
    let (x, info) =
        pymesh_fem::solve(&am, &bv, bc, solver, &opts).map_err(|e| fem_err(&shown, e))?;
    let solve_time = t0.elapsed().as_secs_f64();
    write_dense(&a.out.output, fmt, am.cols, bc, x)?;
    if let Some(rp) = &a.out.report {
        let mut f = Map::new();
        f.insert("solver".into(), json!(solver.name()));
        f.insert("rows".into(), json!(am.rows));
        f.insert("cols".into(), json!(am.cols));
        f.insert("nnz".into(), json!(am.nnz()));
        f.insert("nrhs".into(), json!(bc));
        f.insert("residual".into(), json!(info.residual));
        if matches!(solver, Solver::Qr | Solver::Lscg) || am.rows != am.cols {
            f.insert("normal_residual".into(), json!(info.normal_residual));
        }
        f.insert("iterations".into(), json!(info.iterations));
        if solver.is_iterative() {
            f.insert(
                "preconditioner".into(),
                json!(match pre {
                    Preconditioner::None => "none",
                    Preconditioner::Jacobi => "jacobi",
                    Preconditioner::Ic0 => "ic0",
                }),
            );
            f.insert("tolerance".into(), json!(a.tolerance));
        }
        if a.out.timings {
            f.insert(
                "timings".into(),
                json!({"read": read_time, "solve": solve_time, "total": start.elapsed().as_secs_f64()}),
            );
        }
        let inputs = vec![
            json!({"path": a.a.display().to_string(), "format": "mtx"}),
            json!({"path": a.b.display().to_string()}),
        ];
        let report = envelope("solve", inputs, Some(output_json(&a.out, fmt)), f);
        write_report(rp, report, a.out.pretty)?;
    }
    Ok(Status::Success)
}

/// Writes a mesh and warns about dropped attributes.
fn write_mesh(g: &Global, plan: &OutputPlan, mesh: &mut Mesh) -> Result<Vec<String>> {
    let dropped = plan.fit(mesh);
    if !dropped.is_empty() && !g.quiet {
        eprintln!(
            "pymesh: warning: {} cannot hold {}; dropped",
            plan.format.name().to_uppercase(),
            dropped.join(", ")
        );
    }
    plan.write(mesh)?;
    Ok(dropped)
}

/// `pymesh geodesic MESH --source V -o OUT`.
pub fn geodesic(g: &Global, a: GeodesicArgs) -> Result<Status> {
    let start = Instant::now();
    let loaded = read_data(&a.input, a.format.input_format.as_deref())?;
    let plan = OutputPlan::new(&a.out, Some(loaded.format))?;
    let path = loaded.path.clone();
    let Data::Mesh(input) = loaded.data else {
        bail!("{path}: a {} file holds no mesh", loaded.format);
    };
    let (work, _) = split_elements(input.clone())?;
    let el = Elements::from_mesh(&work).map_err(|e| fem_err(&path, e))?;
    let r =
        pymesh_fem::heat::geodesic(&el, a.source, a.time_factor).map_err(|e| fem_err(&path, e))?;
    let mut out = input;
    let max_d = r.distance.iter().copied().fold(0.0, f64::max);
    out.set_attribute("phi", Domain::Vertex, 1, r.distance)
        .map_err(|e| anyhow!("geodesic: {e}"))?;
    out.set_attribute("u", Domain::Vertex, 1, r.heat)
        .map_err(|e| anyhow!("geodesic: {e}"))?;
    let dropped = write_mesh(g, &plan, &mut out)?;
    if let Some(rp) = &a.out.report {
        let mut f = Map::new();
        f.insert("num_vertices".into(), json!(out.num_vertices()));
        f.insert("num_reached".into(), json!(r.num_reached));
        f.insert("source".into(), json!(a.source));
        f.insert("time_step".into(), json!(r.time_step));
        f.insert("max_distance".into(), json!(max_d));
        f.insert("residual".into(), json!(r.residual));
        f.insert("dropped".into(), json!(dropped));
        if a.out.timings {
            f.insert(
                "timings".into(),
                json!({"total": start.elapsed().as_secs_f64()}),
            );
        }
        let report = envelope(
            "geodesic",
            vec![read_entry(&loaded.info, &path)],
            Some(output_entry(&plan)),
            f,
        );
        write_report(rp, report, a.out.pretty)?;
    }
    Ok(Status::Success)
}

/// `pymesh smooth MESH --time-step DT --iterations N -o OUT`.
pub fn smooth(g: &Global, a: SmoothArgs) -> Result<Status> {
    let start = Instant::now();
    let loaded = read_data(&a.input, a.format.input_format.as_deref())?;
    let plan = OutputPlan::new(&a.out, Some(loaded.format))?;
    let path = loaded.path.clone();
    let Data::Mesh(mut mesh) = loaded.data else {
        bail!("{path}: a {} file holds no mesh", loaded.format);
    };
    anyhow::ensure!(
        mesh.num_voxels() == 0,
        "{path}: smooth flows surfaces; this mesh has voxels (take its boundary with tet-boundary)"
    );
    anyhow::ensure!(
        mesh.num_faces() > 0,
        "{path}: smooth needs a triangle (or quad) surface; the mesh has no faces"
    );
    let tri = split_elements(mesh.clone())?.0;
    let el = Elements::from_mesh(&tri).map_err(|e| fem_err(&path, e))?;
    let mut v = mesh.vertices.clone();
    let info = pymesh_fem::flow::mean_curvature_flow(
        &el,
        &mut v,
        a.time_step,
        a.iterations,
        a.use_graph_laplacian,
    )
    .map_err(|e| fem_err(&path, e))?;
    mesh.vertices = v;
    let dropped = write_mesh(g, &plan, &mut mesh)?;
    if let Some(rp) = &a.out.report {
        let mut f = Map::new();
        f.insert("num_vertices".into(), json!(mesh.num_vertices()));
        f.insert("num_faces".into(), json!(mesh.num_faces()));
        f.insert("iterations".into(), json!(info.iterations));
        f.insert("time_step".into(), json!(info.time_step));
        f.insert("num_halvings".into(), json!(info.num_halvings));
        f.insert("residual".into(), json!(info.residual));
        f.insert(
            "laplacian".into(),
            json!(if a.use_graph_laplacian {
                "graph"
            } else {
                "cotangent"
            }),
        );
        f.insert("dropped".into(), json!(dropped));
        if a.out.timings {
            f.insert(
                "timings".into(),
                json!({"total": start.elapsed().as_secs_f64()}),
            );
        }
        let report = envelope(
            "smooth",
            vec![read_entry(&loaded.info, &path)],
            Some(output_entry(&plan)),
            f,
        );
        write_report(rp, report, a.out.pretty)?;
    }
    Ok(Status::Success)
}
