//! Natural cubic spline resampling (paper VI: "re-sampled to a length of 100 points using spline
//! interpolation").

use super::Point;

/// Resamples `points` (taken as samples at uniform times 0, 1, ..., n-1) to `m` points at uniform
/// times over the same interval with a natural cubic spline per coordinate (second derivative 0
/// at both ends). Time parametrisation keeps the velocity profile of the motion. `m >= 2`.
pub fn resample_natural_cubic(points: &[Point], m: usize) -> Vec<Point> {
    let n = points.len();
    assert!(n >= 2 && m >= 2, "resampling needs at least two points in and out");
    let mut second = vec![[0.0f64; 3]; n];
    for (c, col) in (0..3).map(|c| (c, points.iter().map(move |p| p[c]).collect::<Vec<_>>())) {
        for (i, v) in natural_second_derivatives(&col).into_iter().enumerate() {
            second[i][c] = v;
        }
    }
    let span = (n - 1) as f64;
    (0..m)
        .map(|j| {
            let t = span * j as f64 / (m - 1) as f64;
            let i = (t.floor() as usize).min(n - 2);
            let u = t - i as f64;
            let mut out = [0.0; 3];
            for (c, o) in out.iter_mut().enumerate() {
                let (y0, y1) = (points[i][c], points[i + 1][c]);
                let (m0, m1) = (second[i][c], second[i + 1][c]);
                // Cubic on [i, i+1] with h = 1.
                *o = (1.0 - u) * y0 + u * y1 + ((1.0 - u).powi(3) - (1.0 - u)) * m0 / 6.0 + (u.powi(3) - u) * m1 / 6.0;
            }
            out
        })
        .collect()
}

