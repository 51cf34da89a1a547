//! Per-vertex attributes. Every sum over a vertex's faces or voxels is a gather
//! over the vertex → corner CSR in increasing corner order, so the result does not
//! depend on the thread count.

use std::f64::consts::PI;

use pymesh_core::Domain;

use super::context::Context;
use super::linalg::{add, norm, normalize, scale, sub};
use super::par::{pred, rows};
use super::{Computed, computed, nan_unless_finite};
use crate::AlgoError;

/// `vertex_index`: #V × 1, the vertex's own index.
pub(crate) fn index(ctx: &Context) -> Computed {
    let values = (0..ctx.g.nv).map(|i| i as f64).collect();
    computed(Domain::Vertex, 1, (values, 0))
}

/// `vertex_normal`: #V × dim.
///
/// 3D: Σ face_normal · face_area over the face corners at the vertex, normalised
/// (PyMesh). A vertex without faces (isolated, or inside a volume mesh) gets the
/// zero vector, as PyMesh documents; a vertex whose faces' normals cancel (or are
/// all degenerate) also gets zero and is counted as undefined.
///
/// 2D: PyMesh's boundary rule — each corner adds its two edges turned by the face's
/// normal (edge × n, length-weighted), so interior edges cancel and boundary
/// vertices get the outward normal; normalised when longer than 1e-6. Interior
/// zeros are the defined value here, so nothing is counted.
pub(crate) fn normal(ctx: &Context) -> Computed {
    let (g, csr, fb) = (ctx.g, ctx.face_csr(), ctx.faces());
    let k = g.k;
    if g.mesh.dim == 3 {
        return computed(
            Domain::Vertex,
            3,
            rows(g.nv, 3, |v, out| {
                let corners = csr.of(v);
                let mut n = [0.0; 3];
                for s in corners {
                    let f = s.element(k);
                    n = add(n, scale(fb.normal[f], fb.area[f]));
                }
                let (n, ok) = normalize(n);
                out.copy_from_slice(&n);
                !ok && !corners.is_empty()
            }),
        );
    }
    computed(
        Domain::Vertex,
        2,
        rows(g.nv, 2, |v, out| {
            let mut n = [0.0; 3];
            let here = g.p(v as u32);
            for slot in csr.of(v) {
                let s = fb.normal[slot.element(k)][2];
                let prev = sub(here, g.p(slot.prev));
                let next = sub(g.p(slot.next), here);
                // (e_x, e_y, 0) × (0, 0, s) = (s·e_y, −s·e_x, 0).
                for e in [prev, next] {
                    n = add(n, [s * e[1], -s * e[0], 0.0]);
                }
            }
            let len = norm(n);
            if len > 1e-6 {
                n = scale(n, 1.0 / len);
            }
            out.copy_from_slice(&n[..2]);
            false
        }),
    )
}

/// `vertex_area`: #V × 1, Σ face_area / vertex_per_face over the incident corners
/// (barycentric area; signed in 2D like face_area).
pub(crate) fn area(ctx: &Context) -> Computed {
    let (g, csr, fb) = (ctx.g, ctx.face_csr(), ctx.faces());
    let k = g.k;
    computed(
        Domain::Vertex,
        1,
        rows(g.nv, 1, |v, out| {
            out[0] = csr
                .of(v)
                .iter()
                .map(|s| fb.area[s.element(k)] / k as f64)
                .sum();
            false
        }),
    )
}

/// `vertex_voronoi_area`: #V × 1, Σ of the incident corners' `face_voronoi_area`
/// (Meyer et al. 2003 mixed area). Triangles only.
pub(crate) fn voronoi_area(ctx: &Context, name: &str) -> Result<Computed, AlgoError> {
    ctx.need_triangles(name)?;
    let corner = ctx.values("face_voronoi_area")?;
    let csr = ctx.face_csr();
    Ok(computed(
        Domain::Vertex,
        1,
        rows(ctx.g.nv, 1, |v, out| {
            out[0] = csr.of(v).iter().map(|s| corner[s.corner as usize]).sum();
            false
        }),
    ))
}

