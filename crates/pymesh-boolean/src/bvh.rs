//! A bounding-volume hierarchy over axis-aligned boxes: the broad phase.
//!
//! Boxes ordered along a Morton curve of their centres (ties broken by index, so the
//! tree is a function of the input alone), split at the median, leaves of up to
//! [`LEAF`] boxes. Box tests
//! are closed (touching boxes overlap) and exact on the input doubles, so no
//! intersecting pair is ever missed.

/// An axis-aligned box `[lo, hi]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aabb {
    pub lo: [f64; 3],
    pub hi: [f64; 3],
}

impl Aabb {
    pub const EMPTY: Aabb = Aabb {
        lo: [f64::INFINITY; 3],
        hi: [f64::NEG_INFINITY; 3],
    };

    /// The box of a set of points.
    pub fn of(points: &[[f64; 3]]) -> Aabb {
        let mut b = Aabb::EMPTY;
        for p in points {
            b.grow(*p);
        }
        b
    }

    #[inline]
    pub fn grow(&mut self, p: [f64; 3]) {
        for ((lo, hi), x) in self.lo.iter_mut().zip(&mut self.hi).zip(p) {
            *lo = lo.min(x);
            *hi = hi.max(x);
        }
    }

    #[inline]
    pub fn union(&self, o: &Aabb) -> Aabb {
        let mut b = *self;
        for k in 0..3 {
            b.lo[k] = b.lo[k].min(o.lo[k]);
            b.hi[k] = b.hi[k].max(o.hi[k]);
        }
        b
    }

    /// Closed overlap, without branches (the hot test of every traversal).
    #[inline(always)]
    pub fn overlaps(&self, o: &Aabb) -> bool {
        (self.lo[0] <= o.hi[0])
            & (o.lo[0] <= self.hi[0])
            & (self.lo[1] <= o.hi[1])
            & (o.lo[1] <= self.hi[1])
            & (self.lo[2] <= o.hi[2])
            & (o.lo[2] <= self.hi[2])
    }

    /// Whether the segment `p → q` may meet the box: a slab test on the box grown by a
    /// relative margin far above the test's rounding error, so it never says no wrongly.
    pub fn may_meet_segment(&self, p: [f64; 3], q: [f64; 3]) -> bool {
        let (mut t0, mut t1) = (0.0f64, 1.0f64);
        for k in 0..3 {
            let pad = 1e-9 * (self.hi[k] - self.lo[k]).abs()
                + 1e-12
                    * (self.lo[k]
                        .abs()
                        .max(self.hi[k].abs())
                        .max(p[k].abs())
                        .max(q[k].abs()))
                + f64::MIN_POSITIVE;
            let (lo, hi) = (self.lo[k] - pad, self.hi[k] + pad);
            let d = q[k] - p[k];
            if d == 0.0 {
                if p[k] < lo || p[k] > hi {
                    return false;
                }
                continue;
            }
            let (mut a, mut b) = ((lo - p[k]) / d, (hi - p[k]) / d);
            if a > b {
                std::mem::swap(&mut a, &mut b);
            }
            t0 = t0.max(a - 1e-9);
            t1 = t1.min(b + 1e-9);
            if t0 > t1 {
                return false;
            }
        }
        true
    }
}

use rayon::prelude::*;

/// Boxes per leaf.
pub const LEAF: usize = 4;

#[derive(Clone, Debug)]
struct Node {
    bbox: Aabb,
    /// Internal: index of the right child (the left one follows the node);
    /// leaf: start in `order`.
    index: u32,
    /// 0 for internal nodes, else the number of boxes of the leaf.
    count: u32,
}

/// The hierarchy; `order` lists box indices leaf by leaf.
#[derive(Clone, Debug)]
pub struct Bvh {
    nodes: Vec<Node>,
    order: Vec<u32>,
    boxes: Vec<Aabb>,
}

