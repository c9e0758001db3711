//! The synthetic kitchen: a simulator of table-setting episodes in the TUM Kitchen Data Set
//! layout (`notes/tum-kitchen-format.md`), used because the real recordings are not reachable.
//!
//! Four subjects of different height, arm length and handedness set a table in a kitchen with
//! a tall cupboard (door handle and shelves up high), a counter with a low drawer and a cutlery
//! tray, and a table with four place settings ([`kitchen`], [`subject`]). Each episode is a
//! scripted table-setting sequence ([`episode`]) of walks, door and drawer operations, reaching,
//! taking, carrying, lowering and releasing with both hands; hand paths are minimum-jerk with via
//! points ([`motion`]) and the whole 28-joint skeleton follows them ([`skeleton`]). Tracking
//! noise, glitches and label boundaries that do not match the motion ([`noise`],
//! [`episode::jitter_labels`]) make it a test, not a flattering demo.
//!
//! # Example
//!
//! ```
//! use howmodels_synth::{generate, HandLabel, SynthParams};
//!
//! let data = generate(&SynthParams { episodes: 2, subjects: 2, ..SynthParams::default() })?;
//! let reaching = data.segments(HandLabel::Reaching);
//! assert!(!reaching.is_empty());
//! // The same seed gives the same data set.
//! let again = generate(&SynthParams { episodes: 2, subjects: 2, ..SynthParams::default() })?;
//! assert_eq!(again.segments(HandLabel::Reaching), reaching);
//! # Ok::<(), howmodels_synth::Error>(())
//! ```
//!
//! Conventions where the layout is silent:
//! - episodes are named `<subject>-<n>`, subject-major: with 20 episodes and 4 subjects,
//!   `0-0 .. 0-4`, `1-0 .. 1-4`, ...; `instance` counts frames from 0, `time` is seconds from 0
//!   at 25 Hz with a sub-millisecond timestamp jitter;
//! - idle frames (holding, waiting, bringing the hand back to rest) have no hand label: both
//!   labels.csv and objects.csv are empty there; every frame has a trunk label;
//! - objects.csv names the object acted on during every labelled segment, except some Reaching
//!   segments for an object (about 40%), where it is empty: the loader then takes the object
//!   from the following TakingSomething segment;
//! - next to the episodes, `ground_truth.csv` has one row per labelled segment
//!   (`episode,hand,action,start,end,objectActedOn,family`, `start`/`end` the first and last
//!   instance of the label run), `glitches.csv` the tracking glitches and `subjects.csv` the
//!   subjects.
//!
//! Validation (`tests/synth.rs`): on the default data set (20 episodes, 4 subjects, seed 0,
//! 160 Reaching segments) CLUSTERTRAJ with `ClusterParams::default()` and
//! `Preprocess::default()` finds the five Reaching families of [`episode`] with an adjusted
//! Rand index of 1.0 (seeds 1-7: 1.0); the person stands at different angles, so without the
//! shoulder frame the paper's outlier test (2 sigma at every node) removes and misplaces part of
//! that spread (ARI 0.84). Tracking noise and label jitter are what keep the
//! families' cohesion (eq. 11) near 0.1 instead of 0.05. LoweringAnObject is less separable
//! (ARI 0.55-0.70), as in the paper's Fig. 7.

pub mod episode;
pub mod kitchen;
pub mod labels;
pub mod motion;
pub mod noise;
pub mod skeleton;
pub mod subject;
mod timeline;
pub mod write;

use howmodels_io::tum_vocab::HandNames;
use std::collections::BTreeMap;

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};
use rayon::prelude::*;

use howmodels_core::trajectory::{observable, Point, Segment, SegmentSource};
/// The simulator's errors are the formats' ([`howmodels_io::Error`]): it writes the TUM Kitchen
/// layout, and refuses parameters with the core's [`howmodels_core::Error::Param`] inside.
pub use howmodels_io::{Error, Result};

pub use episode::reach_family;
pub use kitchen::{Kitchen, Obj, Pose2};
pub use labels::{HandLabel, LabelledSegment, TrunkLabel};
pub use noise::{Glitch, NoiseParams};
pub use skeleton::{JOINTS, NUM_JOINTS};
pub use subject::{Hand, Subject};
pub use timeline::FPS;
pub use write::{write, write_dataset, Summary};

