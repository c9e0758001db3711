//! Robot use of an action model (paper V): a context selects a cluster, and the cluster's mean
//! trajectory is mapped into the robot's world.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use super::{context_value, ActionModel};
use crate::cluster::ClusterModel;
use crate::error::{Error, Result};
use crate::trajectory::{Point, Preprocess};

/// The answer of [`ActionModel::select`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Selection {
    /// The selected cluster; `None` when nothing in the model matches the context.
    pub cluster: Option<usize>,
    /// Exact match: the rule's confidence. Partial match: the share of the training instances
    /// agreeing with `matched` that are in `cluster`. No match: 0.
    pub confidence: f64,
    /// Exact match: the rule's conditions. Partial match: the context values the answer rests
    /// on (the others were not matched by any training instance together with these).
    pub matched: Vec<(String, String)>,
    /// True when a rule covers the whole context.
    pub exact: bool,
}

/// Partial matching searches all subsets of the context up to this many observables; above
/// it only single values are tried.
const FULL_SEARCH_MAX: usize = 16;

impl ActionModel {
    /// Robot use: the cluster for a context (observable -> value; an observable the context
    /// does not name has the value [`UNKNOWN`](super::UNKNOWN), as in training).
    ///
    /// 1. Exact: a rule whose conditions all hold. Rules agree on every observed combination;
    ///    for an unseen one several rules may hold, then the one with the highest confidence,
    ///    then support, then more conditions, then the first in order wins.
    /// 2. Partial: no rule holds (a value or combination never seen in training). The largest
    ///    set of context values that some training instances share (ties: the set shared by
    ///    more instances, then the earlier observables) decides: its majority cluster, with
    ///    the share of that cluster among them as the confidence, `exact = false`.
    /// 3. Nothing shared with any training instance: `cluster = None`, confidence 0.
    ///
    /// Error: the context names a property that is not an observable of the model.
    pub fn select(&self, context: &BTreeMap<String, String>) -> Result<Selection> {
        for k in context.keys() {
            if !self.spec.observables.contains(k) {
                return Err(Error::param(
                    "context",
                    format!(
                        "`{k}` is not an observable of model `{}` (observables: {})",
                        self.spec.name,
                        self.spec.observables.join(", ")
                    ),
                ));
            }
        }
        let mut best: Option<&super::Rule> = None;
        for r in self.rules.iter().filter(|r| r.covers(context)) {
            let better = match best {
                None => true,
                Some(b) => {
                    (r.confidence, r.support, r.conditions.len()) > (b.confidence, b.support, b.conditions.len())
                }
            };
            if better {
                best = Some(r);
            }
        }
        if let Some(r) = best {
            return Ok(Selection {
                cluster: Some(r.cluster),
                confidence: r.confidence,
                matched: r.conditions.clone(),
                exact: true,
            });
        }
        Ok(self.partial_match(context))
    }

    fn partial_match(&self, context: &BTreeMap<String, String>) -> Selection {
        let pairs: Vec<(&str, &str)> =
            self.spec.observables.iter().map(|o| (o.as_str(), context_value(context, o))).collect();
        let n = pairs.len();
        let masks: Vec<u32> = if n <= FULL_SEARCH_MAX {
            let mut m: Vec<u32> = (1..(1u32 << n)).collect();
            // Larger sets first; among equal sizes, sets of earlier observables first.
            let indices = |x: u32| (0..n).filter(|&i| x & (1 << i) != 0).collect::<Vec<_>>();
            m.sort_by_key(|&x| (std::cmp::Reverse(x.count_ones()), indices(x)));
            m
        } else {
            (0..n).map(|i| 1u32 << i).collect()
        };
        let mut found: Option<(u32, u32, BTreeMap<usize, usize>, usize)> = None; // (size, mask, counts, total)
        for mask in masks {
            let size = mask.count_ones();
            if found.as_ref().is_some_and(|f| f.0 > size) {
                break;
            }
            let mut counts: BTreeMap<usize, usize> = BTreeMap::new();
            let mut total = 0;
            for row in &self.table {
                let agrees = (0..n).filter(|&i| mask & (1 << i) != 0).all(|i| row.values[i].1 == pairs[i].1);
                if agrees {
                    total += row.support;
                    for (&k, &c) in &row.counts {
                        *counts.entry(k).or_default() += c;
                    }
                }
            }
            if total > 0 && found.as_ref().is_none_or(|f| total > f.3) {
                found = Some((size, mask, counts, total));
            }
        }
        let Some((_, mask, counts, total)) = found else {
            return Selection { cluster: None, confidence: 0.0, matched: Vec::new(), exact: false };
        };
        let (&cluster, &hits) = counts
            .iter()
            .fold(None::<(&usize, &usize)>, |b, kc| match b {
                Some(b) if b.1 >= kc.1 => Some(b),
                _ => Some(kc),
            })
            .expect("total > 0");
        let matched = (0..n)
            .filter(|&i| mask & (1 << i) != 0)
            .map(|i| (pairs[i].0.to_string(), pairs[i].1.to_string()))
            .collect();
        Selection { cluster: Some(cluster), confidence: hits as f64 / total as f64, matched, exact: false }
    }
}

