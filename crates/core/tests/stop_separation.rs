//! The separation stop rule (`--stop separation`, `StopRule::Separation`, `cluster/stop.rs`):
//! each split is tested against a structureless Gaussian reference with the node's own
//! variability, and made only where its halves are separated beyond it.

use howmodels_core::cluster::{cluster_traj, StopRule};
use howmodels_core::eval::adjusted_rand_index;
use howmodels_core::eval::families::{families, Family, ALL};
use howmodels_core::{ClusterParams, Preprocess};

fn separation() -> ClusterParams {
    ClusterParams::builder().stop(StopRule::Separation).build().unwrap()
}

/// Four families: every split made was tested and accepted, the test is recorded in the model,
/// and the families are recovered.
#[test]
fn separated_families_pass_the_split_test_at_every_inner_node() {
    let (segs, labels) = families(&ALL, 60, 0, 3);
    let c = cluster_traj(&segs, &separation(), &Preprocess::default()).unwrap();
    let got: Vec<usize> = c.assignments.iter().map(|a| a.cluster).collect();
    let ari = adjusted_rand_index(&got, &labels);
    assert!(ari >= 0.9, "ARI {ari:.3}, {} clusters", c.model.n_clusters);
    let mut inner = 0;
    for n in c.model.root.walk() {
        if !n.is_leaf() {
            inner += 1;
            let t = n.split_test.expect("an inner node of the separation rule records its split test");
            assert!(t.accepted, "inner node of {} split although its test refused: {t:?}", n.size);
        }
    }
    assert!(inner >= 3, "{inner} inner nodes for four families");
}

/// One family (one way of moving, with tracking noise): the root's split is tested and
/// refused, so the tree is one leaf, where the threshold of the paper's rule alone would not
/// say whether the noise is structure.
#[test]
fn one_family_is_not_split() {
    for fam in [Family::Straight, Family::CurvedLeft] {
        let (segs, _) = families(&[fam], 120, 0, 5);
        let c = cluster_traj(&segs, &separation(), &Preprocess::default()).unwrap();
        assert_eq!(c.model.n_clusters, 1, "{fam:?}: {} clusters", c.model.n_clusters);
        let root = &c.model.root;
        if let Some(t) = root.split_test {
            assert!(!t.accepted, "{fam:?}: {t:?}");
        } else {
            // The root stopped before a split was tried (tight or not clustered): also one leaf,
            // by the rules every stop rule shares.
            assert!(
                root.cohesion < 0.15 || root.hopkins.iter().all(|&h| h < 0.5),
                "{fam:?}: cohesion {}",
                root.cohesion
            );
        }
    }
}
