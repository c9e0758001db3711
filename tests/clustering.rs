//! CLUSTERTRAJ / CLASSIFYTRAJ on synthetic families with known labels.


use howmodels::eval::families::{families, Family, ALL};
use howmodels::cluster::{cluster_traj, ClassifyRule};
use howmodels::eval::adjusted_rand_index;
use howmodels::{ClusterModel, ClusterParams, Preprocess};

fn ari(fams: &[Family], n: usize, seed: u64) -> (f64, howmodels::cluster::Clustering, Vec<Family>) {
    let (segs, labels) = families(fams, n, 3, seed);
    let c = cluster_traj(&segs, &ClusterParams::default(), &Preprocess::default()).unwrap();
    let got: Vec<usize> = c.assignments.iter().map(|a| a.cluster).collect();
    (adjusted_rand_index(&got, &labels), c, labels)
}

#[test]
fn recovers_four_families_with_noise_and_glitches() {
    let (a, c, _) = ari(&ALL, 60, 1);
    eprintln!("ARI {a:.3}, {} clusters", c.model.n_clusters);
    for l in c.model.root.leaves() {
        eprintln!("leaf {:?} size {} cohesion {:.3}", l.cluster_id, l.size, l.cohesion);
    }
    assert!(a >= 0.9, "ARI {a}");
}

#[test]
fn recovers_pairs_of_families() {
    for (pair, seed) in [([Family::Straight, Family::CurvedLeft], 2), ([Family::Up, Family::Down], 3)] {
        let (a, c, _) = ari(&pair, 50, seed);
        assert!(a >= 0.9, "{pair:?}: ARI {a}, {} clusters", c.model.n_clusters);
    }
}

#[test]
fn glitched_trajectories_are_flagged_as_outliers() {
    let (segs, _) = families(&ALL, 40, 4, 9);
    let c = cluster_traj(&segs, &ClusterParams::default(), &Preprocess::default()).unwrap();
    let flagged: Vec<&str> = c.assignments.iter().filter(|a| a.outlier).map(|a| a.id.as_str()).collect();
    let glitched: Vec<String> = (0..4).map(|g| format!("t{}", (g * 7919) % segs.len())).collect();
    for g in &glitched {
        assert!(flagged.contains(&g.as_str()), "{g} not flagged; flagged: {flagged:?}");
    }
    // The model records them in the nodes that removed them.
    let recorded: Vec<&String> = c.model.root.walk().into_iter().flat_map(|n| n.outliers.iter()).collect();
    assert_eq!(recorded.len(), flagged.len());
}

#[test]
fn unseen_trajectories_go_to_their_family_leaf() {
    let (_, c, labels) = ari(&ALL, 50, 4);
    // Majority leaf of each family in training.
    let leaf_of = |f: Family| {
        let mut counts = std::collections::HashMap::new();
        for (a, l) in c.assignments.iter().zip(&labels) {
            if *l == f {
                *counts.entry(a.cluster).or_insert(0) += 1;
            }
        }
        counts.into_iter().max_by_key(|&(_, v)| v).unwrap().0
    };
    let (test, tl) = families(&ALL, 15, 0, 99);
    let right = test.iter().zip(&tl).filter(|(s, f)| c.model.classify(s).unwrap() == leaf_of(**f)).count();
    assert!(right as f64 >= 0.95 * test.len() as f64, "{right}/{}", test.len());
}

#[test]
fn saved_model_classifies_like_the_in_memory_one() {
    let (_, c, _) = ari(&ALL, 30, 5);
    let loaded = ClusterModel::from_json(&c.model.to_json()).unwrap();
    assert_eq!(loaded, c.model);
    let (test, _) = families(&ALL, 10, 0, 77);
    for s in &test {
        assert_eq!(loaded.classify(s).unwrap(), c.model.classify(s).unwrap());
    }
}

#[test]
fn same_seed_same_tree_byte_for_byte() {
    let (segs, _) = families(&ALL, 30, 2, 6);
    let p = ClusterParams { seed: 42, ..ClusterParams::default() };
    let a = cluster_traj(&segs, &p, &Preprocess::default()).unwrap().model.to_json();
    let b = cluster_traj(&segs, &p, &Preprocess::default()).unwrap().model.to_json();
    assert_eq!(a, b);
    // and in a pool of a different size
    let pool = rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap();
    let c = pool.install(|| cluster_traj(&segs, &p, &Preprocess::default()).unwrap().model.to_json());
    assert_eq!(a, c);
}

#[test]
fn impossible_sets_give_one_leaf_with_a_warning() {
    let (segs, _) = families(&[Family::Straight], 1, 0, 7);
    let c = cluster_traj(&segs, &ClusterParams::default(), &Preprocess::default()).unwrap();
    assert_eq!(c.model.n_clusters, 1);
    assert!(!c.warnings.is_empty());
    let same = vec![segs[0].clone(); 5].into_iter().enumerate().map(|(i, mut s)| { s.id = format!("x{i}"); s }).collect::<Vec<_>>();
    let c = cluster_traj(&same, &ClusterParams::default(), &Preprocess::default()).unwrap();
    assert_eq!(c.model.n_clusters, 1);
    assert!(c.assignments.iter().all(|a| a.cluster == 1));
}

#[test]
fn removed_outliers_get_the_cluster_classify_gives_them() {
    let (segs, labels) = families(&ALL, 300, 12, 4);
    for rule in [ClassifyRule::NearestLeaf, ClassifyRule::Tree] {
        let params = ClusterParams { classify: rule, ..ClusterParams::default() };
        let c = cluster_traj(&segs, &params, &Preprocess::default()).unwrap();
        let outliers: Vec<usize> = (0..segs.len()).filter(|&i| c.assignments[i].outlier).collect();
        assert!(outliers.len() >= 12, "{rule:?}: only {} outliers", outliers.len());
        for &i in &outliers {
            assert_eq!(c.assignments[i].cluster, c.model.classify(&segs[i]).unwrap(), "{rule:?}: {}", segs[i].id);
        }
        let got: Vec<usize> = c.assignments.iter().map(|a| a.cluster).collect();
        let a = adjusted_rand_index(&got, &labels);
        // The nearest leaf places every removed outlier in its family's cluster here; Fig. 6's
        // five split components do not.
        match rule {
            ClassifyRule::NearestLeaf => assert!(a > 0.995, "{rule:?}: ARI {a}"),
            ClassifyRule::Tree => assert!(a > 0.9, "{rule:?}: ARI {a}"),
        }
    }
}
