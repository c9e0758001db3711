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
    // Longer than --max-gap, the other three markers seen: the rigid-body fill places it.
    let rigid = one(&g, &MocapOptions { max_gap: 9, ..whole() });
    assert!(gap.clone().all(|r| close(rigid.points[r], orig.points[r], 6.0)));
    // Longer than --max-gap with a second marker of the cluster missing there too: refused,
    // naming file, marker and frames (frame numbers of the file).
    blank(&mut csv, "RHAN3", gap.start + 2..gap.end + 10);
    std::fs::write(&g, csv.text()).unwrap();
    let e = mocap::load(&g, &MocapOptions { max_gap: 9, ..whole() }).unwrap_err().to_string();
    let (a, b) = (csv.rows[gap.start][0].clone(), csv.rows[gap.end - 1][0].clone());
    assert!(e.contains("ADL001FR1.csv") && e.contains("`RHAN1`") && e.contains(&format!("frames {a}-{b}")), "{e}");
    assert!(e.contains("only RHAN2, RHAN4 are"), "{e}");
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

/// Links every file of `from` (at any depth) into `to`, keeping the layout.
fn link_tree(from: &Path, to: &Path) {
    for e in std::fs::read_dir(from).unwrap() {
        let p = e.unwrap().path();
        let q = to.join(p.file_name().unwrap());
        if p.is_dir() {
            std::fs::create_dir_all(&q).unwrap();
            link_tree(&p, &q);
        } else if p.extension().is_some_and(|x| x == "csv") {
            std::os::unix::fs::symlink(&p, &q).unwrap();
        }
    }
}

/// Three files a lab hands over that cannot be used, written into `dir` from shared
/// recordings: two markers of the moving hand's cluster missing for 300 frames of the movement
/// (`ADL009CL1`), a recording of the resting hand only (`ADL009FR2`: the rest before the
/// movement of a real file, played forward and back, so nothing but tracking jitter moves), and
/// a copy cut in the middle of a line (`ADL009DL3`).
fn bad_files(root: &Path, dir: &Path) {
    std::fs::create_dir_all(dir).unwrap();
    let f = root.join("ADL001/ADL001CL1.csv");
    let s = one(&f, &MocapOptions::default());
    let on = s.source.as_ref().unwrap().start as usize;
    let mut gap = read_csv(&f);
    blank(&mut gap, "LHAN1", on..on + 300);
    blank(&mut gap, "LHAN2", on + 50..on + 250);
    std::fs::write(dir.join("ADL009CL1.csv"), gap.text()).unwrap();
    let f = root.join("ADL001/ADL001FR1.csv");
    let on = one(&f, &MocapOptions::default()).source.unwrap().start as usize;
    let mut still = read_csv(&f);
    let rest: Vec<Vec<String>> = still.rows[..on.saturating_sub(10)].to_vec();
    still.rows = rest.iter().chain(rest.iter().rev()).cycle().take(600).cloned().collect();
    for (i, r) in still.rows.iter_mut().enumerate() {
        r[0] = (i + 1).to_string();
    }
    std::fs::write(dir.join("ADL009FR2.csv"), still.text()).unwrap();
    let text = std::fs::read(root.join("ADL001/ADL001DL3.csv")).unwrap();
    let mut cut = text.len() * 3 / 5;
    while text[cut] == b'\n' || text[cut - 1] == b'\n' {
        cut += 1;
    }
    std::fs::write(dir.join("ADL009DL3.csv"), &text[..cut]).unwrap();
}

