//! Fixtures shared by the GrAM and OWL tests: hand-built training tables (Table I) and small
//! cluster models whose leaves are all the OWL needs.
#![allow(dead_code)]

use howmodels_core::cluster::{ClusterModel, ClusterParams, Node, MODEL_VERSION};
use howmodels_core::gram::Instance;
use howmodels_core::Preprocess;

pub const OBJ: &str = "objectActedOn";
pub const HAND: &str = "bodyPartsUsed";

/// `n` instances with the values `pairs` in `cluster`; ids `r0`, `r1`, ... in push order.
pub fn push(out: &mut Vec<Instance>, pairs: &[(&str, &str)], cluster: usize, n: usize) {
    for _ in 0..n {
        let values = pairs.iter().map(|(k, v)| (k.to_string(), v.to_string())).collect();
        out.push(Instance { id: format!("r{}", out.len()), values, cluster, outlier: false });
    }
}

/// Table I of the paper, with 3 to 6 instances per combination.
pub fn table_i() -> Vec<Instance> {
    let rows = [
        ("PlaceMat", 3, 3),
        ("Cup", 4, 4),
        ("DinnerPlate", 4, 4),
        ("Napkin", 3, 3),
        ("SilverwarePiece", 2, 5),
        ("Drawer", 3, 3),
        ("Cupboard", 1, 1),
    ];
    let mut out = Vec::new();
    for (k, (obj, left, right)) in rows.iter().enumerate() {
        push(&mut out, &[(OBJ, obj), (HAND, "LeftHand")], *left, 3 + k % 4);
        push(&mut out, &[(OBJ, obj), (HAND, "RightHand")], *right, 3 + (k + 2) % 4);
    }
    out
}

/// A leaf with cluster id `k` and a two-component centroid that differs per `k`.
pub fn leaf(k: usize) -> Node {
    let f = k as f64;
    Node {
        size: 10,
        cohesion: 0.1,
        cohesion_error: 0.0,
        hopkins: vec![0.5, 0.5],
        centroid_steps: vec![[f, 0.5, 0.0], [0.25, -f, 1.0]],
        centroid_points: vec![[-f - 0.25, f - 0.5, -1.0], [-0.25, f, -1.0], [0.0, 0.0, 0.0]],
        outliers: vec![],
        dims: vec![],
        split_test: None,
        cluster_id: Some(k),
        children: None,
    }
}

/// An inner node over `a` and `b`.
pub fn inner(a: Node, b: Node) -> Node {
    Node { cluster_id: None, dims: vec![0], children: Some(Box::new([a, b])), ..leaf(0) }
}

/// A cluster model with leaves 1..=n (the tree's shape does not matter for the OWL).
pub fn clusters(n: usize) -> ClusterModel {
    let mut root = leaf(1);
    for k in 2..=n {
        root = inner(root, leaf(k));
    }
    ClusterModel {
        version: MODEL_VERSION,
        action: Some("Reaching".into()),
        preprocess: Preprocess::default(),
        params: ClusterParams::default(),
        components: 2,
        n_clusters: n,
        root,
    }
}

/// True when the tests run in CI (`CI` set and not `0`/`false`), where a missing prerequisite
/// is a failure, not a skip.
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

pub fn in_ci() -> bool {
    std::env::var("CI").is_ok_and(|v| !v.is_empty() && v != "0" && v != "false")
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
