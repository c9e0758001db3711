//! The figures (`howmodels_plot`) and the `cluster DIR` / `plot` pipeline of the CLI, on a small
//! generated TUM Kitchen data set: straight reaches to a Cup and arched reaches to a Plate.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

use howmodels_core::{ClusterParams, Preprocess};
use howmodels_io::tum;

/// A tiny deterministic generator (xorshift64*), uniform in [-1, 1).
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let v = self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11;
        v as f64 / (1u64 << 52) as f64 - 1.0
    }
}

const REACH: usize = 24;
const TAKE: usize = 6;
const LOWER: usize = 10;

/// Writes episode `name` with `reaches` left-hand reaches (even: straight to a Cup, odd: arched to
/// a Plate), only the joints the loader needs plus BEC, at 25 Hz.
fn write_episode(root: &Path, name: &str, reaches: usize, seed: u64) {
    let mut rng = Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1);
    let dir = root.join(name);
    std::fs::create_dir_all(&dir).unwrap();
    let mut poses =
        String::from("instance,time,BECX,BECY,BECZ,SBLX,SBLY,SBLZ,SBRX,SBRY,SBRZ,HALX,HALY,HALZ,HARX,HARY,HARZ\n");
    let mut labels = String::from("instance,lefthand,righthand,trunk\n");
    let mut objects = String::from("instance,lefthand,righthand\n");
    let mut frame = 0usize;
    for r in 0..reaches {
        let p = [500.0 + 100.0 * rng.next(), 100.0 * rng.next(), 0.0];
        let (obj, target, arch) = if r % 2 == 0 {
            ("Cup", [p[0] + 600.0, p[1] + 300.0, 900.0], 0.0)
        } else {
            ("Plate", [p[0] + 500.0, p[1] - 300.0, 1000.0], 350.0)
        };
        let target = [target[0] + 40.0 * rng.next(), target[1] + 40.0 * rng.next(), target[2] + 20.0 * rng.next()];
        let rest = [p[0] + 100.0, p[1] + 250.0, 950.0];
        let n = REACH + TAKE + LOWER;
        for k in 0..n {
            let (label, o, hand) = if k < REACH {
                let u = k as f64 / (REACH - 1) as f64;
                let mut h = [0.0; 3];
                for d in 0..3 {
                    h[d] = rest[d] + u * (target[d] - rest[d]);
                }
                h[2] += arch * (std::f64::consts::PI * u).sin();
                ("Reaching", "", h)
            } else if k < REACH + TAKE {
                ("TakingSomething", obj, target)
            } else {
                let u = (k - REACH - TAKE + 1) as f64 / LOWER as f64;
                let mut h = [0.0; 3];
                for d in 0..3 {
                    h[d] = target[d] + u * (rest[d] - target[d]);
                }
                ("LoweringAnObject", obj, h)
            };
            let sbl = [p[0], p[1] + 180.0, 1400.0];
            let sbr = [p[0], p[1] - 180.0, 1400.0];
            let har = [p[0] + 50.0, p[1] - 250.0, 950.0];
            let mut hand = hand;
            for v in &mut hand {
                *v += 4.0 * rng.next();
            }
            let row: Vec<String> =
                [p, sbl, sbr, hand, har].iter().flat_map(|q| q.iter().map(|&c| format!("{c:.2}"))).collect();
            poses += &format!("{frame},{:.3},{}\n", frame as f64 / 25.0, row.join(","));
            labels += &format!("{frame},{label},CarryingWhileLocomoting,StandingStill\n");
            objects += &format!("{frame},{o},\n");
            frame += 1;
        }
    }
    std::fs::write(dir.join("poses.csv"), poses).unwrap();
    std::fs::write(dir.join("labels.csv"), labels).unwrap();
    std::fs::write(dir.join("objects.csv"), objects).unwrap();
}

fn dataset(root: &Path) {
    write_episode(root, "0-0", 20, 1);
    write_episode(root, "0-1", 20, 2);
}

/// A minimal XML well-formedness check: one root `svg` element, every tag closed in order.
fn assert_well_formed_svg(path: &Path) -> String {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut stack: Vec<String> = Vec::new();
    let mut rest = text.as_str();
    let mut roots = 0;
    while let Some(i) = rest.find('<') {
        let j = rest[i..].find('>').unwrap_or_else(|| panic!("{}: unclosed `<`", path.display())) + i;
        let tag = &rest[i + 1..j];
        rest = &rest[j + 1..];
        if tag.starts_with('?') || tag.starts_with('!') {
            continue;
        }
        if let Some(name) = tag.strip_prefix('/') {
            let open = stack.pop().unwrap_or_else(|| panic!("{}: `</{name}>` closes nothing", path.display()));
            assert_eq!(open, name.trim(), "{}: mismatched tags", path.display());
            continue;
        }
        let name = tag.split_whitespace().next().unwrap_or("").trim_end_matches('/').to_string();
        if stack.is_empty() {
            roots += 1;
            assert_eq!(name, "svg", "{}: root element", path.display());
        }
        if !tag.ends_with('/') {
            stack.push(name);
        }
    }
    assert!(stack.is_empty(), "{}: unclosed {stack:?}", path.display());
    assert_eq!(roots, 1, "{}", path.display());
    assert!(rest.trim().is_empty(), "{}: text after the root", path.display());
    text
}

