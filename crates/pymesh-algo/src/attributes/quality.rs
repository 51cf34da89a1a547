//! Element quality measures of PyMesh's `distortion.py`, in the registry beside
//! the predefined attributes: angles, radius ratios, and the distortion energies
//! of the affine map J from the regular element to each element.
//!
//! Energies (J from the regular element *of the same size*, so |det J| = 1 and both
//! measures are scale-invariant; PyMesh's script instead maps from the unit-edge
//! regular tet, which makes its symmetric Dirichlet depend on the element size):
//! - conformal AMIPS `tr(JᵀJ) / |det J|^(2/d)`: d when regular (2 or 3), ∞ when flat;
//! - symmetric Dirichlet `‖J‖²_F + ‖J⁻¹‖²_F`: 2d when regular, ∞ when flat.
//!
//! For triangles, with the equilateral reference, AMIPS has the closed form
//! `(a² + b² + c²) / (2√3·area)` and symmetric Dirichlet is exactly twice AMIPS.

use nalgebra::Matrix3;
use pymesh_core::Domain;
use pymesh_core::geometry::tet_volume;

use super::context::Context;
use super::face::one;
use super::facewise::{Kernel, Row};
use super::linalg::sub;
use super::par::rows;
use super::{Computed, computed, voxel};
use crate::AlgoError;

/// The extreme corner angle in radians (triangles and quads). NaN (counted) when a
/// corner has a zero-length edge, where the angle does not exist.
fn face_angle(r: &Row, out: &mut [f64], largest: bool) -> bool {
    if r.l.contains(&0.0) {
        out[0] = f64::NAN;
        return true;
    }
    let a = r.ang.iter().copied();
    out[0] = if largest {
        a.fold(f64::NEG_INFINITY, f64::max)
    } else {
        a.fold(f64::INFINITY, f64::min)
    };
    false
}

/// `face_min_angle`: #F × 1, see [`face_angle`].
pub(crate) static FACE_MIN_ANGLE: Kernel = Kernel {
    width: one,
    points: false,
    corners: true,
    eval: |r, out| face_angle(r, out, false),
};

/// `face_max_angle`: #F × 1, see [`face_angle`].
pub(crate) static FACE_MAX_ANGLE: Kernel = Kernel {
    width: one,
    points: false,
    corners: true,
    eval: |r, out| face_angle(r, out, true),
};

/// `face_radius_ratio`: #F × 1, `2r / R = 8A² / (s·abc)`: 1 when equilateral,
/// 0 when flat (r = 0 while R ≥ longest/2 > 0). NaN (counted) for a triangle
/// collapsed to a point. Triangles only.
pub(crate) static FACE_RADIUS_RATIO: Kernel = Kernel {
    width: one,
    points: false,
    corners: false,
    eval: |r, out| {
        let (l, a) = (r.l, r.area.abs());
        if l.iter().all(|&x| x == 0.0) {
            out[0] = f64::NAN;
            return true;
        }
        out[0] = if a == 0.0 {
            0.0
        } else {
            let s = 0.5 * (l[0] + l[1] + l[2]);
            8.0 * a * a / (s * l[0] * l[1] * l[2])
        };
        false
    },
};

/// Conformal AMIPS of a triangle times `factor` (see the module doc); ∞ (counted)
/// when the area is 0.
fn face_energy(r: &Row, out: &mut [f64], factor: f64) -> bool {
    let a = r.area.abs();
    if a == 0.0 {
        out[0] = f64::INFINITY;
        return true;
    }
    let sq: f64 = r.l.iter().map(|x| x * x).sum();
    out[0] = factor * sq / (2.0 * 3f64.sqrt() * a);
    false
}

/// `face_amips`: #F × 1, `(a² + b² + c²) / (2√3·area)`. Triangles only.
pub(crate) static FACE_AMIPS: Kernel = Kernel {
    width: one,
    points: false,
    corners: false,
    eval: |r, out| face_energy(r, out, 1.0),
};

/// `face_symmetric_dirichlet`: #F × 1, twice the AMIPS (equilateral reference).
/// Triangles only.
pub(crate) static FACE_SYMMETRIC_DIRICHLET: Kernel = Kernel {
    width: one,
    points: false,
    corners: false,
    eval: |r, out| face_energy(r, out, 2.0),
};

