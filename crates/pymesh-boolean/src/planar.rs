//! Exact 2D booleans of polygons (PyMesh's "clipper" engine, its default in 2D).
//!
//! Operands are sets of closed loops; a point is inside operand `k` when the winding
//! number of `k`'s loops around it passes the operand's fill rule (even-odd, non-zero,
//! positive, negative, as in Clipper). The loops' segments are cut at every crossing
//! and touching (crossings are implicit points, kept exact: the line–plane points of
//! `pymesh-predicates` with the plane through the other segment, parallel to z);
//! overlapping collinear pieces merge. The pieces form a planar graph whose faces are
//! found by sorting each vertex's edges by angle (exact orient2d); the faces of one
//! connected piece get their winding numbers by walking across edges from its outer
//! face, and each piece's outer face is joined to the face of the others that contains
//! it by one exact ray (its crossings ordered exactly). The result is every edge with
//! the result on one side only, oriented with the result on its left, chained into
//! contours (outer boundaries counter-clockwise, holes clockwise), without vertices
//! where a contour goes straight on. Only the output rounds: crossing points go to
//! the nearest doubles.
//!
//! Output as a triangle mesh: the contours' constrained Delaunay triangulation, its
//! triangles inside the result (found by flooding from the contours).

use crate::BooleanError;
use crate::boolean::CsgTree;
use crate::bvh::{Aabb, Bvh};
use crate::triangulate::Triangulation;
use crate::union_find::UnionFind;
use pymesh_core::Mesh;
use pymesh_predicates::implicit::{cmp_axis, incircle, orient2d, same_point};
use pymesh_predicates::{Construction, ImplicitPoint, Plane, PointRef};
use std::cmp::Ordering;
use std::collections::HashMap;

/// Which winding numbers are inside (Clipper's fill types).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FillRule {
    EvenOdd,
    NonZero,
    Positive,
    Negative,
}

impl FillRule {
    pub fn inside(self, w: i32) -> bool {
        match self {
            FillRule::EvenOdd => w % 2 != 0,
            FillRule::NonZero => w != 0,
            FillRule::Positive => w > 0,
            FillRule::Negative => w < 0,
        }
    }
}

/// One operand: closed loops over `points` (`#P × 2`); a loop `[a, b, c]` has the
/// edges a→b, b→c, c→a.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Loops {
    pub points: Vec<[f64; 2]>,
    pub loops: Vec<Vec<u32>>,
}

/// The result: contours over `points` (rounded to doubles), each closed, with the
/// result on its left.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Contours {
    pub points: Vec<[f64; 2]>,
    pub contours: Vec<Vec<u32>>,
    /// Of the output points, how many are crossings (not input points).
    pub num_new_points: usize,
    /// Pairs of input segments that cross or touch.
    pub num_intersecting_pairs: usize,
}

impl Contours {
    /// Signed area (shoelace, on the rounded points): holes count negative.
    pub fn area(&self) -> f64 {
        self.contours
            .iter()
            .map(|c| {
                let n = c.len();
                (0..n)
                    .map(|i| {
                        let a = self.points[c[i] as usize];
                        let b = self.points[c[(i + 1) % n] as usize];
                        a[0] * b[1] - a[1] * b[0]
                    })
                    .sum::<f64>()
                    / 2.0
            })
            .sum()
    }
}

/// A fast hash for integer keys, seeded per process (std's SipHash took a tenth of a
/// 2D boolean; a fixed function would let a crafted file make every probe collide).
#[derive(Clone, Copy)]
struct Seeded(u64);

impl std::hash::BuildHasher for Seeded {
    type Hasher = Fold;
    fn build_hasher(&self) -> Fold {
        Fold(self.0)
    }
}

impl Seeded {
    fn new() -> Self {
        use std::hash::BuildHasher;
        Seeded(std::collections::hash_map::RandomState::new().hash_one(0x2d_u64) | 1)
    }
}

/// Multiply-fold over the key's words.
struct Fold(u64);

impl std::hash::Hasher for Fold {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        // Slices of integers arrive as their bytes: eight at a time.
        let mut chunks = bytes.chunks_exact(8);
        for c in &mut chunks {
            let mut w = [0u8; 8];
            w.copy_from_slice(c);
            self.write_u64(u64::from_le_bytes(w));
        }
        for &b in chunks.remainder() {
            self.write_u64(u64::from(b));
        }
    }
    #[inline]
    fn write_u64(&mut self, x: u64) {
        let m = u128::from(self.0 ^ x) * 0x9E37_79B9_7F4A_7C15u128;
        self.0 = (m as u64) ^ ((m >> 64) as u64);
    }
    #[inline]
    fn write_u32(&mut self, x: u32) {
        self.write_u64(u64::from(x));
    }
    #[inline]
    fn write_usize(&mut self, x: usize) {
        self.write_u64(x as u64);
    }
}

