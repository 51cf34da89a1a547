//! PyMesh's `refine_triangulation.py` sizing rule: refine a triangulation so triangles
//! are small near its boundary and grow away from it.
//!
//! The metric of a point at distance `d` from the boundary is the target edge length
//! `clamp(d / tol, 0.1, 1) · tol`, `tol` = the bounding-box diagonal / 20 unless given
//! (PyMesh's rule). A triangle's area bound is that of the equilateral triangle whose
//! edge is the metric at its centroid ([`BoundarySizing::area_bound`]); the refiner
//! applies it to every triangle it makes, with the minimum-angle rule, in one run (a
//! per-input-triangle bound would have to make every edge of the input a segment, and
//! the angles between those segments void the angle guarantee). The boundary is the
//! input's, whatever splits it receives.

use crate::TriangleError;
use crate::pred::P2;
use crate::triangle::{Triangle, TriangleOutput};

/// How a sized refinement went.
#[derive(Debug, Clone, PartialEq)]
pub struct SizingInfo {
    /// The tolerance used (metric ∈ [0.1·tol, tol]).
    pub tolerance: f64,
    /// The number of boundary edges the distance is measured to.
    pub num_boundary_edges: usize,
    /// Output triangles above the bound at their centroid (0 unless refinement was
    /// stopped: Steiner cap, unsplittable boundary).
    pub num_oversized: usize,
}

/// The boundary-distance area bound, a function of position (see the module docs).
#[derive(Debug, Clone)]
pub struct BoundarySizing {
    grid: CappedDistance,
    tol: f64,
}

impl BoundarySizing {
    /// The rule for the boundary `segments` with tolerance `tol` (> 0, finite).
    pub fn new(segments: Vec<[P2; 2]>, tol: f64) -> Self {
        Self {
            grid: CappedDistance::new(segments, tol),
            tol,
        }
    }

    /// The tolerance.
    pub fn tolerance(&self) -> f64 {
        self.tol
    }

    /// The report of a refinement made with this rule.
    pub fn info(&self, out: &TriangleOutput) -> SizingInfo {
        SizingInfo {
            tolerance: self.tol,
            num_boundary_edges: self.grid.segments.len(),
            num_oversized: out
                .faces
                .iter()
                .filter(|f| {
                    let [a, b, c] = f.map(|v| out.vertices[v as usize]);
                    area(&out.vertices, f) > self.triangle_bound(a, b, c)
                })
                .count(),
        }
    }

    /// The area bound of the triangle `(a, b, c)`: [`BoundarySizing::area_bound`] at its
    /// centroid.
    pub fn triangle_bound(&self, a: P2, b: P2, c: P2) -> f64 {
        self.area_bound([(a[0] + b[0] + c[0]) / 3.0, (a[1] + b[1] + c[1]) / 3.0])
    }

    /// The area bound at `p`: the equilateral triangle whose edge is the [`metric`] there.
    pub fn area_bound(&self, p: P2) -> f64 {
        let l = metric(self.grid.distance(p), self.tol);
        0.25 * 3f64.sqrt() * l * l
    }
}

/// The edges of `triangles` used by exactly one triangle (any orientation), sorted.
pub fn boundary_edges(triangles: &[[u32; 3]]) -> Vec<[u32; 2]> {
    let mut e: Vec<[u32; 2]> = triangles
        .iter()
        .flat_map(|t| (0..3).map(move |k| [t[k].min(t[(k + 1) % 3]), t[k].max(t[(k + 1) % 3])]))
        .collect();
    e.sort_unstable();
    let mut out = Vec::new();
    let mut i = 0;
    while i < e.len() {
        let mut j = i + 1;
        while j < e.len() && e[j] == e[i] {
            j += 1;
        }
        if j - i == 1 {
            out.push(e[i]);
        }
        i = j;
    }
    out
}

/// Distances to a set of segments, capped at `cap`: a uniform grid of cells at least
/// `cap` wide, so a query only looks at the 3×3 cells around it.
#[derive(Debug, Clone)]
pub struct CappedDistance {
    segments: Vec<[P2; 2]>,
    lo: P2,
    cell: f64,
    dims: [usize; 2],
    /// CSR: the segments overlapping each cell.
    start: Vec<usize>,
    items: Vec<u32>,
    cap: f64,
}

