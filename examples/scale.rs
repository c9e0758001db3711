//! CLUSTERTRAJ at scale: `cargo run --release --example scale -- N [--exact-limit L]`.
//!
//! Generates N labelled trajectories (four families, 100 points after preprocessing), clusters
//! them and prints wall times, the peak resident memory (VmHWM) and the adjusted Rand index.

use std::time::Instant;

use howmodels::eval::adjusted_rand_index;
use howmodels::eval::families::{families, ALL};
use howmodels::{ClusterParams, Preprocess};

fn peak_rss_mib() -> f64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| s.lines().find(|l| l.starts_with("VmHWM:")).map(|l| l.split_whitespace().nth(1).unwrap_or("0").parse::<f64>().unwrap_or(0.0)))
        .unwrap_or(0.0)
        / 1024.0
}

fn main() {
    howmodels::logging::log_to_stderr();
    let args: Vec<String> = std::env::args().collect();
    let n: usize = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(10_000);
    let t0 = Instant::now();
    let (segs, labels) = families(&ALL, n.div_ceil(4), n / 200, 1);
    let gen = t0.elapsed();
    let raw_bytes: usize = segs.iter().map(|s| s.points.len() * 3 * 8 * 3).sum();
    let rss_data = peak_rss_mib();
    let t1 = Instant::now();
    let c = howmodels::cluster::cluster_traj(&segs, &ClusterParams::default(), &Preprocess::default()).expect("clusters");
    let took = t1.elapsed();
    let got: Vec<usize> = c.assignments.iter().map(|a| a.cluster).collect();
    println!(
        "n = {}: generate {:.2} s, cluster {:.2} s, {} clusters, ARI {:.3}, peak RSS {:.0} MiB (after generating {:.0} MiB; raw segments {:.0} MiB; 100-point f64 trajectories {:.0} MiB)",
        segs.len(),
        gen.as_secs_f64(),
        took.as_secs_f64(),
        c.model.n_clusters,
        adjusted_rand_index(&got, &labels),
        peak_rss_mib(),
        rss_data,
        raw_bytes as f64 / 1048576.0,
        (segs.len() * 100 * 3 * 8) as f64 / 1048576.0
    );
}