/// What to generate.
#[derive(Clone, Debug, PartialEq)]
pub struct SynthParams {
    /// Number of episodes (default 20, as in the paper).
    pub episodes: usize,
    /// Number of subjects, 1 to [`subject::MAX_SUBJECTS`] (default 4: the roster; more are
    /// drawn around it with personal ways of reaching, [`Subject::population`]).
    pub subjects: usize,
    /// Seed of every random choice; the same seed gives byte-identical files.
    pub seed: u64,
    /// Tracking noise and glitches.
    pub noise: NoiseParams,
    /// Whether label boundaries deviate from the motion (as in the real data).
    pub label_noise: bool,
}

impl Default for SynthParams {
    fn default() -> Self {
        SynthParams { episodes: 20, subjects: 4, seed: 0, noise: NoiseParams::default(), label_noise: true }
    }
}

impl SynthParams {
    /// Checks the parameters.
    pub fn validate(&self) -> Result<()> {
        if self.episodes == 0 || self.episodes > 10_000 {
            return Err(Error::param("episodes", format!("{} must be in 1..=10000", self.episodes)));
        }
        let n = subject::MAX_SUBJECTS;
        if self.subjects == 0 || self.subjects > n {
            return Err(Error::param("subjects", format!("{} must be in 1..={n}", self.subjects)));
        }
        let n = &self.noise;
        let ok = |v: f64| v.is_finite() && v >= 0.0;
        if !ok(n.drift_sd)
            || !ok(n.white_sd)
            || !(0.0..1.0).contains(&n.drift_rho)
            || !(0.0..=1.0).contains(&n.glitch_rate)
        {
            return Err(Error::param(
                "noise",
                "standard deviations must be >= 0, drift_rho in [0, 1), glitch_rate in [0, 1]",
            ));
        }
        Ok(())
    }

    /// The subject index and within-subject number of episode `k` (subject-major, balanced).
    pub fn episode_subject(&self, k: usize) -> (usize, usize) {
        let s = k * self.subjects / self.episodes;
        let first = (0..self.episodes).find(|&i| i * self.subjects / self.episodes == s).unwrap_or(0);
        (s, k - first)
    }
}

/// One simulated episode, in memory.
#[derive(Clone, Debug)]
pub struct Episode {
    /// Directory name, `<subject>-<n>`.
    pub name: String,
    /// Index into [`Dataset::subjects`].
    pub subject: usize,
    /// Timestamps in seconds, one per frame (frame `i` is `instance` `i`).
    pub time: Vec<f64>,
    /// The 28 joints per frame, world frame, millimetres, in [`JOINTS`] order (with noise).
    pub poses: Vec<[Point; NUM_JOINTS]>,
    /// The trunk label of every frame.
    pub trunk: Vec<TrunkLabel>,
    /// The labelled hand segments (label runs after boundary noise), ordered by start.
    pub segments: Vec<LabelledSegment>,
    /// The tracking glitches added.
    pub glitches: Vec<Glitch>,
}

impl Episode {
    /// Number of frames.
    pub fn frames(&self) -> usize {
        self.time.len()
    }

    /// The hand label of every frame (`None` = empty).
    pub fn hand_labels(&self, hand: Hand) -> Vec<Option<HandLabel>> {
        let mut v = vec![None; self.frames()];
        for s in self.segments.iter().filter(|s| s.hand == hand) {
            v[s.start..=s.end].iter_mut().for_each(|x| *x = Some(s.action));
        }
        v
    }

    /// The object of every frame as written to objects.csv (`None` = empty).
    pub fn hand_objects(&self, hand: Hand) -> Vec<Option<Obj>> {
        let mut v = vec![None; self.frames()];
        for s in self.segments.iter().filter(|s| s.hand == hand && s.object_in_file) {
            v[s.start..=s.end].iter_mut().for_each(|x| *x = Some(s.object));
        }
        v
    }