impl Bvh {
    /// Builds the tree over `boxes` (which it keeps): the boxes sorted along a Morton
    /// curve of their centres (parallel sort, ties by index), then split at the median
    /// of that order, node boxes bottom-up. Linear after the sort.
    pub fn new(boxes: Vec<Aabb>) -> Bvh {
        let n = boxes.len();
        let mut nodes = Vec::with_capacity(2 * n / LEAF + 2);
        if n == 0 {
            return Bvh {
                nodes,
                order: Vec::new(),
                boxes,
            };
        }
        let centre = |b: &Aabb| [0, 1, 2].map(|k| 0.5 * b.lo[k] + 0.5 * b.hi[k]);
        let (lo, hi) = boxes
            .par_iter()
            .map(|b| {
                let c = centre(b);
                (c, c)
            })
            .reduce(
                || ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]),
                |a, b| {
                    (
                        [0, 1, 2].map(|k| a.0[k].min(b.0[k])),
                        [0, 1, 2].map(|k| a.1[k].max(b.1[k])),
                    )
                },
            );
        let scale = [0, 1, 2].map(|k| {
            let d = hi[k] - lo[k];
            if d > 0.0 && d.is_finite() {
                2097151.0 / d
            } else {
                0.0
            }
        });
        let mut keyed: Vec<(u64, u32)> = boxes
            .par_iter()
            .enumerate()
            .map(|(i, b)| {
                let c = centre(b);
                let q =
                    [0, 1, 2].map(|k| (((c[k] - lo[k]) * scale[k]).max(0.0) as u64).min(2097151));
                (morton(q), i as u32)
            })
            .collect();
        keyed.par_sort_unstable();
        let order: Vec<u32> = keyed.into_iter().map(|(_, i)| i).collect();
        build(&mut nodes, &order, 0, n, &boxes);
        Bvh {
            nodes,
            order,
            boxes,
        }
    }

    pub fn boxes(&self) -> &[Aabb] {
        &self.boxes
    }

    /// Calls `f(i)` for every box `i` that overlaps `query` (closed test).
    pub fn for_each_overlap(&self, query: &Aabb, mut f: impl FnMut(u32)) {
        self.traverse(
            |b| b.overlaps(query),
            |i, b| {
                if b.overlaps(query) {
                    f(i)
                }
            },
        );
    }

    /// Calls `f(i)` for every box `i` the segment `p → q` may meet (conservative).
    pub fn for_each_on_segment(&self, p: [f64; 3], q: [f64; 3], mut f: impl FnMut(u32)) {
        self.traverse(
            |b| b.may_meet_segment(p, q),
            |i, b| {
                if b.may_meet_segment(p, q) {
                    f(i)
                }
            },
        );
    }

    /// Every pair `(i, j)`, `i < j`, of overlapping boxes (closed test), in the order
    /// of [`Self::self_join`].
    pub fn overlapping_pairs(&self) -> Vec<(u32, u32)> {
        self.self_join(&|i, j| Some((i, j)))
    }

    /// `f(i, j)` for every pair `i < j` of overlapping boxes, keeping the `Some`s: a
    /// simultaneous descent of the tree against itself, in parallel near the root, so
    /// the pairs are never stored. The order is the descent's (parallel branches are
    /// concatenated in a fixed order), the same for any thread count.
    pub fn self_join<T: Send>(&self, f: &(impl Fn(u32, u32) -> Option<T> + Sync)) -> Vec<T> {
        if self.nodes.is_empty() {
            return Vec::new();
        }
        self.join_within(0, f)
    }

    fn is_leaf(&self, n: u32) -> bool {
        self.nodes[n as usize].count > 0
    }

    fn children(&self, n: u32) -> (u32, u32) {
        (n + 1, self.nodes[n as usize].index)
    }

    fn leaf_boxes(&self, n: u32) -> &[u32] {
        let node = &self.nodes[n as usize];
        &self.order[node.index as usize..(node.index + node.count) as usize]
    }

    /// The join inside node `a`: sequential for small subtrees, three parallel
    /// branches (concatenated in order) for large ones.
    fn join_within<T: Send>(&self, a: u32, f: &(impl Fn(u32, u32) -> Option<T> + Sync)) -> Vec<T> {
        if self.is_leaf(a) || self.nodes[a as usize].index - a <= 8192 {
            let mut out = Vec::new();
            self.within_into(a, &mut out, &mut Vec::new(), f);
            return out;
        }
        let (l, r) = self.children(a);
        let ((mut x, y), z) = rayon::join(
            || rayon::join(|| self.join_within(l, f), || self.join_within(r, f)),
            || {
                let mut out = Vec::new();
                self.between_into(l, r, &mut out, &mut Vec::new(), f);
                out
            },
        );
        x.reserve(y.len() + z.len());
        x.extend(y);
        x.extend(z);
        x
    }

    fn within_into<T>(
        &self,
        a: u32,
        out: &mut Vec<T>,
        stack: &mut Vec<(u32, u32)>,
        f: &impl Fn(u32, u32) -> Option<T>,
    ) {
        if self.is_leaf(a) {
            let ids = self.leaf_boxes(a);
            for (x, &i) in ids.iter().enumerate() {
                for &j in &ids[x + 1..] {
                    if self.boxes[i as usize].overlaps(&self.boxes[j as usize]) {
                        out.extend(f(i.min(j), i.max(j)));
                    }
                }
            }
            return;
        }
        let (l, r) = self.children(a);
        self.within_into(l, out, stack, f);
        self.within_into(r, out, stack, f);
        self.between_into(l, r, out, stack, f);
    }

    /// The join between nodes `a` and `b`; `stack` is scratch space.
    fn between_into<T>(
        &self,
        a: u32,
        b: u32,
        out: &mut Vec<T>,
        stack: &mut Vec<(u32, u32)>,
        f: &impl Fn(u32, u32) -> Option<T>,
    ) {
        stack.clear();
        stack.push((a, b));
        while let Some((a, b)) = stack.pop() {
            if !self.nodes[a as usize]
                .bbox
                .overlaps(&self.nodes[b as usize].bbox)
            {
                continue;
            }
            match (self.is_leaf(a), self.is_leaf(b)) {
                (true, true) => {
                    for &i in self.leaf_boxes(a) {
                        let bi = &self.boxes[i as usize];
                        for &j in self.leaf_boxes(b) {
                            if bi.overlaps(&self.boxes[j as usize]) {
                                out.extend(f(i.min(j), i.max(j)));
                            }
                        }
                    }
                }
                (false, true) => {
                    let (l, r) = self.children(a);
                    stack.push((l, b));
                    stack.push((r, b));
                }
                (true, false) => {
                    let (l, r) = self.children(b);
                    stack.push((a, l));
                    stack.push((a, r));
                }
                (false, false) => {
                    // Descend the larger node.
                    let (sa, sb) = (
                        self.nodes[a as usize].index - a,
                        self.nodes[b as usize].index - b,
                    );
                    if sa >= sb {
                        let (l, r) = self.children(a);
                        stack.push((l, b));
                        stack.push((r, b));
                    } else {
                        let (l, r) = self.children(b);
                        stack.push((a, l));
                        stack.push((a, r));
                    }
                }
            }
        }
    }

    /// Depth-first over the nodes `enter` accepts; `leaf(i, box)` for their boxes.
    #[inline]
    fn traverse(&self, enter: impl Fn(&Aabb) -> bool, mut leaf: impl FnMut(u32, &Aabb)) {
        if self.nodes.is_empty() {
            return;
        }
        // Median splits keep the depth at most log2(n) + 1: a fixed stack suffices.
        let mut stack = [0u32; 64];
        let mut top = 1;
        while top > 0 {
            top -= 1;
            let n = stack[top];
            let node = &self.nodes[n as usize];
            if !enter(&node.bbox) {
                continue;
            }
            if node.count > 0 {
                for &i in &self.order[node.index as usize..(node.index + node.count) as usize] {
                    leaf(i, &self.boxes[i as usize]);
                }
            } else {
                stack[top] = node.index;
                stack[top + 1] = n + 1;
                top += 2;
            }
        }
    }
}

