//! The GrAM rule learner on hand-built tables whose right rules are known (paper V, Table I).

use std::collections::BTreeMap;

use howmodels_core::gram::{self, Instance, LearnParams, Spec, UNKNOWN};

#[path = "../../../tests/common/mod.rs"]
mod common;

use common::{table_i, HAND, OBJ};

fn spec() -> Spec {
    Spec::new("reachTrajModel", "Reaching", &[OBJ, HAND])
}

/// `n` instances with the given values in `cluster`; a `None` value is absent.
fn push(out: &mut Vec<Instance>, obj: Option<&str>, hand: Option<&str>, cluster: usize, n: usize) {
    let pairs: Vec<(&str, &str)> =
        [(OBJ, obj), (HAND, hand)].into_iter().filter_map(|(k, v)| v.map(|v| (k, v))).collect();
    common::push(out, &pairs, cluster, n);
}

fn ctx(pairs: &[(&str, &str)]) -> BTreeMap<String, String> {
    pairs.iter().map(|(k, v)| (k.to_string(), v.to_string())).collect()
}

fn conds(pairs: &[(&str, &str)]) -> Vec<(String, String)> {
    pairs.iter().map(|(k, v)| (k.to_string(), v.to_string())).collect()
}

fn rule_set(m: &gram::ActionModel) -> Vec<(Vec<(String, String)>, usize)> {
    m.rules.iter().map(|r| (r.conditions.clone(), r.cluster)).collect()
}

#[test]
fn table_i_gives_the_minimal_rules() {
    let data = table_i();
    let m = gram::learn(&data, &spec(), &LearnParams::default()).unwrap();
    let expected = vec![
        (conds(&[(OBJ, "Cupboard")]), 1),
        (conds(&[(OBJ, "SilverwarePiece"), (HAND, "LeftHand")]), 2),
        (conds(&[(OBJ, "Drawer")]), 3),
        (conds(&[(OBJ, "Napkin")]), 3),
        (conds(&[(OBJ, "PlaceMat")]), 3),
        (conds(&[(OBJ, "Cup")]), 4),
        (conds(&[(OBJ, "DinnerPlate")]), 4),
        (conds(&[(OBJ, "SilverwarePiece"), (HAND, "RightHand")]), 5),
    ];
    let mut got = rule_set(&m);
    got.sort_by(|a, b| a.1.cmp(&b.1).then(a.0.cmp(&b.0)));
    assert_eq!(got, expected, "\n{}", m.rules_text());
    for r in &m.rules {
        assert_eq!(r.confidence, 1.0);
        let covered = data.iter().filter(|i| r.conditions.iter().all(|(o, v)| i.value(o) == v)).count();
        assert_eq!(r.support, covered, "{r:?}");
    }
    // The full table: all 14 combinations, each predicted as observed.
    assert_eq!(m.table.len(), 14);
    assert!(m.table.iter().all(|row| row.predicted == row.cluster && row.counts.len() == 1));
    assert_eq!(m.table.iter().map(|r| r.support).sum::<usize>(), data.len());
    assert!(m.table_text().contains("Cup\tLeftHand\t4\t4"), "{}", m.table_text());
}

#[test]
fn rules_are_ordered_and_deterministic_whatever_the_input_order() {
    let mut data = table_i();
    let a = gram::learn(&data, &spec(), &LearnParams::default()).unwrap();
    data.reverse();
    data.swap(3, 17);
    let b = gram::learn(&data, &spec(), &LearnParams { seed: 99, ..LearnParams::default() }).unwrap();
    assert_eq!(a.rules, b.rules);
    assert_eq!(a.table, b.table);
    let keys: Vec<usize> = a.rules.iter().map(|r| r.cluster).collect();
    let mut sorted = keys.clone();
    sorted.sort_unstable();
    assert_eq!(keys, sorted);
}

