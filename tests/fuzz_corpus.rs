//! Replays the fuzzers' corpus (`fuzz/corpus/<target>/`, minimized and committed), the inputs of
//! fixed fuzzer crashes (`fuzz/regressions/<target>/`, committed) and any crash artifacts of a
//! local fuzz run (`fuzz/artifacts/<target>/`, not committed) through the fuzz targets' own
//! entry points (`fuzz/entries.rs`): no input may panic, and every input either
//! parses or is rejected with an error naming its place (file and line, or the field / term;
//! the entry points assert it). `fuzz/run.sh` refreshes the corpus.

use std::path::{Path, PathBuf};

mod common;

#[path = "../fuzz/entries.rs"]
mod entries;

use entries::{Outcome, TARGETS};

fn fuzz_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz")
}

/// The files of `dir`, sorted (none when it does not exist).
fn files(dir: &Path) -> Vec<PathBuf> {
    let Ok(rd) = std::fs::read_dir(dir) else { return Vec::new() };
    let mut v: Vec<PathBuf> = rd.map(|e| e.unwrap().path()).filter(|p| p.is_file()).collect();
    v.sort();
    v
}

/// Replays every file of `sub/<target>` for every target; returns (target, parsed, rejected,
/// skipped) counts.
fn replay(sub: &str) -> Vec<(&'static str, usize, usize, usize)> {
    let mut out = Vec::new();
    for (target, entry) in TARGETS {
        let (mut parsed, mut rejected, mut skipped) = (0, 0, 0);
        for f in files(&fuzz_dir().join(sub).join(target)) {
            let data = std::fs::read(&f).unwrap();
            let r = std::panic::catch_unwind(|| entry(&data));
            match r {
                Ok(Outcome::Parsed) => parsed += 1,
                Ok(Outcome::Rejected(msg)) => {
                    assert!(!msg.is_empty(), "{}: empty error", f.display());
                    rejected += 1
                }
                Ok(Outcome::Skipped) => skipped += 1,
                Err(_) => panic!(
                    "{target}: {} panics (replay: cd fuzz && RUSTC_BOOTSTRAP=1 cargo fuzz run {target} {})",
                    f.display(),
                    f.display()
                ),
            }
        }
        out.push((target, parsed, rejected, skipped));
    }
    out
}

#[test]
fn corpus_replays_without_panics_and_with_located_errors() {
    let counts = replay("corpus");
    for (target, parsed, rejected, skipped) in &counts {
        eprintln!("fuzz/corpus/{target}: {parsed} parsed, {rejected} rejected, {skipped} not UTF-8");
        assert!(parsed + rejected > 0, "fuzz/corpus/{target} is empty or missing (run fuzz/run.sh)");
    }
    // The corpus holds accepted inputs too (else the targets' invariants on accepted input
    // would go untested here): fuzz/seeds has a valid input for every target.
    for (target, parsed, ..) in &counts {
        assert!(*parsed > 0, "fuzz/corpus/{target} has no accepted input");
    }
}

#[test]
fn fixed_crashes_replay_without_panics() {
    let counts = replay("regressions");
    let total: usize = counts.iter().map(|c| c.1 + c.2 + c.3).sum();
    assert!(total > 0, "fuzz/regressions is empty");
}

/// Crash artifacts of a local fuzz run (`fuzz/artifacts/<target>/`, not committed) replay
/// without a panic, with located errors, and each is kept byte for byte in
/// `fuzz/regressions/<target>/`: a crash found by `fuzz/run.sh` fails `make test` (in CI too,
/// which runs in the checkout it is given) until it is fixed and committed as a regression.
/// Without artifacts there is nothing to check, and the summary lists it as a skip.
#[test]
fn local_crash_artifacts_are_fixed_and_kept_as_regressions() {
    let mut found = 0;
    for (target, parsed, rejected, skipped) in replay("artifacts") {
        found += parsed + rejected + skipped;
        let kept: Vec<Vec<u8>> =
            files(&fuzz_dir().join("regressions").join(target)).iter().map(|f| std::fs::read(f).unwrap()).collect();
        for f in files(&fuzz_dir().join("artifacts").join(target)) {
            let data = std::fs::read(&f).unwrap();
            assert!(
                kept.contains(&data),
                "{} is not kept in fuzz/regressions/{target}/ (copy it there and commit it)",
                f.display()
            );
        }
    }
    if found == 0 {
        common::skip("no local crash artifacts in fuzz/artifacts/ to replay");
    }
}

#[test]
fn the_tum_entry_splits_the_three_files() {
    let dir = fuzz_dir().join("seeds/tum/valid_episode");
    let read = |f: &str| std::fs::read_to_string(dir.join(f)).unwrap();
    let (p, l, o) = (read("poses.csv"), read("labels.csv"), read("objects.csv"));
    assert!(matches!(entries::tum(&entries::tum_input(&p, &l, &o)), Outcome::Parsed));
    // A fault in each part is reported in that part's file, at its line.
    let bad_p = p.replacen("0.040000", "0.04x", 1);
    let bad_l = l.replacen("TakingSomeThing", "Taking", 1);
    let bad_o = o.replacen("107,Plate,", "107,Pla te,", 1);
    for (input, want) in [
        (entries::tum_input(&bad_p, &l, &o), "ep/poses.csv:3: column time"),
        (entries::tum_input(&p, &bad_l, &o), "ep/labels.csv:7: column lefthand: unknown label `Taking`"),
        (entries::tum_input(&p, &l, &bad_o), "ep/objects.csv:9: column lefthand"),
        (p.clone().into_bytes(), "ep/labels.csv:1: empty file"),
    ] {
        match entries::tum(&input) {
            Outcome::Rejected(m) => assert!(m.contains(want), "`{want}` not in `{m}`"),
            other => panic!("{want}: {other:?}"),
        }
    }
}