/// The grid never has more cells than this (cells grow instead).
const MAX_CELLS: usize = 1 << 22;

impl CappedDistance {
    /// The grid over `segments` for distances up to `cap` (> 0, finite).
    pub fn new(segments: Vec<[P2; 2]>, cap: f64) -> Self {
        let (lo, hi) = if segments.is_empty() {
            ([0.0; 2], [0.0; 2])
        } else {
            bounds(segments.iter().flatten().copied())
        };
        let mut cell = cap;
        let count = |cell: f64| -> [usize; 2] {
            std::array::from_fn(|k| (((hi[k] - lo[k]) / cell).floor() as usize).saturating_add(1))
        };
        let mut dims = count(cell);
        while dims[0].saturating_mul(dims[1]) > MAX_CELLS {
            cell *= 2.0;
            dims = count(cell);
        }
        let at =
            |p: f64, k: usize| (((p - lo[k]) / cell).floor().max(0.0) as usize).min(dims[k] - 1);
        let span = |s: &[P2; 2]| {
            let x = (at(s[0][0].min(s[1][0]), 0), at(s[0][0].max(s[1][0]), 0));
            let y = (at(s[0][1].min(s[1][1]), 1), at(s[0][1].max(s[1][1]), 1));
            (x, y)
        };
        let mut start = vec![0usize; dims[0] * dims[1] + 1];
        for s in &segments {
            let ((x0, x1), (y0, y1)) = span(s);
            for y in y0..=y1 {
                for x in x0..=x1 {
                    start[y * dims[0] + x + 1] += 1;
                }
            }
        }
        for i in 0..dims[0] * dims[1] {
            start[i + 1] += start[i];
        }
        let mut next = start.clone();
        let mut items = vec![0u32; start[dims[0] * dims[1]]];
        for (i, s) in segments.iter().enumerate() {
            let ((x0, x1), (y0, y1)) = span(s);
            for y in y0..=y1 {
                for x in x0..=x1 {
                    let c = y * dims[0] + x;
                    items[next[c]] = i as u32;
                    next[c] += 1;
                }
            }
        }
        Self {
            segments,
            lo,
            cell,
            dims,
            start,
            items,
            cap,
        }
    }

    /// min(cap, the distance from `p` to the nearest segment).
    pub fn distance(&self, p: P2) -> f64 {
        let mut best2 = f64::INFINITY;
        let cx = ((p[0] - self.lo[0]) / self.cell).floor();
        let cy = ((p[1] - self.lo[1]) / self.cell).floor();
        for dy in -1..=1 {
            for dx in -1..=1 {
                let (x, y) = (cx + dx as f64, cy + dy as f64);
                if x < 0.0 || y < 0.0 || x >= self.dims[0] as f64 || y >= self.dims[1] as f64 {
                    continue;
                }
                let c = y as usize * self.dims[0] + x as usize;
                for &i in &self.items[self.start[c]..self.start[c + 1]] {
                    best2 = best2.min(segment_distance2(p, &self.segments[i as usize]));
                }
            }
        }
        best2.sqrt().min(self.cap)
    }
}

/// The bounding box of `points` (lo > hi when there are none).
fn bounds(points: impl Iterator<Item = P2>) -> (P2, P2) {
    points.fold(
        ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]),
        |(lo, hi), p| {
            (
                [lo[0].min(p[0]), lo[1].min(p[1])],
                [hi[0].max(p[0]), hi[1].max(p[1])],
            )
        },
    )
}

