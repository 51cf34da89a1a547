//! PyMesh's `SparseSolver`: direct solvers through faer (LLT, LDLT, LU, QR) and iterative
//! ones (CG, BiCGSTAB, LSCG) with Jacobi or IC(0) preconditioning.
//!
//! The iterative solvers are written here rather than through `faer::matrix_free`: faer
//! provides no preconditioner but the identity, and these loops fix the order of every
//! reduction (dot products summed left to right, matrix products row by row), so results
//! are identical for any thread count. Stopping rule as Eigen's: ‖r‖ ≤ tol·‖b‖ (LSCG:
//! ‖Aᵀr‖ ≤ tol·‖Aᵀb‖). CG follows Hestenes & Stiefel 1952, BiCGSTAB van der Vorst 1992,
//! LSCG is CGLS (CG on the normal equations, Björck 1996, as Eigen's
//! LeastSquaresConjugateGradient); IC(0) is the zero-fill incomplete Cholesky of
//! Meijerink & van der Vorst 1977 with Manteuffel's diagonal shift on breakdown.
//!
//! Right-hand sides and solutions are row-major `rows × nrhs` arrays.

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::cholesky::ldlt::factor::LdltRegularization;
use faer::linalg::solvers::{SolveCore, SolveLstsqCore};
use faer::sparse::linalg::cholesky::factorize_symbolic_cholesky;
use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
use faer::{Conj, Mat, Par, Side};

use crate::FemError;
use crate::sparse::SparseMatrix;

/// The solvers of PyMesh's SparseSolver (`SparseLU` = LU, `SparseQR` = QR, `BiCG` =
/// BiCGSTAB).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Solver {
    /// Sparse Cholesky LLᵀ (SPD only).
    Llt,
    /// Sparse LDLᵀ without pivoting (symmetric, nonsingular pivots).
    Ldlt,
    /// Sparse LU with partial pivoting.
    Lu,
    /// Sparse QR; least squares for a tall matrix.
    Qr,
    /// Conjugate gradient (SPD).
    Cg,
    /// Least-squares conjugate gradient (CGLS).
    Lscg,
    /// BiCGSTAB.
    Bicgstab,
}

impl Solver {
    /// Every solver.
    pub const ALL: [Solver; 7] = [
        Solver::Llt,
        Solver::Ldlt,
        Solver::Lu,
        Solver::Qr,
        Solver::Cg,
        Solver::Lscg,
        Solver::Bicgstab,
    ];

    /// The name (PyMesh's spelling).
    pub fn name(self) -> &'static str {
        match self {
            Solver::Llt => "LLT",
            Solver::Ldlt => "LDLT",
            Solver::Lu => "SparseLU",
            Solver::Qr => "SparseQR",
            Solver::Cg => "CG",
            Solver::Lscg => "LSCG",
            Solver::Bicgstab => "BiCGSTAB",
        }
    }

    /// Whether the solver is iterative.
    pub fn is_iterative(self) -> bool {
        matches!(self, Solver::Cg | Solver::Lscg | Solver::Bicgstab)
    }
}

/// Preconditioner of the iterative solvers.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Preconditioner {
    /// None.
    None,
    /// Diagonal (Jacobi); for LSCG the diagonal of AᵀA.
    #[default]
    Jacobi,
    /// Zero-fill incomplete Cholesky of the lower triangle (CG, BiCGSTAB).
    Ic0,
}

/// Options of [`solve`].
#[derive(Clone, Copy, Debug)]
pub struct SolverOptions {
    /// Relative residual at which the iterative solvers stop.
    pub tolerance: f64,
    /// Iteration limit (default: twice the number of columns, as PyMesh).
    pub max_iterations: Option<usize>,
    /// Preconditioner of the iterative solvers.
    pub preconditioner: Preconditioner,
}

impl Default for SolverOptions {
    fn default() -> Self {
        Self {
            tolerance: 1e-10,
            max_iterations: None,
            preconditioner: Preconditioner::Jacobi,
        }
    }
}

