//! The learned OWL checked by tools other than our own parser: rdflib, SWI-Prolog semweb,
//! owlready2 + HermiT with KnowRob (see `tests/owl_external/check.py`).
//!
//! Runs `tests/owl_external/run.sh` with this build's `howmodels` binary. Its prerequisites
//! (python3, java, javac, swipl, the KnowRob ontology, the venv that `scripts/setup-test.sh`
//! builds) missing: a failure in CI (`CI=true`) or with `HOWMODELS_OWL_EXTERNAL=1`, else a
//! skip listed in `make test`'s summary; `HOWMODELS_OWL_EXTERNAL=0` skips it outside CI.

#[path = "../../../tests/common/mod.rs"]
mod common;

use std::path::Path;
use std::process::Command;

use common::clusters;
use howmodels_core::gram::{self, Instance, LearnParams, Spec};
use howmodels_kb::owl as hmowl;

/// Writes, in the experiment's layout under `dir` (models/NAME.{clusters,rules}.json,
/// owl/NAME.{owl,ttl,count}), a model that the simulated kitchen does not produce: `unknown`
/// values (`≤0 p`) and literal values (a datatype property, `p ∋ "v"`).
fn write_unknown_and_literal_model(dir: &Path) {
    let s = Spec::new("unknownLiteralModel", "Reaching", &["objectActedOn", "graspHeight"]);
    let mut data = Vec::new();
    for (pairs, cluster) in [
        (&[("objectActedOn", "Cup"), ("graspHeight", "0.8")][..], 1),
        (&[("objectActedOn", "Cup"), ("graspHeight", "1.5")][..], 2),
        (&[("graspHeight", "1.5")][..], 3),
        (&[("objectActedOn", "DinnerPlate")][..], 1),
    ] {
        for _ in 0..5 {
            let values = pairs.iter().map(|(k, v)| (k.to_string(), v.to_string())).collect();
            data.push(Instance { id: format!("r{}", data.len()), values, cluster, outlier: false });
        }
    }
    let model = gram::learn(&data, &s, &LearnParams::default()).unwrap();
    let cm = clusters(3);
    let triples = hmowl::model_triples(&s, &model, &cm);
    let (models, owl) = (dir.join("models"), dir.join("owl"));
    std::fs::create_dir_all(&models).unwrap();
    std::fs::create_dir_all(&owl).unwrap();
    std::fs::write(models.join(format!("{}.clusters.json", s.name)), howmodels_io::model::cluster_model_to_json(&cm))
        .unwrap();
    std::fs::write(models.join(format!("{}.rules.json", s.name)), howmodels_io::model::action_model_to_json(&model))
        .unwrap();
    std::fs::write(owl.join(format!("{}.owl", s.name)), hmowl::to_rdf_xml(&triples).unwrap()).unwrap();
    std::fs::write(owl.join(format!("{}.ttl", s.name)), hmowl::to_turtle(&triples).unwrap()).unwrap();
    std::fs::write(owl.join(format!("{}.count", s.name)), triples.len().to_string()).unwrap();
}

#[test]
fn learned_owl_loads_and_classifies_in_external_tools() {
    // Off only when asked; in CI (or with HOWMODELS_OWL_EXTERNAL=1) a missing prerequisite is
    // a failure, elsewhere a skip that `make test`'s summary lists.
    let forced = std::env::var("HOWMODELS_OWL_EXTERNAL").as_deref() == Ok("1");
    if std::env::var("HOWMODELS_OWL_EXTERNAL").as_deref() == Ok("0") && !common::in_ci() {
        common::missing_prerequisite("HOWMODELS_OWL_EXTERNAL=0");
        return;
    }
    let missing = |what: &str| {
        assert!(!forced, "HOWMODELS_OWL_EXTERNAL=1: {what}");
        common::missing_prerequisite(what);
    };
    for tool in ["python3", "java", "javac", "swipl"] {
        if !common::on_path(tool) {
            return missing(&format!("{tool} is not on the PATH (scripts/setup-test.sh installs it)"));
        }
    }
    let Some(knowrob) = common::knowrob() else { return };
    let script = common::repo_root().join("tests/owl_external/run.sh");
    let tmp = tempfile::tempdir().unwrap();
    write_unknown_and_literal_model(tmp.path());
    let out = Command::new("bash")
        .arg(&script)
        .arg(env!("CARGO_BIN_EXE_howmodels"))
        .arg(tmp.path())
        .env("HOWMODELS_KNOWROB", &knowrob)
        .output()
        .expect("bash runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    if out.status.code() == Some(3) {
        return missing(stderr.trim());
    }
    assert!(out.status.success(), "run.sh failed ({:?}):\n{stdout}\n{stderr}", out.status.code());
    assert!(
        stdout.contains("all checks passed") && !stdout.contains("FAIL") && !stdout.contains("skip"),
        "{stdout}\n{stderr}"
    );
    let ok = |prefix: &str| stdout.lines().filter(|l| l.starts_with(prefix)).count();
    // Every check ran, for the experiment's two models and the hand-made one: rdflib, SWI's
    // rdf_load/1, the OWL API's OWL 2 DL profile, HermiT's consistency and classification.
    for name in ["reachTrajModel", "lowerTrajModel", "unknownLiteralModel"] {
        assert_eq!(ok(&format!("ok   {name}: the Turtle and RDF/XML graphs are isomorphic")), 1, "{name}: {stdout}");
        assert_eq!(ok(&format!("ok   {name}: SWI-Prolog rdf_load/1 loads")), 1, "{name}: {stdout}");
        assert_eq!(ok(&format!("ok   OWL 2 DL profile (OWL API) of {name}.owl: ")), 1, "{name}: {stdout}");
    }
    assert!(stdout.contains("ok   HermiT: KnowRob + 3 learned model(s)"), "{stdout}");
    assert!(stdout.contains("ok   unknownLiteralModel: the writer reported"), "{stdout}");
    assert!(ok("ok   unknownLiteralModel: a new Reaching with") >= 4, "{stdout}");
    assert!(ok("ok   reachTrajModel: a new Reaching with") >= 2, "{stdout}");
    println!("{stdout}");
}
