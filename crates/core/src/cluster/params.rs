//! The parameters of CLUSTERTRAJ, checked before use, in the style of linfa's params:
//! [`ClusterParams::builder`] gives a [`ClusterParamsBuilder`] whose setters take any value,
//! and [`ClusterParamsBuilder::build`] checks them all into a [`ClusterParams`], whose fields are
//! private and read by getters. [`ClusterParams::default`] (the paper's values, and the project's
//! stop rule) is the one place the defaults are written: the command line's `--help`, the
//! knowledge base's options and their documentation read them from here.
//!
//! A `ClusterParams` read back from JSON (a saved model) is checked by
//! [`ClusterModel::validate`](super::ClusterModel::validate), and every entry point of the core
//! checks the parameters it is given again, so no algorithm runs on values out of range.

use serde::{Deserialize, Serialize};

use super::stop::{SeparationParams, StopRule};
use super::two_means::SplitComponents;
use super::{ClassifyRule, OutlierRule};
use crate::error::{Error, Result};
use crate::hopkins::HopkinsParams;
use crate::metric::Metric;
use crate::promp::PrompParams;

/// Parameters of [`cluster_traj`](super::cluster_traj) (Fig. 5), checked (see the module doc).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct ClusterParams {
    /// Which rule ends the recursion (`stop.rs`): the separation test (default) or the paper's.
    pub(crate) stop: StopRule,
    /// With [`StopRule::Relative`] (the default), a node whose cohesion is below this share of
    /// the root's cohesion (or below `relative_floor`) becomes a leaf (see `stop.rs` for why and how it was chosen).
    pub(crate) relative_threshold: f64,
    /// With [`StopRule::Relative`]: the cohesion below which a node is a leaf whatever the root's
    /// (0.12: between the cohesion of one movement family and of two merged ones, `stop.rs`).
    pub(crate) relative_floor: f64,
    /// Parameters of [`StopRule::Separation`].
    pub(crate) separation: SeparationParams,
    /// The smallest cluster the Hopkins index (eq. 10) of a node is to see, as a share of all
    /// trajectories clustered (`stop.rs`: why this makes the cluster count stable in the number
    /// of people); 0 = the index's own `k` at every node, as the paper.
    pub(crate) min_cluster_share: f64,
    /// `thr`: with [`StopRule::Paper`], a node whose cohesion (eq. 11) is below this becomes a
    /// leaf (paper: 0.15).
    pub(crate) threshold: f64,
    /// `d`: the number of highest-Hopkins components used for 2-means (paper: 5, the default);
    /// with [`SplitComponents::Clustered`] (the default) the least number.
    pub(crate) dims: usize,
    /// Which components 2-means splits on: every clustered one (Hopkins index >= `hopkins_min`,
    /// at least `dims`; the default) or the paper's `dims` highest (`two_means.rs` says why).
    pub(crate) split_components: SplitComponents,
    /// The trajectory distance (eq. 5 by default, eq. 6 as an option).
    pub(crate) metric: Metric,
    /// A node is split only if some component's Hopkins index reaches this (paper: 0.5).
    pub(crate) hopkins_min: f64,
    /// The extended Hopkins index (eq. 7-10).
    pub(crate) hopkins: HopkinsParams,
    /// Remove outliers (eq. 12) at every node.
    pub(crate) remove_outliers: bool,
    /// Outlier test: more than this many standard deviations above the mean (paper: 2); with
    /// [`OutlierRule::Chauvenet`] (the default) the least cut-off (`outliers.rs`).
    pub(crate) outlier_sigma: f64,
    /// How the outlier test's cut-off is set (`outliers.rs`).
    pub(crate) outlier_rule: OutlierRule,
    /// Nodes with fewer trajectories than this are leaves: too small to cluster.
    pub(crate) min_split_size: usize,
    /// Exact cohesion and outlier statistics up to this many trajectories; sampled above.
    pub(crate) exact_limit: usize,
    /// Reference trajectories per estimate when sampling (error bound `0.5 / sqrt(refs)`).
    pub(crate) sample_refs: usize,
    /// Share of the node drawn for the 2-means pre-clustering (paper IV-B: 10%).
    pub(crate) precluster_fraction: f64,
    /// Iteration cap of each 2-means run.
    pub(crate) kmeans_iterations: usize,
    /// How CLASSIFYTRAJ picks a leaf, for unseen trajectories and for the outliers removed
    /// while building the tree.
    pub(crate) classify: ClassifyRule,
    /// Seed of every random step; the same seed gives the same tree.
    pub(crate) seed: u64,
    /// The probabilistic movement primitive learned for every leaf (`promp`; beyond the paper).
    pub(crate) promp: PrompParams,
}

