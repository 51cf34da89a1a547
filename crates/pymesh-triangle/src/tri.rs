//! The triangulation kernel: triangles in flat arrays (three vertices, three neighbours,
//! a constrained-edge mask and a region label each), closed over the convex hull by
//! ghost triangles that share a vertex at infinity, so every triangle has three
//! neighbours. Points are inserted by the Bowyer–Watson cavity (Bowyer 1981, Watson
//! 1981) grown across unconstrained edges only — the constrained variant of Shewchuk
//! 1997/2002 — with every decision an exact predicate.
//!
//! Conventions: triangle `t` has vertices `v[t]` counter-clockwise; side `i` is the edge
//! `(v[t][i+1], v[t][i+2])` opposite `v[t][i]`, and `n[t][i]` the triangle across it. A
//! ghost triangle has [`GHOST`] as its third vertex; its side 2 is a hull edge, with the
//! outside on its left.

use crate::pred::{P2, incircle, orient, strictly_between};

/// The vertex at infinity of the ghost triangles.
pub const GHOST: u32 = u32::MAX - 1;
/// No vertex / no triangle; `v[t][0] == NONE` marks a free triangle slot.
pub const NONE: u32 = u32::MAX;
/// The label of triangles outside the domain (ghosts, holes, the exterior).
pub const OUTSIDE: u32 = u32::MAX;

/// `(i + 1) % 3` and `(i + 2) % 3`.
pub const NEXT: [usize; 3] = [1, 2, 0];
pub const PREV: [usize; 3] = [2, 0, 1];

/// Where a point lies.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Loc {
    /// Strictly inside a triangle.
    Inside(u32),
    /// On side `.1` of triangle `.0` (strictly between its ends).
    OnEdge(u32, usize),
    /// At an existing vertex.
    OnVertex(u32),
    /// Outside the convex hull, beyond the hull edge of this ghost triangle.
    Outside(u32),
}

/// One edge of a cavity's boundary, oriented with the cavity on its left.
#[derive(Debug, Clone, Copy)]
pub struct Bnd {
    pub u: u32,
    pub w: u32,
    /// The triangle outside the cavity across the edge.
    pub outer: u32,
    /// The cavity triangle the edge belongs to.
    pub owner: u32,
    pub cons: bool,
    pub label: u32,
}

/// The triangulation.
#[derive(Debug, Default, Clone)]
pub struct Tri {
    pub pts: Vec<P2>,
    pub v: Vec<[u32; 3]>,
    pub n: Vec<[u32; 3]>,
    /// Bit `i`: side `i` is constrained (a segment).
    pub cons: Vec<u8>,
    pub label: Vec<u32>,
    /// Per vertex: some live triangle incident to it (`NONE` when none).
    pub vtri: Vec<u32>,
    free: Vec<u32>,
    stamp: Vec<u32>,
    epoch: u32,
    vstamp: Vec<u32>,
    start_of: Vec<u32>,
    rng: u32,
    /// Where the next walk starts.
    pub hint: u32,
    /// Whether cavities must be checked against constrained edges (any exist).
    pub constrained: bool,
    /// During refinement: cavities never grow into triangles outside the domain (but
    /// the one across a split edge), so rounded split points on the boundary never
    /// make slivers outside it.
    pub fence_outside: bool,
    pub cav: Vec<u32>,
    pub bnd: Vec<Bnd>,
    stack: Vec<u32>,
    excluded: Vec<u32>,
}

impl Tri {
    /// An empty triangulation over `pts` (no triangles yet).
    pub fn new(pts: Vec<P2>) -> Self {
        let n = pts.len();
        let cap = 2 * n + 16;
        Tri {
            v: Vec::with_capacity(cap),
            n: Vec::with_capacity(cap),
            cons: Vec::with_capacity(cap),
            label: Vec::with_capacity(cap),
            stamp: Vec::with_capacity(cap),
            pts,
            vtri: vec![NONE; n],
            vstamp: vec![0; n],
            start_of: vec![NONE; n],
            rng: 0x9e37_79b9,
            ..Tri::default()
        }
    }

    /// Adds a point (for Steiner points); returns its index.
    pub fn add_point(&mut self, p: P2) -> u32 {
        self.pts.push(p);
        self.vtri.push(NONE);
        self.vstamp.push(0);
        self.start_of.push(NONE);
        (self.pts.len() - 1) as u32
    }

    #[inline]
    pub fn is_ghost(&self, t: u32) -> bool {
        self.v[t as usize][2] == GHOST
    }

    #[inline]
    pub fn alive(&self, t: u32) -> bool {
        self.v[t as usize][0] != NONE
    }

    #[inline]
    pub fn is_cons(&self, t: u32, i: usize) -> bool {
        self.cons[t as usize] & (1 << i) != 0
    }

