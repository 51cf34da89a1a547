//! PyMesh's `highlight_*.py` analyses: per-element flags that mark what is wrong
//! with a mesh, and the counts its scripts print.
//!
//! Each analysis is a function returning plain arrays (shapes in its documentation)
//! and [`highlight`] runs one by [`Kind`], giving the attributes under PyMesh's names
//! and a JSON object of counts for reports. Every geometric decision is exact
//! (orient3d, insphere and collinearity by [`pymesh_core::predicates`]); no epsilon.
//!
//! Surface analyses use the mesh's faces (a volume mesh carries its boundary surface
//! there); edges are the faces' sides `(i, i+1)`, as [`EdgeTable`](pymesh_core::topology::EdgeTable) counts them, so
//! the counts agree with `meshstat`'s.
//!
//! Self-intersection is not here: it needs the exact intersection detector of the
//! boolean engine.

use pymesh_core::predicates::{collinear3d, insphere, orient3d};
use pymesh_core::topology::{num_boundary_loops, vertex_face_adjacency};
use pymesh_core::{Attribute, Domain, Mesh};
use rayon::prelude::*;
use serde_json::{Map, Value, json};

use crate::AlgoError;

/// The analyses of [`highlight`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// Vertices and faces on boundary edges (`highlight_boundary_edges.py`).
    BoundaryEdges,
    /// Vertices on boundary edges only.
    BoundaryVertices,
    /// Exactly degenerate faces (`highlight_degenerated_faces.py`).
    DegenerateFaces,
    /// Faces at non-manifold edges and vertices (`highlight_nonmanifoldness.py`).
    NonManifold,
    /// Vertices of edges whose faces disagree in orientation
    /// (`highlight_non_oriented_edges.py`).
    NonOrientedEdges,
    /// Faces of area exactly zero (`highlight_zero_area_faces.py`).
    ZeroAreaFaces,
    /// Tet orientation (`highlight_inverted_tets.py`).
    InvertedTets,
    /// Local Delaunay-ness of tets (`highlight_delaunay.py`).
    Delaunay,
}

/// The result of [`highlight`]: attributes to store and counts to report.
#[derive(Debug, Clone, PartialEq)]
pub struct Highlighted {
    /// Attributes under PyMesh's names, in a fixed order.
    pub attributes: Vec<(&'static str, Attribute)>,
    /// Counts (and, for Delaunay, percentages) for the report.
    pub counts: Map<String, Value>,
}

fn check(mesh: &Mesh) -> Result<(), AlgoError> {
    mesh.validate()
        .map_err(|e| AlgoError::InvalidMesh(e.to_string()))
}

fn flags(v: &[bool]) -> Vec<f64> {
    v.iter().map(|&b| if b { 1.0 } else { 0.0 }).collect()
}

fn count(v: &[bool]) -> usize {
    v.iter().filter(|&&b| b).count()
}

/// Marks every vertex of the flagged faces.
fn vertices_of_faces(mesh: &Mesh, faces: &[bool]) -> Vec<bool> {
    let mut out = vec![false; mesh.num_vertices()];
    for (f, _) in mesh.face_iter().zip(faces).filter(|(_, b)| **b) {
        for &v in f {
            out[v as usize] = true;
        }
    }
    out
}

/// The unique edges of the faces, as [`EdgeTable`](pymesh_core::topology::EdgeTable) has them (sorted `[min, max]`,
/// uses, uses going min → max), and the edge of every face side: built by one
/// parallel sort of the sides.
struct Sides {
    edges: Vec<[u32; 2]>,
    uses: Vec<u32>,
    forward: Vec<u32>,
    /// #F × vertex_per_face: index in `edges` of side `(i, i+1)` of each face.
    edge_of_side: Vec<u32>,
}

impl Sides {
    fn new(mesh: &Mesh) -> Sides {
        let k = mesh.vertex_per_face;
        let ends = |side: usize| {
            let f = &mesh.faces[side - side % k..side - side % k + k];
            (f[side % k], f[(side % k + 1) % k])
        };
        let mut keys: Vec<(u64, usize)> = (0..mesh.faces.len())
            .into_par_iter()
            .map(|side| {
                let (a, b) = ends(side);
                ((u64::from(a.min(b)) << 32) | u64::from(a.max(b)), side)
            })
            .collect();
        keys.par_sort_unstable();
        let mut t = Sides {
            edges: Vec::new(),
            uses: Vec::new(),
            forward: Vec::new(),
            edge_of_side: vec![0; mesh.faces.len()],
        };
        let mut last = None;
        for (key, side) in keys {
            if last != Some(key) {
                last = Some(key);
                t.edges.push([(key >> 32) as u32, key as u32]);
                t.uses.push(0);
                t.forward.push(0);
            }
            let e = t.edges.len() - 1;
            t.uses[e] += 1;
            let (a, b) = ends(side);
            t.forward[e] += u32::from(a < b);
            t.edge_of_side[side] = e as u32;
        }
        t
    }

