//! Human-like point-to-point motion: minimum-jerk paths (Flash and Hogan, 1985), optionally
//! through one via point.
//!
//! Without a via point the minimum-jerk path is the quintic `x0 + (x1 - x0) s(t)` with
//! `s = 10t^3 - 15t^4 + 6t^5`. With a via point `v` at time `t1` the optimum is a pair of
//! quintics joined at `t1`: rest-to-rest at both ends (position given, velocity and acceleration
//! zero), both pass through `v`, and velocity, acceleration, jerk and snap are continuous at `t1`
//! (the natural conditions of the variational problem; only the fifth derivative jumps). The
//! twelve conditions form one linear system per axis that depends only on `t1`.

use nalgebra::{SMatrix, SVector};

use howmodels_core::trajectory::Point;

/// Smoothstep on `[0, 1]` (clamped): `3x^2 - 2x^3`.
pub fn smooth01(x: f64) -> f64 {
    let x = x.clamp(0.0, 1.0);
    x * x * (3.0 - 2.0 * x)
}

/// The minimum-jerk time scaling `s(t) = 10t^3 - 15t^4 + 6t^5`, `t` clamped to `[0, 1]`.
pub fn min_jerk(t: f64) -> f64 {
    let t = t.clamp(0.0, 1.0);
    t * t * t * (10.0 + t * (-15.0 + 6.0 * t))
}

/// Quintic coefficients (constant term first) per axis.
type Quintics = [[f64; 6]; 3];

/// A minimum-jerk path in normalised time `[0, 1]`, through an optional via point.
#[derive(Clone, Debug)]
pub struct MinJerkPath {
    from: Point,
    to: Point,
    /// `(t1, piece 1 before t1, piece 2 after t1)`, both polynomials in global time.
    via: Option<(f64, Quintics, Quintics)>,
}

impl MinJerkPath {
    /// The straight rest-to-rest path.
    pub fn new(from: Point, to: Point) -> Self {
        MinJerkPath { from, to, via: None }
    }

    /// The path through `via` at normalised time `t1` (clamped to `[0.15, 0.85]`).
    pub fn with_via(from: Point, via: Point, t1: f64, to: Point) -> Self {
        let t1 = t1.clamp(0.15, 0.85);
        // Unknowns: a0..a5 (piece 1), b0..b5 (piece 2), both polynomials in global t.
        let mut m = SMatrix::<f64, 12, 12>::zeros();
        // Row helpers: d-th derivative of t^i at t is i!/(i-d)! t^(i-d).
        let deriv = |t: f64, d: usize| -> [f64; 6] {
            let mut row = [0.0; 6];
            for (i, r) in row.iter_mut().enumerate() {
                if i >= d {
                    let mut c = 1.0;
                    for k in 0..d {
                        c *= (i - k) as f64;
                    }
                    *r = c * t.powi((i - d) as i32);
                }
            }
            row
        };
        let mut row = 0;
        // Piece 1 at t = 0: position, velocity, acceleration.
        for d in 0..3 {
            let r = deriv(0.0, d);
            for i in 0..6 {
                m[(row, i)] = r[i];
            }
            row += 1;
        }
        // Piece 2 at t = 1.
        for d in 0..3 {
            let r = deriv(1.0, d);
            for i in 0..6 {
                m[(row, 6 + i)] = r[i];
            }
            row += 1;
        }
        // Both through the via point.
        let r = deriv(t1, 0);
        for i in 0..6 {
            m[(row, i)] = r[i];
            m[(row + 1, 6 + i)] = r[i];
        }
        row += 2;
        // Continuity of derivatives 1..4 at t1.
        for d in 1..5 {
            let r = deriv(t1, d);
            for i in 0..6 {
                m[(row, i)] = r[i];
                m[(row, 6 + i)] = -r[i];
            }
            row += 1;
        }
        let lu = m.lu();
        let mut p1 = [[0.0; 6]; 3];
        let mut p2 = [[0.0; 6]; 3];
        for axis in 0..3 {
            let mut rhs = SVector::<f64, 12>::zeros();
            rhs[0] = from[axis];
            rhs[3] = to[axis];
            rhs[6] = via[axis];
            rhs[7] = via[axis];
            // The matrix is regular for t1 in (0, 1); fall back to the straight path otherwise.
            let Some(x) = lu.solve(&rhs) else {
                return MinJerkPath::new(from, to);
            };
            for i in 0..6 {
                p1[axis][i] = x[i];
                p2[axis][i] = x[6 + i];
            }
        }
        MinJerkPath { from, to, via: Some((t1, p1, p2)) }
    }

    /// The position at normalised time `t` (clamped to `[0, 1]`).
    pub fn at(&self, t: f64) -> Point {
        let t = t.clamp(0.0, 1.0);
        match &self.via {
            None => {
                let s = min_jerk(t);
                [0, 1, 2].map(|a| self.from[a] + (self.to[a] - self.from[a]) * s)
            }
            Some((t1, p1, p2)) => {
                let c = if t <= *t1 { p1 } else { p2 };
                [0, 1, 2].map(|a| c[a].iter().rev().fold(0.0, |acc, k| acc * t + k))
            }
        }
    }

    /// The end point.
    pub fn end(&self) -> Point {
        self.to
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: Point, b: Point, eps: f64) -> bool {
        (0..3).all(|i| (a[i] - b[i]).abs() < eps)
    }

    #[test]
    fn straight_path_is_rest_to_rest() {
        let p = MinJerkPath::new([0.0, 0.0, 0.0], [100.0, 0.0, -50.0]);
        assert!(close(p.at(0.0), [0.0; 3], 1e-12));
        assert!(close(p.at(1.0), [100.0, 0.0, -50.0], 1e-12));
        assert!(close(p.at(0.5), [50.0, 0.0, -25.0], 1e-12));
        // Zero velocity at the ends.
        let h = 1e-5;
        assert!((p.at(h)[0] - p.at(0.0)[0]).abs() < 1e-6);
    }

    #[test]
    fn via_path_passes_through_the_via_point_smoothly() {
        let via = [20.0, 80.0, 10.0];
        let p = MinJerkPath::with_via([0.0; 3], via, 0.4, [100.0, 100.0, 0.0]);
        assert!(close(p.at(0.0), [0.0; 3], 1e-9));
        assert!(close(p.at(1.0), [100.0, 100.0, 0.0], 1e-9));
        assert!(close(p.at(0.4), via, 1e-9));
        // Continuous velocity across t1.
        let h = 1e-6;
        let v1 = (p.at(0.4)[1] - p.at(0.4 - h)[1]) / h;
        let v2 = (p.at(0.4 + h)[1] - p.at(0.4)[1]) / h;
        assert!((v1 - v2).abs() < 1e-2 * v1.abs().max(1.0), "{v1} {v2}");
        // Rest at the end.
        assert!((p.at(1.0)[0] - p.at(1.0 - h)[0]).abs() < 1e-6);
    }
}
