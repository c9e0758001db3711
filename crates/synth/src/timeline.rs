//! Building an episode frame by frame: standing, hand motions and walks, each appending frames
//! (25 Hz) and the labelled segments they produce (with the true motion boundaries; the label
//! noise is added later by the episode).

use rand::Rng;
use rand_chacha::ChaCha8Rng;

use super::kitchen::{Kitchen, Obj, Pose2};
use super::labels::{HandLabel, LabelledSegment, TrunkLabel};
use super::motion::{min_jerk, smooth01, MinJerkPath};
use super::skeleton::{arm_joints, render, stance_feet, BodyFrame, HandSpec};
use super::subject::{Hand, Subject};
use howmodels_core::trajectory::Point;

/// Frames per second of the simulated capture.
pub const FPS: f64 = 25.0;

/// What a labelled hand motion is.
#[derive(Clone, Copy, Debug)]
pub struct Tag {
    /// The label.
    pub action: HandLabel,
    /// Object acted on.
    pub object: Obj,
    /// Whether objects.csv names it.
    pub visible: bool,
    /// The generating shape family.
    pub family: &'static str,
}

/// An episode under construction.
pub struct Timeline<'a> {
    pub subject: &'a Subject,
    pub kitchen: &'a Kitchen,
    pub rng: &'a mut ChaCha8Rng,
    pub frames: Vec<BodyFrame>,
    pub trunk: Vec<TrunkLabel>,
    pub segments: Vec<LabelledSegment>,
    pub cur: BodyFrame,
    /// Objects held per hand.
    pub holding: [Option<Obj>; 2],
    gait: f64,
}

fn wrap(a: f64) -> f64 {
    let tau = std::f64::consts::TAU;
    (a + std::f64::consts::PI).rem_euclid(tau) - std::f64::consts::PI
}

impl<'a> Timeline<'a> {
    /// Starts standing at `pose`, hands at rest.
    pub fn new(subject: &'a Subject, kitchen: &'a Kitchen, rng: &'a mut ChaCha8Rng, pose: Pose2) -> Self {
        let cur = BodyFrame {
            pose,
            hands: [HandSpec::Rest { swing: 0.0 }; 2],
            feet: stance_feet(subject, &pose),
            bob: 0.0,
            gaze: pose.to_world([0.0, 1500.0, 800.0]),
        };
        Timeline {
            subject,
            kitchen,
            rng,
            frames: Vec::new(),
            trunk: Vec::new(),
            segments: Vec::new(),
            cur,
            holding: [None; 2],
            gait: 0.0,
        }
    }

    /// Frames for `secs` seconds (at least 2).
    pub fn frames_for(secs: f64) -> usize {
        ((secs * FPS).round() as usize).max(2)
    }

    fn push(&mut self, trunk: TrunkLabel) {
        self.frames.push(self.cur);
        self.trunk.push(trunk);
    }

    /// The index the next frame will get.
    pub fn next_frame(&self) -> usize {
        self.frames.len()
    }

    /// A uniform draw in `[lo, hi)`.
    pub fn u(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.rng.random::<f64>()
    }

    /// Stands still for `secs` seconds (hands keep their places).
    pub fn hold(&mut self, secs: f64) {
        for _ in 0..Self::frames_for(secs) {
            self.push(TrunkLabel::StandingStill);
        }
    }

    /// Stands still for a uniform random time in `[lo, hi)` seconds (may be zero frames).
    pub fn pause(&mut self, lo: f64, hi: f64) {
        let n = (self.u(lo, hi) * FPS).round() as usize;
        for _ in 0..n {
            self.push(TrunkLabel::StandingStill);
        }
    }

    /// Where the wrist of `hand` is now (world).
    pub fn hand_pos(&self, hand: Hand) -> Point {
        render(self.subject, &self.cur)[arm_joints(hand)[3]]
    }

