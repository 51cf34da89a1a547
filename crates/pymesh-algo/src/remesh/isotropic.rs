//! Isotropic remeshing (`remesh --target-edge-length`) after Botsch & Kobbelt,
//! "A remeshing approach to multiresolution modeling" (SGP 2004).
//!
//! Each iteration, with `L` the target edge length:
//! 1. **split** every edge longer than 4/3·L at its midpoint (the two faces on it
//!    become four), globally longest first and only where it is the longest edge
//!    of its faces (Rivara's longest-edge bisection, which terminates and keeps
//!    the angles bounded), the pieces again until none is too long;
//! 2. **collapse** every edge shorter than 4/5·L into its midpoint (into the end
//!    on a feature, when one is), unless an edge of the merged vertex would reach
//!    4/3·L, the link
//!    condition fails (Dey, Edelsbrunner, Guha, Nekhayev 1999: the common
//!    neighbours of the two ends are exactly the apexes of the edge's faces), a
//!    vertex would drop below valence 3 (2 on the boundary), or a surviving face
//!    would become degenerate or turn its normal by 90° or more;
//! 3. **flip** every interior edge whose flip lowers the total deviation of the
//!    four vertices' valences from 6 (4 on the boundary), unless the opposite
//!    edge exists already or one of the two new faces would fold over (its
//!    normal against the two old faces' sum or the other new face's);
//! 4. **smooth**: move every free vertex to its neighbours' centroid, minus the
//!    component along its (area-weighted) normal, i.e. within its tangent plane;
//! 5. **project** every moved vertex onto the *input* surface: the closest point
//!    of an AABB tree over the input triangles ([`crate::spatial::AabbTree`]).
//!
//! Features. Boundary edges, non-manifold edges (more than two faces) and edges
//! whose two faces disagree in orientation are features; with
//! [`RemeshParams::feature_angle`] set, so is every edge whose dihedral angle
//! (between the face normals) exceeds it. Vertices on exactly two feature edges
//! are *line* vertices unless the feature turns there by more than the feature
//! angle ([`DEFAULT_CORNER_ANGLE`] when unset); every other feature vertex is a
//! *corner* and never moves. Feature edges are split (the midpoint is a line
//! vertex) but never flipped; a line vertex is only collapsed along its feature
//! line onto the other end (so it stays where the features were), smoothed along
//! the line (towards the midpoint of its two feature neighbours) and projected
//! back onto the input's feature edges. Boundary vertices are thereby never
//! collapsed into the interior and stay on the input boundary.
//! Non-manifold edges are left alone entirely (never split, flipped or
//! collapsed; their vertices are corners), and a vertex whose faces form several
//! fans (a non-manifold vertex) is remeshed as one fixed copy per fan, merged
//! back into one vertex in the output.
//!
//! Data structure: a half-edge mesh in flat arrays (half-edge `3f + k` of face
//! `f` runs from its `k`-th corner to the next; opposites in one array), so no
//! local operation allocates. Smoothing and projection run in parallel with
//! rayon, each vertex computed from the previous positions into a new array, so
//! the output does not depend on the number of threads.

use std::collections::BinaryHeap;

use pymesh_core::Mesh;
use rayon::prelude::*;

use super::check;
use crate::spatial::AabbTree;
use crate::{AlgoError, invalid};

/// Largest number of output faces [`remesh`] accepts to build (estimated from the
/// input's area and edge lengths before it starts).
pub const MAX_FACES: u64 = 1 << 28;

/// Most iterations [`remesh`] accepts.
pub const MAX_ITERATIONS: usize = 10_000;

/// Turning angle (degrees) above which a vertex of a boundary (or other feature
/// line) is a corner, when [`RemeshParams::feature_angle`] is unset.
pub const DEFAULT_CORNER_ANGLE: f64 = 45.0;

/// Damping of the tangential smoothing step (1 = all the way to the centroid's
/// tangential projection).
const SMOOTHING: f64 = 1.0;

type P3 = [f64; 3];
const NONE: u32 = u32::MAX;
/// Half-edge flags.
const FEATURE: u8 = 1;
const LOCKED: u8 = 2;
/// Not split in the current split pass (cleared after it).
const STUCK: u8 = 4;
/// Vertex classes.
const FREE: u8 = 0;
const LINE: u8 = 1;
const FIXED: u8 = 2;

/// Parameters of [`remesh`].
#[derive(Debug, Clone, PartialEq)]
pub struct RemeshParams {
    /// Target edge length `L` (absolute, in the mesh's units). Positive, finite.
    pub target_edge_length: f64,
    /// Split/collapse/flip/smooth/project rounds (default 5).
    pub iterations: usize,
    /// Dihedral angle (degrees, in [0, 180]) above which an interior edge is a
    /// feature; `None` (default): only boundary and non-manifold edges are.
    pub feature_angle: Option<f64>,
    /// Project the vertices back onto the input surface after smoothing
    /// (default true).
    pub project: bool,
}

impl Default for RemeshParams {
    fn default() -> Self {
        RemeshParams {
            target_edge_length: 1.0,
            iterations: 5,
            feature_angle: None,
            project: true,
        }
    }
}

/// What [`remesh`] did.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct RemeshInfo {
    /// Edges split, over all iterations.
    pub num_split: usize,
    /// Edges collapsed.
    pub num_collapsed: usize,
    /// Edges flipped.
    pub num_flipped: usize,
    /// Iterations run.
    pub iterations: usize,
    /// Feature edges of the input (boundary, non-manifold, mis-oriented, sharp).
    pub num_feature_edges: usize,
    /// Input vertices kept fixed (corners, non-manifold).
    pub num_fixed_vertices: usize,
    /// Input faces with a repeated vertex index, dropped.
    pub num_degenerate_faces_removed: usize,
    /// Input vertices used by no face, dropped.
    pub num_isolated_vertices_removed: usize,
}

