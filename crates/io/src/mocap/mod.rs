//! Motion-capture recordings in: Vicon Nexus trajectories CSV ([`vicon`]), C3D ([`c3d`]) and BVH
//! ([`bvh`]), turned into labelled [`Segment`]s.
//!
//! A file is read into a [`Recording`] (marker or joint positions per frame, millimetres, the
//! file's own frame; the lab frames of Vicon and of the shared UE_ADL data are z-up, which is
//! what the shoulder frame of the preprocessing assumes). Then, per recording:
//!
//! 1. labels from the file name ([`labels::NamePattern`]) or a manifest ([`labels`]);
//! 2. the marker map ([`markers`]) picks the moving hand's markers (the `arm` label; when no
//!    label says, the hand whose centroid travels farther) and both shoulders' markers;
//! 3. their gaps are filled (a cubic spline up to `max_gap` frames, beyond it the rigid-body fit
//!    of the marker's cluster, [`rigid`]) or refused ([`gaps`]);
//! 4. the hand point and the shoulders are the per-frame centroids of their markers;
//! 5. the movements are found from the hand speed
//!    ([`howmodels_core::trajectory::segmentation`]), or taken from the manifest's frame
//!    range, or the whole recording is one movement ([`MocapOptions::segmentation`] `None`);
//! 6. each movement is a [`Segment`]: id = the file's path relative to the loaded directory
//!    without extension (`ADL001/ADL001FL1`; `...:onset-offset` frame numbers when a recording
//!    holds several movements), points = hand centroids, both shoulders, action, observables, and
//!    its [`SegmentSource`] (episode = that id's file part, hand, first and last frame number).
//!
//! **A directory (or a manifest) survives its bad files.** A lab's directory holds a few files
//! that cannot be used: unreadable or cut short, a name without labels, a marker gap that
//! neither the spline nor the rigid-body fit fills, no movement. Each such file is skipped: its
//! error goes into [`MocapReport::unusable`] (with the [`Problem`] it had), nothing of it into
//! the segments, and the rest is loaded. Only when no file is usable is the load an error
//! (naming every file and its problem). [`MocapOptions::strict`] keeps the abort at the first
//! problem (in file order), and a single file given on its own always fails with its error.

pub mod bvh;
pub mod c3d;
pub mod gaps;
pub mod labels;
pub mod markers;
pub mod options;
pub mod rigid;
pub mod vicon;

use crate::tum_vocab::HandNames;
use std::path::{Path, PathBuf};

use rayon::prelude::*;
use regex::Regex;

use crate::error::{Error, Result};
use howmodels_core::trajectory::segmentation::{self, Segmentation};
use howmodels_core::trajectory::{observable, Hand, Point, Segment, SegmentSource, MIN_POINTS};

use labels::{Labels, ManifestEntry, NamePattern};
use markers::{MarkerOverrides, Role};
pub use options::{MocapOptionsBuilder, OptionError, OptionValue};

/// Marker (or joint) positions of one recording.
#[derive(Clone, Debug, PartialEq)]
pub struct Recording {
    /// The file, as named in errors.
    pub file: String,
    /// Frames per second.
    pub frame_rate: f64,
    /// Frame number of each frame, as the file counts them (strictly increasing).
    pub frames: Vec<i64>,
    /// Line of each frame in a text file (0 for binary formats).
    pub lines: Vec<usize>,
    /// Marker names without a subject prefix.
    pub markers: Vec<String>,
    /// Per marker, per frame: the position in millimetres, `None` where the marker was not seen.
    pub positions: Vec<Vec<Option<Point>>>,
}

impl Recording {
    /// Number of frames.
    pub fn len(&self) -> usize {
        self.frames.len()
    }
    /// True without frames.
    pub fn is_empty(&self) -> bool {
        self.frames.is_empty()
    }
    /// The positions of a marker, by name (ignoring case).
    pub fn marker(&self, name: &str) -> Option<&[Option<Point>]> {
        let i = self.markers.iter().position(|m| m.eq_ignore_ascii_case(name))?;
        Some(&self.positions[i])
    }
}

