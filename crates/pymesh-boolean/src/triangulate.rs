//! A 2D constrained triangulation driven by an exact orientation oracle.
//!
//! Points are local indices; every decision is one `orient(a, b, c)` sign, so the
//! triangulation is exact on implicit points as on doubles. It starts from one
//! counter-clockwise triangle; points inside split a triangle or an edge, points
//! outside are joined to the hull edges they see (the domain stays convex); a
//! constraint is inserted by removing the triangles it crosses and re-triangulating
//! the two polygons on its sides by ear clipping (no Delaunay flips: any valid
//! triangulation of the pieces will do, and orientation alone decides it). A
//! constraint through a vertex is split there. Triangles are located by a stochastic
//! visibility walk (Devillers, Pion & Teillaud 2002), with a linear scan as a bound.

use std::collections::{HashMap, HashSet};

/// Why a triangulation step failed. Each means an inconsistent input (a point
/// inserted twice, a constraint crossing another constraint that was not split at
/// their crossing): the arrangement reports it instead of producing a wrong mesh.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TriangulateError {
    DuplicatePoint(u32),
    CrossesConstraint(u32, u32),
    LeavesDomain(u32, u32),
    Degenerate,
}

const DEAD: [u32; 3] = [u32::MAX; 3];

/// Where a point lies.
enum Location {
    Inside(u32),
    /// On edge `i` (from corner `i` to corner `i + 1`) of the triangle.
    OnEdge(u32, usize),
    AtVertex(u32),
    Outside,
}

/// A triangulation of local points `0..n`.
pub struct Triangulation<F: Fn(u32, u32, u32) -> i8, G: Fn(u32, u32, u32, u32) -> i8> {
    orient: F,
    incircle: G,
    tris: Vec<[u32; 3]>,
    free: Vec<u32>,
    /// Directed edge → the triangle that has it (counter-clockwise).
    edges: HashMap<(u32, u32), u32>,
    /// A live triangle of each vertex (`u32::MAX`: not inserted).
    vt: Vec<u32>,
    constrained: HashSet<(u32, u32)>,
    last: u32,
    seed: u32,
}

#[inline]
fn undirected(a: u32, b: u32) -> (u32, u32) {
    (a.min(b), a.max(b))
}

impl<F: Fn(u32, u32, u32) -> i8, G: Fn(u32, u32, u32, u32) -> i8> Triangulation<F, G> {
    /// Starts with triangle `(a, b, c)` over `n` points; `orient(a, b, c)` must be +1.
    /// `incircle(a, b, c, d)` is +1 when `d` is strictly inside the circle through the
    /// counter-clockwise `a, b, c` (used only by [`Self::make_delaunay`]).
    pub fn new(
        n: usize,
        orient: F,
        incircle: G,
        a: u32,
        b: u32,
        c: u32,
    ) -> Result<Self, TriangulateError> {
        if orient(a, b, c) <= 0 {
            return Err(TriangulateError::Degenerate);
        }
        let mut t = Triangulation {
            orient,
            incircle,
            tris: Vec::new(),
            free: Vec::new(),
            edges: HashMap::new(),
            vt: vec![u32::MAX; n],
            constrained: HashSet::new(),
            last: 0,
            seed: 0x9E37_79B9,
        };
        t.add([a, b, c]);
        Ok(t)
    }

