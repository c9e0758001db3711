//! Action-model specs in the store: the intensional model read from triples and the training
//! set it names.
//!
//! # The training set
//! `forAction C` (a class): the individuals of C or of any transitive `rdfs:subClassOf` subclass.
//! `forAction R` with `R a owl:Restriction; owl:onProperty P; owl:hasValue V`: the individuals X
//! with `X P V`, and when P is `rdf:type`, the individuals of V's subclasses too.
//! `forAction R` with `R a owl:Restriction; owl:onProperty P; owl:someValuesFrom C`: the
//! individuals X with `X P Y` for an individual Y of C or of a subclass of C. This is how SOMA
//! and DUL (KnowRob 2's vocabulary) describe an action: a `dul:Action` that `dul:executesTask` a
//! task individual of a SOMA task class, so `dul:executesTask some soma:Reaching` names the
//! reaching actions; the model's action class is then the property's `rdfs:domain`
//! (`dul:Action`) and the learned classes are written under it and under the restriction (see
//! `owl.rs`). Only individuals with a `howmodels:trajectory` literal are used (see `actions.rs`).
//!
//! KnowRob terms are read under both KnowRob namespaces (the paper's and `knowrob.org`'s, see
//! [`vocab::knowrob_variants`]): a class, property or value in one also matches the same local
//! name in the other, at every step (the class, its subclasses, `P`, `V` and the observables), so
//! training data in either namespace, or a mix, forms one training set.
//!
//! # The predictable
//! `trajectory-Mean` (the paper's listing) names the mean, i.e. the cluster centroid, of the
//! trajectory property `howmodels:trajectory`: a predictable `P-Mean` or `P` names the trajectory
//! property `P` resolved through the short-name table (only `trajectory` is supported).

use std::collections::{BTreeMap, BTreeSet, VecDeque};

use oxigraph::model::{NamedNode, NamedNodeRef, NamedOrBlankNode, Term, Triple};

use super::read::Graph;
use crate::error::{Error, Result};
use crate::names::local_name;
use crate::owl::{format_trajectory, parse_trajectory};
use crate::vocab::{self, actionmodel as am, howmodels, owl, rdf, rdfs};
use howmodels_core::gram::{Spec, UNKNOWN};
use howmodels_core::trajectory::{Point, Segment};

fn nn(s: &str) -> NamedNode {
    NamedNode::new_unchecked(s)
}

/// What `forAction` names.
#[derive(Clone, Debug, PartialEq)]
pub enum TrainingSet {
    /// Individuals of a class (and its subclasses).
    Class(NamedNode),
    /// Individuals with `P V` (and of V's subclasses when P is `rdf:type`).
    HasValue(NamedNode, Term),
    /// Individuals with `P Y`, Y an individual of the class (or of a subclass).
    SomeValuesFrom(NamedNode, NamedNode),
}

/// A complete intensional model read from the store.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelSpec {
    /// The model individual.
    pub iri: NamedNode,
    /// Local-name view for the learner.
    pub spec: Spec,
    /// Observable properties (same order as `spec.observables`).
    pub observables: Vec<NamedNode>,
    /// The training set.
    pub training: TrainingSet,
    /// The action class of the training set (for the OWL rule classes): the `forAction` class,
    /// the `hasValue` class of an `rdf:type` restriction, the `rdfs:domain` of a
    /// `someValuesFrom` restriction's property (`owl:Thing` without one), else
    /// `knowrob:Action`.
    pub action_class: NamedNode,
}

/// `n` and the same KnowRob term in the other KnowRob namespace.
fn variants(n: &NamedNode) -> Vec<NamedNode> {
    vocab::knowrob_variants(n.as_str()).into_iter().map(NamedNode::new_unchecked).collect()
}

/// A term and, for a KnowRob IRI, its variant in the other namespace.
fn term_variants(t: &Term) -> Vec<Term> {
    match t {
        Term::NamedNode(n) => variants(n).into_iter().map(Term::from).collect(),
        other => vec![other.clone()],
    }
}

fn first_named(v: Vec<Term>) -> Option<NamedNode> {
    let mut names: Vec<NamedNode> =
        v.into_iter().filter_map(|t| if let Term::NamedNode(n) = t { Some(n) } else { None }).collect();
    names.sort();
    names.into_iter().next()
}

