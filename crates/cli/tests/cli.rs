//! The command line as a user runs it: outputs, files and exit codes.

use std::path::Path;
use std::process::Command;

use howmodels_core::eval::adjusted_rand_index;
use howmodels_core::eval::families::{families, Family, ALL};

fn howmodels(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_howmodels")).args(args).env("HOWMODELS_LOG", "error").output().unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into(),
        String::from_utf8_lossy(&out.stderr).into(),
    )
}

/// Writes `n` segments of each family (one glitched); returns their families in file order.
fn write_segments(path: &Path, n: usize, seed: u64) -> Vec<Family> {
    let (segs, labels) = families(&ALL, n, 1, seed);
    howmodels_io::segments::write_segments(path, &segs).unwrap();
    labels
}

/// The `cluster` column of an assignments CSV (`id,cluster,outlier`), in row order.
fn clusters_of(csv: &str) -> Vec<usize> {
    csv.lines().skip(1).map(|l| l.split(',').nth(1).unwrap().parse().unwrap()).collect()
}

/// `cluster` finds the four families (ARI >= 0.9 against the labels) and writes one row per
/// segment; `classify` puts every new segment into the cluster its family got in training.
#[test]
fn cluster_then_classify() {
    let dir = tempfile::tempdir().unwrap();
    let (train, test) = (dir.path().join("train.jsonl"), dir.path().join("test.jsonl"));
    let train_labels = write_segments(&train, 30, 1);
    let test_labels = write_segments(&test, 5, 2);
    let (model, asg, cls) = (dir.path().join("m.json"), dir.path().join("a.csv"), dir.path().join("c.csv"));
    let p = |x: &Path| x.to_str().unwrap().to_string();
    let (code, out, err) =
        howmodels(&["cluster", &p(&train), "--out", &p(&model), "--assignments", &p(&asg), "--seed", "3"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("4 clusters"), "{out}");
    let csv = std::fs::read_to_string(&asg).unwrap();
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some("id,cluster,outlier"));
    assert_eq!(lines.count(), 120);
    let got = clusters_of(&csv);
    let ari = adjusted_rand_index(&got, &train_labels);
    assert!(ari >= 0.9, "ARI {ari} of the written assignments");
    // the training cluster of each family: its majority
    let family_cluster = |f: Family| {
        let mut counts = std::collections::BTreeMap::new();
        for (c, l) in got.iter().zip(&train_labels) {
            if *l == f {
                *counts.entry(*c).or_insert(0) += 1;
            }
        }
        counts.into_iter().max_by_key(|&(_, v)| v).unwrap().0
    };
    let (code, _, err) = howmodels(&["classify", &p(&model), &p(&test), "--assignments", &p(&cls)]);
    assert_eq!(code, 0, "{err}");
    let csv = std::fs::read_to_string(&cls).unwrap();
    assert_eq!(csv.lines().count(), 21);
    assert!(csv.lines().skip(1).all(|l| l.ends_with(",false")));
    let classified = clusters_of(&csv);
    for (i, (c, f)) in classified.iter().zip(&test_labels).enumerate() {
        assert_eq!(*c, family_cluster(*f), "test segment {i} ({f:?})");
    }
}

#[test]
fn hopkins_prints_the_index_last() {
    let dir = tempfile::tempdir().unwrap();
    let f = dir.path().join("p.csv");
    let mut s = String::from("x,y\n");
    for i in 0..200 {
        let c = if i % 2 == 0 { 0.0 } else { 10.0 };
        s.push_str(&format!("{},{}\n", c + (i as f64 * 0.37).sin() * 0.1, c + (i as f64 * 0.91).cos() * 0.1));
    }
    std::fs::write(&f, s).unwrap();
    let (code, out, err) = howmodels(&["hopkins", f.to_str().unwrap(), "--k", "5", "--seed", "1"]);
    assert_eq!(code, 0, "{err}");
    let h: f64 = out.lines().last().unwrap().parse().unwrap();
    assert!(h > 0.9, "{out}");
}

