//! `collapse_short_edges` (PyMesh's `ShortEdgeRemoval`, anchor §8.2): collapse
//! every edge at or below a length threshold, shortest first, without ever
//! making the surface non-manifold, flipping a face or (with `preserve_feature`)
//! merging feature lines.
//!
//! A collapse of edge ab is refused when
//! - the link condition fails (Dey, Edelsbrunner, Guha, Nekhayev 1999,
//!   "Topology preserving edge contraction": the vertices adjacent to both a and
//!   b must be exactly the apexes of the faces on ab), the edge has more than two
//!   faces, or it joins two boundary vertices through the interior; or a face
//!   would duplicate another (these keep a manifold input manifold);
//! - a surviving face would become exactly degenerate, turn by more than 60°
//!   (PyMesh's normal test, cos < 0.5) in 3D, or change orientation in 2D
//!   (exact orient2d), for every candidate position (midpoint, then each end);
//! - with `preserve_feature`: both ends lie on features (boundary, non-manifold
//!   or dihedral > `feature_angle` edges) but the edge is not one, or both are
//!   feature corners; an end on a feature keeps its position (along a feature
//!   line, one end's), so feature vertices stay at input feature vertices.
//!
//! Refused edges are retried after every round that changed something. A
//! connected component whose edges are all at or below the threshold is removed
//! (it is below the resolution asked for: PyMesh collapses a tiny sphere to
//! nothing). What is left short is counted in the info.

use std::cmp::Reverse;
use std::collections::{BinaryHeap, HashSet};

use pymesh_core::Mesh;
use pymesh_core::predicates::orient2d;

use super::surface::{P3, Surface, dot, normal};
use crate::{AlgoError, invalid};

/// Parameters of [`collapse_short_edges`] (PyMesh's names).
#[derive(Debug, Clone, PartialEq)]
pub struct CollapseParams {
    /// Absolute length threshold.
    pub abs_threshold: f64,
    /// When set, the threshold is this times the average edge length (overrides
    /// `abs_threshold`).
    pub rel_threshold: Option<f64>,
    /// Keep feature edges and corners in place.
    pub preserve_feature: bool,
    /// Dihedral angle (degrees) above which an edge is a feature.
    pub feature_angle: f64,
}

impl Default for CollapseParams {
    fn default() -> Self {
        CollapseParams {
            abs_threshold: 0.0,
            rel_threshold: None,
            preserve_feature: false,
            feature_angle: 30.0,
        }
    }
}

/// What [`collapse_short_edges`] did.
#[derive(Debug, Clone, PartialEq)]
pub struct CollapseInfo {
    /// The length threshold used.
    pub threshold: f64,
    /// Edges collapsed.
    pub num_edge_collapsed: usize,
    /// #F_out: the input face each output face is (PyMesh's `face_sources`).
    pub face_sources: Vec<u32>,
    /// Faces with a repeated vertex index in the input, dropped.
    pub num_degenerate_faces_removed: usize,
    /// Components whose edges were all at or below the threshold, removed.
    pub num_components_removed: usize,
    /// Edges at or below the threshold whose collapse was refused.
    pub num_short_edges_left: usize,
}

fn key(a: u32, b: u32) -> (u32, u32) {
    (a.min(b), a.max(b))
}

/// Average length of the unique edges of the triangles.
fn average_edge_length(s: &Surface) -> f64 {
    let mut edges: Vec<(u32, u32)> = Vec::new();
    for (i, f) in s.faces.iter().enumerate() {
        if s.alive[i] {
            for j in 0..3 {
                edges.push(key(f[j], f[(j + 1) % 3]));
            }
        }
    }
    edges.sort_unstable();
    edges.dedup();
    if edges.is_empty() {
        return 0.0;
    }
    edges.iter().map(|&(a, b)| s.len2(a, b).sqrt()).sum::<f64>() / edges.len() as f64
}

