//! Exact convex hulls in 2D and 3D: PyMesh's `convex_hull`.
//!
//! [`convex_hull`] takes `n × dim` coordinates (flat, row-major, `dim` 2 or 3) and returns
//! the [`Hull`]: its vertices (the *extreme* points of the input, a subset of it), its
//! triangles, and `source_vertex` (the input index of each output vertex), PyMesh's
//! attribute of that name.
//!
//! # Method
//! - 3D: quickhull (Barber, Dobkin, Huhdanpaa 1996, "The Quickhull algorithm for convex
//!   hulls", ACM TOMS 22(4)) with one outside set per face, after an Akl–Toussaint prefilter
//!   (Akl, Toussaint 1978, "A fast convex hull algorithm", IPL 7(5)): the extreme points in
//!   26 directions span a polytope, and the points strictly inside it are dropped (in
//!   parallel) before quickhull sees them.
//! - 2D (and 3D input that is exactly coplanar): Andrew's monotone chain (Andrew 1979,
//!   "Another efficient algorithm for convex hulls in two dimensions", IPL 9(5)).
//!
//! # Exactness
//! Every decision — visibility of a face, coplanarity, collinearity, the prefilter's
//! "strictly inside" — is an exact predicate of the input doubles (`pymesh_predicates`,
//! Shewchuk's adaptive orient2d/orient3d). A float evaluation of each plane decides first
//! when it is farther from zero than a static error bound (`filter`), which is proven for
//! the translated coordinates, so it never decides differently from the exact sign. No
//! epsilon, no joggle: points exactly on a facet or an edge of the hull are not hull
//! vertices, duplicates appear once (the smallest input index), and coplanar facets are
//! merged and re-triangulated from their corners (a fan, so a flat facet of k corners gives
//! k − 2 triangles).
//!
//! # Degenerate inputs
//! - 3D, all points exactly coplanar (not collinear): the convex polygon in their plane,
//!   fan-triangulated, one-sided; the triangles' normals point to the positive side of the
//!   coordinate axis most aligned with the plane's normal (+z for a plane z = c).
//!   [`Degeneracy::Coplanar`].
//! - All points exactly collinear: the two end points, one segment, no triangles.
//!   [`Degeneracy::Collinear`].
//! - All points identical: one vertex. [`Degeneracy::Point`].
//!
//! # Output order (deterministic; the same for any number of threads)
//! - 3D (full-dimensional): vertices in input order (as scipy's `ConvexHull.vertices`);
//!   triangles oriented outward (counter-clockwise seen from outside).
//! - 2D and coplanar 3D: vertices in counter-clockwise order from the lexicographically
//!   smallest point (as scipy's 2D `vertices`); triangles a fan from vertex 0;
//!   `segments` the polygon's edges `(i, i + 1)`.

mod facets;
mod filter;
pub mod minkowski;
mod planar;
mod prefilter;
mod quickhull;
#[cfg(test)]
mod tests;

use pymesh_core::{Domain, Mesh};

/// What kind of set the input points span.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Degeneracy {
    /// Full-dimensional (a polygon in 2D, a polytope in 3D).
    None,
    /// 3D input whose points all lie in one plane: a one-sided polygon.
    Coplanar,
    /// All points on one line: two end points and one segment.
    Collinear,
    /// All points identical: one vertex.
    Point,
}

impl Degeneracy {
    /// The report's spelling: `none`, `coplanar`, `collinear`, `point`.
    pub fn name(self) -> &'static str {
        match self {
            Degeneracy::None => "none",
            Degeneracy::Coplanar => "coplanar",
            Degeneracy::Collinear => "collinear",
            Degeneracy::Point => "point",
        }
    }
}

/// A convex hull.
///
/// Shapes (flat, row-major):
/// - `vertices`: #V × `dim`, copied from the input;
/// - `faces`: #F × 3 triangles (indices into `vertices`);
/// - `segments`: #S × 2 boundary edges (2D and coplanar 3D: the polygon's #V edges;
///   collinear: one segment; 3D full-dimensional: empty);
/// - `source_vertex`: #V input indices.
#[derive(Debug, Clone, PartialEq)]
pub struct Hull {
    /// 2 or 3, as the input.
    pub dim: usize,
    /// #V × dim coordinates.
    pub vertices: Vec<f64>,
    /// #F × 3 vertex indices, outward (3D) or counter-clockwise (2D).
    pub faces: Vec<u32>,
    /// #S × 2 vertex indices.
    pub segments: Vec<u32>,
    /// #V input point indices.
    pub source_vertex: Vec<u32>,
    /// What the input spans.
    pub degeneracy: Degeneracy,
    /// Planar facets of a 3D hull before triangulation (coplanar triangles merged); 1
    /// for a coplanar input, 0 for lower-dimensional ones and in 2D.
    pub num_facets: usize,
}

impl Hull {
    /// Number of vertices.
    pub fn num_vertices(&self) -> usize {
        self.source_vertex.len()
    }

    /// Number of triangles.
    pub fn num_faces(&self) -> usize {
        self.faces.len() / 3
    }

    /// The hull as a triangle mesh of the input's dimension, with the vertex attribute
    /// `source_vertex` (PyMesh's output of `convex_hull`).
    pub fn to_mesh(&self) -> Mesh {
        self.clone().into_mesh()
    }