    /// The live triangles, counter-clockwise, in a deterministic order.
    pub fn triangles(&self) -> impl Iterator<Item = [u32; 3]> + '_ {
        self.tris.iter().copied().filter(|t| *t != DEAD)
    }

    /// Whether `(a, b)` is a constrained edge.
    pub fn is_constrained(&self, a: u32, b: u32) -> bool {
        self.constrained.contains(&undirected(a, b))
    }

    #[inline]
    fn o(&self, a: u32, b: u32, c: u32) -> i8 {
        (self.orient)(a, b, c)
    }

    fn add(&mut self, t: [u32; 3]) -> u32 {
        let id = if let Some(id) = self.free.pop() {
            self.tris[id as usize] = t;
            id
        } else {
            self.tris.push(t);
            (self.tris.len() - 1) as u32
        };
        for i in 0..3 {
            self.edges.insert((t[i], t[(i + 1) % 3]), id);
            self.vt[t[i] as usize] = id;
        }
        self.last = id;
        id
    }

    fn remove(&mut self, id: u32) {
        let t = self.tris[id as usize];
        for i in 0..3 {
            self.edges.remove(&(t[i], t[(i + 1) % 3]));
        }
        self.tris[id as usize] = DEAD;
        self.free.push(id);
    }

    /// The triangle across directed edge `(a, b)` (the one holding `(b, a)`).
    #[inline]
    fn across(&self, a: u32, b: u32) -> Option<u32> {
        self.edges.get(&(b, a)).copied()
    }

    fn next_seed(&mut self) -> u32 {
        self.seed ^= self.seed << 13;
        self.seed ^= self.seed >> 17;
        self.seed ^= self.seed << 5;
        self.seed
    }

    fn classify(&self, id: u32, p: u32) -> Option<Location> {
        let t = self.tris[id as usize];
        let s = [0, 1, 2].map(|i| self.o(t[i], t[(i + 1) % 3], p));
        if s.iter().any(|&x| x < 0) {
            return None;
        }
        let zeros: Vec<usize> = (0..3).filter(|&i| s[i] == 0).collect();
        Some(match zeros.len() {
            0 => Location::Inside(id),
            1 => Location::OnEdge(id, zeros[0]),
            // Edges i and i + 1 meet at corner i + 1.
            _ => {
                let (i, j) = (zeros[0], zeros[1]);
                let corner = if (i + 1) % 3 == j { j } else { i };
                Location::AtVertex(t[corner])
            }
        })
    }

    fn locate(&mut self, p: u32) -> Location {
        let mut id = self.last;
        if self.tris.get(id as usize).is_none_or(|t| *t == DEAD) {
            id = self.tris.iter().position(|t| *t != DEAD).unwrap_or(0) as u32;
        }
        let cap = 4 * self.tris.len() + 64;
        'walk: for _ in 0..cap {
            let t = self.tris[id as usize];
            let r = (self.next_seed() % 3) as usize;
            for k in 0..3 {
                let i = (r + k) % 3;
                let (a, b) = (t[i], t[(i + 1) % 3]);
                if self.o(a, b, p) < 0 {
                    match self.across(a, b) {
                        Some(n) => {
                            id = n;
                            continue 'walk;
                        }
                        None => return Location::Outside,
                    }
                }
            }
            if let Some(l) = self.classify(id, p) {
                return l;
            }
        }
        // The walk is a heuristic on a non-Delaunay triangulation: bound it.
        for id in 0..self.tris.len() as u32 {
            if self.tris[id as usize] != DEAD
                && let Some(l) = self.classify(id, p)
            {
                return l;
            }
        }
        Location::Outside
    }

    /// Inserts point `p`.
    pub fn insert(&mut self, p: u32) -> Result<(), TriangulateError> {
        match self.locate(p) {
            Location::AtVertex(v) => {
                if v == p {
                    Ok(())
                } else {
                    Err(TriangulateError::DuplicatePoint(p))
                }
            }
            Location::Inside(id) => {
                let [a, b, c] = self.tris[id as usize];
                self.remove(id);
                self.add([a, b, p]);
                self.add([b, c, p]);
                self.add([c, a, p]);
                Ok(())
            }
            Location::OnEdge(id, i) => {
                let t = self.tris[id as usize];
                let (a, b, c) = (t[i], t[(i + 1) % 3], t[(i + 2) % 3]);
                let other = self.across(a, b);
                self.remove(id);
                self.add([a, p, c]);
                self.add([p, b, c]);
                if let Some(n) = other {
                    let tn = self.tris[n as usize];
                    let d = *tn.iter().find(|&&v| v != a && v != b).unwrap_or(&tn[0]);
                    self.remove(n);
                    self.add([b, p, d]);
                    self.add([p, a, d]);
                }
                if self.constrained.remove(&undirected(a, b)) {
                    self.constrained.insert(undirected(a, p));
                    self.constrained.insert(undirected(p, b));
                }
                Ok(())
            }
            Location::Outside => {
                // Join p to every hull edge it strictly sees.
                let mut seen: Vec<(u32, u32)> = Vec::new();
                for t in self.tris.iter().filter(|t| **t != DEAD) {
                    for i in 0..3 {
                        let (a, b) = (t[i], t[(i + 1) % 3]);
                        if !self.edges.contains_key(&(b, a)) && self.o(a, b, p) < 0 {
                            seen.push((a, b));
                        }
                    }
                }
                if seen.is_empty() {
                    return Err(TriangulateError::Degenerate);
                }
                for (a, b) in seen {
                    self.add([b, a, p]);
                }
                Ok(())
            }
        }
    }

    /// The triangles around vertex `a`, each rotated to start at `a`.
    fn star(&self, a: u32) -> Vec<[u32; 3]> {
        let start = self.vt[a as usize];
        if start == u32::MAX {
            return Vec::new();
        }
        let rot = |t: [u32; 3]| {
            let i = t.iter().position(|&v| v == a).unwrap_or(0);
            [t[i], t[(i + 1) % 3], t[(i + 2) % 3]]
        };
        let first = rot(self.tris[start as usize]);
        let mut out = vec![first];
        // Counter-clockwise: across edge (q, a) lies the triangle holding (a, q).
        let mut t = first;
        loop {
            match self.edges.get(&(a, t[2])) {
                Some(&n) if rot(self.tris[n as usize]) != first => {
                    t = rot(self.tris[n as usize]);
                    out.push(t);
                }
                Some(_) => return out,
                None => break,
            }
        }
        // Reached the hull: go clockwise from the first one.
        let mut t = first;
        while let Some(&n) = self.edges.get(&(t[1], a)) {
            t = rot(self.tris[n as usize]);
            out.push(t);
        }
        out
    }

    /// Inserts constraint segment `(a, b)` between two inserted points.
    pub fn insert_constraint(&mut self, mut a: u32, b: u32) -> Result<(), TriangulateError> {
        while a != b {
            if self.edges.contains_key(&(a, b)) || self.edges.contains_key(&(b, a)) {
                self.constrained.insert(undirected(a, b));
                return Ok(());
            }
            let mut next = None;
            let mut start = None;
            for [_, p, q] in self.star(a) {
                let op = self.o(a, p, b);
                let oq = self.o(a, q, b);
                if op == 0 && oq <= 0 && self.o(a, q, p) < 0 {
                    // p lies on the ray a → b, before b.
                    next = Some(p);
                    break;
                }
                if oq == 0 && op >= 0 && self.o(a, p, q) > 0 {
                    next = Some(q);
                    break;
                }
                if op > 0 && oq < 0 {
                    start = Some((p, q));
                    break;
                }
            }
            if let Some(v) = next {
                self.constrained.insert(undirected(a, v));
                a = v;
                continue;
            }
            let Some((p, q)) = start else {
                return Err(TriangulateError::LeavesDomain(a, b));
            };
            a = self.cut_through(a, b, p, q)?;
        }
        Ok(())
    }

    /// Removes the triangles that segment `a → b` crosses, starting with the one at `a`
    /// whose opposite edge is `(p, q)`, up to `b` or to the first vertex on the
    /// segment; re-triangulates both sides and returns where it stopped.
    fn cut_through(&mut self, a: u32, b: u32, p: u32, q: u32) -> Result<u32, TriangulateError> {
        let first = self.edges[&(p, q)];
        let mut removed = vec![first];
        let (mut l, mut r) = (q, p);
        let mut left = vec![q];
        let mut right = vec![p];
        let end = loop {
            if self.is_constrained(l, r) {
                return Err(TriangulateError::CrossesConstraint(a, b));
            }
            let Some(n) = self.across(r, l) else {
                return Err(TriangulateError::LeavesDomain(a, b));
            };
            removed.push(n);
            let tn = self.tris[n as usize];
            let s = *tn.iter().find(|&&v| v != l && v != r).unwrap_or(&tn[0]);
            if s == b {
                break b;
            }
            match self.o(a, b, s) {
                0 => break s,
                x if x > 0 => {
                    left.push(s);
                    l = s;
                }
                _ => {
                    right.push(s);
                    r = s;
                }
            }
        };
        for id in removed {
            self.remove(id);
        }
        // The two sides, each an edge-visible polygon on the new edge: left of a → end
        // (chain from a's side to end's side), and left of end → a.
        let right_rev: Vec<u32> = right.iter().rev().copied().collect();
        let mut tris = Vec::with_capacity(left.len() + right.len());
        for (p, q, chain) in [(a, end, &left), (end, a, &right_rev)] {
            let mut part = Vec::with_capacity(chain.len());
            if self.pseudo_polygon(p, q, chain, &mut part).is_err() {
                // Not expected (the chains see the edge); ear clipping is the fallback.
                let mut poly = vec![p, q];
                poly.extend(chain.iter().rev());
                part = self.ear_clip(poly)?;
            }
            tris.extend(part);
        }
        for t in tris {
            self.add(t);
        }
        self.constrained.insert(undirected(a, end));
        Ok(end)
    }

    /// Lawson's flips until every unconstrained edge is locally Delaunay: the
    /// constrained Delaunay triangulation (of the projection), which avoids slivers the
    /// constraints do not force — slivers are what rounding to doubles can fold over.
    /// Cocircular quads are not flipped, so the loop ends.
    pub fn make_delaunay(&mut self) {
        let mut stack: Vec<(u32, u32)> = Vec::new();
        for t in self.tris.iter().filter(|t| **t != DEAD) {
            for i in 0..3 {
                let (u, v) = (t[i], t[(i + 1) % 3]);
                if u < v {
                    stack.push((u, v));
                }
            }
        }
        let mut guard = 0usize;
        let cap = 64 * stack.len() + 1024;
        while let Some((u, v)) = stack.pop() {
            guard += 1;
            if guard > cap {
                break;
            }
            if self.is_constrained(u, v) {
                continue;
            }
            let (Some(&t1), Some(&t2)) = (self.edges.get(&(u, v)), self.edges.get(&(v, u))) else {
                continue;
            };
            let third = |t: [u32; 3], a: u32, b: u32| {
                *t.iter().find(|&&x| x != a && x != b).unwrap_or(&t[0])
            };
            let w = third(self.tris[t1 as usize], u, v);
            let z = third(self.tris[t2 as usize], u, v);
            if (self.incircle)(u, v, w, z) <= 0 {
                continue;
            }
            // The new diagonal w–z must leave both triangles positive (a convex quad).
            if self.o(w, u, z) <= 0 || self.o(w, z, v) <= 0 {
                continue;
            }
            self.remove(t1);
            self.remove(t2);
            self.add([w, u, z]);
            self.add([w, z, v]);
            for (a, b) in [(u, z), (z, v), (v, w), (w, u)] {
                stack.push((a.min(b), a.max(b)));
            }
        }
    }

    /// Triangulates the polygon `p, q, chain reversed` whose chain lies left of `p → q`
    /// and sees it (Anglada 1997): the chain vertex whose circle with `p, q` holds no
    /// other chain vertex makes a triangle with `p → q`; both sides recurse.
    fn pseudo_polygon(
        &self,
        p: u32,
        q: u32,
        chain: &[u32],
        out: &mut Vec<[u32; 3]>,
    ) -> Result<(), TriangulateError> {
        if chain.is_empty() {
            return Ok(());
        }
        let mut c = 0;
        for k in 1..chain.len() {
            if (self.incircle)(p, q, chain[c], chain[k]) > 0 {
                c = k;
            }
        }
        if self.o(p, q, chain[c]) <= 0 {
            return Err(TriangulateError::Degenerate);
        }
        out.push([p, q, chain[c]]);
        self.pseudo_polygon(p, chain[c], &chain[..c], out)?;
        self.pseudo_polygon(chain[c], q, &chain[c + 1..], out)
    }

    /// Triangulates a simple counter-clockwise polygon by ear clipping (an ear: a
    /// strictly convex corner whose closed triangle holds no other vertex). Each
    /// corner's ear status is kept and only the two neighbours of a clipped ear are
    /// re-tested, so the work is O(m²) for m corners.
    fn ear_clip(&self, poly: Vec<u32>) -> Result<Vec<[u32; 3]>, TriangulateError> {
        let m = poly.len();
        let mut out = Vec::with_capacity(m.saturating_sub(2));
        if m < 3 {
            return Ok(out);
        }
        // A circular doubly linked list over the corners.
        let mut next: Vec<usize> = (0..m).map(|i| (i + 1) % m).collect();
        let mut prev: Vec<usize> = (0..m).map(|i| (i + m - 1) % m).collect();
        let mut alive = vec![true; m];
        let is_ear = |i: usize, next: &[usize], prev: &[usize], alive: &[bool]| -> bool {
            let (u, v, w) = (poly[prev[i]], poly[i], poly[next[i]]);
            if self.o(u, v, w) <= 0 {
                return false;
            }
            (0..m).all(|k| {
                let x = poly[k];
                !alive[k]
                    || x == u
                    || x == v
                    || x == w
                    || self.o(u, v, x) < 0
                    || self.o(v, w, x) < 0
                    || self.o(w, u, x) < 0
            })
        };
        let mut ear: Vec<bool> = (0..m).map(|i| is_ear(i, &next, &prev, &alive)).collect();
        let mut left = m;
        let mut i = 0;
        let mut misses = 0;
        while left > 3 {
            if alive[i] && ear[i] {
                let (p, n) = (prev[i], next[i]);
                out.push([poly[p], poly[i], poly[n]]);
                alive[i] = false;
                next[p] = n;
                prev[n] = p;
                left -= 1;
                ear[p] = is_ear(p, &next, &prev, &alive);
                ear[n] = is_ear(n, &next, &prev, &alive);
                i = p;
                misses = 0;
                continue;
            }
            i = if alive[i] { next[i] } else { (i + 1) % m };
            misses += 1;
            if misses > 2 * m {
                return Err(TriangulateError::Degenerate);
            }
        }
        let i = (0..m).find(|&k| alive[k]).unwrap_or(0);
        let t = [poly[i], poly[next[i]], poly[next[next[i]]]];
        if self.o(t[0], t[1], t[2]) <= 0 {
            return Err(TriangulateError::Degenerate);
        }
        out.push(t);
        Ok(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use pymesh_predicates::{incircle, orient2d};

    fn tri_area(p: &[[f64; 2]], t: [u32; 3]) -> f64 {
        let [a, b, c] = t.map(|i| p[i as usize]);
        0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]))
    }

    fn build(p: &[[f64; 2]], cons: &[(u32, u32)]) -> (Vec<[u32; 3]>, Vec<(u32, u32)>) {
        let o = |a: u32, b: u32, c: u32| orient2d(p[a as usize], p[b as usize], p[c as usize]);
        let ic = |a: u32, b: u32, c: u32, d: u32| {
            incircle(p[a as usize], p[b as usize], p[c as usize], p[d as usize]).unwrap_or(0)
        };
        let mut t = Triangulation::new(p.len(), o, ic, 0, 1, 2).unwrap();
        for i in 3..p.len() as u32 {
            t.insert(i).unwrap();
        }
        for &(a, b) in cons {
            t.insert_constraint(a, b).unwrap();
        }
        t.make_delaunay();
        // Locally Delaunay everywhere but across constraints.
        let tris: Vec<[u32; 3]> = t.triangles().collect();
        for &tr in &tris {
            for i in 0..3 {
                let (u, v, w) = (tr[i], tr[(i + 1) % 3], tr[(i + 2) % 3]);
                if let Some(&n) = t.edges.get(&(v, u)) {
                    let z = *t.tris[n as usize]
                        .iter()
                        .find(|&&x| x != u && x != v)
                        .unwrap();
                    assert!(t.is_constrained(u, v) || ic(u, v, w, z) <= 0);
                }
            }
        }
        let tris: Vec<[u32; 3]> = t.triangles().collect();
        let mut edges: Vec<(u32, u32)> = t.constrained.iter().copied().collect();
        edges.sort();
        (tris, edges)
    }

    #[test]
    fn grid_with_crossing_free_constraints() {
        // A 5×5 grid in a big triangle; constraints along a diagonal through vertices
        // and a long one across many triangles.
        let mut p = vec![[-10.0, -10.0], [30.0, -10.0], [-10.0, 30.0]];
        for y in 0..5 {
            for x in 0..5 {
                p.push([x as f64 * 2.0 + 0.5 * (y % 2) as f64, y as f64 * 2.0]);
            }
        }
        let id = |x: u32, y: u32| 3 + y * 5 + x;
        let (tris, cons) = build(
            &p,
            &[
                (id(0, 0), id(4, 4)),
                (id(0, 1), id(3, 4)),
                (id(1, 0), id(4, 2)),
            ],
        );
        // Euler: a triangulation of n points with h hull vertices has 2n − h − 2 triangles.
        assert_eq!(tris.len(), 2 * p.len() - 3 - 2);
        let area: f64 = tris.iter().map(|&t| tri_area(&p, t)).sum();
        assert!((area - 800.0).abs() < 1e-9);
        assert!(tris.iter().all(|&t| tri_area(&p, t) > 0.0));
        // Every constrained piece is an edge of the triangulation.
        let has = |a: u32, b: u32| {
            tris.iter().any(|t| {
                (0..3).any(|i| {
                    (t[i] == a && t[(i + 1) % 3] == b) || (t[i] == b && t[(i + 1) % 3] == a)
                })
            })
        };
        assert!(cons.iter().all(|&(a, b)| has(a, b)));
        assert!(cons.len() >= 3);
        // Crossing constraints are refused, not silently dropped.
        let o = |a: u32, b: u32, c: u32| orient2d(p[a as usize], p[b as usize], p[c as usize]);
        let mut t = Triangulation::new(p.len(), o, |_, _, _, _| 0, 0, 1, 2).unwrap();
        for i in 3..p.len() as u32 {
            t.insert(i).unwrap();
        }
        t.insert_constraint(id(0, 0), id(4, 4)).unwrap();
        assert!(matches!(
            t.insert_constraint(id(0, 3), id(4, 1)),
            Err(TriangulateError::CrossesConstraint(..))
        ));
    }

    #[test]
    fn points_outside_extend_the_hull() {
        let p = vec![
            [0.0, 0.0],
            [1.0, 0.0],
            [0.0, 1.0],
            [2.0, 0.0],
            [3.0, 3.0],
            [-1.0, -1.0],
            [1.0, 1.0],
        ];
        let (tris, _) = build(&p, &[(5, 4)]);
        let area: f64 = tris.iter().map(|&t| tri_area(&p, t)).sum();
        // The convex hull of the points: (-1,-1), (2,0), (3,3), (0,1).
        let hull = 0.5
            * ((-0.0 - -2.0) + (2.0 * 3.0 - 3.0 * 0.0) + (3.0 * 1.0 - 0.0 * 3.0) + (-0.0 - -1.0));
        assert!((area - hull).abs() < 1e-12, "{area} vs {hull}");
        assert!(tris.iter().all(|&t| tri_area(&p, t) > 0.0));
    }
}