    /// Edges used by exactly one face side.
    fn boundary_edges(&self) -> Vec<[u32; 2]> {
        self.edges
            .iter()
            .zip(&self.uses)
            .filter(|(_, u)| **u == 1)
            .map(|(e, _)| *e)
            .collect()
    }
}

/// Boundary edges (used by exactly one face side) and what touches them.
#[derive(Debug, Clone, PartialEq)]
pub struct Boundary {
    /// #V: the vertex is an end of a boundary edge.
    pub vertices: Vec<bool>,
    /// #F: the face has a boundary edge among its sides.
    pub faces: Vec<bool>,
    /// Number of boundary edges.
    pub num_edges: usize,
    /// Number of boundary curves (components of the boundary-edge graph).
    pub num_loops: usize,
}

/// Boundary edges, vertices and faces (PyMesh's `mesh.boundary_edges`).
///
/// # Errors
/// [`AlgoError::InvalidMesh`] for an invalid mesh.
pub fn boundary(mesh: &Mesh) -> Result<Boundary, AlgoError> {
    check(mesh)?;
    let edges = Sides::new(mesh);
    let boundary = edges.boundary_edges();
    let mut vertices = vec![false; mesh.num_vertices()];
    for e in &boundary {
        vertices[e[0] as usize] = true;
        vertices[e[1] as usize] = true;
    }
    let k = mesh.vertex_per_face;
    let faces = edges
        .edge_of_side
        .par_chunks_exact(k)
        .map(|s| s.iter().any(|&e| edges.uses[e as usize] == 1))
        .collect();
    Ok(Boundary {
        vertices,
        faces,
        num_edges: boundary.len(),
        num_loops: num_boundary_loops(mesh, &boundary),
    })
}

/// Exactly degenerate faces, as PyMesh's `get_degenerated_faces`.
#[derive(Debug, Clone, PartialEq)]
pub struct Degenerated {
    /// #F: the face is degenerate.
    pub faces: Vec<bool>,
    /// Faces with a repeated vertex index.
    pub num_combinatorial: usize,
    /// Faces with distinct indices whose points are exactly collinear.
    pub num_geometrical: usize,
}

/// Whether face `f` repeats an index (combinatorial) or, with distinct indices,
/// has its points exactly collinear (geometrical): the rule of
/// [`pymesh_core::topology::degenerate_faces`], face by face.
fn degenerate_kind(mesh: &Mesh, f: &[u32]) -> (bool, bool) {
    if (0..f.len()).any(|i| f[i + 1..].contains(&f[i])) {
        return (true, false);
    }
    let p = |i: usize| mesh.point3(f[i] as usize);
    (false, (2..f.len()).all(|i| collinear3d(p(0), p(1), p(i))))
}

/// Flags the exactly degenerate faces (repeated index, or collinear points).
/// The counts equal [`pymesh_core::topology::degenerate_faces`].
///
/// # Errors
/// [`AlgoError::InvalidMesh`] for an invalid mesh.
pub fn degenerated_faces(mesh: &Mesh) -> Result<Degenerated, AlgoError> {
    check(mesh)?;
    let kinds: Vec<(bool, bool)> = mesh
        .faces
        .par_chunks_exact(mesh.vertex_per_face)
        .map(|f| degenerate_kind(mesh, f))
        .collect();
    Ok(Degenerated {
        faces: kinds.iter().map(|&(c, g)| c || g).collect(),
        num_combinatorial: kinds.iter().filter(|k| k.0).count(),
        num_geometrical: kinds.iter().filter(|k| k.1).count(),
    })
}

/// Whether all points of face `f` lie exactly on one line (or coincide): then and
/// only then its area is exactly zero (a triangle with a repeated index included;
/// a quad is zero only when its four points are collinear).
fn zero_area(mesh: &Mesh, f: &[u32]) -> bool {
    let p = |i: usize| mesh.point3(f[i] as usize);
    let a = p(0);
    let Some(b) = (1..f.len()).map(p).find(|&q| q != a) else {
        return true;
    };
    (1..f.len()).all(|i| collinear3d(a, b, p(i)))
}

/// #F: faces whose area is exactly 0 (PyMesh's `face_area == 0.0`), decided by
/// exact collinearity rather than a rounded area.
///
/// # Errors
/// [`AlgoError::InvalidMesh`] for an invalid mesh.
pub fn zero_area_faces(mesh: &Mesh) -> Result<Vec<bool>, AlgoError> {
    check(mesh)?;
    Ok(mesh
        .faces
        .par_chunks_exact(mesh.vertex_per_face)
        .map(|f| zero_area(mesh, f))
        .collect())
}

/// Manifoldness per vertex and per face side, as PyMesh's `is_vertex_manifold`
/// and `is_edge_manifold`.
#[derive(Debug, Clone, PartialEq)]
pub struct NonManifold {
    /// #V: the vertex's faces form one fan through edges at the vertex (or it has
    /// at most one face).
    pub vertex_manifold: Vec<bool>,
    /// #F × vertex_per_face: side `(i, i+1)` of the face is used by at most two faces.
    pub edge_manifold: Vec<bool>,
    /// Number of unique edges used by more than two faces.
    pub num_non_manifold_edges: usize,
}

/// Reusable buffers of [`one_fan`].
#[derive(Default)]
struct FanScratch {
    spokes: Vec<(u32, u32)>,
    parent: Vec<u32>,
}

/// Whether the faces of vertex `v` (`faces`, indices into the mesh) form one fan:
/// faces joined through the edges they share at `v` (union-find over the faces,
/// as [`pymesh_core::topology::num_non_manifold_vertices`]).
fn one_fan(mesh: &Mesh, v: u32, faces: &[u32], s: &mut FanScratch) -> bool {
    if faces.len() <= 1 {
        return true;
    }
    let k = mesh.vertex_per_face;
    s.spokes.clear();
    for (local, &fi) in faces.iter().enumerate() {
        let f = mesh.face(fi as usize);
        for i in 0..k {
            if f[i] == v {
                s.spokes.push((f[(i + 1) % k], local as u32));
                s.spokes.push((f[(i + k - 1) % k], local as u32));
            }
        }
    }
    s.spokes.sort_unstable();
    s.parent.clear();
    s.parent.extend(0..faces.len() as u32);
    fn find(parent: &mut [u32], mut x: u32) -> u32 {
        while parent[x as usize] != x {
            let p = parent[parent[x as usize] as usize];
            parent[x as usize] = p;
            x = p;
        }
        x
    }
    let mut components = faces.len();
    for w in 0..s.spokes.len().saturating_sub(1) {
        let (a, b) = (s.spokes[w], s.spokes[w + 1]);
        if a.0 == b.0 {
            let (ra, rb) = (find(&mut s.parent, a.1), find(&mut s.parent, b.1));
            if ra != rb {
                s.parent[ra as usize] = rb;
                components -= 1;
            }
        }
    }
    components == 1
}

/// Vertex and edge manifoldness. The numbers of `false` entries agree with
/// [`pymesh_core::topology::num_non_manifold_vertices`] and
/// [`EdgeTable::num_non_manifold_edges`](pymesh_core::topology::EdgeTable::num_non_manifold_edges).
///
/// # Errors
/// [`AlgoError::InvalidMesh`] for an invalid mesh.
pub fn non_manifold(mesh: &Mesh) -> Result<NonManifold, AlgoError> {
    check(mesh)?;
    let (offsets, index) = vertex_face_adjacency(mesh);
    let vertex_manifold = (0..mesh.num_vertices())
        .into_par_iter()
        .map_init(FanScratch::default, |scratch, v| {
            one_fan(mesh, v as u32, &index[offsets[v]..offsets[v + 1]], scratch)
        })
        .collect();
    let edges = Sides::new(mesh);
    let edge_manifold = edges
        .edge_of_side
        .par_iter()
        .map(|&e| edges.uses[e as usize] <= 2)
        .collect();
    Ok(NonManifold {
        vertex_manifold,
        edge_manifold,
        num_non_manifold_edges: edges.uses.iter().filter(|&&u| u > 2).count(),
    })
}

/// Edges whose faces disagree in orientation.
#[derive(Debug, Clone, PartialEq)]
pub struct NonOriented {
    /// #V: the vertex is an end of a non-oriented edge.
    pub vertices: Vec<bool>,
    /// Number of non-oriented edges.
    pub num_edges: usize,
}

/// Flags the ends of every non-oriented edge: an interior edge whose uses do not
/// cancel out in direction (two faces traversing it the same way), or an edge from
/// a vertex to itself — [`EdgeTable::num_non_oriented_edges`](pymesh_core::topology::EdgeTable::num_non_oriented_edges)'s rule. Unlike
/// PyMesh's script, boundary edges (one use) are not flagged.
///
/// # Errors
/// [`AlgoError::InvalidMesh`] for an invalid mesh.
pub fn non_oriented_edges(mesh: &Mesh) -> Result<NonOriented, AlgoError> {
    check(mesh)?;
    let edges = Sides::new(mesh);
    let mut vertices = vec![false; mesh.num_vertices()];
    let mut num_edges = 0;
    for (e, (&u, &f)) in edges
        .edges
        .iter()
        .zip(edges.uses.iter().zip(&edges.forward))
    {
        if e[0] == e[1] || (u != 1 && 2 * f != u) {
            num_edges += 1;
            vertices[e[0] as usize] = true;
            vertices[e[1] as usize] = true;
        }
    }
    Ok(NonOriented {
        vertices,
        num_edges,
    })
}

fn require_tets(mesh: &Mesh, name: &str) -> Result<(), AlgoError> {
    let why = if mesh.dim != 3 {
        Some("it needs a 3D tet mesh; this mesh is 2D".to_string())
    } else if mesh.voxels.is_empty() {
        Some("it needs tets; this mesh has no voxels".to_string())
    } else if mesh.vertex_per_voxel != 4 {
        Some("it needs tets; this mesh has hexes".to_string())
    } else {
        None
    };
    match why {
        Some(why) => Err(AlgoError::Undefined {
            name: name.to_string(),
            why,
        }),
        None => Ok(()),
    }
}

/// #C: exact orientation of every tet, PyMesh's `orientation`: +1 positive volume
/// (`det(v1 - v0, v2 - v0, v3 - v0) > 0`), 0 flat, -1 inverted.
///
/// # Errors
/// [`AlgoError::Undefined`] unless the mesh is a 3D tet mesh;
/// [`AlgoError::InvalidMesh`] for an invalid mesh.
pub fn tet_orientation(mesh: &Mesh) -> Result<Vec<i8>, AlgoError> {
    check(mesh)?;
    require_tets(mesh, "orientation")?;
    Ok(mesh
        .voxels
        .par_chunks_exact(4)
        .map(|t| {
            let p = |i: usize| mesh.point3(t[i] as usize);
            orient3d(p(0), p(1), p(2), p(3))
        })
        .collect())
}

/// #C: PyMesh's `is_delaunay`: +1 when the tet is strictly locally Delaunay, 0 when
/// cospherical, -1 when not.
///
/// For every face the tet shares with another tet, the neighbour's vertex opposite
/// that face is tested against the tet's circumsphere (exact insphere): inside makes
/// the tet -1; otherwise on the sphere makes it 0; +1 when every such vertex is
/// strictly outside (a tet with no neighbour is +1). A flat tet has no circumsphere
/// and is -1. Faces shared by more than two tets test every pair.
///
/// # Errors
/// [`AlgoError::Undefined`] unless the mesh is a 3D tet mesh;
/// [`AlgoError::InvalidMesh`] for an invalid mesh.
pub fn delaunay(mesh: &Mesh) -> Result<Vec<i8>, AlgoError> {
    check(mesh)?;
    require_tets(mesh, "delaunay")?;
    let nc = mesh.num_voxels();
    // (sorted face, tet, local vertex opposite the face).
    let mut sides: Vec<([u32; 3], u32, u8)> = mesh
        .voxels
        .par_chunks_exact(4)
        .enumerate()
        .flat_map_iter(|(c, t)| {
            (0..4u8).map(move |k| {
                let mut key = [0u32; 3];
                let mut n = 0;
                for (j, &v) in t.iter().enumerate() {
                    if j != k as usize {
                        key[n] = v;
                        n += 1;
                    }
                }
                key.sort_unstable();
                (key, c as u32, k)
            })
        })
        .collect();
    sides.par_sort_unstable();
    // Neighbour pairs: (tet, opposite vertex of the neighbour), both ways.
    let mut tests: Vec<(u32, u32)> = Vec::new();
    let mut i = 0;
    while i < sides.len() {
        let mut j = i + 1;
        while j < sides.len() && sides[j].0 == sides[i].0 {
            j += 1;
        }
        for a in &sides[i..j] {
            for b in &sides[i..j] {
                if a.1 != b.1 {
                    let opposite = mesh.voxel(b.1 as usize)[b.2 as usize];
                    tests.push((a.1, opposite));
                }
            }
        }
        i = j;
    }
    tests.par_sort_unstable();
    let starts: Vec<usize> = (0..=nc)
        .map(|c| tests.partition_point(|t| (t.0 as usize) < c))
        .collect();
    Ok((0..nc)
        .into_par_iter()
        .map(|c| {
            let t = mesh.voxel(c);
            let p = |i: usize| mesh.point3(t[i] as usize);
            if orient3d(p(0), p(1), p(2), p(3)) == 0 {
                return -1;
            }
            let mut worst = 1i8;
            for &(_, e) in &tests[starts[c]..starts[c + 1]] {
                match insphere(p(0), p(1), p(2), p(3), mesh.point3(e as usize)) {
                    None | Some(1) => return -1,
                    Some(0) => worst = 0,
                    _ => {}
                }
            }
            worst
        })
        .collect())
}

fn percent(part: usize, whole: usize) -> Value {
    if whole == 0 {
        Value::Null
    } else {
        json!(100.0 * part as f64 / whole as f64)
    }
}

/// Runs analysis `kind` and names its results as PyMesh's scripts do.
///
/// Attributes (flags are 1.0 / 0.0):
/// - boundary edges: `boundary_vertices` (#V), `boundary_faces` (#F);
///   boundary vertices: `boundary_vertices`;
///   counts `num_boundary_edges, num_boundary_loops, num_boundary_vertices,
///   num_boundary_faces`;
/// - degenerate faces: `degenerated_faces` (#F), `degenerated` (#V, vertices of
///   degenerate faces); counts `num_degenerated_faces,
///   num_combinatorial_degenerated_faces, num_geometrical_degenerated_faces,
///   num_degenerated_vertices`;
/// - non-manifold: `faces_adj_nonmanifold_edge` (#F), `faces_adj_nonmanifold_vertex`
///   (#F), `vertex_manifold` (#V, 1 = manifold), `edge_manifold` (#F × vertex_per_face,
///   1 = manifold side); counts `num_non_manifold_edges, num_non_manifold_vertices,
///   num_faces_adj_nonmanifold_edge, num_faces_adj_nonmanifold_vertex`;
/// - non-oriented edges: `non_oriented` (#V); counts `num_non_oriented_edges,
///   num_flagged_vertices`;
/// - zero-area faces: `zero_faces` (#V, vertices of zero-area faces, PyMesh's) and
///   `zero_area_faces` (#F); counts `num_zero_area_faces, num_flagged_vertices`;
/// - inverted tets: `orientation` (#C, -1/0/+1); counts `num_positive_tets,
///   num_inverted_tets, num_degenerated_tets`;
/// - Delaunay: `delaunay` (#C, -1/0/+1); counts `num_strictly_delaunay,
///   num_cospherical, num_not_delaunay` and `percent_` of each (of #C, null when
///   there are no tets).
///
/// # Errors
/// As the analysis run.
pub fn highlight(mesh: &Mesh, kind: Kind) -> Result<Highlighted, AlgoError> {
    let mut counts = Map::new();
    let mut put = |k: &str, v: Value| {
        counts.insert(k.to_string(), v);
    };
    let attributes = match kind {
        Kind::BoundaryEdges | Kind::BoundaryVertices => {
            let b = boundary(mesh)?;
            put("num_boundary_edges", json!(b.num_edges));
            put("num_boundary_loops", json!(b.num_loops));
            put("num_boundary_vertices", json!(count(&b.vertices)));
            let mut a = vec![(
                "boundary_vertices",
                Attribute::new(Domain::Vertex, 1, flags(&b.vertices)),
            )];
            if kind == Kind::BoundaryEdges {
                put("num_boundary_faces", json!(count(&b.faces)));
                a.push((
                    "boundary_faces",
                    Attribute::new(Domain::Face, 1, flags(&b.faces)),
                ));
            }
            a
        }
        Kind::DegenerateFaces => {
            let d = degenerated_faces(mesh)?;
            let vertices = vertices_of_faces(mesh, &d.faces);
            put("num_degenerated_faces", json!(count(&d.faces)));
            put(
                "num_combinatorial_degenerated_faces",
                json!(d.num_combinatorial),
            );
            put(
                "num_geometrical_degenerated_faces",
                json!(d.num_geometrical),
            );
            put("num_degenerated_vertices", json!(count(&vertices)));
            vec![
                (
                    "degenerated_faces",
                    Attribute::new(Domain::Face, 1, flags(&d.faces)),
                ),
                (
                    "degenerated",
                    Attribute::new(Domain::Vertex, 1, flags(&vertices)),
                ),
            ]
        }
        Kind::NonManifold => {
            let n = non_manifold(mesh)?;
            let k = mesh.vertex_per_face;
            let adj_edge: Vec<bool> = n
                .edge_manifold
                .chunks_exact(k)
                .map(|s| s.iter().any(|&m| !m))
                .collect();
            let adj_vertex: Vec<bool> = mesh
                .face_iter()
                .map(|f| f.iter().any(|&v| !n.vertex_manifold[v as usize]))
                .collect();
            put("num_non_manifold_edges", json!(n.num_non_manifold_edges));
            put(
                "num_non_manifold_vertices",
                json!(n.vertex_manifold.iter().filter(|m| !**m).count()),
            );
            put("num_faces_adj_nonmanifold_edge", json!(count(&adj_edge)));
            put(
                "num_faces_adj_nonmanifold_vertex",
                json!(count(&adj_vertex)),
            );
            vec![
                (
                    "faces_adj_nonmanifold_edge",
                    Attribute::new(Domain::Face, 1, flags(&adj_edge)),
                ),
                (
                    "faces_adj_nonmanifold_vertex",
                    Attribute::new(Domain::Face, 1, flags(&adj_vertex)),
                ),
                (
                    "vertex_manifold",
                    Attribute::new(Domain::Vertex, 1, flags(&n.vertex_manifold)),
                ),
                (
                    "edge_manifold",
                    Attribute::new(Domain::Face, k, flags(&n.edge_manifold)),
                ),
            ]
        }
        Kind::NonOrientedEdges => {
            let n = non_oriented_edges(mesh)?;
            put("num_non_oriented_edges", json!(n.num_edges));
            put("num_flagged_vertices", json!(count(&n.vertices)));
            vec![(
                "non_oriented",
                Attribute::new(Domain::Vertex, 1, flags(&n.vertices)),
            )]
        }
        Kind::ZeroAreaFaces => {
            let faces = zero_area_faces(mesh)?;
            let vertices = vertices_of_faces(mesh, &faces);
            put("num_zero_area_faces", json!(count(&faces)));
            put("num_flagged_vertices", json!(count(&vertices)));
            vec![
                (
                    "zero_faces",
                    Attribute::new(Domain::Vertex, 1, flags(&vertices)),
                ),
                (
                    "zero_area_faces",
                    Attribute::new(Domain::Face, 1, flags(&faces)),
                ),
            ]
        }
        Kind::InvertedTets | Kind::Delaunay => {
            let (name, values, labels) = if kind == Kind::InvertedTets {
                let o = tet_orientation(mesh)?;
                (
                    "orientation",
                    o,
                    [
                        "num_positive_tets",
                        "num_degenerated_tets",
                        "num_inverted_tets",
                    ],
                )
            } else {
                let d = delaunay(mesh)?;
                (
                    "delaunay",
                    d,
                    [
                        "num_strictly_delaunay",
                        "num_cospherical",
                        "num_not_delaunay",
                    ],
                )
            };
            let n = values.len();
            for (label, sign) in labels.iter().zip([1i8, 0, -1]) {
                let c = values.iter().filter(|&&v| v == sign).count();
                put(label, json!(c));
                if kind == Kind::Delaunay {
                    put(&label.replacen("num_", "percent_", 1), percent(c, n));
                }
            }
            let values = values.iter().map(|&v| f64::from(v)).collect();
            vec![(name, Attribute::new(Domain::Voxel, 1, values))]
        }
    };
    Ok(Highlighted { attributes, counts })
}

#[cfg(test)]
mod tests {
    use super::*;
    use pymesh_core::topology::{EdgeTable, degenerate_faces, num_non_manifold_vertices};

