//! The OWL form of a learned action model: written, parsed back, checked for structure, and
//! evaluated by a tiny classifier that must agree with the learner on every observed
//! combination of values.

use std::collections::{BTreeMap, BTreeSet};

use howmodels_core::cluster::ClusterModel;
use howmodels_core::gram::{self, ActionModel, LearnParams, Spec, UNKNOWN};
use howmodels_kb::owl as hmowl;
use howmodels_kb::vocab::{actionmodel, howmodels as hm, knowrob, owl, rdf, rdfs};
use oxigraph::io::{RdfFormat, RdfParser};
use oxigraph::model::graph::CanonicalizationAlgorithm;
use oxigraph::model::{Graph, NamedNodeRef, Term, TermRef, Triple};

#[path = "../../../tests/common/mod.rs"]
mod common;

use common::{clusters, push, table_i, HAND, OBJ};

fn spec() -> Spec {
    Spec::new("reachTrajModel", "Reaching", &[OBJ, HAND])
}

fn parse(text: &str, format: RdfFormat) -> Graph {
    let mut g = Graph::new();
    for q in RdfParser::from_format(format).for_slice(text) {
        let q = q.unwrap_or_else(|e| panic!("{format:?} does not parse: {e}\n{text}"));
        g.insert(&Triple::new(q.subject, q.predicate, q.object));
    }
    g
}

fn nn(iri: &str) -> NamedNodeRef<'_> {
    NamedNodeRef::new(iri).unwrap()
}

fn objects<'a>(g: &'a Graph, s: TermRef<'a>, p: &'a str) -> Vec<TermRef<'a>> {
    let s: oxigraph::model::NamedOrBlankNodeRef<'a> = match s {
        TermRef::NamedNode(n) => n.into(),
        TermRef::BlankNode(b) => b.into(),
        _ => return vec![],
    };
    g.objects_for_subject_predicate(s, nn(p)).collect()
}

fn one<'a>(g: &'a Graph, s: TermRef<'a>, p: &'a str) -> Option<TermRef<'a>> {
    let o = objects(g, s, p);
    assert!(o.len() <= 1, "{s} has {} values of {p}", o.len());
    o.into_iter().next()
}

fn list<'a>(g: &'a Graph, mut head: TermRef<'a>) -> Vec<TermRef<'a>> {
    let mut out = Vec::new();
    while head != TermRef::from(nn(rdf::NIL.as_str())) {
        assert!(matches!(head, TermRef::BlankNode(_)), "list cells are blank nodes");
        out.push(one(g, head, rdf::FIRST.as_str()).expect("rdf:first"));
        head = one(g, head, rdf::REST.as_str()).expect("rdf:rest");
    }
    out
}

/// An action individual: typed `action`, with property IRI -> class IRI (object) or text.
struct Individual {
    action: String,
    objects: BTreeMap<String, String>,
    literals: BTreeMap<String, String>,
}

/// The tiny classifier: does the class expression hold for the individual? (Closed world:
/// a property the individual lacks has no value; no subclass reasoning, values are most
/// specific classes.)
fn holds(g: &Graph, e: TermRef<'_>, ind: &Individual) -> bool {
    match e {
        TermRef::NamedNode(n) => n.as_str() == ind.action,
        TermRef::BlankNode(_) => {
            if let Some(l) = one(g, e, owl::INTERSECTION_OF.as_str()) {
                return list(g, l).into_iter().all(|x| holds(g, x, ind));
            }
            if let Some(l) = one(g, e, owl::UNION_OF.as_str()) {
                return list(g, l).into_iter().any(|x| holds(g, x, ind));
            }
            assert!(
                objects(g, e, rdf::TYPE.as_str()).contains(&nn(owl::RESTRICTION.as_str()).into()),
                "unexpected expression {e}"
            );
            let Some(TermRef::NamedNode(p)) = one(g, e, owl::ON_PROPERTY.as_str()) else {
                panic!("restriction without property")
            };
            let p = p.as_str();
            if let Some(TermRef::NamedNode(c)) = one(g, e, owl::SOME_VALUES_FROM.as_str()) {
                return ind.objects.get(p).map(String::as_str) == Some(c.as_str());
            }
            if let Some(TermRef::Literal(v)) = one(g, e, owl::HAS_VALUE.as_str()) {
                return ind.literals.get(p).map(String::as_str) == Some(v.value());
            }
            let max = "http://www.w3.org/2002/07/owl#maxCardinality";
            if let Some(TermRef::Literal(v)) = one(g, e, max) {
                assert_eq!(v.value(), "0");
                return !ind.objects.contains_key(p) && !ind.literals.contains_key(p);
            }
            panic!("unsupported restriction {e}")
        }
        _ => panic!("a literal as class expression"),
    }
}

