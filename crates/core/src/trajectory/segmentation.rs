//! Movement segmentation of a recording that includes rest: where each movement starts and ends.
//!
//! Real recordings (motion capture of a person at a table) hold the hand still before and after
//! each movement. The paper's segments start and end where the labelled action does; here the
//! labels are per file (or per recording), so the movement's onset and offset come from the
//! **hand speed**, as is usual in motor-control studies:
//!
//! 1. speed `v_i = |p_{i+1} - p_{i-1}| / (2 / rate)` (one-sided at the ends), in units per second;
//! 2. smoothed by a centred moving average of [`Segmentation::smooth_frames`] frames (tracking
//!    noise of a still hand makes single-frame speeds jitter around the threshold);
//! 3. a recording whose peak (its highest smoothed speed) is below `min_peak_speed` (default
//!    100 mm/s) holds **no movement**: its hand only jitters at rest. Otherwise the frames above
//!    `speed_share x peak` (default 5%) form runs;
//! 4. runs whose own peak is below `min_peak_share x peak` (default 20%) are **twitches** (a hand
//!    adjusting its rest on the table) and are dropped;
//! 5. runs separated by less than `min_rest` seconds of sub-threshold speed (default 1.5 s) belong
//!    to one movement: drinking or combing hair pauses at the cup or the head for up to about a
//!    second (measured on the shared UE_ADL recordings: up to 1.1 s), while a rest between
//!    movements lasts longer;
//! 6. a movement shorter than `min_duration` seconds (default 0.2 s) is dropped;
//! 7. a movement still above the threshold at the first or last frame of the recording is cut
//!    by the recording and **incomplete**: it is dropped (and counted), unless `keep_incomplete`.
//!
//! Where `min_peak_speed` comes from: on the 160 shared movement files the resting hand's
//! smoothed speed (the first 0.3 s of each recording) has a median of 7.5 mm/s, its 90th
//! percentile is 30 mm/s and its highest 69 mm/s (a movement starting early), while the slowest
//! movement peaks at 347 mm/s (a forward reach); 100 mm/s is about the geometric middle of 30 and
//! 350, three times the resting jitter and a third of the slowest reach. Without it, 5% of a
//! resting hand's peak is a threshold inside its jitter, and a file without movement would give
//! "movements" of noise.
//!
//! The onset is the first frame of a movement's first run, the offset the last frame of its last
//! run (both inclusive): the movement is where the hand speed exceeds the share of the peak.
//! On the 160 shared movement files these defaults give exactly one movement each
//! (`tests/mocap.rs`), and three movements concatenated with rests give three.

use super::Point;
use crate::error::{Error, Result};

/// Parameters of [`movements`]; see the module documentation for what each does.
#[derive(Clone, Debug, PartialEq)]
pub struct Segmentation {
    /// Share of the peak speed above which the hand moves (default 0.05).
    pub speed_share: f64,
    /// A recording whose peak smoothed speed is below this (units per second; default 100, for
    /// millimetres) holds no movement.
    pub min_peak_speed: f64,
    /// Frames of the centred moving average of the speed (default 5; 1 = no smoothing).
    pub smooth_frames: usize,
    /// Shortest rest, in seconds, that separates two movements (default 1.5).
    pub min_rest: f64,
    /// Share of the recording's peak speed a movement must reach (default 0.2).
    pub min_peak_share: f64,
    /// Shortest movement, in seconds (default 0.2).
    pub min_duration: f64,
    /// Keep movements cut by the start or end of the recording (default false).
    pub keep_incomplete: bool,
}

impl Default for Segmentation {
    fn default() -> Self {
        Segmentation {
            speed_share: 0.05,
            min_peak_speed: 100.0,
            smooth_frames: 5,
            min_rest: 1.5,
            min_peak_share: 0.2,
            min_duration: 0.2,
            keep_incomplete: false,
        }
    }
}

/// One movement found by [`movements`]: frame indices into the recording, both inclusive.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Movement {
    /// First frame where the speed exceeds the threshold.
    pub onset: usize,
    /// Last frame where the speed exceeds the threshold.
    pub offset: usize,
}

/// What [`movements`] found: the movements and how many incomplete ones it dropped.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Movements {
    /// Complete movements in time order (all movements with `keep_incomplete`).
    pub movements: Vec<Movement>,
    /// Movements cut by the start or end of the recording, dropped.
    pub incomplete: usize,
    /// The threshold used (units per second): `speed_share x peak`.
    pub threshold: f64,
    /// The recording's peak smoothed speed (units per second).
    pub peak: f64,
}