    /// Unit cube surface, outward (12 triangles).
    fn cube() -> Mesh {
        let v = vec![
            0., 0., 0., 1., 0., 0., 1., 1., 0., 0., 1., 0., 0., 0., 1., 1., 0., 1., 1., 1., 1., 0.,
            1., 1.,
        ];
        let f = vec![
            0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4, 1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7,
            6, 3, 0, 4, 3, 4, 7,
        ];
        Mesh::from_faces(3, v, f, 3).unwrap()
    }

    fn tets(vertices: Vec<f64>, voxels: Vec<u32>) -> Mesh {
        Mesh {
            vertices,
            voxels,
            ..Mesh::empty(3)
        }
    }

    #[test]
    fn boundary_of_an_open_cube() {
        let mut m = cube();
        m.faces.truncate(30); // drop the two triangles of the side x = 0
        let b = boundary(&m).unwrap();
        assert_eq!((b.num_edges, b.num_loops), (4, 1));
        assert_eq!(count(&b.vertices), 4);
        // One triangle of each neighbouring side has a side on the hole.
        assert_eq!(count(&b.faces), 4);
        let closed = boundary(&cube()).unwrap();
        assert_eq!((closed.num_edges, count(&closed.faces)), (0, 0));
    }

    #[test]
    fn degenerate_and_zero_area() {
        // 0: fine, 1: collinear, 2: repeated index, 3: two coincident points.
        let m = Mesh::from_faces(
            3,
            vec![0., 0., 0., 1., 0., 0., 2., 0., 0., 0., 1., 0., 0., 0., 0.],
            vec![0, 1, 3, 0, 1, 2, 1, 1, 3, 0, 4, 3],
            3,
        )
        .unwrap();
        let d = degenerated_faces(&m).unwrap();
        assert_eq!(d.faces, vec![false, true, true, true]);
        assert_eq!((d.num_combinatorial, d.num_geometrical), (1, 2));
        assert_eq!(degenerate_faces(&m).total(), 3);
        assert_eq!(zero_area_faces(&m).unwrap(), vec![false, true, true, true]);
        let h = highlight(&m, Kind::ZeroAreaFaces).unwrap();
        assert_eq!(h.counts["num_zero_area_faces"], 3);
        assert_eq!(h.attributes[0].1.values, vec![1., 1., 1., 1., 1.]);
        let h = highlight(&m, Kind::DegenerateFaces).unwrap();
        assert_eq!(h.counts["num_degenerated_vertices"], 5);
    }

