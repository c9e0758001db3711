//! The TUM Kitchen layout (`notes/tum-kitchen-format.md`): one directory per episode with
//! `poses.csv`, `labels.csv` and this project's `objects.csv`, cut into labelled [`Segment`]s.
//!
//! * `poses.csv`: `instance,time,` then `<J>X,<J>Y,<J>Z` per joint, millimetres, world frame.
//!   Columns are found by name; extra columns are ignored; the joints the segments need
//!   ([`NEEDED_JOINTS`]: HAL, HAR, SBL, SBR) must be there, the other known joints are read when
//!   present. The frame rate is derived from `time` (1 / median frame interval), never assumed.
//! * `labels.csv`: `instance,lefthand,righthand,trunk`. Hand labels are matched to
//!   [`HAND_LABELS`] ignoring case (`TakingSomeThing` is `TakingSomething`). **Unknown hand labels
//!   are rejected** with an error naming file, line and column: a typo would otherwise silently
//!   become an action class of its own. Trunk labels are read but not checked (nothing uses them).
//! * `objects.csv`: `instance,lefthand,righthand`, the class local name of the object the hand
//!   acts on in that frame, empty where none.
//!
//! The three files must have the same `instance` column (strictly increasing integers), row by
//! row. A labelled segment is a maximal run of one hand label ([`segments_of`]). It becomes a
//! [`Segment`] with id `<episode>/<hand>/<start>`, the hand's points (HAL / HAR), both shoulders
//! (SBL, SBR), `action` = the canonical label, observables `bodyPartsUsed` (`LeftHand` /
//! `RightHand`) and `objectActedOn` (the most frequent object of the segment's frames, ties to the
//! one seen first; for a `Reaching` segment without one, the object of the next segment of the
//! same hand, as KnowRob did for Reaching -> TakingSomething), and its [`SegmentSource`].
//! Segments of fewer than [`MIN_POINTS`] frames are **skipped and counted** in the
//! [`LoadReport`] (and logged as a warning), never silently.
//!
//! Every error names the file (its path contains the episode directory), the line and the
//! column or value at fault.
//!
//! [`read_episode`] reads one directory and hands the three texts to [`parse_episode`], which
//! does all the parsing without touching the disk (the `tum` fuzz target calls it directly).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use rayon::prelude::*;

use crate::error::{Error, Result};
use howmodels_core::trajectory::{observable, Point, Segment, SegmentSource, MIN_POINTS};

pub use crate::tum_vocab::{canonical_label, HandNames, HAND_LABELS, JOINTS, NEEDED_JOINTS};

pub use crate::limits::TUM_FILE_BYTES as MAX_FILE_BYTES;

pub use howmodels_core::trajectory::Hand;

/// One episode as read from its directory, all per-frame arrays of the same length.
#[derive(Clone, Debug, PartialEq)]
pub struct Episode {
    /// Directory name, e.g. `0-3`.
    pub name: String,
    /// Frame numbers (`instance`), strictly increasing.
    pub instances: Vec<i64>,
    /// Timestamps in seconds, strictly increasing.
    pub times: Vec<f64>,
    /// Frames per second, 1 / median interval of `times`.
    pub frame_rate: f64,
    /// Joint name -> position per frame (mm). Always holds [`NEEDED_JOINTS`].
    pub joints: BTreeMap<String, Vec<Point>>,
    /// Canonical hand labels per frame: `[left, right]`; `""` where the hand does nothing (an
    /// empty label in labels.csv: idle frames are no segment).
    pub labels: [Vec<&'static str>; 2],
    /// Trunk labels per frame, as written.
    pub trunk: Vec<String>,
    /// Object acted on per frame: `[left, right]`.
    pub objects: [Vec<Option<String>>; 2],
}

impl Episode {
    /// Number of frames.
    pub fn len(&self) -> usize {
        self.instances.len()
    }
    /// True for an episode without frames (never returned by [`read_episode`]).
    pub fn is_empty(&self) -> bool {
        self.instances.is_empty()
    }
    /// Positions of a joint, if it was in the poses file.
    pub fn joint(&self, name: &str) -> Option<&[Point]> {
        self.joints.get(name).map(|v| &v[..])
    }
}

/// What loading skipped or should be told.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct LoadReport {
    /// Episodes read, in order.
    pub episodes: Vec<String>,
    /// Frame rate of each episode (same order), derived from its `time` column.
    pub frame_rates: Vec<f64>,
    /// Segments returned.
    pub segments: usize,
    /// Labelled segments skipped because they have fewer than [`MIN_POINTS`] frames.
    pub skipped_short: Vec<SegmentSource>,
}

