//! A learned action model as OWL (paper V: "equivalent to a sub-class definition in
//! Description Logic").
//!
//! For a model `M` (e.g. `reachTrajModel`) learned for action class `A` (e.g. `knowrob:Reaching`)
//! [`model_triples`] gives, in OWL 2 DL:
//!
//! - an `owl:Ontology` header `http://howmodels.org/ontology/M.owl`;
//! - per cluster `k` of the cluster model, the class `hm:M_Clusterk` with `rdfs:subClassOf A`,
//!   and, when rules predict `k`, `owl:equivalentClass` the union (`owl:unionOf`, or the single
//!   expression for one rule) over those rules of `A ⊓ R1 ⊓ ... ⊓ Rn` (`owl:intersectionOf`),
//!   where a condition `p = v` is the restriction
//!   - `∃p.V` (`owl:someValuesFrom`) when `v` names a class (see [`is_class_name`]),
//!   - `p ∋ "v"` (`owl:hasValue`) for a literal value,
//!   - `≤0 p` (`owl:maxCardinality 0`) for the value [`UNKNOWN`] (no value known);
//!
//!   a rule without conditions is `A` itself. So a reasoner classifies a new action individual
//!   of class `A` into the cluster class from its context alone (`Reaching_12 objectActedOn
//!   cup_3`, `cup_3 a Cup`). Literal values are plain (`xsd:string`) literals of the value's
//!   text. Under the open-world assumption `≤0 p` is inferred only for an individual stated to
//!   have no `p` (a closed-world reader, like the learner's own `select`, takes absence as it);
//! - per rule `j` of cluster `k` a named class `hm:M_Clusterk_Rulej`, `rdfs:subClassOf` the
//!   cluster class, `owl:equivalentClass` the rule's own intersection, with its `hm:support`
//!   and `hm:confidence` (OWL 2 DL does not allow annotating the anonymous expressions);
//! - facts about the learned classes, so that a reader that answers only declared object and
//!   datatype properties (KnowRob 2's backends) sees which clusters a model has: `hm:ofModel`
//!   (a cluster or rule class -> its model individual) and `hm:hasCluster` (the model -> each
//!   cluster class), declared `owl:ObjectProperty`; `hm:clusterId`, `hm:support` and
//!   `hm:confidence`, declared `owl:DatatypeProperty` (the class punned as an individual, which
//!   OWL 2 DL allows); and, as an annotation (`owl:AnnotationProperty`), the predictable
//!   (`hm:trajectory-Mean`): the cluster's mean trajectory as a literal of datatype
//!   [`TRAJECTORY`] (see [`format_trajectory`]), a datatype no OWL reasoner needs to know, and, for a model learned
//!   with primitives, `hm:movementPrimitive`: the cluster's ProMP as a literal of datatype
//!   [`PROMP`] (`Promp::to_literal`, docs/promp.md), read back by [`parse_promp`];
//! - the model individual `hm:M`, typed `actionmodel:ActionModel`, with
//!   `actionmodel:forAction A`, its `actionmodel:observable`s, `actionmodel:predictable`, and
//!   `hm:hasCluster` for each cluster class;
//! - declarations: `owl:Class` for every class used, `owl:ObjectProperty` /
//!   `owl:DatatypeProperty` for the observables, `rdfs:Datatype` for [`TRAJECTORY`] (and
//!   [`PROMP`] with primitives).
//!
//! Names: observables, values and the action class are local names in the KnowRob namespace
//! ([`knowrob::NS`], the paper's; [`model_triples_in`] takes the other,
//! `http://knowrob.org/kb/knowrob.owl#`) unless they are full IRIs (contain `://`), which are
//! kept as they are, or unless [`ModelTerms`] names them: a knowledge base writes its model with
//! the IRIs of its spec and data ([`learned_triples`]: the action class, the observables'
//! properties, the classes the values came from), and with the restriction of a
//! `someValuesFrom` training set (SOMA's `dul:executesTask some soma:Reaching`) as a further
//! superclass of every cluster class and a further conjunct of every rule. An
//! observable is an object property when all its observed values are class names, otherwise a
//! datatype property whose values are all literals. Blank nodes are numbered in order of
//! creation, so the same model gives the same triples.
//!
//! # The trajectory literal
//!
//! Datatype `http://howmodels.org/ontology/howmodels.owl#trajectory`. Lexical form: points
//! separated by commas, the three coordinates of a point by white space:
//! `x y z, x y z, ...` (e.g. `"0.1 -2 3.5, 0 0 0"`), each number in the shortest form that reads
//! back to the same `f64` (exponent notation for very large or small magnitudes). White space
//! around numbers and commas is free; the empty string is the empty trajectory; non-finite
//! numbers are not allowed. [`format_trajectory`] and [`parse_trajectory`] are the one
//! formatter and parser of it.

