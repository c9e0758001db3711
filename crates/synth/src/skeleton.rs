//! The 28-joint skeleton of the TUM Kitchen Data Set and its posture.
//!
//! A [`BodyFrame`] says where the person stands and faces, where the feet and the hands are (a
//! hand is either placed at a world point or hangs at rest) and where they look. [`render`]
//! turns it into the 28 joint positions: the trunk bends forward for low and far targets, twists
//! towards the working hand and the shoulder girdle (SB, OA) rises and protracts for high and far
//! reaches, so the shoulders move with the reach; elbows and knees come from two-link inverse
//! kinematics. All proportions scale with the subject's height.

use super::kitchen::Pose2;
use super::motion::smooth01;
use super::subject::{Hand, Subject};
use howmodels_core::trajectory::Point;

/// Number of joints.
pub const NUM_JOINTS: usize = 28;

/// The joints in the column order of poses.csv.
pub const JOINTS: [&str; NUM_JOINTS] = [
    "BEC", "ULW", "OLW", "UBW", "OBW", "UHW", "BRK", "OHW", "KO", "SEH", "OSL", "USL", "FUL", "FBL", "OSR", "USR",
    "FUR", "FBR", "SBL", "OAL", "UAL", "HAL", "FIL", "SBR", "OAR", "UAR", "HAR", "FIR",
];

/// Joint indices into [`JOINTS`].
#[allow(missing_docs)]
pub mod j {
    pub const BEC: usize = 0;
    pub const ULW: usize = 1;
    pub const OLW: usize = 2;
    pub const UBW: usize = 3;
    pub const OBW: usize = 4;
    pub const UHW: usize = 5;
    pub const BRK: usize = 6;
    pub const OHW: usize = 7;
    pub const KO: usize = 8;
    pub const SEH: usize = 9;
    pub const OSL: usize = 10;
    pub const USL: usize = 11;
    pub const FUL: usize = 12;
    pub const FBL: usize = 13;
    pub const OSR: usize = 14;
    pub const USR: usize = 15;
    pub const FUR: usize = 16;
    pub const FBR: usize = 17;
    pub const SBL: usize = 18;
    pub const OAL: usize = 19;
    pub const UAL: usize = 20;
    pub const HAL: usize = 21;
    pub const FIL: usize = 22;
    pub const SBR: usize = 23;
    pub const OAR: usize = 24;
    pub const UAR: usize = 25;
    pub const HAR: usize = 26;
    pub const FIR: usize = 27;
}

/// Per hand: shoulder SB, shoulder joint OA, elbow UA, wrist HA, fingertip FI.
pub fn arm_joints(h: Hand) -> [usize; 5] {
    match h {
        Hand::Left => [j::SBL, j::OAL, j::UAL, j::HAL, j::FIL],
        Hand::Right => [j::SBR, j::OAR, j::UAR, j::HAR, j::FIR],
    }
}

/// Where a hand is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum HandSpec {
    /// Hanging from the shoulder; `swing` in [-1, 1] moves it forward / back (gait arm swing).
    Rest {
        /// Arm swing, -1 (back) to 1 (forward).
        swing: f64,
    },
    /// The wrist at a world point.
    At(Point),
}

/// Everything that determines one frame's skeleton.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BodyFrame {
    /// Floor point under the pelvis and facing direction.
    pub pose: Pose2,
    /// Left, right.
    pub hands: [HandSpec; 2],
    /// Ankles (left, right), world.
    pub feet: [Point; 2],
    /// Pelvis height offset (gait bob), mm.
    pub bob: f64,
    /// What the person looks at, world.
    pub gaze: Point,
}

/// The trunk posture that follows the hands.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Posture {
    /// Forward bend at the hip, radians.
    pub pitch: f64,
    /// Trunk rotation to the right (positive) about the vertical, radians.
    pub twist: f64,
    /// Knee squat: pelvis lowered by this, mm.
    pub squat: f64,
    /// Shoulder girdle elevation per hand, mm.
    pub elevation: [f64; 2],
    /// Shoulder girdle protraction (forward) per hand, mm.
    pub protraction: [f64; 2],
}