/// Isotropic remeshing of a triangle surface towards edge length
/// `params.target_edge_length` (see the module documentation for the
/// algorithm).
///
/// Returns the new mesh (same dimension as the input; a 2D mesh is remeshed in
/// its plane) and what was done. Orientation is kept; a closed manifold stays a
/// closed manifold of the same genus. Vertices used by no face and faces with a
/// repeated vertex index are dropped; attributes are not carried (the vertices
/// are new). With `project`, every output vertex lies on the input surface (up
/// to rounding), line vertices on the input's feature edges, corners at their
/// input positions.
///
/// # Errors
/// [`AlgoError::InvalidParameter`] for a target length that is not positive and
/// finite or so small that the output would exceed [`MAX_FACES`] faces, more
/// than [`MAX_ITERATIONS`] iterations, or a feature angle outside [0, 180];
/// [`AlgoError::InvalidMesh`] for an invalid mesh or quads.
pub fn remesh(mesh: &Mesh, params: &RemeshParams) -> Result<(Mesh, RemeshInfo), AlgoError> {
    let l = params.target_edge_length;
    if !(l.is_finite() && l > 0.0) {
        return Err(invalid(
            "target_edge_length",
            format!("must be positive and finite, got {l}"),
        ));
    }
    if params.iterations > MAX_ITERATIONS {
        return Err(invalid(
            "iterations",
            format!("must be at most {MAX_ITERATIONS}"),
        ));
    }
    if let Some(a) = params.feature_angle
        && !(a.is_finite() && (0.0..=180.0).contains(&a))
    {
        return Err(invalid(
            "feature_angle",
            format!("must be in [0, 180] degrees, got {a}"),
        ));
    }
    check(mesh)?;
    if mesh.vertex_per_face != 3 {
        return Err(AlgoError::InvalidMesh(
            "remesh needs triangles, the faces are quads (use quad_to_tri first)".into(),
        ));
    }
    let estimate = estimate_faces(mesh, l);
    if estimate.is_nan() || estimate > MAX_FACES as f64 {
        return Err(invalid(
            "target_edge_length",
            format!(
                "{l} is too small: the result would have about {estimate:.3e} faces, \
                 more than {MAX_FACES}"
            ),
        ));
    }
    let tree = AabbTree::new(&mesh.vertices, mesh.dim, &mesh.faces)?;
    let mut info = RemeshInfo::default();
    let mut r = Remesher::new(mesh, params, &mut info);
    let ftree = r.feature_tree()?;
    let (lo2, hi2) = ((0.8 * l) * (0.8 * l), (4.0 / 3.0 * l) * (4.0 / 3.0 * l));
    let cap = 2 * MAX_FACES as usize;
    for _ in 0..params.iterations {
        info.num_split += r.split_pass(hi2, cap);
        info.num_collapsed += r.collapse_pass(lo2, hi2);
        info.num_flipped += r.flip_pass();
        r.smooth(&tree, &ftree, params.project);
        r.compact();
        info.iterations += 1;
    }
    Ok((r.output(mesh.dim), info))
}

/// Faces of an equilateral triangulation of the input's area at edge length `l`,
/// plus the pieces its edges would be split into (long thin inputs).
fn estimate_faces(mesh: &Mesh, l: f64) -> f64 {
    let mut area = 0.0;
    let mut edges = 0.0;
    for f in mesh.face_iter() {
        let p = [
            mesh.point3(f[0] as usize),
            mesh.point3(f[1] as usize),
            mesh.point3(f[2] as usize),
        ];
        area += 0.5 * norm(cross(sub(p[1], p[0]), sub(p[2], p[0])));
        for k in 0..3 {
            edges += norm(sub(p[(k + 1) % 3], p[k]));
        }
    }
    let tri = 3f64.sqrt() / 4.0 * l * l;
    area / tri + 2.0 * edges / l + mesh.num_faces() as f64
}

fn sub(a: P3, b: P3) -> P3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn add(a: P3, b: P3) -> P3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

fn dot(a: P3, b: P3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: P3, b: P3) -> P3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn norm(a: P3) -> f64 {
    dot(a, a).sqrt()
}

#[inline]
fn next(h: u32) -> u32 {
    if h % 3 == 2 { h - 2 } else { h + 1 }
}

#[inline]
fn prev(h: u32) -> u32 {
    if h.is_multiple_of(3) { h + 2 } else { h - 1 }
}

/// The half-edge mesh being remeshed.
struct Remesher {
    pos: Vec<P3>,
    /// Per half-edge: its origin vertex (3 per face, the face's corners).
    fv: Vec<u32>,
    /// Per half-edge: the opposite half-edge, `NONE` on the boundary (and on
    /// locked edges).
    opp: Vec<u32>,
    /// Per half-edge: `FEATURE`, `LOCKED` (both halves carry the same flags).
    hflag: Vec<u8>,
    fdead: Vec<bool>,
    /// Per vertex: an outgoing half-edge, `NONE` for a removed vertex.
    vhe: Vec<u32>,
    class: Vec<u8>,
    bnd: Vec<bool>,
    /// Per vertex: input face (surface tree) and feature segment (feature tree)
    /// last projected onto, hints for the next query.
    shint: Vec<u32>,
    lhint: Vec<u32>,
    /// Per vertex: the vertex it is a copy of (non-manifold vertices), or `NONE`.
    merge: Vec<u32>,
    /// Feature segments of the input, as degenerate triangles `[a, b, b]`.
    segments: Vec<u32>,
    input_pos: Vec<f64>,
    stamp: Vec<u32>,
    epoch: u32,
    ring: Vec<u32>,
    val: Vec<u32>,
    heap: BinaryHeap<(u64, u32)>,
}

