//! The embedded backend: an oxigraph [`Store`] in memory, or on disk with the `rocksdb`
//! feature. oxigraph's store is safe to share between threads; this file adds the write gate and
//! the compaction of the in-memory store.
//!
//! # Atomicity and durability
//! Every write is one oxigraph call or one oxigraph transaction: [`Backend::insert_all`] (a
//! segments file), [`Backend::load`] (an RDF file), [`Backend::update`] (a SPARQL Update) and
//! [`Backend::replace_graphs`] (a learned model) are each a single transaction. On RocksDB a
//! transaction is one write batch, i.e. one record of the write-ahead log, which recovery replays
//! whole or not at all; the WAL is written (not fsynced) before the call returns, so a killed
//! process (SIGKILL) loses nothing that was acknowledged, and never half of a file or of a
//! model. (A power cut may lose the last writes, not tear them.) Oxigraph's bulk loader, which
//! is *not* atomic by default on RocksDB (it ingests several SST files), is not used.
//!
//! # Compaction of the in-memory store
//! Oxigraph 0.5's in-memory store never frees a removed triple: the node stays in its indexes
//! with its version history (a retract and re-assert of the same triple grows that history),
//! and the strings stay in its dictionary ("TODO: garbage collection" in
//! `oxigraph/src/storage/memory.rs`; it has no API to collect them). So the backend counts
//! removals, and once they exceed `max(`[`COMPACT_FLOOR`]`, live triples)` it rebuilds the
//! in-memory store from its current quads (same triples, same named graphs, same iteration
//! order) and swaps it in. The rebuild holds the write gate exclusively: writers hold it shared
//! for the whole of their write (including read-then-write sequences and transactions), so no
//! write lands in the old store after it was copied. Readers never wait for a rebuild: they
//! read the old store, complete and current since no write can happen meanwhile, until the
//! swap. The cost is amortised: a rebuild of `n` live triples happens after at least `n`
//! removals. A SPARQL Update's removals are estimated before it runs (see
//! [`Embedded::update_changes`]). A persistent store needs none of this (RocksDB deletes, and
//! compacts itself).

use std::path::Path;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{RwLock, RwLockReadGuard};

use oxigraph::model::{GraphName, GraphNameRef, NamedNode, NamedOrBlankNode, Quad, Term, Triple};
use oxigraph::sparql::{QueryResults, SparqlEvaluator};
use oxigraph::store::Store;
use spargebra::algebra::GraphTarget;
use spargebra::GraphUpdateOperation;

use super::backend::{Backend, Capabilities, Compaction, Query, Update};
use super::cursor::{SolutionSource, TripleSource};
use crate::error::{Error, Result};

/// Removals an in-memory store tolerates before a compaction even when it holds fewer live
/// triples (see the module doc).
pub const COMPACT_FLOOR: u64 = 10_000;

/// The embedded store.
pub(crate) struct Embedded {
    /// The current store. Held only to clone it (an `Arc` inside) or to swap it.
    store: RwLock<Store>,
    /// Writers hold it shared for the whole of a write, compaction exclusively.
    write_gate: RwLock<()>,
    churn: Churn,
    /// In memory (compacted) rather than on disk.
    memory: bool,
}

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
struct Changes {
    added: u64,
    removed: u64,
}

fn err(what: &str) -> impl FnOnce(oxigraph::store::StorageError) -> Error + '_ {
    move |e| Error::store(what, e)
}

impl Embedded {
    fn with_store(store: Store, memory: bool) -> Embedded {
        Embedded { store: RwLock::new(store), write_gate: RwLock::new(()), churn: Churn::default(), memory }
    }

    /// A fresh in-memory store.
    pub(crate) fn memory() -> Result<Embedded> {
        Ok(Embedded::with_store(Store::new().map_err(err("in-memory store"))?, true))
    }

    /// Opens (or creates) a persistent store in `dir`. Writes are durable once the call that
    /// made them returns (RocksDB's write-ahead log).
    #[cfg(feature = "rocksdb")]
    pub(crate) fn open(dir: &Path) -> Result<Embedded> {
        std::fs::create_dir_all(dir).map_err(|e| Error::dir(dir, e))?;
        let store = Store::open(dir).map_err(|e| Error::store(format!("opening {}", dir.display()), e))?;
        Ok(Embedded::with_store(store, false))
    }

