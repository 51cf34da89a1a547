//! Element conversions: PyMesh's `quad_to_tri`, `hex_to_tet` and the
//! `tet_to_hex.py` script.

use std::collections::HashMap;

use pymesh_core::geometry::HEX_FACES;
use pymesh_core::volume::set_boundary_faces;
use pymesh_core::{Domain, Mesh};

use super::{MAX_OUTPUT, Means, check, check_count, surface_part};
use crate::carry::carry;
use crate::{AlgoError, invalid};

/// Splits quads into triangles.
///
/// Quad `q` = `(a, b, c, d)` becomes `(a, b, c)`, `(a, c, d)` (the diagonal from
/// corner 0 to corner 2) at faces `2q, 2q+1`; with `keep_symmetry`, a new vertex at
/// the quad's centroid (the mean of its corners, vertex `#V + q`) and the four
/// triangles `(a, b, o)`, `(b, c, o)`, `(c, d, o)`, `(d, a, o)` at `4q .. 4q+3`.
/// Triangles keep the quad's orientation. A triangle mesh passes through unchanged.
///
/// Returns the mesh and `ori_face_index` (per output face, its input quad).
/// Attributes: face rows copied from the source quad; vertex rows kept, a centroid
/// vertex gets the mean of its quad's corner rows. Voxels and voxel attributes are
/// dropped for quads (the triangles no longer are the hexes' faces).
///
/// # Errors
/// [`AlgoError::InvalidMesh`] for an invalid mesh; [`AlgoError::InvalidParameter`]
/// when the result would exceed [`MAX_OUTPUT`] elements.
pub fn quad_to_tri(mesh: &Mesh, keep_symmetry: bool) -> Result<(Mesh, Vec<u32>), AlgoError> {
    check(mesh)?;
    let nf = mesh.num_faces();
    if mesh.vertex_per_face == 3 {
        return Ok((mesh.clone(), (0..nf as u32).collect()));
    }
    let per = if keep_symmetry { 4 } else { 2 };
    check_count("mesh", "faces", (nf * per) as u64)?;
    let nv = mesh.num_vertices();
    let mut means = Means::new();
    let mut faces = Vec::with_capacity(nf * per * 3);
    for (q, f) in mesh.face_iter().enumerate() {
        if keep_symmetry {
            let o = (nv + q) as u32;
            means.push(f);
            for k in 0..4 {
                faces.extend_from_slice(&[f[k], f[(k + 1) % 4], o]);
            }
        } else {
            faces.extend_from_slice(&[f[0], f[1], f[2], f[0], f[2], f[3]]);
        }
    }
    if keep_symmetry {
        check_count("mesh", "vertices", (nv + nf) as u64)?;
    }
    let mut out = Mesh {
        dim: mesh.dim,
        vertices: means.extend(&mesh.vertices, mesh.dim),
        faces,
        vertex_per_face: 3,
        ..Mesh::empty(mesh.dim)
    };
    means.carry_vertices(mesh, &mut out);
    let map: Vec<u32> = (0..nf * per).map(|i| (i / per) as u32).collect();
    carry(mesh, &mut out, Domain::Face, &map);
    Ok((out, map))
}

/// Assigns one new vertex per key (the mean of the key's source vertices), in
/// order of first use; lookups only, so the numbering is deterministic.
struct NewVertices<K> {
    base: usize,
    index: HashMap<K, u32>,
    means: Means,
}

impl<K: std::hash::Hash + Eq> NewVertices<K> {
    fn new(base: usize) -> Self {
        NewVertices {
            base,
            index: HashMap::new(),
            means: Means::new(),
        }
    }

    fn id(&mut self, key: K, sources: &[u32]) -> u32 {
        let next = (self.base + self.means.len()) as u32;
        *self.index.entry(key).or_insert_with(|| {
            self.means.push(sources);
            next
        })
    }
}

