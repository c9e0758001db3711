//! Paper III-A, eq. 3-6: the angle distance of step vectors and the trajectory distances.
//!
//! All functions work on unit directions and lengths as stored in a
//! [`StepSet`](crate::trajectory::StepSet). Every value is in `[0, 1]` and never NaN.

use serde::{Deserialize, Serialize};

/// Which trajectory distance to use.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Metric {
    /// Eq. 5: the mean angle distance d_v over the components.
    #[default]
    Angle,
    /// Eq. 6: the mean of d_v and the relative length difference `1 - min/max`, halved.
    AngleLength,
}

impl std::str::FromStr for Metric {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "angle" | "d_tau" | "eq5" => Ok(Metric::Angle),
            "angle-length" | "d_delta" | "eq6" => Ok(Metric::AngleLength),
            _ => Err(format!("unknown metric `{s}` (angle | angle-length)")),
        }
    }
}

/// Eq. 3-4 for unit directions `u`, `v` with lengths `lu`, `lv`: `d_v = acos(u . v) / pi`.
///
/// Zero vectors (a hand at rest) have no direction; eq. 4 divides by `|x||y|`. We define
/// `d_v = 0` when both are zero (the same "no motion") and `0.5` when only one is (orthogonal:
/// no information either way), so no NaN ever reaches the clustering.
#[inline]
pub fn d_v(u: [f32; 3], lu: f32, v: [f32; 3], lv: f32) -> f32 {
    if lu == 0.0 && lv == 0.0 {
        return 0.0;
    }
    // A zero vector has a zero direction, so the dot product is 0 and acos gives 1/2.
    let dot = u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
    acos_over_pi(dot)
}

/// `acos(x) / pi` with `x` clamped to `[-1, 1]` (rounding can push a dot product of unit
/// vectors just outside).
#[inline]
pub fn acos_over_pi(x: f32) -> f32 {
    x.clamp(-1.0, 1.0).acos() * std::f32::consts::FRAC_1_PI
}

/// The relative length difference of eq. 6, `1 - min/max`; 0 when both lengths are 0.
#[inline]
pub fn length_term(lu: f32, lv: f32) -> f32 {
    let (lo, hi) = if lu < lv { (lu, lv) } else { (lv, lu) };
    if hi == 0.0 {
        0.0
    } else {
        1.0 - lo / hi
    }
}

impl Metric {
    /// The distance of one component (the summand of eq. 5 or 6, normalised to `[0, 1]`).
    #[inline]
    pub fn component(self, u: [f32; 3], lu: f32, v: [f32; 3], lv: f32) -> f32 {
        match self {
            Metric::Angle => d_v(u, lu, v, lv),
            Metric::AngleLength => 0.5 * (d_v(u, lu, v, lv) + length_term(lu, lv)),
        }
    }

    /// Eq. 5 / 6 over all components of two trajectories given as flat unit directions
    /// (`3 * c` values) and lengths (`c` values).
    #[inline]
    pub fn distance(self, ua: &[f32], la: &[f32], ub: &[f32], lb: &[f32]) -> f32 {
        let c = la.len();
        debug_assert!(ua.len() == 3 * c && ub.len() == 3 * c && lb.len() == c);
        if c == 0 {
            return 0.0;
        }
        let mut sum = 0.0f32;
        for k in 0..c {
            sum += self.component(unit3(ua, k), la[k], unit3(ub, k), lb[k]);
        }
        sum / c as f32
    }

    /// Eq. 5 / 6 restricted to the components `dims` (CLUSTERTRAJ steps 6-8, CLASSIFYTRAJ).
    #[inline]
    pub fn distance_on(self, dims: &[usize], ua: &[f32], la: &[f32], ub: &[f32], lb: &[f32]) -> f32 {
        if dims.is_empty() {
            return 0.0;
        }
        let mut sum = 0.0f32;
        for &k in dims {
            sum += self.component(unit3(ua, k), la[k], unit3(ub, k), lb[k]);
        }
        sum / dims.len() as f32
    }
}

#[inline]
fn unit3(u: &[f32], k: usize) -> [f32; 3] {
    [u[3 * k], u[3 * k + 1], u[3 * k + 2]]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn d_v_of_known_angles() {
        let x = [1.0, 0.0, 0.0];
        let y = [0.0, 1.0, 0.0];
        let mx = [-1.0, 0.0, 0.0];
        assert_eq!(d_v(x, 1.0, x, 2.0), 0.0);
        assert!((d_v(x, 1.0, y, 1.0) - 0.5).abs() < 1e-6);
        assert!((d_v(x, 1.0, mx, 1.0) - 1.0).abs() < 1e-6);
    }

    #[test]
    fn zero_vectors_are_defined() {
        let z = [0.0; 3];
        let x = [1.0, 0.0, 0.0];
        assert_eq!(d_v(z, 0.0, z, 0.0), 0.0);
        assert_eq!(d_v(z, 0.0, x, 1.0), 0.5);
        assert_eq!(Metric::AngleLength.component(z, 0.0, z, 0.0), 0.0);
        assert_eq!(Metric::AngleLength.component(z, 0.0, x, 1.0), 0.75);
    }

    #[test]
    fn eq6_adds_the_length_difference() {
        let x = [1.0, 0.0, 0.0];
        // same direction, half the length: (0 + 1 - 1/2) / 2
        assert!((Metric::AngleLength.component(x, 1.0, x, 2.0) - 0.25).abs() < 1e-6);
        assert_eq!(Metric::Angle.component(x, 1.0, x, 2.0), 0.0);
    }
}
