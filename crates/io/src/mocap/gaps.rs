//! Filling marker gaps: frames where a marker was not seen.
//!
//! A gap of at most `max_gap` frames is filled:
//! * inside the recording, by a natural cubic spline through up to [`CONTEXT`] seen frames on
//!   each side of the gap (per coordinate; knots at the frame indices, so the frames beyond other
//!   gaps are simply not used);
//! * at the start or end of the recording, by the nearest seen position (the recordings start
//!   and end with the hand at rest).
//!
//! Measured on a shared recording (`tests/mocap.rs`): 10 frames of one hand marker removed at
//! the movement's peak speed (~1 m/s) come back within 5 mm on the hand centroid (within 20 mm
//! on the marker, whose own offset from its cluster jitters by several mm from frame to frame);
//! 10 frames at rest within 0.5 mm. (A spline of the marker's offset from the other markers of
//! its cluster was tried and was no better: 4.9 mm.)
//!
//! A longer gap of a marker that belongs to a cluster of at least three (the four hand and four
//! shoulder markers of the Vicon set) is filled by the **rigid-body fit** of the cluster to its
//! markers seen in each frame of the gap ([`super::rigid`], as Vicon Nexus's rigid-body fill):
//! the spline is used wherever it is enough, the fit only beyond `max_gap`. A longer gap the fit
//! cannot fill (a marker of its own, or fewer than three markers of the cluster seen) is an
//! error naming the file, the marker and the frame range (as frame numbers of the file), so that
//! a movement is refused rather than bridged by a guess: the caller decides (a manifest or a
//! shorter range can leave the gap out; a directory load skips the file with that message).

use super::rigid;
use crate::error::{Error, Result};
use howmodels_core::trajectory::Point;

/// Seen frames used on each side of a gap.
pub const CONTEXT: usize = 10;

/// The default longest gap filled, in frames (0.1 s at 100 Hz).
pub const DEFAULT_MAX_GAP: usize = 10;

/// Where a gap is, for error messages: `frames[i]` is the frame number of index `i`, `lines[i]`
/// its line in a text file (0 for binary formats).
pub struct FrameNames<'a> {
    pub file: &'a str,
    pub frames: &'a [i64],
    pub lines: &'a [usize],
}

/// The track of one marker with its gaps filled (module documentation; a marker of its own:
/// a gap longer than `max_gap` is an error); `marker` names it.
pub fn fill(track: &[Option<Point>], max_gap: usize, marker: &str, at: &FrameNames) -> Result<Vec<Point>> {
    let (out, long) = fill_short(track, max_gap);
    if let Some(&gap) = long.first() {
        return Err(gap_error(marker, gap, max_gap, at, String::new()));
    }
    Ok(out.into_iter().map(|p| p.expect("every gap is filled")).collect())
}

/// The tracks of one cluster's markers (`names[m]` names `tracks[m]`; their centroid is one
/// point of the marker map) with their gaps filled: by the spline up to `max_gap` frames, beyond
/// by the rigid-body fit of the cluster (module documentation). The error names the first gap
/// that neither fills.
pub fn fill_cluster(
    tracks: &[&[Option<Point>]],
    names: &[&str],
    max_gap: usize,
    at: &FrameNames,
) -> Result<Vec<Vec<Point>>> {
    let (mut known, long): (Vec<Track>, Vec<Vec<Gap>>) = tracks.iter().map(|t| fill_short(t, max_gap)).unzip();
    if long.iter().any(|g| !g.is_empty()) {
        let first = (0..tracks.len()).find_map(|m| long[m].first().map(|&g| (m, g))).expect("a long gap");
        let n = tracks.len();
        if n < rigid::MIN_SEEN {
            return Err(gap_error(names[first.0], first.1, max_gap, at, String::new()));
        }
        let Some(shape) = rigid::mean_shape(tracks) else {
            let why = format!(
                "; no frame sees all {n} markers of its cluster ({}), so the rigid-body fill has no shape",
                names.join(", ")
            );
            return Err(gap_error(names[first.0], first.1, max_gap, at, why));
        };
        // Every fill is placed from `known` alone (seen or spline-filled positions), then written.
        let mut placed: Vec<(usize, usize, Vec<Point>)> = Vec::new();
        for (m, gaps) in long.iter().enumerate() {
            for &gap in gaps {
                match rigid::fill_gap(&shape, &known, m, gap) {
                    Ok(ps) => placed.push((m, gap.0, ps)),
                    Err(f) => {
                        let seen: Vec<&str> = (0..n).filter(|&k| known[k][f].is_some()).map(|k| names[k]).collect();
                        let there = match seen.len() {
                            0 => "none is".to_string(),
                            k if k < rigid::MIN_SEEN => {
                                format!("only {} {}", seen.join(", "), if k == 1 { "is" } else { "are" })
                            }
                            _ => format!("{} are in a line", seen.join(", ")),
                        };
                        let why = format!(
                            "; the rigid-body fill needs {} markers of its cluster seen, not in a line, and in frame {} {there}",
                            rigid::MIN_SEEN,
                            at.frames[f],
                        );
                        return Err(gap_error(names[m], gap, max_gap, at, why));
                    }
                }
            }
        }
        for (m, start, ps) in placed {
            for (k, p) in ps.into_iter().enumerate() {
                known[m][start + k] = Some(p);
            }
        }
    }
    Ok(known.into_iter().map(|t| t.into_iter().map(|p| p.expect("every gap is filled")).collect()).collect())
}

