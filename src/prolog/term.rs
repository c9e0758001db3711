//! A plain Rust picture of a Prolog term ([`Pl`]), read from and written to swipl-rs terms, and
//! the conversions between it and the knowledge base's types. Nothing here knows the store.

use oxigraph::model::Term as Rdf;
use swipl::prelude::*;

use howmodels_kb::vocab::xsd;
use howmodels_kb::Arg;

/// A Prolog term as data.
#[derive(Clone, Debug, PartialEq)]
pub enum Pl {
    /// An unbound variable.
    Var,
    /// An atom (`[]` included, as the empty list).
    Atom(String),
    /// A string.
    Str(String),
    /// An integer that fits in i64.
    Int(i64),
    /// A float.
    Float(f64),
    /// A compound `name(args...)`.
    Compound(String, Vec<Pl>),
    /// A proper list.
    List(Vec<Pl>),
}

/// The functor of a partial list as read: its elements, then its tail (`[A, B|T]` is
/// `$partial_list(A, B, T)`), so that callers reject it; [`put`] and [`show`] write it back as
/// the list.
pub const PARTIAL_LIST: &str = "$partial_list";

/// Why a term could not be read or converted: the culprit's text and the expected type.
#[derive(Debug)]
pub struct Bad {
    /// The ISO type (`rdf_term`, `trajectory`, ...).
    pub expected: &'static str,
    /// What is wrong.
    pub message: String,
}

fn bad(expected: &'static str, message: impl Into<String>) -> Bad {
    Bad { expected, message: message.into() }
}

/// Deepest nesting of compounds (and lists in lists) that [`read`] accepts. Names, literals and
/// trajectories need 3 levels; the bound keeps a hostile term from overflowing the C stack.
pub const MAX_DEPTH: usize = 1000;

/// What [`read`] gives for a term nested deeper than [`MAX_DEPTH`]: callers reject it as a
/// culprit shown as `a term nested deeper than 1000 levels`.
pub const TOO_DEEP: &str = "$too_deep";

/// What [`read`] gives for a cyclic list (`L = [a|L]`), which has no end to walk to: callers
/// reject it as a culprit shown as `a cyclic list`. (A cyclic compound is deeper than
/// [`MAX_DEPTH`].)
pub const CYCLIC: &str = "$cyclic_list";

/// What the list starting at `t` is, by `PL_skip_list` (which stops on a cycle):
/// `PL_LIST`, `PL_PARTIAL_LIST`, `PL_CYCLIC_TERM` or `PL_NOT_A_LIST`.
pub fn list_kind(t: &Term) -> u32 {
    let mut len = 0usize;
    // SAFETY: `t` is a term reference of the foreign call being run; a zero tail reference
    // asks for no tail.
    unsafe { swipl::fli::PL_skip_list(t.term_ptr(), 0, &mut len) as u32 }
}

/// Reads a term (deeply). Lists are walked iteratively (any length; a cyclic one becomes
/// [`CYCLIC`]); compounds and nested lists deeper than [`MAX_DEPTH`] become [`TOO_DEEP`].
pub fn read<C: QueryableContextType>(ctx: &Context<'_, C>, t: &Term) -> PrologResult<Pl> {
    read_at(ctx, t, 0)
}

fn read_at<C: QueryableContextType>(ctx: &Context<'_, C>, t: &Term, depth: usize) -> PrologResult<Pl> {
    if depth > MAX_DEPTH {
        return Ok(Pl::Compound(TOO_DEEP.into(), vec![]));
    }
    Ok(match kind(t) {
        TermType::Variable => Pl::Var,
        TermType::Atom => Pl::Atom(atom_text(t)?),
        TermType::Nil => Pl::List(vec![]),
        TermType::String => Pl::Str(t.get_str(|s| s.unwrap_or_default().to_string())?),
        TermType::Integer => match t.get::<i64>() {
            Ok(i) => Pl::Int(i),
            Err(_) => Pl::Compound("$bigint".into(), vec![]),
        },
        TermType::Float => Pl::Float(t.get::<f64>()?),
        TermType::ListPair if list_kind(t) == swipl::fli::PL_CYCLIC_TERM => Pl::Compound(CYCLIC.into(), vec![]),
        TermType::ListPair => {
            let mut items = Vec::new();
            let mut cur = t.clone();
            loop {
                match cur.term_type() {
                    TermType::ListPair => {
                        let mut cell = ctx.compound_terms_vec(&cur)?;
                        let tail = cell.pop().expect("2 args");
                        let head = cell.pop().expect("2 args");
                        items.push(read_at(ctx, &head, depth + 1)?);
                        cur = tail;
                    }
                    TermType::Nil => return Ok(Pl::List(items)),
                    _ => {
                        // A partial list: keep it as a compound so that callers reject it.
                        items.push(read_at(ctx, &cur, depth + 1)?);
                        return Ok(Pl::Compound(PARTIAL_LIST.into(), items));
                    }
                }
            }
        }
        TermType::CompoundTerm => {
            let f: Functor = t.get()?;
            let args =
                ctx.compound_terms_vec(t)?.iter().map(|a| read_at(ctx, a, depth + 1)).collect::<PrologResult<_>>()?;
            Pl::Compound(f.name_string(), args)
        }
        _ => Pl::Compound("$unsupported".into(), vec![]),
    })
}