#[test]
fn select_exact_partial_and_none() {
    let m = gram::learn(&table_i(), &spec(), &LearnParams::default()).unwrap();
    let s = m.select(&ctx(&[(OBJ, "Cup"), (HAND, "LeftHand")])).unwrap();
    assert_eq!((s.cluster, s.exact, s.confidence), (Some(4), true, 1.0));
    assert_eq!(s.matched, conds(&[(OBJ, "Cup")]));
    let s = m.select(&ctx(&[(OBJ, "SilverwarePiece"), (HAND, "RightHand")])).unwrap();
    assert_eq!((s.cluster, s.exact), (Some(5), true));
    // An unseen hand: no rule for silverware; the instances sharing the object decide.
    let s = m.select(&ctx(&[(OBJ, "SilverwarePiece"), (HAND, "Foot")])).unwrap();
    assert!(!s.exact);
    assert_eq!(s.matched, conds(&[(OBJ, "SilverwarePiece")]));
    // Silverware is row k = 4 of table_i(): 3 left-hand (cluster 2), 5 right-hand (cluster 5).
    assert_eq!(s.cluster, Some(5));
    assert!((s.confidence - 5.0 / 8.0).abs() < 1e-12);
    // An unseen object with a known hand: the hand's majority, clearly partial.
    let s = m.select(&ctx(&[(OBJ, "Spoon"), (HAND, "LeftHand")])).unwrap();
    assert_eq!((s.cluster, s.exact), (Some(3), false));
    assert_eq!(s.matched, conds(&[(HAND, "LeftHand")]));
    assert!(s.confidence < 0.6);
    // Nothing known at all: no answer rather than a made-up one.
    let s = m.select(&ctx(&[(OBJ, "Spoon"), (HAND, "Foot")])).unwrap();
    assert_eq!((s.cluster, s.confidence, s.exact), (None, 0.0, false));
    assert!(s.matched.is_empty());
}

#[test]
fn a_context_with_an_unknown_property_is_an_error() {
    let m = gram::learn(&table_i(), &spec(), &LearnParams::default()).unwrap();
    let e = m.select(&ctx(&[(OBJ, "Cup"), ("handUsed", "LeftHand")])).unwrap_err();
    assert!(matches!(e, howmodels_core::Error::Param { .. }));
    assert!(e.to_string().contains("handUsed"), "{e}");
}

#[test]
fn ties_go_to_the_smaller_cluster() {
    let mut data = Vec::new();
    push(&mut data, Some("Cup"), Some("LeftHand"), 7, 5);
    push(&mut data, Some("Cup"), Some("LeftHand"), 2, 5);
    push(&mut data, Some("Plate"), Some("LeftHand"), 7, 20);
    push(&mut data, Some("Fork"), Some("LeftHand"), 3, 20);
    let m = gram::learn(&data, &spec(), &LearnParams::default()).unwrap();
    let row = m.table.iter().find(|r| r.values[0].1 == "Cup").unwrap();
    assert_eq!((row.cluster, row.predicted), (2, 2));
    assert_eq!(row.counts, BTreeMap::from([(2, 5), (7, 5)]));
    let s = m.select(&ctx(&[(OBJ, "Cup"), (HAND, "LeftHand")])).unwrap();
    assert_eq!((s.cluster, s.exact, s.confidence), (Some(2), true, 0.5));
    assert_eq!(s.matched, conds(&[(OBJ, "Cup")]));
    assert_eq!(m, gram::learn(&data, &spec(), &LearnParams::default()).unwrap());
}

#[test]
fn pruning_folds_a_weak_split_into_one_rule() {
    // Cups are a coin toss between 2 and 7, plates are 7: not worth a split at CF 0.25.
    let mut data = Vec::new();
    push(&mut data, Some("Cup"), Some("LeftHand"), 7, 3);
    push(&mut data, Some("Cup"), Some("LeftHand"), 2, 3);
    push(&mut data, Some("Plate"), Some("LeftHand"), 7, 4);
    let m = gram::learn(&data, &spec(), &LearnParams::default()).unwrap();
    assert_eq!(rule_set(&m), vec![(vec![], 7)], "{}", m.rules_text());
    assert!((m.rules[0].confidence - 0.7).abs() < 1e-12);
    let row = m.table.iter().find(|r| r.values[0].1 == "Cup").unwrap();
    assert_eq!((row.cluster, row.predicted), (2, 7));
}

