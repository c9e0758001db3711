//! Robot use of a cluster's primitive (beyond the paper): the context selects the cluster, and
//! its ProMP ([`crate::promp`]) is conditioned on where the robot's hand is (the start), where
//! the object is (the goal) and any via-points, all in the robot's world; the answer is the path
//! with its corridor, in the world.
//!
//! **Frames.** The model's frame is that of the preprocessing (paper VI): the shoulder frame
//! (origin between the shoulders on the floor, x towards the right shoulder, y forward, z up) when
//! the model was learned with shoulders, and every trajectory translated to end at the origin
//! (`align_end`). A robot's world maps to it by a turn about z and a translation
//! ([`WorldFrame`]):
//!
//! - the turn is the shoulder frame's, from the person's (or the robot's own) shoulders when
//!   given; without them the robot's x, y, z are taken to be the person's right, forward, up;
//! - the translation: with `align_end` the model's origin is the goal (the end of every
//!   trajectory), so the goal sits at the origin and the start at `R^T (start - goal)`; without
//!   `align_end` the model's origin is the shoulders' midpoint on the floor (the world's origin
//!   without shoulders).
//!
//! The goal is always an observation at phase 1 (with `align_end` the primitive already ends
//! near the origin; the observation makes the end exact), the start one at phase 0, a via-point
//! one at its phase. Units are the model's (the training data's: millimetres for motion capture).

use std::collections::BTreeMap;

use super::select::WorldFrame;
use super::{ActionModel, Selection};
use crate::cluster::ClusterModel;
use crate::error::{Error, Result};
use crate::promp::{Corridor, Cov3, Observation, EXACT};
use crate::trajectory::Point;

/// What a robot asks of a cluster's primitive, in its world.
#[derive(Clone, Debug, PartialEq)]
pub struct PathRequest {
    /// Where the path ends (the object), with its covariance ([`EXACT`] for an exact goal).
    pub goal: Point,
    /// The goal's covariance.
    pub goal_cov: Cov3,
    /// Where the path starts (the robot's hand), with its covariance.
    pub start: Option<(Point, Cov3)>,
    /// Via-points: phase in `[0, 1]`, world position and covariance.
    pub via: Vec<Observation>,
    /// Left and right shoulder positions in the world (the turn of the model's frame).
    pub shoulders: Option<(Point, Point)>,
}

impl PathRequest {
    /// An exact goal, nothing else.
    pub fn to(goal: Point) -> Self {
        PathRequest { goal, goal_cov: EXACT, start: None, via: Vec::new(), shoulders: None }
    }

    /// The same request starting exactly at `start`.
    pub fn from(mut self, start: Point) -> Self {
        self.start = Some((start, EXACT));
        self
    }
}

/// Cluster `cluster`'s primitive conditioned on `req`, as a corridor in the world at the model's
/// number of points (phases `0..=1`). Errors: an unknown cluster, a model without primitives (a
/// model file older than them: learn it again), a non-finite or out-of-range request, or exact
/// observations that cannot be met together.
pub fn conditioned_path(clusters: &ClusterModel, cluster: usize, req: &PathRequest) -> Result<Corridor> {
    if clusters.leaf(cluster).is_none() {
        return Err(Error::UnknownCluster { cluster, n_clusters: clusters.n_clusters });
    }
    let promp = clusters.promp(cluster).ok_or_else(|| Error::InvalidModel {
        message:
            "the cluster model has no movement primitives (learned before them, or with promp_basis 0): learn it again"
                .into(),
    })?;
    // Checked in the world's terms, so that a message names what the robot gave.
    let mut world = vec![("goal".to_string(), Observation { phase: 1.0, position: req.goal, cov: req.goal_cov })];
    if let Some((s, c)) = &req.start {
        world.push(("start".to_string(), Observation { phase: 0.0, position: *s, cov: *c }));
    }
    world.extend(req.via.iter().enumerate().map(|(i, v)| (format!("via-point {}", i + 1), *v)));
    for (what, o) in &world {
        o.validate(what)?;
    }
    let origin = if clusters.preprocess.align_end {
        req.goal
    } else {
        match req.shoulders {
            Some((l, r)) => [0.5 * (l[0] + r[0]), 0.5 * (l[1] + r[1]), 0.0],
            None => [0.0; 3],
        }
    };
    let frame = WorldFrame::new(&clusters.preprocess, req.shoulders, origin)?;
    let obs: Vec<Observation> = world
        .iter()
        .map(|(_, o)| Observation {
            phase: o.phase,
            position: frame.to_model(o.position),
            cov: frame.cov_to_model(&o.cov),
        })
        .collect();
    let c = promp.condition(&obs)?.corridor(clusters.components + 1);
    Ok(Corridor {
        mean: c.mean.iter().map(|&p| frame.to_world(p)).collect(),
        cov: c.cov.iter().map(|v| frame.cov_to_world(v)).collect(),
        phase: c.phase,
    })
}

/// Robot use in one call: [`ActionModel::select`], then the selected cluster's
/// [`conditioned_path`]. The corridor is `None` exactly when the selection found no cluster.
pub fn select_path(
    model: &ActionModel,
    clusters: &ClusterModel,
    context: &BTreeMap<String, String>,
    req: &PathRequest,
) -> Result<(Selection, Option<Corridor>)> {
    let sel = model.select(context)?;
    let Some(k) = sel.cluster else { return Ok((sel, None)) };
    let c = conditioned_path(clusters, k, req)?;
    Ok((sel, Some(c)))
}
