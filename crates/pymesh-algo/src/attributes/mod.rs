//! PyMesh's predefined attributes (pymesh-anchor §6, PyMesh docs §2.1.2), the
//! quality measures of its `distortion.py`, conversions between element kinds and
//! attributes from formulas.
//!
//! Every attribute is computed by name ([`compute_attribute`]); the ones it depends
//! on are computed alongside, once, and not stored. [`compute_all`] computes every
//! name sharing those intermediates (face normals, areas, cotangents, adjacency).
//!
//! Conventions:
//! - flat row-major values, `width` per element; per-corner (edge) attributes are
//!   per face with width `vertex_per_face`, corner i standing for edge (i, i+1);
//! - angles in radians;
//! - a value that is mathematically undefined is never a silent NaN: it is stored
//!   as ∞ where the quantity diverges (a degenerate triangle's circumradius or
//!   aspect ratio), NaN where it has no value (curvature at a vertex of zero Voronoi
//!   area, a flat triangle's circumcentre), or the zero vector for unit vectors
//!   (normals and frames of degenerate faces, as PyMesh) — and counted in
//!   [`Computed::undefined`]. Each function's documentation says which.
//! - an attribute not defined on this kind of mesh (voxel_* on a surface,
//!   curvature on quads, dihedral angles in 2D or on hexes) is an
//!   [`AlgoError::Undefined`] naming why;
//! - parallel (rayon) and deterministic: byte-identical output for any number of
//!   threads (per-vertex sums gather over a fixed-order adjacency).

mod context;
mod convert;
mod edge;
mod face;
mod facewise;
mod formula;
mod linalg;
mod par;
mod quality;
mod registry;
mod vertex;
mod voxel;

use pymesh_core::{Attribute, Domain, Mesh};

pub use convert::{
    convert_attribute, convert_attribute_counted, remove_attribute, rename_attribute,
};
pub use formula::formula_attribute;
pub use registry::{AttributeInfo, attribute_names};

use crate::AlgoError;
use context::Context;

/// A computed attribute and the number of its elements whose value is undefined
/// (stored as ∞, NaN or a zero unit vector; see the module documentation).
#[derive(Debug, Clone, PartialEq)]
pub struct Computed {
    /// The values.
    pub attribute: Attribute,
    /// How many elements (rows) are undefined.
    pub undefined: usize,
}

pub(crate) fn computed(
    domain: Domain,
    width: usize,
    (values, undefined): (Vec<f64>, usize),
) -> Computed {
    Computed {
        attribute: Attribute::new(domain, width, values),
        undefined,
    }
}

/// Replaces a non-finite value by NaN and reports whether it did.
#[inline]
pub(crate) fn nan_unless_finite(x: &mut f64) -> bool {
    if x.is_finite() {
        false
    } else {
        *x = f64::NAN;
        true
    }
}

/// Computes the predefined attribute `name` (one of [`attribute_names`]).
///
/// # Errors
/// [`AlgoError::UnknownAttribute`] (with the closest valid name) for an unknown
/// name; [`AlgoError::Undefined`] when the attribute is not defined on this kind of
/// mesh; [`AlgoError::InvalidMesh`] when the mesh's arrays are inconsistent
/// (indices out of range, non-finite coordinates, bad strides).
pub fn compute_attribute(mesh: &Mesh, name: &str) -> Result<Computed, AlgoError> {
    let i = registry::lookup(name)?;
    Context::new(mesh)?.take(i)
}

/// Computes the predefined attribute `name` and stores it in the mesh (replacing
/// one of the same name); returns the number of undefined elements.
///
/// # Errors
/// As [`compute_attribute`].
pub fn add_attribute(mesh: &mut Mesh, name: &str) -> Result<usize, AlgoError> {
    let c = compute_attribute(mesh, name)?;
    mesh.attributes.insert(name.to_string(), c.attribute);
    Ok(c.undefined)
}

/// Computes several predefined attributes, sharing intermediate results (face
/// measures, corner angles and cotangents, Voronoi areas): `--add a,b,c` costs about
/// what its most expensive member does. One entry per distinct name, in order.
///
/// # Errors
/// As [`compute_attribute`], for the first name that fails (unknown names are found
/// before anything is computed).
pub fn compute_attributes(
    mesh: &Mesh,
    names: &[&str],
) -> Result<Vec<(String, Computed)>, AlgoError> {
    let mut idx: Vec<usize> = Vec::new();
    for n in names {
        let i = registry::lookup(n)?;
        if !idx.contains(&i) {
            idx.push(i);
        }
    }
    let taken = Context::new(mesh)?.take_some(&idx);
    idx.iter()
        .zip(taken)
        .map(|(&i, c)| Ok((attribute_names()[i].name.to_string(), c?)))
        .collect()
}

