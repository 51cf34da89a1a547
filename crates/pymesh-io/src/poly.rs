//! Polygon faces as read from a file, and PyMesh's face policy: triangle-only and
//! quad-only inputs keep their faces; any other mix is triangulated (quads split
//! (0,1,2),(0,2,3), larger polygons ear-clipped with exact orientation tests).

use pymesh_core::predicates::orient2d;

use crate::ReadInfo;

/// Faces of any arity (≥ 3), flat, in file order.
#[derive(Default, Debug)]
pub(crate) struct Polygons {
    idx: Vec<u32>,
    arity: Vec<u32>,
    all3: bool,
    all4: bool,
}

/// The faces a reader hands to the mesh.
#[derive(Debug)]
pub(crate) struct Faces {
    pub faces: Vec<u32>,
    pub vertex_per_face: usize,
    /// For each output face, the input polygon it came from (only when triangulated).
    pub source: Option<Vec<u32>>,
}

impl Polygons {
    pub(crate) fn new() -> Self {
        Polygons {
            idx: Vec::new(),
            arity: Vec::new(),
            all3: true,
            all4: true,
        }
    }

    pub(crate) fn reserve(&mut self, faces: usize, corners: usize) {
        self.arity.reserve(faces);
        self.idx.reserve(corners);
    }

    /// Adds one polygon (the caller has dropped those with fewer than 3 corners).
    pub(crate) fn push(&mut self, face: &[u32]) {
        debug_assert!(face.len() >= 3);
        self.all3 &= face.len() == 3;
        self.all4 &= face.len() == 4;
        self.idx.extend_from_slice(face);
        self.arity.push(face.len() as u32);
    }

    /// Number of corners held.
    pub(crate) fn len(&self) -> usize {
        self.idx.len()
    }

    /// Sets corner `at` (a position in push order) to vertex `v`.
    pub(crate) fn set(&mut self, at: usize, v: u32) {
        self.idx[at] = v;
    }

    /// Adds the polygons of `other` after these.
    pub(crate) fn append(&mut self, other: Polygons) {
        if self.arity.is_empty() {
            *self = other;
            return;
        }
        self.all3 &= other.all3;
        self.all4 &= other.all4;
        self.idx.extend_from_slice(&other.idx);
        self.arity.extend_from_slice(&other.arity);
    }

    /// Applies the face policy. `vertices` (stride `dim`) are needed to ear-clip.
    pub(crate) fn finish(self, vertices: &[f64], dim: usize, info: &mut ReadInfo) -> Faces {
        if self.arity.is_empty() || self.all3 {
            return Faces {
                faces: self.idx,
                vertex_per_face: 3,
                source: None,
            };
        }
        if self.all4 {
            return Faces {
                faces: self.idx,
                vertex_per_face: 4,
                source: None,
            };
        }
        let mut faces = Vec::with_capacity(self.idx.len() * 2);
        let mut source = Vec::with_capacity(self.idx.len());
        let mut tris = Vec::new();
        let mut fans = 0usize;
        let mut start = 0usize;
        for (fi, &k) in self.arity.iter().enumerate() {
            let f = &self.idx[start..start + k as usize];
            start += k as usize;
            match f.len() {
                3 => {
                    faces.extend_from_slice(f);
                    source.push(fi as u32);
                }
                4 => {
                    faces.extend_from_slice(&[f[0], f[1], f[2], f[0], f[2], f[3]]);
                    source.extend_from_slice(&[fi as u32, fi as u32]);
                }
                _ => {
                    let pts: Vec<[f64; 3]> = f
                        .iter()
                        .map(|&v| {
                            let p = &vertices[v as usize * dim..(v as usize + 1) * dim];
                            if dim == 2 {
                                [p[0], p[1], 0.0]
                            } else {
                                [p[0], p[1], p[2]]
                            }
                        })
                        .collect();
                    tris.clear();
                    if !triangulate(&pts, &mut tris) {
                        fans += 1;
                    }
                    for t in &tris {
                        faces.extend_from_slice(&[f[t[0]], f[t[1]], f[t[2]]]);
                        source.push(fi as u32);
                    }
                }
            }
        }
        info.triangulated = true;
        info.num_triangles_made = source.len();
        if fans > 0 {
            info.notes.push(format!(
                "{fans} polygon(s) could not be ear-clipped (degenerate or self-overlapping) and were fan-triangulated"
            ));
        }
        Faces {
            faces,
            vertex_per_face: 3,
            source: Some(source),
        }
    }
}

/// Repeats the rows of a per-polygon attribute for the faces made from each polygon.
pub(crate) fn spread_rows(values: &[f64], width: usize, source: &[u32]) -> Vec<f64> {
    let mut out = Vec::with_capacity(source.len() * width);
    for &s in source {
        let s = s as usize;
        out.extend_from_slice(&values[s * width..(s + 1) * width]);
    }
    out
}

