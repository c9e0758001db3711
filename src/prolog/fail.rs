//! Why a predicate failed ([`Fail`]) and the Prolog exception it raises ([`raise`]): every error
//! becomes `error(Formal, Context)` as SWI-Prolog's own predicates raise it, so that a user
//! catches it as they catch SWI's:
//!
//! | what | Formal | Context |
//! |---|---|---|
//! | an unbound argument that needs a value | `instantiation_error` | `context(Name/Arity, Message)` |
//! | a term of the wrong shape | `type_error(Type, Culprit)` | the same |
//! | a value outside its domain (an unknown option, an option's value out of range, an IRI that does not parse, a SPARQL update given to `kb_sparql`) | `domain_error(Domain, Culprit)` | the same |
//! | a file that does not exist or cannot be opened (as `open/3` raises it) | `existence_error(source_sink, Path)`, `permission_error(open, source_sink, Path)` | the same |
//! | a directory that cannot be made or read | `existence_error(directory, Dir)`, `permission_error(create, directory, Dir)` | the same |
//! | an unknown prefix `P:Local` (as `rdf_global_id/2`) | `existence_error(rdf_prefix, P)` | the same |
//! | a SPARQL syntax error | `syntax_error(sparql(Message))` | `string(Text, CharNo)`, as SWI's syntax errors in a text |
//! | what no ISO or SWI error says (a model that cannot learn, a bad file's content, a server's error) | `howmodels_error(Kind)` | `context(Name/Arity, Message)` |

use std::io::ErrorKind;
use std::path::Path;

use swipl::prelude::*;

use super::term::{atom, compound, put, Bad, Pl};
use howmodels_kb::Error;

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

/// The result of a predicate's work.
pub(crate) type R<T> = std::result::Result<T, Fail>;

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

/// A type error: `expected` the type, `p` the culprit.
pub(crate) fn bad(expected: &'static str, p: &Pl, message: impl Into<String>) -> Fail {
    Fail::Bad(Bad { expected, message: message.into() }, p.clone())
}

/// The formal term of an I/O error on `path` as `open/3` (a file) or `make_directory/1` (a
/// directory) raises it; `None` for what ISO has no term for (a full disk, a broken pipe, a
/// directory that holds no recording).
fn io_formal(path: &Path, e: &std::io::Error, dir: bool) -> Option<Pl> {
    let culprit = atom(path.display().to_string());
    let (kind, action) = if dir { ("directory", "create") } else { ("source_sink", "open") };
    match e.kind() {
        // A path that is there is no existence error, whatever the loader said was not found
        // in it (no episode directory in a recording's directory).
        ErrorKind::NotFound if !path.exists() => Some(compound("existence_error", vec![atom(kind), culprit])),
        ErrorKind::NotADirectory | ErrorKind::IsADirectory => {
            Some(compound("existence_error", vec![atom(kind), culprit]))
        }
        ErrorKind::PermissionDenied | ErrorKind::ReadOnlyFilesystem => {
            Some(compound("permission_error", vec![atom(action), atom(kind), culprit]))
        }
        _ => None,
    }
}

/// The formal term and the context of `f` raised from `name/arity`; `text` is the text a syntax
/// error is in.
fn terms(name: &str, arity: i64, text: Option<&str>, f: Fail) -> (Pl, Pl) {
    let ctx = |msg: String| compound("context", vec![compound("/", vec![atom(name), Pl::Int(arity)]), Pl::Str(msg)]);
    let (formal, msg) = match f {
        Fail::Unbound(msg) => (atom("instantiation_error"), msg),
        Fail::Bad(b, culprit) => (compound("type_error", vec![atom(b.expected), culprit]), b.message),
        Fail::Domain(d, culprit, msg) => (compound("domain_error", vec![atom(d), culprit]), msg),
        Fail::Lib(e) => {
            let msg = e.to_string();
            let formal = match &e {
                Error::Io { path, source } | Error::Format(howmodels_io::Error::Io { path, source }) => {
                    io_formal(path, source, false)
                }
                Error::Dir { path, source } => io_formal(path, source, true),
                Error::UnknownPrefix { prefix, .. } => {
                    Some(compound("existence_error", vec![atom("rdf_prefix"), atom(prefix.clone())]))
                }
                Error::Domain { domain, culprit, .. } => {
                    Some(compound("domain_error", vec![atom(*domain), atom(culprit.clone())]))
                }
                Error::QueryForm { expected, .. } => {
                    Some(compound("domain_error", vec![atom(*expected), Pl::Str(text.unwrap_or_default().to_string())]))
                }
                Error::Syntax { language, message, line, column, offset } => {
                    let what = Pl::Str(format!("line {line}, column {column}: {message}"));
                    return (
                        compound("syntax_error", vec![compound(language, vec![what])]),
                        compound(
                            "string",
                            vec![Pl::Str(text.unwrap_or_default().to_string()), Pl::Int(*offset as i64)],
                        ),
                    );
                }
                _ => None,
            };
            (formal.unwrap_or_else(|| compound("howmodels_error", vec![atom(e.kind())])), msg)
        }
    };
    (formal, ctx(msg))
}

/// Raises `f` as a Prolog exception from predicate `name/arity`. A syntax error's context is
/// `string(Text, CharNo)` with `text` (the text parsed) when given.
pub(crate) fn raise_in<C: QueryableContextType>(
    ctx: &Context<'_, C>,
    name: &str,
    arity: i64,
    text: Option<&str>,
    f: Fail,
) -> PrologResult<()> {
    let (formal, context) = terms(name, arity, text, f);
    let e = put(ctx, &compound("error", vec![formal, context]))?;
    ctx.raise_exception(&e)
}

/// Raises `f` as a Prolog exception from predicate `name/arity`.
pub(crate) fn raise<C: QueryableContextType>(
    ctx: &Context<'_, C>,
    name: &str,
    arity: i64,
    f: Fail,
) -> PrologResult<()> {
    raise_in(ctx, name, arity, None, f)
}
