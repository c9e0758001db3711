//! `select_path/6,7` (prolog/how_models.pl): the context selects the cluster, and its movement
//! primitive is conditioned on the robot's start, the goal and via-points (`Kb::select_path`,
//! docs/promp.md). The options are read here into a [`PathRequest`]; every bad one is an ISO
//! error naming it. Kept apart from `preds.rs` so that each can change without the other.

use swipl::prelude::*;

use super::args::{context_map, iri};
use super::fail::{bad, raise, Fail, R};
use super::handle::{is_handle, which};
use super::term::{atom, compound, contains_var, number, put, read, show, Pl};
use howmodels_core::gram::PathRequest;
use howmodels_core::promp::{isotropic, Corridor, Cov3, Observation, EXACT};
use howmodels_core::trajectory::Point;
use howmodels_kb::Kb;

/// The domain of an option that is none, given twice, or whose value is out of range.
const DOMAIN: &str = "select_path_option";

/// How the corridor is answered.
#[derive(Clone, Copy, PartialEq)]
enum Form {
    /// `[SX,SY,SZ]` per point.
    Sd,
    /// The 3x3 covariance per point.
    Covariance,
}

fn domain(it: &Pl, message: impl Into<String>) -> Fail {
    Fail::Domain(DOMAIN, it.clone(), message.into())
}

/// A point `[X,Y,Z]` of numbers: `instantiation_error` when unbound, `type_error(point, P)`.
fn point(p: &Pl, what: &str) -> R<Point> {
    if contains_var(p) {
        return Err(Fail::Unbound(format!("the {what} {} is not ground", show(p))));
    }
    if let Pl::List(c) = p {
        if let [x, y, z] = c.as_slice() {
            if let (Some(x), Some(y), Some(z)) = (number(x), number(y), number(z)) {
                return Ok([x, y, z]);
            }
        }
    }
    Err(bad("point", p, format!("the {what} {} is not a point [X,Y,Z] of numbers", show(p))))
}

/// The spread of an observation: a number (its standard deviation, the same in x, y and z) or a
/// 3x3 covariance `[[Cxx,Cxy,Cxz],[Cyx,Cyy,Cyz],[Czx,Czy,Czz]]`. `type_error(covariance, C)`
/// for any other term; a negative standard deviation is a domain error on the option `it`.
fn spread(c: &Pl, it: &Pl) -> R<Cov3> {
    if contains_var(c) {
        return Err(Fail::Unbound(format!("the covariance of {} is not ground", show(it))));
    }
    if let Some(sd) = number(c) {
        if !(sd.is_finite() && sd >= 0.0) {
            return Err(domain(it, format!("{}: a standard deviation is a finite number >= 0", show(it))));
        }
        return Ok(isotropic(sd));
    }
    let row = |r: &Pl| -> Option<[f64; 3]> {
        match r {
            Pl::List(v) if v.len() == 3 => Some([number(&v[0])?, number(&v[1])?, number(&v[2])?]),
            _ => None,
        }
    };
    if let Pl::List(rows) = c {
        if rows.len() == 3 {
            if let (Some(a), Some(b), Some(d)) = (row(&rows[0]), row(&rows[1]), row(&rows[2])) {
                return Ok([a, b, d]);
            }
        }
    }
    Err(bad(
        "covariance",
        c,
        format!("{} is neither a standard deviation nor a 3x3 covariance [[Cxx,Cxy,Cxz],...]", show(c)),
    ))
}

/// An observation `Name(P)` / `Name(P, Spread)` (`via(Phase, P)` / `via(Phase, P, Spread)`),
/// checked as the core checks it (a covariance that is not symmetric positive semi-definite, a
/// phase outside [0, 1]: a domain error on the option).
fn observation(it: &Pl, phase: f64, p: &Pl, c: Option<&Pl>, what: &str) -> R<Observation> {
    let position = point(p, what)?;
    let cov = match c {
        Some(c) => spread(c, it)?,
        None => EXACT,
    };
    let o = Observation { phase, position, cov };
    o.validate(what).map_err(|e| domain(it, format!("{}: {e}", show(it))))?;
    Ok(o)
}

