//! The nondeterministic foreign predicates: answers one at a time from a store cursor
//! ([`howmodels_kb::cursor`]) kept across backtracking.
//!
//! Each predicate makes its cursor on the first call and reads one answer ahead, so that it
//! leaves no choice point after the last answer. An answer that does not unify with the call
//! (a partly bound argument such as `X^^xsd:integer`) is undone and the next one tried. The
//! cursor is dropped when the predicate fails, raises, gives its last answer or is cut (swipl-rs
//! drops the state on `PL_PRUNED`); no lock is held between answers, so a writer never waits
//! for a query that is being backtracked into.

use oxigraph::model::{Term as Rdf, Triple};
use swipl::prelude::*;

use super::args::{iri, object, subject, text};
use super::atoms;
use super::fail::{raise, raise_in, Fail, R};
use super::handle::{is_handle, which};
use super::term::{contains_var, is_dash_var, read, Pl};
use howmodels_kb::{Kb, Solutions, Triples};

/// `owl_has/3`'s state: the cursor, the answer read ahead, and which arguments take the answer
/// (the others were bound names used in the pattern).
pub struct Has {
    triples: Triples,
    next: Option<howmodels_kb::Result<Triple>>,
    unify: [bool; 3],
    /// The unifications may fail (more than one argument, or a partly bound one, takes the
    /// answer): each answer is tried in a frame.
    undo: bool,
}

/// `kb_sparql/2`'s state.
pub struct Sparql {
    rows: Solutions,
    next: Option<howmodels_kb::Result<Vec<Option<Rdf>>>>,
    /// The row argument is a fresh variable: unifying it cannot fail.
    fresh: bool,
    /// `row/N`, N the query's variables.
    functor: swipl::fli::functor_t,
}

/// True when an `owl_has/3` argument is a name used in the pattern; false when it takes the
/// answer (unbound, or partly bound and matched by unification).
fn bound(p: &Pl) -> bool {
    is_dash_var(p) || !contains_var(p)
}

fn has_setup(kb: &Kb, s: &Pl, p: &Pl, o: &Pl) -> R<Option<Has>> {
    let unify = [!bound(s), !bound(p), !bound(o)];
    // One fresh variable taking the answer cannot fail to unify: no frame is needed to undo it.
    // (With more, telling whether two are the same variable, `owl_has(X, X, _)`, costs more
    // PL_compare calls than the frame.)
    let fresh = [s, p, o].iter().zip(unify).filter(|(x, u)| *u && **x == &Pl::Var).count();
    let undo = unify.iter().filter(|u| **u).count() > fresh.min(1);
    let names = kb.names();
    let s = if unify[0] { None } else { Some(subject(names, s)?) };
    let p = if unify[1] { None } else { Some(iri(names, p)?) };
    let o = if unify[2] { None } else { Some(object(names, o)?) };
    let mut triples = kb.pattern(s.as_ref(), p.as_ref(), o.as_ref());
    Ok(triples.next().map(|first| Has { next: Some(first), triples, unify, undo }))
}

/// The outcome of unifications done in a frame: kept when they succeed, undone when they fail
/// (`Ok(false)`), kept (with the pending exception) when they raise.
fn settle(frame: Context<'_, Frame>, r: PrologResult<()>) -> PrologResult<bool> {
    match r {
        Ok(()) => {
            frame.close();
            Ok(true)
        }
        Err(PrologError::Failure) => {
            frame.discard();
            Ok(false)
        }
        Err(e) => {
            frame.close();
            Err(e)
        }
    }
}

/// `$unify` in a frame when `undo` (see [`settle`]); without, the caller knows that the
/// unifications cannot fail (one fresh variable takes the answer), and no frame is needed.
macro_rules! attempt {
    ($ctx:expr, $undo:expr, $unify:expr) => {
        if $undo {
            let frame = $ctx.open_frame();
            let r = $unify;
            settle(frame, r)
        } else {
            $unify.map(|()| true)
        }
    };
}

