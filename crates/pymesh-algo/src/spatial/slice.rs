//! Planar cross-sections of a triangle mesh (PyMesh's `slice_mesh`).
//!
//! A slice is the plane `{x : d·x = h}` (`d` the unit direction, as rounded)
//! intersected with the triangles. Which side of the plane a vertex lies on is
//! decided exactly (a filtered float sign, exact dyadic arithmetic when the
//! filter cannot tell), and a vertex exactly on the plane counts as above it —
//! Simulation of Simplicity with the plane moved down by an infinitesimal — so
//! every triangle meets the plane in zero or one segment, and on a closed
//! oriented manifold the segments chain into closed loops. A crossing point is
//! computed once per edge (from its lower to its upper end, so both faces of the
//! edge get the same point); a vertex on the plane is its own crossing point,
//! exactly, and zero-length pieces through it are dropped.
//!
//! Segments are oriented by their face (from the edge entering the upper side to
//! the edge leaving it, in the face's order), so loops of an outward-oriented
//! closed surface run counter-clockwise seen from `+d`.

use pymesh_predicates::Dyadic;

use crate::AlgoError;

/// One cross-section: polylines through its own vertices.
#[derive(Debug, Clone, PartialEq)]
pub struct Slice {
    /// Offset of the plane along the unit direction.
    pub height: f64,
    /// Crossing points.
    pub vertices: Vec<[f64; 3]>,
    /// Polylines as vertex lists; a closed one does not repeat its first vertex.
    pub polylines: Vec<Polyline>,
}

/// A chain of crossing points.
#[derive(Debug, Clone, PartialEq)]
pub struct Polyline {
    /// Indices into [`Slice::vertices`].
    pub vertices: Vec<u32>,
    /// Whether the last vertex connects back to the first.
    pub closed: bool,
}

impl Slice {
    /// Total length of the polylines.
    pub fn length(&self) -> f64 {
        let d = |a: u32, b: u32| -> f64 {
            let (p, q) = (self.vertices[a as usize], self.vertices[b as usize]);
            ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt()
        };
        self.polylines
            .iter()
            .map(|l| {
                let v = &l.vertices;
                let open: f64 = v.windows(2).map(|w| d(w[0], w[1])).sum();
                if l.closed && v.len() > 1 {
                    open + d(v[v.len() - 1], v[0])
                } else {
                    open
                }
            })
            .sum()
    }

    /// Edges of the polylines as vertex pairs (closing edges included).
    pub fn edges(&self) -> Vec<[u32; 2]> {
        let mut e = Vec::new();
        for l in &self.polylines {
            let v = &l.vertices;
            e.extend(v.windows(2).map(|w| [w[0], w[1]]));
            if l.closed && v.len() > 2 {
                e.push([v[v.len() - 1], v[0]]);
            }
        }
        e
    }
}

/// The unit vector of `direction`.
///
/// # Errors
/// [`AlgoError::InvalidParameter`] for a zero or non-finite direction.
pub fn unit_direction(direction: [f64; 3]) -> Result<[f64; 3], AlgoError> {
    let n = direction.iter().map(|x| x * x).sum::<f64>().sqrt();
    if !(n > 0.0 && n.is_finite()) {
        return Err(AlgoError::InvalidParameter {
            name: "direction",
            why: "must be a non-zero finite vector".into(),
        });
    }
    Ok(direction.map(|x| x / n))
}

/// PyMesh's slice heights: `n` offsets along the unit `d`, evenly spaced strictly
/// between the lowest and the highest vertex (`min + (i + 1)(max − min)/(n + 1)`).
/// Empty for no vertex.
pub fn slice_heights(vertices: &[[f64; 3]], d: [f64; 3], n: usize) -> Vec<f64> {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in vertices {
        let h = d[0] * v[0] + d[1] * v[1] + d[2] * v[2];
        lo = lo.min(h);
        hi = hi.max(h);
    }
    if vertices.is_empty() {
        return Vec::new();
    }
    (0..n)
        .map(|i| lo + (i + 1) as f64 * (hi - lo) / (n + 1) as f64)
        .collect()
}

/// The exact sign of `d·v − h`.
fn side(d: [f64; 3], v: [f64; 3], h: f64) -> i8 {
    let s = d[0] * v[0] + d[1] * v[1] + d[2] * v[2] - h;
    let mag = (d[0] * v[0]).abs() + (d[1] * v[1]).abs() + (d[2] * v[2]).abs() + h.abs();
    // Four roundings of terms bounded by `mag`.
    if s.abs() > 8.0 * f64::EPSILON * mag {
        return if s > 0.0 { 1 } else { -1 };
    }
    let x = |f: f64| Dyadic::from_f64(f).unwrap_or_else(Dyadic::zero);
    let e = x(d[0]) * x(v[0]) + x(d[1]) * x(v[1]) + x(d[2]) * x(v[2]) - x(h);
    e.signum()
}

