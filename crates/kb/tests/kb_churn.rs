//! Compaction of the in-memory store (see `crates/kb/src/storage/embedded.rs`): oxigraph 0.5's memory store
//! never frees a removed triple, so the knowledge base rebuilds it after enough removals. These
//! tests check that a rebuild changes nothing visible (content, named graphs, order, learned
//! models), that churn triggers it, and that concurrent writers and readers lose nothing and
//! never see a partial store.

use std::collections::BTreeMap;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Instant;

use howmodels_core::Segment;
use howmodels_kb::names::{resolve_iri, resolve_object, resolve_subject};
use howmodels_kb::vocab::instance;
use howmodels_kb::{Arg, Kb, Status, COMPACT_FLOOR};
use oxigraph::model::{Literal, NamedNode, Triple};

fn a(s: &str) -> Arg {
    Arg::Atom(s.into())
}

fn triple(s: &str, p: &str, o: &str) -> Triple {
    Triple::new(resolve_subject(&a(s)).unwrap(), resolve_iri(&a(p)).unwrap(), resolve_object(&a(o)).unwrap())
}

fn label(s: &str, v: u64) -> Triple {
    Triple::new(resolve_subject(&a(s)).unwrap(), resolve_iri(&a("label")).unwrap(), Literal::from(v as i64))
}

/// Two well separated families of straight reaches, Cup and DinnerPlate (deterministic).
fn segments() -> Vec<Segment> {
    (0..12)
        .map(|i| {
            let f = i % 2;
            let d = 0.01 * (i as f64);
            let pts = (0..30)
                .map(|k| {
                    let t = k as f64 / 29.0;
                    if f == 0 {
                        [t, 0.3 * (3.0 * t).sin() + d, 0.0]
                    } else {
                        [0.0, t + d, 0.5 * t]
                    }
                })
                .collect();
            let mut s = Segment::new(format!("{i}"), pts);
            s.action = "Reaching".into();
            s.observables.insert("objectActedOn".into(), if f == 0 { "Cup" } else { "DinnerPlate" }.into());
            s
        })
        .collect()
}

fn listing(kb: &Kb) {
    for (s, p, o) in [
        ("reachTrajModel", "type", "ActionModel"),
        ("reachTrajModel", "forAction", "reachTraj"),
        ("reachTraj", "type", "Restriction"),
        ("reachTraj", "onProperty", "type"),
        ("reachTraj", "hasValue", "Reaching"),
        ("reachTrajModel", "observable", "objectActedOn"),
        ("reachTrajModel", "predictable", "trajectory-Mean"),
    ] {
        kb.assert_triple(&triple(s, p, o)).unwrap();
    }
}

fn model() -> NamedNode {
    NamedNode::new(format!("{}reachTrajModel", instance::NS)).unwrap()
}

fn all_quads(kb: &Kb) -> Vec<Vec<Option<String>>> {
    kb.sparql_select("SELECT ?g ?s ?p ?o WHERE { GRAPH ?g { ?s ?p ?o } }")
        .unwrap()
        .rows
        .into_iter()
        .map(|r| r.into_iter().map(|t| t.map(|t| t.to_string())).collect())
        .collect()
}

#[test]
fn compaction_changes_nothing_visible() {
    let kb = Kb::memory().unwrap();
    kb.assert_segments(&segments()).unwrap();
    listing(&kb);
    let m = model();
    assert!(matches!(kb.status(&m).unwrap(), Status::Learned { .. }));
    for i in 0..500 {
        kb.assert_triple(&label("churned", i)).unwrap();
        if i % 3 != 0 {
            kb.retract_triple(&label("churned", i)).unwrap();
        }
    }
    kb.learn(&m).unwrap(); // replaces the learned graph: more garbage
    let before = kb.triples(None, None, None).unwrap();
    let graphs = all_quads(&kb);
    assert!(!graphs.is_empty(), "the learned graph");
    let ctx: BTreeMap<String, String> = [("objectActedOn".to_string(), "Cup".to_string())].into();
    let sel = kb.select(&m, &ctx).unwrap();
    let generation = kb.generation();
    let c = kb.compact().unwrap().expect("an in-memory store compacts");
    assert_eq!(c.quads, before.len() + graphs.len());
    assert!(c.removed >= 333, "{c:?}");
    assert_eq!(kb.triples(None, None, None).unwrap(), before, "same triples in the same order");
    assert_eq!(all_quads(&kb), graphs, "same named graphs");
    assert_eq!(kb.generation(), generation, "a compaction is no change");
    assert!(matches!(kb.status(&m).unwrap(), Status::Learned { .. }));
    assert_eq!(kb.select(&m, &ctx).unwrap(), sel);
    // and the store keeps working: assert, retract, relearn
    kb.assert_triple(&triple("after_compaction", "type", "Cup")).unwrap();
    assert!(kb.retract_triple(&label("churned", 3)).unwrap());
    assert!(!kb.retract_triple(&label("churned", 4)).unwrap());
    kb.learn(&m).unwrap();
    assert_eq!(kb.len().unwrap(), before.len());
}