impl LoadReport {
    /// Human-readable warnings (empty when nothing was skipped).
    pub fn warnings(&self) -> Vec<String> {
        if self.skipped_short.is_empty() {
            return Vec::new();
        }
        let examples: Vec<String> =
            self.skipped_short.iter().take(5).map(|s| format!("{}/{}/{}", s.episode, s.hand, s.start)).collect();
        vec![format!(
            "skipped {} labelled segment(s) with fewer than {MIN_POINTS} frames (e.g. {})",
            self.skipped_short.len(),
            examples.join(", ")
        )]
    }
}

/// Segments of a data set with the report of what was skipped (the library does not log it:
/// callers show [`LoadReport::warnings`]).
#[derive(Clone, Debug, PartialEq)]
pub struct TumData {
    /// All segments of all episodes, episode by episode, left hand before right, in time order.
    pub segments: Vec<Segment>,
    /// What was skipped.
    pub report: LoadReport,
}

/// The id of the segment of `hand` starting at `start` in `episode`: `<episode>/<hand>/<start>`.
pub fn segment_id(episode: &str, hand: &str, start: i64) -> String {
    format!("{episode}/{hand}/{start}")
}

/// True when `dir` is one episode directory (it holds a `poses.csv`).
pub fn is_episode_dir(dir: &Path) -> bool {
    dir.join("poses.csv").is_file()
}

/// Reads every episode under `root` (subdirectories with any of the three files, in natural
/// name order: `0-2` before `0-10`), or `root` itself when it is an episode directory, and cuts
/// them into segments.
pub fn read_dataset(root: &Path) -> Result<TumData> {
    let dirs = episode_dirs(root)?;
    let mut report = LoadReport::default();
    let mut segments = Vec::new();
    // Episodes are parsed in parallel and taken in order (the first bad one in order is the
    // error, as when read one by one).
    type Parsed = Result<(Episode, (Vec<Segment>, Vec<SegmentSource>))>;
    let parsed: Vec<Parsed> = dirs
        .par_iter()
        .map(|dir| {
            let ep = read_episode(dir)?;
            let segs = segments_of(&ep);
            Ok((ep, segs))
        })
        .collect();
    for p in parsed {
        let (ep, (segs, skipped)) = p?;
        report.episodes.push(ep.name.clone());
        report.frame_rates.push(ep.frame_rate);
        report.skipped_short.extend(skipped);
        segments.extend(segs);
    }
    report.segments = segments.len();
    Ok(TumData { segments, report })
}

/// Keeps the segments of one action class (matched like labels, ignoring case). An action that
/// is not a hand label is an error.
pub fn filter_action(segments: Vec<Segment>, action: &str) -> Result<Vec<Segment>> {
    let Some(canon) = canonical_label(action) else {
        return Err(Error::param(
            "action",
            format!("`{action}` is not a hand label; known: {}", HAND_LABELS.join(", ")),
        ));
    };
    Ok(segments.into_iter().filter(|s| s.action == canon).collect())
}

fn episode_dirs(root: &Path) -> Result<Vec<PathBuf>> {
    if is_episode_dir(root) {
        return Ok(vec![root.to_path_buf()]);
    }
    let rd = std::fs::read_dir(root).map_err(|e| Error::io(root, e))?;
    let mut dirs = Vec::new();
    for entry in rd {
        let p = entry.map_err(|e| Error::io(root, e))?.path();
        if p.is_dir() && ["poses.csv", "labels.csv", "objects.csv"].iter().any(|f| p.join(f).is_file()) {
            dirs.push(p);
        }
    }
    if dirs.is_empty() {
        return Err(Error::io(
            root,
            std::io::Error::new(std::io::ErrorKind::NotFound, "no episode directories (with poses.csv) found"),
        ));
    }
    dirs.sort_by_key(|p| natural_key(&p.file_name().unwrap_or_default().to_string_lossy()));
    Ok(dirs)
}

