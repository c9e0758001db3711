//! Motion-capture input on the shared real recordings (`../shared/data/ue_adl/`, Vicon Nexus
//! CSV of four people): labels, marker map, gap filling, segmentation, C3D, manifest, CLI.
//! Without the shared data a test skips with a message, and fails under `CI=true`.

#[path = "../../../tests/common/mod.rs"]
mod common;

use std::path::Path;
use std::process::Command;

use howmodels_core::trajectory::segmentation::Segmentation;
use howmodels_core::Segment;
use howmodels_io::mocap::{self, markers::MarkerOverrides, LabelSource, MocapOptions, Recording};

/// A file's frames as the test reads them itself: marker name -> column, and the rows.
struct Csv {
    names: Vec<String>,
    header: Vec<String>,
    rows: Vec<Vec<String>>,
}

fn read_csv(path: &Path) -> Csv {
    let text = std::fs::read_to_string(path).unwrap();
    let lines: Vec<&str> = text.trim_start_matches('\u{feff}').lines().collect();
    let names: Vec<String> = lines[2].split(',').map(|s| s.to_string()).collect();
    let header: Vec<String> = lines[..5].iter().map(|s| s.to_string()).collect();
    let rows = lines[5..]
        .iter()
        .filter(|l| !l.trim().is_empty())
        .map(|l| l.split(',').map(str::to_string).collect())
        .collect();
    Csv { names, header, rows }
}

impl Csv {
    fn col(&self, marker: &str) -> usize {
        self.names.iter().position(|n| n.ends_with(&format!(":{marker}"))).unwrap_or_else(|| panic!("{marker}"))
    }
    fn at(&self, row: usize, marker: &str) -> [f64; 3] {
        let c = self.col(marker);
        [0, 1, 2].map(|d| self.rows[row][c + d].parse::<f64>().unwrap())
    }
    fn mean(&self, row: usize, markers: &[&str]) -> [f64; 3] {
        let mut s = [0.0; 3];
        for m in markers {
            let p = self.at(row, m);
            for c in 0..3 {
                s[c] += p[c] / markers.len() as f64;
            }
        }
        s
    }
    fn text(&self) -> String {
        let mut out = String::from("\u{feff}");
        for l in &self.header {
            out.push_str(l);
            out.push('\n');
        }
        for r in &self.rows {
            out.push_str(&r.join(","));
            out.push('\n');
        }
        out
    }
}

fn whole() -> MocapOptions {
    MocapOptions { segmentation: None, ..MocapOptions::default() }
}

fn close(a: [f64; 3], b: [f64; 3], tol: f64) -> bool {
    (0..3).all(|c| (a[c] - b[c]).abs() <= tol)
}

fn one(path: &Path, opts: &MocapOptions) -> Segment {
    let mut d = mocap::load(path, opts).unwrap();
    assert_eq!(d.segments.len(), 1, "{}", path.display());
    d.segments.remove(0)
}

#[test]
fn all_160_movement_files_give_one_labelled_movement_inside_the_recording() {
    let Some(root) = common::ue_adl() else { return };
    let d = mocap::load(&root, &MocapOptions::default()).unwrap();
    assert_eq!(d.segments.len(), 160);
    assert_eq!(d.report.files, 160);
    assert_eq!(d.report.skipped.len(), 4, "{:?}", d.report.skipped);
    assert!(d.report.skipped.iter().all(|s| s.ends_with("_static.csv")));
    // One movement per file: ids are the files, without a `:onset-offset` part.
    assert!(d.segments.iter().all(|s| !s.id.contains(':')));
    let mut classes = std::collections::BTreeMap::new();
    for s in &d.segments {
        *classes.entry((s.observables["task"].clone(), s.observables["bodyPartsUsed"].clone())).or_insert(0) += 1;
        assert_eq!(s.action, "Reaching");
        assert!(s.id.starts_with(&s.observables["participant"]), "{}", s.id);
        // Onset after the start and offset before the end of the recording.
        let rec = mocap::read_recording(&root.join(format!("{}.csv", s.id)), 10.0).unwrap();
        let src = s.source.as_ref().unwrap();
        assert!(src.start > rec.frames[0] && src.end < *rec.frames.last().unwrap(), "{}: {src:?}", s.id);
        assert_eq!(s.points.len() as i64, src.end - src.start + 1);
        assert!(s.points.len() >= 50, "{}: {} frames", s.id, s.points.len());
    }
    assert_eq!(classes.len(), 8, "{classes:?}");
    assert!(classes.values().all(|&n| n == 20), "{classes:?}");
    let s = d.segments.iter().find(|s| s.id == "ADL003/ADL003AL1").unwrap();
    assert_eq!((s.observables["task"].as_str(), s.observables["bodyPartsUsed"].as_str()), ("ReachAcross", "LeftHand"));
    assert_eq!((s.observables["participant"].as_str(), s.observables["trial"].as_str()), ("ADL003", "1"));
    // The one recording whose hand moves again at its very end: that second movement is cut
    // by the recording and dropped (and reported).
    assert_eq!(d.report.incomplete, vec![("ADL002/ADL002FL1".to_string(), 1)]);
}