impl Default for ClusterParams {
    fn default() -> Self {
        ClusterParams {
            stop: StopRule::default(),
            relative_threshold: 0.4,
            relative_floor: 0.12,
            separation: SeparationParams::default(),
            min_cluster_share: super::stop::MIN_CLUSTER_SHARE,
            threshold: 0.15,
            dims: 5,
            split_components: SplitComponents::default(),
            metric: Metric::Angle,
            hopkins_min: 0.5,
            hopkins: HopkinsParams::default(),
            remove_outliers: true,
            outlier_sigma: 2.0,
            outlier_rule: OutlierRule::default(),
            min_split_size: 6,
            exact_limit: 2000,
            sample_refs: 256,
            precluster_fraction: 0.1,
            kmeans_iterations: 50,
            classify: ClassifyRule::default(),
            seed: 0,
            promp: PrompParams::default(),
        }
    }
}

impl ClusterParams {
    /// Checks every parameter's range; [`ClusterParamsBuilder::build`] runs it, and so does
    /// every entry point of the core (parameters may also come from JSON).
    pub fn validate(&self) -> Result<()> {
        if !(self.threshold.is_finite() && self.threshold >= 0.0) {
            return Err(Error::param("threshold", format!("{} must be a finite number >= 0", self.threshold)));
        }
        if !(self.relative_threshold.is_finite() && (0.0..=1.0).contains(&self.relative_threshold)) {
            return Err(Error::param("relative_threshold", format!("{} must be in [0, 1]", self.relative_threshold)));
        }
        if !(self.relative_floor.is_finite() && self.relative_floor >= 0.0) {
            return Err(Error::param(
                "relative_floor",
                format!("{} must be a finite number >= 0", self.relative_floor),
            ));
        }
        if !(self.min_cluster_share.is_finite() && (0.0..=0.5).contains(&self.min_cluster_share)) {
            return Err(Error::param("min_cluster_share", format!("{} must be in [0, 0.5]", self.min_cluster_share)));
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
        self.promp.validate()?;
        self.hopkins.validate()
    }

    /// The paper's parameters: [`StopRule::Paper`] (cohesion below 0.15), the d = 5
    /// highest-Hopkins split components, the Hopkins index's own k at every node
    /// (`min_cluster_share` 0) and outliers 2 sigma above the mean at every node
    /// ([`OutlierRule::Sigma`]), everything else at its default.
    pub fn paper() -> Self {
        ClusterParams {
            stop: StopRule::Paper,
            dims: 5,
            split_components: SplitComponents::Top,
            min_cluster_share: 0.0,
            outlier_rule: OutlierRule::Sigma,
            ..ClusterParams::default()
        }
    }
}

impl ClusterParams {
    /// A builder starting from the defaults.
    pub fn builder() -> ClusterParamsBuilder {
        ClusterParamsBuilder(ClusterParams::default())
    }

    /// A builder starting from these parameters (to change some of them).
    pub fn to_builder(&self) -> ClusterParamsBuilder {
        ClusterParamsBuilder(self.clone())
    }

    /// Which rule ends the recursion (`stop.rs`).
    pub fn stop(&self) -> StopRule {
        self.stop
    }

    /// With [`StopRule::Relative`]: the share of the root's cohesion below which a node is a leaf.
    pub fn relative_threshold(&self) -> f64 {
        self.relative_threshold
    }