/// The type of `t`, as swipl-rs's `Term::term_type` gives it without asking SWI-Prolog which
/// engine is current first (the caller reads a term of its own foreign call): reading the
/// arguments of `owl_has/3` is on the path of every call.
fn kind(t: &Term) -> TermType {
    use swipl::fli::*;
    // SAFETY: `t` is a term reference of the foreign call being run (every caller of `read`).
    match unsafe { PL_term_type(t.term_ptr()) } as u32 {
        PL_VARIABLE => TermType::Variable,
        PL_ATOM => TermType::Atom,
        PL_INTEGER => TermType::Integer,
        PL_RATIONAL => TermType::Rational,
        PL_FLOAT => TermType::Float,
        PL_STRING => TermType::String,
        PL_TERM => TermType::CompoundTerm,
        PL_NIL => TermType::Nil,
        PL_BLOB => TermType::Blob,
        PL_LIST_PAIR => TermType::ListPair,
        PL_DICT => TermType::Dict,
        _ => TermType::Unknown,
    }
}

/// The text of an atom. An ASCII atom's text is read in place (`PL_atom_nchars`); others are
/// converted to UTF-8 by SWI-Prolog (`PL_get_nchars`, which copies into a buffer that lives
/// until the foreign call returns: for a long list of triples, most of the reading time).
fn atom_text(t: &Term) -> PrologResult<String> {
    use swipl::fli::{atom_t, PL_atom_nchars, PL_get_atom};
    let mut a: atom_t = 0;
    // SAFETY: `t` is a live term reference of the active engine (checked by swipl-rs when it
    // was made); PL_atom_nchars returns the atom's own ISO Latin-1 text (or null for a wide
    // atom), valid while the atom is, which `t` keeps alive during this call.
    let fast = unsafe {
        if PL_get_atom(t.term_ptr(), &mut a) == 0 {
            None
        } else {
            let mut len = 0usize;
            let p = PL_atom_nchars(a, &mut len);
            if p.is_null() {
                None
            } else {
                let bytes = std::slice::from_raw_parts(p as *const u8, len);
                // ASCII is the same in Latin-1 and UTF-8.
                bytes.is_ascii().then(|| String::from_utf8_lossy(bytes).into_owned())
            }
        }
    };
    match fast {
        Some(s) => Ok(s),
        None => t.get_atom_name(|s| s.unwrap_or_default().to_string()),
    }
}

/// Builds a new term holding `p`.
pub fn put<'a, C: QueryableContextType>(ctx: &'a Context<'a, C>, p: &Pl) -> PrologResult<Term<'a>> {
    let t = ctx.new_term_ref();
    match p {
        Pl::Var => {}
        Pl::Atom(a) => t.unify(atomable(a.as_str()))?,
        Pl::Str(s) => t.unify(s.as_str())?,
        Pl::Int(i) => t.unify(*i)?,
        Pl::Float(f) => t.unify(*f)?,
        // A partial list read by `read`: put back as the list it was (`[A, B|Tail]`).
        Pl::Compound(name, args) if name == PARTIAL_LIST && !args.is_empty() => {
            let mut tail = put(ctx, &args[args.len() - 1])?;
            for a in args[..args.len() - 1].iter().rev() {
                let cell = ctx.new_term_ref();
                cell.unify(Functor::new(atomable("[|]"), 2))?;
                let head = put(ctx, a)?;
                cell.unify_arg(1, &head)?;
                cell.unify_arg(2, &tail)?;
                tail = cell;
            }
            return Ok(tail);
        }
        Pl::Compound(name, args) => {
            let arity = u16::try_from(args.len()).map_err(|_| PrologError::Failure)?;
            t.unify(Functor::new(atomable(name.as_str()), arity))?;
            for (i, a) in args.iter().enumerate() {
                let sub = put(ctx, a)?;
                t.unify_arg(i + 1, &sub)?;
            }
        }
        Pl::List(items) => {
            let subs: Vec<Term> = items.iter().map(|a| put(ctx, a)).collect::<PrologResult<_>>()?;
            t.unify(subs.as_slice())?;
        }
    }
    Ok(t)
}

