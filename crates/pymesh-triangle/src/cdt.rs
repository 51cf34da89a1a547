//! Delaunay triangulation of points and insertion of segments (constrained Delaunay).
//!
//! Points go in along a Hilbert curve ([`crate::sort`]), each located by a walk from
//! the last and inserted by its Bowyer–Watson cavity ([`crate::tri`]). A segment is
//! inserted by walking from one end to the other across the triangles it crosses,
//! removing them and re-triangulating the two pseudo-polygons on its sides, each by
//! its Delaunay vertex (Anglada 1997, "An improved incremental algorithm for
//! constructing restricted Delaunay triangulations"). A vertex exactly on the segment
//! splits it; a constrained edge it crosses gets a vertex at the crossing (rounded to
//! doubles, as Triangle does), which splits both.

use std::collections::HashMap;

use crate::TriangleError;
use crate::pred::{P2, incircle, orient};
use crate::tri::{Bnd, GHOST, Loc, NEXT, NONE, PREV, Tri};

/// What the segments of a PSLG became: per constrained edge (key `min << 32 | max`),
/// the input segment it lies on and its signed multiplicity along `min → max` (for
/// winding numbers).
#[derive(Debug, Default, Clone)]
pub struct SegMap {
    pub map: HashMap<u64, SegEdge>,
}

/// One constrained edge's provenance.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SegEdge {
    /// Input segment index (`NONE` for hull edges made constrained).
    pub seg: u32,
    /// Segments along `min → max` minus those along `max → min`.
    pub wind: i32,
}

/// The key of an undirected edge.
#[inline]
pub fn key(a: u32, b: u32) -> u64 {
    let (x, y) = if a < b { (a, b) } else { (b, a) };
    (u64::from(x) << 32) | u64::from(y)
}

impl SegMap {
    /// Records that segment `seg`, directed `a → b`, covers edge `(a, b)`.
    pub fn add(&mut self, a: u32, b: u32, seg: u32) {
        let d = if a < b { 1 } else { -1 };
        let e = self
            .map
            .entry(key(a, b))
            .or_insert(SegEdge { seg, wind: 0 });
        e.wind += d;
    }

    /// Edge `(a, b)` was split at `m`: its halves inherit it.
    pub fn split(&mut self, a: u32, b: u32, m: u32) {
        if let Some(e) = self.map.remove(&key(a, b)) {
            // Orientation along a → b: +1 when the stored min→max is a→b.
            let along = if a < b { e.wind } else { -e.wind };
            for (x, y) in [(a, m), (m, b)] {
                let w = if x < y { along } else { -along };
                self.map.insert(
                    key(x, y),
                    SegEdge {
                        seg: e.seg,
                        wind: w,
                    },
                );
            }
        }
    }

    /// The winding change when crossing edge `u → w` from its left to its right.
    pub fn crossing(&self, u: u32, w: u32) -> i32 {
        self.map.get(&key(u, w)).map_or(0, |e| {
            let along = if u < w { e.wind } else { -e.wind };
            // The left of a counter-clockwise loop is inside: leaving it lowers the number.
            -along
        })
    }
}

/// The Delaunay triangulation of `pts` (duplicates are left out: `dup[i]` gives the
/// vertex an input point merged into, `i` itself otherwise).
///
/// # Errors
/// [`TriangleError::Degenerate`] when fewer than three points are not collinear.
pub fn delaunay(pts: Vec<P2>) -> Result<(Tri, Vec<u32>), TriangleError> {
    let n = pts.len();
    let order = crate::sort::brio_order(&pts);
    let mut tri = Tri::new(pts);
    let mut dup: Vec<u32> = (0..n as u32).collect();
    let Some(&a) = order.first() else {
        return Err(TriangleError::Degenerate("no points".into()));
    };
    let pa = tri.p(a);
    let Some(bi) = order.iter().position(|&i| tri.p(i) != pa) else {
        return Err(TriangleError::Degenerate("all points coincide".into()));
    };
    let b = order[bi];
    let pb = tri.p(b);
    let Some(ci) = order.iter().position(|&i| orient(pa, pb, tri.p(i)) != 0.0) else {
        return Err(TriangleError::Degenerate("all points are collinear".into()));
    };
    let c = order[ci];
    tri.init(a, b, c);
    for &i in &order {
        if i == a || i == b || i == c {
            continue;
        }
        let q = tri.p(i);
        let hint = tri.hint;
        let loc = tri
            .locate(q, hint, usize::MAX)
            .ok_or_else(|| TriangleError::Internal("point location failed".into()))?;
        match loc {
            Loc::OnVertex(v) => dup[i as usize] = v,
            _ => {
                if !tri.insert_at(i, loc) {
                    return Err(TriangleError::Internal(format!("cannot insert point {i}")));
                }
            }
        }
    }
    Ok((tri, dup))
}