/// Sorted copy of a small index list, padded with `u32::MAX`: a shared element's key.
fn key<const N: usize>(idx: &[u32]) -> [u32; N] {
    let mut k = [u32::MAX; N];
    k[..idx.len()].copy_from_slice(idx);
    k.sort_unstable();
    k
}

/// Corner `k` of the unit cube in PyMesh's hex order.
const CORNERS: [[usize; 3]; 8] = [
    [0, 0, 0],
    [1, 0, 0],
    [1, 1, 0],
    [0, 1, 0],
    [0, 0, 1],
    [1, 0, 1],
    [1, 1, 1],
    [0, 1, 1],
];

/// One trilinear 1 → 8 split of every hex; returns the new mesh (vertex
/// attributes carried) and each new hex's parent.
fn subdivide_hexes(m: &Mesh) -> Result<(Mesh, Vec<u32>), AlgoError> {
    let nv = m.num_vertices();
    let mut nvx: NewVertices<[u32; 8]> = NewVertices::new(nv);
    let mut voxels = Vec::with_capacity(8 * m.voxels.len());
    let mut parent = Vec::with_capacity(8 * m.num_voxels());
    for (h, c) in m.voxel_iter().enumerate() {
        // Doubled grid point (x, y, z) ∈ {0, 1, 2}³: the mean of the corners whose
        // offsets match on the even coordinates (1, 2, 4 or 8 corners).
        let mut grid = [0u32; 27];
        for (g, slot) in grid.iter_mut().enumerate() {
            let x = [g % 3, (g / 3) % 3, g / 9];
            let mut src = Vec::with_capacity(8);
            for (k, o) in CORNERS.iter().enumerate() {
                if (0..3).all(|a| x[a] == 1 || x[a] == 2 * o[a]) {
                    src.push(c[k]);
                }
            }
            *slot = if src.len() == 1 {
                src[0]
            } else {
                nvx.id(key::<8>(&src), &src)
            };
        }
        for child in CORNERS {
            for o in CORNERS {
                let x = [child[0] + o[0], child[1] + o[1], child[2] + o[2]];
                voxels.push(grid[x[0] + 3 * x[1] + 9 * x[2]]);
            }
            parent.push(h as u32);
        }
    }
    check_count("subdiv_order", "vertices", (nv + nvx.means.len()) as u64)?;
    let mut out = Mesh {
        dim: m.dim,
        vertices: nvx.means.extend(&m.vertices, m.dim),
        voxels,
        vertex_per_voxel: 8,
        ..Mesh::empty(m.dim)
    };
    nvx.means.carry_vertices(m, &mut out);
    Ok((out, parent))
}