use std::collections::{BTreeMap, BTreeSet};
use std::io::Write;

use oxigraph::io::RdfFormat;
use oxigraph::model::{BlankNode, Literal, NamedNode, NamedNodeRef, Term, Triple};

use crate::error::{Error, Result};
use crate::vocab::{actionmodel, howmodels, knowrob, owl, rdf, rdfs, xsd};
use howmodels_core::cluster::ClusterModel;
use howmodels_core::gram::{ActionModel, Rule, Spec, UNKNOWN};
use howmodels_core::promp::Promp;
use howmodels_core::trajectory::Point;

/// Datatype of the trajectory literal.
pub const TRAJECTORY: NamedNodeRef<'static> = howmodels::TRAJECTORY;
/// Datatype of the movement-primitive literal.
pub const PROMP: NamedNodeRef<'static> = howmodels::PROMP;
/// Annotation: a cluster class's movement primitive (a [`PROMP`] literal).
pub const MOVEMENT_PRIMITIVE: NamedNodeRef<'static> = howmodels::MOVEMENT_PRIMITIVE;
/// Annotation: a cluster class's cluster id (`xsd:integer`).
pub const CLUSTER_ID: NamedNodeRef<'static> =
    NamedNodeRef::new_unchecked("http://howmodels.org/ontology/howmodels.owl#clusterId");
/// Annotation: the model individual a cluster or rule class belongs to.
pub const OF_MODEL: NamedNodeRef<'static> =
    NamedNodeRef::new_unchecked("http://howmodels.org/ontology/howmodels.owl#ofModel");
/// Annotation: from the model individual to each of its cluster classes.
pub const HAS_CLUSTER: NamedNodeRef<'static> =
    NamedNodeRef::new_unchecked("http://howmodels.org/ontology/howmodels.owl#hasCluster");
/// Annotation: training instances a rule covers (`xsd:integer`).
pub const SUPPORT: NamedNodeRef<'static> =
    NamedNodeRef::new_unchecked("http://howmodels.org/ontology/howmodels.owl#support");
/// Annotation: share of them in the rule's cluster (`xsd:double`).
pub const CONFIDENCE: NamedNodeRef<'static> =
    NamedNodeRef::new_unchecked("http://howmodels.org/ontology/howmodels.owl#confidence");
/// `rdfs:Datatype`.
const RDFS_DATATYPE: NamedNodeRef<'static> =
    NamedNodeRef::new_unchecked("http://www.w3.org/2000/01/rdf-schema#Datatype");
/// `owl:maxCardinality`.
const MAX_CARDINALITY: NamedNodeRef<'static> =
    NamedNodeRef::new_unchecked("http://www.w3.org/2002/07/owl#maxCardinality");
/// `xsd:nonNegativeInteger`.
const NON_NEGATIVE_INTEGER: NamedNodeRef<'static> =
    NamedNodeRef::new_unchecked("http://www.w3.org/2001/XMLSchema#nonNegativeInteger");

