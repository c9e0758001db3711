//! The four simulated subjects: body height, arm length, handedness, walking speed.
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
}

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
            },
            Subject {
                height: 1640.0,
                arm_scale: 0.96,
                dominant: Hand::Right,
                preference: 0.75,
                walk_speed: 950.0,
                tempo: 1.12,
            },
            Subject {
                height: 1860.0,
                arm_scale: 1.05,
                dominant: Hand::Left,
                preference: 0.68,
                walk_speed: 1200.0,
                tempo: 0.92,
            },
            Subject {
                height: 1720.0,
                arm_scale: 0.98,
                dominant: Hand::Right,
                preference: 0.62,
                walk_speed: 1000.0,
                tempo: 1.05,
            },
        ]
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