/// Ear-clips a polygon of `n ≥ 3` corners into `n - 2` triangles of local indices,
/// in the polygon's winding. The polygon is projected onto the coordinate plane most
/// orthogonal to its Newell normal. Returns `false` when it had to fall back to a fan
/// (degenerate polygon, or no ear left).
pub(crate) fn triangulate(p: &[[f64; 3]], out: &mut Vec<[usize; 3]>) -> bool {
    let n = p.len();
    if n == 3 {
        out.push([0, 1, 2]);
        return true;
    }
    // Newell normal.
    let mut nn = [0.0f64; 3];
    for i in 0..n {
        let a = p[i];
        let b = p[(i + 1) % n];
        nn[0] += (a[1] - b[1]) * (a[2] + b[2]);
        nn[1] += (a[2] - b[2]) * (a[0] + b[0]);
        nn[2] += (a[0] - b[0]) * (a[1] + b[1]);
    }
    let ax = (0..3)
        .max_by(|&i, &j| nn[i].abs().total_cmp(&nn[j].abs()))
        .unwrap_or(2);
    if nn[ax] == 0.0 || !nn[ax].is_finite() {
        fan(&(0..n).collect::<Vec<_>>(), out);
        return false;
    }
    // Cyclic projection keeps the winding counter-clockwise when nn[ax] > 0.
    let (u, v) = match ax {
        0 => (1, 2),
        1 => (2, 0),
        _ => (0, 1),
    };
    let (u, v) = if nn[ax] > 0.0 { (u, v) } else { (v, u) };
    let q: Vec<[f64; 2]> = p.iter().map(|c| [c[u], c[v]]).collect();

    let mut ring: Vec<usize> = (0..n).collect();
    let mut i = 0usize;
    let mut misses = 0usize;
    while ring.len() > 3 {
        let m = ring.len();
        let (a, b, c) = (ring[(i + m - 1) % m], ring[i % m], ring[(i + 1) % m]);
        if is_ear(&q, &ring, a, b, c) {
            out.push([a, b, c]);
            ring.remove(i % m);
            misses = 0;
            // Stay near the clipped corner: its neighbours may have become ears.
            i = (i % m + ring.len() - 1) % ring.len();
        } else {
            misses += 1;
            if misses >= m {
                fan(&ring, out);
                return false;
            }
            i = (i + 1) % m;
        }
    }
    out.push([ring[0], ring[1], ring[2]]);
    true
}

fn is_ear(q: &[[f64; 2]], ring: &[usize], a: usize, b: usize, c: usize) -> bool {
    let (pa, pb, pc) = (q[a], q[b], q[c]);
    if orient2d(pa, pb, pc) <= 0 {
        return false;
    }
    for &j in ring {
        if j == a || j == b || j == c {
            continue;
        }
        let pj = q[j];
        if pj == pa || pj == pb || pj == pc {
            continue;
        }
        if orient2d(pa, pb, pj) >= 0 && orient2d(pb, pc, pj) >= 0 && orient2d(pc, pa, pj) >= 0 {
            return false;
        }
    }
    true
}

fn fan(ring: &[usize], out: &mut Vec<[usize; 3]>) {
    for k in 1..ring.len() - 1 {
        out.push([ring[0], ring[k], ring[k + 1]]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn area2(p: &[[f64; 3]], t: [usize; 3]) -> f64 {
        let (a, b, c) = (p[t[0]], p[t[1]], p[t[2]]);
        (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    }

    #[test]
    fn l_shape_is_ear_clipped_with_its_winding() {
        // A concave L (8 corners, counter-clockwise in the z=0 plane).
        let p: Vec<[f64; 3]> = [
            [0., 0.],
            [2., 0.],
            [2., 1.],
            [1., 1.],
            [1., 2.],
            [0., 2.],
            [0., 1.5],
            [0., 1.],
        ]
        .iter()
        .map(|c| [c[0], c[1], 0.0])
        .collect();
        let mut t = Vec::new();
        assert!(triangulate(&p, &mut t));
        assert_eq!(t.len(), 6);
        let total: f64 = t.iter().map(|&t| area2(&p, t)).sum();
        assert_eq!(total, 6.0); // twice the area 3
        assert!(t.iter().all(|&t| area2(&p, t) >= 0.0));
        // Clockwise input gives clockwise triangles.
        let rev: Vec<[f64; 3]> = p.iter().rev().copied().collect();
        let mut t = Vec::new();
        assert!(triangulate(&rev, &mut t));
        assert!(t.iter().all(|&t| area2(&rev, t) <= 0.0));
    }

    #[test]
    fn degenerate_polygon_falls_back_to_a_fan() {
        let p = vec![
            [0., 0., 0.],
            [1., 0., 0.],
            [2., 0., 0.],
            [3., 0., 0.],
            [4., 0., 0.],
        ];
        let mut t = Vec::new();
        assert!(!triangulate(&p, &mut t));
        assert_eq!(t.len(), 3);
    }

    #[test]
    fn mixed_faces_are_triangulated_with_sources() {
        let v = vec![0., 0., 0., 1., 0., 0., 1., 1., 0., 0., 1., 0., 2., 0., 0.];
        let mut p = Polygons::new();
        p.push(&[0, 1, 2, 3]);
        p.push(&[1, 4, 2]);
        let mut info = ReadInfo::default();
        let f = p.finish(&v, 3, &mut info);
        assert_eq!(f.faces, vec![0, 1, 2, 0, 2, 3, 1, 4, 2]);
        assert_eq!(f.source, Some(vec![0, 0, 1]));
        assert!(info.triangulated);
        assert_eq!(info.num_triangles_made, 3);
        let mut p = Polygons::new();
        p.push(&[0, 1, 2, 3]);
        let f = p.finish(&v, 3, &mut ReadInfo::default());
        assert_eq!((f.vertex_per_face, f.source), (4, None));
    }
}