type FastMap<K, V> = HashMap<K, V, Seeded>;

/// A point of the arrangement.
enum Pt {
    Explicit([f64; 3]),
    Implicit(Box<ImplicitPoint>),
}

impl Pt {
    fn r(&self) -> PointRef<'_> {
        match self {
            Pt::Explicit(p) => PointRef::Explicit(*p),
            Pt::Implicit(q) => PointRef::Implicit(q),
        }
    }
}

fn lift(p: [f64; 2]) -> [f64; 3] {
    // −0 and +0 are one point.
    [p[0] + 0.0, p[1] + 0.0, 0.0]
}

/// The exact points: input points welded by coordinates, crossings deduplicated.
struct Store {
    pts: Vec<Pt>,
    explicit: FastMap<[u64; 2], u32>,
    /// Rounded coordinates → implicit points that round there.
    implicit: FastMap<[u64; 2], Vec<u32>>,
}

impl Store {
    fn explicit_id(&mut self, p: [f64; 3]) -> u32 {
        let key = [p[0].to_bits(), p[1].to_bits()];
        if let Some(&id) = self.explicit.get(&key) {
            return id;
        }
        let id = self.pts.len() as u32;
        self.pts.push(Pt::Explicit(p));
        self.explicit.insert(key, id);
        id
    }

    fn crossing_id(&mut self, x: ImplicitPoint) -> u32 {
        let r = x.to_f64();
        let r = [r[0] + 0.0, r[1] + 0.0, 0.0];
        if same_point(PointRef::Implicit(&x), PointRef::Explicit(r)) {
            return self.explicit_id(r);
        }
        let key = [r[0].to_bits(), r[1].to_bits()];
        let list = self.implicit.entry(key).or_default();
        for &id in list.iter() {
            if same_point(self.pts[id as usize].r(), PointRef::Implicit(&x)) {
                return id;
            }
        }
        let id = self.pts.len() as u32;
        list.push(id);
        self.pts.push(Pt::Implicit(Box::new(x)));
        id
    }

    fn get(&self, id: u32) -> PointRef<'_> {
        self.pts[id as usize].r()
    }
}

/// An input segment: ends (point ids), its operand, its ends' coordinates.
#[derive(Clone, Copy)]
struct Seg {
    a: u32,
    b: u32,
    operand: u32,
    pa: [f64; 3],
    pb: [f64; 3],
}

/// Where a segment is cut.
enum Cut {
    At(u32),
    Crossing(u32, u32),
}