/// `vertex_laplacian`: #V × dim, the cotangent Laplacian vector
/// `Σ_faces ½ cot(γ)(vᵢ − vⱼ)` over both neighbours j of each corner, γ the angle
/// opposite edge ij (Meyer et al. 2003; PyMesh's `cot = a·b/|a×b|`). Points outward
/// on a convex closed surface and sums to zero over the mesh. A vertex of a face
/// with a zero-sine corner (degenerate) has an infinite weight: NaN, counted.
/// Triangles only.
pub(crate) fn laplacian(ctx: &Context, name: &str) -> Result<Computed, AlgoError> {
    ctx.need_triangles(name)?;
    let (g, csr, cot) = (ctx.g, ctx.face_csr(), &ctx.corners().cot);
    let d = g.mesh.dim;
    Ok(computed(
        Domain::Vertex,
        d,
        rows(g.nv, d, |v, out| {
            let mut l = [0.0; 3];
            let here = g.p(v as u32);
            for s in csr.of(v) {
                let (f, j) = s.split(3);
                // Edge to the next vertex is opposite corner j+2, to the previous j+1.
                let w_next = 0.5 * cot[3 * f + (j + 2) % 3];
                let w_prev = 0.5 * cot[3 * f + (j + 1) % 3];
                if !w_next.is_finite() || !w_prev.is_finite() {
                    out.fill(f64::NAN);
                    return true;
                }
                l = add(l, scale(sub(here, g.p(s.next)), w_next));
                l = add(l, scale(sub(here, g.p(s.prev)), w_prev));
            }
            out.copy_from_slice(&l[..d]);
            false
        }),
    ))
}

/// `vertex_mean_curvature`: #V × 1, `½|L| / A` with L the cotangent Laplacian and
/// A the mixed Voronoi area (Meyer et al. 2003: L/A = 2Hn), negated where
/// `L · vertex_normal < 0` (convex ⇒ positive; sphere of radius r ⇒ 1/r).
/// NaN and counted where A = 0 (isolated or all-degenerate neighbourhood) or L is
/// undefined. Triangles only.
pub(crate) fn mean_curvature(ctx: &Context, name: &str) -> Result<Computed, AlgoError> {
    ctx.need_triangles(name)?;
    let lap = ctx.values("vertex_laplacian")?;
    let normal = ctx.values("vertex_normal")?;
    let area = ctx.values("vertex_voronoi_area")?;
    let d = ctx.g.mesh.dim;
    Ok(computed(
        Domain::Vertex,
        1,
        rows(ctx.g.nv, 1, |v, out| {
            let l = &lap[v * d..(v + 1) * d];
            let n = &normal[v * d..(v + 1) * d];
            let h = 0.5 * l.iter().map(|x| x * x).sum::<f64>().sqrt() / area[v];
            let sign: f64 = l.iter().zip(n).map(|(a, b)| a * b).sum();
            out[0] = if sign < 0.0 { -h } else { h };
            nan_unless_finite(&mut out[0])
        }),
    ))
}

/// `vertex_gaussian_curvature`: #V × 1, the angle defect `2π − Σ corner angles`
/// divided by the mixed Voronoi area (Meyer et al. 2003). Boundary vertices are not
/// treated specially (PyMesh). NaN and counted where the area is 0. Triangles only.
pub(crate) fn gaussian_curvature(ctx: &Context, name: &str) -> Result<Computed, AlgoError> {
    ctx.need_triangles(name)?;
    let area = ctx.values("vertex_voronoi_area")?;
    let (csr, ang) = (ctx.face_csr(), &ctx.corners().angle);
    Ok(computed(
        Domain::Vertex,
        1,
        rows(ctx.g.nv, 1, |v, out| {
            let sum: f64 = csr.of(v).iter().map(|s| ang[s.corner as usize]).sum();
            out[0] = (2.0 * PI - sum) / area[v];
            nan_unless_finite(&mut out[0])
        }),
    ))
}