fn exe() -> PathBuf {
    PathBuf::from(env!("CARGO_BIN_EXE_howmodels"))
}

#[test]
fn figures_of_a_clustered_data_set() {
    let tmp = tempfile::tempdir().unwrap();
    dataset(tmp.path());
    let data = tum::read_dataset(tmp.path()).unwrap();
    let reaching = tum::filter_action(data.segments, "Reaching").unwrap();
    assert_eq!(reaching.len(), 40);
    let c =
        howmodels_core::cluster::cluster_traj(&reaching, &ClusterParams::default(), &Preprocess::default()).unwrap();
    let n = c.model.n_clusters;
    assert!(n >= 2, "straight and arched reaches should split: {n} cluster(s), {:?}", c.warnings);
    let assign: BTreeMap<String, usize> = c.assignments.iter().map(|a| (a.id.clone(), a.cluster)).collect();

    let out = tmp.path().join("fig");
    let r = howmodels_plot::render_all(&c.model, Some(&reaching), Some(&assign), &out).unwrap();
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);
    let mut expected: Vec<String> =
        ["fig1_trajectories_world.svg", "fig7_trajectories_preprocessed.svg"].iter().map(|s| s.to_string()).collect();
    expected.extend((1..=n).map(|k| format!("fig2_fir_cluster_{k}.svg")));
    expected.extend(["fig4_hopkins.svg".to_string(), "fig8_tree.svg".to_string()]);
    let files: Vec<&str> = r.figures.iter().map(|f| f.file.as_str()).collect();
    assert_eq!(files, expected);

    let svg: BTreeMap<&str, String> = files.iter().map(|f| (*f, assert_well_formed_svg(&out.join(f)))).collect();
    let fig1 = &svg["fig1_trajectories_world.svg"];
    assert!(fig1.contains("Cup (20)") && fig1.contains("Plate (20)"), "object markers with counts");
    for k in 1..=n {
        assert!(fig1.contains(&format!("cluster {k} (n=")), "legend of cluster {k}");
        assert!(svg["fig8_tree.svg"].contains(&format!("cluster {k}")), "leaf {k} in the tree");
    }
    // dims are shown 1-based
    let root_dims: Vec<String> = c.model.root.dims.iter().map(|d| (d + 1).to_string()).collect();
    let label = format!("dims {{{}}}", root_dims.join(", "));
    assert!(svg["fig8_tree.svg"].contains(&label), "{label} in the tree");
    assert!(svg["fig4_hopkins.svg"].contains(&format!("root (n={}): {label}", c.model.root.size)));
    // a fir branch with needles has many more paths than one without
    assert!(svg["fig2_fir_cluster_1.svg"].matches("<polyline").count() > 1000);

    let index = std::fs::read_to_string(&r.index).unwrap();
    assert!(index.starts_with("<!DOCTYPE html>") && index.trim_end().ends_with("</html>"));
    for f in &files {
        assert!(index.contains(&format!("<img src=\"{f}\"")), "index.html shows {f}");
    }
    assert_eq!(index.matches("<figcaption>").count(), files.len());
}

#[test]
fn figures_of_the_model_alone_and_classified_members() {
    let tmp = tempfile::tempdir().unwrap();
    dataset(tmp.path());
    let data = tum::read_dataset(tmp.path()).unwrap();
    let reaching = tum::filter_action(data.segments, "Reaching").unwrap();
    let c =
        howmodels_core::cluster::cluster_traj(&reaching, &ClusterParams::default(), &Preprocess::default()).unwrap();

    // No input: no trajectory figures, fir branches are centroids only.
    let out = tmp.path().join("alone");
    let r = howmodels_plot::render_all(&c.model, None, None, &out).unwrap();
    assert!(!out.join("fig1_trajectories_world.svg").exists());
    assert_eq!(r.figures.len(), c.model.n_clusters + 2);
    let fir = assert_well_formed_svg(&out.join("fig2_fir_cluster_1.svg"));
    assert!(fir.contains("centroid") && fir.matches("<polyline").count() < 100);
    let index = std::fs::read_to_string(&r.index).unwrap();
    assert!(!index.contains("fig1_") && index.contains("fig8_tree.svg"));

    // Without assignments the members are classified; training segments land where they were.
    let (members, w) = howmodels_plot::members(&c.model, &reaching, None);
    assert!(w.is_empty(), "{w:?}");
    let agree = members.iter().zip(&c.assignments).filter(|(m, a)| m.cluster == a.cluster).count();
    assert!(agree * 10 >= members.len() * 9, "{agree} of {} agree", members.len());
}

