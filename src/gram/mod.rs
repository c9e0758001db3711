//! Paper V: semantic action models (GrAM).
//!
//! An intensional model ([`Spec`]: observables, predictable, training set) is learned into an
//! extensional one ([`ActionModel`]): rules from observable values to trajectory clusters.
//!
//! CONTRACT (agreed between the GrAM and knowledge-base work; keep these names and shapes):
//! the types below, and (to be written)
//! - `pub struct LearnParams { pub min_support: usize, pub confidence_factor: f64, pub seed: u64 }`
//!   with `Default`;
//! - `pub fn learn(instances: &[Instance], spec: &Spec, params: &LearnParams) -> Result<ActionModel>`;
//! - `pub struct ActionModel { pub spec: Spec, pub rules: Vec<Rule>, pub table: Vec<TableRow>, .. }`
//!   (serde), with `select(&self, context: &BTreeMap<String, String>) -> Result<Selection>`
//!   (robot: context -> cluster; `Selection { cluster: Option<usize>, confidence: f64,
//!   matched: Vec<(String, String)>, exact: bool }`) and
//!   `predict(&self, cluster: usize) -> BTreeMap<String, BTreeMap<String, f64>>`
//!   (human: cluster -> observable -> value -> probability);
//! - in `kb::owl`: `pub fn model_triples(spec: &Spec, model: &ActionModel, clusters: &ClusterModel)
//!   -> Vec<oxigraph::model::Triple>` (the learned OWL classes) and writers to Turtle / RDF-XML.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

/// The intensional model: what to learn from what.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Spec {
    /// Model name (e.g. `reachTrajModel`).
    pub name: String,
    /// Action class local name of the training set (e.g. `Reaching`).
    pub action: String,
    /// Observable property local names (e.g. `objectActedOn`, `bodyPartsUsed`).
    pub observables: Vec<String>,
    /// The predictable (e.g. `trajectory-Mean`).
    pub predictable: String,
}

/// One training instance: its observable values and its trajectory cluster.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Instance {
    /// Segment / action individual id.
    pub id: String,
    /// Observable -> value (a class local name such as `Cup`, or a literal's text). An absent
    /// observable is the value [`UNKNOWN`].
    pub values: BTreeMap<String, String>,
    /// Leaf cluster id from CLUSTERTRAJ (outliers classified down the tree).
    pub cluster: usize,
    /// True when the clustering flagged the trajectory as an outlier.
    pub outlier: bool,
}

/// The value of an observable an instance does not have.
pub const UNKNOWN: &str = "unknown";

/// One learned rule: if every condition holds, the trajectory is of `cluster`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Rule {
    /// `(observable, value)` pairs, all of which must hold; minimal (see the learner).
    pub conditions: Vec<(String, String)>,
    /// Predicted cluster id.
    pub cluster: usize,
    /// Training instances the rule covers.
    pub support: usize,
    /// Share of those instances that are in `cluster`.
    pub confidence: f64,
}
