//! The per-answer unifications of the streaming predicates, through SWI-Prolog's C interface
//! directly: every swipl-rs term operation first asks SWI-Prolog which engine is current
//! (`PL_set_engine`), which cost more than the unification itself on this path.
//!
//! IRIs come from a cache of their atoms, so that an answer unifies an atom handle
//! (`PL_unify_atom`, what `library(semweb/rdf_db)` does with the atoms it stores) instead of
//! making the atom from its text (`PL_unify_chars`: SWI-Prolog checks and converts the UTF-8,
//! hashes it, looks it up in its atom table and counts the reference, on every answer). The
//! cache is a fixed table of [`SHARDS`] x [`SLOTS`] entries, each the text of an IRI and its
//! atom, registered while it is in the table so that atom garbage collection keeps it; a new IRI
//! takes the slot its hash names and unregisters the atom it evicts. At most `SHARDS * SLOTS`
//! atoms are held, whatever the store's size. Each shard has its own lock, held only while one
//! slot is read and its atom unified, so threads answering at the same time rarely wait for
//! each other, and no Prolog code runs while it is held.

use std::hash::{BuildHasher, Hasher};
use std::sync::{Mutex, OnceLock};

use oxigraph::model::{Literal, NamedNode, NamedOrBlankNode, Term as Rdf};
use rustc_hash::FxBuildHasher;
use swipl::fli::{
    atom_t, functor_t, term_t, PL_cons_functor_v, PL_exception, PL_functor_arity_sz, PL_new_functor_sz,
    PL_new_term_ref, PL_new_term_refs, PL_put_atom, PL_put_chars, PL_put_float, PL_put_int64, PL_unify, PL_unify_atom,
    PL_ATOM, PL_STRING, REP_UTF8,
};
use swipl::prelude::*;

use super::term::{value_of, Value};

/// Shards, each behind its own lock.
pub const SHARDS: usize = 64;
/// Slots of a shard.
pub const SLOTS: usize = 256;

/// An IRI's text and its atom; the atom's reference is given back (`PL_unregister_atom`, by
/// [`Atom`]'s drop) when another IRI takes the slot.
struct Slot {
    hash: u64,
    text: Box<str>,
    atom: Atom,
}

type Shard = Mutex<Vec<Option<Slot>>>;

static CACHE: [Shard; SHARDS] = [const { Mutex::new(Vec::new()) }; SHARDS];

fn hash(text: &str) -> u64 {
    let mut h = FxBuildHasher.build_hasher();
    h.write(text.as_bytes());
    h.finish()
}

/// Calls `f` with the atom whose text is `text`, taken from the cache or made and cached; the
/// atom stays registered while `f` runs.
fn with_atom<R>(text: &str, f: impl FnOnce(atom_t) -> R) -> R {
    let h = hash(text);
    // Shard from the high bits, slot from the low ones: independent parts of the hash.
    let shard = &CACHE[(h >> 58) as usize % SHARDS];
    let slot = (h as usize) % SLOTS;
    let mut table = shard.lock().unwrap_or_else(|e| e.into_inner());
    if table.is_empty() {
        table.resize_with(SLOTS, || None);
    }
    let hit = matches!(&table[slot], Some(s) if s.hash == h && &*s.text == text);
    if !hit {
        // Atom::new counts one reference, which the slot keeps; the evicted slot's is given
        // back when it drops here.
        table[slot] = Some(Slot { hash: h, text: text.into(), atom: Atom::new(text) });
    }
    f(table[slot].as_ref().expect("just filled").atom.atom_ptr())
}

/// The outcome of a C unification: an exception it raised, or failure.
fn outcome(ok: i32) -> PrologResult<()> {
    if ok != 0 {
        Ok(())
    } else if unsafe { PL_exception(std::ptr::null_mut()) } != 0 {
        Err(PrologError::Exception)
    } else {
        Err(PrologError::Failure)
    }
}