#[test]
fn churn_compacts_by_itself() {
    let kb = Kb::memory().unwrap();
    kb.assert_triple(&triple("keep", "type", "Cup")).unwrap();
    let pairs = 3 * COMPACT_FLOOR + 10;
    for i in 0..pairs {
        let t = label("probe", i); // distinct triples: the worst case for the memory store
        assert!(kb.assert_triple(&t).unwrap());
        assert!(kb.retract_triple(&t).unwrap());
    }
    assert_eq!(kb.compactions(), 3, "one compaction per {COMPACT_FLOOR} removals on a small store");
    assert_eq!(kb.len().unwrap(), 1);
    assert!(!kb.triples(None, None, None).unwrap().is_empty());
}

fn learned_graph_size(kb: &Kb) -> String {
    let r = kb.sparql_select("SELECT (COUNT(*) AS ?n) WHERE { GRAPH ?g { ?s ?p ?o } }").unwrap();
    r.rows[0][0].as_ref().unwrap().to_string()
}

#[test]
fn writers_readers_and_learning_during_compactions() {
    let kb = Arc::new(Kb::memory().unwrap());
    kb.assert_segments(&segments()).unwrap();
    listing(&kb);
    let graph = learned_graph_size(&kb);
    let base: Vec<Triple> = (0..200).map(|i| triple(&format!("base_{i}"), "baseOf", "pool")).collect();
    kb.insert_all(&base).unwrap();
    let stop = Arc::new(AtomicBool::new(false));
    // Readers: the 200 base triples and the whole learned graph are always there, whatever is
    // being rebuilt or relearned.
    let readers: Vec<_> = (0..2)
        .map(|_| {
            let (kb, stop, graph) = (kb.clone(), stop.clone(), graph.clone());
            std::thread::spawn(move || {
                let pool = resolve_object(&a("pool")).unwrap();
                let mut reads = 0u64;
                while !stop.load(Ordering::SeqCst) {
                    assert_eq!(kb.triples(None, None, Some(&pool)).unwrap().len(), 200, "a reader saw a partial store");
                    assert_eq!(learned_graph_size(&kb), graph, "a reader saw a partial model");
                    reads += 1;
                }
                reads
            })
        })
        .collect();
    let learner = {
        let kb = kb.clone();
        std::thread::spawn(move || {
            for _ in 0..5 {
                kb.learn(&model()).unwrap(); // same training set: the same learned graph
            }
        })
    };
    let per = 6_000u64;
    let writers: Vec<_> = (0..4)
        .map(|w| {
            let kb = kb.clone();
            std::thread::spawn(move || {
                let s = format!("writer_{w}");
                for i in 0..per {
                    let t = label(&s, i);
                    assert!(kb.assert_triple(&t).unwrap());
                    if i % 5 != 0 {
                        assert!(kb.retract_triple(&t).unwrap());
                    }
                }
            })
        })
        .collect();
    for w in writers {
        w.join().unwrap();
    }
    learner.join().unwrap();
    stop.store(true, Ordering::SeqCst);
    for r in readers {
        assert!(r.join().unwrap() > 0);
    }
    assert!(kb.compactions() >= 1, "4 x 4800 removals: at least one compaction");
    let kept = per / 5;
    for w in 0..4 {
        let s = resolve_subject(&a(&format!("writer_{w}"))).unwrap();
        assert_eq!(kb.triples(Some(&s), None, None).unwrap().len() as u64, kept, "writer {w} lost a triple");
    }
    assert_eq!(learned_graph_size(&kb), graph);
    assert!(matches!(kb.status(&model()).unwrap(), Status::Learned { .. }));
}

#[cfg(feature = "rocksdb")]
#[test]
fn a_persistent_store_needs_no_compaction() {
    let dir = tempfile::tempdir().unwrap();
    let kb = Kb::open(dir.path()).unwrap();
    kb.assert_triple(&triple("x", "type", "Cup")).unwrap();
    assert_eq!(kb.compact().unwrap(), None);
}