#[test]
fn the_hand_and_shoulders_are_the_centroids_of_their_markers() {
    let Some(root) = common::ue_adl() else { return };
    let f = root.join("ADL001/ADL001FL1.csv");
    let csv = read_csv(&f);
    let s = one(&f, &whole());
    assert_eq!(s.points.len(), csv.rows.len());
    assert_eq!(s.observables["bodyPartsUsed"], "LeftHand");
    for row in [0, 150, csv.rows.len() - 1] {
        let hand = csv.mean(row, &["LHAN1", "LHAN2", "LHAN3", "LHAN4"]);
        assert!(close(s.points[row], hand, 1e-9), "frame {row}: {:?} vs {hand:?}", s.points[row]);
        let ls = csv.mean(row, &["LSHO1", "LSHO2", "LSHO3", "LSHO4"]);
        let rs = csv.mean(row, &["RSHO1", "RSHO2", "RSHO3", "RSHO4"]);
        assert!(close(s.left_shoulder.as_ref().unwrap()[row], ls, 1e-9));
        assert!(close(s.right_shoulder.as_ref().unwrap()[row], rs, 1e-9));
    }
    // The right arm's file takes the right hand markers.
    let f = root.join("ADL001/ADL001FR1.csv");
    let csv = read_csv(&f);
    let s = one(&f, &whole());
    assert!(close(s.points[100], csv.mean(100, &["RHAN1", "RHAN2", "RHAN3", "RHAN4"]), 1e-9));
}

#[test]
fn a_marker_map_override_changes_the_hand_point() {
    let Some(root) = common::ue_adl() else { return };
    let f = root.join("ADL001/ADL001FR1.csv");
    let csv = read_csv(&f);
    let dir = tempfile::tempdir().unwrap();
    let map = dir.path().join("map.txt");
    std::fs::write(&map, "# fingertips\nright_hand = RFTP\nleft_hand = LFTP\n").unwrap();
    let opts = MocapOptions { markers: MarkerOverrides::read_file(&map).unwrap(), ..whole() };
    let s = one(&f, &opts);
    let default = one(&f, &whole());
    for row in [0, 100, 200] {
        assert!(close(s.points[row], csv.at(row, "RFTP"), 1e-9));
        let d: f64 = (0..3).map(|c| (s.points[row][c] - default.points[row][c]).powi(2)).sum::<f64>().sqrt();
        assert!(d > 20.0, "frame {row}: the fingertip is only {d} mm from the hand centroid");
    }
    // Shoulders stay those of the detected set.
    assert_eq!(s.left_shoulder, default.left_shoulder);
    let e =
        mocap::load(&f, &MocapOptions { markers: MarkerOverrides::parse_arg("right_hand=RFTQ").unwrap(), ..whole() })
            .unwrap_err()
            .to_string();
    assert!(e.contains("ADL001FR1.csv") && e.contains("marker `RFTQ` (right_hand) is not in the file"), "{e}");
}