/// What a solve did.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SolveInfo {
    /// max over columns of ‖b − Ax‖ / ‖b‖ (computed after the solve; 0 for b = 0).
    pub residual: f64,
    /// max over columns of ‖Aᵀ(b − Ax)‖ / ‖Aᵀb‖ (what least squares minimises; computed
    /// for QR, LSCG and non-square matrices, else 0).
    pub normal_residual: f64,
    /// Iterations (max over columns; 0 for direct solvers).
    pub iterations: usize,
    /// Non-zeros of the factor (direct solvers that expose it; else 0).
    pub factor_nnz: usize,
}

/// Solves A X = B for the `nrhs` columns of the row-major `b` (A.rows × nrhs); returns X
/// (A.cols × nrhs, row-major) and what the solve did.
///
/// # Errors
/// [`FemError::InvalidMatrix`] for mismatched sizes or non-finite values;
/// [`FemError::NotPositiveDefinite`] when LLT, LDLT or CG is given a non-symmetric or
/// non-SPD matrix; [`FemError::Singular`] when LU/QR/LDLT meet a singular matrix;
/// [`FemError::NoConvergence`] when an iterative solver hits its iteration limit.
pub fn solve(
    a: &SparseMatrix,
    b: &[f64],
    nrhs: usize,
    solver: Solver,
    opts: &SolverOptions,
) -> Result<(Vec<f64>, SolveInfo), FemError> {
    if b.len() != a.rows * nrhs {
        return Err(FemError::InvalidMatrix(format!(
            "the right-hand side has {} values, not {} rows × {nrhs}",
            b.len(),
            a.rows
        )));
    }
    if a.data.iter().any(|v| !v.is_finite()) || b.iter().any(|v| !v.is_finite()) {
        return Err(FemError::InvalidMatrix(
            "the matrix or right-hand side holds NaN or infinite values".into(),
        ));
    }
    if !(opts.tolerance.is_finite() && opts.tolerance > 0.0) {
        return Err(FemError::InvalidParameter(
            "the tolerance must be positive".into(),
        ));
    }
    let square = a.rows == a.cols;
    if !square && !matches!(solver, Solver::Qr | Solver::Lscg) {
        return Err(FemError::InvalidMatrix(format!(
            "{} needs a square matrix, not {}×{} (use SparseQR or LSCG for least squares)",
            solver.name(),
            a.rows,
            a.cols
        )));
    }
    if solver == Solver::Qr && a.rows < a.cols {
        return Err(FemError::InvalidMatrix(format!(
            "SparseQR solves least squares for rows >= columns, not {}×{}",
            a.rows, a.cols
        )));
    }
    let mut info = SolveInfo {
        residual: 0.0,
        normal_residual: 0.0,
        iterations: 0,
        factor_nnz: 0,
    };
    let col = |m: &[f64], rows: usize, j: usize| -> Vec<f64> {
        (0..rows).map(|i| m[i * nrhs + j]).collect()
    };
    let mut x = vec![0.0; a.cols * nrhs];
    if solver.is_iterative() {
        let max_it = opts.max_iterations.unwrap_or(2 * a.cols.max(1));
        let at = (solver == Solver::Lscg).then(|| a.transpose());
        if solver == Solver::Cg && !a.is_symmetric() {
            return Err(FemError::NotPositiveDefinite(
                ": CG needs a symmetric matrix".into(),
            ));
        }
        if solver == Solver::Cg
            && let Some(i) = a.diagonal_values().iter().position(|&d| d <= 0.0)
        {
            return Err(FemError::NotPositiveDefinite(format!(
                ": diagonal entry {i} is not positive"
            )));
        }
        let pre = match (solver, opts.preconditioner) {
            (_, Preconditioner::None) => Pre::None,
            (Solver::Lscg, Preconditioner::Jacobi) => Pre::Jacobi(inv_diag(&normal_diagonal(a))),
            (Solver::Lscg, Preconditioner::Ic0) => {
                return Err(FemError::InvalidParameter(
                    "LSCG takes the Jacobi preconditioner or none".into(),
                ));
            }
            (_, Preconditioner::Jacobi) => Pre::Jacobi(inv_diag(&a.diagonal_values())),
            (_, Preconditioner::Ic0) => Pre::Ic0(ic0(a)?),
        };
        for j in 0..nrhs {
            let bj = col(b, a.rows, j);
            let (xj, it) = match solver {
                Solver::Cg => cg(a, &bj, &pre, opts.tolerance, max_it)?,
                Solver::Bicgstab => bicgstab(a, &bj, &pre, opts.tolerance, max_it)?,
                _ => cgls(a, at.as_ref().unwrap(), &bj, &pre, opts.tolerance, max_it)?,
            };
            info.iterations = info.iterations.max(it);
            for i in 0..a.cols {
                x[i * nrhs + j] = xj[i];
            }
        }
    } else {
        direct(a, b, nrhs, solver, &mut x, &mut info)?;
        if x.iter().any(|v| !v.is_finite()) {
            return Err(FemError::Singular(format!(
                ": {} produced non-finite values",
                solver.name()
            )));
        }
    }
    // Residuals of the result, for every solver; the normal-equation one for least squares.
    let least_squares = matches!(solver, Solver::Qr | Solver::Lscg) || !square;
    let at = if least_squares {
        a.transpose()
    } else {
        SparseMatrix::zeros(0, 0)
    };
    for j in 0..nrhs {
        let bj = col(b, a.rows, j);
        let xj = col(&x, a.cols, j);
        let ax = a.mul_vec(&xj);
        let r: Vec<f64> = bj.iter().zip(&ax).map(|(b, y)| b - y).collect();
        let nb = norm2(&bj);
        if nb > 0.0 {
            info.residual = info.residual.max(norm2(&r) / nb);
        }
        if least_squares {
            let atb = norm2(&at.mul_vec(&bj));
            if atb > 0.0 {
                info.normal_residual = info.normal_residual.max(norm2(&at.mul_vec(&r)) / atb);
            }
        }
    }
    Ok((x, info))
}