/// Second derivatives of the natural cubic spline through `y` at unit spacing (Thomas algorithm on
/// `M[i-1] + 4 M[i] + M[i+1] = 6 (y[i+1] - 2 y[i] + y[i-1])`, `M[0] = M[n-1] = 0`).
fn natural_second_derivatives(y: &[f64]) -> Vec<f64> {
    let n = y.len();
    let mut m = vec![0.0; n];
    if n < 3 {
        return m;
    }
    let k = n - 2;
    let mut c = vec![0.0; k];
    let mut d = vec![0.0; k];
    for i in 0..k {
        let rhs = 6.0 * (y[i + 2] - 2.0 * y[i + 1] + y[i]);
        if i == 0 {
            c[0] = 1.0 / 4.0;
            d[0] = rhs / 4.0;
        } else {
            let denom = 4.0 - c[i - 1];
            c[i] = 1.0 / denom;
            d[i] = (rhs - d[i - 1]) / denom;
        }
    }
    m[k] = d[k - 1];
    for i in (0..k - 1).rev() {
        m[i + 1] = d[i] - c[i] * m[i + 2];
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reproduces_a_straight_line_and_the_end_points() {
        let pts: Vec<Point> = (0..7).map(|i| [i as f64, 2.0 * i as f64, -1.0]).collect();
        let out = resample_natural_cubic(&pts, 25);
        assert_eq!(out.len(), 25);
        for (j, p) in out.iter().enumerate() {
            let t = 6.0 * j as f64 / 24.0;
            assert!((p[0] - t).abs() < 1e-12 && (p[1] - 2.0 * t).abs() < 1e-12 && p[2] == -1.0);
        }
    }

    #[test]
    fn interpolates_the_knots() {
        let pts: Vec<Point> = (0..5).map(|i| [(i * i) as f64, (i as f64).sin(), 0.5 * i as f64]).collect();
        // m = 9 over 5 knots puts every second output on a knot.
        let out = resample_natural_cubic(&pts, 9);
        for i in 0..5 {
            for c in 0..3 {
                assert!((out[2 * i][c] - pts[i][c]).abs() < 1e-9);
            }
        }
    }
}

/// Resamples `points` to `m` points with a *smoothing* natural cubic spline: the least-squares
/// fit of a natural cubic spline with `knots` uniformly spaced knots to the samples at uniform
/// times 0..n-1, evaluated at `m` uniform times. With `knots >= n` this is the interpolating
/// spline of [`resample_natural_cubic`].
///
/// Why: on tracked data (noise of a few millimetres per frame against steps of a centimetre) the
/// 99 step vectors of an interpolating spline are dominated by the noise, and eq. 4's angles
/// become random. Human reaching is smooth (minimum jerk), so ten knots keep its shape while
/// averaging the noise away.
pub fn resample_smoothing(points: &[Point], m: usize, knots: usize) -> Vec<Point> {
    let n = points.len();
    if knots >= n || knots < 2 {
        return resample_natural_cubic(points, m);
    }
    // Basis: the spline through unit knot values e_j, evaluated at the sample and output times.
    let span = (n - 1) as f64;
    let knot_t: Vec<f64> = (0..knots).map(|j| span * j as f64 / (knots - 1) as f64).collect();
    let basis_at = |ts: &[f64]| -> nalgebra::DMatrix<f64> {
        let mut b = nalgebra::DMatrix::zeros(ts.len(), knots);
        for j in 0..knots {
            let mut e = vec![0.0; knots];
            e[j] = 1.0;
            let vals = eval_uniform_spline(&e, &natural_second_derivatives(&e), span / (knots - 1) as f64, ts);
            for (i, v) in vals.into_iter().enumerate() {
                b[(i, j)] = v;
            }
        }
        b
    };
    let sample_t: Vec<f64> = (0..n).map(|i| i as f64).collect();
    let out_t: Vec<f64> = (0..m).map(|j| span * j as f64 / (m - 1) as f64).collect();
    let b = basis_at(&sample_t);
    let e = basis_at(&out_t);
    let _ = knot_t;
    let btb = b.transpose() * &b;
    let Some(chol) = btb.cholesky() else {
        return resample_natural_cubic(points, m);
    };
    let mut out = vec![[0.0; 3]; m];
    for c in 0..3 {
        let y = nalgebra::DVector::from_iterator(n, points.iter().map(|p| p[c]));
        let coef = chol.solve(&(b.transpose() * y));
        let vals = &e * coef;
        for (o, v) in out.iter_mut().zip(vals.iter()) {
            o[c] = *v;
        }
    }
    out
}

/// Evaluates the natural cubic spline with knot values `y`, second derivatives `m2` and knot
/// spacing `h` (knots at 0, h, 2h, ...) at the times `ts`.
fn eval_uniform_spline(y: &[f64], m2: &[f64], h: f64, ts: &[f64]) -> Vec<f64> {
    let k = y.len();
    ts.iter()
        .map(|&t| {
            let x = t / h;
            let i = (x.floor() as usize).min(k - 2);
            let u = x - i as f64;
            // natural_second_derivatives assumes unit spacing; the curvature terms scale with h^2
            // consistently, so evaluating in knot units is exact.
            (1.0 - u) * y[i]
                + u * y[i + 1]
                + ((1.0 - u).powi(3) - (1.0 - u)) * m2[i] / 6.0
                + (u.powi(3) - u) * m2[i + 1] / 6.0
        })
        .collect()
}

#[cfg(test)]
mod smoothing_tests {
    use super::*;

    #[test]
    fn smoothing_keeps_a_cubic_shape_and_averages_noise() {
        // A smooth path plus alternating +-1 cm noise.
        let pts: Vec<Point> = (0..40)
            .map(|i| {
                let t = i as f64 / 39.0;
                let e = if i % 2 == 0 { 0.01 } else { -0.01 };
                [t + e, t * t - e, 0.3 * t]
            })
            .collect();
        let out = resample_smoothing(&pts, 100, 10);
        for (j, p) in out.iter().enumerate() {
            let t = j as f64 / 99.0;
            assert!((p[0] - t).abs() < 0.006, "x at {t}: {}", p[0]);
            assert!((p[1] - t * t).abs() < 0.006, "y at {t}: {}", p[1]);
            assert!((p[2] - 0.3 * t).abs() < 1e-9);
        }
    }

    #[test]
    fn few_samples_fall_back_to_interpolation() {
        let pts: Vec<Point> = (0..5).map(|i| [i as f64, 0.0, 0.0]).collect();
        assert_eq!(resample_smoothing(&pts, 9, 10), resample_natural_cubic(&pts, 9));
    }
}
