//! `fix_mesh`: PyMesh's `fix_mesh.py` pipeline (anchor §8.1), step by step, with
//! what each step did.
//!
//! 1. target length L = bbox diagonal × 1e-2 (low), 5e-3 (normal) or 2.5e-3 (high);
//! 2. remove degenerated triangles (100 iterations);
//! 3. split edges longer than L;
//! 4. up to 10 rounds, until the vertex count stops changing: collapse edges of at
//!    most 1e-6, collapse edges of at most L preserving features, remove obtuse
//!    triangles above 150° (100 iterations);
//! 5. resolve self-intersections and 7. keep the outer hull: these need the exact
//!    arrangement engine, which pymesh does not have yet; they are listed as skipped;
//! 6. and 8. remove duplicated faces;
//! 9. remove obtuse triangles above 179° (5 iterations);
//! 10. remove isolated vertices.

use pymesh_core::Mesh;

use super::{CollapseParams, collapse_short_edges};
use crate::AlgoError;
use crate::remesh::split_long_edges;

/// How fine the result is: the target edge length as a fraction of the bbox
/// diagonal.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Detail {
    /// 1e-2 of the diagonal.
    Low,
    /// 5e-3.
    Normal,
    /// 2.5e-3.
    High,
}

impl Detail {
    /// The fraction of the bbox diagonal.
    pub fn fraction(self) -> f64 {
        match self {
            Detail::Low => 1e-2,
            Detail::Normal => 5e-3,
            Detail::High => 2.5e-3,
        }
    }
}

/// One step of the pipeline and the mesh it left.
#[derive(Debug, Clone, PartialEq)]
pub struct FixStep {
    /// PyMesh's function name.
    pub name: &'static str,
    /// Round of step 4 (0 outside it).
    pub round: usize,
    /// Counts after the step.
    pub num_vertices: usize,
    /// Faces after the step.
    pub num_faces: usize,
    /// What the step reports (e.g. `num_edge_collapsed`), as (key, value).
    pub counts: Vec<(&'static str, usize)>,
}

/// What [`fix_mesh`] did.
#[derive(Debug, Clone, PartialEq)]
pub struct FixInfo {
    /// The target edge length.
    pub target_length: f64,
    /// Every step, in order.
    pub steps: Vec<FixStep>,
    /// Steps of fix_mesh.py not run, with why.
    pub skipped: Vec<(&'static str, &'static str)>,
}

/// Runs the pipeline of the module doc on a triangle mesh.
///
/// # Errors
/// [`AlgoError::InvalidMesh`] for a mesh without triangles or with quads; errors
/// of the steps (none are expected for a valid mesh).
pub fn fix_mesh(mesh: &Mesh, detail: Detail) -> Result<(Mesh, FixInfo), AlgoError> {
    if mesh.vertex_per_face != 3 || mesh.faces.is_empty() {
        return Err(AlgoError::InvalidMesh(
            "fix_mesh needs a triangle mesh with faces (use quad-to-tri first)".into(),
        ));
    }
    let diagonal = match mesh.bbox() {
        Some((lo, hi)) => lo
            .iter()
            .zip(&hi)
            .map(|(a, b)| (b - a) * (b - a))
            .sum::<f64>()
            .sqrt(),
        None => 0.0,
    };
    let target = diagonal * detail.fraction();
    let mut info = FixInfo {
        target_length: target,
        steps: Vec::new(),
        skipped: vec![
            (
                "resolve_self_intersection",
                "needs the exact arrangement engine (not built yet)",
            ),
            (
                "compute_outer_hull",
                "needs the exact arrangement engine (not built yet)",
            ),
        ],
    };
    let mut m = mesh.clone();
    let step = |info: &mut FixInfo, name, round, m: &Mesh, counts| {
        info.steps.push(FixStep {
            name,
            round,
            num_vertices: m.num_vertices(),
            num_faces: m.num_faces(),
            counts,
        });
    };

    let (next, d) = super::remove_degenerated_triangles(&m, 100)?;
    m = next;
    step(
        &mut info,
        "remove_degenerated_triangles",
        0,
        &m,
        vec![("num_degenerate_left", d.num_degenerate_left)],
    );
    if target > 0.0 {
        let (next, _) = split_long_edges(&m, target)?;
        m = next;
        step(&mut info, "split_long_edges", 0, &m, vec![]);
    }
    for round in 1..=10 {
        let before = m.num_vertices();
        let (next, c) = collapse_short_edges(
            &m,
            &CollapseParams {
                abs_threshold: 1e-6,
                ..CollapseParams::default()
            },
        )?;
        m = next;
        step(
            &mut info,
            "collapse_short_edges",
            round,
            &m,
            vec![("num_edge_collapsed", c.num_edge_collapsed)],
        );
        let (next, c) = collapse_short_edges(
            &m,
            &CollapseParams {
                abs_threshold: target,
                preserve_feature: true,
                ..CollapseParams::default()
            },
        )?;
        m = next;
        step(
            &mut info,
            "collapse_short_edges",
            round,
            &m,
            vec![
                ("num_edge_collapsed", c.num_edge_collapsed),
                ("num_short_edges_left", c.num_short_edges_left),
            ],
        );
        let (next, o) = super::remove_obtuse_triangles(&m, 150.0, 100)?;
        m = next;
        step(
            &mut info,
            "remove_obtuse_triangles",
            round,
            &m,
            vec![("num_triangle_split", o.num_triangle_split)],
        );
        if m.num_vertices() == before {
            break;
        }
    }
    let (next, _) = super::remove_duplicated_faces(&m, false);
    m = next;
    step(&mut info, "remove_duplicated_faces", 0, &m, vec![]);
    let (next, o) = super::remove_obtuse_triangles(&m, 179.0, 5)?;
    m = next;
    step(
        &mut info,
        "remove_obtuse_triangles",
        0,
        &m,
        vec![("num_triangle_split", o.num_triangle_split)],
    );
    let (next, r) = super::remove_isolated_vertices(&m);
    m = next;
    step(
        &mut info,
        "remove_isolated_vertices",
        0,
        &m,
        vec![("num_vertex_removed", r.num_vertex_removed)],
    );
    // The collapse's bookkeeping attribute is not the input's.
    m.attributes.remove("face_sources");
    Ok((m, info))
}
