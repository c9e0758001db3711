//! Eq. 12: outlier detection, and how far above the mean an outlier lies.
//!
//! **Which cut-off** ([`OutlierRule`]). The paper flags a trajectory more than 2 standard
//! deviations from the mean ([`OutlierRule::Sigma`]), at every node of the tree. Even where no
//! trajectory is a tracking error, 2 sigma is exceeded by a share of any set (2.3% of a normal
//! one, more of the right-skewed mean distances), and the test runs again at every level of the
//! tree: the share called outliers grows with the depth of the tree, and so with the number of
//! people. Measured: 10-16% of the simulator's Reaching called outliers at 4-16 subjects, where
//! 1.9% of the movements have a tracking glitch; 11% of the four shared people
//! (`cargo run --release -p howmodels-cli --example stability`, docs/mocap.md).
//!
//! The default, [`OutlierRule::Chauvenet`], is Chauvenet's criterion applied to the whole set
//! clustered: a trajectory is an outlier when it lies so far above the mean that, if the values
//! were normal, fewer than half a trajectory of all N would lie there: more than
//! `z_N = Phi^-1(1 - 1 / (2N))` standard deviations (and never fewer than `outlier_sigma`, the
//! paper's 2; `z_N` passes 2 at N = 22). Why this is stable in n: the nodes of one depth of the
//! tree partition the set, so in data without outliers each depth expects at most half a false
//! outlier in all, and the tree at most half its depth: a count that grows with the logarithm of
//! the number of clusters, not with n, and a share that falls as n grows. A tracking error lies
//! far beyond either cut-off. Measured with it: 1.2-4.4% of the simulator's Reaching at 4-16
//! subjects, catching 47 of its 61 glitched movements (the paper's 2 sigma: 45), and 1.2-5.0% of
//! every subset of the shared people (3.1% of all four). The 1/2 is Chauvenet's (1863); nothing
//! here was chosen on the data.

use serde::{Deserialize, Serialize};

use super::cohesion::{
    extend_rows, mean_distances, reference_sample, row_sums, sampled_cohesion, Cohesion, RowSums, Sampling,
};
use crate::metric::Metric;
use crate::trajectory::StepSet;

/// Eq. 12, read as in `notes/paper-readings.md`: `x_k` is trajectory k's mean distance to the
/// other members (the row mean of eq. 11's distance matrix, "the mean distances within a cluster
/// computed by (11) are used"), and k is an outlier when `x_k` lies more than `sigma` standard
/// deviations *above* the mean of those values. (A component-wise two-sided 2-sigma test over ~99
/// step components would flag most trajectories of any data set; and being unusually *close* to
/// everyone is no tracking error.) Returns the positions in `x` of the outliers, ascending.
///
/// Sets smaller than `min_n` are not tested: a standard deviation of a handful of values says
/// nothing. A set without spread (`sigma = 0`) has no outliers.
pub fn outliers(x: &[f64], sigma: f64, min_n: usize) -> Vec<usize> {
    let n = x.len();
    if n < min_n.max(3) {
        return Vec::new();
    }
    let mean = x.iter().sum::<f64>() / n as f64;
    let sd = (x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n as f64).sqrt();
    if sd <= 1e-12 {
        return Vec::new();
    }
    (0..n).filter(|&k| (x[k] - mean) / sd > sigma).collect()
}

/// How far above the mean (in standard deviations) a trajectory is an outlier (module
/// documentation).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum OutlierRule {
    /// The paper: `outlier_sigma` (2) at every node.
    Sigma,
    /// Chauvenet's criterion on the whole set of N trajectories: `Phi^-1(1 - 1 / (2N))`, at
    /// least `outlier_sigma`.
    #[default]
    Chauvenet,
}

impl std::str::FromStr for OutlierRule {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        match s {
            "sigma" | "paper" => Ok(OutlierRule::Sigma),
            "chauvenet" => Ok(OutlierRule::Chauvenet),
            _ => Err(format!("unknown outlier rule `{s}` (chauvenet | sigma)")),
        }
    }
}

