//! What a test needs beyond the code, shared by the tests of every crate (this file is
//! included by path, alone where a crate's tests do not depend on `howmodels-core`, e.g.
//! `crates/sparql/tests/common`): where the repository and `../shared` are, whether the run is
//! in CI, and how a test says that a prerequisite is missing.
#![allow(dead_code)]

/// The repository's root (the workspace), from the root package's tests and from a crate's
/// (`crates/NAME`, which include this file by path).
pub fn repo_root() -> std::path::PathBuf {
    let m = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    if m.join("crates").is_dir() {
        m.to_path_buf()
    } else {
        m.join("../..")
    }
}

/// True when the tests run in CI, where a missing prerequisite is a failure, not a skip: `CI`
/// set to anything but empty, `false` or `0` (case-insensitive). The one CI check of the
/// project's tests: `prolog/tests/prereq.pl` and `scripts/test.sh` read `CI` the same way.
pub fn in_ci() -> bool {
    std::env::var("CI").is_ok_and(|v| !matches!(v.to_ascii_lowercase().as_str(), "" | "false" | "0"))
}

/// A prerequisite of the calling test is missing (`what` says which and why): in CI the test
/// fails with that message; elsewhere it prints `SKIP: <test>: <what>` and appends the line to
/// `$HOWMODELS_SKIP_LOG` (which `scripts/test.sh` collects into `make test`'s summary). The
/// caller returns after it.
pub fn missing_prerequisite(what: &str) {
    let test = std::thread::current().name().unwrap_or("?").to_string();
    assert!(!in_ci(), "CI: a prerequisite of {test} is missing: {what}");
    skip(what);
}

/// Prints `SKIP: <test>: <what>` and appends it to `$HOWMODELS_SKIP_LOG` (for the summary of
/// `make test`), in CI too: for a check with nothing to do, not a missing prerequisite.
pub fn skip(what: &str) {
    let test = std::thread::current().name().unwrap_or("?").to_string();
    let line = format!("SKIP: {test}: {what}");
    eprintln!("{line}");
    if let Some(log) = std::env::var_os("HOWMODELS_SKIP_LOG") {
        use std::io::Write;
        if let Ok(mut f) = std::fs::OpenOptions::new().create(true).append(true).open(log) {
            let _ = writeln!(f, "{line}");
        }
    }
}

/// The KnowRob ontology, read from `../shared/ontologies/knowrob.owl` beside the repository
/// (override with `HOWMODELS_KNOWROB`); `None` (after [`missing_prerequisite`]) when it is not
/// readable.
pub fn knowrob() -> Option<std::path::PathBuf> {
    let p = std::env::var_os("HOWMODELS_KNOWROB")
        .map(std::path::PathBuf::from)
        .unwrap_or_else(|| repo_root().join("../shared/ontologies/knowrob.owl"));
    if std::fs::File::open(&p).is_ok() {
        Some(p)
    } else {
        missing_prerequisite(&format!("cannot read the KnowRob ontology {}", p.display()));
        None
    }
}

/// The shared UE_ADL Vicon recordings, `../shared/data/ue_adl/` beside the repository; `None`
/// (after [`missing_prerequisite`]) when they are not there.
pub fn ue_adl() -> Option<std::path::PathBuf> {
    let p = repo_root().join("../shared/data/ue_adl");
    if p.join("ADL001").is_dir() {
        Some(p)
    } else {
        missing_prerequisite(&format!("the shared UE_ADL recordings are not at {}", p.display()));
        None
    }
}

/// Whether `tool` is an executable file on the PATH.
pub fn on_path(tool: &str) -> bool {
    std::env::var_os("PATH").is_some_and(|p| std::env::split_paths(&p).any(|d| d.join(tool).is_file()))
}