/// True when `p` has an unbound variable somewhere.
pub fn contains_var(p: &Pl) -> bool {
    match p {
        Pl::Var => true,
        Pl::Compound(_, a) | Pl::List(a) => a.iter().any(contains_var),
        _ => false,
    }
}

/// `Name-Var` with `Name` ground: the listing's `trajectory-Mean` written verbatim (see
/// [`to_arg`]), a name and not a pattern.
pub fn is_dash_var(p: &Pl) -> bool {
    matches!(p, Pl::Compound(n, a) if n == "-" && a.len() == 2 && a[1] == Pl::Var && !contains_var(&a[0]))
}

/// Shorthands.
pub fn atom(s: impl Into<String>) -> Pl {
    Pl::Atom(s.into())
}
/// `name(args)`.
pub fn compound(name: &str, args: Vec<Pl>) -> Pl {
    Pl::Compound(name.into(), args)
}

fn flat_name(p: &Pl) -> Option<String> {
    match p {
        Pl::Atom(a) => Some(a.clone()),
        Pl::Int(i) => Some(i.to_string()),
        // The paper's listing written verbatim in Prolog makes `Mean` of `trajectory-Mean` a
        // variable: `Name-Var` reads as `Name-Mean`.
        Pl::Compound(n, a) if n == "-" && a.len() == 2 && a[1] == Pl::Var => {
            Some(format!("{}-Mean", flat_name(&a[0])?))
        }
        Pl::Compound(n, a) if n == "-" && a.len() == 2 => Some(format!("{}-{}", flat_name(&a[0])?, flat_name(&a[1])?)),
        _ => None,
    }
}

fn lexical(p: &Pl) -> Option<String> {
    match p {
        Pl::Atom(a) | Pl::Str(a) => Some(a.clone()),
        Pl::Int(i) => Some(i.to_string()),
        Pl::Float(f) => Some(format!("{f:?}")),
        _ => None,
    }
}

/// Sorts a Prolog term into a knowledge-base argument (see `kb::names` for the resolution).
/// `Var` is not an argument: callers treat it as "any".
pub fn to_arg(p: &Pl) -> Result<Arg, Bad> {
    let e = || bad("rdf_term", format!("{} is not a name, IRI or literal", show(p)));
    Ok(match p {
        Pl::Atom(a) => Arg::Atom(a.clone()),
        Pl::Str(s) => Arg::Str(s.clone()),
        Pl::Int(i) => Arg::Int(*i),
        Pl::Float(f) => Arg::Float(*f),
        Pl::Compound(n, a) if n == ":" && a.len() == 2 => match (&a[0], &a[1]) {
            (Pl::Atom(p), Pl::Atom(l)) => Arg::Prefixed(p.clone(), l.clone()),
            (Pl::Atom(p), other) => Arg::Prefixed(p.clone(), flat_name(other).ok_or_else(e)?),
            _ => return Err(e()),
        },
        Pl::Compound(n, a) if n == "-" && a.len() == 2 => Arg::Atom(flat_name(p).ok_or_else(e)?),
        Pl::Compound(n, a) if n == "^^" && a.len() == 2 => {
            Arg::Typed(lexical(&a[0]).ok_or_else(e)?, Box::new(to_arg(&a[1])?))
        }
        Pl::Compound(n, a) if n == "@" && a.len() == 2 => match (&a[0], &a[1]) {
            (Pl::Str(s) | Pl::Atom(s), Pl::Atom(l)) => Arg::Lang(s.clone(), l.clone()),
            _ => return Err(e()),
        },
        Pl::Compound(n, a) if n == "literal" && a.len() == 1 => match &a[0] {
            Pl::Compound(k, b) if k == "type" && b.len() == 2 => {
                Arg::Typed(lexical(&b[1]).ok_or_else(e)?, Box::new(to_arg(&b[0])?))
            }
            Pl::Compound(k, b) if k == "lang" && b.len() == 2 => match (&b[0], lexical(&b[1])) {
                (Pl::Atom(l), Some(v)) => Arg::Lang(v, l.clone()),
                _ => return Err(e()),
            },
            other => Arg::Str(lexical(other).ok_or_else(e)?),
        },
        _ => return Err(e()),
    })
}

