//! The README's limits (section "Limits"): inputs beyond them are refused with an error naming
//! the file (and line), not read, crashed on or truncated. The GiB limits use sparse files (no
//! disk space, no reading: the size is checked first). And a closed output pipe is not an
//! error for any subcommand that prints.

use std::path::Path;
use std::process::{Command, Stdio};

use howmodels_io::Error;
use howmodels_kb::Kb;

/// A sparse file of `len` bytes.
fn sparse(path: &Path, len: u64) {
    std::fs::File::create(path).unwrap().set_len(len).unwrap();
}

fn err_text<T: std::fmt::Debug, E: std::fmt::Display>(r: Result<T, E>) -> String {
    match r {
        Ok(v) => panic!("accepted: {v:?}"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn tum_files_over_4_gib_are_refused_naming_the_file() {
    assert_eq!(howmodels_io::tum::MAX_FILE_BYTES, 4 << 30);
    let dir = tempfile::tempdir().unwrap();
    let ep = dir.path().join("0-0");
    std::fs::create_dir(&ep).unwrap();
    for (big, name) in [(0, "poses.csv"), (1, "labels.csv"), (2, "objects.csv")] {
        for (i, f) in ["poses.csv", "labels.csv", "objects.csv"].iter().enumerate() {
            let len = if i == big { howmodels_io::tum::MAX_FILE_BYTES + 1 } else { 10 };
            sparse(&ep.join(f), len);
        }
        let e = err_text(howmodels_io::tum::read_episode(&ep));
        let want = format!("{}:0: 4294967297 bytes is over the limit of 4294967296 bytes", ep.join(name).display());
        assert!(e.contains(&want), "`{want}` not in `{e}`");
    }
}

#[test]
fn rdf_files_over_4_gib_are_refused_naming_the_file_and_the_store_is_unchanged() {
    assert_eq!(howmodels_kb::MAX_RDF_BYTES, 4 << 30);
    let dir = tempfile::tempdir().unwrap();
    let kb = Kb::memory().unwrap();
    let small = dir.path().join("one.nt");
    std::fs::write(&small, "<http://a.org/x> <http://a.org/p> \"v\" .\n").unwrap();
    assert_eq!(kb.load(&small).unwrap(), 1);
    for ext in ["nt", "ttl", "rdf"] {
        let big = dir.path().join(format!("big.{ext}"));
        sparse(&big, howmodels_kb::MAX_RDF_BYTES + 1);
        let e = err_text(kb.load(&big));
        let want = format!("{}:0: 4294967297 bytes is over the limit of 4294967296 bytes", big.display());
        assert!(e.contains(&want), "`{want}` not in `{e}`");
        assert_eq!(kb.len().unwrap(), 1, "{ext}: the store changed");
    }
}

#[test]
fn points_csv_over_10_million_rows_is_refused_at_the_first_row_too_many() {
    let max = howmodels_io::points::MAX_POINTS;
    assert_eq!(max, 10_000_000);
    let rows = |n: usize| "0.5\n".repeat(n);
    let (values, dim) = howmodels_io::points::parse_points(&rows(max), "max.csv").unwrap();
    assert_eq!((values.len(), dim), (max, 1));
    let e = howmodels_io::points::parse_points(&rows(max + 1), "over.csv").unwrap_err();
    assert!(matches!(&e, Error::Parse { file, line, .. } if file == "over.csv" && *line == max + 1), "{e:?}");
    assert!(e.to_string().contains("more than 10000000 points (the limit)"), "{e}");
}

/// A DOCTYPE whose entities stay under 64 KiB each but whose document expands past 512 MiB.
#[test]
fn rdfxml_expanding_past_512_mib_is_refused_naming_the_file() {
    assert_eq!(howmodels_kb::rdfxml::MAX_EXPANDED_BYTES, 512 << 20);
    let entity = "x".repeat(60_000);
    let refs = (512 << 20) / entity.len() + 10;
    let doc = format!(
        "<?xml version='1.0'?>\n<!DOCTYPE rdf:RDF [\n<!ENTITY big '{entity}'>\n]>\n<rdf:RDF xmlns:rdf=\"http://www.w3.org/1999/02/22-rdf-syntax-ns#\" xmlns:ex=\"http://a.org/\">\n<rdf:Description rdf:about=\"http://a.org/x\"><ex:p>{}</ex:p></rdf:Description>\n</rdf:RDF>\n",
        "&big;".repeat(refs)
    );
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("wide.rdf");
    std::fs::write(&f, &doc).unwrap();
    let kb = Kb::memory().unwrap();
    let e = err_text(kb.load(&f));
    assert!(e.contains("wide.rdf:") && e.contains("the document expands to more than 536870912 bytes"), "{e}");
    assert_eq!(kb.len().unwrap(), 0);
    // the same entity used a few times is fine
    let ok = doc.replace(&"&big;".repeat(refs), &"&big;".repeat(3));
    std::fs::write(&f, ok).unwrap();
    assert_eq!(kb.load(&f).unwrap(), 1);
}

/// Runs the CLI with its stdout a pipe whose reading end is already closed.
fn with_closed_stdout(args: &[&str]) -> (Option<i32>, String) {
    let (reader, writer) = std::io::pipe().unwrap();
    drop(reader);
    let out = Command::new(env!("CARGO_BIN_EXE_howmodels"))
        .args(args)
        .env("HOWMODELS_LOG", "error")
        .stdin(Stdio::null())
        .stdout(writer)
        .stderr(Stdio::piped())
        .output()
        .unwrap();
    (out.status.code(), String::from_utf8_lossy(&out.stderr).into_owned())
}

#[test]
fn a_closed_output_pipe_is_not_an_error() {
    let dir = tempfile::tempdir().unwrap();
    let p = |name: &str| dir.path().join(name).display().to_string();
    let (segs, _) = howmodels_core::eval::families::families(&howmodels_core::eval::families::ALL, 20, 0, 3);
    howmodels_io::segments::write_segments(Path::new(&p("s.jsonl")), &segs).unwrap();
    let points: String = (0..200).map(|i| format!("{},{}\n", (i % 2) * 10 + i % 7, (i * 13) % 11)).collect();
    std::fs::write(p("p.csv"), points).unwrap();
    let runs: Vec<Vec<String>> = vec![
        vec!["cluster".into(), p("s.jsonl"), "--out".into(), p("m.json")],
        vec!["classify".into(), p("m.json"), p("s.jsonl")],
        vec!["hopkins".into(), p("p.csv")],
        vec!["steps".into(), p("s.jsonl"), "--out".into(), p("s.npy")],
        vec![
            "families".into(),
            "--per-family".into(),
            "5".into(),
            "--out".into(),
            p("f.jsonl"),
            "--labels".into(),
            p("f.csv"),
        ],
        vec![
            "synth".into(),
            "--out".into(),
            p("synth"),
            "--episodes".into(),
            "2".into(),
            "--subjects".into(),
            "2".into(),
        ],
        vec![
            "experiment".into(),
            "--out".into(),
            p("exp"),
            "--episodes".into(),
            "4".into(),
            "--subjects".into(),
            "2".into(),
            "--no-plots".into(),
        ],
        vec!["--help".into()],
    ];
    for args in runs {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let (code, stderr) = with_closed_stdout(&args);
        assert_eq!(code, Some(0), "{args:?}: {stderr}");
        assert!(!stderr.contains("panicked") && !stderr.contains("error"), "{args:?}: {stderr}");
    }
    assert!(
        dir.path().join("m.json").is_file() && dir.path().join("exp/models").is_dir(),
        "the work was done before the output"
    );
}
