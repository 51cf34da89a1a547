//! `remove_nan` (PyMesh's remove_nan.py): replace NaN and infinite vertex coordinates,
//! and non-finite `corner_texture` UVs, by averages of their finite neighbours.

use pymesh_core::{Domain, Mesh};

use super::{like, pick_vertices};

/// What [`remove_nan`] did.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct RemoveNanInfo {
    /// Vertices that had a non-finite coordinate and were given their neighbours' mean.
    pub num_vertex_fixed: usize,
    /// Passes of neighbour averaging (a NaN region fills in from its border inward).
    pub num_iterations: usize,
    /// Non-finite vertices with no finite vertex in their connected component: they
    /// are removed with the faces and voxels that use them.
    pub num_vertex_removed: usize,
    /// Faces removed with those vertices.
    pub num_face_removed: usize,
    /// `corner_texture` rows with a non-finite value, replaced by a finite corner's UV.
    pub num_uv_fixed: usize,
}

/// Replaces every vertex that has a NaN or infinite coordinate by the mean of its
/// finite neighbours (vertices sharing a face or voxel), in passes: each pass fills the
/// bad vertices that touch a finite one, using only the previous pass's finite values,
/// so the result does not depend on vertex order. Vertices that never get a finite
/// neighbour (a component made only of bad vertices, or an unreferenced bad vertex) are
/// removed, with their faces and voxels; `ori_vertex_index` (#V_out) maps the rest.
///
/// `corner_texture` (#F × 3k, or a vertex attribute of that name): a non-finite UV
/// takes the mean of the finite UVs of its face's other corners, else 0.
///
/// Returns the mesh, the info and, for each output vertex, its input index.
pub fn remove_nan(mesh: &Mesh) -> (Mesh, RemoveNanInfo, Vec<u32>) {
    let d = mesh.dim;
    let nv = mesh.num_vertices();
    let mut good: Vec<bool> = mesh
        .vertices
        .chunks_exact(d)
        .map(|p| p.iter().all(|x| x.is_finite()))
        .collect();
    let bad0 = good.iter().filter(|g| !**g).count();
    let mut out = mesh.clone();
    let mut iterations = 0;
    if bad0 > 0 {
        // Vertex adjacency through faces and voxels (CSR).
        let mut pairs: Vec<(u32, u32)> = Vec::new();
        for (cells, k) in [
            (&mesh.faces, mesh.vertex_per_face),
            (&mesh.voxels, mesh.vertex_per_voxel),
        ] {
            for c in cells.chunks_exact(k) {
                for &a in c {
                    for &b in c {
                        if a != b && !good[a as usize] {
                            pairs.push((a, b));
                        }
                    }
                }
            }
        }
        pairs.sort_unstable();
        pairs.dedup();
        let mut start = vec![0usize; nv + 1];
        for &(a, _) in &pairs {
            start[a as usize + 1] += 1;
        }
        for i in 0..nv {
            start[i + 1] += start[i];
        }
        let mut bad: Vec<u32> = (0..nv as u32).filter(|&v| !good[v as usize]).collect();
        loop {
            let mut filled: Vec<(u32, Vec<f64>)> = Vec::new();
            for &v in &bad {
                let nb = &pairs[start[v as usize]..start[v as usize + 1]];
                let mut sum = vec![0.0; d];
                let mut n = 0usize;
                for &(_, b) in nb {
                    if good[b as usize] {
                        for (s, x) in sum.iter_mut().zip(out.vertex(b as usize)) {
                            *s += x;
                        }
                        n += 1;
                    }
                }
                if n > 0 {
                    filled.push((v, sum.into_iter().map(|s| s / n as f64).collect()));
                }
            }
            if filled.is_empty() {
                break;
            }
            iterations += 1;
            for (v, p) in filled {
                out.vertices[v as usize * d..(v as usize + 1) * d].copy_from_slice(&p);
                good[v as usize] = true;
            }
            bad.retain(|&v| !good[v as usize]);
        }
    }
    let num_uv_fixed = fix_corner_texture(&mut out);
    let remaining = good.iter().filter(|g| !**g).count();
    let mut info = RemoveNanInfo {
        num_vertex_fixed: bad0 - remaining,
        num_iterations: iterations,
        num_vertex_removed: 0,
        num_face_removed: 0,
        num_uv_fixed,
    };
    if remaining == 0 {
        return (out, info, (0..nv as u32).collect());
    }
    // Drop the faces and voxels that use a vertex still bad, then those vertices.
    let keep = |cells: &[u32], k: usize| -> Vec<u32> {
        (0..(cells.len() / k) as u32)
            .filter(|&c| {
                let c = c as usize;
                cells[c * k..(c + 1) * k].iter().all(|&v| good[v as usize])
            })
            .collect()
    };
    let keep_faces = keep(&out.faces, out.vertex_per_face);
    let keep_voxels = keep(&out.voxels, out.vertex_per_voxel);
    info.num_face_removed = out.num_faces() - keep_faces.len();
    let ori: Vec<u32> = (0..nv as u32).filter(|&v| good[v as usize]).collect();
    let mut new_index = vec![u32::MAX; nv];
    for (i, &v) in ori.iter().enumerate() {
        new_index[v as usize] = i as u32;
    }
    let remap = |cells: &[u32], k: usize, kept: &[u32]| -> Vec<u32> {
        kept.iter()
            .flat_map(|&c| cells[c as usize * k..(c as usize + 1) * k].iter())
            .map(|&v| new_index[v as usize])
            .collect()
    };
    let mut m = like(&out);
    m.vertices = pick_vertices(&out, &ori);
    m.faces = remap(&out.faces, out.vertex_per_face, &keep_faces);
    m.voxels = remap(&out.voxels, out.vertex_per_voxel, &keep_voxels);
    crate::carry::carry_all(
        &out,
        &mut m,
        Some(&ori),
        Some(&keep_faces),
        Some(&keep_voxels),
    );
    info.num_vertex_removed = remaining;
    (m, info, ori)
}

