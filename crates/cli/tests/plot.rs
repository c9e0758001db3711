//! The figures (`howmodels_plot`) and the `cluster DIR` / `plot` pipeline of the CLI, on a small
//! generated TUM Kitchen data set: straight reaches to a Cup and arched reaches to a Plate; what
//! the figures say (widths, titles read from the model, legends with classes, counts and rules)
//! also on a tree of forty leaves and on the real recordings of `../shared/data/ue_adl`.

#[path = "../../../tests/common/mod.rs"]
mod common;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;

use howmodels_cli::experiment;
use howmodels_core::cluster::{ClusterModel, Node, SplitComponents, StopRule};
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
        ["fig8_tree.svg", "fig1_trajectories_world.svg", "fig7_trajectories_preprocessed.svg", "fig4_hopkins.svg"]
            .iter()
            .map(|s| s.to_string())
            .collect();
    expected.extend((1..=n).map(|k| format!("fig2_fir_cluster_{k}.svg")));
    let files: Vec<&str> = r.figures.iter().map(|f| f.file.as_str()).collect();
    assert_eq!(files, expected);

    let svg: BTreeMap<&str, String> = files.iter().map(|f| (*f, assert_well_formed_svg(&out.join(f)))).collect();
    let fig1 = &svg["fig1_trajectories_world.svg"];
    assert!(fig1.contains("Cup (20)") && fig1.contains("Plate (20)"), "object markers with counts");
    for k in 1..=n {
        assert!(fig1.contains(&format!("cluster {k} (n=")), "legend of cluster {k}");
        assert!(svg["fig8_tree.svg"].contains(&format!("cluster {k}")), "leaf {k} in the tree");
    }
    // the split components are shown 1-based, in runs
    let label = howmodels_plot::describe::components_label(&c.model.root.dims, c.model.components);
    assert!(svg["fig8_tree.svg"].contains(&format!(": {label}")), "{label} in the tree");
    assert!(svg["fig4_hopkins.svg"].contains(&format!("root (n={}): split on {label}", c.model.root.size)));
    // Fig. 7: each cluster's corridor as a band in both views, each around its mean path.
    let fig7 = &svg["fig7_trajectories_preprocessed.svg"];
    let bands: Vec<&str> = fig7.split("<polygon").skip(1).filter(|p| p.contains("opacity=\"0.15\"")).collect();
    assert_eq!(bands.len(), 2 * n, "one band per cluster and view");
    for b in &bands {
        let points = b.split("points=\"").nth(1).and_then(|p| p.split('"').next()).unwrap_or("");
        assert_eq!(points.split_whitespace().count(), 2 * (c.model.components + 1), "{points}");
    }
    assert!(fig7.contains("corridor") && fig7.contains("2 sd"), "the legend names the band");
    let model_without = howmodels_core::cluster::ClusterModel { promps: Vec::new(), ..c.model.clone() };
    let out_without = tmp.path().join("fig-without");
    howmodels_plot::render_all(&model_without, Some(&reaching), Some(&assign), &out_without).unwrap();
    let fig7_without = std::fs::read_to_string(out_without.join("fig7_trajectories_preprocessed.svg")).unwrap();
    assert!(!fig7_without.contains("opacity=\"0.15\""), "a model without primitives has no band");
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
    assert!(tree.contains("cluster 1 · n = 5") && !tree.contains("split on"), "{tree}");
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

/// The width and height of an SVG file's root element.
fn svg_size(svg: &str) -> (f64, f64) {
    let head = &svg[svg.find("<svg").expect("an svg element")..];
    let head = &head[..head.find('>').unwrap()];
    let attr = |name: &str| -> f64 {
        let k = head.find(&format!(" {name}=\"")).unwrap_or_else(|| panic!("no {name} in {head}")) + name.len() + 3;
        head[k..k + head[k..].find('"').unwrap()].parse().unwrap()
    };
    (attr("width"), attr("height"))
}

