//! Per-corner edge attributes: corner i of a face stands for its edge (i, i+1);
//! stored per face with width vertex_per_face, as PyMesh does.

use pymesh_core::Domain;

use super::context::Context;
use super::linalg::{V3, unit_angle};
use super::par::{pred, rows_with, succ};
use super::{Computed, computed};
use crate::AlgoError;

/// `edge_length`: #F × vertex_per_face, |v(i+1) − v(i)|. (The values are the face
/// measures', moved in when the attribute is taken out of the context.)
pub(crate) fn length(ctx: &Context) -> Computed {
    ctx.faces();
    computed(Domain::Face, ctx.g.k, (Vec::new(), 0))
}

/// `edge_squared_length`: #F × vertex_per_face, |v(i+1) − v(i)|² from the
/// coordinates. (Values moved in from the face measures, as for edge_length.)
pub(crate) fn squared_length(ctx: &Context) -> Computed {
    ctx.faces();
    computed(Domain::Face, ctx.g.k, (Vec::new(), 0))
}

/// `edge_dihedral_angle`: #F × vertex_per_face, the angle between the unit normals
/// of the faces sharing edge (i, i+1) (PyMesh: 0 = flat; regular tet π − atan(2√2);
/// cube π/2): 0 on a boundary edge (one face), the largest pairwise angle on a
/// non-manifold edge (more than two faces). NaN and counted when the edge has two or
/// more faces and one is degenerate (zero normal), or joins a vertex to itself.
/// 3D only.
///
/// A manifold edge's angle is computed once, by the lower-numbered face; the other
/// face's corner holds `−(twin corner + 1)` until a serial pass copies it (the twin
/// always comes first, so one forward sweep resolves every copy).
pub(crate) fn dihedral_angle(ctx: &Context, name: &str) -> Result<Computed, AlgoError> {
    ctx.need_3d(name)?;
    let (g, csr, normal) = (ctx.g, ctx.face_csr(), &ctx.faces().normal);
    let k = g.k;
    let zero = |f: u32| normal[f as usize] == [0.0; 3];
    let (mut values, undefined) =
        rows_with(g.nf, k, Vec::new, |around: &mut Vec<(u32, u32)>, f, out| {
            let face = g.face(f);
            let mut bad = false;
            for j in 0..k {
                let (a, b) = (face[j], face[succ(j, k)]);
                if a == b {
                    out[j] = f64::NAN;
                    bad = true;
                    continue;
                }
                // Faces with edge {a, b}, each with its corner on that edge: among the
                // slots at a, those with b as a spoke.
                around.clear();
                for s in csr.of(a as usize) {
                    // The spokes first: most slots match neither, and need no split.
                    let twin = if s.next == b {
                        s.corner
                    } else if s.prev == b {
                        let (h, i) = s.split(k);
                        (h * k + pred(i, k)) as u32
                    } else {
                        continue;
                    };
                    let h = s.element(k) as u32;
                    if around.last().is_none_or(|&(last, _)| last != h) {
                        around.push((h, twin));
                    }
                }
                out[j] = match around.as_slice() {
                    [] | [_] => 0.0,
                    _ if around.iter().any(|&(h, _)| zero(h)) => {
                        bad = true;
                        f64::NAN
                    }
                    // Faces come in increasing order: f second means its twin h0 < f
                    // computes the angle, of the same pair of normals.
                    &[(h0, t0), (h1, _)] if h1 == f as u32 && h0 < h1 => -(t0 as f64 + 1.0),
                    _ => max_pairwise_angle(around, normal),
                };
            }
            bad
        });
    for c in 0..values.len() {
        if values[c] < 0.0 {
            values[c] = values[(-values[c]) as usize - 1];
        }
    }
    Ok(computed(Domain::Face, k, (values, undefined)))
}

/// Largest angle between the normals of the faces (none is zero here).
fn max_pairwise_angle(faces: &[(u32, u32)], normal: &[V3]) -> f64 {
    let mut m: f64 = 0.0;
    for (i, &(a, _)) in faces.iter().enumerate() {
        for &(b, _) in &faces[i + 1..] {
            m = m.max(unit_angle(normal[a as usize], normal[b as usize]));
        }
    }
    m
}
