//! What the attributes share: the checked mesh, per-face measures computed once
//! (edge lengths, areas, normals, corner angles and cotangents), the vertex →
//! corner adjacency, and every attribute already computed (dependencies are
//! computed once per [`Context`], never stored in the mesh).

use std::cell::OnceCell;

use pymesh_core::{Domain, Mesh};
use rayon::prelude::*;

use super::facewise::{self, Kernel};
use super::linalg::{V3, angle, cross, dot, heron, norm, norm2, normalize, sub};
use super::par::{CHUNK, Csr, pred, succ};
use super::registry;
use super::{Computed, computed, dispatch};
use crate::AlgoError;

/// Per-face measures, one pass over the faces.
pub(crate) struct FaceBasics {
    /// #F × k: length of edge (i, i+1).
    pub edge_len: Vec<f64>,
    /// #F × k: its square, from the coordinates (not the rounded length).
    pub edge_len2: Vec<f64>,
    /// #F: PyMesh's face_area (signed in 2D).
    pub area: Vec<f64>,
    /// #F: unit normal (zero when degenerate).
    pub normal: Vec<V3>,
    /// #F × dim: vertex average.
    pub centroid: Vec<f64>,
}

/// Per-corner angle measures, one pass over the faces.
pub(crate) struct CornerBasics {
    /// #F × k: interior angle at corner i, `atan2(|e1×e2|, e1·e2)`.
    pub angle: Vec<f64>,
    /// #F × k: cotangent of that angle, `e1·e2 / |e1×e2|` (±∞/NaN when the sine is 0).
    pub cot: Vec<f64>,
}

/// The mesh with its element counts: `Copy` and `Sync`, so parallel loops capture
/// this (never the [`Context`], whose caches are single-threaded).
#[derive(Clone, Copy)]
pub(crate) struct Geo<'a> {
    pub mesh: &'a Mesh,
    /// Vertices per face, 3 or 4 (3 when there are no faces and the arity is unset).
    pub k: usize,
    /// Vertices per voxel, 4 or 8.
    pub kv: usize,
    pub nv: usize,
    pub nf: usize,
    pub nc: usize,
}

impl<'a> Geo<'a> {
    /// Vertex `v` as a 3D point (z = 0 in 2D). Reads the flat array directly:
    /// `Mesh::point3` is not inlined across crates, and this is the hottest call.
    #[inline]
    pub fn p(&self, v: u32) -> V3 {
        let x = &self.mesh.vertices;
        if self.mesh.dim == 3 {
            let i = 3 * v as usize;
            [x[i], x[i + 1], x[i + 2]]
        } else {
            let i = 2 * v as usize;
            [x[i], x[i + 1], 0.0]
        }
    }

    #[inline]
    pub fn face(&self, f: usize) -> &'a [u32] {
        &self.mesh.faces[f * self.k..(f + 1) * self.k]
    }

    #[inline]
    pub fn voxel(&self, c: usize) -> &'a [u32] {
        &self.mesh.voxels[c * self.kv..(c + 1) * self.kv]
    }

    /// Corner points of face `f` (the first k of 4 slots; z = 0 in 2D).
    #[inline(always)]
    pub fn face_points(&self, f: usize) -> [V3; 4] {
        let mut p = [[0.0; 3]; 4];
        for (slot, &v) in p.iter_mut().zip(self.face(f)) {
            *slot = self.p(v);
        }
        p
    }

    /// Corner points of voxel `c` (the first kv of 8 slots).
    #[inline]
    pub fn voxel_points(&self, c: usize) -> [V3; 8] {
        let mut p = [[0.0; 3]; 8];
        for (slot, &v) in p.iter_mut().zip(self.voxel(c)) {
            *slot = self.p(v);
        }
        p
    }
}

/// Attributes whose values are the face measures themselves: their cached result
/// holds no values until they are moved out ([`Context::take`]); read them through
/// [`Context::values`] or [`Context::faces`].
pub(crate) const SHARED: [&str; 5] = [
    "edge_length",
    "edge_squared_length",
    "face_area",
    "face_normal",
    "face_centroid",
];

pub(crate) struct Context<'a> {
    pub g: Geo<'a>,
    faces: OnceCell<FaceBasics>,
    corners: OnceCell<CornerBasics>,
    face_csr: OnceCell<Csr>,
    voxel_csr: OnceCell<Csr>,
    results: Vec<OnceCell<Result<Computed, AlgoError>>>,
}

