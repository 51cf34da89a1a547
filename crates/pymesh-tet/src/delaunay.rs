//! 3D Delaunay tetrahedralization: incremental Bowyer–Watson insertion (Bowyer 1981,
//! Watson 1981) in a BRIO of Hilbert-sorted points, every decision an exact predicate
//! with symbolic perturbation (see [`crate::pred`]).
//!
//! Representation: compact arrays. Tet `t` has vertices `tets[t]` (positively oriented:
//! det(v1 − v0, v2 − v0, v3 − v0) > 0) and, across face `i` (the face opposite vertex
//! `i`), the neighbour `adj[t][i] = 4 · n + j` where `j` is the same face's index in tet
//! `n`. The convex hull is closed by "ghost" tets that join each hull face to a vertex at
//! infinity ([`INF`]), so every face has two tets and insertion outside the hull is the
//! same operation as inside.
//!
//! Insertion of `p`: a visibility walk from the last new tet finds a tet in conflict with
//! `p` (its circumsphere contains `p`); a breadth-first search collects the connected
//! conflict region (the cavity, star-shaped from `p`); each cavity boundary face is joined
//! to `p`. A tet with vertex `i` replaced by `p` stays positive exactly when `p` is on
//! vertex `i`'s side of the face, which holds for every boundary face of a star-shaped
//! cavity, so new tets need no reorientation. New tets are linked to one another through
//! a small hash of their shared edges.

use crate::pred::Kernel;
use crate::sort::brio_order;

/// The vertex at infinity of ghost tets.
pub const INF: u32 = u32::MAX;
/// `tets[t][0]` of a freed slot.
const DEAD: u32 = u32::MAX - 1;

/// Why a point set has no tetrahedralization.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum DelaunayError {
    /// Fewer than four distinct points, or all of them on one line or plane.
    #[error("no tetrahedralization: {0}")]
    Degenerate(&'static str),
    /// A coordinate is NaN or infinite (the point's index).
    #[error("point {0} has a NaN or infinite coordinate")]
    NonFinite(usize),
}

/// One tet: its vertices and, across each face, `4 · neighbour + face` (one half cache
/// line, so a visit costs one miss).
#[derive(Clone, Copy, Debug)]
#[repr(C, align(32))]
struct Cell {
    v: [u32; 4],
    n: [u32; 4],
}

/// For a new tet with `p` at position `apex`: for each face `j ≠ apex`, the positions of
/// the edge that face shares with another new tet (the face minus `p`).
const EDGE: [[(u8, u8); 4]; 4] = {
    let mut t = [[(0u8, 0u8); 4]; 4];
    let mut apex = 0;
    while apex < 4 {
        let mut j = 0;
        while j < 4 {
            let mut e = [0u8; 2];
            let mut n = 0;
            let mut m = 0;
            while m < 4 {
                if m != apex && m != j {
                    if n < 2 {
                        e[n] = m as u8;
                    }
                    n += 1;
                }
                m += 1;
            }
            t[apex][j] = (e[0], e[1]);
            j += 1;
        }
        apex += 1;
    }
    t
};

/// A Delaunay tetrahedralization under construction (and its result).
pub struct Delaunay {
    /// The distinct points in insertion order (the indices of the tets).
    k: Kernel,
    /// For each kernel point: its index in the input.
    pub vertex_id: Vec<u32>,
    /// For each input point: the representative it duplicates (itself when unique).
    pub representative: Vec<u32>,
    cells: Vec<Cell>,
    /// Per slot: `2 · stamp` in the current cavity, `2 · stamp + 1` tested outside it.
    mark: Vec<u32>,
    stamp: u32,
    free: Vec<u32>,
    hint: u32,
    /// A pseudo-random face order for the walk (a fixed-seed generator).
    rng: u32,
    // Scratch buffers reused across insertions.
    stack: Vec<u32>,
    cavity: Vec<u32>,
    /// Cavity boundary: (outer neighbour reference, new tet's vertices, face index).
    boundary: Vec<(u32, [u32; 4], u8)>,
    table: Vec<(u64, u32)>,
    used: Vec<usize>,
}

#[inline(always)]
fn edge_key(a: u32, b: u32) -> u64 {
    let (a, b) = if a < b { (a, b) } else { (b, a) };
    (u64::from(a) << 32) | u64::from(b)
}