    /// A persistent store in `dir`: this build has no `rocksdb` feature, so it always fails
    /// with an explanation.
    #[cfg(not(feature = "rocksdb"))]
    pub(crate) fn open(dir: &Path) -> Result<Embedded> {
        Err(Error::Unsupported { message: format!(
            "cannot open {}: this build of howmodels has no persistent store (rebuild with `cargo build --features prolog,rocksdb`)",
            dir.display()
        ) })
    }

    /// The current store, to read (a cheap clone: oxigraph's store is an `Arc`). A reader keeps
    /// the store it got even when a compaction swaps in a new one: a complete snapshot.
    fn store(&self) -> Store {
        self.store.read().unwrap_or_else(|e| e.into_inner()).clone()
    }

    fn gate(&self) -> RwLockReadGuard<'_, ()> {
        self.write_gate.read().unwrap_or_else(|e| e.into_inner())
    }

    /// Runs one write `f` on the current store, holding the write gate shared (so that no
    /// compaction copies the store meanwhile), then counts what it changed and compacts when
    /// due. `f` must not call another writing method of `self` (the gate is not reentrant).
    fn write<T>(&self, f: impl FnOnce(&Store) -> Result<(T, Changes)>) -> Result<T> {
        let (out, ch) = {
            let _g = self.gate();
            // The store's lock, not a clone of the store (its `Arc`s cost more than `f` on a
            // single triple): a compaction swaps the store only while holding the gate.
            let st = self.store.read().unwrap_or_else(|e| e.into_inner());
            f(&st)?
        };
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
        if self.memory
            && removed >= COMPACT_FLOOR.max(c.live.load(Ordering::SeqCst))
            && c.running.compare_exchange(false, true, Ordering::SeqCst, Ordering::SeqCst).is_ok()
        {
            let _running = Running(&c.running); // cleared even if the rebuild panics
            if let Err(e) = self.compact() {
                log::warn!("compacting the in-memory store failed (it is kept as it is): {e}");
            }
        }
    }

    /// What a SPARQL Update is about to change, for the compaction bookkeeping, read on `st`
    /// before it runs (a persistent store counts nothing). Removals: the `DELETE DATA` triples
    /// present, the solutions of a `DELETE ... WHERE` times its template's quads (an
    /// overestimate when a template matches nothing: a compaction comes earlier, never later),
    /// the quads of a graph cleared or dropped. Additions: the `INSERT DATA` quads and, where
    /// the solutions were counted, the instantiated insert template. Each operation is read on
    /// the store as it was before the update (later operations may see other data: an
    /// estimate).
    fn update_changes(&self, st: &Store, u: &spargebra::Update) -> Result<Changes> {
        let mut ch = Changes::default();
        if !self.memory {
            return Ok(ch);
        }
        let count = |g: Option<GraphNameRef<'_>>| -> Result<u64> {
            let mut n = 0;
            for q in st.quads_for_pattern(None, None, None, g) {
                q.map_err(err("SPARQL update"))?;
                n += 1;
            }
            Ok(n)
        };
        for op in &u.operations {
            match op {
                GraphUpdateOperation::InsertData { data } => ch.added += data.len() as u64,
                GraphUpdateOperation::DeleteData { data } => {
                    for q in data {
                        let graph = match &q.graph_name {
                            spargebra::term::GraphName::NamedNode(g) => GraphName::NamedNode(g.clone()),
                            spargebra::term::GraphName::DefaultGraph => GraphName::DefaultGraph,
                        };
                        let q = Quad::new(q.subject.clone(), q.predicate.clone(), Term::from(q.object.clone()), graph);
                        ch.removed += st.contains(q.as_ref()).map_err(err("SPARQL update"))? as u64;
                    }
                }
                GraphUpdateOperation::DeleteInsert { delete, insert, using, pattern } if !delete.is_empty() => {
                    let select = spargebra::Query::Select {
                        dataset: using.clone(),
                        pattern: (**pattern).clone(),
                        base_iri: u.base_iri.clone(),
                    };
                    let n = match SparqlEvaluator::new()
                        .for_query(select)
                        .on_store(st)
                        .execute()
                        .map_err(|e| Error::store("SPARQL update", e))?
                    {
                        QueryResults::Solutions(s) => s.count() as u64,
                        _ => 0,
                    };
                    ch.removed += n * delete.len() as u64;
                    ch.added += n * insert.len() as u64;
                }
                GraphUpdateOperation::Clear { graph, .. } | GraphUpdateOperation::Drop { graph, .. } => {
                    ch.removed += match graph {
                        GraphTarget::NamedNode(g) => count(Some(GraphNameRef::NamedNode(g.as_ref())))?,
                        GraphTarget::DefaultGraph => count(Some(GraphNameRef::DefaultGraph))?,
                        GraphTarget::NamedGraphs => count(None)? - count(Some(GraphNameRef::DefaultGraph))?,
                        GraphTarget::AllGraphs => count(None)?,
                    }
                }
                _ => {}
            }
        }
        Ok(ch)
    }
}