const TET_EDGES: [(usize, usize); 6] = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)];
/// The 12 edges of a hex in PyMesh's corner order (bottom 0-3, top 4-7).
pub(crate) const HEX_EDGES: [(usize, usize); 12] = [
    (0, 1),
    (1, 2),
    (2, 3),
    (3, 0),
    (4, 5),
    (5, 6),
    (6, 7),
    (7, 4),
    (0, 4),
    (1, 5),
    (2, 6),
    (3, 7),
];

/// `vertex_valance`: #V × 1, the number of distinct edges at the vertex: the tet
/// (or hex) edges of a volume mesh, else the face edges (PyMesh). Edges joining a
/// vertex to itself (repeated indices) are not edges and are not counted.
pub(crate) fn valance(ctx: &Context) -> Computed {
    let g = ctx.g;
    let volume = g.nc > 0;
    let csr = if volume {
        ctx.voxel_csr()
    } else {
        ctx.face_csr()
    };
    let local: &[(usize, usize)] = if g.kv == 8 { &HEX_EDGES } else { &TET_EDGES };
    let (values, _) = super::par::rows_with(g.nv, 1, Vec::new, |nb: &mut Vec<u32>, v, out| {
        nb.clear();
        if volume {
            for s in csr.of(v) {
                let (el, j) = s.split(g.kv);
                let voxel = g.voxel(el);
                for &(a, b) in local {
                    if a == j {
                        nb.push(voxel[b]);
                    } else if b == j {
                        nb.push(voxel[a]);
                    }
                }
            }
        } else {
            for s in csr.of(v) {
                nb.push(s.next);
                nb.push(s.prev);
            }
        }
        nb.sort_unstable();
        nb.dedup();
        out[0] = nb.iter().filter(|&&w| w as usize != v).count() as f64;
        false
    });
    computed(Domain::Vertex, 1, (values, 0))
}

/// `vertex_dihedral_angle`: #V × 1, the largest `edge_dihedral_angle` over the
/// edges at the vertex (0 without faces). NaN and counted when one of those edges'
/// angles is undefined. 3D only.
pub(crate) fn dihedral_angle(ctx: &Context, name: &str) -> Result<Computed, AlgoError> {
    ctx.need_3d(name)?;
    let ed = ctx.values("edge_dihedral_angle")?;
    let (csr, k) = (ctx.face_csr(), ctx.g.k);
    Ok(computed(
        Domain::Vertex,
        1,
        rows(ctx.g.nv, 1, |v, out| {
            let mut m: f64 = 0.0;
            for s in csr.of(v) {
                let (f, j) = s.split(k);
                for a in [ed[s.corner as usize], ed[f * k + pred(j, k)]] {
                    if a.is_nan() {
                        out[0] = f64::NAN;
                        return true;
                    }
                    m = m.max(a);
                }
            }
            out[0] = m;
            false
        }),
    ))
}

/// `vertex_volume`: #V × 1, Σ voxel_volume / vertex_per_voxel over the incident
/// voxels (lumped volume; signed like voxel_volume for tets). Needs voxels.
pub(crate) fn volume(ctx: &Context, name: &str) -> Result<Computed, AlgoError> {
    ctx.need_voxels(name)?;
    let vol = ctx.values("voxel_volume")?;
    let (csr, kv) = (ctx.voxel_csr(), ctx.g.kv);
    Ok(computed(
        Domain::Vertex,
        1,
        rows(ctx.g.nv, 1, |v, out| {
            out[0] = csr
                .of(v)
                .iter()
                .map(|s| vol[s.element(kv)] / kv as f64)
                .sum();
            false
        }),
    ))
}