/// Unifies `t` with the atom whose text is `text` (an IRI).
fn unify_iri(t: term_t, text: &str) -> PrologResult<()> {
    // SAFETY: `t` is a term reference of the foreign call being answered (the only callers are
    // its unifications); the atom is registered while `with_atom` runs, and once unified the
    // term references it.
    outcome(with_atom(text, |a| unsafe { PL_unify_atom(t, a) }))
}

/// An atom made once and kept (`^^`, `@`, `row`, `$null$`).
fn fixed(cell: &OnceLock<atom_t>, name: &str) -> atom_t {
    *cell.get_or_init(|| {
        let a = Atom::new(name);
        let raw = a.atom_ptr();
        // The reference Atom::new counted is kept for the process's life.
        std::mem::forget(a);
        raw
    })
}

/// `^^/2` and `@/2`, made once: SWI-Prolog never frees a functor.
fn functor(cell: &OnceLock<functor_t>, name: &str) -> functor_t {
    *cell.get_or_init(|| {
        let name = Atom::new(name);
        // SAFETY: `name` is a valid atom; its reference is kept for the process's life, with
        // the functor.
        let f = unsafe { PL_new_functor_sz(name.atom_ptr(), 2) };
        std::mem::forget(name);
        f
    })
}

/// Puts text into the fresh term reference `r` as an atom or a string (`kind`).
fn put_text(r: term_t, kind: u32, s: &str) -> bool {
    // SAFETY: `r` is a term reference of the foreign call being answered; PL_put_chars copies
    // the `s.len()` bytes of UTF-8 before it returns.
    unsafe { PL_put_chars(r, (kind | REP_UTF8) as i32, s.len(), s.as_ptr() as *const _) != 0 }
}

/// Puts a literal as `library(semweb/rdf11)` writes it into the fresh term reference `c`:
/// `Value^^Type` (numbers and booleans as Prolog numbers / atoms, everything else as a string)
/// or `"text"@lang`. The two arguments are put into new term references and the compound made
/// from them (`PL_unify_term` does the same through a varargs interpreter, at about three
/// times the cost); the datatype IRI comes from the atom cache.
fn put_literal(c: term_t, l: &Literal) -> bool {
    static TYPED: OnceLock<functor_t> = OnceLock::new();
    static LANG: OnceLock<functor_t> = OnceLock::new();
    // SAFETY (all calls): PL_new_term_refs(2) gives two consecutive fresh references of this
    // foreign call (`a`, `a + 1`), which the PL_put_* calls fill and PL_cons_functor_v reads
    // as the arguments of a 2-ary functor; `c` is a term reference of the same call.
    let a = unsafe { PL_new_term_refs(2) };
    if a == 0 {
        return false;
    }
    let (f, ok) = match l.language() {
        Some(lang) => (functor(&LANG, "@"), put_text(a, PL_STRING, l.value()) && put_text(a + 1, PL_ATOM, lang)),
        None => {
            let ok = match value_of(l) {
                Value::Int(i) => unsafe { PL_put_int64(a, i) != 0 },
                Value::Float(x) => unsafe { PL_put_float(a, x) != 0 },
                Value::Atom(s) => put_text(a, PL_ATOM, s),
                Value::Str(s) => put_text(a, PL_STRING, s),
            };
            let ty = ok && with_atom(l.datatype().as_str(), |ty| unsafe { PL_put_atom(a + 1, ty) }) != 0;
            (functor(&TYPED, "^^"), ty)
        }
    };
    ok && unsafe { PL_cons_functor_v(c, f, a) } != 0
}

/// Puts an RDF term in its rdf11 form (see [`super::term::rdf11`]) into the fresh term
/// reference `c`: IRIs from the atom cache, blank nodes as `_:id` atoms (not cached: most are
/// seen once), literals by [`put_literal`].
fn put_rdf(c: term_t, r: &Rdf) -> bool {
    match r {
        Rdf::NamedNode(n) => with_atom(n.as_str(), |a| unsafe { PL_put_atom(c, a) }) != 0,
        Rdf::BlankNode(b) => put_text(c, PL_ATOM, &format!("_:{}", b.as_str())),
        Rdf::Literal(l) => put_literal(c, l),
        #[allow(unreachable_patterns)]
        other => put_text(c, PL_STRING, &other.to_string()),
    }
}

