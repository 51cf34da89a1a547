//! A bounding-volume hierarchy of axis-aligned boxes over triangles, for
//! closest-point (distance) queries.
//!
//! Build: top-down, each node's triangles split at the median of their centroids
//! along the longest axis of the centroids' bounds (a balanced tree, depth
//! ⌈log₂(#F / 4)⌉ + 1), leaves of at most [`LEAF_SIZE`] triangles. The build is
//! sequential and deterministic: the same input gives the same tree.
//!
//! Query: depth-first, the nearer child first, pruning every box farther than the
//! best distance found so far (squared distances throughout). The closest point on
//! a triangle is Ericson's Voronoi-region method ("Real-Time Collision Detection",
//! 2005, §5.1.5): the point is classified against the vertex, edge and face
//! regions of the triangle with a few dot products, and projected onto the
//! feature whose region it is in. Degenerate triangles (repeated or collinear
//! corners) are handled as the union of their sides, so a triangle `[a, b, b]`
//! is the segment ab, which is how segment sets are queried too.
//!
//! The tree is immutable after the build and `Sync`: queries may run from many
//! rayon tasks at once, and a query's answer does not depend on the thread it
//! runs on.

use pymesh_core::Mesh;

use crate::AlgoError;

/// Most triangles in one leaf.
pub const LEAF_SIZE: usize = 4;

const NONE: u32 = u32::MAX;

/// The answer to a closest-point query.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClosestPoint {
    /// The closest point of the surface.
    pub point: [f64; 3],
    /// The input face it lies on (the first one met, for points at equal
    /// distance from several faces).
    pub face: u32,
    /// Squared distance from the query point to `point`.
    pub squared_distance: f64,
}

#[derive(Debug, Clone, Copy)]
struct Node {
    lo: [f64; 3],
    hi: [f64; 3],
    /// Leaf: first triangle slot; inner node: index of the left child (the right
    /// child follows it).
    first: u32,
    /// Leaf: number of triangles (> 0); inner node: 0.
    count: u32,
}