/// Feature edges: boundary, non-manifold, or dihedral angle above `angle` degrees.
fn feature_edges(s: &Surface, angle: f64) -> HashSet<(u32, u32)> {
    let cos = angle.to_radians().cos();
    let mut set = HashSet::new();
    for (i, f) in s.faces.iter().enumerate() {
        if !s.alive[i] {
            continue;
        }
        for j in 0..3 {
            let (a, b) = (f[j], f[(j + 1) % 3]);
            let faces = s.edge_faces(a, b);
            let sharp = match faces.as_slice() {
                [f0, f1] => {
                    let n0 = normal(s.points(s.faces[*f0 as usize]));
                    let n1 = normal(s.points(s.faces[*f1 as usize]));
                    let l = (dot(n0, n0) * dot(n1, n1)).sqrt();
                    // Degenerate neighbours decide nothing: not a feature.
                    l > 0.0 && dot(n0, n1) < cos * l
                }
                _ => true,
            };
            if sharp {
                set.insert(key(a, b));
            }
        }
    }
    set
}

struct Collapser {
    s: Surface,
    /// Collapses so far; `touched[v]` is the count when v's 1-ring last changed.
    clock: u64,
    touched: Vec<u64>,
    t2: f64,
    features: Option<HashSet<(u32, u32)>>,
    alive_v: Vec<bool>,
    heap: BinaryHeap<Reverse<(u64, u32, u32)>>,
}

/// How a vertex sits on the features: 0 free, 2 on a feature line, else a corner.
fn feature_class(s: &Surface, features: &HashSet<(u32, u32)>, v: u32) -> usize {
    s.neighbours(v)
        .into_iter()
        .filter(|&w| features.contains(&key(v, w)))
        .count()
}

impl Collapser {
    fn push(&mut self, a: u32, b: u32) {
        let l2 = self.s.len2(a, b);
        if l2 <= self.t2 {
            let (a, b) = key(a, b);
            self.heap.push(Reverse((l2.to_bits(), a, b)));
        }
    }

    /// Candidate positions for the merged vertex, best first; empty = refused.
    fn candidates(&self, a: u32, b: u32) -> Vec<P3> {
        let (pa, pb) = (self.s.pos[a as usize], self.s.pos[b as usize]);
        let mid = [
            0.5 * (pa[0] + pb[0]),
            0.5 * (pa[1] + pb[1]),
            0.5 * (pa[2] + pb[2]),
        ];
        let Some(features) = &self.features else {
            return vec![mid, pa, pb];
        };
        let (ca, cb) = (
            feature_class(&self.s, features, a),
            feature_class(&self.s, features, b),
        );
        match (ca, cb) {
            (0, 0) => vec![mid, pa, pb],
            (_, 0) => vec![pa],
            (0, _) => vec![pb],
            _ if !features.contains(&key(a, b)) => Vec::new(),
            // Along a feature line: an end stays, so feature vertices only ever sit
            // where the input had them.
            (2, 2) => vec![pa, pb],
            (_, 2) => vec![pa],
            (2, _) => vec![pb],
            _ => Vec::new(),
        }
    }

    /// Whether moving a and b to `p` keeps every surviving face valid.
    fn geometry_ok(&self, a: u32, b: u32, shared: &[u32], p: P3) -> bool {
        let s = &self.s;
        for &f in s.vf[a as usize].iter().chain(&s.vf[b as usize]) {
            if shared.contains(&f) {
                continue;
            }
            let face = s.faces[f as usize];
            let old = s.points(face);
            let new = face.map(|v| {
                if v == a || v == b {
                    p
                } else {
                    s.pos[v as usize]
                }
            });
            if s.dim == 2 {
                let o = |q: [P3; 3]| {
                    orient2d([q[0][0], q[0][1]], [q[1][0], q[1][1]], [q[2][0], q[2][1]])
                };
                let (before, after) = (o(old), o(new));
                if after == 0 || (before != 0 && before != after) {
                    return false;
                }
            } else {
                if s.degenerate(new) {
                    return false;
                }
                let (n0, n1) = (normal(old), normal(new));
                let l = (dot(n0, n0) * dot(n1, n1)).sqrt();
                if l > 0.0 && dot(n0, n1) < 0.5 * l {
                    return false;
                }
            }
        }
        true
    }