/// `voxel_min_dihedral_angle` / `voxel_max_dihedral_angle`: #C × 1, the extreme of
/// the six `voxel_dihedral_angle`s; NaN (counted) when one is undefined. Tets only.
pub(crate) fn voxel_dihedral_extreme(
    ctx: &Context,
    name: &str,
    largest: bool,
) -> Result<Computed, AlgoError> {
    ctx.need_tets(name)?;
    let da = ctx.values("voxel_dihedral_angle")?;
    Ok(computed(
        Domain::Voxel,
        1,
        rows(ctx.g.nc, 1, |c, out| {
            let a = &da[6 * c..6 * c + 6];
            if a.iter().any(|x| x.is_nan()) {
                out[0] = f64::NAN;
                return true;
            }
            let it = a.iter().copied();
            out[0] = if largest {
                it.fold(f64::NEG_INFINITY, f64::max)
            } else {
                it.fold(f64::INFINITY, f64::min)
            };
            false
        }),
    ))
}

/// `voxel_radius_ratio`: #C × 1, `3r / R` (PyMesh's script stores r/R; scaled here
/// so the regular tet gives 1): 0 when flat, NaN (counted) when collapsed to a
/// point. Tets only.
pub(crate) fn voxel_radius_ratio(ctx: &Context, name: &str) -> Result<Computed, AlgoError> {
    ctx.need_tets(name)?;
    let g = ctx.g;
    Ok(computed(
        Domain::Voxel,
        1,
        rows(g.nc, 1, |c, out| {
            let p = g.voxel_points(c);
            if voxel::edge_extremes(g, &p).1 == 0.0 {
                out[0] = f64::NAN;
                return true;
            }
            let r = voxel::inradius_of(&p[..4]);
            out[0] = if r == 0.0 {
                0.0
            } else {
                3.0 * r / voxel::circumradius_of(&p[..4])
            };
            false
        }),
    ))
}

/// Inverse of the edge matrix of the unit-edge regular tet (columns v1−v0, v2−v0,
/// v3−v0 of (0,0,0), (1,0,0), (½,√3/2,0), (½,√3/6,√6/3)).
fn regular_tet_inverse() -> Matrix3<f64> {
    let s3 = 3f64.sqrt();
    let r = Matrix3::new(
        1.0,
        0.5,
        0.5,
        0.0,
        0.5 * s3,
        s3 / 6.0,
        0.0,
        0.0,
        6f64.sqrt() / 3.0,
    );
    r.try_inverse().expect("the regular tet is not flat")
}

/// `voxel_amips` (`dirichlet = false`) or `voxel_symmetric_dirichlet`: #C × 1, see
/// the module doc; ∞ (counted) for a flat tet. Inverted tets are measured through
/// |det J|, as PyMesh. Tets only.
pub(crate) fn voxel_energy(
    ctx: &Context,
    name: &str,
    dirichlet: bool,
) -> Result<Computed, AlgoError> {
    ctx.need_tets(name)?;
    let g = ctx.g;
    let rinv = regular_tet_inverse();
    Ok(computed(
        Domain::Voxel,
        1,
        rows(g.nc, 1, |c, out| {
            let p = g.voxel_points(c);
            if tet_volume(p[0], p[1], p[2], p[3]) == 0.0 {
                out[0] = f64::INFINITY;
                return true;
            }
            let (u, w, t) = (sub(p[1], p[0]), sub(p[2], p[0]), sub(p[3], p[0]));
            let e = Matrix3::new(u[0], w[0], t[0], u[1], w[1], t[1], u[2], w[2], t[2]);
            // J0 maps the unit regular tet to the element; the same-volume reference
            // is that tet scaled by s = |det J0|^(1/3), so J = J0 / s.
            let j0 = e * rinv;
            let det = j0.determinant().abs();
            let s2 = det.cbrt().powi(2);
            let value = if dirichlet {
                match j0.try_inverse() {
                    Some(inv) => j0.norm_squared() / s2 + s2 * inv.norm_squared(),
                    None => f64::INFINITY,
                }
            } else {
                j0.norm_squared() / s2
            };
            out[0] = value;
            if value.is_finite() {
                false
            } else {
                out[0] = f64::INFINITY;
                true
            }
        }),
    ))
}