#[test]
fn missing_values_are_a_value_of_their_own() {
    let mut data = Vec::new();
    push(&mut data, Some("Cup"), Some("LeftHand"), 1, 5);
    push(&mut data, Some("Cup"), None, 2, 5);
    push(&mut data, Some("Plate"), Some("RightHand"), 3, 5);
    push(&mut data, None, Some("RightHand"), 3, 4);
    let m = gram::learn(&data, &spec(), &LearnParams::default()).unwrap();
    assert!(m.domains[HAND].contains(&UNKNOWN.to_string()));
    assert!(m.domains[OBJ].contains(&UNKNOWN.to_string()));
    // A context without the hand is the `unknown` hand.
    let s = m.select(&ctx(&[(OBJ, "Cup")])).unwrap();
    assert_eq!((s.cluster, s.exact), (Some(2), true));
    let s = m.select(&ctx(&[(OBJ, "Cup"), (HAND, "LeftHand")])).unwrap();
    assert_eq!((s.cluster, s.exact), (Some(1), true));
    let s = m.select(&ctx(&[(HAND, "RightHand")])).unwrap();
    assert_eq!(s.cluster, Some(3));
    for row in &m.table {
        assert_eq!(row.predicted, row.cluster);
    }
}

#[test]
fn a_single_cluster_is_one_unconditional_rule() {
    let mut data = Vec::new();
    push(&mut data, Some("Cup"), Some("LeftHand"), 3, 4);
    push(&mut data, Some("Plate"), Some("RightHand"), 3, 2);
    let m = gram::learn(&data, &spec(), &LearnParams::default()).unwrap();
    assert_eq!(m.rules.len(), 1);
    let r = &m.rules[0];
    assert!(r.conditions.is_empty());
    assert_eq!((r.cluster, r.support, r.confidence), (3, 6, 1.0));
    let s = m.select(&ctx(&[(OBJ, "Spoon")])).unwrap();
    assert_eq!((s.cluster, s.exact), (Some(3), true));
    assert!(m.rules_text().contains("(always) -> cluster 3"));
}

#[test]
fn noise_is_pruned_and_lowers_the_confidence() {
    let mut data = table_i();
    // One stray cup trajectory in cluster 3 per hand, and one stray drawer in cluster 1.
    push(&mut data, Some("Cup"), Some("LeftHand"), 3, 1);
    push(&mut data, Some("Cup"), Some("RightHand"), 3, 1);
    push(&mut data, Some("Drawer"), Some("RightHand"), 1, 1);
    let clean = gram::learn(&table_i(), &spec(), &LearnParams::default()).unwrap();
    let m = gram::learn(&data, &spec(), &LearnParams::default()).unwrap();
    assert_eq!(rule_set(&m), rule_set(&clean), "\n{}", m.rules_text());
    let cup = m.rules.iter().find(|r| r.conditions == conds(&[(OBJ, "Cup")])).unwrap();
    let cups = data.iter().filter(|i| i.value(OBJ) == "Cup").count();
    assert_eq!(cup.support, cups);
    assert!((cup.confidence - (cups - 2) as f64 / cups as f64).abs() < 1e-12);
    assert!(cup.confidence < 1.0);
}

#[test]
fn predict_gives_the_context_distribution_of_a_cluster() {
    let data = table_i();
    let m = gram::learn(&data, &spec(), &LearnParams::default()).unwrap();
    let p = m.predict(4);
    let in4: Vec<&Instance> = data.iter().filter(|i| i.cluster == 4).collect();
    let cups = in4.iter().filter(|i| i.value(OBJ) == "Cup").count();
    assert!((p[OBJ]["Cup"] - cups as f64 / in4.len() as f64).abs() < 1e-12);
    assert!((p[OBJ].values().sum::<f64>() - 1.0).abs() < 1e-12);
    assert!((p[HAND].values().sum::<f64>() - 1.0).abs() < 1e-12);
    assert!(!p[OBJ].contains_key("Napkin"));
    assert_eq!(p[HAND].len(), 2);
    assert!(m.predict(99).is_empty());
}

