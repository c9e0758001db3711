//! The main job on real motion capture (issue 11): a directory of recordings -> movements ->
//! clusters -> rules from the observables (the task and the arm, `bodyPartsUsed`) -> tree,
//! table, OWL and figures, with the adjusted Rand index against task x arm and the validation
//! leaving one participant out ([`howmodels_core::eval::lopo`]).

use std::collections::HashMap;
use std::fmt::Write as _;
use std::path::Path;

use crate::error::{Error, Result};
use crate::experiment::{run_action_with, ActionResult};
use howmodels_core::cluster::StopRule;
use howmodels_core::eval::lopo::{leave_one_group_out, Candidate, Fold};
use howmodels_core::trajectory::observable;
use howmodels_core::{ClusterParams, Preprocess, Segment};
use howmodels_io::mocap::{self, MocapOptions};

/// The observables the rules are learned from: the task and the arm.
pub const MOCAP_OBSERVABLES: [&str; 2] = [observable::TASK, observable::BODY_PARTS_USED];

/// The observable that names the participant (left out in turn).
pub const PARTICIPANT: &str = "participant";

/// The name of the learned model.
pub const MODEL_NAME: &str = "mocapTrajModel";

/// The tasks of the reaching-only evaluation (UE-ADL's forward and across reaches).
pub const REACHING_TASKS: [&str; 2] = ["ReachForward", "ReachAcross"];

/// The candidates leaving one participant out chooses from: the default rule's share of the
/// root cohesion (0.3 / 0.4 / 0.5) times d (5 / 20 / 40), in that order (ties: the first).
pub fn candidates(base: &ClusterParams) -> Vec<Candidate> {
    let mut out = Vec::new();
    for r in [0.3, 0.4, 0.5] {
        for d in [5, 20, 40] {
            let params = base
                .to_builder()
                .stop(StopRule::Relative)
                .relative_threshold(r)
                .dims(d)
                .build()
                .expect("the candidates are in range");
            out.push(Candidate { name: format!("relative {r} d={d}"), params });
        }
    }
    out
}

/// Parameters other than the defaults from a variant spec: `key=value` pairs separated by
/// spaces (`stop`, `split`, `d`, `rel`, `floor`, `thr`, `share`, `outliers`, `sigma`; "" = the defaults), as the examples
/// `mocap_variants` and `stability` take them.
pub fn variant(spec: &str) -> std::result::Result<ClusterParams, String> {
    let mut b = ClusterParams::builder();
    for kv in spec.split_whitespace() {
        let (k, v) = kv.split_once('=').ok_or(format!("`{kv}`: expected key=value"))?;
        let num = |v: &str| v.parse::<f64>().map_err(|e| format!("{k}: {e}"));
        b = match k {
            "stop" => b.stop(v.parse()?),
            "split" => b.split_components(v.parse()?),
            "d" => b.dims(v.parse().map_err(|e| format!("d: {e}"))?),
            "rel" => b.relative_threshold(num(v)?),
            "floor" => b.relative_floor(num(v)?),
            "thr" => b.threshold(num(v)?),
            "sigma" => b.outlier_sigma(num(v)?),
            "share" => b.min_cluster_share(num(v)?),
            "outliers" => b.outlier_rule(v.parse()?),
            _ => return Err(format!("unknown key `{k}` (stop, split, d, rel, floor, thr, share, outliers, sigma)")),
        };
    }
    b.build().map_err(|e| e.to_string())
}

/// The class (task x arm) and the participant of every segment.
pub fn classes_and_people(segments: &[Segment]) -> Result<(Vec<String>, Vec<String>)> {
    let classes = segments.iter().map(class_of).collect::<Result<Vec<_>>>()?;
    let people = segments
        .iter()
        .map(|s| {
            s.observables.get(PARTICIPANT).cloned().ok_or_else(|| {
                Error::from(howmodels_core::Error::segment(
                    s.id.clone(),
                    format!("no `{PARTICIPANT}` label to leave out"),
                ))
            })
        })
        .collect::<Result<Vec<_>>>()?;
    Ok((classes, people))
}

/// Everything the real-data experiment computed.
#[derive(Clone, Debug)]
pub struct MocapExperiment {
    /// All movements clustered at `params`, with the learned rules.
    pub all: ActionResult,
    /// The same for the reaching tasks alone.
    pub reaching: Option<ActionResult>,
    /// Folds leaving one participant out, all tasks and reaching alone: the parameters chosen
    /// per fold from [`candidates`] ...
    pub folds: Vec<Fold>,
    pub reaching_folds: Vec<Fold>,
    /// ... and at the given parameters (the defaults) in every fold.
    pub default_folds: Vec<Fold>,
    pub default_reaching_folds: Vec<Fold>,
    /// Loader warnings.
    pub warnings: Vec<String>,
}

