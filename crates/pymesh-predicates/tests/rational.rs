//! Every implicit-point predicate against plain rational arithmetic (num-rational), on
//! random, degenerate (small integer grids: many exact coincidences) and
//! near-degenerate (one-ulp perturbations) inputs.

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{Signed, Zero};
use pymesh_predicates::implicit::{cmp_axis, incircle, orient2d, orient3d, same_point};
use pymesh_predicates::{Construction, ImplicitPoint, Plane, PointRef};

type Q = BigRational;

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
    /// Coordinates of three kinds: small grid integers (degenerate), grid values scaled
    /// by 0.1 (not dyadic-friendly), and uniform values nudged by an ulp.
    fn coord(&mut self, kind: u64) -> f64 {
        let g = self.below(5) as f64 - 2.0;
        match kind {
            0 => g,
            1 => g * 0.1,
            _ => {
                let x = (self.next() >> 11) as f64 / (1u64 << 53) as f64 * 4.0 - 2.0;
                match self.below(3) {
                    0 => x.next_up(),
                    1 => x.next_down(),
                    _ => x,
                }
            }
        }
    }
    fn point(&mut self, kind: u64) -> [f64; 3] {
        [self.coord(kind), self.coord(kind), self.coord(kind)]
    }
}

fn q(x: f64) -> Q {
    Q::from_float(x).unwrap()
}

fn q3(p: [f64; 3]) -> [Q; 3] {
    p.map(q)
}

fn sub(a: &[Q; 3], b: &[Q; 3]) -> [Q; 3] {
    [&a[0] - &b[0], &a[1] - &b[1], &a[2] - &b[2]]
}
fn dot(a: &[Q; 3], b: &[Q; 3]) -> Q {
    &a[0] * &b[0] + &a[1] * &b[1] + &a[2] * &b[2]
}
fn cross(a: &[Q; 3], b: &[Q; 3]) -> [Q; 3] {
    [
        &a[1] * &b[2] - &a[2] * &b[1],
        &a[2] * &b[0] - &a[0] * &b[2],
        &a[0] * &b[1] - &a[1] * &b[0],
    ]
}
fn det3(a: &[Q; 3], b: &[Q; 3], c: &[Q; 3]) -> Q {
    dot(a, &cross(b, c))
}

fn plane_eq(p: &Plane) -> ([Q; 3], Q) {
    match p {
        Plane::Triangle([a, b, c]) => {
            let a = q3(*a);
            let n = cross(&sub(&q3(*b), &a), &sub(&q3(*c), &a));
            let d = dot(&n, &a);
            (n, d)
        }
        Plane::EdgeAxis([a, b], axis) => {
            let a = q3(*a);
            let e = sub(&q3(*b), &a);
            let mut u = [Q::zero(), Q::zero(), Q::zero()];
            u[*axis as usize] = Q::from_integer(BigInt::from(1));
            let n = cross(&e, &u);
            let d = dot(&n, &a);
            (n, d)
        }
    }
}

/// The rational coordinates of a construction, or `None` when it is degenerate.
fn rational(c: &Construction) -> Option<[Q; 3]> {
    match c {
        Construction::Explicit(p) => Some(q3(*p)),
        Construction::LinePlane { p, q: qq, plane } => {
            let (n, d) = plane_eq(plane);
            let p = q3(*p);
            let dir = sub(&q3(*qq), &p);
            let den = dot(&n, &dir);
            if den.is_zero() {
                return None;
            }
            let t = (d - dot(&n, &p)) / den;
            Some([0, 1, 2].map(|i| &p[i] + &dir[i] * &t))
        }
        Construction::ThreePlanes(pl) => {
            let [(n0, d0), (n1, d1), (n2, d2)] = pl.map(|p| plane_eq(&p));
            let w = det3(&n0, &n1, &n2);
            if w.is_zero() {
                return None;
            }
            let col = |i: usize| {
                let (mut a, mut b, mut c) = (n0.clone(), n1.clone(), n2.clone());
                a[i] = d0.clone();
                b[i] = d1.clone();
                c[i] = d2.clone();
                det3(&a, &b, &c) / &w
            };
            Some([col(0), col(1), col(2)])
        }
        Construction::Centroid(v) => {
            let [a, b, c] = [&v[0], &v[1], &v[2]].map(rational);
            let (a, b, c) = (a?, b?, c?);
            let three = Q::from_integer(BigInt::from(3));
            Some([0, 1, 2].map(|i| (&a[i] + &b[i] + &c[i]) / &three))
        }
    }
}

fn xx(drop: usize) -> usize {
    (drop + 1) % 3
}

fn yy(drop: usize) -> usize {
    (drop + 2) % 3
}

fn sign(x: &Q) -> i8 {
    if x.is_positive() {
        1
    } else if x.is_negative() {
        -1
    } else {
        0
    }
}

fn random_plane(r: &mut Rng, kind: u64, pool: &[[f64; 3]]) -> Plane {
    let pick = |r: &mut Rng| pool[r.below(pool.len() as u64) as usize];
    if r.below(3) == 0 {
        Plane::EdgeAxis([pick(r), pick(r)], r.below(3) as u8)
    } else if r.below(2) == 0 {
        Plane::Triangle([pick(r), pick(r), pick(r)])
    } else {
        Plane::Triangle([r.point(kind), pick(r), pick(r)])
    }
}

