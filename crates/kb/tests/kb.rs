//! The knowledge base without Prolog: names, triples, segments, the paper's listing, learning,
//! staleness, files, SPARQL, concurrency.

use std::collections::BTreeMap;
use std::sync::Arc;

use howmodels_core::Segment;
use howmodels_kb::actions::segment_iri;
use howmodels_kb::names::{resolve_iri, resolve_name, resolve_object, resolve_subject, short};
use howmodels_kb::vocab::{actionmodel, howmodels as hm, instance, knowrob, owl, rdf};
use howmodels_kb::{Arg, Kb, Short, Status};
use oxigraph::model::graph::CanonicalizationAlgorithm;
use oxigraph::model::{Graph, NamedNode, Term, Triple};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

#[path = "../../../tests/common/mod.rs"]
mod common;

/// The knowledge base's default graph with its blank nodes canonically relabelled: two stores
/// hold the same triples (up to blank node names) exactly when these are equal.
fn canonical(kb: &Kb) -> Graph {
    let mut g = Graph::new();
    for t in kb.triples(None, None, None).unwrap() {
        g.insert(&t);
    }
    g.canonicalize(CanonicalizationAlgorithm::Unstable);
    g
}

/// Three clearly distinct reaching families: forward (Cup, LeftHand), upward (DinnerPlate,
/// RightHand), sideways (Napkin, LeftHand).
fn family(f: usize, i: usize, rng: &mut ChaCha8Rng) -> Segment {
    let n = 40;
    let scale = 0.8 + 0.4 * rng.random::<f64>();
    let pi = std::f64::consts::PI;
    let points = (0..n)
        .map(|k| {
            let t = k as f64 / (n - 1) as f64;
            let s = (pi * t).sin();
            let p = match f {
                0 => [t, 0.4 * s, 0.0],
                1 => [0.1 * t, -0.4 * s, t],
                _ => [-0.4 * s, t, 0.1 * t],
            };
            [
                scale * p[0] + 0.005 * rng.random::<f64>(),
                scale * p[1] + 0.005 * rng.random::<f64>(),
                scale * p[2] + 0.005 * rng.random::<f64>(),
            ]
        })
        .collect();
    let mut seg = Segment::new(format!("{}", 100 * f + i), points);
    seg.action = "Reaching".into();
    let (o, h) = [("Cup", "LeftHand"), ("DinnerPlate", "RightHand"), ("Napkin", "LeftHand")][f];
    seg.observables.insert("objectActedOn".into(), o.into());
    seg.observables.insert("bodyPartsUsed".into(), h.into());
    seg
}

fn dataset(per: usize) -> Vec<Segment> {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    (0..3).flat_map(|f| (0..per).map(|i| (f, i)).collect::<Vec<_>>()).map(|(f, i)| family(f, i, &mut rng)).collect()
}

fn a(s: &str) -> Arg {
    Arg::Atom(s.into())
}

fn triple(s: Arg, p: Arg, o: Arg) -> Triple {
    Triple::new(resolve_subject(&s).unwrap(), resolve_iri(&p).unwrap(), resolve_object(&o).unwrap())
}

fn paper_listing(kb: &Kb) {
    let lines = [
        (a("reachTrajModel"), a("type"), a("ActionModel")),
        (a("reachTrajModel"), a("forAction"), a("reachTraj")),
        (a("reachTraj"), a("type"), a("Restriction")),
        (a("reachTraj"), a("onProperty"), a("type")),
        (a("reachTraj"), a("hasValue"), a("Reaching")),
        (a("reachTrajModel"), a("observable"), a("objectActedOn")),
        (a("reachTrajModel"), a("observable"), a("bodyPartsUsed")),
        (a("reachTrajModel"), a("predictable"), a("trajectory-Mean")),
    ];
    for (s, p, o) in lines {
        kb.assert_triple(&triple(s, p, o)).unwrap();
    }
}

fn model() -> NamedNode {
    NamedNode::new(format!("{}reachTrajModel", instance::NS)).unwrap()
}

