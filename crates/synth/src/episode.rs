//! The table-setting script of one episode and its labels.
//!
//! The person starts at a place setting, fetches the items in trips (the drawer: PlaceMat and
//! Napkin; the cutlery holder on the rack: two SilverwarePieces; the cupboard: DinnerPlate and Cup), one item
//! per trip or one per hand, opening the drawer and the cupboard door when needed, carries them
//! to the table and places them (mat and plate in front, napkin and fork left, cup and knife
//! right). Doors and drawers are closed as soon as a hand is free and nothing more is needed
//! from them, otherwise at the end.
//!
//! Every motion of a hand has a *family*: the shape that generated its path. The Reaching
//! families follow the structure of the paper's Table I:
//!
//! | family                    | objects                      | shape in the shoulder frame          |
//! |---------------------------|------------------------------|--------------------------------------|
//! | `reach-handle`            | Cupboard (door handle)       | forward first, then up               |
//! | `reach-shelf`             | Cup, DinnerPlate (up high)   | up first, then forward into the shelf|
//! | `reach-low`               | Drawer handle, PlaceMat, Napkin | forward, then down into the drawer |
//! | `reach-silverware-left`   | SilverwarePiece, left hand   | forward, then across the body        |
//! | `reach-silverware-right`  | SilverwarePiece, right hand  | out to the side and up, then in      |
//!
//! LoweringAnObject has `lower-front`, `lower-left`, `lower-right` (where the item goes on the
//! table relative to the body). Idle frames (holding, waiting, the hand going back to rest) have
//! no hand label: they are empty in labels.csv and objects.csv.

use rand::Rng;
use rand_chacha::ChaCha8Rng;

use super::kitchen::{Kitchen, Obj, Pose2};
use super::labels::{HandLabel, LabelledSegment};
use super::motion::min_jerk;
use super::subject::{Hand, Subject};
use super::timeline::{Tag, Timeline};
use howmodels_core::trajectory::Point;

/// Where an item goes on the table, relative to the person.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Side {
    /// To the left.
    Left,
    /// In front.
    Front,
    /// To the right.
    Right,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Group {
    Drawer,
    Tray,
    Cupboard,
}

#[derive(Clone, Debug)]
struct Trip {
    group: Group,
    items: Vec<(Obj, Hand, Side)>,
}

/// The Reaching family of a hand reaching for an object (see the module table).
pub fn reach_family(o: Obj, h: Hand) -> &'static str {
    match o {
        Obj::Cupboard => "reach-handle",
        Obj::Cup | Obj::DinnerPlate => "reach-shelf",
        Obj::Drawer | Obj::PlaceMat | Obj::Napkin => "reach-low",
        Obj::SilverwarePiece => match h {
            Hand::Left => "reach-silverware-left",
            Hand::Right => "reach-silverware-right",
        },
    }
}

fn pick_hand(rng: &mut ChaCha8Rng, s: &Subject) -> Hand {
    if rng.random_bool(s.preference) {
        s.dominant
    } else {
        s.dominant.other()
    }
}

fn plan(rng: &mut ChaCha8Rng, s: &Subject) -> Vec<Trip> {
    let orders = [
        [Group::Drawer, Group::Tray, Group::Cupboard],
        [Group::Drawer, Group::Cupboard, Group::Tray],
        [Group::Tray, Group::Drawer, Group::Cupboard],
    ];
    let order = orders[rng.random_range(0..orders.len())];
    let mut trips = Vec::new();
    for g in order {
        let items: [(Obj, Side); 2] = match g {
            Group::Drawer => [(Obj::PlaceMat, Side::Front), (Obj::Napkin, Side::Left)],
            Group::Tray => [(Obj::SilverwarePiece, Side::Left), (Obj::SilverwarePiece, Side::Right)],
            Group::Cupboard => [(Obj::DinnerPlate, Side::Front), (Obj::Cup, Side::Right)],
        };
        if rng.random_bool(0.5) {
            // One item per hand in one trip.
            let first = if g == Group::Tray {
                // The fork (placed left) mostly goes to the left hand.
                if rng.random_bool(0.75) {
                    Hand::Left
                } else {
                    Hand::Right
                }
            } else {
                pick_hand(rng, s)
            };
            trips.push(Trip {
                group: g,
                items: vec![(items[0].0, first, items[0].1), (items[1].0, first.other(), items[1].1)],
            });
        } else {
            for (o, side) in items {
                let h = pick_hand(rng, s);
                trips.push(Trip { group: g, items: vec![(o, h, side)] });
            }
        }
    }
    trips
}