/// A marker's positions per frame, `None` where it is not known.
type Track = Vec<Option<Point>>;

/// A gap: its first and last frame index, inclusive.
type Gap = (usize, usize);

/// The error of a gap that is not filled; `why` adds the reason to the message.
fn gap_error(marker: &str, (a, b): Gap, max_gap: usize, at: &FrameNames, why: String) -> Error {
    let line = at.lines.get(a).copied().unwrap_or(0);
    let whole = if a == 0 && b + 1 == at.frames.len() { ", the whole recording" } else { "" };
    Error::parse(
        at.file,
        line,
        format!(
            "marker `{marker}` is missing in frames {}-{} ({} frames{whole}; at most {max_gap} are filled by the spline, see --max-gap){why}",
            at.frames[a],
            at.frames[b],
            b - a + 1
        ),
    )
}

/// A track with its gaps of at most `max_gap` frames filled (module documentation) and the
/// longer ones left empty; returns it and those longer gaps (first and last index, inclusive).
fn fill_short(track: &[Option<Point>], max_gap: usize) -> (Track, Vec<Gap>) {
    let n = track.len();
    let mut out: Vec<Option<Point>> = track.to_vec();
    let mut long = Vec::new();
    if track.iter().all(Option::is_none) {
        if n > 0 {
            long.push((0, n - 1));
        }
        return (out, long);
    }
    let mut i = 0;
    while i < n {
        if track[i].is_some() {
            i += 1;
            continue;
        }
        let start = i;
        while i < n && track[i].is_none() {
            i += 1;
        }
        let end = i - 1; // inclusive
        if end - start + 1 > max_gap {
            long.push((start, end));
            continue;
        }
        if start == 0 || end == n - 1 {
            let hold = if start == 0 { track[end + 1] } else { track[start - 1] };
            out[start..=end].fill(hold);
            continue;
        }
        // Knots: up to CONTEXT seen frames before and after, contiguous with the gap.
        let before: Vec<usize> =
            (start.saturating_sub(CONTEXT)..start).rev().take_while(|&k| track[k].is_some()).collect();
        let after: Vec<usize> = (end + 1..(end + 1 + CONTEXT).min(n)).take_while(|&k| track[k].is_some()).collect();
        let knots: Vec<usize> = before.into_iter().rev().chain(after).collect();
        let xs: Vec<f64> = knots.iter().map(|&k| k as f64).collect();
        let mut filled = vec![[0.0; 3]; end + 1 - start];
        for c in 0..3 {
            let ys: Vec<f64> = knots.iter().map(|&k| track[k].expect("a knot is seen")[c]).collect();
            let m = natural_second_derivatives(&xs, &ys);
            for (g, p) in filled.iter_mut().enumerate() {
                p[c] = eval(&xs, &ys, &m, (start + g) as f64);
            }
        }
        for (g, p) in filled.into_iter().enumerate() {
            out[start + g] = Some(p);
        }
    }
    (out, long)
}

