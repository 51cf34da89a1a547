//! Per-face attributes. Triangle-only quantities (circle centres, Voronoi areas)
//! refuse quads; length-based ones (centroid, edge ratio, aspect ratio) take both.

use pymesh_core::Domain;

use super::context::{Context, Geo};
use super::facewise::Kernel;
use super::linalg::{V3, add, cross, norm2, normalize, scale, sub};
use super::{Computed, computed};

/// `face_index`: #F × 1.
pub(crate) fn index(ctx: &Context) -> Computed {
    let values = (0..ctx.g.nf).map(|i| i as f64).collect();
    computed(Domain::Face, 1, (values, 0))
}

/// `face_area`: #F × 1. Triangles: 2D signed shoelace (negative when clockwise),
/// 3D Heron's formula (Kahan's stable arrangement, clamped ≥ 0); quads: the four
/// triangles fanned from the centroid (2D signed). Zero area is a defined value.
pub(crate) fn area(ctx: &Context) -> Computed {
    // The values are the face measures', moved in when taken out of the context.
    ctx.faces();
    computed(Domain::Face, 1, (Vec::new(), 0))
}

/// `face_normal`: #F × 3 (also in 2D, where it is ±ẑ). Triangles: normalised
/// `(v1−v0)×(v2−v0)`; quads: normalised diagonal cross product `(v2−v0)×(v3−v1)`.
/// Degenerate faces get the zero vector (PyMesh's normalise leaves zero alone),
/// counted as undefined.
pub(crate) fn normal(ctx: &Context) -> Computed {
    // The values are the face measures', moved in when taken out of the context.
    let n = &ctx.faces().normal;
    let undefined = n.iter().filter(|n| **n == [0.0; 3]).count();
    computed(Domain::Face, 3, (Vec::new(), undefined))
}

/// `face_centroid`: #F × dim, the vertex average. (Values moved in from the face
/// measures when taken out of the context.)
pub(crate) fn centroid(ctx: &Context) -> Computed {
    ctx.faces();
    computed(Domain::Face, ctx.g.mesh.dim, (Vec::new(), 0))
}

/// Circumcentre of a triangle: `a + (|u|²(w×n) + |w|²(n×u)) / (2|n|²)` with
/// u = b−a, w = c−a, n = u×w; `None` when n = 0 (collinear).
pub(crate) fn circumcenter3(a: V3, b: V3, c: V3) -> Option<V3> {
    let (u, w) = (sub(b, a), sub(c, a));
    let n = cross(u, w);
    let nn = norm2(n);
    if nn == 0.0 {
        return None;
    }
    let num = add(scale(cross(w, n), norm2(u)), scale(cross(n, u), norm2(w)));
    Some(add(a, scale(num, 0.5 / nn)))
}

/// `face_circumcenter`: #F × dim, the circumcircle's centre. Collinear triangles
/// have none: NaN, counted. Triangles only.
pub(crate) static CIRCUMCENTER: Kernel = Kernel {
    width: dim,
    points: true,
    corners: false,
    eval: |r, out| match circumcenter3(r.p[0], r.p[1], r.p[2]) {
        Some(c) => {
            out.copy_from_slice(&c[..out.len()]);
            false
        }
        None => {
            out.fill(f64::NAN);
            true
        }
    },
};

/// Circumradius `abc / (4A)` from the edge lengths and |area|; ∞ when A = 0.
#[inline]
pub(crate) fn circumradius_of(l: &[f64], area: f64) -> f64 {
    let a = area.abs();
    if a == 0.0 {
        f64::INFINITY
    } else {
        l[0] * l[1] * l[2] / (4.0 * a)
    }
}

/// `face_circumradius`: #F × 1, `abc / (4·area)`; ∞ (counted) when the area is 0.
/// Triangles only.
pub(crate) static CIRCUMRADIUS: Kernel = Kernel {
    width: one,
    points: false,
    corners: false,
    eval: |r, out| {
        out[0] = circumradius_of(r.l, r.area);
        out[0].is_infinite()
    },
};

/// `face_incircle_center`: #F × dim, `(|bc|·a + |ca|·b + |ab|·c) / perimeter`
/// (standard incentre; on the segment for a collinear triangle; the vertex itself
/// for a triangle collapsed to a point, as PyMesh). Triangles only.
pub(crate) static INCIRCLE_CENTER: Kernel = Kernel {
    width: dim,
    points: true,
    corners: false,
    eval: |r, out| {
        let (p, l) = (&r.p, r.l);
        let perimeter = l[0] + l[1] + l[2];
        let c = if perimeter == 0.0 {
            p[0]
        } else {
            // Vertex i is weighted by the opposite edge: edge (i+1, i+2).
            let s = add(add(scale(p[0], l[1]), scale(p[1], l[2])), scale(p[2], l[0]));
            scale(s, 1.0 / perimeter)
        };
        out.copy_from_slice(&c[..out.len()]);
        false
    },
};

/// Inradius `A / s` (s the semi-perimeter); 0 for a triangle collapsed to a point.
#[inline]
pub(crate) fn inradius_of(l: &[f64], area: f64) -> f64 {
    let s = 0.5 * (l[0] + l[1] + l[2]);
    if s == 0.0 { 0.0 } else { area.abs() / s }
}

