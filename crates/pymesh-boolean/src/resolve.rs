//! `resolve_self_intersection`: split every face along its intersections with the
//! others, so that faces meet only at shared vertices and edges.
//!
//! Pairs meeting in a point or a segment give points and constraint segments to both
//! faces; coplanar overlapping faces are triangulated together, as one cluster (so
//! their common parts come out as identical triangles). In each cluster, constraint
//! segments that cross get their three-plane crossing point, then one constrained
//! triangulation ([`crate::triangulate`]) in the projection that drops the cluster's
//! dominant normal axis. Points stay exact until the output is rounded.

use crate::BooleanError;
use crate::pair::{Contact, Pt, drop_axis, project_orient};
use crate::prepare::Prepared;
use crate::round::round_faces;
use crate::store::{PlaneKey, PointKey, Points};
use crate::triangulate::{TriangulateError, Triangulation};
use pymesh_core::topology::UnionFind;
use pymesh_core::{Domain, Mesh};
use pymesh_predicates::implicit::{PointRef, incircle, orient2d};
use rayon::prelude::*;
use std::collections::HashMap;

/// A resolved arrangement: exact points and the faces on them.
pub struct Arrangement<'a> {
    pub prepared: &'a Prepared,
    pub points: Points<'a>,
    /// Output triangles on point ids, each oriented like its source face.
    pub faces: Vec<[u32; 3]>,
    /// The source face of each output triangle, as an index of `prepared.faces`.
    pub sources: Vec<u32>,
    /// Number of intersecting face pairs found.
    pub num_pairs: usize,
    /// The output triangles that come from clusters of coplanar faces (the only ones
    /// that can have identical copies), in increasing order.
    pub coplanar_pieces: Vec<u32>,
}

/// Triangles on point ids with their source faces.
type Pieces = Vec<([u32; 3], u32)>;

/// A constraint segment of a face: its ends and the plane that cut it out.
#[derive(Clone, Copy, Debug)]
struct Segment {
    a: u32,
    b: u32,
    support: PlaneKey,
}

#[derive(Default)]
struct FaceWork {
    points: Vec<u32>,
    segments: Vec<Segment>,
}

struct Cluster {
    faces: Vec<u32>,
    axis: usize,
    points: Vec<u32>,
    segments: Vec<Segment>,
}

fn key_of(p: Pt) -> PointKey {
    match p {
        Pt::Vertex(v) => PointKey::Vertex(v),
        Pt::EdgeFace(a, b, f) => PointKey::EdgeFace(a, b, f),
    }
}

