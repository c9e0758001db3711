//! When CLUSTERTRAJ stops splitting (Fig. 5 step 5): the paper's rule, the default that holds
//! on real recordings of people, and a statistical split test.
//!
//! **The paper's rule** ([`StopRule::Paper`]): a node is a leaf when its cohesion (eq. 11) is
//! below `thr` = 0.15, or every Hopkins index is below 0.5, or it has fewer than 6 trajectories.
//! `thr` is an absolute angle distance, so it is in the units of the paper's data: roughly three
//! times the spread of one movement's closest repetitions there (the median distance of a
//! trajectory to its 5 nearest neighbours is 0.042 in this project's simulated families). Real
//! recordings of several people spread more: 0.114 on the shared UE-ADL recordings of four
//! people, and one movement by twelve people has a cohesion of 0.2-0.35 (issue 11), so the
//! absolute 0.15 keeps splitting until the size limit ends it; the Hopkins indices of 3-D step
//! vectors are high whenever people differ at all, so that stop never fires.
//!
//! **The default** ([`StopRule::Relative`]): Fig. 5 with the threshold in the units of the data,
//! `relative_threshold` (0.4) times the cohesion of the root, and never below `relative_floor`
//! (0.12). Why this is right: the cohesion of one movement class and of the whole set grow
//! together with everything that spreads the recordings (more people, other marker sets,
//! tracking noise), so their ratio, not an absolute angle, says whether a node is still a
//! mixture of movements. 0.4 is the paper's own rule expressed in its data's units (the
//! simulator's Reaching root has cohesion 0.355, so 0.4 of it is 0.142, about the paper's 0.15),
//! and on UE-ADL it holds out better than choosing 0.3 / 0.4 / 0.5 on each fold's training
//! people (the folds chose 0.3 three times and 0.5 once; README, "Real motion capture"). On four
//! people the relative threshold is about the paper's (root cohesion 0.385, so 0.4 of it is
//! 0.154); they part where the recordings spread more, as the twelve people of issue 11 do.
//!
//! The floor is there because two similar families have a small root cohesion, and the ratio
//! alone would then split one family's noise (`tests/clustering.rs`, pairs of families: a floor
//! of 0.08 or less splits them). It is not the paper's 0.15 because that is too close to what
//! two merged families give: on every simulated set of the tests (the kitchen's Reaching for
//! seeds 0-7, the four synthetic families for seeds 1-5, the pairs for seeds 2-5) the leaves of
//! the recovered trees have a cohesion of at most 0.098 (one family) and the nodes split into
//! them at least 0.144 (two families: the kitchen's seed 5 joins its cupboard and left-hand
//! silverware reaches there, ARI 0.935, with a floor of 0.15). 0.12 is the middle of that gap.
//! Measured with floors 0.15 / 0.12 / 0.10 / 0.08: Reaching ARI 1.000 for all eight seeds from
//! 0.12 down; the pairs fail at 0.08; the UE-ADL folds are the same at every floor (their
//! thresholds are above it). The root's cohesion is stored in the model (the root node), so the
//! threshold used can be read back.
//!
//! **What counts as a cluster grows with the data set, not with the people in it**
//! ([`ClusterParams::min_cluster_share`](super::ClusterParams), 5%; issue 22). The extended
//! Hopkins index (eq. 8-9) takes the k nearest neighbours of each sample point, so a group of
//! fewer than about k members does not count as a cluster (Fig. 3(d), the small-clusters
//! problem). With the index's own k = 10 at every node, the smallest group it sees is 10
//! movements whatever the size of the set. That made the cluster count grow with the number of
//! people: one person's repetitions of one movement are a tight group (5 on UE-ADL), so with
//! one person the classes themselves (5 movements each) were too small to be seen (3 clusters
//! for 8 classes), and with more people groups of two or three people of one class became
//! large enough to be seen and split off, until each was as tight as the cohesion threshold
//! wants (3, 6, 7, 8 clusters for 1, 2, 3, 4 of the shared people; 14 for twelve other people,
//! issue 22). Now the neighbours span a share of *all* trajectories clustered, at every node:
//! `k = 0.05 N` (N = 40: k = 2; N = 160: k = 8; larger N: k = 10 on a subsample in which the share
//! holds k, [`node_hopkins`]). More people of the same classes make each class the same share
//! of the data and each person a smaller one, so what the index sees as a cluster does not
//! change with the number of people: the 15 subsets of 1-4 shared people give 6-9 clusters
//! for their 8 classes, and the simulator 4-5 for its 5 families at 4, 8 and 16 subjects
//! (`cargo run --release -p howmodels-cli --example stability`, docs/mocap.md). It also costs
//! less: a large node's index runs on a subsample of `200 n / N` members.
//!
//! Which data chose 5%: of the shares tried (0.05, 0.075 and 0.1, and 0 for the index's own k)
//! on the 15 subsets of the shared people and on the simulator, 5% is the only one with every
//! subset within a factor 1.5 of its classes (at 7.5% and 10% single people give 5 clusters);
//! the simulator is the same at all of them. The held-out folds were not used to choose it
//! (docs/mocap.md gives them).
//!
//! **The split test** ([`StopRule::Separation`], an option): the paper's rule, and a split only
//! where the two halves 2-means finds differ beyond what a group *without* structure but with
//! the node's own variability gives (the logic of SigClust, Liu, Hayes, Nobel and Marron, JASA
//! 2008, on d_tau):
//!
//! 1. the split's **separation** is `s = 1 - (W_left + W_right) / (2 B)`, with `W` the mean
//!    d_tau between two members of the same half and `B` the mean d_tau between the halves, on
//!    all components ([`separation`]): 0 when the halves are as far from each other as from
//!    themselves, 1 when each half is a point; it has no units;
//! 2. the **reference** is a Gaussian with the node's mean and covariance of the step vectors
//!    (random Gaussian combinations of the centred members: no covariance matrix, and its rank),
//!    split by the same 2-means on the same components; 2-means always finds *some* separation
//!    in one Gaussian blob, and the reference says how much;
//! 3. the split is made when `s` exceeds the references' mean by `sigmas` of their standard
//!    deviations and by the share `min_gain` of their mean.
//!
//! Measured on UE-ADL it is too conservative to be the default: the covariance of a node that
//! still mixes several movements contains their differences, so its Gaussian splits almost as
//! well as the node (root: s = 0.30-0.33 against 0.26-0.28), and with a single poor 2-means
//! split below it a fold ends with 1-4 clusters. Both sides are estimated on at most
//! `max_points` members (a seeded sample), so the test costs the same at any node size.

