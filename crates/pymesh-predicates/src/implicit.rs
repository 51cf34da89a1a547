//! Implicit points: intersections of lines and planes through input points, kept as
//! their construction (Attene 2020, "Indirect predicates for geometric constructions";
//! Cherchi et al. 2020, "Fast and robust mesh arrangements using floating-point
//! arithmetic").
//!
//! An [`ImplicitPoint`] stores how it was made (a [`Construction`] over exact double
//! coordinates), an interval enclosure of its coordinates for the filter, and, computed
//! only when a predicate needs it, its exact homogeneous coordinates `(X, Y, Z, W)`
//! (the point is `(X/W, Y/W, Z/W)`) as dyadic numbers. Predicates on [`PointRef`]s mix
//! explicit and implicit points freely and are exact.

use crate::dyadic::Dyadic;
use crate::explicit;
use crate::interval::Interval;
use crate::ring::{Ring, V3, cross3, det3, det4, dot3, lift3, sub3};
use std::cmp::Ordering;
use std::sync::OnceLock;

/// A plane through input points.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Plane {
    /// The plane of triangle `(a, b, c)`, with normal `(b − a) × (c − a)`.
    Triangle([[f64; 3]; 3]),
    /// The plane that contains segment `(a, b)` and is parallel to coordinate axis
    /// `axis` (0, 1 or 2), with normal `(b − a) × e_axis`: with it, the crossing of two
    /// coplanar segments is a line–plane intersection.
    EdgeAxis([[f64; 3]; 2], u8),
}

impl Plane {
    /// `(n, d)` with the plane `n · x = d`.
    pub fn equation<T: Ring>(&self) -> (V3<T>, T) {
        match self {
            Plane::Triangle([a, b, c]) => {
                let a = lift3::<T>(*a);
                let n = cross3(&sub3(&lift3(*b), &a), &sub3(&lift3(*c), &a));
                let d = dot3(&n, &a);
                (n, d)
            }
            Plane::EdgeAxis([a, b], axis) => {
                let a = lift3::<T>(*a);
                let e = sub3(&lift3(*b), &a);
                let mut unit = [T::lift(0.0), T::lift(0.0), T::lift(0.0)];
                unit[*axis as usize % 3] = T::lift(1.0);
                let n = cross3(&e, &unit);
                let d = dot3(&n, &a);
                (n, d)
            }
        }
    }
}

/// How a point is made.
#[derive(Clone, Debug, PartialEq)]
pub enum Construction {
    /// An input point.
    Explicit([f64; 3]),
    /// Where the line through `p` and `q` meets `plane` ("LPI").
    LinePlane {
        p: [f64; 3],
        q: [f64; 3],
        plane: Plane,
    },
    /// Where three planes meet ("TPI").
    ThreePlanes([Plane; 3]),
    /// The centroid of three points.
    Centroid(Box<[Construction; 3]>),
}

impl Construction {
    /// Homogeneous coordinates `[X, Y, Z, W]` of the point, over any ring.
    pub fn homogeneous<T: Ring>(&self) -> [T; 4] {
        match self {
            Construction::Explicit(p) => {
                let [x, y, z] = lift3::<T>(*p);
                [x, y, z, T::lift(1.0)]
            }
            Construction::LinePlane { p, q, plane } => {
                // p + t (q − p) with t = (d − n·p) / (n·(q − p)).
                let (n, d) = plane.equation::<T>();
                let p = lift3::<T>(*p);
                let dir = sub3(&lift3(*q), &p);
                let w = dot3(&n, &dir);
                let t = d - dot3(&n, &p);
                let c = |i: usize| p[i].clone() * w.clone() + dir[i].clone() * t.clone();
                [c(0), c(1), c(2), w]
            }
            Construction::ThreePlanes(planes) => {
                // Cramer's rule on n_i · x = d_i.
                let [(n0, d0), (n1, d1), (n2, d2)] = planes.map(|p| p.equation::<T>());
                let w = det3(&n0, &n1, &n2);
                let col = |i: usize| -> T {
                    let mut a = n0.clone();
                    let mut b = n1.clone();
                    let mut c = n2.clone();
                    a[i] = d0.clone();
                    b[i] = d1.clone();
                    c[i] = d2.clone();
                    det3(&a, &b, &c)
                };
                [col(0), col(1), col(2), w]
            }
            Construction::Centroid(v) => {
                let [a, b, c] = [&v[0], &v[1], &v[2]].map(|c| c.homogeneous::<T>());
                let (wa, wb, wc) = (a[3].clone(), b[3].clone(), c[3].clone());
                let bc = wb.clone() * wc.clone();
                let ac = wa.clone() * wc.clone();
                let ab = wa.clone() * wb.clone();
                let x = |i: usize| {
                    a[i].clone() * bc.clone()
                        + b[i].clone() * ac.clone()
                        + c[i].clone() * ab.clone()
                };
                [x(0), x(1), x(2), T::lift(3.0) * ab * wc]
            }
        }
    }
}

