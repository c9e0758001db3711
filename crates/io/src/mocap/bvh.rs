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

pub use crate::limits::BVH_FILE_BYTES as MAX_FILE_BYTES;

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
    precheck(text, file)?;
    // bvh_anim's Display of an error unwraps its source; the kind's own Display is safe.
    let bvh = super::guarded(file, "bvh_anim", || Bvh::from_bytes(text.as_bytes()))?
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
                    return Err(Error::parse(
                        file,
                        lines[f],
                        format!("frame {}, joint `{}`: non-finite channel value", f + 1, names[k]),
                    ));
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
            if !(p.x.is_finite() && p.y.is_finite() && p.z.is_finite()) {
                return Err(Error::parse(
                    file,
                    lines[f],
                    format!("frame {}, joint `{}`: non-finite position", f + 1, names[k]),
                ));
            }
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

pub use crate::limits::BVH_JOINTS as MAX_JOINTS;

pub use crate::limits::BVH_DEPTH as MAX_DEPTH;

/// Checks what bvh_anim 0.4 assumes of a file before it is given one, so that bad input is an
/// error naming its line and not a panic inside the crate (see [`super::guarded`]). From a
/// reading of its parser (`parse.rs`): it `panic!`s on a second `HIERARCHY` or `ROOT`, an `End`
/// without `Site`, a `JOINT` outside the hierarchy or without a name, and a `}` without its
/// `{` (its depth counter underflows); it reserves channels x `Frames:` values before reading
/// one (a large count aborts the process on allocation); and it silently mis-assigns joints and
/// channels where a `{` shares its line with something else (it looks only at a line's first
/// token), where a joint has two End Sites or neither a child nor an End Site, and where
/// `CHANNELS n` lists other than n channels. So the hierarchy must follow the BVH grammar, one
/// keyword per line:
///
/// ```text
/// HIERARCHY
/// ROOT name { OFFSET x y z  CHANNELS n c1 .. cn  (JOINT name { ... })+ | End Site { OFFSET x y z } }
/// MOTION
/// Frames: F
/// Frame Time: t
/// F lines of one value per channel
/// ```
///
/// (tokens are split as bvh_anim splits them: at ASCII white space and, in the hierarchy, at
/// `:`, so a joint name with a `:` is refused rather than cut at it). Numbers are left to
/// bvh_anim, which returns errors for them.
fn precheck(text: &str, file: &str) -> Result<()> {
    let mut h = Cursor { lines: text.lines().collect(), at: 0, file };
    let (n, _, t) = h.next("`HIERARCHY`")?;
    if t != ["HIERARCHY"] {
        return Err(h.err(n, format!("expected `HIERARCHY`, found `{}`", t.join(" "))));
    }
    struct Open {
        name: String,
        line: usize,
        has_joint: bool,
        has_end: bool,
    }
    let (n, line, t) = h.next("`ROOT`")?;
    if t.first() != Some(&"ROOT") {
        return Err(h.err(n, format!("expected `ROOT name`, found `{}`", t.join(" "))));
    }
    let root = h.joint_name(n, line, &t, "ROOT")?;
    let mut channels = h.block_header(&format!("joint `{root}`"), true)?;
    let mut stack = vec![Open { name: root, line: n, has_joint: false, has_end: false }];
    let mut joints = 1usize;
    while let Some(top) = stack.last_mut() {
        let (n, line, t) = h.next(&format!("the end of joint `{}` (opened at line {})", top.name, top.line))?;
        match t[0] {
            "JOINT" => {
                if top.has_end {
                    return Err(h.err(n, format!("joint `{}` has an End Site and a child joint", top.name)));
                }
                top.has_joint = true;
                let name = h.joint_name(n, line, &t, "JOINT")?;
                joints += 1;
                if joints > MAX_JOINTS || stack.len() >= MAX_DEPTH {
                    return Err(h.err(n, format!("more than {MAX_JOINTS} joints or deeper than {MAX_DEPTH}")));
                }
                channels += h.block_header(&format!("joint `{name}`"), true)?;
                stack.push(Open { name, line: n, has_joint: false, has_end: false });
            }
            "End" => {
                if t != ["End", "Site"] {
                    return Err(h.err(n, format!("expected `End Site`, found `{}`", t.join(" "))));
                }
                if top.has_joint || top.has_end {
                    return Err(h.err(n, format!("an End Site must be the only child of joint `{}`", top.name)));
                }
                top.has_end = true;
                let of = format!("the End Site of `{}`", top.name);
                h.block_header(&of, false)?;
                h.alone("}", &of)?;
            }
            "}" if t.len() == 1 => {
                if !(top.has_joint || top.has_end) {
                    return Err(h.err(n, format!("joint `{}` has neither a child joint nor an End Site", top.name)));
                }
                stack.pop();
            }
            _ => return Err(h.err(n, format!("unexpected `{}` in joint `{}`", line.trim(), top.name))),
        }
    }
    // The motion section, read line by line as bvh_anim reads it (blank = white space only).
    let (n, l) = h.next_nonblank("`MOTION`")?;
    if l.trim() != "MOTION" {
        return Err(h.err(n, format!("expected `MOTION` after the hierarchy, found `{}`", l.trim())));
    }
    let (n, l) = h.next_nonblank("`Frames: F`")?;
    let frames = match hierarchy_tokens(l).as_slice() {
        ["Frames", f] => f.parse::<usize>().map_err(|_| h.err(n, format!("`Frames: {f}`: not a number of frames")))?,
        _ => return Err(h.err(n, format!("expected `Frames: F`, found `{}`", l.trim()))),
    };
    let frames_line = n;
    let (n, l) = h.next_nonblank("`Frame Time: t`")?;
    if !l.trim_start().starts_with("Frame Time:") {
        return Err(h.err(n, format!("expected `Frame Time: t`, found `{}`", l.trim())));
    }
    let mut held = 0usize;
    while let Ok((n, l)) = h.next_nonblank("") {
        held += 1;
        let values = l.split_ascii_whitespace().count();
        if values != channels {
            return Err(h.err(n, format!("frame {held}: {values} values, the hierarchy has {channels} channels")));
        }
    }
    if held != frames {
        return Err(h.err(frames_line, format!("`Frames: {frames}`, but {held} frame lines follow")));
    }
    Ok(())
}