/// The IRI of the ontology holding model `name`.
pub fn ontology_iri(name: &str) -> String {
    format!("http://howmodels.org/ontology/{}.owl", encode_local(name))
}

/// The model individual's IRI (`hm:name`).
pub fn model_iri(name: &str) -> String {
    format!("{}{}", howmodels::NS, encode_local(name))
}

/// The IRI of cluster `k`'s class (`hm:name_Clusterk`).
pub fn cluster_class_iri(name: &str, k: usize) -> String {
    format!("{}{}_Cluster{k}", howmodels::NS, encode_local(name))
}

/// The IRI of rule `j` (from 1) of cluster `k` (`hm:name_Clusterk_Rulej`).
pub fn rule_class_iri(name: &str, k: usize, j: usize) -> String {
    format!("{}{}_Cluster{k}_Rule{j}", howmodels::NS, encode_local(name))
}

/// A term name as an IRI: kept when it is one (contains `://`), else a local name in `ns`.
pub fn term_iri(ns: &str, name: &str) -> String {
    if name.contains("://") {
        name.to_string()
    } else {
        format!("{ns}{}", encode_local(name))
    }
}

/// True when a value names a class: a full IRI, or a local name starting with an upper-case
/// ASCII letter and made of ASCII letters, digits, `_`, `-` and `.` (KnowRob's `Cup`,
/// `LeftHand`, `Drawer-Kitchen`). Everything else (numbers, lower-case words, text with spaces)
/// is a literal.
pub fn is_class_name(value: &str) -> bool {
    if value.contains("://") {
        return NamedNode::new(value).is_ok();
    }
    let mut chars = value.chars();
    matches!(chars.next(), Some(c) if c.is_ascii_uppercase())
        && chars.all(|c| c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.'))
}

/// Percent-encodes what cannot stand in a local name (anything but ASCII letters, digits and
/// `_-.`), so that every generated IRI is valid.
fn encode_local(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for b in s.bytes() {
        if b.is_ascii_alphanumeric() || matches!(b, b'_' | b'-' | b'.') {
            out.push(b as char);
        } else {
            out.push_str(&format!("%{b:02X}"));
        }
    }
    out
}

/// Formats a trajectory literal (see the module documentation).
pub fn format_trajectory(points: &[Point]) -> String {
    let num = |v: f64| {
        let a = v.abs();
        if a != 0.0 && !(1e-6..1e16).contains(&a) {
            format!("{v:e}")
        } else {
            format!("{v}")
        }
    };
    points.iter().map(|p| format!("{} {} {}", num(p[0]), num(p[1]), num(p[2]))).collect::<Vec<_>>().join(", ")
}

/// Parses a trajectory literal (see the module documentation); errors name the point and the
/// text at fault.
pub fn parse_trajectory(text: &str) -> Result<Vec<Point>> {
    if text.trim().is_empty() {
        return Ok(Vec::new());
    }
    text.split(',')
        .enumerate()
        .map(|(i, part)| {
            let err = |m: String| Error::name(format!("trajectory literal: point {}: {m}", i + 1));
            let nums: Vec<&str> = part.split_whitespace().collect();
            if nums.len() != 3 {
                return Err(err(format!("`{}` has {} numbers, expected 3", part.trim(), nums.len())));
            }
            let mut p = [0.0; 3];
            for (c, s) in nums.iter().enumerate() {
                let v: f64 = s.parse().map_err(|_| err(format!("`{s}` is not a number")))?;
                if !v.is_finite() {
                    return Err(err(format!("`{s}` is not finite")));
                }
                p[c] = v;
            }
            Ok(p)
        })
        .collect()
}

fn nn(iri: &str) -> NamedNode {
    NamedNode::new_unchecked(iri)
}

/// How an observable's values are written.
#[derive(Clone, Copy, PartialEq)]
enum Kind {
    Object,
    Data,
}

/// The IRIs a model is written with, where they are not local names in the KnowRob namespace
/// (see the module doc). The default names nothing: everything in the KnowRob namespace.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ModelTerms {
    /// The action class (cluster classes are its subclasses).
    pub action: Option<NamedNode>,
    /// `(P, C)`: the training set's restriction `P some C`, a further superclass of the cluster
    /// classes and conjunct of the rules.
    pub restriction: Option<(NamedNode, NamedNode)>,
    /// Observable local name -> its property.
    pub properties: BTreeMap<String, NamedNode>,
    /// (observable local name, value local name) -> the value's class.
    pub values: BTreeMap<(String, String), NamedNode>,
}

