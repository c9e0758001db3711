//! Rigid-body gap filling of a marker cluster: a marker missing for longer than the spline may
//! bridge is placed from the markers of its cluster that are seen, as Vicon Nexus's rigid-body
//! (pattern) fill does.
//!
//! The hand and shoulder points are centroids of clusters of markers (four each in the Vicon
//! upper-limb set) that sit on one segment of the body and move together. Where one or two
//! markers of a cluster are occluded for a long stretch while the others are seen, the
//! cluster's pose in each frame is fixed by the markers seen, and the missing ones follow:
//!
//! 1. **The cluster's shape** is the mean shape over the frames where every marker of the
//!    cluster is seen (generalised Procrustes: each such frame, centred, is rotated onto the
//!    current mean by Kabsch's least-squares rotation and the rotated frames are averaged; three
//!    rounds: 1, 3 and 10 give the same figures below to the hundredth of a millimetre).
//! 2. **In a frame of the gap**, the shape's markers that are seen (at least three, not in a
//!    line) are fitted to their observed positions by the rotation and translation of least
//!    squares ([`kabsch`]: the SVD of the cross-covariance, with the sign of the determinant
//!    corrected so that it is a rotation, not a reflection); the missing marker is the fitted
//!    shape's position of it.
//!
//! Two refinements Vicon's pattern fill has were measured and left out, as no better on the
//! shared recordings: the residual of the fit at the gap's edges interpolated over the gap (RMS
//! median / 90th percentile / max 1.28 / 2.83 / 5.03 mm against 1.31 / 2.78 / 4.30 mm without),
//! and the shape from the 10, 30 or 100 full frames nearest the gap instead of all (1.34 mm
//! median at each). The hand markers deform with the hand's posture by about a millimetre, and
//! neither the edges nor the neighbourhood of a gap say how they deform inside it.
//!
//! Measured on the shared recordings (`crates/cli/tests/mocap.rs`,
//! `rigid_body_fill_reconstructs_a_hand_marker_missing_for_300_frames`, which prints it): each
//! of the moving hand's four markers removed in turn for 300 frames of the movement (640
//! reconstructions) comes back with an RMS error of 1.31 mm (median; 90th percentile 2.78 mm,
//! at most 4.30 mm) against its recorded positions.
//!
//! Only where fewer than three markers of the cluster are seen (or only ones in a line) is the
//! pose not fixed, and the frames stay a gap: the caller refuses the recording, naming the
//! marker and the frames.

use nalgebra::{Matrix3, Vector3};

use howmodels_core::trajectory::Point;

/// Markers of a cluster that must be seen in a frame to fix its pose.
pub const MIN_SEEN: usize = 3;

/// Rounds of the generalised Procrustes mean (step 1).
const PROCRUSTES_ROUNDS: usize = 3;

/// Markers this close to a line (second singular value of their centred shape below this share
/// of the first) do not fix the rotation about that line: a numerical guard, not a tuned value.
const COLLINEAR: f64 = 1e-3;

fn v(p: Point) -> Vector3<f64> {
    Vector3::new(p[0], p[1], p[2])
}

fn centroid(ps: &[Vector3<f64>]) -> Vector3<f64> {
    ps.iter().fold(Vector3::zeros(), |a, p| a + p) / ps.len() as f64
}

/// The rotation `r` and translation `t` of least squares that take `from` onto `to`
/// (`to[i] ~ r from[i] + t`), by Kabsch's method; `None` when the points are fewer than three
/// or in a line (the rotation about it is then not fixed).
pub fn kabsch(from: &[Vector3<f64>], to: &[Vector3<f64>]) -> Option<(Matrix3<f64>, Vector3<f64>)> {
    if from.len() != to.len() || from.len() < MIN_SEEN {
        return None;
    }
    let (cf, ct) = (centroid(from), centroid(to));
    let mut h = Matrix3::zeros();
    for (p, q) in from.iter().zip(to) {
        h += (p - cf) * (q - ct).transpose();
    }
    // The shape's own spread says whether it fixes a rotation.
    let mut spread = Matrix3::zeros();
    for p in from {
        spread += (p - cf) * (p - cf).transpose();
    }
    let mut s = spread.symmetric_eigenvalues().iter().copied().collect::<Vec<_>>();
    s.sort_by(|a, b| b.total_cmp(a));
    if !(s[0] > 0.0 && s[1].max(0.0).sqrt() > COLLINEAR * s[0].sqrt()) {
        return None;
    }
    let svd = h.svd(true, true);
    let (u, vt) = (svd.u?, svd.v_t?);
    let d = (vt.transpose() * u.transpose()).determinant().signum();
    let r = vt.transpose() * Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, d)) * u.transpose();
    Some((r, ct - r * cf))
}

/// The mean shape of a cluster (step 1) from the frames where all its markers are seen
/// (`tracks[m][f]`: marker m in frame f), centred on its centroid; `None` without such a frame.
pub fn mean_shape(tracks: &[&[Option<Point>]]) -> Option<Vec<Vector3<f64>>> {
    let frames = tracks.first()?.len();
    let full: Vec<Vec<Vector3<f64>>> = (0..frames)
        .filter_map(|f| tracks.iter().map(|t| t[f].map(v)).collect::<Option<Vec<_>>>())
        .map(|ps| {
            let c = centroid(&ps);
            ps.into_iter().map(|p| p - c).collect()
        })
        .collect();
    let mut mean = full.first()?.clone();
    for _ in 0..PROCRUSTES_ROUNDS {
        let mut sum = vec![Vector3::zeros(); mean.len()];
        let mut used = 0usize;
        for shape in &full {
            let Some((r, _)) = kabsch(shape, &mean) else { continue };
            used += 1;
            for (s, p) in sum.iter_mut().zip(shape) {
                *s += r * p;
            }
        }
        if used == 0 {
            break;
        }
        let next: Vec<Vector3<f64>> = sum.into_iter().map(|s| s / used as f64).collect();
        let c = centroid(&next);
        mean = next.into_iter().map(|p| p - c).collect();
    }
    Some(mean)
}