/// The cut-off of eq. 12 in standard deviations above the mean, for a tree of `total`
/// trajectories (module documentation).
pub(crate) fn sigma(p: &super::ClusterParams, total: usize) -> f64 {
    match p.outlier_rule {
        OutlierRule::Sigma => p.outlier_sigma,
        OutlierRule::Chauvenet => p.outlier_sigma.max(crate::stats::normal_quantile(1.0 - 0.5 / total.max(1) as f64)),
    }
}

/// Eq. 12's test: more than `sigma` standard deviations above the mean, in sets of at least
/// `min_n`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct OutlierTest {
    pub sigma: f64,
    pub min_n: usize,
}

/// The result of [`scan`]: eq. 12's outliers and eq. 11's statistics of the whole input.
#[derive(Clone, Debug)]
pub struct Scan {
    /// Positions (in the input) of the outliers, ascending.
    pub outliers: Vec<usize>,
    /// Every member's mean distance to the others, x_k (exact, or estimated).
    pub x: Vec<f64>,
    /// Eq. 11 of the whole input.
    pub cohesion: Cohesion,
    /// Rows whose estimate was refined with every reference (0 when exact).
    pub refined: usize,
}

/// Eq. 11 and eq. 12 over `members`: exact up to `exact_limit` members (every pair once), above
/// it by sequential sampling.
///
/// Sampling: the eq. 12 decision needs each x_k only precisely enough to tell on which side of
/// `mean + sigma sd` it lies. Every x_k is first estimated from a quarter of the `refs` seeded
/// reference members (at least 16); the mean and the standard deviation of the row means are
/// taken over all n estimates, the sd with the estimates' own sampling variance subtracted
/// (`var(x) = var(x_hat) - mean(se_k^2)`, so it estimates the sd of the exact row means rather
/// than inflating it); the members whose estimate lies within three of its standard errors of
/// the threshold are then re-estimated from all `refs` references and decided on that. The
/// others are decided with an error probability of about 0.1 % each, as sure as the full
/// sample would decide the borderline ones; the work drops from `n refs` distances to about
/// `n refs / 4` plus the borderline rows. Where the spread of the row means is smaller than
/// the estimates' noise (so the threshold itself is uncertain), every row gets all `refs`.
pub(crate) fn scan(
    set: &StepSet,
    members: &[usize],
    metric: Metric,
    sampling: Sampling,
    test: OutlierTest,
    seed: u64,
) -> Scan {
    let OutlierTest { sigma, min_n } = test;
    let (exact_limit, refs) = (sampling.exact_limit(), sampling.refs());
    let n = members.len();
    if n <= exact_limit || n < 2 {
        let (x, cohesion) = mean_distances(set, members, metric, sampling, seed);
        return Scan { outliers: outliers(&x, sigma, min_n), x, cohesion, refined: 0 };
    }
    let all = reference_sample(n, refs, seed);
    let first = (refs / 4).max(16).min(all.len());
    let rows: Vec<usize> = (0..n).collect();
    let (mut sums, cols) = row_sums(set, members, metric, &rows, &all[..first]);
    let cohesion = sampled_cohesion(&cols, n);
    let (mut mean, mut sd, noise) = spread(&sums);
    let mut refined = 0;
    if sd * sd < noise && first < all.len() {
        // The row means hardly differ compared with the noise of their estimates (e.g. two
        // equally tight families: everyone is as far from the node on average): the spread is
        // not known well enough to place the threshold. Every row gets the full sample.
        extend_rows(set, members, metric, &rows, &mut sums, &all[first..]);
        (mean, sd, _) = spread(&sums);
        refined = n;
    }
    if n < min_n.max(3) || sd <= 1e-12 {
        return Scan { outliers: Vec::new(), x: sums.iter().map(RowSums::mean).collect(), cohesion, refined };
    }
    let threshold = mean + sigma * sd;
    if refined == 0 {
        let borderline: Vec<usize> =
            (0..n).filter(|&k| (sums[k].mean() - threshold).abs() < 3.0 * sums[k].variance_of_mean().sqrt()).collect();
        extend_rows(set, members, metric, &borderline, &mut sums, &all[first..]);
        refined = borderline.len();
    }
    let x: Vec<f64> = sums.iter().map(RowSums::mean).collect();
    let out = (0..n).filter(|&k| x[k] > threshold).collect();
    Scan { outliers: out, x, cohesion, refined }
}