/// The CSC arrays of `a` as faer wants them (32-bit indices): A's own CSR arrays when A is
/// symmetric (CSR of A = CSC of Aᵀ = CSC of A), else those of Aᵀ.
struct Csc {
    rows: usize,
    cols: usize,
    col_ptr: Vec<u32>,
    row_idx: Vec<u32>,
    val: Vec<f64>,
}

impl Csc {
    fn new(a: &SparseMatrix, symmetric: bool) -> Result<Self, FemError> {
        if a.nnz() > u32::MAX as usize {
            return Err(FemError::InvalidMatrix(
                "more than 2^32 non-zeros: too large for the direct solvers".into(),
            ));
        }
        let t;
        let m = if symmetric {
            a
        } else {
            t = a.transpose();
            &t
        };
        Ok(Self {
            rows: a.rows,
            cols: a.cols,
            col_ptr: m.indptr.iter().map(|&p| p as u32).collect(),
            row_idx: m.indices.clone(),
            val: m.data.clone(),
        })
    }

    fn view(&self) -> SparseColMatRef<'_, u32, f64> {
        SparseColMatRef::new(
            SymbolicSparseColMatRef::new_checked(
                self.rows,
                self.cols,
                &self.col_ptr,
                None,
                &self.row_idx,
            ),
            &self.val,
        )
    }
}

