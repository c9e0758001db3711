//! CLUSTERTRAJ / CLASSIFYTRAJ on synthetic families with known labels.

use howmodels_core::cluster::{cluster_traj, member_mean_distances, ClassifyRule, Sampling};
use howmodels_core::eval::adjusted_rand_index;
use howmodels_core::eval::families::{families, Family, ALL};
use howmodels_core::metric::Metric;
use howmodels_core::StepSet;
use howmodels_core::{ClusterModel, ClusterParams, Preprocess};

fn ari(fams: &[Family], n: usize, seed: u64) -> (f64, howmodels_core::cluster::Clustering, Vec<Family>) {
    let (segs, labels) = families(fams, n, 3, seed);
    let c = cluster_traj(&segs, &ClusterParams::default(), &Preprocess::default()).unwrap();
    let got: Vec<usize> = c.assignments.iter().map(|a| a.cluster).collect();
    (adjusted_rand_index(&got, &labels), c, labels)
}

/// The families are recovered (ARI >= 0.9) whatever the seed of the data: five seeds.
#[test]
fn recovers_four_families_with_noise_and_glitches() {
    for seed in 1..=5 {
        let (a, c, _) = ari(&ALL, 60, seed);
        eprintln!("seed {seed}: ARI {a:.3}, {} clusters", c.model.n_clusters);
        assert!(a >= 0.9, "seed {seed}: ARI {a}, {} clusters", c.model.n_clusters);
    }
}

#[test]
fn recovers_pairs_of_families() {
    for pair in [[Family::Straight, Family::CurvedLeft], [Family::Up, Family::Down]] {
        for seed in 2..=5 {
            let (a, c, _) = ari(&pair, 50, seed);
            assert!(a >= 0.9, "{pair:?}, seed {seed}: ARI {a}, {} clusters", c.model.n_clusters);
        }
    }
}