/// The mean and the standard deviation of the estimated row means, the variance with the
/// estimates' own mean squared standard error (returned third) subtracted.
fn spread(sums: &[RowSums]) -> (f64, f64, f64) {
    let n = sums.len() as f64;
    let x: Vec<f64> = sums.iter().map(RowSums::mean).collect();
    let mean = x.iter().sum::<f64>() / n;
    let raw_var = x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n;
    let noise = sums.iter().map(RowSums::variance_of_mean).sum::<f64>() / n;
    (mean, (raw_var - noise).max(0.0).sqrt(), noise)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Four noisy families (two of them only a few) with glitches: a lopsided set with real
    /// outliers, as at a deep node.
    fn families_set() -> StepSet {
        use crate::eval::families::{families, Family};
        let (mut segs, _) = families(&[Family::Straight, Family::CurvedLeft], 300, 30, 3);
        segs.extend(families(&[Family::Up], 40, 0, 4).0);
        let p = crate::Preprocess::default();
        let trajs: Vec<Vec<[f64; 3]>> = segs.iter().map(|s| p.apply(s).unwrap()).collect();
        StepSet::from_trajectories(trajs.iter().map(|t| &t[..]), 99)
    }

    #[test]
    fn sequential_sampling_decides_as_the_exact_rows_do() {
        let set = families_set();
        let members: Vec<usize> = (0..set.len()).collect();
        let test = OutlierTest { sigma: 2.0, min_n: 10 };
        let exact = scan(&set, &members, Metric::Angle, Sampling::new(usize::MAX, 256).unwrap(), test, 1);
        assert_eq!(exact.refined, 0);
        assert!(exact.outliers.len() >= 30, "{} outliers", exact.outliers.len());
        for seed in 0..3 {
            let s = scan(&set, &members, Metric::Angle, Sampling::new(100, 256).unwrap(), test, seed);
            // Only the rows near the threshold got the full sample.
            assert!(s.refined > 0 && s.refined < members.len() / 2, "{} refined", s.refined);
            let missed = exact.outliers.iter().filter(|k| !s.outliers.contains(k)).count();
            let extra = s.outliers.iter().filter(|k| !exact.outliers.contains(k)).count();
            assert!(missed + extra <= 3, "seed {seed}: {missed} missed, {extra} extra of {}", exact.outliers.len());
            assert!(
                (s.cohesion.value - exact.cohesion.value).abs() <= s.cohesion.error.max(1e-3),
                "{:?} vs {:?}",
                s.cohesion,
                exact.cohesion
            );
            assert!(s.cohesion.error > 0.0);
        }
    }

    #[test]
    fn chauvenets_cut_off_grows_with_the_set_from_the_papers_two_sigma() {
        let p = crate::ClusterParams::default();
        assert_eq!(p.outlier_rule(), OutlierRule::Chauvenet);
        assert_eq!(sigma(&p, 10), 2.0);
        assert!(sigma(&p, 21) == 2.0 && sigma(&p, 22) > 2.0);
        assert!((sigma(&p, 160) - 2.734).abs() < 1e-3, "{}", sigma(&p, 160));
        assert!((sigma(&p, 100_000) - 4.417).abs() < 1e-3, "{}", sigma(&p, 100_000));
        let paper = crate::ClusterParams::paper();
        assert_eq!((paper.outlier_rule(), sigma(&paper, 100_000)), (OutlierRule::Sigma, 2.0));
        assert_eq!("sigma".parse::<OutlierRule>().unwrap(), OutlierRule::Sigma);
        assert!("mad".parse::<OutlierRule>().is_err());
    }

    #[test]
    fn flags_only_the_far_one() {
        let mut x = vec![0.1, 0.11, 0.09, 0.1, 0.12, 0.1, 0.08, 0.1, 0.11, 0.1];
        x.push(0.6);
        assert_eq!(outliers(&x, 2.0, 10), vec![10]);
    }

    #[test]
    fn unusually_close_is_no_outlier() {
        let mut x = vec![0.5; 20];
        x[3] = 0.0;
        assert!(outliers(&x, 2.0, 10).is_empty());
    }

    #[test]
    fn small_or_flat_sets_have_none() {
        assert!(outliers(&[0.1, 0.9, 0.1], 2.0, 10).is_empty());
        assert!(outliers(&[0.3; 50], 2.0, 10).is_empty());
    }
}
