//! Clusters four labelled families of trajectories with CLUSTERTRAJ (the paper's Fig. 5) using
//! only `howmodels-core`, and prints how well the clusters match the families.

use howmodels_core::cluster::{cluster_traj, ClusterParams};
use howmodels_core::eval::adjusted_rand_index;
use howmodels_core::eval::families::{families, ALL};
use howmodels_core::Preprocess;

fn main() -> Result<(), howmodels_core::Error> {
    let seed = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(0);
    let (segments, truth) = families(&ALL, 50, 5, seed);
    let params = ClusterParams::builder().seed(seed).build()?;
    let c = cluster_traj(&segments, &params, &Preprocess::default())?;
    let found: Vec<usize> = c.assignments.iter().map(|a| a.cluster).collect();
    let outliers = c.assignments.iter().filter(|a| a.outlier).count();
    println!(
        "{} trajectories, {} clusters, {} outliers, ARI {:.3}",
        segments.len(),
        c.model.n_clusters,
        outliers,
        adjusted_rand_index(&found, &truth)
    );
    // Out of range: refused by the builder, never run.
    match ClusterParams::builder().threshold(-1.0).build() {
        Err(e) => println!("refused: {e}"),
        Ok(_) => println!("accepted a negative threshold"),
    }
    Ok(())
}