/// A line's tokens as bvh_anim splits the hierarchy: at ASCII white space and `:`.
fn hierarchy_tokens(line: &str) -> Vec<&str> {
    line.trim().split(|c: char| c.is_ascii_whitespace() || c == ':').filter(|t| !t.is_empty()).collect()
}

/// The lines of a BVH text with a position, for [`precheck`].
struct Cursor<'a> {
    lines: Vec<&'a str>,
    /// Lines read so far (the next line's 1-based number minus 1).
    at: usize,
    file: &'a str,
}

impl<'a> Cursor<'a> {
    fn err(&self, line: usize, msg: String) -> Error {
        Error::parse(self.file, line, format!("BVH: {msg}"))
    }
    /// The next line with a token (bvh_anim skips the others in the hierarchy): its number,
    /// text and tokens; at the end, an error saying what was expected.
    fn next(&mut self, what: &str) -> Result<(usize, &'a str, Vec<&'a str>)> {
        while let Some(&l) = self.lines.get(self.at) {
            self.at += 1;
            let t = hierarchy_tokens(l);
            if !t.is_empty() {
                return Ok((self.at, l, t));
            }
        }
        Err(self.err(self.at + 1, format!("the file ends where {what} was expected")))
    }
    /// The next line that is not white space only: its number and text.
    fn next_nonblank(&mut self, what: &str) -> Result<(usize, &'a str)> {
        while let Some(&l) = self.lines.get(self.at) {
            self.at += 1;
            if !l.trim().is_empty() {
                return Ok((self.at, l));
            }
        }
        Err(self.err(self.at + 1, format!("the file ends where {what} was expected")))
    }
    /// The next line is `tok` alone.
    fn alone(&mut self, tok: &str, of: &str) -> Result<()> {
        let (n, _, t) = self.next(&format!("`{tok}` of {of}"))?;
        if t != [tok] {
            return Err(self.err(n, format!("expected `{tok}` alone on its line for {of}, found `{}`", t.join(" "))));
        }
        Ok(())
    }
    /// The joint name of a `ROOT` / `JOINT` line: one token, without `:`.
    fn joint_name(&self, n: usize, line: &str, t: &[&str], kw: &str) -> Result<String> {
        let rest: Vec<&str> = line.split_ascii_whitespace().skip(1).collect();
        match rest.as_slice() {
            [name] if name.contains(':') => {
                Err(self.err(n, format!("joint name `{name}` has a `:` (bvh_anim cuts names there)")))
            }
            [name] if t.len() == 2 && t[0] == kw => Ok(name.to_string()),
            [] => Err(self.err(n, format!("`{kw}` without a joint name"))),
            _ => Err(self.err(n, format!("`{}`: expected `{kw}` and one joint name", line.trim()))),
        }
    }
    /// A block's `{` and `OFFSET x y z`, and for a joint (not an End Site) `CHANNELS n c1 ..
    /// cn`: returns n.
    fn block_header(&mut self, of: &str, joint: bool) -> Result<usize> {
        self.alone("{", of)?;
        let (n, _, t) = self.next(&format!("`OFFSET` of {of}"))?;
        if t.first() != Some(&"OFFSET") || t.len() != 4 {
            return Err(self.err(n, format!("expected `OFFSET x y z` for {of}, found `{}`", t.join(" "))));
        }
        // bvh_anim reads an offset as f32: one that overflows it is infinite, and so would be
        // every position below it.
        if let Some(v) = t[1..].iter().find(|v| v.parse::<f32>().is_ok_and(|x| !x.is_finite())) {
            return Err(self.err(n, format!("OFFSET of {of}: `{v}` is not a finite number")));
        }
        if !joint {
            return Ok(0);
        }
        let (n, _, t) = self.next(&format!("`CHANNELS` of {of}"))?;
        match t.as_slice() {
            ["CHANNELS", c, names @ ..] => match c.parse::<usize>() {
                Ok(c) if c == names.len() && c <= 6 => Ok(c),
                Ok(c) => Err(self.err(
                    n,
                    format!("`CHANNELS {c}` lists {} channels (a count of its channels, at most 6)", names.len()),
                )),
                Err(_) => Err(self.err(n, format!("`CHANNELS {c}`: the count is not a number"))),
            },
            _ => Err(self.err(n, format!("expected `CHANNELS n ...` for {of}, found `{}`", t.join(" ")))),
        }
    }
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