/// Where a robot wants the selected trajectory: ending at `target` (world coordinates), turned
/// into the world by the person-intrinsic frame of `shoulders = (left, right)` when given.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Anchor {
    /// The end point (the object to reach).
    pub target: Point,
    /// Left and right shoulder positions in the world.
    pub shoulders: Option<(Point, Point)>,
}

/// Robot use in one call: [`ActionModel::select`], then the selected cluster's
/// [`mean_trajectory`], re-anchored with [`anchor_trajectory`] when `anchor` is given. The
/// trajectory is `None` exactly when the selection found no cluster.
pub fn select_trajectory(
    model: &ActionModel,
    clusters: &ClusterModel,
    context: &BTreeMap<String, String>,
    anchor: Option<&Anchor>,
) -> Result<(Selection, Option<Vec<Point>>)> {
    let sel = model.select(context)?;
    let Some(k) = sel.cluster else { return Ok((sel, None)) };
    let mut traj = mean_trajectory(clusters, k)?;
    if let Some(a) = anchor {
        traj = anchor_trajectory(&traj, &clusters.preprocess, a.target, a.shoulders)?;
    }
    Ok((sel, Some(traj)))
}

/// The predictable `trajectory-Mean` of a cluster: the leaf's centroid points, in the
/// preprocessed frame of the cluster model (end-aligned, shoulder frame when enabled).
pub fn mean_trajectory(clusters: &ClusterModel, cluster: usize) -> Result<Vec<Point>> {
    clusters
        .leaf(cluster)
        .map(|l| l.centroid_points.clone())
        .ok_or(Error::UnknownCluster { cluster, n_clusters: clusters.n_clusters })
}

/// Maps a preprocessed trajectory (e.g. [`mean_trajectory`]) into world coordinates: the
/// inverse of `preprocess`'s shoulder frame and end alignment (paper VI).
///
/// The trajectory is translated so that its last point is `target` (the object to reach), and,
/// when `shoulders = Some((left, right))` are given and the model used the shoulder frame,
/// turned from the person-intrinsic frame (x from the left to the right shoulder in the
/// horizontal plane, y forward, z up and unchanged) into the world. Without shoulders the
/// robot's frame is taken to be that intrinsic frame (x right, y forward). Trimming and
/// resampling cannot be undone: the result covers the kept part of the motion, with the
/// model's number of points.
///
/// Errors: non-finite input, or shoulders for a model that was not learned in the shoulder frame.
pub fn anchor_trajectory(
    traj: &[Point],
    preprocess: &Preprocess,
    target: Point,
    shoulders: Option<(Point, Point)>,
) -> Result<Vec<Point>> {
    check_finite("target", &target)?;
    let Some(&last) = traj.last() else {
        return Err(Error::Empty { what: "points in the trajectory" });
    };
    let frame = WorldFrame::new(preprocess, shoulders, target)?;
    Ok(traj.iter().map(|p| frame.to_world([p[0] - last[0], p[1] - last[1], p[2] - last[2]])).collect())
}

/// Refuses a non-finite position, naming it.
pub(crate) fn check_finite(name: &'static str, p: &Point) -> Result<()> {
    if p.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(Error::param(name, format!("non-finite position {p:?}")))
    }
}

/// The map between a cluster model's frame and a robot's world: `world = R model + origin`, `R` the
/// turn about z of the person-intrinsic frame of `shoulders` (x from the left to the right
/// shoulder in the horizontal plane, y forward, z unchanged; the identity without shoulders: the
/// robot's x, y, z are then taken to be the intrinsic right, forward, up).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WorldFrame {
    /// `(cos, sin)` of the turn: the world direction of the model's x axis.
    pub axis: (f64, f64),
    /// The world position of the model's origin.
    pub origin: Point,
}