/// A constructed point: its construction, an interval enclosure of its coordinates,
/// and its exact homogeneous coordinates, computed on first need.
#[derive(Debug)]
pub struct ImplicitPoint {
    construction: Construction,
    approx: Option<[Interval; 3]>,
    exact: OnceLock<[Dyadic; 4]>,
}

impl ImplicitPoint {
    /// The point made by `construction`, or `None` when the construction is degenerate
    /// (the line is parallel to the plane, the three planes share a line).
    pub fn new(construction: Construction) -> Option<Self> {
        let h = construction.homogeneous::<Interval>();
        let approx = [h[0], h[1], h[2]]
            .into_iter()
            .map(|x| x.checked_div(h[3]))
            .collect::<Option<Vec<_>>>()
            .map(|v| [v[0], v[1], v[2]]);
        let point = ImplicitPoint {
            construction,
            approx,
            exact: OnceLock::new(),
        };
        if point.approx.is_none() && point.exact()[3].signum() == 0 {
            return None;
        }
        Some(point)
    }

    pub fn construction(&self) -> &Construction {
        &self.construction
    }

    /// Interval enclosures of `(x, y, z)`, when the filter could bound them.
    pub fn approx(&self) -> Option<&[Interval; 3]> {
        self.approx.as_ref()
    }

    /// Exact homogeneous coordinates `[X, Y, Z, W]`, `W ≠ 0`.
    pub fn exact(&self) -> &[Dyadic; 4] {
        self.exact
            .get_or_init(|| self.construction.homogeneous::<Dyadic>())
    }

    /// The nearest doubles to the exact coordinates (each correctly rounded).
    pub fn to_f64(&self) -> [f64; 3] {
        if let Some(a) = &self.approx {
            // An enclosure no wider than one double decides the rounding outright.
            if a.iter().all(|i| i.lo == i.hi) {
                return a.map(|i| i.lo);
            }
        }
        let h = self.exact();
        [0, 1, 2].map(|i| h[i].ratio_to_f64(&h[3]).unwrap_or(f64::NAN))
    }
}

/// A point for the predicates: explicit coordinates or an implicit point.
#[derive(Clone, Copy, Debug)]
pub enum PointRef<'a> {
    Explicit([f64; 3]),
    Implicit(&'a ImplicitPoint),
}

impl PointRef<'_> {
    #[inline]
    fn intervals(&self) -> Option<[Interval; 3]> {
        match self {
            PointRef::Explicit(p) => Some(p.map(Interval::point)),
            PointRef::Implicit(q) => q.approx().copied(),
        }
    }

    fn exact(&self) -> [Dyadic; 4] {
        match self {
            PointRef::Explicit(p) => {
                let [x, y, z] = lift3::<Dyadic>(*p);
                [x, y, z, Dyadic::lift(1.0)]
            }
            PointRef::Implicit(q) => q.exact().clone(),
        }
    }

    /// The explicit coordinates, if this is an input point.
    #[inline]
    pub fn explicit(&self) -> Option<[f64; 3]> {
        match self {
            PointRef::Explicit(p) => Some(*p),
            PointRef::Implicit(_) => None,
        }
    }

    /// The nearest doubles to the point.
    pub fn to_f64(&self) -> [f64; 3] {
        match self {
            PointRef::Explicit(p) => *p,
            PointRef::Implicit(q) => q.to_f64(),
        }
    }

    /// The construction of this point (explicit points are `Construction::Explicit`).
    pub fn construction(&self) -> Construction {
        match self {
            PointRef::Explicit(p) => Construction::Explicit(*p),
            PointRef::Implicit(q) => q.construction().clone(),
        }
    }
}