/// Where the learned classes are written, and so how the model individual is named.
#[derive(Clone, Copy, Debug)]
enum Target<'a> {
    /// A stand-alone ontology: the model individual `hm:<name>` with its spec (`forAction`,
    /// `observable`, `predictable`); blank nodes `_:b1`, `_:b2`, ... (stable files).
    File,
    /// A knowledge base holding the user's own model individual: its spec is the user's
    /// triples, so only the learned classes are written, about that individual; blank nodes are
    /// fresh (two models, or two learnings, never share one), and each cluster class is also a
    /// `howmodels:TrajectoryCluster`.
    Store(&'a NamedNode),
}

struct Builder<'t> {
    out: Vec<Triple>,
    blanks: usize,
    /// The KnowRob namespace of values.
    knowrob: &'static str,
    /// The IRIs named otherwise.
    terms: &'t ModelTerms,
    /// Fresh blank nodes (a store) rather than numbered ones (a file).
    fresh_blanks: bool,
}

impl Builder<'_> {
    fn add(&mut self, s: impl Into<oxigraph::model::NamedOrBlankNode>, p: NamedNodeRef<'_>, o: impl Into<Term>) {
        self.out.push(Triple::new(s, p.into_owned(), o));
    }

    fn blank(&mut self) -> BlankNode {
        if self.fresh_blanks {
            return BlankNode::default();
        }
        self.blanks += 1;
        BlankNode::new_unchecked(format!("b{}", self.blanks))
    }

    /// An RDF list (rdf:first / rdf:rest / rdf:nil) of the items.
    fn list(&mut self, items: Vec<Term>) -> Term {
        let mut head: Term = rdf::NIL.into_owned().into();
        let nodes: Vec<BlankNode> = items.iter().map(|_| self.blank()).collect();
        for (node, item) in nodes.iter().zip(items).rev() {
            self.add(node.clone(), rdf::FIRST, item);
            self.add(node.clone(), rdf::REST, head);
            head = node.clone().into();
        }
        head
    }

    /// The class of value `value` of observable `observable`.
    fn value_class(&self, observable: &str, value: &str) -> NamedNode {
        self.terms
            .values
            .get(&(observable.to_string(), value.to_string()))
            .cloned()
            .unwrap_or_else(|| nn(&term_iri(self.knowrob, value)))
    }

    /// `P some C`, a fresh node each time (OWL 2 does not share the blank nodes of class
    /// expressions).
    fn some_values_from(&mut self, property: &NamedNode, class: &NamedNode) -> Term {
        let r = self.blank();
        self.add(r.clone(), rdf::TYPE, owl::RESTRICTION.into_owned());
        self.add(r.clone(), owl::ON_PROPERTY, property.clone());
        self.add(r.clone(), owl::SOME_VALUES_FROM, class.clone());
        r.into()
    }

    fn restriction(&mut self, observable: &str, property: &NamedNode, value: &str, kind: Kind) -> Term {
        if value != UNKNOWN && kind == Kind::Object {
            let c = self.value_class(observable, value);
            return self.some_values_from(property, &c);
        }
        let r = self.blank();
        self.add(r.clone(), rdf::TYPE, owl::RESTRICTION.into_owned());
        self.add(r.clone(), owl::ON_PROPERTY, property.clone());
        if value == UNKNOWN {
            self.add(r.clone(), MAX_CARDINALITY, Literal::new_typed_literal("0", NON_NEGATIVE_INTEGER.into_owned()));
        } else {
            self.add(r.clone(), owl::HAS_VALUE, Literal::new_simple_literal(value));
        }
        r.into()
    }

    /// `A ⊓ R1 ⊓ ... ⊓ Rn` of a rule (with the training set's restriction after `A`), or `A`
    /// for a rule without conditions (and without that restriction).
    fn rule_expression(&mut self, action: &NamedNode, rule: &Rule, props: &[(String, NamedNode, Kind)]) -> Term {
        let training = self.terms.restriction.clone();
        if rule.conditions.is_empty() && training.is_none() {
            return action.clone().into();
        }
        let mut members: Vec<Term> = vec![action.clone().into()];
        if let Some((p, c)) = &training {
            members.push(self.some_values_from(p, c));
        }
        for (o, v) in &rule.conditions {
            let (_, p, kind) = props.iter().find(|(name, _, _)| name == o).expect("rule conditions name observables");
            members.push(self.restriction(o, p, v, *kind));
        }
        let c = self.blank();
        self.add(c.clone(), rdf::TYPE, owl::CLASS.into_owned());
        let list = self.list(members);
        self.add(c.clone(), owl::INTERSECTION_OF, list);
        c.into()
    }
}

