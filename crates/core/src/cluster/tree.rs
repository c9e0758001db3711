//! Fig. 5: CLUSTERTRAJ, the recursive construction of the clustering tree.

use rayon::prelude::*;

use super::cohesion::{mean_distances, Sampling};
use super::model::{Assignment, ClusterModel, Node, MODEL_VERSION};
use super::outliers::OutlierTest;
use super::two_means::{two_means_checked, TwoMeansParams};
use super::ClusterParams;
use crate::error::{Error, Result};
use crate::hopkins::hopkins_components;
use crate::seed::mix;
use crate::trajectory::{Point, Preprocess, Segment, StepSet};

/// Outlier tests need at least this many members.
const OUTLIER_MIN_N: usize = 10;

/// The result of clustering a set of segments.
#[derive(Clone, Debug)]
pub struct Clustering {
    /// The tree, ready to classify unseen segments.
    pub model: ClusterModel,
    /// The cluster of every input segment, in input order.
    pub assignments: Vec<Assignment>,
    /// Things the user should know (e.g. a set that could not be clustered).
    pub warnings: Vec<String>,
}

/// Called with the number of trajectories that have just reached a leaf (they add up to n).
pub type Progress<'a> = &'a (dyn Fn(u64) + Sync);

/// CLUSTERTRAJ on segments: preprocesses every segment (in parallel), builds the tree and
/// assigns every segment, outliers included, to a leaf.
pub fn cluster_traj(segments: &[Segment], params: &ClusterParams, preprocess: &Preprocess) -> Result<Clustering> {
    cluster_traj_with_progress(segments, params, preprocess, &|_| {})
}

/// [`cluster_traj`] reporting progress (e.g. to a progress bar).
pub fn cluster_traj_with_progress(
    segments: &[Segment],
    params: &ClusterParams,
    preprocess: &Preprocess,
    progress: Progress<'_>,
) -> Result<Clustering> {
    params.validate()?;
    let mut prepared = super::Prepared::new(preprocess)?;
    if let Some((first, rest)) = segments.split_first() {
        prepared.push(std::slice::from_ref(first))?;
        prepared.reserve(rest.len());
        prepared.push(rest)?;
    }
    prepared.cluster(params, progress)
}

/// CLUSTERTRAJ on a prepared [`StepSet`]: `ids[i]` names trajectory i and `last[i]` is its last
/// point (to place the centroid points). The model's `preprocess` is left at its default.
pub fn cluster_steps(set: &StepSet, ids: &[String], last: &[Point], params: &ClusterParams) -> Result<Clustering> {
    cluster_steps_with_progress(set, ids, last, params, &|_| {})
}

/// [`cluster_steps`] reporting progress.
pub fn cluster_steps_with_progress(
    set: &StepSet,
    ids: &[String],
    last: &[Point],
    params: &ClusterParams,
    progress: Progress<'_>,
) -> Result<Clustering> {
    params.validate()?;
    if ids.len() != set.len() {
        return Err(Error::Lengths { what: "trajectories and their ids", left: set.len(), right: ids.len() });
    }
    if last.len() != set.len() {
        return Err(Error::Lengths { what: "trajectories and their last points", left: set.len(), right: last.len() });
    }
    let mut warnings = Vec::new();
    if set.len() < 2 {
        warnings.push(format!("{} trajectory: nothing to cluster, one leaf", set.len()));
    }
    let builder = Builder { set, ids, last, params, progress };
    let members: Vec<usize> = (0..set.len()).collect();
    let (mut root, raw) = builder.node(&members, params.seed, None);
    let mut next_id = 0;
    number_leaves(&mut root, &mut next_id);
    // Leaves were given provisional ids (pre-order leaf index) during the parallel build;
    // `number_leaves` numbers them in creation order, which is the same pre-order.
    let mut assignments: Vec<Option<Assignment>> = vec![None; set.len()];
    // Eq. 12 removes an outlier "from the data set without substitution"; so that every input
    // still gets a cluster, each one is classified with the finished tree exactly as an unseen
    // trajectory would be (CLASSIFYTRAJ by `params.classify`): its assignment is what the saved
    // model's `classify` gives for it. (Placing it only within the subtree of the node that
    // removed it cannot undo the 2-means split above that node that sent it the wrong way.)
    let router = super::classify::Router::new(&root, params.metric, params.classify);
    let placed: Vec<(usize, usize, bool)> = raw
        .par_iter()
        .map(|&(i, leaf, outlier)| (i, if outlier { router.route(set, i, None).index } else { leaf }, outlier))
        .collect();
    let promps = if params.promp.basis > 0 {
        super::primitives::leaf_promps(set, last, &placed, next_id, &params.promp)?
    } else {
        Vec::new()
    };
    for (i, leaf, outlier) in placed {
        assignments[i] = Some(Assignment { id: ids[i].clone(), cluster: leaf + 1, outlier });
    }
    if next_id == 1 && set.len() >= 2 && root.cohesion >= super::stop::cohesion_threshold(params, root.cohesion) {
        warnings.push(format!(
            "no cluster structure found (cohesion {:.3}, highest Hopkins index {:.3}): one leaf",
            root.cohesion,
            root.hopkins.iter().copied().fold(0.0, f64::max)
        ));
    }
    let model = ClusterModel {
        version: MODEL_VERSION,
        action: None,
        preprocess: Preprocess::default(),
        params: params.clone(),
        components: set.components(),
        n_clusters: next_id,
        root,
        promps,
    };
    Ok(Clustering {
        model,
        assignments: assignments.into_iter().map(|a| a.expect("every trajectory is assigned")).collect(),
        warnings,
    })
}