fn rss_kb() -> u64 {
    let s = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    s.lines()
        .find(|l| l.starts_with("VmRSS:"))
        .and_then(|l| l.split_whitespace().nth(1))
        .and_then(|v| v.parse().ok())
        .unwrap_or(0)
}

/// Measurement, not a check: `cargo test --release --test kb_churn -- --ignored --nocapture
/// --exact compaction_cost`.
#[test]
#[ignore]
fn compaction_cost() {
    for n in [20_000u64, 200_000] {
        let kb = Kb::memory().unwrap();
        let ts: Vec<Triple> = (0..n).map(|i| label(&format!("s{}", i % 1000), i)).collect();
        kb.insert_all(&ts).unwrap();
        for t in &ts[..(n as usize / 2 - 1)] {
            kb.remove(t).unwrap(); // below the threshold (n / 2 live): no automatic compaction
        }
        let t0 = Instant::now();
        let c = kb.compact().unwrap().unwrap();
        println!(
            "compaction of {} live quads ({} removed): {:.1} ms",
            c.quads,
            c.removed,
            t0.elapsed().as_secs_f64() * 1e3
        );
    }
}

/// 200,000 assert/retract pairs of distinct triples (`distinct`) or of 50 triples: the
/// growth of the resident memory and the time.
fn churn_rss(raw: bool, distinct: bool) {
    let t = |i: u64| label("probe", if distinct { i } else { i % 50 });
    let kb = Kb::memory().unwrap();
    let store = oxigraph::store::Store::new().unwrap();
    let r0 = rss_kb();
    let t0 = Instant::now();
    for i in 0..200_000 {
        if raw {
            let q = t(i);
            let q = q.as_ref().in_graph(oxigraph::model::GraphNameRef::DefaultGraph);
            store.insert(q).unwrap();
            store.remove(q).unwrap();
        } else {
            kb.assert_triple(&t(i)).unwrap();
            kb.retract_triple(&t(i)).unwrap();
        }
    }
    println!(
        "200k pairs of {} on {}: +{} KB resident in {:.2} s ({} compactions)",
        if distinct { "distinct triples" } else { "50 triples" },
        if raw { "a plain oxigraph memory store" } else { "the knowledge base" },
        rss_kb() as i64 - r0 as i64,
        t0.elapsed().as_secs_f64(),
        kb.compactions()
    );
}

/// Measurements, one process each (malloc reuses what an earlier one freed):
/// `cargo test --release --test kb_churn churn_rss_ -- --ignored --nocapture --exact <name>`.
#[test]
#[ignore]
fn churn_rss_raw_distinct() {
    churn_rss(true, true)
}

#[test]
#[ignore]
fn churn_rss_raw_same() {
    churn_rss(true, false)
}

#[test]
#[ignore]
fn churn_rss_kb_distinct() {
    churn_rss(false, true)
}

#[test]
#[ignore]
fn churn_rss_kb_same() {
    churn_rss(false, false)
}

/// A SPARQL Update's removals are counted too (estimated before it runs): a `DELETE WHERE` of
/// more than the floor's worth of triples compacts the store, and `CLEAR` does as well.
#[test]
fn removals_by_sparql_update_are_counted() {
    let kb = Kb::memory().unwrap();
    let n = 2 * COMPACT_FLOOR;
    let ts: Vec<Triple> = (0..n).map(|i| label(&format!("u{i}"), i)).collect();
    kb.insert_all(&ts).unwrap();
    assert_eq!(kb.compactions(), 0);
    kb.sparql_update("DELETE WHERE { ?s rdfs:label ?o }").unwrap();
    assert_eq!(kb.len().unwrap(), 0);
    assert_eq!(kb.compactions(), 1, "the DELETE WHERE removed {n} triples");
    kb.insert_all(&ts).unwrap();
    kb.sparql_update("CLEAR DEFAULT").unwrap();
    assert_eq!(kb.len().unwrap(), 0);
    assert_eq!(kb.compactions(), 2, "CLEAR removed {n} triples");
    // DELETE DATA counts what was there, not what it names
    kb.insert_all(&ts[..10]).unwrap();
    let data: String = ts[..10].iter().map(|t| format!("{t} .\n")).collect();
    kb.sparql_update(&format!("DELETE DATA {{ {data} }}")).unwrap();
    assert_eq!(kb.len().unwrap(), 0);
}
