//! BVH (Biovision hierarchy): joint rotations per frame, read with the `bvh_anim` crate; joint
//! positions by forward kinematics.
//!
//! Each joint's local transform is a translation by its `OFFSET` plus its position channels,
//! then its rotation channels **in the order the file lists them** (`CHANNELS 3 Zrotation
//! Xrotation Yrotation` is `R = Rz Rx Ry`, angles in degrees); a joint's global transform is its
//! parent's times its own, and its position the global translation. Joints are the "markers" of
//! the [`Recording`], by name (so the marker map's `bvh` set, `RightHand` etc., applies).
//!
//! BVH declares neither unit nor up axis. Read here: the **unit is centimetres** (the common
//! choice of BVH exporters; `MocapOptions::bvh_unit_mm` changes it) and **y is up** (the BVH
//! convention), so positions are turned to this project's z-up lab frame by a rotation about x:
//! `(x, y, z) -> (x, -z, y)`. Frames are numbered from 1; a frame's line is its line in the
//! file.

use std::path::Path;

use bvh_anim::{Bvh, ChannelType};
use nalgebra::{Matrix3, Vector3};

use crate::error::{Error, Result};

use super::Recording;

/// Largest file read (bytes).
pub const MAX_FILE_BYTES: u64 = 1 << 30;

/// Millimetres per BVH unit by default (centimetres).
pub const DEFAULT_UNIT_MM: f64 = 10.0;

/// Reads a BVH file, `unit_mm` millimetres per file unit.
pub fn read(path: &Path, unit_mm: f64) -> Result<Recording> {
    let text = crate::read_text(path, MAX_FILE_BYTES)?;
    parse(&text, &path.display().to_string(), unit_mm)
}