#[test]
fn names_resolve_by_table_prefix_iri_and_instance_namespace() {
    assert_eq!(resolve_name("type").unwrap().to_string(), rdf::TYPE.to_string());
    assert_eq!(resolve_name("ActionModel").unwrap().to_string(), actionmodel::ACTION_MODEL.to_string());
    assert_eq!(resolve_name("Reaching").unwrap().to_string(), knowrob::REACHING.to_string());
    assert_eq!(resolve_name("knowrob:Mug").unwrap().to_string(), format!("<{}Mug>", knowrob::NS));
    assert_eq!(resolve_name("trajectory-Mean").unwrap().to_string(), hm::TRAJECTORY_MEAN.to_string());
    assert_eq!(resolve_name("reachTraj").unwrap().to_string(), format!("<{}reachTraj>", instance::NS));
    assert_eq!(resolve_name("http://ex.org/a#b").unwrap().to_string(), "<http://ex.org/a#b>");
    assert_eq!(resolve_name("Restriction").unwrap().to_string(), owl::RESTRICTION.to_string());
    // the inverse
    assert_eq!(short(rdf::TYPE.as_str()), Short::Name("type".into()));
    assert_eq!(short(&format!("{}reachTraj", instance::NS)), Short::Name("reachTraj".into()));
    assert_eq!(short(&format!("{}Mug", knowrob::NS)), Short::Prefixed("knowrob", "Mug".into()));
    assert_eq!(short("http://ex.org/x y"), Short::Iri("http://ex.org/x y".into()));
}

#[test]
fn names_cannot_inject() {
    for bad in [
        "a b",
        "x>y",
        "http://ex.org/a> <http://x> <http://y",
        "http://ex.org/a b",
        "foo:bar",
        "knowrob:a}b",
        "inst:",
        "",
        "x\"y",
        "_:a b",
    ] {
        assert!(resolve_name(bad).is_err(), "{bad:?} was accepted");
    }
    assert!(resolve_subject(&Arg::Prefixed("nope".into(), "x".into())).is_err());
    assert!(resolve_subject(&Arg::Str("lit".into())).is_err());
    // A literal with Turtle / SPARQL syntax in it is just text, and survives a save / load.
    let kb = Kb::memory().unwrap();
    let evil = "\" . <http://x> <http://y> <http://z> . } ; DROP ALL ; #";
    kb.assert_triple(&triple(a("x"), a("label"), Arg::Str(evil.into()))).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("evil.ttl");
    assert_eq!(kb.save(&f).unwrap(), 1);
    let kb2 = Kb::memory().unwrap();
    assert_eq!(kb2.load(&f).unwrap(), 1);
    let got = kb2.triples(None, None, None).unwrap();
    assert_eq!(got.len(), 1);
    assert_eq!(got[0].object, Term::from(oxigraph::model::Literal::new_simple_literal(evil)));
}

#[test]
fn segments_become_knowrob_individuals() {
    let kb = Kb::memory().unwrap();
    let mut segs = dataset(2);
    segs[0].source =
        Some(howmodels_core::SegmentSource { episode: "0-3".into(), hand: "lefthand".into(), start: 10, end: 50 });
    assert_eq!(kb.assert_segments(&segs).unwrap(), 6);
    let me = segment_iri(&segs[0]);
    assert_eq!(me.as_str(), format!("{}Reaching_0", instance::NS));
    let s = me.clone().into();
    let types = kb.objects(&s, rdf::TYPE).unwrap();
    assert_eq!(types, vec![Term::from(knowrob::REACHING.into_owned())]);
    let objs = kb.objects(&s, knowrob::OBJECT_ACTED_ON).unwrap();
    assert_eq!(objs.len(), 1);
    assert_eq!(kb.value_of(&objs[0]).unwrap(), "Cup");
    assert_eq!(kb.objects(&s, knowrob::START_TIME).unwrap().len(), 1);
    let back = kb.segment_of(&s, None).unwrap().unwrap();
    assert_eq!(back.points, segs[0].points, "the trajectory literal round-trips exactly");
}

