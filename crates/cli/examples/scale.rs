//! CLUSTERTRAJ at scale: `cargo run --release --example scale -- N`.
//!
//! Generates N labelled trajectories (four families, 100 points after preprocessing) in chunks,
//! preprocessing each chunk into the step set, clusters them and prints wall times, the peak
//! resident memory (VmHWM) next to the size of the trajectories and the adjusted Rand index.

use std::time::Instant;

use howmodels_core::eval::adjusted_rand_index;
use howmodels_core::eval::families::{families, ALL};
use howmodels_core::{ClusterParams, Preprocess};

fn peak_rss_mib() -> f64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmHWM:"))
                .map(|l| l.split_whitespace().nth(1).unwrap_or("0").parse::<f64>().unwrap_or(0.0))
        })
        .unwrap_or(0.0)
        / 1024.0
}

/// Trajectories generated (and preprocessed) at a time: the raw segments of the whole set are
/// never held, so the peak memory is that of CLUSTERTRAJ on its step set.
const CHUNK: usize = 10_000;

fn main() {
    howmodels_cli::logging::log_to_stderr();
    let args: Vec<String> = std::env::args().collect();
    let n: usize = args.get(1).and_then(|s| s.parse().ok()).unwrap_or(10_000);
    let t0 = Instant::now();
    let mut prepared = howmodels_core::cluster::Prepared::new(&Preprocess::default()).expect("default preprocessing");
    let mut labels = Vec::with_capacity(n);
    let mut raw_bytes = 0usize;
    for (c, start) in (0..n).step_by(CHUNK).enumerate() {
        let m = CHUNK.min(n - start);
        // Four families, 0.5% glitched, a fresh seed per chunk; ids are made unique per chunk.
        let (mut segs, l) = families(&ALL, m.div_ceil(4), m / 200, 1 + c as u64);
        segs.truncate(m);
        segs.iter_mut().for_each(|s| s.id = format!("c{c}-{}", s.id));
        raw_bytes += segs.iter().map(|s| s.points.len() * 3 * 8 * 3).sum::<usize>();
        labels.extend_from_slice(&l[..m]);
        prepared.push(&segs[..1]).expect("preprocesses");
        if c == 0 {
            prepared.reserve(n - 1);
        }
        prepared.push(&segs[1..]).expect("preprocesses");
    }
    let prep = t0.elapsed();
    let rss_prep = peak_rss_mib();
    let t1 = Instant::now();
    // `scale N paper`: the paper's stop rule and d = 5 (the defaults before issue 11).
    let params =
        if args.get(2).is_some_and(|a| a == "paper") { ClusterParams::paper() } else { ClusterParams::default() };
    let c = prepared.cluster(&params, &|_| {}).expect("clusters");
    let took = t1.elapsed();
    let got: Vec<usize> = c.assignments.iter().map(|a| a.cluster).collect();
    let traj_mib = (n * 100 * 3 * 8) as f64 / 1048576.0;
    println!(
        "n = {n}: generate + preprocess {:.2} s, cluster {:.2} s, {} clusters, {} outliers, ARI {:.3}; peak RSS {:.0} MiB (after preprocessing {:.0} MiB); raw segments {:.0} MiB, 100-point f64 trajectories {traj_mib:.0} MiB, peak / trajectories {:.2}",
        prep.as_secs_f64(),
        took.as_secs_f64(),
        c.model.n_clusters,
        c.assignments.iter().filter(|a| a.outlier).count(),
        adjusted_rand_index(&got, &labels),
        peak_rss_mib(),
        rss_prep,
        raw_bytes as f64 / 1048576.0,
        peak_rss_mib() / traj_mib
    );
}