/// The OWL form of a learned model (see the module documentation). `spec` names the model,
/// its action class and observables; `model` gives the rules; `clusters` the cluster classes
/// and their mean trajectories.
pub fn model_triples(spec: &Spec, model: &ActionModel, clusters: &ClusterModel) -> Vec<Triple> {
    model_triples_in(spec, model, clusters, knowrob::NS)
}

/// [`model_triples`] with the KnowRob terms in the namespace `knowrob` (one of
/// [`super::vocab::KNOWROB_NAMESPACES`]).
pub fn model_triples_in(
    spec: &Spec,
    model: &ActionModel,
    clusters: &ClusterModel,
    knowrob: &'static str,
) -> Vec<Triple> {
    build(spec, model, clusters, knowrob, &ModelTerms::default(), Target::File)
}

/// The learned classes of a model as a knowledge base keeps them: about the store's own model
/// individual `individual` (whose spec, `forAction` / `observable` / `predictable`, is the
/// user's and not written again), with fresh blank nodes, every cluster class also an
/// `rdfs:subClassOf howmodels:TrajectoryCluster`, and the IRIs of `terms` (the spec's and the
/// data's). The cluster classes are named by the spec's name, which is the individual's local
/// name ([`cluster_class`]).
pub fn learned_triples(
    individual: &NamedNode,
    spec: &Spec,
    model: &ActionModel,
    clusters: &ClusterModel,
    knowrob: &'static str,
    terms: &ModelTerms,
) -> Vec<Triple> {
    build(spec, model, clusters, knowrob, terms, Target::Store(individual))
}

/// The class of cluster `k` of the model individual `model`, named by its local name
/// (`hm:reachTrajModel_Cluster3` for `inst:reachTrajModel`).
pub fn cluster_class(model: &NamedNode, k: usize) -> NamedNode {
    nn(&cluster_class_iri(crate::names::local_name(model.as_str()), k))
}

/// A primitive as a typed literal (datatype [`PROMP`], `Promp::to_literal`).
pub fn promp_literal(p: &Promp) -> Literal {
    Literal::new_typed_literal(p.to_literal(), PROMP.into_owned())
}

/// Reads a [`PROMP`] literal's lexical form back (`Promp::from_literal`: exact, its lengths and
/// positive definiteness checked); `what` (the cluster class) names it in the error.
pub fn parse_promp(text: &str, what: &str) -> Result<Promp> {
    Promp::from_literal(text).map_err(|e| Error::model(what, e.to_string()))
}

/// A trajectory as a typed literal (datatype `howmodels:Trajectory`, [`format_trajectory`]).
pub fn trajectory_literal(points: &[Point]) -> Literal {
    Literal::new_typed_literal(format_trajectory(points), TRAJECTORY.into_owned())
}

