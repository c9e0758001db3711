//! Beyond the paper: each learned cluster as a probabilistic movement primitive (ProMP;
//! Paraschos, Daniel, Peters, Neumann, "Probabilistic Movement Primitives", NIPS 2013), a
//! distribution over the cluster's trajectories that a robot can condition on where its hand is
//! and where the object is, and that tells how much people vary along the path.
//!
//! **The model** (Paraschos et al., eq. 1-3). A trajectory of the cluster model's frame (the
//! preprocessed points: trimmed, resampled, shoulder frame, end at the origin) is a function of
//! the phase `z` in `[0, 1]`, the share of the movement's (kept) duration: point `t` of `m` is at
//! `z = t / (m - 1)`. Each coordinate `d` of x, y, z is `y_d(z) = phi(z)^T w_d + eps`, with `J`
//! normalised Gaussian basis functions `phi` ([`basis_row`]) and noise
//! `eps ~ N(0, sigma_y^2)`. The weights of the three coordinates, stacked
//! `w = (w_x, w_y, w_z)` (`3 J` numbers), are Gaussian: `w ~ N(mu_w, Sigma_w)`. So a point at
//! phase `z` is Gaussian with mean `Psi(z) mu_w` and covariance
//! `Psi(z) Sigma_w Psi(z)^T + sigma_y^2 I`, `Psi(z)` the `3 x 3J` block diagonal of `phi(z)^T`.
//!
//! **Joint over x, y, z.** `Sigma_w` is one `3J x 3J` matrix, not three `J x J` blocks: the
//! coordinates of a reach vary together (a hand that starts farther to the right also passes
//! farther to the right and lower, a longer reach also rises higher), and conditioning on a start
//! given in x, y and z uses those couplings to move the whole path, not each axis on its own. It
//! costs nothing that matters (`3J = 45` at the default).
//!
//! **Learning** ([`PrompFitter`], `fit.rs`): the weights of each demonstration by ridge
//! regression, their mean, and their covariance shrunk towards its diagonal (Schäfer and
//! Strimmer 2005, target D) with the shrinkage intensity estimated from the data, plus a
//! vanishing jitter; the noise `sigma_y^2` is the mean squared residual of the ridge fits.
//!
//! **Conditioning** ([`Promp::condition`], `condition.rs`): closed-form Gaussian conditioning
//! of the weights on observed positions, each with its own covariance (Paraschos et al., eq.
//! 5-6); the result is a primitive again, whose [`Corridor`] is the mean trajectory with a
//! covariance per point.
//!
//! **Recognition** ([`Promp::log_likelihood_partial`], `likelihood.rs`): the density of the
//! beginning of a trajectory under the primitive, its phase unknown (aligned by the share of the
//! path travelled) and its position unknown (only displacements count).
//!
//! The primitives are learned by CLUSTERTRAJ with the clusters (one per leaf,
//! [`ClusterModel::promps`](crate::cluster::ClusterModel)), from the very step vectors and end
//! points the tree is built from; [`Promp::to_literal`] writes one as a compact text literal.

mod basis;
mod condition;
mod fit;
mod likelihood;
mod literal;

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::trajectory::Point;

pub use basis::{basis_row, basis_width, OVERLAP};
pub use condition::{Corridor, Observation};
pub use fit::{PrompFitter, PrompParams, DEFAULT_BASIS, MAX_BASIS, RIDGE};

/// A 3 x 3 covariance (row-major), in the model's units squared.
pub type Cov3 = [[f64; 3]; 3];

/// The zero covariance: an exact observation.
pub const EXACT: Cov3 = [[0.0; 3]; 3];

/// An isotropic covariance `sd^2 I`.
pub fn isotropic(sd: f64) -> Cov3 {
    let v = sd * sd;
    [[v, 0.0, 0.0], [0.0, v, 0.0], [0.0, 0.0, v]]
}

/// A probabilistic movement primitive: a Gaussian over the weights of `basis` normalised Gaussian
/// basis functions per coordinate (see the module doc).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Promp {
    /// Basis functions per coordinate (`J`).
    pub basis: usize,
    /// Standard deviation of each Gaussian basis function, in phase units ([`basis_width`]).
    pub width: f64,
    /// `sigma_y^2`: the variance of a point around the primitive's trajectory, per coordinate
    /// (the mean squared residual of the ridge fits), in the model's units squared.
    pub noise: f64,
    /// Demonstrations the primitive was learned from.
    pub demonstrations: usize,
    /// The shrinkage intensity of the covariance towards its diagonal, in `[0, 1]`.
    pub shrinkage: f64,
    /// `mu_w`: the mean weights, `3 J` numbers (x's `J`, then y's, then z's).
    pub mean: Vec<f64>,
    /// `Sigma_w`: the weights' covariance, its lower triangle row by row
    /// (`3J (3J + 1) / 2` numbers: `(0,0), (1,0), (1,1), (2,0), ...`).
    pub cov: Vec<f64>,
}

impl Promp {
    /// Number of weights, `3 J`.
    pub fn weights(&self) -> usize {
        3 * self.basis
    }

