//! Conditioning a ProMP on observed positions (Paraschos et al. 2013, sec. 2.2, eq. 5-6), and
//! the corridor of a primitive: its mean trajectory with a covariance per point.

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

use super::{phases, Cov3, Promp};
use crate::error::{Error, Result};
use crate::trajectory::Point;

/// An observed (or desired) position at a phase, with its covariance: the start at phase 0, the
/// goal at phase 1, a via-point in between.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Observation {
    /// Phase in `[0, 1]` (the share of the movement's duration).
    pub phase: f64,
    /// The position, in the model's frame.
    pub position: Point,
    /// Its covariance (symmetric, positive semi-definite; [`EXACT`](super::EXACT) for an exact
    /// position).
    pub cov: Cov3,
}

impl Observation {
    /// Checks the phase, the position and the covariance; `what` names the observation.
    pub fn validate(&self, what: &str) -> Result<()> {
        let bad = |message: String| Err(Error::param("observation", format!("{what}: {message}")));
        if !(self.phase.is_finite() && (0.0..=1.0).contains(&self.phase)) {
            return bad(format!("phase {} is outside [0, 1]", self.phase));
        }
        if self.position.iter().any(|v| !v.is_finite()) {
            return bad(format!("position {:?} is not finite", self.position));
        }
        let c = &self.cov;
        if c.iter().flatten().any(|v| !v.is_finite()) {
            return bad("its covariance is not finite".into());
        }
        let scale = (0..3).map(|d| c[d][d].abs()).fold(0.0, f64::max);
        let pairs = [(1, 0), (2, 0), (2, 1)];
        if pairs.iter().any(|&(d, e)| (c[d][e] - c[e][d]).abs() > 1e-9 * scale.max(f64::MIN_POSITIVE)) {
            return bad("its covariance is not symmetric".into());
        }
        let m = nalgebra::Matrix3::from_fn(|i, j| c[i][j]);
        if m.symmetric_eigenvalues().min() < -1e-9 * scale {
            return bad("its covariance is not positive semi-definite".into());
        }
        Ok(())
    }
}

/// A primitive's trajectory distribution at evenly spaced phases: the mean trajectory and the
/// covariance of each point (`Psi Sigma_w Psi^T + sigma_y^2 I`), the corridor people keep.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Corridor {
    /// The phases, `0, 1/(m-1), ..., 1`.
    pub phase: Vec<f64>,
    /// The mean position at each phase.
    pub mean: Vec<Point>,
    /// The covariance at each phase.
    pub cov: Vec<Cov3>,
}

impl Corridor {
    /// The standard deviation of each coordinate at each point (the square roots of the
    /// covariances' diagonals).
    pub fn sd(&self) -> Vec<Point> {
        self.cov.iter().map(|c| [0, 1, 2].map(|d| c[d][d].max(0.0).sqrt())).collect()
    }

    /// The corridor's width at each point: twice the root of the largest eigenvalue of the
    /// covariance (so the corridor of mean +- 2 sd is two widths across at its widest).
    pub fn width(&self) -> Vec<f64> {
        self.cov
            .iter()
            .map(|c| 2.0 * nalgebra::Matrix3::from_fn(|i, j| c[i][j]).symmetric_eigenvalues().max().max(0.0).sqrt())
            .collect()
    }
}

impl Promp {
    /// The corridor at `points` evenly spaced phases.
    pub fn corridor(&self, points: usize) -> Corridor {
        let mut c = Corridor { phase: Vec::new(), mean: Vec::new(), cov: Vec::new() };
        for z in phases(points) {
            let (m, v) = self.marginal(z);
            c.phase.push(z);
            c.mean.push(m);
            c.cov.push(v);
        }
        c
    }

    /// The primitive conditioned on `obs` (all at once; the order does not matter): with `Psi`
    /// the observations' stacked `3k x 3J` basis, `y` their positions and `R` the block diagonal
    /// of their covariances,
    ///
    /// ```text
    /// K     = Sigma_w Psi^T (Psi Sigma_w Psi^T + R)^-1
    /// mu'   = mu_w + K (y - Psi mu_w)                        (eq. 5)
    /// Sigma' = (I - K Psi) Sigma_w (I - K Psi)^T + K R K^T   (eq. 6, Joseph's form)
    /// ```
    ///
    /// Joseph's form equals eq. 6 (`Sigma_w - K Psi Sigma_w`) in exact arithmetic and stays
    /// symmetric and positive semi-definite in floating point, also for exact observations
    /// (`R = 0`). The observation model is `y = Psi w + e`, `e ~ N(0, R)`: `R` is how closely
    /// the trajectory is to pass the position (a robot's target: 0), and the noise
    /// `sigma_y^2` stays the conditioned primitive's, so its corridor at an exact via-point is
    /// `sigma_y` wide. Errors: an invalid observation, or exact observations the primitive
    /// cannot meet together (e.g. two at the same phase).
    pub fn condition(&self, obs: &[Observation]) -> Result<Promp> {
        for (i, o) in obs.iter().enumerate() {
            o.validate(&format!("observation {}", i + 1))?;
        }
        if obs.is_empty() {
            return Ok(self.clone());
        }
        let p = self.weights();
        let k = 3 * obs.len();
        let mut psi = DMatrix::zeros(k, p);
        let mut y = DVector::zeros(k);
        let mut r = DMatrix::zeros(k, k);
        for (i, o) in obs.iter().enumerate() {
            psi.view_mut((3 * i, 0), (3, p)).copy_from(&self.psi(o.phase));
            for d in 0..3 {
                y[3 * i + d] = o.position[d];
                for e in 0..3 {
                    r[(3 * i + d, 3 * i + e)] = o.cov[d][e];
                }
            }
        }
        let sigma = self.cov_matrix();
        let mu = self.mean_vector();
        let sp = &sigma * psi.transpose(); // p x k
        let s = &psi * &sp + &r;
        let chol = s.clone().cholesky().ok_or_else(|| {
            Error::param(
                "observation",
                "the observations cannot be met together (exact positions at phases too close): give them a covariance",
            )
        })?;
        // K = Sigma Psi^T S^-1, i.e. K^T = S^-1 Psi Sigma (S and Sigma symmetric).
        let kt = chol.solve(&sp.transpose());
        let gain = kt.transpose();
        let mean = &mu + &gain * (&y - &psi * &mu);
        let a = DMatrix::identity(p, p) - &gain * &psi;
        let cov = &a * &sigma * a.transpose() + &gain * &r * gain.transpose();
        Ok(Promp::from_parts(self.basis, self.noise, self.demonstrations, self.shrinkage, &mean, &cov))
    }
}