    #[inline]
    pub fn set_cons(&mut self, t: u32, i: usize, on: bool) {
        if on {
            self.cons[t as usize] |= 1 << i;
        } else {
            self.cons[t as usize] &= !(1 << i);
        }
    }

    /// The ends `(u, w)` of side `i` of `t`.
    #[inline]
    pub fn edge(&self, t: u32, i: usize) -> (u32, u32) {
        let v = self.v[t as usize];
        (v[NEXT[i]], v[PREV[i]])
    }

    #[inline]
    pub fn p(&self, v: u32) -> P2 {
        self.pts[v as usize]
    }

    /// The side of `t` whose ends are `(u, w)` in this order, if any.
    #[inline]
    pub fn side_with(&self, t: u32, u: u32, w: u32) -> Option<usize> {
        let v = self.v[t as usize];
        (0..3).find(|&i| v[NEXT[i]] == u && v[PREV[i]] == w)
    }

    /// Constrains (or frees) the edge `(u, w)` on both of its sides; `t` holds it as side `i`.
    pub fn constrain(&mut self, t: u32, i: usize, on: bool) {
        let (u, w) = self.edge(t, i);
        self.set_cons(t, i, on);
        let nb = self.n[t as usize][i];
        if let Some(j) = self.side_with(nb, w, u) {
            self.set_cons(nb, j, on);
        }
    }

    /// A new (or recycled) triangle slot.
    pub fn alloc(&mut self, v: [u32; 3], label: u32) -> u32 {
        let t = if let Some(t) = self.free.pop() {
            self.v[t as usize] = v;
            self.n[t as usize] = [NONE; 3];
            self.cons[t as usize] = 0;
            self.label[t as usize] = label;
            t
        } else {
            self.v.push(v);
            self.n.push([NONE; 3]);
            self.cons.push(0);
            self.label.push(label);
            self.stamp.push(0);
            (self.v.len() - 1) as u32
        };
        for &x in &v {
            if x < GHOST {
                self.vtri[x as usize] = t;
            }
        }
        t
    }

    /// Frees a triangle slot.
    pub fn release(&mut self, t: u32) {
        self.v[t as usize] = [NONE; 3];
        self.free.push(t);
    }

    /// Number of live triangles (ghosts included).
    pub fn num_live(&self) -> usize {
        self.v.len() - self.free.len()
    }

    /// Points `n[nb]`'s side holding edge `(w, u)` back at `t`.
    #[inline]
    fn point_back(&mut self, nb: u32, w: u32, u: u32, t: u32) {
        if let Some(j) = self.side_with(nb, w, u) {
            self.n[nb as usize][j] = t;
        }
    }

    /// The first triangle: `a, b, c` (not collinear) and its three ghosts.
    pub fn init(&mut self, a: u32, b: u32, c: u32) {
        let (a, b, c) = if orient(self.p(a), self.p(b), self.p(c)) > 0.0 {
            (a, b, c)
        } else {
            (b, a, c)
        };
        let t = self.alloc([a, b, c], 0);
        let g0 = self.alloc([c, b, GHOST], OUTSIDE); // across (b, c)
        let g1 = self.alloc([a, c, GHOST], OUTSIDE); // across (c, a)
        let g2 = self.alloc([b, a, GHOST], OUTSIDE); // across (a, b)
        self.n[t as usize] = [g0, g1, g2];
        // Ghost (x, y, G): side 2 is (x, y); side 0 is (y, G); side 1 is (G, x).
        self.n[g0 as usize] = [g2, g1, t]; // (b,G) shared with g2=(b,a,G) side 1 (G,b); (G,c) with g1 side 0 (c,G)
        self.n[g1 as usize] = [g0, g2, t];
        self.n[g2 as usize] = [g1, g0, t];
        self.hint = t;
    }

    fn next_rand(&mut self) -> u32 {
        self.rng ^= self.rng << 13;
        self.rng ^= self.rng >> 17;
        self.rng ^= self.rng << 5;
        self.rng
    }

    /// Locates `q` by a visibility walk from `start` (stochastic start edge, so it ends
    /// in a constrained triangulation too). `max_steps` bounds it (`None` past it).
    pub fn locate(&mut self, q: P2, start: u32, max_steps: usize) -> Option<Loc> {
        let mut t = if start != NONE && (start as usize) < self.v.len() && self.alive(start) {
            start
        } else {
            self.any_live()
        };
        if self.is_ghost(t) {
            t = self.n[t as usize][2];
        }
        for _ in 0..max_steps {
            if self.is_ghost(t) {
                return Some(Loc::Outside(t));
            }
            let v = self.v[t as usize];
            let r = (self.next_rand() % 3) as usize;
            let mut next = NONE;
            let mut zero = None;
            for k in 0..3 {
                let i = (k + r) % 3;
                let o = orient(self.p(v[NEXT[i]]), self.p(v[PREV[i]]), q);
                if o < 0.0 {
                    next = self.n[t as usize][i];
                    break;
                }
                if o == 0.0 {
                    zero = Some(i);
                }
            }
            if next != NONE {
                t = next;
                continue;
            }
            for &x in &v {
                if self.p(x) == q {
                    return Some(Loc::OnVertex(x));
                }
            }
            return Some(match zero {
                None => Loc::Inside(t),
                Some(i) => Loc::OnEdge(t, i),
            });
        }
        None
    }