/// The file formats read.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// Vicon Nexus trajectories CSV (`.csv`).
    ViconCsv,
    /// C3D (`.c3d`).
    C3d,
    /// BVH (`.bvh`).
    Bvh,
}

impl Format {
    /// The format of a file, by its extension (ignoring case).
    pub fn of(path: &Path) -> Option<Format> {
        let ext = path.extension()?.to_str()?.to_ascii_lowercase();
        match ext.as_str() {
            "csv" => Some(Format::ViconCsv),
            "c3d" => Some(Format::C3d),
            "bvh" => Some(Format::Bvh),
            _ => None,
        }
    }
}

/// Reads one recording of any supported format (`bvh_unit_mm`: millimetres per BVH unit).
pub fn read_recording(path: &Path, bvh_unit_mm: f64) -> Result<Recording> {
    match Format::of(path) {
        Some(Format::ViconCsv) => vicon::read(path),
        Some(Format::C3d) => c3d::read(path),
        Some(Format::Bvh) => bvh::read(path, bvh_unit_mm),
        None => Err(Error::parse(path.display().to_string(), 0, "not a motion-capture file (.csv, .c3d or .bvh)")),
    }
}

/// Runs a third-party parser (`c3dio`, `bvh_anim`), turning a panic inside it into a parse
/// error naming the file and the crate's message.
///
/// Why a guard: both crates index their input without checking it in places (c3dio 0.8 its
/// parameter records and data blocks, bvh_anim 0.4 its hierarchy, where it `panic!`s on
/// unexpected keywords). The readers pre-check what those places assume (`c3d::precheck`,
/// `bvh::precheck`, from a reading of the crates' source), so no input known to reach them gets
/// there; the guard is the backstop for the ones not known, so that a bad file is an error (exit
/// 2, or a Prolog exception) and never a crash of the process or a panic across the Prolog
/// boundary. The default panic hook still prints the crate's message on stderr (the hook is
/// global to the process; swapping it around the call would race with other threads). Under
/// the fuzzer, whose hook aborts on any panic, a panic caught here is still a crash: the fuzz
/// targets test the pre-checks, not this guard.
pub(crate) fn guarded<T>(file: &str, krate: &str, parse: impl FnOnce() -> T) -> Result<T> {
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(parse)).map_err(|payload| {
        let msg = payload
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| payload.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "no message".to_string());
        Error::parse(file, 0, format!("malformed file: the `{krate}` reader failed on it ({msg})"))
    })
}

/// Where labels come from.
#[derive(Clone, Debug)]
pub enum LabelSource {
    /// A file-name pattern (default: [`NamePattern::ue_adl`]).
    Pattern(NamePattern),
    /// A manifest file (its lines name the recordings).
    Manifest(PathBuf),
}

/// How motion-capture files become segments.
#[derive(Clone, Debug)]
pub struct MocapOptions {
    /// Roles of the marker map given explicitly.
    pub markers: MarkerOverrides,
    /// Labels from file names or a manifest.
    pub labels: LabelSource,
    /// With a name pattern: fail on a file whose name does not match it (default), or load it
    /// without labels.
    pub require_labels: bool,
    /// Files whose name (without extension) matches are skipped (default: `_static`).
    pub skip: Regex,
    /// The action of segments no label gives one (default `Reaching`).
    pub action: String,
    /// Longest marker gap filled, in frames.
    pub max_gap: usize,
    /// Movement segmentation; `None` makes each recording (or manifest range) one movement.
    pub segmentation: Option<Segmentation>,
    /// Millimetres per BVH unit (BVH files do not say; default centimetres).
    pub bvh_unit_mm: f64,
    /// Abort a directory or manifest load at the first file that cannot be used, instead of
    /// skipping it (module documentation).
    pub strict: bool,
}

