//! Fig. 5 steps 6-8: 2-means on the chosen components with the metric d_tau (eq. 5).
//!
//! As IV-B says, the centroids are initialised by a pre-clustering of a 10% sample with randomly
//! initialised centroids; we run that pre-clustering from [`PRE_STARTS`] random starts
//! ([`SAMPLED_STARTS`] on a sample) and keep the one with the lowest total distance (the choice
//! is seeded). The sample is never smaller
//! than the whole node up to [`WHOLE_NODE`] members: IV-B's 10% saves time on large sets, but
//! on a node of 120 movements it is 12 of them, and two random starts among 12 land in a poor
//! local optimum often enough that the split, and so the tree, changed with the seed (held-out
//! ARI on UE-ADL swung by +-0.1 between seeds; the simulator's demo set merged two Reaching
//! families at d = 40 only through such a split). With the whole node pre-clustered, 10 and 20
//! starts give the same folds (README, "Real motion capture"): the split is then 2-means'
//! answer, not its start's.
//!
//! Which components (Fig. 5 step 6, [`split_components`]): the paper takes the d = 5 with the
//! highest Hopkins index ([`SplitComponents::Top`]); the default takes every component whose
//! Hopkins index reaches the level at which Fig. 5 splits at all (`hopkins_min`, 0.5), and at
//! least d ([`SplitComponents::Clustered`]). Why: the Hopkins index is the test of clustering
//! tendency Fig. 5 already trusts for its stop, so the components it finds clustered are where
//! the node's groups differ; a fixed 5 of 99 drops most of them where groups differ along the
//! whole movement (at the root of the 160 UE-ADL movements all 99 components are clustered,
//! at the nodes below 6 to 85), while a difference confined to a few components still has at
//! least the d highest.
//!
//! Centroids are component-wise means of the step vectors (the centroid of eq. 2's vectors is
//! the step vector of the mean trajectory), compared by the angle metric.

use rand::seq::index::sample;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use super::ClusterParams;
use crate::error::{Error, Result};
use crate::metric::Metric;
use crate::trajectory::{OwnedSteps, StepSet};

/// The parameters of [`two_means`], checked: the metric, the share of the members drawn for
/// the pre-clustering (paper IV-B: 10%) and the iteration cap of each Lloyd run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TwoMeansParams {
    metric: Metric,
    precluster_fraction: f64,
    iterations: usize,
}

impl TwoMeansParams {
    /// Checks `precluster_fraction` in (0, 1] and `iterations` >= 1.
    pub fn new(metric: Metric, precluster_fraction: f64, iterations: usize) -> Result<Self> {
        if !(precluster_fraction > 0.0 && precluster_fraction <= 1.0) {
            return Err(Error::param("precluster_fraction", format!("{precluster_fraction} must be in (0, 1]")));
        }
        if iterations == 0 {
            return Err(Error::param("kmeans_iterations", "must be at least 1"));
        }
        Ok(TwoMeansParams { metric, precluster_fraction, iterations })
    }

    /// The 2-means parameters of checked clustering parameters.
    pub fn of(p: &ClusterParams) -> Self {
        TwoMeansParams { metric: p.metric, precluster_fraction: p.precluster_fraction, iterations: p.kmeans_iterations }
    }

    /// The trajectory distance.
    pub fn metric(&self) -> Metric {
        self.metric
    }
}

/// Random starts of the pre-clustering of a node pre-clustered whole (up to [`WHOLE_NODE`]).
pub const PRE_STARTS: usize = 10;

/// Random starts of the pre-clustering of a larger node's sample (at least [`WHOLE_NODE`]
/// members, so one start finds what ten do on a small node; with all clustered components a
/// start costs up to 20 times what it did with d = 5).
pub const SAMPLED_STARTS: usize = 5;

/// Nodes up to this many members are pre-clustered whole (above it, IV-B's sample is at least
/// this large).
pub const WHOLE_NODE: usize = 1000;

/// Which components 2-means splits a node on (Fig. 5 step 6).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum SplitComponents {
    /// The paper: the d components with the highest Hopkins index.
    Top,
    /// Every component whose Hopkins index reaches `hopkins_min` (Fig. 5's own level of
    /// clustering tendency), and at least the d highest (see the module documentation).
    #[default]
    Clustered,
}

impl std::str::FromStr for SplitComponents {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        match s {
            "top" | "paper" => Ok(SplitComponents::Top),
            "clustered" => Ok(SplitComponents::Clustered),
            _ => Err(format!("unknown split components `{s}` (clustered | top)")),
        }
    }
}

/// The components a node with per-component Hopkins indices `hopkins` is split on, ascending:
/// by `rule`, the `d` highest (ties: the lower component first), or all those reaching
/// `hopkins_min` if they are more.
pub fn split_components(hopkins: &[f64], d: usize, rule: SplitComponents, hopkins_min: f64) -> Vec<usize> {
    let mut order: Vec<usize> = (0..hopkins.len()).collect();
    order.sort_by(|&a, &b| hopkins[b].total_cmp(&hopkins[a]).then(a.cmp(&b)));
    let take = match rule {
        SplitComponents::Top => d,
        SplitComponents::Clustered => hopkins.iter().filter(|&&h| h >= hopkins_min).count().max(d),
    };
    let mut dims: Vec<usize> = order.into_iter().take(take).collect();
    dims.sort_unstable();
    dims
}