#[test]
fn cli_clusters_a_tum_directory_and_plots_it() {
    let tmp = tempfile::tempdir().unwrap();
    // HOWMODELS_KEEP_FIGURES=DIR keeps the data set, model and figures there, to look at them.
    let keep = std::env::var_os("HOWMODELS_KEEP_FIGURES").map(PathBuf::from);
    let base = keep.clone().unwrap_or_else(|| tmp.path().to_path_buf());
    let tmp_path = base.as_path();
    let data = tmp_path.join("data");
    let _ = std::fs::remove_dir_all(&data);
    dataset(&data);
    let model = tmp_path.join("model.json");
    let csv = tmp_path.join("a.csv");
    let o = Command::new(exe())
        .arg("cluster")
        .arg(&data)
        .arg("--out")
        .arg(&model)
        .arg("--assignments")
        .arg(&csv)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("episode,hand,action,start,end,objectActedOn,cluster,outlier"));
    let first: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(&first[..6], ["0-0", "lefthand", "Reaching", "0", "23", "Cup"]);
    assert_eq!(text.lines().count(), 41, "only Reaching segments by default");

    let out = tmp_path.join("figs");
    let o = Command::new(exe())
        .arg("plot")
        .arg(&model)
        .arg("--out")
        .arg(&out)
        .arg("--input")
        .arg(&data)
        .arg("--assignments")
        .arg(&csv)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(o.stderr.is_empty(), "no warnings: {}", String::from_utf8_lossy(&o.stderr));
    for f in ["fig1_trajectories_world.svg", "fig4_hopkins.svg", "fig8_tree.svg", "index.html"] {
        assert!(out.join(f).is_file(), "{f}");
    }

    if keep.is_some() {
        return;
    }
    // A bad assignments file: the error names file and line, exit code 2.
    std::fs::write(&csv, "id,cluster,outlier\n0-0/lefthand/0,99,false\n").unwrap();
    let o = Command::new(exe())
        .arg("plot")
        .arg(&model)
        .arg("--out")
        .arg(&out)
        .arg("--input")
        .arg(&data)
        .arg("--assignments")
        .arg(&csv)
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(e.contains("a.csv:2:") && e.contains("99 is not a cluster"), "{e}");
}

#[test]
fn a_one_leaf_model_and_a_segments_file() {
    let tmp = tempfile::tempdir().unwrap();
    dataset(tmp.path());
    let data = tum::read_dataset(tmp.path()).unwrap();
    // Five segments: too few to split (min_split_size 6), the root is the only leaf.
    let few: Vec<_> = tum::filter_action(data.segments, "Reaching").unwrap().into_iter().take(5).collect();
    let c = howmodels_core::cluster::cluster_traj(&few, &ClusterParams::default(), &Preprocess::default()).unwrap();
    assert_eq!(c.model.n_clusters, 1);
    let out = tmp.path().join("one");
    let r = howmodels_plot::render_all(&c.model, Some(&few), None, &out).unwrap();
    assert_eq!(r.figures.len(), 5);
    let tree = assert_well_formed_svg(&out.join("fig8_tree.svg"));
    assert!(tree.contains("cluster 1") && tree.contains("n=5") && !tree.contains("dims"));
    assert!(assert_well_formed_svg(&out.join("fig4_hopkins.svg")).contains("a leaf: no split"));

    // The segments-file path of the CLI: `id,cluster,outlier` as before, plot reads it back.
    let seg_file = tmp.path().join("few.jsonl");
    howmodels_io::segments::write_segments(&seg_file, &few).unwrap();
    let model = tmp.path().join("m.json");
    let csv = tmp.path().join("a.csv");
    let o = Command::new(exe())
        .arg("cluster")
        .arg(&seg_file)
        .arg("--out")
        .arg(&model)
        .arg("--assignments")
        .arg(&csv)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(&csv).unwrap();
    assert_eq!(text.lines().next(), Some("id,cluster,outlier"));
    assert_eq!(text.lines().nth(1), Some("0-0/lefthand/0,1,false"));
    let figs = tmp.path().join("figs");
    let o = Command::new(exe())
        .args([
            "plot".as_ref(),
            model.as_os_str(),
            "--out".as_ref(),
            figs.as_os_str(),
            "--input".as_ref(),
            seg_file.as_os_str(),
        ])
        .arg("--assignments")
        .arg(&csv)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let fig1 = assert_well_formed_svg(&figs.join("fig1_trajectories_world.svg"));
    assert!(fig1.contains("cluster 1 (n=5)"));
}
