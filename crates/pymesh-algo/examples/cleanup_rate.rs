//! Cleanup rates in process, first and best of 5, as bench/'s `cleanup/dedup-soup-2M` row
//! measures them (the soup of a torus grid, 3 vertices per face; default 1024 × 1024:
//! 2.1M triangles, 6.3M vertices):
//! `cargo run --release -p pymesh-algo --example cleanup_rate [grid]`.

use std::time::Instant;

use pymesh_algo::cleanup::remove_duplicated_vertices;
use pymesh_core::Mesh;

fn soup(nu: usize, nv: usize) -> Mesh {
    let p = |i: usize, j: usize| {
        let u = std::f64::consts::TAU * (i % nu) as f64 / nu as f64;
        let w = std::f64::consts::TAU * (j % nv) as f64 / nv as f64;
        let rho = 1.0 + 0.4 * w.cos();
        [rho * u.cos(), rho * u.sin(), 0.4 * w.sin()]
    };
    let mut m = Mesh::empty(3);
    for i in 0..nu {
        for j in 0..nv {
            for c in [
                (i, j),
                (i + 1, j),
                (i + 1, j + 1),
                (i, j),
                (i + 1, j + 1),
                (i, j + 1),
            ] {
                m.vertices.extend(p(c.0, c.1));
            }
        }
    }
    m.faces = (0..(m.vertices.len() / 3) as u32).collect();
    m
}

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(1024);
    let m = soup(n, n);
    let (mut first, mut best) = (0.0, f64::INFINITY);
    let mut merged = 0;
    for run in 0..5 {
        let t0 = Instant::now();
        let (out, info) = remove_duplicated_vertices(&m, 0.0, None).expect("welds");
        let dt = t0.elapsed().as_secs_f64();
        drop(out);
        if run == 0 {
            first = dt;
        }
        best = best.min(dt);
        merged = info.num_vertex_merged;
    }
    // The first run pays for fresh pages, as the one-shot command does.
    println!(
        "remove_duplicated_vertices: {} triangles, {merged} merged, first {:.1} ms, best {:.1} ms = {:.1} Mtri/s",
        m.num_faces(),
        first * 1e3,
        best * 1e3,
        m.num_faces() as f64 / best / 1e6
    );
}
