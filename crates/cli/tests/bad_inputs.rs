//! The bad-input corpus (`tests/bad_inputs/`, listed in `tests/bad_inputs/CASES.tsv`): every
//! file or directory there must be rejected with a readable error naming the file (and line)
//! and containing the manifest's exact text fragment, by the library and by the command line
//! (exit status 2, no panic). RDF files given to the knowledge base must leave the store exactly
//! as it was. The Prolog side of the same corpus is `prolog/tests/test_bad_inputs.pl`.
//! Also here: the input size limits and the regression tests of the bugs the corpus found.

#[path = "../../../tests/common/mod.rs"]
mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

use howmodels_kb::Kb;

fn corpus() -> PathBuf {
    common::repo_root().join("tests/bad_inputs")
}

/// (kind, path, fragment) of every case of the manifest.
fn cases() -> Vec<(String, PathBuf, String)> {
    let text = std::fs::read_to_string(corpus().join("CASES.tsv")).unwrap();
    let mut out = Vec::new();
    for line in text.lines().filter(|l| !l.starts_with('#') && !l.trim().is_empty()) {
        let f: Vec<&str> = line.split('\t').collect();
        assert_eq!(f.len(), 3, "CASES.tsv: {line}");
        out.push((f[0].to_string(), corpus().join(f[1]), f[2].to_string()));
    }
    out
}

fn of_kind(kind: &str) -> Vec<(PathBuf, String)> {
    let v: Vec<_> = cases().into_iter().filter(|c| c.0 == kind).map(|c| (c.1, c.2)).collect();
    assert!(!v.is_empty(), "no {kind} cases");
    v
}

fn howmodels(args: &[&str]) -> (i32, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_howmodels")).args(args).env("HOWMODELS_LOG", "error").output().unwrap();
    (out.status.code().unwrap_or(-1), String::from_utf8_lossy(&out.stderr).into())
}

fn name(p: &Path) -> String {
    p.file_name().unwrap().to_string_lossy().into_owned()
}

fn expect_err<T: std::fmt::Debug, E: std::fmt::Display>(what: &Path, r: Result<T, E>, fragment: &str) {
    let e = r.expect_err(&format!("{} was accepted", what.display())).to_string();
    assert!(e.contains(fragment), "{}: `{fragment}` not in `{e}`", what.display());
}

