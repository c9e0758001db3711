//! The SWI-Prolog foreign library (feature `prolog`): thin predicates over [`howmodels_kb`].
//!
//! Loaded by `prolog/how_models.pl` (which documents the public API); the predicates here are
//! named `hm_*` and are wrapped there. Every predicate reads its arguments into plain data
//! ([`term::Pl`]), calls the knowledge base, and builds its answer; every error becomes a Prolog
//! exception `error(Formal, context(Name/Arity, Message))`:
//! - `instantiation_error` for an unbound argument that needs a value;
//! - `type_error(Type, Culprit)` for a term of the wrong shape;
//! - `domain_error(Domain, Culprit)` for a value outside the known ones (an unknown option);
//! - `howmodels_error(Kind)` for an error of the library (`Kind` one of `io`, `parse`, `segment`,
//!   `param`, `model`, `kb`), the message saying what and where.
//!
//! The default knowledge base is one global behind a lock ([`current`]), opened in memory on
//! first use; `kb_open/2` makes others, as handles (`handle.rs`).
//! SWI-Prolog calls `install_howmodels` (or `install_libhowmodels` / `install`, by file name)
//! when it loads the library.

mod atoms;
mod handle;
mod mocap;
mod preds;
mod sparql;
mod stream;
pub mod term;

use std::sync::{Arc, RwLock};

use swipl::prelude::*;

use howmodels_kb::Error;
use howmodels_kb::Kb;
use term::{atom, compound, put, Bad, Pl};

static KB: RwLock<Option<Arc<Kb>>> = RwLock::new(None);

/// The open knowledge base; an in-memory one is opened if none is.
pub fn current() -> howmodels_kb::Result<Arc<Kb>> {
    if let Some(kb) = KB.read().unwrap_or_else(|e| e.into_inner()).as_ref() {
        return Ok(kb.clone());
    }
    let mut w = KB.write().unwrap_or_else(|e| e.into_inner());
    if let Some(kb) = w.as_ref() {
        return Ok(kb.clone());
    }
    let kb = Arc::new(Kb::memory()?);
    *w = Some(kb.clone());
    Ok(kb)
}

/// Replaces the open knowledge base (`None` closes it).
pub fn replace(kb: Option<Kb>) {
    let old = {
        let mut w = KB.write().unwrap_or_else(|e| e.into_inner());
        std::mem::replace(&mut *w, kb.map(Arc::new))
    };
    if let Some(old) = old {
        let _ = old.flush();
    }
}

/// Why a predicate failed.
pub(crate) enum Fail {
    /// An unbound argument that needs a value (the message says which).
    Unbound(String),
    /// A term of the wrong shape.
    Bad(Bad, Pl),
    /// A value outside its domain: the domain, the culprit, the message.
    Domain(&'static str, Pl, String),
    /// An error of the library.
    Lib(Error),
}

impl From<Error> for Fail {
    fn from(e: Error) -> Self {
        Fail::Lib(e)
    }
}

impl From<howmodels_io::Error> for Fail {
    fn from(e: howmodels_io::Error) -> Self {
        Fail::Lib(e.into())
    }
}

impl From<howmodels_core::Error> for Fail {
    fn from(e: howmodels_core::Error) -> Self {
        Fail::Lib(e.into())
    }
}

/// Raises `f` as a Prolog exception from predicate `name/arity`.
pub(crate) fn raise<C: QueryableContextType>(
    ctx: &Context<'_, C>,
    name: &str,
    arity: i64,
    f: Fail,
) -> PrologResult<()> {
    let (formal, msg) = match f {
        Fail::Unbound(msg) => (atom("instantiation_error"), msg),
        Fail::Bad(b, culprit) => (compound("type_error", vec![atom(b.expected), culprit]), b.message),
        Fail::Domain(d, culprit, msg) => (compound("domain_error", vec![atom(d), culprit]), msg),
        Fail::Lib(e) => (compound("howmodels_error", vec![atom(e.kind())]), e.to_string()),
    };
    let ctx_term = compound("context", vec![compound("/", vec![atom(name), Pl::Int(arity)]), Pl::Str(msg)]);
    let e = put(ctx, &compound("error", vec![formal, ctx_term]))?;
    ctx.raise_exception(&e)
}

#[no_mangle]
/// Entry point SWI-Prolog calls for `howmodels.so`.
pub extern "C" fn install_howmodels() {
    register();
}

#[no_mangle]
/// Entry point SWI-Prolog calls for `libhowmodels.so`.
pub extern "C" fn install_libhowmodels() {
    register();
}

#[no_mangle]
/// Generic entry point.
pub extern "C" fn install() {
    register();
}

fn register() {
    preds::register_all();
    stream::register_all();
    handle::register_all();
    mocap::register();
    sparql::register_all();
}
