//! Eq. 11: cohesion, and the members' mean distances that eq. 12 tests.

use rand::seq::index::sample;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

use super::ClusterParams;
use crate::error::{Error, Result};
use crate::metric::Metric;
use crate::trajectory::StepSet;

/// How the statistics of a large set are estimated, checked: exact up to `exact_limit`
/// members, above it from `refs` sampled reference members (at least 2, so that the spread of
/// the per-reference means, and with it the error, is defined).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Sampling {
    exact_limit: usize,
    refs: usize,
}

impl Sampling {
    /// Checks `refs >= 2`.
    pub fn new(exact_limit: usize, refs: usize) -> Result<Self> {
        if refs < 2 {
            return Err(Error::param("sample_refs", format!("{refs} reference trajectories: at least 2 are needed")));
        }
        Ok(Sampling { exact_limit, refs })
    }

    /// Members up to which the statistics are exact.
    pub fn exact_limit(&self) -> usize {
        self.exact_limit
    }

    /// Reference members drawn above the limit.
    pub fn refs(&self) -> usize {
        self.refs
    }

    /// The sampling of checked clustering parameters.
    pub fn of(p: &ClusterParams) -> Self {
        Sampling { exact_limit: p.exact_limit, refs: p.sample_refs }
    }
}

/// An error unless every member is a trajectory of `set`.
pub(crate) fn check_members(set: &StepSet, members: &[usize]) -> Result<()> {
    match members.iter().find(|&&m| m >= set.len()) {
        Some(m) => Err(Error::param("members", format!("trajectory {m} is not one of the set's {}", set.len()))),
        None => Ok(()),
    }
}

/// The cohesion of a set and how exact it is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cohesion {
    /// Eq. 11: `c(T) = 1/n^2 sum_{i,j} d_tau(tau_i, tau_j)`.
    pub value: f64,
    /// 0 when computed exactly; otherwise three standard errors of the sampled estimate.
    pub error: f64,
}

/// Each member's mean distance to the other members (the row means of eq. 11's distance matrix,
/// `x_k = 1/(n-1) sum_{j != k} d_tau(tau_k, tau_j)`) and the cohesion of the set.
///
/// Up to `exact_limit` members every pair is computed once (in parallel, without an n x n
/// matrix: per-thread row-sum vectors are added up). Above it, `refs` reference members are drawn
/// (seeded) and `x_k` is the mean distance to them; each `x_k` is then within `0.5 / sqrt(refs)`
/// standard deviations, and the cohesion is the mean of the per-reference means, whose standard
/// error is measured from their spread.
/// An error when a member is not in `set`.
pub fn member_mean_distances(
    set: &StepSet,
    members: &[usize],
    metric: Metric,
    sampling: Sampling,
    seed: u64,
) -> Result<(Vec<f64>, Cohesion)> {
    check_members(set, members)?;
    Ok(mean_distances(set, members, metric, sampling, seed))
}

/// [`member_mean_distances`] on members known to be in `set`.
pub(crate) fn mean_distances(
    set: &StepSet,
    members: &[usize],
    metric: Metric,
    sampling: Sampling,
    seed: u64,
) -> (Vec<f64>, Cohesion) {
    let Sampling { exact_limit, refs } = sampling;
    let n = members.len();
    if n < 2 {
        return (vec![0.0; n], Cohesion { value: 0.0, error: 0.0 });
    }
    let dist = |a: usize, b: usize| f64::from(metric.distance(set.view(a), set.view(b)));
    if n <= exact_limit {
        let sums = (0..n)
            .into_par_iter()
            .fold(
                || vec![0.0f64; n],
                |mut acc, i| {
                    for j in i + 1..n {
                        let d = dist(members[i], members[j]);
                        acc[i] += d;
                        acc[j] += d;
                    }
                    acc
                },
            )
            .reduce(
                || vec![0.0f64; n],
                |mut a, b| {
                    a.iter_mut().zip(b).for_each(|(x, y)| *x += y);
                    a
                },
            );
        let total: f64 = sums.iter().sum();
        let x = sums.iter().map(|s| s / (n - 1) as f64).collect();
        return (x, Cohesion { value: total / (n * n) as f64, error: 0.0 });
    }
    let r = reference_sample(n, refs, seed);
    let (rows, cols) = row_sums(set, members, metric, &(0..n).collect::<Vec<_>>(), &r);
    let x = rows.iter().map(RowSums::mean).collect();
    (x, sampled_cohesion(&cols, n))
}

