//! The seam to the GrAM work (`gram::learn`, `kb::owl::model_triples`, `kb::literal`): every use
//! of the learner, the OWL writer and the trajectory literal goes through this file, so that the
//! knowledge base builds and is tested before those land, and wiring them is local to here.
//!
//! The learner is `gram::learn`. Until `kb::owl` and `kb::literal` land, the stand-ins below are
//! used: a trajectory literal of `x y z` triples separated by `;`, and a minimal OWL rendering of
//! the learned clusters and rules.

use oxigraph::model::{BlankNode, Literal, NamedNode, NamedOrBlankNode, Term, Triple};

use super::names::{in_ns, sanitize_local};
use super::vocab::{howmodels, knowrob, owl, rdf, rdfs, xsd};
use crate::cluster::ClusterModel;
use crate::error::{Error, Result};
use crate::gram::{Instance, LearnParams, Spec};
use crate::trajectory::Point;

/// The lexical form of a trajectory literal (datatype [`howmodels::TRAJECTORY`]).
pub fn format_trajectory(points: &[Point]) -> String {
    let mut s = String::with_capacity(points.len() * 30);
    for (i, p) in points.iter().enumerate() {
        if i > 0 {
            s.push(';');
        }
        s.push_str(&format!("{} {} {}", p[0], p[1], p[2]));
    }
    s
}

/// Parses [`format_trajectory`]'s output.
pub fn parse_trajectory(lex: &str) -> Result<Vec<Point>> {
    let mut pts = Vec::new();
    for (i, part) in lex.split(';').enumerate() {
        let c: Vec<f64> = part
            .split_whitespace()
            .map(|x| x.parse::<f64>().map_err(|e| Error::Kb(format!("trajectory literal, point {i}: {x:?}: {e}"))))
            .collect::<Result<_>>()?;
        if c.len() != 3 || c.iter().any(|v| !v.is_finite()) {
            return Err(Error::Kb(format!("trajectory literal, point {i}: expected 3 finite numbers, got {part:?}")));
        }
        pts.push([c[0], c[1], c[2]]);
    }
    Ok(pts)
}

/// A trajectory as a typed literal.
pub fn trajectory_literal(points: &[Point]) -> Literal {
    Literal::new_typed_literal(format_trajectory(points), NamedNode::new_unchecked(howmodels::TRAJECTORY))
}

/// The extensional action model the knowledge base keeps: the GrAM learner's.
pub type Learned = crate::gram::ActionModel;

/// Learns the extensional model with the GrAM learner (default [`LearnParams`]).
pub fn learn(instances: &[Instance], spec: &Spec, params: &LearnParams) -> Result<Learned> {
    if instances.is_empty() {
        return Err(Error::Model(format!("{}: no training instances", spec.name)));
    }
    crate::gram::learn(instances, spec, params)
}

/// A stored model's JSON back.
pub fn learned_from_json(text: &str) -> Result<Learned> {
    Learned::from_json(text, "stored action model (howmodels:actionModelJson)")
}

/// The IRI of cluster `id`'s class of model `model` (an IRI).
pub fn cluster_iri(model: &str, id: usize) -> NamedNode {
    NamedNode::new_unchecked(format!("{model}_Cluster{id}"))
}

/// The learned OWL classes: one class per leaf cluster (subclass of
/// `howmodels:TrajectoryCluster`, with its id), one class per rule (a subclass of the action
/// class with `someValuesFrom` restrictions on its conditions), linked to its cluster by
/// `rdfs:subClassOf [owl:onProperty howmodels:trajectory; owl:someValuesFrom Cluster]`.
pub fn model_triples(model: &NamedNode, spec: &Spec, learned: &Learned, clusters: &ClusterModel, action_class: &NamedNode) -> Vec<Triple> {
    let t = |s: NamedOrBlankNode, p: &str, o: Term| Triple::new(s, NamedNode::new_unchecked(p), o);
    let mut out = Vec::new();
    for leaf in clusters.root.leaves() {
        let Some(id) = leaf.cluster_id else { continue };
        let c = cluster_iri(model.as_str(), id);
        out.push(t(c.clone().into(), rdf::TYPE, NamedNode::new_unchecked(owl::CLASS).into()));
        out.push(t(c.clone().into(), rdfs::SUB_CLASS_OF, NamedNode::new_unchecked(howmodels::TRAJECTORY_CLUSTER).into()));
        out.push(t(c.clone().into(), howmodels::CLUSTER_ID, Literal::new_typed_literal(id.to_string(), NamedNode::new_unchecked(xsd::INTEGER)).into()));
        out.push(t(c.clone().into(), rdfs::LABEL, Literal::new_simple_literal(format!("{} cluster {id}", spec.name)).into()));
        out.push(t(model.clone().into(), howmodels::HAS_CLUSTER, c.into()));
    }
    for (i, r) in learned.rules.iter().enumerate() {
        let rc = NamedNode::new_unchecked(format!("{}_Rule{i}", model.as_str()));
        out.push(t(rc.clone().into(), rdf::TYPE, NamedNode::new_unchecked(owl::CLASS).into()));
        out.push(t(rc.clone().into(), rdfs::SUB_CLASS_OF, action_class.clone().into()));
        let label = r.conditions.iter().map(|(o, v)| format!("{o}={v}")).collect::<Vec<_>>().join(", ");
        out.push(t(rc.clone().into(), rdfs::LABEL, Literal::new_simple_literal(format!("{} rule {i}: {label} -> {}", spec.name, r.cluster)).into()));
        for (o, v) in &r.conditions {
            let (Ok(p), Ok(c)) = (in_ns(knowrob::NS, &sanitize_local(o)), in_ns(knowrob::NS, &sanitize_local(v))) else { continue };
            let b: NamedOrBlankNode = BlankNode::default().into();
            out.push(t(b.clone(), rdf::TYPE, NamedNode::new_unchecked(owl::RESTRICTION).into()));
            out.push(t(b.clone(), owl::ON_PROPERTY, p.into()));
            out.push(t(b.clone(), owl::SOME_VALUES_FROM, c.into()));
            out.push(t(rc.clone().into(), rdfs::SUB_CLASS_OF, b.into()));
        }
        let b: NamedOrBlankNode = BlankNode::default().into();
        out.push(t(b.clone(), rdf::TYPE, NamedNode::new_unchecked(owl::RESTRICTION).into()));
        out.push(t(b.clone(), owl::ON_PROPERTY, NamedNode::new_unchecked(howmodels::TRAJECTORY).into()));
        out.push(t(b.clone(), owl::SOME_VALUES_FROM, cluster_iri(model.as_str(), r.cluster).into()));
        out.push(t(rc.into(), rdfs::SUB_CLASS_OF, b.into()));
    }
    out
}