fn bad_mesh(why: impl Into<String>) -> AlgoError {
    AlgoError::InvalidMesh(why.into())
}

/// Checks what the computations index by: dimension, strides, arities of the
/// elements present, indices in range, finite coordinates (so a NaN in the output
/// always comes from geometry, never from the input).
fn check(mesh: &Mesh) -> Result<(), AlgoError> {
    let d = mesh.dim;
    if d != 2 && d != 3 {
        return Err(bad_mesh(format!("dimension must be 2 or 3, got {d}")));
    }
    if !mesh.vertices.len().is_multiple_of(d) {
        return Err(bad_mesh(format!(
            "{} coordinates is not a multiple of {d}",
            mesh.vertices.len()
        )));
    }
    let nv = mesh.vertices.len() / d;
    if nv > u32::MAX as usize {
        return Err(bad_mesh("more than 2^32 vertices"));
    }
    if let Some(i) = mesh.vertices.iter().position(|x| !x.is_finite()) {
        return Err(bad_mesh(format!(
            "vertex {} has a non-finite coordinate",
            i / d
        )));
    }
    for (what, data, k, ok) in [
        ("face", &mesh.faces, mesh.vertex_per_face, [3, 4]),
        ("voxel", &mesh.voxels, mesh.vertex_per_voxel, [4, 8]),
    ] {
        if data.is_empty() {
            continue;
        }
        if !ok.contains(&k) {
            return Err(bad_mesh(format!(
                "{what}s with {k} vertices are not supported"
            )));
        }
        if !data.len().is_multiple_of(k) || data.len() > u32::MAX as usize {
            return Err(bad_mesh(format!(
                "{what} array of {} indices does not hold whole {what}s of {k}",
                data.len()
            )));
        }
        if let Some(p) = data.iter().position(|&i| i as usize >= nv) {
            return Err(bad_mesh(format!(
                "{what} {} refers to vertex {}, but there are {nv} vertices",
                p / k,
                data[p]
            )));
        }
    }
    Ok(())
}

impl<'a> Context<'a> {
    pub fn new(mesh: &'a Mesh) -> Result<Self, AlgoError> {
        check(mesh)?;
        let k = if mesh.vertex_per_face == 4 { 4 } else { 3 };
        let kv = if mesh.vertex_per_voxel == 8 { 8 } else { 4 };
        Ok(Context {
            g: Geo {
                mesh,
                k,
                kv,
                nv: mesh.vertices.len() / mesh.dim,
                nf: mesh.faces.len() / k,
                nc: mesh.voxels.len() / kv,
            },
            faces: OnceCell::new(),
            corners: OnceCell::new(),
            face_csr: OnceCell::new(),
            voxel_csr: OnceCell::new(),
            results: (0..registry::attribute_names().len())
                .map(|_| OnceCell::new())
                .collect(),
        })
    }

    /// Attribute `name` (a registered name), computed at most once. For the
    /// [`SHARED`] names the values are empty here; use [`Context::values`].
    pub fn get(&self, name: &str) -> Result<&Computed, AlgoError> {
        let i = registry::lookup(name)?;
        self.results[i]
            .get_or_init(|| dispatch(self, registry::attribute_names()[i].name))
            .as_ref()
            .map_err(Clone::clone)
    }

    /// Values of attribute `name` (see [`Context::get`]). The attributes that are
    /// face measures ([`SHARED`]) are read from the measures themselves.
    pub fn values(&self, name: &str) -> Result<&[f64], AlgoError> {
        match name {
            "edge_length" => Ok(&self.faces().edge_len),
            "edge_squared_length" => Ok(&self.faces().edge_len2),
            "face_area" => Ok(&self.faces().area),
            "face_centroid" => Ok(&self.faces().centroid),
            "face_normal" => Ok(self.faces().normal.as_flattened()),
            _ => self.get(name).map(|c| c.attribute.values.as_slice()),
        }
    }

    /// Computes attribute `i` (if needed) and moves it out.
    pub fn take(mut self, i: usize) -> Result<Computed, AlgoError> {
        self.get(registry::attribute_names()[i].name)?;
        let mut c = self.results[i].take().expect("just computed");
        if let Ok(c) = &mut c {
            self.fill_shared(registry::attribute_names()[i].name, c);
        }
        c
    }