impl Remesher {
    fn new(mesh: &Mesh, params: &RemeshParams, info: &mut RemeshInfo) -> Self {
        let nv = mesh.num_vertices();
        let pos: Vec<P3> = (0..nv).map(|i| mesh.point3(i)).collect();
        let mut fv = Vec::with_capacity(mesh.faces.len());
        let mut src = Vec::with_capacity(mesh.num_faces());
        for (i, f) in mesh.face_iter().enumerate() {
            if f[0] == f[1] || f[1] == f[2] || f[0] == f[2] {
                info.num_degenerate_faces_removed += 1;
                continue;
            }
            fv.extend_from_slice(f);
            src.push(i as u32);
        }
        let nh = fv.len();
        let mut r = Remesher {
            input_pos: pos.iter().flatten().copied().collect(),
            pos,
            opp: vec![NONE; nh],
            hflag: vec![0; nh],
            fdead: vec![false; nh / 3],
            vhe: vec![NONE; nv],
            class: vec![FREE; nv],
            bnd: vec![false; nv],
            shint: vec![NONE; nv],
            lhint: vec![NONE; nv],
            merge: vec![NONE; nv],
            segments: Vec::new(),
            stamp: Vec::new(),
            epoch: 0,
            ring: Vec::new(),
            val: Vec::new(),
            heap: BinaryHeap::new(),
            fv,
        };
        // Outgoing half-edges per vertex (CSR).
        let mut start = vec![0u32; nv + 1];
        for &v in &r.fv {
            start[v as usize + 1] += 1;
        }
        for i in 0..nv {
            start[i + 1] += start[i];
        }
        let mut out = vec![0u32; nh];
        let mut fill = start.clone();
        for (h, &v) in r.fv.iter().enumerate() {
            out[fill[v as usize] as usize] = h as u32;
            fill[v as usize] += 1;
        }
        let outgoing = |v: u32| &out[start[v as usize] as usize..start[v as usize + 1] as usize];
        // Pair half-edges: a→b with the single b→a when a→b is single too.
        for h in 0..nh as u32 {
            let (a, b) = (r.fv[h as usize], r.fv[next(h) as usize]);
            let same = outgoing(a)
                .iter()
                .filter(|&&g| r.fv[next(g) as usize] == b)
                .count();
            let mut rev = outgoing(b).iter().filter(|&&g| r.fv[next(g) as usize] == a);
            let (r0, r1) = (rev.next().copied(), rev.next());
            match (same, r0, r1) {
                (1, Some(g), None) => r.opp[h as usize] = g,
                (1, None, _) => r.hflag[h as usize] = FEATURE,
                _ => r.hflag[h as usize] = FEATURE | LOCKED,
            }
        }
        // Sharp edges.
        if let Some(angle) = params.feature_angle {
            let cos = angle.to_radians().cos();
            for h in 0..nh as u32 {
                let o = r.opp[h as usize];
                if o == NONE || o < h {
                    continue;
                }
                let (n0, n1) = (r.face_normal(h / 3), r.face_normal(o / 3));
                let l = norm(n0) * norm(n1);
                if l > 0.0 && dot(n0, n1) < cos * l {
                    r.hflag[h as usize] |= FEATURE;
                    r.hflag[o as usize] |= FEATURE;
                }
            }
        }
        // Fans: one vertex per fan, copies of a non-manifold vertex fixed.
        let mut seen = vec![false; nh];
        for v in 0..nv as u32 {
            for &g in outgoing(v) {
                if seen[g as usize] {
                    continue;
                }
                let first = r.first_out_from(g);
                let w = if r.vhe[v as usize] == NONE {
                    v
                } else {
                    r.class[v as usize] = FIXED;
                    r.push_vertex(r.pos[v as usize], FIXED, true, NONE, NONE);
                    let w = r.pos.len() as u32 - 1;
                    r.merge[w as usize] = v;
                    w
                };
                r.vhe[w as usize] = first;
                let mut h = first;
                let mut steps = 0;
                loop {
                    seen[h as usize] = true;
                    r.fv[h as usize] = w;
                    let p = prev(h);
                    let o = r.opp[p as usize];
                    steps += 1;
                    if o == NONE || o == first || steps > nh {
                        break;
                    }
                    h = o;
                }
            }
        }
        for (v, &h) in r.vhe.iter().enumerate() {
            if h == NONE && r.merge[v] == NONE {
                info.num_isolated_vertices_removed += 1;
            }
        }
        let (segments, count) = r.classify(params.feature_angle.unwrap_or(DEFAULT_CORNER_ANGLE));
        r.segments = segments;
        info.num_feature_edges = count;
        info.num_fixed_vertices = r
            .class
            .iter()
            .zip(&r.vhe)
            .filter(|&(&c, &h)| c == FIXED && h != NONE)
            .count();
        for (f, &s) in src.iter().enumerate() {
            for k in 0..3 {
                r.shint[r.fv[3 * f + k] as usize] = s;
            }
        }
        r
    }