    /// A labelled segment as a core [`Segment`]: the wrist (HAL / HAR) between the label
    /// boundaries, SBL / SBR as shoulders, `objectActedOn` (ground truth) and `bodyPartsUsed`
    /// as observables. The id is `<episode>/<hand>/<start>`.
    pub fn to_segment(&self, s: &LabelledSegment) -> Segment {
        let wrist = skeleton::arm_joints(s.hand)[3];
        let frames = &self.poses[s.start..=s.end];
        let mut observables = BTreeMap::new();
        observables.insert(observable::OBJECT_ACTED_ON.to_string(), s.object.name().to_string());
        observables.insert(observable::BODY_PARTS_USED.to_string(), s.hand.body_part().to_string());
        Segment {
            id: format!("{}/{}/{}", self.name, s.hand.column(), s.start),
            action: s.action.as_str().to_string(),
            points: frames.iter().map(|f| f[wrist]).collect(),
            left_shoulder: Some(frames.iter().map(|f| f[skeleton::j::SBL]).collect()),
            right_shoulder: Some(frames.iter().map(|f| f[skeleton::j::SBR]).collect()),
            observables,
            source: Some(SegmentSource {
                episode: self.name.clone(),
                hand: s.hand.column().to_string(),
                start: s.start as i64,
                end: s.end as i64,
            }),
        }
    }
}

/// One row of ground_truth.csv.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct GroundTruth {
    /// Episode name.
    pub episode: String,
    /// `lefthand` / `righthand`.
    pub hand: &'static str,
    /// Hand label.
    pub action: &'static str,
    /// First instance of the label run.
    pub start: usize,
    /// Last instance of the label run.
    pub end: usize,
    /// Object acted on (always given, also where objects.csv is empty).
    pub object: &'static str,
    /// Generating family.
    pub family: &'static str,
}

/// A whole simulated data set, in memory.
#[derive(Clone, Debug)]
pub struct Dataset {
    /// The subjects, indexed by [`Episode::subject`].
    pub subjects: Vec<Subject>,
    /// The episodes in name order.
    pub episodes: Vec<Episode>,
}

impl Dataset {
    /// One row per labelled segment, in episode order.
    pub fn ground_truth(&self) -> Vec<GroundTruth> {
        self.episodes
            .iter()
            .flat_map(|e| {
                e.segments.iter().map(|s| GroundTruth {
                    episode: e.name.clone(),
                    hand: s.hand.column(),
                    action: s.action.as_str(),
                    start: s.start,
                    end: s.end,
                    object: s.object.name(),
                    family: s.family,
                })
            })
            .collect()
    }

    /// All segments with one label as core [`Segment`]s, with their family.
    pub fn segments(&self, action: HandLabel) -> Vec<(Segment, &'static str)> {
        self.episodes
            .iter()
            .flat_map(|e| e.segments.iter().filter(|s| s.action == action).map(|s| (e.to_segment(s), s.family)))
            .collect()
    }
}

/// Simulates the data set.
pub fn generate(p: &SynthParams) -> Result<Dataset> {
    p.validate()?;
    let subjects = Subject::population(p.subjects, p.seed);
    let kitchen = Kitchen::default();
    let episodes = (0..p.episodes)
        .into_par_iter()
        .map(|k| {
            let (si, n) = p.episode_subject(k);
            simulate_episode(
                format!("{si}-{n}"),
                si,
                &subjects[si],
                &kitchen,
                p,
                howmodels_core::seed::mix(p.seed, k as u64),
            )
        })
        .collect();
    Ok(Dataset { subjects, episodes })
}

fn simulate_episode(
    name: String,
    si: usize,
    subject: &Subject,
    kitchen: &Kitchen,
    p: &SynthParams,
    seed: u64,
) -> Episode {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let seat = kitchen.seats()[rng.random_range(0..4)];
    let (frames, trunk, mut segments) = {
        let mut tl = timeline::Timeline::new(subject, kitchen, &mut rng, seat);
        episode::Script::run(&mut tl, seat);
        (tl.frames, tl.trunk, tl.segments)
    };
    let n = frames.len();
    if p.label_noise {
        episode::jitter_labels(&mut segments, n, &mut rng);
    } else {
        segments.sort_by_key(|s| (s.start, s.hand));
    }
    let mut poses: Vec<[Point; NUM_JOINTS]> = frames.iter().map(|f| skeleton::render(subject, f)).collect();
    let glitches = noise::add_noise(&mut poses, &segments, &p.noise, &mut rng);
    let jitter = Normal::new(0.0, 0.0004).expect("valid normal");
    let time = (0..n)
        .map(|i| if i == 0 { 0.0 } else { i as f64 / FPS + f64::clamp(jitter.sample(&mut rng), -0.0015, 0.0015) })
        .collect();
    Episode { name, subject: si, time, poses, trunk, segments, glitches }
}
