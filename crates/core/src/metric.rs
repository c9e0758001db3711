//! Paper III-A, eq. 3-6: the angle distance of step vectors and the trajectory distances.
//!
//! All functions work on unit directions and lengths as stored in a
//! [`StepSet`](crate::trajectory::StepSet). Every value is in `[0, 1]` and never NaN.
//!
//! The trajectory distances are the hot kernel of clustering (cohesion and outliers evaluate
//! it for every pair). They run over 8 independent `f32` lanes with a branch-free polynomial
//! arc cosine so that the compiler vectorises them; see [`acos_over_pi_fast`] for its accuracy.

use serde::{Deserialize, Serialize};

use crate::trajectory::Steps;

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

/// `acos(x) / pi` by Abramowitz and Stegun 4.4.45 (`|error| <= 6.7e-5` rad, i.e. `2.2e-5` in
/// d_v's units, exact at `x = 1`), branch-free so that it vectorises; `x` is clamped to `[-1, 1]`.
#[inline(always)]
pub fn acos_over_pi_fast(x: f32) -> f32 {
    let ax = x.abs().min(1.0);
    let p = ((-0.018_729_3 * ax + 0.074_261_0) * ax - 0.212_114_4) * ax + 1.570_728_8;
    let r = (1.0 - ax).sqrt() * p;
    let r = if x < 0.0 { std::f32::consts::PI - r } else { r };
    r * std::f32::consts::FRAC_1_PI
}

/// Lanes of the distance kernels.
const LANES: usize = 8;

impl Metric {
    /// The distance of one component (the summand of eq. 5 or 6, normalised to `[0, 1]`).
    #[inline]
    pub fn component(self, u: [f32; 3], lu: f32, v: [f32; 3], lv: f32) -> f32 {
        match self {
            Metric::Angle => d_v(u, lu, v, lv),
            Metric::AngleLength => 0.5 * (d_v(u, lu, v, lv) + length_term(lu, lv)),
        }
    }

    /// Eq. 5 / 6 over all components of two trajectories.
    #[inline]
    pub fn distance(self, a: Steps<'_>, b: Steps<'_>) -> f32 {
        let c = a.len.len();
        if c == 0 {
            return 0.0;
        }
        simd::sum(self, a, b) / c as f32
    }

    /// Eq. 5 / 6 restricted to the components `dims` (CLUSTERTRAJ steps 6-8, CLASSIFYTRAJ),
    /// in any order (`split_components` gives them ascending). Each run of consecutive
    /// components is summed by the vector kernel of [`Metric::distance`], so all components give
    /// exactly `distance` and a subset the same summands (the polynomial arc cosine); the
    /// components chosen by their Hopkins index come in long runs (at the root often all of
    /// them), and 2-means evaluates this for every member in every iteration.
    #[inline]
    pub fn distance_on(self, dims: &[usize], a: Steps<'_>, b: Steps<'_>) -> f32 {
        if dims.is_empty() {
            return 0.0;
        }
        let mut sum = 0.0f32;
        let mut start = 0;
        while start < dims.len() {
            let mut end = start + 1;
            while end < dims.len() && dims[end] == dims[end - 1] + 1 {
                end += 1;
            }
            let run = dims[start]..dims[end - 1] + 1;
            sum += simd::sum(self, a.range(run.clone()), b.range(run));
            start = end;
        }
        sum / dims.len() as f32
    }
}

/// d_v from the dot product of unit directions: a zero vector's direction is zero, so one zero
/// gives `acos(0)/pi = 1/2`; both zero is handled by the caller's mask.
#[inline(always)]
fn dot_term(dot: f32) -> f32 {
    acos_over_pi_fast(dot)
}

#[inline(always)]
fn fast_length_term(la: f32, lb: f32) -> f32 {
    let hi = la.max(lb);
    let lo = la.min(lb);
    if hi > 0.0 {
        1.0 - lo / hi
    } else {
        0.0
    }
}

/// The sum over the components of eq. 5 / 6's summands, in the widest vector unit the CPU has.
#[inline(always)]
fn component_sum(m: Metric, a: Steps<'_>, b: Steps<'_>) -> f32 {
    match m {
        Metric::Angle => lanes(a, b, |dot, _, _| dot_term(dot)),
        Metric::AngleLength => lanes(a, b, |dot, la, lb| 0.5 * (dot_term(dot) + fast_length_term(la, lb))),
    }
}

/// Runtime dispatch of [`component_sum`]: the same code compiled for AVX2 (8 lanes in one
/// register) when the CPU has it, for the baseline x86-64 (two SSE registers per 8 lanes)
/// otherwise. The arithmetic is the same either way: no fused multiply-add, so the result is
/// bit-identical whichever is taken (the tests compare them).
mod simd {
    use super::{component_sum, Metric, Steps};

    #[inline]
    pub(super) fn sum(m: Metric, a: Steps<'_>, b: Steps<'_>) -> f32 {
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("avx2") {
                // SAFETY: the CPU has AVX2 (checked just above).
                return unsafe { sum_avx2(m, a, b) };
            }
        }
        component_sum(m, a, b)
    }

    /// The baseline code path, for the tests.
    #[cfg(test)]
    pub(super) fn sum_baseline(m: Metric, a: Steps<'_>, b: Steps<'_>) -> f32 {
        component_sum(m, a, b)
    }

    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2")]
    fn sum_avx2(m: Metric, a: Steps<'_>, b: Steps<'_>) -> f32 {
        component_sum(m, a, b)
    }
}