    #[test]
    fn quads_zero_area_only_when_collinear() {
        let m = Mesh::from_faces(
            3,
            vec![0., 0., 0., 1., 0., 0., 1., 1., 0., 2., 0., 0., 3., 0., 0.],
            vec![0, 1, 2, 2, 0, 1, 3, 4],
            4,
        )
        .unwrap();
        // Repeated index 2 in the first quad: degenerate, but its area is a triangle's.
        assert_eq!(degenerated_faces(&m).unwrap().faces, vec![true, true]);
        assert_eq!(zero_area_faces(&m).unwrap(), vec![false, true]);
    }

    #[test]
    fn bowtie_and_fin() {
        // Two triangles sharing only vertex 0: vertex 0 is non-manifold.
        let b = Mesh::from_faces(
            3,
            vec![0., 0., 0., 1., 0., 0., 0., 1., 0., -1., 0., 0., 0., -1., 0.],
            vec![0, 1, 2, 0, 3, 4],
            3,
        )
        .unwrap();
        let n = non_manifold(&b).unwrap();
        assert_eq!(n.vertex_manifold, vec![false, true, true, true, true]);
        assert_eq!(num_non_manifold_vertices(&b), 1);
        assert_eq!(n.num_non_manifold_edges, 0);
        let h = highlight(&b, Kind::NonManifold).unwrap();
        assert_eq!(h.counts["num_faces_adj_nonmanifold_vertex"], 2);
        assert_eq!(h.counts["num_faces_adj_nonmanifold_edge"], 0);
        // Three triangles on edge (0, 1): a fin.
        let fin = Mesh::from_faces(
            3,
            vec![0., 0., 0., 1., 0., 0., 0., 1., 0., 0., -1., 0., 0., 0., 1.],
            vec![0, 1, 2, 1, 0, 3, 0, 1, 4],
            3,
        )
        .unwrap();
        let n = non_manifold(&fin).unwrap();
        assert_eq!(n.num_non_manifold_edges, 1);
        assert_eq!(
            n.edge_manifold,
            vec![false, true, true, false, true, true, false, true, true]
        );
        assert!(n.vertex_manifold.iter().all(|&m| m));
    }