/// Blanks `marker` in rows `rows` of a CSV.
fn blank(csv: &mut Csv, marker: &str, rows: std::ops::Range<usize>) {
    let c = csv.col(marker);
    for r in rows {
        for d in 0..3 {
            csv.rows[r][c + d].clear();
        }
    }
}

#[test]
fn gap_filling_reproduces_a_removed_stretch_and_a_long_gap_is_refused() {
    let Some(root) = common::ue_adl() else { return };
    let f = root.join("ADL001/ADL001FR1.csv");
    let orig = one(&f, &whole());
    // Remove 10 frames of one hand marker where the hand moves fastest.
    let speed = howmodels_core::trajectory::segmentation::hand_speed(&orig.points, 100.0, 5);
    let peak = (0..speed.len()).max_by(|&a, &b| speed[a].total_cmp(&speed[b])).unwrap();
    let mut csv = read_csv(&f);
    let gap = peak - 5..peak + 5;
    blank(&mut csv, "RHAN1", gap.clone());
    let dir = tempfile::tempdir().unwrap();
    let g = dir.path().join("ADL001FR1.csv");
    std::fs::write(&g, csv.text()).unwrap();
    let filled = one(&g, &whole());
    let mut worst: f64 = 0.0;
    for r in gap.clone() {
        let d: f64 = (0..3).map(|c| (filled.points[r][c] - orig.points[r][c]).powi(2)).sum::<f64>().sqrt();
        worst = worst.max(d);
    }
    // The hand moves ~1 m/s here: 10 frames are ~100 mm of travel. Measured: 4.9 mm off on the
    // centroid (the marker's own offset from its cluster jitters by several mm per frame).
    assert!(worst < 6.0, "the filled centroid is {worst} mm off");
    assert!(gap.clone().any(|r| filled.points[r] != orig.points[r]), "nothing was removed");
    // At rest, before the movement, 10 frames come back within 0.5 mm.
    let mut rest = read_csv(&f);
    blank(&mut rest, "RHAN1", 10..20);
    std::fs::write(&g, rest.text()).unwrap();
    let at_rest = one(&g, &whole());
    for r in 10..20 {
        assert!(
            close(at_rest.points[r], orig.points[r], 0.5),
            "frame {r}: {:?} vs {:?}",
            at_rest.points[r],
            orig.points[r]
        );
    }
    std::fs::write(&g, csv.text()).unwrap();
    assert_eq!(filled.points[peak + 10], orig.points[peak + 10]);
    // Longer than --max-gap: refused, naming file, marker and frames (frame numbers of the file).
    let e = mocap::load(&g, &MocapOptions { max_gap: 9, ..whole() }).unwrap_err().to_string();
    let (a, b) = (csv.rows[gap.start][0].clone(), csv.rows[gap.end - 1][0].clone());
    assert!(e.contains("ADL001FR1.csv") && e.contains("`RHAN1`") && e.contains(&format!("frames {a}-{b}")), "{e}");
}

