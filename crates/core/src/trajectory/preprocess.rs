//! Paper VI's preprocessing, each step configurable: trim, resample, shoulder frame, align ends.

use serde::{Deserialize, Serialize};

use super::spline::resample_smoothing;
use super::{Point, Segment, MIN_POINTS};
use crate::error::{Error, Result};

/// Preprocessing of a [`Segment`] into the representation that is clustered.
///
/// Order (the reading of `notes/paper-readings.md`): trim the labelled segment, then resample the
/// rest with a natural cubic spline, then express it in the shoulder frame, then align end points.
/// Trimming first means component 30 of 100 really is "the first third" of the motion (Fig. 8).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Preprocess {
    /// Share of frames cut at the start (paper: 16%).
    pub trim_start: f64,
    /// Share of frames cut at the end (paper: 9%).
    pub trim_end: f64,
    /// Number of points after resampling (paper: 100); `None` keeps the frames as they are
    /// (then every segment of a set must have the same length).
    pub resample: Option<usize>,
    /// Knots of the smoothing spline used for resampling (default 10); `None` or a value of at
    /// least the number of frames interpolates every frame (the paper's "spline interpolation").
    /// See [`resample_smoothing`](super::spline::resample_smoothing) for why tracked data needs it.
    pub smoothing_knots: Option<usize>,
    /// Transform into the person-intrinsic shoulder frame when shoulder positions are given.
    pub shoulder_frame: bool,
    /// Translate every trajectory so that its last point is the origin.
    pub align_end: bool,
}

impl Default for Preprocess {
    fn default() -> Self {
        Preprocess {
            trim_start: 0.16,
            trim_end: 0.09,
            resample: Some(100),
            smoothing_knots: Some(10),
            shoulder_frame: true,
            align_end: true,
        }
    }
}

impl Preprocess {
    /// No step at all: the points are used as given.
    pub fn none() -> Self {
        Preprocess {
            trim_start: 0.0,
            trim_end: 0.0,
            resample: None,
            smoothing_knots: None,
            shoulder_frame: false,
            align_end: false,
        }
    }

    /// Checks the parameters.
    pub fn validate(&self) -> Result<()> {
        let ok = |v: f64| v.is_finite() && (0.0..1.0).contains(&v);
        if !ok(self.trim_start) || !ok(self.trim_end) || self.trim_start + self.trim_end >= 1.0 {
            return Err(Error::param(
                "trim",
                format!(
                    "trim_start {} and trim_end {} must be in [0, 1) and sum below 1",
                    self.trim_start, self.trim_end
                ),
            ));
        }
        if self.smoothing_knots.is_some_and(|k| k < 4) {
            return Err(Error::param("smoothing_knots", "at least 4 knots are needed"));
        }
        if let Some(m) = self.resample {
            if m < MIN_POINTS {
                return Err(Error::param("resample", format!("{m} points, at least {MIN_POINTS} are needed")));
            }
        }
        Ok(())
    }

    /// The frame range `[start, end)` kept by trimming a segment of `n` frames.
    pub fn trim_range(&self, n: usize) -> (usize, usize) {
        let start = (n as f64 * self.trim_start).floor() as usize;
        let end = n - (n as f64 * self.trim_end).floor() as usize;
        (start, end.max(start))
    }

    /// Applies all enabled steps to a validated segment and returns its points.
    pub fn apply(&self, seg: &Segment) -> Result<Vec<Point>> {
        seg.validate()?;
        let (start, end) = self.trim_range(seg.points.len());
        if end - start < MIN_POINTS {
            return Err(Error::Segment {
                id: seg.id.clone(),
                message: format!(
                    "points: {} points leave {} after trimming {:.0}% / {:.0}%, at least {MIN_POINTS} are needed",
                    seg.points.len(),
                    end - start,
                    100.0 * self.trim_start,
                    100.0 * self.trim_end
                ),
            });
        }
        let kept = &seg.points[start..end];
        let mut pts = match self.resample {
            Some(m) => resample_smoothing(kept, m, self.smoothing_knots.unwrap_or(usize::MAX)),
            None => kept.to_vec(),
        };
        if self.shoulder_frame {
            if let (Some(l), Some(r)) = (&seg.left_shoulder, &seg.right_shoulder) {
                to_shoulder_frame(&mut pts, l[start], r[start]);
            }
        }
        if self.align_end {
            let last = *pts.last().expect("at least MIN_POINTS points");
            for p in &mut pts {
                for c in 0..3 {
                    p[c] -= last[c];
                }
            }
        }
        Ok(pts)
    }
}

/// The person-intrinsic frame (paper VI; reading of `notes/paper-readings.md`), taken at the
/// segment's first kept frame: origin at the midpoint of SBL and SBR projected on the floor,
/// x along SBL -> SBR in the horizontal plane (the person's right), y = z x x (forward); z is left
/// unchanged. Only x and y are affected, as the paper says. A degenerate frame (both shoulders at
/// the same x, y) keeps the world axes, translated.
pub fn to_shoulder_frame(points: &mut [Point], left: Point, right: Point) {
    let ox = 0.5 * (left[0] + right[0]);
    let oy = 0.5 * (left[1] + right[1]);
    let (dx, dy) = (right[0] - left[0], right[1] - left[1]);
    let len = (dx * dx + dy * dy).sqrt();
    let (ux, uy) = if len > 0.0 { (dx / len, dy / len) } else { (1.0, 0.0) };
    // x' = (ux, uy), y' = z x x' = (-uy, ux).
    for p in points {
        let (px, py) = (p[0] - ox, p[1] - oy);
        p[0] = px * ux + py * uy;
        p[1] = -px * uy + py * ux;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn seg(n: usize) -> Segment {
        Segment::new("s", (0..n).map(|i| [i as f64, (i * i) as f64, 1.0]).collect())
    }

    #[test]
    fn trims_the_paper_shares() {
        let p = Preprocess::default();
        assert_eq!(p.trim_range(100), (16, 91));
        assert_eq!(p.trim_range(4), (0, 4));
    }

    #[test]
    fn aligns_the_end_point_and_resamples() {
        let out = Preprocess::default().apply(&seg(50)).unwrap();
        assert_eq!(out.len(), 100);
        assert_eq!(*out.last().unwrap(), [0.0, 0.0, 0.0]);
    }

    #[test]
    fn too_short_after_trim_is_an_error_naming_the_segment() {
        let p = Preprocess { trim_start: 0.4, trim_end: 0.4, ..Preprocess::default() };
        let e = p.apply(&seg(6)).unwrap_err().to_string();
        assert!(e.contains("segment s") && e.contains("after trimming"), "{e}");
    }

    #[test]
    fn shoulder_frame_faces_forward() {
        // A person at (10, 5) facing -x: right shoulder is at +y from the left one.
        let l = [10.0, 4.0, 1.5];
        let r = [10.0, 6.0, 1.5];
        let mut pts = vec![[9.0, 5.0, 1.0]]; // one unit in front of them
        to_shoulder_frame(&mut pts, l, r);
        assert!((pts[0][0]).abs() < 1e-12 && (pts[0][1] - 1.0).abs() < 1e-12 && pts[0][2] == 1.0);
    }
}