#[test]
fn paper_listing_learns_and_answers() {
    let kb = Kb::memory().unwrap();
    let segs = dataset(12);
    kb.assert_segments(&segs).unwrap();
    paper_listing(&kb);
    let m = model();
    let st = kb.status(&m).unwrap();
    let Status::Learned { instances, clusters, rules } = st else { panic!("status {st:?}") };
    assert_eq!(instances, 36);
    assert!(clusters >= 3, "{clusters} clusters");
    assert!(rules >= 3);
    // Each family's context selects the cluster that its trajectories classify into.
    for (f, (o, h)) in
        [("Cup", "LeftHand"), ("DinnerPlate", "RightHand"), ("Napkin", "LeftHand")].into_iter().enumerate()
    {
        let ctx = BTreeMap::from([
            ("objectActedOn".to_string(), o.to_string()),
            ("bodyPartsUsed".to_string(), h.to_string()),
        ]);
        let sel = kb.select(&m, &ctx).unwrap();
        let (c, class) = kb.classify(&m, &segs[12 * f + 3]).unwrap();
        assert_eq!(sel.cluster, c, "family {f}");
        assert_eq!(sel.class, class);
        assert!(!sel.trajectory.is_empty());
        let pred = kb.predict_context(&m, &segs[12 * f + 3]).unwrap();
        assert!(pred["objectActedOn"][o] > 0.5, "{pred:?}");
    }
    // The learned classes are ordinary triples.
    let cluster_classes = kb.objects(&m.clone().into(), hm::HAS_CLUSTER).unwrap();
    assert_eq!(cluster_classes.len(), clusters);
    let rows = kb
        .sparql_select(&format!(
            "SELECT ?c WHERE {{ ?c <http://www.w3.org/2000/01/rdf-schema#subClassOf> {} }}",
            hm::TRAJECTORY_CLUSTER
        ))
        .unwrap();
    assert_eq!(rows.rows.len(), clusters);
}

#[test]
fn relearning_replaces_and_new_data_makes_stale() {
    let kb = Kb::memory().unwrap();
    let segs = dataset(10);
    kb.assert_segments(&segs).unwrap();
    paper_listing(&kb);
    let m = model();
    let n1 = kb.len().unwrap();
    kb.learn(&m).unwrap();
    assert_eq!(kb.len().unwrap(), n1, "relearning the same data leaves the same number of triples");
    let mut rng = ChaCha8Rng::seed_from_u64(99);
    let mut extra = family(0, 50, &mut rng);
    extra.id = "extra".into();
    kb.assert_segments(&[extra]).unwrap();
    assert_eq!(kb.status(&m).unwrap(), Status::Stale);
    kb.rules(&m).unwrap();
    assert!(matches!(kb.status(&m).unwrap(), Status::Learned { instances: 31, .. }));
}

#[test]
fn incomplete_and_failed_models_say_why() {
    let kb = Kb::memory().unwrap();
    kb.assert_triple(&triple(a("m"), a("type"), a("ActionModel"))).unwrap();
    let Status::Incomplete(missing) = kb.status(&NamedNode::new(format!("{}m", instance::NS)).unwrap()).unwrap() else {
        panic!()
    };
    assert!(missing.iter().any(|m| m == "forAction"), "{missing:?}");
    // Complete spec but no data: the assert succeeds, the status says why.
    paper_listing(&kb);
    let Status::Failed(msg) = kb.status(&model()).unwrap() else { panic!() };
    assert!(msg.contains("no training instances"), "{msg}");
    assert!(kb.select(&model(), &BTreeMap::new()).is_err());
    // Data arrives: stale, and the next query learns.
    kb.assert_segments(&dataset(10)).unwrap();
    assert_eq!(kb.status(&model()).unwrap(), Status::Stale);
    let ctx = BTreeMap::from([("objectActedOn".to_string(), "Cup".to_string())]);
    assert!(kb.select(&model(), &ctx).is_ok());
    assert!(matches!(kb.status(&model()).unwrap(), Status::Learned { instances: 30, .. }));
}

#[test]
fn files_round_trip_in_every_format() {
    let kb = Kb::memory().unwrap();
    kb.assert_segments(&dataset(10)).unwrap();
    paper_listing(&kb);
    let n = kb.len().unwrap();
    let want = canonical(&kb);
    assert!(want.iter().any(|t| t.subject.is_blank_node()), "the learned OWL has blank nodes");
    let dir = tempfile::tempdir().unwrap();
    for ext in ["ttl", "nt", "rdf"] {
        let f = dir.path().join(format!("kb.{ext}"));
        assert_eq!(kb.save(&f).unwrap(), n);
        let kb2 = Kb::memory().unwrap();
        kb2.load(&f).unwrap();
        // The same triples, literals and blank-node structure included, not just as many.
        let got = canonical(&kb2);
        if got != want {
            let missing: Vec<String> =
                want.iter().filter(|t| !got.contains(*t)).take(5).map(|t| t.to_string()).collect();
            let extra: Vec<String> = got.iter().filter(|t| !want.contains(*t)).take(5).map(|t| t.to_string()).collect();
            panic!("{ext}: the reloaded graph differs; missing {missing:?}, extra {extra:?}");
        }
        // The reloaded KB answers from the stored JSON without relearning.
        assert!(matches!(kb2.status(&model()).unwrap(), Status::Learned { .. }), "{ext}");
    }
    assert!(kb.save(&dir.path().join("kb.doc")).is_err());
}