impl WorldFrame {
    /// The frame with its origin at `origin`, turned by `shoulders` (left, right) when given.
    /// Errors: non-finite shoulders, or shoulders for a model not learned in the shoulder frame.
    pub fn new(preprocess: &Preprocess, shoulders: Option<(Point, Point)>, origin: Point) -> Result<Self> {
        let axis = match shoulders {
            None => (1.0, 0.0),
            Some(_) if !preprocess.shoulder_frame => {
                return Err(Error::param("shoulders", "the cluster model was not learned in the shoulder frame"));
            }
            Some((l, r)) => {
                if !l.iter().chain(&r).all(|v| v.is_finite()) {
                    return Err(Error::param("shoulders", format!("non-finite position {l:?} / {r:?}")));
                }
                let (dx, dy) = (r[0] - l[0], r[1] - l[1]);
                let len = (dx * dx + dy * dy).sqrt();
                if len > 0.0 {
                    (dx / len, dy / len)
                } else {
                    (1.0, 0.0)
                }
            }
        };
        Ok(WorldFrame { axis, origin })
    }

    /// A model point in the world.
    pub fn to_world(&self, p: Point) -> Point {
        let (ux, uy) = self.axis;
        // Inverse of the shoulder frame's x' = x ux + y uy, y' = -x uy + y ux.
        [p[0] * ux - p[1] * uy + self.origin[0], p[0] * uy + p[1] * ux + self.origin[1], p[2] + self.origin[2]]
    }

    /// A world point in the model's frame.
    pub fn to_model(&self, q: Point) -> Point {
        let (ux, uy) = self.axis;
        let (x, y, z) = (q[0] - self.origin[0], q[1] - self.origin[1], q[2] - self.origin[2]);
        [x * ux + y * uy, -x * uy + y * ux, z]
    }

    /// A covariance of the model's frame in the world's: `R C R^T`.
    pub fn cov_to_world(&self, c: &crate::promp::Cov3) -> crate::promp::Cov3 {
        self.turn_cov(c, self.axis)
    }

    /// A covariance of the world in the model's frame: `R^T C R`.
    pub fn cov_to_model(&self, c: &crate::promp::Cov3) -> crate::promp::Cov3 {
        self.turn_cov(c, (self.axis.0, -self.axis.1))
    }

    fn turn_cov(&self, c: &crate::promp::Cov3, (ux, uy): (f64, f64)) -> crate::promp::Cov3 {
        let r = [[ux, -uy, 0.0], [uy, ux, 0.0], [0.0, 0.0, 1.0]];
        let mut out = [[0.0; 3]; 3];
        for (i, row) in out.iter_mut().enumerate() {
            for (j, v) in row.iter_mut().enumerate() {
                *v = (0..3).flat_map(|a| (0..3).map(move |b| (a, b))).map(|(a, b)| r[i][a] * c[a][b] * r[j][b]).sum();
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::trajectory::Segment;

    #[test]
    fn anchoring_inverts_the_preprocessing() {
        let pts: Vec<Point> =
            (0..8).map(|i| [3.0 + i as f64 * 0.1, 2.0 - (i * i) as f64 * 0.02, 1.0 + i as f64 * 0.05]).collect();
        let mut seg = Segment::new("s", pts.clone());
        let (l, r) = ([2.5, 1.0, 1.4], [2.9, 1.3, 1.45]);
        seg.left_shoulder = Some(vec![l; 8]);
        seg.right_shoulder = Some(vec![r; 8]);
        let pre = Preprocess {
            trim_start: 0.0,
            trim_end: 0.0,
            resample: None,
            smoothing_knots: None,
            shoulder_frame: true,
            align_end: true,
        };
        let local = pre.apply(&seg).unwrap();
        assert_eq!(*local.last().unwrap(), [0.0; 3]);
        let back = anchor_trajectory(&local, &pre, *pts.last().unwrap(), Some((l, r))).unwrap();
        for (a, b) in back.iter().zip(&pts) {
            for c in 0..3 {
                assert!((a[c] - b[c]).abs() < 1e-12, "{a:?} vs {b:?}");
            }
        }
    }

    #[test]
    fn shoulders_for_a_world_frame_model_are_an_error() {
        let e = anchor_trajectory(&[[0.0; 3]], &Preprocess::none(), [1.0; 3], Some(([0.0; 3], [1.0, 0.0, 0.0])))
            .unwrap_err();
        assert!(e.to_string().contains("shoulder"), "{e}");
    }
}
