//! Read rate of one file, in process: the best of several runs of `pymesh_io::read`
//! on bytes already in memory (no start-up, no page cache), as MB/s.
//!
//! `cargo run --release -p pymesh-io --example read_rate -- FILE [RUNS]`

use std::time::Instant;

fn main() {
    let mut args = std::env::args().skip(1);
    let path = args.next().expect("usage: read_rate FILE [RUNS]");
    let runs: usize = args.next().map_or(7, |r| r.parse().expect("RUNS"));
    let bytes = std::fs::read(&path).expect("read");
    let format = pymesh_io::Format::from_path(std::path::Path::new(&path)).expect("format");
    let opts = pymesh_io::ReadOptions::default();
    let mut best = f64::INFINITY;
    for _ in 0..runs {
        let t = Instant::now();
        let (data, _) =
            pymesh_io::read(&bytes, format, &opts, &pymesh_io::no_siblings).expect("parse");
        let dt = t.elapsed().as_secs_f64();
        drop(data);
        best = best.min(dt);
    }
    let mb = bytes.len() as f64 / 1e6;
    println!(
        "{path}: {mb:.1} MB, best of {runs}: {:.1} ms, {:.0} MB/s, {} threads",
        best * 1e3,
        mb / best,
        rayon::current_num_threads()
    );
}
