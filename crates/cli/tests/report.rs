//! The report a user opens, checked in a real browser: `howmodels experiment` writes
//! `index.html` (the simulated kitchen, as `make demo` does, and the real recordings of
//! `../shared/data/ue_adl`), and `tests/browser/check_report.py` opens it in headless Chromium
//! (Debian's `chromium`, driven by Playwright for Python): every image loads, no horizontal
//! scroll at a 1,600 px wide viewport, every text of the tree figure at least 9 px high as
//! rendered, no console error, nothing requested from the network. A screenshot of each page is kept as a test artifact in
//! `test-artifacts/` beside the build's `release/` directory (the path is printed).
//!
//! Chromium or the browser venv (`scripts/setup-test.sh` installs both) missing: a failure in
//! CI (`CI=true`), else a skip listed in `make test`'s summary.

#[path = "../../../tests/common/mod.rs"]
mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

/// The browser venv's python, when it and chromium are there.
fn browser() -> Option<PathBuf> {
    let home = std::env::var_os("HOME").map(PathBuf::from).unwrap_or_default();
    let venv = std::env::var_os("HOWMODELS_BROWSER_VENV")
        .map(PathBuf::from)
        .unwrap_or_else(|| home.join(".cache/howmodels/browser-venv"));
    let python = venv.join("bin/python");
    let chromium =
        std::env::var_os("HOWMODELS_CHROMIUM").map(PathBuf::from).unwrap_or_else(|| PathBuf::from("/usr/bin/chromium"));
    if !chromium.is_file() {
        common::missing_prerequisite(&format!(
            "no chromium at {} (scripts/setup-test.sh installs it)",
            chromium.display()
        ));
        return None;
    }
    if !python.is_file() {
        common::missing_prerequisite(&format!(
            "no browser venv at {} (scripts/setup-test.sh installs Playwright for Python there)",
            venv.display()
        ));
        return None;
    }
    Some(python)
}

/// Where the screenshots are kept: `test-artifacts/` beside the build's `release/`.
fn artifacts() -> PathBuf {
    let exe = PathBuf::from(env!("CARGO_BIN_EXE_howmodels"));
    exe.parent().and_then(Path::parent).map(|t| t.join("test-artifacts")).unwrap_or_else(|| PathBuf::from("."))
}

fn run_experiment(args: &[&std::ffi::OsStr]) {
    let o = Command::new(env!("CARGO_BIN_EXE_howmodels")).arg("experiment").args(args).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

/// Runs the browser check on `index` and asserts that every check ran and passed.
fn check_in_browser(python: &Path, index: &Path, shot: &str) {
    let script = common::repo_root().join("tests/browser/check_report.py");
    let png = artifacts().join(shot);
    let o = Command::new(python).arg(&script).arg(index).arg("--screenshot").arg(&png).output().expect("python runs");
    let stdout = String::from_utf8_lossy(&o.stdout);
    let stderr = String::from_utf8_lossy(&o.stderr);
    if o.status.code() == Some(3) {
        common::missing_prerequisite(stderr.trim());
        return;
    }
    println!("{stdout}");
    assert!(o.status.success(), "the report fails in the browser ({:?}):\n{stdout}\n{stderr}", o.status.code());
    for check in [
        "ok   every image loads",
        "ok   no horizontal scroll in the page at 1600 px",
        "ok   the page shows the tree figure",
        "every text at least 9 px high as rendered",
        "no text leaves the figure",
        "ok   the console shows no error",
        "ok   the page needs no network",
        "all checks passed",
    ] {
        assert!(stdout.contains(check), "`{check}` missing:\n{stdout}");
    }
    assert!(!stdout.contains("FAIL"), "{stdout}");
    assert!(png.is_file(), "no screenshot at {}", png.display());
    println!("screenshot kept: {}", png.display());
}

#[test]
fn the_demo_report_reads_in_a_browser() {
    let Some(python) = browser() else { return };
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("out");
    run_experiment(&[std::ffi::OsStr::new("--out"), out.as_os_str()]);
    check_in_browser(&python, &out.join("index.html"), "report-demo.png");
}

#[test]
fn the_mocap_report_reads_in_a_browser() {
    let Some(python) = browser() else { return };
    let Some(data) = common::ue_adl() else { return };
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("mocap");
    run_experiment(&["--mocap".as_ref(), data.as_os_str(), "--no-lopo".as_ref(), "--out".as_ref(), out.as_os_str()]);
    check_in_browser(&python, &out.join("index.html"), "report-mocap.png");
}