#[test]
fn rdfxml_with_entities_as_swi_writes_it() {
    let doc = r#"<?xml version='1.0' encoding='UTF-8'?>
<!DOCTYPE rdf:RDF [
    <!ENTITY knowrob 'http://ias.cs.tum.edu/kb/knowrob.owl#'>
    <!ENTITY rdf 'http://www.w3.org/1999/02/22-rdf-syntax-ns#'>
]>
<rdf:RDF xmlns:knowrob="&knowrob;" xmlns:rdf="&rdf;">
<knowrob:Cup rdf:about="&knowrob;cup_3"/>
</rdf:RDF>
"#;
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("swi.rdf");
    std::fs::write(&f, doc).unwrap();
    let kb = Kb::memory().unwrap();
    assert_eq!(kb.load(&f).unwrap(), 1);
    let t = &kb.triples(None, None, None).unwrap()[0];
    assert_eq!(t.subject.to_string(), format!("<{}cup_3>", knowrob::NS));
}

/// Every format but RDF/XML is streamed from the file: a byte-order mark is skipped, and a
/// file whose triple 3,001 is bad leaves the store as it was, naming the file and the line.
#[test]
fn a_streamed_file_skips_a_byte_order_mark_and_loads_all_or_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let line = |k: usize| format!("<http://example.org/s{k}> <http://example.org/p> \"{k}\" .\n");
    let good = dir.path().join("good.nt");
    std::fs::write(&good, format!("\u{feff}{}", (0..3000).map(line).collect::<String>())).unwrap();
    let bad = dir.path().join("bad.ttl");
    std::fs::write(&bad, format!("{}<http://example.org/x> .\n", (0..3000).map(line).collect::<String>())).unwrap();
    let kb = Kb::memory().unwrap();
    assert_eq!(kb.load(&good).unwrap(), 3000);
    let e = kb.load(&bad).unwrap_err().to_string();
    assert!(e.contains("bad.ttl") && e.contains("line 3001"), "{e}");
    assert_eq!(kb.triples(None, None, None).unwrap().len(), 3000);
}

#[test]
fn the_project_tbox_and_knowrob_load() {
    let kb = Kb::memory().unwrap();
    let root = common::repo_root();
    assert!(kb.load(&root.join("owl/howmodels.owl")).unwrap() > 20);
    if let Some(ko) = common::knowrob() {
        assert!(kb.load(&ko).unwrap() > 1000);
    }
}

#[test]
fn persistence_needs_the_feature() {
    let dir = tempfile::tempdir().unwrap();
    let opened = Kb::open(dir.path());
    assert_eq!(opened.is_ok(), howmodels_kb::PERSISTENT);
    match opened {
        Ok(kb) => {
            kb.assert_triple(&triple(a("x"), a("type"), a("Cup"))).unwrap();
            kb.assert_segments(&dataset(10)).unwrap();
            paper_listing(&kb);
            let n = kb.len().unwrap();
            drop(kb);
            let again = Kb::open(dir.path()).unwrap();
            assert_eq!(again.len().unwrap(), n, "every triple survives a reopen");
            // The learned model answers from what the store kept, without relearning.
            assert!(matches!(again.status(&model()).unwrap(), Status::Learned { instances: 30, .. }));
            let ctx = BTreeMap::from([("objectActedOn".to_string(), "Cup".to_string())]);
            assert!(again.select(&model(), &ctx).is_ok());
        }
        Err(e) => assert!(e.to_string().contains("rocksdb"), "{e}"),
    }
}

