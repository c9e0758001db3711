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
//! The spec and the training set: [`super::spec`].
//!
//! # Locks
//! `learn_lock` serialises learning; the registry lock is held only to read or swap an entry,
//! never while learning or while waiting for `learn_lock`. The store is oxigraph's (concurrent
//! readers and writers; transactions are atomic), so asserting threads never wait for learning.

use std::collections::{BTreeMap, BTreeSet};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

use oxigraph::model::{
    GraphName, GraphNameRef, Literal, NamedNode, NamedNodeRef, NamedOrBlankNode, Quad, Term, Triple,
};

use super::owl::{cluster_class as cluster_iri, learned_triples};
use super::spec::ModelSpec;
use super::store::{store_err, Changes, Kb};
use super::vocab::{self, actionmodel as am, howmodels, rdf, xsd};
use crate::error::{Error, Result};
use howmodels_core::cluster::{cluster_traj, ClusterModel, ClusterParams, Node};
use howmodels_core::gram::ActionModel;
use howmodels_core::gram::{Instance, LearnParams, Spec};
use howmodels_core::trajectory::{Point, Preprocess, Segment};

/// Learning parameters of a knowledge base.
#[derive(Clone, Debug, Default)]
pub struct KbConfig {
    /// CLUSTERTRAJ parameters.
    pub cluster: ClusterParams,
    /// Preprocessing of the training trajectories.
    pub preprocess: Preprocess,
    /// Rule learner parameters.
    pub learn: LearnParams,
    /// Name resolution: the KnowRob namespace of short names, loaders and learned OWL (option
    /// `knowrob_namespace`, see [`super::names::Names`]).
    pub names: super::names::Names,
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
    pub learned: ActionModel,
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
pub struct TrajectoryChoice {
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

/// `prefix` + `name` percent-encoded (all but ASCII letters and digits): a graph name.
pub(crate) fn graph_name(prefix: &str, name: &str) -> NamedNode {
    let mut enc = String::new();
    for b in name.bytes() {
        if b.is_ascii_alphanumeric() {
            enc.push(b as char);
        } else {
            enc.push_str(&format!("%{b:02X}"));
        }
    }
    nn(&format!("{prefix}{enc}"))
}

/// The named graph holding the triples learning asserted for `model`.
pub fn learned_graph(model: &NamedNode) -> NamedNode {
    graph_name(vocab::LEARNED_GRAPH_PREFIX, model.as_str())
}

/// Whether the model trigger has anything to look at ([`Kb::trigger_idle`]): `epoch` counts
/// the writes that added triples it may read (every write but removals and inserts in which no
/// triple passes [`is_trigger_target`]), noted after each such write; `idle_at` is
/// the epoch at which the store was last found to hold no model, prediction or `forAction`.
#[derive(Debug)]
pub(crate) struct TriggerCache {
    epoch: AtomicU64,
    idle_at: AtomicU64,
}

impl Default for TriggerCache {
    fn default() -> Self {
        TriggerCache { epoch: AtomicU64::new(0), idle_at: AtomicU64::new(u64::MAX) }
    }
}

impl TriggerCache {
    /// A write added triples the trigger may read.
    pub(crate) fn note_additions(&self) {
        self.epoch.fetch_add(1, Ordering::SeqCst);
    }
}

/// Whether a store holding `t` may give the trigger something to do: `t` types an
/// `am:ActionModel` or an `am:Prediction`, or is an `am:forAction` (what
/// [`Kb::trigger_idle`] looks for).
pub(crate) fn is_trigger_target(t: &Triple) -> bool {
    let p = t.predicate.as_ref();
    p == am::FOR_ACTION
        || (p == rdf::TYPE
            && matches!(&t.object, Term::NamedNode(o) if o.as_ref() == am::ACTION_MODEL || o.as_ref() == am::PREDICTION))
}

impl Kb {
    /// Learning parameters (a copy).
    pub fn config(&self) -> KbConfig {
        self.config.lock().unwrap_or_else(|e| e.into_inner()).clone()
    }

    /// The knowledge base's name resolution (its KnowRob namespace).
    pub fn names(&self) -> super::names::Names {
        self.config.lock().unwrap_or_else(|e| e.into_inner()).names
    }