/// An AABB tree over the triangles of a surface (see the module documentation).
#[derive(Debug, Clone)]
pub struct AabbTree {
    nodes: Vec<Node>,
    /// Triangle corners in leaf order.
    tris: Vec<[[f64; 3]; 3]>,
    /// Input face index of each slot of `tris`.
    ids: Vec<u32>,
    /// Slot of each input face in `tris`.
    slot: Vec<u32>,
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn add_scaled(a: [f64; 3], t: f64, d: [f64; 3]) -> [f64; 3] {
    [a[0] + t * d[0], a[1] + t * d[1], a[2] + t * d[2]]
}

fn dist2(a: [f64; 3], b: [f64; 3]) -> f64 {
    let d = sub(a, b);
    dot(d, d)
}

/// Closest point to `p` on the segment ab (a point for a = b).
fn closest_on_segment(p: [f64; 3], a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    let ab = sub(b, a);
    let l = dot(ab, ab);
    if l <= 0.0 || !l.is_finite() {
        return a;
    }
    let t = (dot(sub(p, a), ab) / l).clamp(0.0, 1.0);
    add_scaled(a, t, ab)
}

/// Closest point to `p` on the triangle abc (Ericson's region method, §5.1.5 of
/// "Real-Time Collision Detection"). A degenerate triangle is the union of its
/// three sides. Exact up to the rounding of a few dot products.
pub fn closest_point_on_triangle(p: [f64; 3], a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> [f64; 3] {
    let ab = sub(b, a);
    let ac = sub(c, a);
    let ap = sub(p, a);
    let d1 = dot(ab, ap);
    let d2 = dot(ac, ap);
    if d1 <= 0.0 && d2 <= 0.0 {
        return a; // vertex region a
    }
    let bp = sub(p, b);
    let d3 = dot(ab, bp);
    let d4 = dot(ac, bp);
    if d3 >= 0.0 && d4 <= d3 {
        return b; // vertex region b
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        let v = d1 / (d1 - d3);
        if v.is_finite() {
            return add_scaled(a, v, ab); // edge region ab
        }
        return degenerate(p, a, b, c);
    }
    let cp = sub(p, c);
    let d5 = dot(ab, cp);
    let d6 = dot(ac, cp);
    if d6 >= 0.0 && d5 <= d6 {
        return c; // vertex region c
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        let w = d2 / (d2 - d6);
        if w.is_finite() {
            return add_scaled(a, w, ac); // edge region ac
        }
        return degenerate(p, a, b, c);
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0 {
        let w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
        if w.is_finite() {
            return add_scaled(b, w, sub(c, b)); // edge region bc
        }
        return degenerate(p, a, b, c);
    }
    // Face region: barycentric coordinates from the three region areas.
    let s = va + vb + vc;
    let (v, w) = (vb / s, vc / s);
    let q = [
        a[0] + ab[0] * v + ac[0] * w,
        a[1] + ab[1] * v + ac[1] * w,
        a[2] + ab[2] * v + ac[2] * w,
    ];
    if s > 0.0 && q.iter().all(|x| x.is_finite()) {
        q
    } else {
        degenerate(p, a, b, c)
    }
}

/// The closest point on the three sides (for a triangle without interior).
fn degenerate(p: [f64; 3], a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> [f64; 3] {
    let mut best = closest_on_segment(p, a, b);
    let mut d = dist2(p, best);
    for q in [closest_on_segment(p, b, c), closest_on_segment(p, c, a)] {
        let e = dist2(p, q);
        if e < d {
            (best, d) = (q, e);
        }
    }
    best
}

/// Squared distance from `p` to the box [lo, hi] (0 inside).
fn box_dist2(p: [f64; 3], lo: [f64; 3], hi: [f64; 3]) -> f64 {
    let mut s = 0.0;
    for k in 0..3 {
        let d = if p[k] < lo[k] {
            lo[k] - p[k]
        } else if p[k] > hi[k] {
            p[k] - hi[k]
        } else {
            0.0
        };
        s += d * d;
    }
    s
}

impl AabbTree {
    /// The tree over the triangles of `mesh` (2D meshes at z = 0).
    ///
    /// # Errors
    /// [`AlgoError::InvalidMesh`] for an invalid mesh or quad faces.
    pub fn from_mesh(mesh: &Mesh) -> Result<Self, AlgoError> {
        mesh.validate()
            .map_err(|e| AlgoError::InvalidMesh(e.to_string()))?;
        if mesh.vertex_per_face != 3 {
            return Err(AlgoError::InvalidMesh(
                "the AABB tree needs triangles, the faces are quads".into(),
            ));
        }
        Self::new(&mesh.vertices, mesh.dim, &mesh.faces)
    }

    /// The tree over triangles given as flat arrays: `vertices` #V × `dim`
    /// (`dim` 2 or 3; 2D points get z = 0), `faces` #F × 3 vertex indices.
    /// Face `i` of the answers is the `i`-th triangle of `faces`. Triangles may be
    /// degenerate (a repeated corner makes a segment or a point).
    ///
    /// # Errors
    /// [`AlgoError::InvalidMesh`] for a bad `dim`, array lengths that are not
    /// multiples of their strides, an index out of range, a non-finite coordinate
    /// of a used vertex, or more than 2³² − 2 triangles.
    pub fn new(vertices: &[f64], dim: usize, faces: &[u32]) -> Result<Self, AlgoError> {
        let bad = |why: String| Err(AlgoError::InvalidMesh(why));
        if dim != 2 && dim != 3 {
            return bad(format!("dimension must be 2 or 3, got {dim}"));
        }
        if !vertices.len().is_multiple_of(dim) || !faces.len().is_multiple_of(3) {
            return bad("vertex or face array length is not a multiple of its stride".into());
        }
        let nv = vertices.len() / dim;
        let nf = faces.len() / 3;
        if nf as u64 >= NONE as u64 {
            return bad(format!("{nf} triangles is too many for the tree"));
        }
        let point = |i: u32| -> [f64; 3] {
            let v = &vertices[i as usize * dim..(i as usize + 1) * dim];
            [v[0], v[1], if dim == 3 { v[2] } else { 0.0 }]
        };
        let mut tris = Vec::with_capacity(nf);
        for f in faces.chunks_exact(3) {
            if let Some(&i) = f.iter().find(|&&i| i as usize >= nv) {
                return bad(format!("face index {i} is out of range ({nv} vertices)"));
            }
            let t = [point(f[0]), point(f[1]), point(f[2])];
            if t.iter().flatten().any(|x| !x.is_finite()) {
                return bad("a triangle has a non-finite coordinate".into());
            }
            tris.push(t);
        }
        Ok(Self::from_triangles(tris))
    }

    /// The tree over `triangles` (finite corners; face `i` is `triangles[i]`).
    fn from_triangles(triangles: Vec<[[f64; 3]; 3]>) -> Self {
        let n = triangles.len();
        let centroids: Vec<[f64; 3]> = triangles
            .iter()
            .map(|t| std::array::from_fn(|k| (t[0][k] + t[1][k] + t[2][k]) / 3.0))
            .collect();
        let mut order: Vec<u32> = (0..n as u32).collect();
        let mut nodes = Vec::with_capacity(2 * n.div_ceil(LEAF_SIZE).max(1));
        nodes.push(Node {
            lo: [0.0; 3],
            hi: [0.0; 3],
            first: 0,
            count: 0,
        });
        if n > 0 {
            build(&mut nodes, 0, &mut order, 0, &triangles, &centroids);
        }
        let tris: Vec<[[f64; 3]; 3]> = order.iter().map(|&i| triangles[i as usize]).collect();
        let mut slot = vec![0u32; n];
        for (s, &i) in order.iter().enumerate() {
            slot[i as usize] = s as u32;
        }
        AabbTree {
            nodes,
            tris,
            ids: order,
            slot,
        }
    }

    /// Number of triangles.
    pub fn len(&self) -> usize {
        self.tris.len()
    }

    /// Whether the tree holds no triangle.
    pub fn is_empty(&self) -> bool {
        self.tris.is_empty()
    }

    /// The bounding box `(min, max)` of all triangles; `None` when empty.
    pub fn bounds(&self) -> Option<([f64; 3], [f64; 3])> {
        (!self.is_empty()).then(|| (self.nodes[0].lo, self.nodes[0].hi))
    }

    /// The closest point of the triangles to `p`; `None` when the tree is empty or
    /// `p` has a non-finite coordinate.
    pub fn closest_point(&self, p: [f64; 3]) -> Option<ClosestPoint> {
        self.query(p, None)
    }

    /// [`AabbTree::closest_point`] starting from face `hint` (an input face index;
    /// out of range = no hint): the answer is the same up to ties between faces at
    /// equal distance, and the query is faster when the hint is near the answer
    /// (e.g. the face found for the same point before it moved a little).
    pub fn closest_point_with_hint(&self, p: [f64; 3], hint: u32) -> Option<ClosestPoint> {
        self.query(p, Some(hint))
    }

    /// Squared distance from `p` to the triangles (∞ when empty, NaN for a
    /// non-finite point).
    pub fn squared_distance(&self, p: [f64; 3]) -> f64 {
        if p.iter().any(|x| !x.is_finite()) {
            return f64::NAN;
        }
        self.closest_point(p)
            .map_or(f64::INFINITY, |c| c.squared_distance)
    }

    fn query(&self, p: [f64; 3], hint: Option<u32>) -> Option<ClosestPoint> {
        if self.is_empty() || p.iter().any(|x| !x.is_finite()) {
            return None;
        }
        let mut best_d = f64::INFINITY;
        let mut best_slot = NONE;
        let mut best_p = p;
        if let Some(h) = hint
            && let Some(&s) = self.slot.get(h as usize)
        {
            let t = &self.tris[s as usize];
            best_p = closest_point_on_triangle(p, t[0], t[1], t[2]);
            best_d = dist2(p, best_p);
            best_slot = s;
        }
        // A balanced tree of < 2^32 triangles is at most 33 levels deep; the stack
        // holds at most one pending sibling per level.
        let mut stack = [(0u32, 0.0f64); 72];
        let mut top = 1;
        stack[0] = (0, box_dist2(p, self.nodes[0].lo, self.nodes[0].hi));
        while top > 0 {
            top -= 1;
            let (ni, d) = stack[top];
            if d >= best_d {
                continue;
            }
            let node = &self.nodes[ni as usize];
            if node.count > 0 {
                let start = node.first as usize;
                for s in start..start + node.count as usize {
                    let t = &self.tris[s];
                    let q = closest_point_on_triangle(p, t[0], t[1], t[2]);
                    let e = dist2(p, q);
                    if e < best_d {
                        (best_d, best_slot, best_p) = (e, s as u32, q);
                    }
                }
                continue;
            }
            let (l, r) = (node.first, node.first + 1);
            let dl = box_dist2(p, self.nodes[l as usize].lo, self.nodes[l as usize].hi);
            let dr = box_dist2(p, self.nodes[r as usize].lo, self.nodes[r as usize].hi);
            let (near, far) = if dr < dl {
                ((r, dr), (l, dl))
            } else {
                ((l, dl), (r, dr))
            };
            if far.1 < best_d && top < stack.len() {
                stack[top] = far;
                top += 1;
            }
            if near.1 < best_d && top < stack.len() {
                stack[top] = near;
                top += 1;
            }
        }
        (best_slot != NONE).then(|| ClosestPoint {
            point: best_p,
            face: self.ids[best_slot as usize],
            squared_distance: best_d,
        })
    }
}

/// Builds node `ni` over `order` (the slots from `offset` on), recursively.
fn build(
    nodes: &mut Vec<Node>,
    ni: usize,
    order: &mut [u32],
    offset: usize,
    tris: &[[[f64; 3]; 3]],
    centroids: &[[f64; 3]],
) {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    let mut clo = [f64::INFINITY; 3];
    let mut chi = [f64::NEG_INFINITY; 3];
    for &i in order.iter() {
        for q in &tris[i as usize] {
            for k in 0..3 {
                lo[k] = lo[k].min(q[k]);
                hi[k] = hi[k].max(q[k]);
            }
        }
        let c = centroids[i as usize];
        for k in 0..3 {
            clo[k] = clo[k].min(c[k]);
            chi[k] = chi[k].max(c[k]);
        }
    }
    nodes[ni].lo = lo;
    nodes[ni].hi = hi;
    if order.len() <= LEAF_SIZE {
        nodes[ni].first = offset as u32;
        nodes[ni].count = order.len() as u32;
        return;
    }
    let ext = [chi[0] - clo[0], chi[1] - clo[1], chi[2] - clo[2]];
    let axis = if ext[0] >= ext[1] && ext[0] >= ext[2] {
        0
    } else if ext[1] >= ext[2] {
        1
    } else {
        2
    };
    let mid = order.len() / 2;
    order.select_nth_unstable_by(mid, |&a, &b| {
        centroids[a as usize][axis]
            .total_cmp(&centroids[b as usize][axis])
            .then(a.cmp(&b))
    });
    let left = nodes.len();
    let empty = Node {
        lo: [0.0; 3],
        hi: [0.0; 3],
        first: 0,
        count: 0,
    };
    nodes.push(empty);
    nodes.push(empty);
    nodes[ni].first = left as u32;
    nodes[ni].count = 0;
    let (a, b) = order.split_at_mut(mid);
    build(nodes, left, a, offset, tris, centroids);
    build(nodes, left + 1, b, offset + mid, tris, centroids);
}

#[cfg(test)]
mod tests {
    use super::*;

    struct Rng(u64);

    impl Rng {
        fn next(&mut self) -> f64 {
            self.0 = self
                .0
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }
        fn point(&mut self, s: f64) -> [f64; 3] {
            [
                s * (self.next() - 0.5),
                s * (self.next() - 0.5),
                s * (self.next() - 0.5),
            ]
        }
    }

    #[test]
    fn triangle_matches_dense_sampling() {
        let mut rng = Rng(7);
        for _ in 0..300 {
            let (a, b, c) = (rng.point(2.0), rng.point(2.0), rng.point(2.0));
            let p = rng.point(4.0);
            let q = closest_point_on_triangle(p, a, b, c);
            let d = dist2(p, q);
            // q lies on the triangle: its distance to the plane and barycentrics.
            let n = 64;
            let mut best = f64::INFINITY;
            for i in 0..=n {
                for j in 0..=n - i {
                    let (u, v) = (i as f64 / n as f64, j as f64 / n as f64);
                    let s = [
                        a[0] + u * (b[0] - a[0]) + v * (c[0] - a[0]),
                        a[1] + u * (b[1] - a[1]) + v * (c[1] - a[1]),
                        a[2] + u * (b[2] - a[2]) + v * (c[2] - a[2]),
                    ];
                    best = best.min(dist2(p, s));
                }
            }
            assert!(d <= best + 1e-12, "{d} > sampled {best}");
            assert!(best.sqrt() - d.sqrt() < 0.05, "{d} far below {best}");
        }
    }

    #[test]
    fn degenerate_triangles_are_segments() {
        let (a, b) = ([0.0, 0.0, 0.0], [2.0, 0.0, 0.0]);
        let q = closest_point_on_triangle([1.0, 1.0, 0.0], a, b, b);
        assert_eq!(q, [1.0, 0.0, 0.0]);
        let q = closest_point_on_triangle([3.0, 1.0, 0.0], a, b, [1.0, 0.0, 0.0]);
        assert_eq!(q, [2.0, 0.0, 0.0]);
        let q = closest_point_on_triangle([5.0, 1.0, 0.0], a, a, a);
        assert_eq!(q, a);
    }

    #[test]
    fn tree_matches_brute_force() {
        let mut rng = Rng(11);
        for &n in &[1usize, 3, 10, 200, 2000] {
            let mut v = Vec::new();
            let mut f = Vec::new();
            for i in 0..n {
                let c = rng.point(10.0);
                for _ in 0..3 {
                    let d = rng.point(1.0);
                    v.extend_from_slice(&[c[0] + d[0], c[1] + d[1], c[2] + d[2]]);
                }
                f.extend_from_slice(&[3 * i as u32, 3 * i as u32 + 1, 3 * i as u32 + 2]);
            }
            let tree = AabbTree::new(&v, 3, &f).unwrap();
            assert_eq!(tree.len(), n);
            let tri = |i: usize| -> [[f64; 3]; 3] {
                std::array::from_fn(|k| std::array::from_fn(|c| v[(3 * i + k) * 3 + c]))
            };
            for q in 0..200 {
                let p = rng.point(14.0);
                let (mut bd, mut bf) = (f64::INFINITY, 0);
                for i in 0..n {
                    let t = tri(i);
                    let d = dist2(p, closest_point_on_triangle(p, t[0], t[1], t[2]));
                    if d < bd {
                        (bd, bf) = (d, i);
                    }
                }
                let got = tree.closest_point(p).unwrap();
                assert_eq!(got.squared_distance, bd, "n {n} query {q}");
                assert_eq!(got.face as usize, bf);
                assert_eq!(dist2(p, got.point), bd);
                let hinted = tree.closest_point_with_hint(p, (q % n) as u32).unwrap();
                assert_eq!(hinted.squared_distance, bd);
                assert_eq!(tree.closest_point_with_hint(p, u32::MAX - 3), Some(got));
            }
        }
    }

    #[test]
    fn empty_and_bad_inputs() {
        let t = AabbTree::new(&[], 3, &[]).unwrap();
        assert!(t.is_empty() && t.closest_point([0.0; 3]).is_none());
        assert!(t.bounds().is_none());
        assert!(AabbTree::new(&[0.0; 6], 3, &[0, 1, 2]).is_err());
        assert!(AabbTree::new(&[0.0; 6], 4, &[0, 1, 0]).is_err());
        assert!(AabbTree::new(&[0.0, f64::NAN, 0.0], 3, &[0, 0, 0]).is_err());
        let t = AabbTree::new(&[0.0, 0.0, 1.0, 0.0, 0.0, 1.0], 2, &[0, 1, 2]).unwrap();
        let c = t.closest_point([0.25, 0.25, 2.0]).unwrap();
        assert_eq!(
            (c.point, c.face, c.squared_distance),
            ([0.25, 0.25, 0.0], 0, 4.0)
        );
        assert!(t.closest_point([f64::NAN, 0.0, 0.0]).is_none());
    }
}