/// Every `<text>` of an SVG: its font size (px) and its content (entities undone).
fn svg_texts(svg: &str) -> Vec<(f64, String)> {
    let mut out = Vec::new();
    let mut rest = svg;
    while let Some(i) = rest.find("<text ") {
        let open_end = i + rest[i..].find('>').unwrap();
        let tag = &rest[i..open_end];
        let k = tag.find("font-size=\"").unwrap() + 11;
        let size: f64 = tag[k..k + tag[k..].find('"').unwrap()].parse().unwrap();
        let close = open_end + rest[open_end..].find("</text>").unwrap();
        let text = rest[open_end + 1..close]
            .trim()
            .replace("&lt;", "<")
            .replace("&gt;", ">")
            .replace("&apos;", "'")
            .replace("&quot;", "\"")
            .replace("&amp;", "&");
        out.push((size, text));
        rest = &rest[close..];
    }
    out
}

/// All the texts of an SVG joined by spaces (a wrapped sentence reads whole again).
fn svg_words(svg: &str) -> String {
    svg_texts(svg).into_iter().map(|t| t.1).collect::<Vec<_>>().join(" ")
}

/// The tree figure fits a page (at most 1,600 px wide) and its texts are at least 12 px.
fn assert_tree_fits(svg: &str) {
    let (w, _) = svg_size(svg);
    assert!(w <= 1600.0, "Fig. 8 is {w} px wide");
    let texts = svg_texts(svg);
    assert!(!texts.is_empty());
    for (size, t) in &texts {
        assert!(*size >= 12.0, "`{t}` at {size} px");
    }
}

fn reaching_segments(root: &Path) -> Vec<howmodels_core::Segment> {
    dataset(root);
    tum::filter_action(tum::read_dataset(root).unwrap().segments, "Reaching").unwrap()
}

#[test]
fn the_tree_title_states_the_stop_rule_and_parameters_of_the_model() {
    let tmp = tempfile::tempdir().unwrap();
    let reaching = reaching_segments(&tmp.path().join("data"));
    // The default (relative) rule: the threshold as the build computed it from the root.
    let c =
        howmodels_core::cluster::cluster_traj(&reaching, &ClusterParams::default(), &Preprocess::default()).unwrap();
    let m = &c.model;
    let out = tmp.path().join("relative");
    howmodels_plot::render_all(m, Some(&reaching), None, &out).unwrap();
    let tree = std::fs::read_to_string(out.join("fig8_tree.svg")).unwrap();
    assert_tree_fits(&tree);
    let words = svg_words(&tree);
    let rule = format!(
        "Stop rule (relative): a node is a leaf when its cohesion is below max(0.4 x root cohesion {:.3}, floor 0.12) \
         = {:.3}, when no component's Hopkins index reaches 0.5, or below 6 trajectories.",
        m.root.cohesion,
        m.cohesion_threshold()
    );
    assert!(words.contains(&rule), "{rule}\nnot in\n{words}");
    assert!(words
        .contains("Split: 2-means on every component whose Hopkins index reaches 0.5 (at least the d = 5 highest)"));
    assert!(!words.contains("thr = "), "{words}");
    assert!(words.contains(&format!("Clustering tree of Reaching: {} clusters", m.n_clusters)), "{words}");

    // Other parameters: the paper's rule at thr 0.2, the 7 highest components, 8 trajectories.
    let params = ClusterParams::builder()
        .stop(StopRule::Paper)
        .threshold(0.2)
        .dims(7)
        .split_components(SplitComponents::Top)
        .min_split_size(8)
        .build()
        .unwrap();
    let c = howmodels_core::cluster::cluster_traj(&reaching, &params, &Preprocess::default()).unwrap();
    let out = tmp.path().join("paper");
    howmodels_plot::render_all(&c.model, Some(&reaching), None, &out).unwrap();
    let words = svg_words(&std::fs::read_to_string(out.join("fig8_tree.svg")).unwrap());
    assert!(
        words.contains(
            "Stop rule (the paper's): a node is a leaf when its cohesion is below thr = 0.2, when no \
             component's Hopkins index reaches 0.5, or below 8 trajectories."
        ),
        "{words}"
    );
    assert!(words.contains("Split: 2-means on the d = 7 components of highest Hopkins index"), "{words}");
    assert!(!words.contains("relative"), "{words}");
    let index = std::fs::read_to_string(out.join("index.html")).unwrap();
    assert!(index.contains("below thr = 0.2"), "the summary states the rule too");
}