    /// Computes the attributes of registry indices `idx` (distinct) and moves them
    /// out, in that order.
    pub fn take_some(mut self, idx: &[usize]) -> Vec<Result<Computed, AlgoError>> {
        let names = registry::attribute_names();
        self.prepare(idx);
        for &i in idx {
            let _ = self.get(names[i].name);
        }
        idx.iter()
            .map(|&i| {
                let mut c = self.results[i].take().expect("computed above");
                if let Ok(c) = &mut c {
                    self.fill_shared(names[i].name, c);
                }
                c
            })
            .collect()
    }

    /// Computes every attribute and moves them out, in registry order.
    pub fn take_all(mut self) -> Vec<(&'static str, Result<Computed, AlgoError>)> {
        let all: Vec<usize> = (0..registry::attribute_names().len()).collect();
        self.prepare(&all);
        for a in registry::attribute_names() {
            let _ = self.get(a.name);
        }
        let cells = std::mem::take(&mut self.results);
        registry::attribute_names()
            .iter()
            .zip(cells)
            .map(|(a, cell)| {
                let mut c = cell.into_inner().expect("computed above");
                if let Ok(c) = &mut c {
                    self.fill_shared(a.name, c);
                }
                (a.name, c)
            })
            .collect()
    }

    /// Before computing the attributes of registry indices `idx`: builds the shared
    /// structures they need side by side (the serial vertex → corner CSR on one
    /// thread while the face passes run), then fills every face-kernel attribute
    /// among them in one pass ([`facewise::fill`]). Only the order of work changes:
    /// each value is what [`Context::get`] alone would give.
    fn prepare(&self, idx: &[usize]) {
        let names: Vec<&str> = idx
            .iter()
            .map(|&i| registry::attribute_names()[i].name)
            .collect();
        let g = self.g;
        let kernels: Vec<(usize, &'static Kernel)> = idx
            .iter()
            .zip(&names)
            .filter_map(|(&i, name)| {
                let (kernel, triangles) = super::face_kernel(name)?;
                let defined = !triangles || self.need_triangles(name).is_ok();
                (defined && self.results[i].get().is_none()).then_some((i, kernel))
            })
            .collect();
        if g.nf > 0 && self.face_csr.get().is_none() {
            let csr = names.iter().any(|n| uses_face_csr(n, g));
            let corners = self.corners.get().is_none()
                && (kernels.iter().any(|(_, q)| q.corners)
                    || names.iter().any(|n| CORNER_USERS.contains(n)));
            let faces = self.faces.get().is_none()
                && (!kernels.is_empty()
                    || names
                        .iter()
                        .any(|n| SHARED.contains(n) || FACE_USERS.contains(n)));
            if csr && (faces || corners) {
                let (c, (fb, cb)) = rayon::join(
                    || Csr::new(&g.mesh.faces, g.nv, g.k),
                    || {
                        (
                            faces.then(|| face_basics(g)),
                            corners.then(|| corner_basics(g)),
                        )
                    },
                );
                let _ = self.face_csr.set(c);
                if let Some(fb) = fb {
                    let _ = self.faces.set(fb);
                }
                if let Some(cb) = cb {
                    let _ = self.corners.set(cb);
                }
            }
        }
        if kernels.len() < 2 {
            return;
        }
        let corners = kernels
            .iter()
            .any(|(_, q)| q.corners)
            .then(|| self.corners());
        let only: Vec<&Kernel> = kernels.iter().map(|&(_, q)| q).collect();
        let filled = facewise::fill(g, self.faces(), corners, &only);
        for ((i, q), values) in kernels.into_iter().zip(filled) {
            let width = (q.width)(&g);
            let _ = self.results[i].set(Ok(computed(Domain::Face, width, values)));
        }
    }

    /// A face-kernel attribute on its own (after its precondition).
    pub fn face_kernel(&self, kernel: &Kernel) -> Computed {
        let corners = kernel.corners.then(|| self.corners());
        let (values, undefined) = facewise::fill(self.g, self.faces(), corners, &[kernel])
            .pop()
            .expect("one kernel, one result");
        computed(Domain::Face, (kernel.width)(&self.g), (values, undefined))
    }

    /// Moves a face measure into its (placeholder) attribute: the measures are
    /// computed once for everyone, and copying them would cost as much again.
    fn fill_shared(&mut self, name: &str, c: &mut Computed) {
        if !SHARED.contains(&name) {
            return;
        }
        let Some(fb) = self.faces.get_mut() else {
            return;
        };
        c.attribute.values = match name {
            "edge_length" => std::mem::take(&mut fb.edge_len),
            "edge_squared_length" => std::mem::take(&mut fb.edge_len2),
            "face_area" => std::mem::take(&mut fb.area),
            "face_centroid" => std::mem::take(&mut fb.centroid),
            _ => std::mem::take(&mut fb.normal).into_flattened(),
        };
    }

    /// Vertex → face corners (`face·k + local`).
    pub fn face_csr(&self) -> &Csr {
        self.face_csr
            .get_or_init(|| Csr::new(&self.g.mesh.faces, self.g.nv, self.g.k))
    }

    /// Vertex → voxel corners (`voxel·kv + local`).
    pub fn voxel_csr(&self) -> &Csr {
        self.voxel_csr
            .get_or_init(|| Csr::new(&self.g.mesh.voxels, self.g.nv, self.g.kv))
    }

    pub fn faces(&self) -> &FaceBasics {
        self.faces.get_or_init(|| face_basics(self.g))
    }

    pub fn corners(&self) -> &CornerBasics {
        self.corners.get_or_init(|| corner_basics(self.g))
    }

    // Preconditions, each naming the attribute that needs them.

    pub fn need_triangles(&self, name: &str) -> Result<(), AlgoError> {
        if self.g.k != 3 && self.g.nf > 0 {
            return Err(undefined(
                name,
                "it is defined for triangle faces only, and this mesh has quads",
            ));
        }
        Ok(())
    }

    pub fn need_3d(&self, name: &str) -> Result<(), AlgoError> {
        if self.g.mesh.dim != 3 {
            return Err(undefined(name, "it needs a 3D mesh, and this mesh is 2D"));
        }
        Ok(())
    }

    pub fn need_voxels(&self, name: &str) -> Result<(), AlgoError> {
        if self.g.nc == 0 {
            return Err(undefined(
                name,
                "it needs voxels (tets or hexes), and this mesh has none",
            ));
        }
        self.need_3d(name)
    }

    pub fn need_tets(&self, name: &str) -> Result<(), AlgoError> {
        self.need_voxels(name)?;
        if self.g.kv != 4 {
            return Err(undefined(
                name,
                "it is defined for tets only, and this mesh has hexes",
            ));
        }
        Ok(())
    }
}

/// Attributes that read the corner angles or cotangents (beside the face kernels
/// that say so).
const CORNER_USERS: [&str; 4] = [
    "vertex_voronoi_area",
    "vertex_laplacian",
    "vertex_mean_curvature",
    "vertex_gaussian_curvature",
];

/// Attributes (beside the face kernels and [`SHARED`]) that read the face measures.
const FACE_USERS: [&str; 7] = [
    "vertex_normal",
    "vertex_area",
    "vertex_voronoi_area",
    "vertex_mean_curvature",
    "vertex_gaussian_curvature",
    "vertex_dihedral_angle",
    "edge_dihedral_angle",
];

/// Whether attribute `name` gathers over the vertex → face-corner CSR.
fn uses_face_csr(name: &str, g: Geo) -> bool {
    match name {
        "vertex_index" | "vertex_volume" => false,
        "vertex_valance" => g.nc == 0,
        "edge_dihedral_angle" => true,
        _ => name.starts_with("vertex_"),
    }
}

pub(crate) fn undefined(name: &str, why: impl Into<String>) -> AlgoError {
    AlgoError::Undefined {
        name: name.to_string(),
        why: why.into(),
    }
}

/// Edge lengths (and squares), area, normal and centroid of every face, in one
/// parallel pass (the vertex gathers are the cost, so everything cheap that needs
/// the corner points is computed here).
///
/// Area: triangles 2D signed `½ (e0 × e1)_z`, 3D Heron (Kahan's stable form,
/// clamped at 0); quads the four triangles fanned from the centroid (2D signed).
/// Normal: triangles `(v1−v0)×(v2−v0)`, quads `(v2−v0)×(v3−v1)`, normalised;
/// in 2D this is ±ẑ by the orientation.
fn face_basics(g: Geo) -> FaceBasics {
    let (nf, k, d) = (g.nf, g.k, g.mesh.dim);
    let planar = d == 2;
    let mut edge_len = vec![0.0; nf * k];
    let mut edge_len2 = vec![0.0; nf * k];
    let mut area = vec![0.0; nf];
    let mut normal = vec![[0.0; 3]; nf];
    let mut centroid = vec![0.0; nf * d];
    edge_len
        .par_chunks_mut(k * CHUNK)
        .zip(edge_len2.par_chunks_mut(k * CHUNK))
        .zip(area.par_chunks_mut(CHUNK))
        .zip(normal.par_chunks_mut(CHUNK))
        .zip(centroid.par_chunks_mut(d * CHUNK))
        .enumerate()
        .for_each(|(ci, ((((len, len2), ar), nr), cen))| {
            for r in 0..ar.len() {
                let p = g.face_points(ci * CHUNK + r);
                let l = &mut len[r * k..(r + 1) * k];
                let l2 = &mut len2[r * k..(r + 1) * k];
                for j in 0..k {
                    l2[j] = norm2(sub(p[succ(j, k)], p[j]));
                    l[j] = l2[j].sqrt();
                }
                let c = super::linalg::centroid(&p[..k]);
                cen[r * d..(r + 1) * d].copy_from_slice(&c[..d]);
                let n = if k == 3 {
                    ar[r] = if planar {
                        0.5 * cross(sub(p[1], p[0]), sub(p[2], p[0]))[2]
                    } else {
                        heron(l[0], l[1], l[2])
                    };
                    cross(sub(p[1], p[0]), sub(p[2], p[0]))
                } else {
                    ar[r] = (0..4)
                        .map(|j| {
                            let (a, b) = (p[j], p[(j + 1) % 4]);
                            if planar {
                                0.5 * cross(sub(a, c), sub(b, c))[2]
                            } else {
                                heron(l[j], norm(sub(a, c)), norm(sub(b, c)))
                            }
                        })
                        .sum();
                    cross(sub(p[2], p[0]), sub(p[3], p[1]))
                };
                nr[r] = normalize(n).0;
            }
        });
    FaceBasics {
        edge_len,
        edge_len2,
        area,
        normal,
        centroid,
    }
}

/// Corner angles and cotangents (`cot = a·b / |a×b|`, PyMesh's convention).
///
/// Triangles share one cross product: |e1×e2| is twice the area at every corner.
/// The largest angle (opposite the longest edge, never below π/3) is π minus the
/// other two, which saves a third of the `atan2`s without losing accuracy; faces
/// with a zero-length edge take the three `atan2`s.
fn corner_basics(g: Geo) -> CornerBasics {
    let (nf, k) = (g.nf, g.k);
    let mut ang = vec![0.0; nf * k];
    let mut cot = vec![0.0; nf * k];
    ang.par_chunks_mut(k * CHUNK)
        .zip(cot.par_chunks_mut(k * CHUNK))
        .enumerate()
        .for_each(|(ci, (an, co))| {
            for r in 0..an.len() / k {
                let p = g.face_points(ci * CHUNK + r);
                let (an, co) = (&mut an[r * k..(r + 1) * k], &mut co[r * k..(r + 1) * k]);
                if k == 3 {
                    let e = [sub(p[1], p[0]), sub(p[2], p[1]), sub(p[0], p[2])];
                    let twice_area = norm(cross(e[0], e[2]));
                    let len2 = e.map(norm2);
                    // Corner j lies between edges j (outgoing) and j+2 (incoming).
                    let d = [-dot(e[0], e[2]), -dot(e[1], e[0]), -dot(e[2], e[1])];
                    for j in 0..3 {
                        co[j] = d[j] / twice_area;
                    }
                    if len2.contains(&0.0) {
                        for j in 0..3 {
                            an[j] = twice_area.atan2(d[j]);
                        }
                    } else {
                        // Corner j is opposite edge j+1.
                        let mut big = 0;
                        for j in 1..3 {
                            if len2[(j + 1) % 3] > len2[(big + 1) % 3] {
                                big = j;
                            }
                        }
                        let (j1, j2) = ((big + 1) % 3, (big + 2) % 3);
                        an[j1] = twice_area.atan2(d[j1]);
                        an[j2] = twice_area.atan2(d[j2]);
                        an[big] = std::f64::consts::PI - an[j1] - an[j2];
                    }
                } else {
                    for j in 0..k {
                        let e1 = sub(p[succ(j, k)], p[j]);
                        let e2 = sub(p[pred(j, k)], p[j]);
                        an[j] = angle(e1, e2);
                        co[j] = dot(e1, e2) / norm(cross(e1, e2));
                    }
                }
            }
        });
    CornerBasics { angle: ang, cot }
}
