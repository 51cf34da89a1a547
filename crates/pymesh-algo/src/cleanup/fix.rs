//! `fix_mesh`: PyMesh's `fix_mesh.py` pipeline (anchor §8.1), step by step, with
//! what each step did.
//!
//! 1. target length L = bbox diagonal × 1e-2 (low), 5e-3 (normal) or 2.5e-3 (high);
//! 2. remove degenerated triangles (100 iterations);
//! 3. split edges longer than L;
//! 4. up to 10 rounds, until the vertex count stops changing: collapse edges of at
//!    most 1e-6, collapse edges of at most L preserving features, remove obtuse
//!    triangles above 150° (100 iterations);
//! 5. resolve self-intersections: through [`FixHooks::resolve_self_intersection`]
//!    (the arrangement engine lives in `pymesh-boolean`, which the caller passes in),
//!    run when it finds intersecting faces; skipped (and listed) without the hook;
//! 7. keep the outer hull: through [`FixHooks::compute_outer_hull`] (also the
//!    arrangement engine's), skipped (and listed) without the hook;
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

/// What [`fix_mesh_with`] may call that this crate does not have.
#[derive(Default)]
pub struct FixHooks<'a> {
    /// Resolves the self-intersections of a mesh: `(resolved mesh, number of
    /// intersecting pairs found)`; the mesh is returned unchanged when there are none.
    #[allow(clippy::type_complexity)]
    pub resolve_self_intersection:
        Option<&'a (dyn Fn(&Mesh) -> Result<(Mesh, usize), String> + Sync)>,
    /// The outer hull of a mesh, consistently oriented outwards.
    #[allow(clippy::type_complexity)]
    pub compute_outer_hull: Option<&'a (dyn Fn(&Mesh) -> Result<Mesh, String> + Sync)>,
}

/// Runs the pipeline of the module doc on a triangle mesh, without step 5.
///
/// # Errors
/// As [`fix_mesh_with`].
pub fn fix_mesh(mesh: &Mesh, detail: Detail) -> Result<(Mesh, FixInfo), AlgoError> {
    fix_mesh_with(mesh, detail, &FixHooks::default())
}

/// Runs the pipeline of the module doc on a triangle mesh.
///
/// # Errors
/// [`AlgoError::InvalidMesh`] for a mesh without triangles or with quads; errors
/// of the steps (none are expected for a valid mesh), the hook's included.
pub fn fix_mesh_with(
    mesh: &Mesh,
    detail: Detail,
    hooks: &FixHooks,
) -> Result<(Mesh, FixInfo), AlgoError> {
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
        skipped: Vec::new(),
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
    match hooks.resolve_self_intersection {
        Some(resolve) => {
            let (next, pairs) = resolve(&m).map_err(AlgoError::InvalidMesh)?;
            m = next;
            m.attributes.remove("face_sources");
            step(
                &mut info,
                "resolve_self_intersection",
                0,
                &m,
                vec![("num_intersecting_pairs", pairs)],
            );
        }
        None => info.skipped.insert(
            0,
            (
                "resolve_self_intersection",
                "needs the arrangement engine (pymesh-boolean): run by the CLI",
            ),
        ),
    }
    let (next, _) = super::remove_duplicated_faces(&m, false);
    m = next;
    step(&mut info, "remove_duplicated_faces", 0, &m, vec![]);
    match hooks.compute_outer_hull {
        Some(hull) => {
            m = hull(&m).map_err(AlgoError::InvalidMesh)?;
            m.attributes.clear();
            step(&mut info, "compute_outer_hull", 0, &m, vec![]);
            let (next, _) = super::remove_duplicated_faces(&m, false);
            m = next;
            step(&mut info, "remove_duplicated_faces", 0, &m, vec![]);
        }
        None => info.skipped.push((
            "compute_outer_hull",
            "needs the arrangement engine (pymesh-boolean): run by the CLI",
        )),
    }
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
