//! Action models in the store: the intensional spec read from triples, the training set it
//! names, learning (CLUSTERTRAJ + the rule learner) written back as OWL in one transaction, the
//! registry of learned models, and the trigger that learns when a spec is complete.
//!
//! # When a model (re)learns
//! - **Eagerly, on a spec change.** Every [`Kb::assert_triple`] / [`Kb::retract_triple`] whose
//!   subject is an `am:ActionModel` (or that types one), or the `forAction` description of one,
//!   relearns that model at once if its spec is complete: `rdf:type am:ActionModel`, a `forAction`
//!   that is a class or an `owl:Restriction` with `owl:onProperty` and `owl:hasValue`, at least one
//!   `observable` and a `predictable`. With the paper's listing that is its eighth line.
//!   A failure (e.g. no training data yet) does not fail the assert: the model's status becomes
//!   `Failed(message)`, and `Stale` once the store changes (the next query tries again).
//! - **Lazily, on new data.** Any other change (new training instances, `kb_load`, ...) only bumps
//!   the store's generation; the next query of the model (select, classify, predict, rules,
//!   clusters) compares the training set's fingerprint with the one it was learned from, and
//!   relearns first when they differ. [`Kb::status`] reports `Stale` without relearning.
//!
//! # The training set
//! `forAction C` (a class): the individuals of C or of any transitive `rdfs:subClassOf` subclass.
//! `forAction R` with `R a owl:Restriction; owl:onProperty P; owl:hasValue V`: the individuals X
//! with `X P V`, and when P is `rdf:type`, the individuals of V's subclasses too. Only individuals
//! with a `howmodels:trajectory` literal are used (see [`super::actions`]).
//!
//! # The predictable
//! `trajectory-Mean` (the paper's listing) names the mean, i.e. the cluster centroid, of the
//! trajectory property `howmodels:trajectory`: a predictable `P-Mean` or `P` names the trajectory
//! property `P` resolved through the short-name table (only `trajectory` is supported).
//!
//! # Locks
//! `learn_lock` serialises learning; the registry lock is held only to read or swap an entry,
//! never while learning or while waiting for `learn_lock`. The store is oxigraph's (concurrent
//! readers and writers; transactions are atomic), so asserting threads never wait for learning.

use std::collections::{BTreeMap, BTreeSet, VecDeque};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

use oxigraph::model::{GraphName, GraphNameRef, Literal, NamedNode, NamedOrBlankNode, Quad, Term, Triple};

use super::actions::value_of;
use super::compat::{self, cluster_iri, parse_trajectory, Learned};
use crate::gram::LearnParams;
use super::names::local_name;
use super::store::{kb_err, Kb};
use super::vocab::{self, actionmodel as am, howmodels, owl, rdf, rdfs, xsd};
use crate::cluster::{cluster_traj, ClusterModel, ClusterParams, Node};
use crate::error::{Error, Result};
use crate::gram::{Instance, Spec, UNKNOWN};
use crate::trajectory::{Point, Preprocess, Segment};

/// Learning parameters of a knowledge base.
#[derive(Clone, Debug, Default)]
pub struct KbConfig {
    /// CLUSTERTRAJ parameters.
    pub cluster: ClusterParams,
    /// Preprocessing of the training trajectories.
    pub preprocess: Preprocess,
    /// Rule learner parameters.
    pub learn: LearnParams,
}

/// A learned model in the registry.
#[derive(Debug)]
pub struct LearnedModel {
    /// The model individual.
    pub iri: NamedNode,
    /// Its intensional spec at learning time.
    pub spec: Spec,
    /// The clustering tree.
    pub clusters: ClusterModel,
    /// The rules.
    pub learned: Learned,
    /// Fingerprint of the training set it was learned from.
    pub fingerprint: String,
    /// Number of training instances.
    pub n_instances: usize,
    checked_generation: AtomicU64,
}

/// A registry slot.
#[derive(Debug, Clone)]
pub enum ModelEntry {
    /// Learned.
    Learned(Arc<LearnedModel>),
    /// The last learning attempt failed (message, store generation at the time).
    Failed(String, u64),
}

