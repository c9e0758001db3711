//! The main job on real motion capture (issue 11): the shared UE-ADL recordings of four people
//! (`../shared/data/ue_adl/`), clustered at the defaults, and validated leaving one participant
//! out. Under `CI=true` missing data fails the test; elsewhere it is skipped with a message.

#[path = "../../../tests/common/mod.rs"]
mod common;

use howmodels_cli::mocap_experiment as mx;
use howmodels_core::ClusterParams;
use howmodels_io::mocap::MocapOptions;

/// At the defaults: 8 classes (task x arm) give 6-12 clusters (within a factor 1.5) with an ARI
/// of at least 0.6 (measured 0.694); the reaching tasks alone (4 classes) 3-6 clusters, ARI >=
/// 0.6 (measured 0.706); leaving each participant out, the default model learned on the other
/// three has 6-12 clusters and classifies the held-out person's movements with an ARI >= 0.67
/// (measured 0.680-0.793; HDBSCAN on the same step vectors 0.591-0.727, KMeans told k = 8
/// 0.33-0.37), and the model chosen per fold on the others >= 0.6 (measured 0.646-0.764).
#[test]
fn real_recordings_cluster_into_task_and_arm_and_transfer_to_a_new_person() {
    let Some(dir) = common::ue_adl() else { return };
    let e = mx::run(&dir, &MocapOptions::default(), &ClusterParams::default(), true).unwrap();
    assert_eq!(e.all.segments.len(), 160);
    let k = e.all.clustering.model.n_clusters;
    let ari = e.all.ari().unwrap();
    assert!((6..=12).contains(&k) && ari >= 0.6, "all tasks: {k} clusters, ARI {ari:.3}");
    let r = e.reaching.as_ref().unwrap();
    let (rk, rari) = (r.clustering.model.n_clusters, r.ari().unwrap());
    assert_eq!(r.segments.len(), 80);
    assert!((3..=6).contains(&rk) && rari >= 0.6, "reaching: {rk} clusters, ARI {rari:.3}");
    assert_eq!(e.folds.len(), 4);
    for f in &e.folds {
        assert_eq!((f.train, f.test), (120, 40), "{f:?}");
        assert!((6..=12).contains(&f.clusters) && f.held_out_ari >= 0.6, "{}", mx::folds_text("all", &e.folds));
    }
    for f in &e.default_folds {
        assert!(
            (6..=12).contains(&f.clusters) && f.held_out_ari >= 0.67,
            "{}",
            mx::folds_text("defaults", &e.default_folds)
        );
    }
    for f in &e.reaching_folds {
        assert!(
            (3..=6).contains(&f.clusters) && f.held_out_ari >= 0.6,
            "{}",
            mx::folds_text("reaching", &e.reaching_folds)
        );
    }
    // The rules come from the observables: every reach across has a rule naming its task.
    assert!(e.all.model.rules_text().contains("task = ReachAcross"), "{}", e.all.model.rules_text());
    // Deterministic: the same run gives the same clusters.
    let again = mx::run(&dir, &MocapOptions::default(), &ClusterParams::default(), false).unwrap();
    assert_eq!(again.all.clustering.assignments, e.all.clustering.assignments);
}

/// The paper's rule stays available, and the tree it builds follows it node for node (Fig. 5
/// with thr = 0.15 and d = 5): every inner node has a cohesion of at least 0.15, some Hopkins
/// index of at least 0.5 and enough trajectories, and splits on exactly its five
/// highest-Hopkins components; every leaf has a cohesion below 0.15, or no Hopkins index of
/// 0.5, or too few trajectories (no split of these movements leaves a side empty, the fourth
/// way a node becomes a leaf). That tree differs from the default's (relative) tree, node for
/// node.
#[test]
fn the_paper_stop_rule_builds_its_own_tree_node_for_node() {
    use howmodels_core::cluster::{SplitComponents, StopRule};
    let Some(dir) = common::ue_adl() else { return };
    let paper = mx::run(&dir, &MocapOptions::default(), &ClusterParams::paper(), false).unwrap();
    let default = mx::run(&dir, &MocapOptions::default(), &ClusterParams::default(), false).unwrap();
    let pm = &paper.all.clustering.model;
    let p = &pm.params;
    assert_eq!(p.stop(), StopRule::Paper);
    assert_eq!((p.dims(), p.split_components(), p.threshold()), (5, SplitComponents::Top, 0.15));
    let mut inner = 0;
    for n in pm.root.walk() {
        let clustered = n.hopkins.iter().any(|&h| h >= p.hopkins_min());
        match &n.children {
            Some(ch) => {
                inner += 1;
                assert!(n.cohesion >= p.threshold(), "inner node of {} split at cohesion {}", n.size, n.cohesion);
                assert!(clustered && n.size >= p.min_split_size(), "inner node of {}: {:?}", n.size, n.hopkins);
                let mut top: Vec<usize> = (0..n.hopkins.len()).collect();
                top.sort_by(|&a, &b| n.hopkins[b].total_cmp(&n.hopkins[a]).then(a.cmp(&b)));
                let mut top5 = top[..5].to_vec();
                top5.sort_unstable();
                let mut dims = n.dims.clone();
                dims.sort_unstable();
                assert_eq!(dims, top5, "node of {}: split on {:?}, highest Hopkins {:?}", n.size, n.dims, top5);
                assert!(ch[0].size + ch[1].size <= n.size);
            }
            None => {
                let small = n.size < p.min_split_size();
                assert!(
                    n.cohesion < p.threshold() || !clustered || small,
                    "leaf {:?} of {}: cohesion {}, clustered {clustered}",
                    n.cluster_id,
                    n.size,
                    n.cohesion
                );
                assert!(n.dims.is_empty());
            }
        }
    }
    assert!(inner >= 1 && pm.n_clusters >= 2, "the paper's rule split nothing");
    // Node for node, the two trees differ (sizes, split components or shape).
    let shape = |m: &howmodels_core::ClusterModel| {
        m.root.walk().iter().map(|n| (n.size, n.dims.clone(), n.is_leaf())).collect::<Vec<_>>()
    };
    assert_ne!(shape(pm), shape(&default.all.clustering.model));
}
