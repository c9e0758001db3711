//! `kb_load_mocap/1,2,3` (prolog/how_models.pl): motion-capture recordings into a knowledge
//! base, thin over [`howmodels_io::mocap::load`] and `Kb::assert_segments`. The options go
//! through howmodels-io's one parser ([`MocapOptionsBuilder`], the command line's too), so
//! Prolog has every option the command line has, checked the same way. What the load skipped
//! comes back to prolog/how_models.pl, which prints the warnings (`print_message/2`). Kept apart
//! from `preds.rs` so that each can change without the other.

use std::path::PathBuf;

use swipl::prelude::*;

use super::fail::{raise, Fail, R};
use super::handle::which;
use super::term::{atom, compound, put, read, show, Bad, Pl};
use howmodels_io::mocap::options::{Kind, OPTIONS};
use howmodels_io::mocap::{self, MocapOptions, MocapOptionsBuilder, MocapReport, OptionError, OptionValue, Problem};
use howmodels_kb::Kb;

/// The domain of an option that is none, or whose value is out of range.
const DOMAIN: &str = "mocap_option";

/// The ISO type a value of `kind` is checked as (`must_be/2`'s names).
fn iso_type(kind: Kind) -> &'static str {
    match kind {
        Kind::Text => "text",
        Kind::Bool => "bool",
        Kind::Number => "number",
        Kind::Count => "nonneg",
    }
}

/// An option's value as the parser takes it; `None` for a term of no kind it takes.
fn value(v: &Pl) -> Option<OptionValue> {
    match v {
        Pl::Atom(s) | Pl::Str(s) => Some(OptionValue::Text(s.clone())),
        Pl::Int(i) => Some(OptionValue::Number(*i as f64)),
        Pl::Float(x) => Some(OptionValue::Number(*x)),
        _ => None,
    }
}

/// The options of `kb_load_mocap/2` (documented there) as [`MocapOptions`]: an option that is
/// no `Name(Value)` or that no load has is a domain error, a value of the wrong kind a type
/// error (`text`, `bool`, `number`, `nonneg`), one out of range a domain error naming the
/// option; a file option's file that cannot be read raises as `open/3` does.
fn options(list: &Pl) -> R<MocapOptions> {
    let Pl::List(items) = list else {
        return Err(Fail::Bad(
            Bad { expected: "list", message: format!("{} is not a list of options", show(list)) },
            list.clone(),
        ));
    };
    let domain = |it: &Pl, message: String| Fail::Domain(DOMAIN, it.clone(), message);
    let mut b = MocapOptionsBuilder::new();
    for it in items {
        let (name, v) = match it {
            Pl::Var => return Err(Fail::Unbound("an option of kb_load_mocap is unbound".into())),
            Pl::Compound(name, args) if args.len() == 1 => (name.as_str(), &args[0]),
            _ => return Err(domain(it, format!("{} is not an option Name(Value)", show(it)))),
        };
        let Some(&(_, kind)) = OPTIONS.iter().find(|o| o.0 == name) else {
            return Err(domain(it, OptionError::Unknown(name.into()).to_string()));
        };
        if *v == Pl::Var {
            return Err(Fail::Unbound(format!("the value of {} is unbound", show(it))));
        }
        let wrong = || {
            Fail::Bad(
                Bad { expected: iso_type(kind), message: format!("{} needs {}", show(it), kind.expected()) },
                v.clone(),
            )
        };
        let x = value(v).ok_or_else(wrong)?;
        match b.set(name, x) {
            Ok(()) => {}
            Err(OptionError::Kind { .. }) => return Err(wrong()),
            Err(OptionError::Unknown(n)) => return Err(domain(it, OptionError::Unknown(n).to_string())),
            Err(OptionError::Invalid(e)) => return Err(refused(items, e)),
        }
    }
    b.build().map_err(|e| refused(items, e))
}

/// A value refused by the parser: a domain error on the option it names (the last one given of
/// that name), else the library's error (a file that cannot be read, ...).
fn refused(items: &[Pl], e: howmodels_io::Error) -> Fail {
    if let howmodels_io::Error::Core(howmodels_core::Error::Param { name, .. }) = &e {
        if let Some(it) = items.iter().rev().find(|it| matches!(it, Pl::Compound(n, _) if n == name)) {
            return Fail::Domain(DOMAIN, it.clone(), e.to_string());
        }
    }
    e.into()
}

/// The name by which Prolog knows a problem (`mocap_skipped/2`'s reason).
fn problem_name(p: Problem) -> &'static str {
    match p {
        Problem::Unreadable => "unreadable",
        Problem::Labels => "labels",
        Problem::Markers => "markers",
        Problem::Gap => "gap",
        Problem::NoMovement => "no_movement",
        Problem::Other => "other",
    }
}

/// `report(Files, Skipped, Warnings)`: the files read, `skipped(File, Problem, Message)` per
/// file that could not be used (in file order) and the other warnings as strings.
fn report_term(r: &MocapReport) -> Pl {
    let skipped = r
        .unusable
        .iter()
        .map(|u| {
            compound(
                "skipped",
                vec![atom(u.file.display().to_string()), atom(problem_name(u.problem)), Pl::Str(u.error.clone())],
            )
        })
        .collect();
    let warnings = r.warnings().into_iter().map(Pl::Str).collect();
    compound("report", vec![Pl::Int(r.files as i64), Pl::List(skipped), Pl::List(warnings)])
}

fn load(kb: &Kb, path: &Pl, opts: &Pl) -> R<Pl> {
    let p = super::args::text(path, "text")?;
    let data = mocap::load(&PathBuf::from(&p), &options(opts)?)?;
    kb.assert_segments(&data.segments)?;
    Ok(report_term(&data.report))
}

predicates! {
    /// `kb_load_mocap/1,2,3` on knowledge base `kb`, `arity` the arity of the predicate called;
    /// `report` as [`report_term`] gives it.
    semidet fn hm_load_mocap(context, kb, path, opts, arity, report) {
        let (p, o, a) = (read(context, path)?, read(context, opts)?, read(context, arity)?);
        let arity = match a {
            Pl::Int(i @ 1..=3) => i,
            _ => 2,
        };
        match which(kb).and_then(|kb| load(&kb, &p, &o)) {
            Ok(r) => {
                let v = put(context, &r)?;
                report.unify(&v)
            }
            Err(e) => raise(context, "kb_load_mocap", arity, e),
        }
    }
}

/// Registers the predicates of this module.
pub(crate) fn register() {
    register_hm_load_mocap();
}
