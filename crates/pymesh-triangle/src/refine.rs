//! Delaunay refinement for quality and size (Ruppert 1995, "A Delaunay refinement
//! algorithm for quality 2-dimensional mesh generation"; Shewchuk 1997/2002, "Delaunay
//! refinement algorithms for triangular mesh generation").
//!
//! Encroached subsegments (a vertex strictly inside their diametral circle) are split
//! first; then each bad triangle (an angle below the bound, or an area above its
//! region's bound) gets its circumcentre, unless that point would encroach a
//! subsegment, which is split instead. Termination at small input angles:
//! - subsegments with one end at an input vertex where segments meet at under 90° are
//!   split on concentric shells (powers of two from that vertex: Ruppert's modified
//!   splitting), so splits at the apex never encroach one another;
//! - a skinny triangle whose shortest edge joins two segments meeting at an input
//!   angle under 60° is left as it is (Miller, Pav & Walkington 2003, "When and why
//!   Ruppert's algorithm works"), and counted;
//! - a circumcentre encroaching a subsegment of such a cluster does not split it when
//!   the new vertex would sit closer to its neighbours than the triangle's shortest
//!   edge (Shewchuk 2002's "Terminator"); the triangle is left and counted;
//! - a Steiner point budget is the last guard (`steiner_cap_reached`).
//!
//! The bound holds for any minimum angle ≤ 20.7° away from input angles under 60°.

use std::collections::{HashMap, HashSet, VecDeque};

use crate::cdt::{SegMap, key, split_edge_at};
use crate::pred::{P2, circumcenter, dist2, orient};
use crate::tri::{GHOST, Loc, NEXT, NONE, OUTSIDE, PREV, Tri};

/// Vertex kinds in [`Refiner::vseg`].
pub const V_INPUT: u32 = u32::MAX;
pub const V_FREE: u32 = u32::MAX - 1;

/// Refinement parameters.
#[derive(Debug, Clone)]
pub struct RefineParams {
    /// Minimum angle in degrees (0: no angle refinement).
    pub min_angle: f64,
    /// Area bound per label (index = label); `INFINITY` for none.
    pub max_area: Vec<f64>,
    pub max_steiner: usize,
    /// Whether segments on the domain's boundary may be split.
    pub split_boundary: bool,
    /// Whether interior segments may be split.
    pub split_interior: bool,
    /// A position-dependent area bound, evaluated at each triangle's centroid.
    pub sizing: Option<std::sync::Arc<crate::sizing::BoundarySizing>>,
}

/// What refinement did.
#[derive(Debug, Default, Clone, PartialEq)]
pub struct RefineInfo {
    pub num_steiner_points: usize,
    pub num_segment_splits: usize,
    /// Skinny triangles left at small input angles (not counted as failures).
    pub num_small_angle_skips: usize,
    /// Bad triangles that could not be improved (a segment may not be split, ...).
    pub num_unrefinable: usize,
    pub steiner_cap_reached: bool,
}

/// The small-angle structure of the input.
#[derive(Debug, Default, Clone)]
pub struct Angles {
    /// Input vertices where two segments meet at under 90°: shells.
    pub shell: HashSet<u32>,
    /// Pairs of segments (min, max) meeting at under 60°, with their apex vertex.
    pub acute: HashMap<(u32, u32), Vec<u32>>,
    /// Segments in some pair of `acute`.
    pub cluster: HashSet<u32>,
    /// Segments incident to each input vertex.
    pub incident: HashMap<u32, Vec<u32>>,
}

/// The refinement state.
pub struct Refiner<'a> {
    pub tri: &'a mut Tri,
    pub segs: &'a mut SegMap,
    /// Per vertex: its segment (Steiner point on it), [`V_INPUT`] or [`V_FREE`].
    pub vseg: &'a mut Vec<u32>,
    pub angles: &'a Angles,
    pub params: &'a RefineParams,
    sin2: f64,
    segq: VecDeque<(u32, u32, bool)>,
    badq: VecDeque<(u32, [u32; 3])>,
    unsplittable: HashSet<u64>,
    pub info: RefineInfo,
}

enum Walk {
    Found(Loc),
    Blocked(u32, usize),
    Lost,
}

impl<'a> Refiner<'a> {
    pub fn new(
        tri: &'a mut Tri,
        segs: &'a mut SegMap,
        vseg: &'a mut Vec<u32>,
        angles: &'a Angles,
        params: &'a RefineParams,
    ) -> Self {
        let s = params.min_angle.to_radians().sin();
        Refiner {
            tri,
            segs,
            vseg,
            angles,
            params,
            sin2: s * s,
            segq: VecDeque::new(),
            badq: VecDeque::new(),
            unsplittable: HashSet::new(),
            info: RefineInfo::default(),
        }
    }

