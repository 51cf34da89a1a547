//! Moving an attribute between vertices, faces and voxels (PyMesh's
//! `convert_to_vertex/face/voxel_attribute`), and renaming or removing one.
//!
//! PyMesh's weighting (tools/MeshUtils/AttributeUtils): face → vertex is the
//! average over the incident face corners weighted by face_area / vertex_per_face;
//! voxel → vertex the same with voxel_volume / vertex_per_voxel; vertex → face and
//! vertex → voxel are plain averages of the element's vertices; voxel → face copies
//! the value of the voxel the face belongs to. Face → voxel, which PyMesh does not
//! support, goes through the vertices.

use pymesh_core::{Attribute, Domain, Mesh};
use rayon::prelude::*;

use super::context::{Context, Geo};
use super::par::{Csr, rows};
use super::{Computed, compute_attribute, computed, registry};
use crate::AlgoError;

/// The stored attribute `name`, or the predefined attribute of that name computed.
fn source(mesh: &Mesh, name: &str) -> Result<Attribute, AlgoError> {
    if let Some(a) = mesh.attribute(name) {
        let count = mesh.count(a.domain);
        if a.width == 0 || a.values.len() != count * a.width {
            return Err(AlgoError::InvalidMesh(format!(
                "attribute '{name}' has {} values, not {} per {} for {count} elements",
                a.values.len(),
                a.width,
                a.domain.name()
            )));
        }
        return Ok(a.clone());
    }
    if registry::index_of(name).is_some() {
        return compute_attribute(mesh, name).map(|c| c.attribute);
    }
    Err(AlgoError::MissingAttribute {
        name: name.to_string(),
    })
}

/// Converts attribute `name` (stored, or a predefined one computed on the fly) to
/// domain `to`, keeping its width. See [`convert_attribute_counted`].
///
/// # Errors
/// See [`convert_attribute_counted`].
pub fn convert_attribute(mesh: &Mesh, name: &str, to: Domain) -> Result<Attribute, AlgoError> {
    convert_attribute_counted(mesh, name, to).map(|c| c.attribute)
}

/// Converts attribute `name` to domain `to` (rows: `mesh.count(to)`, same width),
/// counting the rows left undefined.
///
/// - face → vertex: Σ wᶠ aᶠ / Σ wᶠ over the vertex's face corners with
///   wᶠ = |face_area| / vertex_per_face (|·| so that clockwise 2D faces do not
///   weigh negatively); a plain average when every incident face has zero area;
/// - voxel → vertex: the same with |voxel_volume| / vertex_per_voxel;
/// - vertex → face, vertex → voxel: the average over the element's vertices;
/// - voxel → face: the value of the voxel having the face among its own (the lowest
///   voxel index if several), or through the vertices for a face of no voxel;
/// - face → voxel: through the vertices, averaging only the voxel's vertices that
///   lie on a face.
///
/// A row with nothing to average (a vertex on no face, a voxel with no vertex on a
/// face) is NaN and counted in `undefined`. A constant field stays constant.
///
/// # Errors
/// [`AlgoError::MissingAttribute`] when `name` is neither stored nor predefined;
/// the predefined attribute's own error when it is not defined on this mesh;
/// [`AlgoError::InvalidMesh`] for an invalid mesh or a stored attribute of the
/// wrong size.
pub fn convert_attribute_counted(
    mesh: &Mesh,
    name: &str,
    to: Domain,
) -> Result<Computed, AlgoError> {
    let a = source(mesh, name)?;
    let ctx = Context::new(mesh)?;
    let g = ctx.g;
    let w = a.width;
    let from = a.domain;
    let result = match (from, to) {
        _ if from == to => (a.values, 0),
        (Domain::Face, Domain::Vertex) => {
            let area = ctx.values("face_area")?;
            to_vertices(g, ctx.face_csr(), g.k, &a.values, w, area)
        }
        (Domain::Voxel, Domain::Vertex) => {
            let vol: Vec<f64> = (0..g.nc).map(|c| super::voxel::volume_of(g, c)).collect();
            to_vertices(g, ctx.voxel_csr(), g.kv, &a.values, w, &vol)
        }
        (Domain::Vertex, Domain::Face) => from_vertices(g.nf, g.k, &mesh.faces, &a.values, w),
        (Domain::Vertex, Domain::Voxel) => from_vertices(g.nc, g.kv, &mesh.voxels, &a.values, w),
        (Domain::Voxel, Domain::Face) => voxel_to_face(&ctx, &a.values, w),
        (Domain::Face, Domain::Voxel) => {
            let area = ctx.values("face_area")?;
            let (vertex, _) = to_vertices(g, ctx.face_csr(), g.k, &a.values, w, area);
            from_defined_vertices(g, &vertex, w)
        }
        _ => unreachable!("all pairs of distinct domains are listed"),
    };
    Ok(computed(to, w, result))
}