    /// With [`StopRule::Relative`]: the cohesion below which a node is a leaf whatever the
    /// root's cohesion.
    pub fn relative_floor(&self) -> f64 {
        self.relative_floor
    }

    /// Parameters of [`StopRule::Separation`].
    pub fn separation(&self) -> &SeparationParams {
        &self.separation
    }

    /// The smallest cluster the Hopkins index of a node is to see, as a share of all
    /// trajectories (0: the index's own `k`).
    pub fn min_cluster_share(&self) -> f64 {
        self.min_cluster_share
    }

    /// `thr` of Fig. 5: with [`StopRule::Paper`], the cohesion (eq. 11) below which a node is a leaf.
    pub fn threshold(&self) -> f64 {
        self.threshold
    }

    /// `d`: the number of highest-Hopkins components used for 2-means (with
    /// [`SplitComponents::Clustered`], the least number).
    pub fn dims(&self) -> usize {
        self.dims
    }

    /// Which components 2-means splits on (`two_means.rs`).
    pub fn split_components(&self) -> SplitComponents {
        self.split_components
    }

    /// The trajectory distance (eq. 5 or eq. 6).
    pub fn metric(&self) -> Metric {
        self.metric
    }

    /// A node is split only if some component's Hopkins index reaches this.
    pub fn hopkins_min(&self) -> f64 {
        self.hopkins_min
    }

    /// The extended Hopkins index (eq. 7-10).
    pub fn hopkins(&self) -> &HopkinsParams {
        &self.hopkins
    }

    /// Whether outliers (eq. 12) are removed at every node.
    pub fn remove_outliers(&self) -> bool {
        self.remove_outliers
    }

    /// The outlier test's standard deviations above the mean (eq. 12; with
    /// [`OutlierRule::Chauvenet`] the least).
    pub fn outlier_sigma(&self) -> f64 {
        self.outlier_sigma
    }

    /// How the outlier test's cut-off is set.
    pub fn outlier_rule(&self) -> OutlierRule {
        self.outlier_rule
    }

    /// Nodes with fewer trajectories than this are leaves.
    pub fn min_split_size(&self) -> usize {
        self.min_split_size
    }

    /// Exact cohesion and outlier statistics up to this many trajectories.
    pub fn exact_limit(&self) -> usize {
        self.exact_limit
    }

    /// Reference trajectories per estimate when sampling.
    pub fn sample_refs(&self) -> usize {
        self.sample_refs
    }

    /// Share of the node drawn for the 2-means pre-clustering.
    pub fn precluster_fraction(&self) -> f64 {
        self.precluster_fraction
    }

    /// Iteration cap of each 2-means run.
    pub fn kmeans_iterations(&self) -> usize {
        self.kmeans_iterations
    }

    /// How CLASSIFYTRAJ picks a leaf.
    pub fn classify(&self) -> ClassifyRule {
        self.classify
    }

    /// Seed of every random step.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// The primitive learned for every leaf (`promp`).
    pub fn promp(&self) -> &PrompParams {
        &self.promp
    }
}

/// Unchecked parameters: chainable setters, checked by [`build`](Self::build) into a
/// [`ClusterParams`]. Unset parameters keep the value of the builder's start
/// ([`ClusterParams::builder`]: the defaults).
#[derive(Clone, Debug, PartialEq)]
pub struct ClusterParamsBuilder(ClusterParams);

impl Default for ClusterParamsBuilder {
    fn default() -> Self {
        ClusterParams::builder()
    }
}

impl ClusterParamsBuilder {
    /// Checks every parameter's range (and the nested Hopkins and separation parameters).
    pub fn build(self) -> Result<ClusterParams> {
        self.0.validate()?;
        Ok(self.0)
    }

    /// Sets [`ClusterParams::stop`].
    pub fn stop(mut self, stop: StopRule) -> Self {
        self.0.stop = stop;
        self
    }

