//! Robot use of a cluster's movement primitive: the context selects the cluster (as
//! `select`), and its primitive is conditioned on the robot's start, the goal and via-points
//! ([`howmodels_core::gram::conditioned_path`], docs/promp.md). Relearns first when the model is
//! stale (see `learn.rs`).

use std::collections::BTreeMap;

use oxigraph::model::NamedNode;

use super::state::{Models, TrajectoryChoice};
use crate::error::{Error, Result};
use crate::owl::cluster_class;
use crate::storage::Storage;
use howmodels_core::gram::{select_path, PathRequest};
use howmodels_core::promp::Corridor;

impl Models {
    /// Context -> the selected cluster (its mean trajectory in the choice, as `select` gives
    /// it) and its primitive conditioned on `req`: the path and its corridor in the robot's
    /// world. Errors: those of `select`, a model without primitives, a request the core refuses.
    pub fn select_path(
        &self,
        st: &Storage,
        m: &NamedNode,
        context: &BTreeMap<String, String>,
        req: &PathRequest,
    ) -> Result<(TrajectoryChoice, Corridor)> {
        let lm = self.ensure_learned(st, m)?;
        let (sel, corridor) = select_path(&lm.learned, &lm.clusters, context, req)?;
        let (Some(cluster), Some(corridor)) = (sel.cluster, corridor) else {
            return Err(Error::model(&lm.spec.name, format!("no rule covers the context {context:?}")));
        };
        let leaf = lm
            .clusters
            .leaf(cluster)
            .ok_or_else(|| Error::model(&lm.spec.name, format!("cluster {cluster} is not in the tree")))?;
        let choice = TrajectoryChoice {
            cluster,
            class: cluster_class(m, cluster),
            trajectory: leaf.centroid_points.clone(),
            confidence: sel.confidence,
        };
        Ok((choice, corridor))
    }
}