/// Three real movements of one person, rests of 2 s between them, written as one recording:
/// the hand of each piece shifted to start where the previous one stopped (no jump).
#[test]
fn three_movements_in_one_recording_split_into_three() {
    let Some(root) = common::ue_adl() else { return };
    let files = ["ADL001FR1", "ADL001AR1", "ADL001DR1"];
    let hand = ["RHAN1", "RHAN2", "RHAN3", "RHAN4"];
    let singles: Vec<Segment> =
        files.iter().map(|f| one(&root.join(format!("ADL001/{f}.csv")), &MocapOptions::default())).collect();
    let mut out = read_csv(&root.join("ADL001/ADL001FR1.csv"));
    out.rows.clear();
    let mut starts = Vec::new();
    let mut last: Option<[f64; 3]> = None;
    for f in files {
        let csv = read_csv(&root.join(format!("ADL001/{f}.csv")));
        let first = csv.mean(0, &hand);
        let shift = last.map_or([0.0; 3], |l| [0, 1, 2].map(|c| l[c] - first[c]));
        if let Some(prev) = out.rows.last().cloned() {
            for _ in 0..200 {
                out.rows.push(prev.clone());
            }
        }
        starts.push(out.rows.len());
        for r in &csv.rows {
            let mut row = r.clone();
            for (c, v) in row.iter_mut().enumerate().skip(2) {
                if !v.is_empty() {
                    *v = format!("{:.6}", v.parse::<f64>().unwrap() + shift[(c - 2) % 3]);
                }
            }
            out.rows.push(row);
        }
        let n = csv.rows.len() - 1;
        let end = csv.mean(n, &hand);
        last = Some([0, 1, 2].map(|c| end[c] + shift[c]));
    }
    for (i, r) in out.rows.iter_mut().enumerate() {
        r[0] = (i + 1).to_string();
    }
    let dir = tempfile::tempdir().unwrap();
    let g = dir.path().join("ADL009FR1.csv");
    std::fs::write(&g, out.text()).unwrap();
    let d = mocap::load(&g, &MocapOptions::default()).unwrap();
    assert_eq!(d.segments.len(), 3, "{:?}", d.segments.iter().map(|s| &s.id).collect::<Vec<_>>());
    for ((s, single), start) in d.segments.iter().zip(&singles).zip(&starts) {
        let (src, one) = (s.source.as_ref().unwrap(), single.source.as_ref().unwrap());
        // The same onset and offset as the file alone (frames counted from the piece's start).
        let (on, off) = (src.start - *start as i64, src.end - *start as i64);
        assert!(
            (on - one.start).abs() <= 2 && (off - one.end).abs() <= 2,
            "{}: {on}-{off} vs {}-{}",
            s.id,
            one.start,
            one.end
        );
        assert_eq!(s.id, format!("ADL009FR1:{}-{}", src.start, src.end));
    }
}

#[test]
fn a_c3d_copy_of_a_recording_gives_the_same_segment_and_a_truncated_one_is_refused() {
    let Some(root) = common::ue_adl() else { return };
    let f = root.join("ADL002/ADL002DL3.csv");
    let rec: Recording = mocap::read_recording(&f, 10.0).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let c = dir.path().join("ADL002DL3.c3d");
    mocap::c3d::write(&rec, &c).unwrap();
    let back = mocap::read_recording(&c, 10.0).unwrap();
    assert_eq!((back.markers.len(), back.len(), back.frame_rate), (rec.markers.len(), rec.len(), 100.0));
    assert_eq!(back.markers, rec.markers);
    let (a, b) = (one(&f, &MocapOptions::default()), one(&c, &MocapOptions::default()));
    assert_eq!(
        (a.source.as_ref().unwrap().start, a.source.as_ref().unwrap().end),
        (b.source.as_ref().unwrap().start, b.source.as_ref().unwrap().end)
    );
    assert_eq!(a.observables, b.observables);
    for (p, q) in a.points.iter().zip(&b.points) {
        assert!(close(*p, *q, 1e-3), "{p:?} vs {q:?}"); // f32 in the C3D file
    }
    let bytes = std::fs::read(&c).unwrap();
    let t = dir.path().join("ADL002DL4.c3d");
    std::fs::write(&t, &bytes[..bytes.len() - 5000]).unwrap();
    let e = mocap::load(&t, &MocapOptions::default()).unwrap_err().to_string();
    assert!(e.contains("ADL002DL4.c3d") && e.contains("truncated"), "{e}");
}

