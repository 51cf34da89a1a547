//! Assembly rate on a Kuhn-subdivided box (6·n³ tets, default n = 56: 1.05M tets), in
//! process, first and best of 5: `cargo run --release -p pymesh-fem --example assemble_rate [n]`.

use std::time::Instant;

use pymesh_core::Mesh;
use pymesh_fem::assemble::MatrixType;
use pymesh_fem::{Elements, Material, assemble};

fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(56);
    let id = |i: usize, j: usize, k: usize| (k * (n + 1) * (n + 1) + j * (n + 1) + i) as u32;
    let mut m = Mesh::empty(3);
    for k in 0..=n {
        for j in 0..=n {
            for i in 0..=n {
                m.vertices.extend([i, j, k].map(|c| c as f64 / n as f64));
            }
        }
    }
    for k in 0..n {
        for j in 0..n {
            for i in 0..n {
                let c = |b: usize| id(i + (b & 1), j + ((b >> 1) & 1), k + ((b >> 2) & 1));
                for (a, b) in [(1, 3), (1, 5), (2, 3), (2, 6), (4, 5), (4, 6)] {
                    m.voxels.extend([c(0), c(a), c(b), c(7)]);
                }
            }
        }
    }
    let el = Elements::from_mesh(&m).expect("a tet mesh");
    for t in [
        MatrixType::Laplacian,
        MatrixType::Mass,
        MatrixType::Stiffness,
    ] {
        let (mut best, mut first) = (f64::INFINITY, 0.0);
        let mut nnz = 0;
        for run in 0..5 {
            let t0 = Instant::now();
            let a = assemble(&el, t, &Material::default()).expect("assembles");
            let dt = t0.elapsed().as_secs_f64();
            if run == 0 {
                first = dt;
            }
            best = best.min(dt);
            nnz = a.nnz();
        }
        // The first run pays for fresh pages, as the one-shot command does.
        println!(
            "{:>10}: {} tets, nnz {nnz}, first {:.1} ms, best {:.1} ms = {:.1} M nnz/s",
            t.name(),
            el.num_elements(),
            first * 1e3,
            best * 1e3,
            nnz as f64 / best / 1e6
        );
    }
}
