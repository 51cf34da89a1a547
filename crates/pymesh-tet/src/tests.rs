//! Validity of the Delaunay kernel on random, degenerate and badly scaled inputs.

use std::collections::BTreeSet;

use crate::delaunay::{Delaunay, DelaunayError, INF, face_of};
use crate::delaunay_tetrahedralize;

fn lcg(seed: &mut u64) -> f64 {
    *seed = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    (*seed >> 11) as f64 / (1u64 << 53) as f64
}

fn random_points(n: usize, seed: u64) -> Vec<[f64; 3]> {
    let mut s = seed;
    (0..n)
        .map(|_| [lcg(&mut s), lcg(&mut s), lcg(&mut s)])
        .collect()
}

fn vol6(p: &[[f64; 3]], t: [u32; 4]) -> f64 {
    let [a, b, c, d] = t.map(|i| p[i as usize]);
    let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    let v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    let w = [d[0] - a[0], d[1] - a[1], d[2] - a[2]];
    u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0])
        + u[2] * (v[0] * w[1] - v[1] * w[0])
}

/// Every structural and Delaunay invariant of a finished triangulation.
fn check(points: &[[f64; 3]]) -> Delaunay {
    let d = Delaunay::new(points).expect("tetrahedralization");
    let k = d.kernel();
    let alive: Vec<usize> = (0..d.num_slots())
        .filter(|&s| d.cell(s).is_some())
        .collect();
    let cell = |s: usize| d.cell(s).expect("alive neighbour");
    let mut used = BTreeSet::new();
    for &s in &alive {
        let (t, adj) = cell(s);
        let ghost = t.contains(&INF);
        if !ghost {
            assert_eq!(k.orient_ids(t), 1, "tet {s} {t:?} not positive");
        }
        for (i, &a) in adj.iter().enumerate() {
            let (n, j) = ((a >> 2) as usize, (a & 3) as usize);
            assert_eq!(cell(n).1[j], (4 * s + i) as u32, "adjacency not symmetric");
            let mine: BTreeSet<u32> = (0..4).filter(|&m| m != i).map(|m| t[m]).collect();
            let theirs: BTreeSet<u32> = (0..4).filter(|&m| m != j).map(|m| cell(n).0[m]).collect();
            assert_eq!(mine, theirs, "shared face differs");
            let other = cell(n).0[j];
            if !ghost && other != INF {
                // Locally Delaunay under the perturbation.
                assert_eq!(k.insphere_sos(t, other), -1, "face {s}/{i} not Delaunay");
            }
        }
        for v in t {
            if v != INF {
                used.insert(d.vertex_id[v as usize]);
            }
        }
    }
    // Every distinct point is a vertex.
    for (i, &r) in d.representative.iter().enumerate() {
        assert_eq!(used.contains(&(i as u32)), r as usize == i, "point {i}");
    }
    // Volume: the tets' sum equals the hull's (divergence theorem), and Euler's
    // V − E + F − T = 1 for a ball.
    let tets = d.finite_tets();
    let tv: f64 = tets.iter().map(|&t| vol6(points, t)).sum();
    // 6 × the hull's volume: Σ det(a, b, c) over the outward hull faces.
    let hv: f64 = d
        .hull_faces()
        .iter()
        .map(|f| {
            let [a, b, c] = f.map(|i| points[i as usize]);
            a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
                + a[2] * (b[0] * c[1] - b[1] * c[0])
        })
        .sum();
    assert!(
        (tv - hv).abs() <= 1e-9 * tv.abs().max(1e-300),
        "volume {tv} vs hull {hv}"
    );
    let mut edges = BTreeSet::new();
    let mut faces = BTreeSet::new();
    for t in &tets {
        for i in 0..4 {
            for j in i + 1..4 {
                edges.insert((t[i].min(t[j]), t[i].max(t[j])));
            }
            let mut f = face_of(*t, i);
            f.sort_unstable();
            faces.insert(f);
        }
    }
    let (v, e, f, t) = (
        used.len() as i64,
        edges.len() as i64,
        faces.len() as i64,
        tets.len() as i64,
    );
    assert_eq!(v - e + f - t, 1, "Euler characteristic");
    d
}

