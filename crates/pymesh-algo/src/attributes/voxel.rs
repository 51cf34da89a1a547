//! Per-voxel attributes. Tet quantities follow the standard definitions; hexes
//! (PyMesh's corner order, see `pymesh_core::geometry::HEX_FACES`) get the volume,
//! centroid and edge ratio, and a clear error for the tet-only ones.

use pymesh_core::Domain;
use pymesh_core::geometry::{HEX_FACES, TET_FACES, tet_volume};
use rayon::prelude::*;

use super::context::{Context, Geo};
use super::linalg::{V3, add, angle, cross, dot, norm, norm2, scale, sub};
use super::par::rows;
use super::vertex::HEX_EDGES;
use super::{Computed, computed};
use crate::AlgoError;

/// Edges of a tet in the order of `voxel_dihedral_angle`.
pub(crate) const TET_DIHEDRAL_EDGES: [(usize, usize); 6] =
    [(0, 1), (1, 2), (0, 2), (0, 3), (2, 3), (1, 3)];

/// `voxel_index`: #C × 1 (also defined, and empty, without voxels).
pub(crate) fn index(ctx: &Context) -> Computed {
    let values = (0..ctx.g.nc).map(|i| i as f64).collect();
    computed(Domain::Voxel, 1, (values, 0))
}

/// Volume of one voxel: tets signed `det(v1−v0, v2−v0, v3−v0)/6`; hexes the sum of
/// the 24 *unsigned* tets (centroid, face centre, face edge) of PyMesh.
pub(crate) fn volume_of(g: Geo, c: usize) -> f64 {
    let p = g.voxel_points(c);
    if g.kv == 4 {
        return tet_volume(p[0], p[1], p[2], p[3]);
    }
    let center = super::linalg::centroid(&p);
    let mut vol = 0.0;
    for face in HEX_FACES {
        let fc = super::linalg::centroid(&face.map(|l| p[l]));
        for i in 0..4 {
            vol += tet_volume(center, fc, p[face[i]], p[face[(i + 1) % 4]]).abs();
        }
    }
    vol
}

/// `voxel_volume`: #C × 1, see [`volume_of`]. Needs voxels.
pub(crate) fn volume(ctx: &Context, name: &str) -> Result<Computed, AlgoError> {
    ctx.need_voxels(name)?;
    let g = ctx.g;
    Ok(computed(
        Domain::Voxel,
        1,
        rows(g.nc, 1, |c, out| {
            out[0] = volume_of(g, c);
            false
        }),
    ))
}

/// `voxel_centroid`: #C × 3, the vertex average. Needs voxels.
pub(crate) fn centroid(ctx: &Context, name: &str) -> Result<Computed, AlgoError> {
    ctx.need_voxels(name)?;
    let g = ctx.g;
    Ok(computed(
        Domain::Voxel,
        3,
        rows(g.nc, 3, |c, out| {
            let p = g.voxel_points(c);
            out.copy_from_slice(&super::linalg::centroid(&p[..g.kv]));
            false
        }),
    ))
}

/// Circumcentre of a tet: `a + (|u|²(w×t) + |w|²(t×u) + |t|²(u×w)) / (2 u·(w×t))`
/// with u, w, t the edges from a; `None` when the tet is flat.
pub(crate) fn circumcenter4(p: &[V3]) -> Option<V3> {
    let (u, w, t) = (sub(p[1], p[0]), sub(p[2], p[0]), sub(p[3], p[0]));
    let det = dot(u, cross(w, t));
    if det == 0.0 {
        return None;
    }
    let num = add(
        add(scale(cross(w, t), norm2(u)), scale(cross(t, u), norm2(w))),
        scale(cross(u, w), norm2(t)),
    );
    Some(add(p[0], scale(num, 0.5 / det)))
}

/// `voxel_circumcenter`: #C × 3; NaN (counted) for a flat tet. Tets only.
pub(crate) fn circumcenter(ctx: &Context, name: &str) -> Result<Computed, AlgoError> {
    ctx.need_tets(name)?;
    let g = ctx.g;
    Ok(computed(
        Domain::Voxel,
        3,
        rows(g.nc, 3, |c, out| match circumcenter4(&g.voxel_points(c)) {
            Some(x) => {
                out.copy_from_slice(&x);
                false
            }
            None => {
                out.fill(f64::NAN);
                true
            }
        }),
    ))
}

