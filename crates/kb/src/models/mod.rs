//! The models layer: action models learned from the knowledge base's specs and training sets,
//! the registry of learned models, the trigger that learns when a spec is complete, and the
//! answers of models and of AM-EvA's `Prediction` individuals. Reads go through
//! [`crate::graph`], writes through [`crate::storage`].
//!
//! - `config.rs`: the learning parameters ([`KbConfig`]) and the options by name;
//! - `state.rs`: [`Models`] (config, registry, learn lock, the trigger's cache), [`Status`] and
//!   the answer types;
//! - `predict.rs`: a prediction's answers, a pure function of question, spec and models;
//! - `learn.rs`: learning, stored models read back, freshness, predictions answered;
//! - `query.rs`: rules, clusters, select, classify, predict;
//! - `path.rs`: select with the cluster's primitive conditioned on start, goal, via-points;
//! - `trigger.rs`: the writes of the knowledge base and the trigger.

mod config;
mod learn;
mod path;
mod predict;
mod query;
mod state;
mod trigger;

pub use config::{KbConfig, OptValue, NAMES as OPTION_NAMES};
pub use predict::{answers, error_answer};
pub use state::{ClusterInfo, LearnedModel, ModelEntry, Models, RuleInfo, Status, TrajectoryChoice};
