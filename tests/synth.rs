//! The synthetic kitchen: layout of the files, determinism, label consistency, and that the
//! Reaching families are what CLUSTERTRAJ finds (paper VI, Table I) with the default parameters.

use std::collections::{BTreeMap, HashMap};

use howmodels::cluster::cluster_traj;
use howmodels::eval::adjusted_rand_index;
use howmodels::synth::{generate, write, Dataset, HandLabel, SynthParams, JOINTS};
use howmodels::{ClusterParams, Preprocess};

fn cluster_report(ds: &Dataset, action: HandLabel) -> (f64, String) {
    let segs = ds.segments(action);
    let (segments, families): (Vec<_>, Vec<_>) = segs.into_iter().unzip();
    let c = cluster_traj(&segments, &ClusterParams::default(), &Preprocess::default()).expect("clustering works");
    let clusters: Vec<usize> = c.assignments.iter().map(|a| a.cluster).collect();
    let ari = adjusted_rand_index(&clusters, &families);
    let mut table: BTreeMap<(&str, usize), usize> = BTreeMap::new();
    for (f, k) in families.iter().zip(&clusters) {
        *table.entry((f, *k)).or_default() += 1;
    }
    let root = &c.model.root;
    let report = format!(
        "{action:?}: n={} ari={ari:.3} root cohesion={:?} hopkins={:?} leaves={}\n{table:?}",
        segments.len(),
        root.cohesion,
        root.hopkins,
        root.leaves().len()
    );
    (ari, report)
}

#[test]
fn reaching_families_are_recovered_by_clustertraj() {
    let ds = generate(&SynthParams::default()).unwrap();
    let (ari, report) = cluster_report(&ds, HandLabel::Reaching);
    println!("{report}");
    let (_, lower) = cluster_report(&ds, HandLabel::LoweringAnObject);
    println!("{lower}");
    assert!(ari >= 0.9, "{report}");
}

fn small() -> SynthParams {
    SynthParams { episodes: 4, subjects: 2, seed: 7, ..SynthParams::default() }
}