/// Whether collinear `x` lies on the ray from `a` towards `b` (exact comparisons).
fn same_direction(a: P2, x: P2, b: P2) -> bool {
    let s = |k: usize| (x[k] > a[k] && b[k] > a[k]) || (x[k] < a[k] && b[k] < a[k]);
    s(0) || s(1)
}

/// How segment `a → b` leaves vertex `a`.
enum Start {
    /// The edge exists: triangle, side.
    Exists(u32, usize),
    /// A vertex lies on the segment.
    Through(u32),
    /// The segment crosses side `.1` of triangle `.0` (whose vertex `.1` is `a`).
    Cross(u32, usize),
}

fn find_start(tri: &Tri, a: u32, b: u32) -> Result<Start, TriangleError> {
    let t0 = tri.vtri[a as usize];
    if t0 == NONE {
        return Err(TriangleError::Internal(format!(
            "vertex {a} is not in the triangulation"
        )));
    }
    let (pa, pb) = (tri.p(a), tri.p(b));
    let mut t = t0;
    for _ in 0..tri.v.len() {
        let v = tri.v[t as usize];
        let i = (0..3)
            .find(|&k| v[k] == a)
            .ok_or_else(|| TriangleError::Internal("vertex star is broken".into()))?;
        let (x, y) = (v[NEXT[i]], v[PREV[i]]);
        if x == b {
            return Ok(Start::Exists(t, PREV[i]));
        }
        if y == b {
            return Ok(Start::Exists(t, NEXT[i]));
        }
        if x != GHOST && y != GHOST {
            let (px, py) = (tri.p(x), tri.p(y));
            let ox = orient(pa, px, pb);
            let oy = orient(pa, py, pb);
            if ox == 0.0 && same_direction(pa, px, pb) {
                return Ok(Start::Through(x));
            }
            if oy == 0.0 && same_direction(pa, py, pb) {
                return Ok(Start::Through(y));
            }
            if ox > 0.0 && oy < 0.0 {
                return Ok(Start::Cross(t, i));
            }
        }
        t = tri.n[t as usize][NEXT[i]];
        if t == t0 {
            break;
        }
    }
    Err(TriangleError::Internal(format!(
        "segment ({a}, {b}) leaves no triangle of its start"
    )))
}

/// The point where segments `a b` and `c d` cross (rounded).
fn crossing_point(a: P2, b: P2, c: P2, d: P2) -> P2 {
    let (rx, ry) = (b[0] - a[0], b[1] - a[1]);
    let (sx, sy) = (d[0] - c[0], d[1] - c[1]);
    let den = rx * sy - ry * sx;
    let t = ((c[0] - a[0]) * sy - (c[1] - a[1]) * sx) / den;
    let t = t.clamp(0.0, 1.0);
    [a[0] + t * rx, a[1] + t * ry]
}

/// Inserts a new vertex at `q` on the constrained side `i` of `t` (or the other side's
/// triangle, wherever the rounded `q` fell), splitting it. Returns the vertex.
pub fn split_edge_at(tri: &mut Tri, segs: &mut SegMap, t: u32, i: usize, q: P2) -> Option<u32> {
    let (u, w) = tri.edge(t, i);
    let nb = tri.n[t as usize][i];
    let j = tri.side_with(nb, w, u)?;
    // Seed on the side the rounded point fell; the cavity check (every boundary edge
    // strictly visible, a simple boundary) makes the fan valid even when the point is
    // not inside the seed (beyond a sliver).
    let (seed, side) = if orient(tri.p(u), tri.p(w), q) >= 0.0 {
        (t, i)
    } else {
        (nb, j)
    };
    if q == tri.p(u) || q == tri.p(w) {
        return None;
    }
    let was_cons = tri.is_cons(t, i);
    let m = tri.add_point(q);
    if !tri.cavity(q, seed, Some((seed, side))) {
        tri.pts.pop();
        tri.vtri.pop();
        return None;
    }
    tri.commit(m, was_cons.then_some((u, w)));
    segs.split(u, w, m);
    Some(m)
}

/// Constrains segment `a → b` (input segment `seg`). Returns the number of crossings
/// with earlier segments (each made a vertex).
pub fn insert_segment(
    tri: &mut Tri,
    segs: &mut SegMap,
    a: u32,
    b: u32,
    seg: u32,
    new_vertices: &mut Vec<u32>,
) -> Result<usize, TriangleError> {
    tri.constrained = true;
    let mut crossings = 0;
    let mut work = vec![(a, b)];
    let mut guard = 0usize;
    while let Some((a, b)) = work.pop() {
        guard += 1;
        if guard > 4 * tri.pts.len() + 1000 {
            return Err(TriangleError::Internal(
                "segment insertion does not end".into(),
            ));
        }
        if a == b {
            continue;
        }
        match find_start(tri, a, b)? {
            Start::Exists(t, i) => {
                tri.constrain(t, i, true);
                segs.add(a, b, seg);
            }
            Start::Through(c) => {
                work.push((c, b));
                work.push((a, c));
            }
            Start::Cross(t0, i0) => match cross(tri, segs, a, b, seg, t0, i0, new_vertices)? {
                Crossed::Done(e) => {
                    if e != b {
                        work.push((e, b));
                    }
                }
                Crossed::Split(m) => {
                    crossings += 1;
                    work.push((m, b));
                    work.push((a, m));
                }
            },
        }
    }
    Ok(crossings)
}