fn o2(a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> i8 {
    orient2d(
        PointRef::Explicit(a),
        PointRef::Explicit(b),
        PointRef::Explicit(c),
        2,
    )
}

/// Whether `p` (on the line of `a, b`) lies strictly between `a` and `b`.
fn strictly_inside(a: [f64; 3], b: [f64; 3], p: [f64; 3]) -> bool {
    let k = if a[0] != b[0] { 0 } else { 1 };
    let (lo, hi) = if a[k] < b[k] {
        (a[k], b[k])
    } else {
        (b[k], a[k])
    };
    lo < p[k] && p[k] < hi
}

/// The cuts segments `s` and `t` make in each other (indices `i`, `j`).
fn pair_cuts(s: &Seg, t: &Seg, i: u32, j: u32) -> Vec<(u32, Cut)> {
    let mut out = Vec::new();
    let (a, b, c, d) = (s.pa, s.pb, t.pa, t.pb);
    let (oc, od) = (o2(a, b, c), o2(a, b, d));
    if oc == 0 && od == 0 {
        // Collinear: ends of one strictly inside the other cut it.
        for (p, id) in [(c, t.a), (d, t.b)] {
            if strictly_inside(a, b, p) {
                out.push((i, Cut::At(id)));
            }
        }
        for (p, id) in [(a, s.a), (b, s.b)] {
            if strictly_inside(c, d, p) {
                out.push((j, Cut::At(id)));
            }
        }
        return out;
    }
    if oc * od > 0 {
        return out;
    }
    let (oa, ob) = (o2(c, d, a), o2(c, d, b));
    if oa * ob > 0 {
        return out;
    }
    if oc != 0 && od != 0 && oa != 0 && ob != 0 {
        out.push((i, Cut::Crossing(i, j)));
        out.push((j, Cut::Crossing(i, j)));
        return out;
    }
    // Touching: an end of one on the other.
    for (o, p, id) in [(oc, c, t.a), (od, d, t.b)] {
        if o == 0 && strictly_inside(a, b, p) {
            out.push((i, Cut::At(id)));
        }
    }
    for (o, p, id) in [(oa, a, s.a), (ob, b, s.b)] {
        if o == 0 && strictly_inside(c, d, p) {
            out.push((j, Cut::At(id)));
        }
    }
    out
}

/// The cuts of one intersecting pair `(i, j)`, `i < j`: (segment, cut).
type PairCuts = (u32, u32, Vec<(u32, Cut)>);

/// `tree` over `operands` (each with its fill rule), exactly. Errors: internal
/// inconsistencies only (reported, never a wrong result).
pub fn boolean_2d(
    operands: &[&Loops],
    fills: &[FillRule],
    tree: &CsgTree,
) -> Result<Contours, BooleanError> {
    let k = operands.len();
    let hasher = Seeded::new();
    let mut store = Store {
        pts: Vec::new(),
        explicit: HashMap::with_hasher(hasher),
        implicit: HashMap::with_hasher(hasher),
    };
    let mut segs: Vec<Seg> = Vec::new();
    for (op, l) in operands.iter().enumerate() {
        for lp in &l.loops {
            let n = lp.len();
            for e in 0..n {
                let (pa, pb) = (
                    lift(l.points[lp[e] as usize]),
                    lift(l.points[lp[(e + 1) % n] as usize]),
                );
                if pa == pb {
                    continue;
                }
                let (a, b) = (store.explicit_id(pa), store.explicit_id(pb));
                segs.push(Seg {
                    a,
                    b,
                    operand: op as u32,
                    pa,
                    pb,
                });
            }
        }
    }
    // Broad phase: boxes in the plane z = 0.
    let boxes: Vec<Aabb> = segs.iter().map(|s| Aabb::of(&[s.pa, s.pb])).collect();
    let bvh = Bvh::new(boxes);
    let mut found: Vec<PairCuts> = bvh.self_join(&|i, j| {
        let (s, t) = (&segs[i as usize], &segs[j as usize]);
        let cuts = pair_cuts(s, t, i, j);
        (!cuts.is_empty()).then(|| (i.min(j), i.max(j), cuts))
    });
    found.sort_unstable_by_key(|f| (f.0, f.1));
    let num_pairs = found.len();
    let mut cuts: Vec<Vec<u32>> = vec![Vec::new(); segs.len()];
    for (_, _, list) in found {
        let mut crossing = None;
        for (s, cut) in list {
            let id = match cut {
                Cut::At(id) => id,
                Cut::Crossing(i, j) => *crossing.get_or_insert_with(|| {
                    let (si, sj) = (&segs[i as usize], &segs[j as usize]);
                    let x = ImplicitPoint::new(Construction::LinePlane {
                        p: si.pa,
                        q: si.pb,
                        plane: Plane::EdgeAxis([sj.pa, sj.pb], 2),
                    });
                    // A proper crossing of non-parallel segments always exists.
                    x.map(|x| store.crossing_id(x)).unwrap_or(u32::MAX)
                }),
            };
            if id == u32::MAX {
                return Err(BooleanError::Internal("parallel crossing".into()));
            }
            cuts[s as usize].push(id);
        }
    }
    // Pieces: each segment cut in order along it, merged by their ends, with the
    // multiplicity (per operand) of the direction low id → high id.
    let mut edge_of: FastMap<(u32, u32), u32> = HashMap::with_hasher(hasher);
    let mut edges: Vec<(u32, u32)> = Vec::new();
    let mut mult: Vec<i32> = Vec::new();
    let mut support: Vec<u32> = Vec::new();
    for (si, s) in segs.iter().enumerate() {
        let list = &mut cuts[si];
        let axis = if (s.pb[0] - s.pa[0]).abs() >= (s.pb[1] - s.pa[1]).abs() {
            0
        } else {
            1
        };
        let forward = s.pb[axis] > s.pa[axis];
        list.sort_unstable();
        list.dedup();
        list.sort_by(|&x, &y| {
            let o = cmp_axis(store.get(x), store.get(y), axis);
            if forward { o } else { o.reverse() }
        });
        let mut chain = Vec::with_capacity(list.len() + 2);
        chain.push(s.a);
        chain.extend_from_slice(list);
        chain.push(s.b);
        chain.dedup();
        for w in chain.windows(2) {
            let (u, v) = (w[0], w[1]);
            let key = (u.min(v), u.max(v));
            let e = *edge_of.entry(key).or_insert_with(|| {
                edges.push(key);
                mult.extend(std::iter::repeat_n(0, k));
                support.push(si as u32);
                (edges.len() - 1) as u32
            });
            mult[e as usize * k + s.operand as usize] += if u < v { 1 } else { -1 };
        }
    }
    let ne = edges.len();
    let np = store.pts.len();
    // Half-edges 2e (low → high) and 2e + 1, sorted counter-clockwise around their
    // origin, from angle 0.
    let origin = |h: usize| -> u32 {
        let (u, v) = edges[h / 2];
        if h.is_multiple_of(2) { u } else { v }
    };
    let target = |h: usize| -> u32 {
        let (u, v) = edges[h / 2];
        if h.is_multiple_of(2) { v } else { u }
    };
    let mut count = vec![0u32; np + 1];
    for h in 0..2 * ne {
        count[origin(h) as usize + 1] += 1;
    }
    for v in 0..np {
        count[v + 1] += count[v];
    }
    let mut fill = count.clone();
    let mut out_of = vec![0u32; 2 * ne];
    for h in 0..2 * ne {
        let o = origin(h) as usize;
        out_of[fill[o] as usize] = h as u32;
        fill[o] += 1;
    }
    drop(fill);
    let upper = |o: PointRef, p: PointRef| -> bool {
        match cmp_axis(p, o, 1) {
            Ordering::Greater => true,
            Ordering::Less => false,
            Ordering::Equal => cmp_axis(p, o, 0) == Ordering::Greater,
        }
    };
    let mut tie = false;
    for v in 0..np {
        let list = &mut out_of[count[v] as usize..count[v + 1] as usize];
        if list.len() < 2 {
            continue;
        }
        let o = store.get(v as u32);
        list.sort_by(|&x, &y| {
            let (px, py) = (store.get(target(x as usize)), store.get(target(y as usize)));
            let (ux, uy) = (upper(o, px), upper(o, py));
            if ux != uy {
                return if ux {
                    Ordering::Less
                } else {
                    Ordering::Greater
                };
            }
            match orient2d(o, px, py, 2) {
                1 => Ordering::Less,
                -1 => Ordering::Greater,
                _ => {
                    tie |= x != y;
                    x.cmp(&y)
                }
            }
        });
    }
    if tie {
        return Err(BooleanError::Internal(
            "two pieces leave a vertex in one direction".into(),
        ));
    }
    let mut pos = vec![0u32; 2 * ne];
    for v in 0..np {
        for (i, &h) in out_of[count[v] as usize..count[v + 1] as usize]
            .iter()
            .enumerate()
        {
            pos[h as usize] = i as u32;
        }
    }
    // next(h): at h's target, the half-edge just clockwise of h's twin.
    let next = |h: usize| -> usize {
        let t = h ^ 1;
        let v = origin(t) as usize;
        let (s, n) = (count[v] as usize, (count[v + 1] - count[v]) as usize);
        out_of[s + (pos[t] as usize + n - 1) % n] as usize
    };
    let mut face = vec![u32::MAX; 2 * ne];
    let mut nf = 0u32;
    for h0 in 0..2 * ne {
        if face[h0] != u32::MAX {
            continue;
        }
        let mut h = h0;
        while face[h] == u32::MAX {
            face[h] = nf;
            h = next(h);
        }
        nf += 1;
    }
    // Faces unbounded per connected piece, joined to the face that holds it.
    let unbounded = nf;
    let mut faces = UnionFind::new(nf as usize + 1);
    let mut comp = UnionFind::new(np);
    for &(u, v) in &edges {
        comp.union(u, v);
    }
    // Each piece's lexicographically lowest vertex, an input point (the lowest point
    // of a union of segments is an end of one).
    let mut lowest: HashMap<u32, u32> = HashMap::new();
    for v in 0..np as u32 {
        if count[v as usize + 1] == count[v as usize] {
            continue;
        }
        let r = comp.find(v);
        let cur = lowest.entry(r).or_insert(v);
        let (a, b) = (store.get(v), store.get(*cur));
        let less = match cmp_axis(a, b, 0) {
            Ordering::Equal => cmp_axis(a, b, 1) == Ordering::Less,
            o => o == Ordering::Less,
        };
        if less {
            *cur = v;
        }
    }
    let mut pieces: Vec<(u32, u32)> = lowest.into_iter().collect();
    pieces.sort_unstable();
    let comp_of: Vec<u32> = (0..np as u32).map(|v| comp.find(v)).collect();
    let bbox = segs
        .iter()
        .fold(Aabb::EMPTY, |b, s| b.union(&Aabb::of(&[s.pa, s.pb])));
    let reach = 4.0
        * bbox
            .lo
            .iter()
            .chain(&bbox.hi)
            .map(|x| x.abs())
            .fold(1.0f64, f64::max);
    if !(reach * 2.0).is_finite() {
        return Err(BooleanError::OutOfRange(f64::MAX / 16.0));
    }
    let ebox: Vec<Aabb> = edges
        .iter()
        .enumerate()
        .map(|(e, _)| {
            let s = &segs[support[e] as usize];
            Aabb::of(&[s.pa, s.pb])
        })
        .collect();
    let ebvh = Bvh::new(ebox);
    for &(root, v) in &pieces {
        let s = count[v as usize] as usize;
        let n = (count[v as usize + 1] - count[v as usize]) as usize;
        let o = store.get(v);
        let list = &out_of[s..s + n];
        let last_upper = list
            .iter()
            .rposition(|&h| upper(o, store.get(target(h as usize))))
            .unwrap_or(n - 1);
        let outer = face[list[last_upper] as usize];
        let Some(vp) = o.explicit() else {
            return Err(BooleanError::Internal(
                "a piece's lowest vertex is not an input point".into(),
            ));
        };
        let containing = nest(
            &store, &edges, &segs, &support, &ebvh, &comp_of, root, vp, reach,
        )?;
        match containing {
            None => faces.union(outer, unbounded),
            Some(h) => faces.union(outer, face[h]),
        }
    }
    // Winding numbers per face, across edges from the unbounded face.
    let mut members: Vec<Vec<u32>> = vec![Vec::new(); nf as usize + 1];
    for (h, &f) in face.iter().enumerate() {
        let r = faces.find(f);
        members[r as usize].push(h as u32);
    }
    let mut wind: Vec<Option<Vec<i32>>> = vec![None; nf as usize + 1];
    let ur = faces.find(unbounded);
    wind[ur as usize] = Some(vec![0; k]);
    let mut queue = vec![ur];
    while let Some(f) = queue.pop() {
        let wf = wind[f as usize].clone().unwrap_or_default();
        for &h in &members[f as usize].clone() {
            let h = h as usize;
            let g = faces.find(face[h ^ 1]);
            let m = &mult[(h / 2) * k..(h / 2 + 1) * k];
            // Left of low → high is the side a positive multiplicity winds up.
            let sign = if h.is_multiple_of(2) { 1 } else { -1 };
            let wg: Vec<i32> = wf.iter().zip(m).map(|(w, m)| w - sign * m).collect();
            match &wind[g as usize] {
                None => {
                    wind[g as usize] = Some(wg);
                    queue.push(g);
                }
                Some(x) if *x != wg => {
                    return Err(BooleanError::Internal(
                        "inconsistent winding numbers".into(),
                    ));
                }
                _ => {}
            }
        }
    }
    let inside_face: Vec<bool> = (0..=nf)
        .map(|f| {
            let r = faces.find(f);
            let w = wind[r as usize].clone().unwrap_or_else(|| vec![0; k]);
            let flags: Vec<bool> = w.iter().zip(fills).map(|(&w, f)| f.inside(w)).collect();
            tree.inside(&flags)
        })
        .collect();
    let is_out = |h: usize| inside_face[face[h] as usize] && !inside_face[face[h ^ 1] as usize];
    // Contours: from each output half-edge, turn clockwise at its target to the next.
    let mut used = vec![false; 2 * ne];
    let mut contours: Vec<Vec<u32>> = Vec::new();
    for h0 in 0..2 * ne {
        if used[h0] || !is_out(h0) {
            continue;
        }
        let mut c = Vec::new();
        let mut h = h0;
        while !used[h] {
            used[h] = true;
            c.push(origin(h));
            // The next output half-edge leaving h's target, clockwise from the twin.
            let t = h ^ 1;
            let v = origin(t) as usize;
            let (s, n) = (count[v] as usize, (count[v + 1] - count[v]) as usize);
            let mut i = pos[t] as usize;
            let mut found = None;
            for _ in 0..n {
                i = (i + n - 1) % n;
                let cand = out_of[s + i] as usize;
                if is_out(cand) {
                    found = Some(cand);
                    break;
                }
            }
            match found {
                Some(x) => h = x,
                None => {
                    return Err(BooleanError::Internal("an open contour".into()));
                }
            }
        }
        contours.push(c);
    }
    // Vertices where a contour goes straight on (exactly collinear with their
    // neighbours) are dropped, as Clipper does.
    for c in &mut contours {
        let mut out: Vec<u32> = Vec::with_capacity(c.len());
        for &v in c.iter() {
            while out.len() >= 2
                && orient2d(
                    store.get(out[out.len() - 2]),
                    store.get(out[out.len() - 1]),
                    store.get(v),
                    2,
                ) == 0
            {
                out.pop();
            }
            out.push(v);
        }
        // Around the seam: the last and first vertices.
        loop {
            let n = out.len();
            if n < 3 {
                break;
            }
            if orient2d(
                store.get(out[n - 2]),
                store.get(out[n - 1]),
                store.get(out[0]),
                2,
            ) == 0
            {
                out.pop();
            } else if orient2d(
                store.get(out[n - 1]),
                store.get(out[0]),
                store.get(out[1]),
                2,
            ) == 0
            {
                out.remove(0);
            } else {
                break;
            }
        }
        *c = out;
    }
    contours.retain(|c| c.len() >= 3);
    // Output points, numbered by first use, rounded; crossings that round onto one
    // point (closer than an ulp) become one.
    let mut remap = vec![u32::MAX; np];
    let mut by_coords: HashMap<[u64; 2], u32> = HashMap::new();
    let mut points = Vec::new();
    let mut num_new = 0;
    for c in &mut contours {
        for v in c.iter_mut() {
            if remap[*v as usize] == u32::MAX {
                let p = store.get(*v);
                let f = p.to_f64();
                let key = [(f[0] + 0.0).to_bits(), (f[1] + 0.0).to_bits()];
                remap[*v as usize] = *by_coords.entry(key).or_insert_with(|| {
                    if p.explicit().is_none() {
                        num_new += 1;
                    }
                    points.push([f[0] + 0.0, f[1] + 0.0]);
                    (points.len() - 1) as u32
                });
            }
            *v = remap[*v as usize];
        }
        c.dedup();
        while c.len() > 1 && c.first() == c.last() {
            c.pop();
        }
    }
    contours.retain(|c| c.len() >= 3);
    Ok(Contours {
        points,
        contours,
        num_new_points: num_new,
        num_intersecting_pairs: num_pairs,
    })
}

/// The half-edge of another piece whose face holds piece `root` (lowest vertex
/// `v`): the nearest crossing of a ray from `v`; `None` when it meets nothing.
#[allow(clippy::too_many_arguments)]
fn nest(
    store: &Store,
    edges: &[(u32, u32)],
    segs: &[Seg],
    support: &[u32],
    ebvh: &Bvh,
    comp_of: &[u32],
    root: u32,
    v: [f64; 3],
    reach: f64,
) -> Result<Option<usize>, BooleanError> {
    let vr = PointRef::Explicit(v);
    'rays: for k in 0..64 {
        // Leftwards (nothing of the piece is left of v), at irregular slopes.
        let a = std::f64::consts::PI * (1.0 + 0.37 * ((k as f64 * 0.618_034 + 0.1) % 1.0 - 0.5));
        let q = [v[0] + reach * a.cos(), v[1] + reach * a.sin(), 0.0];
        let qr = PointRef::Explicit(q);
        let mut hits: Vec<(usize, ImplicitPoint)> = Vec::new();
        let mut cand = Vec::new();
        ebvh.for_each_on_segment(v, q, |e| cand.push(e));
        cand.sort_unstable();
        for e in cand {
            let (u, w) = edges[e as usize];
            if comp_of[u as usize] == root {
                continue;
            }
            let (pu, pw) = (store.get(u), store.get(w));
            let (ou, ow) = (orient2d(vr, qr, pu, 2), orient2d(vr, qr, pw, 2));
            if ou == 0 || ow == 0 {
                // The ray may pass through a vertex: if it lies on the ray, retry.
                for (o, p) in [(ou, pu), (ow, pw)] {
                    if o == 0 && between(vr, qr, p) {
                        continue 'rays;
                    }
                }
                continue;
            }
            if ou == ow {
                continue;
            }
            let (sv, sq) = (orient2d(pu, pw, vr, 2), orient2d(pu, pw, qr, 2));
            if sv == 0 {
                return Err(BooleanError::Internal("a vertex lies on an edge".into()));
            }
            if sv == sq {
                continue;
            }
            let s = &segs[support[e as usize] as usize];
            let x = ImplicitPoint::new(Construction::LinePlane {
                p: v,
                q,
                plane: Plane::EdgeAxis([s.pa, s.pb], 2),
            })
            .ok_or_else(|| BooleanError::Internal("parallel ray".into()))?;
            // The half-edge that has v on its left: low → high when sv > 0.
            let h = 2 * e as usize + usize::from(sv < 0);
            hits.push((h, x));
        }
        if hits.is_empty() {
            return Ok(None);
        }
        // Nearest to v along the ray (its x decreases away from v).
        let mut best = 0;
        for i in 1..hits.len() {
            match cmp_axis(
                PointRef::Implicit(&hits[i].1),
                PointRef::Implicit(&hits[best].1),
                0,
            ) {
                Ordering::Greater => best = i,
                Ordering::Equal => continue 'rays,
                Ordering::Less => {}
            }
        }
        return Ok(Some(hits[best].0));
    }
    Err(BooleanError::Internal("no non-degenerate ray".into()))
}

