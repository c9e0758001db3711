//! `howmodels cluster INPUT --out MODEL.json`: INPUT is a segments file or a TUM Kitchen directory.

use std::path::PathBuf;
use std::time::Instant;

use howmodels_cli::Error;
use howmodels_core::cluster::{
    ClassifyRule, Clustering, OutlierRule, Prepared, SeparationParams, SplitComponents, StopRule,
};
use howmodels_core::hopkins::{Frame, HopkinsParams};
use howmodels_core::{ClusterParams, Metric, Preprocess};

use crate::common;

/// CLUSTERTRAJ: builds the clustering tree of the segments in INPUT (a segments JSON Lines
/// file; a directory in the TUM Kitchen layout: episode subdirectories, or one episode, with
/// poses.csv, labels.csv and objects.csv; or a step-vector `.npy` array as `howmodels steps`
/// writes it, rows named 0, 1, ...), writes it as JSON and, optionally, every segment's cluster
/// as CSV.
#[derive(clap::Args)]
pub struct Args {
    /// Segments file (JSON Lines), TUM Kitchen directory, step-vector file (`.npy`: already
    /// preprocessed with the defaults; the preprocessing options do not apply to it), or motion
    /// capture: a Vicon `.csv`, `.c3d` or `.bvh` file or a directory of them (see below).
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
    /// Stop rule (README "Real motion capture"): relative (the default: Fig. 5 with the cohesion
    /// threshold a share of the root's cohesion, so in the units of the data), paper (Fig. 5:
    /// cohesion below --threshold, or every Hopkins index below 0.5), or separation (paper, and
    /// a split only where the halves differ beyond a structureless Gaussian reference).
    #[arg(long, default_value = "relative")]
    stop: StopRule,
    /// With --stop relative: a node whose cohesion is below this share of the root's cohesion
    /// is a leaf.
    #[arg(long, default_value_t = ClusterParams::default().relative_threshold())]
    relative_threshold: f64,
    /// With --stop relative: a node whose cohesion is below this is a leaf whatever the root's
    /// cohesion (between one movement family's cohesion and two merged families').
    #[arg(long, default_value_t = ClusterParams::default().relative_floor())]
    relative_floor: f64,
    /// Separation test: the relative margin over the reference's mean separation.
    #[arg(long, default_value_t = ClusterParams::default().separation().min_gain)]
    min_gain: f64,
    /// Separation test: reference standard deviations the separation must exceed.
    #[arg(long, default_value_t = ClusterParams::default().separation().sigmas)]
    sigmas: f64,
    /// Cohesion threshold thr of Fig. 5 (with --stop paper).
    #[arg(long, default_value_t = ClusterParams::default().threshold())]
    threshold: f64,
    /// Number d of highest-Hopkins components used for 2-means (with --split-components
    /// clustered, the least number).
    #[arg(long, default_value_t = ClusterParams::default().dims())]
    dims: usize,
    /// Components 2-means splits on: clustered (the default: every component whose Hopkins
    /// index is at least 0.5, and at least --dims) or top (the paper: the --dims highest).
    #[arg(long, default_value = "clustered")]
    split_components: SplitComponents,
    /// Trajectory distance: angle (eq. 5) or angle-length (eq. 6).
    #[arg(long, default_value = "angle")]
    metric: Metric,
    /// Neighbours k of the extended Hopkins index (at most; see --min-cluster-share).
    #[arg(long, default_value_t = HopkinsParams::default().k)]
    k: usize,
    /// The smallest cluster the Hopkins index of a node is to see, as a share of all segments
    /// (its k nearest neighbours span that many; on a subsample of a large node): what keeps
    /// the cluster count from growing with the number of people. 0: k at every node (the paper).
    #[arg(long, default_value_t = ClusterParams::default().min_cluster_share())]
    min_cluster_share: f64,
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
    /// Eq. 12's cut-off: chauvenet (the default: Chauvenet's criterion on all segments, so that
    /// the share called outliers does not grow with their number; at least 2 sigma) or sigma
    /// (the paper: 2 standard deviations above the mean at every node).
    #[arg(long, default_value = "chauvenet")]
    outlier_rule: OutlierRule,
    /// Points per trajectory after spline resampling.
    #[arg(long, default_value_t = Preprocess::default().resample.expect("the default resamples"))]
    resample: usize,
    /// Share of frames trimmed at the start.
    #[arg(long, default_value_t = Preprocess::default().trim_start)]
    trim_start: f64,
    /// Share of frames trimmed at the end.
    #[arg(long, default_value_t = Preprocess::default().trim_end)]
    trim_end: f64,
    /// Seed of every random step.
    #[arg(long, default_value_t = ClusterParams::default().seed())]
    seed: u64,
    /// Basis functions per coordinate of every cluster's movement primitive (docs/promp.md);
    /// 0 learns none.
    #[arg(long, default_value_t = ClusterParams::default().promp().basis)]
    promp_basis: usize,
    /// Print to standard error how long reading the input, clustering (the library call, as a
    /// program calling `howmodels_core` would see it) and writing took.
    #[arg(long)]
    timings: bool,
    #[command(flatten)]
    mocap: crate::mocap::MocapArgs,
}