impl Default for MocapOptions {
    fn default() -> Self {
        MocapOptions {
            markers: MarkerOverrides::default(),
            labels: LabelSource::Pattern(NamePattern::ue_adl()),
            require_labels: true,
            skip: Regex::new(labels::DEFAULT_SKIP).expect("valid pattern"),
            action: labels::DEFAULT_ACTION.to_string(),
            max_gap: gaps::DEFAULT_MAX_GAP,
            segmentation: Some(Segmentation::default()),
            bvh_unit_mm: bvh::DEFAULT_UNIT_MM,
            strict: false,
        }
    }
}

/// Why a file could not be used.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Problem {
    /// Not readable, malformed or cut short (the reader's error).
    Unreadable,
    /// The file name does not match the label pattern.
    Labels,
    /// The marker map does not fit the file (a marker absent, no hand).
    Markers,
    /// A marker gap that neither the spline nor the rigid-body fit fills.
    Gap,
    /// No (complete) movement found in the recording.
    NoMovement,
    /// Anything else the recording's segments were refused for (e.g. too few frames).
    Other,
}

impl Problem {
    /// A short description, as the summary names it.
    pub fn describe(self) -> &'static str {
        match self {
            Problem::Unreadable => "unreadable or malformed",
            Problem::Labels => "name without labels",
            Problem::Markers => "markers not in the file",
            Problem::Gap => "marker gap not filled",
            Problem::NoMovement => "no movement",
            Problem::Other => "refused",
        }
    }
}

/// A file of a directory or manifest load that could not be used.
#[derive(Clone, Debug, PartialEq)]
pub struct Unusable {
    /// The file, relative to the loaded directory (or the manifest's), without its extension
    /// (as segment ids name it).
    pub name: String,
    /// The file's path, as the load found it.
    pub file: PathBuf,
    /// What kind of problem it had.
    pub problem: Problem,
    /// Its error, naming the file (and the line, frame, marker where known).
    pub error: String,
}

/// What loading found besides the segments.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MocapReport {
    /// Recordings read (used or not).
    pub files: usize,
    /// Files skipped by the skip pattern.
    pub skipped: Vec<String>,
    /// Movements dropped because the recording cut them (per file).
    pub incomplete: Vec<(String, usize)>,
    /// Files that could not be used, in file order (module documentation).
    pub unusable: Vec<Unusable>,
}

impl MocapReport {
    /// Human-readable warnings besides the unusable files: movements cut by their recording.
    pub fn warnings(&self) -> Vec<String> {
        let mut w = Vec::new();
        if !self.incomplete.is_empty() {
            let n: usize = self.incomplete.iter().map(|x| x.1).sum();
            let ex: Vec<&str> = self.incomplete.iter().take(5).map(|x| x.0.as_str()).collect();
            w.push(format!(
                "dropped {n} movement(s) cut by the start or end of their recording (e.g. {})",
                ex.join(", ")
            ));
        }
        w
    }

    /// The summary of the unusable files: how many of how many, per problem its count and the
    /// files' names; `None` when every file was used.
    pub fn summary(&self) -> Option<String> {
        if self.unusable.is_empty() {
            return None;
        }
        let mut by: std::collections::BTreeMap<Problem, Vec<&str>> = std::collections::BTreeMap::new();
        for u in &self.unusable {
            by.entry(u.problem).or_default().push(&u.name);
        }
        let parts: Vec<String> =
            by.iter().map(|(p, names)| format!("{} {} ({})", names.len(), p.describe(), names.join(", "))).collect();
        Some(format!("skipped {} of {} file(s): {}", self.unusable.len(), self.files, parts.join("; ")))
    }
}

/// Segments of a loaded file or directory.
#[derive(Clone, Debug, PartialEq)]
pub struct MocapData {
    /// Segments in file order (files sorted by path), movements in time order.
    pub segments: Vec<Segment>,
    /// What was skipped or dropped.
    pub report: MocapReport,
}

