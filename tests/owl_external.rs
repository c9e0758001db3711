//! The learned OWL checked by tools other than our own parser: rdflib, SWI-Prolog semweb,
//! owlready2 + HermiT with KnowRob (see `tests/owl_external/check.py`).
//!
//! Runs `tests/owl_external/run.sh` with this build's `howmodels` binary when
//! `HOWMODELS_OWL_EXTERNAL=1`, or when `python3` and `java` are on the PATH (unless
//! `HOWMODELS_OWL_EXTERNAL=0`); otherwise prints a skip note. Forced runs fail on missing
//! prerequisites (run.sh exit status 3), automatic ones skip.

mod common;

use std::path::Path;
use std::process::Command;

use howmodels::gram::{self, Instance, LearnParams, Spec};
use howmodels::kb::owl as hmowl;
use common::clusters;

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
    std::fs::write(models.join(format!("{}.clusters.json", s.name)), cm.to_json()).unwrap();
    std::fs::write(models.join(format!("{}.rules.json", s.name)), model.to_json()).unwrap();
    std::fs::write(owl.join(format!("{}.owl", s.name)), hmowl::to_rdf_xml(&triples).unwrap()).unwrap();
    std::fs::write(owl.join(format!("{}.ttl", s.name)), hmowl::to_turtle(&triples).unwrap()).unwrap();
    std::fs::write(owl.join(format!("{}.count", s.name)), triples.len().to_string()).unwrap();
}

fn on_path(tool: &str) -> bool {
    std::env::var_os("PATH").is_some_and(|p| std::env::split_paths(&p).any(|d| d.join(tool).is_file()))
}

#[test]
fn learned_owl_loads_and_classifies_in_external_tools() {
    let forced = match std::env::var("HOWMODELS_OWL_EXTERNAL").as_deref() {
        Ok("1") => true,
        Ok("0") => {
            eprintln!("skip: HOWMODELS_OWL_EXTERNAL=0");
            return;
        }
        _ => false,
    };
    if !forced && (!on_path("python3") || !on_path("java")) {
        eprintln!("skip: python3 or java is not on the PATH (set HOWMODELS_OWL_EXTERNAL=1 to force)");
        return;
    }
    let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/owl_external/run.sh");
    let tmp = tempfile::tempdir().unwrap();
    write_unknown_and_literal_model(tmp.path());
    let out = Command::new("bash").arg(&script).arg(env!("CARGO_BIN_EXE_howmodels")).arg(tmp.path()).output().expect("bash runs");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    if out.status.code() == Some(3) && !forced {
        eprintln!("skip: {}", stderr.trim());
        return;
    }
    assert!(out.status.success(), "run.sh failed ({:?}):\n{stdout}\n{stderr}", out.status.code());
    assert!(stdout.contains("all checks passed") && !stdout.contains("FAIL"), "{stdout}\n{stderr}");
    // The checks that matter ran (not skipped): HermiT's consistency and classification.
    assert!(stdout.contains("ok   HermiT: KnowRob + 3 learned model(s)"), "{stdout}");
    assert!(stdout.contains("ok   unknownLiteralModel: the writer reported"), "{stdout}");
    assert!(stdout.lines().filter(|l| l.starts_with("ok   unknownLiteralModel: a new Reaching with")).count() >= 4, "{stdout}");
    assert!(stdout.lines().filter(|l| l.starts_with("ok   reachTrajModel: a new Reaching with")).count() >= 2, "{stdout}");
    println!("{stdout}");
}
