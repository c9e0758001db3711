//! Learning a ProMP from demonstrations: ridge regression per demonstration, the weights'
//! mean and their covariance shrunk towards its diagonal.

use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

use super::basis::{basis_row, basis_width};
use super::{phases, Promp};
use crate::error::{Error, Result};
use crate::trajectory::Point;

/// The default number of basis functions per coordinate. Chosen on the simulator's movement
/// families alone (`howmodels families`, the data of `make demo`; `cargo run --release -p
/// howmodels-core --example promp_basis` prints the measurement, `docs/promp.md` has it): the
/// preprocessing's smoothing spline has 10 knots, about 12 degrees of freedom per coordinate,
/// and 15 normalised Gaussians fit every trajectory with an RMS residual of 0.06% of its path
/// length (the worst point 0.5-0.75%, at the ends, where conditioning on the start and the goal
/// takes over). 12 leave the worst point at 0.7-1.0%; 20 gain 0.02% RMS for 1.8 times the
/// numbers per cluster.
pub const DEFAULT_BASIS: usize = 15;

/// The most basis functions per coordinate a primitive may have (its covariance has
/// `(3J)^2` entries; more basis functions than the 100 points of a trajectory add nothing).
pub const MAX_BASIS: usize = 60;

/// The ridge of the per-demonstration regression, relative to the mean diagonal of
/// `Phi^T Phi`: `lambda = RIDGE * tr(Phi^T Phi) / J`. A millionth: it keeps the normal equations
/// well posed whatever `J` and the point count, and moves no fitted point by more than a
/// millionth of its distance from the origin (the end point).
pub const RIDGE: f64 = 1e-6;

/// Relative jitter added to the diagonal of the weights' covariance so that it is positive
/// definite even when the demonstrations are identical (or one): `JITTER` times the mean of
/// `mu_w^2 + diag(S)`, or `JITTER` itself when that is 0. A ten-billionth of the weights' scale,
/// far below anything measured.
const JITTER: f64 = 1e-10;

/// How the primitives of a cluster model are learned.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default)]
pub struct PrompParams {
    /// Basis functions per coordinate, `2..=`[`MAX_BASIS`]; 0 learns no primitives.
    pub basis: usize,
}

impl Default for PrompParams {
    fn default() -> Self {
        PrompParams { basis: DEFAULT_BASIS }
    }
}

impl PrompParams {
    /// Checks the basis count.
    pub fn validate(&self) -> Result<()> {
        if self.basis == 1 || self.basis > MAX_BASIS {
            return Err(Error::param(
                "promp_basis",
                format!("{} basis functions: 0 (no primitives) or 2..={MAX_BASIS}", self.basis),
            ));
        }
        Ok(())
    }
}

/// Learns one ProMP from demonstrations of `points` points each, added one at a time (so that
/// the demonstrations need never be held at once: only their `3J` weights are kept).
///
/// 1. **Weights** (ridge regression): with `Phi` the `points x J` basis at the phases
///    `t / (points - 1)`, `w_d = (Phi^T Phi + lambda I)^-1 Phi^T y_d` per coordinate
///    ([`RIDGE`]).
/// 2. **Noise**: `sigma_y^2` = the residual sum of squares over `3 n (points - J)` (the degrees
///    of freedom the fits leave; at least `3 n`).
/// 3. **Mean** `mu_w` = the mean weights; **covariance**: the sample covariance `S` (`n - 1`
///    in the denominator) shrunk towards its diagonal, `(1 - a) S + a diag(S)`, with the
///    intensity `a` that minimises the expected squared error (Schäfer and Strimmer, "A
///    shrinkage approach to large-scale covariance matrix estimation", Stat. Appl. Genet. Mol.
///    Biol. 4(1), 2005, target D): `a = sum_{i != j} Var(s_ij) / sum_{i != j} s_ij^2`, clamped to
///    `[0, 1]`. A cluster of 10-30 movements has fewer demonstrations than the `3J = 45` weights:
///    `S` alone is singular, and conditioning would take the few directions it saw as the only
///    ones a new person can vary in. Shrinking keeps each weight's own variance and trusts the
///    couplings as far as the data support them; no constant is involved. Then a vanishing
///    jitter keeps `Sigma_w` positive definite where all demonstrations are the same.
pub struct PrompFitter {
    basis: usize,
    points: usize,
    /// `(Phi^T Phi + lambda I)^-1 Phi^T`, `J x points`.
    solve: DMatrix<f64>,
    /// `Phi`, `points x J`.
    phi: DMatrix<f64>,
    /// The weights so far, `3J` per demonstration.
    weights: Vec<f64>,
    rss: f64,
}