fn build(
    spec: &Spec,
    model: &ActionModel,
    clusters: &ClusterModel,
    knowrob: &'static str,
    terms: &ModelTerms,
    target: Target<'_>,
) -> Vec<Triple> {
    let mut b =
        Builder { out: Vec::new(), blanks: 0, knowrob, terms, fresh_blanks: matches!(target, Target::Store(_)) };
    let action = terms.action.clone().unwrap_or_else(|| nn(&term_iri(knowrob, &spec.action)));
    let model_node = match target {
        Target::File => nn(&model_iri(&spec.name)),
        Target::Store(n) => n.clone(),
    };
    let mut classes: BTreeSet<String> =
        BTreeSet::from([action.as_str().to_string(), actionmodel::ACTION_MODEL.as_str().to_string()]);
    if let Some((_, c)) = &terms.restriction {
        classes.insert(c.as_str().to_string());
    }
    // The spec's observables, and any other that the model's rules use.
    let mut observables: Vec<&String> = spec.observables.iter().collect();
    for o in model.rules.iter().flat_map(|r| r.conditions.iter().map(|(o, _)| o)) {
        if !observables.contains(&o) {
            observables.push(o);
        }
    }
    let props: Vec<(String, NamedNode, Kind)> = observables
        .into_iter()
        .map(|o| {
            let values = model.domains.get(o).map(Vec::as_slice).unwrap_or(&[]);
            let kind = if values.iter().all(|v| v == UNKNOWN || is_class_name(v)) { Kind::Object } else { Kind::Data };
            if kind == Kind::Object {
                classes.extend(values.iter().filter(|v| *v != UNKNOWN).map(|v| b.value_class(o, v).into_string()));
            }
            let p = terms.properties.get(o).cloned().unwrap_or_else(|| nn(&term_iri(knowrob, o)));
            (o.clone(), p, kind)
        })
        .collect();
    let predictable = nn(&term_iri(howmodels::NS, &spec.predictable));

    // The model individual.
    b.add(model_node.clone(), rdf::TYPE, actionmodel::ACTION_MODEL.into_owned());
    b.add(model_node.clone(), rdf::TYPE, owl::NAMED_INDIVIDUAL.into_owned());
    b.add(model_node.clone(), rdfs::LABEL, Literal::new_simple_literal(&spec.name));
    if let Target::File = target {
        b.add(model_node.clone(), actionmodel::FOR_ACTION, action.clone());
        for (_, p, _) in &props {
            b.add(model_node.clone(), actionmodel::OBSERVABLE, p.clone());
        }
        b.add(model_node.clone(), actionmodel::PREDICTABLE, predictable.clone());
    }
    let ids: Vec<usize> = clusters.root.leaves().iter().filter_map(|l| l.cluster_id).collect();
    for &k in &ids {
        b.add(model_node.clone(), HAS_CLUSTER, nn(&cluster_class_iri(&spec.name, k)));
    }

    for leaf in clusters.root.leaves() {
        let Some(k) = leaf.cluster_id else { continue };
        let class = nn(&cluster_class_iri(&spec.name, k));
        classes.insert(class.as_str().to_string());
        b.add(class.clone(), rdfs::SUB_CLASS_OF, action.clone());
        if let Some((p, c)) = &terms.restriction {
            let r = b.some_values_from(p, c);
            b.add(class.clone(), rdfs::SUB_CLASS_OF, r);
        }
        if let Target::Store(_) = target {
            b.add(class.clone(), rdfs::SUB_CLASS_OF, howmodels::TRAJECTORY_CLUSTER.into_owned());
        }
        b.add(class.clone(), rdfs::LABEL, Literal::new_simple_literal(format!("{} cluster {k}", spec.name)));
        b.add(class.clone(), CLUSTER_ID, Literal::new_typed_literal(k.to_string(), xsd::INTEGER.into_owned()));
        b.add(class.clone(), OF_MODEL, model_node.clone());
        b.add(
            class.clone(),
            predictable.as_ref(),
            Literal::new_typed_literal(format_trajectory(&leaf.centroid_points), TRAJECTORY.into_owned()),
        );
        if let Some(p) = clusters.promp(k) {
            b.add(class.clone(), MOVEMENT_PRIMITIVE, promp_literal(p));
        }
        let rules: Vec<&Rule> = model.rules.iter().filter(|r| r.cluster == k).collect();
        let exprs: Vec<Term> = rules.iter().map(|r| b.rule_expression(&action, r, &props)).collect();
        match exprs.len() {
            0 => {}
            1 => b.add(class.clone(), owl::EQUIVALENT_CLASS, exprs.into_iter().next().expect("one")),
            _ => {
                let u = b.blank();
                b.add(u.clone(), rdf::TYPE, owl::CLASS.into_owned());
                let list = b.list(exprs);
                b.add(u.clone(), owl::UNION_OF, list);
                b.add(class.clone(), owl::EQUIVALENT_CLASS, u);
            }
        }
        for (j, r) in rules.iter().enumerate() {
            let rc = nn(&rule_class_iri(&spec.name, k, j + 1));
            classes.insert(rc.as_str().to_string());
            b.add(rc.clone(), rdfs::SUB_CLASS_OF, class.clone());
            let text = if r.conditions.is_empty() {
                "(always)".to_string()
            } else {
                r.conditions.iter().map(|(o, v)| format!("{o} = {v}")).collect::<Vec<_>>().join(" AND ")
            };
            b.add(rc.clone(), rdfs::LABEL, Literal::new_simple_literal(format!("{text} -> cluster {k}")));
            b.add(rc.clone(), OF_MODEL, model_node.clone());
            b.add(rc.clone(), SUPPORT, Literal::new_typed_literal(r.support.to_string(), xsd::INTEGER.into_owned()));
            b.add(
                rc.clone(),
                CONFIDENCE,
                Literal::new_typed_literal(format!("{}", r.confidence), xsd::DOUBLE.into_owned()),
            );
            if !r.conditions.is_empty() {
                let e = b.rule_expression(&action, r, &props);
                b.add(rc.clone(), owl::EQUIVALENT_CLASS, e);
            }
        }
    }

    // Header and declarations first.
    let body = std::mem::take(&mut b.out);
    let ont = nn(&ontology_iri(&spec.name));
    b.add(ont.clone(), rdf::TYPE, owl::ONTOLOGY.into_owned());
    b.add(
        ont,
        rdfs::COMMENT,
        Literal::new_simple_literal(format!(
            "Extensional action model {} for {} (GrAM, learned by howmodels)",
            spec.name, spec.action
        )),
    );
    for c in &classes {
        b.add(nn(c), rdf::TYPE, owl::CLASS.into_owned());
    }
    for (_, p, kind) in &props {
        b.add(
            p.clone(),
            rdf::TYPE,
            (if *kind == Kind::Object { owl::OBJECT_PROPERTY } else { owl::DATATYPE_PROPERTY }).into_owned(),
        );
    }
    for p in [actionmodel::FOR_ACTION, actionmodel::OBSERVABLE, actionmodel::PREDICTABLE] {
        b.add(p.into_owned(), rdf::TYPE, owl::OBJECT_PROPERTY.into_owned());
    }
    if let Some((p, _)) = &terms.restriction {
        b.add(p.clone(), rdf::TYPE, owl::OBJECT_PROPERTY.into_owned());
    }
    for p in [OF_MODEL, HAS_CLUSTER] {
        b.add(p.into_owned(), rdf::TYPE, owl::OBJECT_PROPERTY.into_owned());
    }
    for p in [CLUSTER_ID, SUPPORT, CONFIDENCE] {
        b.add(p.into_owned(), rdf::TYPE, owl::DATATYPE_PROPERTY.into_owned());
    }
    b.add(predictable.clone(), rdf::TYPE, owl::ANNOTATION_PROPERTY.into_owned());
    b.add(TRAJECTORY.into_owned(), rdf::TYPE, RDFS_DATATYPE.into_owned());
    b.add(
        TRAJECTORY.into_owned(),
        rdfs::COMMENT,
        Literal::new_simple_literal(
            "A trajectory: points separated by commas, the x y z coordinates of a point by white space",
        ),
    );
    if !clusters.promps.is_empty() {
        b.add(MOVEMENT_PRIMITIVE.into_owned(), rdf::TYPE, owl::ANNOTATION_PROPERTY.into_owned());
        b.add(PROMP.into_owned(), rdf::TYPE, RDFS_DATATYPE.into_owned());
        b.add(
            PROMP.into_owned(),
            rdfs::COMMENT,
            Literal::new_simple_literal(
                "A movement primitive (ProMP): promp/1 basis=J noise=V n=N shrinkage=A mean=... cov=...",
            ),
        );
    }
    b.out.extend(body);
    b.out
}

