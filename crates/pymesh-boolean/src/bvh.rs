//! A bounding-volume hierarchy over axis-aligned boxes: the broad phase.
//!
//! Median split on the longest axis of the centroids (ties broken by index, so the
//! tree is a function of the input alone), leaves of up to [`LEAF`] boxes. Box tests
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

    #[inline]
    pub fn overlaps(&self, o: &Aabb) -> bool {
        (0..3).all(|k| self.lo[k] <= o.hi[k] && o.lo[k] <= self.hi[k])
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
    /// Builds the tree over `boxes` (which it keeps).
    pub fn new(boxes: Vec<Aabb>) -> Bvh {
        let centroids: Vec<[f64; 3]> = boxes
            .iter()
            .map(|b| [0, 1, 2].map(|k| 0.5 * b.lo[k] + 0.5 * b.hi[k]))
            .collect();
        let mut order: Vec<u32> = (0..boxes.len() as u32).collect();
        let mut nodes = Vec::with_capacity(2 * boxes.len() / LEAF + 1);
        if !boxes.is_empty() {
            build(&mut nodes, &mut order, 0, &boxes, &centroids);
        }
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
        if self.nodes.is_empty() {
            return;
        }
        let mut stack = vec![0u32];
        while let Some(n) = stack.pop() {
            let node = &self.nodes[n as usize];
            if !node.bbox.overlaps(query) {
                continue;
            }
            if node.count > 0 {
                for &i in &self.order[node.index as usize..(node.index + node.count) as usize] {
                    if self.boxes[i as usize].overlaps(query) {
                        f(i);
                    }
                }
            } else {
                stack.push(node.index);
                stack.push(n + 1);
            }
        }
    }

    /// Calls `f(i)` for every box `i` the segment `p → q` may meet (conservative).
    pub fn for_each_on_segment(&self, p: [f64; 3], q: [f64; 3], mut f: impl FnMut(u32)) {
        if self.nodes.is_empty() {
            return;
        }
        let mut stack = vec![0u32];
        while let Some(n) = stack.pop() {
            let node = &self.nodes[n as usize];
            if !node.bbox.may_meet_segment(p, q) {
                continue;
            }
            if node.count > 0 {
                for &i in &self.order[node.index as usize..(node.index + node.count) as usize] {
                    if self.boxes[i as usize].may_meet_segment(p, q) {
                        f(i);
                    }
                }
            } else {
                stack.push(node.index);
                stack.push(n + 1);
            }
        }
    }
}

fn build(nodes: &mut Vec<Node>, order: &mut [u32], start: usize, boxes: &[Aabb], c: &[[f64; 3]]) {
    let bbox = order
        .iter()
        .fold(Aabb::EMPTY, |b, &i| b.union(&boxes[i as usize]));
    let me = nodes.len();
    nodes.push(Node {
        bbox,
        index: start as u32,
        count: order.len() as u32,
    });
    if order.len() <= LEAF {
        return;
    }
    let cb = order.iter().fold(Aabb::EMPTY, |mut b, &i| {
        b.grow(c[i as usize]);
        b
    });
    let axis = (0..3)
        .max_by(|&a, &b| (cb.hi[a] - cb.lo[a]).total_cmp(&(cb.hi[b] - cb.lo[b])))
        .unwrap_or(0);
    let mid = order.len() / 2;
    order.select_nth_unstable_by(mid, |&a, &b| {
        c[a as usize][axis]
            .total_cmp(&c[b as usize][axis])
            .then(a.cmp(&b))
    });
    let (left, right) = order.split_at_mut(mid);
    nodes[me].count = 0;
    build(nodes, left, start, boxes, c);
    nodes[me].index = nodes.len() as u32;
    build(nodes, right, start + mid, boxes, c);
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
