//! The GrAM rule learner on hand-built tables whose right rules are known (paper V, Table I).

use std::collections::BTreeMap;

use howmodels::gram::{self, Instance, LearnParams, Spec, UNKNOWN};

const OBJ: &str = "objectActedOn";
const HAND: &str = "bodyPartsUsed";

fn spec() -> Spec {
    Spec::new("reachTrajModel", "Reaching", &[OBJ, HAND])
}

/// `n` instances with the given values in `cluster`; a `None` value is absent.
fn push(out: &mut Vec<Instance>, obj: Option<&str>, hand: Option<&str>, cluster: usize, n: usize) {
    for _ in 0..n {
        let mut values = BTreeMap::new();
        if let Some(o) = obj {
            values.insert(OBJ.to_string(), o.to_string());
        }
        if let Some(h) = hand {
            values.insert(HAND.to_string(), h.to_string());
        }
        out.push(Instance { id: format!("r{}", out.len()), values, cluster, outlier: false });
    }
}

/// Table I of the paper, with 3 to 6 instances per combination.
fn table_i() -> Vec<Instance> {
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
        push(&mut out, Some(obj), Some("LeftHand"), *left, 3 + k % 4);
        push(&mut out, Some(obj), Some("RightHand"), *right, 3 + (k + 2) % 4);
    }
    out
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
    let silver_left = 3 + 4 % 4;
    let silver_right = 3 + 6 % 4;
    let (c, share) = if silver_left >= silver_right { (2, silver_left) } else { (5, silver_right) };
    assert_eq!(s.cluster, Some(c));
    assert!((s.confidence - share as f64 / (silver_left + silver_right) as f64).abs() < 1e-12);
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
    assert!(matches!(e, howmodels::Error::Param { .. }));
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
    assert!(matches!(e, howmodels::Error::Model(_)) && e.to_string().contains("at least two"), "{e}");
    let mut data = Vec::new();
    push(&mut data, Some("Cup"), None, 1, 3);
    push(&mut data, Some("Plate"), None, 2, 3);
    let e = gram::learn(&data, &spec(), &LearnParams::default()).unwrap_err();
    assert!(e.to_string().contains("bodyPartsUsed"), "{e}");
    let bad = LearnParams { confidence_factor: 0.9, ..LearnParams::default() };
    assert!(matches!(gram::learn(&table_i(), &spec(), &bad), Err(howmodels::Error::Param { .. })));
    let dup = Spec::new("m", "Reaching", &[OBJ, OBJ]);
    assert!(matches!(gram::learn(&table_i(), &dup, &LearnParams::default()), Err(howmodels::Error::Param { .. })));
}

#[test]
fn json_round_trip() {
    let m = gram::learn(&table_i(), &spec(), &LearnParams::default()).unwrap();
    let back = gram::ActionModel::from_json(&m.to_json(), "m.json").unwrap();
    assert_eq!(back, m);
    let e = gram::ActionModel::from_json("{\"version\": 1}", "m.json").unwrap_err();
    assert!(e.to_string().starts_with("m.json:"), "{e}");
}
