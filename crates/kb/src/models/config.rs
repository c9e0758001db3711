//! The learning parameters of a knowledge base ([`KbConfig`]) and its options by name (for
//! `kb_set_option/1` in Prolog and the like).
//!
//! | name | type | meaning |
//! |---|---|---|
//! | `paper_stop` | boolean | `true`: the paper's stop rule (cohesion threshold); `false`: the default rule of `ClusterParams` (`cluster/stop.rs`) |
//! | `separation_min_gain` | float | the separation test's effect size (default in `SeparationParams`) |
//! | `separation_sigmas` | float | the separation test's reference standard deviations |
//! | `relative_threshold` | float | the default rule's leaf threshold as a share of the root's cohesion (0.4) |
//! | `relative_floor` | float | the default rule's leaf threshold at least (0.12) |
//! | `cluster_threshold` | float | cohesion threshold of CLUSTERTRAJ with the paper's rule (paper: 0.15) |
//! | `cluster_dims` | integer | components d clustered at each node (Fig. 5) |
//! | `hopkins_min` | float | stop when every Hopkins index is below (paper: 0.5) |
//! | `remove_outliers` | boolean | outlier removal (eq. 12) |
//! | `outlier_sigma` | float | outlier test's sigma factor (paper: 2) |
//! | `min_split_size` | integer | smallest set that is split |
//! | `cluster_seed` | integer | seed of the clustering's random steps |
//! | `promp_basis` | integer | basis functions per coordinate of each cluster's movement primitive (15; 0: none, docs/promp.md) |
//! | `trim_start`, `trim_end` | float | share of frames cut (paper: 0.16, 0.09) |
//! | `resample` | integer or `none` | points after resampling (paper: 100) |
//! | `shoulder_frame` | boolean | person-intrinsic frame when shoulders are known |
//! | `align_end` | boolean | end points at the origin |
//! | `min_support` | integer | rule learner's fewest instances per branch |
//! | `confidence_factor` | float | rule learner's pruning confidence |
//! | `knowrob_namespace` | text (an IRI) | the KnowRob namespace of short names, loaders and learned OWL: `http://ias.cs.tum.edu/kb/knowrob.owl#` (the paper's, default) or `http://knowrob.org/kb/knowrob.owl#` ([`Names`]) |
//!
//! The defaults are those of `howmodels_core::cluster::ClusterParams::default`,
//! `Preprocess::default` and `LearnParams::default` (written once there); `Kb::options` lists
//! the current values. A changed option applies to the next learning (models are not relearned by it); a changed
//! `knowrob_namespace` applies to the next name resolved, segment loaded and model learned.

use howmodels_core::cluster::{ClusterParams, ClusterParamsBuilder, SeparationParams, StopRule};
use howmodels_core::gram::LearnParams;
use howmodels_core::promp::PrompParams;
use howmodels_core::trajectory::Preprocess;

use crate::error::{Error, Result};
use crate::names::Names;

/// Learning parameters of a knowledge base.
#[derive(Clone, Debug, Default)]
pub struct KbConfig {
    /// CLUSTERTRAJ parameters.
    pub cluster: ClusterParams,
    /// Preprocessing of the training trajectories.
    pub preprocess: Preprocess,
    /// Rule learner parameters.
    pub learn: LearnParams,
    /// Name resolution: the KnowRob namespace of short names, loaders and learned OWL (option
    /// `knowrob_namespace`, see [`Names`]).
    pub names: Names,
}

impl KbConfig {
    /// Checks every part (the checks of the builders).
    pub fn validate(&self) -> Result<()> {
        self.cluster.validate()?;
        self.preprocess.validate()?;
        self.learn.validate()?;
        Ok(())
    }

    /// The value of option `name` (`None` for an unknown name).
    pub fn option(&self, name: &str) -> Option<OptValue> {
        NAMES.contains(&name).then(|| get(self, name))
    }

    /// Sets option `name` (validated with the rest of the configuration).
    pub fn set_option(&mut self, name: &str, value: &OptValue) -> Result<()> {
        let mut c = self.clone();
        set(&mut c, name, value)?;
        c.validate()?;
        *self = c;
        Ok(())
    }

    /// Every option with its value, in the order of [`NAMES`].
    pub fn options(&self) -> Vec<(&'static str, OptValue)> {
        NAMES.iter().map(|n| (*n, get(self, n))).collect()
    }
}

/// An option value.
#[derive(Clone, Debug, PartialEq)]
pub enum OptValue {
    /// An integer.
    Int(i64),
    /// A float.
    Float(f64),
    /// A boolean.
    Bool(bool),
    /// No value (`resample(none)`).
    None,
    /// Text (`knowrob_namespace('http://knowrob.org/kb/knowrob.owl#')`).
    Text(String),
}

