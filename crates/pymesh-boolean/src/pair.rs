//! The narrow phase: how two triangles meet, decided exactly.
//!
//! Two non-degenerate triangles either miss each other, touch only at the vertices or
//! the edge they share (not an intersection, as in PyMesh), overlap in a common plane
//! (`Coplanar`), or meet in a point or a segment of the line where their planes cross.
//! The ends of that segment are input vertices or edge–plane crossings ([`Pt`]); they
//! are found and ordered along the line with exact predicates (Guigue & Devillers 2003
//! for the case analysis; the comparisons along the line are exact on implicit points).

use pymesh_predicates::implicit::cmp_axis;
use pymesh_predicates::{
    Construction, ImplicitPoint, Interval, Plane, PointRef, orient2d, orient3d,
};
use std::cmp::Ordering;

/// A point where two triangles meet, by construction.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Pt {
    /// An input vertex.
    Vertex(u32),
    /// Where edge `(a, b)` (`a < b`) crosses the plane of face `f`, strictly inside
    /// the edge.
    EdgeFace(u32, u32, u32),
}

/// How two triangles meet.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Contact {
    /// Disjoint, or touching only at shared vertices or along their shared edge.
    None,
    /// In one plane, with closures that share more than their shared vertices/edge.
    Coplanar,
    /// In different planes, meeting in one point.
    Point(Pt),
    /// In different planes, meeting in a segment.
    Segment(Pt, Pt),
}

/// Vertex positions and triangles, indexed by vertex and face id.
#[derive(Clone, Copy)]
pub struct Soup<'a> {
    pub points: &'a [[f64; 3]],
    pub faces: &'a [[u32; 3]],
}

impl<'a> Soup<'a> {
    #[inline]
    pub fn p(&self, v: u32) -> [f64; 3] {
        self.points[v as usize]
    }

    #[inline]
    pub fn corners(&self, f: u32) -> [[f64; 3]; 3] {
        self.faces[f as usize].map(|v| self.p(v))
    }

    /// The plane of face `f`.
    pub fn plane(&self, f: u32) -> Plane {
        Plane::Triangle(self.corners(f))
    }

    /// Side of vertex `v` with respect to the plane of face `f`.
    #[inline]
    pub fn side(&self, f: u32, v: u32) -> i8 {
        let [a, b, c] = self.corners(f);
        orient3d(a, b, c, self.p(v))
    }

    /// The implicit point of a [`Pt::EdgeFace`], or the explicit one of a vertex.
    pub fn make(&self, pt: Pt) -> Made {
        match pt {
            Pt::Vertex(v) => Made::Explicit(self.p(v)),
            Pt::EdgeFace(a, b, f) => Made::Implicit(Box::new(
                ImplicitPoint::new(Construction::LinePlane {
                    p: self.p(a),
                    q: self.p(b),
                    plane: self.plane(f),
                })
                // The edge's ends lie strictly on both sides: the line is not parallel.
                .expect("an edge crossing a plane meets it"),
            )),
        }
    }
}

/// A point made from a [`Pt`].
pub enum Made {
    Explicit([f64; 3]),
    Implicit(Box<ImplicitPoint>),
}

impl Made {
    pub fn as_ref(&self) -> PointRef<'_> {
        match self {
            Made::Explicit(p) => PointRef::Explicit(*p),
            Made::Implicit(q) => PointRef::Implicit(q),
        }
    }
}

/// The coordinate axis dropped to project face `f` to 2D without flattening it: one
/// where the normal's component is exactly non-zero (the largest, when the float
/// estimate can tell).
pub fn drop_axis(corners: [[f64; 3]; 3]) -> usize {
    let [a, b, c] = corners;
    let (u, v) = (
        [0, 1, 2].map(|k| b[k] - a[k]),
        [0, 1, 2].map(|k| c[k] - a[k]),
    );
    let n = [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ];
    let mut axes = [0usize, 1, 2];
    axes.sort_by(|&i, &j| n[j].abs().total_cmp(&n[i].abs()));
    for k in axes {
        if project_orient(corners, k) != 0 {
            return k;
        }
    }
    axes[0]
}

/// Orientation of the triangle projected along axis `drop` (coordinates
/// `(drop + 1) % 3, (drop + 2) % 3`): the sign of the normal's component `drop`.
#[inline]
pub fn project_orient(t: [[f64; 3]; 3], drop: usize) -> i8 {
    let (i, j) = ((drop + 1) % 3, (drop + 2) % 3);
    orient2d([t[0][i], t[0][j]], [t[1][i], t[1][j]], [t[2][i], t[2][j]])
}

#[inline]
fn proj(p: [f64; 3], drop: usize) -> [f64; 2] {
    [p[(drop + 1) % 3], p[(drop + 2) % 3]]
}