fn read(path: &std::path::Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

#[test]
fn same_seed_gives_byte_identical_files_and_another_seed_does_not() {
    let (a, b, c) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
    let p = small();
    howmodels::synth::write_dataset(a.path(), &p).unwrap();
    howmodels::synth::write_dataset(b.path(), &p).unwrap();
    howmodels::synth::write_dataset(c.path(), &SynthParams { seed: 8, ..p.clone() }).unwrap();
    for f in ["0-0/poses.csv", "0-1/labels.csv", "1-1/objects.csv", "ground_truth.csv", "glitches.csv", "subjects.csv"] {
        assert_eq!(read(&a.path().join(f)), read(&b.path().join(f)), "{f} differs between two runs with one seed");
    }
    assert_ne!(read(&a.path().join("0-0/poses.csv")), read(&c.path().join("0-0/poses.csv")));
}

#[test]
fn files_have_the_tum_layout() {
    let dir = tempfile::tempdir().unwrap();
    let s = howmodels::synth::write_dataset(dir.path(), &small()).unwrap();
    assert_eq!(s.episodes, 4);
    let names: Vec<String> = {
        let mut v: Vec<String> = std::fs::read_dir(dir.path())
            .unwrap()
            .filter_map(|e| e.ok())
            .filter(|e| e.path().is_dir())
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    };
    assert_eq!(names, ["0-0", "0-1", "1-0", "1-1"]);
    let order = "BEC ULW OLW UBW OBW UHW BRK OHW KO SEH OSL USL FUL FBL OSR USR FUR FBR SBL OAL UAL HAL FIL SBR OAR UAR HAR FIR";
    assert_eq!(JOINTS.join(" "), order);
    let mut want = vec!["instance".to_string(), "time".to_string()];
    for j in order.split(' ') {
        for a in ["X", "Y", "Z"] {
            want.push(format!("{j}{a}"));
        }
    }
    let poses = read(&dir.path().join("1-0/poses.csv"));
    let mut lines = poses.lines();
    assert_eq!(lines.next().unwrap().split(',').collect::<Vec<_>>(), want);
    let mut prev_t = -1.0;
    let mut n = 0;
    for (i, line) in lines.enumerate() {
        let f: Vec<&str> = line.split(',').collect();
        assert_eq!(f.len(), 86, "line {}", i + 2);
        assert_eq!(f[0].parse::<usize>().unwrap(), i);
        let t: f64 = f[1].parse().unwrap();
        assert!(t > prev_t, "time must increase: {t} after {prev_t}");
        assert!((t - i as f64 / 25.0).abs() < 0.002, "25 Hz: frame {i} at {t}");
        prev_t = t;
        // Millimetres, world frame, z up: the head (KO) is well above the feet (FBL).
        let z = |j: usize| f[2 + 3 * j + 2].parse::<f64>().unwrap();
        assert!(z(8) > 1300.0 && z(8) < 1900.0 && z(13) < 150.0, "line {}: KO z {} FBL z {}", i + 2, z(8), z(13));
        n += 1;
    }
    assert!(n > 25 * 30, "an episode lasts more than 30 s, got {n} frames");
    let labels = read(&dir.path().join("1-0/labels.csv"));
    assert_eq!(labels.lines().next().unwrap(), "instance,lefthand,righthand,trunk");
    assert_eq!(labels.lines().count(), n + 1);
    let objects = read(&dir.path().join("1-0/objects.csv"));
    assert_eq!(objects.lines().next().unwrap(), "instance,lefthand,righthand");
    assert_eq!(objects.lines().count(), n + 1);
    let gt = read(&dir.path().join("ground_truth.csv"));
    assert_eq!(gt.lines().next().unwrap(), "episode,hand,action,start,end,objectActedOn,family");
}

/// Maximal runs of one label per hand column of labels.csv: (hand, action, start, end).
fn runs(labels: &str) -> Vec<(String, String, usize, usize)> {
    let rows: Vec<Vec<&str>> = labels.lines().skip(1).map(|l| l.split(',').collect()).collect();
    let mut out = Vec::new();
    for (col, hand) in [(1, "lefthand"), (2, "righthand")] {
        let mut i = 0;
        while i < rows.len() {
            let lab = rows[i][col];
            let mut k = i;
            while k + 1 < rows.len() && rows[k + 1][col] == lab {
                k += 1;
            }
            if !lab.is_empty() {
                out.push((hand.to_string(), lab.to_string(), rows[i][0].parse().unwrap(), rows[k][0].parse().unwrap()));
            }
            i = k + 1;
        }
    }
    out.sort();
    out
}

#[test]
fn label_runs_match_ground_truth_and_objects() {
    let dir = tempfile::tempdir().unwrap();
    let ds = generate(&small()).unwrap();
    write(dir.path(), &ds).unwrap();
    let gt = read(&dir.path().join("ground_truth.csv"));
    let mut by_episode: HashMap<String, Vec<(String, String, usize, usize)>> = HashMap::new();
    let mut objects_by_row: HashMap<(String, String, usize), String> = HashMap::new();
    let mut empty_reach = 0;
    let mut named_reach = 0;
    for line in gt.lines().skip(1) {
        let f: Vec<&str> = line.split(',').collect();
        assert_eq!(f.len(), 7, "{line}");
        let valid = HandLabel::ALL.iter().any(|l| l.as_str() == f[2]);
        assert!(valid, "unknown label in {line}");
        by_episode.entry(f[0].into()).or_default().push((f[1].into(), f[2].into(), f[3].parse().unwrap(), f[4].parse().unwrap()));
        objects_by_row.insert((f[0].into(), f[1].into(), f[3].parse().unwrap()), f[5].into());
    }
    for e in &ds.episodes {
        let labels = read(&dir.path().join(&e.name).join("labels.csv"));
        let mut want = by_episode.remove(&e.name).unwrap_or_default();
        want.sort();
        assert_eq!(runs(&labels), want, "episode {}", e.name);
        // Trunk labels on every frame, both kinds present.
        let trunks: std::collections::HashSet<&str> = labels.lines().skip(1).map(|l| l.rsplit(',').next().unwrap()).collect();
        assert_eq!(trunks, ["StandingStill", "HumanWalkingProcess"].into_iter().collect());
        // objects.csv: the ground-truth object in every labelled frame, except Reaching may be empty.
        let objs: Vec<Vec<String>> = read(&dir.path().join(&e.name).join("objects.csv")).lines().skip(1).map(|l| l.split(',').map(String::from).collect()).collect();
        for (hand, action, start, end) in runs(&labels) {
            let col = if hand == "lefthand" { 1 } else { 2 };
            let truth = &objects_by_row[&(e.name.clone(), hand.clone(), start)];
            let seen: std::collections::HashSet<&str> = objs[start..=end].iter().map(|r| r[col].as_str()).collect();
            if action == "Reaching" && seen == ["" ].into_iter().collect() {
                empty_reach += 1;
                // The next run of this hand is TakingSomething of the same object.
                let next = runs(&labels).into_iter().filter(|r| r.0 == hand && r.2 > end).min_by_key(|r| r.2).unwrap();
                assert_eq!(next.1, "TakingSomething", "{} {hand} {start}", e.name);
                assert_eq!(&objects_by_row[&(e.name.clone(), hand.clone(), next.2)], truth);
            } else {
                if action == "Reaching" {
                    named_reach += 1;
                }
                assert_eq!(seen, [truth.as_str()].into_iter().collect(), "{} {hand} {action} {start}", e.name);
            }
            if action == "OpeningADoor" || action == "ClosingADoor" {
                assert_eq!(truth, "Cupboard");
            }
            if action == "OpeningADrawer" || action == "ClosingADrawer" {
                assert_eq!(truth, "Drawer");
            }
        }
        // Unlabelled frames have no object.
        let l = e.hand_labels(howmodels::synth::Hand::Left);
        assert!(objs.iter().zip(&l).all(|(r, lab)| lab.is_some() || r[1].is_empty()));
    }
    assert!(empty_reach > 0 && named_reach > 0, "both cases: {empty_reach} empty, {named_reach} named");
}

#[test]
#[ignore]
fn debug_breakdown() {
    let ds = generate(&SynthParams::default()).unwrap();
    let segs = ds.segments(HandLabel::Reaching);
    let (segments, families): (Vec<_>, Vec<_>) = segs.into_iter().unzip();
    let c = cluster_traj(&segments, &ClusterParams::default(), &Preprocess::default()).unwrap();
    let mut t: BTreeMap<(String, String, String, usize), usize> = BTreeMap::new();
    for ((s, f), a) in segments.iter().zip(&families).zip(&c.assignments) {
        let subj = s.id.split('-').next().unwrap().to_string();
        *t.entry((f.to_string(), s.observables["objectActedOn"].clone(), format!("{}{}", s.observables["bodyPartsUsed"], subj), a.cluster)).or_default() += 1;
    }
    for (k, v) in t {
        println!("{k:?} {v}");
    }
    for n in c.model.root.walk() {
        println!("node size {} cohesion {:.3} dims {:?} cluster {:?} outliers {}", n.size, n.cohesion, n.dims, n.cluster_id, n.outliers.len());
    }
}