/// Squared distance from `p` to the segment `s`.
fn segment_distance2(p: P2, s: &[P2; 2]) -> f64 {
    let (a, b) = (s[0], s[1]);
    let (ux, uy) = (b[0] - a[0], b[1] - a[1]);
    let (wx, wy) = (p[0] - a[0], p[1] - a[1]);
    let l2 = ux * ux + uy * uy;
    let t = if l2 > 0.0 {
        ((wx * ux + wy * uy) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let (dx, dy) = (wx - t * ux, wy - t * uy);
    dx * dx + dy * dy
}

/// PyMesh's metric: the target edge length `clamp(d / tol, 0.1, 1) · tol` at distance `d`.
pub fn metric(d: f64, tol: f64) -> f64 {
    (d / tol).clamp(0.1, 1.0) * tol
}

/// The boundary-distance rule for the triangulation `t` (its `points` and `triangles`;
/// the boundary is their edges used once). `tol`: the tolerance (None: the bounding-box
/// diagonal of the triangles / 20).
///
/// # Errors
/// [`TriangleError::Invalid`] when `t` has no triangles, a corner is out of range, or
/// `tol` is not positive and finite.
pub fn boundary_sizing(t: &Triangle, tol: Option<f64>) -> Result<BoundarySizing, TriangleError> {
    if t.triangles.is_empty() {
        return Err(TriangleError::Invalid(
            "the boundary-distance sizing refines a triangulation: give triangles".into(),
        ));
    }
    if let Some(&bad) = t
        .triangles
        .iter()
        .flatten()
        .find(|&&i| i as usize >= t.points.len())
    {
        return Err(TriangleError::Invalid(format!(
            "triangle corner {bad} is out of range ({} points)",
            t.points.len()
        )));
    }
    let tol = match tol {
        Some(x) => x,
        None => {
            let (lo, hi) = bounds(t.triangles.iter().flatten().map(|&i| t.points[i as usize]));
            (hi[0] - lo[0]).hypot(hi[1] - lo[1]) / 20.0
        }
    };
    if !(tol > 0.0 && tol.is_finite()) {
        return Err(TriangleError::Invalid(format!(
            "the sizing tolerance must be positive and finite, not {tol}"
        )));
    }
    let edges = boundary_edges(&t.triangles);
    Ok(BoundarySizing::new(
        edges
            .iter()
            .map(|e| [t.points[e[0] as usize], t.points[e[1] as usize]])
            .collect(),
        tol,
    ))
}

/// Refines the triangulation `t` (other options such as `min_angle` and `max_area` are
/// kept) with the boundary-distance rule of [`boundary_sizing`].
///
/// # Errors
/// Those of [`boundary_sizing`] and [`Triangle::run`].
pub fn refine_by_boundary_distance(
    t: &Triangle,
    tol: Option<f64>,
) -> Result<(TriangleOutput, SizingInfo), TriangleError> {
    let sizing = std::sync::Arc::new(boundary_sizing(t, tol)?);
    let mut input = t.clone();
    input.sizing = Some(sizing.clone());
    let out = input.run()?;
    let info = sizing.info(&out);
    Ok((out, info))
}

fn area(points: &[P2], f: &[u32; 3]) -> f64 {
    let (a, b, c) = (
        points[f[0] as usize],
        points[f[1] as usize],
        points[f[2] as usize],
    );
    0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])).abs()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn boundary_of_two_triangles() {
        let e = boundary_edges(&[[0, 1, 2], [0, 2, 3]]);
        assert_eq!(e, vec![[0, 1], [0, 3], [1, 2], [2, 3]]);
    }

    #[test]
    fn capped_distance_matches_brute_force() {
        let segs: Vec<[P2; 2]> = (0..40)
            .map(|i| {
                let a = i as f64 * 0.157;
                [[a.cos(), a.sin()], [(a + 0.157).cos(), (a + 0.157).sin()]]
            })
            .collect();
        for cap in [0.05, 0.3, 5.0] {
            let g = CappedDistance::new(segs.clone(), cap);
            for k in 0..500 {
                let p = [
                    (k as f64 * 0.731).sin() * 1.6,
                    (k as f64 * 0.377).cos() * 1.6,
                ];
                let want = segs
                    .iter()
                    .map(|s| segment_distance2(p, s))
                    .fold(f64::INFINITY, f64::min)
                    .sqrt()
                    .min(cap);
                assert_eq!(g.distance(p), want, "{p:?} cap {cap}");
            }
        }
    }

    #[test]
    fn metric_is_pymesh_rule() {
        assert_eq!(metric(0.0, 2.0), 0.2);
        assert_eq!(metric(1.0, 2.0), 1.0);
        assert_eq!(metric(7.0, 2.0), 2.0);
    }
}
