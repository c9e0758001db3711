//! Paper V: semantic action models (GrAM).
//!
//! An intensional model ([`Spec`]: observables, predictable, training set) is learned into an
//! extensional one ([`ActionModel`]): rules from observable values to trajectory clusters, and
//! the Table-I-style view of every observed combination of values.
//!
//! - [`learn`] grows a C4.5-style decision tree over the categorical observables (multiway
//!   splits, gain ratio, minimum support, pessimistic-error pruning), then reads minimal rules
//!   off it (module `rules`).
//! - [`ActionModel::select`] is the robot's use (context -> cluster), [`anchor_trajectory`]
//!   maps the cluster's mean trajectory into a robot's world coordinates
//!   ([`select_trajectory`] does both); [`select_path`] conditions the cluster's movement
//!   primitive on the robot's start, goal and via-points instead (module `path`).
//! - [`ActionModel::predict`] and [`classify_and_predict`] are the human's (trajectory -> cluster
//!   -> distribution over observable values); [`accuracy_by_fraction`] evaluates them on partly
//!   observed trajectories; [`predict_with`] also predicts by the clusters' primitives
//!   ([`PredictMethod::Promp`], module `predict`).
//!
//! CONTRACT (agreed between the GrAM and knowledge-base work; keep these names and shapes):
//! - [`Spec`], [`Instance`], [`UNKNOWN`], [`Rule`], [`TableRow`], [`LearnParams`]
//!   `{ min_support, confidence_factor, seed }` with `Default`;
//! - `pub fn learn(instances: &[Instance], spec: &Spec, params: &LearnParams) -> Result<ActionModel>`;
//! - `pub struct ActionModel { pub spec: Spec, pub rules: Vec<Rule>, pub table: Vec<TableRow>, .. }`
//!   (serde), with `select(&self, context: &BTreeMap<String, String>) -> Result<Selection>`
//!   (robot: context -> cluster; `Selection { cluster: Option<usize>, confidence: f64,
//!   matched: Vec<(String, String)>, exact: bool }`) and
//!   `predict(&self, cluster: usize) -> BTreeMap<String, BTreeMap<String, f64>>`
//!   (human: cluster -> observable -> value -> probability);
//! - in `kb::owl`: `pub fn model_triples(spec: &Spec, model: &ActionModel, clusters: &ClusterModel)
//!   -> Vec<oxigraph::model::Triple>` (the learned OWL classes) and writers to Turtle / RDF-XML.

mod c45;
mod eval;
mod model;
mod path;
mod predict;
mod report;
mod rules;
mod select;

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

pub use eval::{
    accuracy_by_fraction, accuracy_by_fraction_with, classify_and_predict, holdout_split, known_components,
    FractionAccuracy, HumanPrediction,
};
pub use model::{learn, ActionModel, LearnParams, ACTION_MODEL_VERSION};
pub use path::{conditioned_path, select_path, PathRequest};
pub use predict::{predict_with, promp_posterior, ClusterPosterior, PredictMethod};
pub use select::{anchor_trajectory, mean_trajectory, select_trajectory, Anchor, Selection, WorldFrame};

use crate::cluster::Assignment;
use crate::error::{Error, Result};
use crate::trajectory::Segment;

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

/// The predictable of the paper's `reachTrajModel`: the cluster's mean trajectory.
pub const TRAJECTORY_MEAN: &str = "trajectory-Mean";

impl Spec {
    /// A spec predicting [`TRAJECTORY_MEAN`].
    pub fn new(name: impl Into<String>, action: impl Into<String>, observables: &[&str]) -> Self {
        Spec {
            name: name.into(),
            action: action.into(),
            observables: observables.iter().map(|s| s.to_string()).collect(),
            predictable: TRAJECTORY_MEAN.to_string(),
        }
    }

    /// Checks the spec: a name, an action, at least one observable, none twice, none empty.
    pub fn validate(&self) -> Result<()> {
        if self.name.trim().is_empty() {
            return Err(Error::param("name", "the model needs a name"));
        }
        if self.action.trim().is_empty() {
            return Err(Error::param("action", "the model needs an action class"));
        }
        if self.observables.is_empty() {
            return Err(Error::param("observables", "at least one observable is needed"));
        }
        let mut seen = std::collections::BTreeSet::new();
        for o in &self.observables {
            if o.trim().is_empty() {
                return Err(Error::param("observables", "an observable name is empty"));
            }
            if !seen.insert(o.as_str()) {
                return Err(Error::param("observables", format!("`{o}` is listed twice")));
            }
        }
        Ok(())
    }
}