    #[test]
    fn flipped_face() {
        let mut m = cube();
        m.faces.swap(0, 1); // (0, 2, 1) -> (2, 0, 1): reversed
        let n = non_oriented_edges(&m).unwrap();
        assert_eq!(n.num_edges, 3);
        assert_eq!(count(&n.vertices), 3);
        assert!(n.vertices[0] && n.vertices[1] && n.vertices[2]);
        assert_eq!(non_oriented_edges(&cube()).unwrap().num_edges, 0);
    }

    #[test]
    fn orientation_signs() {
        let v = vec![0., 0., 0., 1., 0., 0., 0., 1., 0., 0., 0., 1., 1., 1., 0.];
        let m = tets(v, vec![0, 1, 2, 3, 1, 0, 2, 3, 0, 1, 2, 4]);
        assert_eq!(tet_orientation(&m).unwrap(), vec![1, -1, 0]);
        assert!(matches!(
            tet_orientation(&cube()),
            Err(AlgoError::Undefined { .. })
        ));
    }

    #[test]
    fn delaunay_pairs() {
        // Two tets on the face (0, 1, 2); apex 3 above, apex 4 below.
        let base = vec![0., 0., 0., 1., 0., 0., 0., 1., 0., 0.2, 0.2, 1.];
        let with = |apex: [f64; 3]| {
            let mut v = base.clone();
            v.extend(apex);
            tets(v, vec![0, 1, 2, 3, 0, 2, 1, 4])
        };
        // Far below: outside each other's circumspheres.
        assert_eq!(delaunay(&with([0.2, 0.2, -1.])).unwrap(), vec![1, 1]);
        // Just below the base, inside the first tet's circumsphere: both fail.
        assert_eq!(delaunay(&with([0.3, 0.3, -0.01])).unwrap(), vec![-1, -1]);
        // The vertices of a cube are cospherical.
        let c = cube();
        let m = tets(c.vertices.clone(), vec![0, 1, 2, 5, 0, 2, 3, 7]);
        // These share only edge (0, 2): no common face, both +1.
        assert_eq!(delaunay(&m).unwrap(), vec![1, 1]);
        // Two tets of the cube sharing face (0, 2, 6): the opposite vertices lie on the
        // cube's circumsphere, which is both tets' circumsphere.
        let m = tets(c.vertices, vec![0, 1, 2, 6, 0, 2, 3, 6]);
        assert_eq!(delaunay(&m).unwrap(), vec![0, 0]);
        let h = highlight(&m, Kind::Delaunay).unwrap();
        assert_eq!(h.counts["num_cospherical"], 2);
        assert_eq!(h.counts["percent_cospherical"], 100.0);
    }