    /// Vertex classes and boundary flags from the feature flags; returns the
    /// feature segments (`[a, b, b]` triples) and their number.
    fn classify(&mut self, corner_angle: f64) -> (Vec<u32>, usize) {
        let cos = corner_angle.to_radians().cos();
        let mut segments = Vec::new();
        for h in 0..self.fv.len() as u32 {
            let o = self.opp[h as usize];
            if self.hflag[h as usize] & FEATURE != 0 && (o == NONE || h < o) {
                // Copies of non-manifold vertices stand for their input vertex.
                let input = |v: u32| match self.merge[v as usize] {
                    NONE => v,
                    m => m,
                };
                let (a, b) = (input(self.fv[h as usize]), input(self.to(h)));
                segments.extend_from_slice(&[a, b, b]);
            }
        }
        for v in 0..self.pos.len() as u32 {
            if self.vhe[v as usize] == NONE {
                continue;
            }
            let (mut count, mut locked) = (0, false);
            let mut nb = [NONE; 2];
            let mut note = |w: u32, flag: u8| {
                if flag & FEATURE != 0 {
                    if count < 2 {
                        nb[count] = w;
                    }
                    count += 1;
                }
                locked |= flag & LOCKED != 0;
            };
            let end = self.fan(v, |h| note(self.to(h), self.hflag[h as usize]));
            if end != NONE {
                note(self.fv[end as usize], self.hflag[end as usize]);
                self.bnd[v as usize] = true;
            }
            let class = if locked || self.class[v as usize] == FIXED {
                FIXED
            } else if count == 0 {
                FREE
            } else if count == 2 {
                let p = self.pos[v as usize];
                let (e0, e1) = (
                    sub(self.pos[nb[0] as usize], p),
                    sub(self.pos[nb[1] as usize], p),
                );
                let l = norm(e0) * norm(e1);
                // Straight: e0·e1 = −|e0||e1|; a turn by θ: e0·e1 = −cos θ·|e0||e1|.
                if l > 0.0 && dot(e0, e1) <= -cos * l {
                    LINE
                } else {
                    FIXED
                }
            } else {
                FIXED
            };
            self.class[v as usize] = class;
        }
        let n = segments.len() / 3;
        (segments, n)
    }

    /// The AABB tree over the input's feature segments.
    fn feature_tree(&self) -> Result<AabbTree, AlgoError> {
        AabbTree::new(&self.input_pos, 3, &self.segments)
    }

    fn push_vertex(&mut self, p: P3, class: u8, bnd: bool, shint: u32, lhint: u32) -> u32 {
        self.pos.push(p);
        self.vhe.push(NONE);
        self.class.push(class);
        self.bnd.push(bnd);
        self.shint.push(shint);
        self.lhint.push(lhint);
        self.merge.push(NONE);
        self.pos.len() as u32 - 1
    }

    fn push_face(&mut self) -> u32 {
        let f = self.fdead.len() as u32;
        self.fv.extend_from_slice(&[0; 3]);
        self.opp.extend_from_slice(&[NONE; 3]);
        self.hflag.extend_from_slice(&[0; 3]);
        self.fdead.push(false);
        f
    }

    #[inline]
    fn to(&self, h: u32) -> u32 {
        self.fv[next(h) as usize]
    }

    #[inline]
    fn p(&self, v: u32) -> P3 {
        self.pos[v as usize]
    }

    fn len2(&self, h: u32) -> f64 {
        let d = sub(self.p(self.to(h)), self.p(self.fv[h as usize]));
        dot(d, d)
    }

    fn face_normal(&self, f: u32) -> P3 {
        let i = 3 * f as usize;
        let (a, b, c) = (
            self.p(self.fv[i]),
            self.p(self.fv[i + 1]),
            self.p(self.fv[i + 2]),
        );
        cross(sub(b, a), sub(c, a))
    }

    /// Pairs `x` with `y` (either may be `NONE`, making the other a boundary
    /// half-edge).
    fn join(&mut self, x: u32, y: u32) {
        if x != NONE {
            self.opp[x as usize] = y;
        }
        if y != NONE {
            self.opp[y as usize] = x;
        }
    }

    /// The first outgoing half-edge of the fan through outgoing half-edge `g`:
    /// the boundary one when the fan is open, `g` when it is closed.
    fn first_out_from(&self, g: u32) -> u32 {
        let mut h = g;
        for _ in 0..self.fv.len() {
            let o = self.opp[h as usize];
            if o == NONE {
                return h;
            }
            let n = next(o);
            if n == g {
                return g;
            }
            h = n;
        }
        g
    }

    /// Calls `f` on each outgoing half-edge of `v` in fan order; returns the
    /// incoming boundary half-edge that closes an open fan (its origin is the
    /// last neighbour), `NONE` for a closed fan.
    #[inline]
    fn fan(&self, v: u32, mut f: impl FnMut(u32)) -> u32 {
        let first = self.first_out_from(self.vhe[v as usize]);
        let mut h = first;
        for _ in 0..self.fv.len() {
            f(h);
            let p = prev(h);
            let o = self.opp[p as usize];
            if o == NONE {
                return p;
            }
            if o == first {
                return NONE;
            }
            h = o;
        }
        NONE
    }

    /// Calls `f` on each neighbour of `v`; returns the valence.
    fn neighbours(&self, v: u32, mut f: impl FnMut(u32)) -> u32 {
        let mut n = 0;
        let end = self.fan(v, |h| {
            n += 1;
            f(self.to(h));
        });
        if end != NONE {
            n += 1;
            f(self.fv[end as usize]);
        }
        n
    }

    fn valence(&self, v: u32) -> u32 {
        self.neighbours(v, |_| {})
    }

    // ------------------------------------------------------------------ split

