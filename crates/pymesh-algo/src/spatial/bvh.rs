//! The bounding-volume hierarchy every spatial query shares: a binary tree of
//! axis-aligned boxes over triangles.
//!
//! Build (linear BVH: Lauterbach et al. 2009, "Fast BVH construction on GPUs";
//! Karras 2012, "Maximizing parallelism in the construction of BVHs, octrees and
//! k-d trees"): the triangles' centroids are quantised to 21 bits per axis inside
//! the centroids' bounds and sorted by their Morton code (ties by face index);
//! a node's sorted range is split where the highest bit in which its codes differ
//! flips (the middle when all codes are equal), so nodes are cells of the implicit
//! octree, down to leaves of at most [`LEAF_SIZE`] triangles. The top of the tree
//! is split sequentially into ranges of fewer than `PAR_BUILD` triangles, those
//! subtrees are built in parallel, then laid out in depth-first order: the tree
//! depends only on the input, not on the thread count. An inner node's left child
//! follows it; its right child is named.
//!
//! Closest point (the query of PyMesh's `distance_to_mesh`): depth first, nearer
//! child first, pruning boxes farther than the best answer so far; at equal
//! squared distance the lowest face index wins, so answers do not depend on the
//! traversal. The point–triangle step is Ericson's ([`closest_point_on_triangle`]).
//! Batches of queries ([`Bvh::closest_points`]) run in Morton order in fixed chunks,
//! each query starting from its predecessor's face, which prunes most of the tree.
//!
//! The tree is immutable and `Sync`: queries may run from many threads at once.

use pymesh_core::Mesh;
use rayon::prelude::*;

use super::aabb::closest_point_on_triangle;
use crate::AlgoError;

/// Most triangles in one leaf.
pub const LEAF_SIZE: usize = 4;

/// Subtrees of fewer triangles are built on one thread.
const PAR_BUILD: usize = 1 << 14;

/// Queries per chunk of a batch (fixed, so results do not depend on threads).
const QUERY_CHUNK: usize = 256;

const NONE: u32 = u32::MAX;

/// A triangle as its three corners.
pub type Tri = [[f64; 3]; 3];

/// The answer to a closest-point query.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ClosestPoint {
    /// The closest point of the surface.
    pub point: [f64; 3],
    /// The input face it lies on (the lowest index among faces at the same
    /// squared distance).
    pub face: u32,
    /// Squared distance from the query point to `point`.
    pub squared_distance: f64,
}

/// One node of the tree.
#[derive(Debug, Clone, Copy, Default)]
pub struct Node {
    /// Box minimum.
    pub lo: [f64; 3],
    /// Box maximum.
    pub hi: [f64; 3],
    /// Leaf: first triangle slot; inner node: index of the right child (the left
    /// child is the next node).
    pub first: u32,
    /// Leaf: number of triangles (> 0); inner node: 0.
    pub count: u32,
}

impl Node {
    /// Whether the node is a leaf.
    #[inline]
    pub fn is_leaf(&self) -> bool {
        self.count > 0
    }

    /// The triangle slots of a leaf.
    #[inline]
    pub fn slots(&self) -> std::ops::Range<usize> {
        self.first as usize..(self.first + self.count) as usize
    }
}

/// A bounding-volume hierarchy over triangles (see the module documentation).
#[derive(Debug, Clone)]
pub struct Bvh {
    nodes: Vec<Node>,
    /// Triangle corners in leaf order.
    tris: Vec<Tri>,
    /// Input face index of each slot of `tris`.
    ids: Vec<u32>,
    /// Slot of each input face in `tris`.
    slot: Vec<u32>,
    /// Per slot: the unit normal and offset of the triangle's plane (zero for a
    /// degenerate triangle), for a cheap lower bound of the distance.
    planes: Vec<[f64; 4]>,
}

/// The plane `[n, n·a]` of a triangle, `n` of unit length; zero when degenerate.
fn plane_of(t: &Tri) -> [f64; 4] {
    let (u, v) = (sub(t[1], t[0]), sub(t[2], t[0]));
    let n = [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ];
    let l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
    if !(l > 0.0 && l.is_finite()) {
        return [0.0; 4];
    }
    let n = n.map(|x| x / l);
    [
        n[0],
        n[1],
        n[2],
        n[0] * t[0][0] + n[1] * t[0][1] + n[2] * t[0][2],
    ]
}

#[inline]
fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