#[test]
fn a_manifest_gives_ranges_and_labels() {
    let Some(root) = common::ue_adl() else { return };
    let dir = tempfile::tempdir().unwrap();
    let m = dir.path().join("manifest.csv");
    let (f, g) = (root.join("ADL004/ADL004CR2.csv"), root.join("ADL004/ADL004CR3.csv"));
    std::fs::write(
        &m,
        format!(
            "file,start,end,action,observables\n{0},20,180,Combing,bodyPartsUsed=RightHand,objectActedOn=Hair\n{0},200,400,,arm=R\n{1},,,,bodyPartsUsed=RightHand\n",
            f.display(),
            g.display()
        ),
    )
    .unwrap();
    let opts = MocapOptions { labels: LabelSource::Manifest(m), ..MocapOptions::default() };
    let d = mocap::load(dir.path(), &opts).unwrap();
    let ids: Vec<&str> = d.segments.iter().map(|s| s.id.as_str()).collect();
    assert_eq!(ids, vec!["ADL004CR2:20-180", "ADL004CR2:200-400", "ADL004CR3"]);
    let a = &d.segments[0];
    let src = a.source.as_ref().unwrap();
    assert_eq!((src.start, src.end, a.points.len()), (20, 180, 161));
    assert_eq!((a.action.as_str(), a.observables["objectActedOn"].as_str()), ("Combing", "Hair"));
    let csv = read_csv(&f);
    assert!(close(a.points[0], csv.mean(19, &["RHAN1", "RHAN2", "RHAN3", "RHAN4"]), 1e-9));
    assert_eq!(
        (d.segments[1].action.as_str(), d.segments[1].observables["bodyPartsUsed"].as_str()),
        ("Reaching", "RightHand")
    );
    // The third line is segmented as the file alone would be.
    let alone = one(&g, &MocapOptions::default());
    assert_eq!(d.segments[2].source, alone.source);
    assert_eq!(d.segments[2].points, alone.points);
    // A range outside the recording is named with the manifest line.
    std::fs::write(dir.path().join("bad.csv"), format!("{},5000,6000,R\n", f.display())).unwrap();
    let opts = MocapOptions { labels: LabelSource::Manifest(dir.path().join("bad.csv")), ..MocapOptions::default() };
    let e = mocap::load(dir.path(), &opts).unwrap_err().to_string();
    assert!(e.contains("ADL004CR2.csv") && e.contains("manifest line 1: frames 5000-6000"), "{e}");
}

#[test]
fn the_segmentation_options_change_the_cut() {
    let Some(root) = common::ue_adl() else { return };
    let f = root.join("ADL001/ADL001CL1.csv");
    let d5 = one(&f, &MocapOptions::default());
    let opts = MocapOptions {
        segmentation: Some(Segmentation { speed_share: 0.2, ..Segmentation::default() }),
        ..MocapOptions::default()
    };
    let d20 = one(&f, &opts);
    let (a, b) = (d5.source.unwrap(), d20.source.unwrap());
    assert!(b.start > a.start && b.end < a.end, "5%: {a:?}, 20%: {b:?}");
}

fn howmodels(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_howmodels")).args(args).env("HOWMODELS_LOG", "error").output().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into(),
        String::from_utf8_lossy(&out.stderr).into(),
    )
}

#[test]
fn the_command_line_clusters_and_writes_steps_of_the_shared_recordings() {
    let Some(root) = common::ue_adl() else { return };
    let dir = tempfile::tempdir().unwrap();
    let steps = dir.path().join("steps.csv");
    let (code, out, err) = howmodels(&["steps", root.to_str().unwrap(), "--out", steps.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(out.starts_with("160 segments, 99 step vectors each"), "{out}");
    assert!(err.contains("ADL002/ADL002FL1"), "the dropped movement is reported: {err}");
    let text = std::fs::read_to_string(&steps).unwrap();
    assert_eq!(text.lines().count(), 161);
    assert!(text.lines().nth(1).unwrap().starts_with("ADL001/ADL001AL1,"));
    let model = dir.path().join("m.json");
    let a = dir.path().join("a.csv");
    let file = root.join("ADL001");
    let (code, out, err) = howmodels(&[
        "cluster",
        file.to_str().unwrap(),
        "--out",
        model.to_str().unwrap(),
        "--assignments",
        a.to_str().unwrap(),
        "--markers",
        "right_hand=RFTP,left_hand=LFTP",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(out.starts_with("40 segments"), "{out}");
    assert_eq!(std::fs::read_to_string(&a).unwrap().lines().count(), 41);
    let (code, out, _) = howmodels(&["cluster", "--help"]);
    assert_eq!(code, 0);
    for opt in
        ["--markers", "--marker-map", "--label-pattern", "--manifest", "--speed-share", "--max-gap", "--min-rest"]
    {
        assert!(out.contains(opt), "{opt} is not in cluster --help");
    }
}
