//! Eq. 11: cohesion, and the members' mean distances that eq. 12 tests.

use rand::seq::index::sample;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

use crate::metric::Metric;
use crate::trajectory::StepSet;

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
pub fn member_mean_distances(
    set: &StepSet,
    members: &[usize],
    metric: Metric,
    exact_limit: usize,
    refs: usize,
    seed: u64,
) -> (Vec<f64>, Cohesion) {
    let n = members.len();
    if n < 2 {
        return (vec![0.0; n], Cohesion { value: 0.0, error: 0.0 });
    }
    let dist = |a: usize, b: usize| {
        f64::from(metric.distance(set.view(a), set.view(b)))
    };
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
            .reduce(|| vec![0.0f64; n], |mut a, b| {
                a.iter_mut().zip(b).for_each(|(x, y)| *x += y);
                a
            });
        let total: f64 = sums.iter().sum();
        let x = sums.iter().map(|s| s / (n - 1) as f64).collect();
        return (x, Cohesion { value: total / (n * n) as f64, error: 0.0 });
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let r: Vec<usize> = sample(&mut rng, n, refs.min(n)).into_vec();
    // Row means (x_k) and per-reference column sums in one pass, without storing the n x refs
    // distances: each worker folds its rows into its own column-sum vector.
    let nr = r.len();
    let (x, col_sums) = members
        .par_iter()
        .enumerate()
        .fold(
            || (Vec::new(), vec![0.0f64; nr]),
            |(mut xs, mut cols), (k, &mk)| {
                let (mut s, mut c) = (0.0, 0usize);
                for (j, &rj) in r.iter().enumerate() {
                    if rj != k {
                        let d = dist(mk, members[rj]);
                        s += d;
                        c += 1;
                        cols[j] += d;
                    }
                }
                xs.push((k, s / c.max(1) as f64));
                (xs, cols)
            },
        )
        .reduce(
            || (Vec::new(), vec![0.0f64; nr]),
            |(mut xa, mut ca), (xb, cb)| {
                xa.extend(xb);
                ca.iter_mut().zip(cb).for_each(|(a, b)| *a += b);
                (xa, ca)
            },
        );
    let mut xs = vec![0.0; n];
    for (k, v) in x {
        xs[k] = v;
    }
    // Per-reference column means: independent draws whose average estimates the cohesion.
    let cols: Vec<f64> = col_sums.iter().map(|s| s / (n - 1) as f64).collect();
    let mean = cols.iter().sum::<f64>() / cols.len() as f64;
    let var = cols.iter().map(|c| (c - mean).powi(2)).sum::<f64>() / (cols.len() - 1).max(1) as f64;
    let scale = (n - 1) as f64 / n as f64; // eq. 11 counts the zero diagonal
    let x = xs;
    (x, Cohesion { value: mean * scale, error: 3.0 * (var / cols.len() as f64).sqrt() * scale })
}

/// Eq. 11 for the members of a set (exact up to `exact_limit`, sampled above).
pub fn cohesion(set: &StepSet, members: &[usize], metric: Metric, exact_limit: usize, refs: usize, seed: u64) -> Cohesion {
    member_mean_distances(set, members, metric, exact_limit, refs, seed).1
}