    /// Collapses edge ab if allowed; whether it did.
    fn try_collapse(&mut self, a: u32, b: u32) -> bool {
        let s = &self.s;
        let shared = s.edge_faces(a, b);
        if shared.is_empty() || shared.len() > 2 {
            return false;
        }
        // Link condition.
        let (na, nb) = (s.neighbours(a), s.neighbours(b));
        let mut common: Vec<u32> = na
            .iter()
            .copied()
            .filter(|v| *v != b && nb.binary_search(v).is_ok())
            .collect();
        common.sort_unstable();
        let mut apex: Vec<u32> = shared
            .iter()
            .map(|&f| {
                s.faces[f as usize]
                    .into_iter()
                    .find(|&v| v != a && v != b)
                    .expect("a triangle has a third vertex")
            })
            .collect();
        apex.sort_unstable();
        apex.dedup();
        if common != apex || apex.len() != shared.len() {
            return false;
        }
        if shared.len() == 2 && s.is_boundary_vertex(a) && s.is_boundary_vertex(b) {
            return false;
        }
        // No face may duplicate another after the merge.
        let sorted = |mut f: [u32; 3]| {
            f.sort_unstable();
            f
        };
        let around_a: Vec<[u32; 3]> = s.vf[a as usize]
            .iter()
            .filter(|f| !shared.contains(f))
            .map(|&f| sorted(s.faces[f as usize]))
            .collect();
        for &f in &s.vf[b as usize] {
            if shared.contains(&f) {
                continue;
            }
            let moved = sorted(s.faces[f as usize].map(|v| if v == b { a } else { v }));
            if around_a.contains(&moved) {
                return false;
            }
        }
        let Some(p) = self
            .candidates(a, b)
            .into_iter()
            .find(|&p| self.geometry_ok(a, b, &shared, p))
        else {
            return false;
        };
        // Apply: b merges into a at p.
        let pb = self.s.pos[b as usize];
        for f in shared {
            self.s.kill_face(f);
        }
        if let Some(features) = &mut self.features {
            features.remove(&key(a, b));
            for x in &nb {
                if *x != a && features.remove(&key(b, *x)) {
                    features.insert(key(a, *x));
                }
            }
        }
        let moved = std::mem::take(&mut self.s.vf[b as usize]);
        for &f in &moved {
            for v in &mut self.s.faces[f as usize] {
                if *v == b {
                    *v = a;
                }
            }
        }
        self.s.vf[a as usize].extend(moved);
        if p == pb && p != self.s.pos[a as usize] {
            self.s.vsource[a as usize] = self.s.vsource[b as usize];
        }
        self.s.pos[a as usize] = p;
        self.alive_v[b as usize] = false;
        self.clock += 1;
        self.touched[a as usize] = self.clock;
        for x in self.s.neighbours(a) {
            self.touched[x as usize] = self.clock;
            self.push(a, x);
        }
        true
    }
}

