//! A program outside the workspace (`examples/core-only`) that depends on `howmodels-core`
//! alone builds and clusters trajectories through the checked parameters: the core needs no
//! file format, RDF store or Prolog.

use std::path::Path;
use std::process::Command;

#[test]
fn a_program_depending_on_the_core_alone_clusters_trajectories() {
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/core-only/Cargo.toml");
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    // Its own target dir beside the workspace's: its dependency graph is the core's alone.
    let target = std::env::var("CARGO_TARGET_DIR")
        .map(|t| format!("{t}-core-only"))
        .unwrap_or_else(|_| "target/core-only".into());
    let tree = Command::new(&cargo)
        .args(["tree", "--offline", "--edges", "normal", "--prefix", "none", "--manifest-path"])
        .arg(&manifest)
        .output()
        .expect("cargo runs");
    assert!(tree.status.success(), "cargo tree: {}", String::from_utf8_lossy(&tree.stderr));
    let deps = String::from_utf8_lossy(&tree.stdout);
    for heavy in ["oxigraph", "swipl", "clap", "plotters", "csv", "c3dio", "indicatif", "howmodels-io", "howmodels-kb"]
    {
        assert!(!deps.lines().any(|l| l.starts_with(&format!("{heavy} "))), "the core pulls in {heavy}:\n{deps}");
    }
    let out = Command::new(&cargo)
        .args(["run", "--release", "--offline", "--quiet", "--manifest-path"])
        .arg(&manifest)
        .env("CARGO_TARGET_DIR", &target)
        .args(["--", "3"])
        .output()
        .expect("cargo runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "core-only failed: {}{stdout}", String::from_utf8_lossy(&out.stderr));
    let first = stdout.lines().next().unwrap_or_default();
    assert!(first.starts_with("200 trajectories, 4 clusters"), "{stdout}");
    let ari: f64 = first.rsplit(' ').next().and_then(|a| a.parse().ok()).expect("an ARI");
    assert!(ari > 0.9, "{stdout}");
    assert!(stdout.contains("refused: invalid parameter threshold"), "{stdout}");
}
