//! Cursors: answers of the store one at a time ([`Triples`] for a triple pattern, [`Solutions`]
//! for a SPARQL query), so that a caller that stops at the first answer pays for one answer.
//!
//! A backend gives its answers as a [`TripleSource`] or a [`SolutionSource`]; the storage layer
//! wraps them with a [`Cursor`] that counts them. A cursor of the embedded store reads a snapshot
//! taken when it was made (oxigraph's readers are versioned: the in-memory store keeps every
//! node a snapshot can see, RocksDB has snapshots), so it holds no lock between two answers:
//! writers, and the compaction that swaps in a new in-memory store (see `embedded.rs`), go on
//! while a cursor is open, and the cursor goes on answering from the store it started with.
//!
//! Every cursor is counted while it lives ([`Reads::open`]) and counts the answers it decodes
//! ([`Reads::decoded`]): the Prolog tests check with these that a cut releases the cursor and that
//! a first answer decodes one answer, not the store.

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

use oxigraph::model::{Literal, Term, Triple, Variable};
use oxigraph::sparql::QuerySolutionIter;
use oxigraph::store::QuadIter;

use crate::error::{Error, Result};

/// The read counters of one knowledge base.
#[derive(Debug, Default)]
pub struct Reads {
    open: AtomicU64,
    decoded: AtomicU64,
}

impl Reads {
    /// Cursors not yet dropped.
    pub fn open(&self) -> u64 {
        self.open.load(Ordering::SeqCst)
    }

    /// Answers decoded by all cursors so far.
    pub fn decoded(&self) -> u64 {
        self.decoded.load(Ordering::Relaxed)
    }
}

/// Counts one open cursor of a knowledge base until dropped.
#[derive(Debug)]
pub struct Cursor(Arc<Reads>);

impl Cursor {
    pub(crate) fn open(reads: &Arc<Reads>) -> Cursor {
        reads.open.fetch_add(1, Ordering::SeqCst);
        Cursor(reads.clone())
    }

    fn decoded(&self) {
        self.0.decoded.fetch_add(1, Ordering::Relaxed);
    }
}

impl Drop for Cursor {
    fn drop(&mut self) {
        self.0.open.fetch_sub(1, Ordering::SeqCst);
    }
}

/// Triples streamed one at a time by a backend that is not the embedded store (a SPARQL server).
pub(crate) type BoxedTriples = Box<dyn Iterator<Item = Result<Triple>> + Send>;

/// Where a backend's triples come from.
// The embedded store's iterator is the large variant and the common one: boxing it would add
// an allocation to every cursor of the embedded store.
#[allow(clippy::large_enum_variant)]
pub(crate) enum TripleSource {
    /// The default graph of an oxigraph store (a snapshot).
    Quads(QuadIter<'static>),
    /// Any other backend's.
    Boxed(BoxedTriples),
}

/// The default graph's triples matching a pattern, in store order (`Kb::pattern`).
pub struct Triples {
    source: TripleSource,
    cursor: Cursor,
}

impl Triples {
    pub(crate) fn new(source: TripleSource, cursor: Cursor) -> Triples {
        Triples { source, cursor }
    }
}

impl Iterator for Triples {
    type Item = Result<Triple>;

    fn next(&mut self) -> Option<Result<Triple>> {
        let t = match &mut self.source {
            TripleSource::Quads(quads) => quads.next()?.map(Triple::from).map_err(|e| Error::store("query", e)),
            TripleSource::Boxed(triples) => triples.next()?,
        };
        self.cursor.decoded();
        Some(t)
    }
}

/// Rows streamed one at a time by a backend that is not the embedded store.
pub(crate) type BoxedRows = Box<dyn Iterator<Item = Result<Vec<Option<Term>>>> + Send>;

/// Where a backend's solutions come from.
pub(crate) enum SolutionSource {
    /// oxigraph's evaluation of a SELECT.
    Oxigraph(QuerySolutionIter<'static>),
    /// Rows of another backend, with their variable names in projection order.
    Rows(Vec<String>, BoxedRows),
    /// The answer of an ASK query.
    Boolean(bool),
}

enum Inner {
    Rows(QuerySolutionIter<'static>),
    Boxed(BoxedRows),
    Boolean(Option<bool>),
}

/// A SELECT result: variable names and rows (a `None` is an unbound variable).
#[derive(Clone, Debug, PartialEq)]
pub struct Rows {
    /// Variable names in projection order, without `?`.
    pub variables: Vec<String>,
    /// One row per solution.
    pub rows: Vec<Vec<Option<Term>>>,
}

/// The solutions of a SPARQL query, as rows of values in projection order (`None` for an
/// unbound variable); an ASK query gives one row with its boolean, variable `ask`.
pub struct Solutions {
    variables: Vec<String>,
    inner: Inner,
    cursor: Cursor,
}

// SAFETY: oxigraph's solution iterator is a boxed `dyn Iterator` without a `Send` bound (its
// evaluator shares `Rc`s between the parts of one query's iterator tree). Every such `Rc` lives
// inside this one value and none escapes it: moving the whole value to another thread moves all
// the clones together, and `&Solutions` gives no access to them (`Sync` is not claimed). The
// Prolog layer needs `Send` to keep a cursor across backtracking; it is used by one thread at a
// time.
unsafe impl Send for Solutions {}

impl Solutions {
    pub(crate) fn new(source: SolutionSource, cursor: Cursor) -> Solutions {
        let (variables, inner) = match source {
            SolutionSource::Oxigraph(sols) => {
                (sols.variables().iter().map(|v: &Variable| v.as_str().to_string()).collect(), Inner::Rows(sols))
            }
            SolutionSource::Rows(variables, rows) => (variables, Inner::Boxed(rows)),
            SolutionSource::Boolean(b) => (vec!["ask".into()], Inner::Boolean(Some(b))),
        };
        Solutions { variables, inner, cursor }
    }

    /// The variable names in projection order, without `?`.
    pub fn variables(&self) -> &[String] {
        &self.variables
    }
}

impl Iterator for Solutions {
    type Item = Result<Vec<Option<Term>>>;

    fn next(&mut self) -> Option<Self::Item> {
        let row = match &mut self.inner {
            Inner::Rows(sols) => sols.next()?.map(|s| s.values().to_vec()).map_err(|e| Error::store("SPARQL", e)),
            Inner::Boxed(rows) => rows.next()?,
            Inner::Boolean(b) => Ok(vec![Some(Literal::from(b.take()?).into())]),
        };
        self.cursor.decoded();
        Some(row)
    }
}
