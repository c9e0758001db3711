//! The TUM Kitchen loader (`howmodels_io::tum`): segmentation of a small hand-written episode
//! and the errors for broken files (each naming file, line and what is wrong).

use std::path::{Path, PathBuf};

use howmodels_io::tum::{self, JOINTS};

/// Frames of the fixture: instances 100..=111.
const N: usize = 12;
const FIRST: i64 = 100;

/// Left hand: Reaching 100-104 (no object: takes the next one's), TakingSomeThing 105-108
/// (objects Cup, Cup, Plate, Cup), Reaching 109-111 (3 frames: skipped).
const LEFT: [&str; N] = [
    "Reaching",
    "Reaching",
    "Reaching",
    "Reaching",
    "Reaching",
    "TakingSomeThing",
    "TakingSomeThing",
    "TakingSomeThing",
    "TakingSomeThing",
    "reaching",
    "reaching",
    "reaching",
];
const LEFT_OBJ: [&str; N] = ["", "", "", "", "", "Cup", "Cup", "Plate", "Cup", "", "", ""];
/// Right hand: LoweringAnObject 100-101 (skipped), ReleasingGraspOfSomething 102-105 (Plate, Spoon,
/// Spoon, Plate: a tie, the first seen wins), Reaching 106-111 (Bowl on two frames).
const RIGHT: [&str; N] = [
    "LoweringAnObject",
    "LoweringAnObject",
    "ReleasingGraspOfSomething",
    "ReleasingGraspOfSomething",
    "ReleasingGraspOfSomething",
    "ReleasingGraspOfSomething",
    "Reaching",
    "Reaching",
    "Reaching",
    "Reaching",
    "Reaching",
    "Reaching",
];
const RIGHT_OBJ: [&str; N] = ["Plate", "Plate", "Plate", "Spoon", "Spoon", "Plate", "", "", "Bowl", "Bowl", "", ""];

/// Position of joint `j` (index in JOINTS) at frame `i`.
fn pos(j: usize, i: usize) -> [f64; 3] {
    [j as f64 * 10.0 + i as f64, j as f64 * 100.0 + 2.0 * i as f64, 1000.0 + j as f64]
}

/// poses.csv text: `time` before `instance` and the joints in reverse order (columns are found
/// by name), at `hz` frames per second.
fn poses_text(hz: f64) -> String {
    let mut s = String::from("time,instance");
    for j in JOINTS.iter().rev() {
        s += &format!(",{j}X,{j}Y,{j}Z");
    }
    s.push('\n');
    for i in 0..N {
        s += &format!("{:.6},{}", i as f64 / hz, FIRST + i as i64);
        for j in (0..JOINTS.len()).rev() {
            let p = pos(j, i);
            s += &format!(",{},{},{}", p[0], p[1], p[2]);
        }
        s.push('\n');
    }
    s
}

fn labels_text() -> String {
    let mut s = String::from("instance,lefthand,righthand,trunk\n");
    for i in 0..N {
        s += &format!("{},{},{},StandingStill\n", FIRST + i as i64, LEFT[i], RIGHT[i]);
    }
    s
}

fn objects_text() -> String {
    let mut s = String::from("instance,lefthand,righthand\n");
    for i in 0..N {
        s += &format!("{},{},{}\n", FIRST + i as i64, LEFT_OBJ[i], RIGHT_OBJ[i]);
    }
    s
}

/// Writes the fixture episode `name` under `root`.
fn write_episode(root: &Path, name: &str, hz: f64) -> PathBuf {
    let dir = root.join(name);
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("poses.csv"), poses_text(hz)).unwrap();
    std::fs::write(dir.join("labels.csv"), labels_text()).unwrap();
    std::fs::write(dir.join("objects.csv"), objects_text()).unwrap();
    dir
}

/// Replaces line `line` (1-based) of `text` with `f(old line)`.
fn edit_line(text: &str, line: usize, f: impl Fn(&str) -> String) -> String {
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    lines[line - 1] = f(&lines[line - 1]);
    lines.join("\n") + "\n"
}

/// Replaces field `col` (0-based) of a CSV line.
fn set_field(line: &str, col: usize, value: &str) -> String {
    let mut f: Vec<&str> = line.split(',').collect();
    f[col] = value;
    f.join(",")
}

/// Column index of `name` in the poses header.
fn poses_col(name: &str) -> usize {
    poses_text(30.0).lines().next().unwrap().split(',').position(|c| c == name).unwrap()
}

/// Writes the fixture with `file` replaced by `text` and returns the loader's error message.
fn error_with(file: &str, text: &str) -> String {
    let tmp = tempfile::tempdir().unwrap();
    let dir = write_episode(tmp.path(), "0-1", 30.0);
    std::fs::write(dir.join(file), text).unwrap();
    match tum::read_episode(&dir) {
        Ok(_) => panic!("{file}: broken file was accepted"),
        Err(e) => e.to_string(),
    }
}

