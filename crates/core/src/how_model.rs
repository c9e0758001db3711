//! A how-model learned from its training set in one call: the paper's whole procedure, which
//! every user of the project runs the same way (the knowledge base's `owl_assert` trigger,
//! `howmodels learn`, the simulator's and the recordings' experiments).
//!
//! 1. CLUSTERTRAJ (paper III-IV, Fig. 5) clusters the training instances' trajectories, each
//!    preprocessed into step vectors (eq. 1-3);
//! 2. each instance becomes a GrAM instance (paper V): its values of the spec's observables
//!    ([`UNKNOWN`](crate::gram::UNKNOWN) where it has none) and the cluster CLUSTERTRAJ gave it,
//!    outliers flagged;
//! 3. the rule learner ([`gram::learn`]) learns which context calls for which cluster.
//!
//! The parameters of the three steps are checked before any work starts, so a bad parameter is
//! reported by name and nothing is clustered in vain.

use crate::cluster::{cluster_traj_with_progress, ClusterParams, Clustering, Progress};
use crate::error::{Error, Result};
use crate::gram::{self, ActionModel, LearnParams, Spec};
use crate::trajectory::{Preprocess, Segment};

/// A learned how-model: the clustering of the training trajectories (with the clusters'
/// movement primitives) and the action model over it.
#[derive(Clone, Debug)]
pub struct HowModel {
    /// The CLUSTERTRAJ tree and the cluster of every training instance, in input order.
    pub clustering: Clustering,
    /// The rules and Table I learned from the instances' contexts to their clusters.
    pub model: ActionModel,
}

/// The parameters of the three steps.
#[derive(Clone, Copy, Debug)]
pub struct HowModelParams<'a> {
    /// CLUSTERTRAJ's (checked when it was built, and again by CLUSTERTRAJ before any work).
    pub cluster: &'a ClusterParams,
    /// How a trajectory becomes step vectors.
    pub preprocess: &'a Preprocess,
    /// The rule learner's.
    pub learn: &'a LearnParams,
}

/// Learns the how-model of `spec` from `segments` (the training instances: each its trajectory
/// and its observables' values), reporting clustering progress through `progress`.
///
/// Errors: a parameter or spec out of range (named), no segment at all
/// ([`Error::Training`]: "no training instances with a trajectory"), and whatever clustering
/// or learning refuses (a trajectory that cannot be preprocessed names its segment).
pub fn learn_how_model(
    segments: &[Segment],
    spec: &Spec,
    params: HowModelParams<'_>,
    progress: Progress<'_>,
) -> Result<HowModel> {
    // CLUSTERTRAJ checks its own parameters before it starts; the spec and the learner's are
    // checked here, so that neither is found wrong after the clustering.
    spec.validate()?;
    params.learn.validate()?;
    if segments.is_empty() {
        return Err(Error::Training {
            model: spec.name.clone(),
            message: "no training instances with a trajectory".into(),
        });
    }
    let clustering = cluster_traj_with_progress(segments, params.cluster, params.preprocess, progress)?;
    let instances = gram::instances(segments, &clustering.assignments, spec)?;
    let model = gram::learn(&instances, spec, params.learn)?;
    Ok(HowModel { clustering, model })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::eval::families::{families, ALL};

    fn spec() -> Spec {
        Spec::new("reachTrajModel", "Reaching", &["family"])
    }

    /// Segments of the four test families, each with its family as an observable.
    fn data() -> Vec<Segment> {
        let (mut segs, truth) = families(&ALL, 20, 0, 3);
        for (s, f) in segs.iter_mut().zip(&truth) {
            s.observables.insert("family".into(), format!("{f:?}"));
        }
        segs
    }

    #[test]
    fn one_call_gives_the_steps_of_the_paper() {
        let segs = data();
        let cluster = ClusterParams::builder().seed(7).build().unwrap();
        let (pre, learn) = (Preprocess::default(), LearnParams::default());
        let p = HowModelParams { cluster: &cluster, preprocess: &pre, learn: &learn };
        let hm = learn_how_model(&segs, &spec(), p, &|_| {}).unwrap();
        // The same as the steps run one by one.
        let c = crate::cluster::cluster_traj(&segs, &cluster, &pre).unwrap();
        let inst = gram::instances(&segs, &c.assignments, &spec()).unwrap();
        assert_eq!(hm.clustering.assignments, c.assignments);
        assert_eq!(hm.model, gram::learn(&inst, &spec(), &learn).unwrap());
        // The family decides the cluster: one rule per family value, each to one cluster.
        assert_eq!(hm.clustering.model.n_clusters, 4);
        assert_eq!(hm.model.rules.len(), 4, "{:?}", hm.model.rules);
    }

    #[test]
    fn no_data_and_bad_parameters_are_refused_before_clustering() {
        let cluster = ClusterParams::builder().seed(7).build().unwrap();
        let pre = Preprocess::default();
        let bad = LearnParams { confidence_factor: 0.9, ..LearnParams::default() };
        let p = HowModelParams { cluster: &cluster, preprocess: &pre, learn: &bad };
        let e = learn_how_model(&data(), &spec(), p, &|_| panic!("clustered with a bad parameter")).unwrap_err();
        assert!(e.to_string().contains("confidence_factor"), "{e}");
        let learn = LearnParams::default();
        let p = HowModelParams { learn: &learn, ..p };
        let e = learn_how_model(&[], &spec(), p, &|_| {}).unwrap_err();
        assert_eq!(e.to_string(), "reachTrajModel: no training instances with a trajectory");
    }
}