#[inline(always)]
fn is_ghost(t: [u32; 4]) -> bool {
    t.contains(&INF)
}

impl Delaunay {
    /// The Delaunay tetrahedralization of `points` (#P × 3). Duplicated points are
    /// inserted once (see [`Delaunay::representative`]).
    ///
    /// # Errors
    /// [`DelaunayError::NonFinite`] for a NaN or infinite coordinate;
    /// [`DelaunayError::Degenerate`] when fewer than four distinct points exist or all are
    /// collinear or coplanar.
    pub fn new(points: &[[f64; 3]]) -> Result<Self, DelaunayError> {
        if let Some(i) = points.iter().position(|p| p.iter().any(|x| !x.is_finite())) {
            return Err(DelaunayError::NonFinite(i));
        }
        // Duplicates: sort lexicographically (−0 as 0), keep the smallest index of a run.
        let key = |i: u32| points[i as usize].map(|x| x + 0.0);
        let mut by_pos: Vec<u32> = (0..points.len() as u32).collect();
        by_pos.sort_unstable_by(|&a, &b| {
            let (p, q) = (key(a), key(b));
            p[0].total_cmp(&q[0])
                .then(p[1].total_cmp(&q[1]))
                .then(p[2].total_cmp(&q[2]))
                .then(a.cmp(&b))
        });
        let mut representative: Vec<u32> = (0..points.len() as u32).collect();
        let mut unique = Vec::with_capacity(points.len());
        for (w, &i) in by_pos.iter().enumerate() {
            if w > 0 {
                let r = representative[by_pos[w - 1] as usize];
                if key(i) == key(r) {
                    representative[i as usize] = r;
                    continue;
                }
            }
            unique.push(i);
        }
        unique.sort_unstable();
        let order = brio_order(points, &unique);
        // Points are copied in insertion order: consecutive insertions touch nearby
        // memory, and the perturbation order is the insertion order.
        let k = Kernel::new(order.iter().map(|&i| points[i as usize]).collect());
        let n = order.len() as u32;
        let mut d = Delaunay {
            k,
            vertex_id: order,
            representative,
            cells: Vec::new(),
            mark: Vec::new(),
            stamp: 0,
            free: Vec::new(),
            hint: 0,
            rng: 0x1234_5677,
            stack: Vec::new(),
            cavity: Vec::new(),
            boundary: Vec::new(),
            table: vec![(u64::MAX, 0); 256],
            used: Vec::new(),
        };
        let first = d.initial_tet(n)?;
        let cap = n as usize * 7 + 16;
        d.cells.reserve(cap);
        d.mark.reserve(cap);
        for p in 0..n {
            if !first.contains(&p) {
                d.insert(p);
            }
        }
        Ok(d)
    }

    /// The first tet: the first point, the next one distinct from it, the next not on
    /// their line and the next not on their plane; with its four ghosts.
    fn initial_tet(&mut self, n: u32) -> Result<[u32; 4], DelaunayError> {
        let k = &self.k;
        if n == 0 {
            return Err(DelaunayError::Degenerate("no points"));
        }
        if n == 1 {
            return Err(DelaunayError::Degenerate("only one distinct point"));
        }
        let (pa, pb) = (k.p(0), k.p(1));
        let Some(c) = (2..n).find(|&c| !pymesh_predicates::collinear3d(pa, pb, k.p(c))) else {
            return Err(DelaunayError::Degenerate("all points lie on one line"));
        };
        let Some(d) = (2..n).find(|&d| k.orient(pa, pb, k.p(c), k.p(d)) != 0) else {
            return Err(DelaunayError::Degenerate("all points lie in one plane"));
        };
        let t = if k.orient(pa, pb, k.p(c), k.p(d)) > 0 {
            [0, 1, c, d]
        } else {
            [1, 0, c, d]
        };
        self.push(t);
        // Ghost i: the face opposite vertex i seen from outside (two vertices swapped,
        // so replacing INF by an outside point gives a positive tet).
        for i in 0..4 {
            let mut g = t;
            g[i] = INF;
            let o: Vec<usize> = (0..4).filter(|&j| j != i).collect();
            g.swap(o[0], o[1]);
            let s = self.push(g);
            self.cells[0].n[i] = 4 * s + i as u32;
            self.cells[s as usize].n[i] = i as u32;
        }
        // Ghosts share the faces that contain INF: match them by their finite edge.
        for s in 1..5u32 {
            self.link_around(s, s as usize - 1);
        }
        self.clear_table();
        self.hint = 0;
        Ok(t)
    }

