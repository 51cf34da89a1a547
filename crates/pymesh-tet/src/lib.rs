//! Tetrahedral meshing for pymesh.
//!
//! - [`delaunay`]: the exact 3D Delaunay kernel (Bowyer–Watson, BRIO + Hilbert order,
//!   symbolic perturbation), with ghost tets closing the convex hull.
//! - [`quality`]: per-tet measures (dihedral angles, radius–edge ratio, volume).
//!
//! Every combinatorial decision is an exact predicate ([`pred`]); no tolerance is used.

pub mod delaunay;
pub mod pred;
pub mod quality;
pub mod sort;

#[cfg(test)]
mod tests;

pub use delaunay::{Delaunay, DelaunayError, INF};

/// The Delaunay tetrahedralization of a point set.
#[derive(Debug, Clone, PartialEq)]
pub struct Tetrahedralization {
    /// #T × 4 point indices, positively oriented (det(v1 − v0, v2 − v0, v3 − v0) > 0).
    pub tets: Vec<[u32; 4]>,
    /// #F × 3 convex-hull faces, oriented outward.
    pub hull: Vec<[u32; 3]>,
    /// Input points that repeat an earlier one (and are not used by any tet).
    pub duplicates: usize,
}

/// PyMesh's `tetrahedralize` of a plain point set (`tetgen` without a surface): the
/// Delaunay tetrahedralization of `points` (#P × 3), exact, deterministic.
///
/// Tets are sorted (each by its own vertex order as built, the list lexicographically)
/// so that the output does not depend on slot reuse.
///
/// # Errors
/// See [`Delaunay::new`].
pub fn delaunay_tetrahedralize(points: &[[f64; 3]]) -> Result<Tetrahedralization, DelaunayError> {
    let d = Delaunay::new(points)?;
    let duplicates = d
        .representative
        .iter()
        .enumerate()
        .filter(|&(i, &r)| r as usize != i)
        .count();
    let mut tets = d.finite_tets();
    // Canonical form: rotate each tet (an even permutation keeps the orientation) so its
    // smallest vertex comes first, then sort the list.
    for t in &mut tets {
        *t = canonical(*t);
    }
    tets.sort_unstable();
    let mut hull = d.hull_faces();
    for f in &mut hull {
        let m = (0..3).min_by_key(|&i| f[i]).unwrap_or(0);
        f.rotate_left(m);
    }
    hull.sort_unstable();
    Ok(Tetrahedralization {
        tets,
        hull,
        duplicates,
    })
}

/// The even permutation of `t` that puts its smallest vertex first.
fn canonical(t: [u32; 4]) -> [u32; 4] {
    let m = (0..4).min_by_key(|&i| t[i]).unwrap_or(0);
    // Even permutations moving position m to 0: (0 1)(2 3), (0 2)(1 3), (0 3)(1 2).
    match m {
        0 => t,
        1 => [t[1], t[0], t[3], t[2]],
        2 => [t[2], t[3], t[0], t[1]],
        _ => [t[3], t[2], t[1], t[0]],
    }
}