    #[inline]
    fn in_domain(&self, t: u32) -> bool {
        self.tri.label[t as usize] != OUTSIDE
    }

    /// Whether side `i` of `t` (constrained) has a domain-side apex in its diametral circle.
    fn encroached(&self, t: u32, i: usize) -> bool {
        let (u, w) = self.tri.edge(t, i);
        if u == GHOST || w == GHOST {
            return false;
        }
        let (pu, pw) = (self.tri.p(u), self.tri.p(w));
        let nb = self.tri.n[t as usize][i];
        let apex = |s: u32| {
            let v = self.tri.v[s as usize];
            v.into_iter().find(|&x| x != u && x != w).unwrap_or(GHOST)
        };
        [t, nb].into_iter().any(|s| {
            if !self.in_domain(s) || self.tri.is_ghost(s) {
                return false;
            }
            let a = apex(s);
            a < GHOST && encroaches(pu, pw, self.tri.p(a))
        })
    }

    /// Whether the constrained side `i` of `t` may be split.
    fn splittable(&self, t: u32, i: usize) -> bool {
        let (u, w) = self.tri.edge(t, i);
        if u == GHOST || w == GHOST || self.unsplittable.contains(&key(u, w)) {
            return false;
        }
        let nb = self.tri.n[t as usize][i];
        let boundary = !self.in_domain(t) || !self.in_domain(nb);
        if boundary {
            self.params.split_boundary
        } else {
            self.params.split_interior
        }
    }

    /// (area bad, angle bad, shortest edge²) of a domain triangle.
    fn badness(&self, t: u32) -> (bool, bool, f64) {
        let [a, b, c] = self.tri.v[t as usize];
        let (pa, pb, pc) = (self.tri.p(a), self.tri.p(b), self.tri.p(c));
        let l = [dist2(pb, pc), dist2(pc, pa), dist2(pa, pb)];
        let area2 = (pb[0] - pa[0]) * (pc[1] - pa[1]) - (pb[1] - pa[1]) * (pc[0] - pa[0]);
        let area = 0.5 * area2.abs();
        let mut bound = self
            .params
            .max_area
            .get(self.tri.label[t as usize] as usize)
            .copied()
            .unwrap_or(f64::INFINITY);
        if let Some(s) = &self.params.sizing {
            bound = bound.min(s.triangle_bound(pa, pb, pc));
        }
        let m = (0..3).min_by(|&x, &y| l[x].total_cmp(&l[y])).unwrap_or(0);
        let angle_bad = self.sin2 > 0.0 && area2 * area2 < self.sin2 * l[NEXT[m]] * l[PREV[m]];
        (area > bound, angle_bad, l[m])
    }

    fn push_if_bad(&mut self, t: u32) {
        if self.tri.is_ghost(t) || !self.in_domain(t) {
            return;
        }
        let (area_bad, angle_bad, _) = self.badness(t);
        if area_bad || angle_bad {
            self.badq.push_back((t, self.tri.v[t as usize]));
        }
    }

    /// The triangle and side holding edge `(u, w)`, by rotation about `u`.
    fn find_edge(&self, u: u32, w: u32) -> Option<(u32, usize)> {
        let t0 = self.tri.vtri[u as usize];
        if t0 == NONE {
            return None;
        }
        let mut t = t0;
        for _ in 0..100_000 {
            let v = self.tri.v[t as usize];
            let i = (0..3).find(|&k| v[k] == u)?;
            if v[NEXT[i]] == w {
                return Some((t, PREV[i]));
            }
            if v[PREV[i]] == w {
                return Some((t, NEXT[i]));
            }
            t = self.tri.n[t as usize][NEXT[i]];
            if t == t0 {
                return None;
            }
        }
        None
    }

    /// The segments vertex `v` lies on.
    fn segs_of(&self, v: u32) -> &[u32] {
        match self.vseg[v as usize] {
            V_FREE => &[],
            V_INPUT => self.angles.incident.get(&v).map_or(&[], |s| s.as_slice()),
            _ => std::slice::from_ref(&self.vseg[v as usize]),
        }
    }

    /// Whether the shortest edge of `t` joins two segments meeting at an input angle
    /// under 60° (at an apex that is neither end).
    fn at_small_angle(&self, t: u32) -> bool {
        let v = self.tri.v[t as usize];
        let p = |k: usize| self.tri.p(v[k]);
        let l = [dist2(p(1), p(2)), dist2(p(2), p(0)), dist2(p(0), p(1))];
        let m = (0..3).min_by(|&x, &y| l[x].total_cmp(&l[y])).unwrap_or(0);
        let (u, w) = (v[NEXT[m]], v[PREV[m]]);
        for &su in self.segs_of(u) {
            for &sw in self.segs_of(w) {
                if su == sw {
                    continue;
                }
                let k = (su.min(sw), su.max(sw));
                if let Some(apexes) = self.angles.acute.get(&k)
                    && apexes.iter().any(|&a| a != u && a != w)
                {
                    return true;
                }
            }
        }
        false
    }