#[test]
fn a_directory_with_unusable_files_loads_the_rest_and_names_each_one() {
    let Some(root) = common::ue_adl() else { return };
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir_all(dir.path().join("ADL001")).unwrap();
    link_tree(&root.join("ADL001"), &dir.path().join("ADL001"));
    bad_files(&root, &dir.path().join("ADL009"));
    let d = mocap::load(dir.path(), &MocapOptions::default()).unwrap();
    assert_eq!((d.segments.len(), d.report.files), (40, 43));
    assert!(d.segments.iter().all(|s| s.id.starts_with("ADL001/")));
    let got: Vec<(&str, mocap::Problem)> = d.report.unusable.iter().map(|u| (u.name.as_str(), u.problem)).collect();
    assert_eq!(
        got,
        vec![
            ("ADL009/ADL009CL1", mocap::Problem::Gap),
            ("ADL009/ADL009DL3", mocap::Problem::Unreadable),
            ("ADL009/ADL009FR2", mocap::Problem::NoMovement)
        ]
    );
    assert!(d.report.unusable.iter().all(|u| u.file == dir.path().join(format!("{}.csv", u.name))));
    let errors: Vec<&str> = d.report.unusable.iter().map(|u| u.error.as_str()).collect();
    // Each names its file and the reason, as the file's own error does.
    assert!(
        errors[0].contains("ADL009CL1.csv:") && errors[0].contains("marker `LHAN1` is missing in frames"),
        "{}",
        errors[0]
    );
    assert!(errors[0].contains("only LHAN3, LHAN4 are"), "{}", errors[0]);
    assert!(errors[1].contains("ADL009DL3.csv:") && errors[1].contains("truncated"), "{}", errors[1]);
    assert!(errors[2].contains("ADL009FR2.csv:") && errors[2].contains("no movement found"), "{}", errors[2]);
    let summary = d.report.summary().unwrap();
    assert!(summary.starts_with("skipped 3 of 43 file(s): "), "{summary}");
    for part in [
        "1 unreadable or malformed (ADL009/ADL009DL3)",
        "1 marker gap not filled (ADL009/ADL009CL1)",
        "1 no movement (ADL009/ADL009FR2)",
    ] {
        assert!(summary.contains(part), "{summary}");
    }
    // Strict: the first problem, in file order, aborts the load.
    let strict = MocapOptions { strict: true, ..MocapOptions::default() };
    let e = mocap::load(dir.path(), &strict).unwrap_err().to_string();
    assert_eq!(e, errors[0]);
    // A file on its own fails with its error.
    for (name, error) in ["ADL009CL1", "ADL009DL3", "ADL009FR2"].iter().zip(&errors) {
        let e = mocap::load(&dir.path().join(format!("ADL009/{name}.csv")), &MocapOptions::default()).unwrap_err();
        assert_eq!(&e.to_string(), error);
    }
    // A directory of only unusable files: an error naming every one.
    let e = mocap::load(&dir.path().join("ADL009"), &MocapOptions::default()).unwrap_err().to_string();
    assert!(e.contains("no usable motion-capture file") && e.contains("skipped 3 of 3"), "{e}");
    assert!(errors.iter().all(|x| e.contains(x)), "{e}");
}