/// Second derivatives of the natural cubic spline through `(xs, ys)` (xs strictly increasing;
/// two knots give a straight line).
fn natural_second_derivatives(xs: &[f64], ys: &[f64]) -> Vec<f64> {
    let n = xs.len();
    let mut m = vec![0.0; n];
    if n < 3 {
        return m;
    }
    // Tridiagonal system for m[1..n-1] (Thomas algorithm), m[0] = m[n-1] = 0.
    let h: Vec<f64> = xs.windows(2).map(|w| w[1] - w[0]).collect();
    let k = n - 2;
    let (mut diag, mut rhs) = (vec![0.0; k], vec![0.0; k]);
    for j in 0..k {
        let i = j + 1;
        diag[j] = 2.0 * (h[i - 1] + h[i]);
        rhs[j] = 6.0 * ((ys[i + 1] - ys[i]) / h[i] - (ys[i] - ys[i - 1]) / h[i - 1]);
    }
    for j in 1..k {
        let w = h[j] / diag[j - 1];
        diag[j] -= w * h[j];
        rhs[j] -= w * rhs[j - 1];
    }
    for j in (0..k).rev() {
        let upper = if j + 1 < k { h[j + 1] * m[j + 2] } else { 0.0 };
        m[j + 1] = (rhs[j] - upper) / diag[j];
    }
    m
}

/// The spline at `x` (inside the knots' range).
fn eval(xs: &[f64], ys: &[f64], m: &[f64], x: f64) -> f64 {
    let i = xs.partition_point(|&k| k <= x).clamp(1, xs.len() - 1) - 1;
    let h = xs[i + 1] - xs[i];
    let (a, b) = ((xs[i + 1] - x) / h, (x - xs[i]) / h);
    a * ys[i] + b * ys[i + 1] + ((a * a * a - a) * m[i] + (b * b * b - b) * m[i + 1]) * h * h / 6.0
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(n: usize) -> (Vec<i64>, Vec<usize>) {
        ((1..=n as i64).collect(), (6..6 + n).collect())
    }

    #[test]
    fn a_gap_in_a_smooth_motion_is_filled_by_the_spline() {
        let truth: Vec<Point> = (0..60)
            .map(|i| {
                let t = i as f64 / 100.0;
                [300.0 * (2.0 * t).sin(), 100.0 * t * t, 50.0]
            })
            .collect();
        let mut track: Vec<Option<Point>> = truth.iter().copied().map(Some).collect();
        for p in &mut track[20..28] {
            *p = None;
        }
        let (f, l) = names(60);
        let out = fill(&track, 10, "M", &FrameNames { file: "f", frames: &f, lines: &l }).unwrap();
        for i in 20..28 {
            for c in 0..3 {
                assert!((out[i][c] - truth[i][c]).abs() < 0.05, "frame {i} {c}: {} vs {}", out[i][c], truth[i][c]);
            }
        }
        assert_eq!(out[19], truth[19]);
    }

    #[test]
    fn a_long_gap_is_named_with_marker_and_frames() {
        let mut track: Vec<Option<Point>> = vec![Some([0.0; 3]); 40];
        for p in &mut track[10..25] {
            *p = None;
        }
        let (f, l) = names(40);
        let e =
            fill(&track, 10, "RHAN2", &FrameNames { file: "a.csv", frames: &f, lines: &l }).unwrap_err().to_string();
        assert!(e.starts_with("a.csv:16:") && e.contains("`RHAN2`") && e.contains("frames 11-25"), "{e}");
        let none = vec![None; 5];
        let e = fill(&none, 10, "X", &FrameNames { file: "a.csv", frames: &f[..5], lines: &l[..5] })
            .unwrap_err()
            .to_string();
        assert!(e.contains("whole recording"), "{e}");
    }

    #[test]
    fn edge_gaps_hold_the_nearest_position() {
        let mut track: Vec<Option<Point>> = (0..10).map(|i| Some([i as f64; 3])).collect();
        track[0] = None;
        track[9] = None;
        let (f, l) = names(10);
        let out = fill(&track, 2, "M", &FrameNames { file: "f", frames: &f, lines: &l }).unwrap();
        assert_eq!((out[0], out[9]), ([1.0; 3], [8.0; 3]));
    }
}