#[inline]
fn dist2(a: [f64; 3], b: [f64; 3]) -> f64 {
    let d = sub(a, b);
    d[0] * d[0] + d[1] * d[1] + d[2] * d[2]
}

/// Squared distance from `p` to the box [lo, hi] (0 inside).
#[inline]
pub fn box_dist2(p: [f64; 3], lo: [f64; 3], hi: [f64; 3]) -> f64 {
    let mut s = 0.0;
    for k in 0..3 {
        let d = (lo[k] - p[k]).max(p[k] - hi[k]).max(0.0);
        s += d * d;
    }
    s
}

/// Spreads the low 21 bits of `x` to every third bit.
fn spread(x: u64) -> u64 {
    let mut x = x & 0x1f_ffff;
    x = (x | x << 32) & 0x1f00000000ffff;
    x = (x | x << 16) & 0x1f0000ff0000ff;
    x = (x | x << 8) & 0x100f00f00f00f00f;
    x = (x | x << 4) & 0x10c30c30c30c30c3;
    x = (x | x << 2) & 0x1249249249249249;
    x
}

/// The 63-bit Morton code of `p` in the box [lo, lo + 1/scale).
fn morton(p: [f64; 3], lo: [f64; 3], scale: [f64; 3]) -> u64 {
    let q = |k: usize| -> u64 {
        let t = ((p[k] - lo[k]) * scale[k]).clamp(0.0, 2_097_151.0);
        t as u64
    };
    spread(q(0)) | spread(q(1)) << 1 | spread(q(2)) << 2
}

/// Bounds `(lo, hi)` of points; `([∞; 3], [−∞; 3])` when empty.
fn bounds_of<'a>(points: impl Iterator<Item = &'a [f64; 3]>) -> ([f64; 3], [f64; 3]) {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for p in points {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    (lo, hi)
}

fn merge(a: ([f64; 3], [f64; 3]), b: ([f64; 3], [f64; 3])) -> ([f64; 3], [f64; 3]) {
    (
        std::array::from_fn(|k| a.0[k].min(b.0[k])),
        std::array::from_fn(|k| a.1[k].max(b.1[k])),
    )
}

/// Scale factors mapping the box [lo, hi] onto the 21-bit grid.
fn grid_scale(lo: [f64; 3], hi: [f64; 3]) -> [f64; 3] {
    std::array::from_fn(|k| {
        let e = hi[k] - lo[k];
        if e > 0.0 && e.is_finite() {
            2_097_151.0 / e
        } else {
            0.0
        }
    })
}

/// Morton order of points (ties by index), computed in parallel.
pub(crate) fn morton_order(points: &[[f64; 3]]) -> Vec<u32> {
    morton_sorted(points).0
}

/// Morton order of points (ties by index) and the sorted codes.
fn morton_sorted(points: &[[f64; 3]]) -> (Vec<u32>, Vec<u64>) {
    let (lo, hi) = points
        .par_chunks(4096)
        .map(|c| bounds_of(c.iter()))
        .reduce(|| ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]), merge);
    let scale = grid_scale(lo, hi);
    let mut keys: Vec<(u64, u32)> = points
        .par_iter()
        .enumerate()
        .map(|(i, &p)| (morton(p, lo, scale), i as u32))
        .collect();
    keys.par_sort_unstable();
    keys.into_par_iter().map(|(c, i)| (i, c)).unzip()
}

/// Where the sorted `codes` (≥ 2) split: the first code with the highest
/// differing bit set; the middle when all are equal.
fn split_point(codes: &[u64]) -> usize {
    let (first, last) = (codes[0], codes[codes.len() - 1]);
    if first == last {
        return codes.len() / 2;
    }
    let shift = 63 - (first ^ last).leading_zeros();
    let key = first >> shift;
    codes.partition_point(|&c| c >> shift == key)
}

/// Builds the subtree over slots `s..e` into `v` (inner nodes' right-child
/// indices relative to `v`); returns its box.
fn build_seq(v: &mut Vec<Node>, tris: &[Tri], codes: &[u64], s: usize, e: usize) -> Bounds {
    let me = v.len();
    v.push(Node::default());
    if e - s <= LEAF_SIZE {
        let b = bounds_of(tris[s..e].iter().flatten());
        v[me] = Node {
            lo: b.0,
            hi: b.1,
            first: s as u32,
            count: (e - s) as u32,
        };
        return b;
    }
    let mid = s + split_point(&codes[s..e]);
    let bl = build_seq(v, tris, codes, s, mid);
    let right = v.len();
    let br = build_seq(v, tris, codes, mid, e);
    let b = merge(bl, br);
    v[me] = Node {
        lo: b.0,
        hi: b.1,
        first: right as u32,
        count: 0,
    };
    b
}

