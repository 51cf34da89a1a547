//! Times the kernel on generated workloads: `cargo run --release -p pymesh-triangle
//! --example timing -- delaunay|refine30|cdt N`.

use std::time::Instant;

use pymesh_triangle::Triangle;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let what = args.get(1).map_or("delaunay", String::as_str);
    let n: usize = args
        .get(2)
        .and_then(|s| s.parse().ok())
        .unwrap_or(1_000_000);
    let mut s = 1u64;
    let mut r = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut t = Triangle::default();
    match what {
        "delaunay" => {
            t.points = (0..n).map(|_| [r(), r()]).collect();
            t.min_angle = 0.0;
        }
        "cdt" => {
            let m = n;
            for i in 0..m {
                let a = std::f64::consts::TAU * i as f64 / m as f64;
                let rad = 1.0 + 0.05 * (7.0 * a).sin();
                t.points.push([rad * a.cos(), rad * a.sin()]);
                t.segments.push([i as u32, ((i + 1) % m) as u32]);
            }
            t.min_angle = 0.0;
        }
        _ => {
            let m = 256;
            for i in 0..m {
                let a = std::f64::consts::TAU * i as f64 / m as f64;
                t.points.push([a.cos(), a.sin()]);
                t.segments.push([i as u32, ((i + 1) % m) as u32]);
            }
            t.min_angle = if what == "refine20" { 20.0 } else { 30.0 };
            t.max_area = Some(std::f64::consts::PI / n as f64 * 0.8);
        }
    }
    if std::env::var_os("KERNEL").is_some() {
        kernel_only(t.points.clone());
    }
    let start = Instant::now();
    let o = t.run().unwrap();
    let dt = start.elapsed().as_secs_f64();
    println!(
        "{what}: {} faces, {} vertices in {dt:.3} s ({:.2} M faces/s), min angle {:.2}",
        o.faces.len(),
        o.vertices.len(),
        o.faces.len() as f64 / dt / 1e6,
        o.info.min_angle
    );
    if std::env::var_os("INFO").is_some() {
        println!("{:?}", o.info);
    }
}

#[allow(dead_code)]
fn kernel_only(pts: Vec<[f64; 2]>) {
    let start = Instant::now();
    let (tri, _) = pymesh_triangle::cdt::delaunay(pts).unwrap();
    println!(
        "kernel: {} live in {:.3} s",
        tri.num_live(),
        start.elapsed().as_secs_f64()
    );
}