fn random_construction(r: &mut Rng, kind: u64, pool: &[[f64; 3]]) -> Construction {
    let pick = |r: &mut Rng| pool[r.below(pool.len() as u64) as usize];
    match r.below(4) {
        0 => Construction::Explicit(pick(r)),
        1 => Construction::LinePlane {
            p: pick(r),
            q: pick(r),
            plane: random_plane(r, kind, pool),
        },
        2 => Construction::ThreePlanes([
            random_plane(r, kind, pool),
            random_plane(r, kind, pool),
            random_plane(r, kind, pool),
        ]),
        _ => Construction::Centroid(Box::new([
            Construction::Explicit(pick(r)),
            Construction::LinePlane {
                p: pick(r),
                q: pick(r),
                plane: random_plane(r, kind, pool),
            },
            Construction::Explicit(pick(r)),
        ])),
    }
}

struct Sample {
    point: Option<ImplicitPoint>,
    explicit: Option<[f64; 3]>,
    exact: [Q; 3],
}

impl Sample {
    fn pref(&self) -> PointRef<'_> {
        match (&self.point, self.explicit) {
            (Some(p), _) => PointRef::Implicit(p),
            (None, Some(e)) => PointRef::Explicit(e),
            _ => unreachable!(),
        }
    }
}

fn samples(r: &mut Rng, kind: u64, n: usize) -> Vec<Sample> {
    let pool: Vec<[f64; 3]> = (0..6).map(|_| r.point(kind)).collect();
    let mut out = Vec::new();
    while out.len() < n {
        let c = random_construction(r, kind, &pool);
        let exact = rational(&c);
        let made = match &c {
            Construction::Explicit(p) => Some(Sample {
                point: None,
                explicit: Some(*p),
                exact: q3(*p),
            }),
            _ => {
                let ip = ImplicitPoint::new(c.clone());
                // Degenerate constructions are refused exactly when they are degenerate.
                assert_eq!(ip.is_none(), exact.is_none(), "{c:?}");
                ip.map(|p| Sample {
                    point: Some(p),
                    explicit: None,
                    exact: exact.clone().unwrap(),
                })
            }
        };
        out.extend(made);
    }
    out
}

#[test]
fn predicates_agree_with_rational_arithmetic() {
    let mut r = Rng(7);
    let mut decided = [0usize; 3];
    for round in 0..60 {
        let kind = round % 3;
        let s = samples(&mut r, kind, 8);
        for _ in 0..40 {
            let i = [0; 4].map(|_| r.below(s.len() as u64) as usize);
            let (a, b, c, d) = (&s[i[0]], &s[i[1]], &s[i[2]], &s[i[3]]);
            let o = orient3d(a.pref(), b.pref(), c.pref(), d.pref());
            let expect = sign(&det3(
                &sub(&b.exact, &a.exact),
                &sub(&c.exact, &a.exact),
                &sub(&d.exact, &a.exact),
            ));
            assert_eq!(o, expect, "orient3d, round {round}");
            decided[(o + 1) as usize] += 1;
            for drop in 0..3 {
                let (x, y) = ((drop + 1) % 3, (drop + 2) % 3);
                let e = (&b.exact[x] - &a.exact[x]) * (&c.exact[y] - &a.exact[y])
                    - (&b.exact[y] - &a.exact[y]) * (&c.exact[x] - &a.exact[x]);
                assert_eq!(
                    orient2d(a.pref(), b.pref(), c.pref(), drop),
                    sign(&e),
                    "orient2d"
                );
                // incircle: the difference form, positive inside for counter-clockwise.
                let row = |p: &Sample| {
                    let (x, y) = (
                        &p.exact[xx(drop)] - &d.exact[xx(drop)],
                        &p.exact[yy(drop)] - &d.exact[yy(drop)],
                    );
                    let l = &x * &x + &y * &y;
                    [x, y, l]
                };
                let e = det3(&row(a), &row(b), &row(c));
                assert_eq!(
                    incircle(a.pref(), b.pref(), c.pref(), d.pref(), drop),
                    sign(&e),
                    "incircle"
                );
                let ord = a.exact[drop].cmp(&b.exact[drop]);
                assert_eq!(cmp_axis(a.pref(), b.pref(), drop), ord, "cmp_axis");
            }
            assert_eq!(same_point(a.pref(), b.pref()), a.exact == b.exact);
            // Correct rounding of each coordinate.
            let f = a.pref().to_f64();
            for k in 0..3 {
                let back = q(f[k]);
                let err = (&back - &a.exact[k]).abs();
                for nb in [f[k].next_up(), f[k].next_down()] {
                    assert!(err <= (q(nb) - &a.exact[k]).abs(), "rounding of {f:?}");
                }
            }
        }
    }
    // The suite exercises all three outcomes, zeros included.
    assert!(decided.iter().all(|&n| n > 50), "{decided:?}");
}

#[test]
fn lpi_on_its_plane_and_line() {
    // The constructed point lies exactly on its plane and on its line.
    let mut r = Rng(11);
    for _ in 0..500 {
        let (a, b, c) = (r.point(2), r.point(2), r.point(2));
        let (p, qq) = (r.point(2), r.point(2));
        let Some(x) = ImplicitPoint::new(Construction::LinePlane {
            p,
            q: qq,
            plane: Plane::Triangle([a, b, c]),
        }) else {
            continue;
        };
        let x = PointRef::Implicit(&x);
        let e = PointRef::Explicit;
        assert_eq!(orient3d(e(a), e(b), e(c), x), 0);
        for drop in 0..3 {
            assert_eq!(orient2d(e(p), e(qq), x, drop), 0);
        }
    }
}
