//! The Akl–Toussaint prefilter (Akl, Toussaint 1978): the extreme input points along 26
//! directions (the 13 axes of the cube's symmetries, both ways) span a polytope `P` inside
//! the hull; a point strictly inside `P` is a convex combination of other input points and
//! cannot be a hull vertex. The test is exact: a point is dropped only when, for every face
//! of `P`, the filtered plane value is below `−bound` (see `filter`), which proves it is
//! strictly inside; anything closer is kept for quickhull to decide exactly.
//!
//! The scan runs in parallel over chunks of points; the survivors keep their input order,
//! so the result does not depend on the number of threads.

use rayon::prelude::*;

use super::HullError;
use super::filter::{Frame, Plane, Points, eval};
use super::quickhull::{self, Start};

/// Below this many points the prefilter costs more than it saves.
const MIN_POINTS: usize = 4096;
/// Points per parallel task.
const CHUNK: usize = 16384;

/// The 13 directions; each is used both ways.
const DIRS: [[f64; 3]; 13] = [
    [1.0, 0.0, 0.0],
    [0.0, 1.0, 0.0],
    [0.0, 0.0, 1.0],
    [1.0, 1.0, 0.0],
    [1.0, -1.0, 0.0],
    [1.0, 0.0, 1.0],
    [1.0, 0.0, -1.0],
    [0.0, 1.0, 1.0],
    [0.0, 1.0, -1.0],
    [1.0, 1.0, 1.0],
    [1.0, 1.0, -1.0],
    [1.0, -1.0, 1.0],
    [-1.0, 1.0, 1.0],
];

/// Per direction: (min value, its index, max value, its index); ties go to the smaller
/// index, so the reduction order does not matter.
type Extremes = [(f64, u32, f64, u32); 13];

fn merge(mut a: Extremes, b: &Extremes) -> Extremes {
    for (x, y) in a.iter_mut().zip(b) {
        if y.0 < x.0 || (y.0 == x.0 && y.1 < x.1) {
            x.0 = y.0;
            x.1 = y.1;
        }
        if y.2 > x.2 || (y.2 == x.2 && y.3 < x.3) {
            x.2 = y.2;
            x.3 = y.3;
        }
    }
    a
}

/// Input indices of the extreme points (sorted, distinct).
fn extremes(points: &[f64], frame: &Frame) -> Vec<u32> {
    let none: Extremes = [(f64::INFINITY, u32::MAX, f64::NEG_INFINITY, u32::MAX); 13];
    let e = points
        .par_chunks(3 * CHUNK)
        .enumerate()
        .map(|(ci, chunk)| {
            let mut e = none;
            for (j, p) in chunk.chunks_exact(3).enumerate() {
                let i = (ci * CHUNK + j) as u32;
                let t = frame.translate(p);
                for (x, d) in e.iter_mut().zip(&DIRS) {
                    let s = d[0] * t[0] + d[1] * t[1] + d[2] * t[2];
                    if s < x.0 {
                        x.0 = s;
                        x.1 = i;
                    }
                    if s > x.2 {
                        x.2 = s;
                        x.3 = i;
                    }
                }
            }
            e
        })
        .reduce(|| none, |a, b| merge(a, &b));
    let mut ids: Vec<u32> = e.iter().flat_map(|x| [x.1, x.3]).collect();
    ids.sort_unstable();
    ids.dedup();
    ids
}

/// The polytope `P` as a test: its face planes, and an axis-aligned cube and a ball about
/// the centroid of its vertices that are proven inside it (quick accepts).
///
/// For a face with float plane `ñ·q − d`, `σ(q)` its real value: `σ` is within the filter
/// bound `B` of the exact determinant, so `σ(q) < −B` proves `q` strictly inside that
/// face. With `m = −σ(c) − B − e` (`e` bounds the rounding of `σ(c)`), every `q` with
/// `‖q − c‖∞ < m / ‖ñ‖₁` or `‖q − c‖₂ < m / ‖ñ‖₂` has `σ(q) ≤ σ(c) + ñ·(q − c) < −B`.
/// The half-side and the radius are the minima over the faces, shrunk by 1e-9 relative
/// to cover the rounding of their own computation and of the tests.
struct Inside {
    planes: Vec<Plane>,
    center: [f64; 3],
    half: f64,
    radius2: f64,
    bound: f64,
}

