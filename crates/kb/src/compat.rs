//! The seam to the GrAM work (`gram::learn`, `kb::owl::model_triples`, `kb::literal`): every use
//! of the learner, the OWL writer and the trajectory literal goes through this file, so that the
//! knowledge base builds and is tested before those land, and wiring them is local to here.
//!
//! The learner is `gram::learn`, the OWL form and the trajectory literal are `kb::owl`'s.

use std::collections::HashMap;

use oxigraph::model::{BlankNode, Literal, NamedNode, NamedOrBlankNode, Term, Triple};

use super::names::local_name;
use super::vocab::{actionmodel, howmodels, rdfs};
use howmodels_core::cluster::ClusterModel;
use crate::error::{Error, Result};
use howmodels_core::gram::{Instance, LearnParams, Spec};
use howmodels_core::trajectory::Point;

/// The lexical form of a trajectory literal (datatype [`howmodels::TRAJECTORY`]): `kb::owl`'s.
pub fn format_trajectory(points: &[Point]) -> String {
    super::owl::format_trajectory(points)
}

/// Parses [`format_trajectory`]'s output.
pub fn parse_trajectory(lex: &str) -> Result<Vec<Point>> {
    super::owl::parse_trajectory(lex)
}

/// A trajectory as a typed literal.
pub fn trajectory_literal(points: &[Point]) -> Literal {
    Literal::new_typed_literal(format_trajectory(points), NamedNode::new_unchecked(howmodels::TRAJECTORY))
}

/// The extensional action model the knowledge base keeps: the GrAM learner's.
pub type Learned = howmodels_core::gram::ActionModel;

/// Learns the extensional model with the GrAM learner (default [`LearnParams`]).
pub fn learn(instances: &[Instance], spec: &Spec, params: &LearnParams) -> Result<Learned> {
    if instances.is_empty() {
        return Err(Error::model(&spec.name, "no training instances"));
    }
    Ok(howmodels_core::gram::learn(instances, spec, params)?)
}

/// A stored model's JSON back.
pub fn learned_from_json(text: &str) -> Result<Learned> {
    Ok(howmodels_io::model::action_model_from_json(text, "stored action model (howmodels:actionModelJson)")?)
}

/// The IRI of cluster `id`'s class of the model individual `model` (`kb::owl`'s naming, by the
/// model's local name: `hm:reachTrajModel_Cluster3`).
pub fn cluster_iri(model: &NamedNode, id: usize) -> NamedNode {
    NamedNode::new_unchecked(super::owl::cluster_class_iri(local_name(model.as_str()), id))
}

/// The learned OWL classes (`kb::owl::model_triples`), fitted into a store that holds the
/// user's own model individual:
/// - `kb::owl`'s model individual (`hm:<name>`) is the store's `model` (e.g.
///   `inst:reachTrajModel`), and its `forAction` / `observable` / `predictable` triples are
///   dropped, since the user's spec says those (the spec's `forAction` is a restriction, not
///   the class `kb::owl` would name);
/// - blank nodes are renamed to fresh ones, so that two models (or two learnings) never share
///   one;
/// - each cluster class is also an `rdfs:subClassOf howmodels:TrajectoryCluster`.
///
/// KnowRob terms are in the namespace `knowrob` (the knowledge base's).
pub fn model_triples(model: &NamedNode, spec: &Spec, learned: &Learned, clusters: &ClusterModel, knowrob: &'static str) -> Vec<Triple> {
    let theirs = super::owl::model_iri(&spec.name);
    let mut blanks: HashMap<String, BlankNode> = HashMap::new();
    let mut subject = |s: NamedOrBlankNode| -> NamedOrBlankNode {
        match s {
            NamedOrBlankNode::NamedNode(n) if n.as_str() == theirs => model.clone().into(),
            NamedOrBlankNode::BlankNode(b) => blanks.entry(b.as_str().to_string()).or_default().clone().into(),
            other => other,
        }
    };
    let dropped = [actionmodel::FOR_ACTION, actionmodel::OBSERVABLE, actionmodel::PREDICTABLE];
    let mut out = Vec::new();
    for t in super::owl::model_triples_in(spec, learned, clusters, knowrob) {
        let s = subject(t.subject);
        if s == NamedOrBlankNode::from(model.clone()) && dropped.contains(&t.predicate.as_str()) {
            continue;
        }
        let o: Term = match t.object {
            Term::NamedNode(n) if n.as_str() == theirs => model.clone().into(),
            Term::BlankNode(b) => match subject(b.into()) {
                NamedOrBlankNode::BlankNode(b) => b.into(),
                NamedOrBlankNode::NamedNode(n) => n.into(),
            },
            other => other,
        };
        out.push(Triple::new(s, t.predicate, o));
    }
    for leaf in clusters.root.leaves() {
        if let Some(id) = leaf.cluster_id {
            out.push(Triple::new(
                cluster_iri(model, id),
                NamedNode::new_unchecked(rdfs::SUB_CLASS_OF),
                NamedNode::new_unchecked(howmodels::TRAJECTORY_CLUSTER),
            ));
        }
    }
    out
}