/// Sums `f(dot, len_a, len_b)` over the components in 8 independent lanes; a component where
/// both vectors are zero contributes 0.
#[inline(always)]
fn lanes(a: Steps<'_>, b: Steps<'_>, f: impl Fn(f32, f32, f32) -> f32) -> f32 {
    let c = a.len.len();
    let (ax, ay, az, al) = (&a.x[..c], &a.y[..c], &a.z[..c], &a.len[..c]);
    let (bx, by, bz, bl) = (&b.x[..c], &b.y[..c], &b.z[..c], &b.len[..c]);
    let mut acc = [0.0f32; LANES];
    let full = c - c % LANES;
    for base in (0..full).step_by(LANES) {
        // Fixed-size chunks: one bounds check per chunk, none per lane, so the lanes vectorise.
        let chunk = |s: &[f32]| -> [f32; LANES] { s[base..base + LANES].try_into().expect("chunk of LANES") };
        let (x1, y1, z1, l1) = (chunk(ax), chunk(ay), chunk(az), chunk(al));
        let (x2, y2, z2, l2) = (chunk(bx), chunk(by), chunk(bz), chunk(bl));
        for j in 0..LANES {
            let dot = x1[j] * x2[j] + y1[j] * y2[j] + z1[j] * z2[j];
            let v = f(dot, l1[j], l2[j]);
            acc[j] += if l1[j] == 0.0 && l2[j] == 0.0 { 0.0 } else { v };
        }
    }
    let mut sum: f32 = acc.iter().sum();
    for k in full..c {
        let dot = ax[k] * bx[k] + ay[k] * by[k] + az[k] * bz[k];
        let v = f(dot, al[k], bl[k]);
        sum += if al[k] == 0.0 && bl[k] == 0.0 { 0.0 } else { v };
    }
    sum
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
    fn the_fast_arc_cosine_is_within_its_bound() {
        for i in 0..=20_000 {
            let x = -1.0 + i as f32 / 10_000.0;
            let exact = (x as f64).acos() / std::f64::consts::PI;
            assert!((f64::from(acos_over_pi_fast(x)) - exact).abs() < 2.5e-5, "{x}");
        }
        assert_eq!(acos_over_pi_fast(1.0), 0.0);
        assert_eq!(acos_over_pi_fast(1.5), 0.0);
    }

    #[test]
    fn the_lane_kernel_equals_the_component_sum() {
        use crate::trajectory::StepSet;
        let a: Vec<[f64; 3]> =
            (0..19).map(|k| [k as f64, 1.0 - k as f64 * 0.3, if k % 5 == 0 { 0.0 } else { 0.5 }]).collect();
        let mut b: Vec<[f64; 3]> = (0..19).map(|k| [(k as f64).sin(), (k as f64).cos(), 0.2]).collect();
        b[3] = [0.0; 3];
        b[0] = [0.0; 3];
        let mut s = StepSet::with_components(19);
        s.push(&a);
        s.push(&b);
        for m in [Metric::Angle, Metric::AngleLength] {
            let slow: f32 =
                (0..19).map(|k| m.component(s.unit(0, k), s.norm(0, k), s.unit(1, k), s.norm(1, k))).sum::<f32>()
                    / 19.0;
            let fast = m.distance(s.view(0), s.view(1));
            assert!((slow - fast).abs() < 5e-5, "{m:?}: {slow} vs {fast}");
            let all: Vec<usize> = (0..19).collect();
            assert_eq!(m.distance_on(&all, s.view(0), s.view(1)), fast, "{m:?}: all components are `distance`");
            // Runs of consecutive components and single ones, ascending or not: the mean of
            // those components' summands.
            for dims in [vec![0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 12, 13, 18], vec![17], vec![9, 3, 4, 5], vec![2, 3, 11]] {
                let exact: f32 = dims
                    .iter()
                    .map(|&k| m.component(s.unit(0, k), s.norm(0, k), s.unit(1, k), s.norm(1, k)))
                    .sum::<f32>()
                    / dims.len() as f32;
                let got = m.distance_on(&dims, s.view(0), s.view(1));
                assert!((got - exact).abs() < 5e-5, "{m:?} on {dims:?}: {got} vs {exact}");
            }
            assert_eq!(m.distance_on(&[], s.view(0), s.view(1)), 0.0);
        }
    }

    #[test]
    fn every_code_path_gives_the_same_bits() {
        use crate::trajectory::StepSet;
        let mut s = StepSet::with_components(99);
        for t in 0..20 {
            let steps: Vec<[f64; 3]> = (0..99)
                .map(|k| {
                    let a = (t * 31 + k * 7) as f64;
                    if (t + k) % 13 == 0 {
                        [0.0; 3]
                    } else {
                        [a.sin(), a.cos() * 0.5, (a * 0.3).sin() * 0.2]
                    }
                })
                .collect();
            s.push(&steps);
        }
        for m in [Metric::Angle, Metric::AngleLength] {
            for i in 0..20 {
                for j in 0..20 {
                    let (a, b) = (s.view(i), s.view(j));
                    assert_eq!(simd::sum(m, a, b).to_bits(), simd::sum_baseline(m, a, b).to_bits(), "{m:?} {i} {j}");
                }
            }
        }
    }

    #[test]
    fn eq6_adds_the_length_difference() {
        let x = [1.0, 0.0, 0.0];
        // same direction, half the length: (0 + 1 - 1/2) / 2
        assert!((Metric::AngleLength.component(x, 1.0, x, 2.0) - 0.25).abs() < 1e-6);
        assert_eq!(Metric::Angle.component(x, 1.0, x, 2.0), 0.0);
    }
}