fn direct(
    a: &SparseMatrix,
    b: &[f64],
    nrhs: usize,
    solver: Solver,
    x: &mut [f64],
    info: &mut SolveInfo,
) -> Result<(), FemError> {
    let generic = |e: &dyn std::fmt::Debug| FemError::Solver(format!("{}: {e:?}", solver.name()));
    let symmetric = a.is_symmetric();
    if matches!(solver, Solver::Llt | Solver::Ldlt) && !symmetric {
        return Err(FemError::NotPositiveDefinite(format!(
            ": {} needs a symmetric matrix and this one is not",
            solver.name()
        )));
    }
    let csc = Csc::new(a, symmetric)?;
    let m = csc.view();
    let mut rhs = Mat::<f64>::from_fn(a.rows, nrhs, |i, j| b[i * nrhs + j]);
    // faer's parallel supernodal kernels block their updates by the thread count, which
    // changes the rounding: factor sequentially so that X is the same for any `-j`.
    let par = Par::Seq;
    faer::set_global_parallelism(Par::Seq);
    match solver {
        Solver::Llt => {
            let llt = m.sp_cholesky(Side::Lower).map_err(|e| match e {
                faer::sparse::linalg::LltError::Numeric(_) => FemError::NotPositiveDefinite(
                    ": the Cholesky factorization met a non-positive pivot".into(),
                ),
                faer::sparse::linalg::LltError::Generic(g) => generic(&g),
            })?;
            llt.solve_in_place_with_conj(Conj::No, rhs.as_mut());
        }
        Solver::Ldlt => {
            let sym = factorize_symbolic_cholesky(
                m.symbolic(),
                Side::Lower,
                Default::default(),
                Default::default(),
            )
            .map_err(|e| generic(&e))?;
            info.factor_nnz = sym.len_val();
            let mut values = vec![0.0; sym.len_val()];
            let mut mem = MemBuffer::try_new(
                sym.factorize_numeric_ldlt_scratch::<f64>(par, Default::default())
                    .or(sym.solve_in_place_scratch::<f64>(nrhs, par)),
            )
            .map_err(|e| generic(&e))?;
            let stack = MemStack::new(&mut mem);
            let ldlt = sym
                .factorize_numeric_ldlt(
                    &mut values,
                    m,
                    Side::Lower,
                    LdltRegularization::default(),
                    par,
                    stack,
                    Default::default(),
                )
                .map_err(|_| FemError::Singular(": LDLT met a zero pivot".into()))?;
            ldlt.solve_in_place_with_conj(Conj::No, rhs.as_mut(), par, stack);
        }
        Solver::Lu => {
            let lu = m.sp_lu().map_err(|e| match e {
                faer::sparse::linalg::LuError::SymbolicSingular { index } => FemError::Singular(
                    format!(": no pivot in column {index} (structurally singular)"),
                ),
                faer::sparse::linalg::LuError::Generic(g) => generic(&g),
            })?;
            lu.solve_in_place_with_conj(Conj::No, rhs.as_mut());
        }
        Solver::Qr => {
            let qr = m.sp_qr().map_err(|e| generic(&e))?;
            qr.solve_lstsq_in_place_with_conj(Conj::No, rhs.as_mut());
        }
        _ => unreachable!("iterative solvers are handled by the caller"),
    }
    for i in 0..a.cols {
        for j in 0..nrhs {
            x[i * nrhs + j] = rhs[(i, j)];
        }
    }
    Ok(())
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn norm2(a: &[f64]) -> f64 {
    dot(a, a).sqrt()
}

fn inv_diag(d: &[f64]) -> Vec<f64> {
    d.iter()
        .map(|&v| if v != 0.0 { 1.0 / v } else { 1.0 })
        .collect()
}

/// diag(AᵀA): the squared norms of the columns.
fn normal_diagonal(a: &SparseMatrix) -> Vec<f64> {
    let mut d = vec![0.0; a.cols];
    for (&c, &v) in a.indices.iter().zip(&a.data) {
        d[c as usize] += v * v;
    }
    d
}

/// A preconditioner M⁻¹.
enum Pre {
    None,
    Jacobi(Vec<f64>),
    Ic0(SparseMatrix),
}

impl Pre {
    fn apply(&self, r: &[f64]) -> Vec<f64> {
        match self {
            Pre::None => r.to_vec(),
            Pre::Jacobi(d) => r.iter().zip(d).map(|(a, b)| a * b).collect(),
            Pre::Ic0(l) => {
                // L y = r (rows of L end with the diagonal), then Lᵀ z = y.
                let n = l.rows;
                let mut y = r.to_vec();
                for i in 0..n {
                    let (s, e) = (l.indptr[i], l.indptr[i + 1]);
                    let mut v = y[i];
                    for k in s..e - 1 {
                        v -= l.data[k] * y[l.indices[k] as usize];
                    }
                    y[i] = v / l.data[e - 1];
                }
                for i in (0..n).rev() {
                    let (s, e) = (l.indptr[i], l.indptr[i + 1]);
                    y[i] /= l.data[e - 1];
                    let yi = y[i];
                    for k in s..e - 1 {
                        y[l.indices[k] as usize] -= l.data[k] * yi;
                    }
                }
                y
            }
        }
    }
}

/// Zero-fill incomplete Cholesky of the lower triangle of `a`: L (CSR, each row ending
/// with its diagonal) with L Lᵀ ≈ A on A's pattern. On a non-positive pivot the diagonal is
/// shifted by α·diag(A), α = 10⁻³·2ᵗ, until the factorization succeeds.
fn ic0(a: &SparseMatrix) -> Result<SparseMatrix, FemError> {
    let n = a.rows;
    let mut indptr = Vec::with_capacity(n + 1);
    indptr.push(0);
    let mut indices = Vec::new();
    let mut base = Vec::new();
    for i in 0..n {
        let mut has_diag = false;
        for (j, v) in a.row(i) {
            if j < i {
                indices.push(j as u32);
                base.push(v);
            } else if j == i {
                has_diag = true;
                indices.push(j as u32);
                base.push(v);
            }
        }
        if !has_diag || base.last().is_none_or(|&d| d <= 0.0) {
            return Err(FemError::NotPositiveDefinite(format!(
                ": IC(0) needs a positive diagonal, row {i} has none"
            )));
        }
        indptr.push(indices.len());
    }
    let diag: Vec<f64> = (0..n).map(|i| base[indptr[i + 1] - 1]).collect();
    let mut alpha = 0.0;
    for _ in 0..30 {
        let mut val = base.clone();
        for i in 0..n {
            val[indptr[i + 1] - 1] = diag[i] * (1.0 + alpha);
        }
        if ic0_numeric(n, &indptr, &indices, &mut val) {
            return Ok(SparseMatrix {
                rows: n,
                cols: n,
                indptr,
                indices,
                data: val,
            });
        }
        alpha = if alpha == 0.0 { 1e-3 } else { alpha * 2.0 };
    }
    Err(FemError::NotPositiveDefinite(
        ": IC(0) broke down even with a diagonal shift".into(),
    ))
}

/// In-place IC(0) on the lower-triangular CSR pattern; false on a non-positive pivot.
fn ic0_numeric(n: usize, indptr: &[usize], indices: &[u32], val: &mut [f64]) -> bool {
    for i in 0..n {
        let (si, ei) = (indptr[i], indptr[i + 1]);
        for p in si..ei {
            let k = indices[p] as usize;
            let (sk, ek) = (indptr[k], indptr[k + 1]);
            // s = Σ_{j < k} L_ij L_kj over the common pattern (both rows sorted).
            let (mut a, mut b) = (si, sk);
            let mut s = 0.0;
            while a < p && b < ek - 1 {
                let (ja, jb) = (indices[a], indices[b]);
                if ja == jb {
                    s += val[a] * val[b];
                    a += 1;
                    b += 1;
                } else if ja < jb {
                    a += 1;
                } else {
                    b += 1;
                }
            }
            if k == i {
                let d = val[p] - s;
                if d <= 0.0 || !d.is_finite() {
                    return false;
                }
                val[p] = d.sqrt();
            } else {
                val[p] = (val[p] - s) / val[ek - 1];
            }
        }
    }
    true
}

/// b − A x.
fn true_residual(a: &SparseMatrix, b: &[f64], x: &[f64]) -> Vec<f64> {
    let ax = a.mul_vec(x);
    b.iter().zip(&ax).map(|(b, y)| b - y).collect()
}

fn no_conv(solver: &'static str, residual: f64, iterations: usize, tolerance: f64) -> FemError {
    FemError::NoConvergence {
        solver,
        residual,
        iterations,
        tolerance,
    }
}

/// Preconditioned conjugate gradient.
fn cg(
    a: &SparseMatrix,
    b: &[f64],
    m: &Pre,
    tol: f64,
    max_it: usize,
) -> Result<(Vec<f64>, usize), FemError> {
    let n = a.cols;
    let nb = norm2(b);
    let mut x = vec![0.0; n];
    if nb == 0.0 {
        return Ok((x, 0));
    }
    let mut r = b.to_vec();
    let mut z = m.apply(&r);
    let mut p = z.clone();
    let mut rz = dot(&r, &z);
    let mut ap = vec![0.0; n];
    for it in 0..max_it {
        if norm2(&r) <= tol * nb {
            // The recursive residual drifts from b − Ax: stop on the true one, else
            // restart from it.
            r = true_residual(a, b, &x);
            if norm2(&r) <= tol * nb {
                return Ok((x, it));
            }
            z = m.apply(&r);
            p.clone_from(&z);
            rz = dot(&r, &z);
        }
        a.mul_vec_into(&p, &mut ap);
        let pap = dot(&p, &ap);
        if pap <= 0.0 || !pap.is_finite() {
            return Err(FemError::NotPositiveDefinite(format!(
                ": CG found pᵀAp = {pap:e} ≤ 0 at iteration {it}"
            )));
        }
        let alpha = rz / pap;
        for i in 0..n {
            x[i] += alpha * p[i];
            r[i] -= alpha * ap[i];
        }
        z = m.apply(&r);
        let rz_new = dot(&r, &z);
        let beta = rz_new / rz;
        rz = rz_new;
        for i in 0..n {
            p[i] = z[i] + beta * p[i];
        }
    }
    let res = norm2(&r) / nb;
    if res <= tol {
        Ok((x, max_it))
    } else {
        Err(no_conv("CG", res, max_it, tol))
    }
}

/// Right-preconditioned BiCGSTAB (van der Vorst 1992).
fn bicgstab(
    a: &SparseMatrix,
    b: &[f64],
    m: &Pre,
    tol: f64,
    max_it: usize,
) -> Result<(Vec<f64>, usize), FemError> {
    let n = a.cols;
    let nb = norm2(b);
    let mut x = vec![0.0; n];
    if nb == 0.0 {
        return Ok((x, 0));
    }
    let mut r = b.to_vec();
    let mut r0 = r.clone();
    let (mut rho, mut alpha, mut omega) = (1.0, 1.0, 1.0);
    let mut v = vec![0.0; n];
    let mut p = vec![0.0; n];
    let mut s = vec![0.0; n];
    let mut t = vec![0.0; n];
    for it in 0..max_it {
        if norm2(&r) <= tol * nb {
            r = true_residual(a, b, &x);
            if norm2(&r) <= tol * nb {
                return Ok((x, it));
            }
            // Restart from the true residual.
            r0.clone_from(&r);
            (rho, alpha, omega) = (1.0, 1.0, 1.0);
            v.fill(0.0);
            p.fill(0.0);
        }
        let rho_new = dot(&r0, &r);
        if rho_new == 0.0 || omega == 0.0 {
            return Err(FemError::Singular(format!(
                ": BiCGSTAB broke down at iteration {it} (ρ = {rho_new:e}, ω = {omega:e})"
            )));
        }
        let beta = (rho_new / rho) * (alpha / omega);
        rho = rho_new;
        for i in 0..n {
            p[i] = r[i] + beta * (p[i] - omega * v[i]);
        }
        let y = m.apply(&p);
        a.mul_vec_into(&y, &mut v);
        let r0v = dot(&r0, &v);
        if r0v == 0.0 {
            return Err(FemError::Singular(format!(
                ": BiCGSTAB broke down at iteration {it} (r₀ᵀv = 0)"
            )));
        }
        alpha = rho / r0v;
        for i in 0..n {
            s[i] = r[i] - alpha * v[i];
        }
        if norm2(&s) <= tol * nb {
            let mut xs = x.clone();
            for i in 0..n {
                xs[i] += alpha * y[i];
            }
            if norm2(&true_residual(a, b, &xs)) <= tol * nb {
                return Ok((xs, it + 1));
            }
        }
        let zs = m.apply(&s);
        a.mul_vec_into(&zs, &mut t);
        let tt = dot(&t, &t);
        omega = if tt > 0.0 { dot(&t, &s) / tt } else { 0.0 };
        for i in 0..n {
            x[i] += alpha * y[i] + omega * zs[i];
            r[i] = s[i] - omega * t[i];
        }
    }
    let res = norm2(&r) / nb;
    if res <= tol {
        Ok((x, max_it))
    } else {
        Err(no_conv("BiCGSTAB", res, max_it, tol))
    }
}

/// CGLS: CG on AᵀA x = Aᵀb without forming AᵀA; `m` preconditions the normal equations.
fn cgls(
    a: &SparseMatrix,
    at: &SparseMatrix,
    b: &[f64],
    m: &Pre,
    tol: f64,
    max_it: usize,
) -> Result<(Vec<f64>, usize), FemError> {
    let n = a.cols;
    let mut x = vec![0.0; n];
    let mut r = b.to_vec();
    let mut s = at.mul_vec(&r);
    let ns0 = norm2(&s);
    if ns0 == 0.0 {
        return Ok((x, 0));
    }
    let mut z = m.apply(&s);
    let mut p = z.clone();
    let mut gamma = dot(&s, &z);
    let mut q = vec![0.0; a.rows];
    for it in 0..max_it {
        if norm2(&s) <= tol * ns0 {
            r = true_residual(a, b, &x);
            at.mul_vec_into(&r, &mut s);
            if norm2(&s) <= tol * ns0 {
                return Ok((x, it));
            }
            z = m.apply(&s);
            p.clone_from(&z);
            gamma = dot(&s, &z);
        }
        a.mul_vec_into(&p, &mut q);
        let qq = dot(&q, &q);
        if qq == 0.0 {
            break;
        }
        let alpha = gamma / qq;
        for i in 0..n {
            x[i] += alpha * p[i];
        }
        for i in 0..a.rows {
            r[i] -= alpha * q[i];
        }
        at.mul_vec_into(&r, &mut s);
        z = m.apply(&s);
        let g = dot(&s, &z);
        let beta = g / gamma;
        gamma = g;
        for i in 0..n {
            p[i] = z[i] + beta * p[i];
        }
    }
    let res = norm2(&s) / ns0;
    if res <= tol {
        Ok((x, max_it))
    } else {
        Err(no_conv("LSCG", res, max_it, tol))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The 1D Poisson matrix tridiag(−1, 2, −1) of size n.
    fn poisson1d(n: usize) -> SparseMatrix {
        let mut r = Vec::new();
        let mut c = Vec::new();
        let mut v = Vec::new();
        for i in 0..n {
            r.push(i as u32);
            c.push(i as u32);
            v.push(2.0);
            if i + 1 < n {
                r.extend([i as u32, i as u32 + 1]);
                c.extend([i as u32 + 1, i as u32]);
                v.extend([-1.0, -1.0]);
            }
        }
        SparseMatrix::from_triplets(n, n, &r, &c, &v).unwrap()
    }

    #[test]
    fn every_solver_solves_poisson() {
        // Exact solution x_i = i² − n·i... pick x, compute b = A x.
        let n = 100;
        let a = poisson1d(n);
        let xs: Vec<f64> = (0..n).map(|i| (i as f64 * 0.1).sin() + 1.0).collect();
        let b = a.mul_vec(&xs);
        for s in Solver::ALL {
            for pre in [
                Preconditioner::None,
                Preconditioner::Jacobi,
                Preconditioner::Ic0,
            ] {
                if s == Solver::Lscg && pre == Preconditioner::Ic0 {
                    continue;
                }
                let opts = SolverOptions {
                    tolerance: 1e-12,
                    max_iterations: Some(10 * n),
                    preconditioner: pre,
                };
                let (x, info) = solve(&a, &b, 1, s, &opts).unwrap();
                let err = x
                    .iter()
                    .zip(&xs)
                    .map(|(a, b)| (a - b).abs())
                    .fold(0.0, f64::max);
                assert!(
                    info.residual < 1e-10,
                    "{s:?} {pre:?}: residual {}",
                    info.residual
                );
                assert!(err < 1e-6, "{s:?} {pre:?}: error {err}");
                if s.is_iterative() {
                    assert!(info.iterations > 0);
                }
            }
        }
    }

    #[test]
    fn identity_solve_with_every_solver() {
        // PyMesh's test_sparse_solver: the identity with a ones right-hand side, 2 columns.
        let a = SparseMatrix::identity(100);
        let b = vec![1.0; 200];
        for s in Solver::ALL {
            let (x, info) = solve(&a, &b, 2, s, &SolverOptions::default()).unwrap();
            assert!(x.iter().all(|&v| (v - 1.0).abs() < 1e-14), "{s:?}");
            assert!(info.residual < 1e-14);
        }
    }

    #[test]
    fn llt_rejects_indefinite_and_nonsymmetric() {
        let indef = SparseMatrix::diagonal(&[1.0, -1.0, 2.0]);
        let b = vec![1.0; 3];
        for s in [Solver::Llt, Solver::Cg] {
            let e = solve(&indef, &b, 1, s, &SolverOptions::default()).unwrap_err();
            assert!(matches!(e, FemError::NotPositiveDefinite(_)), "{s:?}: {e}");
        }
        let ns =
            SparseMatrix::from_triplets(2, 2, &[0, 0, 1], &[0, 1, 1], &[2.0, 1.0, 2.0]).unwrap();
        let e = solve(&ns, &b[..2], 1, Solver::Llt, &SolverOptions::default()).unwrap_err();
        assert!(matches!(e, FemError::NotPositiveDefinite(_)));
        // A singular matrix (a zero row) with LU.
        let sing = SparseMatrix::diagonal(&[1.0, 0.0, 1.0]);
        assert!(solve(&sing, &b, 1, Solver::Lu, &SolverOptions::default()).is_err());
        assert!(solve(&sing, &b, 1, Solver::Llt, &SolverOptions::default()).is_err());
    }

    #[test]
    fn least_squares_of_a_tall_system() {
        // Fit y = c0 + c1 t through (0, 1), (1, 2), (2, 4): c = (5/6, 3/2).
        let a = SparseMatrix::from_triplets(
            3,
            2,
            &[0, 1, 1, 2, 2],
            &[0, 0, 1, 0, 1],
            &[1.0, 1.0, 1.0, 1.0, 2.0],
        )
        .unwrap();
        let b = [1.0, 2.0, 4.0];
        for s in [Solver::Qr, Solver::Lscg] {
            let opts = SolverOptions {
                tolerance: 1e-14,
                ..Default::default()
            };
            let (x, info) = solve(&a, &b, 1, s, &opts).unwrap();
            assert!(
                (x[0] - 5.0 / 6.0).abs() < 1e-12 && (x[1] - 1.5).abs() < 1e-12,
                "{s:?} {x:?}"
            );
            assert!(info.normal_residual < 1e-12);
        }
    }

    #[test]
    fn iteration_limit_is_an_error() {
        let a = poisson1d(200);
        let b = vec![1.0; 200];
        let opts = SolverOptions {
            tolerance: 1e-12,
            max_iterations: Some(3),
            preconditioner: Preconditioner::None,
        };
        let e = solve(&a, &b, 1, Solver::Cg, &opts).unwrap_err();
        assert!(
            matches!(e, FemError::NoConvergence { iterations: 3, .. }),
            "{e}"
        );
    }
}