/// Writes triples in `format` with the project's prefixes; `what` names the target in errors.
pub fn write_triples(triples: &[Triple], format: RdfFormat, w: impl Write, what: &str) -> Result<()> {
    let io = |e: std::io::Error| Error::store(what, e);
    let mut w = crate::names::serializer(format)?.for_writer(w);
    for t in triples {
        w.serialize_triple(t).map_err(io)?;
    }
    w.finish().map_err(io)?;
    Ok(())
}

/// The triples as Turtle.
pub fn to_turtle(triples: &[Triple]) -> Result<String> {
    let mut buf = Vec::new();
    write_triples(triples, RdfFormat::Turtle, &mut buf, "Turtle")?;
    String::from_utf8(buf).map_err(|e| Error::store("Turtle", e))
}

/// The triples as RDF/XML.
pub fn to_rdf_xml(triples: &[Triple]) -> Result<String> {
    let mut buf = Vec::new();
    write_triples(triples, RdfFormat::RdfXml, &mut buf, "RDF/XML")?;
    String::from_utf8(buf).map_err(|e| Error::store("RDF/XML", e))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trajectory_literals_round_trip() {
        let pts = vec![[0.1, -2.0, 3.5], [0.0, -0.0, 1e-9], [123456.789, 1e300, -7.25e-7]];
        let s = format_trajectory(&pts);
        assert!(s.starts_with("0.1 -2 3.5, 0 -0 1e-9, "), "{s}");
        assert_eq!(parse_trajectory(&s).unwrap(), pts);
        assert_eq!(parse_trajectory("  1 2 3 ,4 5 6").unwrap(), vec![[1.0, 2.0, 3.0], [4.0, 5.0, 6.0]]);
        assert!(parse_trajectory("").unwrap().is_empty());
        assert_eq!(format_trajectory(&[]), "");
    }

    #[test]
    fn bad_trajectory_literals_name_the_point() {
        let e = parse_trajectory("1 2 3, 4 5").unwrap_err().to_string();
        assert!(e.contains("point 2") && e.contains("expected 3"), "{e}");
        let e = parse_trajectory("1 2 x").unwrap_err().to_string();
        assert!(e.contains("`x` is not a number"), "{e}");
        assert!(parse_trajectory("1 2 inf").is_err());
    }

    #[test]
    fn class_names_and_literals() {
        assert!(is_class_name("Cup") && is_class_name("LeftHand") && is_class_name("Drawer-Kitchen"));
        assert!(is_class_name("http://ias.cs.tum.edu/kb/knowrob.owl#Cup"));
        assert!(!is_class_name("0.5") && !is_class_name("red") && !is_class_name("Big cup") && !is_class_name(""));
        assert_eq!(term_iri(knowrob::NS, "a b"), format!("{}a%20b", knowrob::NS));
    }
}
