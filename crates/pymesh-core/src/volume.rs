//! Volume meshes: the boundary surface of tets and hexes, tet orientation.

use crate::geometry::{HEX_FACES, TET_FACES};
use crate::mesh::Mesh;
use crate::predicates::orient3d;

/// A face's vertex set as a fixed-size key: sorted indices, triangles padded with
/// `u32::MAX` (no allocation per face).
pub(crate) type FaceKey = [u32; 4];

/// Sorted keys of the faces of one voxel (4 triangles or 6 quads), in local face order.
pub(crate) fn voxel_face_keys(voxel: &[u32]) -> impl Iterator<Item = FaceKey> + '_ {
    let tet = voxel.len() == 4;
    let n = if tet { 4 } else { 6 };
    (0..n).map(move |f| {
        let mut key = [u32::MAX; 4];
        if tet {
            for (slot, &l) in key.iter_mut().zip(&TET_FACES[f]) {
                *slot = voxel[l];
            }
        } else {
            for (slot, &l) in key.iter_mut().zip(&HEX_FACES[f]) {
                *slot = voxel[l];
            }
        }
        sort4(&mut key);
        key
    })
}

/// Sorts four indices with a five-comparator network (tet keys end with `u32::MAX`).
#[inline]
fn sort4(k: &mut [u32; 4]) {
    let mut cs = |i: usize, j: usize| {
        if k[i] > k[j] {
            k.swap(i, j);
        }
    };
    cs(0, 1);
    cs(2, 3);
    cs(0, 2);
    cs(1, 3);
    cs(1, 2);
}

/// The boundary surface of the voxels: faces used by exactly one voxel, oriented
/// outward for positively oriented voxels, in voxel order then local face order.
///
/// Returns flat faces with stride 3 (tets) or 4 (hexes). This is what PyMesh
/// stores as `faces` for a volume mesh.
///
/// Faces are bucketed by their smallest vertex (a counting sort, O(#faces)), and each
/// small bucket is matched on its own, in parallel; the result is sorted by voxel and
/// local face, so it is the same for any thread count.
pub fn boundary_faces(voxels: &[u32], vertex_per_voxel: usize) -> Vec<u32> {
    // A tet face's key beyond its smallest vertex is 2 indices (8 bytes), a hex
    // face's 3 (12 bytes): one entry per voxel face is the pass's memory peak.
    if vertex_per_voxel == 4 {
        boundary::<2>(voxels, vertex_per_voxel)
    } else {
        boundary::<3>(voxels, vertex_per_voxel)
    }
}

/// Voxels per chunk of the parallel passes.
const VOXELS_PER_CHUNK: usize = 1 << 14;

/// [`boundary_faces`] with keys of `N` indices after the smallest vertex.
///
/// The keys (without their smallest vertex, which is the bucket) are placed by a
/// counting sort and each bucket is sorted in place, in parallel. A second pass over
/// the voxels then keeps each face whose key occurs once in its bucket (a binary
/// search), so the faces come out in voxel order with no sort of the result.
fn boundary<const N: usize>(voxels: &[u32], k: usize) -> Vec<u32> {
    use rayon::prelude::*;
    let num_vertices = voxels.iter().max().map_or(0, |&m| m as usize + 1);
    let rest = |key: &FaceKey| -> [u32; N] {
        let mut r = [0u32; N];
        r.copy_from_slice(&key[1..=N]);
        r
    };
    let mut offsets = vec![0usize; num_vertices + 1];
    for v in voxels.chunks_exact(k) {
        for key in voxel_face_keys(v) {
            offsets[key[0] as usize + 1] += 1;
        }
    }
    for i in 0..num_vertices {
        offsets[i + 1] += offsets[i];
    }
    let mut entries: Vec<[u32; N]> = vec![[0; N]; offsets[num_vertices]];
    {
        let mut fill = offsets.clone();
        for v in voxels.chunks_exact(k) {
            for key in voxel_face_keys(v) {
                let slot = &mut fill[key[0] as usize];
                entries[*slot] = rest(&key);
                *slot += 1;
            }
        }
    }
    // Sort every bucket in place: tasks of consecutive buckets (disjoint slices).
    {
        let tasks = 8 * rayon::current_num_threads().max(1);
        let per = num_vertices.div_ceil(tasks).max(1);
        let mut parts = Vec::with_capacity(tasks);
        let mut rest_slice = &mut entries[..];
        let mut v0 = 0;
        while v0 < num_vertices {
            let v1 = (v0 + per).min(num_vertices);
            let (a, b) = rest_slice.split_at_mut(offsets[v1] - offsets[v0]);
            parts.push((v0, v1, a));
            rest_slice = b;
            v0 = v1;
        }
        parts.into_par_iter().for_each(|(v0, v1, part)| {
            let base = offsets[v0];
            for v in v0..v1 {
                part[offsets[v] - base..offsets[v + 1] - base].sort_unstable();
            }
        });
    }
    // Keys used once, in (smallest vertex, rest) order: per task of buckets.
    let per = num_vertices
        .div_ceil(8 * rayon::current_num_threads().max(1))
        .max(1);
    let once: Vec<(u32, [u32; N])> = (0..num_vertices.div_ceil(per))
        .into_par_iter()
        .flat_map_iter(|t| {
            let mut out = Vec::new();
            for v in t * per..((t + 1) * per).min(num_vertices) {
                let bucket = &entries[offsets[v]..offsets[v + 1]];
                let mut i = 0;
                while i < bucket.len() {
                    let mut j = i + 1;
                    while j < bucket.len() && bucket[j] == bucket[i] {
                        j += 1;
                    }
                    if j - i == 1 {
                        out.push((v as u32, bucket[i]));
                    }
                    i = j;
                }
            }
            out.into_iter()
        })
        .collect();
    drop(entries);
    // The voxels' faces in order, kept when their key is in `once`: a face can only
    // be there when all its vertices are on the boundary (a bit test skips the rest).
    let mut on_boundary = vec![0u64; num_vertices.div_ceil(64)];
    for (v, r) in &once {
        for &x in std::iter::once(v).chain(r.iter()) {
            on_boundary[x as usize / 64] |= 1 << (x % 64);
        }
    }
    let boundary_vertex =
        |x: u32| x == u32::MAX || on_boundary[x as usize / 64] >> (x % 64) & 1 == 1;
    voxels
        .par_chunks(VOXELS_PER_CHUNK * k)
        .flat_map_iter(|chunk| {
            let mut out = Vec::new();
            for v in chunk.chunks_exact(k) {
                for (local, key) in voxel_face_keys(v).enumerate() {
                    if !key.iter().all(|&x| boundary_vertex(x)) {
                        continue;
                    }
                    if once.binary_search(&(key[0], rest(&key))).is_ok() {
                        if k == 4 {
                            out.extend(TET_FACES[local].iter().map(|&l| v[l]));
                        } else {
                            out.extend(HEX_FACES[local].iter().map(|&l| v[l]));
                        }
                    }
                }
            }
            out.into_iter()
        })
        .collect()
}

