//! Spatial-query rates in process, best of 3, as bench/'s `query/*` rows measure them
//! (a torus R = 1, r = 0.4; 1M seeded points in [−1.5, 1.5]² × [−0.5, 0.5]):
//! `cargo run --release -p pymesh-algo --example query_rate [grid]` (default 128: 32k faces).

use std::time::Instant;

use pymesh_algo::spatial::{Bvh, FastWinding};

fn torus(nu: usize, nv: usize) -> (Vec<f64>, Vec<u32>) {
    let mut v = Vec::with_capacity(3 * nu * nv);
    for i in 0..nu {
        let u = std::f64::consts::TAU * i as f64 / nu as f64;
        for j in 0..nv {
            let w = std::f64::consts::TAU * j as f64 / nv as f64;
            let rho = 1.0 + 0.4 * w.cos();
            v.extend([rho * u.cos(), rho * u.sin(), 0.4 * w.sin()]);
        }
    }
    let id = |i: usize, j: usize| ((i % nu) * nv + j % nv) as u32;
    let mut f = Vec::with_capacity(6 * nu * nv);
    for i in 0..nu {
        for j in 0..nv {
            f.extend([id(i, j), id(i + 1, j), id(i + 1, j + 1)]);
            f.extend([id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
        }
    }
    (v, f)
}

fn best(mut f: impl FnMut()) -> f64 {
    (0..3)
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min)
}

fn main() {
    let g: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(128);
    let (v, f) = torus(g, g);
    // A xorshift stream: the same points on every run.
    let mut s = 0x2545_f491_4f6c_dd1du64;
    let mut next = || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    let q: Vec<[f64; 3]> = (0..1_000_000)
        .map(|_| [3.0 * next() - 1.5, 3.0 * next() - 1.5, next() - 0.5])
        .collect();
    let nf = f.len() / 3;
    let t_build = best(|| {
        Bvh::new(&v, 3, &f).unwrap();
    });
    let bvh = Bvh::new(&v, 3, &f).unwrap();
    let mut inside = 0;
    let t_fwn = best(|| {
        let w = FastWinding::new(&bvh, 2.0).winding_numbers(&q);
        inside = w.iter().filter(|&&x| x > 0.5).count();
    });
    let t_cp = best(|| {
        bvh.closest_points(&q);
    });
    println!(
        "{nf} faces: build {:.1} ms ({:.1} M tri/s); fwn {:.0} ms ({:.2} M q/s, {inside} inside); \
         closest {:.0} ms ({:.2} M q/s)",
        t_build * 1e3,
        nf as f64 / t_build / 1e6,
        t_fwn * 1e3,
        1.0 / t_fwn,
        t_cp * 1e3,
        1.0 / t_cp
    );
}