enum Crossed {
    /// Segment `a → e` is in (e = b, or a vertex on the segment).
    Done(u32),
    /// A constrained edge crossed the segment; vertex `.0` was made at the crossing.
    Split(u32),
}

#[allow(clippy::too_many_arguments)]
fn cross(
    tri: &mut Tri,
    segs: &mut SegMap,
    a: u32,
    b: u32,
    seg: u32,
    t0: u32,
    i0: usize,
    new_vertices: &mut Vec<u32>,
) -> Result<Crossed, TriangleError> {
    let (pa, pb) = (tri.p(a), tri.p(b));
    let (mut r, mut l) = tri.edge(t0, i0);
    let mut left = vec![l];
    let mut right = vec![r];
    let mut crossed = vec![t0];
    let (mut t, mut side) = (t0, i0);
    let end;
    loop {
        if tri.is_cons(t, side) {
            let q = crossing_point(pa, pb, tri.p(r), tri.p(l));
            let m = split_edge_at(tri, segs, t, side, q).ok_or_else(|| {
                TriangleError::Internal(format!(
                    "segment {seg} crosses a segment at a point that cannot be placed"
                ))
            })?;
            new_vertices.push(m);
            return Ok(Crossed::Split(m));
        }
        let nb = tri.n[t as usize][side];
        if tri.is_ghost(nb) {
            return Err(TriangleError::Internal(format!(
                "segment {seg} leaves the hull"
            )));
        }
        crossed.push(nb);
        let v = tri.v[nb as usize];
        let z = v.into_iter().find(|&x| x != l && x != r).unwrap_or(NONE);
        if z == b {
            end = b;
            break;
        }
        let o = orient(pa, pb, tri.p(z));
        if o == 0.0 {
            end = z;
            break;
        }
        if o > 0.0 {
            left.push(z);
            side = tri
                .side_with(nb, r, z)
                .ok_or_else(|| TriangleError::Internal("walk".into()))?;
            l = z;
        } else {
            right.push(z);
            side = tri
                .side_with(nb, z, l)
                .ok_or_else(|| TriangleError::Internal("walk".into()))?;
            r = z;
        }
        t = nb;
    }
    // The region's boundary, and the new triangles.
    crossed.sort_unstable();
    crossed.dedup();
    let mut bnd = Vec::new();
    for &t in &crossed {
        for i in 0..3 {
            let nb = tri.n[t as usize][i];
            if crossed.binary_search(&nb).is_err() {
                let (u, w) = tri.edge(t, i);
                bnd.push(Bnd {
                    u,
                    w,
                    outer: nb,
                    owner: t,
                    cons: tri.is_cons(t, i),
                    label: tri.label[t as usize],
                });
            }
        }
    }
    let label = tri.label[t0 as usize];
    let mut faces = Vec::new();
    pseudo_polygon(tri, a, end, &left, &mut faces);
    right.reverse();
    pseudo_polygon(tri, end, a, &right, &mut faces);
    for &t in &crossed {
        tri.release(t);
    }
    let made: Vec<u32> = faces.iter().map(|&f| tri.alloc(f, label)).collect();
    link(tri, &made, &bnd)?;
    // Constrain a → end.
    let t = tri.vtri[a as usize];
    let ts = made.iter().copied().chain([t]);
    for s in ts {
        if let Some(i) = tri
            .side_with(s, a, end)
            .or_else(|| tri.side_with(s, end, a))
        {
            tri.constrain(s, i, true);
            break;
        }
    }
    segs.add(a, end, seg);
    tri.hint = made[0];
    Ok(Crossed::Done(end))
}

/// Triangulates the pseudo-polygon `a → b` plus `chain` (its vertices from `a` to `b`,
/// all left of `a → b`) by Delaunay vertices; appends counter-clockwise faces.
fn pseudo_polygon(tri: &Tri, a: u32, b: u32, chain: &[u32], out: &mut Vec<[u32; 3]>) {
    let mut stack = vec![(a, b, 0usize, chain.len())];
    while let Some((a, b, lo, hi)) = stack.pop() {
        if lo >= hi {
            continue;
        }
        let (pa, pb) = (tri.p(a), tri.p(b));
        let mut ci = lo;
        for i in lo + 1..hi {
            if incircle(pa, pb, tri.p(chain[ci]), tri.p(chain[i])) > 0.0 {
                ci = i;
            }
        }
        let c = chain[ci];
        out.push([a, b, c]);
        stack.push((a, c, lo, ci));
        stack.push((c, b, ci + 1, hi));
    }
}

