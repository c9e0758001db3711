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
//! - [`remote`]: the knowledge base on a SPARQL 1.1 server (`howmodels-sparql`).

//!
//! # Example
//!
//! Segments asserted as action individuals, read back with SPARQL:
//!
//! ```
//! use howmodels_core::Segment;
//! use howmodels_kb::{actions, Kb};
//!
//! let kb = Kb::memory()?;
//! let reach = Segment::new("r1", vec![[0.0, 0.0, 0.0], [0.1, 0.0, 0.05], [0.2, 0.0, 0.08], [0.3, 0.0, 0.1]]);
//! actions::assert_segments(&kb, &[reach])?;
//! let rows = kb.sparql_select("SELECT ?a WHERE { ?a a ?c }")?;
//! assert!(!rows.rows.is_empty());
//! // A name that is not an RDF term is an error naming it.
//! assert!(howmodels_kb::names::resolve_name("nope:x").unwrap_err().to_string().contains("nope"));
//! # Ok::<(), howmodels_kb::Error>(())
//! ```

pub mod actions;
pub mod cursor;
pub mod error;
pub mod model;
pub mod names;
pub mod options;
pub mod owl;
pub mod prediction;
pub mod rdfxml;
pub mod remote;
pub mod spec;
pub mod store;
pub mod vocab;

pub use cursor::{Solutions, Triples};
pub use error::{Error, Result};
pub use model::{ClusterInfo, KbConfig, RuleInfo, Status, TrajectoryChoice};
pub use names::{Arg, Names, Short};
pub use spec::{ModelSpec, TrainingSet};
pub use store::{Compaction, Kb, Location, Rows, COMPACT_FLOOR, PERSISTENT};
