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

/// The paper's rule stays available and gives a different tree where its absolute threshold
/// differs from the default's relative one.
#[test]
fn the_paper_stop_rule_is_an_option() {
    let Some(dir) = common::ue_adl() else { return };
    let paper = mx::run(&dir, &MocapOptions::default(), &ClusterParams::paper(), false).unwrap();
    assert_eq!(paper.all.clustering.model.params.stop(), howmodels_core::cluster::StopRule::Paper);
    assert_eq!(paper.all.clustering.model.params.dims(), 5);
    assert_eq!(paper.all.clustering.model.params.split_components(), howmodels_core::cluster::SplitComponents::Top);
    assert!(paper.all.clustering.model.n_clusters >= 2);
}