impl PrompFitter {
    /// A fitter for demonstrations of `points` points, with `params` (validated here; `basis`
    /// must not be 0).
    pub fn new(points: usize, params: &PrompParams) -> Result<Self> {
        params.validate()?;
        let j = params.basis;
        if j == 0 {
            return Err(Error::param("promp_basis", "0 basis functions: no primitive to learn"));
        }
        if points < 2 {
            return Err(Error::param("points", format!("{points} points per demonstration, at least 2 are needed")));
        }
        let width = basis_width(j);
        let mut phi = DMatrix::zeros(points, j);
        for (t, z) in phases(points).enumerate() {
            for (k, v) in basis_row(j, width, z).into_iter().enumerate() {
                phi[(t, k)] = v;
            }
        }
        let mut gram = phi.transpose() * &phi;
        let lambda = RIDGE * gram.trace() / j as f64;
        for k in 0..j {
            gram[(k, k)] += lambda;
        }
        let chol = gram.cholesky().ok_or_else(|| Error::param("promp_basis", "the ridge system is singular"))?;
        let solve = chol.solve(&phi.transpose());
        Ok(PrompFitter { basis: j, points, solve, phi, weights: Vec::new(), rss: 0.0 })
    }

    /// Demonstrations added so far.
    pub fn len(&self) -> usize {
        self.weights.len() / (3 * self.basis)
    }

    /// True before the first demonstration.
    pub fn is_empty(&self) -> bool {
        self.weights.is_empty()
    }

    /// Adds one demonstration (its weights; the points are not kept).
    pub fn push(&mut self, demo: &[Point]) -> Result<()> {
        self.push_batch(&[demo])
    }

    /// Adds demonstrations at once: their coordinates as the columns of one matrix `Y`
    /// (`points x 3m`), so that the weights of all are one matrix product `W = solve Y` and the
    /// residuals `Y - Phi W` another (a blocked matrix multiplication instead of `6m`
    /// matrix-vector products). The same weights as one [`push`](Self::push) each; nothing is
    /// added when a demonstration is refused.
    pub fn push_batch(&mut self, demos: &[&[Point]]) -> Result<()> {
        for demo in demos {
            if demo.len() != self.points {
                return Err(Error::Points { found: demo.len(), expected: self.points });
            }
            if let Some((i, p)) = demo.iter().enumerate().find(|(_, p)| p.iter().any(|v| !v.is_finite())) {
                return Err(Error::param("demonstration", format!("point {i} {p:?} is not finite")));
            }
        }
        if demos.is_empty() {
            return Ok(());
        }
        // Column 3i + d holds coordinate d of demonstration i; W's columns are then, in storage
        // order, each demonstration's x, y and z weights: the layout of `weights`.
        let y = DMatrix::from_fn(self.points, 3 * demos.len(), |t, c| demos[c / 3][t][c % 3]);
        let w = &self.solve * &y;
        let r = y - &self.phi * &w;
        self.rss += r.norm_squared();
        self.weights.extend_from_slice(w.as_slice());
        Ok(())
    }

    /// The primitive of the demonstrations added (see the type's doc).
    pub fn finish(&self) -> Result<Promp> {
        let n = self.len();
        if n == 0 {
            return Err(Error::Empty { what: "demonstrations to learn a primitive from" });
        }
        let p = 3 * self.basis;
        let w = DMatrix::from_row_slice(n, p, &self.weights);
        let mean = DVector::from_iterator(p, w.column_iter().map(|c| c.sum() / n as f64));
        let mut centred = w;
        for mut row in centred.row_iter_mut() {
            row -= mean.transpose();
        }
        let (s, shrinkage) = shrunk_covariance(&centred);
        let scale = (mean.iter().map(|v| v * v).sum::<f64>() + s.diagonal().sum()) / p as f64;
        let jitter = if scale > 0.0 { JITTER * scale } else { JITTER };
        let mut cov = s;
        for k in 0..p {
            cov[(k, k)] += jitter;
        }
        let dof = (3 * n * self.points.saturating_sub(self.basis).max(1)) as f64;
        Ok(Promp::from_parts(self.basis, self.rss / dof, n, shrinkage, &mean, &cov))
    }
}