/// A centroid on all components (only `dims` are filled).
#[derive(Clone, Debug)]
pub(crate) struct Centroid(OwnedSteps);

impl Centroid {
    /// The centroid of the step vectors `steps` (one `[f64; 3]` per component).
    pub fn from_steps(steps: &[[f64; 3]]) -> Self {
        Centroid(OwnedSteps::from_steps(steps))
    }

    /// Mean step vectors of `members` on `dims` (zeros elsewhere).
    fn mean_of(set: &StepSet, members: &[usize], dims: &[usize]) -> Self {
        let mut acc = vec![[0.0f64; 3]; set.components()];
        for &i in members {
            for &k in dims {
                let s = set.step(i, k);
                for c in 0..3 {
                    acc[k][c] += f64::from(s[c]);
                }
            }
        }
        let n = members.len().max(1) as f64;
        for a in &mut acc {
            a.iter_mut().for_each(|v| *v /= n);
        }
        Centroid::from_steps(&acc)
    }

    pub fn distance(&self, metric: Metric, dims: &[usize], set: &StepSet, i: usize) -> f32 {
        metric.distance_on(dims, set.view(i), self.0.view())
    }
}

/// The result of a 2-means split.
#[derive(Clone, Debug, PartialEq)]
pub struct TwoMeans {
    /// Members (as given) assigned to the first centroid.
    pub left: Vec<usize>,
    /// Members assigned to the second centroid.
    pub right: Vec<usize>,
    /// Sum of member-to-centroid distances.
    pub cost: f64,
    /// Lloyd iterations of the final run.
    pub iterations: usize,
}

/// Splits `members` of `set` in two with k-means (k = 2) on the components `dims` and the
/// metric; deterministic in `seed`. `Ok(None)` when fewer than two members are given or when no
/// split with two non-empty sides exists (e.g. all members identical on `dims`); an error when
/// a member or a component is not in `set`, or `dims` is empty.
pub fn two_means(
    set: &StepSet,
    members: &[usize],
    dims: &[usize],
    params: &TwoMeansParams,
    seed: u64,
) -> Result<Option<TwoMeans>> {
    if dims.is_empty() {
        return Err(Error::param("dims", "at least one component is needed"));
    }
    if let Some(d) = dims.iter().find(|&&d| d >= set.components()) {
        return Err(Error::param("dims", format!("component {d} is not one of the set's {}", set.components())));
    }
    if let Some(m) = members.iter().find(|&&m| m >= set.len()) {
        return Err(Error::param("members", format!("trajectory {m} is not one of the set's {}", set.len())));
    }
    Ok(two_means_checked(set, members, dims, params, seed))
}