impl Segmentation {
    /// Checks the parameters.
    pub fn validate(&self) -> Result<()> {
        let share = |v: f64| v.is_finite() && v > 0.0 && v < 1.0;
        if !share(self.speed_share) {
            return Err(Error::param("speed_share", format!("{} must be in (0, 1)", self.speed_share)));
        }
        if !(self.min_peak_share.is_finite() && (0.0..=1.0).contains(&self.min_peak_share)) {
            return Err(Error::param("min_peak_share", format!("{} must be in [0, 1]", self.min_peak_share)));
        }
        if self.smooth_frames == 0 {
            return Err(Error::param("smooth_frames", "at least 1 frame"));
        }
        if !(self.min_peak_speed.is_finite() && self.min_peak_speed >= 0.0) {
            return Err(Error::param(
                "min_peak_speed",
                format!("{} must be a finite number >= 0 (units per second)", self.min_peak_speed),
            ));
        }
        for (name, v) in [("min_rest", self.min_rest), ("min_duration", self.min_duration)] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(Error::param(name, format!("{v} seconds must be finite and not negative")));
            }
        }
        Ok(())
    }
}

/// The smoothed hand speed of every frame (units of `points` per second); steps 1-2 of the
/// module documentation. Fewer than 2 points give zeros.
pub fn hand_speed(points: &[Point], rate: f64, smooth_frames: usize) -> Vec<f64> {
    let n = points.len();
    if n < 2 {
        return vec![0.0; n];
    }
    let raw: Vec<f64> = (0..n)
        .map(|i| {
            let (a, b) = (i.saturating_sub(1), (i + 1).min(n - 1));
            let d: f64 = (0..3).map(|c| (points[b][c] - points[a][c]).powi(2)).sum::<f64>().sqrt();
            d * rate / (b - a) as f64
        })
        .collect();
    let half = smooth_frames.max(1) / 2;
    let mut prefix = vec![0.0; n + 1];
    for i in 0..n {
        prefix[i + 1] = prefix[i] + raw[i];
    }
    (0..n)
        .map(|i| {
            let (a, b) = (i.saturating_sub(half), (i + half + 1).min(n));
            (prefix[b] - prefix[a]) / (b - a) as f64
        })
        .collect()
}