/// True if `path` is a motion-capture file, or a directory holding one (at any depth) that is
/// not in the TUM layout (no `poses.csv`).
pub fn is_mocap_input(path: &Path) -> bool {
    if path.is_dir() {
        return !is_tum_layout(path) && files_under(path).is_ok_and(|f| !f.is_empty());
    }
    Format::of(path).is_some()
}

/// A directory in the TUM Kitchen layout: an episode (`poses.csv` in it) or a root of episodes
/// (`<root>/<episode>/poses.csv`); its CSV files are the TUM loader's, not motion capture.
fn is_tum_layout(dir: &Path) -> bool {
    dir.join("poses.csv").exists()
        || std::fs::read_dir(dir).is_ok_and(|es| es.flatten().any(|e| e.path().join("poses.csv").is_file()))
}

/// The motion-capture files under `dir`, at any depth, sorted by path.
fn files_under(dir: &Path) -> Result<Vec<PathBuf>> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).map_err(|e| Error::io(&d, e))? {
            let p = e.map_err(|e| Error::io(&d, e))?.path();
            if p.is_dir() {
                stack.push(p);
            } else if Format::of(&p).is_some() {
                out.push(p);
            }
        }
    }
    out.sort();
    Ok(out)
}

/// Loads a motion-capture file, a directory of them (at any depth), or — with
/// [`LabelSource::Manifest`] — the recordings its manifest names (`path` is then ignored unless
/// it is the manifest's directory: the manifest decides). Files of a directory or manifest that
/// cannot be used are skipped into [`MocapReport::unusable`] unless [`MocapOptions::strict`]
/// (module documentation).
pub fn load(path: &Path, opts: &MocapOptions) -> Result<MocapData> {
    if let Some(s) = &opts.segmentation {
        s.validate()?;
    }
    let several = matches!(opts.labels, LabelSource::Manifest(_)) || path.is_dir();
    let lenient = several && !opts.strict;
    let mut report = MocapReport::default();
    let jobs: Vec<FileJobs> = match &opts.labels {
        LabelSource::Manifest(m) => {
            let entries = labels::read_manifest(m)?;
            let root = m.parent().unwrap_or(Path::new(".")).to_path_buf();
            group_manifest(entries, &root)
        }
        LabelSource::Pattern(p) => {
            let (files, root) = if path.is_dir() {
                (files_under(path)?, path.to_path_buf())
            } else {
                (vec![path.to_path_buf()], path.parent().unwrap_or(Path::new("")).to_path_buf())
            };
            let mut jobs = Vec::new();
            for f in files {
                let stem = f.file_stem().and_then(|s| s.to_str()).unwrap_or("").to_string();
                if opts.skip.is_match(&stem) {
                    report.skipped.push(f.display().to_string());
                    continue;
                }
                let file = f.display().to_string();
                let labels = match p.labels(&stem, &file) {
                    Ok(Some(l)) => Ok(l),
                    Ok(None) if opts.require_labels => Err(Error::parse(
                        file,
                        0,
                        format!("the file name `{stem}` does not match the label pattern `{}` (see --label-pattern, --manifest)", p.as_str()),
                    )),
                    Ok(None) => Ok(Labels::default()),
                    Err(e) => Err(e),
                };
                let id = id_of(&f, &root);
                let job =
                    labels.map(|labels| vec![Job { range: None, labels, line: 0 }]).map_err(|e| (Problem::Labels, e));
                jobs.push((f, id, job));
            }
            jobs
        }
    };
    if jobs.is_empty() {
        return Err(Error::parse(path.display().to_string(), 0, "no motion-capture file (.csv, .c3d, .bvh) to load"));
    }
    report.files = jobs.len();
    let loaded: Vec<Option<Staged<Loaded>>> =
        jobs.par_iter().map(|(f, id, js)| js.as_ref().ok().map(|js| load_one(f, id, js, opts))).collect();
    let mut segments = Vec::new();
    for ((file, id, js), r) in jobs.into_iter().zip(loaded) {
        match js.and_then(|_| r.expect("loaded")) {
            Ok((segs, incomplete)) => {
                if incomplete > 0 {
                    report.incomplete.push((id.clone(), incomplete));
                }
                segments.extend(segs);
            }
            Err((_, e)) if !lenient => return Err(e),
            Err((problem, e)) => report.unusable.push(Unusable { name: id, file, problem, error: e.to_string() }),
        }
    }
    if segments.is_empty() && !report.unusable.is_empty() {
        let each: Vec<&str> = report.unusable.iter().map(|u| u.error.as_str()).collect();
        return Err(Error::parse(
            path.display().to_string(),
            0,
            format!(
                "no usable motion-capture file, {}: {}",
                report.summary().expect("unusable files"),
                each.join("; ")
            ),
        ));
    }
    let mut seen = std::collections::HashSet::new();
    if let Some(s) = segments.iter().find(|s| !seen.insert(s.id.clone())) {
        return Err(Error::segment(s.id.clone(), "two movements have this id (one file listed twice?)"));
    }
    Ok(MocapData { segments, report })
}