fn individual(g: &Graph, action: &str, values: &[(String, String)]) -> Individual {
    let mut ind = Individual { action: action.to_string(), objects: BTreeMap::new(), literals: BTreeMap::new() };
    for (o, v) in values {
        if v == UNKNOWN {
            continue;
        }
        let p = hmowl::term_iri(knowrob::NS, o);
        if g.contains(&Triple::new(
            nn(&p).into_owned(),
            nn(rdf::TYPE.as_str()).into_owned(),
            nn(owl::OBJECT_PROPERTY.as_str()).into_owned(),
        )) {
            ind.objects.insert(p, hmowl::term_iri(knowrob::NS, v));
        } else {
            ind.literals.insert(p, v.clone());
        }
    }
    ind
}

/// The clusters whose class the OWL puts the individual in.
fn owl_clusters(g: &Graph, name: &str, n: usize, ind: &Individual) -> BTreeSet<usize> {
    (1..=n)
        .filter(|&k| {
            let c = hmowl::cluster_class_iri(name, k);
            one(g, nn(&c).into(), owl::EQUIVALENT_CLASS.as_str()).is_some_and(|e| holds(g, e, ind))
        })
        .collect()
}

/// Writes the model in both syntaxes, parses both back, checks they are the same graph as
/// the triples, and that the OWL classifies every observed combination as the learner does.
fn check_model(spec: &Spec, model: &ActionModel, cm: &ClusterModel) -> Graph {
    let triples = hmowl::model_triples(spec, model, cm);
    let mut direct = Graph::new();
    for t in &triples {
        direct.insert(t);
    }
    assert_eq!(direct.len(), triples.len(), "no triple twice");
    let ttl = hmowl::to_turtle(&triples).unwrap();
    let xml = hmowl::to_rdf_xml(&triples).unwrap();
    let mut g = parse(&ttl, RdfFormat::Turtle);
    let mut gx = parse(&xml, RdfFormat::RdfXml);
    let mut d = direct.clone();
    for x in [&mut g, &mut gx, &mut d] {
        x.canonicalize(CanonicalizationAlgorithm::Unstable);
    }
    assert_eq!(g, d, "Turtle round trip");
    assert_eq!(gx, d, "RDF/XML round trip");
    let action = hmowl::term_iri(knowrob::NS, &spec.action);
    for row in &model.table {
        let ind = individual(&direct, &action, &row.values);
        let sel = model.select(&row.values.iter().cloned().collect()).unwrap();
        assert!(sel.exact);
        let want: BTreeSet<usize> = sel.cluster.into_iter().collect();
        assert_eq!(owl_clusters(&direct, &spec.name, cm.n_clusters, &ind), want, "{:?}", row.values);
    }
    direct
}