#[test]
fn bad_training_sets_are_clear_errors() {
    let mut one = Vec::new();
    push(&mut one, Some("Cup"), Some("LeftHand"), 1, 1);
    let e = gram::learn(&one, &spec(), &LearnParams::default()).unwrap_err();
    assert!(matches!(e, howmodels_core::Error::Training { .. }) && e.to_string().contains("at least two"), "{e}");
    let mut data = Vec::new();
    push(&mut data, Some("Cup"), None, 1, 3);
    push(&mut data, Some("Plate"), None, 2, 3);
    let e = gram::learn(&data, &spec(), &LearnParams::default()).unwrap_err();
    assert!(e.to_string().contains("bodyPartsUsed"), "{e}");
    let bad = LearnParams { confidence_factor: 0.9, ..LearnParams::default() };
    assert!(matches!(gram::learn(&table_i(), &spec(), &bad), Err(howmodels_core::Error::Param { .. })));
    let dup = Spec::new("m", "Reaching", &[OBJ, OBJ]);
    assert!(matches!(gram::learn(&table_i(), &dup, &LearnParams::default()), Err(howmodels_core::Error::Param { .. })));
}

#[test]
fn json_round_trip() {
    let m = gram::learn(&table_i(), &spec(), &LearnParams::default()).unwrap();
    let back =
        howmodels_io::model::action_model_from_json(&howmodels_io::model::action_model_to_json(&m), "m.json").unwrap();
    assert_eq!(back, m);
    let mut broken = m.clone();
    broken.table[0].values.pop();
    let e = howmodels_io::model::action_model_from_json(&howmodels_io::model::action_model_to_json(&broken), "m.json")
        .unwrap_err();
    assert!(e.to_string().contains("table row 1"), "{e}");
    let mut broken = m.clone();
    broken.rules[0].conditions[0].0 = "colour".into();
    let e = howmodels_io::model::action_model_from_json(&howmodels_io::model::action_model_to_json(&broken), "m.json")
        .unwrap_err();
    assert!(e.to_string().contains("colour"), "{e}");
    let e = howmodels_io::model::action_model_from_json("{\"version\": 1}", "m.json").unwrap_err();
    assert!(e.to_string().starts_with("m.json:"), "{e}");
}

// ---------------------------------------------------------------------------------------------
// End to end: segments -> CLUSTERTRAJ -> instances -> rules -> select / predict, and the CLI.

use howmodels_core::{ClusterParams, Preprocess, Segment};
use rand::{Rng, SeedableRng};

/// Reaching segments whose shape depends on the context: cups bulge up, left-hand forks to the
/// left, right-hand forks to the right, drawers down. Shoulders are given (a person at the
/// origin facing +y).
fn synth_segments(per_combination: usize, seed: u64) -> Vec<Segment> {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let combos = [
        ("Cup", "LeftHand", [0.0, 0.0, 0.5]),
        ("Cup", "RightHand", [0.0, 0.0, 0.5]),
        ("Fork", "LeftHand", [-0.5, 0.0, 0.0]),
        ("Fork", "RightHand", [0.5, 0.0, 0.0]),
        ("Drawer", "LeftHand", [0.0, 0.2, -0.5]),
        ("Drawer", "RightHand", [0.0, 0.2, -0.5]),
    ];
    let mut out = Vec::new();
    for k in 0..per_combination {
        for (obj, hand, bulge) in combos {
            let n = 40 + rng.random_range(0..20);
            let start = [rng.random_range(-0.05..0.05), -0.3 + rng.random_range(-0.05..0.05), 1.0];
            let end = [0.2 + rng.random_range(-0.05..0.05), 0.6 + rng.random_range(-0.05..0.05), 1.0];
            let points = (0..n)
                .map(|f| {
                    let t = f as f64 / (n - 1) as f64;
                    let b = (std::f64::consts::PI * t).sin();
                    let mut p = [0.0; 3];
                    for c in 0..3 {
                        p[c] = start[c] + (end[c] - start[c]) * t + bulge[c] * b + rng.random_range(-0.004..0.004);
                    }
                    p
                })
                .collect();
            let mut s = Segment::new(format!("{obj}-{hand}-{k}"), points);
            s.action = "Reaching".into();
            s.left_shoulder = Some(vec![[-0.2, 0.0, 1.4]; n]);
            s.right_shoulder = Some(vec![[0.2, 0.0, 1.4]; n]);
            s.observables = BTreeMap::from([(OBJ.to_string(), obj.to_string()), (HAND.to_string(), hand.to_string())]);
            out.push(s);
        }
    }
    out
}