/// Where the plane meets an edge: a vertex on it, or inside the edge (lower end,
/// upper end).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Key {
    Vertex(u32),
    Edge(u32, u32),
}

/// Slices the triangles (`vertices` #V, `faces` #F × 3) by the planes
/// `d·x = h` for each of `heights` (`d` a unit vector, see [`unit_direction`]).
///
/// # Errors
/// [`AlgoError::InvalidMesh`] for a face length not a multiple of 3 or an index
/// out of range; [`AlgoError::InvalidParameter`] for a non-finite height.
pub fn slice_mesh(
    vertices: &[[f64; 3]],
    faces: &[u32],
    d: [f64; 3],
    heights: &[f64],
) -> Result<Vec<Slice>, AlgoError> {
    if !faces.len().is_multiple_of(3) {
        return Err(AlgoError::InvalidMesh(
            "face array length is not a multiple of 3".into(),
        ));
    }
    if let Some(&i) = faces.iter().find(|&&i| i as usize >= vertices.len()) {
        return Err(AlgoError::InvalidMesh(format!(
            "face index {i} is out of range ({} vertices)",
            vertices.len()
        )));
    }
    if heights.iter().any(|h| !h.is_finite()) {
        return Err(AlgoError::InvalidParameter {
            name: "heights",
            why: "must be finite".into(),
        });
    }
    use rayon::prelude::*;
    Ok(heights
        .par_iter()
        .map(|&h| slice_one(vertices, faces, d, h))
        .collect())
}

fn slice_one(vertices: &[[f64; 3]], faces: &[u32], d: [f64; 3], h: f64) -> Slice {
    let proj = |v: [f64; 3]| d[0] * v[0] + d[1] * v[1] + d[2] * v[2];
    let mut sides: Vec<i8> = vec![2; vertices.len()];
    let mut side_of = |i: u32| -> i8 {
        let s = &mut sides[i as usize];
        if *s == 2 {
            *s = side(d, vertices[i as usize], h);
        }
        *s
    };
    // Segments of the faces the plane crosses, as key pairs.
    let mut segs: Vec<(Key, Key)> = Vec::new();
    for f in faces.chunks_exact(3) {
        let (a, b, c) = (f[0], f[1], f[2]);
        // Quick reject on the projected range (the exact test only near the plane).
        let (pa, pb, pc) = (
            proj(vertices[a as usize]),
            proj(vertices[b as usize]),
            proj(vertices[c as usize]),
        );
        let lo = pa.min(pb).min(pc);
        let hi = pa.max(pb).max(pc);
        let slack = 8.0 * f64::EPSILON * (lo.abs().max(hi.abs()) + h.abs()) + f64::MIN_POSITIVE;
        if lo > h + slack || hi < h - slack {
            continue;
        }
        let up = [side_of(a) >= 0, side_of(b) >= 0, side_of(c) >= 0];
        if up[0] == up[1] && up[1] == up[2] {
            continue;
        }
        let v = [a, b, c];
        let mut enter = None;
        let mut leave = None;
        for k in 0..3 {
            let (p, q) = (v[k], v[(k + 1) % 3]);
            let (up_p, up_q) = (up[k], up[(k + 1) % 3]);
            if !up_p && up_q {
                enter = Some(key(p, q, side_of(q)));
            } else if up_p && !up_q {
                leave = Some(key(q, p, side_of(p)));
            }
        }
        if let (Some(e), Some(l)) = (enter, leave)
            && e != l
        {
            segs.push((e, l));
        }
    }
    // Vertices: the distinct keys, in key order.
    let mut keys: Vec<Key> = segs.iter().flat_map(|&(a, b)| [a, b]).collect();
    keys.sort_unstable();
    keys.dedup();
    let id = |k: Key| keys.binary_search(&k).expect("every key is listed") as u32;
    let points: Vec<[f64; 3]> = keys
        .iter()
        .map(|&k| match k {
            Key::Vertex(i) => vertices[i as usize],
            Key::Edge(lo, hi) => crossing(vertices[lo as usize], vertices[hi as usize], d, h),
        })
        .collect();
    let edges: Vec<[u32; 2]> = segs.iter().map(|&(a, b)| [id(a), id(b)]).collect();
    Slice {
        height: h,
        vertices: points,
        polylines: chain(keys.len(), &edges),
    }
}