/// A fresh term reference of the foreign call being answered.
fn fresh() -> term_t {
    // SAFETY: called only inside a foreign call (every caller is an answer's unification).
    unsafe { PL_new_term_ref() }
}

/// Unifies `t` with an RDF term in its rdf11 form (see [`super::term::rdf11`]): an IRI with
/// its cached atom, anything else put by [`put_rdf`] and unified.
pub fn unify_term(t: &Term, r: &Rdf) -> PrologResult<()> {
    if let Rdf::NamedNode(n) = r {
        return unify_iri(t.term_ptr(), n.as_str());
    }
    let c = fresh();
    // SAFETY: `t` and `c` are term references of the foreign call being answered.
    outcome((c != 0 && put_rdf(c, r) && unsafe { PL_unify(t.term_ptr(), c) } != 0) as i32)
}

/// Unifies `t` with a triple's subject: an IRI's atom, or a blank node as the `_:id` atom.
pub fn unify_node(t: &Term, n: &NamedOrBlankNode) -> PrologResult<()> {
    match n {
        NamedOrBlankNode::NamedNode(n) => unify_iri(t.term_ptr(), n.as_str()),
        NamedOrBlankNode::BlankNode(b) => {
            let c = fresh();
            // SAFETY: as in `unify_term`.
            outcome(
                (c != 0
                    && put_text(c, PL_ATOM, &format!("_:{}", b.as_str()))
                    && unsafe { PL_unify(t.term_ptr(), c) } != 0) as i32,
            )
        }
    }
}

/// Unifies `t` with a predicate's IRI.
pub fn unify_predicate(t: &Term, p: &NamedNode) -> PrologResult<()> {
    unify_iri(t.term_ptr(), p.as_str())
}

/// The functor `row/N` of `kb_sparql/2`'s rows, for a query of N variables.
pub fn row_functor(n: usize) -> functor_t {
    static ROW: OnceLock<atom_t> = OnceLock::new();
    // SAFETY: the atom is valid and kept for ever; SWI-Prolog keeps a functor for ever.
    unsafe { PL_new_functor_sz(fixed(&ROW, "row"), n) }
}

/// Unifies `row` with `row(V1, ..., Vn)` of a SPARQL solution, each value in its rdf11 form and
/// `'$null$'` for an unbound variable (as `library(semweb/rdf11)`'s SPARQL client writes
/// them); `f` is [`row_functor`]`(values.len())`.
pub fn unify_row(row: &Term, f: functor_t, values: &[Option<Rdf>]) -> PrologResult<()> {
    static NULL: OnceLock<atom_t> = OnceLock::new();
    let n = values.len();
    // SAFETY: `f` is a valid functor. A row of another length than the query's variables (a
    // server's answer) gets its own functor: PL_cons_functor_v reads as many references as
    // the functor's arity.
    let f = if unsafe { PL_functor_arity_sz(f) } == n { f } else { row_functor(n) };
    // SAFETY (all calls): `row` is a term reference of the foreign call being answered;
    // PL_new_term_refs(n) gives n consecutive fresh ones (none for n = 0: a row of no
    // variables is the atom `row`, which PL_cons_functor_v makes of a 0-ary functor).
    let a = if n == 0 { 0 } else { unsafe { PL_new_term_refs(n as i32) } };
    if n > 0 && a == 0 {
        return outcome(0);
    }
    for (i, v) in values.iter().enumerate() {
        let ok = match v {
            Some(r) => put_rdf(a + i, r),
            None => unsafe { PL_put_atom(a + i, fixed(&NULL, "$null$")) != 0 },
        };
        if !ok {
            return outcome(0);
        }
    }
    let c = fresh();
    outcome((c != 0 && unsafe { PL_cons_functor_v(c, f, a) != 0 && PL_unify(row.term_ptr(), c) != 0 }) as i32)
}