#[test]
fn legends_name_the_classes_with_counts_and_the_rules_of_each_cluster() {
    let tmp = tempfile::tempdir().unwrap();
    let reaching = reaching_segments(&tmp.path().join("data"));
    // The class of a reach is its object (straight to the Cup, arched to the Plate).
    let classes: std::collections::HashMap<String, String> =
        reaching.iter().map(|s| (s.id.clone(), s.observables["objectActedOn"].clone())).collect();
    let params = ClusterParams::default();
    let r =
        experiment::run_action_with(&reaching, "Reaching", "reachModel", &["objectActedOn"], Some(&classes), &params)
            .unwrap();
    let out = tmp.path().join("fig");
    let facts = [("Data".to_string(), "two generated episodes".to_string())];
    let rendered = experiment::render_figures(&r, "the object", &facts, &out).unwrap();
    assert!(rendered.warnings.is_empty(), "{:?}", rendered.warnings);
    let fig1 = svg_words(&std::fs::read_to_string(out.join("fig1_trajectories_world.svg")).unwrap());
    let fig7 = svg_words(&std::fs::read_to_string(out.join("fig7_trajectories_preprocessed.svg")).unwrap());
    let tree = std::fs::read_to_string(out.join("fig8_tree.svg")).unwrap();
    assert_tree_fits(&tree);
    let tree = svg_words(&tree);
    for k in 1..=r.clustering.model.n_clusters {
        // the counts, from the clustering itself
        let mut counts: BTreeMap<&str, usize> = BTreeMap::new();
        for (s, a) in reaching.iter().zip(&r.clustering.assignments) {
            if a.cluster == k {
                *counts.entry(classes[&s.id].as_str()).or_default() += 1;
            }
        }
        let n: usize = counts.values().sum();
        let mut listed: Vec<(&str, usize)> = counts.into_iter().collect();
        listed.sort_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(b.0)));
        let classes_text: Vec<String> = listed.iter().map(|(c, k)| format!("{c} {k}")).collect();
        let mut legend = format!("cluster {k} (n={n}): {}", classes_text.join(", "));
        let rules: Vec<String> = r
            .model
            .rules
            .iter()
            .filter(|x| x.cluster == k)
            .map(|x| x.conditions.iter().map(|(o, v)| format!("{o} = {v}")).collect::<Vec<_>>().join(" and "))
            .collect();
        match rules.len() {
            0 => legend += "; no rule selects it",
            1 => legend += &format!("; rule: {}", rules[0]),
            _ => {}
        }
        assert!(fig1.contains(&legend), "`{legend}` not in Fig. 1:\n{fig1}");
        assert!(fig7.contains(&legend), "`{legend}` not in Fig. 7");
        let fir = svg_words(&std::fs::read_to_string(out.join(format!("fig2_fir_cluster_{k}.svg"))).unwrap());
        assert!(fir.contains(&legend), "`{legend}` not in Fig. 2 of cluster {k}");
        // the leaf: its majority class and purity
        let (top, top_n) = listed[0];
        let leaf = format!("cluster {k} · n = ");
        assert!(tree.contains(&leaf), "{tree}");
        let purity = format!("majority {top}: {top_n} of {n} ({:.0}%)", 100.0 * top_n as f64 / n as f64);
        assert!(tree.contains(&purity), "`{purity}` not in the tree:\n{tree}");
    }
    // Two families, one rule each: every cluster with a rule names its object.
    assert!(r.model.rules.iter().any(|x| x.conditions == [("objectActedOn".to_string(), "Cup".to_string())]));
    let index = std::fs::read_to_string(&rendered.index).unwrap();
    assert!(index.contains("<th>Data</th><td>two generated episodes</td>"), "the caller's facts");
    assert!(index.contains(&format!("{:.3} against the object (2 classes, 40 trajectories)", r.ari().unwrap())));
    assert!(
        index.contains("<thead><tr><th>objectActedOn</th><th>cluster</th><th>n</th><th>majority of the object</th>")
    );
    assert!(index.contains("<td>Cup</td>") && index.contains("objectActedOn = Cup → cluster"), "{index}");
    assert_eq!(index.matches("<figcaption>").count(), rendered.figures.len());
}

