//! The density of a partly observed trajectory under a ProMP, its phase and its position unknown.

use nalgebra::{DMatrix, DVector};

use super::Promp;
use crate::error::{Error, Result};
use crate::trajectory::Point;

/// Phases at which the primitive's mean path is measured to map a share of the path travelled to
/// a phase (twice the 100 points of a trajectory: the mean is smooth, linear interpolation between
/// them is exact to well below a millimetre on a reach).
const PATH_SAMPLES: usize = 201;

/// How much longer or shorter than the primitive's mean path a person's path may be: the
/// alignment is tried at path-length ratios from `1 / LENGTH_RATIO` to `LENGTH_RATIO` ...
const LENGTH_RATIO: f64 = 1.5;

/// ... at this many ratios, evenly on a log scale (steps of 7%).
const RATIOS: usize = 13;

impl Promp {
    /// `ln p(points | primitive)` for the beginning of a trajectory, `points` in the model's frame
    /// up to a translation (e.g. preprocessed with the model's rotation, but its end unknown).
    ///
    /// Both what a robot watching a person does not know are taken out:
    ///
    /// - **The position**: where the movement will end is unknown, so only displacements from the
    ///   first observed point count, `d(z) = y(z) - y(0)`. They are Gaussian too, with mean
    ///   `(Psi(z) - Psi(0)) mu_w` and covariance `D Sigma_w D^T + sigma_y^2 (I + 1 1^T)` over the
    ///   stacked points (`D` the stacked `Psi(z_k) - Psi(0)`; the `1 1^T` because every
    ///   displacement shares the first point's noise).
    /// - **The phase**: how much of the movement the points cover is unknown, so they are aligned
    ///   by the share of the path travelled: the observed point that has travelled a distance `s`
    ///   along its path is placed at the phase where the primitive's mean path has travelled
    ///   `s / rho` (at phase 1 beyond its end), `rho` the ratio of the person's path length to the
    ///   mean's. `rho` is unknown too: the density is averaged over `rho` from `1 / 1.5` to `1.5`
    ///   (13 values, uniform on a log scale). The first point is the movement's start
    ///   (phase 0). The range was chosen on the simulator alone (`howmodels synth`, a model of
    ///   seed 0 predicting the episodes of seed 1, `docs/promp.md`): with `rho = 1` only, the
    ///   accuracy fell as more of the movement was seen (objectActedOn 0.63 at 40% observed, 0.45 at
    ///   100%), because a reach longer or shorter than the cluster's mean is misaligned the more,
    ///   the more of it is seen; with the ratios it stays at 0.62 from 40% on.
    ///
    /// The observed path is summarised by `min(points - 1, J)` points evenly spaced along its
    /// length: the weights have `J` degrees of freedom per coordinate, so more points carry only
    /// the basis-fit noise and would let `sigma_y`, not the spread of people, decide the density.
    /// Points that have not moved at all give 0 (no evidence: every primitive alike).
    pub fn log_likelihood_partial(&self, points: &[Point]) -> Result<f64> {
        if points.is_empty() {
            return Err(Error::Empty { what: "observed points" });
        }
        if let Some((i, p)) = points.iter().enumerate().find(|(_, p)| p.iter().any(|v| !v.is_finite())) {
            return Err(Error::param("points", format!("point {i} {p:?} is not finite")));
        }
        let arc = cumulative_length(points);
        let total = *arc.last().expect("a point");
        let n = (points.len() - 1).min(self.basis);
        if n == 0 || total <= 0.0 {
            return Ok(0.0);
        }
        let mean_path = self.mean_trajectory(PATH_SAMPLES);
        let mean_arc = cumulative_length(&mean_path);
        let lengths: Vec<f64> = (1..=n).map(|k| total * k as f64 / n as f64).collect();
        let mut d = DVector::zeros(3 * n);
        for (k, &s) in lengths.iter().enumerate() {
            let q = at_length(points, &arc, s);
            for c in 0..3 {
                d[3 * k + c] = q[c] - points[0][c];
            }
        }
        let cov_w = self.cov_matrix();
        let mu = self.mean_vector();
        let psi0 = self.psi(0.0);
        let mut logs = Vec::with_capacity(RATIOS);
        for r in 0..RATIOS {
            let ratio = LENGTH_RATIO.powf(2.0 * r as f64 / (RATIOS - 1) as f64 - 1.0);
            let phases: Vec<f64> = lengths.iter().map(|&s| phase_at_length(&mean_arc, s / ratio)).collect();
            logs.push(self.displacement_density(&d, &phases, &psi0, &mu, &cov_w)?);
        }
        // The ratio is unknown: the density averaged over the ratios (a uniform prior on them).
        let top = logs.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        Ok(top + (logs.iter().map(|l| (l - top).exp()).sum::<f64>() / RATIOS as f64).ln())
    }

