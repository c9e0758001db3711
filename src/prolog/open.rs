//! `kb_open/1,2`: the options read into [`OpenOptions`] (each checked once, as SWI-Prolog's
//! own predicates check theirs, before anything is opened or closed: the options that choose
//! the store by the storage layer, [`howmodels_kb::storage::backing`], so that a new backend
//! changes nothing here) and the knowledge base opened by [`Kb::open_with`], the one place a
//! knowledge base is opened. Also `kb_close/0,1`, `kb_default/1`, and which handles are open.

use swipl::prelude::*;

use super::fail::{bad, raise, Fail, R};
use super::handle::{open_default, set_default, KbHandle};
use super::term::{read, show, Pl};
use howmodels_kb::storage::{backing, is_store_option, Backing, OptionFault, OptionValue};
use howmodels_kb::{Kb, Location, Names, OpenOptions};

/// The options of `kb_open/1,2` (documented there) as [`OpenOptions`].
fn open_options(opts: &Pl) -> R<OpenOptions> {
    let Pl::List(items) = opts else { return Err(bad("list", opts, format!("{} is not a list", show(opts)))) };
    let mut names = Names::default();
    let mut store = Vec::new();
    let mut terms = Vec::new();
    for o in items {
        let unknown = || Fail::Domain("kb_open_option", o.clone(), format!("unknown kb_open/1 option {}", show(o)));
        let (name, v) = match o {
            Pl::Var => return Err(Fail::Unbound("an option is unbound".into())),
            Pl::Atom(a) => (a.as_str(), None),
            Pl::Compound(n, a) if a.len() == 1 => (n.as_str(), Some(&a[0])),
            _ => return Err(unknown()),
        };
        match (name, v) {
            ("knowrob_namespace", Some(Pl::Atom(ns))) => names = Names::for_knowrob(ns)?,
            ("knowrob_namespace", Some(Pl::Var)) => {
                return Err(Fail::Unbound("the knowrob_namespace is unbound".into()))
            }
            ("knowrob_namespace", Some(v)) => return Err(bad("atom", v, format!("{} is not an atom", show(v)))),
            (n, _) if is_store_option(n) => {
                let value = match v {
                    None => None,
                    Some(Pl::Var) => return Err(Fail::Unbound(format!("the value of {} is unbound", show(o)))),
                    Some(Pl::Atom(t) | Pl::Str(t)) => Some(OptionValue::Text(t.clone())),
                    Some(Pl::Int(i)) => Some(OptionValue::Number(*i as f64)),
                    Some(Pl::Float(f)) => Some(OptionValue::Number(*f)),
                    Some(v) => return Err(bad("atomic", v, format!("{} is not atomic", show(v)))),
                };
                store.push((n.to_string(), value));
                terms.push((o, v));
            }
            _ => return Err(unknown()),
        }
    }
    let backing = backing(&store).map_err(|b| {
        let (o, v) = terms[b.index];
        let value = v.cloned().unwrap_or_else(|| o.clone());
        match b.fault {
            OptionFault::Unknown => Fail::Domain("kb_open_option", o.clone(), b.message),
            OptionFault::Type(t) => bad(t, &value, b.message),
            OptionFault::Domain(d) => Fail::Domain(d, value, b.message),
        }
    })?;
    Ok(OpenOptions { backing, names })
}

/// `kb_open/1`: a new default knowledge base. The old one stays open when the new one cannot
/// be opened, except when it is the same directory, which the old store must let go of first.
fn open_default_kb(opts: &Pl) -> R<()> {
    let o = open_options(opts)?;
    if let Backing::Directory(d) = &o.backing {
        if let Some(h) = open_default() {
            if matches!(h.kb()?.location(), Location::Directory(old) if old == d) {
                set_default(None)?;
            }
        }
    }
    let kb = Kb::open_with(&o)?;
    set_default(Some(KbHandle::new(kb)))
}

predicates! {
    /// `kb_open/1`.
    semidet fn hm_open(context, options) {
        let o = read(context, options)?;
        match open_default_kb(&o) {
            Ok(()) => Ok(()),
            Err(e) => raise(context, "kb_open", 1, e),
        }
    }

    /// `kb_open/2`: a handle.
    semidet fn hm_open_handle(context, options, handle) {
        let o = read(context, options)?;
        match open_options(&o).and_then(|o| Ok(Kb::open_with(&o)?)) {
            Ok(kb) => handle.unify(KbHandle::new(kb)),
            Err(e) => raise(context, "kb_open", 2, e),
        }
    }

    /// `kb_close/0`: closes the default knowledge base (the next use opens one in memory).
    semidet fn hm_close(context) {
        match set_default(None) {
            Ok(()) => Ok(()),
            Err(e) => raise(context, "kb_close", 0, e),
        }
    }

    /// Closes a handle (flushing a persistent store); true when it was open.
    semidet fn hm_close_handle(context, handle) {
        let h: std::sync::Arc<KbHandle> = handle.get()?;
        match h.close() {
            Ok(true) => Ok(()),
            Ok(false) => Err(PrologError::Failure),
            Err(e) => raise(context, "kb_close", 1, e),
        }
    }

    /// True when `handle` is an open handle.
    semidet fn hm_handle_open(_context, handle) {
        let h: std::sync::Arc<KbHandle> = handle.get()?;
        if h.is_open() {
            Ok(())
        } else {
            Err(PrologError::Failure)
        }
    }

    /// `kb_default/1`: the default knowledge base's handle.
    semidet fn hm_default(context, handle) {
        match super::handle::default_handle() {
            Ok(h) => handle.unify(h),
            Err(e) => raise(context, "kb_default", 1, e),
        }
    }
}

/// Registers the predicates of this module.
pub(crate) fn register_all() {
    register_hm_open();
    register_hm_open_handle();
    register_hm_close();
    register_hm_close_handle();
    register_hm_handle_open();
    register_hm_default();
}