/// Sign of `det(b − a, c − a, d − a)` (see [`explicit::orient3d`]): +1 when `d` lies on
/// the side of the plane `(a, b, c)` its normal `(b − a) × (c − a)` points to.
pub fn orient3d(a: PointRef, b: PointRef, c: PointRef, d: PointRef) -> i8 {
    if let (Some(a), Some(b), Some(c), Some(d)) =
        (a.explicit(), b.explicit(), c.explicit(), d.explicit())
    {
        return explicit::orient3d(a, b, c, d);
    }
    if let (Some(ia), Some(ib), Some(ic), Some(id)) =
        (a.intervals(), b.intervals(), c.intervals(), d.intervals())
        && let Some(s) = det3(&sub3(&ib, &ia), &sub3(&ic, &ia), &sub3(&id, &ia)).sign()
    {
        return s;
    }
    if let (Some(pa), Some(pb), Some(pc)) = (a.explicit(), b.explicit(), c.explicit()) {
        // The plane through three input points: sign(n · X − (n · a) W) · sign(W).
        let (n, off) = Plane::Triangle([pa, pb, pc]).equation::<Dyadic>();
        let h = d.exact();
        let s =
            (dot3(&n, &[h[0].clone(), h[1].clone(), h[2].clone()]) - off * h[3].clone()).signum();
        return s * h[3].signum();
    }
    let rows = [a, b, c, d].map(|p| p.exact());
    let w_sign: i8 = rows.iter().map(|r| r[3].signum()).product();
    -det4(&rows).signum() * w_sign
}

/// Orientation of the projections of `a, b, c` onto the coordinate plane that drops
/// axis `drop`, with coordinates `((drop + 1) % 3, (drop + 2) % 3)`: +1 counter-clockwise.
/// For points of a plane with normal `n`, this is the 3D orientation about `n` times
/// `sign(n[drop])`.
pub fn orient2d(a: PointRef, b: PointRef, c: PointRef, drop: usize) -> i8 {
    let (i, j) = ((drop + 1) % 3, (drop + 2) % 3);
    if let (Some(a), Some(b), Some(c)) = (a.explicit(), b.explicit(), c.explicit()) {
        return explicit::orient2d([a[i], a[j]], [b[i], b[j]], [c[i], c[j]]);
    }
    if let (Some(ia), Some(ib), Some(ic)) = (a.intervals(), b.intervals(), c.intervals()) {
        let d = (ib[i] - ia[i]) * (ic[j] - ia[j]) - (ib[j] - ia[j]) * (ic[i] - ia[i]);
        if let Some(s) = d.sign() {
            return s;
        }
    }
    // One constructed point among input points (the common case in a cut face):
    // rotate it last and use the line through the other two, (b − a) × (p − a) with
    // p = (X/W, Y/W) scaled by W: small numbers times one big one.
    let pts = [a, b, c];
    let implicit: Vec<usize> = (0..3).filter(|&k| pts[k].explicit().is_none()).collect();
    if let [k] = implicit[..] {
        let (pa, pb, pp) = (pts[(k + 1) % 3], pts[(k + 2) % 3], pts[k]);
        let (Some(ea), Some(eb), PointRef::Implicit(q)) = (pa.explicit(), pb.explicit(), pp) else {
            unreachable!("one implicit point")
        };
        let h = q.exact();
        let d = |x: f64| Dyadic::lift(x);
        let (ax, ay) = (d(ea[i]), d(ea[j]));
        let (dx, dy) = (d(eb[i]) - ax.clone(), d(eb[j]) - ay.clone());
        let w = &h[3];
        let det = dx * (h[j].clone() - ay * w.clone()) - dy * (h[i].clone() - ax * w.clone());
        return det.signum() * w.signum();
    }
    let rows = [a, b, c].map(|p| {
        let h = p.exact();
        [h[i].clone(), h[j].clone(), h[3].clone()]
    });
    let w_sign: i8 = rows.iter().map(|r| r[2].signum()).product();
    det3(&rows[0], &rows[1], &rows[2]).signum() * w_sign
}