#[test]
fn random_points_are_delaunay() {
    for (n, seed) in [(5, 1), (50, 2), (2000, 3)] {
        check(&random_points(n, seed));
    }
}

#[test]
fn grid_points_cospherical_and_coplanar() {
    // 6³ lattice: every cube's 8 corners are cospherical, every hull face coplanar.
    let mut p = Vec::new();
    for x in 0..6 {
        for y in 0..6 {
            for z in 0..6 {
                p.push([f64::from(x), f64::from(y), f64::from(z)]);
            }
        }
    }
    let d = check(&p);
    // The lattice cube [0,5]³: total volume 125.
    let v: f64 = d.finite_tets().iter().map(|&t| vol6(&p, t)).sum::<f64>() / 6.0;
    assert_eq!(v, 125.0);
}

#[test]
fn sphere_points_and_reversed_order() {
    // Points on a sphere (nearly cospherical), inserted in two orders: the same tets.
    let mut s = 7u64;
    let p: Vec<[f64; 3]> = (0..500)
        .map(|_| {
            let (u, v) = (lcg(&mut s) * 2.0 - 1.0, lcg(&mut s) * std::f64::consts::TAU);
            let r = (1.0 - u * u).sqrt();
            [r * v.cos(), r * v.sin(), u]
        })
        .collect();
    check(&p);
    let a = delaunay_tetrahedralize(&p).unwrap();
    assert_eq!(a, delaunay_tetrahedralize(&p).unwrap());
    // Reversed input: in general position the Delaunay tetrahedralization is unique, so
    // the same tets come back under the index map.
    let n = p.len() as u32;
    let rev: Vec<[f64; 3]> = p.iter().rev().copied().collect();
    let b = delaunay_tetrahedralize(&rev).unwrap();
    let key = |t: [u32; 4]| {
        let mut t = t;
        t.sort_unstable();
        t
    };
    let sa: BTreeSet<[u32; 4]> = a.tets.iter().map(|&t| key(t)).collect();
    let sb: BTreeSet<[u32; 4]> = b.tets.iter().map(|&t| key(t.map(|i| n - 1 - i))).collect();
    assert_eq!(sa, sb);
}

#[test]
fn duplicates_and_degenerate_sets() {
    let mut p = random_points(100, 9);
    p.push(p[3]);
    p.push(p[50]);
    p.push([-0.0, 0.5, 0.5]);
    p.push([0.0, 0.5, 0.5]);
    check(&p);
    let t = delaunay_tetrahedralize(&p).unwrap();
    assert_eq!(t.duplicates, 3);
    let flat: Vec<[f64; 3]> = (0..10)
        .map(|i| [f64::from(i), f64::from(i * i), 0.0])
        .collect();
    assert!(matches!(
        Delaunay::new(&flat),
        Err(DelaunayError::Degenerate(_))
    ));
    let line: Vec<[f64; 3]> = (0..10).map(|i| [f64::from(i); 3]).collect();
    assert!(matches!(
        Delaunay::new(&line),
        Err(DelaunayError::Degenerate(_))
    ));
    assert!(matches!(
        Delaunay::new(&[[0.0; 3]; 5]),
        Err(DelaunayError::Degenerate(_))
    ));
    assert_eq!(
        Delaunay::new(&[[0.0, f64::NAN, 0.0]]).err(),
        Some(DelaunayError::NonFinite(0))
    );
}

#[test]
fn many_coplanar_points_then_one_off_the_plane() {
    // 200 points in z = 0 first (the walk crosses flat hull regions), then a few above.
    let mut p: Vec<[f64; 3]> = random_points(200, 11)
        .into_iter()
        .map(|q| [q[0], q[1], 0.0])
        .collect();
    p.extend(random_points(20, 12));
    check(&p);
}

#[test]
fn extreme_scales_use_the_exact_fallback() {
    for scale in [1e-200, 1e200] {
        let p: Vec<[f64; 3]> = random_points(60, 13)
            .into_iter()
            .map(|q| q.map(|x| x * scale))
            .collect();
        let d = Delaunay::new(&p).unwrap();
        let k = d.kernel();
        let alive = (0..d.num_slots()).filter_map(|s| d.cell(s)).map(|c| c.0);
        for t in alive.filter(|t| !t.contains(&INF)) {
            assert_eq!(k.orient_ids(t), 1);
        }
    }
}