/// The options of `select_path/6` (documented there) as a request and the corridor's form.
fn options(list: &Pl) -> R<(PathRequest, Form)> {
    let Pl::List(items) = list else {
        return Err(bad("list", list, format!("{} is not a list of options", show(list))));
    };
    let mut goal: Option<Observation> = None;
    let mut start: Option<Observation> = None;
    let mut via = Vec::new();
    let mut shoulders = None;
    let mut form: Option<Form> = None;
    let twice = |it: &Pl, what: &str| domain(it, format!("{}: the {what} is given twice", show(it)));
    for it in items {
        let (name, args) = match it {
            Pl::Var => return Err(Fail::Unbound("an option of select_path is unbound".into())),
            Pl::Compound(n, a) => (n.as_str(), a.as_slice()),
            _ => return Err(domain(it, format!("{} is not an option", show(it)))),
        };
        match (name, args) {
            ("goal" | "target", [p]) | ("goal" | "target", [p, _]) => {
                let o = observation(it, 1.0, p, args.get(1), "goal")?;
                if goal.replace(o).is_some() {
                    return Err(twice(it, "goal"));
                }
            }
            ("start", [p]) | ("start", [p, _]) => {
                let o = observation(it, 0.0, p, args.get(1), "start")?;
                if start.replace(o).is_some() {
                    return Err(twice(it, "start"));
                }
            }
            ("via", [t, p]) | ("via", [t, p, _]) => {
                if matches!(t, Pl::Var) {
                    return Err(Fail::Unbound(format!("the phase of {} is unbound", show(it))));
                }
                let phase =
                    number(t).ok_or_else(|| bad("number", t, format!("the phase of {} is not a number", show(it))))?;
                via.push(observation(it, phase, p, args.get(2), "via-point")?);
            }
            ("shoulders", [l, r]) => {
                let s = (point(l, "left shoulder")?, point(r, "right shoulder")?);
                if shoulders.replace(s).is_some() {
                    return Err(twice(it, "shoulders"));
                }
            }
            ("corridor", [f]) => {
                let f = match f {
                    Pl::Var => return Err(Fail::Unbound(format!("the value of {} is unbound", show(it)))),
                    Pl::Atom(a) if a == "sd" => Form::Sd,
                    Pl::Atom(a) if a == "covariance" => Form::Covariance,
                    _ => return Err(domain(it, format!("{}: the corridor is `sd` or `covariance`", show(it)))),
                };
                if form.replace(f).is_some() {
                    return Err(twice(it, "corridor"));
                }
            }
            _ => {
                return Err(domain(
                    it,
                    format!(
                        "{} is not an option of select_path (goal(P), target(P), start(P), via(Phase, P), each with \
                         an optional standard deviation or covariance, shoulders(L, R), corridor(sd|covariance))",
                        show(it)
                    ),
                ))
            }
        }
    }
    let Some(goal) = goal else {
        return Err(Fail::Domain(
            "select_path_options",
            list.clone(),
            "no goal(P) option: the path's goal (where the object is) is needed".into(),
        ));
    };
    let req = PathRequest {
        goal: goal.position,
        goal_cov: goal.cov,
        start: start.map(|s| (s.position, s.cov)),
        via,
        shoulders,
    };
    Ok((req, form.unwrap_or(Form::Sd)))
}

fn points_pl(pts: &[Point]) -> Pl {
    Pl::List(pts.iter().map(|p| Pl::List(p.iter().map(|v| Pl::Float(*v)).collect())).collect())
}

/// The corridor in `form`.
fn corridor_pl(c: &Corridor, form: Form) -> Pl {
    match form {
        Form::Sd => points_pl(&c.sd()),
        Form::Covariance => Pl::List(c.cov.iter().map(|m| points_pl(m)).collect()),
    }
}

/// `Cluster`, `Path` and `Corridor` of a selection.
fn select(kb: &Kb, model: &Pl, ctx: &Pl, opts: &Pl) -> R<(Pl, Pl, Pl)> {
    let (req, form) = options(opts)?;
    let m = iri(kb.names(), model)?;
    let c = context_map(kb, ctx)?;
    let (choice, corridor) = kb.select_path(&m, &c, &req)?;
    Ok((atom(choice.class.as_str()), points_pl(&corridor.mean), corridor_pl(&corridor, form)))
}

predicates! {
    /// `select_path/6,7` on knowledge base `kb`: `answer` is `path(Cluster, Path, Corridor)`.
    semidet fn hm_select_path(context, kb, model, ctx_t, opts, answer) {
        let (m, c, o) = (read(context, model)?, read(context, ctx_t)?, read(context, opts)?);
        match which(kb).and_then(|k| select(&k, &m, &c, &o)) {
            Ok((cl, p, co)) => {
                let v = put(context, &compound("path", vec![cl, p, co]))?;
                answer.unify(&v)
            }
            Err(e) => raise(context, "select_path", 6 + i64::from(is_handle(kb)), e),
        }
    }
}

/// Registers the predicates of this module.
pub(crate) fn register() {
    register_hm_select_path();
}
