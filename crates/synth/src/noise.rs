//! Tracking noise of a markerless motion capture: a slowly drifting error per joint (an AR(1)
//! process, a few millimetres) plus white jitter, and occasional glitches where one joint of an
//! arm jumps away for a few frames.

use rand::Rng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};

use super::labels::LabelledSegment;
use super::skeleton::{arm_joints, NUM_JOINTS};
use howmodels_core::trajectory::Point;

/// Noise levels.
#[derive(Clone, Debug, PartialEq)]
pub struct NoiseParams {
    /// Standard deviation of the drifting error per axis, mm.
    pub drift_sd: f64,
    /// Frame-to-frame correlation of the drift (0 = white).
    pub drift_rho: f64,
    /// Standard deviation of the white jitter per axis, mm.
    pub white_sd: f64,
    /// Probability that a labelled segment contains a glitch of one arm joint.
    pub glitch_rate: f64,
}

impl Default for NoiseParams {
    fn default() -> Self {
        NoiseParams { drift_sd: 3.0, drift_rho: 0.9, white_sd: 1.0, glitch_rate: 0.025 }
    }
}

impl NoiseParams {
    /// No noise and no glitches.
    pub fn none() -> Self {
        NoiseParams { drift_sd: 0.0, drift_rho: 0.0, white_sd: 0.0, glitch_rate: 0.0 }
    }
}

/// A tracking glitch: `joint` is displaced by `offset` on frames `start..=end`.
#[derive(Clone, Debug, PartialEq)]
pub struct Glitch {
    /// Index into [`JOINTS`](super::skeleton::JOINTS).
    pub joint: usize,
    /// First frame.
    pub start: usize,
    /// Last frame, inclusive.
    pub end: usize,
    /// Displacement, mm.
    pub offset: Point,
}

/// Adds the noise to `poses` in place and returns the glitches it made.
pub fn add_noise(
    poses: &mut [[Point; NUM_JOINTS]],
    segments: &[LabelledSegment],
    p: &NoiseParams,
    rng: &mut ChaCha8Rng,
) -> Vec<Glitch> {
    let std = Normal::new(0.0, 1.0).expect("unit normal");
    if p.drift_sd > 0.0 || p.white_sd > 0.0 {
        // Millions of draws per data set: a small generator seeded from `rng` keeps this fast
        // in unoptimised builds too.
        let mut g = FastNormal::new(rng.random());
        let innov = p.drift_sd * (1.0 - p.drift_rho * p.drift_rho).max(0.0).sqrt();
        let mut drift = [[0.0f64; 3]; NUM_JOINTS];
        for d in drift.iter_mut().flatten() {
            *d = p.drift_sd * g.next();
        }
        for frame in poses.iter_mut() {
            for (jt, pt) in frame.iter_mut().enumerate() {
                for a in 0..3 {
                    let (e1, e2) = g.pair();
                    drift[jt][a] = p.drift_rho * drift[jt][a] + innov * e1;
                    pt[a] += drift[jt][a] + p.white_sd * e2;
                }
            }
        }
    }
    let mut glitches = Vec::new();
    for s in segments {
        if p.glitch_rate <= 0.0 || !rng.random_bool(p.glitch_rate.min(1.0)) {
            continue;
        }
        let [_, _, ua, ha, fi] = arm_joints(s.hand);
        let r = rng.random::<f64>();
        let joint = if r < 0.5 {
            ha
        } else if r < 0.75 {
            ua
        } else {
            fi
        };
        let len = rng.random_range(2..=8usize).min(s.len());
        let start = s.start + rng.random_range(0..=(s.len() - len));
        let end = start + len - 1;
        let mag = rng.random_range(80.0..250.0);
        let dir: [f64; 3] = [std.sample(rng), std.sample(rng), std.sample(rng)];
        let n = (dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]).sqrt().max(1e-9);
        let offset = dir.map(|v| v / n * mag);
        let last = end.min(poses.len().saturating_sub(1));
        for frame in &mut poses[start..=last] {
            for a in 0..3 {
                frame[joint][a] += offset[a];
                if joint == ha {
                    frame[fi][a] += offset[a];
                }
            }
        }
        glitches.push(Glitch { joint, start, end, offset });
    }
    glitches
}

/// Standard normal draws: SplitMix64 uniforms through the Box-Muller transform.
struct FastNormal {
    state: u64,
    spare: Option<f64>,
}

impl FastNormal {
    fn new(seed: u64) -> Self {
        FastNormal { state: seed, spare: None }
    }

    fn uniform(&mut self) -> f64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        // In (0, 1]: never 0, so the logarithm is finite.
        ((z >> 11) as f64 + 1.0) / (1u64 << 53) as f64
    }

    fn pair(&mut self) -> (f64, f64) {
        let r = (-2.0 * self.uniform().ln()).sqrt();
        let (s, c) = (std::f64::consts::TAU * self.uniform()).sin_cos();
        (r * c, r * s)
    }

    fn next(&mut self) -> f64 {
        if let Some(v) = self.spare.take() {
            return v;
        }
        let (a, b) = self.pair();
        self.spare = Some(b);
        a
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fast_normal_has_unit_moments() {
        let mut g = FastNormal::new(42);
        let n = 200_000;
        let v: Vec<f64> = (0..n).map(|_| g.next()).collect();
        let mean = v.iter().sum::<f64>() / n as f64;
        let var = v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64;
        assert!(mean.abs() < 0.01 && (var - 1.0).abs() < 0.02, "{mean} {var}");
    }
}