    /// Splits the long edges, globally longest first (a max-heap of squared
    /// lengths, stale entries skipped): the split edge is then the longest of both
    /// its faces, which is Rivara's longest-edge bisection and keeps the new
    /// triangles' angles bounded away from 0; splitting in any order instead can
    /// zoom into slivers whose ever new medians stay long.
    fn split_pass(&mut self, hi2: f64, cap: usize) -> usize {
        let mut heap = std::mem::take(&mut self.heap);
        heap.clear();
        for h in 0..self.fv.len() as u32 {
            let o = self.opp[h as usize];
            if !self.fdead[(h / 3) as usize] && (o == NONE || h < o) {
                self.push_long(&mut heap, h, hi2);
            }
        }
        let mut n = 0;
        while let Some((key, h)) = heap.pop() {
            if self.fdead.len() >= cap {
                break;
            }
            if self.fdead[(h / 3) as usize] || self.len2(h).to_bits() != key {
                continue; // stale: the edge was split or its face rebuilt
            }
            let o = self.opp[h as usize];
            if !self.longest_in_faces(h, key) || !self.split(h) {
                // A longer edge that is not split (locked, or stuck itself) next to
                // it: splitting this one would zoom into a sliver forever.
                self.hflag[h as usize] |= STUCK;
                if o != NONE {
                    self.hflag[o as usize] |= STUCK;
                }
                continue;
            }
            n += 1;
            let last = self.fdead.len() as u32;
            let faces = [h / 3, last - 1, o / 3, last - 2];
            let k = if o == NONE { 2 } else { 4 };
            for &f in &faces[..k] {
                for g in 3 * f..3 * f + 3 {
                    self.push_long(&mut heap, g, hi2);
                }
            }
        }
        self.heap = heap;
        for f in &mut self.hflag {
            *f &= !STUCK;
        }
        n
    }

    /// Whether no other edge of the faces of `h` is longer than `h` (squared
    /// length bits `key`).
    fn longest_in_faces(&self, h: u32, key: u64) -> bool {
        let shorter = |g: u32| self.len2(g).to_bits() <= key;
        let o = self.opp[h as usize];
        shorter(next(h))
            && shorter(prev(h))
            && (o == NONE || (shorter(next(o)) && shorter(prev(o))))
    }

    fn push_long(&self, heap: &mut BinaryHeap<(u64, u32)>, h: u32, hi2: f64) {
        let l = self.len2(h);
        if l > hi2 && self.hflag[h as usize] & (LOCKED | STUCK) == 0 {
            heap.push((l.to_bits(), h));
        }
    }

    /// Splits the edge of `h` at its midpoint.
    fn split(&mut self, h: u32) -> bool {
        let (n0, p0) = (next(h), prev(h));
        let (a, b, c) = (
            self.fv[h as usize],
            self.fv[n0 as usize],
            self.fv[p0 as usize],
        );
        let o = self.opp[h as usize];
        if o != NONE && self.fv[prev(o) as usize] == c {
            return false; // two faces on the same three vertices
        }
        let (on0, op0) = (self.opp[n0 as usize], self.opp[p0 as usize]);
        let (fh, fn0, fp0) = (
            self.hflag[h as usize],
            self.hflag[n0 as usize],
            self.hflag[p0 as usize],
        );
        let (pa, pb) = (self.p(a), self.p(b));
        let mid = [
            0.5 * (pa[0] + pb[0]),
            0.5 * (pa[1] + pb[1]),
            0.5 * (pa[2] + pb[2]),
        ];
        let feature = fh & FEATURE != 0;
        let (class, lhint) = if feature {
            let lh = if self.lhint[a as usize] != NONE {
                self.lhint[a as usize]
            } else {
                self.lhint[b as usize]
            };
            (LINE, lh)
        } else {
            (FREE, NONE)
        };
        let m = self.push_vertex(mid, class, o == NONE, self.shint[a as usize], lhint);
        let f0 = h / 3;
        let f2 = self.push_face();
        let (e0, e2) = (3 * f0, 3 * f2);
        self.fv[e0 as usize..e0 as usize + 3].copy_from_slice(&[a, m, c]);
        self.fv[e2 as usize..e2 as usize + 3].copy_from_slice(&[m, b, c]);
        self.join(e0 + 1, e2 + 2);
        self.join(e0 + 2, op0);
        self.join(e2 + 1, on0);
        self.hflag[e0 as usize] = fh;
        self.hflag[e0 as usize + 1] = 0;
        self.hflag[e0 as usize + 2] = fp0;
        self.hflag[e2 as usize] = fh;
        self.hflag[e2 as usize + 1] = fn0;
        self.hflag[e2 as usize + 2] = 0;
        if o != NONE {
            let (n1, p1) = (next(o), prev(o));
            let d = self.fv[p1 as usize];
            let (on1, op1) = (self.opp[n1 as usize], self.opp[p1 as usize]);
            let (fo, fn1, fp1) = (
                self.hflag[o as usize],
                self.hflag[n1 as usize],
                self.hflag[p1 as usize],
            );
            let f1 = o / 3;
            let f3 = self.push_face();
            let (e1, e3) = (3 * f1, 3 * f3);
            self.fv[e1 as usize..e1 as usize + 3].copy_from_slice(&[b, m, d]);
            self.fv[e3 as usize..e3 as usize + 3].copy_from_slice(&[m, a, d]);
            self.join(e1, e2);
            self.join(e1 + 1, e3 + 2);
            self.join(e1 + 2, op1);
            self.join(e3, e0);
            self.join(e3 + 1, on1);
            self.hflag[e1 as usize] = fo;
            self.hflag[e1 as usize + 1] = 0;
            self.hflag[e1 as usize + 2] = fp1;
            self.hflag[e3 as usize] = fo;
            self.hflag[e3 as usize + 1] = fn1;
            self.hflag[e3 as usize + 2] = 0;
            self.vhe[d as usize] = e1 + 2;
        } else {
            self.opp[e0 as usize] = NONE;
            self.opp[e2 as usize] = NONE;
        }
        self.vhe[a as usize] = e0;
        self.vhe[b as usize] = e2 + 1;
        self.vhe[c as usize] = e0 + 2;
        self.vhe[m as usize] = e2;
        true
    }

    // --------------------------------------------------------------- collapse

    fn collapse_pass(&mut self, lo2: f64, hi2: f64) -> usize {
        if self.stamp.len() < self.pos.len() {
            self.stamp.resize(self.pos.len(), 0);
        }
        let mut n = 0;
        for h in 0..self.fv.len() as u32 {
            if self.fdead[(h / 3) as usize] {
                continue;
            }
            let o = self.opp[h as usize];
            if o != NONE && o < h {
                continue;
            }
            if self.len2(h) < lo2 && (self.collapse(h, true, hi2) || self.collapse(h, false, hi2)) {
                n += 1;
            }
        }
        n
    }