/// The option names, in the order `Kb::options` lists them.
pub const NAMES: &[&str] = &[
    "paper_stop",
    "separation_min_gain",
    "separation_sigmas",
    "relative_threshold",
    "relative_floor",
    "cluster_threshold",
    "cluster_dims",
    "hopkins_min",
    "remove_outliers",
    "outlier_sigma",
    "min_split_size",
    "cluster_seed",
    "promp_basis",
    "trim_start",
    "trim_end",
    "resample",
    "shoulder_frame",
    "align_end",
    "min_support",
    "confidence_factor",
    "knowrob_namespace",
];

fn get(c: &KbConfig, name: &str) -> OptValue {
    use OptValue::*;
    match name {
        "paper_stop" => Bool(c.cluster.stop() == howmodels_core::cluster::StopRule::Paper),
        "separation_min_gain" => Float(c.cluster.separation().min_gain),
        "separation_sigmas" => Float(c.cluster.separation().sigmas),
        "relative_threshold" => Float(c.cluster.relative_threshold()),
        "relative_floor" => Float(c.cluster.relative_floor()),
        "cluster_threshold" => Float(c.cluster.threshold()),
        "cluster_dims" => Int(c.cluster.dims() as i64),
        "hopkins_min" => Float(c.cluster.hopkins_min()),
        "remove_outliers" => Bool(c.cluster.remove_outliers()),
        "outlier_sigma" => Float(c.cluster.outlier_sigma()),
        "min_split_size" => Int(c.cluster.min_split_size() as i64),
        "cluster_seed" => Int(c.cluster.seed() as i64),
        "promp_basis" => Int(c.cluster.promp().basis as i64),
        "trim_start" => Float(c.preprocess.trim_start),
        "trim_end" => Float(c.preprocess.trim_end),
        "resample" => c.preprocess.resample.map(|n| Int(n as i64)).unwrap_or(None),
        "shoulder_frame" => Bool(c.preprocess.shoulder_frame),
        "align_end" => Bool(c.preprocess.align_end),
        "min_support" => Int(c.learn.min_support as i64),
        "confidence_factor" => Float(c.learn.confidence_factor),
        "knowrob_namespace" => Text(c.names.knowrob().to_string()),
        _ => None,
    }
}

fn set(c: &mut KbConfig, name: &str, v: &OptValue) -> Result<()> {
    let bad = || Error::Option { message: format!("option {name}: invalid value {v:?}") };
    let float = || match v {
        OptValue::Float(f) => Ok(*f),
        OptValue::Int(i) => Ok(*i as f64),
        _ => Err(bad()),
    };
    let count = || match v {
        OptValue::Int(i) if *i >= 0 => Ok(*i as usize),
        _ => Err(bad()),
    };
    let boolean = || match v {
        OptValue::Bool(b) => Ok(*b),
        _ => Err(bad()),
    };
    // The clustering parameters go through their builder: a value out of range is refused
    // here (a `param` error naming it), not at the next learning.
    let b = c.cluster.to_builder();
    let separation = || c.cluster.separation().clone();
    let cluster = |b: ClusterParamsBuilder| -> Result<ClusterParams> { Ok(b.build()?) };
    match name {
        "paper_stop" => {
            c.cluster = cluster(b.stop(if boolean()? { StopRule::Paper } else { ClusterParams::default().stop() }))?
        }
        "separation_min_gain" => {
            c.cluster = cluster(b.separation(SeparationParams { min_gain: float()?, ..separation() }))?
        }
        "separation_sigmas" => {
            c.cluster = cluster(b.separation(SeparationParams { sigmas: float()?, ..separation() }))?
        }
        "relative_threshold" => c.cluster = cluster(b.relative_threshold(float()?))?,
        "relative_floor" => c.cluster = cluster(b.relative_floor(float()?))?,
        "cluster_threshold" => c.cluster = cluster(b.threshold(float()?))?,
        "cluster_dims" => c.cluster = cluster(b.dims(count()?))?,
        "hopkins_min" => c.cluster = cluster(b.hopkins_min(float()?))?,
        "remove_outliers" => c.cluster = cluster(b.remove_outliers(boolean()?))?,
        "outlier_sigma" => c.cluster = cluster(b.outlier_sigma(float()?))?,
        "min_split_size" => c.cluster = cluster(b.min_split_size(count()?))?,
        "cluster_seed" => c.cluster = cluster(b.seed(count()? as u64))?,
        "promp_basis" => c.cluster = cluster(b.promp(PrompParams { basis: count()? }))?,
        "trim_start" => c.preprocess.trim_start = float()?,
        "trim_end" => c.preprocess.trim_end = float()?,
        "resample" => c.preprocess.resample = if *v == OptValue::None { None } else { Some(count()?) },
        "shoulder_frame" => c.preprocess.shoulder_frame = boolean()?,
        "align_end" => c.preprocess.align_end = boolean()?,
        "min_support" => c.learn.min_support = count()?,
        "confidence_factor" => c.learn.confidence_factor = float()?,
        "knowrob_namespace" => match v {
            OptValue::Text(ns) => c.names = Names::for_knowrob(ns)?,
            _ => return Err(bad()),
        },
        _ => return Err(Error::Option { message: format!("unknown option {name} (known: {})", NAMES.join(", ")) }),
    }
    Ok(())
}