/// Builds the arrangement of a prepared mesh.
pub fn arrange(prep: &Prepared) -> Result<Arrangement<'_>, BooleanError> {
    let contacts = prep.contacts();
    let nf = prep.faces.len();
    let mut points = Points::new(&prep.points, &prep.faces);
    let mut touched = vec![false; nf];
    let mut uf = UnionFind::new(nf);
    for &(i, j, c) in &contacts {
        touched[i as usize] = true;
        touched[j as usize] = true;
        if c == Contact::Coplanar {
            uf.union(i, j);
        }
    }
    // Input positions first, so that an implicit point equal to one of them merges
    // into it.
    for (f, t) in prep.faces.iter().enumerate() {
        if touched[f] {
            for &v in t {
                points.intern(PointKey::Vertex(v));
            }
        }
    }
    let mut work: HashMap<u32, FaceWork> = HashMap::new();
    for &(i, j, c) in &contacts {
        match c {
            Contact::None | Contact::Coplanar => {}
            Contact::Point(p) => {
                let id = points.intern(key_of(p));
                work.entry(i).or_default().points.push(id);
                work.entry(j).or_default().points.push(id);
            }
            Contact::Segment(p, q) => {
                let (a, b) = (points.intern(key_of(p)), points.intern(key_of(q)));
                for (f, other) in [(i, j), (j, i)] {
                    let w = work.entry(f).or_default();
                    w.points.extend([a, b]);
                    w.segments.push(Segment {
                        a,
                        b,
                        support: PlaneKey::Face(other),
                    });
                }
            }
        }
    }
    // Clusters: coplanar overlapping faces, in order of their first face.
    let mut root_cluster: HashMap<usize, usize> = HashMap::new();
    let mut clusters: Vec<Cluster> = Vec::new();
    for (f, &t) in touched.iter().enumerate() {
        if !t {
            continue;
        }
        let r = uf.find(f as u32) as usize;
        let c = *root_cluster.entry(r).or_insert_with(|| {
            clusters.push(Cluster {
                faces: Vec::new(),
                axis: drop_axis(prep.soup().corners(f as u32)),
                points: Vec::new(),
                segments: Vec::new(),
            });
            clusters.len() - 1
        });
        let cl = &mut clusters[c];
        cl.faces.push(f as u32);
        cl.points.extend(prep.faces[f]);
        if let Some(w) = work.remove(&(f as u32)) {
            cl.points.extend(w.points);
            cl.segments.extend(w.segments);
        }
    }
    for cl in &mut clusters {
        if cl.faces.len() > 1 {
            for &f in &cl.faces {
                let t = prep.faces[f as usize];
                for i in 0..3 {
                    let (a, b) = (t[i].min(t[(i + 1) % 3]), t[i].max(t[(i + 1) % 3]));
                    cl.segments.push(Segment {
                        a,
                        b,
                        support: PlaneKey::EdgeAxis(a, b, cl.axis as u8),
                    });
                }
            }
        }
        cl.points.sort_unstable();
        cl.points.dedup();
        cl.segments.sort_by_key(|s| (s.a.min(s.b), s.a.max(s.b)));
        cl.segments.dedup_by_key(|s| (s.a.min(s.b), s.a.max(s.b)));
    }
    // Crossings of constraint segments: found in parallel, interned in cluster order.
    let crossings: Vec<Vec<PointKey>> = clusters
        .par_iter()
        .map(|cl| crossings(&points, cl))
        .collect();
    for (cl, keys) in clusters.iter_mut().zip(crossings) {
        for k in keys {
            let id = points.intern(k);
            if id != u32::MAX {
                cl.points.push(id);
            }
        }
        cl.points.sort_unstable();
        cl.points.dedup();
    }
    // Triangulate every cluster.
    let pieces: Vec<Result<Pieces, TriangulateError>> = clusters
        .par_iter()
        .map(|cl| triangulate_cluster(prep, &points, cl))
        .collect();
    let mut faces = Vec::with_capacity(nf);
    let mut sources = Vec::with_capacity(nf);
    let mut coplanar_pieces = Vec::new();
    let mut piece_of = vec![usize::MAX; nf];
    for (c, cl) in clusters.iter().enumerate() {
        for &f in &cl.faces {
            piece_of[f as usize] = c;
        }
    }
    let pieces: Vec<Vec<([u32; 3], u32)>> = pieces
        .into_iter()
        .collect::<Result<_, _>>()
        .map_err(|e| BooleanError::Internal(format!("triangulation failed: {e:?}")))?;
    // Output in input face order: each untouched face, or its cluster's triangles
    // where the cluster's first face stood.
    for f in 0..nf {
        if !touched[f] {
            faces.push(prep.faces[f]);
            sources.push(f as u32);
        } else if clusters[piece_of[f]].faces[0] == f as u32 {
            let mut mine: Vec<([u32; 3], u32)> = pieces[piece_of[f]].clone();
            mine.sort_by_key(|&(_, s)| s);
            let joint = clusters[piece_of[f]].faces.len() > 1;
            for (t, s) in mine {
                if joint {
                    coplanar_pieces.push(faces.len() as u32);
                }
                faces.push(t);
                sources.push(s);
            }
        }
    }
    Ok(Arrangement {
        prepared: prep,
        points,
        faces,
        sources,
        num_pairs: contacts.len(),
        coplanar_pieces,
    })
}

/// The three-plane crossing points of the cluster's segments that cross properly.
fn crossings(points: &Points, cl: &Cluster) -> Vec<PointKey> {
    let k = cl.axis;
    let segs = &cl.segments;
    if segs.len() < 2 {
        return Vec::new();
    }
    let p = |id: u32| points.get(id);
    // Sweep along the first projected coordinate over rounded boxes, padded by an ulp
    // so that touching boxes are never missed.
    let i_axis = (k + 1) % 3;
    let j_axis = (k + 2) % 3;
    let bounds: Vec<[f64; 4]> = segs
        .iter()
        .map(|s| {
            let (a, b) = (p(s.a).to_f64(), p(s.b).to_f64());
            [
                a[i_axis].min(b[i_axis]).next_down().next_down(),
                a[i_axis].max(b[i_axis]).next_up().next_up(),
                a[j_axis].min(b[j_axis]).next_down().next_down(),
                a[j_axis].max(b[j_axis]).next_up().next_up(),
            ]
        })
        .collect();
    let mut order: Vec<usize> = (0..segs.len()).collect();
    order.sort_by(|&x, &y| bounds[x][0].total_cmp(&bounds[y][0]).then(x.cmp(&y)));
    let mut out = Vec::new();
    let plane = PlaneKey::Face(cl.faces[0]);
    for (n, &x) in order.iter().enumerate() {
        for &y in &order[n + 1..] {
            if bounds[y][0] > bounds[x][1] {
                break;
            }
            if bounds[y][2] > bounds[x][3] || bounds[x][2] > bounds[y][3] {
                continue;
            }
            let (s, t) = (&segs[x], &segs[y]);
            if s.a == t.a || s.a == t.b || s.b == t.a || s.b == t.b {
                continue;
            }
            let o1 = orient2d(p(s.a), p(s.b), p(t.a), k);
            let o2 = orient2d(p(s.a), p(s.b), p(t.b), k);
            if o1 * o2 >= 0 {
                continue;
            }
            let o3 = orient2d(p(t.a), p(t.b), p(s.a), k);
            let o4 = orient2d(p(t.a), p(t.b), p(s.b), k);
            if o3 * o4 >= 0 {
                continue;
            }
            let mut planes = [plane, s.support, t.support];
            planes.sort_unstable();
            out.push(PointKey::ThreePlanes(planes));
        }
    }
    out
}

