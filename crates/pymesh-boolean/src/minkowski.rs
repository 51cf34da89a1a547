//! Minkowski sum of a solid with a polyline (PyMesh's `minkowski_sum`), through the
//! exact arrangement.
//!
//! `M ⊕ [p, q] = (M + p) ∪ ⋃ prism(f, p, q)` over the faces `f` of `∂M` whose outward
//! normal `n` has `n · (q − p) > 0`: a point `x + p + t(q − p)` (`x ∈ M`) outside
//! `M + p` is reached from `x + p` by leaving `M + p` through such a face. A polyline
//! is the union over its segments. All pieces are closed, outward-oriented solids, so
//! the sum is the region of positive winding number of their concatenation: one
//! self-union on the arrangement, exact for the translated copies (whose coordinates,
//! `v + p`, are rounded to doubles like any output).

use crate::BooleanError;
use crate::boolean::{BooleanInfo, CsgTree, csg};
use pymesh_core::Mesh;
use pymesh_core::topology::surface_checks;
use pymesh_predicates::orient3d;

/// What [`minkowski_sum`] reports.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MinkowskiInfo {
    /// Prisms swept by the faces facing each segment's direction.
    pub num_prisms: usize,
    /// Faces whose prism is thinner than rounding can resolve (the face almost
    /// parallel to the segment): their sweep is below one ulp thick and left out.
    pub num_thin_prisms_skipped: usize,
    /// Whether the input was inside-out and used flipped.
    pub flipped_input: bool,
    pub boolean: BooleanInfo,
}

/// Errors of [`minkowski_sum`] beyond the arrangement's own.
fn closed_solid(mesh: &Mesh) -> Result<(), BooleanError> {
    if mesh.dim != 3 {
        return Err(BooleanError::NotThreeD(mesh.dim));
    }
    if mesh.num_faces() > 0 && mesh.vertex_per_face != 3 {
        return Err(BooleanError::NotTriangles(mesh.vertex_per_face));
    }
    let c = surface_checks(mesh);
    if !c.closed || mesh.num_faces() == 0 {
        return Err(BooleanError::NotClosed(c.num_boundary_edges));
    }
    Ok(())
}

/// `mesh ⊕ path`: `mesh` a closed triangle mesh (`#V × 3` vertices), `path` the
/// polyline's nodes in order (`#P × 3`; one node translates). Output attributes as
/// [`csg`]'s (`source_face` indexes the concatenated pieces). Errors: an empty path,
/// a mesh that is not closed 3D triangles.
pub fn minkowski_sum(
    mesh: &Mesh,
    path: &[[f64; 3]],
) -> Result<(Mesh, MinkowskiInfo), BooleanError> {
    closed_solid(mesh)?;
    if path.is_empty() {
        return Err(BooleanError::EmptyPath);
    }
    let nv = mesh.num_vertices();
    let mut faces: Vec<[u32; 3]> = (0..mesh.num_faces())
        .map(|f| {
            let t = mesh.face(f);
            [t[0], t[1], t[2]]
        })
        .collect();
    // Orientation from the signed volume: outward normals are assumed below.
    let vol: f64 = faces
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|v| mesh.point3(v as usize));
            a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
                + a[2] * (b[0] * c[1] - b[1] * c[0])
        })
        .sum();
    let flipped_input = vol < 0.0;
    if flipped_input {
        for t in &mut faces {
            t.swap(1, 2);
        }
    }
    // Copies of the vertices at every node: vertex v at node i is i·nv + v.
    let mut soup = Mesh::empty(3);
    soup.vertex_per_face = 3;
    soup.vertices.reserve(3 * nv * path.len());
    for p in path {
        for v in 0..nv {
            let x = mesh.point3(v);
            soup.vertices
                .extend([x[0] + p[0], x[1] + p[1], x[2] + p[2]]);
        }
    }
    let at = |i: usize, v: u32| (i * nv) as u32 + v;
    let point = |soup: &Mesh, i: usize, v: u32| soup.point3(at(i, v) as usize);
    for i in 0..path.len() {
        for t in &faces {
            soup.faces.extend(t.map(|v| at(i, v)));
        }
    }
    let mut info = MinkowskiInfo {
        flipped_input,
        ..Default::default()
    };
    let mut prisms: Vec<u32> = Vec::new();
    for i in 0..path.len().saturating_sub(1) {
        let j = i + 1;
        for t in &faces {
            let bottom = t.map(|v| point(&soup, i, v));
            let top = t.map(|v| point(&soup, j, v));
            // The face must face the segment's direction, and its swept prism must be
            // resolvable: every top corner in front of the bottom cap, every bottom
            // corner behind the top cap, decided exactly on the rounded copies.
            let ahead = top
                .iter()
                .all(|&x| orient3d(bottom[0], bottom[1], bottom[2], x) > 0);
            let behind = bottom
                .iter()
                .all(|&x| orient3d(top[0], top[1], top[2], x) < 0);
            if !(ahead && behind) {
                let facing = top
                    .iter()
                    .any(|&x| orient3d(bottom[0], bottom[1], bottom[2], x) > 0);
                if facing && path[i] != path[j] {
                    info.num_thin_prisms_skipped += 1;
                }
                continue;
            }
            info.num_prisms += 1;
            let [a, b, c] = *t;
            let (ai, bi, ci) = (at(i, a), at(i, b), at(i, c));
            let (aj, bj, cj) = (at(j, a), at(j, b), at(j, c));
            // Bottom cap reversed, top cap as the face, a quad (two triangles) per edge.
            prisms.extend([ai, ci, bi, aj, bj, cj]);
            for (u, w) in [(a, b), (b, c), (c, a)] {
                let (ui, wi, uj, wj) = (at(i, u), at(i, w), at(j, u), at(j, w));
                // The rounded quad is not planar: split it along the diagonal from the
                // lower vertex's bottom copy, so the neighbouring prism, which runs the
                // edge the other way, splits it the same way and the two cancel exactly.
                if u < w {
                    prisms.extend([ui, wi, wj, ui, wj, uj]);
                } else {
                    prisms.extend([ui, wi, uj, wi, wj, uj]);
                }
            }
        }
    }
    soup.faces.extend(prisms);
    let (out, b) = csg(&[&soup], &CsgTree::Operand(0))?;
    info.boolean = b;
    Ok((out, info))
}