/// Splits hexes into tets.
///
/// First every hex is split `subdiv_order` times into 8 (trilinear: new vertices
/// at edge midpoints, face centres and cell centres — means of the corners —
/// shared between neighbours). Then:
/// - `keep_symmetry == false`: 6 tets per hex. With `v` the hex corner of smallest
///   global index, each of the 3 faces not containing `v` is split along the
///   diagonal through *its* smallest-index corner, and each of its 2 triangles is
///   coned to `v`. The 3 faces through `v` are thereby split along their diagonal
///   through `v` — which is their smallest corner too — so every quad face is
///   split along the diagonal through its smallest global index, and two hexes
///   sharing a face agree: the tets are conforming. The cones from a corner over
///   the faces not containing it fill a hex that is star-shaped from that corner
///   (every convex hex) without overlap.
/// - `keep_symmetry == true`: 24 tets per hex: a vertex at each face centre
///   (shared) and one at the cell centre; each face edge with its face centre and
///   the cell centre makes a tet (generate_box_mesh's symmetric split).
///
/// Tets are positively oriented for positively oriented convex hexes (PyMesh's
/// corner order, as [`crate::generate::generate_box_mesh`] builds them). `faces`
/// is the boundary of the tets ([`pymesh_core::volume::boundary_faces`]). A tet
/// mesh passes through unchanged.
///
/// Returns the mesh and `ori_voxel_index` (per tet, its input hex).
/// Attributes: voxel rows copied from the source hex; vertex rows kept, new
/// vertices get the mean of their corners' rows; face attributes are dropped (the
/// faces are recomputed from the tets).
///
/// # Errors
/// [`AlgoError::InvalidMesh`] for an invalid mesh or a 2D mesh with hexes;
/// [`AlgoError::InvalidParameter`] (`subdiv_order`) when the result would exceed
/// [`MAX_OUTPUT`] elements.
pub fn hex_to_tet(
    mesh: &Mesh,
    keep_symmetry: bool,
    subdiv_order: usize,
) -> Result<(Mesh, Vec<u32>), AlgoError> {
    check(mesh)?;
    let nh = mesh.num_voxels();
    if mesh.vertex_per_voxel == 4 {
        return Ok((mesh.clone(), (0..nh as u32).collect()));
    }
    if nh > 0 && mesh.dim != 3 {
        return Err(AlgoError::InvalidMesh("hexes need a 3D mesh".into()));
    }
    let per = if keep_symmetry { 24u64 } else { 6 };
    let mut count = nh as u64 * per;
    if nh > 0 {
        for _ in 0..subdiv_order {
            count = count.saturating_mul(8);
            if count > MAX_OUTPUT {
                return Err(invalid(
                    "subdiv_order",
                    format!("{nh} hexes subdivided {subdiv_order} times is too many tets"),
                ));
            }
        }
    }
    let mut cur = surface_part(mesh);
    cur.faces.clear();
    cur.voxels = mesh.voxels.clone();
    cur.vertex_per_voxel = 8;
    let mut map: Vec<u32> = (0..nh as u32).collect();
    if nh > 0 {
        for _ in 0..subdiv_order {
            let (next, parent) = subdivide_hexes(&cur)?;
            map = parent.iter().map(|&p| map[p as usize]).collect();
            cur = next;
        }
    }
    let nv = cur.num_vertices();
    let mut nvx: NewVertices<[u32; 8]> = NewVertices::new(nv);
    let mut tets = Vec::with_capacity(cur.num_voxels() * per as usize * 4);
    let mut parent = Vec::with_capacity(cur.num_voxels() * per as usize);
    for (h, c) in cur.voxel_iter().enumerate() {
        let before = tets.len();
        if keep_symmetry {
            let centre = nvx.id(key::<8>(c), c);
            for face in HEX_FACES {
                let q: [u32; 4] = std::array::from_fn(|i| c[face[i]]);
                let fc = nvx.id(key::<8>(&q), &q);
                for e in 0..4 {
                    // (b, a, fc, centre) is positive for an outward face loop a → b.
                    tets.extend_from_slice(&[q[(e + 1) % 4], q[e], fc, centre]);
                }
            }
        } else {
            let apex = (0..8).min_by_key(|&k| (c[k], k)).unwrap_or(0);
            for face in HEX_FACES.iter().filter(|f| !f.contains(&apex)) {
                let q: [u32; 4] = std::array::from_fn(|i| c[face[i]]);
                let s = (0..4).min_by_key(|&i| (q[i], i)).unwrap_or(0);
                let r = |i: usize| q[(s + i) % 4];
                // Outward triangles (r0, r1, r2), (r0, r2, r3), coned inward to the apex.
                tets.extend_from_slice(&[r(1), r(0), r(2), c[apex]]);
                tets.extend_from_slice(&[r(2), r(0), r(3), c[apex]]);
            }
        }
        parent.extend(std::iter::repeat_n(map[h], (tets.len() - before) / 4));
    }
    check_count("mesh", "vertices", (nv + nvx.means.len()) as u64)?;
    let mut out = Mesh {
        dim: cur.dim,
        vertices: nvx.means.extend(&cur.vertices, cur.dim),
        voxels: tets,
        vertex_per_voxel: 4,
        ..Mesh::empty(cur.dim)
    };
    nvx.means.carry_vertices(&cur, &mut out);
    set_boundary_faces(&mut out);
    carry(mesh, &mut out, Domain::Voxel, &parent);
    Ok((out, parent))
}