/// Parses a BVH text; `file` names it in errors.
pub fn parse(text: &str, file: &str, unit_mm: f64) -> Result<Recording> {
    if !(unit_mm.is_finite() && unit_mm > 0.0) {
        return Err(Error::param("bvh-unit", format!("{unit_mm} mm per unit must be positive")));
    }
    // bvh_anim's Display of an error unwraps its source; the kind's own Display is safe.
    let bvh = std::panic::catch_unwind(|| Bvh::from_bytes(text.as_bytes()))
        .map_err(|_| Error::parse(file, 0, "malformed BVH file"))?
        .map_err(|e| Error::parse(file, e.line().unwrap_or(0), format!("BVH: {:?}", e.kind())))?;
    let joints: Vec<_> = bvh.joints().collect();
    if joints.is_empty() {
        return Err(Error::parse(file, 1, "BVH: no joint in the HIERARCHY"));
    }
    let n = bvh.num_frames();
    let secs = bvh.frame_time().as_secs_f64();
    if !(secs.is_finite() && secs > 0.0) {
        return Err(Error::parse(file, 0, format!("BVH: Frame Time {secs} s is not positive")));
    }
    // The line of each motion frame: the non-blank lines after `Frame Time:`.
    let lines: Vec<usize> = {
        let mut it = text.lines().enumerate();
        let mut out = Vec::with_capacity(n);
        if it.by_ref().any(|(_, l)| l.trim_start().to_ascii_lowercase().starts_with("frame time")) {
            out.extend(it.filter(|(_, l)| !l.trim().is_empty()).map(|(i, _)| i + 1).take(n));
        }
        out.resize(n, 0);
        out
    };
    let mut names = Vec::with_capacity(joints.len());
    let mut parents = Vec::with_capacity(joints.len());
    for (k, j) in joints.iter().enumerate() {
        let d = j.data();
        let name = String::from_utf8_lossy(d.name().as_ref()).trim().to_string();
        let name = super::markers::bare_name(&name).to_string();
        if names.iter().any(|m: &String| m.eq_ignore_ascii_case(&name)) {
            return Err(Error::parse(file, 0, format!("BVH: joint `{name}` appears twice")));
        }
        names.push(name);
        let p = d.parent_index();
        if p.is_some_and(|p| p >= k) {
            return Err(Error::parse(file, 0, format!("BVH: joint `{}` comes before its parent", names[k])));
        }
        parents.push(p);
    }
    let mut positions = vec![Vec::with_capacity(n); joints.len()];
    let mut global: Vec<(Matrix3<f64>, Vector3<f64>)> = vec![(Matrix3::identity(), Vector3::zeros()); joints.len()];
    for (f, frame) in bvh.frames().enumerate() {
        for (k, j) in joints.iter().enumerate() {
            let d = j.data();
            let o = d.offset();
            let mut t = Vector3::new(o.x as f64, o.y as f64, o.z as f64);
            let mut r = Matrix3::identity();
            for ch in d.channels() {
                let v = frame[ch] as f64;
                if !v.is_finite() {
                    return Err(Error::parse(file, lines[f], format!("frame {}, joint `{}`: non-finite channel value", f + 1, names[k])));
                }
                let axis = |a: usize| {
                    let mut e = Vector3::zeros();
                    e[a] = 1.0;
                    nalgebra::Rotation3::from_axis_angle(&nalgebra::Unit::new_unchecked(e), v.to_radians()).into_inner()
                };
                match ch.channel_type() {
                    ChannelType::PositionX => t.x += v,
                    ChannelType::PositionY => t.y += v,
                    ChannelType::PositionZ => t.z += v,
                    ChannelType::RotationX => r *= axis(0),
                    ChannelType::RotationY => r *= axis(1),
                    ChannelType::RotationZ => r *= axis(2),
                }
            }
            global[k] = match parents[k] {
                None => (r, t),
                Some(p) => {
                    let (pr, pt) = global[p];
                    (pr * r, pt + pr * t)
                }
            };
            let p = global[k].1 * unit_mm;
            positions[k].push(Some([p.x, -p.z, p.y]));
        }
    }
    Ok(Recording {
        file: file.to_string(),
        frame_rate: 1.0 / secs,
        frames: (1..=n as i64).collect(),
        lines,
        markers: names,
        positions,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A root at (0, 100, 0) with a shoulder 20 to the right and a hand 30 further along x;
    /// frame 2 turns the shoulder by 90 degrees about z (y-up file: the arm points up).
    const ARM: &str = "HIERARCHY
ROOT Hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
  JOINT RightShoulder
  {
    OFFSET 20 0 0
    CHANNELS 3 Zrotation Xrotation Yrotation
    JOINT RightHand
    {
      OFFSET 30 0 0
      CHANNELS 3 Zrotation Xrotation Yrotation
      End Site
      {
        OFFSET 5 0 0
      }
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.01
0 100 0 0 0 0 0 0 0 0 0 0
0 100 0 0 0 0 90 0 0 0 0 0
";

    #[test]
    fn forward_kinematics_places_the_joints_z_up_in_mm() {
        let r = parse(ARM, "a.bvh", 10.0).unwrap();
        assert_eq!(r.markers, vec!["Hips", "RightShoulder", "RightHand"]);
        assert_eq!((r.frame_rate.round(), r.frames.clone(), r.lines.clone()), (100.0, vec![1, 2], vec![24, 25]));
        let hand = r.marker("RightHand").unwrap();
        // Frame 1: (50, 100, 0) cm, y up -> (500, 0, 1000) mm, z up.
        let h1 = hand[0].unwrap();
        assert!((h1[0] - 500.0).abs() < 1e-9 && h1[1].abs() < 1e-9 && (h1[2] - 1000.0).abs() < 1e-9, "{h1:?}");
        // Frame 2: the shoulder turned 90 degrees about z: the hand is 30 cm above it.
        let h2 = hand[1].unwrap();
        assert!((h2[0] - 200.0).abs() < 1e-9 && h2[1].abs() < 1e-9 && (h2[2] - 1300.0).abs() < 1e-9, "{h2:?}");
    }

    #[test]
    fn bad_files_are_named() {
        let e = parse(&ARM.replace("Frames: 2", "Frames: x"), "a.bvh", 10.0).unwrap_err().to_string();
        assert!(e.starts_with("a.bvh:"), "{e}");
        let e = parse("HIERARCHY\nROOT Hips\n{\n", "a.bvh", 10.0).unwrap_err().to_string();
        assert!(e.starts_with("a.bvh:") && e.contains("BVH"), "{e}");
    }
}