    /// Each case: the file with one change, the line and text of the error.
    #[test]
    fn the_precheck_refuses_what_bvh_anim_would_panic_on_or_misread() {
        let cases: &[(String, &str)] = &[
            // A second HIERARCHY (bvh_anim: `panic!("Unexpected hierarchy")`).
            (
                ARM.replace("    JOINT RightHand", "    HIERARCHY\n    JOINT RightHand"),
                "a.bvh:10: BVH: unexpected `HIERARCHY` in joint `RightShoulder`",
            ),
            // A `}` more than `{` (its depth counter underflows).
            (ARM.replace("MOTION", "}\nMOTION"), "a.bvh:21: BVH: expected `MOTION` after the hierarchy, found `}`"),
            // `End` without `Site`.
            (ARM.replace("End Site", "End"), "a.bvh:14: BVH: expected `End Site`, found `End`"),
            // JOINT without a name.
            (ARM.replace("JOINT RightHand", "JOINT"), "a.bvh:10: BVH: `JOINT` without a joint name"),
            // A `{` sharing its line (bvh_anim would drop the OFFSET after it).
            (
                ARM.replace("{\n    OFFSET 20 0 0", "{ OFFSET 20 0 0"),
                "a.bvh:7: BVH: expected `{` alone on its line for joint `RightShoulder`, found `{ OFFSET 20 0 0`",
            ),
            // CHANNELS listing other than its count.
            (
                ARM.replace(
                    "CHANNELS 3 Zrotation Xrotation Yrotation\n    JOINT",
                    "CHANNELS 2 Zrotation Xrotation Yrotation\n    JOINT",
                ),
                "a.bvh:9: BVH: `CHANNELS 2` lists 3 channels",
            ),
            // A leaf without End Site (bvh_anim would never store the joint).
            (
                ARM.replace("      End Site\n      {\n        OFFSET 5 0 0\n      }\n", ""),
                "a.bvh:14: BVH: joint `RightHand` has neither a child joint nor an End Site",
            ),
            // A name with `:` (bvh_anim cuts it there).
            (
                ARM.replace("JOINT RightHand", "JOINT arm:RightHand"),
                "a.bvh:10: BVH: joint name `arm:RightHand` has a `:`",
            ),
            // A frame count that would make bvh_anim reserve 12 x 10^12 values.
            (
                ARM.replace("Frames: 2", "Frames: 1000000000000"),
                "a.bvh:22: BVH: `Frames: 1000000000000`, but 2 frame lines follow",
            ),
            // A frame with a value missing.
            (
                ARM.replace("0 100 0 0 0 0 90 0 0 0 0 0", "0 100 0 0 0 0 90 0 0 0 0"),
                "a.bvh:25: BVH: frame 2: 11 values, the hierarchy has 12 channels",
            ),
            // An offset beyond f32 (every position below it infinite; found by the fuzzer).
            (
                ARM.replace("OFFSET 30 0 0", "OFFSET 30 0 1e39"),
                "a.bvh:12: BVH: OFFSET of joint `RightHand`: `1e39` is not a finite number",
            ),
            // The file ends inside the hierarchy.
            (
                ARM[..ARM.find("  JOINT RightShoulder").unwrap()].to_string(),
                "a.bvh:6: BVH: the file ends where the end of joint `Hips` (opened at line 2) was expected",
            ),
        ];
        for (text, want) in cases {
            let e = parse(text, "a.bvh", 10.0).unwrap_err().to_string();
            assert!(e.starts_with(want), "got {e}\nwant {want}");
        }
    }

    #[test]
    fn a_panic_inside_the_crate_is_a_parse_error_naming_the_file() {
        let e = crate::mocap::guarded("a.bvh", "bvh_anim", || -> u8 { panic!("Unexpected hierarchy") }).unwrap_err();
        assert_eq!(e.to_string(), "a.bvh:0: malformed file: the `bvh_anim` reader failed on it (Unexpected hierarchy)");
    }

    #[test]
    fn bad_files_are_named() {
        let e = parse(&ARM.replace("Frames: 2", "Frames: x"), "a.bvh", 10.0).unwrap_err().to_string();
        assert!(e.starts_with("a.bvh:"), "{e}");
        let e = parse("HIERARCHY\nROOT Hips\n{\n", "a.bvh", 10.0).unwrap_err().to_string();
        assert!(e.starts_with("a.bvh:") && e.contains("BVH"), "{e}");
    }
}