/// Sort key that orders the digit runs of a name by value.
fn natural_key(s: &str) -> Vec<(u64, String)> {
    let mut out = Vec::new();
    let mut chars = s.chars().peekable();
    while let Some(&c) = chars.peek() {
        let mut run = String::new();
        let digits = c.is_ascii_digit();
        while let Some(&c) = chars.peek() {
            if c.is_ascii_digit() != digits {
                break;
            }
            run.push(c);
            chars.next();
        }
        out.push(if digits { (run.parse().unwrap_or(u64::MAX), String::new()) } else { (u64::MAX, run) });
    }
    out
}

/// A CSV file read as rows of trimmed strings with its header; `file` is its path for errors.
struct Table {
    file: String,
    header: Vec<String>,
    /// Line of the header (blank lines may come before it).
    header_line: usize,
    /// (line number, fields)
    rows: Vec<(usize, Vec<String>)>,
}

impl Table {
    /// Parses the text of the CSV file `file` (its name, for errors).
    fn parse(text: &str, file: String) -> Result<Table> {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let mut rdr = csv::ReaderBuilder::new()
            .has_headers(false)
            .flexible(true)
            .trim(csv::Trim::All)
            .from_reader(text.as_bytes());
        let mut header: Option<(usize, Vec<String>)> = None;
        let mut rows = Vec::new();
        let mut rec = csv::StringRecord::new();
        let mut lines = super::LineCursor::new(text.as_bytes());
        loop {
            let more = rdr.read_record(&mut rec).map_err(|e| {
                let line = e.position().map_or(lines.line, |p| lines.line_of(p.byte() as usize));
                Error::parse(&file, line, e.to_string())
            })?;
            if !more {
                break;
            }
            let line = rec.position().map_or(lines.line, |p| lines.line_of(p.byte() as usize));
            if rec.len() == 1 && rec[0].is_empty() {
                continue;
            }
            let fields: Vec<String> = rec.iter().map(str::to_string).collect();
            match &header {
                None => header = Some((line, fields)),
                Some((_, h)) => {
                    if fields.len() != h.len() {
                        return Err(Error::parse(
                            &file,
                            line,
                            format!("{} fields, the header has {}", fields.len(), h.len()),
                        ));
                    }
                    rows.push((line, fields));
                }
            }
        }
        let Some((header_line, header)) = header else {
            return Err(Error::parse(&file, 1, "empty file, expected a header"));
        };
        // A set, not a scan of the columns before each one: a header of many columns must not
        // take quadratic time.
        let mut seen = std::collections::HashSet::with_capacity(header.len());
        if let Some((i, dup)) = header.iter().enumerate().find(|(_, h)| !seen.insert(h.as_str())) {
            return Err(Error::parse(
                &file,
                header_line,
                format!("header: column `{dup}` appears twice (column {})", i + 1),
            ));
        }
        if rows.is_empty() {
            return Err(Error::parse(&file, header_line + 1, "no data rows after the header"));
        }
        Ok(Table { file, header, header_line, rows })
    }

    /// Index of a needed column, or an error naming it.
    fn col(&self, name: &str, what: &str) -> Result<usize> {
        self.header
            .iter()
            .position(|h| h == name)
            .ok_or_else(|| Error::parse(&self.file, self.header_line, format!("header: no column `{name}`{what}")))
    }

    fn number(&self, line: usize, row: &[String], col: usize) -> Result<f64> {
        let v = &row[col];
        let name = &self.header[col];
        if v.is_empty() {
            return Err(Error::parse(&self.file, line, format!("column {name}: missing value")));
        }
        let x: f64 =
            v.parse().map_err(|_| Error::parse(&self.file, line, format!("column {name}: `{v}` is not a number")))?;
        if !x.is_finite() {
            return Err(Error::parse(&self.file, line, format!("column {name}: `{v}` is not finite")));
        }
        Ok(x)
    }

    /// The `instance` column, checked to be strictly increasing integers.
    fn instances(&self) -> Result<Vec<i64>> {
        let c = self.col("instance", "")?;
        let mut out: Vec<i64> = Vec::with_capacity(self.rows.len());
        let mut prev_line = 0;
        for (line, row) in &self.rows {
            let v = &row[c];
            if v.is_empty() {
                return Err(Error::parse(&self.file, *line, "column instance: missing value"));
            }
            let i: i64 = v
                .parse()
                .map_err(|_| Error::parse(&self.file, *line, format!("column instance: `{v}` is not an integer")))?;
            if let Some(&p) = out.last() {
                if i == p {
                    return Err(Error::parse(
                        &self.file,
                        *line,
                        format!("instance {i} is duplicated (also on line {prev_line})"),
                    ));
                }
                if i < p {
                    return Err(Error::parse(
                        &self.file,
                        *line,
                        format!("instance {i} is out of order (line {prev_line} has {p}); instances must increase"),
                    ));
                }
            }
            out.push(i);
            prev_line = *line;
        }
        Ok(out)
    }