#[test]
fn table_i_as_owl() {
    let model = gram::learn(&table_i(), &spec(), &LearnParams::default()).unwrap();
    let cm = clusters(5);
    let g = check_model(&spec(), &model, &cm);
    let ty = |s: &str, c: &str| {
        g.contains(&Triple::new(nn(s).into_owned(), nn(rdf::TYPE.as_str()).into_owned(), nn(c).into_owned()))
    };
    let name = "reachTrajModel";
    // Header, model individual, declarations.
    assert!(ty(&hmowl::ontology_iri(name), owl::ONTOLOGY.as_str()));
    let m = hmowl::model_iri(name);
    assert_eq!(m, format!("{}reachTrajModel", hm::NS));
    assert!(ty(&m, actionmodel::ACTION_MODEL.as_str()));
    assert!(
        ty(knowrob::OBJECT_ACTED_ON.as_str(), owl::OBJECT_PROPERTY.as_str())
            && ty(knowrob::BODY_PARTS_USED.as_str(), owl::OBJECT_PROPERTY.as_str())
    );
    for c in [
        knowrob::REACHING.as_str(),
        actionmodel::ACTION_MODEL.as_str(),
        &format!("{}Cup", knowrob::NS),
        &format!("{}SilverwarePiece", knowrob::NS),
    ] {
        assert!(ty(c, owl::CLASS.as_str()), "{c} declared");
    }
    // The learned classes' facts are object and datatype properties (what a reader that answers
    // only those, KnowRob 2's backends, sees); the mean trajectory an annotation.
    for p in [hmowl::OF_MODEL.as_str(), hmowl::HAS_CLUSTER.as_str()] {
        assert!(ty(p, owl::OBJECT_PROPERTY.as_str()), "{p}");
        assert!(!ty(p, owl::ANNOTATION_PROPERTY.as_str()), "{p}");
    }
    for p in [hmowl::CLUSTER_ID.as_str(), hmowl::SUPPORT.as_str(), hmowl::CONFIDENCE.as_str()] {
        assert!(ty(p, owl::DATATYPE_PROPERTY.as_str()), "{p}");
        assert!(!ty(p, owl::ANNOTATION_PROPERTY.as_str()), "{p}");
    }
    let mean = format!("{}trajectory-Mean", hm::NS);
    assert!(ty(&mean, owl::ANNOTATION_PROPERTY.as_str()));
    // Every class used in a restriction or as a superclass is declared.
    for t in g.iter() {
        if [owl::SOME_VALUES_FROM.as_str(), rdfs::SUB_CLASS_OF.as_str()].contains(&t.predicate.as_str()) {
            if let TermRef::NamedNode(c) = t.object {
                assert!(ty(c.as_str(), owl::CLASS.as_str()), "{c} undeclared");
            }
        }
    }
    let has_cluster: Vec<TermRef<'_>> = objects(&g, nn(&m).into(), hmowl::HAS_CLUSTER.as_str());
    assert_eq!(has_cluster.len(), 5);
    for k in 1..=5 {
        let c = hmowl::cluster_class_iri(name, k);
        assert_eq!(c, format!("{}reachTrajModel_Cluster{k}", hm::NS));
        let cr: TermRef<'_> = nn(&c).into();
        assert!(ty(&c, owl::CLASS.as_str()));
        assert!(has_cluster.contains(&cr));
        assert_eq!(one(&g, cr, rdfs::SUB_CLASS_OF.as_str()), Some(nn(knowrob::REACHING.as_str()).into()));
        let Some(TermRef::Literal(id)) = one(&g, cr, hmowl::CLUSTER_ID.as_str()) else { panic!("cluster id") };
        assert_eq!(id.value(), k.to_string());
        assert_eq!(one(&g, cr, hmowl::OF_MODEL.as_str()), Some(nn(&m).into()));
        let Some(TermRef::Literal(traj)) = one(&g, cr, &mean) else { panic!("mean trajectory") };
        assert_eq!(traj.datatype().as_str(), hmowl::TRAJECTORY.as_str());
        assert_eq!(hmowl::parse_trajectory(traj.value()).unwrap(), cm.leaf(k).unwrap().centroid_points);
        // The union has one member per rule of the cluster.
        let rules: Vec<_> = model.rules.iter().filter(|r| r.cluster == k).collect();
        let e = one(&g, cr, owl::EQUIVALENT_CLASS.as_str()).unwrap();
        let members = match one(&g, e, owl::UNION_OF.as_str()) {
            Some(l) => list(&g, l),
            None => vec![e],
        };
        assert_eq!(members.len(), rules.len(), "cluster {k}");
        for (j, r) in rules.iter().enumerate() {
            let rc = hmowl::rule_class_iri(name, k, j + 1);
            let rr: TermRef<'_> = nn(&rc).into();
            assert_eq!(one(&g, rr, rdfs::SUB_CLASS_OF.as_str()), Some(cr));
            let Some(TermRef::Literal(s)) = one(&g, rr, hmowl::SUPPORT.as_str()) else { panic!("support") };
            assert_eq!(s.value(), r.support.to_string());
            let Some(TermRef::Literal(c)) = one(&g, rr, hmowl::CONFIDENCE.as_str()) else { panic!("confidence") };
            assert_eq!(c.value().parse::<f64>().unwrap(), r.confidence);
        }
    }
    // Cup is one restriction on objectActedOn, for either hand.
    let cup = format!("{}Cup", knowrob::NS);
    let cup_restrictions = g.subjects_for_predicate_object(nn(owl::SOME_VALUES_FROM.as_str()), nn(&cup)).count();
    assert_eq!(cup_restrictions, 2, "once in the cluster class, once in the rule class");
    // An unseen hand for the cup is still cluster 4 in OWL, as in select.
    let ind = individual(&g, knowrob::REACHING.as_str(), &[(OBJ.into(), "Cup".into()), (HAND.into(), "Foot".into())]);
    assert_eq!(owl_clusters(&g, name, 5, &ind), BTreeSet::from([4]));
    // An individual of another action class is in no cluster.
    let ind = individual(&g, &format!("{}Walking", knowrob::NS), &[(OBJ.into(), "Cup".into())]);
    assert!(owl_clusters(&g, name, 5, &ind).is_empty());
}

