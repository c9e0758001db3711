//! Both KnowRob namespaces: the paper's listing learns the same model from simulated episodes
//! whose actions are written under the paper's namespace, under knowrob.org's, or a mix, with
//! the listing's short names resolved in either (same partition, same rules, the same OWL up to
//! the IRIs), and AM-EvA `Prediction` individuals answered and kept right over a relearn.

use std::collections::{BTreeMap, BTreeSet};

use howmodels_core::Segment;
use howmodels_kb::names::Names;
use howmodels_kb::vocab::{self, actionmodel as am, howmodels as hm, instance, knowrob, knowrob_org, rdf};
use howmodels_kb::OptValue;
use howmodels_kb::{Arg, Kb};
use howmodels_synth::SynthParams;
use oxigraph::model::{NamedNode, NamedNodeRef, NamedOrBlankNode, Term, Triple};

/// The simulator's Reaching (and other) segments of a small data set, read back from its TUM
/// layout files as the loader reads any recording.
fn episodes() -> Vec<Segment> {
    let dir = tempfile::tempdir().unwrap();
    let p = SynthParams { episodes: 6, subjects: 2, seed: 3, ..SynthParams::default() };
    howmodels_synth::write_dataset(dir.path(), &p).unwrap();
    howmodels_io::tum::read_dataset(dir.path()).unwrap().segments
}

fn set_ns(kb: &Kb, ns: &str) {
    kb.set_option("knowrob_namespace", &OptValue::Text(ns.into())).unwrap();
}

fn a(s: &str) -> Arg {
    Arg::Atom(s.into())
}

/// Asserts `s p o` with the knowledge base's own name resolution (as owl_assert/3 does).
fn assert3(kb: &Kb, s: &str, p: &str, o: &str) {
    let n = kb.names();
    let t =
        Triple::new(n.resolve_subject(&a(s)).unwrap(), n.resolve_iri(&a(p)).unwrap(), n.resolve_object(&a(o)).unwrap());
    kb.assert_triple(&t).unwrap();
}

fn listing(kb: &Kb) {
    assert3(kb, "reachTrajModel", "type", "ActionModel");
    assert3(kb, "reachTrajModel", "forAction", "reachTraj");
    assert3(kb, "reachTraj", "type", "Restriction");
    assert3(kb, "reachTraj", "onProperty", "type");
    assert3(kb, "reachTraj", "hasValue", "Reaching");
    assert3(kb, "reachTrajModel", "observable", "objectActedOn");
    assert3(kb, "reachTrajModel", "observable", "bodyPartsUsed");
    assert3(kb, "reachTrajModel", "predictable", "trajectory-Mean");
}

fn model() -> NamedNode {
    NamedNode::new(format!("{}reachTrajModel", instance::NS)).unwrap()
}

/// A knowledge base holding the episodes, segment `i` written under `data_ns(i)`, and the
/// listing asserted with short names in `spec_ns`.
fn learned(segs: &[Segment], data_ns: impl Fn(usize) -> &'static str, spec_ns: &str) -> Kb {
    let kb = Kb::memory().unwrap();
    for (i, s) in segs.iter().enumerate() {
        set_ns(&kb, data_ns(i));
        kb.assert_segments(std::slice::from_ref(s)).unwrap();
    }
    set_ns(&kb, spec_ns);
    listing(&kb);
    kb
}

/// What must not depend on the namespaces: the stored cluster tree and rules (JSON, local
/// names), each training action's cluster, and the learned OWL with the KnowRob IRIs mapped to
/// the paper's namespace and blank nodes left out.
#[derive(Debug, PartialEq)]
struct Outcome {
    cluster_json: String,
    rules_json: String,
    partition: BTreeMap<String, usize>,
    owl: BTreeSet<String>,
}

fn literal(kb: &Kb, p: NamedNodeRef<'_>) -> String {
    match kb.objects(&model().into(), p).unwrap().first() {
        Some(Term::Literal(l)) => l.value().to_string(),
        other => panic!("{p}: {other:?}"),
    }
}

fn learned_triples(kb: &Kb) -> Vec<Triple> {
    let g = howmodels_kb::vocab::learned_graph(&model());
    let store =
        kb.sparql_select(&format!("SELECT ?s ?p ?o WHERE {{ GRAPH <{}> {{ ?s ?p ?o }} }}", g.as_str())).unwrap();
    store
        .rows
        .into_iter()
        .filter_map(|r| {
            let s = match r[0].clone()? {
                Term::NamedNode(n) => NamedOrBlankNode::from(n),
                Term::BlankNode(b) => b.into(),
                _ => return None,
            };
            let Term::NamedNode(p) = r[1].clone()? else { return None };
            Some(Triple::new(s, p, r[2].clone()?))
        })
        .collect()
}

