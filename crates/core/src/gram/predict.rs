//! Human use with the clusters' primitives (beyond the paper): instead of CLASSIFYTRAJ's nearest
//! cluster, the posterior of every cluster given the observed beginning of a trajectory under
//! its ProMP ([`Promp::log_likelihood_partial`](crate::promp::Promp::log_likelihood_partial):
//! the phase aligned by the share of the path travelled, the position unknown), and the
//! observables' distribution mixed over the clusters by that posterior.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use super::eval::HumanPrediction;
use super::ActionModel;
use crate::cluster::ClusterModel;
use crate::error::{Error, Result};
use crate::trajectory::{Point, Segment};

/// How a trajectory predicts its context.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum PredictMethod {
    /// CLASSIFYTRAJ (Fig. 6) on the known step components, then the cluster's distribution
    /// (the paper's; phase known: the beginning is a prefix of the resampled whole).
    #[default]
    Classify,
    /// The clusters' primitives: the posterior of each cluster, the distribution mixed by it.
    Promp,
}

impl std::str::FromStr for PredictMethod {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        match s {
            "classify" | "classifytraj" => Ok(PredictMethod::Classify),
            "promp" => Ok(PredictMethod::Promp),
            _ => Err(format!("unknown prediction method `{s}` (classify | promp)")),
        }
    }
}

/// One cluster's share of the posterior.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ClusterPosterior {
    /// The cluster.
    pub cluster: usize,
    /// `ln p(observed | cluster's primitive)`.
    pub log_likelihood: f64,
    /// `P(cluster | observed)`, with the leaf's share of the training trajectories as the prior.
    pub probability: f64,
}

/// The posterior of every cluster (in id order) given the beginning `points` of a trajectory in
/// the model's frame up to a translation (e.g. a prefix of the preprocessed points). The prior is
/// each leaf's share of the trajectories it was learned from. Error: a model without primitives.
pub fn promp_posterior(clusters: &ClusterModel, points: &[Point]) -> Result<Vec<ClusterPosterior>> {
    if clusters.promps.is_empty() {
        return Err(Error::InvalidModel {
            message: "the cluster model has no movement primitives (learned before them, or with promp_basis 0): learn it again"
                .into(),
        });
    }
    let leaves = clusters.root.leaves();
    let total: f64 = leaves.iter().map(|l| l.size as f64).sum::<f64>().max(1.0);
    let mut out = Vec::with_capacity(leaves.len());
    for (i, p) in clusters.promps.iter().enumerate() {
        let prior = (leaves[i].size as f64 / total).max(f64::MIN_POSITIVE);
        out.push((i + 1, p.log_likelihood_partial(points)?, prior.ln()));
    }
    let top = out.iter().map(|o| o.1 + o.2).fold(f64::NEG_INFINITY, f64::max);
    let z: f64 = out.iter().map(|o| (o.1 + o.2 - top).exp()).sum();
    Ok(out
        .into_iter()
        .map(|(cluster, ll, lp)| ClusterPosterior {
            cluster,
            log_likelihood: ll,
            probability: (ll + lp - top).exp() / z,
        })
        .collect())
}

/// Human use by `method`: the observed trajectory (its first `known` step components when
/// given, i.e. its first `known + 1` preprocessed points) predicts the context.
///
/// - [`PredictMethod::Classify`]: as [`classify_and_predict`](super::classify_and_predict).
/// - [`PredictMethod::Promp`]: `cluster` is the most probable one under [`promp_posterior`],
///   `posterior` every cluster's probability, and `distribution` the observables' distribution
///   mixed over the clusters, `sum_k P(k | observed) P(value | k)`.
pub fn predict_with(
    model: &ActionModel,
    clusters: &ClusterModel,
    seg: &Segment,
    known: Option<usize>,
    method: PredictMethod,
) -> Result<HumanPrediction> {
    if method == PredictMethod::Classify {
        return super::classify_and_predict(model, clusters, seg, known);
    }
    let pts = clusters.preprocess.apply(seg)?;
    let n = known.map_or(pts.len(), |k| (k + 1).min(pts.len()));
    let posterior = promp_posterior(clusters, &pts[..n])?;
    let best = posterior
        .iter()
        .fold(None::<&ClusterPosterior>, |b, p| match b {
            Some(b) if b.probability >= p.probability => Some(b),
            _ => Some(p),
        })
        .expect("a model has a cluster");
    let mut distribution: BTreeMap<String, BTreeMap<String, f64>> = BTreeMap::new();
    for p in &posterior {
        for (o, vs) in model.predict(p.cluster) {
            let d = distribution.entry(o).or_default();
            for (v, q) in vs {
                *d.entry(v).or_default() += p.probability * q;
            }
        }
    }
    // Clusters without training instances in the action model carry no distribution: the rest
    // is renormalised.
    for d in distribution.values_mut() {
        let s: f64 = d.values().sum();
        if s > 0.0 {
            d.values_mut().for_each(|q| *q /= s);
        }
    }
    Ok(HumanPrediction { cluster: best.cluster, known, distribution, posterior })
}