    /// Checks that this table's instances are `reference`'s, row by row.
    fn check_join(&self, mine: &[i64], reference: &Table, theirs: &[i64]) -> Result<()> {
        let rfile =
            Path::new(&reference.file).file_name().map_or(reference.file.clone(), |f| f.to_string_lossy().into_owned());
        for (k, (a, b)) in mine.iter().zip(theirs).enumerate() {
            if a != b {
                return Err(Error::parse(
                    &self.file,
                    self.rows[k].0,
                    format!(
                        "instance {a} does not join: row {} of {rfile} (line {}) has instance {b}",
                        k + 1,
                        reference.rows[k].0
                    ),
                ));
            }
        }
        if mine.len() < theirs.len() {
            let k = mine.len();
            let line = self.rows.last().map_or(1, |r| r.0) + 1;
            return Err(Error::parse(
                &self.file,
                line,
                format!("ends after {k} rows, {rfile} has {} (instance {} has no row here)", theirs.len(), theirs[k]),
            ));
        }
        if mine.len() > theirs.len() {
            let k = theirs.len();
            return Err(Error::parse(
                &self.file,
                self.rows[k].0,
                format!("instance {} has no row in {rfile}, which ends after {k} rows", mine[k]),
            ));
        }
        Ok(())
    }
}

/// The text of one episode's three files, as [`parse_episode`] takes it (no disk access).
#[derive(Clone, Copy, Debug)]
pub struct EpisodeText<'a> {
    /// `poses.csv`.
    pub poses: &'a str,
    /// `labels.csv`.
    pub labels: &'a str,
    /// `objects.csv`.
    pub objects: &'a str,
}

/// Reads one episode directory (`poses.csv`, `labels.csv`, `objects.csv`): reads the three
/// files ([`super::read_text`], at most [`MAX_FILE_BYTES`] each) and parses them with
/// [`parse_episode`].
pub fn read_episode(dir: &Path) -> Result<Episode> {
    let name = dir
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .or_else(|| dir.canonicalize().ok().and_then(|d| d.file_name().map(|n| n.to_string_lossy().into_owned())))
        .unwrap_or_else(|| dir.display().to_string());
    let read = |f: &str| super::read_text(&dir.join(f), MAX_FILE_BYTES);
    let (poses, labels, objects) = (read("poses.csv")?, read("labels.csv")?, read("objects.csv")?);
    parse_episode(&name, dir, EpisodeText { poses: &poses, labels: &labels, objects: &objects })
}