#[test]
fn bad_input_exits_2_naming_file_and_line() {
    let dir = tempfile::tempdir().unwrap();
    let p = |name: &str, text: &str| {
        let f = dir.path().join(name);
        std::fs::write(&f, text).unwrap();
        f.to_str().unwrap().to_string()
    };
    let ok = r#"{"id":"a","points":[[0,0,0],[1,0,0],[2,0,0],[3,1,0]]}"#;
    let cases: Vec<(Vec<String>, &str)> = vec![
        (
            vec!["cluster".into(), p("bad.jsonl", &format!("{ok}\n{{not json\n")), "--out".into(), "m.json".into()],
            "bad.jsonl:2",
        ),
        (
            vec![
                "cluster".into(),
                p("short.jsonl", r#"{"id":"a","points":[[0,0,0]]}"#),
                "--out".into(),
                "m.json".into(),
            ],
            "short.jsonl:1",
        ),
        (
            vec![
                "cluster".into(),
                p("nan.jsonl", r#"{"id":"a","points":[[0,0,0],[1,0,0],[2,0,0],[3,1,1e999]]}"#),
                "--out".into(),
                "m.json".into(),
            ],
            "nan.jsonl:1",
        ),
        (vec!["cluster".into(), p("empty.jsonl", ""), "--out".into(), "m.json".into()], "no segments"),
        (
            vec!["cluster".into(), p("one.jsonl", ok), "--out".into(), "m.json".into(), "--dims".into(), "0".into()],
            "dims",
        ),
        (vec!["hopkins".into(), p("w.csv", "1,2\n3,4,5\n")], "w.csv:2"),
        (vec!["hopkins".into(), p("k.csv", "1,2\n3,4\n5,6\n"), "--k".into(), "0".into()], "k"),
        (vec!["hopkins".into(), p("e.csv", "")], "no points"),
        (vec!["hopkins".into(), dir.path().join("missing.csv").to_str().unwrap().into()], "missing.csv"),
        (vec!["classify".into(), p("model.json", "{}"), p("x.jsonl", ok)], "model.json"),
    ];
    for (args, needle) in cases {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let (code, _, err) = howmodels(&args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: `{needle}` not in {err}");
        assert!(!err.contains("panicked"), "{err}");
    }
}

#[test]
fn help_lists_every_subcommand() {
    let (code, out, _) = howmodels(&["--help"]);
    assert_eq!(code, 0);
    for s in ["hopkins", "cluster", "classify"] {
        assert!(out.contains(s), "{out}");
    }
}

#[test]
fn a_step_vector_file_clusters_as_its_segments_do() {
    let dir = tempfile::tempdir().unwrap();
    let p = |x: &Path| x.to_str().unwrap().to_string();
    let (segs, npy, bad) = (dir.path().join("s.jsonl"), dir.path().join("s.npy"), dir.path().join("bad.npy"));
    write_segments(&segs, 40, 5);
    let (code, out, err) = howmodels(&["steps", &p(&segs), "--out", &p(&npy)]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("160 segments, 99 step vectors each"), "{out}");
    let cluster = |input: &Path, tag: &str| {
        let (model, asg) = (dir.path().join(format!("{tag}.json")), dir.path().join(format!("{tag}.csv")));
        let (code, out, err) = howmodels(&["cluster", &p(input), "--out", &p(&model), "--assignments", &p(&asg)]);
        assert_eq!(code, 0, "{err}");
        let clusters: Vec<String> = std::fs::read_to_string(&asg)
            .unwrap()
            .lines()
            .skip(1)
            .map(|l| l.split_once(',').unwrap().1.to_string())
            .collect();
        (out.lines().next().unwrap().split("; model").next().unwrap().to_string(), clusters)
    };
    let (a, b) = (cluster(&segs, "from-segments"), cluster(&npy, "from-steps"));
    assert_eq!(a, b);
    assert!(a.0.contains("4 clusters"), "{}", a.0);
    // --timings: the library call's time, within the whole run's, and the same clustering.
    let model = dir.path().join("timed.json");
    let (code, out, err) = howmodels(&["cluster", &p(&npy), "--out", &p(&model), "--timings"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.starts_with(&a.0), "{out}");
    let line = err.lines().find(|l| l.starts_with("howmodels: timings: ")).unwrap_or_else(|| panic!("{err}"));
    let secs: Vec<f64> = line.split(' ').filter_map(|w| w.parse::<f64>().ok()).collect();
    assert_eq!(secs.len(), 3, "{line}");
    assert!(secs.iter().all(|&s| s >= 0.0) && secs[1] > 0.0, "{line}");
    assert!(line.contains("clustering (the library call)"), "{line}");
    // A truncated file names itself and the row where it ends.
    let bytes = std::fs::read(&npy).unwrap();
    std::fs::write(&bad, &bytes[..bytes.len() - 10]).unwrap();
    let (code, _, err) = howmodels(&["cluster", &p(&bad), "--out", &p(&dir.path().join("x.json"))]);
    assert_eq!(code, 2);
    assert!(err.contains("bad.npy") && err.contains("row 159: the file ends early"), "{err}");
}

/// `howmodels experiment` as `make demo` runs it (20 episodes, 4 subjects, seed 0): the
/// Reaching families recovered (ARI >= 0.9, the project's target) and LoweringAnObject's
/// bounded, the rules printed and written, every file of the README's list there and
/// consistent with what was printed (models, OWL with the printed triple counts, figures).
#[test]
fn experiment_end_to_end() {
    let dir = tempfile::tempdir().unwrap();
    let out_dir = dir.path().join("out");
    let (code, out, err) = howmodels(&["experiment", "--out", out_dir.to_str().unwrap()]);
    assert_eq!(code, 0, "{err}");
    assert!(out.starts_with("Simulated 20 episodes"), "{out}");
    for (action, name, min_ari) in
        [("Reaching", "reachTrajModel", 0.95), ("LoweringAnObject", "lowerTrajModel", LOWERING_MIN_ARI)]
    {
        let head = format!("== {action} ({name}): ");
        let line = out.lines().find(|l| l.starts_with(&head)).unwrap_or_else(|| panic!("no `{head}` line:\n{out}"));
        let ari: f64 = line.rsplit(' ').next().unwrap().parse().unwrap_or_else(|_| panic!("no ARI in `{line}`"));
        assert!(ari >= min_ari, "{action}: ARI {ari} < {min_ari}: {line}");
        let clusters: usize = line.split(", ").find_map(|p| p.strip_suffix(" clusters")).unwrap().parse().unwrap();
        // the models on disk are those printed
        let models = out_dir.join("models");
        let cm = howmodels_io::model::read_cluster_model(&models.join(format!("{name}.clusters.json"))).unwrap();
        assert_eq!(cm.n_clusters, clusters, "{action}");
        let rules_file = models.join(format!("{name}.rules.json"));
        let am = howmodels_io::model::action_model_from_json(
            &std::fs::read_to_string(&rules_file).unwrap(),
            &rules_file.display().to_string(),
        )
        .unwrap();
        let section = &out[out.find(&head).unwrap()..];
        let rules = section.split("Rules:\n").nth(1).unwrap().split("\n\n").next().unwrap();
        assert_eq!(rules.trim(), am.rules_text().trim(), "{action}: the printed rules are the written ones");
        assert!(rules.lines().count() >= 2, "{action}: rules:\n{rules}");
        // every row of the learned table selects the cluster its rules give, a leaf of the tree
        for row in &am.table {
            let sel = am.select(&row.values.iter().cloned().collect()).unwrap();
            assert_eq!(sel.cluster, Some(row.predicted), "{action}: {:?}", row.values);
            assert!((1..=clusters).contains(&row.predicted) && (1..=clusters).contains(&row.cluster));
        }
        // what a robot gets: a path per context of the table, ending exactly at the goal, in
        // a corridor of positive, finite width
        let paths = section
            .split("Paths a robot gets (the cluster's primitive conditioned on a movement's start and goal):\n")
            .nth(1)
            .unwrap_or_else(|| panic!("{action}: no paths:\n{section}"))
            .split("\n\n")
            .next()
            .unwrap();
        assert_eq!(paths.lines().count(), am.table.len(), "{action}: one path per context:\n{paths}");
        for l in paths.lines() {
            let num = |key: &str| -> f64 {
                let rest = l.split(key).nth(1).unwrap_or_else(|| panic!("no `{key}` in `{l}`"));
                rest.trim_start().split([',', ' ']).next().unwrap().parse().unwrap_or_else(|_| panic!("`{l}`"))
            };
            assert_eq!(num("end error"), 0.0, "{l}");
            assert_eq!(num("start error"), 0.0, "{l}");
            let (mean, max) = (num("corridor width mean"), num(" max"));
            assert!(mean > 0.0 && mean.is_finite() && max >= mean, "{l}");
            assert!(num("RMS to the movement") < max * 10.0, "{l}");
        }
        // the OWL in both syntaxes, as many triples as printed, the same graph
        let printed: usize = out
            .lines()
            .find_map(|l| l.strip_prefix(&format!("OWL triples: {name} ")))
            .unwrap_or_else(|| panic!("no triple count for {name}:\n{out}"))
            .parse()
            .unwrap();
        let graph = |ext: &str, format: oxigraph::io::RdfFormat| {
            let text = std::fs::read(out_dir.join(format!("owl/{name}.{ext}"))).unwrap();
            let mut g = oxigraph::model::Graph::new();
            for q in oxigraph::io::RdfParser::from_format(format).for_slice(&text) {
                let q = q.unwrap();
                g.insert(&oxigraph::model::Triple::new(q.subject, q.predicate, q.object));
            }
            g.canonicalize(oxigraph::model::graph::CanonicalizationAlgorithm::Unstable);
            g
        };
        let (ttl, xml) = (graph("ttl", oxigraph::io::RdfFormat::Turtle), graph("owl", oxigraph::io::RdfFormat::RdfXml));
        assert_eq!(ttl.len(), printed, "{name}.ttl");
        assert_eq!(ttl, xml, "{name}: the Turtle and the RDF/XML differ");
        // figures
        let figures: Vec<_> =
            std::fs::read_dir(out_dir.join("figures").join(action)).unwrap().map(|e| e.unwrap().path()).collect();
        assert!(
            figures.iter().filter(|p| p.extension().is_some_and(|e| e == "svg")).count() >= 5,
            "{action}: {figures:?}"
        );
    }
    let index = std::fs::read_to_string(out_dir.join("index.html")).unwrap();
    assert!(index.contains("Reaching") && index.contains("LoweringAnObject"), "index.html");
    assert!(out.contains("Learned table groups (hand, object) as the ground-truth families do: yes"), "{out}");
}

/// The lowest LoweringAnObject ARI accepted on the simulated kitchen (README: the experiment
/// prints it against the simulator's families; the synthetic families of lowering overlap
/// more than those of reaching; measured 0.633).
const LOWERING_MIN_ARI: f64 = 0.45;