use rand::seq::index::sample;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use serde::{Deserialize, Serialize};

use super::two_means::{two_means_checked, TwoMeansParams};
use crate::error::{Error, Result};
use crate::metric::Metric;
use crate::seed::mix;
use crate::trajectory::{Point, StepSet};

/// Which rule ends the recursion of CLUSTERTRAJ.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum StopRule {
    /// Fig. 5 as printed: cohesion below the threshold, or every Hopkins index below
    /// `hopkins_min`, or too few trajectories.
    Paper,
    /// Fig. 5 with the cohesion threshold in the units of the data: `relative_threshold` times
    /// the root's cohesion (see the module documentation).
    #[default]
    Relative,
    /// Split only where the halves are separated beyond a structureless reference with the
    /// node's own variability (see the module documentation); also too few trajectories, or
    /// every Hopkins index below `hopkins_min`, or cohesion below the paper's threshold.
    Separation,
}

impl std::str::FromStr for StopRule {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        match s {
            "paper" => Ok(StopRule::Paper),
            "relative" => Ok(StopRule::Relative),
            "separation" => Ok(StopRule::Separation),
            _ => Err(format!("unknown stop rule `{s}` (relative | paper | separation)")),
        }
    }
}

/// Parameters of [`StopRule::Separation`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct SeparationParams {
    /// Reference draws (structureless groups) per node.
    pub references: usize,
    /// The separation must exceed the references' mean by this many of their standard deviations.
    pub sigmas: f64,
    /// ... and by this share of their mean (an effect size).
    pub min_gain: f64,
    /// Members (of the node, and of each reference) the separation is estimated on.
    pub max_points: usize,
}

