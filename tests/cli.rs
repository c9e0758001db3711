//! The command line as a user runs it: outputs, files and exit codes.


use std::path::Path;
use std::process::Command;

use howmodels::eval::families::{families, ALL};

fn howmodels(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_howmodels")).args(args).env("HOWMODELS_LOG", "error").output().unwrap();
    (out.status.code().unwrap_or(-1), String::from_utf8_lossy(&out.stdout).into(), String::from_utf8_lossy(&out.stderr).into())
}

fn write_segments(path: &Path, n: usize, seed: u64) {
    let (segs, _) = families(&ALL, n, 1, seed);
    howmodels::io::segments::write_segments(path, &segs).unwrap();
}

#[test]
fn cluster_then_classify() {
    let dir = tempfile::tempdir().unwrap();
    let (train, test) = (dir.path().join("train.jsonl"), dir.path().join("test.jsonl"));
    write_segments(&train, 30, 1);
    write_segments(&test, 5, 2);
    let (model, asg, cls) = (dir.path().join("m.json"), dir.path().join("a.csv"), dir.path().join("c.csv"));
    let p = |x: &Path| x.to_str().unwrap().to_string();
    let (code, out, err) = howmodels(&["cluster", &p(&train), "--out", &p(&model), "--assignments", &p(&asg), "--seed", "3"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("4 clusters"), "{out}");
    let csv = std::fs::read_to_string(&asg).unwrap();
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some("id,cluster,outlier"));
    assert_eq!(lines.count(), 120);
    let (code, _, err) = howmodels(&["classify", &p(&model), &p(&test), "--assignments", &p(&cls)]);
    assert_eq!(code, 0, "{err}");
    let csv = std::fs::read_to_string(&cls).unwrap();
    assert_eq!(csv.lines().count(), 21);
    assert!(csv.lines().skip(1).all(|l| l.ends_with(",false")));
}

#[test]
fn hopkins_prints_the_index_last() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("p.csv");
    let mut s = String::from("x,y\n");
    for i in 0..200 {
        let c = if i % 2 == 0 { 0.0 } else { 10.0 };
        s.push_str(&format!("{},{}\n", c + (i as f64 * 0.37).sin() * 0.1, c + (i as f64 * 0.91).cos() * 0.1));
    }
    std::fs::write(&f, s).unwrap();
    let (code, out, err) = howmodels(&["hopkins", f.to_str().unwrap(), "--k", "5", "--seed", "1"]);
    assert_eq!(code, 0, "{err}");
    let h: f64 = out.lines().last().unwrap().parse().unwrap();
    assert!(h > 0.9, "{out}");
}

#[test]
fn bad_input_exits_2_naming_file_and_line() {
    let dir = tempfile::tempdir().unwrap();
    let p = |name: &str, text: &str| {
        let f = dir.path().join(name);
        std::fs::write(&f, text).unwrap();
        f.to_str().unwrap().to_string()
    };
    let ok = r#"{"id":"a","points":[[0,0,0],[1,0,0],[2,0,0],[3,1,0]]}"#;
    let cases: Vec<(Vec<String>, &str)> = vec![
        (vec!["cluster".into(), p("bad.jsonl", &format!("{ok}\n{{not json\n")), "--out".into(), "m.json".into()], "bad.jsonl:2"),
        (vec!["cluster".into(), p("short.jsonl", r#"{"id":"a","points":[[0,0,0]]}"#), "--out".into(), "m.json".into()], "short.jsonl:1"),
        (vec!["cluster".into(), p("nan.jsonl", r#"{"id":"a","points":[[0,0,0],[1,0,0],[2,0,0],[3,1,1e999]]}"#), "--out".into(), "m.json".into()], "nan.jsonl:1"),
        (vec!["cluster".into(), p("empty.jsonl", ""), "--out".into(), "m.json".into()], "no segments"),
        (vec!["cluster".into(), p("one.jsonl", ok), "--out".into(), "m.json".into(), "--dims".into(), "0".into()], "dims"),
        (vec!["hopkins".into(), p("w.csv", "1,2\n3,4,5\n")], "w.csv:2"),
        (vec!["hopkins".into(), p("k.csv", "1,2\n3,4\n5,6\n"), "--k".into(), "0".into()], "k"),
        (vec!["hopkins".into(), p("e.csv", "")], "no points"),
        (vec!["hopkins".into(), dir.path().join("missing.csv").to_str().unwrap().into()], "missing.csv"),
        (vec!["classify".into(), p("model.json", "{}"), p("x.jsonl", ok)], "model.json"),
    ];
    for (args, needle) in cases {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let (code, _, err) = howmodels(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: `{needle}` not in {err}");
        assert!(!err.contains("panicked"), "{err}");
    }
}

#[test]
fn help_lists_every_subcommand() {
    let (code, out, _) = howmodels(&["--help"]);
    assert_eq!(code, 0);
    for s in ["hopkins", "cluster", "classify"] {
        assert!(out.contains(s), "{out}");
    }
}

#[test]
fn a_step_vector_file_clusters_as_its_segments_do() {
    let dir = tempfile::tempdir().unwrap();
    let p = |x: &Path| x.to_str().unwrap().to_string();
    let (segs, npy, bad) = (dir.path().join("s.jsonl"), dir.path().join("s.npy"), dir.path().join("bad.npy"));
    write_segments(&segs, 40, 5);
    let (code, out, err) = howmodels(&["steps", &p(&segs), "--out", &p(&npy)]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("160 segments, 99 step vectors each"), "{out}");
    let cluster = |input: &Path, tag: &str| {
        let (model, asg) = (dir.path().join(format!("{tag}.json")), dir.path().join(format!("{tag}.csv")));
        let (code, out, err) = howmodels(&["cluster", &p(input), "--out", &p(&model), "--assignments", &p(&asg)]);
        assert_eq!(code, 0, "{err}");
        let clusters: Vec<String> = std::fs::read_to_string(&asg).unwrap().lines().skip(1).map(|l| l.split_once(',').unwrap().1.to_string()).collect();
        (out.lines().next().unwrap().split("; model").next().unwrap().to_string(), clusters)
    };
    let (a, b) = (cluster(&segs, "from-segments"), cluster(&npy, "from-steps"));
    assert_eq!(a, b);
    assert!(a.0.contains("4 clusters"), "{}", a.0);
    // A truncated file names itself and the row where it ends.
    let bytes = std::fs::read(&npy).unwrap();
    std::fs::write(&bad, &bytes[..bytes.len() - 10]).unwrap();
    let (code, _, err) = howmodels(&["cluster", &p(&bad), "--out", &p(&dir.path().join("x.json"))]);
    assert_eq!(code, 2);
    assert!(err.contains("bad.npy") && err.contains("row 159: the file ends early"), "{err}");
}