/// [`two_means`] on inputs known to be in range (CLUSTERTRAJ's own calls).
pub(crate) fn two_means_checked(
    set: &StepSet,
    members: &[usize],
    dims: &[usize],
    params: &TwoMeansParams,
    seed: u64,
) -> Option<TwoMeans> {
    let TwoMeansParams { metric, precluster_fraction, iterations } = *params;
    let n = members.len();
    if n < 2 {
        return None;
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let pre_n = ((n as f64 * precluster_fraction).ceil() as usize).clamp(2.min(n), n).max(WHOLE_NODE.min(n));
    let pre: Vec<usize> = sample(&mut rng, n, pre_n).into_iter().map(|i| members[i]).collect();
    let mut best: Option<(f64, [Centroid; 2])> = None;
    for _ in 0..if n <= WHOLE_NODE { PRE_STARTS } else { SAMPLED_STARTS } {
        let s = sample(&mut rng, pre.len(), 2);
        let init = [Centroid::mean_of(set, &[pre[s.index(0)]], dims), Centroid::mean_of(set, &[pre[s.index(1)]], dims)];
        if let Some(r) = lloyd(set, &pre, dims, metric, init, iterations) {
            if best.as_ref().is_none_or(|(c, _)| r.0 < *c) {
                best = Some((r.0, r.1));
            }
        }
    }
    let (_, init) = best?;
    let (cost, cents, left, right, iters) = lloyd_full(set, members, dims, metric, init, iterations)?;
    let _ = cents;
    Some(TwoMeans { left, right, cost, iterations: iters })
}

type Split = (f64, [Centroid; 2], Vec<usize>, Vec<usize>, usize);

fn lloyd(
    set: &StepSet,
    members: &[usize],
    dims: &[usize],
    metric: Metric,
    init: [Centroid; 2],
    iterations: usize,
) -> Option<(f64, [Centroid; 2])> {
    lloyd_full(set, members, dims, metric, init, iterations).map(|(c, cents, ..)| (c, cents))
}

fn lloyd_full(
    set: &StepSet,
    members: &[usize],
    dims: &[usize],
    metric: Metric,
    mut cents: [Centroid; 2],
    iterations: usize,
) -> Option<Split> {
    let mut assign: Vec<bool> = Vec::new();
    for it in 1..=iterations {
        let next: Vec<(bool, f64)> = members
            .par_iter()
            .map(|&i| {
                let a = cents[0].distance(metric, dims, set, i);
                let b = cents[1].distance(metric, dims, set, i);
                if b < a {
                    (true, f64::from(b))
                } else {
                    (false, f64::from(a))
                }
            })
            .collect();
        let new_assign: Vec<bool> = next.iter().map(|x| x.0).collect();
        let cost: f64 = next.iter().map(|x| x.1).sum();
        let (left, right): (Vec<usize>, Vec<usize>) = {
            let mut l = Vec::new();
            let mut r = Vec::new();
            for (&m, &side) in members.iter().zip(&new_assign) {
                if side {
                    r.push(m)
                } else {
                    l.push(m)
                }
            }
            (l, r)
        };
        if left.is_empty() || right.is_empty() {
            return None;
        }
        let converged = new_assign == assign;
        assign = new_assign;
        if converged || it == iterations {
            return Some((cost, cents, left, right, it));
        }
        cents = [Centroid::mean_of(set, &left, dims), Centroid::mean_of(set, &right, dims)];
    }
    unreachable!("the loop returns on its last iteration")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn set_of(dirs: &[[f64; 3]]) -> StepSet {
        let mut s = StepSet::with_components(4);
        for d in dirs {
            s.push(&[*d; 4]);
        }
        s
    }

    #[test]
    fn splits_two_directions() {
        let mut dirs = Vec::new();
        for i in 0..20 {
            let e = 0.01 * i as f64;
            dirs.push([1.0, e, 0.0]);
            dirs.push([-e, 1.0, 0.0]);
        }
        let set = set_of(&dirs);
        let members: Vec<usize> = (0..40).collect();
        let p = TwoMeansParams::new(Metric::Angle, 0.1, 50).unwrap();
        let r = two_means(&set, &members, &[0, 2], &p, 7).unwrap().unwrap();
        assert_eq!(r.left.len(), 20);
        let side = |i: usize| r.left.contains(&i);
        assert!((0..40).all(|i| side(i) == side(i % 2)));
        assert_ne!(side(0), side(1));
    }

    #[test]
    fn split_components_are_the_top_d_or_every_clustered_one() {
        let h = [0.9, 0.4, 0.7, 0.55, 0.5, 0.3];
        assert_eq!(split_components(&h, 2, SplitComponents::Top, 0.5), vec![0, 2]);
        assert_eq!(split_components(&h, 2, SplitComponents::Clustered, 0.5), vec![0, 2, 3, 4]);
        // Never fewer than d: the d highest when fewer components reach the level.
        assert_eq!(split_components(&h, 5, SplitComponents::Clustered, 0.5), vec![0, 1, 2, 3, 4]);
        assert_eq!("top".parse::<SplitComponents>().unwrap(), SplitComponents::Top);
        assert!("all".parse::<SplitComponents>().is_err());
    }

    /// A node below [`WHOLE_NODE`] is pre-clustered whole: every seed finds the same split.
    #[test]
    fn a_small_node_gets_the_same_split_from_every_seed() {
        let mut dirs = Vec::new();
        for i in 0..60 {
            let e = 0.004 * (i % 7) as f64;
            dirs.push(if i % 3 == 0 { [1.0, 0.3 + e, 0.0] } else { [1.0, -0.3 - e, 0.1] });
        }
        let set = set_of(&dirs);
        let members: Vec<usize> = (0..60).collect();
        let sides = |seed| {
            let p = TwoMeansParams::new(Metric::Angle, 0.1, 50).unwrap();
            let r = two_means(&set, &members, &[0, 1, 2, 3], &p, seed).unwrap().unwrap();
            let mut l = r.left.clone();
            if l.contains(&0) {
                l = r.right;
            }
            l
        };
        let first = sides(0);
        assert_eq!(first, (0..60).filter(|i| i % 3 != 0).collect::<Vec<_>>());
        assert!((1..20).all(|s| sides(s) == first));
    }

    #[test]
    fn identical_members_cannot_be_split() {
        let set = set_of(&[[1.0, 0.0, 0.0]; 10]);
        let members: Vec<usize> = (0..10).collect();
        let p = TwoMeansParams::new(Metric::Angle, 0.1, 50).unwrap();
        assert!(two_means(&set, &members, &[0], &p, 1).unwrap().is_none());
    }

    #[test]
    fn out_of_range_input_is_an_error_not_a_panic() {
        let set = set_of(&[[1.0, 0.0, 0.0]; 10]);
        let p = TwoMeansParams::new(Metric::Angle, 0.1, 50).unwrap();
        let members: Vec<usize> = (0..10).collect();
        assert!(two_means(&set, &members, &[99], &p, 1).is_err());
        assert!(two_means(&set, &members, &[], &p, 1).is_err());
        assert!(two_means(&set, &[0, 10], &[0], &p, 1).is_err());
        assert!(TwoMeansParams::new(Metric::Angle, 0.0, 50).is_err());
        assert!(TwoMeansParams::new(Metric::Angle, 0.1, 0).is_err());
    }
}
