//! Booleans and CSG trees on the arrangement, with winding-number semantics.
//!
//! A point is inside operand `k` when its winding number with respect to operand `k`
//! is positive (so nested shells, self-overlaps and inside-out parts count as in
//! libigl's `mesh_boolean`, PyMesh's default engine). A face of the arrangement is
//! kept when the operation's result is inside on one side and outside on the other,
//! and oriented so that its normal points out of the result.

use crate::BooleanError;
use crate::prepare::Prepared;
use crate::resolve::arrange;
use crate::winding::label;
use pymesh_core::{Domain, Mesh};

/// PyMesh's boolean operations.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BooleanOp {
    Union,
    Intersection,
    Difference,
    SymmetricDifference,
}

/// A CSG tree over operand indices (PyMesh's `CSGTree`): union and intersection take
/// any number of children; difference and symmetric difference take two.
#[derive(Clone, Debug, PartialEq)]
pub enum CsgTree {
    Operand(usize),
    Union(Vec<CsgTree>),
    Intersection(Vec<CsgTree>),
    Difference(Box<CsgTree>, Box<CsgTree>),
    SymmetricDifference(Box<CsgTree>, Box<CsgTree>),
}

impl CsgTree {
    /// Whether a point with these per-operand "inside" flags is inside the tree.
    pub fn inside(&self, inside: &[bool]) -> bool {
        match self {
            CsgTree::Operand(k) => inside.get(*k).copied().unwrap_or(false),
            CsgTree::Union(c) => c.iter().any(|t| t.inside(inside)),
            CsgTree::Intersection(c) => !c.is_empty() && c.iter().all(|t| t.inside(inside)),
            CsgTree::Difference(a, b) => a.inside(inside) && !b.inside(inside),
            CsgTree::SymmetricDifference(a, b) => a.inside(inside) != b.inside(inside),
        }
    }

    /// The tree of a binary operation on operands 0 and 1.
    pub fn binary(op: BooleanOp) -> CsgTree {
        let (a, b) = (CsgTree::Operand(0), CsgTree::Operand(1));
        match op {
            BooleanOp::Union => CsgTree::Union(vec![a, b]),
            BooleanOp::Intersection => CsgTree::Intersection(vec![a, b]),
            BooleanOp::Difference => CsgTree::Difference(Box::new(a), Box::new(b)),
            BooleanOp::SymmetricDifference => {
                CsgTree::SymmetricDifference(Box::new(a), Box::new(b))
            }
        }
    }
}

/// What a boolean reports.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct BooleanInfo {
    pub num_intersecting_pairs: usize,
    pub num_new_vertices: usize,
    pub num_degenerate_faces_removed: usize,
    pub rounding: crate::resolve::RoundingInfo,
}

/// `a op b`, PyMesh's `boolean(mesh_1, mesh_2, operation)`: output attributes `source`
/// (0 for a face of `a`, 1 for `b`) and `source_face` (index into the concatenation
/// of `a`'s and `b`'s faces).
pub fn boolean(a: &Mesh, b: &Mesh, op: BooleanOp) -> Result<(Mesh, BooleanInfo), BooleanError> {
    csg(&[a, b], &CsgTree::binary(op))
}

/// Evaluates a CSG tree over `operands` in one arrangement. Attributes as in
/// [`boolean`], with `source` the operand index.
pub fn csg(operands: &[&Mesh], tree: &CsgTree) -> Result<(Mesh, BooleanInfo), BooleanError> {
    let mut all = Mesh::empty(3);
    all.vertex_per_face = 3;
    let mut operand_of_input = Vec::new();
    for (k, m) in operands.iter().enumerate() {
        if m.dim != 3 {
            return Err(BooleanError::NotThreeD(m.dim));
        }
        if m.num_faces() > 0 && m.vertex_per_face != 3 {
            return Err(BooleanError::NotTriangles(m.vertex_per_face));
        }
        let off = all.num_vertices() as u32;
        all.vertices.extend_from_slice(&m.vertices);
        all.faces.extend(m.faces.iter().map(|&v| v + off));
        operand_of_input.extend(std::iter::repeat_n(k as u32, m.num_faces()));
    }
    let prep = Prepared::new(&all)?;
    let arr = arrange(&prep)?;
    let input_face = |f: usize| prep.original[arr.sources[f] as usize];
    let operand: Vec<u32> = prep
        .original
        .iter()
        .map(|&i| operand_of_input[i as usize])
        .collect();
    let labels = label(&arr, &operand, operands.len())?;
    let inside = |w: &[i32]| tree.inside(&w.iter().map(|&x| x > 0).collect::<Vec<_>>());
    let mut kept: Vec<[u32; 3]> = Vec::new();
    let mut kept_src: Vec<u32> = Vec::new();
    for g in 0..labels.num_groups() {
        let members = labels.group(g);
        let (fin, bin) = (inside(labels.front(g)), inside(labels.back(g)));
        if fin == bin {
            continue;
        }
        let rep = arr.faces[members[0] as usize];
        // Normal out of the result: the representative's when its back is inside.
        let t = if bin { rep } else { [rep[0], rep[2], rep[1]] };
        let matches = |f: u32| {
            let u = arr.faces[f as usize];
            (0..3).any(|i| u[i] == t[0] && u[(i + 1) % 3] == t[1])
        };
        let src = members
            .iter()
            .copied()
            .find(|&f| matches(f))
            .unwrap_or(members[0]);
        kept.push(t);
        kept_src.push(src);
    }
    let (mut mesh, rounding) = arr.to_mesh(&kept, |i| input_face(kept_src[i] as usize));
    // PyMesh's names: `source_face` into the concatenated inputs, `source` the operand.
    if let Some(a) = mesh.attributes.remove("face_sources") {
        let src: Vec<f64> = a
            .values
            .iter()
            .map(|&f| f64::from(operand_of_input[f as usize]))
            .collect();
        let _ = mesh.set_attribute("source_face", Domain::Face, 1, a.values);
        let _ = mesh.set_attribute("source", Domain::Face, 1, src);
    }
    Ok((
        mesh,
        BooleanInfo {
            num_intersecting_pairs: arr.num_pairs,
            num_new_vertices: rounding.num_new_vertices,
            rounding,
            num_degenerate_faces_removed: prep.degenerate.len(),
        },
    ))
}