/// The reading of the preprocessing (README, `src/trajectory/preprocess.rs`): resampling with
/// the smoothing spline recovers the noisy families; interpolating the tracking noise instead
/// makes the angles of eq. 4 random and the clustering far worse. Over three seeds.
#[test]
fn smoothing_spline_recovers_the_noisy_families_and_interpolating_does_not() {
    for seed in [1, 2, 3] {
        let (segs, labels) = families(&ALL, 60, 0, seed);
        let ari_with = |pre: &Preprocess| {
            let c = cluster_traj(&segs, &ClusterParams::default(), pre).unwrap();
            let got: Vec<usize> = c.assignments.iter().map(|a| a.cluster).collect();
            adjusted_rand_index(&got, &labels)
        };
        let smoothing = ari_with(&Preprocess::default());
        let interpolating = ari_with(&Preprocess { smoothing_knots: None, ..Preprocess::default() });
        eprintln!("seed {seed}: smoothing ARI {smoothing:.3}, interpolating ARI {interpolating:.3}");
        assert!(Preprocess::default().smoothing_knots.is_some());
        assert!(smoothing >= 0.9, "seed {seed}: smoothing ARI {smoothing}");
        assert!(
            interpolating <= 0.7 && interpolating < smoothing - 0.3,
            "seed {seed}: interpolating ARI {interpolating}, smoothing {smoothing}"
        );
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
    let loaded = from_json(&to_json(&c.model));
    assert_eq!(loaded, c.model);
    let (test, _) = families(&ALL, 10, 0, 77);
    for s in &test {
        assert_eq!(loaded.classify(s).unwrap(), c.model.classify(s).unwrap());
    }
}

/// Byte-identical models at 1, 2 and 4 threads on a set above the exact limit (2,000), so that
/// the root's cohesion and outliers take the sampled path and its children the exact one with
/// per-thread row sums; and cohesion's own sums, exact and sampled, bit for bit.
#[test]
fn same_model_at_1_2_and_4_threads_on_the_sampled_path() {
    let (segs, _) = families(&ALL, 560, 20, 6);
    let p = ClusterParams::default();
    assert!(segs.len() > p.exact_limit(), "{} trajectories do not take the sampled path", segs.len());
    let in_pool = |threads: usize, f: &(dyn Fn() -> String + Sync)| {
        rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap().install(f)
    };
    let model = || to_json(&cluster_traj(&segs, &p, &Preprocess::default()).unwrap().model);
    let one = in_pool(1, &model);
    assert!(from_json(&one).root.cohesion_error > 0.0, "the root's cohesion was not sampled");
    for threads in [2, 4] {
        assert!(one == in_pool(threads, &model), "the model at {threads} threads differs from the one at 1 thread");
    }
    // cohesion (eq. 11) and the row means of eq. 12 directly, on both paths
    let pre = Preprocess::default();
    let trajs: Vec<Vec<[f64; 3]>> = segs.iter().map(|s| pre.apply(s).unwrap()).collect();
    let set = StepSet::from_trajectories(trajs.iter().map(|t| t.as_slice()), trajs[0].len() - 1);
    for n in [1500, segs.len()] {
        let members: Vec<usize> = (0..n).collect();
        let bits = || {
            let (rows, c) = member_mean_distances(&set, &members, Metric::Angle, Sampling::of(&p), 9).unwrap();
            let mut v: Vec<u64> = rows.iter().map(|x| x.to_bits()).collect();
            v.extend([c.value.to_bits(), c.error.to_bits()]);
            format!("{v:?}")
        };
        let one = in_pool(1, &bits);
        for threads in [2, 4] {
            assert!(one == in_pool(threads, &bits), "n = {n}: cohesion at {threads} threads differs from 1 thread");
        }
    }
}

#[test]
fn same_seed_same_tree_byte_for_byte() {
    let (segs, _) = families(&ALL, 30, 2, 6);
    let p = ClusterParams::builder().seed(42).build().unwrap();
    let a = to_json(&cluster_traj(&segs, &p, &Preprocess::default()).unwrap().model);
    let b = to_json(&cluster_traj(&segs, &p, &Preprocess::default()).unwrap().model);
    assert_eq!(a, b);
    // and in a pool of a different size
    let pool = rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap();
    let c = pool.install(|| to_json(&cluster_traj(&segs, &p, &Preprocess::default()).unwrap().model));
    assert_eq!(a, c);
}

#[test]
fn impossible_sets_give_one_leaf_with_a_warning() {
    let (segs, _) = families(&[Family::Straight], 1, 0, 7);
    let c = cluster_traj(&segs, &ClusterParams::default(), &Preprocess::default()).unwrap();
    assert_eq!(c.model.n_clusters, 1);
    assert!(!c.warnings.is_empty());
    let same = vec![segs[0].clone(); 5]
        .into_iter()
        .enumerate()
        .map(|(i, mut s)| {
            s.id = format!("x{i}");
            s
        })
        .collect::<Vec<_>>();
    let c = cluster_traj(&same, &ClusterParams::default(), &Preprocess::default()).unwrap();
    assert_eq!(c.model.n_clusters, 1);
    assert!(c.assignments.iter().all(|a| a.cluster == 1));
}

#[test]
fn removed_outliers_get_the_cluster_classify_gives_them() {
    let (segs, labels) = families(&ALL, 300, 12, 4);
    for rule in [ClassifyRule::NearestLeaf, ClassifyRule::Tree] {
        let params = ClusterParams::builder().classify(rule).build().unwrap();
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

/// The model as the saved JSON (`howmodels-io` writes it with serde's pretty printer).
fn to_json(m: &ClusterModel) -> String {
    serde_json::to_string_pretty(m).unwrap()
}

/// A model back from [`to_json`], checked as a loaded model is.
fn from_json(text: &str) -> ClusterModel {
    let m: ClusterModel = serde_json::from_str(text).unwrap();
    m.validate().unwrap();
    m
}
