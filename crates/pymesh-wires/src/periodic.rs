//! `Inflator.inflate_periodic`: the inflation of a periodic unit cell, clipped to the
//! cell (reference pymesh-anchor.md §4.3).
//!
//! 1. Check the cell: 3D, a box of positive size, and no edge lying in a face of the cell
//!    (such an edge is shared with the neighbouring cell: its pipe would be cut in half
//!    lengthwise by the cell box — PyMesh's `invalid.wire` has 96 of them).
//! 2. Phantom network (PyMesh's PhantomMeshGenerator): the cell tiled 3×3×3 about itself,
//!    vertices merged, then only the vertices inside the centre cell and two rings of
//!    neighbours along edges kept, so the joints and pipes crossing the cell faces are
//!    those of the infinite lattice.
//! 3. Inflate the phantom ([`crate::inflate`], refinement included), then intersect it with
//!    the cell box exactly (`pymesh_boolean::boolean`), so the cut faces lie exactly in
//!    the box faces.
//!
//! Output: a closed mesh inside the cell box, `source_wire_id` = ±(id + 1) of the cell's
//! vertex / edge a face comes from, 0 for faces on the box.

use pymesh_boolean::{BooleanOp, boolean};
use pymesh_core::{Domain, Mesh};

use crate::WireError;
use crate::inflate::{InflateInfo, InflateOptions, Thickness, inflate};
use crate::network::Network;
use crate::tile::{bbox_cells, tile};

/// Relative tolerance (of the cell size) for "on a cell face".
const FACE_TOL: f64 = 1e-9;

/// What [`inflate_periodic`] did.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PeriodicInfo {
    /// The phantom network's size.
    pub phantom_vertices: usize,
    /// The phantom network's edges.
    pub phantom_edges: usize,
    /// The phantom inflation.
    pub inflate: InflateInfo,
    /// Faces of the clipped mesh lying on the cell box.
    pub num_boundary_faces: usize,
}

/// Checks that `cell` can be inflated periodically (step 1).
///
/// # Errors
/// [`WireError::NotPeriodic`] with the reason.
pub fn check_periodic(cell: &Network) -> Result<(), WireError> {
    if cell.dim != 3 {
        return Err(WireError::NotPeriodic(
            "periodic inflation needs a 3D unit cell".into(),
        ));
    }
    let Some((lo, hi)) = cell.bbox() else {
        return Err(WireError::NotPeriodic("the cell has no vertices".into()));
    };
    let axes = ["x", "y", "z"];
    for a in 0..3 {
        if hi[a] <= lo[a] {
            return Err(WireError::NotPeriodic(format!(
                "the cell is flat along {}",
                axes[a]
            )));
        }
    }
    let mut bad = Vec::new();
    for e in 0..cell.num_edges() {
        let [u, v] = cell.edge(e);
        let (p, q) = (cell.point(u), cell.point(v));
        for a in 0..3 {
            let tol = FACE_TOL * (hi[a] - lo[a]);
            for (side, x) in [("min", lo[a]), ("max", hi[a])] {
                if (p[a] - x).abs() <= tol && (q[a] - x).abs() <= tol {
                    bad.push((e, axes[a], side, x));
                }
            }
        }
    }
    if let Some(&(e, ax, side, x)) = bad.first() {
        return Err(WireError::NotPeriodic(format!(
            "{} edge(s) lie in a face of the cell, e.g. edge {e} in {ax} = {x} (the {side} \
             face); an edge on the cell boundary is shared with the neighbouring cell and \
             cannot be clipped to one cell",
            bad.len()
        )));
    }
    Ok(())
}