/// The class of a movement: `task x bodyPartsUsed`.
pub fn class_of(s: &Segment) -> Result<String> {
    let get = |k: &str| {
        s.observables.get(k).ok_or_else(|| {
            Error::from(howmodels_core::Error::segment(
                s.id.clone(),
                format!("no `{k}` label (the file-name pattern or manifest must give it)"),
            ))
        })
    };
    Ok(format!("{} {}", get(observable::TASK)?, get(observable::BODY_PARTS_USED)?))
}

/// Loads `dir` ([`mocap::load`] with `opts`), clusters all movements at `params` and learns the
/// rules; repeats it on the reaching tasks; and validates leaving one participant out (when
/// `lopo`).
pub fn run(dir: &Path, opts: &MocapOptions, params: &ClusterParams, lopo: bool) -> Result<MocapExperiment> {
    let data = mocap::load(dir, opts)?;
    let warnings = data.report.warnings();
    let segments = data.segments;
    let reach = reaching(&segments);
    let cluster = |segs: &[Segment]| -> Result<ActionResult> {
        let classes: HashMap<String, String> =
            segs.iter().map(|s| Ok((s.id.clone(), class_of(s)?))).collect::<Result<_>>()?;
        let action = segs
            .first()
            .map(|s| s.action.clone())
            .ok_or_else(|| Error::parse(dir.display().to_string(), 0, "no movement found"))?;
        if let Some(s) = segs.iter().find(|s| s.action != action) {
            return Err(Error::from(howmodels_core::Error::segment(
                s.id.clone(),
                format!("action `{}`, the others `{action}`: one action per experiment", s.action),
            )));
        }
        run_action_with(segs, &action, MODEL_NAME, &MOCAP_OBSERVABLES, Some(&classes), params)
    };
    let all = cluster(&segments)?;
    let reaching = if reach.len() >= 2 { Some(cluster(&reach)?) } else { None };
    let mut e = MocapExperiment {
        all,
        reaching,
        folds: Vec::new(),
        reaching_folds: Vec::new(),
        default_folds: Vec::new(),
        default_reaching_folds: Vec::new(),
        warnings,
    };
    if lopo {
        let grid = candidates(params);
        e.folds = validate(&segments, &grid)?;
        e.reaching_folds = validate(&reach, &grid)?;
        (e.default_folds, e.default_reaching_folds) = (fixed_folds(&segments, params)?, fixed_folds(&reach, params)?);
    }
    Ok(e)
}

/// The movements of the reaching tasks ([`REACHING_TASKS`]).
pub fn reaching(segments: &[Segment]) -> Vec<Segment> {
    segments
        .iter()
        .filter(|s| s.observables.get(observable::TASK).is_some_and(|t| REACHING_TASKS.contains(&t.as_str())))
        .cloned()
        .collect()
}

/// Leaving each participant out, with the parameters chosen per fold from `cands` (classes task
/// x arm, groups the participants); no folds for fewer than two movements.
fn validate(segs: &[Segment], cands: &[Candidate]) -> Result<Vec<Fold>> {
    if segs.len() < 2 {
        return Ok(Vec::new());
    }
    let (classes, groups) = classes_and_people(segs)?;
    Ok(leave_one_group_out(segs, &classes, &groups, cands, &Preprocess::default())?)
}

/// Leaving each participant out at `params` in every fold.
pub fn fixed_folds(segs: &[Segment], params: &ClusterParams) -> Result<Vec<Fold>> {
    validate(segs, &[Candidate { name: "defaults".into(), params: params.clone() }])
}

/// The table of the folds.
pub fn folds_text(title: &str, folds: &[Fold]) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "{title}: leaving one participant out (chosen on the others by their ARI; the held-out person classified by that model)");
    let _ = writeln!(
        s,
        "{:<10}{:<22}{:<8}{:<8}{:<10}{:<12}held-out ARI",
        "held out", "chosen", "train", "test", "clusters", "train ARI"
    );
    for f in folds {
        let _ = writeln!(
            s,
            "{:<10}{:<22}{:<8}{:<8}{:<10}{:<12.3}{:.3}",
            f.held_out, f.chosen, f.train, f.test, f.clusters, f.train_ari, f.held_out_ari
        );
    }
    s
}
