//! The two CLASSIFYTRAJ rules side by side: `cargo run --release --example classify_rules -- [N]`.
//!
//! Clusters N labelled trajectories (four noisy families, 1% glitched) once per rule and prints,
//! for each: the adjusted Rand index of all assignments, how many of the removed outliers landed
//! in their family's cluster, and how many of 4,000 unseen trajectories (10% glitched) did. A
//! cluster's family is the majority family of its non-outlier members.

use std::collections::BTreeMap;

use howmodels_core::cluster::{ClassifyRule, Clustering};
use howmodels_core::eval::adjusted_rand_index;
use howmodels_core::eval::families::{families, Family, ALL};
use howmodels_core::{ClusterParams, Preprocess};

/// The majority family of each cluster's non-outlier members.
fn majority(c: &Clustering, labels: &[Family]) -> BTreeMap<usize, Family> {
    let mut counts: BTreeMap<(usize, Family), usize> = BTreeMap::new();
    for (a, l) in c.assignments.iter().zip(labels).filter(|(a, _)| !a.outlier) {
        *counts.entry((a.cluster, *l)).or_default() += 1;
    }
    let mut best: BTreeMap<usize, (Family, usize)> = BTreeMap::new();
    for ((cluster, family), k) in counts {
        let e = best.entry(cluster).or_insert((family, 0));
        if k > e.1 {
            *e = (family, k);
        }
    }
    best.into_iter().map(|(c, (f, _))| (c, f)).collect()
}

fn main() {
    let n: usize = std::env::args().nth(1).and_then(|s| s.parse().ok()).unwrap_or(10_000);
    let (segs, labels) = families(&ALL, n.div_ceil(4), n / 100, 0);
    let (unseen, unseen_labels) = families(&ALL, 1000, 400, 99);
    for rule in [ClassifyRule::Tree, ClassifyRule::NearestLeaf] {
        let params = ClusterParams::builder().classify(rule).build().expect("valid parameters");
        let c = howmodels_core::cluster::cluster_traj(&segs, &params, &Preprocess::default()).expect("clusters");
        let family = majority(&c, &labels);
        let right = |cluster: usize, l: Family| family.get(&cluster) == Some(&l);
        let outliers: Vec<bool> =
            c.assignments.iter().zip(&labels).filter(|(a, _)| a.outlier).map(|(a, l)| right(a.cluster, *l)).collect();
        let seen_right = unseen
            .iter()
            .zip(&unseen_labels)
            .filter(|(s, l)| right(c.model.classify(s).expect("classifies"), **l))
            .count();
        let got: Vec<usize> = c.assignments.iter().map(|a| a.cluster).collect();
        println!(
            "{rule:?}: n = {}, {} clusters, ARI {:.4}; removed outliers in their family's cluster {}/{}; unseen {}/{}",
            segs.len(),
            c.model.n_clusters,
            adjusted_rand_index(&got, &labels),
            outliers.iter().filter(|&&r| r).count(),
            outliers.len(),
            seen_right,
            unseen.len()
        );
    }
}