/// Inflates the periodic cell `cell` and clips it to its bounding box.
///
/// # Errors
/// [`WireError::NotPeriodic`] from [`check_periodic`]; errors of [`inflate`] and the tiler;
/// [`WireError::Internal`] if the exact clip fails.
pub fn inflate_periodic(
    cell: &Network,
    t: &Thickness,
    o: &InflateOptions,
) -> Result<(Mesh, PeriodicInfo), WireError> {
    cell.validate()?;
    check_periodic(cell)?;
    let (lo, hi) = cell.bbox().expect("checked");
    // Carry each vertex's and edge's cell index and thickness through the tiling.
    let mut c = cell.clone();
    c.attributes.clear();
    let ids_v: Vec<f64> = (0..c.num_vertices()).map(|i| i as f64).collect();
    let ids_e: Vec<f64> = (0..c.num_edges()).map(|i| i as f64).collect();
    c.set_attribute("source_vertex", true, 1, ids_v)?;
    c.set_attribute("source_edge", false, 1, ids_e)?;
    match t {
        Thickness::PerVertex(v) => c.set_attribute("t", true, 1, v.clone())?,
        Thickness::PerEdge(v) => c.set_attribute("t", false, 1, v.clone())?,
        Thickness::Uniform(_) => {}
    }
    let size: Vec<f64> = (0..3).map(|a| hi[a] - lo[a]).collect();
    let big_lo: Vec<f64> = (0..3).map(|a| lo[a] - size[a]).collect();
    let big_hi: Vec<f64> = (0..3).map(|a| hi[a] + size[a]).collect();
    let cells = bbox_cells(&big_lo, &big_hi, &[3, 3, 3])?;
    let (mut ph, _) = tile(std::slice::from_ref(&c), &[None], &cells)?;
    // Keep the centre cell's vertices and two rings of neighbours.
    let nv = ph.num_vertices();
    let mut keep: Vec<bool> = (0..nv)
        .map(|i| {
            let p = ph.point(i);
            (0..3).all(|a| {
                let tol = 1e-6 * size[a];
                p[a] >= lo[a] - tol && p[a] <= hi[a] + tol
            })
        })
        .collect();
    for _ in 0..2 {
        let mut next = keep.clone();
        for e in ph.edges.chunks_exact(2) {
            let (a, b) = (e[0] as usize, e[1] as usize);
            if keep[a] || keep[b] {
                next[a] = true;
                next[b] = true;
            }
        }
        keep = next;
    }
    ph.filter_vertices(&keep)?;
    let used = ph.used_vertices();
    ph.filter_vertices(&used)?;
    let pt = match t {
        Thickness::Uniform(x) => Thickness::Uniform(*x),
        Thickness::PerVertex(_) => {
            Thickness::PerVertex(ph.attribute("t").expect("tiled").values.clone())
        }
        Thickness::PerEdge(_) => {
            Thickness::PerEdge(ph.attribute("t").expect("tiled").values.clone())
        }
    };
    let (mesh, inflate_info) = inflate(&ph, &pt, o)?;
    let bx = box_mesh(&lo, &hi);
    let (mut out, _) = boolean(&mesh, &bx, BooleanOp::Intersection)
        .map_err(|e| WireError::Internal(format!("clipping to the cell: {e}")))?;
    // Face sources back to the cell's ids.
    let src_face = out
        .attribute("source_face")
        .map(|a| a.values.clone())
        .unwrap_or_default();
    let mesh_src = &mesh
        .attribute("source_wire_id")
        .expect("inflate sets it")
        .values;
    let sv = &ph.attribute("source_vertex").expect("tiled").values;
    let se = &ph.attribute("source_edge").expect("tiled").values;
    let nmf = mesh.num_faces();
    let mut boundary = 0;
    let src: Vec<f64> = src_face
        .iter()
        .map(|&f| {
            let f = f as usize;
            if f >= nmf {
                boundary += 1;
                return 0.0;
            }
            let s = mesh_src[f];
            if s > 0.0 {
                sv[s as usize - 1] + 1.0
            } else {
                -(se[(-s) as usize - 1] + 1.0)
            }
        })
        .collect();
    out.attributes.clear();
    if src.len() == out.num_faces() {
        out.set_attribute("source_wire_id", Domain::Face, 1, src)
            .map_err(|e| WireError::Internal(e.to_string()))?;
    }
    Ok((
        out,
        PeriodicInfo {
            phantom_vertices: ph.num_vertices(),
            phantom_edges: ph.num_edges(),
            inflate: inflate_info,
            num_boundary_faces: boundary,
        },
    ))
}

/// The closed box [lo, hi] as 12 outward triangles.
fn box_mesh(lo: &[f64], hi: &[f64]) -> Mesh {
    let mut m = Mesh::empty(3);
    for i in 0..8 {
        m.vertices.extend_from_slice(&[
            if i & 1 == 0 { lo[0] } else { hi[0] },
            if i & 2 == 0 { lo[1] } else { hi[1] },
            if i & 4 == 0 { lo[2] } else { hi[2] },
        ]);
    }
    m.faces = vec![
        0, 2, 1, 1, 2, 3, // z = lo
        4, 5, 6, 5, 7, 6, // z = hi
        0, 1, 4, 1, 5, 4, // y = lo
        2, 6, 3, 3, 6, 7, // y = hi
        0, 4, 2, 2, 4, 6, // x = lo
        1, 3, 5, 3, 7, 5, // x = hi
    ];
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn box_is_closed_and_outward() {
        let m = box_mesh(&[0.0; 3], &[1.0, 2.0, 3.0]);
        assert!((pymesh_core::geometry::enclosed_volume(&m) - 6.0).abs() < 1e-12);
    }

    #[test]
    fn an_edge_in_a_cell_face_is_rejected() {
        let n = Network::new(
            3,
            vec![0., 0., 0., 1., 0., 0., 0.5, 0.5, 0.5, 1., 1., 1.],
            vec![0, 1, 1, 2, 2, 3],
        )
        .unwrap();
        let e = check_periodic(&n).unwrap_err().to_string();
        assert!(e.contains("edge 0"), "{e}");
    }
}
