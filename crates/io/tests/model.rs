//! The cluster model's JSON with and without the clusters' movement primitives: a model file
//! written before them (by `howmodels cluster` of main at commit cc59508) still reads, a model with
//! them reads back equal, and inconsistent primitives are refused naming the file.

use std::path::Path;

use howmodels_core::cluster::cluster_traj;
use howmodels_core::eval::families::{families, ALL};
use howmodels_core::{ClusterParams, Preprocess};
use howmodels_io::model::{cluster_model_from_json, cluster_model_to_json, read_cluster_model};

fn fixture() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/model_before_promps.json")
}

#[test]
fn a_model_file_from_before_the_primitives_still_reads() {
    let m = read_cluster_model(&fixture()).unwrap();
    assert!(m.promps.is_empty());
    assert!(m.n_clusters >= 2, "{} clusters", m.n_clusters);
    // Written again, it has no primitives either and reads back equal.
    let text = cluster_model_to_json(&m);
    assert!(!text.contains("\"promps\""));
    assert_eq!(cluster_model_from_json(&text, "again.json").unwrap(), m);
}

#[test]
fn a_model_with_primitives_reads_back_equal() {
    let (segs, _) = families(&ALL, 12, 0, 4);
    let m = cluster_traj(&segs, &ClusterParams::default(), &Preprocess::default()).unwrap().model;
    assert_eq!(m.promps.len(), m.n_clusters);
    let text = cluster_model_to_json(&m);
    assert!(text.contains("\"promps\""));
    let back = cluster_model_from_json(&text, "m.json").unwrap();
    assert_eq!(back, m);
    // Byte-identical when written again.
    assert_eq!(cluster_model_to_json(&back), text);
}

#[test]
fn inconsistent_primitives_are_refused_naming_the_file() {
    let (segs, _) = families(&ALL, 12, 0, 4);
    let m = cluster_traj(&segs, &ClusterParams::default(), &Preprocess::default()).unwrap().model;
    let mut fewer = m.clone();
    fewer.promps.pop();
    let e = cluster_model_from_json(&cluster_model_to_json(&fewer), "fewer.json").unwrap_err().to_string();
    assert!(
        e.contains("fewer.json")
            && e.contains(&format!("{} primitives for {} clusters", m.n_clusters - 1, m.n_clusters)),
        "{e}"
    );
    let mut short = m.clone();
    short.promps[0].mean.pop();
    let e = cluster_model_from_json(&cluster_model_to_json(&short), "short.json").unwrap_err().to_string();
    assert!(e.contains("short.json") && e.contains("the primitive of cluster 1: 44 mean weights, expected 45"), "{e}");
    let mut indefinite = m.clone();
    indefinite.promps[1].cov[0] = -1.0;
    let e = cluster_model_from_json(&cluster_model_to_json(&indefinite), "indef.json").unwrap_err().to_string();
    assert!(e.contains("cluster 2: the weights' covariance is not positive definite"), "{e}");
}

/// A loaded model's parameters pass the checks the builder and the learner make: a model file
/// edited to a parameter out of range is refused, naming the file and the parameter.
#[test]
fn a_model_file_with_a_parameter_out_of_range_is_refused() {
    let (segs, _) = families(&ALL, 12, 0, 4);
    let m = cluster_traj(&segs, &ClusterParams::default(), &Preprocess::default()).unwrap().model;
    let text = cluster_model_to_json(&m);
    let dims = "\"dims\": 5";
    assert!(text.contains(dims), "the model's JSON names its dims: {text:.400}");
    let e = cluster_model_from_json(&text.replacen(dims, "\"dims\": 0", 1), "dims.json").unwrap_err().to_string();
    assert!(e.contains("dims.json") && e.contains("invalid parameter dims"), "{e}");

    use howmodels_core::gram::{self, Instance, LearnParams, Spec};
    use howmodels_io::model::{action_model_from_json, action_model_to_json};
    let spec = Spec::new("m", "Reaching", &["objectActedOn"]);
    let inst: Vec<Instance> = (0..8)
        .map(|i| Instance {
            id: format!("s{i}"),
            values: [("objectActedOn".to_string(), if i % 2 == 0 { "Cup" } else { "Plate" }.to_string())].into(),
            cluster: 1 + i % 2,
            outlier: false,
        })
        .collect();
    let am = gram::learn(&inst, &spec, &LearnParams::default()).unwrap();
    let text = action_model_to_json(&am);
    let cf = "\"confidence_factor\": 0.25";
    assert!(text.contains(cf), "the action model's JSON names its confidence factor: {text:.400}");
    let e =
        action_model_from_json(&text.replacen(cf, "\"confidence_factor\": 0.9", 1), "am.json").unwrap_err().to_string();
    assert!(e.contains("am.json") && e.contains("confidence_factor"), "{e}");
}