impl Default for SeparationParams {
    fn default() -> Self {
        SeparationParams { references: 10, sigmas: 0.0, min_gain: 0.0, max_points: 200 }
    }
}

impl SeparationParams {
    /// Checks the ranges.
    pub fn validate(&self) -> Result<()> {
        if self.references < 2 {
            return Err(Error::param("separation.references", "at least 2 are needed for a spread"));
        }
        if !(self.sigmas.is_finite() && self.sigmas >= 0.0) {
            return Err(Error::param("separation.sigmas", format!("{} must be a finite number >= 0", self.sigmas)));
        }
        if !(self.min_gain.is_finite() && self.min_gain >= 0.0) {
            return Err(Error::param("separation.min_gain", format!("{} must be a finite number >= 0", self.min_gain)));
        }
        if self.max_points < 6 {
            return Err(Error::param("separation.max_points", "must be at least 6"));
        }
        Ok(())
    }
}

/// The default [`ClusterParams::min_cluster_share`](super::ClusterParams): a cluster the
/// Hopkins index is to see holds at least 5% of all trajectories (module documentation).
pub const MIN_CLUSTER_SHARE: f64 = 0.05;

/// The Hopkins parameters of a node of `n` of the `total` trajectories clustered: with
/// `min_cluster_share` s > 0, a cluster of `s * total` members is what the `k` nearest
/// neighbours of the extended index (eq. 8-9) span. Up to the index's own `k` (10) neighbours
/// that is `k = s * total` on the whole node (at least 1); beyond, the node is subsampled to
/// `n * k / (s * total)` members, in which such a cluster holds `k` (so the index costs no more
/// than with its own `k`, and less on a large node). With s = 0, the index's own parameters.
pub(crate) fn node_hopkins(p: &super::ClusterParams, total: usize, n: usize) -> crate::hopkins::HopkinsParams {
    let h = p.hopkins.clone();
    let target = p.min_cluster_share * total as f64;
    if target <= 0.0 {
        return h;
    }
    if target <= h.k as f64 {
        return crate::hopkins::HopkinsParams { k: (target.round() as usize).max(1), ..h };
    }
    let sub = ((n as f64 * h.k as f64 / target).ceil() as usize).max(2);
    crate::hopkins::HopkinsParams { max_points: sub.min(h.max_points), ..h }
}

/// The cohesion below which a node is a leaf, given the root's cohesion: the paper's absolute
/// `threshold`, or with [`StopRule::Relative`] `max(relative_threshold * root_cohesion, relative_floor)`.
pub(crate) fn cohesion_threshold(p: &super::ClusterParams, root_cohesion: f64) -> f64 {
    match p.stop {
        // Never below the floor: with few, similar groups (a small root cohesion) the ratio
        // alone would split one group's noise.
        StopRule::Relative => (p.relative_threshold * root_cohesion).max(p.relative_floor),
        StopRule::Paper | StopRule::Separation => p.threshold,
    }
}

/// The outcome of the separation test at one node, stored in the model.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SplitTest {
    /// Separation of the node's 2-means split.
    pub separation: f64,
    /// Mean separation of the structureless references.
    pub reference_mean: f64,
    /// Standard deviation of the references' separations.
    pub reference_sd: f64,
    /// Whether the split was made.
    pub accepted: bool,
}

