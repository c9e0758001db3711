//! The foreign predicates (`hm_*`), wrapped and documented by `prolog/how_models.pl`.

use std::collections::BTreeMap;
use std::path::PathBuf;

use oxigraph::model::{NamedNode, NamedOrBlankNode, Term as Rdf, Triple};
use swipl::prelude::*;

use super::handle::which;
use super::term::{atom, compound, contains_var, is_dash_var, number, put, rdf11, rdf_db, read, show, to_arg, Bad, Pl};
use super::{current, raise, replace, Fail};
use howmodels_core::trajectory::{Point, Segment};
use howmodels_kb::names::local_name;
use howmodels_kb::OptValue;
use howmodels_kb::{Kb, Short, Status};

pub(super) type R<T> = std::result::Result<T, Fail>;

fn bad(expected: &'static str, p: &Pl, message: impl Into<String>) -> Fail {
    Fail::Bad(Bad { expected, message: message.into() }, p.clone())
}

/// Runs `f` and raises its failure as a Prolog exception of `name/arity`.
fn run<'a, C: QueryableContextType>(
    ctx: &'a Context<'a, C>,
    name: &str,
    arity: i64,
    f: impl FnOnce() -> R<Option<Vec<(&'a Term<'a>, Pl)>>>,
) -> PrologResult<()> {
    match f() {
        Ok(None) => Err(PrologError::Failure),
        Ok(Some(outs)) => {
            for (t, p) in outs {
                let v = put(ctx, &p)?;
                t.unify(&v)?;
            }
            Ok(())
        }
        Err(e) => raise(ctx, name, arity, e),
    }
}

fn arg(p: &Pl) -> R<howmodels_kb::Arg> {
    to_arg(p).map_err(|b| Fail::Bad(b, p.clone()))
}

/// A subject or predicate argument: a name, not a literal (`type_error(rdf_resource, P)`).
fn resource(p: &Pl) -> R<howmodels_kb::Arg> {
    match arg(p)? {
        a @ (howmodels_kb::Arg::Atom(_) | howmodels_kb::Arg::Prefixed(..)) => Ok(a),
        _ => Err(bad("rdf_resource", p, format!("{} is a literal, not a name, IRI or blank node", show(p)))),
    }
}

// Names resolve in the open knowledge base's KnowRob namespace (option knowrob_namespace).
pub(super) fn subject(p: &Pl) -> R<NamedOrBlankNode> {
    Ok(current()?.names().resolve_subject(&resource(p)?)?)
}

pub(super) fn iri(p: &Pl) -> R<NamedNode> {
    Ok(current()?.names().resolve_iri(&resource(p)?)?)
}

pub(super) fn object(p: &Pl) -> R<Rdf> {
    Ok(current()?.names().resolve_object(&arg(p)?)?)
}

pub(super) fn text(p: &Pl, what: &'static str) -> R<String> {
    match p {
        Pl::Atom(s) | Pl::Str(s) => Ok(s.clone()),
        _ => Err(bad(what, p, format!("{} is not an atom or string", show(p)))),
    }
}

fn triple(s: &Pl, p: &Pl, o: &Pl) -> R<Triple> {
    for (x, w) in [(s, "subject"), (p, "predicate"), (o, "object")] {
        if contains_var(x) && !is_dash_var(x) {
            return Err(Fail::Unbound(format!(
                "the {w} {} is not ground (owl_assert/owl_retract need ground triples)",
                show(x)
            )));
        }
    }
    Ok(Triple::new(subject(s)?, iri(p)?, object(o)?))
}

/// The triples of `owl_assert_all/1`'s list, each element read and converted as the walk
/// reaches it, so that a batch of 100,000 holds its triples and not also the whole list as
/// [`Pl`] (which cost more in fresh pages than the conversion itself). `None` when the term is
/// not a proper list; the first bad element's error otherwise.
fn list_triples<C: QueryableContextType>(ctx: &Context<'_, C>, list: &Term) -> PrologResult<Option<R<Vec<Triple>>>> {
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
        match list_triple(&read(ctx, &head)?) {
            Ok(t) => out.push(t),
            Err(e) => return Ok(Some(Err(e))),
        }
    }
    Ok(Some(Ok(out)))
}