    /// Replaces the learning parameters (later learning uses them).
    pub fn set_config(&self, c: KbConfig) -> Result<()> {
        c.cluster.validate()?;
        c.preprocess.validate()?;
        *self.config.lock().unwrap_or_else(|e| e.into_inner()) = c;
        Ok(())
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

    /// Adds many triples in one transaction (all or nothing), then runs the trigger once for
    /// every model they touch (`owl_assert_all/1`).
    pub fn assert_all(&self, ts: &[Triple]) -> Result<()> {
        self.insert_all(ts)?;
        if self.trigger_idle()? {
            return Ok(());
        }
        let mut touched = BTreeSet::new();
        let mut predictions = Vec::new();
        for t in ts {
            self.touched(t, ts, &mut touched)?;
            for p in self.touched_predictions(t)? {
                if !predictions.contains(&p) {
                    predictions.push(p);
                }
            }
        }
        self.learn_touched(touched, predictions)
    }

    fn after_change(&self, t: &Triple) -> Result<()> {
        if self.trigger_idle()? {
            return Ok(());
        }
        let mut touched: BTreeSet<NamedNode> = BTreeSet::new();
        self.touched(t, std::slice::from_ref(t), &mut touched)?;
        let predictions = self.touched_predictions(t)?;
        self.learn_touched(touched, predictions)
    }

    /// True when the store holds nothing the trigger reads (no `am:ActionModel`, no
    /// `am:forAction`, no `am:Prediction`), so that no change can touch a model or a
    /// prediction: asserting data into a store without models then costs one insert, not the
    /// trigger's three lookups per triple. Known from [`TriggerCache`] without a lookup while
    /// no write has added triples since the last check that found none; always false on a
    /// SPARQL server (other processes write there).
    pub(crate) fn trigger_idle(&self) -> Result<bool> {
        if self.remote().is_some() {
            return Ok(false);
        }
        let epoch = self.trigger.epoch.load(Ordering::SeqCst);
        if self.trigger.idle_at.load(Ordering::SeqCst) == epoch {
            return Ok(true);
        }
        let any = |p: NamedNodeRef<'_>, o: Option<Term>| -> Result<bool> {
            Ok(self.pattern(None, Some(&p.into_owned()), o.as_ref()).next().transpose()?.is_some())
        };
        let idle = !any(rdf::TYPE, Some(am::ACTION_MODEL.into_owned().into()))?
            && !any(rdf::TYPE, Some(am::PREDICTION.into_owned().into()))?
            && !any(am::FOR_ACTION, None)?;
        if idle {
            // `epoch` was read before the lookups: a write that added triples meanwhile has
            // moved it on (writers note their additions after writing), so this vouches only
            // for the store the lookups read.
            self.trigger.idle_at.store(epoch, Ordering::SeqCst);
        }
        Ok(idle)
    }

    /// The models whose spec a change of `t` (one of the triples `batch` written together) may
    /// change: its subject if that is a model, and the models whose `forAction` it is. On a
    /// SPARQL server a blank subject is a node of `batch`'s request only (a blank node cannot
    /// be named in a later request, see [`super::remote`]): its models are found in `batch`.
    fn touched(&self, t: &Triple, batch: &[Triple], touched: &mut BTreeSet<NamedNode>) -> Result<()> {
        let s = &t.subject;
        if let NamedOrBlankNode::NamedNode(n) = s {
            if (t.predicate.as_str() == rdf::TYPE && t.object == Term::from(am::ACTION_MODEL.into_owned()))
                || self.is_model(s)?
            {
                touched.insert(n.clone());
            }
        }
        let as_obj: Term = match s {
            NamedOrBlankNode::NamedNode(n) => n.clone().into(),
            NamedOrBlankNode::BlankNode(b) => b.clone().into(),
        };
        if self.remote().is_some() && matches!(s, NamedOrBlankNode::BlankNode(_)) {
            for m in batch {
                if m.predicate == am::FOR_ACTION && m.object == as_obj {
                    if let NamedOrBlankNode::NamedNode(n) = &m.subject {
                        touched.insert(n.clone());
                    }
                }
            }
            return Ok(());
        }
        for m in self.pattern(None, Some(&am::FOR_ACTION.into_owned()), Some(&as_obj)) {
            if let NamedOrBlankNode::NamedNode(n) = m?.subject {
                touched.insert(n);
            }
        }
        Ok(())
    }