/// The separation `1 - (W_a + W_b) / (2 B)` of two groups (positions into `set`); a group of
/// one member has no within distance and the other's stands for both. 0 when a side is empty
/// or `B` is 0. Never NaN.
pub fn separation(set: &StepSet, a: &[usize], b: &[usize], metric: Metric) -> f64 {
    let d = |i: usize, j: usize| f64::from(metric.distance(set.view(i), set.view(j)));
    let within = |g: &[usize]| -> Option<f64> {
        if g.len() < 2 {
            return None;
        }
        let mut s = 0.0;
        for (k, &i) in g.iter().enumerate() {
            for &j in &g[k + 1..] {
                s += d(i, j);
            }
        }
        Some(s / (g.len() * (g.len() - 1) / 2) as f64)
    };
    if a.is_empty() || b.is_empty() {
        return 0.0;
    }
    let mut cross = 0.0;
    for &i in a {
        for &j in b {
            cross += d(i, j);
        }
    }
    let cross = cross / (a.len() * b.len()) as f64;
    let w = match (within(a), within(b)) {
        (Some(x), Some(y)) => (x + y) / 2.0,
        (Some(x), None) | (None, Some(x)) => x,
        (None, None) => 0.0,
    };
    if cross <= 0.0 {
        return 0.0;
    }
    (1.0 - w / cross).clamp(-1.0, 1.0)
}

/// Everything 2-means needs besides the members.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Splitter<'a> {
    pub dims: &'a [usize],
    pub two_means: TwoMeansParams,
}

/// The separation test of a node whose 2-means split is `left` / `right` (see the module
/// documentation); `seed` fixes the sample and the references.
pub(crate) fn test_split(
    set: &StepSet,
    left: &[usize],
    right: &[usize],
    split: Splitter<'_>,
    p: &SeparationParams,
    seed: u64,
) -> SplitTest {
    let members: Vec<usize> = left.iter().chain(right).copied().collect();
    let n = members.len();
    let m = n.min(p.max_points);
    let mut rng = ChaCha8Rng::seed_from_u64(mix(seed, 1));
    let mut pick: Vec<usize> = sample(&mut rng, n, m).into_vec();
    pick.sort_unstable();
    // `members` is `left` followed by `right`: a position below `left.len()` is on the left.
    let (a, b): (Vec<usize>, Vec<usize>) = pick.iter().partition(|&&k| k < left.len());
    let (a, b): (Vec<usize>, Vec<usize>) =
        (a.iter().map(|&k| members[k]).collect(), b.iter().map(|&k| members[k]).collect());
    let s = separation(set, &a, &b, split.two_means.metric());
    let sample_members: Vec<usize> = pick.iter().map(|&k| members[k]).collect();
    let refs: Vec<f64> = (0..p.references as u64)
        .map(|r| {
            let reference = gaussian_reference(set, &sample_members, mix(seed, 10 + r));
            let all: Vec<usize> = (0..reference.len()).collect();
            match two_means_checked(&reference, &all, split.dims, &split.two_means, mix(seed, 1000 + r)) {
                Some(t) => separation(&reference, &t.left, &t.right, split.two_means.metric()),
                None => 0.0,
            }
        })
        .collect();
    let mean = refs.iter().sum::<f64>() / refs.len() as f64;
    let sd = (refs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (refs.len() - 1) as f64).sqrt();
    let accepted = s > mean + p.sigmas * sd && s > (1.0 + p.min_gain) * mean;
    SplitTest { separation: s, reference_mean: mean, reference_sd: sd, accepted }
}