impl Backend for Embedded {
    fn capabilities(&self) -> Capabilities {
        Capabilities { shared: false, stable_blank_nodes: true }
    }

    fn insert(&self, t: &Triple) -> Result<bool> {
        let q = t.as_ref().in_graph(GraphNameRef::DefaultGraph);
        self.write(|st| {
            let new = !st.contains(q).map_err(err("insert"))?;
            st.insert(q).map_err(err("insert"))?;
            Ok((new, Changes { added: new as u64, ..Changes::default() }))
        })
    }

    fn insert_all(&self, triples: &[Triple]) -> Result<()> {
        self.write(|st| {
            let mut tx = st.start_transaction().map_err(err("transaction"))?;
            for t in triples {
                tx.insert(t.as_ref().in_graph(GraphNameRef::DefaultGraph));
            }
            tx.commit().map_err(err("commit"))?;
            Ok(((), Changes { added: triples.len() as u64, ..Changes::default() }))
        })
    }

    fn load(&self, triples: &mut dyn Iterator<Item = Result<Triple>>) -> Result<usize> {
        self.write(|st| {
            let mut tx = st.start_transaction().map_err(err("transaction"))?;
            let mut n = 0;
            for t in triples {
                tx.insert(t?.as_ref().in_graph(GraphNameRef::DefaultGraph));
                n += 1;
            }
            tx.commit().map_err(err("commit"))?;
            Ok((n, Changes { added: n as u64, ..Changes::default() }))
        })
    }

    fn remove(&self, t: &Triple) -> Result<bool> {
        let q = t.as_ref().in_graph(GraphNameRef::DefaultGraph);
        self.write(|st| {
            let had = st.contains(q).map_err(err("remove"))?;
            st.remove(q).map_err(err("remove"))?;
            Ok((had, Changes { removed: had as u64, ..Changes::default() }))
        })
    }

    fn contains(&self, t: &Triple) -> Result<bool> {
        let st = self.store.read().unwrap_or_else(|e| e.into_inner());
        st.contains(t.as_ref().in_graph(GraphNameRef::DefaultGraph)).map_err(err("query"))
    }

    fn pattern(&self, s: Option<&NamedOrBlankNode>, p: Option<&NamedNode>, o: Option<&Term>) -> TripleSource {
        TripleSource::Quads(self.store().quads_for_pattern(
            s.map(|x| x.as_ref()),
            p.map(|x| x.as_ref()),
            o.map(|x| x.as_ref()),
            Some(GraphNameRef::DefaultGraph),
        ))
    }

    fn len(&self) -> Result<usize> {
        let mut n = 0;
        for q in self.store().quads_for_pattern(None, None, None, Some(GraphNameRef::DefaultGraph)) {
            q.map_err(err("query"))?;
            n += 1;
        }
        Ok(n)
    }

    fn query(&self, q: &Query) -> Result<SolutionSource> {
        let store = self.store();
        match SparqlEvaluator::new()
            .for_query(q.parsed.clone())
            .on_store(&store)
            .execute()
            .map_err(|e| Error::store("SPARQL", e))?
        {
            QueryResults::Solutions(sols) => Ok(SolutionSource::Oxigraph(sols)),
            QueryResults::Boolean(b) => Ok(SolutionSource::Boolean(b)),
            QueryResults::Graph(_) => Err(Error::QueryForm { form: "CONSTRUCT or DESCRIBE", expected: "sparql_query" }),
        }
    }