impl Args {
    /// The checked parameters (a value out of range is an error naming the parameter).
    pub fn params(&self) -> howmodels_core::Result<ClusterParams> {
        let d = ClusterParams::default();
        let separation = SeparationParams { min_gain: self.min_gain, sigmas: self.sigmas, ..d.separation().clone() };
        let hopkins = HopkinsParams { k: self.k, frame: self.frame, ..d.hopkins().clone() };
        ClusterParams::builder()
            .stop(self.stop)
            .relative_threshold(self.relative_threshold)
            .relative_floor(self.relative_floor)
            .threshold(self.threshold)
            .dims(self.dims)
            .split_components(self.split_components)
            .metric(self.metric)
            .classify(self.classify)
            .seed(self.seed)
            .separation(separation)
            .hopkins(hopkins)
            .min_cluster_share(self.min_cluster_share)
            .remove_outliers(!self.keep_outliers)
            .promp(howmodels_core::promp::PrompParams { basis: self.promp_basis })
            .outlier_rule(self.outlier_rule)
            .build()
    }
    pub fn preprocess(&self) -> Preprocess {
        Preprocess {
            trim_start: self.trim_start,
            trim_end: self.trim_end,
            resample: Some(self.resample),
            ..Preprocess::default()
        }
    }
}

pub fn run(a: Args) -> howmodels_cli::Result<()> {
    let start = Instant::now();
    let params = a.params()?;
    // The TUM segments are kept for their assignment rows (episode, hand, ...).
    let ((c, clustering), tum) = if a.mocap.applies(&a.input) {
        let (segments, _) = common::read_input(&a.input, a.action.as_deref(), &a.mocap)?;
        (
            cluster_with_bar(segments.len() as u64, |p| {
                howmodels_core::cluster::cluster_traj_with_progress(&segments, &params, &a.preprocess(), p)
            })?,
            None,
        )
    } else if a.input.is_dir() {
        let (segments, _) = common::read_input(&a.input, a.action.as_deref(), &a.mocap)?;
        let c = cluster_with_bar(segments.len() as u64, |p| {
            howmodels_core::cluster::cluster_traj_with_progress(&segments, &params, &a.preprocess(), p)
        })?;
        (c, Some(segments))
    } else if a.input.extension().is_some_and(|e| e == "npy") {
        (cluster_steps_file(&a)?, None)
    } else {
        // A segments file is read, parsed and preprocessed chunk by chunk (in parallel within a
        // chunk): only the step set is held, never the whole file or all raw segments.
        let mut prepared = Prepared::new(&a.preprocess())?;
        howmodels_io::segments::for_each_chunk(&a.input, howmodels_io::segments::CHUNK_LINES, |mut chunk| {
            if let Some(action) = &a.action {
                chunk.retain(|s| &s.action == action);
            }
            Ok(prepared.push(&chunk)?)
        })?;
        if prepared.is_empty() {
            let action = a.action.as_deref().unwrap_or_default();
            return Err(Error::parse(a.input.display().to_string(), 0, format!("no segment has action `{action}`")));
        }
        (cluster_with_bar(prepared.len() as u64, |p| prepared.cluster(&params, p))?, None)
    };
    let written = Instant::now();
    std::fs::write(&a.out, howmodels_io::model::cluster_model_to_json(&c.model)).map_err(|e| Error::io(&a.out, e))?;
    match (&a.assignments, &tum) {
        (Some(p), Some(segments)) => howmodels_io::assignments::write_tum_assignments(p, segments, &c.assignments)?,
        (Some(p), None) => howmodels_io::assignments::write_assignments(p, &c.assignments)?,
        (None, _) => {}
    }
    if a.timings {
        let before = (written - start).as_secs_f64();
        eprintln!(
            "howmodels: timings: reading {:.3} s, clustering (the library call) {:.3} s, writing {:.3} s",
            (before - clustering).max(0.0),
            clustering,
            written.elapsed().as_secs_f64()
        );
    }
    summary(&a, &c)
}