/// Links new triangles `made` to each other and to the region's boundary `bnd`
/// (half-edges oriented as in the triangles they came from).
pub fn link(tri: &mut Tri, made: &[u32], bnd: &[Bnd]) -> Result<(), TriangleError> {
    let dkey = |u: u32, w: u32| (u64::from(u) << 32) | u64::from(w);
    let mut hs: Vec<(u64, u32, usize)> = Vec::with_capacity(made.len() * 3);
    for &t in made {
        for i in 0..3 {
            let (u, w) = tri.edge(t, i);
            hs.push((dkey(u, w), t, i));
        }
    }
    hs.sort_unstable();
    let mut bs: Vec<(u64, usize)> = bnd
        .iter()
        .enumerate()
        .map(|(k, b)| (dkey(b.u, b.w), k))
        .collect();
    bs.sort_unstable();
    for &(k, t, i) in &hs {
        let (u, w) = ((k >> 32) as u32, k as u32);
        if let Ok(j) = hs.binary_search_by_key(&dkey(w, u), |h| h.0) {
            tri.n[t as usize][i] = hs[j].1;
        } else if let Ok(j) = bs.binary_search_by_key(&k, |b| b.0) {
            let b = bnd[bs[j].1];
            tri.n[t as usize][i] = b.outer;
            tri.set_cons(t, i, b.cons);
            if let Some(s) = tri.side_with(b.outer, w, u) {
                tri.n[b.outer as usize][s] = t;
            }
        } else {
            return Err(TriangleError::Internal(format!(
                "edge ({u}, {w}) has no twin"
            )));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lcg(seed: &mut u64) -> f64 {
        *seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (*seed >> 11) as f64 / (1u64 << 53) as f64
    }

    fn is_delaunay(tri: &Tri) -> bool {
        for t in 0..tri.v.len() as u32 {
            if !tri.alive(t) || tri.is_ghost(t) {
                continue;
            }
            let [a, b, c] = tri.v[t as usize];
            for i in 0..3 {
                let nb = tri.n[t as usize][i];
                if tri.is_ghost(nb) || tri.is_cons(t, i) {
                    continue;
                }
                let (u, w) = tri.edge(t, i);
                let z = tri.v[nb as usize]
                    .into_iter()
                    .find(|&x| x != u && x != w)
                    .unwrap();
                if incircle(tri.p(a), tri.p(b), tri.p(c), tri.p(z)) > 0.0 {
                    return false;
                }
            }
        }
        true
    }

    #[test]
    fn random_points_give_a_delaunay_triangulation() {
        let mut s = 7;
        let pts: Vec<P2> = (0..2000).map(|_| [lcg(&mut s), lcg(&mut s)]).collect();
        let (tri, _) = delaunay(pts).unwrap();
        tri.check().unwrap();
        assert!(is_delaunay(&tri));
        let real = (0..tri.v.len() as u32)
            .filter(|&t| tri.alive(t) && !tri.is_ghost(t))
            .count();
        let ghosts = tri.num_live() - real;
        // Euler: 2n - 2 - h triangles for h hull vertices.
        assert_eq!(real, 2 * 2000 - 2 - ghosts);
    }

    #[test]
    fn grid_points_with_duplicates_and_collinear_rows() {
        let mut pts = Vec::new();
        for i in 0..20 {
            for j in 0..20 {
                pts.push([f64::from(i), f64::from(j)]);
            }
        }
        pts.push([3.0, 4.0]);
        let (tri, dup) = delaunay(pts).unwrap();
        tri.check().unwrap();
        assert!(is_delaunay(&tri));
        assert_eq!(dup[400], 3 * 20 + 4);
    }

    #[test]
    fn segments_are_inserted_and_crossings_split() {
        let mut s = 3;
        let mut pts: Vec<P2> = (0..500).map(|_| [lcg(&mut s), lcg(&mut s)]).collect();
        pts.extend([[0.0, 0.0], [1.0, 1.0], [0.0, 1.0], [1.0, 0.0]]);
        let (mut tri, _) = delaunay(pts).unwrap();
        let mut segs = SegMap::default();
        let mut made = Vec::new();
        insert_segment(&mut tri, &mut segs, 500, 501, 0, &mut made).unwrap();
        let k = insert_segment(&mut tri, &mut segs, 502, 503, 1, &mut made).unwrap();
        assert_eq!(k, 1);
        tri.check().unwrap();
        assert!(is_delaunay(&tri));
    }
}
