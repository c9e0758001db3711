//! `howmodels cluster INPUT --out MODEL.json`: INPUT is a segments file or a TUM Kitchen directory.

use std::path::PathBuf;

use howmodels::cluster::ClassifyRule;
use howmodels::hopkins::Frame;
use howmodels::{ClusterParams, Error, Metric, Preprocess};

use crate::common;

/// CLUSTERTRAJ: builds the clustering tree of the segments in INPUT (a segments JSON Lines
/// file, or a directory in the TUM Kitchen layout: episode subdirectories, or one episode, with
/// poses.csv, labels.csv and objects.csv), writes it as JSON and, optionally, every segment's
/// cluster as CSV.
#[derive(clap::Args)]
pub struct Args {
    /// Segments file (JSON Lines) or TUM Kitchen directory.
    input: PathBuf,
    /// Where to write the model (JSON).
    #[arg(long)]
    out: PathBuf,
    /// Where to write every segment's cluster: `id,cluster,outlier` for a segments file,
    /// `episode,hand,action,start,end,objectActedOn,cluster,outlier` for a TUM directory.
    #[arg(long)]
    assignments: Option<PathBuf>,
    /// Cluster only the segments of this action class (default: all segments of a segments
    /// file; `Reaching` for a TUM directory, where labels match ignoring case).
    #[arg(long)]
    action: Option<String>,
    /// Cohesion threshold thr of Fig. 5.
    #[arg(long, default_value_t = 0.15)]
    threshold: f64,
    /// Number d of highest-Hopkins components used for 2-means.
    #[arg(long, default_value_t = 5)]
    dims: usize,
    /// Trajectory distance: angle (eq. 5) or angle-length (eq. 6).
    #[arg(long, default_value = "angle")]
    metric: Metric,
    /// Neighbours k of the extended Hopkins index.
    #[arg(long, default_value_t = 10)]
    k: usize,
    /// Reference points for the Hopkins index: hull or bbox.
    #[arg(long, default_value = "hull")]
    frame: Frame,
    /// How CLASSIFYTRAJ picks a leaf (unseen trajectories and removed outliers):
    /// nearest-leaf (nearest leaf centroid on all components) or tree (Fig. 6: down the tree on
    /// each node's split components).
    #[arg(long, default_value = "nearest-leaf")]
    classify: ClassifyRule,
    /// Keep outliers in the data (skip eq. 12).
    #[arg(long)]
    keep_outliers: bool,
    /// Points per trajectory after spline resampling.
    #[arg(long, default_value_t = 100)]
    resample: usize,
    /// Share of frames trimmed at the start.
    #[arg(long, default_value_t = 0.16)]
    trim_start: f64,
    /// Share of frames trimmed at the end.
    #[arg(long, default_value_t = 0.09)]
    trim_end: f64,
    /// Seed of every random step.
    #[arg(long, default_value_t = 0)]
    seed: u64,
}

impl Args {
    pub fn params(&self) -> ClusterParams {
        let mut p = ClusterParams { threshold: self.threshold, dims: self.dims, metric: self.metric, classify: self.classify, seed: self.seed, ..ClusterParams::default() };
        p.hopkins.k = self.k;
        p.hopkins.frame = self.frame;
        p.remove_outliers = !self.keep_outliers;
        p
    }
    pub fn preprocess(&self) -> Preprocess {
        Preprocess { trim_start: self.trim_start, trim_end: self.trim_end, resample: Some(self.resample), ..Preprocess::default() }
    }
}

pub fn run(a: Args) -> howmodels::Result<()> {
    let (segments, tum) = common::read_input(&a.input, a.action.as_deref())?;
    let pb = common::progress(segments.len() as u64, "clustering");
    let c = howmodels::cluster::cluster_traj_with_progress(&segments, &a.params(), &a.preprocess(), &|n| pb.inc(n))?;
    pb.finish_and_clear();
    for w in &c.warnings {
        eprintln!("howmodels: warning: {w}");
    }
    std::fs::write(&a.out, c.model.to_json()).map_err(|e| Error::io(&a.out, e))?;
    match &a.assignments {
        Some(p) if tum => howmodels::io::tum::write_assignments(p, &segments, &c.assignments)?,
        Some(p) => common::write_assignments(p, &c.assignments)?,
        None => {}
    }
    let outliers = c.assignments.iter().filter(|x| x.outlier).count();
    let mut out = format!("{} segments, {} clusters, {} outliers; model written to {}\n", segments.len(), c.model.n_clusters, outliers, a.out.display());
    for leaf in c.model.root.leaves() {
        out.push_str(&format!("cluster {}: {} trajectories, cohesion {:.3}\n", leaf.cluster_id.unwrap_or(0), leaf.size, leaf.cohesion));
    }
    common::emit(&out)?;
    Ok(())
}