    /// `mu_w` as a vector.
    pub fn mean_vector(&self) -> DVector<f64> {
        DVector::from_column_slice(&self.mean)
    }

    /// `Sigma_w` as a symmetric matrix.
    pub fn cov_matrix(&self) -> DMatrix<f64> {
        let p = self.weights();
        let mut m = DMatrix::zeros(p, p);
        let mut k = 0;
        for i in 0..p {
            for j in 0..=i {
                m[(i, j)] = self.cov[k];
                m[(j, i)] = self.cov[k];
                k += 1;
            }
        }
        m
    }

    /// A primitive from its parts (`cov` a full symmetric matrix; its lower triangle is kept).
    pub(crate) fn from_parts(
        basis: usize,
        noise: f64,
        demonstrations: usize,
        shrinkage: f64,
        mean: &DVector<f64>,
        cov: &DMatrix<f64>,
    ) -> Promp {
        let p = 3 * basis;
        let mut packed = Vec::with_capacity(p * (p + 1) / 2);
        for i in 0..p {
            for j in 0..=i {
                // Symmetrised, so that round-off in a product does not leave an asymmetry.
                packed.push(0.5 * (cov[(i, j)] + cov[(j, i)]));
            }
        }
        Promp {
            basis,
            width: basis_width(basis),
            noise,
            demonstrations,
            shrinkage,
            mean: mean.iter().copied().collect(),
            cov: packed,
        }
    }

    /// `Psi(z)`: the `3 x 3J` block diagonal of `phi(z)^T`.
    pub(crate) fn psi(&self, z: f64) -> DMatrix<f64> {
        let phi = basis_row(self.basis, self.width, z);
        let mut m = DMatrix::zeros(3, self.weights());
        for d in 0..3 {
            for (j, v) in phi.iter().enumerate() {
                m[(d, d * self.basis + j)] = *v;
            }
        }
        m
    }

    /// The mean trajectory at `points` phases `0, 1/(points-1), ..., 1`.
    pub fn mean_trajectory(&self, points: usize) -> Vec<Point> {
        phases(points).map(|z| self.marginal(z).0).collect()
    }

    /// A point's distribution at phase `z`: mean `Psi(z) mu_w` and covariance
    /// `Psi(z) Sigma_w Psi(z)^T + sigma_y^2 I` (Paraschos et al., eq. 3).
    pub fn marginal(&self, z: f64) -> (Point, Cov3) {
        let phi = basis_row(self.basis, self.width, z);
        let j = self.basis;
        let cov = self.cov_matrix();
        let mut mean = [0.0; 3];
        let mut c = [[0.0; 3]; 3];
        for d in 0..3 {
            mean[d] = (0..j).map(|a| phi[a] * self.mean[d * j + a]).sum();
            for e in 0..3 {
                let mut s = 0.0;
                for a in 0..j {
                    for b in 0..j {
                        s += phi[a] * cov[(d * j + a, e * j + b)] * phi[b];
                    }
                }
                c[d][e] = s;
            }
            c[d][d] += self.noise;
        }
        (mean, c)
    }

    /// Checks a primitive read back from a file or a literal: a basis count in range, its width,
    /// lengths, finite values, a noise `>= 0`, a shrinkage in `[0, 1]` and a positive definite
    /// covariance (Cholesky). `what` names it in the message.
    pub fn validate(&self, what: &str) -> Result<()> {
        let bad = |message: String| Err(Error::InvalidModel { message: format!("{what}: {message}") });
        if !(2..=MAX_BASIS).contains(&self.basis) {
            return bad(format!("{} basis functions, 2..={MAX_BASIS} are supported", self.basis));
        }
        let w = basis_width(self.basis);
        if !(self.width.is_finite() && (self.width - w).abs() <= 1e-9 * w) {
            return bad(format!("basis width {} is not {w}, the width of {} basis functions", self.width, self.basis));
        }
        let p = self.weights();
        if self.mean.len() != p {
            return bad(format!("{} mean weights, expected {p}", self.mean.len()));
        }
        if self.cov.len() != p * (p + 1) / 2 {
            return bad(format!(
                "{} covariance entries, expected {} (the lower triangle)",
                self.cov.len(),
                p * (p + 1) / 2
            ));
        }
        if self.mean.iter().chain(&self.cov).any(|v| !v.is_finite()) {
            return bad("a weight or covariance entry is not finite".into());
        }
        if !(self.noise.is_finite() && self.noise >= 0.0) {
            return bad(format!("noise variance {} must be a finite number >= 0", self.noise));
        }
        if !(0.0..=1.0).contains(&self.shrinkage) {
            return bad(format!("shrinkage {} is outside [0, 1]", self.shrinkage));
        }
        if self.demonstrations == 0 {
            return bad("learned from no demonstration".into());
        }
        if self.cov_matrix().cholesky().is_none() {
            return bad("the weights' covariance is not positive definite".into());
        }
        Ok(())
    }
}

/// `points` phases evenly over `[0, 1]` (one point: phase 0).
pub fn phases(points: usize) -> impl Iterator<Item = f64> {
    let last = points.saturating_sub(1).max(1) as f64;
    (0..points).map(move |t| t as f64 / last)
}