/// Splits each tet into 4 hexes (PyMesh's `tet_to_hex.py`).
///
/// New vertices, shared between neighbours: the 6 edge midpoints, 4 face
/// centroids and the cell centroid (means of the original corners), numbered after
/// the input's vertices in order of first use. Tet `(v0, v1, v2, v3)` gives, per
/// corner `i` with `(i, j, k, l)` an even permutation of `(0, 1, 2, 3)`, the hex
/// `(vi, m_ij, f_ijk, m_ik, m_il, f_ijl, c, f_ikl)` — bottom `vi, m_ij, f_ijk, m_ik`,
/// top above it towards `vl` — at voxels `4t + i`, which is positively oriented in
/// PyMesh's corner order when the tet is. `faces` is the boundary quads of the
/// hexes. A hex mesh passes through unchanged.
///
/// Returns the mesh and `ori_voxel_index` (per hex, its input tet).
/// Attributes: vertex rows kept, a new vertex gets the mean of the rows of the
/// corners it is the centroid of; voxel rows copied from the source tet; face
/// attributes dropped (the faces are recomputed as the hexes' boundary, with no
/// row-to-row correspondence to the input's triangles).
///
/// # Errors
/// [`AlgoError::InvalidMesh`] for an invalid mesh or a 2D mesh with tets;
/// [`AlgoError::InvalidParameter`] when the result would exceed [`MAX_OUTPUT`]
/// elements.
pub fn tet_to_hex(mesh: &Mesh) -> Result<(Mesh, Vec<u32>), AlgoError> {
    check(mesh)?;
    let nt = mesh.num_voxels();
    if mesh.vertex_per_voxel == 8 {
        return Ok((mesh.clone(), (0..nt as u32).collect()));
    }
    if nt > 0 && mesh.dim != 3 {
        return Err(AlgoError::InvalidMesh("tets need a 3D mesh".into()));
    }
    check_count("mesh", "hexes", 4 * nt as u64)?;
    let nv = mesh.num_vertices();
    let mut nvx: NewVertices<[u32; 4]> = NewVertices::new(nv);
    let mut hexes = Vec::with_capacity(32 * nt);
    const PERMS: [[usize; 4]; 4] = [[0, 1, 2, 3], [1, 0, 3, 2], [2, 3, 0, 1], [3, 2, 1, 0]];
    for t in mesh.voxel_iter() {
        for p in PERMS {
            let (i, j, k, l) = (t[p[0]], t[p[1]], t[p[2]], t[p[3]]);
            let mut v = |s: &[u32]| nvx.id(key::<4>(s), s);
            let hex = [
                i,
                v(&[i, j]),
                v(&[i, j, k]),
                v(&[i, k]),
                v(&[i, l]),
                v(&[i, j, l]),
                v(&[i, j, k, l]),
                v(&[i, k, l]),
            ];
            hexes.extend_from_slice(&hex);
        }
    }
    check_count("mesh", "vertices", (nv + nvx.means.len()) as u64)?;
    let mut out = Mesh {
        dim: mesh.dim,
        vertices: nvx.means.extend(&mesh.vertices, mesh.dim),
        voxels: hexes,
        vertex_per_voxel: 8,
        ..Mesh::empty(mesh.dim)
    };
    nvx.means.carry_vertices(mesh, &mut out);
    set_boundary_faces(&mut out);
    let map: Vec<u32> = (0..4 * nt).map(|h| (h / 4) as u32).collect();
    carry(mesh, &mut out, Domain::Voxel, &map);
    Ok((out, map))
}