    fn push(&mut self, v: [u32; 4]) -> u32 {
        self.cells.push(Cell { v, n: [0; 4] });
        self.mark.push(0);
        self.cells.len() as u32 - 1
    }

    /// Link the faces of new tet `s` that contain its vertex at position `apex` to the
    /// other new tets, through a hash of the edges they share.
    #[inline(always)]
    fn link_around(&mut self, s: u32, apex: usize) {
        let v = self.cells[s as usize].v;
        let mask = self.table.len() - 1;
        for (j, &(kk, ll)) in EDGE[apex].iter().enumerate() {
            if j == apex {
                continue;
            }
            let key = edge_key(v[kk as usize], v[ll as usize]);
            let mut h = (key.wrapping_mul(0x9e37_79b9_7f4a_7c15) >> 48) as usize & mask;
            loop {
                let (k2, val) = self.table[h];
                if k2 == key {
                    // The mate: link both ways; the entry cannot match again (each edge
                    // of the cavity boundary is in exactly two faces).
                    self.cells[s as usize].n[j] = val;
                    self.cells[(val >> 2) as usize].n[(val & 3) as usize] = 4 * s + j as u32;
                    self.table[h].0 = u64::MAX - 1;
                    break;
                }
                if k2 == u64::MAX {
                    self.table[h] = (key, 4 * s + j as u32);
                    self.used.push(h);
                    break;
                }
                h = (h + 1) & mask;
            }
        }
    }

    fn clear_table(&mut self) {
        for &h in &self.used {
            self.table[h] = (u64::MAX, 0);
        }
        self.used.clear();
    }

    /// The tet `t` with vertex position `i` replaced by point `p`: its orientation.
    #[inline(always)]
    fn orient_with(&self, t: [u32; 4], i: usize, p: [f64; 3]) -> i8 {
        let k = &self.k;
        let q = |m: usize| if m == i { p } else { k.p(t[m]) };
        k.orient(q(0), q(1), q(2), q(3))
    }

    /// Whether tet slot `s` is in conflict with point `p`.
    #[inline(always)]
    fn in_conflict(&self, s: u32, p: u32, pp: [f64; 3]) -> bool {
        let t = self.cells[s as usize].v;
        if is_ghost(t) {
            let i = t.iter().position(|&v| v == INF).unwrap_or(3);
            // A ghost conflicts when p is strictly outside its hull face, or on the
            // face's plane and inside the finite neighbour's circumsphere (the ghost's
            // "sphere" is the half-space closed by the face's circumcircle).
            match self.orient_with(t, i, pp) {
                1 => true,
                -1 => false,
                _ => {
                    let n = self.cells[s as usize].n[i] >> 2;
                    self.k.insphere_sos(self.cells[n as usize].v, p) > 0
                }
            }
        } else {
            self.k.insphere_sos(t, p) > 0
        }
    }

    #[inline(always)]
    fn next_rand(&mut self) -> u32 {
        self.rng ^= self.rng << 13;
        self.rng ^= self.rng >> 17;
        self.rng ^= self.rng << 5;
        self.rng
    }

    /// A tet in conflict with `p`: a visibility walk from the hint (Devillers, Pion &
    /// Teillaud 2002 show it terminates on Delaunay triangulations; the random face
    /// order keeps it from zig-zagging).
    fn locate(&mut self, pp: [f64; 3]) -> u32 {
        let mut t = self.hint;
        let mut from = 4usize;
        loop {
            let v = self.cells[t as usize].v;
            if is_ghost(v) {
                // Stepped through a hull face that p is strictly outside of.
                return t;
            }
            let r = (self.next_rand() >> 7) as usize;
            let mut next = 4;
            for m in 0..4 {
                let i = (r + m) & 3;
                if i != from && self.orient_with(v, i, pp) < 0 {
                    next = i;
                    break;
                }
            }
            if next == 4 {
                return t;
            }
            let a = self.cells[t as usize].n[next];
            t = a >> 2;
            from = (a & 3) as usize;
        }
    }