#[test]
fn unknown_and_literal_values() {
    let s = Spec::new("m", "Reaching", &[OBJ, "graspHeight"]);
    let mut data = Vec::new();
    push(&mut data, &[(OBJ, "Cup"), ("graspHeight", "0.8")], 1, 5);
    push(&mut data, &[(OBJ, "Cup"), ("graspHeight", "1.5")], 2, 5);
    push(&mut data, &[("graspHeight", "1.5")], 3, 5);
    push(&mut data, &[(OBJ, "Plate")], 1, 5);
    let model = gram::learn(&data, &s, &LearnParams::default()).unwrap();
    let g = check_model(&s, &model, &clusters(3));
    let height = format!("{}graspHeight", knowrob::NS);
    let dp = Triple::new(
        nn(&height).into_owned(),
        nn(rdf::TYPE.as_str()).into_owned(),
        nn(owl::DATATYPE_PROPERTY.as_str()).into_owned(),
    );
    assert!(g.contains(&dp));
    assert!(g.triples_for_predicate(nn(owl::HAS_VALUE.as_str())).count() > 0);
    assert!(g.triples_for_predicate(nn("http://www.w3.org/2002/07/owl#maxCardinality")).count() > 0);
}

#[test]
fn a_single_cluster_is_the_action_class() {
    let mut data = Vec::new();
    push(&mut data, &[(OBJ, "Cup"), (HAND, "LeftHand")], 1, 3);
    push(&mut data, &[(OBJ, "Plate"), (HAND, "RightHand")], 1, 3);
    let model = gram::learn(&data, &spec(), &LearnParams::default()).unwrap();
    let g = check_model(&spec(), &model, &clusters(1));
    let c = hmowl::cluster_class_iri("reachTrajModel", 1);
    assert_eq!(one(&g, nn(&c).into(), owl::EQUIVALENT_CLASS.as_str()), Some(nn(knowrob::REACHING.as_str()).into()));
}

#[test]
fn output_is_deterministic() {
    let model = gram::learn(&table_i(), &spec(), &LearnParams::default()).unwrap();
    let a = hmowl::to_turtle(&hmowl::model_triples(&spec(), &model, &clusters(5))).unwrap();
    let b = hmowl::to_turtle(&hmowl::model_triples(&spec(), &model, &clusters(5))).unwrap();
    assert_eq!(a, b);
    assert!(a.contains("@prefix howmodels: <http://howmodels.org/ontology/howmodels.owl#>"), "{a}");
}

/// Up to five triples of each graph that the other lacks (N-Triples; canonical blank nodes).
fn differences(got: &Graph, want: &Graph) -> String {
    let only = |a: &Graph, b: &Graph| {
        a.iter().filter(|t| !b.contains(*t)).take(5).map(|t| t.to_string()).collect::<Vec<_>>().join("\n  ")
    };
    format!("only read:\n  {}\nonly written:\n  {}", only(got, want), only(want, got))
}