/// Builds one episode: frames, trunk labels and labelled segments (true motion boundaries).
pub struct Script<'t, 'a> {
    tl: &'t mut Timeline<'a>,
    homes: Vec<(Obj, Point)>,
    tray: [Point; 2],
    seat: Pose2,
}

impl<'t, 'a> Script<'t, 'a> {
    /// Plays the whole table-setting script on `tl`, which stands at place setting `seat`.
    pub fn run(tl: &'t mut Timeline<'a>, seat: Pose2) {
        let k = tl.kitchen.clone();
        let mut homes = Vec::new();
        for o in [Obj::Cup, Obj::DinnerPlate, Obj::PlaceMat, Obj::Napkin] {
            let p = k.home(o).expect("an object with a home");
            let j = [tl.u(-25.0, 25.0), tl.u(-20.0, 20.0), tl.u(-5.0, 5.0)];
            homes.push((o, [p[0] + j[0], p[1] + j[1], p[2] + j[2]]));
        }
        let t = k.tray;
        let tray = [
            [t[0] + tl.u(-30.0, 30.0), t[1] + tl.u(10.0, 50.0), t[2]],
            [t[0] + tl.u(-30.0, 30.0), t[1] - tl.u(10.0, 50.0), t[2]],
        ];
        let mut sc = Script { tl, homes, tray, seat };
        sc.play();
    }

    fn play(&mut self) {
        let s = self.tl.subject.clone();
        self.tl.pause(0.8, 1.6);
        let trips = plan(self.tl.rng, &s);
        let mut door_open = false;
        let mut drawer_open = false;
        let mut pieces_taken = 0;
        for (ti, trip) in trips.iter().enumerate() {
            let needs_later = |g: Group| trips[ti + 1..].iter().any(|t| t.group == g);
            match trip.group {
                Group::Drawer if !drawer_open => {
                    let h = pick_hand(self.tl.rng, &s);
                    self.open_drawer(h);
                    drawer_open = true;
                }
                Group::Cupboard if !door_open => {
                    let h = pick_hand(self.tl.rng, &s);
                    self.open_door(h);
                    door_open = true;
                }
                _ => {}
            }
            for &(o, h, _) in &trip.items {
                let target = match o {
                    Obj::SilverwarePiece => {
                        pieces_taken += 1;
                        self.tray[(pieces_taken - 1) % 2]
                    }
                    _ => self.home(o),
                };
                self.fetch(o, h, target);
            }
            let free = Hand::BOTH.into_iter().find(|h| self.tl.holding[h.index()].is_none());
            if let Some(h) = free {
                if trip.group == Group::Drawer && drawer_open && !needs_later(Group::Drawer) {
                    self.close_drawer(h);
                    drawer_open = false;
                }
                if trip.group == Group::Cupboard && door_open && !needs_later(Group::Cupboard) {
                    self.close_door(h);
                    door_open = false;
                }
            }
            let seat = self.jittered(self.seat, 30.0, 0.04);
            self.tl.walk_to(seat);
            self.tl.pause(0.1, 0.5);
            for &(o, h, side) in &trip.items {
                self.place(o, h, side);
            }
        }
        if drawer_open {
            let h = pick_hand(self.tl.rng, &s);
            self.close_drawer(h);
        }
        if door_open {
            let h = pick_hand(self.tl.rng, &s);
            self.close_door(h);
        }
        if drawer_open || door_open {
            let seat = self.jittered(self.seat, 40.0, 0.05);
            self.tl.walk_to(seat);
        }
        self.tl.pause(0.6, 1.4);
    }

    fn home(&self, o: Obj) -> Point {
        self.homes.iter().find(|(p, _)| *p == o).map(|(_, x)| *x).expect("object placed")
    }

