//! PyMesh's `scale_mesh.py` and `rigid_transform.py`: coordinates change, the
//! connectivity and attributes do not (vector attributes such as normals are
//! not rotated; recompute them).

use pymesh_core::Mesh;

use crate::{AlgoError, invalid};

/// Scales the coordinates about the origin, per axis (#dim factors; PyMesh's
/// `scale_mesh.py`). A negative factor mirrors, which also turns faces inside out:
/// with an odd number of negative factors the faces (and voxels) are re-oriented
/// so normals still point the same way relative to the shape.
///
/// # Errors
/// [`AlgoError::InvalidParameter`] for a zero or non-finite factor, or the wrong
/// number of factors.
pub fn scale_mesh(mesh: &Mesh, factors: &[f64]) -> Result<Mesh, AlgoError> {
    let d = mesh.dim;
    if factors.len() != d {
        return Err(invalid(
            "scale",
            format!("{} factors for a {d}D mesh", factors.len()),
        ));
    }
    if let Some(s) = factors.iter().find(|s| !s.is_finite() || **s == 0.0) {
        return Err(invalid(
            "scale",
            format!("factor {s} must be finite and non-zero"),
        ));
    }
    let mut out = mesh.clone();
    for p in out.vertices.chunks_exact_mut(d) {
        for (x, s) in p.iter_mut().zip(factors) {
            *x *= s;
        }
    }
    if factors.iter().filter(|s| **s < 0.0).count() % 2 == 1 {
        reorient(&mut out);
    }
    Ok(out)
}

/// Reverses every face and voxel (after a mirror).
fn reorient(mesh: &mut Mesh) {
    let k = mesh.vertex_per_face;
    if k > 0 {
        for f in mesh.faces.chunks_exact_mut(k) {
            f.reverse();
        }
    }
    match mesh.vertex_per_voxel {
        4 => {
            for t in mesh.voxels.chunks_exact_mut(4) {
                t.swap(2, 3);
            }
        }
        8 => {
            // Swap bottom and top quads: keeps PyMesh's corner order, flips the sign.
            for h in mesh.voxels.chunks_exact_mut(8) {
                let (bottom, top) = h.split_at_mut(4);
                bottom.swap_with_slice(top);
            }
        }
        _ => {}
    }
}

/// PyMesh's `rigid_transform.py`: rotates by `angle_degrees` about `axis` through
/// the bounding-box centre (Rodrigues' formula; 2D meshes rotate in their plane
/// and `axis` must be ±z or the angle 0), then translates by `offset` (#dim).
///
/// # Errors
/// [`AlgoError::InvalidParameter`] for a zero or non-finite axis, a non-finite
/// angle or offset, or an offset of the wrong length.
pub fn rigid_transform(
    mesh: &Mesh,
    axis: [f64; 3],
    angle_degrees: f64,
    offset: &[f64],
) -> Result<Mesh, AlgoError> {
    let d = mesh.dim;
    if offset.len() != d || offset.iter().any(|x| !x.is_finite()) {
        return Err(invalid(
            "offset",
            format!("give {d} finite numbers, got {offset:?}"),
        ));
    }
    if !angle_degrees.is_finite() {
        return Err(invalid(
            "rotation_angle",
            format!("{angle_degrees} is not finite"),
        ));
    }
    let len = axis.iter().map(|x| x * x).sum::<f64>().sqrt();
    if !(len > 0.0 && len.is_finite()) {
        return Err(invalid(
            "rotation_axis",
            format!("{axis:?} has no direction"),
        ));
    }
    let u = axis.map(|x| x / len);
    if d == 2 && angle_degrees != 0.0 && (u[0] != 0.0 || u[1] != 0.0) {
        return Err(invalid(
            "rotation_axis",
            "a 2D mesh rotates about z only (give 0,0,1)",
        ));
    }
    let (s, c) = angle_degrees.to_radians().sin_cos();
    // Rodrigues: R = c I + s [u]x + (1 − c) u uᵀ.
    let r = [
        [
            c + u[0] * u[0] * (1.0 - c),
            u[0] * u[1] * (1.0 - c) - u[2] * s,
            u[0] * u[2] * (1.0 - c) + u[1] * s,
        ],
        [
            u[1] * u[0] * (1.0 - c) + u[2] * s,
            c + u[1] * u[1] * (1.0 - c),
            u[1] * u[2] * (1.0 - c) - u[0] * s,
        ],
        [
            u[2] * u[0] * (1.0 - c) - u[1] * s,
            u[2] * u[1] * (1.0 - c) + u[0] * s,
            c + u[2] * u[2] * (1.0 - c),
        ],
    ];
    let mut out = mesh.clone();
    let n = mesh.num_vertices();
    let mut centre = [0.0; 3];
    if n > 0 {
        for (a, c) in centre.iter_mut().enumerate().take(d) {
            let (lo, hi) = mesh
                .vertices
                .iter()
                .skip(a)
                .step_by(d)
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &x| {
                    (lo.min(x), hi.max(x))
                });
            *c = 0.5 * (lo + hi);
        }
    }
    let rotate = angle_degrees != 0.0;
    for p in out.vertices.chunks_exact_mut(d) {
        if rotate {
            let mut q = [0.0; 3];
            q[..d].copy_from_slice(p);
            let v = [q[0] - centre[0], q[1] - centre[1], q[2] - centre[2]];
            for a in 0..d {
                p[a] = centre[a] + r[a][0] * v[0] + r[a][1] * v[1] + r[a][2] * v[2];
            }
        }
        for (x, o) in p.iter_mut().zip(offset) {
            *x += o;
        }
    }
    Ok(out)
}
