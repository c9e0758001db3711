//! What the models layer keeps of a knowledge base: its [`KbConfig`], the registry of learned
//! models, the learn lock and the trigger's cache ([`Models`]), and the types its answers use.
//!
//! # Locks
//! `learn_lock` serialises learning; the registry lock is held only to read or swap an entry,
//! never while learning or while waiting for `learn_lock`. The store is the storage layer's
//! (concurrent readers and writers; each write atomic), so asserting threads never wait for
//! learning.

use std::collections::BTreeMap;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex, MutexGuard};

use oxigraph::model::NamedNode;

use super::config::KbConfig;
use crate::error::Result;
use crate::graph::Graph;
use crate::names::Names;
use crate::owl::ModelTerms;
use crate::storage::Storage;
use howmodels_core::cluster::ClusterModel;
use howmodels_core::gram::{ActionModel, Spec};
use howmodels_core::trajectory::Point;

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
    /// The IRIs it is written with (the spec's and the training data's, see `owl.rs`).
    pub terms: ModelTerms,
    /// The storage generation at which the training set last had this fingerprint.
    pub(crate) checked_generation: AtomicU64,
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
    Learned {
        /// Training instances.
        instances: usize,
        /// Clusters (leaves of the tree).
        clusters: usize,
        /// Rules.
        rules: usize,
    },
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

/// Whether the model trigger has anything to look at (`Models::trigger_idle`): `epoch` counts
/// the writes that added triples it may read (every write but removals and inserts in which no
/// triple passes `is_trigger_target`), noted after each such write; `idle_at` is the epoch at
/// which the store was last found to hold no model, prediction or `forAction`.
#[derive(Debug)]
pub(crate) struct TriggerCache {
    pub(crate) epoch: AtomicU64,
    pub(crate) idle_at: AtomicU64,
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

/// The models of a knowledge base.
#[derive(Default)]
pub struct Models {
    registry: Mutex<BTreeMap<String, ModelEntry>>,
    /// Serialises learning (never held while taking the registry in the other order).
    learn_lock: Mutex<()>,
    pub(crate) trigger: TriggerCache,
    config: Mutex<KbConfig>,
}

impl Models {
    /// Models learned with `config`.
    pub fn new(config: KbConfig) -> Models {
        Models { config: Mutex::new(config), ..Models::default() }
    }

    /// The learning parameters (a copy).
    pub fn config(&self) -> KbConfig {
        self.config.lock().unwrap_or_else(|e| e.into_inner()).clone()
    }

    /// The name resolution (its KnowRob namespace).
    pub fn names(&self) -> Names {
        self.config.lock().unwrap_or_else(|e| e.into_inner()).names
    }

    /// Replaces the learning parameters (later learning uses them).
    pub fn set_config(&self, c: KbConfig) -> Result<()> {
        c.validate()?;
        *self.config.lock().unwrap_or_else(|e| e.into_inner()) = c;
        Ok(())
    }

    /// The graph of `storage` read with this knowledge base's names.
    pub fn graph<'a>(&self, storage: &'a Storage) -> Graph<'a> {
        Graph::new(storage, self.names())
    }

    /// The registry entry of `m`, if any.
    pub(crate) fn cached(&self, m: &NamedNode) -> Option<ModelEntry> {
        self.registry.lock().unwrap_or_else(|e| e.into_inner()).get(m.as_str()).cloned()
    }

    /// Records `e` as the entry of `m`.
    pub(crate) fn record(&self, m: &NamedNode, e: ModelEntry) {
        self.registry.lock().unwrap_or_else(|e| e.into_inner()).insert(m.as_str().to_string(), e);
    }

    /// Holds the learn lock.
    pub(crate) fn learning(&self) -> MutexGuard<'_, ()> {
        self.learn_lock.lock().unwrap_or_else(|e| e.into_inner())
    }
}