    /// Whether subsegment `(u, w)` lies on a segment of a small-angle cluster.
    fn in_cluster(&self, u: u32, w: u32) -> bool {
        let s = self.segs.map.get(&key(u, w)).map_or(NONE, |e| e.seg);
        if s == NONE {
            return false;
        }
        self.angles.cluster.contains(&s)
    }

    /// Where subsegment `(u, w)` is split: on a concentric shell about an input end
    /// where segments meet at under 90°, else at its midpoint.
    fn split_point(&self, u: u32, w: u32) -> P2 {
        let (pu, pw) = (self.tri.p(u), self.tri.p(w));
        let ui = self.vseg[u as usize] == V_INPUT && self.angles.shell.contains(&u);
        let wi = self.vseg[w as usize] == V_INPUT && self.angles.shell.contains(&w);
        let (a, b) = match (ui, wi) {
            (true, false) => (pu, pw),
            (false, true) => (pw, pu),
            _ => return [0.5 * (pu[0] + pw[0]), 0.5 * (pu[1] + pw[1])],
        };
        let len = dist2(a, b).sqrt();
        let d = (len / 2.0).log2().round().exp2();
        let f = (d / len).clamp(0.25, 0.75);
        [a[0] + (b[0] - a[0]) * f, a[1] + (b[1] - a[1]) * f]
    }

    /// Queues bad triangles and encroached subsegments of the new vertex `m`'s star.
    fn after_insert(&mut self, m: u32) {
        let t0 = self.tri.vtri[m as usize];
        let mut t = t0;
        for _ in 0..10_000 {
            let v = self.tri.v[t as usize];
            let Some(i) = (0..3).find(|&k| v[k] == m) else {
                break;
            };
            if !self.tri.is_ghost(t) {
                self.push_if_bad(t);
                for s in 0..3 {
                    if self.tri.is_cons(t, s) && self.encroached(t, s) {
                        let (a, b) = self.tri.edge(t, s);
                        self.segq.push_back((a, b, false));
                    }
                }
            }
            t = self.tri.n[t as usize][NEXT[i]];
            if t == t0 {
                break;
            }
        }
    }

    /// Splits subsegment side `i` of `t`; false when it cannot be.
    fn split(&mut self, t: u32, i: usize) -> bool {
        let (u, w) = self.tri.edge(t, i);
        let q = self.split_point(u, w);
        let seg = self.segs.map.get(&key(u, w)).map_or(NONE, |e| e.seg);
        match split_edge_at(self.tri, self.segs, t, i, q) {
            Some(m) => {
                self.vseg.push(if seg == NONE { V_INPUT } else { seg });
                debug_assert_eq!(self.vseg.len(), self.tri.pts.len());
                self.info.num_steiner_points += 1;
                self.info.num_segment_splits += 1;
                self.after_insert(m);
                true
            }
            None => {
                self.unsplittable.insert(key(u, w));
                false
            }
        }
    }

    /// Walks from `t` towards `q`, never across a constrained edge.
    fn walk(&mut self, t: u32, q: P2) -> Walk {
        let mut t = t;
        let mut r = 0usize;
        for _ in 0..100_000 {
            if self.tri.is_ghost(t) {
                return Walk::Lost;
            }
            let v = self.tri.v[t as usize];
            let mut blocked = None;
            let mut next = None;
            let mut zero = None;
            r = (r + 1) % 3;
            for k in 0..3 {
                let i = (k + r) % 3;
                let o = orient(self.tri.p(v[NEXT[i]]), self.tri.p(v[PREV[i]]), q);
                if o < 0.0 {
                    if self.tri.is_cons(t, i) {
                        blocked.get_or_insert(i);
                    } else {
                        next = Some(i);
                        break;
                    }
                } else if o == 0.0 {
                    zero = Some(i);
                }
            }
            if let Some(i) = next {
                t = self.tri.n[t as usize][i];
                continue;
            }
            if let Some(i) = blocked {
                return Walk::Blocked(t, i);
            }
            for &x in &v {
                if self.tri.p(x) == q {
                    return Walk::Found(Loc::OnVertex(x));
                }
            }
            return Walk::Found(match zero {
                None => Loc::Inside(t),
                Some(i) => Loc::OnEdge(t, i),
            });
        }
        Walk::Lost
    }