    fn jittered(&mut self, p: Pose2, d: f64, a: f64) -> Pose2 {
        Pose2 { pos: [p.pos[0] + self.tl.u(-d, d), p.pos[1] + self.tl.u(-d, d)], yaw: p.yaw + self.tl.u(-a, a) }
    }

    /// Goes to the spot from which `target` lies at body-local (x, y) `local`, facing `yaw`
    /// (a walk, or a step when close; nothing when already there).
    fn go_to(&mut self, target: Point, local: [f64; 2], yaw: f64) {
        // People do not stand square to the furniture: up to ~17 degrees either way.
        let pose = Pose2::placing(
            target,
            [local[0] + self.tl.u(-30.0, 30.0), local[1] + self.tl.u(-30.0, 30.0)],
            yaw + self.tl.u(-0.3, 0.3),
        );
        let cur = self.tl.cur.pose;
        let d = ((pose.pos[0] - cur.pos[0]).powi(2) + (pose.pos[1] - cur.pos[1]).powi(2)).sqrt();
        let turn = (pose.yaw - cur.yaw + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI;
        if d > 110.0 || turn.abs() > 0.35 {
            self.tl.walk_to(pose);
        }
        self.tl.pause(0.15, 0.5);
    }

    fn dur(&mut self, base: f64) -> f64 {
        base * self.tl.subject.tempo * self.tl.u(0.85, 1.2)
    }

    /// Reaching for `target` with `hand` along the family's shape: `via` gives the via point as
    /// fractions of the body-local displacement (x, y, z) plus a lift in units of body height.
    fn reach(&mut self, hand: Hand, object: Obj, target: Point, visible: bool) {
        let family = reach_family(object, hand);
        let h = self.tl.subject.height;
        let pose = self.tl.cur.pose;
        let s = pose.to_local(self.tl.hand_pos(hand));
        let t = pose.to_local(target);
        let d = [t[0] - s[0], t[1] - s[1], t[2] - s[2]];
        let (fx, fy, fz, lift, t1, base) = match family {
            "reach-handle" => (0.15, 0.80, 0.15, 0.0, 0.45, 1.0),
            "reach-shelf" => (0.15, 0.10, 0.85, 0.0, 0.5, 1.15),
            "reach-low" => (0.25, 0.70, 0.10, 0.0, 0.45, 1.0),
            "reach-silverware-left" => (0.12, 1.0, 0.0, 0.06, 0.45, 1.0),
            _ => (0.0, 0.25, 0.55, 0.0, 0.45, 0.95),
        };
        // The right hand swings out to the side first (an absolute outward offset).
        let out = if family == "reach-silverware-right" { 0.10 * h } else { 0.0 };
        let j = 0.06;
        let st = self.tl.subject.style;
        let (fx, fy, fz) =
            (fx + st[0] + self.tl.u(-j, j), fy + st[1] + self.tl.u(-j, j), fz + st[2] + self.tl.u(-j, j));
        let t1 = t1 + st[3] + self.tl.u(-0.05, 0.05);
        let via = [s[0] + fx * d[0] + out, s[1] + fy * d[1], s[2] + fz * d[2] + lift * h];
        let via = pose.to_world(via);
        let secs = self.dur(base);
        let tag = Tag { action: HandLabel::Reaching, object, visible, family };
        self.tl.move_to(hand, secs, Some(tag), Some((via, t1)), target);
    }

    /// Reach for an object, take it out (ending at the carry position) and hold it.
    fn fetch(&mut self, o: Obj, hand: Hand, target: Point) {
        let h = self.tl.subject.height;
        let l = self.tl.subject.arm_length();
        let (local, yaw, family, lift) = match o {
            Obj::Cup | Obj::DinnerPlate => {
                ([hand.side() * 0.12 * h, 0.78 * l], Kitchen::CUPBOARD_YAW, "take-shelf", [0.0, -170.0, 45.0])
            }
            Obj::PlaceMat | Obj::Napkin => {
                ([hand.side() * 0.13 * h, 0.62 * l], Kitchen::DRAWER_YAW, "take-drawer", [0.0, -50.0, 160.0])
            }
            _ => ([0.17 * h, 0.55 * l], Kitchen::DRAWER_YAW, "take-tray", [-30.0, -30.0, 110.0]),
        };
        self.go_to(target, local, yaw);
        let visible = self.tl.rng.random_bool(0.6);
        self.reach(hand, o, target, visible);
        // TakingSomething: a short grasp at the object, then lift out towards the body.
        let pose = self.tl.cur.pose;
        let from = self.tl.hand_pos(hand);
        let lt = pose.to_local(from);
        let via = pose.to_world([lt[0] + lift[0], lt[1] + lift[1], lt[2] + lift[2]]);
        let carry = self.tl.carry_pos(hand, &pose);
        let path = super::motion::MinJerkPath::with_via(from, via, 0.4 + self.tl.u(-0.05, 0.05), carry);
        let g = self.tl.u(0.15, 0.3);
        let secs = self.dur(1.25);
        let tag = Tag { action: HandLabel::TakingSomething, object: o, visible: true, family };
        let gaze = target;
        self.tl.move_hand(hand, secs, Some(tag), gaze, |t| if t < g { from } else { path.at((t - g) / (1.0 - g)) });
        self.tl.holding[hand.index()] = Some(o);
        self.tl.pause(0.1, 0.4);
    }

    /// Releasing the grasp: the hand opens and moves off by `off` (body-local), then rests.
    fn release(&mut self, hand: Hand, object: Obj, off: Point) {
        let pose = self.tl.cur.pose;
        let from = pose.to_local(self.tl.hand_pos(hand));
        let to = pose.to_world([from[0] + off[0], from[1] + off[1], from[2] + off[2]]);
        let secs = self.dur(0.5);
        let tag = Tag { action: HandLabel::ReleasingGraspOfSomething, object, visible: true, family: "release" };
        self.tl.move_to(hand, secs, Some(tag), None, to);
        self.tl.pause(0.0, 0.3);
        let secs = self.dur(0.8);
        self.tl.retract(hand, secs);
        self.tl.pause(0.1, 0.4);
    }

    fn open_door(&mut self, hand: Hand) {
        let k = self.tl.kitchen.clone();
        let h = self.tl.subject.height;
        let l = self.tl.subject.arm_length();
        let handle = k.handle_at(0.0);
        self.go_to(handle, [hand.side() * 0.125 * h, 0.85 * l], Kitchen::CUPBOARD_YAW);
        self.reach(hand, Obj::Cupboard, handle, true);
        let open = self.tl.u(0.8, 1.0);
        let g = self.tl.u(0.1, 0.2);
        let secs = self.dur(1.2);
        let tag = Tag { action: HandLabel::OpeningADoor, object: Obj::Cupboard, visible: true, family: "open-door" };
        self.tl.move_hand(hand, secs, Some(tag), handle, |t| k.handle_at(open * min_jerk((t - g) / (1.0 - g))));
        self.release(hand, Obj::Cupboard, [0.0, -70.0, -40.0]);
    }

    fn close_door(&mut self, hand: Hand) {
        let k = self.tl.kitchen.clone();
        let h = self.tl.subject.height;
        let l = self.tl.subject.arm_length();
        self.go_to(k.handle_at(0.8), [hand.side() * 0.10 * h, 0.55 * l], Kitchen::CUPBOARD_YAW);
        let (a0, a1) = (1.45 + self.tl.u(-0.1, 0.1), 0.2 + self.tl.u(-0.1, 0.1));
        let from = self.tl.hand_pos(hand);
        let contact = k.handle_at(a0);
        let approach = super::motion::MinJerkPath::new(from, contact);
        let c = self.tl.u(0.4, 0.5);
        let secs = self.dur(1.6);
        let tag = Tag { action: HandLabel::ClosingADoor, object: Obj::Cupboard, visible: true, family: "close-door" };
        self.tl.move_hand(hand, secs, Some(tag), k.handle_at(0.8), |t| {
            if t < c {
                approach.at(t / c)
            } else {
                k.handle_at(a0 + (a1 - a0) * min_jerk((t - c) / (1.0 - c)))
            }
        });
        self.tl.pause(0.0, 0.2);
        let secs = self.dur(0.8);
        self.tl.retract(hand, secs);
        self.tl.pause(0.1, 0.4);
    }

    fn open_drawer(&mut self, hand: Hand) {
        let k = self.tl.kitchen.clone();
        let h = self.tl.subject.height;
        let l = self.tl.subject.arm_length();
        let handle = k.drawer_handle_at(0.0);
        self.go_to(handle, [hand.side() * 0.13 * h, 0.75 * l], Kitchen::DRAWER_YAW);
        self.reach(hand, Obj::Drawer, handle, true);
        let g = self.tl.u(0.1, 0.2);
        let pull = k.drawer_pull;
        let secs = self.dur(1.1);
        let tag = Tag { action: HandLabel::OpeningADrawer, object: Obj::Drawer, visible: true, family: "open-drawer" };
        self.tl.move_hand(hand, secs, Some(tag), handle, |t| k.drawer_handle_at(pull * min_jerk((t - g) / (1.0 - g))));
        self.release(hand, Obj::Drawer, [0.0, -40.0, 60.0]);
    }

    fn close_drawer(&mut self, hand: Hand) {
        let k = self.tl.kitchen.clone();
        let h = self.tl.subject.height;
        let l = self.tl.subject.arm_length();
        let front = k.drawer_handle_at(k.drawer_pull);
        self.go_to(front, [hand.side() * 0.09 * h, 0.45 * l], Kitchen::DRAWER_YAW);
        let from = self.tl.hand_pos(hand);
        let approach = super::motion::MinJerkPath::new(from, front);
        let c = self.tl.u(0.4, 0.5);
        let pull = k.drawer_pull;
        let secs = self.dur(1.4);
        let tag = Tag { action: HandLabel::ClosingADrawer, object: Obj::Drawer, visible: true, family: "close-drawer" };
        self.tl.move_hand(hand, secs, Some(tag), front, |t| {
            if t < c {
                approach.at(t / c)
            } else {
                k.drawer_handle_at(pull * (1.0 - min_jerk((t - c) / (1.0 - c))))
            }
        });
        self.tl.pause(0.0, 0.2);
        let secs = self.dur(0.8);
        self.tl.retract(hand, secs);
        self.tl.pause(0.1, 0.4);
    }

    /// LoweringAnObject onto the table at `side`, then ReleasingGraspOfSomething.
    fn place(&mut self, o: Obj, hand: Hand, side: Side) {
        let tz = self.tl.kitchen.table_z;
        let pose = self.tl.cur.pose;
        let local = match (o, side) {
            (Obj::Cup, _) => [260.0, 600.0, tz + 50.0],
            (Obj::DinnerPlate, _) => [0.0, 500.0, tz + 25.0],
            (Obj::Napkin, _) => [-360.0, 470.0, tz + 8.0],
            (_, Side::Left) => [-280.0, 490.0, tz + 8.0],
            (_, Side::Right) => [280.0, 490.0, tz + 8.0],
            (_, Side::Front) => [0.0, 500.0, tz + 8.0],
        };
        let local = [local[0] + self.tl.u(-30.0, 30.0), local[1] + self.tl.u(-30.0, 30.0), local[2]];
        let target = pose.to_world(local);
        let via = pose.to_world([local[0], local[1] - 30.0, local[2] + 90.0]);
        // The family is the direction the hand actually moves in the body frame (a hand
        // placing in front of the other shoulder moves sideways, whatever the item's side).
        let dx = local[0] - pose.to_local(self.tl.hand_pos(hand))[0];
        let family = if dx < -150.0 {
            "lower-left"
        } else if dx > 150.0 {
            "lower-right"
        } else {
            "lower-front"
        };
        let secs = self.dur(1.1);
        let tag = Tag { action: HandLabel::LoweringAnObject, object: o, visible: true, family };
        let t1 = 0.6 + self.tl.u(-0.05, 0.05);
        self.tl.move_to(hand, secs, Some(tag), Some((via, t1)), target);
        self.tl.holding[hand.index()] = None;
        self.release(hand, o, [0.0, -50.0, 60.0]);
    }
}

/// Label noise: the label runs do not match the motions exactly. A run starts up to 10% of its
/// length before or after its motion and ends up to 6% before or after (the reason for the
/// paper's 16% / 9% trimming); where two runs of one hand touch they keep touching. Runs of one
/// hand never overlap and keep at least 4 frames; runs that did not touch keep a gap.
pub fn jitter_labels(segments: &mut [LabelledSegment], frames: usize, rng: &mut ChaCha8Rng) {
    let mut u = |a: f64| a * (2.0 * rng.random::<f64>() - 1.0);
    for hand in Hand::BOTH {
        let mut idx: Vec<usize> = (0..segments.len()).filter(|&i| segments[i].hand == hand).collect();
        idx.sort_by_key(|&i| segments[i].motion.0);
        let mut prev: Option<usize> = None;
        for &i in &idx {
            let (a, b) = segments[i].motion;
            let d = (b + 1 - a) as f64;
            let mut start = a as i64 + u(0.10 * d).round() as i64;
            if let Some(p) = prev {
                let (pa, pb) = segments[p].motion;
                if pb + 1 == a {
                    let dp = (pb + 1 - pa) as f64;
                    let shift = u((0.06 * dp).min(0.10 * d)).round() as i64;
                    start = a as i64 + shift;
                    segments[p].end = (start - 1).max(segments[p].start as i64 + 3) as usize;
                    start = segments[p].end as i64 + 1;
                } else {
                    start = start.max(segments[p].end as i64 + 2);
                }
            }
            let end = (b as i64 + u(0.06 * d).round() as i64).max(start + 3).min(frames as i64 - 1);
            segments[i].start = start.max(0) as usize;
            segments[i].end = end.max(segments[i].start as i64) as usize;
            prev = Some(i);
        }
    }
    segments.sort_by_key(|s| (s.start, s.hand));
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    fn seg(hand: Hand, a: usize, b: usize, action: HandLabel) -> LabelledSegment {
        LabelledSegment {
            hand,
            action,
            start: a,
            end: b,
            motion: (a, b),
            object: Obj::Cup,
            object_in_file: true,
            family: "f",
        }
    }

    #[test]
    fn jitter_keeps_touching_runs_touching_and_gaps_open() {
        for seed in 0..50 {
            let mut rng = ChaCha8Rng::seed_from_u64(seed);
            let mut s = vec![
                seg(Hand::Left, 10, 39, HandLabel::Reaching),
                seg(Hand::Left, 40, 69, HandLabel::TakingSomething),
                seg(Hand::Left, 71, 100, HandLabel::LoweringAnObject),
                seg(Hand::Right, 0, 29, HandLabel::Reaching),
            ];
            jitter_labels(&mut s, 200, &mut rng);
            let mut left: Vec<_> = s.iter().filter(|x| x.hand == Hand::Left).collect();
            left.sort_by_key(|x| x.start);
            assert_eq!(left[0].end + 1, left[1].start, "seed {seed}: touching runs stay touching");
            assert!(left[2].start >= left[1].end + 2, "seed {seed}: a gap stays open");
            for x in &s {
                assert!(x.len() >= 4);
                let d = (x.motion.1 + 1 - x.motion.0) as i64;
                assert!((x.start as i64 - x.motion.0 as i64).abs() <= d / 10 + 1, "seed {seed}: start {x:?}");
            }
        }
    }

    #[test]
    fn table_one_structure_of_the_families() {
        assert_eq!(reach_family(Obj::Cup, Hand::Left), reach_family(Obj::DinnerPlate, Hand::Right));
        assert_eq!(reach_family(Obj::Napkin, Hand::Left), reach_family(Obj::Drawer, Hand::Right));
        assert_eq!(reach_family(Obj::PlaceMat, Hand::Right), reach_family(Obj::Drawer, Hand::Left));
        assert_ne!(reach_family(Obj::SilverwarePiece, Hand::Left), reach_family(Obj::SilverwarePiece, Hand::Right));
        assert_ne!(reach_family(Obj::Cupboard, Hand::Left), reach_family(Obj::Cup, Hand::Left));
    }
}
