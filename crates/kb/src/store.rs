//! The store: an oxigraph [`Store`] (in memory, or on disk with the `rocksdb` feature) plus the
//! registry of learned models. Every method takes `&self`: oxigraph's store is safe to share
//! between threads, and the registry sits behind its own locks (see [`super::model`]).
//!
//! # Atomicity and durability
//! Every write is one oxigraph call or one oxigraph transaction: [`Kb::insert_all`] (a segments
//! file), [`Kb::load`] (an RDF file) and the learned model (`replace_learned` in
//! [`super::model`]) are each a single transaction. On RocksDB a transaction is one write batch,
//! i.e. one record of the write-ahead log, which recovery replays whole or not at all; the WAL
//! is written (not fsynced) before the call returns, so a killed process (SIGKILL) loses nothing
//! that was acknowledged, and never half of a file or of a model. (A power cut may lose the last
//! writes, not tear them.) Oxigraph's bulk loader, which is *not* atomic by default on RocksDB
//! (it ingests several SST files), is not used.
//!
//! # Compaction of the in-memory store
//! Oxigraph 0.5's in-memory store never frees a removed triple: the node stays in its indexes
//! with its version history (a retract and re-assert of the same triple grows that history),
//! and the strings stay in its dictionary ("TODO: garbage collection" in
//! `oxigraph/src/storage/memory.rs`; it has no API to collect them). So the knowledge base counts
//! removals, and once they exceed `max(`[`COMPACT_FLOOR`]`, live triples)` it rebuilds the
//! in-memory store from its current quads (same triples, same named graphs, same iteration
//! order) and swaps it in. The rebuild holds the write gate exclusively: writers hold it shared
//! for the whole of their write (including read-then-write sequences and transactions), so no
//! write lands in the old store after it was copied. Readers never wait for a rebuild: they
//! read the old store, complete and current since no write can happen meanwhile, until the
//! swap. The cost is amortised: a rebuild of `n` live triples happens after at least `n`
//! removals. A persistent store needs none of this (RocksDB deletes, and compacts itself).

use std::collections::BTreeMap;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, Mutex, RwLock, RwLockReadGuard};

use oxigraph::io::{RdfFormat, RdfParser};
use oxigraph::model::{GraphNameRef, NamedNode, NamedNodeRef, NamedOrBlankNode, Quad, Term, Triple};
use oxigraph::sparql::{QueryResults, SparqlEvaluator};
use oxigraph::store::Store;

use super::cursor::{Cursor, Reads, Solutions, Triples};
use super::remote::{Remote, RemoteAnswer};

use super::model::{KbConfig, ModelEntry};
use crate::error::{Error, Result};

/// Where a knowledge base lives.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Location {
    /// In memory (lost on close).
    Memory,
    /// A RocksDB directory (feature `rocksdb`).
    Directory(PathBuf),
    /// A SPARQL 1.1 server: its query endpoint URL and the knowledge base's graph there (see
    /// [`super::remote`]).
    Sparql { endpoint: String, graph: String },
}

/// Largest RDF file [`Kb::load`] accepts (bytes).
pub const MAX_RDF_BYTES: u64 = 4 << 30;

/// Removals an in-memory store tolerates before a compaction even when it holds fewer live
/// triples (see the module doc).
pub const COMPACT_FLOOR: u64 = 10_000;

/// The knowledge base.
pub struct Kb {
    /// The current store. Held only to clone it (an `Arc` inside) or to swap it.
    store: RwLock<Store>,
    /// Writers hold it shared for the whole of a write, compaction exclusively.
    write_gate: RwLock<()>,
    churn: Churn,
    location: Location,
    /// Bumped by every change made through this API (inserts, removals, loads, learning).
    generation: AtomicU64,
    pub(crate) models: Mutex<BTreeMap<String, ModelEntry>>,
    /// Serialises learning (never held while taking `models` in the other order).
    pub(crate) learn_lock: Mutex<()>,
    /// Whether the trigger has anything to look at (see [`super::model::TriggerCache`]).
    pub(crate) trigger: super::model::TriggerCache,
    pub(crate) config: Mutex<KbConfig>,
    /// Open cursors and answers decoded (see [`super::cursor`]).
    reads: Arc<Reads>,
    /// The server, when the knowledge base lives on one: every read and write goes there, and
    /// `store` stays empty.
    remote: Option<Remote>,
}

