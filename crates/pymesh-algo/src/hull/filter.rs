//! The semi-static filter of the 3D hull's orientation tests.
//!
//! Points are translated to the centre `c` of their bounding box (rounded), so every
//! translated coordinate has `|t| ≤ R`. For a face `(a, b, c)` the plane is
//! `ñ = (t_b − t_a) × (t_c − t_a)`, `d = ñ · t_a` in doubles, and `s(q) = ñ · t_q − d`.
//! The exact value is `S = det(b − a, c − a, q − a)` (translation does not change it).
//! Rounding the differences, the cross product and the dot products, and the translation
//! itself (each `t` is within `ε R / 2` of the exact `p − c`), moves `s` from `S` by at most
//! about `600 ε R³` (ε = 2⁻⁵³); [`Frame::bound`] is `2048 ε R³`, so `|s| > bound` gives
//! the sign of `S` and anything closer goes to the exact `orient3d` of the input doubles.
//! The bound holds while `R³` and the products neither overflow nor lose precision to
//! underflow; outside `1e-80 ≤ R ≤ 1e80` the filter is off (every test is exact).

use pymesh_predicates::orient3d;

use super::HullError;

/// The translation and the error bound of one input.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Frame {
    /// Bounding-box centre (rounded).
    pub center: [f64; 3],
    /// |s| above this decides the sign; `INFINITY` disables the filter.
    pub bound: f64,
    /// Largest |translated coordinate|.
    pub radius: f64,
}

impl Frame {
    /// The frame of `points` (n × 3, finite, n ≥ 1).
    pub fn of(points: &[f64]) -> Frame {
        use rayon::prelude::*;
        let init = || ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
        let (lo, hi) = points
            .par_chunks(3 * 4096)
            .map(|chunk| {
                let (mut lo, mut hi) = init();
                for p in chunk.chunks_exact(3) {
                    for k in 0..3 {
                        lo[k] = lo[k].min(p[k]);
                        hi[k] = hi[k].max(p[k]);
                    }
                }
                (lo, hi)
            })
            .reduce(init, |(a, b), (c, d)| {
                (
                    [a[0].min(c[0]), a[1].min(c[1]), a[2].min(c[2])],
                    [b[0].max(d[0]), b[1].max(d[1]), b[2].max(d[2])],
                )
            });
        let mut center = [0.0; 3];
        let mut radius: f64 = 0.0;
        for k in 0..3 {
            // Halves first: (lo + hi) / 2 could overflow.
            center[k] = lo[k] * 0.5 + hi[k] * 0.5;
            // Rounding is monotone, so every |p - c| rounds to at most these.
            radius = radius.max(hi[k] - center[k]).max(center[k] - lo[k]);
        }
        let bound = if (1e-80..=1e80).contains(&radius) {
            2048.0 * f64::EPSILON * 0.5 * radius * radius * radius
        } else {
            // Too small or too large for the bound (or all points identical): exact tests.
            f64::INFINITY
        };
        Frame {
            center,
            bound,
            radius,
        }
    }

    /// `p − c`, rounded.
    #[inline]
    pub fn translate(&self, p: &[f64]) -> [f64; 3] {
        [
            p[0] - self.center[0],
            p[1] - self.center[1],
            p[2] - self.center[2],
        ]
    }
}

/// A plane `s(q) = n · q − d` over translated coordinates.
pub(crate) type Plane = [f64; 4];