    /// Insert point `p` (not yet a vertex, distinct from every vertex).
    fn insert(&mut self, p: u32) {
        let pp = self.k.p(p);
        let start = self.locate(pp);
        self.stamp += 1;
        let (inside, outside) = (2 * self.stamp, 2 * self.stamp + 1);
        self.cavity.clear();
        self.boundary.clear();
        self.mark[start as usize] = inside;
        self.cavity.push(start);
        self.stack.push(start);
        while let Some(t) = self.stack.pop() {
            let c = self.cells[t as usize];
            for i in 0..4 {
                let n = c.n[i] >> 2;
                let m = self.mark[n as usize];
                if m == inside {
                    continue;
                }
                if m != outside {
                    if self.in_conflict(n, p, pp) {
                        self.mark[n as usize] = inside;
                        self.cavity.push(n);
                        self.stack.push(n);
                        continue;
                    }
                    self.mark[n as usize] = outside;
                }
                // Boundary face: the new tet is this one with vertex i replaced by p.
                let mut v = c.v;
                v[i] = p;
                self.boundary.push((c.n[i], v, i as u8));
            }
        }
        let nb = self.boundary.len();
        if self.table.len() < 4 * nb {
            self.table = vec![(u64::MAX, 0); (4 * nb).next_power_of_two()];
            self.used.clear();
        }
        // Slots: the cavity's, then freed ones, then fresh ones.
        let nc = self.cavity.len();
        for b in 0..nb {
            let (outer, v, i) = self.boundary[b];
            let s = if b < nc {
                self.cavity[b]
            } else if let Some(f) = self.free.pop() {
                f
            } else {
                self.push(v)
            };
            let i = i as usize;
            let cell = &mut self.cells[s as usize];
            cell.v = v;
            cell.n[i] = outer;
            self.mark[s as usize] = 0;
            self.cells[(outer >> 2) as usize].n[(outer & 3) as usize] = 4 * s + i as u32;
            self.link_around(s, i);
            if b == 0 || !is_ghost(v) {
                self.hint = s;
            }
        }
        for b in nb..nc {
            let s = self.cavity[b];
            self.cells[s as usize].v[0] = DEAD;
            self.free.push(s);
        }
        self.clear_table();
    }

    /// Number of tet slots (alive or freed); the range of [`Delaunay::cell`].
    pub fn num_slots(&self) -> usize {
        self.cells.len()
    }

    /// Slot `s`: `None` when freed, else its vertices (kernel indices, [`INF`] in ghosts)
    /// and neighbour references `4 · tet + face`.
    pub fn cell(&self, s: usize) -> Option<([u32; 4], [u32; 4])> {
        let c = self.cells[s];
        (c.v[0] != DEAD).then_some((c.v, c.n))
    }

    /// The finite tets, #T × 4 input point indices, positively oriented, in slot order.
    pub fn finite_tets(&self) -> Vec<[u32; 4]> {
        self.cells
            .iter()
            .filter(|c| c.v[0] != DEAD && !is_ghost(c.v))
            .map(|c| c.v.map(|v| self.vertex_id[v as usize]))
            .collect()
    }

    /// The convex hull's faces, #F × 3 input point indices, oriented outward.
    pub fn hull_faces(&self) -> Vec<[u32; 3]> {
        let mut out = Vec::new();
        for c in &self.cells {
            if c.v[0] == DEAD {
                continue;
            }
            if let Some(i) = c.v.iter().position(|&v| v == INF) {
                let n = c.n[i];
                let nt = self.cells[(n >> 2) as usize].v;
                out.push(face_of(nt, (n & 3) as usize).map(|v| self.vertex_id[v as usize]));
            }
        }
        out
    }

    /// The kernel: the points in insertion order, the indices of [`Delaunay::cell`].
    pub fn kernel(&self) -> &Kernel {
        &self.k
    }
}

/// Face `i` of a positively oriented tet `t`, ordered so that its normal points away
/// from vertex `i` (outward).
pub fn face_of(t: [u32; 4], i: usize) -> [u32; 3] {
    match i {
        0 => [t[1], t[2], t[3]],
        1 => [t[0], t[3], t[2]],
        2 => [t[0], t[1], t[3]],
        _ => [t[0], t[2], t[1]],
    }
}