/// Weighted average of element values at each vertex (weights |weight[e]|).
fn to_vertices(
    g: Geo,
    csr: &Csr,
    k: usize,
    values: &[f64],
    w: usize,
    weight: &[f64],
) -> (Vec<f64>, usize) {
    rows(g.nv, w, |v, out| {
        let corners = csr.of(v);
        if corners.is_empty() {
            out.fill(f64::NAN);
            return true;
        }
        let total: f64 = corners.iter().map(|s| weight[s.element(k)].abs()).sum();
        for s in corners {
            let e = s.element(k);
            let we = if total > 0.0 {
                weight[e].abs() / total
            } else {
                1.0 / corners.len() as f64
            };
            for (o, x) in out.iter_mut().zip(&values[e * w..(e + 1) * w]) {
                *o += we * x;
            }
        }
        false
    })
}

/// Plain average of vertex values over each element's vertices.
fn from_vertices(
    n: usize,
    k: usize,
    elements: &[u32],
    values: &[f64],
    w: usize,
) -> (Vec<f64>, usize) {
    rows(n, w, |e, out| {
        for &v in &elements[e * k..(e + 1) * k] {
            let v = v as usize;
            for (o, x) in out.iter_mut().zip(&values[v * w..(v + 1) * w]) {
                *o += x / k as f64;
            }
        }
        false
    })
}

/// Average over each voxel's vertices whose value is defined (not NaN).
fn from_defined_vertices(g: Geo, vertex: &[f64], w: usize) -> (Vec<f64>, usize) {
    rows(g.nc, w, |c, out| {
        let mut n = 0usize;
        for &v in g.voxel(c) {
            let x = &vertex[v as usize * w..(v as usize + 1) * w];
            if x.iter().all(|x| !x.is_nan()) {
                n += 1;
                for (o, x) in out.iter_mut().zip(x) {
                    *o += x;
                }
            }
        }
        if n == 0 {
            out.fill(f64::NAN);
            return true;
        }
        out.iter_mut().for_each(|o| *o /= n as f64);
        false
    })
}

/// Sorted vertex set of a face (triangles padded with `u32::MAX`).
fn key_of(idx: impl Iterator<Item = u32>) -> [u32; 4] {
    let mut key = [u32::MAX; 4];
    for (slot, v) in key.iter_mut().zip(idx) {
        *slot = v;
    }
    key.sort_unstable();
    key
}

fn voxel_to_face(ctx: &Context, values: &[f64], w: usize) -> (Vec<f64>, usize) {
    use pymesh_core::geometry::{HEX_FACES, TET_FACES};
    let g = ctx.g;
    let mut keys: Vec<([u32; 4], u32)> = Vec::with_capacity(g.nc * if g.kv == 4 { 4 } else { 6 });
    for c in 0..g.nc {
        let v = g.voxel(c);
        if g.kv == 4 {
            keys.extend(
                TET_FACES
                    .iter()
                    .map(|f| (key_of(f.iter().map(|&l| v[l])), c as u32)),
            );
        } else {
            keys.extend(
                HEX_FACES
                    .iter()
                    .map(|f| (key_of(f.iter().map(|&l| v[l])), c as u32)),
            );
        }
    }
    keys.par_sort_unstable();
    // Faces of no voxel fall back to the vertex route.
    let vol: Vec<f64> = (0..g.nc).map(|c| super::voxel::volume_of(g, c)).collect();
    let (vertex, _) = to_vertices(g, ctx.voxel_csr(), g.kv, values, w, &vol);
    rows(g.nf, w, |f, out| {
        let key = key_of(g.face(f).iter().copied());
        let at = keys.partition_point(|(k, _)| *k < key);
        if let Some((k, c)) = keys.get(at)
            && *k == key
        {
            let c = *c as usize;
            out.copy_from_slice(&values[c * w..(c + 1) * w]);
            return false;
        }
        let mut bad = false;
        for &v in g.face(f) {
            let x = &vertex[v as usize * w..(v as usize + 1) * w];
            bad |= x.iter().any(|x| x.is_nan());
            for (o, x) in out.iter_mut().zip(x) {
                *o += x / g.k as f64;
            }
        }
        bad
    })
}

/// Renames attribute `from` to `to`.
///
/// # Errors
/// [`AlgoError::MissingAttribute`] when `from` is not stored;
/// [`AlgoError::InvalidParameter`] when `to` already exists (nothing is overwritten).
pub fn rename_attribute(mesh: &mut Mesh, from: &str, to: &str) -> Result<(), AlgoError> {
    if from == to {
        return mesh
            .attribute(from)
            .map(|_| ())
            .ok_or_else(|| AlgoError::MissingAttribute {
                name: from.to_string(),
            });
    }
    if mesh.attributes.contains_key(to) {
        return Err(crate::invalid(
            "to",
            format!("attribute '{to}' already exists; remove it first"),
        ));
    }
    let a = mesh
        .attributes
        .remove(from)
        .ok_or_else(|| AlgoError::MissingAttribute {
            name: from.to_string(),
        })?;
    mesh.attributes.insert(to.to_string(), a);
    Ok(())
}

/// Removes attribute `name` and returns it.
///
/// # Errors
/// [`AlgoError::MissingAttribute`] when it is not stored.
pub fn remove_attribute(mesh: &mut Mesh, name: &str) -> Result<Attribute, AlgoError> {
    mesh.attributes
        .remove(name)
        .ok_or_else(|| AlgoError::MissingAttribute {
            name: name.to_string(),
        })
}