    /// Where the wrist of `hand` would be at rest now.
    pub fn rest_pos(&self, hand: Hand) -> Point {
        let mut f = self.cur;
        f.hands[hand.index()] = HandSpec::Rest { swing: 0.0 };
        render(self.subject, &f)[arm_joints(hand)[3]]
    }

    /// The carry position of `hand` (in front of the belly) for a body pose, world.
    pub fn carry_pos(&self, hand: Hand, pose: &Pose2) -> Point {
        let h = self.subject.height;
        pose.to_world([hand.side() * 0.06 * h, 0.19 * h, 0.57 * h])
    }

    /// Moves `hand` along `path` (normalised time) over `secs` seconds, looking at `gaze`,
    /// recording a labelled segment when `tag` is given.
    pub fn move_hand(&mut self, hand: Hand, secs: f64, tag: Option<Tag>, gaze: Point, path: impl Fn(f64) -> Point) {
        let n = Self::frames_for(secs);
        let first = self.next_frame();
        let g0 = self.cur.gaze;
        for i in 1..=n {
            let t = i as f64 / n as f64;
            self.cur.hands[hand.index()] = HandSpec::At(path(t));
            let w = smooth01(3.0 * t);
            self.cur.gaze = [0, 1, 2].map(|a| g0[a] + (gaze[a] - g0[a]) * w);
            self.push(TrunkLabel::StandingStill);
        }
        if let Some(tag) = tag {
            self.record(hand, tag, first, first + n - 1);
        }
    }

    /// A minimum-jerk move of `hand` to `to`, optionally through `via` at time `t1`.
    pub fn move_to(&mut self, hand: Hand, secs: f64, tag: Option<Tag>, via: Option<(Point, f64)>, to: Point) {
        let from = self.hand_pos(hand);
        let path = match via {
            Some((v, t1)) => MinJerkPath::with_via(from, v, t1, to),
            None => MinJerkPath::new(from, to),
        };
        self.move_hand(hand, secs, tag, to, |t| path.at(t));
    }

    /// Moves `hand` back to rest (unlabelled) and lets it hang.
    pub fn retract(&mut self, hand: Hand, secs: f64) {
        let to = self.rest_pos(hand);
        let gaze = self.cur.gaze;
        let from = self.hand_pos(hand);
        let path = MinJerkPath::new(from, to);
        self.move_hand(hand, secs, None, gaze, |t| path.at(t));
        self.cur.hands[hand.index()] = HandSpec::Rest { swing: 0.0 };
    }

    /// Records a labelled segment over frames `a..=b`.
    pub fn record(&mut self, hand: Hand, tag: Tag, a: usize, b: usize) {
        self.segments.push(LabelledSegment {
            hand,
            action: tag.action,
            start: a,
            end: b,
            motion: (a, b),
            object: tag.object,
            object_in_file: tag.visible,
            family: tag.family,
        });
    }