/// A structureless group with the mean and covariance of `members`' step vectors: each
/// reference trajectory is `mean + sum_j g_j (x_j - mean) / sqrt(m - 1)` with independent
/// standard normal `g_j`, so its step vectors are Gaussian with exactly the members' sample
/// covariance (and its rank). As many references as members.
fn gaussian_reference(set: &StepSet, members: &[usize], seed: u64) -> StepSet {
    let c = set.components();
    let m = members.len();
    let rows: Vec<Vec<f64>> =
        members.iter().map(|&i| (0..c).flat_map(|k| set.step(i, k)).map(f64::from).collect()).collect();
    let mut mean = vec![0.0; 3 * c];
    for r in &rows {
        mean.iter_mut().zip(r).for_each(|(a, b)| *a += b);
    }
    mean.iter_mut().for_each(|a| *a /= m as f64);
    let scale = 1.0 / ((m.max(2) - 1) as f64).sqrt();
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut out = StepSet::with_components(c);
    out.reserve(m);
    let mut x = vec![0.0; 3 * c];
    for _ in 0..m {
        x.copy_from_slice(&mean);
        for r in &rows {
            let g: f64 = StandardNormal.sample(&mut rng);
            let g = g * scale;
            x.iter_mut().zip(r.iter().zip(&mean)).for_each(|(xi, (ri, mi))| *xi += g * (ri - mi));
        }
        let steps: Vec<Point> = x.chunks_exact(3).map(|v| [v[0], v[1], v[2]]).collect();
        out.push(&steps);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn set_of(dirs: &[[f64; 3]], comps: usize) -> StepSet {
        let mut s = StepSet::with_components(comps);
        for d in dirs {
            s.push(&vec![*d; comps]);
        }
        s
    }

    #[test]
    fn separation_is_zero_for_mixed_halves_and_near_one_for_far_points() {
        let dirs: Vec<[f64; 3]> = (0..20)
            .map(|i| if i % 2 == 0 { [1.0, 0.01 * i as f64, 0.0] } else { [0.0, 1.0, 0.01 * i as f64] })
            .collect();
        let set = set_of(&dirs, 4);
        let even: Vec<usize> = (0..20).step_by(2).collect();
        let odd: Vec<usize> = (1..20).step_by(2).collect();
        assert!(separation(&set, &even, &odd, Metric::Angle) > 0.8);
        let first: Vec<usize> = (0..10).collect();
        let second: Vec<usize> = (10..20).collect();
        assert!(separation(&set, &first, &second, Metric::Angle).abs() < 0.2);
        assert_eq!(separation(&set, &[], &second, Metric::Angle), 0.0);
        let same = set_of(&[[1.0, 0.0, 0.0]; 4], 4);
        assert_eq!(separation(&same, &[0, 1], &[2, 3], Metric::Angle), 0.0);
    }

    #[test]
    fn rule_names_parse() {
        assert_eq!("paper".parse::<StopRule>().unwrap(), StopRule::Paper);
        assert_eq!("separation".parse::<StopRule>().unwrap(), StopRule::Separation);
        assert_eq!("relative".parse::<StopRule>().unwrap(), StopRule::Relative);
        assert!("cohesion".parse::<StopRule>().is_err());
        assert!(SeparationParams { references: 1, ..SeparationParams::default() }.validate().is_err());
        assert!(SeparationParams { min_gain: f64::NAN, ..SeparationParams::default() }.validate().is_err());
    }

    /// The leaf threshold of each rule: the relative rule's share of the root's cohesion, never
    /// below its floor (and not the paper's 0.15); the paper's rule its absolute threshold.
    #[test]
    fn cohesion_threshold_is_a_share_of_the_root_above_the_floor() {
        let p = crate::ClusterParams::default();
        assert_eq!((p.relative_threshold(), p.relative_floor(), p.threshold()), (0.4, 0.12, 0.15));
        assert!((cohesion_threshold(&p, 0.5) - 0.2).abs() < 1e-12);
        assert!((cohesion_threshold(&p, 0.35) - 0.14).abs() < 1e-12);
        assert_eq!(cohesion_threshold(&p, 0.2), 0.12);
        let lower = p.to_builder().relative_floor(0.05).build().unwrap();
        assert!((cohesion_threshold(&lower, 0.2) - 0.08).abs() < 1e-12);
        let paper = crate::ClusterParams::paper();
        assert_eq!(cohesion_threshold(&paper, 0.5), 0.15);
        for bad in [-0.1, f64::NAN, f64::INFINITY] {
            let e = p.to_builder().relative_floor(bad).build().unwrap_err().to_string();
            assert!(e.contains("relative_floor"), "{e}");
        }
    }
}
