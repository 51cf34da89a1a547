//! Times the Delaunay kernel on uniform random points: `delaunay_rate [N]`.
fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(1_000_000);
    let mut s = 1u64;
    let mut r = || {
        s = s
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    let p: Vec<[f64; 3]> = (0..n).map(|_| [r(), r(), r()]).collect();
    let t = std::time::Instant::now();
    let d = pymesh_tet::Delaunay::new(&p).unwrap();
    let el = t.elapsed();
    let nt = d.finite_tets().len();
    println!(
        "{n} points: {nt} tets in {:.3} s ({:.2} M pts/s)",
        el.as_secs_f64(),
        n as f64 / el.as_secs_f64() / 1e6
    );
}