/// Replaces `mesh.faces` by the boundary of its voxels (no-op without voxels).
pub fn set_boundary_faces(mesh: &mut Mesh) {
    if mesh.voxels.is_empty() {
        return;
    }
    mesh.faces = boundary_faces(&mesh.voxels, mesh.vertex_per_voxel);
    mesh.vertex_per_face = if mesh.vertex_per_voxel == 4 { 3 } else { 4 };
    mesh.attributes
        .retain(|_, a| a.domain != crate::attribute::Domain::Face);
}

/// Exact orientation of every tet: +1 positive volume, 0 flat, -1 inverted.
/// Empty for hex meshes and 2D meshes.
pub fn tet_orientations(mesh: &Mesh) -> Vec<i8> {
    if mesh.vertex_per_voxel != 4 || mesh.dim != 3 {
        return Vec::new();
    }
    mesh.voxel_iter()
        .map(|t| {
            let p = |i: usize| mesh.point3(t[i] as usize);
            orient3d(p(0), p(1), p(2), p(3))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_tets_share_a_face() {
        // PyMesh test_mesh: two-tet mesh (5 vertices) has 6 boundary faces.
        let v = vec![0., 0., 0., 1., 0., 0., 0., 1., 0., 0., 0., 1., 0., 0., -1.];
        let mut m = Mesh {
            vertices: v,
            voxels: vec![0, 1, 2, 3, 0, 2, 1, 4],
            ..Mesh::empty(3)
        };
        assert_eq!(tet_orientations(&m), vec![1, 1]);
        set_boundary_faces(&mut m);
        assert_eq!(m.num_faces(), 6);
        m.validate().unwrap();
        let c = crate::topology::surface_checks(&m);
        assert!(c.closed && c.oriented);
        let vol = crate::geometry::enclosed_volume(&m);
        assert!((vol - 2.0 / 6.0).abs() < 1e-15, "{vol}");
    }

    /// The definition: faces whose vertex set occurs once, in voxel then local order.
    fn naive(voxels: &[u32], k: usize) -> Vec<u32> {
        let mut count = std::collections::HashMap::new();
        for v in voxels.chunks_exact(k) {
            for key in voxel_face_keys(v) {
                *count.entry(key).or_insert(0) += 1;
            }
        }
        let mut out = Vec::new();
        for v in voxels.chunks_exact(k) {
            for (local, key) in voxel_face_keys(v).enumerate() {
                if count[&key] == 1 {
                    if k == 4 {
                        out.extend(TET_FACES[local].iter().map(|&l| v[l]));
                    } else {
                        out.extend(HEX_FACES[local].iter().map(|&l| v[l]));
                    }
                }
            }
        }
        out
    }

    #[test]
    fn boundary_matches_the_definition() {
        // Random tets and hexes over few vertices: shared, repeated (non-manifold) and
        // degenerate faces, under 1, 2 and 3 threads.
        let mut state = 99u64;
        let mut next = |n: u64| {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((state >> 33) % n) as u32
        };
        for (k, nv, count) in [(4, 6, 40), (4, 30, 3000), (8, 10, 60), (4, 400, 40000)] {
            let voxels: Vec<u32> = (0..k * count).map(|_| next(nv)).collect();
            let want = naive(&voxels, k);
            for threads in [1, 2, 3] {
                let pool = rayon::ThreadPoolBuilder::new()
                    .num_threads(threads)
                    .build()
                    .unwrap();
                assert_eq!(
                    pool.install(|| boundary_faces(&voxels, k)),
                    want,
                    "k {k} nv {nv}"
                );
            }
        }
    }
}