/// A model's status.
#[derive(Clone, Debug, PartialEq)]
pub enum Status {
    /// The IRI is not typed `am:ActionModel`.
    NotAModel,
    /// The spec lacks the listed parts.
    Incomplete(Vec<String>),
    /// Complete but never learned (e.g. loaded from a file).
    NotLearned,
    /// Learned and up to date.
    Learned { instances: usize, clusters: usize, rules: usize },
    /// Learned, but the training set changed since.
    Stale,
    /// The last attempt failed.
    Failed(String),
}

/// What `forAction` names.
#[derive(Clone, Debug, PartialEq)]
pub enum TrainingSet {
    /// Individuals of a class (and its subclasses).
    Class(NamedNode),
    /// Individuals with `P V` (and of V's subclasses when P is `rdf:type`).
    HasValue(NamedNode, Term),
}

/// A complete intensional model read from the store.
#[derive(Clone, Debug)]
pub struct ModelSpec {
    /// The model individual.
    pub iri: NamedNode,
    /// Local-name view for the learner.
    pub spec: Spec,
    /// Observable properties (same order as `spec.observables`).
    pub observables: Vec<NamedNode>,
    /// The training set.
    pub training: TrainingSet,
    /// The action class of the training set (for the OWL rule classes).
    pub action_class: NamedNode,
}

/// A rule in the knowledge base's terms.
#[derive(Clone, Debug, PartialEq)]
pub struct RuleInfo {
    /// `(observable local name, value local name)` conditions.
    pub conditions: Vec<(String, String)>,
    /// Cluster id and class IRI.
    pub cluster: usize,
    /// The cluster's class.
    pub cluster_class: NamedNode,
    /// Covered training instances.
    pub support: usize,
    /// Share of them in the cluster.
    pub confidence: f64,
}

/// A learned cluster.
#[derive(Clone, Debug, PartialEq)]
pub struct ClusterInfo {
    /// Cluster id (CLUSTERTRAJ's leaf id).
    pub id: usize,
    /// The cluster's class IRI.
    pub class: NamedNode,
    /// Members at training time.
    pub size: usize,
    /// Cohesion (eq. 11).
    pub cohesion: f64,
    /// Training instances assigned to it (outliers included).
    pub instances: usize,
    /// Centroid trajectory (preprocessed frame).
    pub centroid: Vec<Point>,
}

/// The answer to a selection.
#[derive(Clone, Debug, PartialEq)]
pub struct Selection {
    /// Cluster id.
    pub cluster: usize,
    /// Its class.
    pub class: NamedNode,
    /// Its centroid trajectory (the predictable `trajectory-Mean`).
    pub trajectory: Vec<Point>,
    /// Confidence of the rule used.
    pub confidence: f64,
}

fn nn(s: &str) -> NamedNode {
    NamedNode::new_unchecked(s)
}