/// The posture for the placed hands (a hand at rest does not bend the trunk).
pub fn posture(s: &Subject, f: &BodyFrame) -> Posture {
    let h = s.height;
    let l = s.arm_length();
    let mut p = Posture::default();
    let mut low_max: f64 = 0.0;
    for hand in Hand::BOTH {
        let HandSpec::At(w) = f.hands[hand.index()] else { continue };
        let q = f.pose.to_local(w);
        let low = smooth01((0.48 * h - q[2]) / (0.25 * h));
        let far = smooth01((q[1] - 0.45 * l) / (0.5 * l));
        let high = smooth01((q[2] - 0.66 * h) / (0.25 * h));
        p.pitch = p.pitch.max(0.50 * low + 0.28 * far);
        low_max = low_max.max(low);
        p.elevation[hand.index()] = 0.028 * h * high;
        p.protraction[hand.index()] = 0.03 * h * far;
        p.twist += 0.5 * (q[0] - hand.side() * 0.14 * h) / l * smooth01(q[1] / (0.3 * l));
    }
    p.twist = p.twist.clamp(-0.5, 0.5);
    p.squat = 0.12 * h * low_max;
    // Bend at least as far as needed to keep every placed hand within reach (92% of the arm),
    // at most 1 rad: the smallest such pitch, found by bisection, is continuous in the hand
    // positions. Beyond it the wrist is pulled in by the arm's inverse kinematics.
    for hand in Hand::BOTH {
        let HandSpec::At(w) = f.hands[hand.index()] else { continue };
        let q = f.pose.to_local(w);
        let reach = |pitch: f64| {
            let oa = shoulder_joint(s, &Posture { pitch, ..p }, hand, f.bob);
            norm(sub(q, oa))
        };
        if reach(p.pitch) > 0.92 * l {
            let (mut lo, mut hi) = (p.pitch, 1.0);
            for _ in 0..24 {
                let mid = 0.5 * (lo + hi);
                if reach(mid) > 0.92 * l {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            p.pitch = hi;
        }
    }
    p
}

fn pelvis(s: &Subject, p: &Posture, bob: f64) -> Point {
    let h = s.height;
    [0.0, -0.05 * h * p.pitch.sin(), 0.56 * h - p.squat + bob]
}

/// The shoulder joint OA of `hand` in body-local coordinates for a posture.
fn shoulder_joint(s: &Subject, p: &Posture, hand: Hand, bob: f64) -> Point {
    let h = s.height;
    let trunk = Trunk { bec: pelvis(s, p, bob), pitch: p.pitch, twist: p.twist };
    let i = hand.index();
    trunk.at([hand.side() * 0.125 * h, p.protraction[i], 0.252 * h + p.elevation[i]])
}

fn add(a: Point, b: Point) -> Point {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
fn sub(a: Point, b: Point) -> Point {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn scale(a: Point, k: f64) -> Point {
    [a[0] * k, a[1] * k, a[2] * k]
}
fn dot(a: Point, b: Point) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn norm(a: Point) -> f64 {
    dot(a, a).sqrt()
}
fn unit(a: Point, fallback: Point) -> Point {
    let n = norm(a);
    if n > 1e-9 {
        scale(a, 1.0 / n)
    } else {
        fallback
    }
}

/// Two-link inverse kinematics: the middle joint for a chain `root -> mid -> tip` with link
/// lengths `l1`, `l2`, bending towards `pole`. The tip is pulled in if out of reach; returns
/// (middle, tip).
pub fn two_link(root: Point, tip: Point, l1: f64, l2: f64, pole: Point) -> (Point, Point) {
    let d_vec = sub(tip, root);
    let u = unit(d_vec, [0.0, 0.0, -1.0]);
    let d = norm(d_vec).clamp((l1 - l2).abs() + 1.0, 0.995 * (l1 + l2));
    let tip = add(root, scale(u, d));
    let a = (l1 * l1 - l2 * l2 + d * d) / (2.0 * d);
    let hgt = (l1 * l1 - a * a).max(0.0).sqrt();
    let w = unit(sub(pole, scale(u, dot(pole, u))), [0.0, 1.0, 0.0]);
    (add(add(root, scale(u, a)), scale(w, hgt)), tip)
}

/// The local frame of the trunk: offsets relative to the pelvis, upright, in body-local axes.
struct Trunk {
    bec: Point,
    pitch: f64,
    twist: f64,
}

impl Trunk {
    fn at(&self, v: Point) -> Point {
        let (st, ct) = self.twist.sin_cos();
        let x = v[0] * ct + v[1] * st;
        let y = -v[0] * st + v[1] * ct;
        let (sp, cp) = self.pitch.sin_cos();
        let y2 = y * cp + v[2] * sp;
        let z2 = -y * sp + v[2] * cp;
        [self.bec[0] + x, self.bec[1] + y2, self.bec[2] + z2]
    }
    fn dir(&self, v: Point) -> Point {
        sub(self.at(v), self.bec)
    }
}

/// The 28 joints of one frame, world frame, millimetres.
pub fn render(s: &Subject, f: &BodyFrame) -> [Point; NUM_JOINTS] {
    let h = s.height;
    let p = posture(s, f);
    let mut out = [[0.0; 3]; NUM_JOINTS];
    let bec = pelvis(s, &p, f.bob);
    let trunk = Trunk { bec, pitch: p.pitch, twist: p.twist };
    let spine = [
        (j::BEC, [0.0, 0.0, 0.0]),
        (j::ULW, [0.0, -0.012 * h, 0.04 * h]),
        (j::OLW, [0.0, -0.018 * h, 0.085 * h]),
        (j::UBW, [0.0, -0.02 * h, 0.135 * h]),
        (j::OBW, [0.0, -0.022 * h, 0.19 * h]),
        (j::UHW, [0.0, -0.015 * h, 0.235 * h]),
        (j::BRK, [0.0, 0.0, 0.255 * h]),
        (j::OHW, [0.0, 0.005 * h, 0.30 * h]),
        (j::KO, [0.0, 0.012 * h, 0.37 * h]),
    ];
    for (k, v) in spine {
        out[k] = trunk.at(v);
    }
    // Arms.
    for hand in Hand::BOTH {
        let [sb, oa, ua, ha, fi] = arm_joints(hand);
        let i = hand.index();
        let side = hand.side();
        let (el, pr) = (p.elevation[i], p.protraction[i]);
        out[sb] = trunk.at([side * 0.085 * h, 0.01 * h + 0.5 * pr, 0.26 * h + 0.6 * el]);
        out[oa] = shoulder_joint(s, &p, hand, f.bob);
        let l = s.arm_length();
        let hand_local = match f.hands[i] {
            HandSpec::At(w) => f.pose.to_local(w),
            HandSpec::Rest { swing } => {
                let sw = swing.clamp(-1.0, 1.0) * 0.06 * h;
                add(out[oa], [side * 0.02 * h, 0.035 * h + sw, -0.955 * l])
            }
        };
        let pole = add(trunk.dir([side * 0.45, -0.35, 0.0]), [0.0, 0.0, -1.0]);
        let (elbow, wrist) = two_link(out[oa], hand_local, s.upper_arm(), s.forearm(), pole);
        out[ua] = elbow;
        out[ha] = wrist;
        let fdir = unit(add(unit(sub(wrist, elbow), [0.0, 0.0, -1.0]), [0.0, 0.0, -0.35]), [0.0, 0.0, -1.0]);
        out[fi] = add(wrist, scale(fdir, s.hand_length()));
    }
    // Gaze point: towards what is looked at, at most 600 mm from the head.
    let ko = out[j::KO];
    let g = sub(f.pose.to_local(f.gaze), ko);
    out[j::SEH] = add(ko, scale(unit(g, [0.0, 1.0, 0.0]), norm(g).min(600.0)));
    // Legs (the pelvis does not twist or bend).
    let legs = [(Hand::Left, [j::OSL, j::USL, j::FUL, j::FBL]), (Hand::Right, [j::OSR, j::USR, j::FUR, j::FBR])];
    for (hand, [os, us, fu, fb]) in legs {
        out[os] = add(bec, [hand.side() * 0.05 * h, -0.01 * h, -0.04 * h]);
        let ankle = f.pose.to_local(f.feet[hand.index()]);
        let (knee, ankle) = two_link(out[os], ankle, 0.24 * h, 0.245 * h, [0.0, 1.0, 0.0]);
        out[us] = knee;
        out[fu] = ankle;
        let toe = [hand.side() * 0.14, 0.99, 0.0];
        let toe = scale(toe, 0.11 * h / norm(toe));
        out[fb] = add(ankle, [toe[0], toe[1], -0.028 * h]);
    }
    for p in &mut out {
        *p = f.pose.to_world(*p);
    }
    out
}

/// The standing ankle positions (world) for a pose.
pub fn stance_feet(s: &Subject, pose: &Pose2) -> [Point; 2] {
    let h = s.height;
    [pose.to_world([-0.055 * h, -0.01 * h, 0.04 * h]), pose.to_world([0.055 * h, -0.01 * h, 0.04 * h])]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frame(s: &Subject) -> BodyFrame {
        let pose = Pose2 { pos: [1000.0, 1000.0], yaw: 0.3 };
        BodyFrame {
            pose,
            hands: [HandSpec::Rest { swing: 0.0 }; 2],
            feet: stance_feet(s, &pose),
            bob: 0.0,
            gaze: [3000.0, 1500.0, 1000.0],
        }
    }

    #[test]
    fn bone_lengths_are_kept() {
        let s = Subject::roster()[0].clone();
        let mut f = frame(&s);
        f.hands[1] = HandSpec::At(f.pose.to_world([250.0, 450.0, 1300.0]));
        let j = render(&s, &f);
        let d = |a: usize, b: usize| norm(sub(j[a], j[b]));
        for (oa, ua, ha) in [(j::OAL, j::UAL, j::HAL), (j::OAR, j::UAR, j::HAR)] {
            assert!((d(oa, ua) - s.upper_arm()).abs() < 1e-6);
            assert!((d(ua, ha) - s.forearm()).abs() < 1e-6);
        }
        assert!((d(j::OSL, j::USL) - 0.24 * s.height).abs() < 1e-6);
        // The placed hand is where it was asked to be.
        let want = f.pose.to_world([250.0, 450.0, 1300.0]);
        assert!(norm(sub(j[j::HAR], want)) < 1e-6);
        // Head above shoulders above pelvis above knees.
        assert!(j[j::KO][2] > j[j::SBL][2] && j[j::SBL][2] > j[j::BEC][2] && j[j::BEC][2] > j[j::USL][2]);
    }

    #[test]
    fn trunk_bends_for_low_targets() {
        let s = Subject::roster()[0].clone();
        let mut f = frame(&s);
        let up = render(&s, &f);
        f.hands[0] = HandSpec::At(f.pose.to_world([-100.0, 450.0, 560.0]));
        let down = render(&s, &f);
        assert!(posture(&s, &f).pitch > 0.2);
        assert!(down[j::BRK][2] < up[j::BRK][2] - 30.0);
    }
}