/// How faces `fa` and `fb` meet. Both must be non-degenerate.
pub fn classify(s: &Soup, fa: u32, fb: u32) -> Contact {
    let ta = s.faces[fa as usize];
    let tb = s.faces[fb as usize];
    let mut shared_buf = [0u32; 3];
    let mut ns = 0;
    for v in ta {
        if has(&tb, v) {
            shared_buf[ns] = v;
            ns += 1;
        }
    }
    let shared = &shared_buf[..ns];
    match shared.len() {
        3 => return same_triangle(),
        2 => return shared_edge(s, fa, fb, shared),
        _ => {}
    }
    // Sides of each triangle's vertices against the other's plane. When the vertices
    // not shared are strictly on one side, the triangle meets the other's plane only at
    // the shared vertices: no intersection beyond them.
    let sb = tb.map(|v| if has(&ta, v) { 0 } else { s.side(fa, v) });
    if one_side(sb, tb, &ta) {
        return Contact::None;
    }
    let sa = ta.map(|v| if has(&tb, v) { 0 } else { s.side(fb, v) });
    if one_side(sa, ta, &tb) {
        return Contact::None;
    }
    if sb == [0, 0, 0] {
        return coplanar(s, fa, fb, shared);
    }
    // Each triangle's cut by the other's plane: one point or a segment on the line.
    let cut_a = cut(ta, sa, fb);
    let cut_b = cut(tb, sb, fa);
    let axis = line_axis(s, fa, fb);
    let made_a: Vec<Made> = cut_a.iter().map(|&p| s.make(p)).collect();
    let made_b: Vec<Made> = cut_b.iter().map(|&p| s.make(p)).collect();
    let cmp = |x: &Made, y: &Made| cmp_axis(x.as_ref(), y.as_ref(), axis);
    let (a0, a1) = ends(&made_a, &cmp);
    let (b0, b1) = ends(&made_b, &cmp);
    // Overlap [max(a0, b0), min(a1, b1)].
    let (lo, lo_pt) = match cmp(&made_a[a0], &made_b[b0]) {
        Ordering::Less => (&made_b[b0], cut_b[b0]),
        Ordering::Greater => (&made_a[a0], cut_a[a0]),
        Ordering::Equal => (&made_a[a0], prefer(cut_a[a0], cut_b[b0])),
    };
    let (hi, hi_pt) = match cmp(&made_a[a1], &made_b[b1]) {
        Ordering::Less => (&made_a[a1], cut_a[a1]),
        Ordering::Greater => (&made_b[b1], cut_b[b1]),
        Ordering::Equal => (&made_a[a1], prefer(cut_a[a1], cut_b[b1])),
    };
    let is_shared = |p: Pt| matches!(p, Pt::Vertex(v) if shared.contains(&v));
    match cmp(lo, hi) {
        Ordering::Greater => Contact::None,
        Ordering::Equal => {
            if is_shared(lo_pt) {
                Contact::None
            } else {
                Contact::Point(lo_pt)
            }
        }
        Ordering::Less => {
            if is_shared(lo_pt) && is_shared(hi_pt) {
                Contact::None
            } else {
                Contact::Segment(lo_pt, hi_pt)
            }
        }
    }
}

/// Two faces on the same three vertices overlap entirely.
fn same_triangle() -> Contact {
    Contact::Coplanar
}

fn shared_edge(s: &Soup, fa: u32, fb: u32, shared: &[u32]) -> Contact {
    let ta = s.faces[fa as usize];
    let tb = s.faces[fb as usize];
    let a = *ta.iter().find(|v| !shared.contains(v)).unwrap_or(&ta[0]);
    let b = *tb.iter().find(|v| !shared.contains(v)).unwrap_or(&tb[0]);
    if s.side(fa, b) != 0 {
        return Contact::None;
    }
    // Coplanar: they overlap iff the opposite vertices lie on the same side of the edge.
    let k = drop_axis(s.corners(fa));
    let (u, v) = (proj(s.p(shared[0]), k), proj(s.p(shared[1]), k));
    if orient2d(u, v, proj(s.p(a), k)) == orient2d(u, v, proj(s.p(b), k)) {
        Contact::Coplanar
    } else {
        Contact::None
    }
}

/// Whether triangle `t` uses vertex `v` (no iterator adaptors: this is the hot path).
#[inline(always)]
fn has(t: &[u32; 3], v: u32) -> bool {
    (t[0] == v) | (t[1] == v) | (t[2] == v)
}

/// Whether the vertices of `t` not in `other` all have the same strict side.
#[inline]
fn one_side(s: [i8; 3], t: [u32; 3], other: &[u32; 3]) -> bool {
    let mut sign = 0i8;
    for i in 0..3 {
        if has(other, t[i]) {
            continue;
        }
        if s[i] == 0 || (sign != 0 && s[i] != sign) {
            return false;
        }
        sign = s[i];
    }
    sign != 0
}