/// Where `d` lies relative to the circle through `a, b, c`, all projected as in
/// [`orient2d`] (dropping axis `drop`): for counter-clockwise `(a, b, c)`, +1 strictly
/// inside, -1 strictly outside, 0 on it (the sign flips for clockwise `(a, b, c)`).
pub fn incircle(a: PointRef, b: PointRef, c: PointRef, d: PointRef, drop: usize) -> i8 {
    let (i, j) = ((drop + 1) % 3, (drop + 2) % 3);
    if let (Some(a), Some(b), Some(c), Some(d)) =
        (a.explicit(), b.explicit(), c.explicit(), d.explicit())
    {
        let p = |v: [f64; 3]| robust::Coord { x: v[i], y: v[j] };
        let r = robust::incircle(p(a), p(b), p(c), p(d));
        return if r > 0.0 {
            1
        } else if r < 0.0 {
            -1
        } else {
            0
        };
    }
    if let (Some(ia), Some(ib), Some(ic), Some(id)) =
        (a.intervals(), b.intervals(), c.intervals(), d.intervals())
    {
        let row = |p: [Interval; 3]| {
            let (x, y) = (p[i] - id[i], p[j] - id[j]);
            [x, y, x * x + y * y]
        };
        if let Some(s) = det3(&row(ia), &row(ib), &row(ic)).sign() {
            return s;
        }
    }
    // Rows (X W, Y W, X² + Y², W²): the point's lifted row scaled by W² > 0.
    let rows = [a, b, c, d].map(|p| {
        let h = p.exact();
        let (x, y, w) = (h[i].clone(), h[j].clone(), h[3].clone());
        [
            x.clone() * w.clone(),
            y.clone() * w.clone(),
            x.clone() * x + y.clone() * y,
            w.clone() * w,
        ]
    });
    // det [x, y, x² + y², 1] is the negated difference form for four points.
    -det4(&rows).signum()
}

/// Compares coordinate `axis` of two points exactly.
pub fn cmp_axis(a: PointRef, b: PointRef, axis: usize) -> Ordering {
    if let (Some(a), Some(b)) = (a.explicit(), b.explicit()) {
        // Finite by contract; −0 and +0 compare equal, as numbers.
        return a[axis].partial_cmp(&b[axis]).unwrap_or(Ordering::Equal);
    }
    if let (Some(ia), Some(ib)) = (a.intervals(), b.intervals()) {
        if ia[axis].hi < ib[axis].lo {
            return Ordering::Less;
        }
        if ib[axis].hi < ia[axis].lo {
            return Ordering::Greater;
        }
    }
    let (ha, hb) = (a.exact(), b.exact());
    let s = (ha[axis].clone() * hb[3].clone() - hb[axis].clone() * ha[3].clone()).signum()
        * ha[3].signum()
        * hb[3].signum();
    s.cmp(&0)
}

/// Whether two points coincide exactly.
pub fn same_point(a: PointRef, b: PointRef) -> bool {
    if let (Some(ia), Some(ib)) = (a.intervals(), b.intervals())
        && (0..3).any(|k| !ia[k].overlaps(ib[k]))
    {
        return false;
    }
    (0..3).all(|k| cmp_axis(a, b, k) == Ordering::Equal)
}