/// Parses one episode from the text of its three files. `name` becomes [`Episode::name`];
/// `dir` is only used to name the files in errors (`<dir>/poses.csv:<line>: ...`).
pub fn parse_episode(name: &str, dir: &Path, text: EpisodeText<'_>) -> Result<Episode> {
    let file = |f: &str| dir.join(f).display().to_string();
    let poses = Table::parse(text.poses, file("poses.csv"))?;
    let labels = Table::parse(text.labels, file("labels.csv"))?;
    let objects = Table::parse(text.objects, file("objects.csv"))?;
    let name = name.to_string();

    // poses.csv
    let instances = poses.instances()?;
    let tc = poses.col("time", "")?;
    let mut joint_cols: Vec<(&str, [usize; 3])> = Vec::new();
    for j in JOINTS {
        let find = |axis: &str| poses.header.iter().position(|h| *h == format!("{j}{axis}"));
        match (find("X"), find("Y"), find("Z")) {
            (Some(x), Some(y), Some(z)) => joint_cols.push((j, [x, y, z])),
            (x, y, z) if NEEDED_JOINTS.contains(&j) || x.is_some() || y.is_some() || z.is_some() => {
                let missing = [("X", x), ("Y", y), ("Z", z)].iter().find(|(_, c)| c.is_none()).map_or("X", |m| m.0);
                let what = if NEEDED_JOINTS.contains(&j) { "needed" } else { "incomplete" };
                return Err(Error::parse(
                    &poses.file,
                    poses.header_line,
                    format!("header: no column `{j}{missing}` ({what} joint {j})"),
                ));
            }
            _ => {}
        }
    }
    let mut times = Vec::with_capacity(poses.rows.len());
    let mut joints: BTreeMap<String, Vec<Point>> =
        joint_cols.iter().map(|(j, _)| (j.to_string(), Vec::with_capacity(poses.rows.len()))).collect();
    for (line, row) in &poses.rows {
        let t = poses.number(*line, row, tc)?;
        if let Some(&p) = times.last() {
            if t <= p {
                return Err(Error::parse(
                    &poses.file,
                    *line,
                    format!("column time: {t} is not after the previous frame's {p}"),
                ));
            }
        }
        times.push(t);
        for (j, [x, y, z]) in &joint_cols {
            let p = [poses.number(*line, row, *x)?, poses.number(*line, row, *y)?, poses.number(*line, row, *z)?];
            joints.get_mut(*j).expect("joint column registered").push(p);
        }
    }
    let frame_rate = frame_rate(&times).ok_or_else(|| {
        Error::parse(&poses.file, poses.rows[0].0, "column time: at least 2 frames are needed to derive the frame rate")
    })?;
    // Finite times can still be too far apart (the interval overflows: rate 0) or too close
    // (a subnormal interval: rate infinite).
    if !(frame_rate.is_finite() && frame_rate > 0.0) {
        return Err(Error::parse(
            &poses.file,
            poses.rows[0].0,
            format!(
                "column time: the median frame interval gives a frame rate of {frame_rate} Hz (times too {})",
                if frame_rate > 0.0 { "close together" } else { "far apart" }
            ),
        ));
    }

    // labels.csv
    let linst = labels.instances()?;
    labels.check_join(&linst, &poses, &instances)?;
    let lc = [labels.col("lefthand", "")?, labels.col("righthand", "")?];
    let trc = labels.col("trunk", "")?;
    let mut hand_labels: [Vec<&'static str>; 2] = [Vec::new(), Vec::new()];
    let mut trunk = Vec::with_capacity(labels.rows.len());
    for (line, row) in &labels.rows {
        for h in Hand::BOTH {
            let v = &row[lc[h.index()]];
            if v.is_empty() {
                // An idle frame: no action of that hand, no segment.
                hand_labels[h.index()].push("");
                continue;
            }
            let canon = canonical_label(v).ok_or_else(|| {
                Error::parse(
                    &labels.file,
                    *line,
                    format!("column {}: unknown label `{v}` (known: {})", h.column(), HAND_LABELS.join(", ")),
                )
            })?;
            hand_labels[h.index()].push(canon);
        }
        trunk.push(row[trc].clone());
    }

    // objects.csv
    let oinst = objects.instances()?;
    objects.check_join(&oinst, &poses, &instances)?;
    let oc = [objects.col("lefthand", "")?, objects.col("righthand", "")?];
    let mut objs: [Vec<Option<String>>; 2] = [Vec::new(), Vec::new()];
    for (line, row) in &objects.rows {
        for h in Hand::BOTH {
            let v = &row[oc[h.index()]];
            if v.chars().any(|c| c.is_whitespace()) {
                return Err(Error::parse(
                    &objects.file,
                    *line,
                    format!("column {}: `{v}` is not a class local name", h.column()),
                ));
            }
            objs[h.index()].push((!v.is_empty()).then(|| v.clone()));
        }
    }

    Ok(Episode { name, instances, times, frame_rate, joints, labels: hand_labels, trunk, objects: objs })
}

/// 1 / median of the intervals of strictly increasing `times`; `None` for fewer than 2 frames.
pub fn frame_rate(times: &[f64]) -> Option<f64> {
    let mut dt: Vec<f64> = times.windows(2).map(|w| w[1] - w[0]).collect();
    if dt.is_empty() {
        return None;
    }
    dt.sort_by(f64::total_cmp);
    let n = dt.len();
    let med = if n % 2 == 1 { dt[n / 2] } else { 0.5 * (dt[n / 2 - 1] + dt[n / 2]) };
    (med > 0.0).then(|| 1.0 / med)
}

/// Maximal runs `[a, b]` (frame indices, inclusive) of equal labels.
fn runs(labels: &[&'static str]) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut a = 0;
    for i in 1..=labels.len() {
        if i == labels.len() || labels[i] != labels[a] {
            out.push((a, i - 1));
            a = i;
        }
    }
    out
}

/// The most frequent object of the frames; ties go to the object seen first. Linear in the
/// number of frames however many distinct objects there are.
fn main_object(objs: &[Option<String>]) -> Option<String> {
    // object -> (count, first frame)
    let mut counts: std::collections::HashMap<&str, (usize, usize)> = std::collections::HashMap::new();
    for (i, o) in objs.iter().enumerate() {
        if let Some(o) = o {
            counts.entry(o.as_str()).or_insert((0, i)).0 += 1;
        }
    }
    let (name, _) = counts.into_iter().max_by(|a, b| a.1 .0.cmp(&b.1 .0).then(b.1 .1.cmp(&a.1 .1)))?;
    Some(name.to_string())
}

/// Cuts an episode into segments, one per maximal label run of each hand (left hand first).
/// Returns the segments and the sources of the runs skipped for having fewer than
/// [`MIN_POINTS`] frames.
pub fn segments_of(ep: &Episode) -> (Vec<Segment>, Vec<SegmentSource>) {
    let mut out = Vec::new();
    let mut skipped = Vec::new();
    let sbl = ep.joint("SBL").expect("read_episode checks SBL");
    let sbr = ep.joint("SBR").expect("read_episode checks SBR");
    for hand in Hand::BOTH {
        let labels = &ep.labels[hand.index()];
        let objs = &ep.objects[hand.index()];
        let pts = ep.joint(hand.joint()).expect("read_episode checks the hands");
        let rs: Vec<(usize, usize)> = runs(labels).into_iter().filter(|&(a, _)| !labels[a].is_empty()).collect();
        let objects: Vec<Option<String>> = rs.iter().map(|&(a, b)| main_object(&objs[a..=b])).collect();
        for (k, &(a, b)) in rs.iter().enumerate() {
            let source = SegmentSource {
                episode: ep.name.clone(),
                hand: hand.column().to_string(),
                start: ep.instances[a],
                end: ep.instances[b],
            };
            if b + 1 - a < MIN_POINTS {
                skipped.push(source);
                continue;
            }
            let action = labels[a];
            let mut object = objects[k].clone();
            // KnowRob's rule: a reach is towards what the next action (usually TakingSomething)
            // acts on; the next run counts even if it is itself too short to be a segment.
            if object.is_none() && action == "Reaching" {
                object = objects.get(k + 1).cloned().flatten();
            }
            let mut seg = Segment::new(segment_id(&ep.name, hand.column(), source.start), pts[a..=b].to_vec());
            seg.action = action.to_string();
            seg.left_shoulder = Some(sbl[a..=b].to_vec());
            seg.right_shoulder = Some(sbr[a..=b].to_vec());
            seg.observables.insert(observable::BODY_PARTS_USED.into(), hand.body_part().into());
            if let Some(o) = object {
                seg.observables.insert(observable::OBJECT_ACTED_ON.into(), o);
            }
            seg.source = Some(source);
            out.push(seg);
        }
    }
    (out, skipped)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_match_ignoring_case() {
        assert_eq!(canonical_label("TakingSomeThing"), Some("TakingSomething"));
        assert_eq!(canonical_label("reaching"), Some("Reaching"));
        assert_eq!(canonical_label("Dancing"), None);
    }

    #[test]
    fn runs_are_maximal() {
        let l = ["Reaching", "Reaching", "TakingSomething", "Reaching"];
        assert_eq!(runs(&l), vec![(0, 1), (2, 2), (3, 3)]);
    }

    #[test]
    fn frame_rate_is_the_median_interval() {
        assert!((frame_rate(&[0.0, 0.04, 0.08, 0.2, 0.24]).unwrap() - 25.0).abs() < 1e-9);
        assert_eq!(frame_rate(&[1.0]), None);
    }

    #[test]
    fn natural_order_of_episodes() {
        let mut v = vec!["0-10", "0-2", "1-0", "0-1"];
        v.sort_by_key(|s| natural_key(s));
        assert_eq!(v, ["0-1", "0-2", "0-10", "1-0"]);
    }

    #[test]
    fn main_object_ties_go_to_the_first() {
        let o = |s: &str| Some(s.to_string());
        assert_eq!(main_object(&[None, o("Cup"), o("Plate"), o("Plate"), o("Cup")]), Some("Cup".into()));
        assert_eq!(main_object(&[None, None]), None);
    }

    #[test]
    fn many_distinct_objects_take_linear_time() {
        // 200,000 frames each with its own object: a quadratic count took minutes.
        let objs: Vec<Option<String>> = (0..200_000).map(|i| Some(format!("O{i}"))).collect();
        let t = std::time::Instant::now();
        assert_eq!(main_object(&objs), Some("O0".into()));
        assert!(t.elapsed().as_secs() < 5, "{:?}", t.elapsed());
    }

    #[test]
    fn a_wide_header_takes_linear_time_and_duplicates_are_found() {
        // 200,000 distinct columns: the duplicate check compared each with all before it.
        let n = 200_000;
        let header: Vec<String> = (0..n).map(|i| format!("c{i}")).collect();
        let text = format!("{}\n{}\n", header.join(","), vec!["1"; n].join(","));
        let t = std::time::Instant::now();
        let table = Table::parse(&text, "w.csv".into()).unwrap();
        assert!(t.elapsed().as_secs() < 5, "{:?}", t.elapsed());
        assert_eq!(table.header.len(), n);
        let e = Table::parse("a,b,a\n1,2,3\n", "d.csv".into()).err().unwrap().to_string();
        assert_eq!(e, "d.csv:1: header: column `a` appears twice (column 3)");
    }

    #[test]
    fn header_errors_name_the_header_line_after_blank_lines_and_a_bom() {
        let e = Table::parse("\u{feff}\n\ninstance,instance\n1,2\n", "b.csv".into()).err().unwrap().to_string();
        assert_eq!(e, "b.csv:3: header: column `instance` appears twice (column 2)");
        let e = Table::parse("\n\ninstance,time\n", "b.csv".into()).err().unwrap().to_string();
        assert_eq!(e, "b.csv:4: no data rows after the header");
        let t = Table::parse("\u{feff}instance,x\n1,2\n", "b.csv".into()).unwrap();
        assert_eq!(t.header, ["instance", "x"]);
        assert_eq!(t.col("time", "").err().unwrap().to_string(), "b.csv:1: header: no column `time`");
    }

    #[test]
    fn times_too_close_together_give_no_frame_rate() {
        let head = "instance,time,HALX,HALY,HALZ,HARX,HARY,HARZ,SBLX,SBLY,SBLZ,SBRX,SBRY,SBRZ\n";
        let row = |i: i64, t: &str| format!("{i},{t},0,0,0,0,0,0,0,0,0,0,0,0\n");
        let poses = format!("{head}{}{}", row(1, "0"), row(2, "5e-324"));
        let labels = "instance,lefthand,righthand,trunk\n1,,,\n2,,,\n";
        let objects = "instance,lefthand,righthand\n1,,\n2,,\n";
        let e = parse_episode("e", Path::new("e"), EpisodeText { poses: &poses, labels, objects }).unwrap_err();
        assert_eq!(
            e.to_string(),
            "e/poses.csv:2: column time: the median frame interval gives a frame rate of inf Hz (times too close together)"
        );
        let poses = format!("{head}{}{}", row(1, "0"), row(2, "0.04"));
        let ep = parse_episode("e", Path::new("e"), EpisodeText { poses: &poses, labels, objects }).unwrap();
        assert!((ep.frame_rate - 25.0).abs() < 1e-9);
    }

    #[test]
    fn row_errors_name_the_row_line_after_blank_lines_crlf_and_quoted_newlines() {
        let e = |text: &str| Table::parse(text, "r.csv".into()).err().unwrap().to_string();
        assert_eq!(e("h,x\n1,2\n\n\n3\n"), "r.csv:5: 1 fields, the header has 2");
        assert_eq!(e("h,x\r\n1,2\r\n\r\n3\r\n"), "r.csv:4: 1 fields, the header has 2");
        assert_eq!(e("h,x\n1,2\n\"a\nb\",2\n3\n"), "r.csv:5: 1 fields, the header has 2");
        let t = Table::parse("h,x\n\n1,2\r\n  \n3,4", "r.csv".into()).unwrap();
        assert_eq!(t.rows.iter().map(|r| r.0).collect::<Vec<_>>(), [3, 5]);
    }
}