fn assert_has(msg: &str, parts: &[&str]) {
    for p in parts {
        assert!(msg.contains(p), "`{p}` not in error: {msg}");
    }
}

#[test]
fn segments_runs_objects_ids_shoulders() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = write_episode(tmp.path(), "0-3", 30.0);
    let ep = tum::read_episode(&dir).unwrap();
    assert_eq!(ep.name, "0-3");
    assert_eq!(ep.len(), N);
    assert!((ep.frame_rate - 30.0).abs() < 1e-3, "frame rate {}", ep.frame_rate);
    assert_eq!(ep.labels[0][5], "TakingSomething", "case variant is canonical");

    let data = tum::read_dataset(&dir).unwrap();
    let ids: Vec<&str> = data.segments.iter().map(|s| s.id.as_str()).collect();
    assert_eq!(ids, ["0-3/lefthand/100", "0-3/lefthand/105", "0-3/righthand/102", "0-3/righthand/106"]);
    assert_eq!(data.report.episodes, ["0-3"]);
    assert_eq!(data.report.segments, 4);
    let skipped: Vec<(String, i64, i64)> =
        data.report.skipped_short.iter().map(|s| (s.hand.clone(), s.start, s.end)).collect();
    assert_eq!(skipped, [("lefthand".to_string(), 109, 111), ("righthand".to_string(), 100, 101)]);
    assert!(data.report.warnings()[0].contains("skipped 2"), "{:?}", data.report.warnings());

    let actions: Vec<&str> = data.segments.iter().map(|s| s.action.as_str()).collect();
    assert_eq!(actions, ["Reaching", "TakingSomething", "ReleasingGraspOfSomething", "Reaching"]);
    let obj: Vec<Option<&str>> =
        data.segments.iter().map(|s| s.observables.get("objectActedOn").map(String::as_str)).collect();
    // Reaching without an object takes the next segment's; most frequent wins; ties: first seen.
    assert_eq!(obj, [Some("Cup"), Some("Cup"), Some("Plate"), Some("Bowl")]);
    let parts: Vec<&str> = data.segments.iter().map(|s| s.observables["bodyPartsUsed"].as_str()).collect();
    assert_eq!(parts, ["LeftHand", "LeftHand", "RightHand", "RightHand"]);

    let hal = JOINTS.iter().position(|j| *j == "HAL").unwrap();
    let har = JOINTS.iter().position(|j| *j == "HAR").unwrap();
    let sbl = JOINTS.iter().position(|j| *j == "SBL").unwrap();
    let sbr = JOINTS.iter().position(|j| *j == "SBR").unwrap();
    let s0 = &data.segments[0];
    assert_eq!(s0.points, (0..5).map(|i| pos(hal, i)).collect::<Vec<_>>());
    assert_eq!(s0.left_shoulder.as_ref().unwrap()[0], pos(sbl, 0));
    assert_eq!(s0.right_shoulder.as_ref().unwrap()[4], pos(sbr, 4));
    let s3 = &data.segments[3];
    assert_eq!(s3.points.len(), 6);
    assert_eq!(s3.points[0], pos(har, 6));
    assert_eq!(s3.left_shoulder.as_ref().unwrap()[5], pos(sbl, 11));
    let src = s3.source.as_ref().unwrap();
    assert_eq!((src.episode.as_str(), src.hand.as_str(), src.start, src.end), ("0-3", "righthand", 106, 111));
    for s in &data.segments {
        s.validate().unwrap();
    }

    let reaching = tum::filter_action(data.segments.clone(), "reaching").unwrap();
    assert_eq!(reaching.len(), 2);
    assert!(tum::filter_action(data.segments, "Dancing").unwrap_err().to_string().contains("Dancing"));
}

#[test]
fn dataset_root_reads_episodes_in_natural_order_and_derives_each_frame_rate() {
    let tmp = tempfile::tempdir().unwrap();
    write_episode(tmp.path(), "0-10", 25.0);
    write_episode(tmp.path(), "0-2", 30.0);
    std::fs::create_dir(tmp.path().join("not-an-episode")).unwrap();
    let data = tum::read_dataset(tmp.path()).unwrap();
    assert_eq!(data.report.episodes, ["0-2", "0-10"]);
    assert!((data.report.frame_rates[0] - 30.0).abs() < 1e-3 && (data.report.frame_rates[1] - 25.0).abs() < 1e-3);
    assert_eq!(data.segments.len(), 8);
    assert_eq!(data.report.skipped_short.len(), 4);
    assert_eq!(data.segments[4].id, "0-10/lefthand/100");
    let ep = tum::read_episode(&tmp.path().join("0-10")).unwrap();
    assert!((ep.frame_rate - 25.0).abs() < 1e-3, "{}", ep.frame_rate);
}