/// Whether `p`, on the line of `a, b`, lies on the closed segment `[a, b]`.
fn between(a: PointRef, b: PointRef, p: PointRef) -> bool {
    (0..2).all(|k| {
        let (x, y) = (cmp_axis(a, p, k), cmp_axis(p, b, k));
        x != Ordering::Greater && y != Ordering::Greater
            || x != Ordering::Less && y != Ordering::Less
    })
}

/// The constrained Delaunay triangulation of the result's contours, the triangles
/// inside it kept: a 2D triangle mesh (`#V × 2`, `#F × 3`, counter-clockwise).
pub fn triangulate_contours(c: &Contours) -> Result<Mesh, BooleanError> {
    let mut mesh = Mesh::empty(2);
    mesh.vertex_per_face = 3;
    let n = c.points.len();
    if n < 3 {
        return Ok(mesh);
    }
    let pt = |i: u32| {
        let p = c.points[i as usize];
        PointRef::Explicit([p[0], p[1], 0.0])
    };
    let orient = |a: u32, b: u32, d: u32| orient2d(pt(a), pt(b), pt(d), 2);
    let inc = |a: u32, b: u32, d: u32, e: u32| incircle(pt(a), pt(b), pt(d), pt(e), 2);
    // A first counter-clockwise triangle of distinct points.
    let (a, b) = (0u32, 1u32);
    let Some(d) = (2..n as u32).find(|&d| orient(a, b, d) != 0) else {
        return Ok(mesh);
    };
    let (b, d) = if orient(a, b, d) > 0 { (b, d) } else { (d, b) };
    let err = |e| BooleanError::Internal(format!("triangulating the result: {e:?}"));
    let mut t = Triangulation::new(n, orient, inc, a, b, d).map_err(err)?;
    for p in 0..n as u32 {
        if p != a && p != b && p != d {
            t.insert(p).map_err(err)?;
        }
    }
    let mut directed: HashMap<(u32, u32), ()> = HashMap::new();
    for cont in &c.contours {
        let m = cont.len();
        for i in 0..m {
            let (u, v) = (cont[i], cont[(i + 1) % m]);
            directed.insert((u, v), ());
            t.insert_constraint(u, v).map_err(err)?;
        }
    }
    t.make_delaunay();
    let tris: Vec<[u32; 3]> = t.triangles().collect();
    let mut by_edge: HashMap<(u32, u32), usize> = HashMap::new();
    for (i, tr) in tris.iter().enumerate() {
        for j in 0..3 {
            by_edge.insert((tr[j], tr[(j + 1) % 3]), i);
        }
    }
    let mut label: Vec<Option<bool>> = vec![None; tris.len()];
    let mut stack = Vec::new();
    for (i, tr) in tris.iter().enumerate() {
        for j in 0..3 {
            let (u, v) = (tr[j], tr[(j + 1) % 3]);
            let l = if directed.contains_key(&(u, v)) {
                Some(true)
            } else if directed.contains_key(&(v, u)) {
                Some(false)
            } else {
                None
            };
            if let Some(l) = l
                && label[i].is_none()
            {
                label[i] = Some(l);
                stack.push(i);
            }
        }
    }
    while let Some(i) = stack.pop() {
        let l = label[i];
        let tr = tris[i];
        for j in 0..3 {
            let (u, v) = (tr[j], tr[(j + 1) % 3]);
            if directed.contains_key(&(u, v)) || directed.contains_key(&(v, u)) {
                continue;
            }
            if let Some(&o) = by_edge.get(&(v, u))
                && label[o].is_none()
            {
                label[o] = l;
                stack.push(o);
            }
        }
    }
    mesh.vertices = c.points.iter().flat_map(|p| [p[0], p[1]]).collect();
    for (tr, l) in tris.iter().zip(label) {
        if l == Some(true) {
            mesh.faces.extend_from_slice(tr);
        }
    }
    Ok(mesh)
}