/// One training instance: its observable values and its trajectory cluster.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Instance {
    /// Segment / action individual id.
    pub id: String,
    /// Observable -> value (a class local name such as `Cup`, or a literal's text). An absent
    /// observable is the value [`UNKNOWN`].
    pub values: BTreeMap<String, String>,
    /// Leaf cluster id from CLUSTERTRAJ (outliers placed by CLASSIFYTRAJ with the finished tree).
    pub cluster: usize,
    /// True when the clustering flagged the trajectory as an outlier.
    pub outlier: bool,
}

impl Instance {
    /// The value of `observable`, [`UNKNOWN`] when absent (or empty).
    pub fn value(&self, observable: &str) -> &str {
        match self.values.get(observable) {
            Some(v) if !v.is_empty() => v,
            _ => UNKNOWN,
        }
    }
}

/// The value of an observable an instance does not have.
pub const UNKNOWN: &str = "unknown";

/// One learned rule: if every condition holds, the trajectory is of `cluster`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Rule {
    /// `(observable, value)` pairs, all of which must hold; minimal (see the learner), in the
    /// spec's observable order.
    pub conditions: Vec<(String, String)>,
    /// Predicted cluster id.
    pub cluster: usize,
    /// Training instances the rule covers.
    pub support: usize,
    /// Share of those instances that are in `cluster`.
    pub confidence: f64,
}

impl Rule {
    /// True when every condition holds in `context` (an absent observable is [`UNKNOWN`]).
    pub fn covers(&self, context: &BTreeMap<String, String>) -> bool {
        self.conditions.iter().all(|(o, v)| context_value(context, o) == v)
    }
}

/// One row of the full table (Table I): an observed combination of values.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TableRow {
    /// `(observable, value)` for every observable of the spec, in its order.
    pub values: Vec<(String, String)>,
    /// Majority cluster of the training instances with these values (ties: smallest id).
    pub cluster: usize,
    /// Training instances with these values.
    pub support: usize,
    /// Instances per cluster.
    pub counts: BTreeMap<usize, usize>,
    /// The cluster the learned rules give these values (may differ from `cluster` where the
    /// learner pruned noise away).
    pub predicted: usize,
}

/// The value of `observable` in a context; absent or empty is [`UNKNOWN`].
pub fn context_value<'a>(context: &'a BTreeMap<String, String>, observable: &str) -> &'a str {
    match context.get(observable) {
        Some(v) if !v.is_empty() => v,
        _ => UNKNOWN,
    }
}

/// Training instances from clustered segments: `assignments[i]` is the cluster of
/// `segments[i]` (as [`cluster_traj`](crate::cluster::cluster_traj) returns them), the values
/// are the segments' `observables` restricted to the spec's (absent ones are [`UNKNOWN`]).
/// Values are taken as they are: resolving individuals to their classes is the caller's job.
pub fn instances(segments: &[Segment], assignments: &[Assignment], spec: &Spec) -> Result<Vec<Instance>> {
    if segments.len() != assignments.len() {
        return Err(Error::Lengths {
            what: "segments and assignments",
            left: segments.len(),
            right: assignments.len(),
        });
    }
    segments
        .iter()
        .zip(assignments)
        .map(|(s, a)| {
            if s.id != a.id {
                return Err(Error::Segment {
                    id: s.id.clone(),
                    message: format!("assigned as `{}`: segments and assignments are not in the same order", a.id),
                });
            }
            let values = spec
                .observables
                .iter()
                .map(|o| {
                    (
                        o.clone(),
                        s.observables.get(o).filter(|v| !v.is_empty()).cloned().unwrap_or_else(|| UNKNOWN.to_string()),
                    )
                })
                .collect();
            Ok(Instance { id: s.id.clone(), values, cluster: a.cluster, outlier: a.outlier })
        })
        .collect()
}
