//! Graph reads: what the layers above read from the knowledge base's triples, whatever the
//! backend ([`crate::storage`]).
//!
//! - `read.rs`: [`Graph`], the default graph read with the knowledge base's names;
//! - `values.rs`: observable values read back from action individuals;
//! - `spec.rs`: action-model specs and the training sets they name;
//! - `promps.rs`: a learned model's movement primitives, from its cluster classes;
//! - `question.rs`: AM-EvA's `Prediction` individuals, their questions and what touches them.

mod promps;
mod question;
mod read;
mod spec;
mod values;

pub use question::{Question, QuestionNode};
pub use read::{as_node, Graph};
pub use spec::{ModelSpec, TrainingSet};
