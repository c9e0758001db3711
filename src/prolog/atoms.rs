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

use oxigraph::model::Literal;
use rustc_hash::FxBuildHasher;
use swipl::fli::{
    atom_t, functor_t, term_t, PL_exception, PL_new_functor_sz, PL_unify_atom, PL_unify_term, PL_ATOM, PL_FLOAT,
    PL_FUNCTOR, PL_INT64, PL_NUTF8_CHARS, PL_NUTF8_STRING,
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
pub fn unify_iri(t: &Term, text: &str) -> PrologResult<()> {
    let t: term_t = t.term_ptr();
    // SAFETY: `t` is a term reference of the foreign call being answered (the only callers are
    // its unifications); the atom is registered while `with_atom` runs, and once unified the
    // term references it.
    outcome(with_atom(text, |a| unsafe { PL_unify_atom(t, a) }))
}

/// `^^/2` and `@/2`, made once: SWI-Prolog never frees a functor.
fn functor(cell: &OnceLock<functor_t>, name: &str) -> functor_t {
    *cell.get_or_init(|| {
        let a = Atom::new(name);
        // SAFETY: `a` is a valid atom; the functor keeps its own reference to it.
        unsafe { PL_new_functor_sz(a.atom_ptr(), 2) }
    })
}

/// Unifies `t` with a literal as `library(semweb/rdf11)` writes it: `Value^^Type` (numbers and
/// booleans as Prolog numbers / atoms, everything else as a string) or `"text"@lang`; built in
/// one `PL_unify_term` call, the datatype IRI from the atom cache.
pub fn unify_literal(t: &Term, l: &Literal) -> PrologResult<()> {
    static TYPED: OnceLock<functor_t> = OnceLock::new();
    static LANG: OnceLock<functor_t> = OnceLock::new();
    let t: term_t = t.term_ptr();
    let v = l.value();
    // SAFETY (all calls): `t` as in `unify_iri`; PL_unify_term reads its arguments as the type
    // codes before them say (a functor_t; PL_NUTF8_STRING / PL_NUTF8_CHARS a size_t length and
    // a pointer to that many bytes of UTF-8; PL_INT64 an int64_t; PL_FLOAT a double; PL_ATOM an
    // atom_t), all of which live until it returns.
    let ok = if let Some(lang) = l.language() {
        let f = functor(&LANG, "@");
        unsafe {
            PL_unify_term(
                t,
                PL_FUNCTOR as i32,
                f,
                PL_NUTF8_STRING as i32,
                v.len(),
                v.as_ptr(),
                PL_NUTF8_CHARS as i32,
                lang.len(),
                lang.as_ptr(),
            )
        }
    } else {
        let f = functor(&TYPED, "^^");
        with_atom(l.datatype().as_str(), |ty| unsafe {
            match value_of(l) {
                Value::Int(i) => PL_unify_term(t, PL_FUNCTOR as i32, f, PL_INT64 as i32, i, PL_ATOM as i32, ty),
                Value::Float(x) => PL_unify_term(t, PL_FUNCTOR as i32, f, PL_FLOAT as i32, x, PL_ATOM as i32, ty),
                Value::Atom(a) => PL_unify_term(
                    t,
                    PL_FUNCTOR as i32,
                    f,
                    PL_NUTF8_CHARS as i32,
                    a.len(),
                    a.as_ptr(),
                    PL_ATOM as i32,
                    ty,
                ),
                Value::Str(s) => PL_unify_term(
                    t,
                    PL_FUNCTOR as i32,
                    f,
                    PL_NUTF8_STRING as i32,
                    s.len(),
                    s.as_ptr(),
                    PL_ATOM as i32,
                    ty,
                ),
            }
        })
    };
    outcome(ok)
}
