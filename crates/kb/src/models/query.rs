//! The queries of a learned model: its rules and clusters, a trajectory for a context (robot
//! use), a cluster and a context for a trajectory (human use). Each relearns first when the
//! model is stale (see `learn.rs`).

use std::collections::BTreeMap;

use oxigraph::model::NamedNode;

use super::state::{ClusterInfo, Models, RuleInfo, TrajectoryChoice};
use crate::error::{Error, Result};
use crate::owl::cluster_class;
use crate::storage::Storage;
use howmodels_core::cluster::Node;
use howmodels_core::trajectory::Segment;

impl Models {
    /// The learned rules.
    pub fn rules(&self, st: &Storage, m: &NamedNode) -> Result<Vec<RuleInfo>> {
        let lm = self.ensure_learned(st, m)?;
        Ok(lm
            .learned
            .rules
            .iter()
            .map(|r| RuleInfo {
                conditions: r.conditions.clone(),
                cluster: r.cluster,
                cluster_class: cluster_class(m, r.cluster),
                support: r.support,
                confidence: r.confidence,
            })
            .collect())
    }

    /// The learned clusters (leaves of the tree), by id.
    pub fn clusters(&self, st: &Storage, m: &NamedNode) -> Result<Vec<ClusterInfo>> {
        let lm = self.ensure_learned(st, m)?;
        let sizes = lm.learned.cluster_sizes();
        let mut out: Vec<ClusterInfo> = lm
            .clusters
            .root
            .leaves()
            .into_iter()
            .filter_map(|n: &Node| {
                n.cluster_id.map(|id| ClusterInfo {
                    id,
                    class: cluster_class(m, id),
                    size: n.size,
                    cohesion: n.cohesion,
                    instances: sizes.get(&id).copied().unwrap_or(0),
                    centroid: n.centroid_points.clone(),
                })
            })
            .collect();
        out.sort_by_key(|c| c.id);
        Ok(out)
    }

    /// Robot use: context (observable local name -> value local name) -> cluster and its mean
    /// trajectory.
    pub fn select(&self, st: &Storage, m: &NamedNode, context: &BTreeMap<String, String>) -> Result<TrajectoryChoice> {
        let lm = self.ensure_learned(st, m)?;
        let sel = lm.learned.select(context)?;
        let Some(cluster) = sel.cluster else {
            return Err(Error::model(&lm.spec.name, format!("no rule covers the context {context:?}")));
        };
        let leaf = lm
            .clusters
            .leaf(cluster)
            .ok_or_else(|| Error::model(&lm.spec.name, format!("cluster {cluster} is not in the tree")))?;
        Ok(TrajectoryChoice {
            cluster,
            class: cluster_class(m, cluster),
            trajectory: leaf.centroid_points.clone(),
            confidence: sel.confidence,
        })
    }

    /// Human use: trajectory -> cluster (CLASSIFYTRAJ on the model's tree).
    pub fn classify(&self, st: &Storage, m: &NamedNode, seg: &Segment) -> Result<(usize, NamedNode)> {
        let lm = self.ensure_learned(st, m)?;
        let c = lm.clusters.classify(seg)?;
        Ok((c, cluster_class(m, c)))
    }

    /// Human use: trajectory -> observable -> value -> probability.
    pub fn predict_context(
        &self,
        st: &Storage,
        m: &NamedNode,
        seg: &Segment,
    ) -> Result<BTreeMap<String, BTreeMap<String, f64>>> {
        let lm = self.ensure_learned(st, m)?;
        let c = lm.clusters.classify(seg)?;
        Ok(lm.learned.predict(c))
    }
}
