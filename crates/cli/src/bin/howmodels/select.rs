//! `howmodels select DIR --context objectActedOn=Cup,bodyPartsUsed=LeftHand [--target X
//! [--start S] [--via T:P]...]`.

use crate::common::emit;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use howmodels_cli::Error;
use howmodels_core::gram::{self, ActionModel, PathRequest};
use howmodels_core::promp::{self, Corridor, Cov3, Observation};
use howmodels_core::ClusterModel;

/// Robot use of a model written by `howmodels learn`: the cluster for a context and its mean
/// trajectory. Prints `# cluster`, `# confidence` and `# match` lines, then the trajectory as
/// CSV (`x,y,z`): in the model's frame (end at the origin, shoulder frame), or, with --target,
/// ending at the target in world coordinates (turned into the world with --left-shoulder and
/// --right-shoulder). With --start, --via or --corridor, the cluster's movement primitive
/// conditioned on the target (and the start and via-points) instead, with the standard deviation
/// of every coordinate at every point: `x,y,z,sd_x,sd_y,sd_z` (docs/promp.md). A context
/// nothing matches prints `# cluster none` and no trajectory.
#[derive(clap::Args)]
pub struct Args {
    /// Directory written by `howmodels learn` (model.json, action_model.json).
    dir: PathBuf,
    /// The context: observable=value pairs, comma-separated (an observable left out is
    /// `unknown`).
    #[arg(long, default_value = "")]
    context: String,
    /// World position x,y,z the trajectory should end at (the object); `x,y,z:sd` gives it a
    /// standard deviation (isotropic, same unit; default 0, exact) for the primitive.
    #[arg(long, allow_hyphen_values = true)]
    target: Option<String>,
    /// With --target: where the path starts, x,y,z[:sd] (the robot's hand): the cluster's movement
    /// primitive conditioned on start and target.
    #[arg(long, allow_hyphen_values = true)]
    start: Option<String>,
    /// With --target: a via-point t:x,y,z[:sd] the path passes at phase t in [0, 1] (the share of
    /// the movement's duration); may be repeated.
    #[arg(long = "via", value_name = "T:X,Y,Z[:SD]", allow_hyphen_values = true)]
    via: Vec<String>,
    /// With --target: the primitive conditioned on the target alone (its corridor), without
    /// --start or --via.
    #[arg(long)]
    corridor: bool,
    /// World position x,y,z of the left shoulder (with --right-shoulder and --target).
    #[arg(long, allow_hyphen_values = true)]
    left_shoulder: Option<String>,
    /// World position x,y,z of the right shoulder.
    #[arg(long, allow_hyphen_values = true)]
    right_shoulder: Option<String>,
}

/// Parses `x,y,z` for option `name`.
fn point(name: &'static str, s: &str) -> howmodels_cli::Result<[f64; 3]> {
    let v: Vec<f64> = s
        .split(',')
        .map(|x| x.trim().parse::<f64>().map_err(|_| Error::param(name, format!("`{x}` in `{s}` is not a number"))))
        .collect::<howmodels_cli::Result<_>>()?;
    match v[..] {
        [x, y, z] if v.iter().all(|c| c.is_finite()) => Ok([x, y, z]),
        _ => Err(Error::param(name, format!("`{s}` is not three finite numbers x,y,z"))),
    }
}

/// Parses `x,y,z[:sd]` for option `name`: the position and its (isotropic) covariance.
fn observed(name: &'static str, s: &str) -> howmodels_cli::Result<([f64; 3], Cov3)> {
    let (p, sd) = match s.split_once(':') {
        Some((p, sd)) => {
            let v: f64 = sd
                .trim()
                .parse()
                .map_err(|_| Error::param(name, format!("standard deviation `{sd}` in `{s}` is not a number")))?;
            if !(v.is_finite() && v >= 0.0) {
                return Err(Error::param(name, format!("standard deviation {v} in `{s}` must be >= 0")));
            }
            (p, v)
        }
        None => (s, 0.0),
    };
    Ok((point(name, p)?, promp::isotropic(sd)))
}

/// Parses `t:x,y,z[:sd]` (a via-point).
fn via(s: &str) -> howmodels_cli::Result<Observation> {
    let Some((t, rest)) = s.split_once(':') else {
        return Err(Error::param("via", format!("`{s}` is not t:x,y,z[:sd]")));
    };
    let phase: f64 =
        t.trim().parse().map_err(|_| Error::param("via", format!("phase `{t}` in `{s}` is not a number")))?;
    if !(phase.is_finite() && (0.0..=1.0).contains(&phase)) {
        return Err(Error::param("via", format!("phase {phase} in `{s}` is outside [0, 1]")));
    }
    let (position, cov) = observed("via", rest)?;
    Ok(Observation { phase, position, cov })
}