/// Non-finite `corner_texture` values: the mean of the face's finite corner UVs, else 0.
fn fix_corner_texture(m: &mut Mesh) -> usize {
    let Some(a) = m.attributes.get_mut("corner_texture") else {
        return 0;
    };
    let k = m.vertex_per_face;
    if a.domain != Domain::Face || a.width % k != 0 {
        return 0;
    }
    let uvw = a.width / k;
    let mut fixed = 0;
    for row in a.values.chunks_exact_mut(a.width) {
        let finite = |c: &[f64]| c.iter().all(|x| x.is_finite());
        let corners: Vec<Vec<f64>> = row.chunks_exact(uvw).map(<[f64]>::to_vec).collect();
        let ok: Vec<&Vec<f64>> = corners.iter().filter(|c| finite(c)).collect();
        for (i, c) in corners.iter().enumerate() {
            if finite(c) {
                continue;
            }
            fixed += 1;
            for j in 0..uvw {
                row[i * uvw + j] = if ok.is_empty() {
                    0.0
                } else {
                    ok.iter().map(|o| o[j]).sum::<f64>() / ok.len() as f64
                };
            }
        }
    }
    fixed
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid() -> Mesh {
        // 3 × 3 vertices, 8 triangles.
        let mut v = Vec::new();
        for y in 0..3 {
            for x in 0..3 {
                v.extend([f64::from(x), f64::from(y), 0.0]);
            }
        }
        let mut f = Vec::new();
        for y in 0..2u32 {
            for x in 0..2u32 {
                let a = y * 3 + x;
                f.extend([a, a + 1, a + 4, a, a + 4, a + 3]);
            }
        }
        Mesh::from_faces(3, v, f, 3).unwrap()
    }

    #[test]
    fn centre_nan_becomes_neighbour_mean() {
        let mut m = grid();
        m.vertices[4 * 3] = f64::NAN;
        m.vertices[4 * 3 + 2] = f64::INFINITY;
        let (out, info, ori) = remove_nan(&m);
        // The centre's neighbours are symmetric about it: their mean is (1, 1, 0).
        assert_eq!(out.vertex(4), &[1.0, 1.0, 0.0]);
        assert_eq!(info.num_vertex_fixed, 1);
        assert_eq!(info.num_iterations, 1);
        assert_eq!(ori.len(), 9);
    }

    #[test]
    fn nan_region_fills_from_its_border_and_all_bad_components_go() {
        let mut m = grid();
        // A second, all-NaN triangle.
        m.vertices.extend([f64::NAN; 9]);
        m.faces.extend([9, 10, 11]);
        // Two adjacent bad vertices: corner 0 has only bad/finite neighbours 1, 3, 4.
        for v in [0usize, 4] {
            m.vertices[v * 3] = f64::NAN;
        }
        let (out, info, ori) = remove_nan(&m);
        assert!(out.vertices.iter().all(|x| x.is_finite()));
        assert_eq!(info.num_vertex_fixed, 2);
        assert_eq!(info.num_vertex_removed, 3);
        assert_eq!(info.num_face_removed, 1);
        assert_eq!(out.num_faces(), 8);
        assert_eq!(ori, (0..9).collect::<Vec<u32>>());
        // Vertex 4 touches finite vertices in the first pass; 0 touches 1 and 3 too.
        assert_eq!(info.num_iterations, 1);
    }
}
