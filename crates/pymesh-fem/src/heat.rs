//! Geodesic distance by the heat method (Crane, Weischedel & Wardetzky 2013, "Geodesics in
//! Heat"), as PyMesh's geodesic.py: on triangles (surfaces or 2D) or tets.
//!
//! 1. heat: (M + t L) u = δ_source, M the lumped mass, L the (positive) cotangent
//!    Laplacian, t = h² for the mean edge length h (times `time_factor`);
//! 2. X = −∇u / |∇u| per element;
//! 3. Poisson: L φ = ∇·X (b_i = Σ_e |e| ∇φ_i·X_e) with φ(source) = 0.
//!
//! Only the vertices connected to the source through elements are reached; the others get
//! −1. Both linear systems are SPD and solved by sparse Cholesky.

use crate::FemError;
use crate::assemble::{laplacian, lumped_mass};
use crate::elements::{Elements, dot, norm, sub};
use crate::solve::{Solver, SolverOptions, solve};

/// The result of [`geodesic`].
#[derive(Clone, Debug)]
pub struct Geodesic {
    /// φ per vertex: the distance to the source (−1 where unreachable).
    pub distance: Vec<f64>,
    /// u per vertex: the heat after time t (0 where unreachable).
    pub heat: Vec<f64>,
    /// The time step t used.
    pub time_step: f64,
    /// Vertices reached (in the source's component).
    pub num_reached: usize,
    /// Worst relative residual of the two solves.
    pub residual: f64,
}

/// Vertices connected to `source` through elements (sorted).
fn component(el: &Elements, source: usize) -> Vec<usize> {
    let n = el.num_vertices();
    let k = el.per();
    // Union-find over the element nodes.
    let mut parent: Vec<u32> = (0..n as u32).collect();
    fn find(p: &mut [u32], mut x: u32) -> u32 {
        while p[x as usize] != x {
            p[x as usize] = p[p[x as usize] as usize];
            x = p[x as usize];
        }
        x
    }
    for e in el.nodes.chunks_exact(k) {
        for &v in &e[1..] {
            let (a, b) = (find(&mut parent, e[0]), find(&mut parent, v));
            if a != b {
                parent[a.max(b) as usize] = a.min(b);
            }
        }
    }
    let root = find(&mut parent, source as u32);
    let touched = {
        let mut t = vec![false; n];
        for &v in el.nodes {
            t[v as usize] = true;
        }
        t
    };
    (0..n)
        .filter(|&i| touched[i] && find(&mut parent, i as u32) == root)
        .collect()
}

/// Geodesic distances from vertex `source` by the heat method.
///
/// # Errors
/// [`FemError::InvalidParameter`] for a source out of range, unused by any element, or a
/// non-positive time factor; [`FemError::DegenerateElement`] for a zero-measure element;
/// solver errors.
pub fn geodesic(el: &Elements, source: usize, time_factor: f64) -> Result<Geodesic, FemError> {
    let n = el.num_vertices();
    if source >= n {
        return Err(FemError::InvalidParameter(format!(
            "source vertex {source} is out of range ({n} vertices)"
        )));
    }
    if !(time_factor.is_finite() && time_factor > 0.0) {
        return Err(FemError::InvalidParameter(
            "the time factor must be positive".into(),
        ));
    }
    let comp = component(el, source);
    if comp.is_empty() {
        return Err(FemError::InvalidParameter(format!(
            "source vertex {source} belongs to no element"
        )));
    }
    let k = el.per();
    // Mean edge length over every element edge.
    let (mut sum, mut count) = (0.0, 0usize);
    for e in 0..el.num_elements() {
        let nodes = el.element(e);
        for i in 0..k {
            for j in i + 1..k {
                sum += norm(sub(el.point(nodes[i]), el.point(nodes[j])));
                count += 1;
            }
        }
    }
    let h = sum / count as f64;
    let t = time_factor * h * h;
    let l_full = laplacian(el, 1.0)?;
    let m_full = lumped_mass(el, 1.0)?;
    let l = l_full.principal_submatrix(&comp);
    let m = m_full.principal_submatrix(&comp);
    let mut local = vec![u32::MAX; n];
    for (c, &v) in comp.iter().enumerate() {
        local[v] = c as u32;
    }
    let src = local[source] as usize;
    // 1. Heat.
    let a = m.add_scaled(1.0, &l, t)?;
    let mut delta = vec![0.0; comp.len()];
    delta[src] = 1.0;
    let opts = SolverOptions::default();
    let (u, i1) = solve(&a, &delta, 1, Solver::Llt, &opts)?;
    // 2–3. Normalised gradient and its divergence.
    let mut b = vec![0.0; comp.len()];
    for e in 0..el.num_elements() {
        let nodes = el.element(e);
        if local[nodes[0] as usize] == u32::MAX {
            continue;
        }
        let (g, vol) = el.gradients(e)?;
        let mut grad = [0.0; 3];
        for (j, &v) in nodes.iter().enumerate() {
            let uj = u[local[v as usize] as usize];
            for x in 0..3 {
                grad[x] += uj * g[j][x];
            }
        }
        let gn = norm(grad);
        if gn == 0.0 {
            continue;
        }
        let xv = [-grad[0] / gn, -grad[1] / gn, -grad[2] / gn];
        for (j, &v) in nodes.iter().enumerate() {
            b[local[v as usize] as usize] += vol * dot(g[j], xv);
        }
    }
    // Poisson with φ(source) = 0: drop the source's row and column.
    let keep: Vec<usize> = (0..comp.len()).filter(|&i| i != src).collect();
    let mut phi_c = vec![0.0; comp.len()];
    let mut residual = i1.residual;
    if !keep.is_empty() {
        let lr = l.principal_submatrix(&keep);
        let br: Vec<f64> = keep.iter().map(|&i| b[i]).collect();
        let (p, i2) = solve(&lr, &br, 1, Solver::Llt, &opts)?;
        residual = residual.max(i2.residual);
        for (c, &i) in keep.iter().enumerate() {
            phi_c[i] = p[c];
        }
    }
    let mut distance = vec![-1.0; n];
    let mut heat = vec![0.0; n];
    for (c, &v) in comp.iter().enumerate() {
        distance[v] = phi_c[c];
        heat[v] = u[c];
    }
    Ok(Geodesic {
        distance,
        heat,
        time_step: t,
        num_reached: comp.len(),
        residual,
    })
}
