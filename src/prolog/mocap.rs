//! `kb_load_mocap/1,2,3` (prolog/how_models.pl): motion-capture recordings into a knowledge
//! base, thin over [`howmodels_io::mocap::load`] and `Kb::assert_segments`. Kept apart from
//! `preds.rs` so that each can change without the other.

use std::path::PathBuf;

use swipl::prelude::*;

use super::fail::{raise, Fail};
use super::handle::which;
use super::term::{number, put, read, show, Bad, Pl};
use howmodels_core::trajectory::segmentation::Segmentation;
use howmodels_io::mocap::{self, labels::NamePattern, markers::MarkerOverrides, LabelSource, MocapOptions};
use howmodels_kb::Kb;

fn bad(p: &Pl, message: String) -> Fail {
    Fail::Bad(Bad { expected: "mocap_option", message }, p.clone())
}

fn text(o: &Pl, v: &Pl) -> Result<String, Fail> {
    match v {
        Pl::Atom(s) | Pl::Str(s) => Ok(s.clone()),
        _ => Err(bad(o, format!("{} needs an atom or string", show(o)))),
    }
}

fn flag(o: &Pl, v: &Pl) -> Result<bool, Fail> {
    match v {
        Pl::Atom(a) if a == "true" => Ok(true),
        Pl::Atom(a) if a == "false" => Ok(false),
        _ => Err(bad(o, format!("{} needs true or false", show(o)))),
    }
}

fn num(o: &Pl, v: &Pl) -> Result<f64, Fail> {
    number(v).ok_or_else(|| bad(o, format!("{} needs a number", show(o))))
}

/// The options of `kb_load_mocap/2` (documented there) as [`MocapOptions`].
fn options(list: &Pl) -> Result<MocapOptions, Fail> {
    let Pl::List(items) = list else {
        return Err(Fail::Bad(
            Bad { expected: "list", message: format!("{} is not a list of options", show(list)) },
            list.clone(),
        ));
    };
    let mut o = MocapOptions::default();
    let mut seg = Segmentation::default();
    let mut segment = true;
    for it in items {
        let Pl::Compound(name, args) = it else {
            return Err(bad(it, format!("{} is not an option Name(Value)", show(it))));
        };
        let [v] = args.as_slice() else { return Err(bad(it, format!("{} is not an option Name(Value)", show(it)))) };
        match name.as_str() {
            "markers" => o.markers = o.markers.clone().merged(MarkerOverrides::parse_arg(&text(it, v)?)?),
            "marker_map" => {
                o.markers = MarkerOverrides::read_file(&PathBuf::from(text(it, v)?))?.merged(o.markers.clone())
            }
            "label_pattern" => o.labels = LabelSource::Pattern(NamePattern::new(&text(it, v)?)?),
            "manifest" => o.labels = LabelSource::Manifest(PathBuf::from(text(it, v)?)),
            "skip" => {
                o.skip = regex::Regex::new(&text(it, v)?)
                    .map_err(|e| howmodels_kb::Error::Core(howmodels_core::Error::param("skip", e.to_string())))?
            }
            "action" => o.action = text(it, v)?,
            "unlabelled" => o.require_labels = !flag(it, v)?,
            "max_gap" => match v {
                Pl::Int(i) if *i >= 0 => o.max_gap = *i as usize,
                _ => return Err(bad(it, format!("{} needs a frame count", show(it)))),
            },
            "speed_share" => seg.speed_share = num(it, v)?,
            "min_rest" => seg.min_rest = num(it, v)?,
            "min_peak_share" => seg.min_peak_share = num(it, v)?,
            "keep_incomplete" => seg.keep_incomplete = flag(it, v)?,
            "segment" => segment = flag(it, v)?,
            "bvh_unit_mm" => o.bvh_unit_mm = num(it, v)?,
            _ => return Err(bad(it, format!("unknown option {}", show(it)))),
        }
    }
    o.segmentation = segment.then_some(seg);
    Ok(o)
}

fn load(kb: &Kb, path: &Pl, opts: &Pl) -> Result<i64, Fail> {
    let p = text(path, path)?;
    let data = mocap::load(&PathBuf::from(&p), &options(opts)?)?;
    for w in data.report.warnings() {
        log::warn!("{p}: {w}");
    }
    Ok(kb.assert_segments(&data.segments)? as i64)
}

predicates! {
    /// `kb_load_mocap/1,2,3` on knowledge base `kb`, `arity` the arity of the predicate called.
    semidet fn hm_load_mocap(context, kb, path, opts, arity, n) {
        let (p, o, a) = (read(context, path)?, read(context, opts)?, read(context, arity)?);
        let arity = match a {
            Pl::Int(i @ 1..=3) => i,
            _ => 2,
        };
        match which(kb).and_then(|kb| load(&kb, &p, &o)) {
            Ok(k) => {
                let v = put(context, &Pl::Int(k))?;
                n.unify(&v)
            }
            Err(e) => raise(context, "kb_load_mocap", arity, e),
        }
    }
}

/// Registers the predicates of this module.
pub(crate) fn register() {
    register_hm_load_mocap();
}
