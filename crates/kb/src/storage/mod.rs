//! The storage layer: where the triples live. [`Storage::open`] is the one place where the
//! backend is chosen ([`Backing`]); everything above talks to a [`Storage`] and asks it what
//! differs between backends ([`Capabilities`]), never which backend it is.
//!
//! - `backend.rs`: the `Backend` trait every store implements, the capabilities;
//! - `embedded.rs`: oxigraph in memory (compacted) or on RocksDB (feature `rocksdb`);
//! - `remote.rs`: a SPARQL 1.1 server (`howmodels-sparql`);
//! - `cursor.rs`: answers one at a time ([`Triples`], [`Solutions`]), counted;
//! - `options.rs`: which store to open ([`Backing`]), from the options that choose it;
//! - `sparql.rs`: SPARQL text parsed with the knowledge base's prefixes, syntax errors located;
//! - `rdf_file.rs`: RDF files read and written.
//!
//! A third backend is a file next to `embedded.rs` and `remote.rs` implementing the trait, a
//! variant of [`Backing`] and its options in `options.rs`, its arm in [`Storage::open`] and a
//! variant of [`Location`]; nothing outside this directory changes.
//!
//! Every write bumps the change counter ([`Storage::generation`]) when it returns.

mod backend;
mod cursor;
mod embedded;
mod options;
mod rdf_file;
mod remote;
mod sparql;

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

use oxigraph::model::{NamedNode, NamedOrBlankNode, Term, Triple};

pub use backend::{Capabilities, Compaction};
pub use cursor::{Rows, Solutions, Triples};
pub use embedded::COMPACT_FLOOR;
pub use options::{backing, is_store_option, Backing, BadOption, OptionFault, OptionValue};
pub use rdf_file::MAX_RDF_BYTES;
pub use remote::DEFAULT_GRAPH;

use crate::error::{Error, Result};
use crate::names::Names;
use backend::Backend;
use cursor::{Cursor, Reads};

/// True when this build can open persistent knowledge bases (cargo feature `rocksdb`).
pub const PERSISTENT: bool = cfg!(feature = "rocksdb");

/// Where a knowledge base lives.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Location {
    /// In memory (lost on close).
    Memory,
    /// A RocksDB directory (feature `rocksdb`).
    Directory(PathBuf),
    /// A SPARQL 1.1 server: its query endpoint URL and the knowledge base's graph there.
    Sparql {
        /// The query endpoint.
        endpoint: String,
        /// The knowledge base's graph.
        graph: String,
    },
}

impl Location {
    /// The location as a name and its arguments: `memory`; `directory` and the directory;
    /// `sparql`, the endpoint and the graph (`kb_location/1`'s term, whatever the backend).
    pub fn parts(&self) -> (&'static str, Vec<String>) {
        match self {
            Location::Memory => ("memory", vec![]),
            Location::Directory(d) => ("directory", vec![d.display().to_string()]),
            Location::Sparql { endpoint, graph } => ("sparql", vec![endpoint.clone(), graph.clone()]),
        }
    }
}

/// The triples of a knowledge base, in the backend [`Storage::open`] chose.
pub struct Storage {
    backend: Box<dyn Backend>,
    location: Location,
    /// Bumped by every write (inserts, removals, loads, updates, learning).
    generation: AtomicU64,
    /// Open cursors and answers decoded (see `cursor.rs`).
    reads: Arc<Reads>,
}

impl Storage {
    /// Opens the store `backing` names: the one place where a backend is chosen. A server that
    /// does not answer fails here.
    pub fn open(backing: &Backing) -> Result<Storage> {
        let (backend, location): (Box<dyn Backend>, Location) = match backing {
            Backing::Memory => (Box::new(embedded::Embedded::memory()?), Location::Memory),
            Backing::Directory(dir) => (Box::new(embedded::Embedded::open(dir)?), Location::Directory(dir.clone())),
            Backing::Sparql { endpoint, graph } => (
                Box::new(remote::Remote::connect(endpoint.clone(), graph.clone())?),
                Location::Sparql { endpoint: endpoint.query.clone(), graph: graph.as_str().to_owned() },
            ),
        };
        Ok(Storage { backend, location, generation: AtomicU64::new(0), reads: Arc::default() })
    }

    /// Where the store lives.
    pub fn location(&self) -> &Location {
        &self.location
    }

    /// What the layers above may rely on.
    pub fn capabilities(&self) -> Capabilities {
        self.backend.capabilities()
    }