pub(crate) fn store_err(what: &str, e: impl Into<crate::error::Source>) -> Error {
    Error::store(what, e)
}

/// A SELECT result: variable names and rows (a `None` is an unbound variable).
#[derive(Clone, Debug, PartialEq)]
pub struct Rows {
    /// Variable names in projection order, without `?`.
    pub variables: Vec<String>,
    /// One row per solution.
    pub rows: Vec<Vec<Option<Term>>>,
}

/// True when this build can open persistent knowledge bases (cargo feature `rocksdb`).
pub const PERSISTENT: bool = cfg!(feature = "rocksdb");

/// Removal bookkeeping of the in-memory store (see the module doc).
#[derive(Default)]
struct Churn {
    /// Triples removed since the last compaction.
    removed: AtomicU64,
    /// Estimate of the live quads: exact after a compaction, then plus inserts (a re-insert
    /// may count twice: an overestimate only delays a compaction) minus removals.
    live: AtomicU64,
    /// A compaction is running (the others do not queue up behind it).
    running: AtomicBool,
    /// Compactions done.
    done: AtomicU64,
}

/// Clears [`Churn::running`] when dropped.
struct Running<'a>(&'a AtomicBool);

impl Drop for Running<'_> {
    fn drop(&mut self) {
        self.0.store(false, Ordering::SeqCst);
    }
}

/// What a write changed, for the compaction bookkeeping.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Changes {
    pub added: u64,
    pub removed: u64,
    /// The triples added are none the model trigger reads (see
    /// [`super::model::is_trigger_target`]).
    pub inert: bool,
}

/// What a compaction did.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Compaction {
    /// Quads copied into the new store (every graph).
    pub quads: usize,
    /// Removals it collected (counted since the previous compaction).
    pub removed: u64,
}

impl Kb {
    fn with_store(store: Store, location: Location) -> Kb {
        Kb {
            store: RwLock::new(store),
            write_gate: RwLock::new(()),
            churn: Churn::default(),
            location,
            generation: AtomicU64::new(0),
            models: Mutex::new(BTreeMap::new()),
            learn_lock: Mutex::new(()),
            trigger: super::model::TriggerCache::default(),
            config: Mutex::new(KbConfig::default()),
            reads: Arc::default(),
            remote: None,
        }
    }

    /// The knowledge base in the graph `graph` of the SPARQL server at `endpoint` (see
    /// [`super::remote`]); fails when the server does not answer.
    pub fn sparql_server(endpoint: howmodels_sparql::Endpoint, graph: NamedNode) -> Result<Kb> {
        let location = Location::Sparql { endpoint: endpoint.query.clone(), graph: graph.as_str().to_owned() };
        let remote = Remote::connect(endpoint, graph)?;
        let mut kb = Kb::with_store(Store::new().map_err(|e| store_err("in-memory store", e))?, location);
        kb.remote = Some(remote);
        Ok(kb)
    }

    /// The server of a knowledge base that lives on one.
    pub(crate) fn remote(&self) -> Option<&Remote> {
        self.remote.as_ref()
    }

    /// A fresh in-memory knowledge base.
    pub fn memory() -> Result<Kb> {
        Ok(Kb::with_store(Store::new().map_err(|e| store_err("in-memory store", e))?, Location::Memory))
    }

    /// Opens (or creates) a persistent knowledge base in `dir` (needs the `rocksdb` feature).
    /// Writes are durable once the call that made them returns (RocksDB's write-ahead log).
    #[cfg(feature = "rocksdb")]
    pub fn open(dir: &Path) -> Result<Kb> {
        std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
        let store = Store::open(dir).map_err(|e| store_err(&format!("opening {}", dir.display()), e))?;
        Ok(Kb::with_store(store, Location::Directory(dir.to_path_buf())))
    }

    /// Opens (or creates) a persistent knowledge base in `dir`: this build has no `rocksdb`
    /// feature, so it always fails with an explanation.
    #[cfg(not(feature = "rocksdb"))]
    pub fn open(dir: &Path) -> Result<Kb> {
        Err(Error::Unsupported { message: format!(
            "cannot open {}: this build of howmodels has no persistent store (rebuild with `cargo build --features prolog,rocksdb`)",
            dir.display()
        ) })
    }