/// Collapses short edges (see the module doc) of a triangle mesh, 2D or 3D.
/// Returns the mesh (with the `face_sources` attribute; vertex and face attributes
/// copied from the surviving vertex and face) and the info.
///
/// # Errors
/// [`AlgoError::InvalidParameter`] for a negative or non-finite threshold or
/// feature angle; [`AlgoError::InvalidMesh`] for quads.
pub fn collapse_short_edges(
    mesh: &Mesh,
    params: &CollapseParams,
) -> Result<(Mesh, CollapseInfo), AlgoError> {
    if mesh.vertex_per_face != 3 && !mesh.faces.is_empty() {
        return Err(AlgoError::InvalidMesh(
            "collapse_short_edges needs triangles (use quad-to-tri first)".into(),
        ));
    }
    for (name, x) in [
        ("abs_threshold", Some(params.abs_threshold)),
        ("rel_threshold", params.rel_threshold),
    ] {
        if let Some(x) = x
            && !(x >= 0.0 && x.is_finite())
        {
            return Err(invalid(name, format!("must be finite and >= 0, got {x}")));
        }
    }
    if !(params.feature_angle >= 0.0 && params.feature_angle <= 180.0) {
        return Err(invalid(
            "feature_angle",
            format!("must be in [0, 180] degrees, got {}", params.feature_angle),
        ));
    }
    let (s, dropped) = Surface::new(mesh);
    let threshold = match params.rel_threshold {
        Some(r) => r * average_edge_length(&s),
        None => params.abs_threshold,
    };
    let features = params
        .preserve_feature
        .then(|| feature_edges(&s, params.feature_angle));
    let nv = s.pos.len();
    let mut c = Collapser {
        s,
        t2: threshold * threshold,
        features,
        alive_v: vec![true; nv],
        heap: BinaryHeap::new(),
        clock: 0,
        touched: vec![0; nv],
    };
    let mut edges: Vec<(u32, u32)> = Vec::new();
    for (i, f) in c.s.faces.iter().enumerate() {
        if c.s.alive[i] {
            for j in 0..3 {
                edges.push(key(f[j], f[(j + 1) % 3]));
            }
        }
    }
    edges.sort_unstable();
    edges.dedup();
    for (a, b) in edges {
        c.push(a, b);
    }
    let mut collapsed = 0;
    loop {
        let mut refused = Vec::new();
        let mut changed = false;
        while let Some(Reverse((l2, a, b))) = c.heap.pop() {
            if !c.alive_v[a as usize] || !c.alive_v[b as usize] {
                continue;
            }
            let now = c.s.len2(a, b);
            if now.to_bits() != l2 {
                c.push(a, b);
                continue;
            }
            if c.try_collapse(a, b) {
                collapsed += 1;
                changed = true;
            } else if !c.s.edge_faces(a, b).is_empty() {
                refused.push((a, b, c.clock));
            }
        }
        if !changed || refused.is_empty() {
            break;
        }
        // A refusal depends only on the 1-rings of a and b: retry only the edges
        // whose ends' neighbourhoods changed since they were refused.
        refused.sort_unstable();
        refused.dedup_by_key(|e| (e.0, e.1));
        let mut again = false;
        for (a, b, at) in refused {
            if c.alive_v[a as usize]
                && c.alive_v[b as usize]
                && (c.touched[a as usize] > at || c.touched[b as usize] > at)
            {
                c.push(a, b);
                again = true;
            }
        }
        if !again {
            break;
        }
    }
    let removed = remove_small_components(&mut c.s, c.t2);
    let mut short: Vec<(u32, u32)> = Vec::new();
    for (i, f) in c.s.faces.iter().enumerate() {
        if c.s.alive[i] {
            for j in 0..3 {
                let (a, b) = key(f[j], f[(j + 1) % 3]);
                if c.s.len2(a, b) <= c.t2 {
                    short.push((a, b));
                }
            }
        }
    }
    short.sort_unstable();
    short.dedup();
    let (mut out, face_sources) = c.s.to_mesh(mesh);
    out.attributes.insert(
        "face_sources".into(),
        crate::carry::index_attribute(pymesh_core::Domain::Face, &face_sources),
    );
    Ok((
        out,
        CollapseInfo {
            threshold,
            num_edge_collapsed: collapsed,
            face_sources,
            num_degenerate_faces_removed: dropped,
            num_components_removed: removed,
            num_short_edges_left: short.len(),
        },
    ))
}

/// Removes the edge-connected components all of whose edges are at most
/// `sqrt(t2)` long; returns how many.
fn remove_small_components(s: &mut Surface, t2: f64) -> usize {
    let nf = s.faces.len();
    let mut comp = vec![u32::MAX; nf];
    let mut removed = 0;
    for start in 0..nf {
        if !s.alive[start] || comp[start] != u32::MAX {
            continue;
        }
        comp[start] = start as u32;
        let mut stack = vec![start as u32];
        let mut members = Vec::new();
        let mut small = true;
        while let Some(f) = stack.pop() {
            members.push(f);
            let face = s.faces[f as usize];
            for j in 0..3 {
                let (a, b) = (face[j], face[(j + 1) % 3]);
                if s.len2(a, b) > t2 {
                    small = false;
                }
                for g in s.edge_faces(a, b) {
                    if comp[g as usize] == u32::MAX {
                        comp[g as usize] = start as u32;
                        stack.push(g);
                    }
                }
            }
        }
        if small {
            removed += 1;
            for f in members {
                s.kill_face(f);
            }
        }
    }
    removed
}
