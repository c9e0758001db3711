//! Human use of an action model (paper V): an observed trajectory, perhaps only its beginning,
//! gives a cluster (CLASSIFYTRAJ, Fig. 6) and thus a distribution over the context; and the
//! evaluation of how that improves with the observed share (paper VI-A: the clusters are decided
//! in the first third of the motion).

use std::collections::BTreeMap;

use rand::seq::SliceRandom;
use rand::SeedableRng;
use serde::{Deserialize, Serialize};

use super::predict::{predict_with, ClusterPosterior, PredictMethod};
use super::{ActionModel, UNKNOWN};
use crate::cluster::ClusterModel;
use crate::error::{Error, Result};
use crate::trajectory::Segment;

/// The answer of [`classify_and_predict`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct HumanPrediction {
    /// The cluster CLASSIFYTRAJ assigns.
    pub cluster: usize,
    /// Step components that were taken into account (`None`: all).
    pub known: Option<usize>,
    /// Observable -> value -> P(value | cluster), from the training instances of the cluster
    /// (with [`PredictMethod::Promp`]: mixed over the clusters by `posterior`).
    pub distribution: BTreeMap<String, BTreeMap<String, f64>>,
    /// With [`PredictMethod::Promp`]: every cluster's posterior probability (empty otherwise).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub posterior: Vec<ClusterPosterior>,
}

/// The number of step components that a share `fraction` in (0, 1] of a trajectory covers:
/// `ceil(fraction * components)`, at least 1.
pub fn known_components(clusters: &ClusterModel, fraction: f64) -> Result<usize> {
    if !(fraction.is_finite() && fraction > 0.0 && fraction <= 1.0) {
        return Err(Error::param("fraction", format!("{fraction} is outside (0, 1]")));
    }
    Ok(((fraction * clusters.components as f64).ceil() as usize).clamp(1, clusters.components.max(1)))
}

/// Classifies an observed trajectory (its first `known` step components when given) and
/// returns the cluster with the distribution of the observables in it.
pub fn classify_and_predict(
    model: &ActionModel,
    clusters: &ClusterModel,
    seg: &Segment,
    known: Option<usize>,
) -> Result<HumanPrediction> {
    let c = clusters.classify_detailed(seg, known)?;
    Ok(HumanPrediction { cluster: c.cluster, known, distribution: model.predict(c.cluster), posterior: Vec::new() })
}

/// Accuracy on held-out segments when only a share of each trajectory is observed.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FractionAccuracy {
    /// Observed share of the trajectory.
    pub fraction: f64,
    /// Step components that share covers.
    pub known: usize,
    /// Segments evaluated.
    pub n: usize,
    /// Share of segments assigned the same cluster as from the whole trajectory.
    pub cluster_accuracy: f64,
    /// Per observable: share of segments whose most probable value in the predicted cluster
    /// (ties: the smaller value) is their actual value ([`UNKNOWN`] when absent).
    pub observable_accuracy: BTreeMap<String, f64>,
}

/// For every fraction, how well the beginning of a trajectory predicts its cluster and its
/// context, on `held_out` segments (not used for training). Fractions in (0, 1].
pub fn accuracy_by_fraction(
    model: &ActionModel,
    clusters: &ClusterModel,
    held_out: &[Segment],
    fractions: &[f64],
) -> Result<Vec<FractionAccuracy>> {
    accuracy_by_fraction_with(model, clusters, held_out, fractions, PredictMethod::Classify)
}

/// [`accuracy_by_fraction`] predicting by `method` ([`predict_with`]). The cluster accuracy
/// compares with CLASSIFYTRAJ of the whole trajectory whatever the method.
pub fn accuracy_by_fraction_with(
    model: &ActionModel,
    clusters: &ClusterModel,
    held_out: &[Segment],
    fractions: &[f64],
    method: PredictMethod,
) -> Result<Vec<FractionAccuracy>> {
    if held_out.is_empty() {
        return Err(Error::Empty { what: "held-out segments to evaluate on" });
    }
    let full: Vec<usize> = held_out.iter().map(|s| clusters.classify(s)).collect::<Result<_>>()?;
    let mut out = Vec::new();
    for &f in fractions {
        let known = known_components(clusters, f)?;
        let mut same = 0;
        let mut right: BTreeMap<String, usize> = model.spec.observables.iter().map(|o| (o.clone(), 0)).collect();
        for (seg, &c_full) in held_out.iter().zip(&full) {
            let p = predict_with(model, clusters, seg, Some(known), method)?;
            same += usize::from(p.cluster == c_full);
            for o in &model.spec.observables {
                let truth = seg.observables.get(o).filter(|v| !v.is_empty()).map_or(UNKNOWN, String::as_str);
                let guess = p.distribution.get(o).and_then(|d| {
                    d.iter().fold(None::<(&String, f64)>, |b, (v, &q)| match b {
                        Some(b) if b.1 >= q => Some(b),
                        _ => Some((v, q)),
                    })
                });
                if guess.is_some_and(|g| g.0 == truth) {
                    *right.get_mut(o).expect("observable listed") += 1;
                }
            }
        }
        let n = held_out.len();
        out.push(FractionAccuracy {
            fraction: f,
            known,
            n,
            cluster_accuracy: same as f64 / n as f64,
            observable_accuracy: right.into_iter().map(|(o, r)| (o, r as f64 / n as f64)).collect(),
        });
    }
    Ok(out)
}

/// A seeded split of `n` items into training and held-out indices (both sorted); `held_out`
/// in [0, 1) is the held-out share (rounded, at least one item on each side when `n >= 2`).
pub fn holdout_split(n: usize, held_out: f64, seed: u64) -> Result<(Vec<usize>, Vec<usize>)> {
    if !(held_out.is_finite() && (0.0..1.0).contains(&held_out)) {
        return Err(Error::param("held_out", format!("{held_out} is outside [0, 1)")));
    }
    let mut idx: Vec<usize> = (0..n).collect();
    idx.shuffle(&mut rand_chacha::ChaCha8Rng::seed_from_u64(seed));
    let mut k = (held_out * n as f64).round() as usize;
    if n >= 2 && held_out > 0.0 {
        k = k.clamp(1, n - 1);
    }
    let mut test = idx[..k].to_vec();
    let mut train = idx[k..].to_vec();
    test.sort_unstable();
    train.sort_unstable();
    Ok((train, test))
}
