//! Knowledge-base handles: `kb_open/2` gives a blob of type `howmodels_kb`, and the `/N+1`
//! forms of the store's predicates (`owl_has/4`, `owl_assert/4`, `kb_sparql/3`, ...) take it as
//! their first argument; the plain forms pass `default`, the knowledge base of [`super::current`].
//!
//! A handle is closed by `kb_close/1`: later calls on it raise an existence error (checked in
//! `prolog/how_models.pl`; a call racing with the close gets `howmodels_error(kb)`). Closing a
//! handle that a query still iterates over is a permission error, raised by `kb_close/1`
//! before it calls [`hm_close_handle`]; a cursor opened anyway keeps its snapshot of the store
//! (it holds it), so nothing dangles.

use std::sync::{Arc, RwLock};

use swipl::prelude::*;

use super::preds::{text, R};
use super::term::read;
use super::{current, raise, Fail};
use howmodels_kb::Kb;

/// The data of a `howmodels_kb` blob: its knowledge base until closed.
#[arc_blob("howmodels_kb", defaults)]
pub struct KbHandle {
    kb: RwLock<Option<Arc<Kb>>>,
}

/// The knowledge base named by `t`: a handle's, or the default one (`default`, checked by the
/// Prolog wrappers).
pub(super) fn which(t: &Term) -> R<Arc<Kb>> {
    match t.get::<Arc<KbHandle>>() {
        Ok(h) => {
            h.kb.read().unwrap_or_else(|e| e.into_inner()).clone().ok_or_else(|| Fail::Lib(howmodels_kb::Error::Closed))
        }
        Err(_) => Ok(current()?),
    }
}

/// A new open handle on `kb`.
pub(super) fn new_handle(kb: Arc<Kb>) -> Arc<KbHandle> {
    Arc::new(KbHandle { kb: RwLock::new(Some(kb)) })
}

predicates! {
    semidet fn hm_open_handle(context, dir, handle) {
        let d = read(context, dir)?;
        let r = (|| -> R<Kb> {
            match d {
                super::term::Pl::Atom(ref a) if a == "memory" => Ok(Kb::memory()?),
                _ => Ok(Kb::open(&std::path::PathBuf::from(text(&d, "directory")?))?),
            }
        })();
        match r {
            Ok(kb) => handle.unify(Arc::new(KbHandle { kb: RwLock::new(Some(Arc::new(kb))) })),
            Err(e) => raise(context, "kb_open", 2, e),
        }
    }

    /// Closes a handle (flushing a persistent store); true when it was open.
    semidet fn hm_close_handle(context, handle) {
        let h: Arc<KbHandle> = handle.get()?;
        let old = h.kb.write().unwrap_or_else(|e| e.into_inner()).take();
        match old {
            Some(kb) => match kb.flush() {
                Ok(()) => Ok(()),
                Err(e) => raise(context, "kb_close", 1, e.into()),
            },
            None => Err(PrologError::Failure),
        }
    }

    /// True when `handle` is an open handle.
    semidet fn hm_handle_open(_context, handle) {
        let h: Arc<KbHandle> = handle.get()?;
        if h.kb.read().unwrap_or_else(|e| e.into_inner()).is_some() {
            Ok(())
        } else {
            Err(PrologError::Failure)
        }
    }
}

pub(super) fn register_all() {
    register_hm_open_handle();
    register_hm_close_handle();
    register_hm_handle_open();
}
