//! 3D quickhull (Barber, Dobkin, Huhdanpaa 1996) with exact visibility.
//!
//! Every point outside the current hull sits in the outside set of one face it is
//! strictly above. The point of a face's outside set farthest from its plane (a float
//! heuristic: any outside point is correct) is added: the faces it sees *strictly*
//! (exact `orient3d > 0`) are removed, and the horizon — the edges between seen and unseen
//! faces, a simple cycle — is coned to it. The removed faces' outside points are
//! re-partitioned among the new faces only; one above none of them is inside the new hull
//! (it lies in the cone from the new point over the old hull, on the near side of a
//! removed face). Faces the point lies exactly in the plane of are not seen, so every new
//! face is a proper triangle (its point is not on the line of its horizon edge, since the
//! seen face beside that edge does not contain the point) and faces may come out coplanar
//! with a neighbour; `facets` merges those and drops the points that end up inside a flat
//! facet or an edge.
//!
//! Storage is flat: per face its corners (`u32::MAX` marks a freed slot), its neighbour
//! across each edge `(v[i], v[i+1])`, and an optional outside-set slot; freed faces and
//! outside sets are reused, so the hot loop allocates nothing once warm.

use rayon::prelude::*;

use super::HullError;
use super::filter::{Plane, Points, internal};

const NONE: u32 = u32::MAX;

/// A hull triangle (local point indices) and its neighbours across edges
/// `(v[0], v[1])`, `(v[1], v[2])`, `(v[2], v[0])`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Tri {
    pub v: [u32; 3],
    pub nb: [u32; 3],
}

/// How the construction starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Start {
    /// Four affinely independent points.
    Simplex([u32; 4]),
    /// No such four: every point is in the plane of these three (not collinear).
    Coplanar(u32, u32, u32),
    /// Every point is on one line (and not all are equal).
    Collinear,
    /// All points are equal.
    Point,
}