#[test]
fn threads_assert_and_query_while_a_model_learns() {
    let kb = Arc::new(Kb::memory().unwrap());
    kb.assert_segments(&dataset(10)).unwrap();
    let learner = {
        let kb = kb.clone();
        std::thread::spawn(move || paper_listing(&kb))
    };
    let writers: Vec<_> = (0..4)
        .map(|w| {
            let kb = kb.clone();
            std::thread::spawn(move || {
                for i in 0..50 {
                    kb.assert_triple(&triple(a(&format!("cup_{w}_{i}")), a("type"), a("Cup"))).unwrap();
                    assert!(!kb.triples(None, Some(&rdf::TYPE.into_owned()), None).unwrap().is_empty());
                }
            })
        })
        .collect();
    learner.join().unwrap();
    for w in writers {
        w.join().unwrap();
    }
    assert!(
        kb.subjects(rdf::TYPE, &NamedNode::new(format!("{}Cup", knowrob::NS)).unwrap().into()).unwrap().len() >= 200
    );
    assert!(matches!(kb.status(&model()).unwrap(), Status::Learned { .. }));
}

#[test]
fn relearning_is_one_transaction_and_a_failure_keeps_the_old_state() {
    let kb = Kb::memory().unwrap();
    kb.assert_segments(&dataset(10)).unwrap();
    paper_listing(&kb);
    let m = model();
    let classes = |kb: &Kb| {
        let mut v: Vec<String> =
            kb.objects(&m.clone().into(), hm::HAS_CLUSTER).unwrap().iter().map(|t| t.to_string()).collect();
        v.sort();
        v
    };
    let before = classes(&kb);
    assert!(before.len() >= 3);
    let n_before = kb.len().unwrap();
    // A failing relearn (no resampling, and one segment of another length) leaves everything.
    let mut cfg = kb.config();
    cfg.preprocess.resample = None;
    kb.set_config(cfg).unwrap();
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    let mut odd = family(1, 77, &mut rng);
    odd.points.truncate(30);
    odd.id = "odd".into();
    kb.assert_segments(&[odd]).unwrap();
    let n_with_odd = kb.len().unwrap();
    assert!(kb.learn(&m).is_err());
    assert!(matches!(kb.status(&m).unwrap(), Status::Failed(_)));
    assert_eq!(classes(&kb), before, "the old cluster classes are still there");
    assert_eq!(kb.len().unwrap(), n_with_odd);
    // A relearn into one cluster replaces every old learned triple.
    let mut cfg = kb.config();
    cfg.preprocess.resample = Some(100);
    cfg.cluster = cfg.cluster.to_builder().relative_floor(10.0).build().unwrap(); // every cohesion is below: the root is a leaf
    kb.set_config(cfg).unwrap();
    kb.learn(&m).unwrap();
    let after = classes(&kb);
    assert_eq!(after.len(), 1);
    for old in before.iter().filter(|c| !after.contains(c)) {
        let iri = NamedNode::new(old.trim_matches(|c| c == '<' || c == '>')).unwrap();
        assert!(kb.triples(Some(&iri.into()), None, None).unwrap().is_empty(), "{old} left behind");
    }
    assert!(kb.len().unwrap() < n_before + 40);
}

#[test]
fn training_sets_include_subclasses_by_class_or_restriction() {
    let kb = Kb::memory().unwrap();
    let mut segs = dataset(4);
    for s in segs.iter_mut().step_by(2) {
        s.action = "ReachingLeft".into();
    }
    kb.assert_segments(&segs).unwrap();
    kb.assert_triple(&triple(a("knowrob:ReachingLeft"), a("subClassOf"), a("Reaching"))).unwrap();
    // A class as forAction.
    for (s, p, o) in [
        (a("byClass"), a("type"), a("ActionModel")),
        (a("byClass"), a("forAction"), a("Reaching")),
        (a("byClass"), a("observable"), a("objectActedOn")),
        (a("byClass"), a("predictable"), a("trajectory")),
    ] {
        kb.assert_triple(&triple(s, p, o)).unwrap();
    }
    let by_class = NamedNode::new(format!("{}byClass", instance::NS)).unwrap();
    let Ok(Ok(ms)) = kb.model_spec(&by_class) else { panic!("spec") };
    assert_eq!(ms.training, howmodels_kb::TrainingSet::Class(knowrob::REACHING.into_owned()));
    assert_eq!(kb.training_individuals(&ms).unwrap().len(), 12);
    assert!(matches!(kb.status(&by_class).unwrap(), Status::Learned { instances: 12, .. }));
    // The paper's restriction.
    paper_listing(&kb);
    let Ok(Ok(ms)) = kb.model_spec(&model()) else { panic!("spec") };
    assert_eq!(ms.spec.action, "Reaching");
    assert_eq!(ms.spec.observables, vec!["bodyPartsUsed".to_string(), "objectActedOn".to_string()]);
    assert_eq!(kb.training_individuals(&ms).unwrap().len(), 12);
    // A restriction on another property: only the individuals with that value.
    for (s, p, o) in [
        (a("cupModel"), a("type"), a("ActionModel")),
        (a("cupModel"), a("forAction"), a("cupReaches")),
        (a("cupReaches"), a("type"), a("Restriction")),
        (a("cupReaches"), a("onProperty"), a("segmentId")),
        (a("cupReaches"), a("hasValue"), Arg::Str("0".into())),
        (a("cupModel"), a("observable"), a("bodyPartsUsed")),
        (a("cupModel"), a("predictable"), a("trajectory-Mean")),
    ] {
        kb.assert_triple(&triple(s, p, o)).unwrap();
    }
    let cup = NamedNode::new(format!("{}cupModel", instance::NS)).unwrap();
    let Ok(Ok(ms)) = kb.model_spec(&cup) else { panic!("spec") };
    assert_eq!(kb.training_individuals(&ms).unwrap().len(), 1);
}