/// A short readable rendering for messages.
pub fn show(p: &Pl) -> String {
    match p {
        Pl::Var => "_".into(),
        Pl::Atom(a) => format!("'{a}'"),
        Pl::Str(s) => format!("{s:?}"),
        Pl::Int(i) => i.to_string(),
        Pl::Float(f) => format!("{f:?}"),
        Pl::Compound(n, _) if n == TOO_DEEP => format!("a term nested deeper than {MAX_DEPTH} levels"),
        Pl::Compound(n, _) if n == CYCLIC => "a cyclic list".into(),
        Pl::Compound(n, a) if n == PARTIAL_LIST && !a.is_empty() => {
            let items: Vec<String> = a[..a.len() - 1].iter().map(show).collect();
            format!("[{}|{}]", items.join(","), show(&a[a.len() - 1]))
        }
        Pl::Compound(n, a) => format!("{n}({})", a.iter().map(show).collect::<Vec<_>>().join(",")),
        Pl::List(a) => format!("[{}]", a.iter().map(show).collect::<Vec<_>>().join(",")),
    }
}

/// An RDF term as SWI's `library(semweb/rdf11)` writes it: IRIs and blank nodes (`_:id`) as
/// atoms, literals as `Value^^Type` (numbers and booleans as Prolog numbers / atoms, everything
/// else as strings) or `"text"@lang`.
pub fn rdf11(t: &Rdf) -> Pl {
    match t {
        Rdf::NamedNode(n) => atom(n.as_str()),
        Rdf::BlankNode(b) => atom(format!("_:{}", b.as_str())),
        Rdf::Literal(l) => {
            if let Some(lang) = l.language() {
                return compound("@", vec![Pl::Str(l.value().into()), atom(lang)]);
            }
            let value = match value_of(l) {
                Value::Int(i) => Pl::Int(i),
                Value::Float(f) => Pl::Float(f),
                Value::Atom(a) => atom(a),
                Value::Str(s) => Pl::Str(s.into()),
            };
            compound("^^", vec![value, atom(l.datatype().as_str())])
        }
        #[allow(unreachable_patterns)]
        other => Pl::Str(other.to_string()),
    }
}

/// The Prolog value of a typed literal in the rdf11 form `Value^^Type`.
pub(super) enum Value<'a> {
    Int(i64),
    Float(f64),
    Atom(&'a str),
    Str(&'a str),
}

/// Numbers and booleans as Prolog numbers / atoms, everything else as a string.
pub(super) fn value_of(l: &oxigraph::model::Literal) -> Value<'_> {
    let v = l.value();
    match l.datatype() {
        xsd::INTEGER | xsd::INT | xsd::LONG | xsd::NON_NEGATIVE_INTEGER => {
            v.trim().parse::<i64>().map(Value::Int).unwrap_or(Value::Str(v))
        }
        xsd::DOUBLE | xsd::FLOAT | xsd::DECIMAL => v.trim().parse::<f64>().map(Value::Float).unwrap_or(Value::Str(v)),
        // "1" and "0" are lexical forms of xsd:boolean too (Virtuoso answers them for true and
        // false); rdf11 gives the canonical atom, as library(semweb/rdf11) reads them.
        xsd::BOOLEAN if v == "true" || v == "1" => Value::Atom("true"),
        xsd::BOOLEAN if v == "false" || v == "0" => Value::Atom("false"),
        _ => Value::Str(v),
    }
}

/// An RDF term as `library(semweb/rdf_db)` stores it: resources as atoms, literals as
/// `literal(Lex)`, `literal(type(Type, Lex))` or `literal(lang(Lang, Lex))` with atom lexicals.
pub fn rdf_db(t: &Rdf) -> Pl {
    match t {
        Rdf::Literal(l) => {
            let lex = atom(l.value());
            let inner = if let Some(lang) = l.language() {
                compound("lang", vec![atom(lang), lex])
            } else if l.datatype().as_str() == xsd::STRING {
                lex
            } else {
                compound("type", vec![atom(l.datatype().as_str()), lex])
            };
            compound("literal", vec![inner])
        }
        other => rdf11(other),
    }
}

/// A number as f64.
pub fn number(p: &Pl) -> Option<f64> {
    match p {
        Pl::Int(i) => Some(*i as f64),
        Pl::Float(f) => Some(*f),
        _ => None,
    }
}