    /// `ln N(d; D mu_w, D Sigma_w D^T + sigma_y^2 (I + 1 1^T))` for displacements `d` at `phases`.
    fn displacement_density(
        &self,
        d: &DVector<f64>,
        phases: &[f64],
        psi0: &DMatrix<f64>,
        mu: &DVector<f64>,
        cov_w: &DMatrix<f64>,
    ) -> Result<f64> {
        let n = phases.len();
        let p = self.weights();
        let mut dm = DMatrix::zeros(3 * n, p);
        for (k, &z) in phases.iter().enumerate() {
            dm.view_mut((3 * k, 0), (3, p)).copy_from(&(self.psi(z) - psi0));
        }
        let mut cov = &dm * cov_w * dm.transpose();
        for a in 0..n {
            for b in 0..n {
                let v = self.noise * if a == b { 2.0 } else { 1.0 };
                for c in 0..3 {
                    cov[(3 * a + c, 3 * b + c)] += v;
                }
            }
        }
        let resid = d - &dm * mu;
        let chol = match cov.clone().cholesky() {
            Some(c) => c,
            None => {
                // Only where the primitive has no spread at all (identical demonstrations fitted
                // exactly): a jitter of a billionth of the mean variance.
                let jitter = 1e-9 * (cov.trace() / (3 * n) as f64).max(f64::MIN_POSITIVE);
                for a in 0..3 * n {
                    cov[(a, a)] += jitter;
                }
                cov.cholesky().ok_or_else(|| Error::InvalidModel { message: "a primitive has no variance".into() })?
            }
        };
        let maha = resid.dot(&chol.solve(&resid));
        let log_det: f64 = 2.0 * chol.l_dirty().diagonal().iter().map(|v| v.ln()).sum::<f64>();
        Ok(-0.5 * (maha + log_det + (3 * n) as f64 * (2.0 * std::f64::consts::PI).ln()))
    }
}

/// The distance travelled along `points` up to each point.
fn cumulative_length(points: &[Point]) -> Vec<f64> {
    let mut out = Vec::with_capacity(points.len());
    let mut s = 0.0;
    out.push(0.0);
    for w in points.windows(2) {
        s += (0..3).map(|c| (w[1][c] - w[0][c]).powi(2)).sum::<f64>().sqrt();
        out.push(s);
    }
    out
}

/// The point a distance `s` along the polyline `points` (cumulative lengths `arc`).
fn at_length(points: &[Point], arc: &[f64], s: f64) -> Point {
    let i = arc.partition_point(|&a| a < s).clamp(1, points.len() - 1);
    let seg = arc[i] - arc[i - 1];
    let f = if seg > 0.0 { ((s - arc[i - 1]) / seg).clamp(0.0, 1.0) } else { 1.0 };
    [0, 1, 2].map(|c| points[i - 1][c] + f * (points[i][c] - points[i - 1][c]))
}

/// The phase at which a path sampled at evenly spaced phases (cumulative lengths `arc`) has
/// travelled `s`; 1 beyond its end.
fn phase_at_length(arc: &[f64], s: f64) -> f64 {
    let last = arc.len() - 1;
    if s >= arc[last] {
        return 1.0;
    }
    let i = arc.partition_point(|&a| a < s).clamp(1, last);
    let seg = arc[i] - arc[i - 1];
    let f = if seg > 0.0 { ((s - arc[i - 1]) / seg).clamp(0.0, 1.0) } else { 0.0 };
    ((i - 1) as f64 + f) / last as f64
}
