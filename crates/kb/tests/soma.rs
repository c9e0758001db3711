//! SOMA's vocabulary (KnowRob 2's): a training set given as the restriction `dul:executesTask
//! some soma:Reaching`, observables that are SOMA's properties, and the learned OWL written with
//! the data's classes; the loader's values that name no class kept as literals, so that a saved
//! knowledge base has an RDF/XML form. (The same against the real SOMA and DUL, with the paper's
//! model on the same episodes: prolog/tests/test_soma.pl.)

use std::collections::BTreeMap;

use howmodels_core::Segment;
use howmodels_kb::vocab::{howmodels as hm, owl, rdf, rdfs};
use howmodels_kb::{Kb, Status, TrainingSet};
use howmodels_synth::SynthParams;
use oxigraph::model::{Literal, NamedNode, NamedOrBlankNode, Term, Triple};

const SOMA: &str = "http://www.ease-crc.org/ont/SOMA.owl#";
const DUL: &str = "http://www.ontologydesignpatterns.org/ont/dul/DUL.owl#";
const KNOWROB2: &str = "http://knowrob.org/kb/knowrob.owl#";

fn nn(s: &str) -> NamedNode {
    NamedNode::new(s).unwrap()
}

fn soma(l: &str) -> NamedNode {
    nn(&format!("{SOMA}{l}"))
}

fn dul(l: &str) -> NamedNode {
    nn(&format!("{DUL}{l}"))
}

fn inst(l: &str) -> NamedNode {
    nn(&format!("http://howmodels.org/kb/instance#{l}"))
}

fn t(s: impl Into<NamedOrBlankNode>, p: &NamedNode, o: impl Into<Term>) -> Triple {
    Triple::new(s, p.clone(), o)
}

/// The simulator's Reaching segments of a small data set.
fn reaching() -> Vec<Segment> {
    let dir = tempfile::tempdir().unwrap();
    let p = SynthParams { episodes: 6, subjects: 2, seed: 3, ..SynthParams::default() };
    howmodels_synth::write_dataset(dir.path(), &p).unwrap();
    howmodels_io::tum::read_dataset(dir.path())
        .unwrap()
        .segments
        .into_iter()
        .filter(|s| s.action == "Reaching")
        .collect()
}

/// The segments as SOMA describes actions, the few TBox triples of DUL and SOMA that the
/// learner reads (the task class's subclass, the property's domain), and the listing with the
/// restriction `dul:executesTask some soma:Reaching`.
fn soma_kb(segs: &[Segment]) -> Kb {
    let kb = Kb::memory().unwrap();
    // KnowRob 2's namespace, as its users set it: KnowRob terms (the hands) are written in it
    kb.set_option("knowrob_namespace", &howmodels_kb::OptValue::Text(KNOWROB2.into())).unwrap();
    let mut ts = vec![
        t(dul("executesTask"), &rdfs::DOMAIN.into_owned(), dul("Action")),
        t(soma("Reaching"), &rdfs::SUB_CLASS_OF.into_owned(), soma("EndEffectorPositioning")),
        t(soma("Cup"), &rdf::TYPE.into_owned(), owl::CLASS.into_owned()),
    ];
    for (i, s) in segs.iter().enumerate() {
        let a = inst(&format!("soma_action_{i}"));
        let task = inst(&format!("soma_action_{i}_task"));
        let obj = inst(&format!("soma_action_{i}_object"));
        let hand = inst(&format!("soma_action_{i}_hand"));
        let o = &s.observables["objectActedOn"];
        // SOMA's class where SOMA (with SOMA-HOME) has one, else KnowRob 2's
        let oc = if o == "Cup" { soma("Cup") } else { nn(&format!("{KNOWROB2}{o}")) };
        ts.extend([
            t(a.clone(), &rdf::TYPE.into_owned(), dul("Action")),
            t(a.clone(), &dul("executesTask"), task.clone()),
            t(task, &rdf::TYPE.into_owned(), soma("Reaching")),
            t(a.clone(), &soma("involvesArtifact"), obj.clone()),
            t(obj, &rdf::TYPE.into_owned(), oc),
            t(a.clone(), &soma("involvesEffector"), hand.clone()),
            t(hand, &rdf::TYPE.into_owned(), nn(&format!("{KNOWROB2}{}", s.observables["bodyPartsUsed"]))),
            t(a, &hm::TRAJECTORY.into_owned(), howmodels_kb::owl::trajectory_literal(&s.points)),
        ]);
    }
    kb.insert_all(&ts).unwrap();
    let m = inst("somaModel");
    let r = inst("somaReach");
    let am = |l: &str| nn(&format!("http://ias.cs.tum.edu/kb/actionmodel.owl#{l}"));
    kb.assert_all(&[
        t(m.clone(), &rdf::TYPE.into_owned(), am("ActionModel")),
        t(m.clone(), &am("forAction"), r.clone()),
        t(r.clone(), &rdf::TYPE.into_owned(), owl::RESTRICTION.into_owned()),
        t(r.clone(), &owl::ON_PROPERTY.into_owned(), dul("executesTask")),
        t(r, &owl::SOME_VALUES_FROM.into_owned(), soma("Reaching")),
        t(m.clone(), &am("observable"), soma("involvesArtifact")),
        t(m.clone(), &am("observable"), soma("involvesEffector")),
        t(m, &am("predictable"), nn(&format!("{}trajectory-Mean", hm::NS))),
    ])
    .unwrap();
    kb
}

