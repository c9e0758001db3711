//! The foreign predicates (`hm_*`), wrapped and documented by `prolog/how_models.pl`. Each
//! takes the knowledge base first: a handle, or `default` (see `handle.rs`); names resolve
//! with that knowledge base's names (its KnowRob namespace).

use std::path::PathBuf;

use oxigraph::model::NamedOrBlankNode;
use swipl::prelude::*;

use super::args::{context_map, iri, list_triples, object, text, trajectory, triple};
use super::fail::{bad, raise, raise_in, Fail, R};
use super::handle::{is_handle, which};
use super::term::{atom, compound, put, rdf11, rdf_db, read, show, Pl};
use howmodels_core::trajectory::{Point, Segment};
use howmodels_kb::models::OPTION_NAMES;
use howmodels_kb::{Kb, Location, Names, OptValue, Short, Status};

/// `name/arity` of the predicate called with knowledge base `kb`: the `/N+1` form for a
/// handle.
fn arity(kb: &Term, base: i64) -> i64 {
    base + i64::from(is_handle(kb))
}

/// Runs `f` and raises its failure as a Prolog exception of `name/arity` (`arity` that of the
/// plain form: one more for a handle `kb`).
fn run<'a, C: QueryableContextType>(
    ctx: &'a Context<'a, C>,
    kb: &Term,
    name: &str,
    base: i64,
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
        Err(e) => raise(ctx, name, arity(kb, base), e),
    }
}

fn node_pl(s: &NamedOrBlankNode) -> Pl {
    match s {
        NamedOrBlankNode::NamedNode(n) => atom(n.as_str()),
        NamedOrBlankNode::BlankNode(b) => atom(format!("_:{}", b.as_str())),
    }
}

fn short_pl(names: Names, iri: &str) -> Pl {
    match names.short(iri) {
        Short::Name(n) => atom(n),
        Short::Prefixed(p, l) => compound(":", vec![atom(p), atom(l)]),
        Short::Iri(i) => atom(i),
    }
}