/// Offsets the region of `input` (under `fill`) by `distance` with round joins
/// (Clipper's `jtRound`; negative: inwards): the Minkowski sum with a disk of that
/// radius, or the region less the sum of its boundary with the disk. The disk is a
/// regular polygon inscribed in the circle whose sides stray at most `arc_tolerance`
/// from it (default `|distance|·1e-3`); every edge sweeps a rectangle and every
/// vertex a disk, and one exact boolean joins them. Errors: a distance or tolerance
/// that is not finite.
pub fn offset(
    input: &Loops,
    fill: FillRule,
    distance: f64,
    arc_tolerance: Option<f64>,
) -> Result<Contours, BooleanError> {
    if !distance.is_finite() || arc_tolerance.is_some_and(|t| !t.is_finite() || t <= 0.0) {
        return Err(BooleanError::Internal(
            "offset distance and arc tolerance must be finite (tolerance > 0)".into(),
        ));
    }
    let empty = Loops::default();
    if distance == 0.0 {
        return boolean_2d(
            &[input, &empty],
            &[fill, FillRule::NonZero],
            &CsgTree::Operand(0),
        );
    }
    let r = distance.abs();
    let tol = arc_tolerance.unwrap_or(r * 1e-3).min(r);
    // Sides of the inscribed polygon: its sagitta r(1 − cos(π/n)) ≤ tol.
    let n = ((std::f64::consts::PI / (1.0 - tol / r).clamp(-1.0, 1.0).acos()).ceil() as usize)
        .clamp(8, 4096);
    let circle: Vec<[f64; 2]> = (0..n)
        .map(|i| {
            let t = std::f64::consts::TAU * i as f64 / n as f64;
            [r * t.cos(), r * t.sin()]
        })
        .collect();
    let mut sweep = Loops::default();
    let push = |sweep: &mut Loops, pts: &[[f64; 2]]| {
        let base = sweep.points.len() as u32;
        sweep.points.extend_from_slice(pts);
        sweep.loops.push((base..base + pts.len() as u32).collect());
    };
    for lp in &input.loops {
        let m = lp.len();
        for i in 0..m {
            let a = input.points[lp[i] as usize];
            let b = input.points[lp[(i + 1) % m] as usize];
            let disk: Vec<[f64; 2]> = circle.iter().map(|c| [a[0] + c[0], a[1] + c[1]]).collect();
            push(&mut sweep, &disk);
            let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
            let len = dx.hypot(dy);
            if len == 0.0 {
                continue;
            }
            let (nx, ny) = (-dy / len * r, dx / len * r);
            // Counter-clockwise: a − n, b − n, b + n, a + n.
            push(
                &mut sweep,
                &[
                    [a[0] - nx, a[1] - ny],
                    [b[0] - nx, b[1] - ny],
                    [b[0] + nx, b[1] + ny],
                    [a[0] + nx, a[1] + ny],
                ],
            );
        }
    }
    let tree = if distance > 0.0 {
        CsgTree::Union(vec![CsgTree::Operand(0), CsgTree::Operand(1)])
    } else {
        CsgTree::Difference(Box::new(CsgTree::Operand(0)), Box::new(CsgTree::Operand(1)))
    };
    boolean_2d(&[input, &sweep], &[fill, FillRule::NonZero], &tree)
}