/// The triangles of one cluster with their source faces.
fn triangulate_cluster(
    prep: &Prepared,
    points: &Points,
    cl: &Cluster,
) -> Result<Vec<([u32; 3], u32)>, TriangulateError> {
    let k = cl.axis;
    let ids = &cl.points;
    let local: HashMap<u32, u32> = ids
        .iter()
        .enumerate()
        .map(|(i, &g)| (g, i as u32))
        .collect();
    let pt = |l: u32| points.get(ids[l as usize]);
    let orient = |a: u32, b: u32, c: u32| orient2d(pt(a), pt(b), pt(c), k);
    let inside = |a: u32, b: u32, c: u32, d: u32| incircle(pt(a), pt(b), pt(c), pt(d), k);
    let rep = prep.faces[cl.faces[0] as usize].map(|v| local[&v]);
    let (a, b, c) = if orient(rep[0], rep[1], rep[2]) > 0 {
        (rep[0], rep[1], rep[2])
    } else {
        (rep[0], rep[2], rep[1])
    };
    let mut tri = Triangulation::new(ids.len(), orient, inside, a, b, c)?;
    for l in 0..ids.len() as u32 {
        if l != a && l != b && l != c {
            tri.insert(l)?;
        }
    }
    for s in &cl.segments {
        tri.insert_constraint(local[&s.a], local[&s.b])?;
    }
    tri.make_delaunay();
    let mut out = Vec::new();
    let single = cl.faces.len() == 1;
    for t in tri.triangles() {
        for &f in &cl.faces {
            let corners = prep.soup().corners(f);
            let sigma = project_orient(corners, k);
            if !single {
                let fv = corners.map(PointRef::Explicit);
                let inside = t.iter().all(|&l| {
                    (0..3).all(|i| orient2d(fv[i], fv[(i + 1) % 3], pt(l), k) * sigma >= 0)
                });
                if !inside {
                    continue;
                }
            }
            let g = t.map(|l| ids[l as usize]);
            out.push((if sigma > 0 { g } else { [g[0], g[2], g[1]] }, f));
        }
    }
    Ok(out)
}

/// What [`resolve_self_intersection`] reports.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ResolveInfo {
    pub num_intersecting_pairs: usize,
    pub num_new_vertices: usize,
    pub num_degenerate_faces_removed: usize,
    pub rounding: RoundingInfo,
}

/// Resolves the self-intersections of a 3D triangle mesh (PyMesh's
/// `resolve_self_intersection`): the output's faces meet only at shared vertices and
/// edges; attribute `face_sources` gives each output face's input face. Exact
/// throughout; the new vertices are rounded to the nearest doubles at the end.
/// Degenerate input faces (repeated vertex, collinear corners) are dropped.
pub fn resolve_self_intersection(mesh: &Mesh) -> Result<(Mesh, ResolveInfo), BooleanError> {
    let prep = Prepared::new(mesh)?;
    let arr = arrange(&prep)?;
    let (out, r) = arr.to_mesh(&arr.faces, |f| prep.original[arr.sources[f] as usize]);
    Ok((
        out,
        ResolveInfo {
            num_intersecting_pairs: arr.num_pairs,
            num_new_vertices: r.num_new_vertices,
            num_degenerate_faces_removed: prep.degenerate.len(),
            rounding: r,
        },
    ))
}

impl Arrangement<'_> {
    /// A mesh of `faces` (on point ids): the points rounded to doubles and the rounding
    /// verified and repaired ([`crate::round`]), vertices numbered by first use, and
    /// attribute `face_sources` from `source(index into faces)`. Also returns how many
    /// output vertices are constructed points and the repair's counts.
    pub fn to_mesh(
        &self,
        faces: &[[u32; 3]],
        source: impl Fn(usize) -> u32,
    ) -> (Mesh, RoundingInfo) {
        let r = round_faces(&self.points, faces);
        let mut mesh = Mesh::empty(3);
        mesh.vertices = r.coords.concat();
        mesh.faces = r.faces.concat();
        mesh.vertex_per_face = 3;
        let src: Vec<f64> = r.kept.iter().map(|&f| f64::from(source(f))).collect();
        // One value per face: the shape always matches.
        let _ = mesh.set_attribute("face_sources", Domain::Face, 1, src);
        let mut new: Vec<u32> = faces
            .iter()
            .flatten()
            .copied()
            .filter(|&v| !self.points.is_input(v))
            .collect();
        new.sort_unstable();
        new.dedup();
        (
            mesh,
            RoundingInfo {
                num_new_vertices: new.len(),
                num_collapsed: r.num_collapsed,
                num_left: r.num_left,
            },
        )
    }
}

/// What rounding did.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RoundingInfo {
    /// Constructed (intersection) points among the exact output's vertices.
    pub num_new_vertices: usize,
    /// Edges collapsed where rounding made faces cross.
    pub num_collapsed: usize,
    /// Crossing pairs left (0 unless the repair gave up).
    pub num_left: usize,
}