    fn next_epoch(&mut self) -> u32 {
        self.epoch = self.epoch.wrapping_add(1);
        if self.epoch == 0 {
            self.stamp.fill(0);
            self.epoch = 1;
        }
        self.epoch
    }

    /// Collapses the edge of `h`, removing its origin (`remove_from`) or its
    /// target into the other end, which keeps its position. False when refused.
    fn collapse(&mut self, h: u32, remove_from: bool, hi2: f64) -> bool {
        let (n0, p0) = (next(h), prev(h));
        let (a, b, c) = (
            self.fv[h as usize],
            self.fv[n0 as usize],
            self.fv[p0 as usize],
        );
        let (r, k) = if remove_from { (a, b) } else { (b, a) };
        let (cr, fh) = (self.class[r as usize], self.hflag[h as usize]);
        if cr == FIXED || fh & LOCKED != 0 || (cr == LINE && fh & FEATURE == 0) {
            return false;
        }
        // The side r–c (and r–d) disappears: it must not be a feature.
        let rc = if remove_from { p0 } else { n0 };
        if (self.hflag[n0 as usize] | self.hflag[p0 as usize]) & LOCKED != 0
            || self.hflag[rc as usize] & FEATURE != 0
        {
            return false;
        }
        let (on0, op0) = (self.opp[n0 as usize], self.opp[p0 as usize]);
        if on0 == NONE && op0 == NONE {
            return false;
        }
        let o = self.opp[h as usize];
        let (mut d, mut n1, mut p1, mut on1, mut op1) = (NONE, NONE, NONE, NONE, NONE);
        if o != NONE {
            (n1, p1) = (next(o), prev(o));
            d = self.fv[p1 as usize];
            let rd = if remove_from { n1 } else { p1 };
            if d == c
                || (self.hflag[n1 as usize] | self.hflag[p1 as usize]) & LOCKED != 0
                || self.hflag[rd as usize] & FEATURE != 0
            {
                return false;
            }
            (on1, op1) = (self.opp[n1 as usize], self.opp[p1 as usize]);
            if on1 == NONE && op1 == NONE {
                return false;
            }
        }
        let min_val = |v: u32, s: &Self| if s.bnd[v as usize] { 3 } else { 4 };
        if self.valence(c) < min_val(c, self) || (d != NONE && self.valence(d) < min_val(d, self)) {
            return false;
        }
        // The merged vertex: at the midpoint when both ends are free, else where
        // the feature end is.
        let pk = if cr == FREE && self.class[k as usize] == FREE {
            let (pa, pb) = (self.p(r), self.p(k));
            [
                0.5 * (pa[0] + pb[0]),
                0.5 * (pa[1] + pb[1]),
                0.5 * (pa[2] + pb[2]),
            ]
        } else {
            self.p(k)
        };
        // Link condition, and the lengths around the new position.
        let epoch = self.next_epoch();
        let mut ring = std::mem::take(&mut self.ring);
        ring.clear();
        let mut too_long = false;
        let mut stamp = std::mem::take(&mut self.stamp);
        let mut val_r = 0;
        {
            let mut mark = |x: u32| {
                stamp[x as usize] = epoch;
                if x != k {
                    let e = sub(self.p(x), pk);
                    too_long |= dot(e, e) >= hi2;
                }
            };
            let end = self.fan(r, |g| {
                ring.push(g);
                val_r += 1;
                mark(self.to(g));
            });
            if end != NONE {
                val_r += 1;
                mark(self.fv[end as usize]);
            }
        }
        let split = ring.len();
        let mut common = 0;
        let mut val_k = 0;
        let mut note = |x: u32| {
            val_k += 1;
            if stamp[x as usize] == epoch {
                common += 1;
            } else if x != r {
                let e = sub(self.p(x), pk);
                too_long |= dot(e, e) >= hi2;
            }
        };
        let end = self.fan(k, |g| {
            ring.push(g);
            note(self.to(g));
        });
        if end != NONE {
            note(self.fv[end as usize]);
        }
        self.stamp = stamp;
        let faces = if o != NONE { 2 } else { 1 };
        let merged = val_r as i64 + val_k as i64 - 2 * faces as i64 - i64::from(o == NONE);
        let f1 = if o != NONE { o / 3 } else { NONE };
        let ok = !too_long
            && common == faces
            && merged >= if self.bnd[k as usize] { 2 } else { 3 }
            && self.faces_survive(&ring[..split], r, pk, h / 3, f1)
            && self.faces_survive(&ring[split..], k, pk, h / 3, f1);
        ring.truncate(split);
        if !ok {
            self.ring = ring;
            return false;
        }
        self.pos[k as usize] = pk;
        // Merge the sides r–c with k–c and r–d with k–d.
        let fl0 = self.hflag[n0 as usize] | self.hflag[p0 as usize];
        self.join(op0, on0);
        for x in [op0, on0] {
            if x != NONE {
                self.hflag[x as usize] = fl0;
            }
        }
        if o != NONE {
            let fl1 = self.hflag[n1 as usize] | self.hflag[p1 as usize];
            self.join(on1, op1);
            for x in [on1, op1] {
                if x != NONE {
                    self.hflag[x as usize] = fl1;
                }
            }
            self.fdead[(o / 3) as usize] = true;
            self.vhe[d as usize] = if on1 != NONE { on1 } else { next(op1) };
        }
        for &g in &ring {
            self.fv[g as usize] = k;
        }
        self.ring = ring;
        self.fdead[(h / 3) as usize] = true;
        self.vhe[r as usize] = NONE;
        self.vhe[c as usize] = if on0 != NONE { on0 } else { next(op0) };
        self.vhe[k as usize] = [op0, op1]
            .into_iter()
            .chain([on0, on1].into_iter().filter(|&x| x != NONE).map(next))
            .find(|&x| x != NONE)
            .unwrap_or(NONE);
        true
    }