/// A balanced tree of `leaves` leaves over `components` components, every split on every
/// other component (the longest label the runs give).
fn wide_model(leaves: usize, components: usize) -> ClusterModel {
    fn node(ids: std::ops::Range<usize>, components: usize) -> Node {
        let n = ids.len();
        let leaf = Node {
            size: 10 * n,
            cohesion: 0.05 + 0.01 * n as f64,
            cohesion_error: 0.0,
            hopkins: vec![0.6; components],
            centroid_steps: vec![[0.0, 1.0, 0.0]; components],
            centroid_points: (0..=components).map(|k| [0.0, k as f64, 0.1 * ids.start as f64]).collect(),
            outliers: vec![],
            dims: vec![],
            split_test: None,
            cluster_id: Some(ids.start + 1),
            children: None,
        };
        if n == 1 {
            return leaf;
        }
        let mid = ids.start + n / 2;
        let (l, r) = (node(ids.start..mid, components), node(mid..ids.end, components));
        Node { cluster_id: None, dims: (0..components).step_by(2).collect(), children: Some(Box::new([l, r])), ..leaf }
    }
    let model = ClusterModel {
        version: howmodels_core::cluster::MODEL_VERSION,
        action: Some("Reaching".into()),
        preprocess: Preprocess::default(),
        params: ClusterParams::default(),
        components,
        n_clusters: leaves,
        root: node(0..leaves, components),
        promps: Vec::new(),
    };
    model.check().unwrap();
    model
}

#[test]
fn a_tree_of_forty_leaves_fits_a_page() {
    let tmp = tempfile::tempdir().unwrap();
    // HOWMODELS_KEEP_FIGURES=DIR keeps the figures in DIR/forty-leaves, to look at them.
    let out = std::env::var_os("HOWMODELS_KEEP_FIGURES")
        .map(|d| PathBuf::from(d).join("forty-leaves"))
        .unwrap_or_else(|| tmp.path().to_path_buf());
    let m = wide_model(40, 99);
    let r = howmodels_plot::render_all(&m, None, None, &out).unwrap();
    assert!(r.figures.iter().any(|f| f.file == "fig8_tree.svg"));
    let tree = std::fs::read_to_string(out.join("fig8_tree.svg")).unwrap();
    assert_tree_fits(&tree);
    let words = svg_words(&tree);
    for k in 1..=40 {
        assert!(words.contains(&format!("cluster {k} · n = 10 ")), "leaf {k}");
    }
    // every split's components, in runs of one: 1, 3, 5, ..., 99
    let odd: Vec<String> = (1..=99).step_by(2).map(|k| k.to_string()).collect();
    assert!(words.contains(&format!("split on 50 components: {}", odd.join(", "))), "{words}");
    assert_eq!(words.matches("split on 50 components").count(), 39);
}