/// `refs` reference positions among `n` members, drawn without replacement (seeded), in the
/// order drawn: any prefix is itself a uniform sample.
pub(crate) fn reference_sample(n: usize, refs: usize, seed: u64) -> Vec<usize> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    sample(&mut rng, n, refs.min(n)).into_vec()
}

/// One member's distances to a set of reference members (itself excluded).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct RowSums {
    pub sum: f64,
    pub squares: f64,
    pub count: usize,
}

impl RowSums {
    /// The mean distance (the estimate of x_k).
    pub fn mean(&self) -> f64 {
        self.sum / self.count.max(1) as f64
    }

    /// The squared standard error of [`mean`](Self::mean) as an estimate of the row mean over
    /// all members (the references are a uniform sample of them).
    pub fn variance_of_mean(&self) -> f64 {
        if self.count < 2 {
            return 0.0;
        }
        let c = self.count as f64;
        let m = self.sum / c;
        ((self.squares / c - m * m).max(0.0) * c / (c - 1.0)) / c
    }

    fn add(&mut self, o: RowSums) {
        self.sum += o.sum;
        self.squares += o.squares;
        self.count += o.count;
    }
}

/// The distances of the members at positions `rows` to those at positions `refs`: per row its
/// [`RowSums`] (in `rows` order) and per reference the sum over the rows. Parallel, without
/// storing the `rows x refs` distances (each worker folds into its own column sums).
pub(crate) fn row_sums(
    set: &StepSet,
    members: &[usize],
    metric: Metric,
    rows: &[usize],
    refs: &[usize],
) -> (Vec<RowSums>, Vec<f64>) {
    let nr = refs.len();
    let (mut out, cols) = rows
        .par_iter()
        .enumerate()
        .fold(
            || (Vec::new(), vec![0.0f64; nr]),
            |(mut out, mut cols), (pos, &k)| {
                let a = set.view(members[k]);
                let mut r = RowSums::default();
                for (j, &rj) in refs.iter().enumerate() {
                    if rj != k {
                        let d = f64::from(metric.distance(a, set.view(members[rj])));
                        r.sum += d;
                        r.squares += d * d;
                        r.count += 1;
                        cols[j] += d;
                    }
                }
                out.push((pos, r));
                (out, cols)
            },
        )
        .reduce(
            || (Vec::new(), vec![0.0f64; nr]),
            |(mut oa, mut ca), (ob, cb)| {
                oa.extend(ob);
                ca.iter_mut().zip(cb).for_each(|(a, b)| *a += b);
                (oa, ca)
            },
        );
    out.sort_unstable_by_key(|(pos, _)| *pos);
    (out.into_iter().map(|(_, r)| r).collect(), cols)
}

/// Adds the distances to `refs` to the [`RowSums`] of the members at positions `rows`.
pub(crate) fn extend_rows(
    set: &StepSet,
    members: &[usize],
    metric: Metric,
    rows: &[usize],
    sums: &mut [RowSums],
    refs: &[usize],
) {
    let (more, _) = row_sums(set, members, metric, rows, refs);
    for (&k, m) in rows.iter().zip(more) {
        sums[k].add(m);
    }
}

/// Eq. 11 from the column sums of sampled references over all `n` members: the mean of the
/// per-reference means (independent draws), with three standard errors from their spread.
pub(crate) fn sampled_cohesion(col_sums: &[f64], n: usize) -> Cohesion {
    let cols: Vec<f64> = col_sums.iter().map(|s| s / (n - 1) as f64).collect();
    let mean = cols.iter().sum::<f64>() / cols.len() as f64;
    let var = cols.iter().map(|c| (c - mean).powi(2)).sum::<f64>() / (cols.len() - 1).max(1) as f64;
    let scale = (n - 1) as f64 / n as f64; // eq. 11 counts the zero diagonal
    Cohesion { value: mean * scale, error: 3.0 * (var / cols.len() as f64).sqrt() * scale }
}

/// Eq. 11 for the members of a set (exact up to the sampling's limit, sampled above); never
/// NaN. An error when a member is not in `set`.
pub fn cohesion(set: &StepSet, members: &[usize], metric: Metric, sampling: Sampling, seed: u64) -> Result<Cohesion> {
    Ok(member_mean_distances(set, members, metric, sampling, seed)?.1)
}
