//! Implicit mean-curvature flow as PyMesh's mean_curvature_flow.py, in the conformalized
//! form of Kazhdan, Solomon & Ben-Chen 2012 ("Can mean-curvature flow be modified to be
//! non-singular?"): the cotangent Laplacian L is assembled once on the input and only the
//! (lumped) mass M is updated, each step solving (M_t + δ L) v' = M_t v. With
//! `use_graph_laplacian` the graph Laplacian G (−1 diagonal, 1/deg off) replaces −L and
//! the step solves (M_t − δ G) v' = M_t v by LU. After every step the vertices are
//! normalised into the unit ball (centroid at the origin, farthest vertex at distance 1),
//! as the script does; a failed solve halves the time step and retries.

use crate::FemError;
use crate::assemble::{graph_laplacian, laplacian, lumped_mass};
use crate::elements::Elements;
use crate::solve::{Solver, SolverOptions, solve};

/// What [`mean_curvature_flow`] did.
#[derive(Clone, Debug, PartialEq)]
pub struct FlowInfo {
    /// Steps done.
    pub iterations: usize,
    /// Time step of the last step (smaller than asked when steps were halved).
    pub time_step: f64,
    /// Times a step was retried with half the time step.
    pub num_halvings: usize,
    /// Worst relative residual of the solves.
    pub residual: f64,
}

/// Runs `iterations` steps of implicit flow with time step `dt` on the elements' vertices
/// (`vertices` is updated in place; `el` gives the connectivity and the initial geometry).
///
/// # Errors
/// [`FemError::InvalidParameter`] for a non-positive time step; assembly errors on the
/// input; the solver's error when a step fails even after 20 halvings.
pub fn mean_curvature_flow(
    el: &Elements,
    vertices: &mut [f64],
    dt: f64,
    iterations: usize,
    use_graph_laplacian: bool,
) -> Result<FlowInfo, FemError> {
    if !(dt.is_finite() && dt > 0.0) {
        return Err(FemError::InvalidParameter(
            "the time step must be positive".into(),
        ));
    }
    let d = el.dim;
    let n = el.num_vertices();
    let (op, sign, solver) = if use_graph_laplacian {
        (graph_laplacian(el), -1.0, Solver::Lu)
    } else {
        (laplacian(el, 1.0)?, 1.0, Solver::Llt)
    };
    let mut info = FlowInfo {
        iterations: 0,
        time_step: dt,
        num_halvings: 0,
        residual: 0.0,
    };
    let mut step = dt;
    let opts = SolverOptions::default();
    // Vertices no element uses have no mass: they are left where they are.
    let mut used = vec![false; n];
    for &i in el.nodes {
        used[i as usize] = true;
    }
    let keep: Vec<usize> = (0..n).filter(|&i| used[i]).collect();
    let op = op.principal_submatrix(&keep);
    for _ in 0..iterations {
        let current = Elements { vertices, ..*el };
        let m = lumped_mass(&current, 1.0)?.principal_submatrix(&keep);
        let rhs: Vec<f64> = {
            let md = m.diagonal_values();
            (0..keep.len() * d)
                .map(|k| md[k / d] * vertices[keep[k / d] * d + k % d])
                .collect()
        };
        let mut tries = 0;
        let x = loop {
            let a = m.add_scaled(1.0, &op, sign * step)?;
            match solve(&a, &rhs, d, solver, &opts) {
                Ok((x, s)) if x.iter().all(|v| v.is_finite()) => {
                    info.residual = info.residual.max(s.residual);
                    break x;
                }
                Ok(_) | Err(_) if tries < 20 => {
                    tries += 1;
                    info.num_halvings += 1;
                    step *= 0.5;
                }
                Ok(_) => return Err(FemError::Singular(": the flow step diverged".into())),
                Err(e) => return Err(e),
            }
        };
        for (c, &i) in keep.iter().enumerate() {
            vertices[i * d..(i + 1) * d].copy_from_slice(&x[c * d..(c + 1) * d]);
        }
        normalize(vertices, d, el);
        info.iterations += 1;
        info.time_step = step;
    }
    Ok(info)
}

/// Centroid of the used vertices to the origin, farthest used vertex to distance 1.
fn normalize(v: &mut [f64], d: usize, el: &Elements) {
    let n = v.len() / d;
    let mut used = vec![false; n];
    for &i in el.nodes {
        used[i as usize] = true;
    }
    let count = used.iter().filter(|&&u| u).count().max(1) as f64;
    let mut c = [0.0; 3];
    for i in (0..n).filter(|&i| used[i]) {
        for a in 0..d {
            c[a] += v[i * d + a];
        }
    }
    for x in c.iter_mut() {
        *x /= count;
    }
    let mut r: f64 = 0.0;
    for i in (0..n).filter(|&i| used[i]) {
        let s: f64 = (0..d).map(|a| (v[i * d + a] - c[a]).powi(2)).sum();
        r = r.max(s.sqrt());
    }
    let scale = if r > 0.0 { 1.0 / r } else { 1.0 };
    for i in 0..n {
        for a in 0..d {
            v[i * d + a] = (v[i * d + a] - c[a]) * scale;
        }
    }
}