    /// Where the store lives.
    pub fn location(&self) -> &Location {
        &self.location
    }

    /// Change counter (see the field doc).
    pub fn generation(&self) -> u64 {
        self.generation.load(Ordering::SeqCst)
    }

    pub(crate) fn bump(&self) {
        self.generation.fetch_add(1, Ordering::SeqCst);
    }

    /// Flushes a persistent store's buffers (no-op in memory).
    pub fn flush(&self) -> Result<()> {
        #[cfg(feature = "rocksdb")]
        if matches!(self.location, Location::Directory(_)) {
            self.store().flush().map_err(|e| store_err("flush", e))?;
        }
        Ok(())
    }

    /// The current store, to read (a cheap clone: oxigraph's store is an `Arc`). A reader keeps
    /// the store it got even when a compaction swaps in a new one: a complete snapshot.
    pub(crate) fn store(&self) -> Store {
        self.store.read().unwrap_or_else(|e| e.into_inner()).clone()
    }

    fn gate(&self) -> RwLockReadGuard<'_, ()> {
        self.write_gate.read().unwrap_or_else(|e| e.into_inner())
    }

    /// Runs one write `f` on the current store, holding the write gate shared (so that no
    /// compaction copies the store meanwhile), then counts what it changed and compacts when
    /// due. `f` must not call another writing method of `self` (the gate is not reentrant).
    pub(crate) fn write<T>(&self, f: impl FnOnce(&Store) -> Result<(T, Changes)>) -> Result<T> {
        let (out, ch) = {
            let _g = self.gate();
            // The store's lock, not a clone of the store (its `Arc`s cost more than `f` on a
            // single triple): a compaction swaps the store only while holding the gate.
            let st = self.store.read().unwrap_or_else(|e| e.into_inner());
            f(&st)?
        };
        self.bump();
        // After the write: a check of the trigger's state that began before it sees the epoch
        // move and does not vouch for a store it may have read without this write's triples.
        if ch.added > 0 && !ch.inert {
            self.trigger.note_additions();
        }
        self.note(ch);
        Ok(out)
    }

    /// Counts a write's changes and compacts when due. A failed compaction (the in-memory store
    /// does not fail in practice) keeps the old store, complete, and does not fail the write
    /// that was done: it is logged, and the next removal tries again.
    fn note(&self, ch: Changes) {
        let c = &self.churn;
        if ch.added > 0 {
            c.live.fetch_add(ch.added, Ordering::SeqCst);
        }
        if ch.removed == 0 {
            return;
        }
        let _ = c.live.fetch_update(Ordering::SeqCst, Ordering::SeqCst, |l| Some(l.saturating_sub(ch.removed)));
        let removed = c.removed.fetch_add(ch.removed, Ordering::SeqCst) + ch.removed;
        if self.location == Location::Memory
            && removed >= COMPACT_FLOOR.max(c.live.load(Ordering::SeqCst))
            && c.running.compare_exchange(false, true, Ordering::SeqCst, Ordering::SeqCst).is_ok()
        {
            let _running = Running(&c.running); // cleared even if the rebuild panics
            if let Err(e) = self.compact() {
                log::warn!("compacting the in-memory store failed (it is kept as it is): {e}");
            }
        }
    }

    /// Rebuilds an in-memory store from its current quads, freeing what removed triples still
    /// hold (see the module doc); `None` for a persistent store (nothing to do). The content and
    /// the iteration order stay the same; writers wait for it, readers do not.
    pub fn compact(&self) -> Result<Option<Compaction>> {
        if self.location != Location::Memory {
            return Ok(None);
        }
        let _g = self.write_gate.write().unwrap_or_else(|e| e.into_inner());
        let old = self.store();
        let graphs: Vec<NamedOrBlankNode> =
            old.named_graphs().collect::<std::result::Result<_, _>>().map_err(|e| store_err("compaction", e))?;
        // Newest first: inserted in reverse so that the new store iterates in the same order.
        let mut quads: Vec<Quad> =
            old.iter().collect::<std::result::Result<_, _>>().map_err(|e| store_err("compaction", e))?;
        quads.reverse();
        let new = Store::new().map_err(|e| store_err("compaction", e))?;
        let mut tx = new.start_transaction().map_err(|e| store_err("compaction", e))?;
        for g in &graphs {
            tx.insert_named_graph(g.as_ref());
        }
        for q in &quads {
            tx.insert(q.as_ref());
        }
        tx.commit().map_err(|e| store_err("compaction", e))?;
        *self.store.write().unwrap_or_else(|e| e.into_inner()) = new;
        let c = &self.churn;
        let removed = c.removed.swap(0, Ordering::SeqCst);
        c.live.store(quads.len() as u64, Ordering::SeqCst);
        c.done.fetch_add(1, Ordering::SeqCst);
        drop(old);
        Ok(Some(Compaction { quads: quads.len(), removed }))
    }

    /// Compactions of the in-memory store so far.
    pub fn compactions(&self) -> u64 {
        self.churn.done.load(Ordering::SeqCst)
    }

    /// Adds a triple to the default graph without running the model trigger.
    pub fn insert_raw(&self, t: &Triple) -> Result<bool> {
        if let Some(r) = &self.remote {
            let new = r.insert(t)?;
            self.bump();
            return Ok(new);
        }
        let q = t.as_ref().in_graph(GraphNameRef::DefaultGraph);
        self.write(|st| {
            let new = !st.contains(q).map_err(|e| store_err("insert", e))?;
            st.insert(q).map_err(|e| store_err("insert", e))?;
            Ok((new, Changes { added: new as u64, inert: !super::model::is_trigger_target(t), ..Changes::default() }))
        })
    }

    /// Adds many triples in one transaction (all or nothing), without the trigger.
    pub fn insert_all(&self, triples: &[Triple]) -> Result<()> {
        if let Some(r) = &self.remote {
            r.insert_all(triples)?;
            self.bump();
            return Ok(());
        }
        self.write(|st| {
            let mut tx = st.start_transaction().map_err(|e| store_err("transaction", e))?;
            for t in triples {
                tx.insert(t.as_ref().in_graph(GraphNameRef::DefaultGraph));
            }
            tx.commit().map_err(|e| store_err("commit", e))?;
            // A batch of data only (no model, prediction or forAction) leaves the trigger idle, as
            // a single insert of such a triple does.
            let inert = !triples.iter().any(super::model::is_trigger_target);
            Ok(((), Changes { added: triples.len() as u64, inert, ..Changes::default() }))
        })
    }

    /// Removes a triple from the default graph; true if it was there.
    pub fn remove(&self, t: &Triple) -> Result<bool> {
        if let Some(r) = &self.remote {
            let had = r.remove(t)?;
            self.bump();
            return Ok(had);
        }
        let q = t.as_ref().in_graph(GraphNameRef::DefaultGraph);
        self.write(|st| {
            let had = st.contains(q).map_err(|e| store_err("remove", e))?;
            st.remove(q).map_err(|e| store_err("remove", e))?;
            Ok((had, Changes { removed: had as u64, ..Changes::default() }))
        })
    }

    /// The default graph's triples matching a pattern (`None` = any), in store order.
    pub fn triples(
        &self,
        s: Option<&NamedOrBlankNode>,
        p: Option<&NamedNode>,
        o: Option<&Term>,
    ) -> Result<Vec<Triple>> {
        self.pattern(s, p, o).collect()
    }

    /// The same triples one at a time, from a snapshot of the store taken now: creating it
    /// costs the same whatever the store's size, it holds no lock (writers and compactions go
    /// on meanwhile, and it does not see them), and it decodes a triple only when asked for it.
    pub fn pattern(&self, s: Option<&NamedOrBlankNode>, p: Option<&NamedNode>, o: Option<&Term>) -> Triples {
        if let Some(r) = &self.remote {
            let triples = r.pattern(s, p, o).unwrap_or_else(|e| Box::new(std::iter::once(Err(e))));
            return Triples::remote(triples, Cursor::open(&self.reads));
        }
        let quads = self.store().quads_for_pattern(
            s.map(|x| x.as_ref()),
            p.map(|x| x.as_ref()),
            o.map(|x| x.as_ref()),
            Some(GraphNameRef::DefaultGraph),
        );
        Triples::new(quads, Cursor::open(&self.reads))
    }

    /// True when the default graph holds `t`.
    pub fn contains(&self, t: &Triple) -> Result<bool> {
        if let Some(r) = &self.remote {
            return r.contains(t);
        }
        let st = self.store.read().unwrap_or_else(|e| e.into_inner());
        st.contains(t.as_ref().in_graph(GraphNameRef::DefaultGraph)).map_err(|e| store_err("query", e))
    }

    /// Cursors ([`Kb::pattern`], [`Kb::sparql`]) of this knowledge base not yet dropped.
    pub fn open_cursors(&self) -> u64 {
        self.reads.open()
    }

    /// Answers (triples, solutions) the cursors of this knowledge base decoded so far.
    pub fn decoded(&self) -> u64 {
        self.reads.decoded()
    }

    /// Objects of `(s, p, ?)`.
    pub fn objects(&self, s: &NamedOrBlankNode, p: NamedNodeRef<'_>) -> Result<Vec<Term>> {
        Ok(self.triples(Some(s), Some(&p.into_owned()), None)?.into_iter().map(|t| t.object).collect())
    }

    /// Subjects of `(?, p, o)`.
    pub fn subjects(&self, p: NamedNodeRef<'_>, o: &Term) -> Result<Vec<NamedOrBlankNode>> {
        Ok(self.triples(None, Some(&p.into_owned()), Some(o))?.into_iter().map(|t| t.subject).collect())
    }

    /// Number of triples in the default graph.
    pub fn len(&self) -> Result<usize> {
        if let Some(r) = &self.remote {
            return r.size();
        }
        // Not through a cursor: counting decodes no answer for anyone (see `Kb::decoded`).
        let mut n = 0;
        for q in self.store().quads_for_pattern(None, None, None, Some(GraphNameRef::DefaultGraph)) {
            q.map_err(|e| store_err("query", e))?;
            n += 1;
        }
        Ok(n)
    }

    /// True when the default graph is empty.
    pub fn is_empty(&self) -> Result<bool> {
        Ok(self.len()? == 0)
    }

    /// Loads an RDF file (at most [`MAX_RDF_BYTES`]) into the default graph in one transaction. The format comes from the
    /// extension: `.ttl` Turtle, `.nt` N-Triples, `.rdf` / `.owl` / `.xml` RDF/XML (whose
    /// DOCTYPE entities are expanded first, see [`super::rdfxml`]), `.nq`, `.trig`, `.n3`.
    pub fn load(&self, path: &Path) -> Result<usize> {
        let format = format_of(path)?;
        let mut text = howmodels_io::read_text(path, MAX_RDF_BYTES)?;
        let file = path.display().to_string();
        if format == RdfFormat::RdfXml {
            text = super::rdfxml::expand_doctype(&text, &file)?;
        }
        let base = format!("file://{}", std::fs::canonicalize(path).unwrap_or_else(|_| path.to_path_buf()).display());
        let parser = RdfParser::from_format(format)
            .with_base_iri(base.clone())
            .map_err(|e| store_err(&format!("{file}: base IRI {base}"), e))?
            .with_default_graph(oxigraph::model::GraphName::DefaultGraph)
            .without_named_graphs()
            .rename_blank_nodes();
        if let Some(r) = &self.remote {
            // Parsed here, sent as one request.
            let triples: Vec<Triple> = parser
                .for_slice(text.as_bytes())
                .map(|q| q.map(Triple::from).map_err(|e| store_err(&file, e)))
                .collect::<Result<_>>()?;
            r.insert_all(&triples)?;
            self.bump();
            return Ok(triples.len());
        }
        self.write(|st| {
            let mut tx = st.start_transaction().map_err(|e| store_err("transaction", e))?;
            let mut n = 0;
            for q in parser.for_slice(text.as_bytes()) {
                let q: Quad = q.map_err(|e| store_err(&file, e))?;
                tx.insert(q.as_ref());
                n += 1;
            }
            tx.commit().map_err(|e| store_err("commit", e))?;
            Ok((n, Changes { added: n as u64, ..Changes::default() }))
        })
    }

    /// Writes the default graph to `path` (format by extension as for [`Kb::load`]), with the
    /// known prefixes declared.
    pub fn save(&self, path: &Path) -> Result<usize> {
        let format = format_of(path)?;
        let ser = self.names().serializer(format)?;
        let f = File::create(path).map_err(|e| Error::io(path, e))?;
        let mut w = ser.for_writer(BufWriter::new(f));
        let mut n = 0;
        for t in self.triples(None, None, None)? {
            w.serialize_triple(t.as_ref()).map_err(|e| Error::io(path, e))?;
            n += 1;
        }
        let mut inner = w.finish().map_err(|e| Error::io(path, e))?;
        inner.flush().map_err(|e| Error::io(path, e))?;
        Ok(n)
    }

    /// A SPARQL SELECT (or ASK: one row with one boolean variable `ask`) over the default graph.
    /// The prefixes of [`super::names::PREFIXES`] (`rdf:`, `owl:`, `knowrob:`, `am:`, `hm:`, `inst:`, ...) are
    /// predeclared, `knowrob:` as the knowledge base's KnowRob namespace.
    pub fn sparql_select(&self, query: &str) -> Result<Rows> {
        let sols = self.sparql(query)?;
        let variables = sols.variables().to_vec();
        let rows = sols.collect::<Result<_>>()?;
        Ok(Rows { variables, rows })
    }

    /// The same solutions one at a time, as [`Kb::pattern`] gives triples: evaluated lazily on
    /// a snapshot of the store taken now.
    pub fn sparql(&self, query: &str) -> Result<Solutions> {
        if let Some(r) = &self.remote {
            return self.remote_sparql(r, query);
        }
        let mut evaluator = SparqlEvaluator::new();
        for (p, ns) in self.names().prefixes() {
            evaluator = evaluator.with_prefix(p, ns).map_err(|e| store_err("prefix", e))?;
        }
        let store = self.store();
        let prepared = evaluator.parse_query(query).map_err(|e| store_err("SPARQL syntax", e))?.on_store(&store);
        let cursor = Cursor::open(&self.reads);
        match prepared.execute().map_err(|e| store_err("SPARQL", e))? {
            QueryResults::Solutions(sols) => Ok(Solutions::new(sols, cursor)),
            QueryResults::Boolean(b) => Ok(Solutions::boolean(b, cursor)),
            QueryResults::Graph(_) => Err(Error::Unsupported {
                message: "kb_sparql: CONSTRUCT / DESCRIBE queries are not supported, use SELECT".into(),
            }),
        }
    }
}

