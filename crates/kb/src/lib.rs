//! The RDF knowledge base (oxigraph): vocabularies, name resolution, the store, actions and
//! learned models as triples. Knows the core's types, not Prolog (the SWI-Prolog predicates in
//! the root package `howmodels` are a thin layer over this crate).
//!
//! - [`names`]: short names / prefixed names / IRIs / literals -> RDF terms and back;
//! - [`store`]: [`Kb`], the oxigraph store (memory, or RocksDB with the `rocksdb` feature),
//!   load / save / SPARQL;
//! - [`cursor`]: answers one at a time (triple patterns, SPARQL) from a snapshot;
//! - [`actions`]: segments as KnowRob-style action individuals;
//! - [`spec`]: action-model specs and the training sets they name;
//! - [`model`]: learning, the registry, the trigger and the queries of learned models;
//! - [`owl`]: learned action models as OWL classes, the trajectory literal (GrAM work);
//! - [`prediction`]: AM-EvA's `Prediction` individuals, answered by the models;
//! - [`options`]: the learning parameters by name;
//! - [`rdfxml`]: DOCTYPE entity expansion for RDF/XML input;
//! - [`compat`]: the seam between the store and the GrAM learner / OWL writer.

pub mod error;
pub mod vocab;
pub mod owl;
pub mod names;
pub mod rdfxml;
pub mod compat;
pub mod store;
pub mod cursor;
pub mod actions;
pub mod spec;
pub mod model;
pub mod options;
pub mod prediction;

pub use error::{Error, Result};
pub use model::{ClusterInfo, KbConfig, RuleInfo, Selection, Status};
pub use spec::{ModelSpec, TrainingSet};
pub use cursor::{Solutions, Triples};
pub use names::{Arg, Names, Short};
pub use store::{Compaction, Kb, Location, Rows, COMPACT_FLOOR, PERSISTENT};
