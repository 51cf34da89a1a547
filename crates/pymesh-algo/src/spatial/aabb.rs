//! The exact closest point on one triangle, and [`AabbTree`], the name the
//! older callers use for the shared [`Bvh`](super::Bvh).
//!
//! The closest point on a triangle is Ericson's Voronoi-region method
//! ("Real-Time Collision Detection", 2005, §5.1.5): the point is classified
//! against the vertex, edge and face regions of the triangle with a few dot
//! products, and projected onto the feature whose region it is in. Degenerate
//! triangles (repeated or collinear corners) are handled as the union of their
//! sides, so a triangle `[a, b, b]` is the segment ab, which is how segment sets
//! are queried too.

pub use super::bvh::ClosestPoint;

/// The shared BVH under its older name (same tree, same queries).
pub type AabbTree = super::bvh::Bvh;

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