/// One element of `owl_assert_all/1`'s list: `t(S, P, O)` or `rdf(S, P, O)`.
fn list_triple(it: &Pl) -> R<Triple> {
    match it {
        Pl::Compound(n, a) if (n == "t" || n == "rdf") && a.len() == 3 => triple(&a[0], &a[1], &a[2]),
        Pl::Var => Err(Fail::Unbound("an element of the list is unbound".into())),
        _ => Err(bad("triple", it, format!("{} is not t(S, P, O)", show(it)))),
    }
}

fn node_pl(s: &NamedOrBlankNode) -> Pl {
    match s {
        NamedOrBlankNode::NamedNode(n) => atom(n.as_str()),
        NamedOrBlankNode::BlankNode(b) => atom(format!("_:{}", b.as_str())),
    }
}

fn short_pl(iri: &str) -> R<Pl> {
    Ok(match current()?.names().short(iri) {
        Short::Name(n) => atom(n),
        Short::Prefixed(p, l) => compound(":", vec![atom(p), atom(l)]),
        Short::Iri(i) => atom(i),
    })
}

fn points_pl(pts: &[Point]) -> Pl {
    Pl::List(pts.iter().map(|p| Pl::List(p.iter().map(|v| Pl::Float(*v)).collect())).collect())
}