type Bounds = ([f64; 3], [f64; 3]);

/// The top of the tree: splits down to ranges built as one task each.
enum Top {
    Task(usize),
    Split(Box<Top>, Box<Top>),
}

fn plan(codes: &[u64], s: usize, e: usize, tasks: &mut Vec<(usize, usize)>) -> Top {
    if e - s < PAR_BUILD {
        tasks.push((s, e));
        return Top::Task(tasks.len() - 1);
    }
    let mid = s + split_point(&codes[s..e]);
    let l = plan(codes, s, mid, tasks);
    let r = plan(codes, mid, e, tasks);
    Top::Split(Box::new(l), Box::new(r))
}

/// Lays the planned top and the built tasks out depth first; returns the box.
fn assemble(top: &Top, built: &[Vec<Node>], nodes: &mut Vec<Node>) -> Bounds {
    match top {
        Top::Task(i) => {
            let base = nodes.len() as u32;
            nodes.extend(built[*i].iter().map(|n| {
                let mut n = *n;
                if !n.is_leaf() {
                    n.first += base;
                }
                n
            }));
            (built[*i][0].lo, built[*i][0].hi)
        }
        Top::Split(l, r) => {
            let me = nodes.len();
            nodes.push(Node::default());
            let bl = assemble(l, built, nodes);
            let right = nodes.len();
            let br = assemble(r, built, nodes);
            let b = merge(bl, br);
            nodes[me] = Node {
                lo: b.0,
                hi: b.1,
                first: right as u32,
                count: 0,
            };
            b
        }
    }
}