    /// As [`Self::to_mesh`], without copying the arrays.
    pub fn into_mesh(self) -> Mesh {
        let src = self.source_vertex.iter().map(|&i| f64::from(i)).collect();
        let mut mesh = Mesh {
            vertices: self.vertices,
            faces: self.faces,
            ..Mesh::empty(self.dim)
        };
        mesh.set_attribute("source_vertex", Domain::Vertex, 1, src)
            .expect("one source per vertex");
        mesh
    }
}

/// Why a hull cannot be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum HullError {
    /// `dim` is not 2 or 3.
    #[error("convex hulls are computed in 2D or 3D, not {0}D")]
    Dimension(usize),
    /// The coordinate array is not a whole number of points.
    #[error("{len} coordinates are not a whole number of {dim}D points")]
    Length {
        /// Number of coordinates given.
        len: usize,
        /// The dimension.
        dim: usize,
    },
    /// No points.
    #[error("no points: the convex hull of nothing is empty")]
    Empty,
    /// More points than 32-bit indices can name.
    #[error("{0} points: at most 4294967295 are supported")]
    TooMany(usize),
    /// A coordinate is NaN or infinite.
    #[error("point {index} has a non-finite coordinate")]
    NonFinite {
        /// Input index of the point.
        index: usize,
    },
    /// An invariant of the construction failed (a bug: please report the input).
    #[error("internal error: {0}")]
    Internal(&'static str),
}

/// The convex hull of `points` (`n × dim`, flat, row-major; `dim` 2 or 3).
///
/// See the [module documentation](self) for the method, the degenerate cases and the
/// output order.
///
/// # Errors
/// [`HullError::Dimension`], [`HullError::Length`], [`HullError::Empty`],
/// [`HullError::TooMany`], [`HullError::NonFinite`] for bad input;
/// [`HullError::Internal`] if an invariant breaks (never expected).
pub fn convex_hull(points: &[f64], dim: usize) -> Result<Hull, HullError> {
    if dim != 2 && dim != 3 {
        return Err(HullError::Dimension(dim));
    }
    if !points.len().is_multiple_of(dim) {
        return Err(HullError::Length {
            len: points.len(),
            dim,
        });
    }
    let n = points.len() / dim;
    if n == 0 {
        return Err(HullError::Empty);
    }
    if n > u32::MAX as usize {
        return Err(HullError::TooMany(n));
    }
    if points.iter().any(|x| !x.is_finite()) {
        let bad = points.iter().position(|x| !x.is_finite()).unwrap_or(0);
        return Err(HullError::NonFinite { index: bad / dim });
    }
    let scaled = rescaled(points);
    let work = scaled.as_deref().unwrap_or(points);
    let mut hull = if dim == 2 {
        let pts: Vec<[f64; 2]> = work.chunks_exact(2).map(|p| [p[0], p[1]]).collect();
        planar::hull_2d(&pts)
    } else {
        hull_3d(work)?
    };
    if scaled.is_some() {
        hull.vertices = (hull.source_vertex.iter())
            .flat_map(|&i| &points[dim * i as usize..dim * (i as usize + 1)])
            .copied()
            .collect();
    }
    Ok(hull)
}

/// The points scaled by a power of two that brings the largest |coordinate| to [1, 2),
/// when it is below 2⁻²⁵⁶ or above 2²⁵⁶ (where the predicates' products would underflow
/// or overflow) and every scaled coordinate is exact (normal or zero); scaling by a power
/// of two changes no orientation.
fn rescaled(points: &[f64]) -> Option<Vec<f64>> {
    let m = points.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let (lo, hi) = (2f64.powi(-256), 2f64.powi(256));
    if m == 0.0 || (lo..=hi).contains(&m) {
        return None;
    }
    let e = -(m.log2().floor() as i32);
    let (a, b) = (e / 2, e - e / 2);
    let (sa, sb) = (2f64.powi(a), 2f64.powi(b));
    let ok = |x: f64| x.is_normal() && x.is_finite();
    points
        .iter()
        .map(|&x| {
            let y = x * sa;
            let z = y * sb;
            (x == 0.0 || (ok(y) && ok(z))).then_some(z)
        })
        .collect()
}

/// From this many points on, quickhull works in Morton order (cache locality).
const MORTON_MIN: usize = 20_000;

fn hull_3d(points: &[f64]) -> Result<Hull, HullError> {
    let frame = filter::Frame::of(points);
    let ids = prefilter::survivors(points, &frame)?;
    let mut pts = filter::Points::gather(points, ids, &frame);
    if pts.len() >= MORTON_MIN {
        pts = pts.morton_sorted(&frame);
    }
    match quickhull::initial_simplex(&pts) {
        quickhull::Start::Simplex(s) => {
            let faces = quickhull::quickhull(&pts, s)?;
            let (tris, num_facets) = facets::merge_coplanar(&pts, &faces)?;
            Ok(facets::assemble(points, &pts, &tris, num_facets))
        }
        quickhull::Start::Coplanar(a, b, c) => Ok(planar::hull_coplanar(&pts, [a, b, c])),
        quickhull::Start::Collinear => Ok(planar::hull_collinear(points, &pts.ids, 3)),
        quickhull::Start::Point => Ok(planar::single_point(points, pts.ids[0], 3)),
    }
}