fn cross(u: [f64; 3], v: [f64; 3]) -> [f64; 3] {
    [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ]
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// Four affinely independent points, far apart (heuristically), or the degeneracy that
/// prevents them. Each choice is checked exactly; when the float choice fails, an exact
/// scan finds the first point that works, so the answer is exact.
pub(crate) fn initial_simplex(pts: &Points) -> Start {
    let n = pts.len();
    // The two extremes along the axis of largest extent (input coordinates: distinct
    // doubles always differ by a non-zero double).
    let mut best = (0.0, 0, 0);
    for k in 0..3 {
        let (mut lo, mut hi) = (0usize, 0usize);
        for i in 1..n {
            let x = pts.orig[i][k];
            if x < pts.orig[lo][k] {
                lo = i;
            }
            if x > pts.orig[hi][k] {
                hi = i;
            }
        }
        let ext = pts.orig[hi][k] - pts.orig[lo][k];
        if ext > best.0 {
            best = (ext, lo, hi);
        }
    }
    if best.0 == 0.0 {
        return Start::Point;
    }
    let (a, b) = (best.1 as u32, best.2 as u32);
    let (ta, tb) = (pts.tr[a as usize], pts.tr[b as usize]);
    let o = |i: u32| pts.orig[i as usize];
    // Farthest from the line ab.
    let ab = sub(tb, ta);
    let mut far = (0.0, NONE);
    for (i, &t) in pts.tr.iter().enumerate() {
        let c = cross(ab, sub(t, ta));
        let d = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
        if d > far.0 {
            far = (d, i as u32);
        }
    }
    let not_collinear = |q: u32| !pymesh_predicates::collinear3d(o(a), o(b), o(q));
    let c = if far.1 != NONE && not_collinear(far.1) {
        far.1
    } else {
        match (0..n as u32).find(|&q| not_collinear(q)) {
            Some(q) => q,
            None => return Start::Collinear,
        }
    };
    // Farthest from the plane abc.
    let f = [a, b, c];
    let pl = pts.plane(f);
    let mut far = (0.0, NONE);
    for (i, &t) in pts.tr.iter().enumerate() {
        let s = super::filter::eval(&pl, t).abs();
        if s > far.0 {
            far = (s, i as u32);
        }
    }
    let d = if far.1 != NONE && pts.exact(f, far.1) != 0 {
        far.1
    } else {
        match (0..n as u32).find(|&q| pts.exact(f, q) != 0) {
            Some(q) => q,
            None => return Start::Coplanar(a, b, c),
        }
    };
    Start::Simplex([a, b, c, d])
}

/// One outside set.
#[derive(Default)]
struct Outside {
    pts: Vec<u32>,
    best: f64,
    best_pt: u32,
}

/// One face slot (a freed slot has `v[0] == NONE`).
#[derive(Clone, Copy)]
struct Face {
    v: [u32; 3],
    nb: [u32; 3],
    /// Its outside set, or NONE.
    conf: u32,
    /// While it is being removed: the first new face built on one of its edges.
    hint: u32,
    /// `2·iteration` when seen in that iteration, `2·iteration + 1` when tested unseen.
    mark: u64,
}

/// A new face of the current iteration, with its plane.
struct NewFace {
    id: u32,
    v: [u32; 3],
    plane: Plane,
    inv: f64,
}

struct State {
    f: Vec<Face>,
    free_faces: Vec<u32>,
    sets: Vec<Outside>,
    free_sets: Vec<u32>,
    stack: Vec<u32>,
}

impl State {
    fn new_face(&mut self, v: [u32; 3]) -> u32 {
        let face = Face {
            v,
            nb: [NONE; 3],
            conf: NONE,
            hint: NONE,
            mark: 0,
        };
        if let Some(f) = self.free_faces.pop() {
            let old = &mut self.f[f as usize];
            *old = Face {
                mark: old.mark,
                ..face
            };
            f
        } else {
            self.f.push(face);
            (self.f.len() - 1) as u32
        }
    }

    #[inline]
    fn add_outside(&mut self, f: u32, q: u32, dist: f64) {
        let mut s = self.f[f as usize].conf;
        if s == NONE {
            s = match self.free_sets.pop() {
                Some(s) => s,
                None => {
                    self.sets.push(Outside::default());
                    (self.sets.len() - 1) as u32
                }
            };
            self.f[f as usize].conf = s;
            let set = &mut self.sets[s as usize];
            set.best = f64::NEG_INFINITY;
            set.best_pt = NONE;
            self.stack.push(f);
        }
        let set = &mut self.sets[s as usize];
        set.pts.push(q);
        if dist > set.best {
            set.best = dist;
            set.best_pt = q;
        }
    }
}

/// Inverse length of a plane's normal (0 for a zero normal: the distance heuristic then
/// prefers other faces; correctness does not depend on it).
fn inv_norm(p: &Plane) -> f64 {
    let l = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
    if l > 0.0 && l.is_finite() {
        1.0 / l
    } else {
        0.0
    }
}

/// The hull of `pts` from the simplex `s`: outward triangles with their adjacency.
pub(crate) fn quickhull(pts: &Points, s: [u32; 4]) -> Result<Vec<Tri>, HullError> {
    let mut st = State {
        f: Vec::with_capacity(2 * pts.len() + 8),
        free_faces: Vec::new(),
        sets: Vec::new(),
        free_sets: Vec::new(),
        stack: Vec::new(),
    };
    // The tetrahedron, each face oriented away from the fourth point.
    for skip in 0..4 {
        let mut f = [0u32; 3];
        let mut k = 0;
        for (i, &x) in s.iter().enumerate() {
            if i != skip {
                f[k] = x;
                k += 1;
            }
        }
        if pts.exact(f, s[skip]) > 0 {
            f.swap(1, 2);
        }
        st.new_face(f);
    }
    for i in 0..4 {
        for e in 0..3 {
            let (u, w) = (st.f[i].v[e], st.f[i].v[(e + 1) % 3]);
            let j = (0..4)
                .find(|&j| {
                    j != i && (0..3).any(|k| st.f[j].v[k] == w && st.f[j].v[(k + 1) % 3] == u)
                })
                .ok_or(internal("initial tetrahedron not closed"))?;
            st.f[i].nb[e] = j as u32;
        }
    }
    let planes: Vec<Plane> = (0..4).map(|i| pts.plane(st.f[i].v)).collect();
    let invs: Vec<f64> = planes.iter().map(inv_norm).collect();
    // The first face each point is above (in parallel: a function of the point alone).
    let tet: [[u32; 3]; 4] = std::array::from_fn(|j| st.f[j].v);
    let first: Vec<(u8, f64)> = (0..pts.len() as u32)
        .into_par_iter()
        .map(|q| {
            for j in 0..4 {
                let (sgn, s) = pts.side(tet[j], &planes[j], q);
                if sgn > 0 {
                    return (j as u8, s * invs[j]);
                }
            }
            (4, 0.0)
        })
        .collect();
    for (q, &(j, d)) in first.iter().enumerate() {
        if j < 4 {
            st.add_outside(u32::from(j), q as u32, d);
        }
    }
    drop(first);

    let mut visible: Vec<u32> = Vec::new();
    let mut horizon: Vec<(u32, u8)> = Vec::new();
    let mut order: Vec<u32> = Vec::new();
    let mut next_of: Vec<u32> = vec![NONE; pts.len()];
    let mut new: Vec<NewFace> = Vec::new();
    let mut iter: u64 = 0;
    while let Some(f) = st.stack.pop() {
        let fu = f as usize;
        if st.f[fu].v[0] == NONE || st.f[fu].conf == NONE {
            continue;
        }
        let p = st.sets[st.f[fu].conf as usize].best_pt;
        iter += 1;
        let (vis, non) = (2 * iter, 2 * iter + 1);
        // The faces p sees strictly, and the horizon edges (seen face, edge).
        visible.clear();
        horizon.clear();
        st.f[fu].mark = vis;
        visible.push(f);
        let mut k = 0;
        while k < visible.len() {
            let g = visible[k] as usize;
            k += 1;
            for e in 0..3 {
                let h = st.f[g].nb[e] as usize;
                let m = st.f[h].mark;
                if m == vis {
                    continue;
                }
                if m != non {
                    let fh = st.f[h].v;
                    if pts.side(fh, &pts.plane(fh), p).0 > 0 {
                        st.f[h].mark = vis;
                        visible.push(h as u32);
                        continue;
                    }
                    st.f[h].mark = non;
                }
                horizon.push((g as u32, e as u8));
            }
        }
        // The horizon as a cycle.
        for (i, &(g, e)) in horizon.iter().enumerate() {
            let u = st.f[g as usize].v[e as usize];
            if next_of[u as usize] != NONE {
                return Err(internal("horizon passes a vertex twice"));
            }
            next_of[u as usize] = i as u32;
        }
        order.clear();
        let mut cur = 0u32;
        loop {
            order.push(cur);
            let (g, e) = horizon[cur as usize];
            let w = st.f[g as usize].v[(e as usize + 1) % 3];
            cur = next_of[w as usize];
            if cur == NONE || order.len() > horizon.len() {
                return Err(internal("horizon is not a cycle"));
            }
            if cur == 0 {
                break;
            }
        }
        if order.len() != horizon.len() {
            return Err(internal("horizon is not one cycle"));
        }
        for &(g, e) in &horizon {
            next_of[st.f[g as usize].v[e as usize] as usize] = NONE;
        }
        // Cone the horizon to p.
        new.clear();
        for &i in &order {
            let (g, e) = horizon[i as usize];
            let (g, e) = (g as usize, e as usize);
            let (u, w) = (st.f[g].v[e], st.f[g].v[(e + 1) % 3]);
            let h = st.f[g].nb[e] as usize;
            let v = [u, w, p];
            let nf = st.new_face(v);
            if st.f[g].hint == NONE {
                st.f[g].hint = new.len() as u32;
            }
            let j = (0..3)
                .find(|&j| st.f[h].v[j] == w && st.f[h].v[(j + 1) % 3] == u)
                .ok_or(internal("horizon neighbour does not share its edge"))?;
            st.f[h].nb[j] = nf;
            st.f[nf as usize].nb[0] = h as u32;
            let plane = pts.plane(v);
            new.push(NewFace {
                id: nf,
                v,
                plane,
                inv: inv_norm(&plane),
            });
        }
        let m = new.len();
        for i in 0..m {
            let nf = new[i].id as usize;
            st.f[nf].nb[1] = new[if i + 1 == m { 0 } else { i + 1 }].id;
            st.f[nf].nb[2] = new[if i == 0 { m - 1 } else { i - 1 }].id;
        }
        // Re-partition the outside sets of the seen faces, then free them. Each point
        // goes to the first new face it is above, in cycle order from the face built on
        // its old face's horizon edge (else the previous old face's start): the same
        // choice for points at the same place, so duplicates stay together and in
        // input order.
        let mut start = 0;
        for &g in &visible {
            let g = g as usize;
            if st.f[g].hint != NONE {
                start = st.f[g].hint as usize;
            }
            let s = st.f[g].conf;
            if s != NONE {
                let mut list = std::mem::take(&mut st.sets[s as usize].pts);
                for &q in &list {
                    if q == p {
                        continue;
                    }
                    let mut j = start;
                    for _ in 0..m {
                        let nf = &new[j];
                        let (sgn, sv) = pts.side(nf.v, &nf.plane, q);
                        if sgn > 0 {
                            let (id, inv) = (nf.id, nf.inv);
                            st.add_outside(id, q, sv * inv);
                            break;
                        }
                        j += 1;
                        if j == m {
                            j = 0;
                        }
                    }
                }
                list.clear();
                st.sets[s as usize].pts = list;
                st.free_sets.push(s);
            }
            st.f[g].v = [NONE; 3];
            st.f[g].conf = NONE;
            st.free_faces.push(g as u32);
        }
    }
    // Compact.
    let mut id = vec![NONE; st.f.len()];
    let mut k = 0u32;
    for (f, face) in st.f.iter().enumerate() {
        if face.v[0] != NONE {
            id[f] = k;
            k += 1;
        }
    }
    let mut out = Vec::with_capacity(k as usize);
    for face in &st.f {
        if face.v[0] != NONE {
            let nb = face.nb.map(|g| id[g as usize]);
            if nb.contains(&NONE) {
                return Err(internal("a hull face lost a neighbour"));
            }
            out.push(Tri { v: face.v, nb });
        }
    }
    Ok(out)
}
