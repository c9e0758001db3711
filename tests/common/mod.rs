//! Fixtures shared by the GrAM and OWL tests: hand-built training tables (Table I) and small
//! cluster models whose leaves are all the OWL needs.
#![allow(dead_code)]

use howmodels_core::cluster::{ClusterModel, ClusterParams, Node, MODEL_VERSION};
use howmodels_core::gram::Instance;
use howmodels_core::Preprocess;

pub const OBJ: &str = "objectActedOn";
pub const HAND: &str = "bodyPartsUsed";

/// `n` instances with the values `pairs` in `cluster`; ids `r0`, `r1`, ... in push order.
pub fn push(out: &mut Vec<Instance>, pairs: &[(&str, &str)], cluster: usize, n: usize) {
    for _ in 0..n {
        let values = pairs.iter().map(|(k, v)| (k.to_string(), v.to_string())).collect();
        out.push(Instance { id: format!("r{}", out.len()), values, cluster, outlier: false });
    }
}

/// Table I of the paper, with 3 to 6 instances per combination.
pub fn table_i() -> Vec<Instance> {
    let rows = [
        ("PlaceMat", 3, 3),
        ("Cup", 4, 4),
        ("DinnerPlate", 4, 4),
        ("Napkin", 3, 3),
        ("SilverwarePiece", 2, 5),
        ("Drawer", 3, 3),
        ("Cupboard", 1, 1),
    ];
    let mut out = Vec::new();
    for (k, (obj, left, right)) in rows.iter().enumerate() {
        push(&mut out, &[(OBJ, obj), (HAND, "LeftHand")], *left, 3 + k % 4);
        push(&mut out, &[(OBJ, obj), (HAND, "RightHand")], *right, 3 + (k + 2) % 4);
    }
    out
}

/// A leaf with cluster id `k` and a two-component centroid that differs per `k`.
pub fn leaf(k: usize) -> Node {
    let f = k as f64;
    Node {
        size: 10,
        cohesion: 0.1,
        cohesion_error: 0.0,
        hopkins: vec![0.5, 0.5],
        centroid_steps: vec![[f, 0.5, 0.0], [0.25, -f, 1.0]],
        centroid_points: vec![[-f - 0.25, f - 0.5, -1.0], [-0.25, f, -1.0], [0.0, 0.0, 0.0]],
        outliers: vec![],
        dims: vec![],
        split_test: None,
        cluster_id: Some(k),
        children: None,
    }
}

/// An inner node over `a` and `b`.
pub fn inner(a: Node, b: Node) -> Node {
    Node { cluster_id: None, dims: vec![0], children: Some(Box::new([a, b])), ..leaf(0) }
}

/// A cluster model with leaves 1..=n (the tree's shape does not matter for the OWL).
pub fn clusters(n: usize) -> ClusterModel {
    let mut root = leaf(1);
    for k in 2..=n {
        root = inner(root, leaf(k));
    }
    ClusterModel {
        version: MODEL_VERSION,
        action: Some("Reaching".into()),
        preprocess: Preprocess::default(),
        params: ClusterParams::default(),
        components: 2,
        n_clusters: n,
        root,
        promps: Vec::new(),
    }
}

mod prereq;
#[allow(unused_imports)]
pub use prereq::*;