    /// Whether every face around `r` but `f0`, `f1` stays non-degenerate and keeps
    /// its normal within 90° when `r` moves to `p`.
    fn faces_survive(&self, ring: &[u32], r: u32, p: P3, f0: u32, f1: u32) -> bool {
        let pr = self.p(r);
        ring.iter().all(|&g| {
            let f = g / 3;
            if f == f0 || f == f1 {
                return true;
            }
            let (x, y) = (self.p(self.to(g)), self.p(self.fv[prev(g) as usize]));
            let old = cross(sub(x, pr), sub(y, pr));
            let new = cross(sub(x, p), sub(y, p));
            dot(new, new) > 0.0 && dot(old, new) > 0.0
        })
    }

    // ------------------------------------------------------------------- flip

    fn flip_pass(&mut self) -> usize {
        let nv = self.pos.len();
        let mut val = std::mem::take(&mut self.val);
        val.clear();
        val.resize(nv, 0);
        for h in 0..self.fv.len() as u32 {
            if self.fdead[(h / 3) as usize] {
                continue;
            }
            val[self.fv[h as usize] as usize] += 1;
            if self.opp[h as usize] == NONE {
                val[self.to(h) as usize] += 1;
            }
        }
        let mut n = 0;
        for h in 0..self.fv.len() as u32 {
            if self.fdead[(h / 3) as usize] || self.hflag[h as usize] != 0 {
                continue;
            }
            let o = self.opp[h as usize];
            if o == NONE || o < h {
                continue;
            }
            let (a, b) = (self.fv[h as usize], self.to(h));
            let (c, d) = (self.fv[prev(h) as usize], self.fv[prev(o) as usize]);
            if c == d {
                continue;
            }
            let target = |v: u32| if self.bnd[v as usize] { 4i64 } else { 6 };
            let dev = |v: u32, delta: i64| (val[v as usize] as i64 + delta - target(v)).abs();
            let before = dev(a, 0) + dev(b, 0) + dev(c, 0) + dev(d, 0);
            let after = dev(a, -1) + dev(b, -1) + dev(c, 1) + dev(d, 1);
            let min = |v: u32| if self.bnd[v as usize] { 3 } else { 4 };
            if after >= before || val[a as usize] < min(a) || val[b as usize] < min(b) {
                continue;
            }
            let (pa, pb, pc, pd) = (self.p(a), self.p(b), self.p(c), self.p(d));
            let sum = add(
                cross(sub(pb, pa), sub(pc, pa)),
                cross(sub(pa, pb), sub(pd, pb)),
            );
            let n2 = cross(sub(pd, pc), sub(pb, pc));
            let n3 = cross(sub(pc, pd), sub(pa, pd));
            if !(dot(n2, sum) > 0.0 && dot(n3, sum) > 0.0 && dot(n2, n3) > 0.0) {
                continue;
            }
            let mut exists = false;
            self.neighbours(c, |x| exists |= x == d);
            if exists {
                continue;
            }
            self.flip(h);
            val[a as usize] -= 1;
            val[b as usize] -= 1;
            val[c as usize] += 1;
            val[d as usize] += 1;
            n += 1;
        }
        self.val = val;
        n
    }

    /// Flips the interior edge of `h`: faces (a, b, c), (b, a, d) become
    /// (c, d, b), (d, c, a).
    fn flip(&mut self, h: u32) {
        let o = self.opp[h as usize];
        let (n0, p0, n1, p1) = (next(h), prev(h), next(o), prev(o));
        let (a, b, c, d) = (
            self.fv[h as usize],
            self.fv[n0 as usize],
            self.fv[p0 as usize],
            self.fv[p1 as usize],
        );
        let outer = [n0, p0, n1, p1].map(|x| (self.opp[x as usize], self.hflag[x as usize]));
        let (e0, e1) = (3 * (h / 3), 3 * (o / 3));
        self.fv[e0 as usize..e0 as usize + 3].copy_from_slice(&[c, d, b]);
        self.fv[e1 as usize..e1 as usize + 3].copy_from_slice(&[d, c, a]);
        self.join(e0, e1);
        self.hflag[e0 as usize] = 0;
        self.hflag[e1 as usize] = 0;
        // (new half-edge, old half-edge it replaces)
        for (x, (y, fl)) in [
            (e0 + 2, outer[0]),
            (e1 + 1, outer[1]),
            (e1 + 2, outer[2]),
            (e0 + 1, outer[3]),
        ] {
            self.join(x, y);
            self.hflag[x as usize] = fl;
        }
        self.vhe[c as usize] = e0;
        self.vhe[d as usize] = e1;
        self.vhe[b as usize] = e0 + 2;
        self.vhe[a as usize] = e1 + 2;
    }

    // ----------------------------------------------------------------- smooth

    /// Tangential smoothing then projection, every vertex from the old positions.
    /// Each vertex's move depends only on the old positions, so the vertices go in
    /// Morton order: consecutive projections then walk the same tree nodes, which
    /// stay in cache (in index order, the vertices that splits appended are far from
    /// their index neighbours). The result is the same in any order.
    fn smooth(&mut self, tree: &AabbTree, ftree: &AabbTree, project: bool) {
        let order = crate::spatial::bvh::morton_order(&self.pos);
        let moved: Vec<(P3, u32, u32)> = order
            .par_iter()
            .map(|&v| self.smoothed(v, tree, ftree, project))
            .collect();
        for (&v, (p, s, l)) in order.iter().zip(moved) {
            let v = v as usize;
            self.pos[v] = p;
            self.shint[v] = s;
            self.lhint[v] = l;
        }
    }

