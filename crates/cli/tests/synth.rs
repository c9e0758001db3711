//! The synthetic kitchen: layout of the files, determinism, label consistency, and that the
//! Reaching families are what CLUSTERTRAJ finds (paper VI, Table I) with the default parameters.

use std::collections::{BTreeMap, HashMap};

use howmodels_core::cluster::{cluster_traj, OutlierRule};
use howmodels_core::eval::adjusted_rand_index;
use howmodels_core::{ClusterParams, Preprocess};
use howmodels_synth::{generate, write, Dataset, HandLabel, SynthParams, JOINTS};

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

/// The default data set (20 episodes, 4 subjects, seed 0), generated once for all tests.
fn default_dataset() -> &'static Dataset {
    static DS: std::sync::OnceLock<Dataset> = std::sync::OnceLock::new();
    DS.get_or_init(|| generate(&SynthParams::default()).unwrap())
}

/// The project's target: ARI >= 0.9 for Reaching with the default parameters and
/// preprocessing on the default data set. The subject stands at different angles, so
/// world-frame trajectories differ by rotation: with the paper's outlier test (2 sigma at every
/// node) that spread is removed as outliers and misplaced, and only the shoulder frame recovers
/// the families (world frame: ARI 0.844, measured); the default outlier rule (Chauvenet's
/// criterion on the whole set, `cluster/outliers.rs`) keeps those movements and recovers them
/// in either frame (1.000).
#[test]
fn reaching_families_are_recovered_by_clustertraj_in_the_shoulder_frame() {
    let ds = default_dataset();
    let (ari, report) = cluster_report(ds, HandLabel::Reaching);
    println!("{report}");
    assert!(ari >= 0.9, "{report}");
    let (lari, lreport) = cluster_report(ds, HandLabel::LoweringAnObject);
    println!("{lreport}");
    assert!(lari >= LOWERING_MIN_ARI, "{lreport}");
    let (segments, families): (Vec<_>, Vec<_>) = ds.segments(HandLabel::Reaching).into_iter().unzip();
    let world = Preprocess { shoulder_frame: false, ..Preprocess::default() };
    let ari_of = |params: &ClusterParams, pre: &Preprocess| {
        let c = cluster_traj(&segments, params, pre).unwrap();
        adjusted_rand_index(&c.assignments.iter().map(|a| a.cluster).collect::<Vec<_>>(), &families)
    };
    let sigma = ClusterParams::default().to_builder().outlier_rule(OutlierRule::Sigma).build().unwrap();
    let (shoulder2, world2) = (ari_of(&sigma, &Preprocess::default()), ari_of(&sigma, &world));
    println!("2-sigma outliers: shoulder frame {shoulder2:.3}, world frame {world2:.3}");
    assert!(
        world2 < shoulder2 - 0.1,
        "world-frame ARI {world2}, shoulder-frame ARI {shoulder2}: the rotations should hurt"
    );
    let world_default = ari_of(&ClusterParams::default(), &world);
    println!("default outliers: world frame {world_default:.3}");
    assert!(world_default >= 0.9, "world-frame ARI {world_default} at the defaults");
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
    howmodels_synth::write_dataset(a.path(), &p).unwrap();
    howmodels_synth::write_dataset(b.path(), &p).unwrap();
    howmodels_synth::write_dataset(c.path(), &SynthParams { seed: 8, ..p.clone() }).unwrap();
    for f in ["0-0/poses.csv", "0-1/labels.csv", "1-1/objects.csv", "ground_truth.csv", "glitches.csv", "subjects.csv"]
    {
        assert_eq!(read(&a.path().join(f)), read(&b.path().join(f)), "{f} differs between two runs with one seed");
    }
    assert_ne!(read(&a.path().join("0-0/poses.csv")), read(&c.path().join("0-0/poses.csv")));
}