/// The movements of a recording of hand `points` at `rate` frames per second (module
/// documentation, steps 1-7).
pub fn movements(points: &[Point], rate: f64, params: &Segmentation) -> Result<Movements> {
    params.validate()?;
    if !(rate.is_finite() && rate > 0.0) {
        return Err(Error::param("frame_rate", format!("{rate} frames per second")));
    }
    let v = hand_speed(points, rate, params.smooth_frames);
    let peak = v.iter().copied().fold(0.0, f64::max);
    let threshold = params.speed_share * peak;
    let mut out = Movements { threshold, peak, ..Movements::default() };
    if peak <= 0.0 || peak < params.min_peak_speed {
        return Ok(out);
    }
    // Step 3: runs above the threshold, [start, end] inclusive; step 4: drop twitches.
    let mut runs: Vec<(usize, usize)> = Vec::new();
    let mut i = 0;
    while i < v.len() {
        if v[i] > threshold {
            let start = i;
            while i < v.len() && v[i] > threshold {
                i += 1;
            }
            runs.push((start, i - 1));
        } else {
            i += 1;
        }
    }
    runs.retain(|&(a, b)| v[a..=b].iter().copied().fold(0.0, f64::max) >= params.min_peak_share * peak);
    // Step 5: merge across short rests.
    let min_rest = params.min_rest * rate;
    let mut merged: Vec<(usize, usize)> = Vec::new();
    for r in runs {
        match merged.last_mut() {
            Some(last) if ((r.0 - last.1 - 1) as f64) < min_rest => last.1 = r.1,
            _ => merged.push(r),
        }
    }
    // Steps 6-7.
    let min_frames = params.min_duration * rate;
    for (onset, offset) in merged {
        if ((offset - onset + 1) as f64) < min_frames {
            continue;
        }
        if !params.keep_incomplete && (onset == 0 || offset == v.len() - 1) {
            out.incomplete += 1;
            continue;
        }
        out.movements.push(Movement { onset, offset });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A minimum-jerk reach of `len` frames from `from` to `to`.
    fn reach(from: Point, to: Point, len: usize) -> Vec<Point> {
        (0..len)
            .map(|i| {
                let t = i as f64 / (len - 1) as f64;
                let s = 10.0 * t.powi(3) - 15.0 * t.powi(4) + 6.0 * t.powi(5);
                [0, 1, 2].map(|c| from[c] + s * (to[c] - from[c]))
            })
            .collect()
    }

    fn rest(at: Point, len: usize) -> Vec<Point> {
        vec![at; len]
    }

    #[test]
    fn one_reach_between_rests_is_one_movement_inside_the_recording() {
        let (a, b) = ([0.0, 0.0, 0.0], [300.0, 100.0, 50.0]);
        let pts: Vec<Point> = [rest(a, 100), reach(a, b, 80), rest(b, 100)].concat();
        let m = movements(&pts, 100.0, &Segmentation::default()).unwrap();
        assert_eq!(m.movements.len(), 1);
        let mv = m.movements[0];
        // The reach is frames 100..=179; at 5% of the peak the onset lies a few frames after
        // its start (the minimum-jerk profile starts at zero speed), the offset before its end.
        assert!((100..120).contains(&mv.onset) && (160..=181).contains(&mv.offset), "{mv:?}");
    }

    #[test]
    fn three_movements_with_rests_split_into_three_and_a_pause_does_not_split() {
        let (a, b, c) = ([0.0, 0.0, 0.0], [300.0, 0.0, 0.0], [0.0, 300.0, 0.0]);
        // The second movement pauses 0.5 s at c before returning: one movement.
        let pts: Vec<Point> = [
            rest(a, 200),
            reach(a, b, 80),
            rest(b, 200),
            reach(b, c, 90),
            rest(c, 50),
            reach(c, b, 90),
            rest(b, 200),
            reach(b, a, 70),
            rest(a, 200),
        ]
        .concat();
        let m = movements(&pts, 100.0, &Segmentation::default()).unwrap();
        let got: Vec<(usize, usize)> = m.movements.iter().map(|m| (m.onset, m.offset)).collect();
        assert_eq!(got.len(), 3, "{got:?}");
        assert!(got[0].0 > 200 && got[0].1 < 280, "{got:?}");
        assert!(got[1].0 > 480 && got[1].1 < 710 && got[1].1 > 640, "{got:?}");
        assert!(got[2].0 > 910 && got[2].1 < 980, "{got:?}");
    }

    #[test]
    fn a_movement_cut_by_the_recording_is_dropped_unless_kept() {
        let (a, b) = ([0.0, 0.0, 0.0], [300.0, 0.0, 0.0]);
        let pts: Vec<Point> = [rest(a, 100), reach(a, b, 80), rest(b, 200), reach(b, a, 80)[..40].to_vec()].concat();
        let m = movements(&pts, 100.0, &Segmentation::default()).unwrap();
        assert_eq!((m.movements.len(), m.incomplete), (1, 1));
        let keep = Segmentation { keep_incomplete: true, ..Segmentation::default() };
        let m = movements(&pts, 100.0, &keep).unwrap();
        assert_eq!(m.movements.len(), 2);
        assert_eq!(m.movements[1].offset, pts.len() - 1);
    }

    #[test]
    fn a_twitch_at_rest_is_no_movement() {
        let (a, b) = ([0.0, 0.0, 0.0], [300.0, 0.0, 0.0]);
        // A 10 mm shift of the resting hand long before the reach.
        let pts: Vec<Point> = [
            rest(a, 50),
            reach(a, [10.0, 0.0, 0.0], 20),
            rest([10.0, 0.0, 0.0], 200),
            reach([10.0, 0.0, 0.0], b, 80),
            rest(b, 100),
        ]
        .concat();
        let m = movements(&pts, 100.0, &Segmentation::default()).unwrap();
        assert_eq!(m.movements.len(), 1);
        assert!(m.movements[0].onset > 270, "{:?}", m.movements);
    }

    #[test]
    fn a_resting_hand_that_only_jitters_holds_no_movement() {
        // 1 mm of tracking jitter per frame at 100 Hz: speeds of tens of mm/s, no movement.
        let pts: Vec<Point> = (0..400).map(|i| [(i % 3) as f64 * 0.5, ((i * 7) % 5) as f64 * 0.3, 0.0]).collect();
        let m = movements(&pts, 100.0, &Segmentation::default()).unwrap();
        assert!(m.peak > 0.0 && m.peak < 100.0, "{}", m.peak);
        assert!(m.movements.is_empty() && m.incomplete == 0, "{m:?}");
        // Without the floor, 5% of the jitter's own peak finds "movements" in it.
        let any = Segmentation { min_peak_speed: 0.0, ..Segmentation::default() };
        let noise = movements(&pts, 100.0, &any).unwrap();
        assert!(noise.movements.len() + noise.incomplete > 0, "{noise:?}");
        assert!(Segmentation { min_peak_speed: -1.0, ..any }
            .validate()
            .unwrap_err()
            .to_string()
            .contains("min_peak_speed"));
    }

    #[test]
    fn speed_is_in_units_per_second() {
        let pts: Vec<Point> = (0..20).map(|i| [i as f64 * 2.0, 0.0, 0.0]).collect();
        let v = hand_speed(&pts, 100.0, 1);
        assert!(v.iter().all(|s| (s - 200.0).abs() < 1e-9), "{v:?}");
    }

    #[test]
    fn bad_parameters_are_named() {
        let p = Segmentation { speed_share: 1.5, ..Segmentation::default() };
        assert!(movements(&[[0.0; 3]; 10], 100.0, &p).unwrap_err().to_string().contains("speed_share"));
        assert!(movements(&[[0.0; 3]; 10], 0.0, &Segmentation::default())
            .unwrap_err()
            .to_string()
            .contains("frame_rate"));
    }
}