/// A trajectory argument: a list of `[X,Y,Z]`, a trajectory literal `Lex^^Type`, or an action
/// individual that has one.
fn trajectory(kb: &Kb, p: &Pl) -> R<Segment> {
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
            let s = subject(p)?;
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

/// `[objectActedOn='Cup', ...]` -> observable local name -> value local name.
fn context_map(kb: &Kb, p: &Pl) -> R<BTreeMap<String, String>> {
    let Pl::List(items) = p else {
        return Err(bad("list", p, format!("{} is not a list of Observable=Value", show(p))));
    };
    let mut out = BTreeMap::new();
    for it in items {
        match it {
            Pl::Compound(n, a) if n == "=" && a.len() == 2 => {
                let k = local_name(iri(&a[0])?.as_str()).to_string();
                let v = kb.value_of(&object(&a[1])?)?;
                out.insert(k, v);
            }
            _ => return Err(bad("observable_value", it, format!("{} is not Observable=Value", show(it)))),
        }
    }
    Ok(out)
}

fn status_pl(s: &Status) -> Pl {
    match s {
        Status::NotAModel => atom("not_a_model"),
        Status::Incomplete(m) => compound("incomplete", vec![Pl::List(m.iter().map(|x| Pl::Str(x.clone())).collect())]),
        Status::NotLearned => atom("not_learned"),
        Status::Learned { .. } => atom("learned"),
        Status::Stale => atom("stale"),
        Status::Failed(m) => compound("failed", vec![Pl::Str(m.clone())]),
    }
}

predicates! {
    /// Internal: panics, so that the tests can check that a Rust panic becomes a Prolog
    /// exception (swipl-rs catches it; the crate is built with `panic = "unwind"`).
    #[name("$hm_panic")]
    semidet fn hm_panic(_context) {
        panic!("deliberate panic for the tests")
    }

    /// Internal: the same unwinding as `$hm_panic` without running the panic hook (which
    /// prints a message, and a backtrace under RUST_BACKTRACE), for tests that panic often.
    #[name("$hm_panic_quiet")]
    semidet fn hm_panic_quiet(_context) {
        std::panic::resume_unwind(Box::new("deliberate quiet panic for the tests"))
    }

    semidet fn hm_open_memory(context) {
        run(context, "kb_open", 1, || {
            replace(Some(Kb::memory()?));
            Ok(Some(vec![]))
        })
    }

    semidet fn hm_open_directory(context, dir) {
        let d = read(context, dir)?;
        run(context, "kb_open", 1, || {
            let d = PathBuf::from(text(&d, "directory")?);
            // Reopening the same directory: the old store must let go of it first. Otherwise
            // the old knowledge base stays open when the new one cannot be opened.
            let same = matches!(current()?.location(), howmodels_kb::Location::Directory(o) if *o == d);
            if same {
                replace(None);
            }
            replace(Some(Kb::open(&d)?));
            Ok(Some(vec![]))
        })
    }

    semidet fn hm_close(context) {
        run(context, "kb_close", 0, || {
            replace(None);
            Ok(Some(vec![]))
        })
    }

    semidet fn hm_features(context, list) {
        run(context, "kb_feature", 1, || {
            let mut f = vec![atom("prolog")];
            if howmodels_kb::PERSISTENT {
                f.push(atom("rocksdb"));
            }
            Ok(Some(vec![(list, Pl::List(f))]))
        })
    }

    semidet fn hm_location(context, loc) {
        run(context, "kb_location", 1, || {
            let kb = current()?;
            let l = match kb.location() {
                howmodels_kb::Location::Memory => atom("memory"),
                howmodels_kb::Location::Directory(d) => compound("directory", vec![atom(d.display().to_string())]),
                howmodels_kb::Location::Sparql { endpoint, graph } => {
                    compound("sparql", vec![atom(endpoint.clone()), atom(graph.clone())])
                }
            };
            Ok(Some(vec![(loc, l)]))
        })
    }

    semidet fn hm_set_option(context, name, value) {
        let (n, v) = (read(context, name)?, read(context, value)?);
        run(context, "kb_set_option", 1, || {
            let n = text(&n, "option")?;
            if !howmodels_kb::models::OPTION_NAMES.contains(&n.as_str()) {
                let msg = format!("unknown option {n} (known: {})", howmodels_kb::models::OPTION_NAMES.join(", "));
                return Err(Fail::Domain("kb_option", compound(&n, vec![v.clone()]), msg));
            }
            let v = match &v {
                Pl::Var => return Err(Fail::Unbound(format!("the value of option {n} is unbound"))),
                Pl::Int(i) => OptValue::Int(*i),
                Pl::Float(f) => OptValue::Float(*f),
                Pl::Atom(a) if a == "true" => OptValue::Bool(true),
                Pl::Atom(a) if a == "false" => OptValue::Bool(false),
                Pl::Atom(a) if a == "none" => OptValue::None,
                Pl::Atom(a) | Pl::Str(a) if n == "knowrob_namespace" => OptValue::Text(a.clone()),
                other => return Err(bad("option_value", other, format!("{} is not a number, true, false or none", show(other)))),
            };
            current()?.set_option(&n, &v)?;
            Ok(Some(vec![]))
        })
    }

    semidet fn hm_options(context, list) {
        run(context, "kb_option", 1, || {
            let l = current()?
                .options()
                .into_iter()
                .map(|(n, v)| {
                    let v = match v {
                        OptValue::Int(i) => Pl::Int(i),
                        OptValue::Float(f) => Pl::Float(f),
                        OptValue::Bool(b) => atom(if b { "true" } else { "false" }),
                        OptValue::None => atom("none"),
                        OptValue::Text(t) => atom(t),
                    };
                    compound(n, vec![v])
                })
                .collect();
            Ok(Some(vec![(list, Pl::List(l))]))
        })
    }

    semidet fn hm_assert(context, kb, s, p, o) {
        let (s, p, o) = (read(context, s)?, read(context, p)?, read(context, o)?);
        run(context, "owl_assert", 3, || {
            let t = triple(&s, &p, &o)?;
            which(kb)?.assert_triple(&t)?;
            Ok(Some(vec![]))
        })
    }

    semidet fn hm_retract(context, kb, s, p, o) {
        let (s, p, o) = (read(context, s)?, read(context, p)?, read(context, o)?);
        run(context, "owl_retract", 3, || {
            let t = triple(&s, &p, &o)?;
            which(kb)?.retract_triple(&t)?;
            Ok(Some(vec![]))
        })
    }

    semidet fn hm_assert_all(context, kb, list) {
        // A proper list is converted one element at a time (see `list_triples`); anything else
        // is read whole for the error that names it.
        let walked = list_triples(context, list)?;
        let l = if walked.is_none() { read(context, list)? } else { Pl::Var };
        run(context, "owl_assert_all", 1, || {
            let ts = match walked {
                Some(ts) => ts?,
                None => {
                    return Err(match &l {
                        Pl::Var => Fail::Unbound("the list of triples is unbound".into()),
                        Pl::Compound(n, _) if n == super::term::PARTIAL_LIST => {
                            Fail::Unbound(format!("{} is a partial list", show(&l)))
                        }
                        _ => bad("list", &l, format!("{} is not a list of t(S, P, O)", show(&l))),
                    })
                }
            };
            which(kb)?.assert_all(&ts)?;
            Ok(Some(vec![]))
        })
    }

    semidet fn hm_resolve(context, name, out) {
        let n = read(context, name)?;
        run(context, "kb_short", 2, || {
            let t = object(&n)?;
            Ok(Some(vec![(out, rdf11(&t))]))
        })
    }

    semidet fn hm_short(context, iri_t, out) {
        let i = read(context, iri_t)?;
        run(context, "kb_short", 2, || {
            let i = text(&i, "iri")?;
            Ok(Some(vec![(out, short_pl(&i)?)]))
        })
    }

    semidet fn hm_len(context, kb, n) {
        run(context, "kb_size", 1, || {
            let len = which(kb)?.len()?;
            Ok(Some(vec![(n, Pl::Int(len as i64))]))
        })
    }

    semidet fn hm_load(context, kb, file, n) {
        let f = read(context, file)?;
        run(context, "kb_load", 1, || {
            let f = text(&f, "file")?;
            let k = which(kb)?.load(&PathBuf::from(f))?;
            Ok(Some(vec![(n, Pl::Int(k as i64))]))
        })
    }

    semidet fn hm_save(context, file, n) {
        let f = read(context, file)?;
        run(context, "kb_save", 1, || {
            let f = text(&f, "file")?;
            let k = current()?.save(&PathBuf::from(f))?;
            Ok(Some(vec![(n, Pl::Int(k as i64))]))
        })
    }

    semidet fn hm_triples_db(context, list) {
        run(context, "kb_to_rdf_db", 0, || {
            let ts = current()?.triples(None, None, None)?;
            let l = ts.iter().map(|t| compound("t", vec![node_pl(&t.subject), atom(t.predicate.as_str()), rdf_db(&t.object)])).collect();
            Ok(Some(vec![(list, Pl::List(l))]))
        })
    }

    semidet fn hm_load_segments(context, file, n) {
        let f = read(context, file)?;
        run(context, "kb_load_segments", 1, || {
            let f = text(&f, "file")?;
            let segs = howmodels_io::segments::read_segments(&PathBuf::from(f))?;
            let k = current()?.assert_segments(&segs)?;
            Ok(Some(vec![(n, Pl::Int(k as i64))]))
        })
    }

    semidet fn hm_load_tum(context, dir, n) {
        let d = read(context, dir)?;
        run(context, "kb_load_tum", 1, || {
            let d = text(&d, "directory")?;
            let segs = load_tum(&PathBuf::from(d))?;
            let k = current()?.assert_segments(&segs)?;
            Ok(Some(vec![(n, Pl::Int(k as i64))]))
        })
    }

    semidet fn hm_models(context, list) {
        run(context, "action_model_status", 2, || {
            let ms = current()?.models()?;
            Ok(Some(vec![(list, Pl::List(ms.iter().map(|m| atom(m.as_str())).collect()))]))
        })
    }

    semidet fn hm_status(context, model, status) {
        let m = read(context, model)?;
        run(context, "action_model_status", 2, || {
            let m = iri(&m)?;
            let s = current()?.status(&m)?;
            Ok(Some(vec![(status, status_pl(&s))]))
        })
    }

    semidet fn hm_learn(context, model, status) {
        let m = read(context, model)?;
        run(context, "action_model_learn", 1, || {
            let m = iri(&m)?;
            let s = current()?.learn(&m)?;
            Ok(Some(vec![(status, status_pl(&s))]))
        })
    }

    semidet fn hm_rules(context, model, list) {
        let m = read(context, model)?;
        run(context, "action_model_rule", 3, || {
            let m = iri(&m)?;
            let rules = current()?.rules(&m)?;
            let l = rules
                .iter()
                .map(|r| {
                    let conds = r.conditions.iter().map(|(o, v)| compound("=", vec![atom(o), atom(v)])).collect();
                    compound("rule", vec![Pl::List(conds), atom(r.cluster_class.as_str()), Pl::Int(r.support as i64), Pl::Float(r.confidence)])
                })
                .collect();
            Ok(Some(vec![(list, Pl::List(l))]))
        })
    }

    semidet fn hm_clusters(context, model, list) {
        let m = read(context, model)?;
        run(context, "action_model_cluster", 3, || {
            let m = iri(&m)?;
            let cs = current()?.clusters(&m)?;
            let l = cs
                .iter()
                .map(|c| {
                    let info = Pl::List(vec![
                        compound("id", vec![Pl::Int(c.id as i64)]),
                        compound("size", vec![Pl::Int(c.size as i64)]),
                        compound("instances", vec![Pl::Int(c.instances as i64)]),
                        compound("cohesion", vec![Pl::Float(c.cohesion)]),
                        compound("mean", vec![points_pl(&c.centroid)]),
                    ]);
                    compound("cluster", vec![atom(c.class.as_str()), info])
                })
                .collect();
            Ok(Some(vec![(list, Pl::List(l))]))
        })
    }

    semidet fn hm_select(context, model, ctx_t, cluster, traj) {
        let (m, c) = (read(context, model)?, read(context, ctx_t)?);
        run(context, "select_trajectory", 4, || {
            let kb = current()?;
            let m = iri(&m)?;
            let c = context_map(&kb, &c)?;
            let sel = kb.select(&m, &c)?;
            Ok(Some(vec![(cluster, atom(sel.class.as_str())), (traj, points_pl(&sel.trajectory))]))
        })
    }

    semidet fn hm_classify(context, model, traj, cluster) {
        let (m, t) = (read(context, model)?, read(context, traj)?);
        run(context, "classify_trajectory", 3, || {
            let kb = current()?;
            let m = iri(&m)?;
            let seg = trajectory(&kb, &t)?;
            let (_, class) = kb.classify(&m, &seg)?;
            Ok(Some(vec![(cluster, atom(class.as_str()))]))
        })
    }

    semidet fn hm_predict(context, model, traj, dist) {
        let (m, t) = (read(context, model)?, read(context, traj)?);
        run(context, "predict_context", 3, || {
            let kb = current()?;
            let m = iri(&m)?;
            let seg = trajectory(&kb, &t)?;
            let d = kb.predict_context(&m, &seg)?;
            let l = d
                .iter()
                .map(|(o, vals)| {
                    let vs = vals.iter().map(|(v, p)| compound("-", vec![atom(v), Pl::Float(*p)])).collect();
                    compound("=", vec![atom(o), Pl::List(vs)])
                })
                .collect();
            Ok(Some(vec![(dist, Pl::List(l))]))
        })
    }
}

/// The TUM Kitchen layout -> segments. Wiring point for `howmodels::io::tum` (written in another
/// branch): once it is merged, the body is the one line
/// `Ok(howmodels_io::tum::read_dataset(dir)?.segments)`.
fn load_tum(dir: &std::path::Path) -> howmodels_kb::Result<Vec<Segment>> {
    let data = howmodels_io::tum::read_dataset(dir)?;
    for w in data.report.warnings() {
        log::warn!("{}: {w}", dir.display());
    }
    Ok(data.segments)
}

pub(super) fn register_all() {
    register_hm_panic();
    register_hm_panic_quiet();
    register_hm_open_memory();
    register_hm_open_directory();
    register_hm_close();
    register_hm_features();
    register_hm_location();
    register_hm_set_option();
    register_hm_options();
    register_hm_assert();
    register_hm_retract();
    register_hm_assert_all();
    register_hm_resolve();
    register_hm_short();
    register_hm_len();
    register_hm_load();
    register_hm_save();
    register_hm_triples_db();
    register_hm_load_segments();
    register_hm_load_tum();
    register_hm_models();
    register_hm_status();
    register_hm_learn();
    register_hm_rules();
    register_hm_clusters();
    register_hm_select();
    register_hm_classify();
    register_hm_predict();
}