fn points_pl(pts: &[Point]) -> Pl {
    Pl::List(pts.iter().map(|p| Pl::List(p.iter().map(|v| Pl::Float(*v)).collect())).collect())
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

fn location_pl(l: &Location) -> Pl {
    match l.parts() {
        (name, args) if args.is_empty() => atom(name),
        (name, args) => compound(name, args.into_iter().map(atom).collect()),
    }
}

/// An option value of `kb_set_option/1` (`Name` known).
fn option_value(name: &str, v: &Pl) -> R<OptValue> {
    Ok(match v {
        Pl::Var => return Err(Fail::Unbound(format!("the value of option {name} is unbound"))),
        Pl::Int(i) => OptValue::Int(*i),
        Pl::Float(f) => OptValue::Float(*f),
        Pl::Atom(a) if a == "true" => OptValue::Bool(true),
        Pl::Atom(a) if a == "false" => OptValue::Bool(false),
        Pl::Atom(a) if a == "none" => OptValue::None,
        Pl::Atom(a) | Pl::Str(a) if name == "knowrob_namespace" => OptValue::Text(a.clone()),
        other => {
            return Err(bad("option_value", other, format!("{} is not a number, true, false or none", show(other))))
        }
    })
}

fn option_pl(v: OptValue) -> Pl {
    match v {
        OptValue::Int(i) => Pl::Int(i),
        OptValue::Float(f) => Pl::Float(f),
        OptValue::Bool(b) => atom(if b { "true" } else { "false" }),
        OptValue::None => atom("none"),
        OptValue::Text(t) => atom(t),
    }
}

/// The knowledge base `kb` names and its names.
fn kb_names(kb: &Term) -> R<(std::sync::Arc<Kb>, Names)> {
    let k = which(kb)?;
    let n = k.names();
    Ok((k, n))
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

    semidet fn hm_features(context, list) {
        let mut f = vec![atom("prolog")];
        if howmodels_kb::PERSISTENT {
            f.push(atom("rocksdb"));
        }
        let v = put(context, &Pl::List(f))?;
        list.unify(&v)
    }

    semidet fn hm_location(context, kb, loc) {
        run(context, kb, "kb_location", 1, || Ok(Some(vec![(loc, location_pl(which(kb)?.location()))])))
    }

    semidet fn hm_set_option(context, kb, name, value) {
        let (n, v) = (read(context, name)?, read(context, value)?);
        run(context, kb, "kb_set_option", 1, || {
            let n = text(&n, "option")?;
            if !OPTION_NAMES.contains(&n.as_str()) {
                let msg = format!("unknown option {n} (known: {})", OPTION_NAMES.join(", "));
                return Err(Fail::Domain("kb_option", compound(&n, vec![v.clone()]), msg));
            }
            let v = option_value(&n, &v)?;
            which(kb)?.set_option(&n, &v)?;
            Ok(Some(vec![]))
        })
    }

    semidet fn hm_options(context, kb, list) {
        run(context, kb, "kb_option", 1, || {
            let l = which(kb)?.options().into_iter().map(|(n, v)| compound(n, vec![option_pl(v)])).collect();
            Ok(Some(vec![(list, Pl::List(l))]))
        })
    }

    semidet fn hm_assert(context, kb, s, p, o) {
        let (s, p, o) = (read(context, s)?, read(context, p)?, read(context, o)?);
        run(context, kb, "owl_assert", 3, || {
            let (k, names) = kb_names(kb)?;
            k.assert_triple(&triple(names, &s, &p, &o)?)?;
            Ok(Some(vec![]))
        })
    }

    semidet fn hm_retract(context, kb, s, p, o) {
        let (s, p, o) = (read(context, s)?, read(context, p)?, read(context, o)?);
        run(context, kb, "owl_retract", 3, || {
            let (k, names) = kb_names(kb)?;
            k.retract_triple(&triple(names, &s, &p, &o)?)?;
            Ok(Some(vec![]))
        })
    }

    semidet fn hm_assert_all(context, kb, list) {
        // A proper list is converted one element at a time (see `list_triples`); anything else
        // is read whole for the error that names it.
        let k = match kb_names(kb) {
            Ok(k) => k,
            Err(e) => return raise(context, "owl_assert_all", arity(kb, 1), e),
        };
        let walked = list_triples(context, k.1, list)?;
        let l = if walked.is_none() { read(context, list)? } else { Pl::Var };
        run(context, kb, "owl_assert_all", 1, || {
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
            k.0.assert_all(&ts)?;
            Ok(Some(vec![]))
        })
    }

    semidet fn hm_resolve(context, kb, name, out) {
        let n = read(context, name)?;
        run(context, kb, "kb_short", 2, || {
            let t = object(which(kb)?.names(), &n)?;
            Ok(Some(vec![(out, rdf11(&t))]))
        })
    }

    semidet fn hm_short(context, kb, iri_t, out) {
        let i = read(context, iri_t)?;
        run(context, kb, "kb_short", 2, || {
            let i = text(&i, "iri")?;
            Ok(Some(vec![(out, short_pl(which(kb)?.names(), &i))]))
        })
    }

    semidet fn hm_len(context, kb, n) {
        run(context, kb, "kb_size", 1, || Ok(Some(vec![(n, Pl::Int(which(kb)?.len()? as i64))])))
    }

    semidet fn hm_load(context, kb, file, n) {
        let f = read(context, file)?;
        run(context, kb, "kb_load", 1, || {
            let k = which(kb)?.load(&PathBuf::from(text(&f, "file")?))?;
            Ok(Some(vec![(n, Pl::Int(k as i64))]))
        })
    }

    semidet fn hm_save(context, kb, file, n) {
        let f = read(context, file)?;
        run(context, kb, "kb_save", 1, || {
            let k = which(kb)?.save(&PathBuf::from(text(&f, "file")?))?;
            Ok(Some(vec![(n, Pl::Int(k as i64))]))
        })
    }

    semidet fn hm_sparql_update(context, kb, update) {
        let u = read(context, update)?;
        let r = (|| -> R<()> {
            if u == Pl::Var {
                return Err(Fail::Unbound("the update is unbound".into()));
            }
            which(kb)?.sparql_update(&text(&u, "text")?)?;
            Ok(())
        })();
        match r {
            Ok(()) => Ok(()),
            Err(e) => {
                let t = text(&u, "text").ok();
                raise_in(context, "kb_sparql_update", arity(kb, 1), t.as_deref(), e)
            }
        }
    }

    semidet fn hm_triples_db(context, kb, list) {
        run(context, kb, "kb_to_rdf_db", 0, || {
            let ts = which(kb)?.triples(None, None, None)?;
            let l = ts.iter().map(|t| compound("t", vec![node_pl(&t.subject), atom(t.predicate.as_str()), rdf_db(&t.object)])).collect();
            Ok(Some(vec![(list, Pl::List(l))]))
        })
    }

    semidet fn hm_load_segments(context, kb, file, n) {
        let f = read(context, file)?;
        run(context, kb, "kb_load_segments", 1, || {
            let segs = howmodels_io::segments::read_segments(&PathBuf::from(text(&f, "file")?))?;
            let k = which(kb)?.assert_segments(&segs)?;
            Ok(Some(vec![(n, Pl::Int(k as i64))]))
        })
    }

    semidet fn hm_load_tum(context, kb, dir, n) {
        let d = read(context, dir)?;
        run(context, kb, "kb_load_tum", 1, || {
            let segs = load_tum(&PathBuf::from(text(&d, "directory")?))?;
            let k = which(kb)?.assert_segments(&segs)?;
            Ok(Some(vec![(n, Pl::Int(k as i64))]))
        })
    }

    semidet fn hm_models(context, kb, list) {
        run(context, kb, "action_model_status", 2, || {
            let ms = which(kb)?.models()?;
            Ok(Some(vec![(list, Pl::List(ms.iter().map(|m| atom(m.as_str())).collect()))]))
        })
    }

    semidet fn hm_status(context, kb, model, status) {
        let m = read(context, model)?;
        run(context, kb, "action_model_status", 2, || {
            let (k, names) = kb_names(kb)?;
            let s = k.status(&iri(names, &m)?)?;
            Ok(Some(vec![(status, status_pl(&s))]))
        })
    }

    semidet fn hm_learn(context, kb, model, status) {
        let m = read(context, model)?;
        run(context, kb, "action_model_learn", 1, || {
            let (k, names) = kb_names(kb)?;
            let s = k.learn(&iri(names, &m)?)?;
            Ok(Some(vec![(status, status_pl(&s))]))
        })
    }

    semidet fn hm_rules(context, kb, model, list) {
        let m = read(context, model)?;
        run(context, kb, "action_model_rule", 3, || {
            let (k, names) = kb_names(kb)?;
            let rules = k.rules(&iri(names, &m)?)?;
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

    semidet fn hm_training(context, kb, model, list) {
        let m = read(context, model)?;
        run(context, kb, "action_model_instance", 2, || {
            let (k, names) = kb_names(kb)?;
            let m = iri(names, &m)?;
            let ms = k.model_spec(&m)?.map_err(|missing| {
                howmodels_kb::Error::model(m.as_str(), format!("incomplete action model, missing {}", missing.join(", ")))
            })?;
            let xs = k.training_individuals(&ms)?;
            Ok(Some(vec![(list, Pl::List(xs.iter().map(node_pl).collect()))]))
        })
    }

    semidet fn hm_clusters(context, kb, model, list) {
        let m = read(context, model)?;
        run(context, kb, "action_model_cluster", 3, || {
            let (k, names) = kb_names(kb)?;
            let cs = k.clusters(&iri(names, &m)?)?;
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

    semidet fn hm_select(context, kb, model, ctx_t, cluster, traj) {
        let (m, c) = (read(context, model)?, read(context, ctx_t)?);
        run(context, kb, "select_trajectory", 4, || {
            let (k, names) = kb_names(kb)?;
            let m = iri(names, &m)?;
            let c = context_map(&k, &c)?;
            let sel = k.select(&m, &c)?;
            Ok(Some(vec![(cluster, atom(sel.class.as_str())), (traj, points_pl(&sel.trajectory))]))
        })
    }

    semidet fn hm_classify(context, kb, model, traj, cluster) {
        let (m, t) = (read(context, model)?, read(context, traj)?);
        run(context, kb, "classify_trajectory", 3, || {
            let (k, names) = kb_names(kb)?;
            let m = iri(names, &m)?;
            let seg = trajectory(&k, &t)?;
            let (_, class) = k.classify(&m, &seg)?;
            Ok(Some(vec![(cluster, atom(class.as_str()))]))
        })
    }

    semidet fn hm_predict(context, kb, model, traj, dist) {
        let (m, t) = (read(context, model)?, read(context, traj)?);
        run(context, kb, "predict_context", 3, || {
            let (k, names) = kb_names(kb)?;
            let m = iri(names, &m)?;
            let seg = trajectory(&k, &t)?;
            let d = k.predict_context(&m, &seg)?;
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

/// The TUM Kitchen layout -> segments, the loader's warnings logged.
fn load_tum(dir: &std::path::Path) -> howmodels_kb::Result<Vec<Segment>> {
    let data = howmodels_io::tum::read_dataset(dir)?;
    for w in data.report.warnings() {
        log::warn!("{}: {w}", dir.display());
    }
    Ok(data.segments)
}

/// Registers the predicates of this module.
pub(crate) fn register_all() {
    register_hm_panic();
    register_hm_panic_quiet();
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
    register_hm_sparql_update();
    register_hm_triples_db();
    register_hm_load_segments();
    register_hm_load_tum();
    register_hm_models();
    register_hm_status();
    register_hm_learn();
    register_hm_rules();
    register_hm_clusters();
    register_hm_training();
    register_hm_select();
    register_hm_classify();
    register_hm_predict();
}