impl Bvh {
    /// The tree over the triangles of `mesh` (2D meshes at z = 0).
    ///
    /// # Errors
    /// [`AlgoError::InvalidMesh`] for an invalid mesh or quad faces.
    pub fn from_mesh(mesh: &Mesh) -> Result<Self, AlgoError> {
        mesh.validate()
            .map_err(|e| AlgoError::InvalidMesh(e.to_string()))?;
        if mesh.vertex_per_face != 3 {
            return Err(AlgoError::InvalidMesh(
                "the BVH needs triangles, the faces are quads".into(),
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
        if let Some(&i) = faces.par_iter().find_first(|&&i| i as usize >= nv) {
            return bad(format!("face index {i} is out of range ({nv} vertices)"));
        }
        let point = |i: u32| -> [f64; 3] {
            let v = &vertices[i as usize * dim..(i as usize + 1) * dim];
            [v[0], v[1], if dim == 3 { v[2] } else { 0.0 }]
        };
        let tri_at = |i: usize| -> Tri {
            let f = &faces[3 * i..3 * i + 3];
            [point(f[0]), point(f[1]), point(f[2])]
        };
        let t = Self::from_parts(nf, tri_at);
        if t.tris
            .par_iter()
            .any(|t| t.iter().flatten().any(|x| !x.is_finite()))
        {
            return bad("a triangle has a non-finite coordinate".into());
        }
        Ok(t)
    }

    /// The tree over `triangles` (finite corners; face `i` is `triangles[i]`).
    pub fn from_triangles(triangles: Vec<Tri>) -> Self {
        Self::from_parts(triangles.len(), |i| triangles[i])
    }

    /// The tree over `n` triangles, triangle `i` given by `tri_at(i)`: centroids,
    /// Morton order, then the triangles gathered once, in leaf order.
    fn from_parts(n: usize, tri_at: impl Fn(usize) -> Tri + Sync) -> Self {
        if n == 0 {
            return Bvh {
                nodes: Vec::new(),
                tris: Vec::new(),
                ids: Vec::new(),
                slot: Vec::new(),
                planes: Vec::new(),
            };
        }
        let centroids: Vec<[f64; 3]> = (0..n)
            .into_par_iter()
            .map(|i| {
                let t = tri_at(i);
                std::array::from_fn(|k| (t[0][k] + t[1][k] + t[2][k]) / 3.0)
            })
            .collect();
        let (order, codes) = morton_sorted(&centroids);
        drop(centroids);
        let tris: Vec<Tri> = order.par_iter().map(|&i| tri_at(i as usize)).collect();
        let mut tasks = Vec::new();
        let top = plan(&codes, 0, n, &mut tasks);
        let built: Vec<Vec<Node>> = tasks
            .par_iter()
            .map(|&(s, e)| {
                let mut v = Vec::with_capacity(e - s + 1);
                build_seq(&mut v, &tris, &codes, s, e);
                v
            })
            .collect();
        let mut nodes = Vec::with_capacity(built.iter().map(Vec::len).sum::<usize>() + tasks.len());
        assemble(&top, &built, &mut nodes);
        let mut slot = vec![0u32; n];
        for (s, &i) in order.iter().enumerate() {
            slot[i as usize] = s as u32;
        }
        let planes = tris.par_iter().map(plane_of).collect();
        Bvh {
            nodes,
            tris,
            ids: order,
            slot,
            planes,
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

    /// The nodes, depth first (root at 0; empty for an empty tree).
    pub fn nodes(&self) -> &[Node] {
        &self.nodes
    }

    /// The triangles in leaf order (slot `s` is input face [`Bvh::face_of`]`(s)`).
    pub fn triangles(&self) -> &[Tri] {
        &self.tris
    }

    /// The input face index of slot `s`.
    #[inline]
    pub fn face_of(&self, s: usize) -> u32 {
        self.ids[s]
    }

    /// The bounding box `(min, max)` of all triangles; `None` when empty.
    pub fn bounds(&self) -> Option<([f64; 3], [f64; 3])> {
        self.nodes.first().map(|n| (n.lo, n.hi))
    }

    /// The closest point of the triangles to `p`; `None` when the tree is empty or
    /// `p` has a non-finite coordinate.
    pub fn closest_point(&self, p: [f64; 3]) -> Option<ClosestPoint> {
        self.query(p, NONE)
    }

    /// [`Bvh::closest_point`] starting from face `hint` (an input face index; out
    /// of range = no hint): the same answer, found faster when the hint is near it.
    pub fn closest_point_with_hint(&self, p: [f64; 3], hint: u32) -> Option<ClosestPoint> {
        self.query(p, hint)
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

    /// Closest points of many queries, in parallel (answer `i` for `points[i]`;
    /// `None` as [`Bvh::closest_point`]). The queries run in Morton order in fixed
    /// chunks, each starting from its predecessor's answer; the answers are the
    /// same as one by one, for any thread count.
    pub fn closest_points(&self, points: &[[f64; 3]]) -> Vec<Option<ClosestPoint>> {
        let order = morton_order(points);
        let sorted: Vec<Option<ClosestPoint>> = order
            .par_chunks(QUERY_CHUNK)
            .flat_map_iter(|chunk| self.chained(points, chunk))
            .collect();
        let mut out = vec![None; points.len()];
        for (k, &i) in order.iter().enumerate() {
            out[i as usize] = sorted[k];
        }
        out
    }

    /// The largest squared distance from `points` to the triangles, batched as
    /// [`Bvh::closest_points`] without storing the answers (0 without points; points
    /// with a non-finite coordinate, or an empty tree, count for nothing).
    pub fn farthest_squared_distance(&self, points: &[[f64; 3]]) -> f64 {
        morton_order(points)
            .par_chunks(QUERY_CHUNK)
            .map(|chunk| {
                self.chained(points, chunk)
                    .flatten()
                    .fold(0.0f64, |m, c| m.max(c.squared_distance))
            })
            .reduce(|| 0.0, f64::max)
    }

    /// The answers for `points[i]`, `i` in `chunk`, each query starting from the
    /// previous answer's face.
    fn chained<'a>(
        &'a self,
        points: &'a [[f64; 3]],
        chunk: &'a [u32],
    ) -> impl Iterator<Item = Option<ClosestPoint>> + 'a {
        let mut hint = NONE;
        chunk.iter().map(move |&i| {
            let r = self.query(points[i as usize], hint);
            if let Some(c) = r {
                hint = c.face;
            }
            r
        })
    }

    fn query(&self, p: [f64; 3], hint: u32) -> Option<ClosestPoint> {
        if self.is_empty() || p.iter().any(|x| !x.is_finite()) {
            return None;
        }
        let mut best_d = f64::INFINITY;
        let mut best_slot = NONE;
        let mut best_face = NONE;
        let mut best_p = p;
        if let Some(&s) = self.slot.get(hint as usize) {
            let t = &self.tris[s as usize];
            best_p = closest_point_on_triangle(p, t[0], t[1], t[2]);
            best_d = dist2(p, best_p);
            best_slot = s;
            best_face = hint;
        }
        // Depth ≤ 63 code bits + 32 middle splits of equal codes; the stack holds
        // one pending sibling per level.
        let mut stack = [(0u32, 0.0f64); 100];
        let mut top = 1;
        stack[0] = (0, box_dist2(p, self.nodes[0].lo, self.nodes[0].hi));
        while top > 0 {
            top -= 1;
            let (ni, d) = stack[top];
            // `>`, not `>=`: a box at the best distance may hold a lower face index.
            if d > best_d {
                continue;
            }
            let node = &self.nodes[ni as usize];
            if node.is_leaf() {
                for s in node.slots() {
                    // The plane's distance bounds the triangle's from below (with a
                    // margin for rounding, so near-ties are still decided exactly).
                    let pl = &self.planes[s];
                    let (a, b, c) = (pl[0] * p[0], pl[1] * p[1], pl[2] * p[2]);
                    let h = (a + b + c - pl[3]).abs();
                    let lb = h - 4.0 * f64::EPSILON * (a.abs() + b.abs() + c.abs() + pl[3].abs());
                    if lb > 0.0 && lb * lb > best_d * (1.0 + 1e-9) {
                        continue;
                    }
                    let t = &self.tris[s];
                    let q = closest_point_on_triangle(p, t[0], t[1], t[2]);
                    let e = dist2(p, q);
                    if e < best_d || (e == best_d && self.ids[s] < best_face) {
                        (best_d, best_slot, best_p) = (e, s as u32, q);
                        best_face = self.ids[s];
                    }
                }
                continue;
            }
            let (l, r) = (ni + 1, node.first);
            let (nl, nr) = (&self.nodes[l as usize], &self.nodes[r as usize]);
            let dl = box_dist2(p, nl.lo, nl.hi);
            let dr = box_dist2(p, nr.lo, nr.hi);
            let (near, far) = if dr < dl {
                ((r, dr), (l, dl))
            } else {
                ((l, dl), (r, dr))
            };
            if far.1 <= best_d {
                stack[top] = far;
                top += 1;
            }
            if near.1 <= best_d {
                stack[top] = near;
                top += 1;
            }
        }
        (best_slot != NONE).then_some(ClosestPoint {
            point: best_p,
            face: best_face,
            squared_distance: best_d,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn boxes_hold_their_triangles_and_the_layout_is_complete() {
        let mut s = 3u64;
        let mut rnd = || {
            s = s.wrapping_mul(6364136223846793005).wrapping_add(1);
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        let tris: Vec<Tri> = (0..20_000)
            .map(|_| {
                let c = [rnd() * 10.0, rnd(), rnd() * 3.0];
                std::array::from_fn(|_| std::array::from_fn(|k| c[k] + 0.1 * rnd()))
            })
            .collect();
        let t = Bvh::from_triangles(tris.clone());
        let mut seen = vec![false; tris.len()];
        let mut stack = vec![0usize];
        while let Some(i) = stack.pop() {
            let n = t.nodes[i];
            if n.is_leaf() {
                for s in n.slots() {
                    assert!(!seen[s]);
                    seen[s] = true;
                    assert_eq!(t.tris[s], tris[t.ids[s] as usize]);
                    for q in &t.tris[s] {
                        for (k, &x) in q.iter().enumerate() {
                            assert!(n.lo[k] <= x && x <= n.hi[k]);
                        }
                    }
                }
            } else {
                for c in [i + 1, n.first as usize] {
                    for k in 0..3 {
                        assert!(n.lo[k] <= t.nodes[c].lo[k] && t.nodes[c].hi[k] <= n.hi[k]);
                    }
                    stack.push(c);
                }
            }
        }
        assert!(seen.iter().all(|&x| x));
        // The same tree on one thread.
        let one = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build()
            .unwrap()
            .install(|| Bvh::from_triangles(tris.clone()));
        assert_eq!(one.ids, t.ids);
        assert_eq!(one.nodes.len(), t.nodes.len());
    }

    #[test]
    fn ties_go_to_the_lowest_face() {
        // Four copies of one triangle, given in different orders: face 0 wins.
        let tri = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
        let t = Bvh::from_triangles(vec![tri; 9]);
        for h in 0..9 {
            let c = t.closest_point_with_hint([0.2, 0.2, 1.0], h).unwrap();
            assert_eq!(c.face, 0);
            assert_eq!(c.squared_distance, 1.0);
        }
        let batch = t.closest_points(&[[0.2, 0.2, 1.0], [5.0, 5.0, 5.0]]);
        assert_eq!(batch[0].unwrap().face, 0);
    }
}