    fn update(&self, u: &Update) -> Result<()> {
        if u.parsed.operations.iter().any(|op| matches!(op, GraphUpdateOperation::Load { .. })) {
            return Err(Error::Unsupported {
                message: "SPARQL LOAD: the embedded store fetches no URL (load a file with kb_load/1,2)".into(),
            });
        }
        self.write(|st| {
            let ch = self.update_changes(st, &u.parsed)?;
            SparqlEvaluator::new()
                .for_update(u.parsed.clone())
                .on_store(st)
                .execute()
                .map_err(|e| Error::store("SPARQL update", e))?;
            Ok(((), ch))
        })
    }

    fn replace_graphs(&self, parts: &[(NamedNode, Vec<Triple>)], also_remove: &[Triple]) -> Result<()> {
        self.write(|store| {
            let mut tx = store.start_transaction().map_err(err("transaction"))?;
            let mut removed = 0;
            for t in also_remove {
                let d = t.as_ref().in_graph(GraphNameRef::DefaultGraph);
                if tx.contains(d).map_err(err("query"))? {
                    tx.remove(d);
                    removed += 1;
                }
            }
            let mut added = 0;
            for (g, triples) in parts {
                let gname = GraphName::NamedNode(g.clone());
                let old: Vec<Quad> = tx
                    .quads_for_pattern(None, None, None, Some(g.as_ref().into()))
                    .collect::<std::result::Result<_, _>>()
                    .map_err(err("query"))?;
                for q in &old {
                    tx.remove(q.as_ref());
                    tx.remove(Triple::from(q.clone()).as_ref().in_graph(GraphNameRef::DefaultGraph));
                }
                removed += 2 * old.len() as u64;
                for t in triples {
                    let d = t.as_ref().in_graph(GraphNameRef::DefaultGraph);
                    if tx.contains(d).map_err(err("query"))? {
                        continue; // asserted by someone else: not ours to retract later
                    }
                    tx.insert(d);
                    tx.insert(
                        Quad::new(t.subject.clone(), t.predicate.clone(), t.object.clone(), gname.clone()).as_ref(),
                    );
                    added += 2;
                }
            }
            tx.commit().map_err(err("commit"))?;
            Ok(((), Changes { added, removed }))
        })
    }

    fn flush(&self) -> Result<()> {
        #[cfg(feature = "rocksdb")]
        if !self.memory {
            self.store().flush().map_err(err("flush"))?;
        }
        Ok(())
    }

    /// Rebuilds an in-memory store from its current quads, freeing what removed triples still
    /// hold (see the module doc); `None` for a persistent store (nothing to do). The content and
    /// the iteration order stay the same; writers wait for it, readers do not.
    fn compact(&self) -> Result<Option<Compaction>> {
        if !self.memory {
            return Ok(None);
        }
        let _g = self.write_gate.write().unwrap_or_else(|e| e.into_inner());
        let old = self.store();
        let graphs: Vec<NamedOrBlankNode> =
            old.named_graphs().collect::<std::result::Result<_, _>>().map_err(err("compaction"))?;
        // Newest first: inserted in reverse so that the new store iterates in the same order.
        let mut quads: Vec<Quad> = old.iter().collect::<std::result::Result<_, _>>().map_err(err("compaction"))?;
        quads.reverse();
        let new = Store::new().map_err(err("compaction"))?;
        let mut tx = new.start_transaction().map_err(err("compaction"))?;
        for g in &graphs {
            tx.insert_named_graph(g.as_ref());
        }
        for q in &quads {
            tx.insert(q.as_ref());
        }
        tx.commit().map_err(err("compaction"))?;
        *self.store.write().unwrap_or_else(|e| e.into_inner()) = new;
        let c = &self.churn;
        let removed = c.removed.swap(0, Ordering::SeqCst);
        c.live.store(quads.len() as u64, Ordering::SeqCst);
        c.done.fetch_add(1, Ordering::SeqCst);
        drop(old);
        Ok(Some(Compaction { quads: quads.len(), removed }))
    }

    fn compactions(&self) -> u64 {
        self.churn.done.load(Ordering::SeqCst)
    }
}
