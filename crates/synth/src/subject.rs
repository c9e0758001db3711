//! The simulated subjects: body height, arm length, handedness, walking speed, a personal way
//! of reaching.
//!
//! The first four are the [`Subject::roster`] of the default data set; more subjects
//! ([`Subject::population`]) are drawn, seeded, around them, each with a personal bias of the
//! reaching paths ([`Subject::style`]): people of a larger set differ in how they reach as real
//! people do, so that a method whose cluster count grows with the number of people shows it on
//! the simulator too (`crates/cli/tests/synth.rs`, 4 / 8 / 16 subjects).
//!
//! Segment lengths are proportions of the body height (Drillis and Contini's anthropometric
//! table, rounded); the arm is scaled by a per-subject factor so that two subjects of the same
//! height can still differ in reach.

pub use howmodels_core::trajectory::Hand;

/// One simulated person.
#[derive(Clone, Debug, PartialEq)]
pub struct Subject {
    /// Body height in millimetres.
    pub height: f64,
    /// Arm length factor relative to the height-proportional arm (1 = average).
    pub arm_scale: f64,
    /// The preferred hand.
    pub dominant: Hand,
    /// Probability of using the preferred hand where either would do.
    pub preference: f64,
    /// Mean walking speed in mm/s.
    pub walk_speed: f64,
    /// Movement tempo: durations of hand motions are multiplied by this.
    pub tempo: f64,
    /// Personal bias of every reach's via point: added to its fractions of the displacement
    /// (forward, sideways, up) and to its timing (share of the duration). Zero for the roster;
    /// drawn for the rest of a population with a standard deviation of 0.03, about the
    /// within-person jitter of the via fractions (uniform +-0.06, sd 0.035).
    pub style: [f64; 4],
}

/// Largest population [`Subject::population`] draws.
pub const MAX_SUBJECTS: usize = 64;

impl Subject {
    /// The simulated subjects: four people of different height, arm length and handedness.
    pub fn roster() -> [Subject; 4] {
        [
            Subject {
                height: 1790.0,
                arm_scale: 1.00,
                dominant: Hand::Right,
                preference: 0.70,
                walk_speed: 1100.0,
                tempo: 1.00,
                style: [0.0; 4],
            },
            Subject {
                height: 1640.0,
                arm_scale: 0.96,
                dominant: Hand::Right,
                preference: 0.75,
                walk_speed: 950.0,
                tempo: 1.12,
                style: [0.0; 4],
            },
            Subject {
                height: 1860.0,
                arm_scale: 1.05,
                dominant: Hand::Left,
                preference: 0.68,
                walk_speed: 1200.0,
                tempo: 0.92,
                style: [0.0; 4],
            },
            Subject {
                height: 1720.0,
                arm_scale: 0.98,
                dominant: Hand::Right,
                preference: 0.62,
                walk_speed: 1000.0,
                tempo: 1.05,
                style: [0.0; 4],
            },
        ]
    }

    /// `n` subjects (at most [`MAX_SUBJECTS`]): the roster's first ones, then people drawn with
    /// `seed`: height N(1740, 80) mm within 1550-1950, arm factor 0.94-1.06, right-handed with
    /// probability 0.85, preference 0.6-0.8, walking 900-1250 mm/s, tempo 0.88-1.15 (the
    /// roster's ranges, a little wider), and a [`style`](Subject::style).
    pub fn population(n: usize, seed: u64) -> Vec<Subject> {
        use rand::{Rng, SeedableRng};
        use rand_distr::{Distribution, Normal};
        let roster = Subject::roster();
        let mut out: Vec<Subject> = roster.iter().take(n).cloned().collect();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(howmodels_core::seed::mix(seed, 0x5_0b1e));
        let height = Normal::new(1740.0, 80.0).expect("valid normal");
        let style = Normal::new(0.0, 0.03).expect("valid normal");
        while out.len() < n.min(MAX_SUBJECTS) {
            let h: f64 = height.sample(&mut rng);
            out.push(Subject {
                height: h.clamp(1550.0, 1950.0),
                arm_scale: rng.random_range(0.94..1.06),
                dominant: if rng.random_bool(0.85) { Hand::Right } else { Hand::Left },
                preference: rng.random_range(0.6..0.8),
                walk_speed: rng.random_range(900.0..1250.0),
                tempo: rng.random_range(0.88..1.15),
                style: [0; 4].map(|_| style.sample(&mut rng)),
            });
        }
        out
    }

    /// Upper-arm length (shoulder joint OA to elbow UA), mm.
    pub fn upper_arm(&self) -> f64 {
        0.186 * self.height * self.arm_scale
    }
    /// Forearm length (elbow UA to wrist HA), mm.
    pub fn forearm(&self) -> f64 {
        0.146 * self.height * self.arm_scale
    }
    /// Hand length (wrist HA to fingertip FI), mm.
    pub fn hand_length(&self) -> f64 {
        0.108 * self.height * self.arm_scale
    }
    /// Shoulder joint to wrist with the arm straight, mm.
    pub fn arm_length(&self) -> f64 {
        self.upper_arm() + self.forearm()
    }
}
