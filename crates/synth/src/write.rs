//! Writing a simulated data set in the TUM Kitchen layout (plus ground truth).

use howmodels_io::tum_vocab::HandNames;
use std::fmt::Write as _;
use std::path::Path;

use rayon::prelude::*;

use super::{generate, Dataset, Episode, Hand, SynthParams, JOINTS};
use crate::{Error, Result};

/// What was written.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Summary {
    /// Episodes written.
    pub episodes: usize,
    /// Frames over all episodes.
    pub frames: usize,
    /// Labelled segments (rows of ground_truth.csv).
    pub segments: usize,
    /// Reaching segments.
    pub reaching: usize,
    /// Tracking glitches.
    pub glitches: usize,
}

/// Generates the data set and writes it under `dir` (created if needed).
pub fn write_dataset(dir: &Path, p: &SynthParams) -> Result<Summary> {
    let ds = generate(p)?;
    write(dir, &ds)
}

fn save(path: &Path, text: &str) -> Result<()> {
    std::fs::write(path, text).map_err(|e| Error::io(path, e))
}

/// The header of poses.csv: `instance,time,BECX,BECY,BECZ,...`.
pub fn poses_header() -> String {
    let mut h = String::from("instance,time");
    for j in JOINTS {
        for a in ["X", "Y", "Z"] {
            h.push(',');
            h.push_str(j);
            h.push_str(a);
        }
    }
    h
}

fn poses_csv(e: &Episode) -> String {
    let mut s = String::with_capacity(e.frames() * 28 * 3 * 10);
    s.push_str(&poses_header());
    s.push('\n');
    for (i, (t, f)) in e.time.iter().zip(&e.poses).enumerate() {
        let _ = write!(s, "{i},{t:.6}");
        for p in f {
            let _ = write!(s, ",{:.3},{:.3},{:.3}", p[0], p[1], p[2]);
        }
        s.push('\n');
    }
    s
}

fn labels_csv(e: &Episode) -> String {
    let l = e.hand_labels(Hand::Left);
    let r = e.hand_labels(Hand::Right);
    let mut s = String::from("instance,lefthand,righthand,trunk\n");
    for i in 0..e.frames() {
        let name = |x: Option<super::HandLabel>| x.map(|x| x.as_str()).unwrap_or("");
        let _ = writeln!(s, "{i},{},{},{}", name(l[i]), name(r[i]), e.trunk[i].as_str());
    }
    s
}

fn objects_csv(e: &Episode) -> String {
    let l = e.hand_objects(Hand::Left);
    let r = e.hand_objects(Hand::Right);
    let mut s = String::from("instance,lefthand,righthand\n");
    for i in 0..e.frames() {
        let name = |x: Option<super::Obj>| x.map(|x| x.name()).unwrap_or("");
        let _ = writeln!(s, "{i},{},{}", name(l[i]), name(r[i]));
    }
    s
}

/// Writes an in-memory data set under `dir`.
pub fn write(dir: &Path, ds: &Dataset) -> Result<Summary> {
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    ds.episodes.par_iter().try_for_each(|e| -> Result<()> {
        let d = dir.join(&e.name);
        std::fs::create_dir_all(&d).map_err(|err| Error::io(&d, err))?;
        save(&d.join("poses.csv"), &poses_csv(e))?;
        save(&d.join("labels.csv"), &labels_csv(e))?;
        save(&d.join("objects.csv"), &objects_csv(e))
    })?;
    let gt = ds.ground_truth();
    let mut s = String::from("episode,hand,action,start,end,objectActedOn,family\n");
    for g in &gt {
        let _ = writeln!(s, "{},{},{},{},{},{},{}", g.episode, g.hand, g.action, g.start, g.end, g.object, g.family);
    }
    save(&dir.join("ground_truth.csv"), &s)?;
    let mut s = String::from("episode,joint,start,end,dx,dy,dz\n");
    for e in &ds.episodes {
        for g in &e.glitches {
            let _ = writeln!(
                s,
                "{},{},{},{},{:.1},{:.1},{:.1}",
                e.name, JOINTS[g.joint], g.start, g.end, g.offset[0], g.offset[1], g.offset[2]
            );
        }
    }
    save(&dir.join("glitches.csv"), &s)?;
    let mut s = String::from("subject,height,arm_scale,dominant,episodes\n");
    for (i, sub) in ds.subjects.iter().enumerate() {
        let n = ds.episodes.iter().filter(|e| e.subject == i).count();
        let _ = writeln!(s, "{i},{:.0},{:.2},{},{n}", sub.height, sub.arm_scale, sub.dominant.column());
    }
    save(&dir.join("subjects.csv"), &s)?;
    Ok(Summary {
        episodes: ds.episodes.len(),
        frames: ds.episodes.iter().map(|e| e.frames()).sum(),
        segments: gt.len(),
        reaching: gt.iter().filter(|g| g.action == "Reaching").count(),
        glitches: ds.episodes.iter().map(|e| e.glitches.len()).sum(),
    })
}