// ---- Kb::sparql_update on the embedded store: SPARQL 1.1 Update in one transaction, and the
// model trigger seeing what it changed (prolog/tests/test_sparql_update.pl runs the same on
// every backend).

/// The paper's listing as one SPARQL Update.
const SPEC: &str = "INSERT DATA {
    inst:reachTrajModel a am:ActionModel ; am:forAction inst:reachTraj ;
        am:observable knowrob:objectActedOn, knowrob:bodyPartsUsed ; am:predictable hm:trajectory-Mean .
    inst:reachTraj a owl:Restriction ; owl:onProperty rdf:type ; owl:hasValue knowrob:Reaching }";

#[test]
fn an_update_that_completes_a_spec_learns_the_model() {
    let kb = Kb::memory().unwrap();
    kb.assert_segments(&dataset(4)).unwrap();
    kb.sparql_update(SPEC).unwrap();
    // learned by the update: the registry has it, the store has its OWL, no query relearned
    let generation = kb.generation();
    assert!(matches!(kb.status(&model()).unwrap(), Status::Learned { instances: 12, .. }));
    assert_eq!(kb.generation(), generation, "status/1 wrote nothing: the update had learned");
    let rows = kb.sparql_select("ASK { ?c rdfs:subClassOf hm:TrajectoryCluster }").unwrap();
    assert_eq!(rows.rows[0][0].as_ref().unwrap().to_string(), "\"true\"^^<http://www.w3.org/2001/XMLSchema#boolean>");
}

#[test]
fn an_update_of_training_data_only_makes_the_model_stale() {
    let kb = Kb::memory().unwrap();
    let segs = dataset(4);
    kb.assert_segments(&segs[..10]).unwrap();
    kb.sparql_update(SPEC).unwrap();
    assert!(matches!(kb.status(&model()).unwrap(), Status::Learned { instances: 10, .. }));
    // two more individuals, written by an update
    let more = Kb::memory().unwrap();
    more.assert_segments(&segs[10..]).unwrap();
    let data: String = more.triples(None, None, None).unwrap().iter().map(|t| format!("{t} .\n")).collect();
    kb.sparql_update(&format!("INSERT DATA {{ {data} }}")).unwrap();
    assert_eq!(kb.status(&model()).unwrap(), Status::Stale);
    kb.ensure_learned(&model()).unwrap();
    assert!(matches!(kb.status(&model()).unwrap(), Status::Learned { instances: 12, .. }));
}

#[test]
fn an_update_on_a_store_without_models_leaves_the_trigger_idle_and_load_is_refused() {
    let kb = Kb::memory().unwrap();
    kb.sparql_update("INSERT DATA { inst:a a knowrob:Cup }").unwrap();
    assert_eq!(kb.len().unwrap(), 1);
    match kb.sparql_update("LOAD <http://example.org/x.ttl>") {
        Err(howmodels_kb::Error::Unsupported { message }) => assert!(message.contains("kb_load"), "{message}"),
        other => panic!("{other:?}"),
    }
    // a failed update of several operations changes nothing (one transaction)
    let e =
        kb.sparql_update("INSERT DATA { inst:b a knowrob:Cup } ; CREATE GRAPH <http://x> ; CREATE GRAPH <http://x>");
    assert!(e.is_err());
    assert_eq!(kb.len().unwrap(), 1);
}