#[test]
fn a_soma_described_training_set_learns_and_is_written_in_its_classes() {
    let segs = reaching();
    assert!(segs.len() > 20);
    let kb = soma_kb(&segs);
    let m = inst("somaModel");
    let ms = kb.model_spec(&m).unwrap().unwrap();
    assert_eq!(ms.training, TrainingSet::SomeValuesFrom(dul("executesTask"), soma("Reaching")));
    assert_eq!(ms.action_class, dul("Action"), "the property's domain");
    assert_eq!(ms.spec.action, "Reaching", "named by the task class, as the paper's model");
    assert_eq!(kb.training_individuals(&ms).unwrap().len(), segs.len());
    assert!(matches!(kb.status(&m).unwrap(), Status::Learned { instances, .. } if instances == segs.len()));

    let g = kb.graph();
    let sub = rdfs::SUB_CLASS_OF.into_owned();
    let clusters = kb.clusters(&m).unwrap();
    assert!(!clusters.is_empty());
    for c in &clusters {
        let supers = g.objects(&c.class.clone().into(), sub.as_ref()).unwrap();
        assert!(supers.contains(&dul("Action").into()), "{} under dul:Action", c.class);
        let restricted = supers.iter().any(|s| {
            let Term::BlankNode(b) = s else { return false };
            let r: NamedOrBlankNode = b.clone().into();
            g.objects(&r, owl::ON_PROPERTY).unwrap() == vec![Term::from(dul("executesTask"))]
                && g.objects(&r, owl::SOME_VALUES_FROM).unwrap() == vec![Term::from(soma("Reaching"))]
        });
        assert!(restricted, "{} under dul:executesTask some soma:Reaching", c.class);
    }
    // The rules name the properties and classes of the data: soma:involvesArtifact some soma:Cup
    // (not knowrob:objectActedOn, not knowrob:Cup), and KnowRob 2's classes where SOMA has none.
    let has = |p: &NamedNode, c: &NamedNode| {
        kb.sparql_select(&format!(
            "SELECT ?r WHERE {{ ?r <{}> <{}> ; <{}> <{}> }}",
            owl::ON_PROPERTY.as_str(),
            p.as_str(),
            owl::SOME_VALUES_FROM.as_str(),
            c.as_str()
        ))
        .unwrap()
        .rows
        .len()
    };
    let rules = kb.rules(&m).unwrap();
    let values: BTreeMap<String, String> =
        rules.iter().flat_map(|r| r.conditions.iter().cloned()).collect::<Vec<_>>().into_iter().collect();
    assert!(rules.iter().any(|r| r.conditions.iter().any(|(o, v)| o == "involvesArtifact" && v == "Cup")), "{rules:?}");
    assert!(has(&soma("involvesArtifact"), &soma("Cup")) > 0);
    assert_eq!(has(&soma("involvesArtifact"), &nn("http://ias.cs.tum.edu/kb/knowrob.owl#Cup")), 0);
    if let Some(v) = values.get("involvesEffector") {
        assert!(has(&soma("involvesEffector"), &nn(&format!("{KNOWROB2}{v}"))) > 0, "{v}");
    }
}

#[test]
fn a_prediction_names_the_data_s_classes() {
    let segs = reaching();
    let kb = soma_kb(&segs);
    let p = inst("somaPrediction");
    let am = |l: &str| nn(&format!("http://ias.cs.tum.edu/kb/actionmodel.owl#{l}"));
    kb.assert_all(&[
        t(p.clone(), &rdf::TYPE.into_owned(), am("Prediction")),
        t(p.clone(), &am("byActionmodel"), inst("somaModel")),
        t(p.clone(), &am("forAction"), inst("soma_action_0")),
    ])
    .unwrap();
    let sit = kb.objects(&p.clone().into(), am("toSituation").as_ref()).unwrap();
    let [Term::NamedNode(sit)] = sit.as_slice() else { panic!("{sit:?}") };
    for o in kb.objects(&sit.clone().into(), soma("involvesEffector").as_ref()).unwrap() {
        let Term::NamedNode(c) = o else { panic!("{o}") };
        assert!(c.as_str().starts_with(KNOWROB2), "{c}: the class of the training data's hands");
    }
}

#[test]
fn values_that_name_no_class_are_literals_and_the_saved_file_has_an_rdf_xml_form() {
    let mut s = reaching().remove(0);
    s.observables.insert("trial".into(), "5".into());
    s.observables.insert("note".into(), "lower case".into());
    let kb = Kb::memory().unwrap();
    kb.assert_segments(&[s]).unwrap();
    let trial = nn("http://ias.cs.tum.edu/kb/knowrob.owl#trial");
    let vals: Vec<Term> = kb.triples(None, Some(&trial), None).unwrap().into_iter().map(|t| t.object).collect();
    assert_eq!(vals, vec![Term::from(Literal::new_simple_literal("5"))]);
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("kb.owl");
    let n = kb.save(&f).unwrap();
    let xml = std::fs::read_to_string(&f).unwrap();
    assert!(!xml.contains("oxprefix:"), "an element with no local name");
    let again = Kb::memory().unwrap();
    assert_eq!(again.load(&f).unwrap(), n);
}
