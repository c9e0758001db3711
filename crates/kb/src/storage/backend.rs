//! What a backend of the knowledge base does: the [`Backend`] trait, the only interface between
//! the storage layer's [`super::Storage`] (which chooses the backend) and the stores it can
//! choose (`embedded.rs`: oxigraph in memory or on RocksDB; `remote.rs`: a SPARQL 1.1 server).
//!
//! A backend holds the knowledge base's triples in its default graph (a named graph of the
//! server on a SPARQL server) and the records of what learning wrote in named graphs of their
//! own ([`Backend::replace_graphs`]). Nothing above the storage layer knows which backend it
//! talks to: what differs between them and matters above is said by [`Capabilities`].

use oxigraph::model::{NamedNode, NamedOrBlankNode, Term, Triple};

use super::cursor::{SolutionSource, TripleSource};
use crate::error::Result;

/// What differs between backends and matters to the layers above the storage.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Capabilities {
    /// Other processes write to the same store (a SPARQL server): this process's change counter
    /// does not tell whether the store changed, and the store can never be known to hold no
    /// model without looking.
    pub shared: bool,
    /// A blank node read from the store can be named in a later call (false on a SPARQL server:
    /// in a request a blank node is a variable or refused, see `remote.rs`).
    pub stable_blank_nodes: bool,
}

/// What a compaction of an in-memory store did.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Compaction {
    /// Quads copied into the new store (every graph).
    pub quads: usize,
    /// Removals it collected (counted since the previous compaction).
    pub removed: u64,
}

/// A SPARQL query, parsed with the knowledge base's prefixes.
pub(crate) struct Query {
    /// The parsed query (what the embedded store evaluates).
    pub parsed: spargebra::Query,
    /// The text as given, with the prefixes declared in front (what a server is sent).
    pub text: String,
}

/// A SPARQL 1.1 Update, parsed with the knowledge base's prefixes.
pub(crate) struct Update {
    /// The parsed update; its default graph is the knowledge base's.
    pub parsed: spargebra::Update,
}

/// A store the knowledge base can live in. Every method takes `&self` and may be called from
/// many threads at once; each write is atomic (one transaction, or one request to a server).
pub(crate) trait Backend: Send + Sync {
    /// What the layers above may rely on.
    fn capabilities(&self) -> Capabilities;

    /// Adds `t` to the default graph; true when it was not there.
    fn insert(&self, t: &Triple) -> Result<bool>;

    /// Adds every triple in one atomic write.
    fn insert_all(&self, ts: &[Triple]) -> Result<()>;

    /// Adds the triples of a parsed RDF file in one atomic write; their number. The iterator
    /// yields the file's syntax errors, which abort the write.
    fn load(&self, triples: &mut dyn Iterator<Item = Result<Triple>>) -> Result<usize>;

    /// Removes `t` from the default graph; true when it was there.
    fn remove(&self, t: &Triple) -> Result<bool>;

    /// True when the default graph holds `t`.
    fn contains(&self, t: &Triple) -> Result<bool>;

    /// The default graph's triples matching a pattern (`None` = any), one at a time.
    fn pattern(&self, s: Option<&NamedOrBlankNode>, p: Option<&NamedNode>, o: Option<&Term>) -> TripleSource;

    /// Number of triples in the default graph.
    fn len(&self) -> Result<usize>;

    /// The solutions of a SELECT or ASK query over the default graph.
    fn query(&self, q: &Query) -> Result<SolutionSource>;

    /// Runs a SPARQL 1.1 Update atomically, the default graph being the knowledge base's.
    fn update(&self, u: &Update) -> Result<()>;

    /// One atomic write: for each `(graph, triples)`, the triples last written through that
    /// graph are removed from the default graph and from it, then `triples` are added to both,
    /// except those the default graph holds otherwise (asserted by someone else: not the
    /// graph's to remove later); and `also_remove` is removed from the default graph.
    fn replace_graphs(&self, parts: &[(NamedNode, Vec<Triple>)], also_remove: &[Triple]) -> Result<()>;

    /// Makes every write so far durable (no-op where each write is).
    fn flush(&self) -> Result<()> {
        Ok(())
    }

    /// Frees what removed triples still hold; `None` where there is nothing to do.
    fn compact(&self) -> Result<Option<Compaction>> {
        Ok(None)
    }

    /// Compactions done so far.
    fn compactions(&self) -> u64 {
        0
    }
}