/// Where triangle `t` (vertex sides `sides` against the plane of `other`) meets that
/// plane: its vertices on it and its edges that cross it. One or two points.
fn cut(t: [u32; 3], sides: [i8; 3], other: u32) -> Vec<Pt> {
    let mut out = Vec::with_capacity(2);
    for i in 0..3 {
        if sides[i] == 0 {
            out.push(Pt::Vertex(t[i]));
        }
    }
    for i in 0..3 {
        let j = (i + 1) % 3;
        if sides[i] * sides[j] < 0 {
            let (a, b) = (t[i].min(t[j]), t[i].max(t[j]));
            out.push(Pt::EdgeFace(a, b, other));
        }
    }
    out
}

/// Indices of the lowest and highest of one or two points along the line.
fn ends(m: &[Made], cmp: &impl Fn(&Made, &Made) -> Ordering) -> (usize, usize) {
    if m.len() < 2 || cmp(&m[0], &m[1]) != Ordering::Greater {
        (0, m.len() - 1)
    } else {
        (1, 0)
    }
}

/// Of two descriptions of one point, the canonical one (a vertex when there is one).
#[inline]
fn prefer(a: Pt, b: Pt) -> Pt {
    a.min(b)
}

/// An axis along which the line where the planes of `fa` and `fb` cross is not
/// perpendicular: points on that line are ordered by that coordinate.
fn line_axis(s: &Soup, fa: u32, fb: u32) -> usize {
    let normal = |f: u32| {
        let [a, b, c] = s.corners(f).map(|p| p.map(Interval::point));
        let u = [0, 1, 2].map(|k| b[k] - a[k]);
        let v = [0, 1, 2].map(|k| c[k] - a[k]);
        [
            u[1] * v[2] - u[2] * v[1],
            u[2] * v[0] - u[0] * v[2],
            u[0] * v[1] - u[1] * v[0],
        ]
    };
    let (na, nb) = (normal(fa), normal(fb));
    let d = [
        na[1] * nb[2] - na[2] * nb[1],
        na[2] * nb[0] - na[0] * nb[2],
        na[0] * nb[1] - na[1] * nb[0],
    ];
    let mut best = None;
    for (k, dk) in d.iter().enumerate() {
        if dk.sign().is_some_and(|x| x != 0) {
            let m = dk.mid().abs();
            if best.is_none_or(|(_, bm)| m > bm) {
                best = Some((k, m));
            }
        }
    }
    if let Some((k, _)) = best {
        return k;
    }
    exact_line_axis(s, fa, fb)
}

fn exact_line_axis(s: &Soup, fa: u32, fb: u32) -> usize {
    use pymesh_predicates::Dyadic;
    use pymesh_predicates::ring::cross3;
    let (na, _) = s.plane(fa).equation::<Dyadic>();
    let (nb, _) = s.plane(fb).equation::<Dyadic>();
    let d = cross3(&na, &nb);
    (0..3).find(|&k| d[k].signum() != 0).unwrap_or(0)
}

/// Coplanar faces: do their closures share more than their shared vertices?
fn coplanar(s: &Soup, fa: u32, fb: u32, shared: &[u32]) -> Contact {
    let k = drop_axis(s.corners(fa));
    let ta = s.faces[fa as usize];
    let tb = s.faces[fb as usize];
    let pa = ta.map(|v| proj(s.p(v), k));
    let pb = tb.map(|v| proj(s.p(v), k));
    let meet = if let [v] = shared {
        let ia = ta.iter().position(|x| x == v).unwrap_or(0);
        let ib = tb.iter().position(|x| x == v).unwrap_or(0);
        cones_meet(&pa, ia, &pb, ib)
    } else {
        !separated(&pa, &pb) && !separated(&pb, &pa)
    };
    if meet {
        Contact::Coplanar
    } else {
        Contact::None
    }
}

/// Whether an edge line of `t` has all of `o` strictly on its outer side.
fn separated(t: &[[f64; 2]; 3], o: &[[f64; 2]; 3]) -> bool {
    (0..3).any(|i| {
        let (p, q, r) = (t[i], t[(i + 1) % 3], t[(i + 2) % 3]);
        let inner = orient2d(p, q, r);
        o.iter().all(|&x| orient2d(p, q, x) * inner < 0)
    })
}

/// Two triangles sharing apex `a[ia] == b[ib]` meet beyond it iff their angular
/// sectors at the apex overlap: iff one contains a bounding ray of the other.
fn cones_meet(a: &[[f64; 2]; 3], ia: usize, b: &[[f64; 2]; 3], ib: usize) -> bool {
    let in_cone = |t: &[[f64; 2]; 3], i: usize, d: [f64; 2]| {
        let (v, p, q) = (t[i], t[(i + 1) % 3], t[(i + 2) % 3]);
        let s = orient2d(v, p, q);
        orient2d(v, p, d) * s >= 0 && orient2d(v, d, q) * s >= 0
    };
    let rays = |t: &[[f64; 2]; 3], i: usize| [t[(i + 1) % 3], t[(i + 2) % 3]];
    rays(b, ib).iter().any(|&d| in_cone(a, ia, d)) || rays(a, ia).iter().any(|&d| in_cone(b, ib, d))
}