/// The pose (rotation, translation) of the cluster's shape in frame `f`, fitted to the markers
/// with a position there (`known[m][f]`); `None` when they do not fix it.
pub fn pose(shape: &[Vector3<f64>], known: &[Vec<Option<Point>>], f: usize) -> Option<(Matrix3<f64>, Vector3<f64>)> {
    let seen: Vec<usize> = (0..known.len()).filter(|&m| known[m][f].is_some()).collect();
    let from: Vec<Vector3<f64>> = seen.iter().map(|&m| shape[m]).collect();
    let to: Vec<Vector3<f64>> = seen.iter().map(|&m| v(known[m][f].expect("seen"))).collect();
    kabsch(&from, &to)
}

/// The positions of marker `m` in frames `start..=end` (all without a position in `known`),
/// placed from the other markers by the rigid-body fit (module documentation); `Err(f)` names
/// the first frame of the gap in which the markers with a position do not fix the pose.
///
/// Only `known` is used, never a position filled here: a marker placed by the fit does not
/// help place another.
pub fn fill_gap(
    shape: &[Vector3<f64>],
    known: &[Vec<Option<Point>>],
    m: usize,
    (start, end): (usize, usize),
) -> Result<Vec<Point>, usize> {
    (start..=end).map(|f| pose(shape, known, f).map(|(r, t)| (r * shape[m] + t).into()).ok_or(f)).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rot(axis: [f64; 3], angle: f64) -> Matrix3<f64> {
        *nalgebra::Rotation3::from_axis_angle(&nalgebra::Unit::new_normalize(v(axis)), angle).matrix()
    }

    /// A rigid cluster of four markers moving and turning, marker 1 hidden in frames 20-59:
    /// (seen, truth).
    fn moving_cluster() -> (Vec<Vec<Option<Point>>>, Vec<Vec<Point>>) {
        let shape = [[30.0, 0.0, 0.0], [0.0, 25.0, 0.0], [-20.0, -10.0, 5.0], [5.0, -5.0, 30.0]];
        let truth: Vec<Vec<Point>> = (0..4)
            .map(|m| {
                (0..80)
                    .map(|f| {
                        let t = f as f64 / 80.0;
                        let r = rot([0.3, 1.0, 0.2], 2.0 * t);
                        (r * v(shape[m]) + Vector3::new(500.0 * t, 100.0 * t * t, 800.0)).into()
                    })
                    .collect()
            })
            .collect();
        let mut seen: Vec<Vec<Option<Point>>> = truth.iter().map(|t| t.iter().copied().map(Some).collect()).collect();
        seen[1][20..60].fill(None);
        (seen, truth)
    }

    /// The largest distance of marker 1's placed positions (frames 20-59) from the truth.
    fn worst(placed: &[Point], truth: &[Vec<Point>]) -> f64 {
        placed.iter().zip(&truth[1][20..60]).map(|(p, q)| (v(*p) - v(*q)).norm()).fold(0.0, f64::max)
    }

    #[test]
    fn kabsch_recovers_a_rotation_and_refuses_a_line() {
        let from: Vec<Vector3<f64>> =
            [[1.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 3.0], [1.0, 1.0, 1.0]].map(v).to_vec();
        let r = rot([1.0, -2.0, 0.5], 0.7);
        let t = Vector3::new(10.0, -4.0, 2.0);
        let to: Vec<Vector3<f64>> = from.iter().map(|p| r * p + t).collect();
        let (r2, t2) = kabsch(&from, &to).unwrap();
        assert!((r2 - r).norm() < 1e-9 && (t2 - t).norm() < 1e-9, "{r2} {t2}");
        // A mirror image is fitted by the best rotation, never a reflection.
        let mirrored: Vec<Vector3<f64>> = from.iter().map(|p| Vector3::new(-p[0], p[1], p[2])).collect();
        let (r3, _) = kabsch(&from, &mirrored).unwrap();
        assert!((r3.determinant() - 1.0).abs() < 1e-9);
        let line: Vec<Vector3<f64>> = (0..3).map(|i| Vector3::new(i as f64, 2.0 * i as f64, 0.0)).collect();
        assert!(kabsch(&line, &line).is_none());
        assert!(kabsch(&from[..2], &to[..2]).is_none());
    }

    #[test]
    fn a_hidden_marker_of_a_rigid_cluster_is_placed_exactly() {
        let (known, truth) = moving_cluster();
        let tracks: Vec<&[Option<Point>]> = known.iter().map(Vec::as_slice).collect();
        let shape = mean_shape(&tracks).unwrap();
        let placed = fill_gap(&shape, &known, 1, (20, 59)).unwrap();
        assert!(worst(&placed, &truth) < 1e-6, "{}", worst(&placed, &truth));
    }

    #[test]
    fn two_markers_seen_do_not_fix_the_pose() {
        let (mut known, _) = moving_cluster();
        known[2][30..40].fill(None);
        let tracks: Vec<&[Option<Point>]> = known.iter().map(Vec::as_slice).collect();
        let shape = mean_shape(&tracks).unwrap();
        assert_eq!(fill_gap(&shape, &known, 1, (20, 59)), Err(30));
        assert!(mean_shape(&[&[None, Some([0.0; 3])][..], &[Some([0.0; 3]), None][..]]).is_none());
    }
}