fn outcome(kb: &Kb) -> Outcome {
    let m = model();
    assert!(matches!(kb.status(&m).unwrap(), howmodels_kb::Status::Learned { .. }), "{:?}", kb.status(&m));
    let mut partition = BTreeMap::new();
    let ms = kb.model_spec(&m).unwrap().unwrap();
    for x in kb.training_individuals(&ms).unwrap() {
        if let Some(seg) = kb.segment_of(&x, Some(&ms)).unwrap() {
            partition.insert(x.to_string(), kb.classify(&m, &seg).unwrap().0);
        }
    }
    let to_paper = |t: &Term| -> Option<String> {
        match t {
            Term::BlankNode(_) => None,
            Term::NamedNode(n) => {
                Some(vocab::knowrob_in(n.as_str(), knowrob::NS).unwrap_or_else(|| n.as_str().to_string()))
            }
            other => Some(other.to_string()),
        }
    };
    let owl = learned_triples(kb)
        .iter()
        .filter_map(|t| {
            let s = to_paper(&match &t.subject {
                NamedOrBlankNode::NamedNode(n) => n.clone().into(),
                NamedOrBlankNode::BlankNode(b) => b.clone().into(),
            });
            let o = to_paper(&t.object);
            Some(format!(
                "{} {} {}",
                s.unwrap_or_else(|| "_".into()),
                to_paper(&t.predicate.clone().into())?,
                o.unwrap_or_else(|| "_".into())
            ))
        })
        .collect();
    Outcome {
        cluster_json: literal(kb, hm::CLUSTER_MODEL_JSON),
        rules_json: literal(kb, hm::ACTION_MODEL_JSON),
        partition,
        owl,
    }
}

/// The KnowRob IRIs the learned OWL uses, by namespace.
fn knowrob_iris_in_owl(kb: &Kb) -> (usize, usize) {
    let mut n = (0, 0);
    for t in learned_triples(kb) {
        for iri in [t.subject.to_string(), t.predicate.to_string(), t.object.to_string()] {
            n.0 += iri.contains(knowrob::NS) as usize;
            n.1 += iri.contains(knowrob_org::NS) as usize;
        }
    }
    n
}

#[test]
fn the_listing_learns_the_same_model_under_either_namespace_and_a_mix() {
    let segs = episodes();
    let reaching = segs.iter().filter(|s| s.action == "Reaching").count();
    assert!(reaching > 20, "{reaching}");
    let paper = learned(&segs, |_| knowrob::NS, knowrob::NS);
    let reference = outcome(&paper);
    assert_eq!(reference.partition.len(), reaching);
    assert!(reference.partition.values().collect::<BTreeSet<_>>().len() >= 2, "one cluster only");
    let (p, o) = knowrob_iris_in_owl(&paper);
    assert!(p > 0 && o == 0, "paper KB: {p} paper / {o} knowrob.org IRIs in its OWL");

    let org = learned(&segs, |_| knowrob_org::NS, knowrob_org::NS);
    assert_eq!(outcome(&org), reference, "knowrob.org data, knowrob.org names");
    let (p, o) = knowrob_iris_in_owl(&org);
    assert!(p == 0 && o > 0, "knowrob.org KB: {p} paper / {o} knowrob.org IRIs in its OWL");
    // The data really are under knowrob.org.
    let typed = |kb: &Kb, ns: &str| {
        kb.subjects(rdf::TYPE, &NamedNode::new(format!("{ns}Reaching")).unwrap().into()).unwrap().len()
    };
    assert_eq!((typed(&org, knowrob_org::NS), typed(&org, knowrob::NS)), (reaching, 0));

    for (what, kb) in [
        ("knowrob.org data, paper names", learned(&segs, |_| knowrob_org::NS, knowrob::NS)),
        ("paper data, knowrob.org names", learned(&segs, |_| knowrob::NS, knowrob_org::NS)),
        (
            "mixed data, paper names",
            learned(&segs, |i| if i % 2 == 0 { knowrob::NS } else { knowrob_org::NS }, knowrob::NS),
        ),
        (
            "mixed data, knowrob.org names",
            learned(&segs, |i| if i % 3 == 0 { knowrob::NS } else { knowrob_org::NS }, knowrob_org::NS),
        ),
    ] {
        assert_eq!(outcome(&kb), reference, "{what}");
    }
    let mixed = learned(&segs, |i| if i % 2 == 0 { knowrob::NS } else { knowrob_org::NS }, knowrob::NS);
    assert!(typed(&mixed, knowrob::NS) > 0 && typed(&mixed, knowrob_org::NS) > 0);
}