fn first_named(v: Vec<Term>) -> Option<NamedNode> {
    let mut names: Vec<NamedNode> = v.into_iter().filter_map(|t| if let Term::NamedNode(n) = t { Some(n) } else { None }).collect();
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

/// The named graph holding the triples learning asserted for `model`.
pub fn learned_graph(model: &NamedNode) -> NamedNode {
    let mut enc = String::new();
    for b in model.as_str().bytes() {
        if b.is_ascii_alphanumeric() {
            enc.push(b as char);
        } else {
            enc.push_str(&format!("%{b:02X}"));
        }
    }
    nn(&format!("{}{enc}", vocab::LEARNED_GRAPH_PREFIX))
}

impl Kb {
    /// Learning parameters (a copy).
    pub fn config(&self) -> KbConfig {
        self.config.lock().unwrap_or_else(|e| e.into_inner()).clone()
    }

    /// Replaces the learning parameters (later learning uses them).
    pub fn set_config(&self, c: KbConfig) -> Result<()> {
        c.cluster.validate()?;
        c.preprocess.validate()?;
        *self.config.lock().unwrap_or_else(|e| e.into_inner()) = c;
        Ok(())
    }

    fn is_model(&self, s: &NamedOrBlankNode) -> Result<bool> {
        Ok(!self.triples(Some(s), Some(&nn(rdf::TYPE)), Some(&nn(am::ACTION_MODEL).into()))?.is_empty())
    }

    /// Every individual typed `am:ActionModel`.
    pub fn models(&self) -> Result<Vec<NamedNode>> {
        let mut v: Vec<NamedNode> = self
            .subjects(rdf::TYPE, &nn(am::ACTION_MODEL).into())?
            .into_iter()
            .filter_map(|s| if let NamedOrBlankNode::NamedNode(n) = s { Some(n) } else { None })
            .collect();
        v.sort();
        v.dedup();
        Ok(v)
    }

    /// Adds a triple and runs the trigger (see the module doc). Returns whether it was new.
    pub fn assert_triple(&self, t: &Triple) -> Result<bool> {
        let new = self.insert_raw(t)?;
        self.after_change(t)?;
        Ok(new)
    }

    /// Removes a triple and runs the trigger. Returns whether it was there.
    pub fn retract_triple(&self, t: &Triple) -> Result<bool> {
        let had = self.remove(t)?;
        self.after_change(t)?;
        Ok(had)
    }

    fn after_change(&self, t: &Triple) -> Result<()> {
        let mut touched: BTreeSet<NamedNode> = BTreeSet::new();
        let s = &t.subject;
        if let NamedOrBlankNode::NamedNode(n) = s {
            if (t.predicate.as_str() == rdf::TYPE && t.object == Term::from(nn(am::ACTION_MODEL))) || self.is_model(s)? {
                touched.insert(n.clone());
            }
        }
        let as_obj: Term = match s {
            NamedOrBlankNode::NamedNode(n) => n.clone().into(),
            NamedOrBlankNode::BlankNode(b) => b.clone().into(),
        };
        for m in self.subjects(am::FOR_ACTION, &as_obj)? {
            if let NamedOrBlankNode::NamedNode(n) = m {
                touched.insert(n);
            }
        }
        for m in touched {
            if self.model_spec(&m)?.is_ok() {
                if let Err(e) = self.learn(&m) {
                    log::warn!("learning {} failed: {e}", m.as_str());
                }
            }
        }
        Ok(())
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
                        let is_restriction = !self.triples(Some(&fs), Some(&nn(rdf::TYPE)), Some(&nn(owl::RESTRICTION).into()))?.is_empty();
                        let on = first_named(self.objects(&fs, owl::ON_PROPERTY)?);
                        let val = self.objects(&fs, owl::HAS_VALUE)?.into_iter().min_by_key(|t| t.to_string());
                        if is_restriction || on.is_some() {
                            match (on, val) {
                                (Some(p), Some(v)) => training = Some(TrainingSet::HasValue(p, v)),
                                (p, v) => {
                                    if p.is_none() {
                                        missing.push("owl:onProperty of the forAction restriction".into());
                                    }
                                    if v.is_none() {
                                        missing.push("owl:hasValue of the forAction restriction".into());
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
        let mut observables: Vec<NamedNode> =
            self.objects(&s, am::OBSERVABLE)?.into_iter().filter_map(|t| if let Term::NamedNode(n) = t { Some(n) } else { None }).collect();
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
            TrainingSet::HasValue(..) => nn(&format!("{}Action", vocab::knowrob::NS)),
        };
        let spec = Spec {
            name: local_name(m.as_str()).to_string(),
            action: local_name(action_class.as_str()).to_string(),
            observables: observables.iter().map(|o| local_name(o.as_str()).to_string()).collect(),
            predictable: local_name(predictable.expect("checked").as_str()).to_string(),
        };
        Ok(Ok(ModelSpec { iri: m.clone(), spec, observables, training, action_class }))
    }

    fn subclasses(&self, c: &NamedNode) -> Result<Vec<NamedNode>> {
        let mut seen = BTreeSet::from([c.clone()]);
        let mut queue = VecDeque::from([c.clone()]);
        while let Some(x) = queue.pop_front() {
            for s in self.subjects(rdfs::SUB_CLASS_OF, &x.clone().into())? {
                if let NamedOrBlankNode::NamedNode(n) = s {
                    if seen.insert(n.clone()) {
                        queue.push_back(n);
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
            TrainingSet::HasValue(p, v) => {
                out.extend(self.subjects(p.as_str(), v)?);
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
        let lit = |p: &str| -> Result<Option<Vec<Point>>> {
            for o in self.objects(x, p)? {
                if let Term::Literal(l) = o {
                    return parse_trajectory(l.value())
                        .map(Some)
                        .map_err(|e| Error::Kb(format!("{x}: {}: {e}", local_name(p))));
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
            for (name, p) in ms.spec.observables.iter().zip(&ms.observables) {
                let mut vals: Vec<String> = self.objects(x, p.as_str())?.iter().map(|o| value_of(self, o)).collect::<Result<_>>()?;
                vals.sort();
                seg.observables.insert(name.clone(), vals.into_iter().next().unwrap_or_else(|| UNKNOWN.to_string()));
            }
        }
        Ok(Some(seg))
    }

    fn training_data(&self, ms: &ModelSpec) -> Result<(Vec<Segment>, String)> {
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
            fnv(&mut h, compat::format_trajectory(&s.points).as_bytes());
            if let Some(l) = &s.left_shoulder {
                fnv(&mut h, compat::format_trajectory(l).as_bytes());
            }
        }
        Ok((segs, format!("{h:016x}")))
    }

    /// Learns (or relearns) a model now and writes the result in one transaction.
    pub fn learn(&self, m: &NamedNode) -> Result<Status> {
        let _guard = self.learn_lock.lock().unwrap_or_else(|e| e.into_inner());
        let r = self.learn_locked(m);
        if let Err(e) = &r {
            let g = self.generation();
            self.models.lock().unwrap_or_else(|e| e.into_inner()).insert(m.as_str().to_string(), ModelEntry::Failed(e.to_string(), g));
        }
        r
    }

    fn learn_locked(&self, m: &NamedNode) -> Result<Status> {
        let ms = match self.model_spec(m)? {
            Ok(ms) => ms,
            Err(missing) => return Err(Error::Model(format!("{}: incomplete spec, missing {}", m.as_str(), missing.join(", ")))),
        };
        let generation = self.generation();
        let (segs, fingerprint) = self.training_data(&ms)?;
        if segs.is_empty() {
            return Err(Error::Model(format!("{}: no training instances with a trajectory", ms.spec.name)));
        }
        let cfg = self.config();
        let clustering = cluster_traj(&segs, &cfg.cluster, &cfg.preprocess)?;
        let instances: Vec<Instance> = segs
            .iter()
            .zip(&clustering.assignments)
            .map(|(s, a)| Instance { id: s.id.clone(), values: s.observables.clone(), cluster: a.cluster, outlier: a.outlier })
            .collect();
        let learned = compat::learn(&instances, &ms.spec, &cfg.learn)?;
        let mut triples = compat::model_triples(m, &ms.spec, &learned, &clustering.model);
        let ms_node: NamedOrBlankNode = m.clone().into();
        let lit = |s: String| -> Term { Literal::new_simple_literal(s).into() };
        triples.push(Triple::new(ms_node.clone(), nn(howmodels::CLUSTER_MODEL_JSON), lit(clustering.model.to_json())));
        triples.push(Triple::new(ms_node.clone(), nn(howmodels::ACTION_MODEL_JSON), lit(learned.to_json())));
        triples.push(Triple::new(ms_node.clone(), nn(howmodels::TRAINING_FINGERPRINT), lit(fingerprint.clone())));
        triples.push(Triple::new(
            ms_node,
            nn(howmodels::TRAINING_SIZE),
            Term::from(Literal::new_typed_literal(segs.len().to_string(), nn(xsd::INTEGER))),
        ));
        self.replace_learned(m, &triples)?;
        let status = Status::Learned { instances: segs.len(), clusters: clustering.model.n_clusters, rules: learned.rules.len() };
        let entry = LearnedModel {
            iri: m.clone(),
            spec: ms.spec,
            clusters: clustering.model,
            learned,
            fingerprint,
            n_instances: segs.len(),
            checked_generation: AtomicU64::new(generation),
        };
        self.models.lock().unwrap_or_else(|e| e.into_inner()).insert(m.as_str().to_string(), ModelEntry::Learned(Arc::new(entry)));
        Ok(status)
    }

    /// One transaction: retract what the last learning asserted, assert `triples`.
    fn replace_learned(&self, m: &NamedNode, triples: &[Triple]) -> Result<()> {
        let g = learned_graph(m);
        let gname = GraphName::NamedNode(g.clone());
        let mut tx = self.store.start_transaction().map_err(|e| kb_err("transaction", e))?;
        let old: Vec<Quad> = tx
            .quads_for_pattern(None, None, None, Some(g.as_ref().into()))
            .collect::<std::result::Result<_, _>>()
            .map_err(|e| kb_err("query", e))?;
        for q in &old {
            tx.remove(q.as_ref());
            tx.remove(Triple::from(q.clone()).as_ref().in_graph(GraphNameRef::DefaultGraph));
        }
        for t in triples {
            let d = t.as_ref().in_graph(GraphNameRef::DefaultGraph);
            if tx.contains(d).map_err(|e| kb_err("query", e))? {
                continue; // asserted by someone else: not ours to retract later
            }
            tx.insert(d);
            tx.insert(Quad::new(t.subject.clone(), t.predicate.clone(), t.object.clone(), gname.clone()).as_ref());
        }
        tx.commit().map_err(|e| kb_err("commit", e))?;
        self.bump();
        Ok(())
    }

    /// The registry entry, loading a model learned in an earlier session from its stored JSON.
    fn entry(&self, m: &NamedNode) -> Result<Option<ModelEntry>> {
        if let Some(e) = self.models.lock().unwrap_or_else(|e| e.into_inner()).get(m.as_str()) {
            return Ok(Some(e.clone()));
        }
        let s: NamedOrBlankNode = m.clone().into();
        let text = |p: &str| -> Result<Option<String>> {
            Ok(self.objects(&s, p)?.into_iter().find_map(|o| if let Term::Literal(l) = o { Some(l.value().to_string()) } else { None }))
        };
        let (Some(cj), Some(aj), Some(fp)) = (text(howmodels::CLUSTER_MODEL_JSON)?, text(howmodels::ACTION_MODEL_JSON)?, text(howmodels::TRAINING_FINGERPRINT)?) else {
            return Ok(None);
        };
        let clusters = ClusterModel::from_json(&cj)?;
        let learned = compat::learned_from_json(&aj)?;
        let entry = Arc::new(LearnedModel {
            iri: m.clone(),
            spec: learned.spec.clone(),
            n_instances: learned.n_instances,
            clusters,
            learned,
            fingerprint: fp,
            checked_generation: AtomicU64::new(u64::MAX),
        });
        let e = ModelEntry::Learned(entry);
        self.models.lock().unwrap_or_else(|e| e.into_inner()).insert(m.as_str().to_string(), e.clone());
        Ok(Some(e))
    }

    fn is_fresh(&self, lm: &LearnedModel, ms: &ModelSpec) -> Result<bool> {
        let g = self.generation();
        if lm.checked_generation.load(Ordering::SeqCst) == g {
            return Ok(true);
        }
        let (_, fp) = self.training_data(ms)?;
        if fp == lm.fingerprint {
            lm.checked_generation.store(g, Ordering::SeqCst);
            return Ok(true);
        }
        Ok(false)
    }

    /// The model's status (never learns).
    pub fn status(&self, m: &NamedNode) -> Result<Status> {
        if !self.is_model(&m.clone().into())? {
            return Ok(Status::NotAModel);
        }
        let ms = match self.model_spec(m)? {
            Ok(ms) => ms,
            Err(missing) => return Ok(Status::Incomplete(missing)),
        };
        Ok(match self.entry(m)? {
            None => Status::NotLearned,
            // The store changed since the failure: the next query tries again.
            Some(ModelEntry::Failed(_, g)) if g != self.generation() => Status::Stale,
            Some(ModelEntry::Failed(msg, _)) => Status::Failed(msg),
            Some(ModelEntry::Learned(lm)) => {
                if self.is_fresh(&lm, &ms)? {
                    Status::Learned { instances: lm.n_instances, clusters: lm.clusters.n_clusters, rules: lm.learned.rules.len() }
                } else {
                    Status::Stale
                }
            }
        })
    }

    /// The learned model, relearning first when it is stale or not learned yet.
    pub fn ensure_learned(&self, m: &NamedNode) -> Result<Arc<LearnedModel>> {
        let ms = match self.model_spec(m)? {
            Ok(ms) => ms,
            Err(missing) => return Err(Error::Model(format!("{}: incomplete action model, missing {}", m.as_str(), missing.join(", ")))),
        };
        if let Some(ModelEntry::Learned(lm)) = self.entry(m)? {
            if self.is_fresh(&lm, &ms)? {
                return Ok(lm);
            }
        }
        self.learn(m)?;
        match self.entry(m)? {
            Some(ModelEntry::Learned(lm)) => Ok(lm),
            Some(ModelEntry::Failed(msg, _)) => Err(Error::Model(msg)),
            None => Err(Error::Model(format!("{}: not learned", m.as_str()))),
        }
    }

    /// The learned rules.
    pub fn rules(&self, m: &NamedNode) -> Result<Vec<RuleInfo>> {
        let lm = self.ensure_learned(m)?;
        Ok(lm
            .learned
            .rules
            .iter()
            .map(|r| RuleInfo {
                conditions: r.conditions.clone(),
                cluster: r.cluster,
                cluster_class: cluster_iri(m, r.cluster),
                support: r.support,
                confidence: r.confidence,
            })
            .collect())
    }

    /// The learned clusters (leaves of the tree), by id.
    pub fn clusters(&self, m: &NamedNode) -> Result<Vec<ClusterInfo>> {
        let lm = self.ensure_learned(m)?;
        let sizes = lm.learned.cluster_sizes();
        let mut out: Vec<ClusterInfo> = lm
            .clusters
            .root
            .leaves()
            .into_iter()
            .filter_map(|n: &Node| {
                n.cluster_id.map(|id| ClusterInfo {
                    id,
                    class: cluster_iri(m, id),
                    size: n.size,
                    cohesion: n.cohesion,
                    instances: sizes.get(&id).copied().unwrap_or(0),
                    centroid: n.centroid_points.clone(),
                })
            })
            .collect();
        out.sort_by_key(|c| c.id);
        Ok(out)
    }

    /// Robot use: context (observable local name -> value local name) -> cluster and its mean
    /// trajectory.
    pub fn select(&self, m: &NamedNode, context: &BTreeMap<String, String>) -> Result<Selection> {
        let lm = self.ensure_learned(m)?;
        let sel = lm.learned.select(context)?;
        let Some(cluster) = sel.cluster else {
            return Err(Error::Model(format!("{}: no rule covers the context {context:?}", lm.spec.name)));
        };
        let leaf = lm.clusters.leaf(cluster).ok_or_else(|| Error::Model(format!("{}: cluster {cluster} is not in the tree", lm.spec.name)))?;
        Ok(Selection { cluster, class: cluster_iri(m, cluster), trajectory: leaf.centroid_points.clone(), confidence: sel.confidence })
    }

    /// Human use: trajectory -> cluster (CLASSIFYTRAJ on the model's tree).
    pub fn classify(&self, m: &NamedNode, seg: &Segment) -> Result<(usize, NamedNode)> {
        let lm = self.ensure_learned(m)?;
        let c = lm.clusters.classify(seg)?;
        Ok((c, cluster_iri(m, c)))
    }

    /// Human use: trajectory -> observable -> value -> probability.
    pub fn predict_context(&self, m: &NamedNode, seg: &Segment) -> Result<BTreeMap<String, BTreeMap<String, f64>>> {
        let lm = self.ensure_learned(m)?;
        let c = lm.clusters.classify(seg)?;
        Ok(lm.learned.predict(c))
    }
}