/// CLUSTERTRAJ on a step-vector `.npy` file (rows already preprocessed as `howmodels steps`
/// does with the defaults, so each trajectory ends at the origin; rows are named by index).
fn cluster_steps_file(a: &Args) -> howmodels_cli::Result<Timed> {
    let params = a.params()?;
    let mut set: Option<howmodels_core::StepSet> = None;
    howmodels_io::steps::for_each_row(&a.input, |row| {
        set.get_or_insert_with(|| howmodels_core::StepSet::with_components(row.len())).push(row);
        Ok(())
    })?;
    let set = set.expect("for_each_row reads at least one row");
    let ids: Vec<String> = (0..set.len()).map(|i| i.to_string()).collect();
    let last = vec![[0.0; 3]; set.len()];
    let (mut c, seconds) = cluster_with_bar(set.len() as u64, |p| {
        howmodels_core::cluster::cluster_steps_with_progress(&set, &ids, &last, &params, p)
    })?;
    c.model.preprocess = Preprocess::default();
    c.model.action = a.action.clone();
    Ok((c, seconds))
}

/// A clustering and the seconds the library call took.
type Timed = (Clustering, f64);

/// Runs `f` under a progress bar of `n` trajectories, timed, and prints the warnings.
fn cluster_with_bar(
    n: u64,
    f: impl FnOnce(howmodels_core::cluster::Progress<'_>) -> howmodels_core::Result<Clustering>,
) -> howmodels_cli::Result<Timed> {
    let pb = common::progress(n, "clustering");
    let t0 = Instant::now();
    let c = f(&|k| pb.inc(k))?;
    let seconds = t0.elapsed().as_secs_f64();
    pb.finish_and_clear();
    for w in &c.warnings {
        eprintln!("howmodels: warning: {w}");
    }
    Ok((c, seconds))
}

fn summary(a: &Args, c: &Clustering) -> howmodels_cli::Result<()> {
    let n = c.assignments.len();
    let outliers = c.assignments.iter().filter(|x| x.outlier).count();
    let mut out = format!(
        "{n} segments, {} clusters, {} outliers; model written to {}\n",
        c.model.n_clusters,
        outliers,
        a.out.display()
    );
    for leaf in c.model.root.leaves() {
        out.push_str(&format!(
            "cluster {}: {} trajectories, cohesion {:.3}\n",
            leaf.cluster_id.unwrap_or(0),
            leaf.size,
            leaf.cohesion
        ));
    }
    common::emit(&out)?;
    Ok(())
}