/// Parses `a=b,c=d`.
pub fn context(s: &str) -> howmodels_cli::Result<BTreeMap<String, String>> {
    let mut out = BTreeMap::new();
    for pair in s.split(',').map(str::trim).filter(|p| !p.is_empty()) {
        let Some((k, v)) = pair.split_once('=') else {
            return Err(Error::param("context", format!("`{pair}` is not observable=value")));
        };
        let (k, v) = (k.trim(), v.trim());
        if k.is_empty() || v.is_empty() {
            return Err(Error::param("context", format!("`{pair}` is not observable=value")));
        }
        if out.insert(k.to_string(), v.to_string()).is_some() {
            return Err(Error::param("context", format!("`{k}` is given twice")));
        }
    }
    Ok(out)
}

/// Loads the cluster model and the action model of a `learn` output directory.
pub fn load(dir: &Path) -> howmodels_cli::Result<(ClusterModel, ActionModel)> {
    let clusters = howmodels_io::model::read_cluster_model(&dir.join("model.json"))?;
    let model = howmodels_io::model::read_action_model(&dir.join("action_model.json"))?;
    Ok((clusters, model))
}

pub fn run(a: Args) -> howmodels_cli::Result<()> {
    let mut buf = String::new();
    let ctx = context(&a.context)?;
    let target = a.target.as_deref().map(|s| observed("target", s)).transpose()?;
    let shoulders = match (&a.left_shoulder, &a.right_shoulder) {
        (Some(l), Some(r)) => Some((point("left-shoulder", l)?, point("right-shoulder", r)?)),
        (None, None) => None,
        _ => return Err(Error::param("shoulders", "give both --left-shoulder and --right-shoulder")),
    };
    if shoulders.is_some() && target.is_none() {
        return Err(Error::param("target", "--left-shoulder/--right-shoulder need --target"));
    }
    let start = a.start.as_deref().map(|s| observed("start", s)).transpose()?;
    let vias = a.via.iter().map(|s| via(s)).collect::<howmodels_cli::Result<Vec<_>>>()?;
    let primitive = start.is_some() || !vias.is_empty() || a.corridor;
    if primitive && target.is_none() {
        return Err(Error::param("target", "--start, --via and --corridor need --target (the goal)"));
    }
    if !primitive && target.is_some_and(|t| t.1 != promp::EXACT) {
        return Err(Error::param("target", "a standard deviation of --target needs --start, --via or --corridor"));
    }
    let (clusters, model) = load(&a.dir)?;
    let (sel, traj, corridor) = if primitive {
        let (goal, goal_cov) = target.expect("checked above");
        let req = PathRequest { goal, goal_cov, start, via: vias.clone(), shoulders };
        let (sel, c) = gram::select_path(&model, &clusters, &ctx, &req)?;
        (sel, None, c)
    } else {
        let anchor = target.map(|t| gram::Anchor { target: t.0, shoulders });
        let (sel, traj) = gram::select_trajectory(&model, &clusters, &ctx, anchor.as_ref())?;
        (sel, traj, None)
    };
    let Some(cluster) = sel.cluster else {
        let _ = writeln!(buf, "# cluster none");
        let _ = writeln!(buf, "# no rule covers the context and no training instance shares any of its values");
        return emit(&buf);
    };
    let matched: Vec<String> = sel.matched.iter().map(|(o, v)| format!("{o}={v}")).collect();
    let _ = writeln!(buf, "# cluster {cluster}");
    let _ = writeln!(buf, "# confidence {}", sel.confidence);
    let _ = writeln!(
        buf,
        "# match {} {}",
        if sel.exact { "exact" } else { "partial" },
        if matched.is_empty() { "(always)".to_string() } else { matched.join(",") }
    );
    if let Some(c) = corridor {
        write_corridor(&mut buf, &c, start.is_some(), vias.len());
    } else {
        let _ = writeln!(buf, "x,y,z");
        for p in traj.into_iter().flatten() {
            let _ = writeln!(buf, "{},{},{}", p[0], p[1], p[2]);
        }
    }
    emit(&buf)
}

/// The `# primitive` line and the corridor as CSV.
fn write_corridor(buf: &mut String, c: &Corridor, start: bool, vias: usize) {
    let mut on = vec!["goal".to_string()];
    if start {
        on.insert(0, "start".into());
    }
    if vias > 0 {
        on.push(format!("{vias} via-point{}", if vias == 1 { "" } else { "s" }));
    }
    let widest = c.width().into_iter().fold(0.0, f64::max);
    let _ = writeln!(buf, "# primitive conditioned on {}; 2 sd at most {widest}", on.join(", "));
    let _ = writeln!(buf, "x,y,z,sd_x,sd_y,sd_z");
    for (p, s) in c.mean.iter().zip(c.sd()) {
        let _ = writeln!(buf, "{},{},{},{},{},{}", p[0], p[1], p[2], s[0], s[1], s[2]);
    }
}