/// A file's segments and the incomplete movements dropped from it.
type Loaded = (Vec<Segment>, usize);

/// A result whose error says which [`Problem`] it is.
type Staged<T> = std::result::Result<T, (Problem, Error)>;

/// A file, its id, and its movements to load (or why the file cannot be used).
type FileJobs = (PathBuf, String, Staged<Vec<Job>>);

/// One movement (or one range to segment) of a recording.
#[derive(Clone, Debug)]
struct Job {
    /// Frame numbers, inclusive (manifest), else the whole recording.
    range: Option<(i64, i64)>,
    labels: Labels,
    /// Manifest line (0 when labels come from the name).
    line: usize,
}

/// The id of a file: its path relative to `root` without extension, `/`-separated.
/// (or its name without extension when it is not under `root`).
fn id_of(f: &Path, root: &Path) -> String {
    let Ok(rel) = f.strip_prefix(root) else {
        return f.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
    };
    let rel = rel.with_extension("");
    rel.components().map(|c| c.as_os_str().to_string_lossy()).collect::<Vec<_>>().join("/")
}

/// Manifest entries grouped by file, in order of first appearance.
fn group_manifest(entries: Vec<ManifestEntry>, root: &Path) -> Vec<FileJobs> {
    let mut out: Vec<(PathBuf, String, Vec<Job>)> = Vec::new();
    for e in entries {
        let job = Job { range: e.range, labels: e.labels, line: e.line };
        match out.iter_mut().find(|(f, _, _)| *f == e.file) {
            Some(slot) => slot.2.push(job),
            None => {
                let id = id_of(&e.file, root);
                out.push((e.file, id, vec![job]));
            }
        }
    }
    out.into_iter().map(|(f, id, jobs)| (f, id, Ok(jobs))).collect()
}

/// The segments of one recording and the incomplete movements dropped.
fn load_one(path: &Path, id: &str, jobs: &[Job], opts: &MocapOptions) -> Staged<Loaded> {
    let rec = read_recording(path, opts.bvh_unit_mm).map_err(|e| (Problem::Unreadable, e))?;
    recording_segments(&rec, id, jobs, opts)
}

/// The hand and shoulder tracks of a recording, gaps filled.
pub struct Tracks {
    /// Hand centroid per frame, for each hand the map has (left, right).
    pub hands: [Option<Vec<Point>>; 2],
    /// Left and right shoulder centroids per frame.
    pub shoulders: [Vec<Point>; 2],
}

