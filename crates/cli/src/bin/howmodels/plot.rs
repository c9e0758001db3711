//! `howmodels plot MODEL.json --out DIR [--input SEGMENTS_OR_TUM_DIR] [--assignments CSV]`.

use std::collections::BTreeMap;
use std::path::PathBuf;

use howmodels_cli::Error;
use howmodels_core::{ClusterModel, Segment};

/// The paper's figures of a model written by `howmodels cluster`, as SVG files and an
/// index.html in DIR: Fig. 1 / 7 (trajectories by cluster, world frame and preprocessed; need
/// --input), Fig. 2 (fir branch per cluster; needles need --input), Fig. 4 (Hopkins index per
/// component of every inner node), Fig. 8 (the clustering tree). Components are 1-based. With
/// --classes the legends list each cluster's classes with counts, the tree's leaves their
/// majority class and the summary the adjusted Rand index; with --rules the legends name the
/// rules that select each cluster and the summary prints the learned table.
#[derive(clap::Args)]
pub struct Args {
    /// A model written by `howmodels cluster`.
    model: PathBuf,
    /// Directory to write the figures and index.html into (created if needed).
    #[arg(long)]
    out: PathBuf,
    /// The segments to draw: a segments file (JSON Lines) or a TUM Kitchen directory.
    #[arg(long)]
    input: Option<PathBuf>,
    /// Clusters of the input segments, as written by `howmodels cluster --assignments` (either
    /// layout). Segments not in it, or all when it is not given, are classified with the model.
    #[arg(long, requires = "input")]
    assignments: Option<PathBuf>,
    /// Draw only the input segments of this action (default: the model's action; for a TUM
    /// directory and a model without one, `Reaching`).
    #[arg(long)]
    action: Option<String>,
    /// The known class of each input segment: the values of these observables, joined by a
    /// space (e.g. `task,bodyPartsUsed` for motion capture, `objectActedOn`); a segment without
    /// one of them has no class.
    #[arg(long, value_name = "OBS[,OBS...]", value_delimiter = ',', requires = "input")]
    classes: Vec<String>,
    /// The rules learned for this model's clusters (`learn`'s DIR/action_model.json, or the
    /// experiment's models/NAME.rules.json).
    #[arg(long, value_name = "RULES.json")]
    rules: Option<PathBuf>,
    #[command(flatten)]
    mocap: crate::mocap::MocapArgs,
}

fn read_input(a: &Args, model: &ClusterModel, path: &std::path::Path) -> howmodels_cli::Result<Vec<Segment>> {
    let action = a.action.clone().or_else(|| model.action.clone());
    let segments = if a.mocap.applies(path) {
        let mut s = a.mocap.read(path)?;
        if let Some(act) = &action {
            s.retain(|x| &x.action == act);
        }
        s
    } else if path.is_dir() {
        let data = howmodels_io::tum::read_dataset(path)?;
        for w in data.report.warnings() {
            eprintln!("howmodels: warning: {}: {w}", path.display());
        }
        howmodels_io::tum::filter_action(data.segments, action.as_deref().unwrap_or("Reaching"))?
    } else {
        let mut s = howmodels_io::segments::read_segments(path)?;
        if let Some(act) = &action {
            s.retain(|x| &x.action == act);
        }
        s
    };
    if segments.is_empty() {
        return Err(Error::parse(
            path.display().to_string(),
            0,
            format!("no segment has action `{}`", action.as_deref().unwrap_or("Reaching")),
        ));
    }
    Ok(segments)
}

pub fn run(a: Args) -> howmodels_cli::Result<()> {
    let model = howmodels_io::model::read_cluster_model(&a.model)?;
    let segments = match &a.input {
        Some(p) => Some(read_input(&a, &model, p)?),
        None => None,
    };
    let assignments = match &a.assignments {
        Some(p) => Some(howmodels_io::assignments::read_assignments(p, model.n_clusters)?),
        None => None,
    };
    let classes: Option<BTreeMap<String, String>> = match (&segments, a.classes.is_empty()) {
        (Some(segs), false) => Some(
            segs.iter()
                .filter_map(|s| {
                    let v: Option<Vec<&str>> =
                        a.classes.iter().map(|o| s.observables.get(o).map(String::as_str)).collect();
                    v.map(|v| (s.id.clone(), v.join(" ")))
                })
                .collect(),
        ),
        _ => None,
    };
    let rules = match &a.rules {
        Some(p) => {
            let r = howmodels_io::model::read_action_model(p)?;
            if let Some(c) = r.clusters.iter().find(|&&c| c == 0 || c > model.n_clusters) {
                return Err(Error::parse(
                    p.display().to_string(),
                    0,
                    format!(
                        "cluster {c} of the rules is not a cluster of {} (1..={})",
                        a.model.display(),
                        model.n_clusters
                    ),
                ));
            }
            Some(r)
        }
        None => None,
    };
    let kind = a.classes.join(" x ");
    let inputs = howmodels_plot::Inputs {
        segments: segments.as_deref(),
        assignments: assignments.as_ref(),
        classes: classes.as_ref(),
        class_kind: Some(&kind),
        rules: rules.as_ref(),
        ..Default::default()
    };
    let r = howmodels_plot::render(&model, &inputs, &a.out)?;
    for w in &r.warnings {
        eprintln!("howmodels: warning: {w}");
    }
    let mut out = String::new();
    for f in &r.figures {
        out.push_str(&format!("{}\n", a.out.join(&f.file).display()));
    }
    out.push_str(&format!("{}\n", r.index.display()));
    crate::common::emit(&out)?;
    Ok(())
}