#[test]
fn real_recordings_are_titled_by_their_tasks_with_classes_in_the_legends() {
    use howmodels_cli::mocap_experiment as mx;
    let Some(dir) = common::ue_adl() else { return };
    let e = mx::run(&dir, &howmodels_io::mocap::MocapOptions::default(), &ClusterParams::default(), false).unwrap();
    let tmp = tempfile::tempdir().unwrap();
    for (r, tasks) in [
        (&e.all, "CombingHair, Drinking, ReachAcross, ReachForward"),
        (e.reaching.as_ref().unwrap(), "ReachAcross, ReachForward"),
    ] {
        let out = tmp.path().join(r.segments.len().to_string());
        let rendered = experiment::render_figures(r, "task x arm", &[], &out).unwrap();
        for (f, title) in [
            ("fig1_trajectories_world.svg", format!("Fig. 1 · {tasks}: ")),
            ("fig7_trajectories_preprocessed.svg", format!("Fig. 7 · {tasks}: ")),
            ("fig8_tree.svg", format!("Fig. 8 · Clustering tree of {tasks}: ")),
            ("fig2_fir_cluster_1.svg", format!("Fig. 2 · {tasks}: cluster 1")),
        ] {
            let words = svg_words(&std::fs::read_to_string(out.join(f)).unwrap());
            assert!(words.starts_with(&title), "{f} is not titled by its tasks: {words}");
            assert!(!words.contains("Reaching"), "{f} calls the movements Reaching: {words}");
        }
        let tree = std::fs::read_to_string(out.join("fig8_tree.svg")).unwrap();
        assert_tree_fits(&tree);
        let tree = svg_words(&tree);
        let m = &r.clustering.model;
        assert!(tree.contains(&format!("floor 0.12) = {:.3}", m.cohesion_threshold())), "{tree}");
        let fig1 = svg_words(&std::fs::read_to_string(out.join("fig1_trajectories_world.svg")).unwrap());
        let families = r.families.as_ref().unwrap();
        for k in 1..=m.n_clusters {
            let mut counts: BTreeMap<&str, usize> = BTreeMap::new();
            for ((a, f), _) in r.clustering.assignments.iter().zip(families).zip(&r.segments) {
                if a.cluster == k {
                    *counts.entry(f.as_str()).or_default() += 1;
                }
            }
            let n: usize = counts.values().sum();
            let mut listed: Vec<(&str, usize)> = counts.into_iter().collect();
            listed.sort_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(b.0)));
            let first = format!("cluster {k} (n={n}): {} {}", listed[0].0, listed[0].1);
            assert!(fig1.contains(&first), "`{first}` not in the legend:\n{fig1}");
            for (c, count) in listed.iter().take(howmodels_plot::clusters::LEGEND_CLASSES) {
                assert!(fig1.contains(&format!("{c} {count}")), "{c} {count} of cluster {k}");
            }
            assert!(tree.contains(&format!("majority {}: {} of {n}", listed[0].0, listed[0].1)), "leaf {k}: {tree}");
        }
        let index = std::fs::read_to_string(&rendered.index).unwrap();
        assert!(index.contains(&format!("<h2>{tasks} (mocapTrajModel)</h2>")), "{index}");
        assert!(index.contains("<th>task</th><th>bodyPartsUsed</th><th>cluster</th>"));
        // a combination whose movements spread over clusters lists each with its count
        for row in r.model.table.iter().filter(|row| row.counts.len() > 1) {
            let mut counts: Vec<(&usize, &usize)> = row.counts.iter().collect();
            counts.sort_by(|a, b| b.1.cmp(a.1).then(a.0.cmp(b.0)));
            let cell: Vec<String> = counts.iter().map(|(c, k)| format!("{c} ({k})")).collect();
            let values: String = row.values.iter().map(|(_, v)| format!("<td>{v}</td>")).collect();
            assert!(index.contains(&format!("{values}<td>{}", cell.join(", "))), "{values}: {cell:?}");
        }
    }
}

#[test]
fn cli_plot_names_classes_and_rules_from_learn() {
    let tmp = tempfile::tempdir().unwrap();
    let data = tmp.path().join("data");
    dataset(&data);
    let learned = tmp.path().join("learned");
    let o = Command::new(exe())
        .arg("learn")
        .arg(&data)
        .args(["--observables", "objectActedOn", "--out"])
        .arg(&learned)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let figs = tmp.path().join("figs");
    let o = Command::new(exe())
        .arg("plot")
        .arg(learned.join("model.json"))
        .arg("--out")
        .arg(&figs)
        .arg("--input")
        .arg(&data)
        .args(["--classes", "objectActedOn", "--rules"])
        .arg(learned.join("action_model.json"))
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let fig1 = svg_words(&std::fs::read_to_string(figs.join("fig1_trajectories_world.svg")).unwrap());
    // straight reaches to the Cup and arched ones to the Plate: two clusters, a rule each
    assert!(fig1.contains(": Cup 20; rule: objectActedOn = Cup"), "{fig1}");
    assert!(fig1.contains(": Plate 20; rule: objectActedOn = Plate"), "{fig1}");
    let index = std::fs::read_to_string(figs.join("index.html")).unwrap();
    assert!(index.contains("<th>Adjusted Rand index</th><td>1.000 against objectActedOn (2 classes, 40 trajectories)"));
    assert!(index.contains("<h3>The learned table (Table I)</h3>"));

    // Rules of another model, with clusters this one does not have: an error naming the file.
    let few = tmp.path().join("few.jsonl");
    let segs = reaching_segments(&tmp.path().join("data2"));
    howmodels_io::segments::write_segments(&few, &segs[..5]).unwrap();
    let one = tmp.path().join("one.json");
    let o = Command::new(exe()).arg("cluster").arg(&few).arg("--out").arg(&one).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let o = Command::new(exe())
        .arg("plot")
        .arg(&one)
        .arg("--out")
        .arg(tmp.path().join("bad"))
        .arg("--rules")
        .arg(learned.join("action_model.json"))
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(e.contains("action_model.json") && e.contains("is not a cluster of"), "{e}");
}