/// Circumradius of a tet, ∞ when flat.
pub(crate) fn circumradius_of(p: &[V3]) -> f64 {
    circumcenter4(p).map_or(f64::INFINITY, |c| norm(sub(c, p[0])))
}

/// `voxel_circumradius`: #C × 1; ∞ (counted) for a flat tet. Tets only.
pub(crate) fn circumradius(ctx: &Context, name: &str) -> Result<Computed, AlgoError> {
    ctx.need_tets(name)?;
    let g = ctx.g;
    Ok(computed(
        Domain::Voxel,
        1,
        rows(g.nc, 1, |c, out| {
            out[0] = circumradius_of(&g.voxel_points(c));
            out[0].is_infinite()
        }),
    ))
}

/// Areas of the four faces, face k opposite vertex k.
fn face_areas(p: &[V3]) -> [f64; 4] {
    TET_FACES.map(|[a, b, c]| 0.5 * norm(cross(sub(p[b], p[a]), sub(p[c], p[a]))))
}

/// `voxel_incenter`: #C × 3, `Σ A_k v_k / Σ A_k` with A_k the area of the face
/// opposite vertex k (standard incentre); vertex 0 when every face has area 0.
/// Tets only.
pub(crate) fn incenter(ctx: &Context, name: &str) -> Result<Computed, AlgoError> {
    ctx.need_tets(name)?;
    let g = ctx.g;
    Ok(computed(
        Domain::Voxel,
        3,
        rows(g.nc, 3, |c, out| {
            let p = g.voxel_points(c);
            let a = face_areas(&p);
            let total: f64 = a.iter().sum();
            let x = if total == 0.0 {
                p[0]
            } else {
                let s = (0..4).fold([0.0; 3], |s, i| add(s, scale(p[i], a[i])));
                scale(s, 1.0 / total)
            };
            out.copy_from_slice(&x);
            false
        }),
    ))
}

/// Inradius `3|V| / Σ face areas`; 0 when every face has area 0.
pub(crate) fn inradius_of(p: &[V3]) -> f64 {
    let total: f64 = face_areas(p).iter().sum();
    if total == 0.0 {
        0.0
    } else {
        3.0 * tet_volume(p[0], p[1], p[2], p[3]).abs() / total
    }
}

/// `voxel_inradius`: #C × 1, `3|volume| / total face area`. Tets only.
pub(crate) fn inradius(ctx: &Context, name: &str) -> Result<Computed, AlgoError> {
    ctx.need_tets(name)?;
    let g = ctx.g;
    Ok(computed(
        Domain::Voxel,
        1,
        rows(g.nc, 1, |c, out| {
            out[0] = inradius_of(&g.voxel_points(c));
            false
        }),
    ))
}

/// `voxel_dihedral_angle`: #C × 6, the interior dihedral angle at edges
/// (0,1), (1,2), (0,2), (0,3), (2,3), (1,3): π minus the angle between the two
/// faces' outward normals (PyMesh; regular tet: arccos(1/3)). Independent of the
/// tet's orientation. NaN (counted) when one of the two faces has zero area.
/// Tets only.
pub(crate) fn dihedral_angle(ctx: &Context, name: &str) -> Result<Computed, AlgoError> {
    ctx.need_tets(name)?;
    let g = ctx.g;
    Ok(computed(
        Domain::Voxel,
        6,
        rows(g.nc, 6, |c, out| {
            let p = g.voxel_points(c);
            let n = TET_FACES.map(|[a, b, c]| cross(sub(p[b], p[a]), sub(p[c], p[a])));
            let mut bad = false;
            for (o, &(a, b)) in out.iter_mut().zip(&TET_DIHEDRAL_EDGES) {
                // The faces at edge (a, b) are the ones opposite the other two vertices.
                let mut opp = (0..4).filter(|&i| i != a && i != b);
                let (f1, f2) = (opp.next().unwrap_or(0), opp.next().unwrap_or(0));
                if n[f1] == [0.0; 3] || n[f2] == [0.0; 3] {
                    *o = f64::NAN;
                    bad = true;
                } else {
                    *o = std::f64::consts::PI - angle(n[f1], n[f2]);
                }
            }
            bad
        }),
    ))
}