/// The key of the crossing on the edge from `lo` (below) to `hi` (on or above).
fn key(lo: u32, hi: u32, side_hi: i8) -> Key {
    if side_hi == 0 {
        Key::Vertex(hi)
    } else {
        Key::Edge(lo, hi)
    }
}

/// The point of segment `a` (below) → `b` (above) on the plane.
fn crossing(a: [f64; 3], b: [f64; 3], d: [f64; 3], h: f64) -> [f64; 3] {
    let pa = d[0] * a[0] + d[1] * a[1] + d[2] * a[2];
    let pb = d[0] * b[0] + d[1] * b[1] + d[2] * b[2];
    let t = if pb > pa {
        ((h - pa) / (pb - pa)).clamp(0.0, 1.0)
    } else {
        0.5
    };
    std::array::from_fn(|k| a[k] + t * (b[k] - a[k]))
}

/// Chains directed segments into polylines: first the open ones from their
/// starts (nodes with more out- than in-segments), then the closed ones, each
/// walk taking the lowest unused segment out of its node.
fn chain(n: usize, edges: &[[u32; 2]]) -> Vec<Polyline> {
    let mut start = vec![0u32; n + 1];
    let mut indeg = vec![0u32; n];
    for e in edges {
        start[e[0] as usize + 1] += 1;
        indeg[e[1] as usize] += 1;
    }
    for i in 0..n {
        start[i + 1] += start[i];
    }
    let mut out = vec![0u32; edges.len()];
    let mut fill = start.clone();
    for (s, e) in edges.iter().enumerate() {
        out[fill[e[0] as usize] as usize] = s as u32;
        fill[e[0] as usize] += 1;
    }
    let mut next = start.clone(); // next unused out-slot per node
    let mut used = vec![false; edges.len()];
    let mut take = |v: usize, used: &mut Vec<bool>| -> Option<usize> {
        while next[v] < start[v + 1] {
            let s = out[next[v] as usize] as usize;
            next[v] += 1;
            if !used[s] {
                used[s] = true;
                return Some(s);
            }
        }
        None
    };
    let mut lines = Vec::new();
    let sources: Vec<usize> = (0..n)
        .filter(|&v| start[v + 1] - start[v] > indeg[v])
        .collect();
    let mut walk = |v0: usize, used: &mut Vec<bool>, lines: &mut Vec<Polyline>| {
        while let Some(s) = take(v0, used) {
            let mut line = vec![v0 as u32];
            let mut v = edges[s][1] as usize;
            loop {
                if v == v0 {
                    lines.push(Polyline {
                        vertices: line,
                        closed: true,
                    });
                    break;
                }
                line.push(v as u32);
                match take(v, used) {
                    Some(t) => v = edges[t][1] as usize,
                    None => {
                        lines.push(Polyline {
                            vertices: line,
                            closed: false,
                        });
                        break;
                    }
                }
            }
        }
    };
    for v in sources {
        walk(v, &mut used, &mut lines);
    }
    for v in 0..n {
        walk(v, &mut used, &mut lines);
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An icosahedron subdivided `k` times and projected to the unit sphere.
    fn sphere(k: usize) -> (Vec<[f64; 3]>, Vec<u32>) {
        let t = (1.0 + 5f64.sqrt()) / 2.0;
        let mut v: Vec<[f64; 3]> = vec![
            [-1.0, t, 0.0],
            [1.0, t, 0.0],
            [-1.0, -t, 0.0],
            [1.0, -t, 0.0],
            [0.0, -1.0, t],
            [0.0, 1.0, t],
            [0.0, -1.0, -t],
            [0.0, 1.0, -t],
            [t, 0.0, -1.0],
            [t, 0.0, 1.0],
            [-t, 0.0, -1.0],
            [-t, 0.0, 1.0],
        ];
        let mut f: Vec<u32> = vec![
            0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4, 11, 10, 2, 10, 7,
            6, 7, 1, 8, 3, 9, 4, 3, 4, 2, 3, 2, 6, 3, 6, 8, 3, 8, 9, 4, 9, 5, 2, 4, 11, 6, 2, 10,
            8, 6, 7, 9, 8, 1,
        ];
        for _ in 0..k {
            let mut mid = std::collections::BTreeMap::new();
            let mut nf = Vec::new();
            for t in f.chunks_exact(3) {
                let mut m = [0u32; 3];
                for e in 0..3 {
                    let (a, b) = (t[e].min(t[(e + 1) % 3]), t[e].max(t[(e + 1) % 3]));
                    m[e] = *mid.entry((a, b)).or_insert_with(|| {
                        let (p, q) = (v[a as usize], v[b as usize]);
                        v.push(std::array::from_fn(|k| 0.5 * (p[k] + q[k])));
                        v.len() as u32 - 1
                    });
                }
                nf.extend_from_slice(&[t[0], m[0], m[2], t[1], m[1], m[0], t[2], m[2], m[1]]);
                nf.extend_from_slice(&m);
            }
            f = nf;
        }
        for p in &mut v {
            let n = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
            *p = p.map(|x| x / n);
        }
        (v, f)
    }

    #[test]
    fn sphere_slices_are_closed_circles() {
        let (v, f) = sphere(4);
        let d = unit_direction([0.3, -0.2, 1.0]).unwrap();
        let hs = slice_heights(&v, d, 7);
        let slices = slice_mesh(&v, &f, d, &hs).unwrap();
        // Longest edge of the sphere mesh bounds how far a chord is from the circle.
        let emax = f
            .chunks_exact(3)
            .flat_map(|t| [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])])
            .map(|(a, b)| {
                let (p, q) = (v[a as usize], v[b as usize]);
                ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt()
            })
            .fold(0.0, f64::max);
        for s in &slices {
            assert_eq!(s.polylines.len(), 1, "one loop at h = {}", s.height);
            assert!(s.polylines[0].closed);
            let r = (1.0 - s.height * s.height).sqrt();
            let circle = 2.0 * std::f64::consts::PI * r;
            let l = s.length();
            // The section of the inscribed polyhedron lies inside the circle's
            // disk and within emax²/2 of the sphere.
            assert!(l < circle, "{l} vs {circle}");
            assert!(l > circle * (1.0 - emax * emax), "{l} vs {circle}");
            for p in &s.vertices {
                let h = d[0] * p[0] + d[1] * p[1] + d[2] * p[2];
                assert!((h - s.height).abs() < 1e-12);
            }
        }
    }

    #[test]
    fn planes_through_vertices_keep_loops_closed() {
        // Slices of the cube [0,1]³ at its vertex heights along z and (1,1,1).
        let c = |i: u32| -> [f64; 3] { [(i & 1) as f64, (i >> 1 & 1) as f64, (i >> 2) as f64] };
        let v: Vec<[f64; 3]> = (0..8).map(c).collect();
        let f: Vec<u32> = vec![
            0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6, 0, 1, 5, 0, 5, 4, 2, 6, 7, 2, 7, 3, 0, 4, 6, 0, 6,
            2, 1, 3, 7, 1, 7, 5,
        ];
        let s = slice_mesh(&v, &f, [0.0, 0.0, 1.0], &[0.0, 0.5, 1.0]).unwrap();
        // Vertices on the plane count as above it (the plane moved down by an
        // infinitesimal): at z = 0 the whole cube is above, no section; at z = 1
        // the section runs just below the top, the top square.
        assert!(s[0].polylines.is_empty());
        for sl in &s[1..] {
            assert_eq!(sl.polylines.len(), 1, "z = {}", sl.height);
            assert!(sl.polylines[0].closed);
            assert!((sl.length() - 4.0).abs() < 1e-15, "{}", sl.length());
        }
        let d = unit_direction([1.0, 1.0, 1.0]).unwrap();
        let hs = [1.0 / 3f64.sqrt(), 2.0 / 3f64.sqrt()];
        for sl in slice_mesh(&v, &f, d, &hs).unwrap() {
            assert_eq!(sl.polylines.len(), 1);
            assert!(sl.polylines[0].closed);
            // The sections through three vertices are triangles of side √2.
            assert!(
                (sl.length() - 3.0 * 2f64.sqrt()).abs() < 1e-12,
                "{}",
                sl.length()
            );
        }
    }

    #[test]
    fn open_surfaces_give_open_polylines() {
        let v = vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 1.0]];
        let s = slice_mesh(&v, &[0, 1, 2], [0.0, 0.0, 1.0], &[0.5]).unwrap();
        assert_eq!(s[0].polylines.len(), 1);
        assert!(!s[0].polylines[0].closed);
        assert_eq!(s[0].vertices.len(), 2);
        assert!(slice_mesh(&v, &[0, 1, 3], [0.0, 0.0, 1.0], &[0.5]).is_err());
        assert!(unit_direction([0.0; 3]).is_err());
    }
}