#[test]
fn end_to_end_from_segments() {
    let segments = synth_segments(6, 7);
    let c =
        howmodels_core::cluster::cluster_traj(&segments, &ClusterParams::default(), &Preprocess::default()).unwrap();
    let instances = gram::instances(&segments, &c.assignments, &spec()).unwrap();
    assert_eq!(instances.len(), segments.len());
    let m = gram::learn(&instances, &spec(), &LearnParams::default()).unwrap();
    assert!(m.clusters.iter().all(|k| (1..=c.model.n_clusters).contains(k)));
    for row in &m.table {
        let s = m.select(&row.values.iter().cloned().collect()).unwrap();
        assert_eq!((s.cluster, s.exact), (Some(row.predicted), true), "{row:?}");
    }
    // Robot: the mean trajectory of the selected cluster, anchored in a world frame.
    let s = m.select(&ctx(&[(OBJ, "Cup"), (HAND, "LeftHand")])).unwrap();
    let k = s.cluster.unwrap();
    let mean = gram::mean_trajectory(&c.model, k).unwrap();
    assert_eq!(mean.len(), 100);
    let target = [2.0, 3.0, 0.9];
    let (l, r) = ([1.0, 1.0, 1.4], [1.0, 1.4, 1.4]);
    let world = gram::anchor_trajectory(&mean, &c.model.preprocess, target, Some((l, r))).unwrap();
    assert_eq!(*world.last().unwrap(), target);
    let norm =
        |p: [f64; 3], q: [f64; 3]| ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt();
    assert!((norm(world[0], target) - norm(mean[0], [0.0; 3])).abs() < 1e-9);
    assert!(gram::mean_trajectory(&c.model, 999).is_err());
    let anchor = gram::Anchor { target, shoulders: Some((l, r)) };
    let (sel, traj) =
        gram::select_trajectory(&m, &c.model, &ctx(&[(OBJ, "Cup"), (HAND, "LeftHand")]), Some(&anchor)).unwrap();
    assert_eq!((sel, traj), (s.clone(), Some(world.clone())));
    let (sel, traj) = gram::select_trajectory(&m, &c.model, &ctx(&[(OBJ, "Spoon"), (HAND, "Foot")]), None).unwrap();
    assert_eq!((sel.cluster, traj), (None, None));
    // Human: whole and partial trajectories.
    let held_out = synth_segments(1, 8);
    for seg in &held_out {
        let p = gram::classify_and_predict(&m, &c.model, seg, None).unwrap();
        assert_eq!(p.cluster, c.model.classify(seg).unwrap());
        for dist in p.distribution.values() {
            assert!((dist.values().sum::<f64>() - 1.0).abs() < 1e-12);
        }
    }
    let acc = gram::accuracy_by_fraction(&m, &c.model, &held_out, &[0.1, 0.33, 1.0]).unwrap();
    assert_eq!(acc.len(), 3);
    assert_eq!(acc[1].known, 33);
    assert_eq!(acc[2].cluster_accuracy, 1.0);
    for a in &acc {
        assert_eq!(a.n, held_out.len());
        assert!((0.0..=1.0).contains(&a.cluster_accuracy));
        assert!(a.observable_accuracy.values().all(|v| (0.0..=1.0).contains(v)));
    }
    assert!(gram::accuracy_by_fraction(&m, &c.model, &held_out, &[0.0]).is_err());
    // Deterministic: the same seed, the same model.
    let again =
        gram::learn(&gram::instances(&segments, &c.assignments, &spec()).unwrap(), &spec(), &LearnParams::default())
            .unwrap();
    assert_eq!(again, m);
}

#[test]
fn holdout_split_is_seeded() {
    let (a_train, a_test) = gram::holdout_split(20, 0.25, 3).unwrap();
    let (b_train, b_test) = gram::holdout_split(20, 0.25, 3).unwrap();
    assert_eq!((&a_train, &a_test), (&b_train, &b_test));
    assert_eq!((a_train.len(), a_test.len()), (15, 5));
    let mut all: Vec<usize> = a_train.iter().chain(&a_test).copied().collect();
    all.sort_unstable();
    assert_eq!(all, (0..20).collect::<Vec<_>>());
    assert_ne!(gram::holdout_split(20, 0.25, 4).unwrap().1, a_test);
    assert!(gram::holdout_split(20, 1.0, 3).is_err());
}