/// Gives leaves ids 0.. in pre-order (left first): Fig. 5's static counter.
fn number_leaves(node: &mut Node, next: &mut usize) {
    match &mut node.children {
        None => {
            node.cluster_id = Some(*next + 1);
            *next += 1;
        }
        Some(ch) => {
            let [l, r] = &mut **ch;
            number_leaves(l, next);
            number_leaves(r, next);
        }
    }
}

struct Builder<'a> {
    set: &'a StepSet,
    ids: &'a [String],
    last: &'a [Point],
    params: &'a ClusterParams,
    progress: Progress<'a>,
}

/// (trajectory, leaf index in pre-order within the subtree, outlier?)
type Raw = Vec<(usize, usize, bool)>;

impl Builder<'_> {
    fn names(&self, idx: &[usize]) -> Vec<String> {
        idx.iter().map(|&i| self.ids[i].clone()).collect()
    }

    /// Builds the subtree for `input`; returns it and the (local) leaf of every input member.
    /// `threshold` is the cohesion below which a node is a leaf; None at the root, where it is
    /// derived from the root's cohesion by the stop rule (`stop.rs`).
    fn node(&self, input: &[usize], seed: u64, threshold: Option<f64>) -> (Node, Raw) {
        let p = self.params;
        let metric = p.metric;
        let t0 = std::time::Instant::now();
        // 1) removeOutliers(T), with the mean distances of eq. 11 (exact or sampled).
        let (x, coh0, out_pos, refined) = if p.remove_outliers {
            let s = super::outliers::scan(
                self.set,
                input,
                metric,
                Sampling::of(p),
                OutlierTest { sigma: super::outliers::sigma(p, self.set.len()), min_n: OUTLIER_MIN_N },
                mix(seed, 1),
            );
            (s.x, s.cohesion, s.outliers, s.refined)
        } else {
            let (x, c) = mean_distances(self.set, input, metric, Sampling::of(p), mix(seed, 1));
            (x, c, Vec::new(), 0)
        };
        let mut is_out = vec![false; input.len()];
        out_pos.iter().for_each(|&k| is_out[k] = true);
        let (members, removed): (Vec<usize>, Vec<usize>) = if out_pos.is_empty() {
            (input.to_vec(), Vec::new())
        } else {
            let (m, r): (Vec<_>, Vec<_>) = input.iter().enumerate().partition(|(k, _)| !is_out[*k]);
            (m.into_iter().map(|(_, &i)| i).collect(), r.into_iter().map(|(_, &i)| i).collect())
        };
        // 3) cohesion of what is left (exactly from the row sums when they were exact).
        let coh = if removed.is_empty() {
            coh0
        } else if input.len() <= p.exact_limit {
            self.exact_cohesion_after_removal(input, &x, &out_pos)
        } else {
            let kept: Vec<f64> = (0..input.len()).filter(|&k| !is_out[k]).map(|k| x[k]).collect();
            let n = kept.len() as f64;
            super::Cohesion { value: kept.iter().sum::<f64>() / n * (n - 1.0) / n, error: coh0.error }
        };
        let t_cohesion = t0.elapsed();
        // 2) Hopkins index per component, 4) centroid.
        let hp = super::stop::node_hopkins(p, self.set.len(), members.len());
        let hopkins = hopkins_components(self.set, &members, &hp, mix(seed, 2));
        log::debug!(
            "node of {} trajectories: cohesion and outliers {:.3} s ({} rows refined), Hopkins {:.3} s, {} outliers",
            input.len(),
            t_cohesion.as_secs_f64(),
            refined,
            (t0.elapsed() - t_cohesion).as_secs_f64(),
            removed.len()
        );
        let (centroid_steps, centroid_points) = self.centroid(&members);
        let mut node = Node {
            size: members.len(),
            cohesion: coh.value,
            cohesion_error: coh.error,
            hopkins,
            centroid_steps,
            centroid_points,
            outliers: Vec::new(),
            dims: Vec::new(),
            split_test: None,
            cluster_id: None,
            children: None,
        };
        let leaf = |node: Node| {
            let raw = input.iter().zip(&is_out).map(|(&i, &out)| (i, 0, out)).collect();
            (self.progress)(input.len() as u64);
            (node, raw)
        };
        // 5) abort criteria (plus: too small to cluster).
        // Every rule stops at a tight node; the separation rule also tests the split (`stop.rs`).
        let threshold = threshold.unwrap_or_else(|| super::stop::cohesion_threshold(p, node.cohesion));
        if members.len() < p.min_split_size
            || node.cohesion < threshold
            || node.hopkins.iter().all(|&h| h < p.hopkins_min)
        {
            node.outliers = self.names(&removed);
            return leaf(node);
        }
        // 6) the components to split on: the d with the highest Hopkins index, or every
        // clustered one (`two_means.rs`).
        let dims = super::two_means::split_components(&node.hopkins, p.dims, p.split_components, p.hopkins_min);
        // 7-8) 2-means on those components with d_tau.
        let Some(split) = two_means_checked(self.set, &members, &dims, &TwoMeansParams::of(p), mix(seed, 3)) else {
            node.outliers = self.names(&removed);
            return leaf(node);
        };
        if p.stop == super::StopRule::Separation {
            let splitter = super::stop::Splitter { dims: &dims, two_means: TwoMeansParams::of(p) };
            let t = super::stop::test_split(self.set, &split.left, &split.right, splitter, &p.separation, mix(seed, 6));
            node.split_test = Some(t);
            if !t.accepted {
                node.outliers = self.names(&removed);
                return leaf(node);
            }
        }
        node.dims = dims;
        let ((l, lraw), (r, rraw)) = rayon::join(
            || self.node(&split.left, mix(seed, 4), Some(threshold)),
            || self.node(&split.right, mix(seed, 5), Some(threshold)),
        );
        let left_leaves = l.leaf_count();
        let mut raw: Raw = lraw;
        raw.extend(rraw.into_iter().map(|(i, leaf, o)| (i, leaf + left_leaves, o)));
        node.children = Some(Box::new([l, r]));
        // Outliers removed here are placed once the whole tree exists (see `cluster_steps`).
        raw.extend(removed.iter().map(|&i| (i, 0, true)));
        node.outliers = self.names(&removed);
        (node, raw)
    }

    /// Cohesion of `input` without the members at `out_pos`, from the exact row means `x`:
    /// `S(kept, kept) = S(all, all) - 2 S(out, all) + S(out, out)`.
    fn exact_cohesion_after_removal(&self, input: &[usize], x: &[f64], out_pos: &[usize]) -> super::Cohesion {
        let n = input.len() as f64;
        let total: f64 = x.iter().sum::<f64>() * (n - 1.0);
        let out_all: f64 = out_pos.iter().map(|&k| x[k] * (n - 1.0)).sum();
        let mut out_out = 0.0;
        for (a, &ka) in out_pos.iter().enumerate() {
            for &kb in &out_pos[a + 1..] {
                let (i, j) = (input[ka], input[kb]);
                out_out += 2.0 * f64::from(self.params.metric.distance(self.set.view(i), self.set.view(j)));
            }
        }
        let kept = n - out_pos.len() as f64;
        let s = (total - 2.0 * out_all + out_out).max(0.0);
        super::Cohesion { value: if kept > 0.0 { s / (kept * kept) } else { 0.0 }, error: 0.0 }
    }

    /// Step 4: the arithmetic mean of the trajectories, as step vectors and as points.
    fn centroid(&self, members: &[usize]) -> (Vec<Point>, Vec<Point>) {
        let c = self.set.components();
        let mut steps = vec![[0.0f64; 3]; c];
        let mut end = [0.0f64; 3];
        for &i in members {
            for (k, s) in steps.iter_mut().enumerate() {
                let v = self.set.step(i, k);
                for d in 0..3 {
                    s[d] += f64::from(v[d]);
                }
            }
            for (e, l) in end.iter_mut().zip(self.last[i]) {
                *e += l;
            }
        }
        let n = members.len().max(1) as f64;
        steps.iter_mut().for_each(|s| s.iter_mut().for_each(|v| *v /= n));
        end.iter_mut().for_each(|v| *v /= n);
        // The mean trajectory ends at the mean end point and walks back by the mean steps.
        let mut points = vec![end; c + 1];
        for k in (0..c).rev() {
            for d in 0..3 {
                points[k][d] = points[k + 1][d] - steps[k][d];
            }
        }
        (steps, points)
    }
}