/// Shortest and longest edge of a voxel (tet: 6 edges, hex: 12).
pub(crate) fn edge_extremes(g: Geo, p: &[V3]) -> (f64, f64) {
    let edges: &[(usize, usize)] = if g.kv == 4 {
        &TET_DIHEDRAL_EDGES
    } else {
        &HEX_EDGES
    };
    edges
        .iter()
        .fold((f64::INFINITY, 0.0f64), |(lo, hi), &(a, b)| {
            let l = norm(sub(p[b], p[a]));
            (lo.min(l), hi.max(l))
        })
}

/// `voxel_edge_ratio`: #C × 1, shortest / longest edge (PyMesh's voxel convention,
/// the inverse of face_edge_ratio; 1 is best). Tets, and hexes over their 12 edges.
/// NaN (counted) when every edge has length 0.
pub(crate) fn edge_ratio(ctx: &Context, name: &str) -> Result<Computed, AlgoError> {
    ctx.need_voxels(name)?;
    let g = ctx.g;
    Ok(computed(
        Domain::Voxel,
        1,
        rows(g.nc, 1, |c, out| {
            let (lo, hi) = edge_extremes(g, &g.voxel_points(c));
            if hi == 0.0 {
                out[0] = f64::NAN;
                return true;
            }
            out[0] = lo / hi;
            false
        }),
    ))
}

/// `voxel_radius_edge_ratio`: #C × 1, circumradius / shortest edge (√6/4 for the
/// regular tet); ∞ (counted) when flat or an edge has length 0. Tets only.
pub(crate) fn radius_edge_ratio(ctx: &Context, name: &str) -> Result<Computed, AlgoError> {
    ctx.need_tets(name)?;
    let g = ctx.g;
    Ok(computed(
        Domain::Voxel,
        1,
        rows(g.nc, 1, |c, out| {
            let p = g.voxel_points(c);
            let lo = edge_extremes(g, &p).0;
            out[0] = if lo == 0.0 {
                f64::INFINITY
            } else {
                circumradius_of(&p) / lo
            };
            out[0].is_infinite()
        }),
    ))
}

/// `voxel_face_index`: #C × 4, for local vertex k the index of the face (in
/// `faces`) made of the other three vertices, −1 when no face has that vertex set
/// (an interior face). With duplicated faces, the lowest index. Tets only.
pub(crate) fn face_index(ctx: &Context, name: &str) -> Result<Computed, AlgoError> {
    ctx.need_tets(name)?;
    let g = ctx.g;
    if g.nf > 0 && g.k != 3 {
        return Err(super::context::undefined(
            name,
            "a tet mesh's faces must be triangles, and this mesh has quads",
        ));
    }
    let mut keys: Vec<([u32; 3], u32)> = (0..g.nf)
        .map(|f| {
            let mut key = [0u32; 3];
            key.copy_from_slice(g.face(f));
            key.sort_unstable();
            (key, f as u32)
        })
        .collect();
    // Distinct (key, index) pairs: the sorted order does not depend on threads.
    keys.par_sort_unstable();
    Ok(computed(
        Domain::Voxel,
        4,
        rows(g.nc, 4, |c, out| {
            let v = g.voxel(c);
            for (kk, o) in out.iter_mut().enumerate() {
                let mut key = [0u32; 3];
                for (slot, &l) in key.iter_mut().zip(&TET_FACES[kk]) {
                    *slot = v[l];
                }
                key.sort_unstable();
                let at = keys.partition_point(|(k2, _)| *k2 < key);
                *o = match keys.get(at) {
                    Some((k2, f)) if *k2 == key => *f as f64,
                    _ => -1.0,
                };
            }
            false
        }),
    ))
}