/// Unifies the arguments of `owl_has/3` that take the answer with triple `t`.
fn unify_triple(args: [&Term; 3], unify: [bool; 3], t: &Triple) -> PrologResult<()> {
    if unify[0] {
        atoms::unify_node(args[0], &t.subject)?;
    }
    if unify[1] {
        atoms::unify_predicate(args[1], &t.predicate)?;
    }
    if unify[2] {
        atoms::unify_term(args[2], &t.object)?;
    }
    Ok(())
}

/// Takes the answer read ahead and reads the next one; `None` when there is none.
fn take<T, I: Iterator<Item = howmodels_kb::Result<T>>>(
    next: &mut Option<howmodels_kb::Result<T>>,
    iter: &mut I,
) -> Option<howmodels_kb::Result<T>> {
    let cur = next.take()?;
    *next = iter.next();
    Some(cur)
}

predicates! {
    nondet fn hm_has<Has>(context, kb, s, p, o) {
        setup => {
            let (sp, pp, op) = (read(context, s)?, read(context, p)?, read(context, o)?);
            match which(kb).and_then(|kb| has_setup(&kb, &sp, &pp, &op)) {
                Ok(Some(st)) => Ok(Some(st)),
                Ok(None) => Err(PrologError::Failure),
                Err(e) => raise(context, "owl_has", 3 + i64::from(is_handle(kb)), e).map(|()| None),
            }
        },
        call(st) => {
            loop {
                let t = match take(&mut st.next, &mut st.triples) {
                    None => return Err(PrologError::Failure),
                    Some(Ok(t)) => t,
                    Some(Err(e)) => return raise(context, "owl_has", 3 + i64::from(is_handle(kb)), e.into()).map(|()| false),
                };
                let ok = attempt!(context, st.undo, unify_triple([s, p, o], st.unify, &t))?;
                if ok {
                    return Ok(st.next.is_some());
                }
            }
        }
    }

    nondet fn hm_sparql<Sparql>(context, kb, query, row) {
        setup => {
            let (q, r0) = (read(context, query)?, read(context, row)?);
            let r = (|| -> R<Option<Sparql>> {
                if q == Pl::Var {
                    return Err(Fail::Unbound("the query is unbound".into()));
                }
                let mut rows = which(kb)?.sparql(&text(&q, "text")?)?;
                let functor = atoms::row_functor(rows.variables().len());
                Ok(rows.next().map(|first| Sparql { next: Some(first), rows, fresh: r0 == Pl::Var, functor }))
            })();
            match r {
                Ok(Some(st)) => Ok(Some(st)),
                Ok(None) => Err(PrologError::Failure),
                Err(e) => {
                    let t = text(&q, "text").ok();
                    raise_in(context, "kb_sparql", 2 + i64::from(is_handle(kb)), t.as_deref(), e).map(|()| None)
                }
            }
        },
        call(st) => {
            loop {
                let values = match take(&mut st.next, &mut st.rows) {
                    None => return Err(PrologError::Failure),
                    Some(Ok(v)) => v,
                    Some(Err(e)) => return raise(context, "kb_sparql", 2 + i64::from(is_handle(kb)), e.into()).map(|()| false),
                };
                let ok = attempt!(context, !st.fresh, atoms::unify_row(row, st.functor, &values))?;
                if ok {
                    return Ok(st.next.is_some());
                }
            }
        }
    }

    /// The cursors of a knowledge base still open, the answers they decoded and the
    /// compactions done (`kb_statistics/1,2`).
    semidet fn hm_statistics(context, kb, open, decoded, compactions) {
        match which(kb) {
            Ok(kb) => {
                open.unify(kb.open_cursors())?;
                decoded.unify(kb.decoded())?;
                compactions.unify(kb.compactions())
            }
            Err(e) => raise(context, "kb_statistics", 1 + i64::from(is_handle(kb)), e),
        }
    }
}

/// Registers the predicates of this module.
pub(crate) fn register_all() {
    register_hm_has();
    register_hm_sparql();
    register_hm_statistics();
}