/// The primitives of a learned model are `hm:movementPrimitive` literals on its cluster classes,
/// not a second copy in the stored JSON; a saved knowledge base loaded again reads them back
/// exactly; a store without them (learned before they were written) still answers, and
/// `select_path` says what is missing; a literal that does not read back names its class.
#[test]
fn primitives_are_the_cluster_classes_literals_read_back_and_optional() {
    use howmodels_core::gram::PathRequest;
    let kb = Kb::memory().unwrap();
    kb.assert_segments(&dataset(10)).unwrap();
    paper_listing(&kb);
    let lm = kb.ensure_learned(&model()).unwrap();
    assert_eq!(lm.clusters.promps.len(), lm.clusters.n_clusters);
    let mp = NamedNode::from(hm::MOVEMENT_PRIMITIVE);
    for k in 1..=lm.clusters.n_clusters {
        let class = howmodels_kb::owl::cluster_class(&model(), k);
        let lits = kb.objects(&class.clone().into(), hm::MOVEMENT_PRIMITIVE).unwrap();
        let [Term::Literal(l)] = lits.as_slice() else { panic!("{class}: {lits:?}") };
        assert_eq!(l.datatype(), hm::PROMP);
        assert_eq!(l.value(), lm.clusters.promp(k).unwrap().to_literal(), "{class}");
    }
    let json = kb.objects(&model().into(), hm::CLUSTER_MODEL_JSON).unwrap();
    let [Term::Literal(json)] = json.as_slice() else { panic!("{json:?}") };
    let stored = howmodels_io::model::cluster_model_from_json(json.value(), "stored").unwrap();
    assert!(stored.promps.is_empty(), "the stored JSON keeps the tree only");

    // saved and loaded again: the same primitives, read from the store without relearning
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("kb.ttl");
    kb.save(&f).unwrap();
    let kb2 = Kb::memory().unwrap();
    kb2.load(&f).unwrap();
    assert!(matches!(kb2.status(&model()).unwrap(), Status::Learned { .. }));
    assert_eq!(kb2.ensure_learned(&model()).unwrap().clusters.promps, lm.clusters.promps);
    let ctx: BTreeMap<String, String> =
        [("objectActedOn", "Cup"), ("bodyPartsUsed", "LeftHand")].map(|(o, v)| (o.to_string(), v.to_string())).into();
    let req = PathRequest::to([0.5, 0.2, 0.1]).from([0.0, -0.1, 0.0]);
    let (c1, p1) = kb.select_path(&model(), &ctx, &req).unwrap();
    let (c2, p2) = kb2.select_path(&model(), &ctx, &req).unwrap();
    assert_eq!((c1, p1), (c2, p2));

    // an older store: no literals; the model answers, select_path says why it cannot
    let all = kb2.triples(None, None, None).unwrap();
    let older: Vec<Triple> = all.iter().filter(|t| t.predicate != mp).cloned().collect();
    assert!(older.len() < all.len());
    let kb3 = Kb::memory().unwrap();
    kb3.insert_all(&older).unwrap();
    assert!(matches!(kb3.status(&model()).unwrap(), Status::Learned { .. }));
    assert_eq!(kb3.select(&model(), &ctx).unwrap().cluster, kb.select(&model(), &ctx).unwrap().cluster);
    let e = kb3.select_path(&model(), &ctx, &req).unwrap_err().to_string();
    assert!(e.contains("no movement primitives"), "{e}");

    // a literal that does not read back: an error naming the class
    let class1 = howmodels_kb::owl::cluster_class(&model(), 1);
    let mut broken = older.clone();
    broken.push(Triple::new(
        class1.clone(),
        mp.clone(),
        oxigraph::model::Literal::new_typed_literal("promp/1 basis=15", hm::PROMP),
    ));
    for k in 2..=lm.clusters.n_clusters {
        let class = howmodels_kb::owl::cluster_class(&model(), k);
        broken.push(Triple::new(class, mp.clone(), howmodels_kb::owl::promp_literal(lm.clusters.promp(k).unwrap())));
    }
    let kb4 = Kb::memory().unwrap();
    kb4.insert_all(&broken).unwrap();
    let e = kb4.select(&model(), &ctx).unwrap_err().to_string();
    assert!(e.contains(class1.as_str()) && e.contains("ProMP literal"), "{e}");
}