#[test]
fn short_names_and_answers_follow_the_namespace() {
    let n = Names::KNOWROB_ORG;
    let r = |s: &str| n.resolve_name(s).unwrap().to_string();
    assert_eq!(r("Reaching"), format!("<{}Reaching>", knowrob_org::NS));
    assert_eq!(r("knowrob:Cup"), format!("<{}Cup>", knowrob_org::NS));
    assert_eq!(r("objectActedOn"), format!("<{}objectActedOn>", knowrob_org::NS));
    assert_eq!(r("type"), rdf::TYPE.to_string());
    assert_eq!(r("toAction"), am::TO_ACTION.to_string());
    assert_eq!(n.short(&format!("{}Reaching", knowrob_org::NS)), howmodels_kb::Short::Name("Reaching".into()));
    // The other namespace has no short form here, so resolve(short(x)) == x still holds.
    let paper_reaching = format!("{}Reaching", knowrob::NS);
    assert_eq!(n.short(&paper_reaching), howmodels_kb::Short::Iri(paper_reaching.clone()));
    assert_eq!(Names::PAPER.short(&paper_reaching), howmodels_kb::Short::Name("Reaching".into()));
    assert_eq!(
        Names::PAPER.short(&format!("{}Mug", knowrob_org::NS)),
        howmodels_kb::Short::Iri(format!("{}Mug", knowrob_org::NS))
    );
    assert!(Names::for_knowrob("http://example.org/kb#").unwrap_err().to_string().contains("not a KnowRob namespace"));
    // SPARQL's knowrob: prefix is the knowledge base's.
    let kb = Kb::memory().unwrap();
    set_ns(&kb, knowrob_org::NS);
    assert_eq!(
        kb.options().iter().find(|(k, _)| *k == "knowrob_namespace").unwrap().1,
        OptValue::Text(knowrob_org::NS.into())
    );
    assert3(&kb, "cup_1", "type", "Cup");
    let rows = kb.sparql_select("SELECT ?x WHERE { ?x a knowrob:Cup }").unwrap();
    assert_eq!(rows.rows.len(), 1);
    assert!(kb.set_option("knowrob_namespace", &OptValue::Int(3)).is_err());
}

// ---------------------------------------------------------------------------------------------
// AM-EvA's Prediction individuals

fn nn(s: &str) -> NamedNode {
    NamedNode::new(s).unwrap()
}

fn one(kb: &Kb, s: &NamedOrBlankNode, p: NamedNodeRef<'_>) -> Option<Term> {
    let v = kb.objects(s, p).unwrap();
    assert!(v.len() <= 1, "{s} {p}: {v:?}");
    v.into_iter().next()
}

fn prob(t: Option<Term>) -> f64 {
    match t {
        Some(Term::Literal(l)) => l.value().parse().unwrap(),
        other => panic!("withProbability: {other:?}"),
    }
}