    fn smoothed(&self, v: u32, tree: &AabbTree, ftree: &AabbTree, project: bool) -> (P3, u32, u32) {
        let i = v as usize;
        let keep = (self.pos[i], self.shint[i], self.lhint[i]);
        if self.vhe[i] == NONE || self.class[i] == FIXED {
            return keep;
        }
        let p = self.pos[i];
        if self.class[i] == LINE {
            let mut nb = [NONE; 2];
            let mut count = 0;
            let mut note = |w: u32, fl: u8| {
                if fl & FEATURE != 0 {
                    if count < 2 {
                        nb[count] = w;
                    }
                    count += 1;
                }
            };
            let end = self.fan(v, |h| note(self.to(h), self.hflag[h as usize]));
            if end != NONE {
                note(self.fv[end as usize], self.hflag[end as usize]);
            }
            if count != 2 {
                return keep;
            }
            let (q0, q1) = (self.p(nb[0]), self.p(nb[1]));
            let q = std::array::from_fn(|k| p[k] + SMOOTHING * (0.5 * (q0[k] + q1[k]) - p[k]));
            if !project {
                return (q, keep.1, keep.2);
            }
            return match ftree.closest_point_with_hint(q, self.lhint[i]) {
                Some(c) => (c.point, keep.1, c.face),
                None => keep,
            };
        }
        let mut sum = [0.0; 3];
        let mut normal = [0.0; 3];
        let mut count = 0.0;
        let end = self.fan(v, |h| {
            let x = self.p(self.to(h));
            let y = self.p(self.fv[prev(h) as usize]);
            sum = add(sum, x);
            count += 1.0;
            normal = add(normal, cross(sub(x, p), sub(y, p)));
        });
        if end != NONE {
            sum = add(sum, self.p(self.fv[end as usize]));
            count += 1.0;
        }
        let l = norm(normal);
        if l.is_nan() || l <= 0.0 || count == 0.0 {
            return keep;
        }
        let nrm = normal.map(|x| x / l);
        let d = sub(sum.map(|x| x / count), p);
        let t = dot(d, nrm);
        let q = std::array::from_fn(|k| p[k] + SMOOTHING * (d[k] - t * nrm[k]));
        if !project {
            return (q, keep.1, keep.2);
        }
        match tree.closest_point_with_hint(q, self.shint[i]) {
            Some(c) => (c.point, c.face, keep.2),
            None => keep,
        }
    }

    // ---------------------------------------------------------------- compact

    /// Drops removed faces and vertices, renumbering in order.
    fn compact(&mut self) {
        let nv = self.pos.len();
        let mut vmap = vec![NONE; nv];
        let mut k = 0u32;
        for (m, &h) in vmap.iter_mut().zip(&self.vhe) {
            if h != NONE {
                *m = k;
                k += 1;
            }
        }
        let nf = self.fdead.len();
        let mut fmap = vec![NONE; nf];
        let mut j = 0u32;
        for (m, &dead) in fmap.iter_mut().zip(&self.fdead) {
            if !dead {
                *m = j;
                j += 1;
            }
        }
        let hmap = |h: u32| {
            if h == NONE {
                NONE
            } else {
                3 * fmap[(h / 3) as usize] + h % 3
            }
        };
        let mut fv = Vec::with_capacity(3 * j as usize);
        let mut opp = Vec::with_capacity(3 * j as usize);
        let mut hflag = Vec::with_capacity(3 * j as usize);
        for f in 0..nf {
            if self.fdead[f] {
                continue;
            }
            for h in 3 * f..3 * f + 3 {
                fv.push(vmap[self.fv[h] as usize]);
                opp.push(hmap(self.opp[h]));
                hflag.push(self.hflag[h]);
            }
        }
        let keep = |v: usize| self.vhe[v] != NONE;
        macro_rules! squeeze {
            ($a:expr) => {
                (0..nv).filter(|&v| keep(v)).map(|v| $a[v]).collect()
            };
        }
        let vhe: Vec<u32> = (0..nv)
            .filter(|&v| keep(v))
            .map(|v| hmap(self.vhe[v]))
            .collect();
        let merge: Vec<u32> = (0..nv)
            .filter(|&v| keep(v))
            .map(|v| {
                let m = self.merge[v];
                if m == NONE { NONE } else { vmap[m as usize] }
            })
            .collect();
        self.pos = squeeze!(self.pos);
        self.class = squeeze!(self.class);
        self.bnd = squeeze!(self.bnd);
        self.shint = squeeze!(self.shint);
        self.lhint = squeeze!(self.lhint);
        self.vhe = vhe;
        self.merge = merge;
        self.fv = fv;
        self.opp = opp;
        self.hflag = hflag;
        self.fdead = vec![false; j as usize];
    }

    /// The mesh, copies of non-manifold vertices merged back.
    fn output(mut self, dim: usize) -> Mesh {
        self.compact();
        let nv = self.pos.len();
        let mut id = vec![NONE; nv];
        let mut vertices = Vec::with_capacity(nv * dim);
        let mut k = 0;
        for ((i, &m), p) in id.iter_mut().zip(&self.merge).zip(&self.pos) {
            if m == NONE {
                *i = k;
                k += 1;
                vertices.extend_from_slice(&p[..dim]);
            }
        }
        for v in 0..nv {
            let m = self.merge[v];
            if m != NONE {
                id[v] = id[m as usize];
            }
        }
        let faces = self.fv.iter().map(|&v| id[v as usize]).collect();
        Mesh {
            dim,
            vertices,
            faces,
            vertex_per_face: 3,
            ..Mesh::empty(dim)
        }
    }
}