    /// Any live real triangle.
    pub fn any_live(&self) -> u32 {
        (0..self.v.len() as u32)
            .find(|&t| self.alive(t) && !self.is_ghost(t))
            .unwrap_or(0)
    }

    /// Whether `p` lies in the circumcircle of `t` (for a ghost: beyond its hull edge,
    /// or on that edge strictly between its ends).
    #[inline]
    pub fn in_conflict(&self, t: u32, p: P2) -> bool {
        let [a, b, c] = self.v[t as usize];
        let (pa, pb) = (self.p(a), self.p(b));
        if c == GHOST {
            let o = orient(pa, pb, p);
            o > 0.0 || (o == 0.0 && strictly_between(pa, pb, p))
        } else {
            incircle(pa, pb, self.p(c), p) > 0.0
        }
    }

    /// Grows the cavity of point `q` from `seed` (a triangle holding `q`, or a ghost when
    /// `q` is outside the hull), crossing `forced` (a side `q` lies on, constrained or
    /// not) and any unconstrained side into a triangle in conflict. Fills `cav` and
    /// `bnd`; returns false when no valid star-shaped cavity holds even the seed.
    pub fn cavity(&mut self, q: P2, seed: u32, forced: Option<(u32, usize)>) -> bool {
        self.excluded.clear();
        let forced_pair = forced.map(|(t, i)| (t, self.n[t as usize][i]));
        for _attempt in 0..8 {
            self.epoch = self.epoch.wrapping_add(1);
            if self.epoch == 0 {
                self.stamp.iter_mut().for_each(|s| *s = 0);
                self.vstamp.iter_mut().for_each(|s| *s = 0);
                self.epoch = 1;
            }
            let e = self.epoch;
            self.cav.clear();
            self.bnd.clear();
            self.stack.clear();
            self.stamp[seed as usize] = e;
            self.stack.push(seed);
            while let Some(t) = self.stack.pop() {
                self.cav.push(t);
                for i in 0..3 {
                    let nb = self.n[t as usize][i];
                    if self.stamp[nb as usize] == e {
                        continue;
                    }
                    let is_forced = forced_pair
                        .is_some_and(|(a, b)| (a == t && b == nb) || (a == nb && b == t));
                    let blocked = self.is_cons(t, i) && !is_forced;
                    let fenced =
                        self.fence_outside && self.label[nb as usize] == OUTSIDE && !is_forced;
                    let grow = !blocked
                        && !fenced
                        && !self.excluded.contains(&nb)
                        && (is_forced || self.in_conflict(nb, q));
                    if grow {
                        self.stamp[nb as usize] = e;
                        self.stack.push(nb);
                    } else {
                        let (u, w) = self.edge(t, i);
                        self.bnd.push(Bnd {
                            u,
                            w,
                            outer: nb,
                            owner: t,
                            cons: self.is_cons(t, i),
                            label: self.label[t as usize],
                        });
                    }
                }
            }
            match self.check_cavity(q, seed, forced_pair) {
                Ok(()) => return true,
                Err(Some(t)) => self.excluded.push(t),
                Err(None) => return false,
            }
        }
        false
    }

    /// Checks that the cavity is a disk whose every boundary edge `q` sees strictly.
    /// `Err(Some(t))`: exclude `t` and retry; `Err(None)`: give up.
    fn check_cavity(
        &mut self,
        q: P2,
        seed: u32,
        forced: Option<(u32, u32)>,
    ) -> Result<(), Option<u32>> {
        let e = self.epoch;
        let keep = |t: u32| t == seed || forced.is_some_and(|(a, b)| t == a || t == b);
        let mut ghost_starts = 0;
        for k in 0..self.bnd.len() {
            let b = self.bnd[k];
            if self.stamp[b.outer as usize] == e {
                // A constrained edge would end up inside the cavity.
                let t = if keep(b.outer) { b.owner } else { b.outer };
                return Err((!keep(t)).then_some(t));
            }
            if self.constrained
                && b.u < GHOST
                && b.w < GHOST
                && orient(self.p(b.u), self.p(b.w), q) <= 0.0
            {
                return Err((!keep(b.owner)).then_some(b.owner));
            }
            if b.u == GHOST {
                ghost_starts += 1;
                if ghost_starts > 1 {
                    return Err((!keep(b.owner)).then_some(b.owner));
                }
            } else if self.vstamp[b.u as usize] == e {
                return Err((!keep(b.owner)).then_some(b.owner));
            } else {
                self.vstamp[b.u as usize] = e;
            }
        }
        Ok(())
    }