/// Interleaves the bits of three 21-bit coordinates.
fn morton(q: [u64; 3]) -> u64 {
    fn spread(mut x: u64) -> u64 {
        x &= 0x1f_ffff;
        x = (x | x << 32) & 0x1f00000000ffff;
        x = (x | x << 16) & 0x1f0000ff0000ff;
        x = (x | x << 8) & 0x100f00f00f00f00f;
        x = (x | x << 4) & 0x10c30c30c30c30c3;
        x = (x | x << 2) & 0x1249249249249249;
        x
    }
    spread(q[0]) | spread(q[1]) << 1 | spread(q[2]) << 2
}

/// Builds the subtree over `order[start..end]`; returns its box.
fn build(nodes: &mut Vec<Node>, order: &[u32], start: usize, end: usize, boxes: &[Aabb]) -> Aabb {
    let me = nodes.len();
    nodes.push(Node {
        bbox: Aabb::EMPTY,
        index: start as u32,
        count: (end - start) as u32,
    });
    let bbox = if end - start <= LEAF {
        order[start..end]
            .iter()
            .fold(Aabb::EMPTY, |b, &i| b.union(&boxes[i as usize]))
    } else {
        let mid = start + (end - start) / 2;
        nodes[me].count = 0;
        let l = build(nodes, order, start, mid, boxes);
        nodes[me].index = nodes.len() as u32;
        let r = build(nodes, order, mid, end, boxes);
        l.union(&r)
    };
    nodes[me].bbox = bbox;
    bbox
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_exactly_the_overlapping_boxes() {
        let boxes: Vec<Aabb> = (0..200)
            .map(|i| {
                let x = (i * 37 % 101) as f64;
                let y = (i * 11 % 17) as f64;
                Aabb {
                    lo: [x, y, 0.0],
                    hi: [x + 3.0, y + 2.0, 1.0],
                }
            })
            .collect();
        let bvh = Bvh::new(boxes.clone());
        for q in &boxes {
            let mut got = Vec::new();
            bvh.for_each_overlap(q, |i| got.push(i));
            got.sort();
            let want: Vec<u32> = (0..200)
                .filter(|&i| boxes[i as usize].overlaps(q))
                .collect();
            assert_eq!(got, want);
        }
        let mut want = Vec::new();
        for i in 0..200u32 {
            for j in i + 1..200 {
                if boxes[i as usize].overlaps(&boxes[j as usize]) {
                    want.push((i, j));
                }
            }
        }
        let mut got = bvh.overlapping_pairs();
        got.sort();
        assert_eq!(got, want);
        let mut hits = Vec::new();
        bvh.for_each_on_segment([-1.0, 0.5, 0.5], [200.0, 0.5, 0.5], |i| hits.push(i));
        for i in 0..200u32 {
            let b = &boxes[i as usize];
            if b.lo[1] <= 0.5 && b.hi[1] >= 0.5 {
                assert!(hits.contains(&i));
            }
        }
    }
}
