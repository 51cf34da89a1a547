//! The kernel's exact predicates: orient3d and insphere on doubles, Shewchuk's adaptive
//! arithmetic (through `robust`) when every coordinate lies where his expansions are
//! exact, else the dyadic fallback of `pymesh-predicates`; and the symbolic perturbation
//! that decides cospherical cases.
//!
//! Symbolic perturbation (Edelsbrunner & Mücke 1990; for Delaunay, Devillers & Teillaud
//! 2011, "Perturbations for Delaunay and weighted Delaunay 3D triangulations"): the lifted
//! coordinate |p|² of point `i` is raised by ε^(i+1), so the smallest index is lifted the
//! most. The lifted 5 × 5 determinant is linear in that column, so when it is zero its
//! perturbed sign is the sign of the first nonzero cofactor in index order, an orient3d
//! of the other four points. The triangulation is then the unique Delaunay triangulation
//! of the perturbed points, a Delaunay triangulation of the input.

use robust::Coord3D;

#[inline(always)]
fn c3(p: [f64; 3]) -> Coord3D<f64> {
    Coord3D {
        x: p[0],
        y: p[1],
        z: p[2],
    }
}

#[inline(always)]
fn sign(x: f64) -> i8 {
    if x > 0.0 {
        1
    } else if x < 0.0 {
        -1
    } else {
        0
    }
}

/// The predicates over one point set, fast or exact-fallback for all calls.
#[derive(Clone)]
pub struct Kernel {
    /// #P × 3 points; indices into this are the perturbation order.
    pub pts: Vec<[f64; 3]>,
    fast: bool,
}

impl Kernel {
    pub fn new(pts: Vec<[f64; 3]>) -> Self {
        // Shewchuk's expansions are exact in this range; else the dyadic fallback.
        let fast = pts.iter().all(|p| pymesh_predicates::in_range(p));
        Kernel { pts, fast }
    }

    #[inline(always)]
    pub fn p(&self, i: u32) -> [f64; 3] {
        self.pts[i as usize]
    }

    /// Sign of det(b − a, c − a, d − a): +1 for a positively oriented tet.
    #[inline(always)]
    pub fn orient(&self, a: [f64; 3], b: [f64; 3], c: [f64; 3], d: [f64; 3]) -> i8 {
        if self.fast {
            -sign(robust::orient3d(c3(a), c3(b), c3(c), c3(d)))
        } else {
            pymesh_predicates::orient3d(a, b, c, d)
        }
    }

    /// Orientation of the tet of point indices `t`.
    #[inline(always)]
    pub fn orient_ids(&self, t: [u32; 4]) -> i8 {
        self.orient(self.p(t[0]), self.p(t[1]), self.p(t[2]), self.p(t[3]))
    }

    /// +1 when `e` is strictly inside the sphere through the positively oriented
    /// `(a, b, c, d)`, −1 outside, 0 on it (no perturbation).
    #[inline(always)]
    fn insphere_raw(&self, a: [f64; 3], b: [f64; 3], c: [f64; 3], d: [f64; 3], e: [f64; 3]) -> i8 {
        if self.fast {
            // Shewchuk's insphere is positive inside for his positive orientation, our
            // negative one.
            -sign(robust::insphere(c3(a), c3(b), c3(c), c3(d), c3(e)))
        } else {
            pymesh_predicates::insphere(a, b, c, d, e).unwrap_or(0)
        }
    }

    /// Whether point `e` is inside the circumsphere of the positively oriented tet `t`,
    /// under the symbolic perturbation: +1 inside, −1 outside, never 0 for distinct
    /// points (`t` is not flat).
    #[inline]
    pub fn insphere_sos(&self, t: [u32; 4], e: u32) -> i8 {
        let s = self.insphere_raw(
            self.p(t[0]),
            self.p(t[1]),
            self.p(t[2]),
            self.p(t[3]),
            self.p(e),
        );
        if s != 0 {
            return s;
        }
        self.insphere_perturbed([t[0], t[1], t[2], t[3], e])
    }

    /// The perturbed sign of a zero lifted determinant of rows `r` (tet, then query).
    #[cold]
    fn insphere_perturbed(&self, r: [u32; 5]) -> i8 {
        // det M = Σ_i w_i (−1)^i orient(rows ≠ i, in order), and insphere = −sign(det M)
        // (inside lowers the query's lifted coordinate, which lowers det M by the
        // positive orient(t)); raising w_i by ε^(index+1) gives the cofactor's sign.
        let mut rows = [0usize, 1, 2, 3, 4];
        rows.sort_unstable_by_key(|&i| r[i]);
        for &i in &rows {
            let o: Vec<[f64; 3]> = (0..5).filter(|&k| k != i).map(|k| self.p(r[k])).collect();
            let s = self.orient(o[0], o[1], o[2], o[3]);
            if s != 0 {
                let parity = if i % 2 == 0 { 1 } else { -1 };
                return -parity * s;
            }
        }
        // Five coplanar points: only for a flat tet, which the kernel never holds.
        0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn perturbation_agrees_with_a_real_lift() {
        // Cospherical: the 8 corners of a cube. Lifting corner i by a tiny δ_i (decreasing
        // with i) must give the same signs as the symbolic rule.
        let pts: Vec<[f64; 3]> = (0..8)
            .map(|i| {
                [
                    f64::from(i & 1),
                    f64::from((i >> 1) & 1),
                    f64::from((i >> 2) & 1),
                ]
            })
            .collect();
        let k = Kernel::new(pts.clone());
        let mut checked = 0;
        for a in 0..8u32 {
            for b in 0..8u32 {
                for c in 0..8u32 {
                    for d in 0..8u32 {
                        for e in 0..8u32 {
                            let t = [a, b, c, d];
                            let all = [a, b, c, d, e];
                            if (0..5).any(|i| (i + 1..5).any(|j| all[i] == all[j])) {
                                continue;
                            }
                            if k.orient_ids(t) <= 0 {
                                continue;
                            }
                            // Exact integer lift: rows (x, y, z, |p|² B^8 + B^(7 − i), 1)
                            // with B = 16, so a smaller index is lifted more and each
                            // lift dominates all smaller ones (cofactors are ≤ 2 here).
                            let m: Vec<Vec<i128>> = all
                                .iter()
                                .map(|&i| {
                                    let p = pts[i as usize].map(|x| x as i128);
                                    let w =
                                        (p[0] + p[1] + p[2]) * 16i128.pow(8) + 16i128.pow(7 - i);
                                    vec![p[0], p[1], p[2], w, 1]
                                })
                                .collect();
                            let det = det(&m);
                            assert_eq!(k.insphere_sos(t, e), -(det.signum() as i8), "{all:?}");
                            checked += 1;
                        }
                    }
                }
            }
        }
        assert!(checked > 1000);
    }

    fn det(m: &[Vec<i128>]) -> i128 {
        if m.len() == 1 {
            return m[0][0];
        }
        let mut s = 0;
        for j in 0..m.len() {
            let minor: Vec<Vec<i128>> = m[1..]
                .iter()
                .map(|r| {
                    r.iter()
                        .enumerate()
                        .filter(|&(k, _)| k != j)
                        .map(|(_, &x)| x)
                        .collect()
                })
                .collect();
            let sgn = if j % 2 == 0 { 1 } else { -1 };
            s += sgn * m[0][j] * det(&minor);
        }
        s
    }
}
