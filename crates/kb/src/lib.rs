//! The RDF knowledge base (oxigraph, or a SPARQL 1.1 server): vocabularies, name resolution,
//! actions and learned models as triples. Knows the core's types, not Prolog (the SWI-Prolog
//! predicates in the root package `howmodels` are a thin layer over this crate).
//!
//! In layers, each importing only those below it (`scripts/check_import_cycles.py` checks that
//! no two files import each other, directly or through others):
//!
//! 1. vocabulary and pure helpers: [`error`], [`vocab`], [`names`] (short names / prefixed names
//!    / IRIs / literals -> RDF terms and back), [`rdfxml`] (DOCTYPE entity expansion), [`owl`]
//!    (learned action models as OWL classes, the trajectory literal), [`actions`] (segments as
//!    KnowRob-style action individuals);
//! 2. [`storage`]: where the triples live, the one place a backend is chosen (oxigraph in
//!    memory or on RocksDB with the `rocksdb` feature, a SPARQL 1.1 server), cursors,
//!    compaction, SPARQL and RDF files;
//! 3. [`graph`]: reads of the triples: specs, training sets, values, predictions' questions;
//! 4. [`models`]: the learning parameters, the registry of learned models, learning, the
//!    trigger, the answers of models and of AM-EvA's `Prediction` individuals;
//! 5. [`kb`]: [`Kb`], the facade, and [`OpenOptions`] for [`Kb::open_with`].
//!
//! # Example
//!
//! Segments asserted as action individuals, read back with SPARQL:
//!
//! ```
//! use howmodels_core::Segment;
//! use howmodels_kb::Kb;
//!
//! let kb = Kb::memory()?;
//! let reach = Segment::new("r1", vec![[0.0, 0.0, 0.0], [0.1, 0.0, 0.05], [0.2, 0.0, 0.08], [0.3, 0.0, 0.1]]);
//! kb.assert_segments(&[reach])?;
//! let rows = kb.sparql_select("SELECT ?a WHERE { ?a a ?c }")?;
//! assert!(!rows.rows.is_empty());
//! // A name that is not an RDF term is an error naming it.
//! assert!(howmodels_kb::names::resolve_name("nope:x").unwrap_err().to_string().contains("nope"));
//! # Ok::<(), howmodels_kb::Error>(())
//! ```

pub mod actions;
pub mod error;
pub mod graph;
pub mod kb;
pub mod models;
pub mod names;
pub mod owl;
pub mod rdfxml;
pub mod storage;
pub mod vocab;

pub use error::{Error, Result};
pub use graph::{ModelSpec, TrainingSet};
pub use kb::{Kb, OpenOptions};
pub use models::{ClusterInfo, KbConfig, OptValue, RuleInfo, Status, TrajectoryChoice};
pub use names::{Arg, Names, Short};
pub use storage::{
    Backing, Capabilities, Compaction, Location, Rows, Solutions, Triples, COMPACT_FLOOR, MAX_RDF_BYTES, PERSISTENT,
};