#[test]
fn cli_learn_select_predict() {
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("reach.jsonl");
    howmodels_io::segments::write_segments(&input, &synth_segments(4, 11)).unwrap();
    let exe = env!("CARGO_BIN_EXE_howmodels");
    let run = |args: &[&str]| {
        let o = std::process::Command::new(exe).args(args).output().unwrap();
        (
            o.status.code(),
            String::from_utf8_lossy(&o.stdout).into_owned(),
            String::from_utf8_lossy(&o.stderr).into_owned(),
        )
    };
    let out = dir.path().join("model");
    let (code, stdout, stderr) = run(&[
        "learn",
        input.to_str().unwrap(),
        "--observables",
        "objectActedOn,bodyPartsUsed",
        "--out",
        out.to_str().unwrap(),
        "--name",
        "reachTrajModel",
    ]);
    assert_eq!(code, Some(0), "{stderr}");
    assert!(
        stdout.contains("rules:")
            && stdout.contains("-> cluster")
            && stdout.contains("objectActedOn\tbodyPartsUsed\tcluster"),
        "{stdout}"
    );
    for f in ["model.json", "action_model.json", "reachTrajModel.ttl", "reachTrajModel.owl"] {
        assert!(out.join(f).is_file(), "{f}");
    }
    let d = out.to_str().unwrap();
    let (code, stdout, stderr) =
        run(&["select", d, "--context", "objectActedOn=Cup,bodyPartsUsed=LeftHand", "--target", "1,2,-0.5"]);
    assert_eq!(code, Some(0), "{stderr}");
    let lines: Vec<&str> = stdout.lines().collect();
    assert!(
        lines[0].starts_with("# cluster ")
            && lines[1].starts_with("# confidence ")
            && lines[2].starts_with("# match exact"),
        "{stdout}"
    );
    assert_eq!(lines[3], "x,y,z");
    assert_eq!(lines.len(), 4 + 100);
    assert_eq!(*lines.last().unwrap(), "1,2,-0.5");
    let (code, stdout, _) = run(&["select", d, "--context", "objectActedOn=Spoon,bodyPartsUsed=Foot"]);
    assert_eq!(code, Some(0));
    assert!(stdout.starts_with("# cluster none"), "{stdout}");
    let (code, _, stderr) = run(&["select", d, "--context", "handUsed=LeftHand"]);
    assert_eq!(code, Some(2));
    assert!(stderr.contains("handUsed") && stderr.starts_with("howmodels: error:"), "{stderr}");
    let (code, stdout, stderr) = run(&["predict", d, input.to_str().unwrap(), "--fraction", "0.33"]);
    assert_eq!(code, Some(0), "{stderr}");
    assert!(stdout.starts_with("id,cluster,observable,value,probability\n"));
    assert!(stdout.lines().count() > 24);
    let (code, stdout, _) = run(&["predict", d, input.to_str().unwrap(), "--evaluate"]);
    assert_eq!(code, Some(0));
    assert_eq!(stdout.lines().count(), 11);
    // Bad input: an observable no segment has; fewer than two trajectories.
    let (code, _, stderr) = run(&["learn", input.to_str().unwrap(), "--observables", "colour", "--out", d]);
    assert_eq!(code, Some(2));
    assert!(stderr.contains("colour"), "{stderr}");
    let one = dir.path().join("one.jsonl");
    howmodels_io::segments::write_segments(&one, &synth_segments(1, 1)[..1]).unwrap();
    let (code, _, stderr) = run(&["learn", one.to_str().unwrap(), "--observables", "objectActedOn", "--out", d]);
    assert_eq!(code, Some(2));
    assert!(stderr.contains("at least two"), "{stderr}");
}