    /// Sets [`ClusterParams::relative_threshold`].
    pub fn relative_threshold(mut self, relative_threshold: f64) -> Self {
        self.0.relative_threshold = relative_threshold;
        self
    }

    /// Sets [`ClusterParams::relative_floor`].
    pub fn relative_floor(mut self, relative_floor: f64) -> Self {
        self.0.relative_floor = relative_floor;
        self
    }

    /// Sets [`ClusterParams::separation`].
    pub fn separation(mut self, separation: SeparationParams) -> Self {
        self.0.separation = separation;
        self
    }

    /// Sets [`ClusterParams::min_cluster_share`].
    pub fn min_cluster_share(mut self, min_cluster_share: f64) -> Self {
        self.0.min_cluster_share = min_cluster_share;
        self
    }

    /// Sets [`ClusterParams::threshold`].
    pub fn threshold(mut self, threshold: f64) -> Self {
        self.0.threshold = threshold;
        self
    }

    /// Sets [`ClusterParams::dims`].
    pub fn dims(mut self, dims: usize) -> Self {
        self.0.dims = dims;
        self
    }

    /// Sets [`ClusterParams::split_components`].
    pub fn split_components(mut self, split_components: SplitComponents) -> Self {
        self.0.split_components = split_components;
        self
    }

    /// Sets [`ClusterParams::metric`].
    pub fn metric(mut self, metric: Metric) -> Self {
        self.0.metric = metric;
        self
    }

    /// Sets [`ClusterParams::hopkins_min`].
    pub fn hopkins_min(mut self, hopkins_min: f64) -> Self {
        self.0.hopkins_min = hopkins_min;
        self
    }

    /// Sets [`ClusterParams::hopkins`].
    pub fn hopkins(mut self, hopkins: HopkinsParams) -> Self {
        self.0.hopkins = hopkins;
        self
    }

    /// Sets [`ClusterParams::remove_outliers`].
    pub fn remove_outliers(mut self, remove_outliers: bool) -> Self {
        self.0.remove_outliers = remove_outliers;
        self
    }

    /// Sets [`ClusterParams::outlier_sigma`].
    pub fn outlier_sigma(mut self, outlier_sigma: f64) -> Self {
        self.0.outlier_sigma = outlier_sigma;
        self
    }

    /// Sets [`ClusterParams::outlier_rule`].
    pub fn outlier_rule(mut self, outlier_rule: OutlierRule) -> Self {
        self.0.outlier_rule = outlier_rule;
        self
    }

    /// Sets [`ClusterParams::min_split_size`].
    pub fn min_split_size(mut self, min_split_size: usize) -> Self {
        self.0.min_split_size = min_split_size;
        self
    }

    /// Sets [`ClusterParams::exact_limit`].
    pub fn exact_limit(mut self, exact_limit: usize) -> Self {
        self.0.exact_limit = exact_limit;
        self
    }

    /// Sets [`ClusterParams::sample_refs`].
    pub fn sample_refs(mut self, sample_refs: usize) -> Self {
        self.0.sample_refs = sample_refs;
        self
    }

    /// Sets [`ClusterParams::precluster_fraction`].
    pub fn precluster_fraction(mut self, precluster_fraction: f64) -> Self {
        self.0.precluster_fraction = precluster_fraction;
        self
    }

    /// Sets [`ClusterParams::kmeans_iterations`].
    pub fn kmeans_iterations(mut self, kmeans_iterations: usize) -> Self {
        self.0.kmeans_iterations = kmeans_iterations;
        self
    }

    /// Sets [`ClusterParams::classify`].
    pub fn classify(mut self, classify: ClassifyRule) -> Self {
        self.0.classify = classify;
        self
    }

    /// Sets [`ClusterParams::seed`].
    pub fn seed(mut self, seed: u64) -> Self {
        self.0.seed = seed;
        self
    }

    /// Sets [`ClusterParams::promp`].
    pub fn promp(mut self, promp: PrompParams) -> Self {
        self.0.promp = promp;
        self
    }
}