/// SWI-Prolog's semweb reads both syntaxes into the same graph as ours: it loads each file and
/// writes what it read with rdf_save/2 (RDF/XML with entities; its Turtle writer abbreviates an
/// xsd:double `1` to an integer), which, read back by our store, must be our triples up to
/// blank node names.
#[test]
fn swipl_loads_both_syntaxes() {
    if !common::on_path("swipl") {
        return common::missing_prerequisite("swipl is not on the PATH (scripts/setup.sh installs it)");
    }
    let model = gram::learn(&table_i(), &spec(), &LearnParams::default()).unwrap();
    let triples = hmowl::model_triples(&spec(), &model, &clusters(5));
    let mut want = Graph::new();
    for t in &triples {
        want.insert(t);
    }
    want.canonicalize(CanonicalizationAlgorithm::Unstable);
    let dir = tempfile::tempdir().unwrap();
    for (file, text) in
        [("m.owl", hmowl::to_rdf_xml(&triples).unwrap()), ("m.ttl", hmowl::to_turtle(&triples).unwrap())]
    {
        let path = dir.path().join(file);
        let back = dir.path().join(format!("{file}.swi.rdf"));
        std::fs::write(&path, text).unwrap();
        let goal = format!(
            "use_module(library(semweb/rdf_db)),use_module(library(semweb/turtle)),rdf_load('{}'),rdf_save('{}'),halt",
            path.display(),
            back.display()
        );
        let out = std::process::Command::new("swipl").args(["-q", "-g", &goal, "-t", "halt(1)"]).output().unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(out.status.success(), "{file}: {stderr}");
        assert!(!stderr.contains("Warning") && !stderr.contains("ERROR"), "{file}: {stderr}");
        let kb = howmodels_kb::Kb::memory().unwrap();
        kb.load(&back).unwrap();
        let mut got = Graph::new();
        for t in kb.triples(None, None, None).unwrap() {
            got.insert(&t);
        }
        assert_eq!(got.len(), triples.len(), "{file}: triples read by SWI-Prolog");
        got.canonicalize(CanonicalizationAlgorithm::Unstable);
        assert!(got == want, "{file}: SWI-Prolog read another graph: {}", differences(&got, &want));
    }
}

#[test]
fn model_terms_use_the_vocabularies() {
    let model = gram::learn(&table_i(), &spec(), &LearnParams::default()).unwrap();
    let triples = hmowl::model_triples(&spec(), &model, &clusters(5));
    let m: Term = nn(&hmowl::model_iri("reachTrajModel")).into_owned().into();
    let about_model: Vec<&Triple> = triples.iter().filter(|t| Term::from(t.subject.clone()) == m).collect();
    let preds: BTreeSet<&str> = about_model.iter().map(|t| t.predicate.as_str()).collect();
    for p in [
        actionmodel::FOR_ACTION.as_str(),
        actionmodel::OBSERVABLE.as_str(),
        actionmodel::PREDICTABLE.as_str(),
        hmowl::HAS_CLUSTER.as_str(),
    ] {
        assert!(preds.contains(p), "{p}");
    }
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig { cases: 24, ..Default::default() })]

    /// On random tables (missing values included), the OWL classes classify every observed
    /// combination exactly as the learner does, and both syntaxes round-trip.
    #[test]
    fn owl_agrees_with_the_learner_on_random_tables(
        rows in proptest::collection::vec((0u8..3, 0u8..4, 1usize..4, 1usize..6), 2..24),
    ) {
        let s = Spec::new("rnd", "Reaching", &[OBJ, HAND]);
        let mut data = Vec::new();
        for (a, b, cluster, n) in rows {
            let mut pairs: Vec<(&str, String)> = Vec::new();
            if a > 0 { pairs.push((OBJ, format!("Thing{a}"))); }
            if b > 0 { pairs.push((HAND, format!("Hand{b}"))); }
            let refs: Vec<(&str, &str)> = pairs.iter().map(|(k, v)| (*k, v.as_str())).collect();
            push(&mut data, &refs, cluster, n);
        }
        if let Ok(model) = gram::learn(&data, &s, &LearnParams::default()) {
            check_model(&s, &model, &clusters(3));
        }
    }
}