/// `select --start/--via/--corridor` print the cluster's primitive conditioned on them (CSV with a
/// standard deviation per coordinate), and `predict --method promp` predicts by the primitives.
#[test]
fn cli_select_conditions_the_primitive_and_predict_uses_it() {
    let dir = tempfile::tempdir().unwrap();
    let input = dir.path().join("reach.jsonl");
    howmodels_io::segments::write_segments(&input, &synth_segments(4, 12)).unwrap();
    let exe = env!("CARGO_BIN_EXE_howmodels");
    let run = |args: &[&str]| {
        let o = std::process::Command::new(exe).args(args).output().unwrap();
        (
            o.status.code(),
            String::from_utf8_lossy(&o.stdout).into_owned(),
            String::from_utf8_lossy(&o.stderr).into_owned(),
        )
    };
    let out = dir.path().join("model");
    let d = out.to_str().unwrap();
    let (code, _, stderr) =
        run(&["learn", input.to_str().unwrap(), "--observables", "objectActedOn,bodyPartsUsed", "--out", d]);
    assert_eq!(code, Some(0), "{stderr}");
    let ctx = "objectActedOn=Cup,bodyPartsUsed=LeftHand";
    let rows = |stdout: &str| -> Vec<Vec<f64>> {
        stdout
            .lines()
            .skip_while(|l| l.starts_with('#'))
            .skip(1)
            .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
            .collect()
    };
    let (code, stdout, stderr) = run(&[
        "select",
        d,
        "--context",
        ctx,
        "--target",
        "1,2,-0.5",
        "--start",
        "0.9,1.2,-0.6",
        "--via",
        "0.5:1,1.6,0",
    ]);
    assert_eq!(code, Some(0), "{stderr}");
    let header: Vec<&str> = stdout.lines().take(5).collect();
    assert!(header[0].starts_with("# cluster ") && header[2].starts_with("# match exact"), "{stdout}");
    assert!(header[3].starts_with("# primitive conditioned on start, goal, 1 via-point; 2 sd at most "), "{stdout}");
    assert_eq!(header[4], "x,y,z,sd_x,sd_y,sd_z");
    let r = rows(&stdout);
    assert_eq!(r.len(), 100);
    assert!(r.iter().all(|row| row.len() == 6 && row[3..].iter().all(|s| *s >= 0.0)));
    let close = |a: &[f64], b: [f64; 3], tol: f64| (0..3).all(|c| (a[c] - b[c]).abs() < tol);
    assert!(close(&r[0], [0.9, 1.2, -0.6], 1e-9), "{:?}", r[0]);
    assert!(close(&r[99], [1.0, 2.0, -0.5], 1e-9), "{:?}", r[99]);
    // Phase 0.5 is between points 49 and 50 of 100: the path passes close to the via-point.
    assert!(close(&r[49], [1.0, 1.6, 0.0], 0.05) && close(&r[50], [1.0, 1.6, 0.0], 0.05), "{:?}", &r[49..51]);
    // A goal with a standard deviation, the corridor alone, and shoulders.
    let (code, stdout, stderr) = run(&[
        "select",
        d,
        "--context",
        ctx,
        "--target",
        "1,2,-0.5:0.01",
        "--corridor",
        "--left-shoulder",
        "0,0,1.4",
        "--right-shoulder",
        "0,-1,1.4",
    ]);
    assert_eq!(code, Some(0), "{stderr}");
    assert!(stdout.contains("# primitive conditioned on goal; "), "{stdout}");
    let r = rows(&stdout);
    assert!(close(&r[99], [1.0, 2.0, -0.5], 0.03) && r[99][3] < 0.02 && r[50][3] > r[99][3], "{:?} {:?}", r[50], r[99]);
    // Today's output is unchanged without them.
    let (_, stdout, _) = run(&["select", d, "--context", ctx, "--target", "1,2,-0.5"]);
    assert!(stdout.lines().nth(3) == Some("x,y,z"), "{stdout}");
    // Bad options name themselves.
    for (args, says) in [
        (vec!["--start", "0,0,0"], "need --target"),
        (vec!["--target", "1,2,3", "--via", "2:0,0,0"], "phase 2 in `2:0,0,0` is outside [0, 1]"),
        (vec!["--target", "1,2,3", "--via", "0,0,0"], "is not t:x,y,z"),
        (vec!["--target", "1,2,3:-1", "--corridor"], "must be >= 0"),
        (vec!["--target", "1,2,3:1"], "needs --start, --via or --corridor"),
        (vec!["--target", "1,2,3", "--start", "0,0"], "not three finite numbers"),
    ] {
        let mut a = vec!["select", d, "--context", ctx];
        a.extend(args);
        let (code, _, stderr) = run(&a);
        assert_eq!(code, Some(2), "{a:?}");
        assert!(stderr.contains(says), "{a:?}: {stderr}");
    }
    // Prediction by the primitives.
    let inp = input.to_str().unwrap();
    let (code, stdout, stderr) = run(&["predict", d, inp, "--evaluate", "--method", "promp"]);
    assert_eq!(code, Some(0), "{stderr}");
    assert_eq!(stdout.lines().count(), 11);
    let last = |s: &str| -> Vec<f64> { s.lines().last().unwrap().split(',').map(|v| v.parse().unwrap()).collect() };
    let (_, classify, _) = run(&["predict", d, inp, "--evaluate"]);
    // On the training set itself, the whole trajectory: as good as CLASSIFYTRAJ.
    let (p, c) = (last(&stdout), last(&classify));
    assert!(p[3] >= 0.95 && p[4] >= c[4] - 1e-9 && p[5] >= c[5] - 1e-9, "promp {stdout}\nclassify {classify}");
    let (code, stdout, stderr) = run(&["predict", d, inp, "--fraction", "0.5", "--method", "promp", "--posterior"]);
    assert_eq!(code, Some(0), "{stderr}");
    assert!(stdout.starts_with("id,cluster,log_likelihood,probability\n"), "{stdout}");
    let mut per_id: BTreeMap<String, f64> = BTreeMap::new();
    for l in stdout.lines().skip(1) {
        let f: Vec<&str> = l.split(',').collect();
        *per_id.entry(f[0].to_string()).or_default() += f[3].parse::<f64>().unwrap();
    }
    assert_eq!(per_id.len(), 24);
    assert!(per_id.values().all(|p| (p - 1.0).abs() < 1e-9), "{per_id:?}");
    let (code, _, stderr) = run(&["predict", d, inp, "--posterior"]);
    assert_eq!(code, Some(2));
    assert!(stderr.contains("--method promp"), "{stderr}");
}