impl Inside {
    fn new(planes: Vec<Plane>, center: [f64; 3], bound: f64) -> Inside {
        let mut half = f64::INFINITY;
        let mut radius = f64::INFINITY;
        for pl in &planes {
            let terms = (pl[0] * center[0]).abs()
                + (pl[1] * center[1]).abs()
                + (pl[2] * center[2]).abs()
                + pl[3].abs();
            let m = -eval(pl, center) - bound - 8.0 * f64::EPSILON * terms;
            let l1 = pl[0].abs() + pl[1].abs() + pl[2].abs();
            let l2 = (pl[0] * pl[0] + pl[1] * pl[1] + pl[2] * pl[2]).sqrt();
            if !(m > 0.0 && l1 > 0.0 && l1.is_finite()) {
                half = 0.0;
                radius = 0.0;
                break;
            }
            half = half.min(m / l1);
            radius = radius.min(m / l2);
        }
        let shrink = 1.0 - 1e-9;
        Inside {
            planes,
            center,
            half: half * shrink,
            radius2: radius * radius * shrink,
            bound,
        }
    }

    /// Whether `t` is proven strictly inside `P`.
    #[inline]
    fn contains(&self, t: [f64; 3]) -> bool {
        let c = self.center;
        let d = [
            (t[0] - c[0]).abs(),
            (t[1] - c[1]).abs(),
            (t[2] - c[2]).abs(),
        ];
        if d[0] < self.half && d[1] < self.half && d[2] < self.half {
            return true;
        }
        if d[0] * d[0] + d[1] * d[1] + d[2] * d[2] < self.radius2 {
            return true;
        }
        self.planes.iter().all(|pl| eval(pl, t) < -self.bound)
    }
}

/// Points tried before the scan; when fewer than a quarter of them are proven inside
/// (points on a sphere: none), the prefilter would cost more than it saves.
const SAMPLE: usize = 2048;

/// The input indices (increasing) of the points that may be hull vertices.
pub(crate) fn survivors(points: &[f64], frame: &Frame) -> Result<Vec<u32>, HullError> {
    let n = points.len() / 3;
    let all = || (0..n as u32).collect();
    if n < MIN_POINTS || !frame.bound.is_finite() {
        return Ok(all());
    }
    let pts = Points::gather(points, extremes(points, frame), frame);
    let Start::Simplex(s) = quickhull::initial_simplex(&pts) else {
        return Ok(all());
    };
    let faces = quickhull::quickhull(&pts, s)?;
    let planes: Vec<Plane> = faces.iter().map(|f| pts.plane(f.v)).collect();
    let mut center = [0.0; 3];
    for t in &pts.tr {
        for k in 0..3 {
            center[k] += t[k] / pts.len() as f64;
        }
    }
    let inside = Inside::new(planes, center, frame.bound);
    let at = |i: usize| frame.translate(&points[3 * i..3 * i + 3]);
    let hits = (0..SAMPLE)
        .filter(|k| inside.contains(at(k * (n / SAMPLE))))
        .count();
    if hits < SAMPLE / 4 {
        return Ok(all());
    }
    let kept: Vec<Vec<u32>> = points
        .par_chunks(3 * CHUNK)
        .enumerate()
        .map(|(ci, chunk)| {
            let mut kept = Vec::new();
            for (j, p) in chunk.chunks_exact(3).enumerate() {
                if !inside.contains(frame.translate(p)) {
                    kept.push((ci * CHUNK + j) as u32);
                }
            }
            kept
        })
        .collect();
    Ok(kept.concat())
}
