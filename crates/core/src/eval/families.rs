//! Labelled trajectory families: four reaching-like shapes (straight, curved to the left, up,
//! down) with tracking noise, varying speed, length, scale and placement (a rotation of the whole
//! scene about z with matching shoulders), and optional tracking glitches.

use crate::trajectory::Segment;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};

/// The shape of a family: a path from the start to the end (both fixed) in a person's frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Family {
    Straight,
    CurvedLeft,
    Up,
    Down,
}

pub const ALL: [Family; 4] = [Family::Straight, Family::CurvedLeft, Family::Up, Family::Down];

/// A point of family `f` at s in [0, 1] (metres), before noise.
fn shape(f: Family, s: f64) -> [f64; 3] {
    let bump = (std::f64::consts::PI * s).sin();
    match f {
        // Forward 0.5 m.
        Family::Straight => [0.0, 0.5 * s, 1.0],
        // Forward, bulging 0.25 m to the left.
        Family::CurvedLeft => [-0.25 * bump, 0.5 * s, 1.0],
        // Forward and 0.3 m up, arching.
        Family::Up => [0.05 * bump, 0.35 * s, 1.0 + 0.3 * s + 0.1 * bump],
        // Forward and 0.3 m down.
        Family::Down => [0.05 * bump, 0.35 * s, 1.0 - 0.3 * s - 0.1 * bump],
    }
}

/// `per_family` noisy segments of each family in `fams`, with varying speed, length and a
/// random placement (translation, scale, rotation about z with matching shoulders); `glitches`
/// of them get a tracking glitch (a run of frames jumping away).
pub fn families(fams: &[Family], per_family: usize, glitches: usize, seed: u64) -> (Vec<Segment>, Vec<Family>) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let noise = Normal::new(0.0, 0.004).unwrap();
    let mut segs = Vec::new();
    let mut labels = Vec::new();
    for i in 0..per_family * fams.len() {
        let f = fams[i % fams.len()];
        let n: usize = rng.random_range(30..60);
        let speed_skew: f64 = rng.random_range(0.7..1.4);
        let scale: f64 = rng.random_range(0.8..1.2);
        let theta: f64 = rng.random_range(0.0..std::f64::consts::TAU);
        let (tx, ty) = (rng.random_range(-3.0..3.0), rng.random_range(-3.0..3.0));
        let rot = |p: [f64; 3]| {
            let (c, s) = (theta.cos(), theta.sin());
            [tx + c * p[0] - s * p[1], ty + s * p[0] + c * p[1], p[2]]
        };
        let points: Vec<[f64; 3]> = (0..n)
            .map(|k| {
                let t = k as f64 / (n - 1) as f64;
                // Minimum-jerk-like time warping with a per-segment skew.
                let u = t.powf(speed_skew);
                let s = 10.0 * u.powi(3) - 15.0 * u.powi(4) + 6.0 * u.powi(5);
                let p = shape(f, s);
                let p = [
                    scale * p[0] + noise.sample(&mut rng),
                    scale * p[1] + noise.sample(&mut rng),
                    scale * p[2] + noise.sample(&mut rng),
                ];
                rot(p)
            })
            .collect();
        let left = vec![rot([-0.2, -0.1, 1.4]); n];
        let right = vec![rot([0.2, -0.1, 1.4]); n];
        let mut seg = Segment::new(format!("t{i}"), points);
        seg.action = "Reaching".into();
        seg.left_shoulder = Some(left);
        seg.right_shoulder = Some(right);
        segs.push(seg);
        labels.push(f);
    }
    for g in 0..glitches.min(segs.len()) {
        let i = (g * 7919) % segs.len();
        let n = segs[i].points.len();
        let (a, b) = (n / 4, n / 2);
        let dir: f64 = rng.random_range(0.0..std::f64::consts::TAU);
        for k in a..b {
            let w = ((k - a) as f64 / (b - a) as f64 * std::f64::consts::PI).sin();
            segs[i].points[k][0] += 0.6 * w * dir.cos();
            segs[i].points[k][1] += 0.6 * w * dir.sin();
            segs[i].points[k][2] += 0.4 * w;
        }
    }
    (segs, labels)
}
