//! The arguments of the predicates, read from [`Pl`] into the knowledge base's types: names
//! resolved with the name resolution of the knowledge base they are given to (its KnowRob
//! namespace), triples, trajectories, contexts. Every bad argument is a [`Fail`] naming it.

use std::collections::BTreeMap;

use oxigraph::model::{NamedNode, NamedOrBlankNode, Term as Rdf, Triple};
use swipl::prelude::*;

use super::fail::{bad, Fail, R};
use super::term::{contains_var, is_dash_var, number, read, show, to_arg, Pl};
use howmodels_core::trajectory::Segment;
use howmodels_kb::names::local_name;
use howmodels_kb::{Arg, Kb, Names};

fn arg(p: &Pl) -> R<Arg> {
    to_arg(p).map_err(|b| Fail::Bad(b, p.clone()))
}

/// A subject or predicate argument: a name, not a literal (`type_error(rdf_resource, P)`).
fn resource(p: &Pl) -> R<Arg> {
    match arg(p)? {
        a @ (Arg::Atom(_) | Arg::Prefixed(..)) => Ok(a),
        _ => Err(bad("rdf_resource", p, format!("{} is a literal, not a name, IRI or blank node", show(p)))),
    }
}

/// A subject (a name or a blank node).
pub(crate) fn subject(names: Names, p: &Pl) -> R<NamedOrBlankNode> {
    Ok(names.resolve_subject(&resource(p)?)?)
}

/// An IRI (a predicate, a model, a class).
pub(crate) fn iri(names: Names, p: &Pl) -> R<NamedNode> {
    Ok(names.resolve_iri(&resource(p)?)?)
}

/// An object (any RDF term).
pub(crate) fn object(names: Names, p: &Pl) -> R<Rdf> {
    Ok(names.resolve_object(&arg(p)?)?)
}

/// An atom or a string; `type_error(What, P)` otherwise.
pub(crate) fn text(p: &Pl, what: &'static str) -> R<String> {
    match p {
        Pl::Atom(s) | Pl::Str(s) => Ok(s.clone()),
        _ => Err(bad(what, p, format!("{} is not an atom or string", show(p)))),
    }
}

/// A ground triple `S P O`.
pub(crate) fn triple(names: Names, s: &Pl, p: &Pl, o: &Pl) -> R<Triple> {
    for (x, w) in [(s, "subject"), (p, "predicate"), (o, "object")] {
        if contains_var(x) && !is_dash_var(x) {
            return Err(Fail::Unbound(format!(
                "the {w} {} is not ground (owl_assert/owl_retract need ground triples)",
                show(x)
            )));
        }
    }
    Ok(Triple::new(subject(names, s)?, iri(names, p)?, object(names, o)?))
}

/// The triples of `owl_assert_all/1`'s list, each element read and converted as the walk
/// reaches it, so that a batch of 100,000 holds its triples and not also the whole list as
/// [`Pl`] (which cost more in fresh pages than the conversion itself). `None` when the term is
/// not a proper list; the first bad element's error otherwise.
pub(crate) fn list_triples<C: QueryableContextType>(
    ctx: &Context<'_, C>,
    names: Names,
    list: &Term,
) -> PrologResult<Option<R<Vec<Triple>>>> {
    use swipl::fli::{PL_get_list, PL_LIST};
    if super::term::list_kind(list) != PL_LIST {
        return Ok(None);
    }
    let head = ctx.new_term_ref();
    let tail = ctx.new_term_ref();
    tail.unify(list)?;
    let mut out = Vec::new();
    // SAFETY: `head` and `tail` are term references of this foreign call; PL_get_list puts
    // the list cell's head and tail into them (the tail into the reference it reads), and
    // fails at the end of the list, which is `[]` (PL_skip_list said so).
    while unsafe { PL_get_list(tail.term_ptr(), head.term_ptr(), tail.term_ptr()) } != 0 {
        match list_triple(names, &read(ctx, &head)?) {
            Ok(t) => out.push(t),
            Err(e) => return Ok(Some(Err(e))),
        }
    }
    Ok(Some(Ok(out)))
}

/// One element of `owl_assert_all/1`'s list: `t(S, P, O)` or `rdf(S, P, O)`.
fn list_triple(names: Names, it: &Pl) -> R<Triple> {
    match it {
        Pl::Compound(n, a) if (n == "t" || n == "rdf") && a.len() == 3 => triple(names, &a[0], &a[1], &a[2]),
        Pl::Var => Err(Fail::Unbound("an element of the list is unbound".into())),
        _ => Err(bad("triple", it, format!("{} is not t(S, P, O)", show(it)))),
    }
}

/// A trajectory argument: a list of `[X,Y,Z]`, a trajectory literal `Lex^^Type`, or an action
/// individual of `kb` that has one.
pub(crate) fn trajectory(kb: &Kb, p: &Pl) -> R<Segment> {
    match p {
        Pl::List(items) => {
            let mut pts = Vec::with_capacity(items.len());
            for it in items {
                match it {
                    Pl::List(c) if c.len() == 3 => {
                        let v: Option<Vec<f64>> = c.iter().map(number).collect();
                        let v = v.ok_or_else(|| {
                            bad("trajectory", p, format!("{} is not a point [X,Y,Z] of numbers", show(it)))
                        })?;
                        pts.push([v[0], v[1], v[2]]);
                    }
                    _ => return Err(bad("trajectory", p, format!("{} is not a point [X,Y,Z]", show(it)))),
                }
            }
            Ok(Segment::new("query", pts))
        }
        Pl::Compound(n, a) if n == "^^" && a.len() == 2 => match &a[0] {
            Pl::Str(s) | Pl::Atom(s) => Ok(Segment::new("query", howmodels_kb::owl::parse_trajectory(s)?)),
            _ => Err(bad("trajectory", p, "a trajectory literal's lexical form must be a string")),
        },
        Pl::Compound(n, _) if n == super::term::PARTIAL_LIST => {
            Err(bad("trajectory", p, format!("{} is a partial list (its tail is unbound)", show(p))))
        }
        Pl::Atom(_) | Pl::Compound(..) => {
            let s = subject(kb.names(), p)?;
            kb.segment_of(&s, None)?
                .ok_or_else(|| bad("trajectory", p, format!("{} has no howmodels:trajectory", show(p))))
        }
        _ => Err(bad(
            "trajectory",
            p,
            format!("{} is not a trajectory (a list of [X,Y,Z], a trajectory literal or an action with one)", show(p)),
        )),
    }
}

/// `[objectActedOn='Cup', ...]` -> observable local name -> value local name, in `kb`.
pub(crate) fn context_map(kb: &Kb, p: &Pl) -> R<BTreeMap<String, String>> {
    let Pl::List(items) = p else {
        return Err(bad("list", p, format!("{} is not a list of Observable=Value", show(p))));
    };
    let names = kb.names();
    let mut out = BTreeMap::new();
    for it in items {
        match it {
            Pl::Compound(n, a) if n == "=" && a.len() == 2 => {
                let k = local_name(iri(names, &a[0])?.as_str()).to_string();
                let v = kb.value_of(&object(names, &a[1])?)?;
                out.insert(k, v);
            }
            _ => return Err(bad("observable_value", it, format!("{} is not Observable=Value", show(it)))),
        }
    }
    Ok(out)
}