/// Resolves the marker map on `rec`, fills the gaps of the markers it uses (each role's
/// markers as one cluster, [`gaps::fill_cluster`]) and returns the per-frame centroids of each
/// role.
pub fn tracks(rec: &Recording, overrides: &MarkerOverrides, max_gap: usize) -> Result<Tracks> {
    let map = markers::resolve(&rec.markers, overrides, &rec.file)?;
    let get = |role| role_track(rec, &map, role, max_gap).map_err(|e| e.1);
    let hands = [get(Role::LeftHand)?, get(Role::RightHand)?];
    let l = get(Role::LeftShoulder)?.expect("resolve gives both shoulders");
    let r = get(Role::RightShoulder)?.expect("resolve gives both shoulders");
    Ok(Tracks { hands, shoulders: [l, r] })
}

/// The per-frame centroid of a role's markers, their gaps filled as one cluster; `None` when
/// the map has no such role.
fn role_track(rec: &Recording, map: &markers::ResolvedMap, role: Role, max_gap: usize) -> Staged<Option<Vec<Point>>> {
    let Some(ms) = map.role(role) else { return Ok(None) };
    let at = gaps::FrameNames { file: &rec.file, frames: &rec.frames, lines: &rec.lines };
    let tracks: Vec<&[Option<Point>]> = ms.iter().map(|(_, i)| rec.positions[*i].as_slice()).collect();
    let names: Vec<&str> = ms.iter().map(|(n, _)| n.as_str()).collect();
    let filled = gaps::fill_cluster(&tracks, &names, max_gap, &at).map_err(|e| (Problem::Gap, e))?;
    let mut sum = vec![[0.0; 3]; rec.len()];
    for t in &filled {
        for (s, p) in sum.iter_mut().zip(t) {
            for c in 0..3 {
                s[c] += p[c];
            }
        }
    }
    let k = ms.len() as f64;
    Ok(Some(sum.into_iter().map(|s| s.map(|v| v / k)).collect()))
}

/// Path length of a track.
fn travel(t: &[Point]) -> f64 {
    t.windows(2).map(|w| (0..3).map(|c| (w[1][c] - w[0][c]).powi(2)).sum::<f64>().sqrt()).sum()
}