#[test]
fn root_without_episodes_is_an_error() {
    let tmp = tempfile::tempdir().unwrap();
    let e = tum::read_dataset(tmp.path()).unwrap_err().to_string();
    assert_has(&e, &["no episode directories"]);
}

#[test]
fn missing_file_names_episode_and_file() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = write_episode(tmp.path(), "1-4", 30.0);
    std::fs::remove_file(dir.join("objects.csv")).unwrap();
    let e = tum::read_episode(&dir).unwrap_err().to_string();
    assert_has(&e, &["1-4", "objects.csv"]);
    // As a member of a dataset root, the episode is still found and the file still named.
    let e = tum::read_dataset(tmp.path()).unwrap_err().to_string();
    assert_has(&e, &["1-4", "objects.csv"]);
}

#[test]
fn header_without_a_needed_joint() {
    let p = poses_text(30.0);
    let text = edit_line(&p, 1, |l| l.replace("HALZ", "HALQ"));
    let e = error_with("poses.csv", &text);
    assert_has(&e, &["0-1", "poses.csv:1:", "no column `HALZ`", "joint HAL"]);
}

#[test]
fn header_with_an_incomplete_other_joint() {
    let text = edit_line(&poses_text(30.0), 1, |l| l.replace("KOY", "KOW"));
    assert_has(&error_with("poses.csv", &text), &["poses.csv:1:", "`KOY`", "joint KO"]);
}

#[test]
fn header_without_time() {
    let text = edit_line(&poses_text(30.0), 1, |l| l.replacen("time", "zeit", 1));
    assert_has(&error_with("poses.csv", &text), &["poses.csv:1:", "no column `time`"]);
}

#[test]
fn non_numeric_coordinate() {
    let c = poses_col("HARY");
    let text = edit_line(&poses_text(30.0), 4, |l| set_field(l, c, "abc"));
    assert_has(&error_with("poses.csv", &text), &["poses.csv:4:", "column HARY", "`abc` is not a number"]);
}

#[test]
fn missing_coordinate() {
    let c = poses_col("SBLX");
    let text = edit_line(&poses_text(30.0), 5, |l| set_field(l, c, ""));
    assert_has(&error_with("poses.csv", &text), &["poses.csv:5:", "column SBLX: missing value"]);
}

#[test]
fn non_finite_coordinate() {
    let c = poses_col("HALX");
    let text = edit_line(&poses_text(30.0), 3, |l| set_field(l, c, "NaN"));
    assert_has(&error_with("poses.csv", &text), &["poses.csv:3:", "column HALX", "not finite"]);
}

#[test]
fn short_row() {
    let text = edit_line(&poses_text(30.0), 3, |l| l.rsplit_once(',').unwrap().0.to_string());
    assert_has(&error_with("poses.csv", &text), &["poses.csv:3:", "85 fields, the header has 86"]);
}

#[test]
fn duplicated_instance() {
    let c = poses_col("instance");
    let text = edit_line(&poses_text(30.0), 6, |l| set_field(l, c, "103"));
    assert_has(&error_with("poses.csv", &text), &["poses.csv:6:", "instance 103 is duplicated", "line 5"]);
}

#[test]
fn instance_out_of_order() {
    let text = edit_line(&labels_text(), 3, |l| set_field(l, 0, "99"));
    assert_has(&error_with("labels.csv", &text), &["labels.csv:3:", "instance 99 is out of order"]);
}

#[test]
fn non_integer_instance() {
    let text = edit_line(&objects_text(), 2, |l| set_field(l, 0, "1e2"));
    assert_has(&error_with("objects.csv", &text), &["objects.csv:2:", "column instance", "not an integer"]);
}

#[test]
fn time_not_increasing() {
    let c = poses_col("time");
    let text = edit_line(&poses_text(30.0), 7, |l| set_field(l, c, "0.01"));
    assert_has(&error_with("poses.csv", &text), &["poses.csv:7:", "column time", "not after"]);
}

#[test]
fn unknown_label_is_rejected() {
    let text = edit_line(&labels_text(), 7, |l| set_field(l, 2, "Dancing"));
    assert_has(&error_with("labels.csv", &text), &["labels.csv:7:", "column righthand", "unknown label `Dancing`"]);
}