    /// Relearns the touched models, then answers the touched predictions anew.
    fn learn_touched(&self, touched: BTreeSet<NamedNode>, predictions: Vec<NamedOrBlankNode>) -> Result<()> {
        for m in touched {
            if self.model_spec(&m)?.is_ok() {
                if let Err(e) = self.learn(&m) {
                    log::warn!("learning {} failed: {e}", m.as_str());
                }
            }
        }
        for p in predictions {
            if let Err(e) = self.update_prediction(&p) {
                log::warn!("answering the prediction {p} failed: {e}");
            }
        }
        Ok(())
    }

    /// Learns (or relearns) a model now and writes the result in one transaction.
    pub fn learn(&self, m: &NamedNode) -> Result<Status> {
        let _guard = self.learn_lock.lock().unwrap_or_else(|e| e.into_inner());
        let r = self.learn_locked(m);
        if let Err(e) = &r {
            // Its predictions lose their answers (and say why) rather than keep an old model's;
            // written first, so that the failure is recorded at the generation after it.
            if let Err(e2) = self.fail_predictions(m, &e.to_string()) {
                log::warn!("clearing the predictions of {} failed: {e2}", m.as_str());
            }
            let g = self.generation();
            self.models
                .lock()
                .unwrap_or_else(|e| e.into_inner())
                .insert(m.as_str().to_string(), ModelEntry::Failed(e.to_string(), g));
        }
        r
    }

    fn learn_locked(&self, m: &NamedNode) -> Result<Status> {
        let ms = match self.model_spec(m)? {
            Ok(ms) => ms,
            Err(missing) => {
                return Err(Error::model(m.as_str(), format!("incomplete spec, missing {}", missing.join(", "))))
            }
        };
        let generation = self.generation();
        let (segs, fingerprint) = self.training_data(&ms)?;
        if segs.is_empty() {
            return Err(Error::model(&ms.spec.name, "no training instances with a trajectory"));
        }
        let cfg = self.config();
        let clustering = cluster_traj(&segs, &cfg.cluster, &cfg.preprocess)?;
        for w in &clustering.warnings {
            log::warn!("{}: {w}", ms.spec.name);
        }
        let instances: Vec<Instance> = segs
            .iter()
            .zip(&clustering.assignments)
            .map(|(s, a)| Instance {
                id: s.id.clone(),
                values: s.observables.clone(),
                cluster: a.cluster,
                outlier: a.outlier,
            })
            .collect();
        if instances.is_empty() {
            return Err(Error::model(&ms.spec.name, "no training instances"));
        }
        let learned = howmodels_core::gram::learn(&instances, &ms.spec, &cfg.learn)?;
        let mut triples = learned_triples(m, &ms.spec, &learned, &clustering.model, cfg.names.knowrob());
        let ms_node: NamedOrBlankNode = m.clone().into();
        let lit = |s: String| -> Term { Literal::new_simple_literal(s).into() };
        triples.push(Triple::new(
            ms_node.clone(),
            howmodels::CLUSTER_MODEL_JSON.into_owned(),
            lit(howmodels_io::model::cluster_model_to_json(&clustering.model)),
        ));
        triples.push(Triple::new(
            ms_node.clone(),
            howmodels::ACTION_MODEL_JSON.into_owned(),
            lit(howmodels_io::model::action_model_to_json(&learned)),
        ));
        triples.push(Triple::new(
            ms_node.clone(),
            howmodels::TRAINING_FINGERPRINT.into_owned(),
            lit(fingerprint.clone()),
        ));
        triples.push(Triple::new(
            ms_node,
            howmodels::TRAINING_SIZE.into_owned(),
            Term::from(Literal::new_typed_literal(segs.len().to_string(), xsd::INTEGER.into_owned())),
        ));
        // The model's predictions are answered anew in the same transaction.
        let mut parts = vec![(learned_graph(m), triples)];
        let mut stale = Vec::new();
        for p in self.predictions_of(m)? {
            let answers = self
                .prediction_answers(&p, &ms, &learned, &clustering.model)
                .unwrap_or_else(|e| super::prediction::error_answer(&p, &e.to_string()));
            stale.extend(self.old_answers(&p)?);
            parts.push((super::prediction::prediction_graph(&p), answers));
        }
        self.replace_graphs(&parts, &stale)?;
        let status = Status::Learned {
            instances: segs.len(),
            clusters: clustering.model.n_clusters,
            rules: learned.rules.len(),
        };
        let entry = LearnedModel {
            iri: m.clone(),
            spec: ms.spec,
            clusters: clustering.model,
            learned,
            fingerprint,
            n_instances: segs.len(),
            checked_generation: AtomicU64::new(generation),
        };
        self.models
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .insert(m.as_str().to_string(), ModelEntry::Learned(Arc::new(entry)));
        Ok(status)
    }

