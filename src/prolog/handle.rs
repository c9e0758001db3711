//! Knowledge-base handles: blobs of type `howmodels_kb`. `kb_open/2` makes one; the default
//! knowledge base (`kb_open/1`, the plain forms of the predicates, `kb_default/1`) is a handle
//! like any other, held in [`DEFAULT`] and opened in memory on first use.
//!
//! Every predicate takes the knowledge base as its first argument: a handle, or the atom
//! `default` that the plain forms of `prolog/how_models.pl` pass. A handle is closed by
//! `kb_close/1` (the default one by `kb_close/0` too): later calls on it raise an existence
//! error (checked in `prolog/how_models.pl`; a call racing with the close gets
//! `howmodels_error(kb)`). Closing a handle that a query still iterates over is a permission
//! error, raised by `kb_close/1` before it closes; a cursor opened anyway keeps its snapshot of
//! the store (it holds it), so nothing dangles.

use std::sync::{Arc, RwLock};

use swipl::prelude::*;

use super::fail::{Fail, R};
use howmodels_kb::Kb;

/// The data of a `howmodels_kb` blob: its knowledge base until closed.
#[arc_blob("howmodels_kb", defaults)]
pub struct KbHandle {
    kb: RwLock<Option<Arc<Kb>>>,
}

impl KbHandle {
    /// A new open handle on `kb`.
    pub(crate) fn new(kb: Kb) -> Arc<KbHandle> {
        Arc::new(KbHandle { kb: RwLock::new(Some(Arc::new(kb))) })
    }

    /// The knowledge base, or `Closed`.
    pub(crate) fn kb(&self) -> R<Arc<Kb>> {
        self.kb.read().unwrap_or_else(|e| e.into_inner()).clone().ok_or(Fail::Lib(howmodels_kb::Error::Closed))
    }

    /// True while open.
    pub(crate) fn is_open(&self) -> bool {
        self.kb.read().unwrap_or_else(|e| e.into_inner()).is_some()
    }

    /// Closes the handle, flushing a persistent store; false when it was closed already.
    pub(crate) fn close(&self) -> R<bool> {
        let old = self.kb.write().unwrap_or_else(|e| e.into_inner()).take();
        match old {
            Some(kb) => {
                kb.flush()?;
                Ok(true)
            }
            None => Ok(false),
        }
    }
}

/// The default knowledge base's handle (`None` until first use and after `kb_close/0`).
static DEFAULT: RwLock<Option<Arc<KbHandle>>> = RwLock::new(None);

/// The default knowledge base's handle; an in-memory one is opened if none is open.
pub(crate) fn default_handle() -> R<Arc<KbHandle>> {
    if let Some(h) = DEFAULT.read().unwrap_or_else(|e| e.into_inner()).as_ref() {
        if h.is_open() {
            return Ok(h.clone());
        }
    }
    let mut w = DEFAULT.write().unwrap_or_else(|e| e.into_inner());
    if let Some(h) = w.as_ref() {
        if h.is_open() {
            return Ok(h.clone());
        }
    }
    let h = KbHandle::new(Kb::memory()?);
    *w = Some(h.clone());
    Ok(h)
}

/// The open default handle, if there is one (opens nothing).
pub(crate) fn open_default() -> Option<Arc<KbHandle>> {
    DEFAULT.read().unwrap_or_else(|e| e.into_inner()).as_ref().filter(|h| h.is_open()).cloned()
}

/// Makes `h` the default knowledge base (`None`: none, the next use opens one in memory) and
/// closes the one it replaces.
pub(crate) fn set_default(h: Option<Arc<KbHandle>>) -> R<()> {
    let old = std::mem::replace(&mut *DEFAULT.write().unwrap_or_else(|e| e.into_inner()), h);
    if let Some(old) = old {
        old.close()?;
    }
    Ok(())
}

/// The knowledge base `t` names: a handle blob's, or the default one's (`default`, checked by
/// the Prolog wrappers). On the path of every call: the default one is read without cloning
/// its handle.
pub(crate) fn which(t: &Term) -> R<Arc<Kb>> {
    if let Ok(h) = t.get::<Arc<KbHandle>>() {
        return h.kb();
    }
    if let Some(h) = DEFAULT.read().unwrap_or_else(|e| e.into_inner()).as_ref() {
        if let Some(kb) = h.kb.read().unwrap_or_else(|e| e.into_inner()).as_ref() {
            return Ok(kb.clone());
        }
    }
    default_handle()?.kb()
}

/// True when `t` is a handle blob (the `/N+1` form of a predicate), not `default`.
pub(crate) fn is_handle(t: &Term) -> bool {
    t.get::<Arc<KbHandle>>().is_ok()
}