/// The segments of a read recording for the given jobs (see the module documentation), and
/// the incomplete movements dropped. Only the hands the jobs need are filled: a gap in the
/// other hand's markers does not refuse a recording (both when a job does not say its hand).
fn recording_segments(rec: &Recording, id: &str, jobs: &[Job], opts: &MocapOptions) -> Staged<Loaded> {
    let refuse = |problem: Problem, message: String| (problem, Error::parse(&rec.file, 0, message));
    if rec.len() < MIN_POINTS {
        return Err(refuse(Problem::Other, format!("{} frames, at least {MIN_POINTS} are needed", rec.len())));
    }
    let map = markers::resolve(&rec.markers, &opts.markers, &rec.file).map_err(|e| (Problem::Markers, e))?;
    let mut needed = [false; 2];
    for job in jobs {
        match job.labels.hand {
            Some(h) => needed[h.index()] = true,
            None => needed = [true; 2],
        }
    }
    let hand_track =
        |h: Hand| if needed[h.index()] { role_track(rec, &map, Role::hand(h), opts.max_gap) } else { Ok(None) };
    let hands = [hand_track(Hand::Left)?, hand_track(Hand::Right)?];
    let shoulder = |role| role_track(rec, &map, role, opts.max_gap).map(|t| t.expect("resolve gives both shoulders"));
    let t = Tracks { hands, shoulders: [shoulder(Role::LeftShoulder)?, shoulder(Role::RightShoulder)?] };
    let mut out: Vec<(usize, usize, Hand, &Labels)> = Vec::new();
    let mut incomplete = 0;
    let mut peak: f64 = 0.0;
    for job in jobs {
        let hand = match job.labels.hand {
            Some(h) if t.hands[h.index()].is_some() => h,
            Some(h) => {
                return Err(refuse(
                    Problem::Markers,
                    format!(
                        "the labels say {}, but the marker map has no {} (see --markers)",
                        h.body_part(),
                        Role::hand(h).key()
                    ),
                ))
            }
            // The hand that travels farther (the only one the map has, if so).
            None => match &t.hands {
                [Some(l), Some(r)] => {
                    if travel(l) > travel(r) {
                        Hand::Left
                    } else {
                        Hand::Right
                    }
                }
                [Some(_), None] => Hand::Left,
                _ => Hand::Right,
            },
        };
        let hand_pts = t.hands[hand.index()].as_ref().expect("checked");
        let (lo, hi) = match job.range {
            None => (0, rec.len() - 1),
            Some((a, b)) => {
                let lo = rec.frames.partition_point(|&f| f < a);
                let hi = rec.frames.partition_point(|&f| f <= b);
                let where_ = if job.line > 0 { format!("manifest line {}: ", job.line) } else { String::new() };
                if hi <= lo || hi - lo < MIN_POINTS {
                    return Err(refuse(
                        Problem::Other,
                        format!(
                            "{where_}frames {a}-{b} hold {} frame(s) of the recording (frames {}-{}), at least {MIN_POINTS} are needed",
                            hi.saturating_sub(lo),
                            rec.frames[0],
                            rec.frames[rec.len() - 1]
                        ),
                    ));
                }
                (lo, hi - 1)
            }
        };
        match (&opts.segmentation, job.range) {
            (Some(s), None) => {
                let found = segmentation::movements(&hand_pts[lo..=hi], rec.frame_rate, s)
                    .map_err(|e| (Problem::Other, Error::from(e)))?;
                incomplete += found.incomplete;
                peak = peak.max(found.peak);
                for m in found.movements {
                    out.push((lo + m.onset, lo + m.offset, hand, &job.labels));
                }
            }
            _ => out.push((lo, hi, hand, &job.labels)),
        }
    }
    let several = out.len() > 1;
    let mut segs = Vec::with_capacity(out.len());
    for (a, b, hand, labels) in out {
        if b + 1 - a < MIN_POINTS {
            continue;
        }
        let (fa, fb) = (rec.frames[a], rec.frames[b]);
        let seg_id = if several { format!("{id}:{fa}-{fb}") } else { id.to_string() };
        let mut observables = labels.observables.clone();
        observables.insert(observable::BODY_PARTS_USED.into(), hand.body_part().into());
        segs.push(Segment {
            id: seg_id,
            action: labels.action.clone().unwrap_or_else(|| opts.action.clone()),
            points: t.hands[hand.index()].as_ref().expect("checked")[a..=b].to_vec(),
            left_shoulder: Some(t.shoulders[0][a..=b].to_vec()),
            right_shoulder: Some(t.shoulders[1][a..=b].to_vec()),
            observables,
            source: Some(SegmentSource { episode: id.to_string(), hand: hand.column().into(), start: fa, end: fb }),
        });
    }
    if segs.is_empty() {
        let cut = if incomplete > 0 {
            format!(
                ", {incomplete} movement(s) cut by the start or end of the recording dropped (see --keep-incomplete)"
            )
        } else {
            String::new()
        };
        return Err(refuse(
            Problem::NoMovement,
            format!(
                "no movement found in the recording (the hand's smoothed speed peaks at {peak:.0} per second{cut})"
            ),
        ));
    }
    Ok((segs, incomplete))
}

/// The segments of a recording already read (labels given): for formats read by the caller,
/// tests and the fuzz targets.
pub fn segments_of(rec: &Recording, id: &str, labels: Labels, opts: &MocapOptions) -> Result<Vec<Segment>> {
    let jobs = [Job { range: None, labels, line: 0 }];
    recording_segments(rec, id, &jobs, opts).map(|r| r.0).map_err(|e| e.1)
}