// ---------------------------------------------------------------------------------------------
// Invariants on random tables.

use proptest::prelude::*;

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    /// On every observed combination: the rules answer exactly, all covering rules agree with
    /// the table's prediction, and no condition of any rule can be dropped without changing a
    /// covered prediction (minimality).
    #[test]
    fn rules_are_consistent_and_minimal(
        rows in proptest::collection::vec((0u8..3, 0u8..3, 0u8..4, 1usize..4, 1usize..8), 2..30),
        min_support in 1usize..4,
    ) {
        let s = Spec::new("m", "Reaching", &["a", "b", "c"]);
        let mut data = Vec::new();
        for (a, b, c, cluster, n) in rows {
            let name = |p: &'static str, v: u8| if v == 0 { None } else { Some((p, format!("V{v}"))) };
            let pairs: Vec<(&str, String)> = [name("a", a), name("b", b), name("c", c)].into_iter().flatten().collect();
            for _ in 0..n {
                let values = pairs.iter().map(|(k, v)| (k.to_string(), v.clone())).collect();
                data.push(Instance { id: format!("i{}", data.len()), values, cluster, outlier: false });
            }
        }
        let params = LearnParams { min_support, ..LearnParams::default() };
        let m = match gram::learn(&data, &s, &params) {
            Ok(m) => m,
            // An observable without any value in this draw.
            Err(e) => { prop_assert!(e.to_string().contains("no training instance has a value")); return Ok(()); }
        };
        prop_assert_eq!(m.table.iter().map(|r| r.support).sum::<usize>(), data.len());
        for row in &m.table {
            let ctx: BTreeMap<String, String> = row.values.iter().cloned().collect();
            let sel = m.select(&ctx).unwrap();
            prop_assert!(sel.exact);
            prop_assert_eq!(sel.cluster, Some(row.predicted));
            for r in m.rules.iter().filter(|r| r.covers(&ctx)) {
                prop_assert_eq!(r.cluster, row.predicted);
            }
        }
        for r in &m.rules {
            prop_assert!(r.support > 0 && r.confidence > 0.0 && r.confidence <= 1.0);
            for j in 0..r.conditions.len() {
                let mut general = r.clone();
                general.conditions.remove(j);
                let changes = m.table.iter().any(|row| {
                    let ctx: BTreeMap<String, String> = row.values.iter().cloned().collect();
                    general.covers(&ctx) && row.predicted != r.cluster
                });
                prop_assert!(changes, "condition {:?} of {:?} is not needed", r.conditions[j], r);
            }
        }
        let mut shuffled = data.clone();
        shuffled.reverse();
        prop_assert_eq!(gram::learn(&shuffled, &s, &params).unwrap(), m);
    }
}