/// The sample covariance of the rows of `c` (centred), shrunk towards its diagonal (Schäfer and
/// Strimmer 2005, target D), and the intensity used. With one row: zero, intensity 1.
fn shrunk_covariance(c: &DMatrix<f64>) -> (DMatrix<f64>, f64) {
    let (n, p) = c.shape();
    if n < 2 {
        return (DMatrix::zeros(p, p), 1.0);
    }
    let nf = n as f64;
    // G = C^T C (so s_ij = G_ij / (n - 1)); Q = (C o C)^T (C o C) (so the sum over k of
    // (c_ki c_kj)^2 is Q_ij).
    let g = c.transpose() * c;
    let sq = c.component_mul(c);
    let q = sq.transpose() * &sq;
    let s = &g / (nf - 1.0);
    let (mut num, mut den) = (0.0, 0.0);
    for i in 0..p {
        for j in 0..p {
            if i == j {
                continue;
            }
            // Var(s_ij) = n / (n-1)^3 * sum_k (w_kij - mean_k w_kij)^2, w_kij = c_ki c_kj.
            let var = nf / (nf - 1.0).powi(3) * (q[(i, j)] - g[(i, j)] * g[(i, j)] / nf).max(0.0);
            num += var;
            den += s[(i, j)] * s[(i, j)];
        }
    }
    let a = if den > 0.0 { (num / den).clamp(0.0, 1.0) } else { 1.0 };
    let mut out = &s * (1.0 - a);
    for k in 0..p {
        out[(k, k)] = s[(k, k)];
    }
    (out, a)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn curve(scale: f64, lift: f64) -> Vec<Point> {
        phases(100)
            .map(|z| {
                let s = z * std::f64::consts::PI;
                [scale * (1.0 - z), lift * s.sin(), 0.3 * scale * (1.0 - z) * (1.0 - z)]
            })
            .collect()
    }

    #[test]
    fn ridge_weights_reproduce_a_smooth_demonstration() {
        let mut f = PrompFitter::new(100, &PrompParams::default()).unwrap();
        let demo = curve(400.0, 120.0);
        f.push(&demo).unwrap();
        let pm = f.finish().unwrap();
        let back = pm.mean_trajectory(100);
        let worst = back
            .iter()
            .zip(&demo)
            .map(|(a, b)| (0..3).map(|d| (a[d] - b[d]).abs()).fold(0.0, f64::max))
            .fold(0.0, f64::max);
        // 0.5% of the 400 mm path.
        assert!(worst < 2.0, "worst deviation {worst} mm");
        assert!(pm.noise < 1.0, "noise variance {}", pm.noise);
        assert_eq!(pm.demonstrations, 1);
    }

    #[test]
    fn a_batch_learns_what_one_demonstration_at_a_time_learns() {
        let demos: Vec<Vec<Point>> = (0..7).map(|k| curve(300.0 + 20.0 * k as f64, 40.0 * k as f64)).collect();
        let mut one = PrompFitter::new(100, &PrompParams::default()).unwrap();
        demos.iter().for_each(|d| one.push(d).unwrap());
        let mut batch = PrompFitter::new(100, &PrompParams::default()).unwrap();
        let refs: Vec<&[Point]> = demos.iter().map(Vec::as_slice).collect();
        batch.push_batch(&refs[..3]).unwrap();
        batch.push_batch(&refs[3..]).unwrap();
        assert_eq!(one.weights.len(), batch.weights.len());
        for (a, b) in one.weights.iter().zip(&batch.weights) {
            assert!((a - b).abs() <= 1e-9 * a.abs().max(1.0), "{a} vs {b}");
        }
        assert!((one.rss - batch.rss).abs() <= 1e-9 * one.rss.max(1.0));
        // A refused demonstration adds nothing, also inside a batch.
        let short = vec![[0.0; 3]; 99];
        assert!(batch.push_batch(&[refs[0], &short]).is_err());
        assert_eq!(batch.len(), 7);
    }

    #[test]
    fn shrinkage_keeps_the_diagonal_and_is_one_without_evidence() {
        // Two weights, perfectly correlated in 50 rows: little to shrink.
        let rows: Vec<f64> = (0..50).flat_map(|k| [k as f64 - 24.5, 2.0 * (k as f64 - 24.5)]).collect();
        let c = DMatrix::from_row_slice(50, 2, &rows);
        let (s, a) = shrunk_covariance(&c);
        assert!(a < 0.05, "{a}");
        assert!((s[(1, 0)] - (1.0 - a) * 2.0 * s[(0, 0)]).abs() < 1e-9);
        // Independent noise: the intensity is large, the diagonal unchanged.
        let rows: Vec<f64> =
            (0..6).flat_map(|k| [[1.0, -1.0, 1.0, -1.0, 1.0, -1.0][k], [1.0, 1.0, -1.0, -1.0, 1.0, -1.0][k]]).collect();
        let c = DMatrix::from_row_slice(6, 2, &rows);
        let (s, a) = shrunk_covariance(&c);
        assert!(a > 0.5, "{a}");
        assert!((s[(0, 0)] - 1.2).abs() < 1e-12 && (s[(1, 1)] - 1.2).abs() < 1e-12);
    }

    #[test]
    fn bad_parameters_and_demonstrations_are_refused() {
        assert!(PrompParams { basis: 1 }.validate().is_err());
        assert!(PrompParams { basis: MAX_BASIS + 1 }.validate().is_err());
        assert!(PrompFitter::new(100, &PrompParams { basis: 0 }).is_err());
        let mut f = PrompFitter::new(10, &PrompParams::default()).unwrap();
        assert!(matches!(f.push(&[[0.0; 3]; 9]), Err(Error::Points { found: 9, expected: 10 })));
        let mut bad = vec![[0.0; 3]; 10];
        bad[3][1] = f64::NAN;
        assert!(f.push(&bad).unwrap_err().to_string().contains("point 3"));
        assert!(f.finish().is_err());
    }
}