    /// Runs refinement to completion (or the Steiner budget).
    pub fn run(&mut self) {
        self.tri.fence_outside = true;
        for t in 0..self.tri.v.len() as u32 {
            if !self.tri.alive(t) || self.tri.is_ghost(t) || !self.in_domain(t) {
                continue;
            }
            for i in 0..3 {
                if self.tri.is_cons(t, i) && self.encroached(t, i) {
                    let (a, b) = self.tri.edge(t, i);
                    self.segq.push_back((a, b, false));
                }
            }
            self.push_if_bad(t);
        }
        loop {
            if self.info.num_steiner_points >= self.params.max_steiner {
                self.info.steiner_cap_reached = !(self.segq.is_empty() && self.badq.is_empty());
                break;
            }
            if let Some((u, w, forced)) = self.segq.pop_front() {
                let Some((t, i)) = self.find_edge(u, w) else {
                    continue;
                };
                if !self.tri.is_cons(t, i) || !self.splittable(t, i) {
                    continue;
                }
                if forced || self.encroached(t, i) {
                    self.split(t, i);
                }
                continue;
            }
            let Some((t, vs)) = self.badq.pop_front() else {
                break;
            };
            if !self.tri.alive(t) || self.tri.v[t as usize] != vs {
                continue;
            }
            let (area_bad, angle_bad, shortest2) = self.badness(t);
            if !area_bad && !angle_bad {
                continue;
            }
            if !area_bad && self.at_small_angle(t) {
                self.info.num_small_angle_skips += 1;
                continue;
            }
            self.refine_triangle(t, vs, area_bad, shortest2);
        }
    }

    fn refine_triangle(&mut self, t: u32, vs: [u32; 3], area_bad: bool, shortest2: f64) {
        let c = circumcenter(self.tri.p(vs[0]), self.tri.p(vs[1]), self.tri.p(vs[2]));
        if !c[0].is_finite() || !c[1].is_finite() {
            self.info.num_unrefinable += 1;
            return;
        }
        let (seed, forced) = match self.walk(t, c) {
            Walk::Found(Loc::Inside(s)) => (s, None),
            Walk::Found(Loc::OnEdge(s, i)) if !self.tri.is_cons(s, i) => (s, Some((s, i))),
            Walk::Found(Loc::OnEdge(s, i)) | Walk::Blocked(s, i) => {
                // The circumcentre is on or beyond a subsegment: split that instead.
                if self.splittable(s, i) && self.split(s, i) {
                    self.badq.push_back((t, vs));
                } else {
                    self.info.num_unrefinable += 1;
                }
                return;
            }
            Walk::Found(_) | Walk::Lost => {
                self.info.num_unrefinable += 1;
                return;
            }
        };
        if !self.tri.cavity(c, seed, forced) {
            self.info.num_unrefinable += 1;
            return;
        }
        // Subsegments the circumcentre would encroach are split instead.
        let mut enc = Vec::new();
        for b in &self.tri.bnd {
            if b.cons
                && b.u < GHOST
                && b.w < GHOST
                && encroaches(self.tri.p(b.u), self.tri.p(b.w), c)
            {
                enc.push((b.u, b.w));
            }
        }
        if !enc.is_empty() {
            let mut queued = false;
            let mut rejected = false;
            for (u, w) in enc {
                let Some((s, i)) = self.find_edge(u, w) else {
                    continue;
                };
                if !self.splittable(s, i) {
                    continue;
                }
                if !area_bad && self.in_cluster(u, w) {
                    let q = self.split_point(u, w);
                    let r2 = dist2(q, self.tri.p(u)).min(dist2(q, self.tri.p(w)));
                    if r2 < shortest2 {
                        rejected = true;
                        continue;
                    }
                }
                self.segq.push_back((u, w, true));
                queued = true;
            }
            if queued {
                self.badq.push_back((t, vs));
                return;
            }
            if rejected {
                self.info.num_small_angle_skips += 1;
                return;
            }
            // No subsegment may be split: insert the circumcentre anyway.
            if !self.tri.cavity(c, seed, forced) {
                self.info.num_unrefinable += 1;
                return;
            }
        }
        let m = self.tri.add_point(c);
        self.vseg.push(V_FREE);
        self.tri.commit(m, None);
        self.info.num_steiner_points += 1;
        self.after_insert(m);
    }
}

/// Whether `q` lies strictly inside the diametral circle of `(a, b)`.
#[inline]
pub fn encroaches(a: P2, b: P2, q: P2) -> bool {
    (a[0] - q[0]) * (b[0] - q[0]) + (a[1] - q[1]) * (b[1] - q[1]) < 0.0
}