/// The plane through translated points `a, b, c` (normal `(b − a) × (c − a)`).
#[inline]
pub(crate) fn plane(a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> Plane {
    let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    let v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    let n = [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ];
    [n[0], n[1], n[2], n[0] * a[0] + n[1] * a[1] + n[2] * a[2]]
}

/// `s(q)` in doubles.
#[inline]
pub(crate) fn eval(p: &Plane, q: [f64; 3]) -> f64 {
    p[0] * q[0] + p[1] * q[1] + p[2] * q[2] - p[3]
}

/// The points quickhull works on: a subset of the input (`ids`), with their input
/// coordinates (for the exact predicates) and translated ones (for the filter).
pub(crate) struct Points {
    /// Input index of each point (increasing, unless Morton-sorted).
    pub ids: Vec<u32>,
    /// Input coordinates.
    pub orig: Vec<[f64; 3]>,
    /// Translated coordinates.
    pub tr: Vec<[f64; 3]>,
    /// The filter's bound.
    pub bound: f64,
}

impl Points {
    /// The points `ids` of `points` (n × 3).
    pub fn gather(points: &[f64], ids: Vec<u32>, frame: &Frame) -> Points {
        let orig: Vec<[f64; 3]> = ids
            .iter()
            .map(|&i| {
                let p = &points[3 * i as usize..3 * i as usize + 3];
                [p[0], p[1], p[2]]
            })
            .collect();
        let tr = orig.iter().map(|p| frame.translate(p)).collect();
        Points {
            ids,
            orig,
            tr,
            bound: frame.bound,
        }
    }

    /// Number of points.
    pub fn len(&self) -> usize {
        self.ids.len()
    }

    /// The plane of face `(a, b, c)` (local indices).
    #[inline]
    pub fn plane(&self, f: [u32; 3]) -> Plane {
        plane(
            self.tr[f[0] as usize],
            self.tr[f[1] as usize],
            self.tr[f[2] as usize],
        )
    }

    /// The exact sign of `orient3d(a, b, c, q)` (+1: `q` is on the side the normal of
    /// face `f` points to), filtered through `pl`, the plane of `f`. Also returns `s`.
    #[inline(always)]
    pub fn side(&self, f: [u32; 3], pl: &Plane, q: u32) -> (i8, f64) {
        let s = eval(pl, self.tr[q as usize]);
        if s > self.bound {
            (1, s)
        } else if s < -self.bound {
            (-1, s)
        } else {
            (self.exact(f, q), s)
        }
    }

    /// The exact orientation of `q` against face `f`.
    #[inline(never)]
    #[cold]
    pub fn exact(&self, f: [u32; 3], q: u32) -> i8 {
        let o = |i: u32| self.orig[i as usize];
        orient3d(o(f[0]), o(f[1]), o(f[2]), o(q))
    }

    /// The same points in Morton (Z-curve) order of their translated coordinates, so that
    /// points near in space are near in memory; ties (equal keys) keep input order.
    pub fn morton_sorted(self, frame: &Frame) -> Points {
        use rayon::prelude::*;
        let scale = if frame.radius > 0.0 {
            ((1u32 << 21) - 1) as f64 / (2.0 * frame.radius)
        } else {
            0.0
        };
        let spread = |x: f64| {
            let mut v = ((x + frame.radius) * scale).clamp(0.0, ((1u32 << 21) - 1) as f64) as u64;
            v = (v | (v << 32)) & 0x001f_0000_0000_ffff;
            v = (v | (v << 16)) & 0x001f_0000_ff00_00ff;
            v = (v | (v << 8)) & 0x100f_00f0_0f00_f00f;
            v = (v | (v << 4)) & 0x10c3_0c30_c30c_30c3;
            (v | (v << 2)) & 0x1249_2492_4924_9249
        };
        let mut keys: Vec<(u64, u32)> = self
            .tr
            .par_iter()
            .enumerate()
            .map(|(l, t)| {
                (
                    spread(t[0]) | (spread(t[1]) << 1) | (spread(t[2]) << 2),
                    l as u32,
                )
            })
            .collect();
        keys.par_sort_unstable();
        let pick = |i: &(u64, u32)| i.1 as usize;
        Points {
            ids: keys.iter().map(|k| self.ids[pick(k)]).collect(),
            orig: keys.iter().map(|k| self.orig[pick(k)]).collect(),
            tr: keys.iter().map(|k| self.tr[pick(k)]).collect(),
            bound: self.bound,
        }
    }
}

/// A broken invariant.
pub(crate) fn internal(what: &'static str) -> HullError {
    HullError::Internal(what)
}