/// FNV-1a, 64 bit: a fingerprint that is stable across builds and runs.
fn fnv(h: &mut u64, bytes: &[u8]) {
    for b in bytes {
        *h ^= u64::from(*b);
        *h = h.wrapping_mul(0x100000001b3);
    }
    *h ^= 0xff;
    *h = h.wrapping_mul(0x100000001b3);
}

impl Graph<'_> {
    /// True when `s` is typed `am:ActionModel`.
    pub fn is_model(&self, s: &NamedOrBlankNode) -> Result<bool> {
        self.contains(&Triple::new(s.clone(), rdf::TYPE.into_owned(), am::ACTION_MODEL.into_owned()))
    }

    /// Every individual typed `am:ActionModel`.
    pub fn models(&self) -> Result<Vec<NamedNode>> {
        let mut v: Vec<NamedNode> = self
            .subjects(rdf::TYPE, &am::ACTION_MODEL.into_owned().into())?
            .into_iter()
            .filter_map(|s| if let NamedOrBlankNode::NamedNode(n) = s { Some(n) } else { None })
            .collect();
        v.sort();
        v.dedup();
        Ok(v)
    }

    /// The model's spec, or the list of what it lacks.
    pub fn model_spec(&self, m: &NamedNode) -> Result<std::result::Result<ModelSpec, Vec<String>>> {
        let s: NamedOrBlankNode = m.clone().into();
        let mut missing = Vec::new();
        if !self.is_model(&s)? {
            missing.push("rdf:type am:ActionModel".to_string());
        }
        let for_action = self.objects(&s, am::FOR_ACTION)?;
        let mut training = None;
        match for_action.first() {
            None => missing.push("forAction".into()),
            Some(f) => {
                let fs: Option<NamedOrBlankNode> = match f {
                    Term::NamedNode(n) => Some(n.clone().into()),
                    Term::BlankNode(b) => Some(b.clone().into()),
                    _ => None,
                };
                match fs {
                    None => missing.push("forAction (a class or restriction, not a literal)".into()),
                    Some(fs) => {
                        let is_restriction = !self
                            .triples(
                                Some(&fs),
                                Some(&rdf::TYPE.into_owned()),
                                Some(&owl::RESTRICTION.into_owned().into()),
                            )?
                            .is_empty();
                        let on = first_named(self.objects(&fs, owl::ON_PROPERTY)?);
                        let val = self.objects(&fs, owl::HAS_VALUE)?.into_iter().min_by_key(|t| t.to_string());
                        let some = first_named(self.objects(&fs, owl::SOME_VALUES_FROM)?);
                        if is_restriction || on.is_some() {
                            match (on, val, some) {
                                (Some(p), Some(v), _) => training = Some(TrainingSet::HasValue(p, v)),
                                (Some(p), None, Some(c)) => training = Some(TrainingSet::SomeValuesFrom(p, c)),
                                (p, v, c) => {
                                    if p.is_none() {
                                        missing.push("owl:onProperty of the forAction restriction".into());
                                    }
                                    if v.is_none() && c.is_none() {
                                        missing.push(
                                            "owl:hasValue or owl:someValuesFrom (a class) of the forAction restriction"
                                                .into(),
                                        );
                                    }
                                }
                            }
                        } else if let NamedOrBlankNode::NamedNode(c) = fs {
                            training = Some(TrainingSet::Class(c));
                        } else {
                            missing.push("forAction (a blank node that is no restriction)".into());
                        }
                    }
                }
            }
        }
        let mut observables: Vec<NamedNode> = self
            .objects(&s, am::OBSERVABLE)?
            .into_iter()
            .filter_map(|t| if let Term::NamedNode(n) = t { Some(n) } else { None })
            .collect();
        observables.sort();
        if observables.is_empty() {
            missing.push("observable".into());
        }
        let predictable = first_named(self.objects(&s, am::PREDICTABLE)?);
        match &predictable {
            None => missing.push("predictable".into()),
            Some(p) => {
                let l = local_name(p.as_str());
                let base = l.strip_suffix("-Mean").unwrap_or(l);
                if base != "trajectory" {
                    missing.push(format!("a supported predictable (trajectory-Mean or trajectory, not {l})"));
                }
            }
        }
        if !missing.is_empty() {
            return Ok(Err(missing));
        }
        let training = training.expect("checked");
        let action_class = match &training {
            TrainingSet::Class(c) => c.clone(),
            TrainingSet::HasValue(p, Term::NamedNode(v)) if p.as_str() == rdf::TYPE => v.clone(),
            TrainingSet::HasValue(..) => nn(&format!("{}Action", self.names().knowrob())),
            TrainingSet::SomeValuesFrom(p, _) => {
                first_named(self.objects(&p.clone().into(), rdfs::DOMAIN)?).unwrap_or_else(|| owl::THING.into_owned())
            }
        };
        // The action's name: its class's, or for `P some C` the class C's (`Reaching` for
        // `dul:executesTask some soma:Reaching`, as for the paper's `type Reaching`).
        let action_name = match &training {
            TrainingSet::SomeValuesFrom(_, c) => local_name(c.as_str()),
            _ => local_name(action_class.as_str()),
        };
        let spec = Spec {
            name: local_name(m.as_str()).to_string(),
            action: action_name.to_string(),
            observables: observables.iter().map(|o| local_name(o.as_str()).to_string()).collect(),
            predictable: local_name(predictable.expect("checked").as_str()).to_string(),
        };
        Ok(Ok(ModelSpec { iri: m.clone(), spec, observables, training, action_class }))
    }

    /// `c` and its transitive subclasses, each under both KnowRob namespaces.
    fn subclasses(&self, c: &NamedNode) -> Result<Vec<NamedNode>> {
        let mut seen: BTreeSet<NamedNode> = variants(c).into_iter().collect();
        let mut queue: VecDeque<NamedNode> = seen.iter().cloned().collect();
        while let Some(x) = queue.pop_front() {
            for s in self.subjects(rdfs::SUB_CLASS_OF, &x.clone().into())? {
                if let NamedOrBlankNode::NamedNode(n) = s {
                    for v in variants(&n) {
                        if seen.insert(v.clone()) {
                            queue.push_back(v);
                        }
                    }
                }
            }
        }
        Ok(seen.into_iter().collect())
    }

    /// The training individuals of a spec (sorted, deduplicated).
    pub fn training_individuals(&self, ms: &ModelSpec) -> Result<Vec<NamedOrBlankNode>> {
        let mut out: Vec<NamedOrBlankNode> = Vec::new();
        let classes = match &ms.training {
            TrainingSet::Class(c) => self.subclasses(c)?,
            TrainingSet::SomeValuesFrom(p, c) => {
                for cc in self.subclasses(c)? {
                    for y in self.subjects(rdf::TYPE, &cc.into())? {
                        let y: Term = match y {
                            NamedOrBlankNode::NamedNode(n) => n.into(),
                            NamedOrBlankNode::BlankNode(b) => b.into(),
                        };
                        for p in variants(p) {
                            out.extend(self.subjects(p.as_ref(), &y)?);
                        }
                    }
                }
                vec![]
            }
            TrainingSet::HasValue(p, v) => {
                for p in variants(p) {
                    for v in term_variants(v) {
                        out.extend(self.subjects(p.as_ref(), &v)?);
                    }
                }
                match (p.as_str() == rdf::TYPE, v) {
                    (true, Term::NamedNode(c)) => self.subclasses(c)?,
                    _ => vec![],
                }
            }
        };
        for c in classes {
            out.extend(self.subjects(rdf::TYPE, &c.into())?);
        }
        out.sort_by_key(|x| x.to_string());
        out.dedup();
        Ok(out)
    }

    /// The segment stored for an action individual (its trajectory, shoulders and the spec's
    /// observable values), or `None` when it has no trajectory literal.
    pub fn segment_of(&self, x: &NamedOrBlankNode, ms: Option<&ModelSpec>) -> Result<Option<Segment>> {
        let lit = |p: NamedNodeRef<'_>| -> Result<Option<Vec<Point>>> {
            for o in self.objects(x, p)? {
                if let Term::Literal(l) = o {
                    return parse_trajectory(l.value())
                        .map(Some)
                        .map_err(|e| Error::name(format!("{x}: {}: {e}", local_name(p.as_str()))));
                }
            }
            Ok(None)
        };
        let Some(points) = lit(howmodels::TRAJECTORY)? else { return Ok(None) };
        let id = match x {
            NamedOrBlankNode::NamedNode(n) => n.as_str().to_string(),
            NamedOrBlankNode::BlankNode(b) => format!("_:{}", b.as_str()),
        };
        let mut seg = Segment::new(id, points);
        if let (Some(l), Some(r)) = (lit(howmodels::LEFT_SHOULDER)?, lit(howmodels::RIGHT_SHOULDER)?) {
            seg.left_shoulder = Some(l);
            seg.right_shoulder = Some(r);
        }
        if let Some(ms) = ms {
            seg.action = ms.spec.action.clone();
            seg.observables = self.context_of(x, ms)?;
        }
        Ok(Some(seg))
    }

    /// The spec's observable values of `x` (observable local name -> value, see
    /// `Graph::value_of`; the smallest when there are several, [`UNKNOWN`] when there is none).
    pub fn context_of(
        &self,
        x: &NamedOrBlankNode,
        ms: &ModelSpec,
    ) -> Result<std::collections::BTreeMap<String, String>> {
        let mut out = std::collections::BTreeMap::new();
        for (name, p) in ms.spec.observables.iter().zip(&ms.observables) {
            let mut vals = Vec::new();
            for p in variants(p) {
                for o in self.objects(x, p.as_ref())? {
                    vals.push(self.value_of(&o)?);
                }
            }
            vals.sort();
            out.insert(name.clone(), vals.into_iter().next().unwrap_or_else(|| UNKNOWN.to_string()));
        }
        Ok(out)
    }

    /// The classes of the observable values of the training data: (observable local name, value
    /// local name) -> the class the value came from (`Graph::value_class_of`), so that the
    /// learned OWL names the data's classes (`soma:Cup`), not a class of that local name in the
    /// KnowRob namespace. Of several classes with one local name, the one in the knowledge
    /// base's KnowRob namespace, else the first.
    pub fn value_classes(&self, ms: &ModelSpec) -> Result<BTreeMap<(String, String), NamedNode>> {
        let mut seen: BTreeMap<(String, String), BTreeSet<NamedNode>> = BTreeMap::new();
        for x in self.training_individuals(ms)? {
            if self.objects(&x, howmodels::TRAJECTORY)?.is_empty() {
                continue;
            }
            for (name, p) in ms.spec.observables.iter().zip(&ms.observables) {
                for p in variants(p) {
                    for o in self.objects(&x, p.as_ref())? {
                        if let Some(c) = self.value_class_of(&o)? {
                            let key = (name.clone(), local_name(c.as_str()).to_string());
                            seen.entry(key).or_default().insert(c);
                        }
                    }
                }
            }
        }
        let ns = self.names().knowrob();
        Ok(seen
            .into_iter()
            .filter_map(|(k, cs)| {
                let own = cs.iter().find(|c| c.as_str().starts_with(ns)).cloned();
                own.or_else(|| cs.into_iter().next()).map(|c| (k, c))
            })
            .collect())
    }

    /// The training segments of a spec and the fingerprint of the training set (the spec, and
    /// each segment's id, observable values and trajectories): two reads with the same
    /// fingerprint read the same training set.
    pub fn training_data(&self, ms: &ModelSpec) -> Result<(Vec<Segment>, String)> {
        let mut segs = Vec::new();
        for x in self.training_individuals(ms)? {
            if let Some(s) = self.segment_of(&x, Some(ms))? {
                segs.push(s);
            }
        }
        let mut h: u64 = 0xcbf29ce484222325;
        fnv(&mut h, serde_json::to_string(&ms.spec).expect("serialisable").as_bytes());
        for s in &segs {
            fnv(&mut h, s.id.as_bytes());
            for (k, v) in &s.observables {
                fnv(&mut h, k.as_bytes());
                fnv(&mut h, v.as_bytes());
            }
            fnv(&mut h, format_trajectory(&s.points).as_bytes());
            if let Some(l) = &s.left_shoulder {
                fnv(&mut h, format_trajectory(l).as_bytes());
            }
        }
        Ok((segs, format!("{h:016x}")))
    }
}
