//! `howmodels select DIR --context objectActedOn=Cup,bodyPartsUsed=LeftHand`.

use crate::common::emit;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use howmodels_cli::Error;
use howmodels_core::gram::{self, ActionModel};
use howmodels_core::ClusterModel;

/// Robot use of a model written by `howmodels learn`: the cluster for a context and its mean
/// trajectory. Prints `# cluster`, `# confidence` and `# match` lines, then the trajectory as
/// CSV (`x,y,z`): in the model's frame (end at the origin, shoulder frame), or, with --target,
/// ending at the target in world coordinates (turned into the world with --left-shoulder and
/// --right-shoulder). A context nothing matches prints `# cluster none` and no trajectory.
#[derive(clap::Args)]
pub struct Args {
    /// Directory written by `howmodels learn` (model.json, action_model.json).
    dir: PathBuf,
    /// The context: observable=value pairs, comma-separated (an observable left out is
    /// `unknown`).
    #[arg(long, default_value = "")]
    context: String,
    /// World position x,y,z the trajectory should end at (the object).
    #[arg(long, allow_hyphen_values = true)]
    target: Option<String>,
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
    let target = a.target.as_deref().map(|s| point("target", s)).transpose()?;
    let shoulders = match (&a.left_shoulder, &a.right_shoulder) {
        (Some(l), Some(r)) => Some((point("left-shoulder", l)?, point("right-shoulder", r)?)),
        (None, None) => None,
        _ => return Err(Error::param("shoulders", "give both --left-shoulder and --right-shoulder")),
    };
    if shoulders.is_some() && target.is_none() {
        return Err(Error::param("target", "--left-shoulder/--right-shoulder need --target"));
    }
    let (clusters, model) = load(&a.dir)?;
    let anchor = target.map(|t| gram::Anchor { target: t, shoulders });
    let (sel, traj) = gram::select_trajectory(&model, &clusters, &ctx, anchor.as_ref())?;
    let (Some(cluster), Some(traj)) = (sel.cluster, traj) else {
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
    let _ = writeln!(buf, "x,y,z");
    for p in traj {
        let _ = writeln!(buf, "{},{},{}", p[0], p[1], p[2]);
    }
    emit(&buf)
}