    /// Replaces the cavity by the fan of vertex `p` over its boundary. `split`: the ends
    /// of a constrained edge `p` splits (its halves stay constrained). Returns a new
    /// triangle incident to `p`.
    pub fn commit(&mut self, p: u32, split: Option<(u32, u32)>) -> u32 {
        let k = self.bnd.len();
        let mut ghost_start = NONE;
        let mut made: Vec<(u32, [usize; 3])> = Vec::with_capacity(k);
        let cav = std::mem::take(&mut self.cav);
        let bnd = std::mem::take(&mut self.bnd);
        for &t in &cav {
            self.release(t);
        }
        for b in &bnd {
            // (u, w, p) with the ghost rotated to the third slot; sides opposite p, u, w.
            let (verts, sides) = if b.u == GHOST {
                ([b.w, p, GHOST], [1, 2, 0])
            } else if b.w == GHOST {
                ([p, b.u, GHOST], [0, 1, 2])
            } else {
                ([b.u, b.w, p], [2, 0, 1])
            };
            let t = self.alloc(verts, b.label);
            self.n[t as usize][sides[0]] = b.outer;
            self.point_back(b.outer, b.w, b.u, t);
            self.set_cons(t, sides[0], b.cons);
            if b.u == GHOST {
                ghost_start = t;
            } else {
                self.start_of[b.u as usize] = t;
            }
            made.push((t, sides));
        }
        for (idx, b) in bnd.iter().enumerate() {
            let (t, sides) = made[idx];
            // Side opposite u is (w, p): shared with the triangle whose edge starts at w.
            let nt = if b.w == GHOST {
                ghost_start
            } else {
                self.start_of[b.w as usize]
            };
            self.n[t as usize][sides[1]] = nt;
            // nt's side (p, w).
            let j = self.side_with(nt, p, b.w).unwrap_or(0);
            self.n[nt as usize][j] = t;
            if let Some((a, c)) = split
                && (b.w == a || b.w == c)
            {
                self.set_cons(t, sides[1], true);
                self.set_cons(nt, j, true);
            }
        }
        let first = made.first().map(|m| m.0).unwrap_or(NONE);
        self.cav = cav;
        self.bnd = bnd;
        self.cav.clear();
        self.bnd.clear();
        self.hint = first;
        first
    }

    /// Inserts point `p` (an index into `pts`) located at `loc`, splitting a constrained
    /// edge it lies on. Returns false (and changes nothing) when no cavity is valid.
    pub fn insert_at(&mut self, p: u32, loc: Loc) -> bool {
        let q = self.p(p);
        let (seed, forced) = match loc {
            Loc::Inside(t) | Loc::Outside(t) => (t, None),
            Loc::OnEdge(t, i) => (t, Some((t, i))),
            Loc::OnVertex(_) => return false,
        };
        let split = forced.and_then(|(t, i)| self.is_cons(t, i).then(|| self.edge(t, i)));
        if !self.cavity(q, seed, forced) {
            return false;
        }
        self.commit(p, split);
        true
    }

    /// Checks the structure (tests and debug): neighbours mutual, orientations positive.
    pub fn check(&self) -> Result<(), String> {
        for t in 0..self.v.len() as u32 {
            if !self.alive(t) {
                continue;
            }
            let v = self.v[t as usize];
            if !self.is_ghost(t) && orient(self.p(v[0]), self.p(v[1]), self.p(v[2])) <= 0.0 {
                return Err(format!("triangle {t} {v:?} is not counter-clockwise"));
            }
            for i in 0..3 {
                let nb = self.n[t as usize][i];
                if nb == NONE || !self.alive(nb) {
                    return Err(format!("triangle {t} side {i}: no live neighbour"));
                }
                let (u, w) = self.edge(t, i);
                match self.side_with(nb, w, u) {
                    Some(j) => {
                        if self.n[nb as usize][j] != t {
                            return Err(format!(
                                "triangle {t} side {i}: neighbour {nb} points elsewhere"
                            ));
                        }
                        if self.is_cons(nb, j) != self.is_cons(t, i) {
                            return Err(format!("edge ({u}, {w}): constrained on one side only"));
                        }
                    }
                    None => {
                        return Err(format!(
                            "triangle {t} side {i}: neighbour {nb} lacks edge ({w}, {u})"
                        ));
                    }
                }
            }
        }
        Ok(())
    }
}
