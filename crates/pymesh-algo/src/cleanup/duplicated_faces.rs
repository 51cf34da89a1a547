//! `remove_duplicated_faces`: faces over the same vertices (the same polygon, in
//! either orientation) are resolved by PyMesh's dominant-orientation rule.

use pymesh_core::Mesh;
use rayon::prelude::*;

use super::like;
use crate::carry;

/// What [`remove_duplicated_faces`] did.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DuplicatedFaceInfo {
    /// #F_out: the input index of each output face (increasing).
    pub ori_face_index: Vec<u32>,
}

/// The polygon of `face` up to rotation and reversal, and whether `face` runs in
/// the canonical direction: rotated to start at its smallest index, the forward
/// and the reversed sequence are compared and the smaller one is the key.
/// Faces have at most 4 vertices; the key is padded with `u32::MAX`.
fn canonical(face: &[u32]) -> ([u32; 4], bool) {
    let k = face.len().min(4);
    let start = (0..k).min_by_key(|&i| (face[i], i)).unwrap_or(0);
    let (mut forward, mut backward) = ([u32::MAX; 4], [u32::MAX; 4]);
    for i in 0..k {
        forward[i] = face[(start + i) % k];
        backward[i] = face[(start + k - i) % k];
    }
    if forward <= backward {
        (forward, true)
    } else {
        (backward, false)
    }
}

/// Removes duplicated faces (PyMesh's `FinFaceRemoval`). Faces are grouped by
/// polygon (same vertices in the same cyclic order, either direction); in each
/// group of n faces, p run one way and n − p the other:
/// - default: one face of the dominant orientation is kept (the first in input
///   order), none when the orientations cancel (p = n − p): two opposite faces
///   vanish, three with 2:1 leave one;
/// - `fins_only`: only opposite pairs are removed: the first |2p − n| faces of the
///   dominant orientation stay, so same-orientation copies are kept.
///
/// Vertices are not touched (see `remove_isolated_vertices`); face attributes
/// follow their faces; vertex and voxel attributes are unchanged.
pub fn remove_duplicated_faces(mesh: &Mesh, fins_only: bool) -> (Mesh, DuplicatedFaceInfo) {
    let k = mesh.vertex_per_face;
    let nf = mesh.num_faces();
    let mut keyed: Vec<([u32; 4], u32, bool)> = (0..nf)
        .into_par_iter()
        .map(|f| {
            let (key, forward) = canonical(&mesh.faces[f * k..(f + 1) * k]);
            (key, f as u32, forward)
        })
        .collect();
    keyed.par_sort_unstable();
    let mut kept: Vec<u32> = Vec::with_capacity(nf);
    let mut start = 0;
    while start < keyed.len() {
        let mut end = start + 1;
        while end < keyed.len() && keyed[end].0 == keyed[start].0 {
            end += 1;
        }
        let group = &keyed[start..end];
        let p = group.iter().filter(|g| g.2).count();
        let q = group.len() - p;
        if p != q {
            let dominant = p > q;
            let keep = if fins_only { p.abs_diff(q) } else { 1 };
            kept.extend(
                group
                    .iter()
                    .filter(|g| g.2 == dominant)
                    .take(keep)
                    .map(|g| g.1),
            );
        }
        start = end;
    }
    kept.sort_unstable();
    let mut out = like(mesh);
    out.vertices = mesh.vertices.clone();
    out.voxels = mesh.voxels.clone();
    out.faces = kept
        .iter()
        .flat_map(|&f| {
            mesh.faces[f as usize * k..(f as usize + 1) * k]
                .iter()
                .copied()
        })
        .collect();
    carry::carry_all(mesh, &mut out, None, Some(&kept), None);
    (
        out,
        DuplicatedFaceInfo {
            ori_face_index: kept,
        },
    )
}