#[test]
fn the_command_line_warns_per_skipped_file_sums_up_at_the_end_and_strict_aborts() {
    let Some(root) = common::ue_adl() else { return };
    let dir = tempfile::tempdir().unwrap();
    let data = dir.path().join("lab");
    std::fs::create_dir_all(data.join("ADL001")).unwrap();
    link_tree(&root.join("ADL001"), &data.join("ADL001"));
    bad_files(&root, &data.join("ADL009"));
    let out = dir.path().join("steps.csv");
    let (code, stdout, err) = howmodels(&["steps", data.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(stdout.starts_with("40 segments"), "{stdout}");
    let warnings: Vec<&str> = err.lines().filter(|l| l.starts_with("howmodels: warning: skipped ")).collect();
    assert_eq!(warnings.len(), 3, "{err}");
    assert!(warnings[0].contains("ADL009CL1.csv") && warnings[0].contains("LHAN1"), "{err}");
    let last = err.lines().last().unwrap();
    assert!(
        last.contains("skipped 3 of 43 file(s)") && last.contains("ADL009/ADL009FR2"),
        "the summary ends the run: {err}"
    );
    let (code, _, err) = howmodels(&["steps", data.to_str().unwrap(), "--out", out.to_str().unwrap(), "--strict"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("howmodels: error: ") && err.contains("ADL009CL1.csv") && !err.contains("skipped 3"), "{err}");
    let (code, _, err) = howmodels(&["steps", data.join("ADL009").to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("no usable motion-capture file"), "{err}");
}

/// The root-mean-square distance of `filled` from `truth` over `frames`, in mm.
fn rms(filled: &[[f64; 3]], truth: &[Option<[f64; 3]>], frames: std::ops::Range<usize>) -> f64 {
    let n = frames.len() as f64;
    let s: f64 = frames
        .map(|f| {
            let t = truth[f].expect("seen in the recording");
            (0..3).map(|c| (filled[f][c] - t[c]).powi(2)).sum::<f64>()
        })
        .sum();
    (s / n).sqrt()
}

/// Issue 22: one hand marker of the moving hand removed for 300 frames of the movement (the
/// whole movement when it is shorter) in every shared recording, in turn each of the four, and
/// reconstructed from the other three by the rigid-body fill. Prints the RMS error against the
/// removed positions (`crates/io/src/mocap/rigid.rs`).
#[test]
fn rigid_body_fill_reconstructs_a_hand_marker_missing_for_300_frames() {
    use howmodels_io::mocap::gaps;
    let Some(root) = common::ue_adl() else { return };
    let d = mocap::load(&root, &MocapOptions::default()).unwrap();
    let mut errors = Vec::new();
    for s in &d.segments {
        let rec = mocap::read_recording(&root.join(format!("{}.csv", s.id)), 10.0).unwrap();
        let arm = if s.observables["bodyPartsUsed"] == "LeftHand" { "L" } else { "R" };
        let names: Vec<String> = (1..=4).map(|k| format!("{arm}HAN{k}")).collect();
        let src = s.source.as_ref().unwrap();
        let on = rec.frames.iter().position(|&f| f == src.start).unwrap();
        let gap = on..on + s.points.len().min(300);
        let tracks: Vec<Vec<Option<[f64; 3]>>> = names.iter().map(|n| rec.marker(n).unwrap().to_vec()).collect();
        let nm: Vec<&str> = names.iter().map(String::as_str).collect();
        let at = gaps::FrameNames { file: &rec.file, frames: &rec.frames, lines: &rec.lines };
        for m in 0..4 {
            if gap.clone().any(|f| tracks[m][f].is_none()) {
                continue; // the marker was not seen everywhere: nothing to compare with
            }
            let mut cut = tracks.clone();
            cut[m][gap.clone()].fill(None);
            let refs: Vec<&[Option<[f64; 3]>]> = cut.iter().map(Vec::as_slice).collect();
            let filled = gaps::fill_cluster(&refs, &nm, 10, &at).unwrap();
            errors.push(rms(&filled[m], &tracks[m], gap.clone()));
        }
    }
    errors.sort_by(f64::total_cmp);
    let n = errors.len();
    let (median, p90, max) = (errors[n / 2], errors[n * 9 / 10], errors[n - 1]);
    println!("rigid-body fill of one hand marker over up to 300 frames, {n} reconstructions: RMS median {median:.2} mm, 90th percentile {p90:.2} mm, max {max:.2} mm");
    assert!(n >= 600, "{n} reconstructions");
    assert!(
        median <= 2.0 && p90 <= 4.0 && max <= 8.0,
        "median {median:.2} mm, 90th percentile {p90:.2} mm, max {max:.2} mm"
    );
}

/// The shared set with one recording's hand marker removed for 300 frames clusters exactly as
/// the recordings do: the rigid-body fill changes nothing a clustering sees.
#[test]
fn the_clustering_of_the_shared_set_is_unchanged_by_a_filled_marker() {
    let Some(root) = common::ue_adl() else { return };
    let dir = tempfile::tempdir().unwrap();
    link_tree(&root, dir.path());
    let f = root.join("ADL002/ADL002DR2.csv");
    let s = one(&f, &MocapOptions::default());
    let on = s.source.as_ref().unwrap().start as usize;
    let mut csv = read_csv(&f);
    blank(&mut csv, "RHAN2", on..on + 300);
    let g = dir.path().join("ADL002/ADL002DR2.csv");
    std::fs::remove_file(&g).unwrap();
    std::fs::write(&g, csv.text()).unwrap();
    let (a, b) = (
        mocap::load(&root, &MocapOptions::default()).unwrap(),
        mocap::load(dir.path(), &MocapOptions::default()).unwrap(),
    );
    let ids = |d: &mocap::MocapData| d.segments.iter().map(|s| s.id.clone()).collect::<Vec<_>>();
    assert_eq!(ids(&a), ids(&b));
    let k = a.segments.iter().position(|s| s.id == "ADL002/ADL002DR2").unwrap();
    let worst = a.segments[k]
        .points
        .iter()
        .zip(&b.segments[k].points)
        .map(|(p, q)| (0..3).map(|c| (p[c] - q[c]).powi(2)).sum::<f64>().sqrt())
        .fold(0.0, f64::max);
    println!("hand centroid of ADL002DR2 with RHAN2 filled over 300 frames: at most {worst:.2} mm off");
    assert!(worst > 0.0 && worst < 5.0, "{worst} mm");
    let p = howmodels_core::ClusterParams::default();
    let pre = howmodels_core::Preprocess::default();
    let (ca, cb) = (
        howmodels_core::cluster::cluster_traj(&a.segments, &p, &pre).unwrap(),
        howmodels_core::cluster::cluster_traj(&b.segments, &p, &pre).unwrap(),
    );
    assert_eq!(ca.assignments, cb.assignments);
}