#[test]
fn an_empty_label_is_an_idle_frame_that_cuts_a_run() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = write_episode(tmp.path(), "0-1", 30.0);
    let frame = FIRST + 6; // line 8 of labels.csv
    let before = tum::segments_of(&tum::read_episode(&dir).unwrap()).0;
    let text = edit_line(&labels_text(), 8, |l| set_field(l, 1, ""));
    std::fs::write(dir.join("labels.csv"), text).unwrap();
    let ep = tum::read_episode(&dir).unwrap();
    assert_eq!(ep.labels[0][6], "");
    let (segs, _) = tum::segments_of(&ep);
    let left = |s: &howmodels_core::Segment| s.source.as_ref().unwrap().hand == "lefthand";
    // No left-hand segment holds the idle frame, and the run it was part of is cut around it.
    assert!(segs.iter().filter(|s| left(s)).all(|s| {
        let src = s.source.as_ref().unwrap();
        !(src.start <= frame && frame <= src.end)
    }));
    assert!(before.iter().filter(|s| left(s)).any(|s| {
        let src = s.source.as_ref().unwrap();
        src.start <= frame && frame <= src.end
    }));
}

#[test]
fn labels_header_without_trunk() {
    let text = edit_line(&labels_text(), 1, |l| l.replace("trunk", "torso"));
    assert_has(&error_with("labels.csv", &text), &["labels.csv:1:", "no column `trunk`"]);
}

#[test]
fn labels_file_shorter_than_poses() {
    let text: String = labels_text().lines().take(N).map(|l| format!("{l}\n")).collect(); // header + 11 rows
    assert_has(
        &error_with("labels.csv", &text),
        &["labels.csv:13:", "ends after 11 rows", "poses.csv has 12", "instance 111"],
    );
}

#[test]
fn labels_file_longer_than_poses() {
    let text = labels_text() + "112,Reaching,Reaching,StandingStill\n";
    assert_has(&error_with("labels.csv", &text), &["labels.csv:14:", "instance 112 has no row in poses.csv"]);
}

#[test]
fn objects_instances_do_not_join() {
    // 103 -> 103 missing, the rows are shifted: instance 104 on line 5 where poses has 103.
    let full = objects_text();
    let text: String = full.lines().enumerate().filter(|(i, _)| *i != 4).map(|(_, l)| format!("{l}\n")).collect();
    assert_has(
        &error_with("objects.csv", &text),
        &["objects.csv:5:", "instance 104 does not join", "poses.csv", "instance 103"],
    );
}

#[test]
fn objects_header_without_a_hand() {
    let text = edit_line(&objects_text(), 1, |l| l.replace("righthand", "right"));
    assert_has(&error_with("objects.csv", &text), &["objects.csv:1:", "no column `righthand`"]);
}

#[test]
fn object_name_with_spaces() {
    let text = edit_line(&objects_text(), 4, |l| set_field(l, 1, "Big Cup"));
    assert_has(&error_with("objects.csv", &text), &["objects.csv:4:", "column lefthand", "`Big Cup`"]);
}

#[test]
fn empty_and_header_only_files() {
    assert_has(&error_with("poses.csv", ""), &["poses.csv:1:", "empty file"]);
    assert_has(&error_with("labels.csv", "instance,lefthand,righthand,trunk\n"), &["labels.csv:2:", "no data rows"]);
}

#[test]
fn duplicated_header_column() {
    let text = edit_line(&objects_text(), 1, |_| "instance,lefthand,lefthand".into());
    assert_has(&error_with("objects.csv", &text), &["objects.csv:1:", "`lefthand` appears twice"]);
}

#[test]
fn one_frame_has_no_frame_rate() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = write_episode(tmp.path(), "0-0", 30.0);
    let keep2 = |t: String| t.lines().take(2).map(|l| format!("{l}\n")).collect::<String>();
    std::fs::write(dir.join("poses.csv"), keep2(poses_text(30.0))).unwrap();
    std::fs::write(dir.join("labels.csv"), keep2(labels_text())).unwrap();
    std::fs::write(dir.join("objects.csv"), keep2(objects_text())).unwrap();
    let e = tum::read_episode(&dir).unwrap_err().to_string();
    assert_has(&e, &["poses.csv:2:", "frame rate"]);
}

#[test]
fn byte_order_mark_and_blank_last_line_are_accepted() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = write_episode(tmp.path(), "0-5", 30.0);
    std::fs::write(dir.join("labels.csv"), format!("\u{feff}{}\n", labels_text())).unwrap();
    let ep = tum::read_episode(&dir).unwrap();
    assert_eq!(ep.len(), N);
}

#[test]
fn cli_reports_a_broken_episode_with_exit_code_2() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = write_episode(tmp.path(), "0-7", 30.0);
    std::fs::write(dir.join("labels.csv"), edit_line(&labels_text(), 7, |l| set_field(l, 2, "Dancing"))).unwrap();
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_howmodels"))
        .arg("cluster")
        .arg(tmp.path())
        .arg("--out")
        .arg(tmp.path().join("m.json"))
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    let e = String::from_utf8_lossy(&o.stderr);
    assert_has(&e, &["howmodels: error:", "0-7", "labels.csv:7:", "unknown label `Dancing`"]);
}