    /// The change counter: bumped by every write made through this storage.
    pub fn generation(&self) -> u64 {
        self.generation.load(Ordering::SeqCst)
    }

    /// `r` after bumping the change counter (when it is a success).
    fn wrote<T>(&self, r: Result<T>) -> Result<T> {
        if r.is_ok() {
            self.generation.fetch_add(1, Ordering::SeqCst);
        }
        r
    }

    /// Adds a triple to the default graph; true when it was new.
    pub fn insert(&self, t: &Triple) -> Result<bool> {
        self.wrote(self.backend.insert(t))
    }

    /// Adds many triples in one atomic write.
    pub fn insert_all(&self, ts: &[Triple]) -> Result<()> {
        self.wrote(self.backend.insert_all(ts))
    }

    /// Removes a triple from the default graph; true when it was there.
    pub fn remove(&self, t: &Triple) -> Result<bool> {
        self.wrote(self.backend.remove(t))
    }

    /// True when the default graph holds `t`.
    pub fn contains(&self, t: &Triple) -> Result<bool> {
        self.backend.contains(t)
    }

    /// The default graph's triples matching a pattern (`None` = any), in store order, one at a
    /// time: on the embedded store from a snapshot taken now, which costs the same whatever the
    /// store's size, holds no lock and decodes a triple only when asked for it.
    pub fn pattern(&self, s: Option<&NamedOrBlankNode>, p: Option<&NamedNode>, o: Option<&Term>) -> Triples {
        Triples::new(self.backend.pattern(s, p, o), Cursor::open(&self.reads))
    }

    /// Number of triples in the default graph (counting decodes no answer for anyone).
    pub fn len(&self) -> Result<usize> {
        self.backend.len()
    }

    /// True when the default graph is empty.
    pub fn is_empty(&self) -> Result<bool> {
        Ok(self.len()? == 0)
    }

    /// Loads an RDF file (format by extension, see `rdf_file.rs`) into the default graph in one
    /// atomic write; the number of triples.
    pub fn load(&self, path: &Path) -> Result<usize> {
        let (reader, parser) = rdf_file::open(path)?;
        let file = path.display().to_string();
        let mut triples = parser.for_reader(reader).map(|q| q.map(Triple::from).map_err(|e| Error::store(&file, e)));
        self.wrote(self.backend.load(&mut triples))
    }

    /// Writes the default graph to `path` (format by extension), the prefixes of `names`
    /// declared; the number of triples.
    pub fn save(&self, path: &Path, names: Names) -> Result<usize> {
        rdf_file::write(path, names, self.pattern(None, None, None))
    }

    /// A SPARQL SELECT or ASK over the default graph, the prefixes of `names` predeclared; the
    /// solutions one at a time.
    pub fn sparql(&self, query: &str, names: Names) -> Result<Solutions> {
        let q = sparql::query(query, names)?;
        Ok(Solutions::new(self.backend.query(&q)?, Cursor::open(&self.reads)))
    }

    /// A SPARQL 1.1 Update, atomic, its default graph the knowledge base's, the prefixes of
    /// `names` predeclared.
    pub fn sparql_update(&self, update: &str, names: Names) -> Result<()> {
        let u = sparql::update(update, names)?;
        self.wrote(self.backend.update(&u))
    }

    /// One atomic write: for each `(graph, triples)`, what was last written through that graph
    /// is removed and `triples` added (each recorded in the graph, except those the default
    /// graph holds otherwise); and `also_remove` is removed from the default graph.
    pub fn replace_graphs(&self, parts: &[(NamedNode, Vec<Triple>)], also_remove: &[Triple]) -> Result<()> {
        self.wrote(self.backend.replace_graphs(parts, also_remove))
    }

    /// Flushes a persistent store's buffers (no-op elsewhere).
    pub fn flush(&self) -> Result<()> {
        self.backend.flush()
    }

    /// Rebuilds an in-memory store, freeing what removed triples still hold; `None` where there
    /// is nothing to do.
    pub fn compact(&self) -> Result<Option<Compaction>> {
        self.backend.compact()
    }

    /// Compactions of the in-memory store so far.
    pub fn compactions(&self) -> u64 {
        self.backend.compactions()
    }

    /// Cursors of this storage not yet dropped.
    pub fn open_cursors(&self) -> u64 {
        self.reads.open()
    }

    /// Answers (triples, solutions) its cursors decoded so far.
    pub fn decoded(&self) -> u64 {
        self.reads.decoded()
    }
}