impl Kb {
    /// [`Kb::sparql`] on a server: parsed here with the same prefixes (the same syntax errors
    /// and the same refusal of CONSTRUCT / DESCRIBE as the embedded store), sent with the
    /// prefixes declared in front of the text.
    fn remote_sparql(&self, r: &Remote, query: &str) -> Result<Solutions> {
        let mut parser = spargebra::SparqlParser::new();
        let mut prologue = String::new();
        for (p, ns) in self.names().prefixes() {
            parser = parser.with_prefix(p, ns).map_err(|e| store_err("prefix", e))?;
            prologue += &format!("PREFIX {p}: <{ns}>\n");
        }
        match parser.parse_query(query).map_err(|e| store_err("SPARQL syntax", e))? {
            spargebra::Query::Construct { .. } | spargebra::Query::Describe { .. } => {
                return Err(Error::Unsupported {
                    message: "kb_sparql: CONSTRUCT / DESCRIBE queries are not supported, use SELECT".into(),
                })
            }
            _ => {}
        }
        let cursor = Cursor::open(&self.reads);
        match r.select(&format!("{prologue}{query}"))? {
            RemoteAnswer::Rows(variables, rows) => Ok(Solutions::remote(variables, rows, cursor)),
            RemoteAnswer::Boolean(b) => Ok(Solutions::boolean(b, cursor)),
        }
    }
}

fn format_of(path: &Path) -> Result<RdfFormat> {
    let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("").to_ascii_lowercase();
    Ok(match ext.as_str() {
        "ttl" | "turtle" => RdfFormat::Turtle,
        "nt" => RdfFormat::NTriples,
        "rdf" | "owl" | "xml" => RdfFormat::RdfXml,
        "nq" => RdfFormat::NQuads,
        "trig" => RdfFormat::TriG,
        "n3" => RdfFormat::N3,
        _ => {
            return Err(Error::Unsupported {
                message: format!(
                    "{}: unknown RDF format (extension .ttl, .nt, .rdf, .owl, .xml, .nq, .trig or .n3 expected)",
                    path.display()
                ),
            })
        }
    })
}
