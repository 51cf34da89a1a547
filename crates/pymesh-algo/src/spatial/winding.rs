//! Generalised winding numbers of triangle soups (PyMesh's
//! `compute_winding_number`).
//!
//! The winding number of a surface at `q` is the signed solid angle it covers
//! seen from `q`, over 4π (Jacobson, Kavan, Sorkine-Hornung 2013, "Robust
//! inside-outside segmentation using generalized winding numbers"): 1 inside a
//! closed outward-oriented surface, 0 outside, fractional for open surfaces and
//! soups. The solid angle of one triangle is Van Oosterom and Strackee's formula
//! (1983): `tan(Ω/2) = det[a b c] / (|a||b||c| + (a·b)|c| + (b·c)|a| + (c·a)|b|)`
//! with `a, b, c` the corners relative to `q`. A query in the plane of a triangle
//! (decided exactly by `orient3d`) gets 0 from it, the mean of the two sides, so a
//! point on a closed surface has ½ inside a face, the dihedral fraction on an
//! edge, the corner fraction at a vertex (PyMesh's test: ½, ¼, ⅛ on a box).
//!
//! - [`winding_number_exact`]: the direct sum over all triangles.
//! - [`FastWinding`]: Barill, Dickson, Schmidt, Levin, Jacobson 2018 ("Fast
//!   winding numbers for soups and clouds"): each BVH node stores the Taylor
//!   expansion, to order 2, of its triangles' dipole field about their
//!   area-weighted centre; a node seen from farther than `beta` × its radius is
//!   evaluated by its expansion, nearer nodes are opened, leaves near the query
//!   are summed exactly. The moments are integrated exactly over each triangle.
//!
//! Both run in parallel over queries and give the same numbers for any thread
//! count.

use rayon::prelude::*;

use super::bvh::{Bvh, Node, Tri, morton_order};

const FOUR_PI: f64 = 4.0 * std::f64::consts::PI;

/// Shewchuk's static error bound of the orient3d determinant (`(7 + 56ε)ε`).
const O3D_BOUND: f64 = 7.771_561_172_376_103e-16;