    /// One transaction: for each `(graph, triples)`, retract what was last written through that
    /// graph and assert `triples` (each also recorded in the graph); and retract `also_remove`
    /// from the default graph.
    pub(crate) fn replace_graphs(&self, parts: &[(NamedNode, Vec<Triple>)], also_remove: &[Triple]) -> Result<()> {
        if let Some(r) = self.remote() {
            r.replace_graphs(parts, also_remove)?;
            self.bump();
            return Ok(());
        }
        self.write(|store| {
            let mut tx = store.start_transaction().map_err(|e| store_err("transaction", e))?;
            let mut removed = 0;
            for t in also_remove {
                let d = t.as_ref().in_graph(GraphNameRef::DefaultGraph);
                if tx.contains(d).map_err(|e| store_err("query", e))? {
                    tx.remove(d);
                    removed += 1;
                }
            }
            let mut added = 0;
            for (g, triples) in parts {
                let gname = GraphName::NamedNode(g.clone());
                let old: Vec<Quad> = tx
                    .quads_for_pattern(None, None, None, Some(g.as_ref().into()))
                    .collect::<std::result::Result<_, _>>()
                    .map_err(|e| store_err("query", e))?;
                for q in &old {
                    tx.remove(q.as_ref());
                    tx.remove(Triple::from(q.clone()).as_ref().in_graph(GraphNameRef::DefaultGraph));
                }
                removed += 2 * old.len() as u64;
                for t in triples {
                    let d = t.as_ref().in_graph(GraphNameRef::DefaultGraph);
                    if tx.contains(d).map_err(|e| store_err("query", e))? {
                        continue; // asserted by someone else: not ours to retract later
                    }
                    tx.insert(d);
                    tx.insert(
                        Quad::new(t.subject.clone(), t.predicate.clone(), t.object.clone(), gname.clone()).as_ref(),
                    );
                    added += 2;
                }
            }
            tx.commit().map_err(|e| store_err("commit", e))?;
            Ok(((), Changes { added, removed, ..Changes::default() }))
        })
    }