#[test]
fn predictions_are_answered_and_follow_a_relearn() {
    let segs = episodes();
    let kb = learned(&segs, |_| knowrob::NS, knowrob::NS);
    let m = model();
    let rules = kb.rules(&m).unwrap();
    let rule = rules.iter().find(|r| !r.conditions.is_empty()).expect("a rule with conditions");
    let context: BTreeMap<String, String> = rule.conditions.iter().cloned().collect();
    let want = kb.select(&m, &context).unwrap();

    // Context question: forSituation S with S's observable values (classes).
    for (o, v) in &context {
        assert3(&kb, "sit_1", o, v);
    }
    assert3(&kb, "pred_1", "type", "Prediction");
    assert3(&kb, "pred_1", "byActionmodel", "reachTrajModel");
    assert3(&kb, "pred_1", "forSituation", "sit_1");
    let p1: NamedOrBlankNode = nn(&format!("{}pred_1", instance::NS)).into();
    assert_eq!(one(&kb, &p1, am::TO_ACTION), Some(want.class.clone().into()));
    assert!((prob(one(&kb, &p1, am::WITH_PROBABILITY)) - want.confidence).abs() < 1e-12);
    assert_eq!(one(&kb, &p1, hm::PREDICTION_ERROR), None);

    // Trajectory question: forAction A, A a training action with its trajectory.
    let ms = kb.model_spec(&m).unwrap().unwrap();
    let x = kb.training_individuals(&ms).unwrap().into_iter().next().unwrap();
    let seg = kb.segment_of(&x, None).unwrap().unwrap();
    let (_, class) = kb.classify(&m, &seg).unwrap();
    let p2: NamedOrBlankNode = nn(&format!("{}pred_2", instance::NS)).into();
    assert3(&kb, "pred_2", "type", "Prediction");
    assert3(&kb, "pred_2", "byActionmodel", "reachTrajModel");
    let NamedOrBlankNode::NamedNode(xn) = &x else { panic!() };
    kb.assert_triple(&Triple::new(p2.clone(), am::FOR_ACTION.into_owned(), xn.clone())).unwrap();
    assert_eq!(one(&kb, &p2, am::TO_ACTION), Some(class.clone().into()));
    let Some(Term::NamedNode(sit)) = one(&kb, &p2, am::TO_SITUATION) else { panic!("no toSituation") };
    let sit: NamedOrBlankNode = sit.into();
    let p = prob(one(&kb, &p2, am::WITH_PROBABILITY));
    assert!(p > 0.0 && p <= 1.0, "{p}");
    // The situation is the most probable context of the cluster: predict_context's top values.
    let dist = kb.predict_context(&m, &seg).unwrap();
    let obj = one(&kb, &sit, knowrob::OBJECT_ACTED_ON).expect("an objectActedOn");
    let top = dist["objectActedOn"].iter().max_by(|a, b| a.1.total_cmp(b.1)).unwrap();
    assert!(*top.1 >= p - 1e-12, "the joint share {p} exceeds a marginal {}", top.1);
    assert_eq!(howmodels_kb::names::term_local(&obj), *top.0);

    // A prediction without a model learned says why; retracting its type removes the answers.
    assert3(&kb, "pred_3", "type", "Prediction");
    assert3(&kb, "pred_3", "byActionmodel", "noSuchModel");
    assert3(&kb, "pred_3", "forSituation", "sit_1");
    let p3: NamedOrBlankNode = nn(&format!("{}pred_3", instance::NS)).into();
    assert!(matches!(one(&kb, &p3, hm::PREDICTION_ERROR), Some(Term::Literal(_))));
    assert_eq!(one(&kb, &p3, am::TO_ACTION), None);
    let n = kb.names();
    kb.retract_triple(&Triple::new(
        p3.clone(),
        n.resolve_iri(&a("type")).unwrap(),
        n.resolve_object(&a("Prediction")).unwrap(),
    ))
    .unwrap();
    assert_eq!(one(&kb, &p3, hm::PREDICTION_ERROR), None);

    // A change of the situation re-answers at once.
    let (o, _) = rule.conditions[0].clone();
    let other = rules
        .iter()
        .find(|r| r.cluster != rule.cluster && r.conditions.len() == 1 && r.conditions[0].0 == o)
        .map(|r| r.conditions[0].1.clone());
    if let Some(v2) = other {
        let s1: NamedOrBlankNode = nn(&format!("{}sit_1", instance::NS)).into();
        let prop = n.resolve_iri(&a(&o)).unwrap();
        for old in kb.objects(&s1, prop.as_ref()).unwrap() {
            kb.retract_triple(&Triple::new(s1.clone(), prop.clone(), old)).unwrap();
        }
        kb.assert_triple(&Triple::new(s1.clone(), prop, n.resolve_object(&a(&v2)).unwrap())).unwrap();
        let mut ctx2 = context.clone();
        ctx2.insert(o.clone(), v2);
        assert_eq!(one(&kb, &p1, am::TO_ACTION), Some(kb.select(&m, &ctx2).unwrap().class.into()));
    }

    // Relearning with other parameters rewrites the answers in the same transaction.
    let before_json = literal(&kb, hm::CLUSTER_MODEL_JSON);
    kb.set_option("relative_floor", &OptValue::Float(0.5)).unwrap();
    kb.learn(&m).unwrap();
    assert_ne!(literal(&kb, hm::CLUSTER_MODEL_JSON), before_json, "the relearned model is the same");
    let (_, class2) = kb.classify(&m, &seg).unwrap();
    assert_eq!(one(&kb, &p2, am::TO_ACTION), Some(class2.into()), "toAction after the relearn");
    let ctx_now =
        kb.context_of(&nn(&format!("{}sit_1", instance::NS)).into(), &kb.model_spec(&m).unwrap().unwrap()).unwrap();
    match kb.select(&m, &ctx_now) {
        Ok(sel) => assert_eq!(one(&kb, &p1, am::TO_ACTION), Some(sel.class.into())),
        Err(_) => assert!(one(&kb, &p1, hm::PREDICTION_ERROR).is_some()),
    }
    // Every answer triple is in the default graph once and recorded in its prediction's graph.
    let g = howmodels_kb::vocab::prediction_graph(&p2);
    let in_graph = kb
        .sparql_select(&format!(
            "SELECT ?p ?o WHERE {{ GRAPH <{}> {{ <{}> ?p ?o }} }}",
            g.as_str(),
            nn(&format!("{}pred_2", instance::NS)).as_str()
        ))
        .unwrap();
    assert_eq!(in_graph.rows.len(), 3, "toAction, toSituation, withProbability");
}