/// The signed solid angle of triangle `t` seen from `q` (in [−2π, 2π]; 0 when
/// `q` lies exactly in the triangle's plane).
#[inline]
pub fn solid_angle(t: &Tri, q: [f64; 3]) -> f64 {
    let a = [t[0][0] - q[0], t[0][1] - q[1], t[0][2] - q[2]];
    let b = [t[1][0] - q[0], t[1][1] - q[1], t[1][2] - q[2]];
    let c = [t[2][0] - q[0], t[2][1] - q[1], t[2][2] - q[2]];
    let bc = [
        b[1] * c[2] - b[2] * c[1],
        b[2] * c[0] - b[0] * c[2],
        b[0] * c[1] - b[1] * c[0],
    ];
    let mut det = a[0] * bc[0] + a[1] * bc[1] + a[2] * bc[2];
    let perm = a[2].abs() * ((b[0] * c[1]).abs() + (b[1] * c[0]).abs())
        + b[2].abs() * ((c[0] * a[1]).abs() + (c[1] * a[0]).abs())
        + c[2].abs() * ((a[0] * b[1]).abs() + (a[1] * b[0]).abs());
    if det.abs() <= O3D_BOUND * perm {
        // The sign of det = −orient3d(t0, t1, t2, q) is unsure: decide it exactly.
        let s = pymesh_predicates::orient3d(t[0], t[1], t[2], q);
        if s == 0 {
            return 0.0;
        }
        let m = det.abs().max(f64::MIN_POSITIVE);
        det = if s > 0 { -m } else { m };
    }
    let la = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
    let lb = (b[0] * b[0] + b[1] * b[1] + b[2] * b[2]).sqrt();
    let lc = (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt();
    let ab = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let bcd = b[0] * c[0] + b[1] * c[1] + b[2] * c[2];
    let ca = c[0] * a[0] + c[1] * a[1] + c[2] * a[2];
    let den = la * lb * lc + ab * lc + bcd * la + ca * lb;
    2.0 * det.atan2(den)
}

/// Exact (direct-sum) winding numbers of the triangles at each query point, in
/// parallel: `queries` #Q, answer `i` for `queries[i]` (NaN for a non-finite
/// query). Cost #Q × #F.
pub fn winding_number_exact(triangles: &[Tri], queries: &[[f64; 3]]) -> Vec<f64> {
    queries
        .par_iter()
        .with_min_len(16)
        .map(|&q| {
            if q.iter().any(|x| !x.is_finite()) {
                return f64::NAN;
            }
            triangles.iter().map(|t| solid_angle(t, q)).sum::<f64>() / FOUR_PI
        })
        .collect()
}

/// Order-2 expansion of a node's dipole field (see the module documentation).
#[derive(Debug, Clone, Copy, Default)]
struct Expansion {
    /// Expansion centre: the area-weighted centroid of the node's triangles.
    center: [f64; 3],
    /// Distance from `center` to the farthest corner (an upper bound).
    radius: f64,
    /// Σ area · normal.
    n: [f64; 3],
    /// Σ ∫ (x − center)_i n_k dA, as `m1[i][k]`.
    m1: [[f64; 3]; 3],
    /// Σ ∫ (x − center)_i (x − center)_j n_k dA for i ≤ j (00, 01, 02, 11, 12, 22),
    /// as `m2[ij][k]`.
    m2: [[f64; 3]; 6],
}

const PAIRS: [(usize, usize); 6] = [(0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)];

impl Expansion {
    /// The expansion of a set of triangles, about their area-weighted centroid.
    fn of_triangles(tris: &[Tri]) -> Self {
        let mut area = 0.0;
        let mut acc = [0.0; 3];
        for t in tris {
            let a = 0.5 * norm(cross(sub(t[1], t[0]), sub(t[2], t[0])));
            let c = centroid(t);
            area += a;
            for k in 0..3 {
                acc[k] += a * c[k];
            }
        }
        let center = if area > 0.0 {
            acc.map(|x| x / area)
        } else {
            let (lo, hi) = tri_bounds(tris);
            std::array::from_fn(|k| 0.5 * (lo[k] + hi[k]))
        };
        let mut e = Expansion {
            center,
            ..Default::default()
        };
        for t in tris {
            let nt = cross(sub(t[1], t[0]), sub(t[2], t[0])).map(|x| 0.5 * x);
            let c = centroid(t);
            let d = sub(c, center);
            // ∫_T (x−p)(x−p)ᵀ dA / area = d dᵀ + Σ (v−c)(v−c)ᵀ / 12.
            let mut s = [[0.0; 3]; 3];
            for i in 0..3 {
                for j in 0..3 {
                    s[i][j] = d[i] * d[j];
                }
            }
            for v in t {
                let w = sub(*v, c);
                for i in 0..3 {
                    for j in 0..3 {
                        s[i][j] += w[i] * w[j] / 12.0;
                    }
                }
            }
            for (k, &nk) in nt.iter().enumerate() {
                e.n[k] += nk;
                for (row, &di) in e.m1.iter_mut().zip(&d) {
                    row[k] += di * nk;
                }
                for (p, &(i, j)) in PAIRS.iter().enumerate() {
                    e.m2[p][k] += s[i][j] * nk;
                }
            }
            for v in t {
                e.radius = e.radius.max(norm(sub(*v, center)));
            }
        }
        e
    }

    /// The union of two expansions, moved to their common area-weighted centre.
    fn merge(a: &Expansion, wa: f64, b: &Expansion, wb: f64, fallback: [f64; 3]) -> Self {
        let w = wa + wb;
        let center = if w > 0.0 {
            std::array::from_fn(|k| (wa * a.center[k] + wb * b.center[k]) / w)
        } else {
            fallback
        };
        let mut e = Expansion {
            center,
            ..Default::default()
        };
        for c in [a, b] {
            let d = sub(c.center, center);
            e.radius = e.radius.max(norm(d) + c.radius);
            for k in 0..3 {
                e.n[k] += c.n[k];
                for (i, &di) in d.iter().enumerate() {
                    e.m1[i][k] += c.m1[i][k] + di * c.n[k];
                }
                for (p, &(i, j)) in PAIRS.iter().enumerate() {
                    e.m2[p][k] +=
                        c.m2[p][k] + d[i] * c.m1[j][k] + d[j] * c.m1[i][k] + d[i] * d[j] * c.n[k];
                }
            }
        }
        e
    }

    /// The coefficients [`Expansion::eval`] reads.
    fn packed(&self) -> Packed {
        let m = &self.m2;
        // Σ_ij y_i M_ijj + … : 2 Σ_ij y_i M_ijj + Σ_k y_k Σ_i M_iik = y · g.
        let c1 = [
            m[0][0] + m[1][1] + m[2][2],
            m[1][0] + m[3][1] + m[4][2],
            m[2][0] + m[4][1] + m[5][2],
        ];
        let c2: [f64; 3] = std::array::from_fn(|k| m[0][k] + m[3][k] + m[5][k]);
        let mut w = [0.0; 37];
        w[..3].copy_from_slice(&self.center);
        w[3..6].copy_from_slice(&self.n);
        for i in 0..3 {
            w[6 + 3 * i..9 + 3 * i].copy_from_slice(&self.m1[i]);
        }
        w[15] = self.m1[0][0] + self.m1[1][1] + self.m1[2][2];
        for k in 0..3 {
            w[16 + k] = 2.0 * c1[k] + c2[k];
        }
        // Rows 00, 11, 22, 01, 02, 12 with the off-diagonal ones doubled.
        for (r, (src, f)) in [(0, 1.0), (3, 1.0), (5, 1.0), (1, 2.0), (2, 2.0), (4, 2.0)]
            .iter()
            .enumerate()
        {
            for k in 0..3 {
                w[19 + 3 * r + k] = f * m[*src][k];
            }
        }
        Packed(w)
    }
}

/// An [`Expansion`] as the numbers its evaluation needs: centre (0..3), Σ a n
/// (3..6), M1 (6..15), tr M1 (15), g (16..19), M2 rows 00 11 22 2·01 2·02 2·12
/// (19..37).
#[derive(Debug, Clone, Copy)]
struct Packed([f64; 37]);

impl Packed {
    /// 4π × the expansion's winding number at `q` (`y = center − q`, `r = |y|`).
    #[inline]
    fn eval(&self, q: [f64; 3]) -> f64 {
        let w = &self.0;
        let y = [w[0] - q[0], w[1] - q[1], w[2] - q[2]];
        let r2 = y[0] * y[0] + y[1] * y[1] + y[2] * y[2];
        // One square root and one division: the divider is the scarce unit.
        let inv_r = 1.0 / r2.sqrt();
        let inv_r2 = inv_r * inv_r;
        let i3 = inv_r2 * inv_r;
        let i5 = i3 * inv_r2;
        let i7 = i5 * inv_r2;
        let t0 = (y[0] * w[3] + y[1] * w[4] + y[2] * w[5]) * i3;
        let mut ymy = 0.0;
        for i in 0..3 {
            ymy += y[i] * (w[6 + 3 * i] * y[0] + w[7 + 3 * i] * y[1] + w[8 + 3 * i] * y[2]);
        }
        let t1 = w[15] * i3 - 3.0 * ymy * i5;
        let g = y[0] * w[16] + y[1] * w[17] + y[2] * w[18];
        let p = [
            y[0] * y[0],
            y[1] * y[1],
            y[2] * y[2],
            y[0] * y[1],
            y[0] * y[2],
            y[1] * y[2],
        ];
        let mut s3 = 0.0;
        for k in 0..3 {
            let mut qk = 0.0;
            for (r, pr) in p.iter().enumerate() {
                qk += pr * w[19 + 3 * r + k];
            }
            s3 += y[k] * qk;
        }
        let t2 = 0.5 * (-3.0 * g * i5 + 15.0 * s3 * i7);
        t0 + t1 + t2
    }
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn norm(a: [f64; 3]) -> f64 {
    (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt()
}

fn centroid(t: &Tri) -> [f64; 3] {
    std::array::from_fn(|k| (t[0][k] + t[1][k] + t[2][k]) / 3.0)
}

fn tri_bounds(tris: &[Tri]) -> ([f64; 3], [f64; 3]) {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for p in tris.iter().flatten() {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    (lo, hi)
}

/// Below this many nodes a subtree's expansions are computed on one thread.
const PAR_PRECOMPUTE: usize = 1 << 12;

/// Fills `out` (the expansions of the subtree rooted at `ni`, `out[0]` = node
/// `ni`) and returns the subtree's total area.
fn precompute(bvh: &Bvh, ni: usize, out: &mut [(Expansion, f64)]) -> f64 {
    let node = bvh.nodes()[ni];
    if node.is_leaf() {
        let tris = &bvh.triangles()[node.slots()];
        let area = tris
            .iter()
            .map(|t| 0.5 * norm(cross(sub(t[1], t[0]), sub(t[2], t[0]))))
            .sum();
        out[0] = (Expansion::of_triangles(tris), area);
        return area;
    }
    let r = node.first as usize;
    let (head, rest) = out.split_at_mut(1);
    let (left, right) = rest.split_at_mut(r - ni - 1);
    let (wa, wb) = if left.len() + right.len() >= PAR_PRECOMPUTE {
        rayon::join(
            || precompute(bvh, ni + 1, left),
            || precompute(bvh, r, right),
        )
    } else {
        (precompute(bvh, ni + 1, left), precompute(bvh, r, right))
    };
    let fallback = std::array::from_fn(|k| 0.5 * (node.lo[k] + node.hi[k]));
    let mut e = Expansion::merge(&left[0].0, wa, &right[0].0, wb, fallback);
    // The children's bound grows with every level; the node's box bounds it too.
    let corner: [f64; 3] = std::array::from_fn(|k| {
        (e.center[k] - node.lo[k])
            .abs()
            .max((node.hi[k] - e.center[k]).abs())
    });
    e.radius = e.radius.min(norm(corner));
    head[0] = (e, wa + wb);
    wa + wb
}

/// Queries traversed together by [`FastWinding::winding_numbers`].
pub const LANES: usize = 4;

/// Fast winding numbers over a [`Bvh`] (Barill et al. 2018; see the module
/// documentation).
#[derive(Debug, Clone)]
pub struct FastWinding<'a> {
    bvh: &'a Bvh,
    exp: Vec<Packed>,
    /// Per node: centre and (beta × radius)², the far-field test's data, compact.
    far: Vec<[f64; 4]>,
    beta: f64,
}

impl<'a> FastWinding<'a> {
    /// Precomputes the expansions of every node of `bvh` (parallel). `beta` is the
    /// accuracy parameter: a node is approximated when the query is farther than
    /// `beta` × its radius from its centre (Barill et al. use 2; larger is more
    /// accurate and slower; `beta` ≤ 1 is raised to 1).
    pub fn new(bvh: &'a Bvh, beta: f64) -> Self {
        let mut out = vec![(Expansion::default(), 0.0); bvh.nodes().len()];
        if !out.is_empty() {
            precompute(bvh, 0, &mut out);
        }
        let beta = if beta.is_nan() { 2.0 } else { beta.max(1.0) };
        let far = out
            .iter()
            .map(|(e, _)| {
                let r = beta * e.radius;
                [e.center[0], e.center[1], e.center[2], r * r]
            })
            .collect();
        let exp: Vec<Packed> = out.iter().map(|(e, _)| e.packed()).collect();
        FastWinding {
            bvh,
            exp,
            far,
            beta,
        }
    }

    /// The winding number at `q` (0 for an empty tree, NaN for a non-finite `q`).
    pub fn winding_number(&self, q: [f64; 3]) -> f64 {
        let mut p = [q; LANES];
        for x in &mut p[1..] {
            *x = [f64::NAN; 3];
        }
        self.winding_packet(&p)[0]
    }

    /// The winding numbers of up to [`LANES`] queries traversed together: a node is
    /// loaded once for all of them, each lane keeps its own decisions (far: the
    /// expansion; near: open, or the exact leaf), so every lane visits the nodes its
    /// own traversal would, in the same depth-first order, and its sum is bitwise that
    /// of a query alone. Lanes with a non-finite query (padding) answer NaN.
    fn winding_packet(&self, q: &[[f64; 3]; LANES]) -> [f64; LANES] {
        let mut out = [0.0; LANES];
        let mut active = 0u8;
        for (l, p) in q.iter().enumerate() {
            if p.iter().all(|x| x.is_finite()) {
                active |= 1 << l;
            } else {
                out[l] = f64::NAN;
            }
        }
        let nodes: &[Node] = self.bvh.nodes();
        if nodes.is_empty() || active == 0 {
            return out;
        }
        let tris = self.bvh.triangles();
        let mut sum = [0.0; LANES];
        let mut stack = [(0u32, 0u8); 128];
        stack[0] = (0, active);
        let mut top = 1;
        while top > 0 {
            top -= 1;
            let (ni, mask) = stack[top];
            let ni = ni as usize;
            let f = &self.far[ni];
            let mut near = 0u8;
            for (l, p) in q.iter().enumerate() {
                if mask & (1 << l) == 0 {
                    continue;
                }
                let d = [p[0] - f[0], p[1] - f[1], p[2] - f[2]];
                if d[0] * d[0] + d[1] * d[1] + d[2] * d[2] > f[3] {
                    sum[l] += self.exp[ni].eval(*p);
                } else {
                    near |= 1 << l;
                }
            }
            if near == 0 {
                continue;
            }
            let node = &nodes[ni];
            if node.is_leaf() {
                for (l, p) in q.iter().enumerate() {
                    if near & (1 << l) != 0 {
                        for s in node.slots() {
                            sum[l] += solid_angle(&tris[s], *p);
                        }
                    }
                }
                continue;
            }
            stack[top] = (node.first, near);
            stack[top + 1] = (ni as u32 + 1, near);
            top += 2;
        }
        for l in 0..LANES {
            if active & (1 << l) != 0 {
                out[l] = sum[l] / FOUR_PI;
            }
        }
        out
    }

    /// The accuracy parameter in use.
    pub fn beta(&self) -> f64 {
        self.beta
    }

    /// Winding numbers at many queries, in parallel (answer `i` for `queries[i]`).
    /// The queries run in Morton order, [`LANES`] neighbours at a time through one
    /// traversal (they open nearly the same nodes); each answer is bitwise that of
    /// [`FastWinding::winding_number`], for any thread count.
    pub fn winding_numbers(&self, queries: &[[f64; 3]]) -> Vec<f64> {
        let order = morton_order(queries);
        let sorted: Vec<[f64; LANES]> = order
            .par_chunks(LANES)
            .with_min_len(64)
            .map(|ids| {
                let mut p = [[f64::NAN; 3]; LANES];
                for (x, &i) in p.iter_mut().zip(ids) {
                    *x = queries[i as usize];
                }
                self.winding_packet(&p)
            })
            .collect();
        let mut out = vec![0.0; queries.len()];
        for (k, &i) in order.iter().enumerate() {
            out[i as usize] = sorted[k / LANES][k % LANES];
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The unit cube [0, 1]³, outward, 12 triangles.
    fn cube() -> Vec<Tri> {
        let v = |i: usize| -> [f64; 3] { [(i & 1) as f64, (i >> 1 & 1) as f64, (i >> 2) as f64] };
        let quads = [
            [0, 2, 3, 1],
            [4, 5, 7, 6],
            [0, 1, 5, 4],
            [2, 6, 7, 3],
            [0, 4, 6, 2],
            [1, 3, 7, 5],
        ];
        quads
            .iter()
            .flat_map(|q| [[v(q[0]), v(q[1]), v(q[2])], [v(q[0]), v(q[2]), v(q[3])]])
            .collect()
    }

    #[test]
    fn pymesh_box_oracle() {
        // tests/test_winding_number.py: outside, corner, edge midpoint, face centre,
        // centre of the unit box.
        let q = [
            [-1.0, 0.0, 0.0],
            [0.0, 0.0, 0.0],
            [0.5, 0.0, 0.0],
            [0.5, 0.5, 0.0],
            [0.5, 0.5, 0.5],
        ];
        let want = [0.0, 0.125, 0.25, 0.5, 1.0];
        let w = winding_number_exact(&cube(), &q);
        for (g, e) in w.iter().zip(want) {
            assert!((g - e).abs() < 1e-14, "{w:?}");
        }
        let bvh = Bvh::from_triangles(cube());
        let f = FastWinding::new(&bvh, 2.0).winding_numbers(&q);
        for (g, e) in f.iter().zip(want) {
            assert!((g - e).abs() < 1e-14, "{f:?}");
        }
    }

    /// A UV sphere of radius 1 (n × 2n quads split), outward.
    fn sphere(n: usize) -> Vec<Tri> {
        let p = |i: usize, j: usize| -> [f64; 3] {
            let th = std::f64::consts::PI * i as f64 / n as f64;
            let ph = std::f64::consts::PI * j as f64 / n as f64;
            // The equator exactly in z = 0 (its ring is the halves' cut).
            let z = if 2 * i == n { 0.0 } else { th.cos() };
            [th.sin() * ph.cos(), th.sin() * ph.sin(), z]
        };
        let mut t = Vec::new();
        for i in 0..n {
            for j in 0..2 * n {
                let (a, b, c, d) = (p(i, j), p(i + 1, j), p(i + 1, j + 1), p(i, j + 1));
                if i > 0 {
                    t.push([a, b, d]);
                }
                if i + 1 < n {
                    t.push([b, c, d]);
                }
            }
        }
        t
    }

    #[test]
    fn fast_matches_exact_within_the_expansion_error() {
        let tris = sphere(48);
        let bvh = Bvh::from_triangles(tris.clone());
        let mut s = 5u64;
        let mut rnd = || {
            s = s.wrapping_mul(6364136223846793005).wrapping_add(1);
            (s >> 11) as f64 / (1u64 << 53) as f64 * 3.0 - 1.5
        };
        let q: Vec<[f64; 3]> = (0..3000).map(|_| [rnd(), rnd(), rnd()]).collect();
        let exact = winding_number_exact(&tris, &q);
        let mut errs = Vec::new();
        for beta in [2.0, 4.0, 8.0] {
            let fast = FastWinding::new(&bvh, beta).winding_numbers(&q);
            let err = exact
                .iter()
                .zip(&fast)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            errs.push(err);
        }
        eprintln!("max errors at beta 2, 4, 8: {errs:?}");
        // The order-2 expansion's error falls about as beta^-3 or faster.
        assert!(
            errs[0] < 1e-2 && errs[1] < 1e-3 && errs[2] < 1e-4,
            "{errs:?}"
        );
        assert!(
            errs[1] < errs[0] / 5.0 && errs[2] < errs[1] / 5.0,
            "{errs:?}"
        );
        for (w, p) in exact.iter().zip(&q) {
            let r = norm(*p);
            if r < 0.95 {
                assert!((w - 1.0).abs() < 1e-9);
            } else if r > 1.05 {
                assert!(w.abs() < 1e-9);
            }
        }
    }

    /// The packets of `winding_numbers` give each query bitwise its lone answer,
    /// for any count (not a multiple of the lanes) and with non-finite queries.
    #[test]
    fn packets_answer_as_single_queries() {
        let bvh = Bvh::from_triangles(sphere(20));
        let fast = FastWinding::new(&bvh, 2.0);
        let mut q: Vec<[f64; 3]> = (0..1003)
            .map(|i| {
                let t = i as f64;
                [
                    1.3 * (0.37 * t).sin(),
                    1.3 * (0.71 * t).cos(),
                    (0.13 * t).sin(),
                ]
            })
            .collect();
        q[17] = [f64::NAN, 0.0, 0.0];
        q[500] = [0.0, f64::INFINITY, 0.0];
        let all = fast.winding_numbers(&q);
        for (i, (&w, &p)) in all.iter().zip(&q).enumerate() {
            assert_eq!(w.to_bits(), fast.winding_number(p).to_bits(), "query {i}");
        }
        assert!(all[17].is_nan() && all[500].is_nan());
    }

    #[test]
    fn open_halves_give_one_half_on_their_cut() {
        // A hemisphere closed by its equator disk has winding number ½ on the disk
        // (a flat face) and the disk contributes 0 in its own plane: the open
        // hemisphere alone has ½ at every point of the disk, 0 beyond it.
        let tris = sphere(24);
        let (top, bottom): (Vec<Tri>, Vec<Tri>) = tris.iter().partition(|t| centroid(t)[2] > 0.0);
        let inside: Vec<[f64; 3]> = (0..200)
            .map(|i| {
                let a = i as f64 * 0.7;
                let r = 0.9 * (i as f64 / 200.0);
                [r * a.cos(), r * a.sin(), 0.0]
            })
            .collect();
        let outside: Vec<[f64; 3]> = (0..200)
            .map(|i| {
                let (a, r) = (i as f64 * 0.7, 1.2 + i as f64 / 50.0);
                [r * a.cos(), r * a.sin(), 0.0]
            })
            .collect();
        for half in [&top, &bottom] {
            let bvh = Bvh::from_triangles(half.to_vec());
            let fast = FastWinding::new(&bvh, 2.0);
            for (w, f) in winding_number_exact(half, &inside)
                .iter()
                .zip(fast.winding_numbers(&inside))
            {
                assert!((w - 0.5).abs() < 1e-12, "{w}");
                assert!((f - 0.5).abs() < 2e-3, "{f}");
            }
            for w in winding_number_exact(half, &outside) {
                assert!(w.abs() < 1e-12, "{w}");
            }
        }
        let avg = winding_number_exact(&top, &inside).iter().sum::<f64>() / inside.len() as f64;
        assert!((avg - 0.5).abs() < 1e-12);
    }
}