/// An attribute's name and its computation (or why it is not defined).
pub type Named = (&'static str, Result<Computed, AlgoError>);

/// As [`compute_attributes`], but each name gets its own result (a name not defined
/// on this mesh does not stop the others).
///
/// # Errors
/// An unknown name or an invalid mesh, before anything is computed.
pub fn compute_attributes_each(mesh: &Mesh, names: &[&str]) -> Result<Vec<Named>, AlgoError> {
    let mut idx: Vec<usize> = Vec::new();
    for n in names {
        let i = registry::lookup(n)?;
        if !idx.contains(&i) {
            idx.push(i);
        }
    }
    let taken = Context::new(mesh)?.take_some(&idx);
    Ok(idx
        .iter()
        .zip(taken)
        .map(|(&i, c)| (attribute_names()[i].name, c))
        .collect())
}

/// Computes every predefined attribute (PyMesh's `--all`), sharing intermediate
/// results; one entry per name of [`attribute_names`], in that order, each the
/// attribute or why it is not defined on this mesh.
pub fn compute_all(mesh: &Mesh) -> Vec<(&'static str, Result<Computed, AlgoError>)> {
    match Context::new(mesh) {
        Ok(ctx) => ctx.take_all(),
        Err(e) => attribute_names()
            .iter()
            .map(|a| (a.name, Err(e.clone())))
            .collect(),
    }
}

/// The face attributes computed by a per-face [`facewise::Kernel`], and whether
/// each is defined for triangles only.
pub(crate) fn face_kernel(name: &str) -> Option<(&'static facewise::Kernel, bool)> {
    Some(match name {
        "face_circumcenter" => (&face::CIRCUMCENTER, true),
        "face_circumradius" => (&face::CIRCUMRADIUS, true),
        "face_incircle_center" => (&face::INCIRCLE_CENTER, true),
        "face_incircle_radius" => (&face::INCIRCLE_RADIUS, true),
        "face_aspect_ratio" => (&face::ASPECT_RATIO, false),
        "face_edge_ratio" => (&face::EDGE_RATIO, false),
        "face_radius_edge_ratio" => (&face::RADIUS_EDGE_RATIO, true),
        "face_voronoi_area" => (&face::VORONOI_AREA, true),
        "face_frame" => (&face::FRAME, false),
        "face_min_angle" => (&quality::FACE_MIN_ANGLE, false),
        "face_max_angle" => (&quality::FACE_MAX_ANGLE, false),
        "face_radius_ratio" => (&quality::FACE_RADIUS_RATIO, true),
        "face_amips" => (&quality::FACE_AMIPS, true),
        "face_symmetric_dirichlet" => (&quality::FACE_SYMMETRIC_DIRICHLET, true),
        _ => return None,
    })
}

/// Computes attribute `name` in `ctx` (dependencies through `ctx.get`).
pub(crate) fn dispatch(ctx: &Context, name: &str) -> Result<Computed, AlgoError> {
    if let Some((kernel, triangles)) = face_kernel(name) {
        if triangles {
            ctx.need_triangles(name)?;
        }
        return Ok(ctx.face_kernel(kernel));
    }
    Ok(match name {
        "vertex_index" => vertex::index(ctx),
        "vertex_normal" => vertex::normal(ctx),
        "vertex_area" => vertex::area(ctx),
        "vertex_voronoi_area" => vertex::voronoi_area(ctx, name)?,
        "vertex_laplacian" => vertex::laplacian(ctx, name)?,
        "vertex_mean_curvature" => vertex::mean_curvature(ctx, name)?,
        "vertex_gaussian_curvature" => vertex::gaussian_curvature(ctx, name)?,
        "vertex_valance" => vertex::valance(ctx),
        "vertex_dihedral_angle" => vertex::dihedral_angle(ctx, name)?,
        "vertex_volume" => vertex::volume(ctx, name)?,
        "edge_squared_length" => edge::squared_length(ctx),
        "edge_length" => edge::length(ctx),
        "edge_dihedral_angle" => edge::dihedral_angle(ctx, name)?,
        "face_index" => face::index(ctx),
        "face_area" => face::area(ctx),
        "face_normal" => face::normal(ctx),
        "face_centroid" => face::centroid(ctx),
        "voxel_index" => voxel::index(ctx),
        "voxel_volume" => voxel::volume(ctx, name)?,
        "voxel_centroid" => voxel::centroid(ctx, name)?,
        "voxel_circumcenter" => voxel::circumcenter(ctx, name)?,
        "voxel_circumradius" => voxel::circumradius(ctx, name)?,
        "voxel_incenter" => voxel::incenter(ctx, name)?,
        "voxel_inradius" => voxel::inradius(ctx, name)?,
        "voxel_dihedral_angle" => voxel::dihedral_angle(ctx, name)?,
        "voxel_edge_ratio" => voxel::edge_ratio(ctx, name)?,
        "voxel_radius_edge_ratio" => voxel::radius_edge_ratio(ctx, name)?,
        "voxel_face_index" => voxel::face_index(ctx, name)?,
        "voxel_min_dihedral_angle" => quality::voxel_dihedral_extreme(ctx, name, false)?,
        "voxel_max_dihedral_angle" => quality::voxel_dihedral_extreme(ctx, name, true)?,
        "voxel_radius_ratio" => quality::voxel_radius_ratio(ctx, name)?,
        "voxel_amips" => quality::voxel_energy(ctx, name, false)?,
        "voxel_symmetric_dirichlet" => quality::voxel_energy(ctx, name, true)?,
        _ => {
            return Err(registry::lookup(name)
                .err()
                .unwrap_or_else(|| context::undefined(name, "registered but not implemented")));
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_registered_name_dispatches() {
        let mesh = Mesh::empty(3);
        let ctx = Context::new(&mesh).unwrap();
        for a in attribute_names() {
            if let Err(e) = dispatch(&ctx, a.name) {
                assert!(matches!(e, AlgoError::Undefined { .. }), "{}: {e}", a.name);
                assert!(!e.to_string().contains("not implemented"), "{}", a.name);
            }
        }
    }
}