    /// Walks to `target` (around the table if needed); held objects are carried in front of the
    /// belly (CarryingWhileLocomoting), free arms swing. Short steps between spots at a station
    /// are walks too.
    pub fn walk_to(&mut self, target: Pose2) {
        let h = self.subject.height;
        let start = self.cur.pose;
        let a = [start.pos[0], start.pos[1], 0.0];
        let b = [target.pos[0], target.pos[1], 0.0];
        let via = self.kitchen.detour(start.pos, target.pos, 250.0);
        let dist_of = |p: &[Point]| {
            p.windows(2).map(|w| ((w[1][0] - w[0][0]).powi(2) + (w[1][1] - w[0][1]).powi(2)).sqrt()).sum::<f64>()
        };
        let (path, dist) = match via {
            Some(v) => {
                let v = [v[0], v[1], 0.0];
                let d1 = dist_of(&[a, v]);
                let d = d1 + dist_of(&[v, b]);
                (MinJerkPath::with_via(a, v, d1 / d.max(1.0), b), d)
            }
            None => (MinJerkPath::new(a, b), dist_of(&[a, b])),
        };
        let turn = wrap(target.yaw - start.yaw).abs();
        let speed = self.subject.walk_speed * self.u(0.85, 1.15);
        let secs = (1.6 * dist / speed + 0.5 * turn + 0.5).max(0.8);
        let n = Self::frames_for(secs);
        let first = self.next_frame();
        let chord = (b[1] - a[1]).atan2(b[0] - a[0]);
        let stride = 0.8 * h;
        let mut prev = a;
        let v_ref = speed / FPS;
        for i in 1..=n {
            let t = i as f64 / n as f64;
            let p = path.at(t);
            let (q0, q1) = (path.at(t - 0.01), path.at(t + 0.01));
            let heading = if ((q1[0] - q0[0]).powi(2) + (q1[1] - q0[1]).powi(2)).sqrt() > 1.0 {
                (q1[1] - q0[1]).atan2(q1[0] - q0[0])
            } else {
                chord
            };
            let yaw = if dist < 150.0 {
                start.yaw + wrap(target.yaw - start.yaw) * min_jerk(t)
            } else {
                heading
                    + wrap(start.yaw - heading) * (1.0 - smooth01(t / 0.3))
                    + wrap(target.yaw - heading) * smooth01((t - 0.7) / 0.3)
            };
            let ds = ((p[0] - prev[0]).powi(2) + (p[1] - prev[1]).powi(2)).sqrt();
            prev = p;
            self.gait += ds / stride;
            let amp = (ds / v_ref).clamp(0.0, 1.0);
            let pose = Pose2 { pos: [p[0], p[1]], yaw };
            let mut feet = [[0.0; 3]; 2];
            for hand in Hand::BOTH {
                let phase = (self.gait + if hand == Hand::Left { 0.0 } else { 0.5 }).rem_euclid(1.0);
                let (y, lift) = if phase < 0.6 {
                    (0.5 - phase / 0.6, 0.0)
                } else {
                    let u = (phase - 0.6) / 0.4;
                    (-0.5 + smooth01(u), (std::f64::consts::PI * u).sin())
                };
                feet[hand.index()] = pose.to_world([
                    hand.side() * 0.055 * h,
                    -0.01 * h + y * stride * 0.5 * amp,
                    0.04 * h + 0.035 * h * lift * amp,
                ]);
            }
            self.cur.pose = pose;
            self.cur.feet = feet;
            self.cur.bob = -0.012 * h * amp * (std::f64::consts::TAU * 2.0 * self.gait).cos().abs();
            for hand in Hand::BOTH {
                self.cur.hands[hand.index()] = match self.holding[hand.index()] {
                    Some(_) => {
                        let c = self.carry_pos(hand, &pose);
                        HandSpec::At([c[0], c[1], c[2] + 0.5 * self.cur.bob])
                    }
                    None => {
                        let ph = self.gait + if hand == Hand::Left { 0.5 } else { 0.0 };
                        HandSpec::Rest { swing: amp * (std::f64::consts::TAU * ph).sin() }
                    }
                };
            }
            self.cur.gaze = pose.to_world([0.0, 2000.0, 0.45 * h]);
            self.push(TrunkLabel::HumanWalkingProcess);
        }
        self.cur.pose = target;
        self.cur.feet = stance_feet(self.subject, &target);
        self.cur.bob = 0.0;
        for hand in Hand::BOTH {
            if let Some(o) = self.holding[hand.index()] {
                self.cur.hands[hand.index()] = HandSpec::At(self.carry_pos(hand, &target));
                let tag = Tag { action: HandLabel::CarryingWhileLocomoting, object: o, visible: true, family: "carry" };
                self.record(hand, tag, first, first + n - 1);
            } else {
                self.cur.hands[hand.index()] = HandSpec::Rest { swing: 0.0 };
            }
        }
    }
}