    #[test]
    fn flat_tet_is_not_delaunay() {
        let v = vec![0., 0., 0., 1., 0., 0., 0., 1., 0., 1., 1., 0.];
        assert_eq!(delaunay(&tets(v, vec![0, 1, 2, 3])).unwrap(), vec![-1]);
    }

    #[test]
    fn sides_agree_with_the_edge_table() {
        let fin = Mesh::from_faces(
            3,
            vec![0., 0., 0., 1., 0., 0., 0., 1., 0., 0., -1., 0., 0., 0., 1.],
            vec![0, 1, 2, 1, 0, 3, 0, 1, 4, 2, 2, 4],
            3,
        )
        .unwrap();
        let mut open = cube();
        open.faces.truncate(30);
        let quads = Mesh::from_faces(
            3,
            vec![
                0., 0., 0., 1., 0., 0., 1., 1., 0., 0., 1., 0., 2., 0., 0., 2., 1., 0.,
            ],
            vec![0, 1, 2, 3, 1, 4, 5, 2],
            4,
        )
        .unwrap();
        for m in [cube(), open, fin, quads] {
            let (s, t) = (Sides::new(&m), EdgeTable::new(&m));
            assert_eq!(
                (&s.edges, &s.uses, &s.forward),
                (&t.edges, &t.uses, &t.forward)
            );
            let k = m.vertex_per_face;
            for (side, &e) in s.edge_of_side.iter().enumerate() {
                let f = m.face(side / k);
                let (a, b) = (f[side % k], f[(side % k + 1) % k]);
                assert_eq!(s.edges[e as usize], [a.min(b), a.max(b)]);
            }
        }
    }

    #[test]
    fn same_for_any_thread_count() {
        let mut m = cube();
        m.faces.truncate(30);
        let one = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build()
            .unwrap()
            .install(|| highlight(&m, Kind::NonManifold).unwrap());
        assert_eq!(one, highlight(&m, Kind::NonManifold).unwrap());
    }
}