fn expect_cli(args: &[&str], file: &Path, fragment: &str) {
    let (code, err) = howmodels(args);
    assert_eq!(code, 2, "{args:?}: {err}");
    assert!(err.starts_with("howmodels: error: "), "{err}");
    assert!(err.contains(&name(file)), "{args:?}: the file is not named in {err}");
    assert!(err.contains(fragment), "{args:?}: `{fragment}` not in {err}");
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn manifest_lists_every_file_of_the_corpus() {
    let listed: Vec<PathBuf> = cases().into_iter().map(|c| c.1).collect();
    assert!(listed.len() >= 40, "{} cases", listed.len());
    for kind in ["segments", "points", "tum", "model", "rdf", "mocap"] {
        for e in std::fs::read_dir(corpus().join(kind)).unwrap() {
            let p = e.unwrap().path();
            assert!(listed.contains(&p), "{} is not in CASES.tsv", p.display());
        }
    }
}

#[test]
fn segments_files() {
    let out = std::env::temp_dir().join(format!("hm-bad-{}.json", std::process::id()));
    for (p, frag) in of_kind("segments") {
        expect_err(&p, howmodels_io::segments::read_segments(&p), &frag);
        expect_cli(&["cluster", p.to_str().unwrap(), "--out", out.to_str().unwrap()], &p, &frag);
        assert!(!out.exists(), "{}: a model was written", p.display());
    }
}

#[test]
fn mocap_files() {
    let out = std::env::temp_dir().join(format!("hm-bad-mocap-{}.json", std::process::id()));
    let opts = howmodels_io::mocap::MocapOptions::default();
    for (p, frag) in of_kind("mocap") {
        expect_err(&p, howmodels_io::mocap::load(&p, &opts).map(|d| d.segments.len()), &frag);
        expect_cli(&["cluster", p.to_str().unwrap(), "--out", out.to_str().unwrap()], &p, &frag);
        expect_cli(&["steps", p.to_str().unwrap(), "--out", out.to_str().unwrap()], &p, &frag);
        assert!(!out.exists(), "{}: an output was written", p.display());
    }
}

#[test]
fn points_files() {
    for (p, frag) in of_kind("points") {
        expect_err(&p, howmodels_io::points::read_points(&p), &frag);
        expect_cli(&["hopkins", p.to_str().unwrap()], &p, &frag);
    }
}

#[test]
fn tum_directories() {
    let out = std::env::temp_dir().join(format!("hm-bad-tum-{}.json", std::process::id()));
    for (p, frag) in of_kind("tum") {
        expect_err(&p, howmodels_io::tum::read_dataset(&p).map(|d| d.segments.len()), &frag);
        expect_cli(&["cluster", p.to_str().unwrap(), "--out", out.to_str().unwrap()], &p, &frag);
        assert!(!out.exists(), "{}: a model was written", p.display());
    }
}

#[test]
fn model_files() {
    let input = corpus().join("model_input.jsonl");
    for (p, frag) in of_kind("model") {
        let text = std::fs::read_to_string(&p).unwrap();
        expect_err(&p, howmodels_io::model::cluster_model_from_json(&text, "model"), &frag);
        expect_cli(&["classify", p.to_str().unwrap(), input.to_str().unwrap()], &p, &frag);
    }
}

/// The store as sorted N-Triples lines.
fn dump(kb: &Kb) -> Vec<String> {
    let mut v: Vec<String> = kb.triples(None, None, None).unwrap().iter().map(|t| t.to_string()).collect();
    v.sort();
    v
}

#[test]
fn rdf_files_leave_the_store_as_it_was() {
    let kb = Kb::memory().unwrap();
    let good = std::env::temp_dir().join(format!("hm-good-{}.ttl", std::process::id()));
    std::fs::write(&good, "@prefix ex: <http://example.org/> .\nex:kept ex:p ex:o .\nex:kept ex:q \"v\"@en .\n")
        .unwrap();
    assert_eq!(kb.load(&good).unwrap(), 2);
    std::fs::remove_file(&good).unwrap();
    let before = dump(&kb);
    for (p, frag) in of_kind("rdf") {
        expect_err(&p, kb.load(&p), &frag);
        let e = kb.load(&p).unwrap_err().to_string();
        assert!(e.contains(&name(&p)), "{}: not named in {e}", p.display());
        assert_eq!(dump(&kb), before, "{}: the store changed", p.display());
    }
}

// ---- limits -----------------------------------------------------------------------------

#[test]
fn limits_give_clear_errors() {
    let dir = tempfile::tempdir().unwrap();
    // A sparse file over the segments limit: refused before it is read.
    let big = dir.path().join("big.jsonl");
    std::fs::File::create(&big).unwrap().set_len(howmodels_io::segments::MAX_FILE_BYTES + 1).unwrap();
    expect_err(
        &big,
        howmodels_io::segments::read_segments(&big),
        "big.jsonl:0: 4294967297 bytes is over the limit of 4294967296 bytes",
    );
    let big = dir.path().join("big.csv");
    std::fs::File::create(&big).unwrap().set_len(howmodels_io::points::MAX_FILE_BYTES + 1).unwrap();
    expect_err(&big, howmodels_io::points::read_points(&big), "big.csv:0: 1073741825 bytes is over the limit");
    // One segment over the per-segment points limit.
    let n = howmodels_io::segments::MAX_POINTS_PER_SEGMENT + 1;
    let mut line = String::with_capacity(n * 8 + 40);
    line.push_str("{\"id\":\"long\",\"points\":[");
    for i in 0..n {
        line.push_str(if i == 0 { "[0,0,0]" } else { ",[0,0,0]" });
    }
    line.push_str("]}\n");
    expect_err(
        Path::new("long.jsonl"),
        howmodels_io::segments::parse_segments(&line, "long.jsonl"),
        "long.jsonl:1: segment long: 1000001 points is over the limit of 1000000",
    );
}

// ---- regressions of bugs the corpus found --------------------------------------------------

#[test]
fn a_byte_order_mark_is_ignored() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("bom.jsonl");
    std::fs::write(&p, "\u{feff}{\"id\":\"a\",\"points\":[[0,0,0],[1,0,0],[2,0,0],[3,1,0]]}\n").unwrap();
    assert_eq!(howmodels_io::segments::read_segments(&p).unwrap().len(), 1);
    let p = dir.path().join("bom.csv");
    std::fs::write(&p, "\u{feff}x,y\n1,2\n").unwrap();
    assert_eq!(howmodels_io::points::read_points(&p).unwrap(), (vec![1.0, 2.0], 2));
}

#[test]
fn json_errors_name_the_file_line_once() {
    let e = howmodels_io::segments::parse_segments(
        "{\"id\":\"a\",\"points\":[[0,0,0],[1,0,0],[2,0,0],[3,1,0]]}\n{x\n",
        "f.jsonl",
    )
    .unwrap_err()
    .to_string();
    assert_eq!(e, "f.jsonl:2: column 2: key must be a string");
}