/// `face_incircle_radius`: #F × 1, area / semi-perimeter. Triangles only.
pub(crate) static INCIRCLE_RADIUS: Kernel = Kernel {
    width: one,
    points: false,
    corners: false,
    eval: |r, out| {
        out[0] = inradius_of(r.l, r.area);
        false
    },
};

fn min_max(l: &[f64]) -> (f64, f64) {
    l.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), &x| {
        (lo.min(x), hi.max(x))
    })
}

/// `max / min`, ∞ when min = 0 (and `true`: undefined).
#[inline]
fn ratio_max_min(l: &[f64]) -> (f64, bool) {
    let (lo, hi) = min_max(l);
    if lo == 0.0 {
        (f64::INFINITY, true)
    } else {
        (hi / lo, false)
    }
}

/// `face_aspect_ratio`: #F × 1. Triangles: `R / 2r = abc / (8(s−a)(s−b)(s−c))`,
/// 1 when equilateral; quads: longest / shortest edge (PyMesh). ∞ (counted) when
/// degenerate.
pub(crate) static ASPECT_RATIO: Kernel = Kernel {
    width: one,
    points: false,
    corners: false,
    eval: |r, out| {
        let l = r.l;
        let (v, bad) = if l.len() == 3 {
            let s = 0.5 * (l[0] + l[1] + l[2]);
            let den = 8.0 * (s - l[0]) * (s - l[1]) * (s - l[2]);
            if den > 0.0 {
                (l[0] * l[1] * l[2] / den, false)
            } else {
                (f64::INFINITY, true)
            }
        } else {
            ratio_max_min(l)
        };
        out[0] = v;
        bad
    },
};

/// `face_edge_ratio`: #F × 1, longest / shortest edge; ∞ (counted) when an edge
/// has length 0.
pub(crate) static EDGE_RATIO: Kernel = Kernel {
    width: one,
    points: false,
    corners: false,
    eval: |r, out| {
        let (v, bad) = ratio_max_min(r.l);
        out[0] = v;
        bad
    },
};

/// `face_radius_edge_ratio`: #F × 1, circumradius / shortest edge; ∞ (counted)
/// when degenerate. Triangles only.
pub(crate) static RADIUS_EDGE_RATIO: Kernel = Kernel {
    width: one,
    points: false,
    corners: false,
    eval: |r, out| {
        let radius = circumradius_of(r.l, r.area);
        let lo = min_max(r.l).0;
        out[0] = if lo == 0.0 {
            f64::INFINITY
        } else {
            radius / lo
        };
        out[0].is_infinite()
    },
};

/// `face_voronoi_area`: #F × 3, the mixed Voronoi area of each corner (Meyer,
/// Desbrun, Schröder, Barr 2003, "Discrete differential-geometry operators",
/// Fig. 4): a non-obtuse triangle gives corner i `⅛(|e|² cot γ + |e'|² cot γ')`
/// over its two edges e, e' with the opposite angles γ, γ'; an obtuse triangle
/// gives its obtuse corner area/2 and the others area/4. Corners sum to |area|.
/// A triangle with a zero-sine corner (degenerate, area ≈ 0) splits its area in
/// thirds. Triangles only.
pub(crate) static VORONOI_AREA: Kernel = Kernel {
    width: |_| 3,
    points: false,
    corners: true,
    eval: |r, out| {
        let (area, c, l) = (r.area.abs(), r.cot, r.l);
        if !c.iter().all(|x| x.is_finite()) {
            out.fill(area / 3.0);
        } else if let Some(obtuse) = c.iter().position(|&x| x < 0.0) {
            out.fill(0.25 * area);
            out[obtuse] = 0.5 * area;
        } else {
            // Corner i's edges: (i, i+1) opposite corner i+2, (i+2, i) opposite i+1.
            for i in 0..3 {
                let (i1, i2) = ((i + 1) % 3, (i + 2) % 3);
                out[i] = (l[i] * l[i] * c[i2] + l[i2] * l[i2] * c[i1]) / 8.0;
            }
        }
        false
    },
};

/// `face_frame`: 3D #F × 6, two orthonormal tangents per face: the unit vector
/// along the longest edge (from its first corner; the first such edge on ties) and
/// `normal × that` (PyMesh); 2D #F × 4, the identity. Degenerate faces get zeros
/// where a vector is undefined, counted.
pub(crate) static FRAME: Kernel = Kernel {
    width: |g| if g.mesh.dim == 2 { 4 } else { 6 },
    points: true,
    corners: false,
    eval: |r, out| {
        if r.g.mesh.dim == 2 {
            out.copy_from_slice(&[1.0, 0.0, 0.0, 1.0]);
            return false;
        }
        let (l, k) = (r.l, r.l.len());
        let mut m = 0;
        for j in 1..k {
            if l[j] > l[m] {
                m = j;
            }
        }
        let (e0, ok) = normalize(sub(r.p[super::par::succ(m, k)], r.p[m]));
        // Normalised so that it is unit also on a non-planar quad, whose
        // diagonal normal is not quite perpendicular to the edge.
        let (e1, ok1) = normalize(cross(r.normal, e0));
        out[..3].copy_from_slice(&e0);
        out[3..].copy_from_slice(&e1);
        !ok || !ok1
    },
};

/// Width 1.
pub(crate) fn one(_: &Geo) -> usize {
    1
}

/// Width dim.
pub(crate) fn dim(g: &Geo) -> usize {
    g.mesh.dim
}
