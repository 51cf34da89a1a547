//! `pymesh-fem`: PyMesh's finite-element `Assembler` and `SparseSolver`.
//!
//! - [`elements`]: the linear (P1) triangles or tets of a mesh and their geometry;
//! - [`material`]: the isotropic material (plane stress in 2D);
//! - [`assemble`]: every matrix of PyMesh's Assembler (stiffness, mass, lumped_mass,
//!   laplacian, displacement_strain, elasticity_tensor, engineer_strain_stress,
//!   rigid_motion, gradient, graph_laplacian) plus libigl's cotmatrix and Voronoi mass;
//! - [`sparse`]: the CSR matrix every function exchanges;
//! - [`mtx`], [`npz`]: Matrix Market and scipy's `save_npz` layout;
//! - [`solve`]: LLT, LDLT, LU, QR (faer) and CG, BiCGSTAB, LSCG with Jacobi or IC(0)
//!   preconditioning;
//! - [`heat`]: geodesics in heat (Crane et al. 2013); [`flow`]: implicit mean-curvature
//!   flow (Kazhdan et al. 2012).
//!
//! Functions never print; errors are [`FemError`].

pub mod assemble;
pub mod elements;
pub mod flow;
pub mod heat;
pub mod material;
pub mod mtx;
pub mod npz;
pub mod solve;
pub mod sparse;

pub use assemble::{MatrixType, assemble};
pub use elements::{ElementKind, Elements};
pub use material::Material;
pub use solve::{Preconditioner, SolveInfo, Solver, SolverOptions, solve};
pub use sparse::SparseMatrix;

/// What can go wrong in assembly, matrix I/O and solves.
#[derive(Debug, thiserror::Error)]
pub enum FemError {
    /// The mesh cannot be assembled over (invalid indices).
    #[error("invalid mesh: {0}")]
    InvalidMesh(String),
    /// The elements or matrix type are not supported.
    #[error("{0}")]
    Unsupported(String),
    /// An element of zero area or volume where gradients are needed.
    #[error("element {0} has zero area or volume: its gradients are unbounded")]
    DegenerateElement(usize),
    /// A bad parameter value.
    #[error("{0}")]
    InvalidParameter(String),
    /// Inconsistent matrix arrays or shapes.
    #[error("{0}")]
    InvalidMatrix(String),
    /// A malformed Matrix Market file, at 1-based `line`.
    #[error("{line}: {msg}")]
    Parse {
        /// 1-based line.
        line: usize,
        /// What is wrong.
        msg: String,
    },
    /// The matrix is not symmetric positive definite (LLT, LDLT, CG).
    #[error("the matrix is not symmetric positive definite{0}")]
    NotPositiveDefinite(String),
    /// The matrix is singular (LU, QR, LDLT).
    #[error("the matrix is singular{0}")]
    Singular(String),
    /// An iterative solver stopped before reaching the tolerance.
    #[error(
        "{solver} did not converge: relative residual {residual:e} after {iterations} iterations (tolerance {tolerance:e})"
    )]
    NoConvergence {
        /// The solver.
        solver: &'static str,
        /// ‖b − Ax‖ / ‖b‖ at the end.
        residual: f64,
        /// Iterations done.
        iterations: usize,
        /// The requested tolerance.
        tolerance: f64,
    },
    /// The factorization failed for another reason (memory, sizes).
    #[error("{0}")]
    Solver(String),
    /// An I/O error while writing.
    #[error("{0}")]
    Io(#[from] std::io::Error),
}