    /// The registry entry, loading a model learned in an earlier session from its stored JSON.
    fn entry(&self, m: &NamedNode) -> Result<Option<ModelEntry>> {
        if let Some(e) = self.models.lock().unwrap_or_else(|e| e.into_inner()).get(m.as_str()) {
            return Ok(Some(e.clone()));
        }
        let s: NamedOrBlankNode = m.clone().into();
        let text = |p: NamedNodeRef<'_>| -> Result<Option<String>> {
            Ok(self.objects(&s, p)?.into_iter().find_map(|o| {
                if let Term::Literal(l) = o {
                    Some(l.value().to_string())
                } else {
                    None
                }
            }))
        };
        let (Some(cj), Some(aj), Some(fp)) = (
            text(howmodels::CLUSTER_MODEL_JSON)?,
            text(howmodels::ACTION_MODEL_JSON)?,
            text(howmodels::TRAINING_FINGERPRINT)?,
        ) else {
            return Ok(None);
        };
        let clusters =
            howmodels_io::model::cluster_model_from_json(&cj, "stored cluster model (howmodels:clusterModelJson)")?;
        let learned =
            howmodels_io::model::action_model_from_json(&aj, "stored action model (howmodels:actionModelJson)")?;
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
        // On a server other processes write too: this process's generation does not tell.
        if self.remote().is_none() && lm.checked_generation.load(Ordering::SeqCst) == g {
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
                    Status::Learned {
                        instances: lm.n_instances,
                        clusters: lm.clusters.n_clusters,
                        rules: lm.learned.rules.len(),
                    }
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
            Err(missing) => {
                return Err(Error::model(
                    m.as_str(),
                    format!("incomplete action model, missing {}", missing.join(", ")),
                ))
            }
        };
        if let Some(ModelEntry::Learned(lm)) = self.entry(m)? {
            if self.is_fresh(&lm, &ms)? {
                return Ok(lm);
            }
        }
        self.learn(m)?;
        match self.entry(m)? {
            Some(ModelEntry::Learned(lm)) => Ok(lm),
            Some(ModelEntry::Failed(msg, _)) => Err(Error::Failed(msg)),
            None => Err(Error::model(m.as_str(), "not learned")),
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
    pub fn select(&self, m: &NamedNode, context: &BTreeMap<String, String>) -> Result<TrajectoryChoice> {
        let lm = self.ensure_learned(m)?;
        let sel = lm.learned.select(context)?;
        let Some(cluster) = sel.cluster else {
            return Err(Error::model(&lm.spec.name, format!("no rule covers the context {context:?}")));
        };
        let leaf = lm
            .clusters
            .leaf(cluster)
            .ok_or_else(|| Error::model(&lm.spec.name, format!("cluster {cluster} is not in the tree")))?;
        Ok(TrajectoryChoice {
            cluster,
            class: cluster_iri(m, cluster),
            trajectory: leaf.centroid_points.clone(),
            confidence: sel.confidence,
        })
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

#[cfg(test)]
mod tests {
    use super::*;

    fn nn(s: &str) -> NamedNode {
        NamedNode::new(format!("http://example.org/t#{s}")).unwrap()
    }

    fn t(s: &str, p: NamedNodeRef<'_>, o: impl Into<Term>) -> Triple {
        Triple::new(nn(s), p.into_owned(), o.into())
    }

    /// The trigger's cache: idle on data alone, busy as soon as a model, a prediction or a
    /// `forAction` is in the store (whichever write put it there), idle again once they are gone.
    #[test]
    fn the_trigger_is_idle_exactly_while_no_model_prediction_or_for_action_is_stored() {
        let kb = Kb::memory().unwrap();
        assert!(kb.trigger_idle().unwrap(), "an empty store");
        for i in 0..10 {
            kb.assert_triple(&t(&format!("x{i}"), rdf::TYPE, nn("Thing"))).unwrap();
        }
        assert!(kb.trigger_idle().unwrap(), "data only");
        // Data only, one at a time or in a batch, does not move the epoch: no lookups after it.
        let epoch = kb.trigger.epoch.load(Ordering::SeqCst);
        kb.assert_all(&[t("b1", rdf::TYPE, nn("Thing")), t("b2", am::PREDICTABLE, nn("Thing"))]).unwrap();
        kb.assert_triple(&t("x0", rdf::TYPE, nn("Other"))).unwrap();
        assert_eq!(kb.trigger.epoch.load(Ordering::SeqCst), epoch, "data only, single and batch");
        assert!(kb.trigger_idle().unwrap());
        let targets = [
            t("m", rdf::TYPE, am::ACTION_MODEL.into_owned()),
            t("p", rdf::TYPE, am::PREDICTION.into_owned()),
            t("m", am::FOR_ACTION, nn("Reaching")),
        ];
        for target in &targets {
            assert!(is_trigger_target(target));
            // one at a time, by a single assert and by a batch
            kb.assert_triple(target).unwrap();
            assert!(!kb.trigger_idle().unwrap(), "after asserting {target}");
            kb.retract_triple(target).unwrap();
            assert!(kb.trigger_idle().unwrap(), "after retracting {target}");
            kb.assert_all(&[t("y", rdf::TYPE, nn("Thing")), target.clone()]).unwrap();
            assert!(!kb.trigger_idle().unwrap(), "after owl_assert_all of {target}");
            kb.retract_triple(target).unwrap();
            assert!(kb.trigger_idle().unwrap());
        }
        assert!(!is_trigger_target(&t("m", rdf::TYPE, nn("Thing"))));
        assert!(!is_trigger_target(&t("m", am::PREDICTABLE, nn("Thing"))));
        // A load adds triples the cache has not seen: it looks again.
        let dir = tempfile::tempdir().unwrap();
        let f = dir.path().join("m.nt");
        std::fs::write(
            &f,
            format!("<{}> <{}> <{}> .\n", nn("m2").as_str(), rdf::TYPE.as_str(), am::ACTION_MODEL.as_str()),
        )
        .unwrap();
        kb.load(&f).unwrap();
        assert!(!kb.trigger_idle().unwrap(), "after a load that adds a model");
    }
}