#[test]
fn files_have_the_tum_layout() {
    let dir = tempfile::tempdir().unwrap();
    let s = howmodels_synth::write_dataset(dir.path(), &small()).unwrap();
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
        // Millimetres, world frame, z up: the head (KO) is above the pelvis (BEC), which is
        // above the knees (USL); the ball of the foot (FBL) is near the floor.
        let z = |j: usize| f[2 + 3 * j + 2].parse::<f64>().unwrap();
        assert!(
            z(8) > 1000.0 && z(8) < 1900.0 && z(8) > z(0) + 250.0 && z(0) > z(11) && z(13) < 150.0,
            "line {}: KO z {} BEC z {} FBL z {}",
            i + 2,
            z(8),
            z(0),
            z(13)
        );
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
        by_episode.entry(f[0].into()).or_default().push((
            f[1].into(),
            f[2].into(),
            f[3].parse().unwrap(),
            f[4].parse().unwrap(),
        ));
        objects_by_row.insert((f[0].into(), f[1].into(), f[3].parse().unwrap()), f[5].into());
    }
    for e in &ds.episodes {
        let labels = read(&dir.path().join(&e.name).join("labels.csv"));
        let mut want = by_episode.remove(&e.name).unwrap_or_default();
        want.sort();
        assert_eq!(runs(&labels), want, "episode {}", e.name);
        // Trunk labels on every frame, both kinds present.
        let trunks: std::collections::HashSet<&str> =
            labels.lines().skip(1).map(|l| l.rsplit(',').next().unwrap()).collect();
        assert_eq!(trunks, ["StandingStill", "HumanWalkingProcess"].into_iter().collect());
        // objects.csv: the ground-truth object in every labelled frame, except Reaching may be empty.
        let objs: Vec<Vec<String>> = read(&dir.path().join(&e.name).join("objects.csv"))
            .lines()
            .skip(1)
            .map(|l| l.split(',').map(String::from).collect())
            .collect();
        for (hand, action, start, end) in runs(&labels) {
            let col = if hand == "lefthand" { 1 } else { 2 };
            let truth = &objects_by_row[&(e.name.clone(), hand.clone(), start)];
            let seen: std::collections::HashSet<&str> = objs[start..=end].iter().map(|r| r[col].as_str()).collect();
            if action == "Reaching" && seen == [""].into_iter().collect() {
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
        let l = e.hand_labels(howmodels_synth::Hand::Left);
        assert!(objs.iter().zip(&l).all(|(r, lab)| lab.is_some() || r[1].is_empty()));
    }
    assert!(empty_reach > 0 && named_reach > 0, "both cases: {empty_reach} empty, {named_reach} named");
}

#[test]
fn both_hands_handedness_glitches_and_world_rotation() {
    let ds = default_dataset();
    let gt = ds.ground_truth();
    let reach: Vec<_> = gt.iter().filter(|g| g.action == "Reaching").collect();
    // Every object is reached for with both hands, but not uniformly.
    let mut per: BTreeMap<(&str, &str), usize> = BTreeMap::new();
    for g in &reach {
        *per.entry((g.object, g.hand)).or_default() += 1;
    }
    for o in ["Cupboard", "Drawer", "PlaceMat", "Napkin", "Cup", "DinnerPlate", "SilverwarePiece"] {
        let l = per.get(&(o, "lefthand")).copied().unwrap_or(0);
        let r = per.get(&(o, "righthand")).copied().unwrap_or(0);
        assert!(l >= 2 && r >= 2, "{o}: left {l}, right {r}");
    }
    // Handedness: the right-handed subjects (0, 1, 3) reach more with the right hand, the
    // left-handed one (2) with the left.
    for (subjects, dominant) in [(&["0-", "1-", "3-"][..], "righthand"), (&["2-"][..], "lefthand")] {
        let mine: Vec<_> = reach.iter().filter(|g| subjects.iter().any(|s| g.episode.starts_with(s))).collect();
        let dom = mine.iter().filter(|g| g.hand == dominant).count();
        assert!(dom * 100 > 55 * mine.len(), "subjects {subjects:?}: {dom} of {} with {dominant}", mine.len());
    }
    // Table I's structure: one family for Cup and DinnerPlate, one for Napkin/PlaceMat/Drawer,
    // two for SilverwarePiece by hand.
    let fam = |o: &str, h: &str| reach.iter().find(|g| g.object == o && g.hand == h).map(|g| g.family).unwrap();
    assert_eq!(fam("Cup", "lefthand"), fam("DinnerPlate", "righthand"));
    assert_eq!(fam("Napkin", "lefthand"), fam("Drawer", "righthand"));
    assert_eq!(fam("PlaceMat", "righthand"), fam("Drawer", "lefthand"));
    assert_ne!(fam("SilverwarePiece", "lefthand"), fam("SilverwarePiece", "righthand"));
    assert_ne!(fam("Cupboard", "lefthand"), fam("Cup", "lefthand"));
    // Glitches in about 2-3% of the segments.
    let glitches: usize = ds.episodes.iter().map(|e| e.glitches.len()).sum();
    let rate = glitches as f64 / gt.len() as f64;
    assert!((0.005..0.06).contains(&rate), "glitch rate {rate}");
    // The subject faces different directions: the shoulder axis of Reaching segments points
    // into all four quadrants of the world frame.
    let mut quadrants = std::collections::HashSet::new();
    for (s, _) in ds.segments(HandLabel::Reaching).iter().chain(ds.segments(HandLabel::LoweringAnObject).iter()) {
        let (l, r) = (s.left_shoulder.as_ref().unwrap()[0], s.right_shoulder.as_ref().unwrap()[0]);
        let a = (r[1] - l[1]).atan2(r[0] - l[0]);
        quadrants.insert(((a + std::f64::consts::PI) / std::f64::consts::FRAC_PI_2).floor() as i32 % 4);
    }
    assert_eq!(quadrants.len(), 4, "{quadrants:?}");
}

/// Other seeds: the families stay recoverable at the defaults, not just for seed 0 (Reaching
/// ARI >= 0.95 for seeds 0-7, as the README says; measured 1.000 for every seed since the
/// relative rule's floor is 0.12, `stop.rs`; with the paper's 0.15 as the floor seed 5 joined
/// its cupboard and left-hand silverware reaches, 0.935); LoweringAnObject bounded below too
/// (measured 0.550-0.700); prints the table (`-- --nocapture`).
#[test]
fn reaching_families_are_recovered_for_other_seeds() {
    let mut worst = f64::INFINITY;
    println!("seed  reaching ARI  lowering ARI  clusters");
    for seed in 0..8 {
        let ds = generate(&SynthParams { seed, ..SynthParams::default() }).unwrap();
        let (ari, report) = cluster_report(&ds, HandLabel::Reaching);
        let (lari, lreport) = cluster_report(&ds, HandLabel::LoweringAnObject);
        let leaves = report.split("leaves=").nth(1).and_then(|s| s.split_whitespace().next()).unwrap_or("?");
        println!("{seed:<6}{ari:<14.3}{lari:<14.3}{leaves}");
        assert!(ari >= 0.95, "seed {seed}: {report}");
        assert!(lari >= LOWERING_MIN_ARI, "seed {seed}: {lreport}");
        worst = worst.min(ari);
    }
    println!("lowest Reaching ARI {worst:.3}");
}

/// The lowest LoweringAnObject ARI accepted on the simulated kitchen (tests/cli.rs has the same
/// bound for `howmodels experiment`): its three families overlap (measured 0.550-0.700 for
/// seeds 0-7).
const LOWERING_MIN_ARI: f64 = 0.45;

#[test]
fn invalid_parameters_are_errors_naming_the_parameter() {
    for (p, name) in [
        (SynthParams { episodes: 0, ..SynthParams::default() }, "episodes"),
        (SynthParams { subjects: 65, ..SynthParams::default() }, "subjects"),
        (SynthParams { subjects: 0, ..SynthParams::default() }, "subjects"),
    ] {
        let e = generate(&p).unwrap_err().to_string();
        assert!(e.contains(name), "{e}");
    }
    let mut p = SynthParams::default();
    p.noise.drift_sd = -1.0;
    assert!(generate(&p).unwrap_err().to_string().contains("noise"));
}

#[test]
fn cli_writes_a_data_set_and_rejects_bad_input() {
    let dir = tempfile::tempdir().unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_howmodels"))
        .args(["synth", "--out"])
        .arg(dir.path())
        .args(["--episodes", "2", "--subjects", "2", "--seed", "3"])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(String::from_utf8_lossy(&out.stdout).contains("2 episodes"));
    assert!(dir.path().join("0-0/poses.csv").is_file() && dir.path().join("1-0/labels.csv").is_file());
    let bad = std::process::Command::new(env!("CARGO_BIN_EXE_howmodels"))
        .args(["synth", "--out"])
        .arg(dir.path())
        .args(["--subjects", "65"])
        .output()
        .unwrap();
    assert_eq!(bad.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("howmodels: error: invalid parameter subjects"));
}
