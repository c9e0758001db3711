//! The parameters of CLUSTERTRAJ, validated before use.

use serde::{Deserialize, Serialize};

use super::stop::{SeparationParams, StopRule};
use super::two_means::SplitComponents;
use super::ClassifyRule;
use crate::error::{Error, Result};
use crate::hopkins::HopkinsParams;
use crate::metric::Metric;

/// Parameters of [`cluster_traj`](super::cluster_traj) (Fig. 5) with the paper's defaults.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct ClusterParams {
    /// Which rule ends the recursion (`stop.rs`): the separation test (default) or the paper's.
    pub stop: StopRule,
    /// With [`StopRule::Relative`] (the default), a node whose cohesion is below this share of
    /// the root's cohesion (or below `threshold`) becomes a leaf (see `stop.rs` for why and how it was chosen).
    pub relative_threshold: f64,
    /// Parameters of [`StopRule::Separation`].
    pub separation: SeparationParams,
    /// `thr`: with [`StopRule::Paper`], a node whose cohesion (eq. 11) is below this becomes a
    /// leaf (paper: 0.15).
    pub threshold: f64,
    /// `d`: the number of highest-Hopkins components used for 2-means (paper: 5, the default);
    /// with [`SplitComponents::Clustered`] (the default) the least number.
    pub dims: usize,
    /// Which components 2-means splits on: every clustered one (Hopkins index >= `hopkins_min`,
    /// at least `dims`; the default) or the paper's `dims` highest (`two_means.rs` says why).
    pub split_components: SplitComponents,
    /// The trajectory distance (eq. 5 by default, eq. 6 as an option).
    pub metric: Metric,
    /// A node is split only if some component's Hopkins index reaches this (paper: 0.5).
    pub hopkins_min: f64,
    /// The extended Hopkins index (eq. 7-10).
    pub hopkins: HopkinsParams,
    /// Remove outliers (eq. 12) at every node.
    pub remove_outliers: bool,
    /// Outlier test: more than this many standard deviations above the mean (paper: 2).
    pub outlier_sigma: f64,
    /// Nodes with fewer trajectories than this are leaves: too small to cluster.
    pub min_split_size: usize,
    /// Exact cohesion and outlier statistics up to this many trajectories; sampled above.
    pub exact_limit: usize,
    /// Reference trajectories per estimate when sampling (error bound `0.5 / sqrt(refs)`).
    pub sample_refs: usize,
    /// Share of the node drawn for the 2-means pre-clustering (paper IV-B: 10%).
    pub precluster_fraction: f64,
    /// Iteration cap of each 2-means run.
    pub kmeans_iterations: usize,
    /// How CLASSIFYTRAJ picks a leaf, for unseen trajectories and for the outliers removed
    /// while building the tree.
    pub classify: ClassifyRule,
    /// Seed of every random step; the same seed gives the same tree.
    pub seed: u64,
}

impl Default for ClusterParams {
    fn default() -> Self {
        ClusterParams {
            stop: StopRule::default(),
            relative_threshold: 0.4,
            separation: SeparationParams::default(),
            threshold: 0.15,
            dims: 5,
            split_components: SplitComponents::default(),
            metric: Metric::Angle,
            hopkins_min: 0.5,
            hopkins: HopkinsParams::default(),
            remove_outliers: true,
            outlier_sigma: 2.0,
            min_split_size: 6,
            exact_limit: 2000,
            sample_refs: 256,
            precluster_fraction: 0.1,
            kmeans_iterations: 50,
            classify: ClassifyRule::default(),
            seed: 0,
        }
    }
}

impl ClusterParams {
    /// Checks every parameter's range.
    pub fn validate(&self) -> Result<()> {
        if !(self.threshold.is_finite() && self.threshold >= 0.0) {
            return Err(Error::param("threshold", format!("{} must be a finite number >= 0", self.threshold)));
        }
        if !(self.relative_threshold.is_finite() && (0.0..=1.0).contains(&self.relative_threshold)) {
            return Err(Error::param("relative_threshold", format!("{} must be in [0, 1]", self.relative_threshold)));
        }
        if self.dims == 0 {
            return Err(Error::param("dims", "at least one component is needed"));
        }
        if !(self.outlier_sigma.is_finite() && self.outlier_sigma > 0.0) {
            return Err(Error::param("outlier_sigma", format!("{} must be > 0", self.outlier_sigma)));
        }
        if !(self.precluster_fraction > 0.0 && self.precluster_fraction <= 1.0) {
            return Err(Error::param("precluster_fraction", format!("{} must be in (0, 1]", self.precluster_fraction)));
        }
        if self.min_split_size < 2 {
            return Err(Error::param("min_split_size", "must be at least 2"));
        }
        if self.sample_refs < 16 {
            return Err(Error::param("sample_refs", "must be at least 16"));
        }
        if self.kmeans_iterations == 0 {
            return Err(Error::param("kmeans_iterations", "must be at least 1"));
        }
        self.separation.validate()?;
        self.hopkins.validate()
    }

    /// The paper's parameters: [`StopRule::Paper`] (cohesion below 0.15) and the d = 5
    /// highest-Hopkins split components, everything else at its default.
    pub fn paper() -> Self {
        ClusterParams { stop: StopRule::Paper, dims: 5, split_components: SplitComponents::Top, ..ClusterParams::default() }
    }
}
