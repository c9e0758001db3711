//! Paper VI: the experiment end to end, on episodes in the TUM Kitchen layout: segments ->
//! clusters (Reaching and LoweringAnObject) -> learned rules (Table I) -> OWL -> figures, with
//! the adjusted Rand index against a simulator's ground truth where one is given.

use std::collections::{BTreeMap, HashMap};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use crate::error::{Error, Result};
use howmodels_core::cluster::Clustering;
use howmodels_core::eval::adjusted_rand_index;
use howmodels_core::gram::{self, ActionModel, LearnParams, Spec, TRAJECTORY_MEAN};
use howmodels_core::trajectory::observable;
use howmodels_core::{
    learn_how_model, ClusterModel, ClusterParams, HowModel, HowModelParams, Node, Preprocess, Segment,
};
use howmodels_kb::owl;

/// The observables of the paper's models.
pub const OBSERVABLES: [&str; 2] = [observable::OBJECT_ACTED_ON, observable::BODY_PARTS_USED];

/// The actions the paper clusters, with the names of their models.
pub const ACTIONS: [(&str, &str); 2] = [("Reaching", "reachTrajModel"), ("LoweringAnObject", "lowerTrajModel")];

/// A combination of observable values, its majority ground-truth family and its learned cluster.
pub type StructureRow = (Vec<String>, String, usize);

/// One action's results.
#[derive(Clone, Debug)]
pub struct ActionResult {
    pub action: String,
    pub spec: Spec,
    pub segments: Vec<Segment>,
    pub clustering: Clustering,
    pub model: ActionModel,
    /// Ground-truth family of every segment (same order), when known.
    pub families: Option<Vec<String>>,
    /// Time to cluster and learn.
    pub took: Duration,
}

impl ActionResult {
    /// Adjusted Rand index of the clusters against the ground-truth families.
    pub fn ari(&self) -> Option<f64> {
        let f = self.families.as_ref()?;
        let got: Vec<usize> = self.clustering.assignments.iter().map(|a| a.cluster).collect();
        Some(adjusted_rand_index(&got, f))
    }

    /// The ground-truth structure of the table: for each observed combination of observable
    /// values, its majority family, and whether the learned table groups the combinations as
    /// the families do (same partition of the combinations).
    pub fn structure(&self) -> Option<(Vec<StructureRow>, bool)> {
        let fams = self.families.as_ref()?;
        let mut by_combo: BTreeMap<Vec<String>, BTreeMap<&str, usize>> = BTreeMap::new();
        for (s, f) in self.segments.iter().zip(fams) {
            let key: Vec<String> = self
                .spec
                .observables
                .iter()
                .map(|o| s.observables.get(o).cloned().unwrap_or_else(|| gram::UNKNOWN.into()))
                .collect();
            *by_combo.entry(key).or_default().entry(f.as_str()).or_default() += 1;
        }
        let learned: HashMap<Vec<String>, usize> =
            self.model.table.iter().map(|r| (r.values.iter().map(|(_, v)| v.clone()).collect(), r.cluster)).collect();
        let rows: Vec<StructureRow> = by_combo
            .into_iter()
            .map(|(k, counts)| {
                let fam = counts
                    .iter()
                    .max_by_key(|(f, c)| (**c, std::cmp::Reverse(**f)))
                    .map(|(f, _)| f.to_string())
                    .unwrap_or_default();
                let cl = learned.get(&k).copied().unwrap_or(0);
                (k, fam, cl)
            })
            .collect();
        let fam_labels: Vec<&str> = rows.iter().map(|r| r.1.as_str()).collect();
        let cl_labels: Vec<usize> = rows.iter().map(|r| r.2).collect();
        let same = adjusted_rand_index(&fam_labels, &cl_labels) > 0.999;
        Some((rows, same))
    }
}

/// Clusters the segments of `action` and learns its model (observables [`OBSERVABLES`]).
pub fn run_action(
    segments: &[Segment],
    action: &str,
    name: &str,
    families: Option<&HashMap<String, String>>,
    params: &ClusterParams,
) -> Result<ActionResult> {
    run_action_with(segments, action, name, &OBSERVABLES, families, params)
}

/// [`run_action`] with the observables the rules are learned from.
pub fn run_action_with(
    segments: &[Segment],
    action: &str,
    name: &str,
    observables: &[&str],
    families: Option<&HashMap<String, String>>,
    params: &ClusterParams,
) -> Result<ActionResult> {
    let segs: Vec<Segment> = segments.iter().filter(|s| s.action == action).cloned().collect();
    if segs.len() < 2 {
        return Err(howmodels_core::Error::Training {
            model: action.to_string(),
            message: format!("{} segment(s): at least two are needed", segs.len()),
        }
        .into());
    }
    let t = Instant::now();
    let spec = Spec::new(name, action, observables);
    let spec = Spec { predictable: TRAJECTORY_MEAN.into(), ..spec };
    let hm_params =
        HowModelParams { cluster: params, preprocess: &Preprocess::default(), learn: &LearnParams::default() };
    let HowModel { clustering, model } = learn_how_model(&segs, &spec, hm_params, &|_| {})?;
    let took = t.elapsed();
    let families = families.map(|f| segs.iter().map(|s| f.get(&s.id).cloned().unwrap_or_else(|| "?".into())).collect());
    Ok(ActionResult { action: action.into(), spec, segments: segs, clustering, model, families, took })
}

/// Reads a simulator's `ground_truth.csv` (`episode,hand,action,start,end,objectActedOn,family`)
/// into segment id -> family (ids as the TUM loader makes them).
pub fn read_ground_truth(path: &Path) -> Result<HashMap<String, String>> {
    let file = path.display().to_string();
    let mut rdr = csv::Reader::from_path(path).map_err(|e| Error::io(path, std::io::Error::other(e)))?;
    let headers = rdr.headers().map_err(|e| Error::parse(&file, 1, e.to_string()))?.clone();
    let col = |name: &str| {
        headers.iter().position(|h| h == name).ok_or_else(|| Error::parse(&file, 1, format!("no column `{name}`")))
    };
    let (e, h, s, f) = (col("episode")?, col("hand")?, col("start")?, col("family")?);
    let mut out = HashMap::new();
    for (i, rec) in rdr.records().enumerate() {
        let rec = rec.map_err(|err| Error::parse(&file, i + 2, err.to_string()))?;
        let start: i64 = rec[s]
            .parse()
            .map_err(|_| Error::parse(&file, i + 2, format!("column start: `{}` is not an integer", &rec[s])))?;
        out.insert(howmodels_io::tum::segment_id(&rec[e], &rec[h], start), rec[f].to_string());
    }
    Ok(out)
}

/// The clustering tree as text, as Fig. 8 draws it (components 1-based as in the paper).
pub fn tree_text(model: &ClusterModel) -> String {
    fn go(n: &Node, depth: usize, s: &mut String) {
        let pad = "  ".repeat(depth);
        match (&n.children, n.cluster_id) {
            (Some(ch), _) => {
                let dims: Vec<String> = n.dims.iter().map(|d| (d + 1).to_string()).collect();
                let _ = writeln!(s, "{pad}{{{}}}  n={} cohesion={:.3}", dims.join(", "), n.size, n.cohesion);
                go(&ch[0], depth + 1, s);
                go(&ch[1], depth + 1, s);
            }
            (None, id) => {
                let _ = writeln!(s, "{pad}cluster {}  n={} cohesion={:.3}", id.unwrap_or(0), n.size, n.cohesion);
            }
        }
    }
    let mut s = String::new();
    go(&model.root, 0, &mut s);
    s
}

/// The Table-I view of a model: one row per observed (bodyPartsUsed, objectActedOn), grouped by
/// hand as the paper prints it, with the learned cluster and, when known, the family.
pub fn table_one(r: &ActionResult) -> String {
    let mut s = String::new();
    let structure = r.structure();
    let fam_of: HashMap<Vec<String>, String> = structure
        .as_ref()
        .map(|(rows, _)| rows.iter().map(|(k, f, _)| (k.clone(), f.clone())).collect())
        .unwrap_or_default();
    let (oi, hi) = (0usize, 1usize); // OBSERVABLES order: objectActedOn (or the task), bodyPartsUsed
    let _ = writeln!(
        s,
        "{:<14}{:<20}{:<10}{:<8}{}",
        r.spec.observables[hi],
        r.spec.observables[oi],
        "Cluster",
        "n",
        if structure.is_some() { "ground truth family" } else { "" }
    );
    let mut rows: Vec<_> = r.model.table.iter().collect();
    rows.sort_by(|a, b| (&a.values[hi].1, &a.values[oi].1).cmp(&(&b.values[hi].1, &b.values[oi].1)));
    let mut last_hand = String::new();
    for row in rows {
        let hand = &row.values[hi].1;
        let shown = if *hand == last_hand { String::new() } else { hand.clone() };
        last_hand = hand.clone();
        let key: Vec<String> = row.values.iter().map(|(_, v)| v.clone()).collect();
        let _ = writeln!(
            s,
            "{:<14}{:<20}{:<10}{:<8}{}",
            shown,
            row.values[oi].1,
            row.cluster,
            row.support,
            fam_of.get(&key).cloned().unwrap_or_default()
        );
    }
    s
}

/// The printed report of one action.
pub fn report(r: &ActionResult) -> String {
    let mut s = String::new();
    let c = &r.clustering;
    let outliers = c.assignments.iter().filter(|a| a.outlier).count();
    let _ = writeln!(
        s,
        "== {} ({}): {} segments, {} clusters, {} outliers{}",
        r.action,
        r.spec.name,
        r.segments.len(),
        c.model.n_clusters,
        outliers,
        r.ari().map(|a| format!(", adjusted Rand index vs. families {a:.3}")).unwrap_or_default()
    );
    let _ = writeln!(s, "\nClustering tree (Fig. 8; Hopkins components 1-based):\n{}", tree_text(&c.model));
    let _ = writeln!(s, "Extensional action model (Table I):\n{}", table_one(r));
    let _ = writeln!(s, "Rules:\n{}", r.model.rules_text());
    if let Some((_, same)) = r.structure() {
        let _ = writeln!(
            s,
            "Learned table groups (hand, object) as the ground-truth families do: {}\n",
            if same { "yes" } else { "no" }
        );
    }
    s
}

/// What a robot gets for each context of the learned table (docs/promp.md): the first training
/// movement of that context gives a start and a goal (its preprocessed first and last points,
/// the model's frame), the context selects the cluster, and the cluster's primitive is
/// conditioned on both. One line per context: the selected cluster, the conditioned path's end
/// error (0: the goal is met exactly) and start error, its RMS distance to that movement, and
/// the corridor's width (2 sd along its widest axis) on average and at its widest, in the
/// data's units. Empty without primitives.
pub fn robot_paths(r: &ActionResult) -> Result<String> {
    let clusters = &r.clustering.model;
    let mut s = String::new();
    if clusters.promps.is_empty() {
        return Ok(s);
    }
    let dist =
        |a: &[f64; 3], b: &[f64; 3]| ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt();
    let _ = writeln!(s, "Paths a robot gets (the cluster's primitive conditioned on a movement's start and goal):");
    let mut rows: Vec<_> = r.model.table.iter().collect();
    rows.sort_by(|a, b| a.values.cmp(&b.values));
    for row in rows {
        let ctx: BTreeMap<String, String> = row.values.iter().cloned().collect();
        let Some(seg) =
            r.segments.iter().find(|sg| r.spec.observables.iter().all(|o| sg.observables.get(o) == ctx.get(o)))
        else {
            continue;
        };
        let pts = clusters.preprocess.apply(seg)?;
        let (Some(first), Some(last)) = (pts.first(), pts.last()) else { continue };
        let req = gram::PathRequest::to(*last).from(*first);
        let (sel, Some(c)) = gram::select_path(&r.model, clusters, &ctx, &req)? else { continue };
        let end = dist(c.mean.last().expect("points"), last);
        let start = dist(&c.mean[0], first);
        let n = c.mean.len().min(pts.len());
        let rms = if c.mean.len() == pts.len() {
            (c.mean.iter().zip(&pts).map(|(a, b)| dist(a, b).powi(2)).sum::<f64>() / n as f64).sqrt()
        } else {
            f64::NAN
        };
        let w = c.width();
        let mean_w = w.iter().sum::<f64>() / w.len() as f64;
        let max_w = w.iter().copied().fold(0.0, f64::max);
        let context: Vec<String> = row.values.iter().map(|(o, v)| format!("{o}={v}")).collect();
        let _ = writeln!(
            s,
            "  {} -> cluster {}: end error {end:.6}, start error {start:.6}, RMS to the movement {rms:.4}, \
             corridor width mean {mean_w:.4} max {max_w:.4}",
            context.join(","),
            sel.cluster.unwrap_or(0),
        );
    }
    s.push('\n');
    Ok(s)
}

/// Writes the OWL of a learned model as Turtle and RDF/XML into `dir`; returns the paths.
pub fn write_owl(r: &ActionResult, dir: &Path) -> Result<Vec<PathBuf>> {
    Ok(write_owl_counted(r, dir)?.0)
}

/// [`write_owl`], also returning the number of triples written (the same in both files).
pub fn write_owl_counted(r: &ActionResult, dir: &Path) -> Result<(Vec<PathBuf>, usize)> {
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let triples = owl::model_triples(&r.spec, &r.model, &r.clustering.model);
    let ttl = dir.join(format!("{}.ttl", r.spec.name));
    let xml = dir.join(format!("{}.owl", r.spec.name));
    std::fs::write(&ttl, owl::to_turtle(&triples)?).map_err(|e| Error::io(&ttl, e))?;
    std::fs::write(&xml, owl::to_rdf_xml(&triples)?).map_err(|e| Error::io(&xml, e))?;
    Ok((vec![ttl, xml], triples.len()))
}

/// The observed shares of a trajectory the held-out evaluation reports.
pub const FRACTIONS: [f64; 6] = [0.1, 0.2, 0.33, 0.5, 0.75, 1.0];

/// Share of an action's segments held out by [`holdout_eval`].
pub const HELD_OUT: f64 = 0.25;

/// The held-out evaluation of human use (paper V, VI-A: the cluster is decided early in the
/// motion).
#[derive(Clone, Debug)]
pub struct HoldoutEval {
    pub action: String,
    /// Segments clustered and learned on.
    pub train: usize,
    /// Clusters of the model learned on them.
    pub clusters: usize,
    /// One row per fraction, on the held-out segments.
    pub rows: Vec<gram::FractionAccuracy>,
}

/// Splits `action`'s segments with [`gram::holdout_split`] (share [`HELD_OUT`], `seed`),
/// clusters and learns on the training part as [`run_action`] does, and evaluates
/// [`gram::accuracy_by_fraction`] at `fractions` on the held-out part.
pub fn holdout_eval(
    segments: &[Segment],
    action: &str,
    name: &str,
    params: &ClusterParams,
    seed: u64,
    fractions: &[f64],
) -> Result<HoldoutEval> {
    let segs: Vec<&Segment> = segments.iter().filter(|s| s.action == action).collect();
    let (train, test) = gram::holdout_split(segs.len(), HELD_OUT, seed)?;
    let train: Vec<Segment> = train.iter().map(|&i| segs[i].clone()).collect();
    let test: Vec<Segment> = test.iter().map(|&i| segs[i].clone()).collect();
    let r = run_action(&train, action, name, None, params)?;
    let rows = gram::accuracy_by_fraction(&r.model, &r.clustering.model, &test, fractions)?;
    Ok(HoldoutEval { action: action.into(), train: train.len(), clusters: r.clustering.model.n_clusters, rows })
}

/// The table of a [`HoldoutEval`].
pub fn holdout_text(e: &HoldoutEval) -> String {
    let mut s = String::new();
    let n = e.rows.first().map_or(0, |r| r.n);
    let _ = writeln!(
        s,
        "Human use, held out: {} ({} clusters learned on {} segments, {} held out):",
        e.action, e.clusters, e.train, n
    );
    let obs: Vec<&String> = e.rows.first().map(|r| r.observable_accuracy.keys().collect()).unwrap_or_default();
    let _ = write!(s, "{:<10}{:<8}{:<10}", "fraction", "known", "cluster");
    for o in &obs {
        let _ = write!(s, "{o:<16}");
    }
    let _ = writeln!(s);
    for r in &e.rows {
        let _ = write!(s, "{:<10}{:<8}{:<10.3}", r.fraction, r.known, r.cluster_accuracy);
        for o in &obs {
            let _ = write!(s, "{:<16.3}", r.observable_accuracy[*o]);
        }
        let _ = writeln!(s);
    }
    let _ = writeln!(s, "(cluster: share assigned the cluster of the full trajectory; observables: share whose most probable value in that cluster is the actual one)");
    s
}

/// The figures of `r` in `dir` with all the report knows of it: the ground truth as the
/// classes (`class_kind` names them), the learned rules, the number of outliers and `facts`
/// (where the data came from, ...) for the summary.
pub fn render_figures(
    r: &ActionResult,
    class_kind: &str,
    facts: &[(String, String)],
    dir: &Path,
) -> Result<howmodels_plot::Rendered> {
    let assignments: BTreeMap<String, usize> =
        r.clustering.assignments.iter().map(|a| (a.id.clone(), a.cluster)).collect();
    let classes: Option<BTreeMap<String, String>> =
        r.families.as_ref().map(|f| r.segments.iter().zip(f).map(|(s, f)| (s.id.clone(), f.clone())).collect());
    let outliers = r.clustering.assignments.iter().filter(|a| a.outlier).count();
    let mut facts = facts.to_vec();
    facts.push((
        "Outliers".into(),
        format!("{outliers} removed by eq. 12 while the tree was built (then classified like unseen trajectories)"),
    ));
    let inputs = howmodels_plot::Inputs {
        segments: Some(&r.segments),
        assignments: Some(&assignments),
        classes: classes.as_ref(),
        class_kind: Some(class_kind),
        rules: Some(&r.model),
        subject: None,
        facts: &facts,
    };
    Ok(howmodels_plot::render(&r.clustering.model, &inputs, dir)?)
}

/// Writes the report `out/index.html`: `title`, the `intro` paragraphs, and a section (summary
/// and figures) for every rendered model, whose figures are in the given directory under `out`.
pub fn write_index(
    out: &Path,
    title: &str,
    intro: &[String],
    rendered: &[(PathBuf, howmodels_plot::Rendered)],
) -> Result<PathBuf> {
    let sections: Vec<howmodels_plot::Section> = rendered
        .iter()
        .map(|(dir, r)| {
            let rel = dir.strip_prefix(out).unwrap_or(dir);
            let rel: Vec<String> = rel.components().map(|c| c.as_os_str().to_string_lossy().into_owned()).collect();
            let mut d = rel.join("/");
            if !d.is_empty() {
                d.push('/');
            }
            howmodels_plot::Section { dir: d, rendered: r }
        })
        .collect();
    let p = out.join("index.html");
    howmodels_plot::index::write_page(&p, title, intro, &sections)?;
    Ok(p)
}

#[cfg(test)]
mod tests {
    use super::*;
    use howmodels_synth::SynthParams;

    #[test]
    fn holdout_eval_is_seeded_and_exact_on_whole_trajectories() {
        let dir = tempfile::tempdir().unwrap();
        let p = SynthParams { episodes: 6, subjects: 2, seed: 3, ..SynthParams::default() };
        howmodels_synth::write_dataset(dir.path(), &p).unwrap();
        let segs = howmodels_io::tum::read_dataset(dir.path()).unwrap().segments;
        let params = ClusterParams::builder().seed(3).build().unwrap();
        let e = holdout_eval(&segs, "Reaching", "reachTrajModel", &params, 3, &FRACTIONS).unwrap();
        let reaching = segs.iter().filter(|s| s.action == "Reaching").count();
        assert_eq!(e.rows.len(), FRACTIONS.len());
        assert_eq!(e.train + e.rows[0].n, reaching);
        assert_eq!(e.rows[0].n, (HELD_OUT * reaching as f64).round() as usize);
        assert!(e.rows.windows(2).all(|w| w[0].known <= w[1].known));
        // The whole trajectory is classified as the whole trajectory.
        assert_eq!(e.rows.last().unwrap().cluster_accuracy, 1.0);
        assert!(e
            .rows
            .iter()
            .all(|r| (0.0..=1.0).contains(&r.cluster_accuracy) && r.observable_accuracy.len() == OBSERVABLES.len()));
        let again = holdout_eval(&segs, "Reaching", "reachTrajModel", &params, 3, &FRACTIONS).unwrap();
        assert_eq!(again.rows, e.rows);
        let text = holdout_text(&e);
        assert!(text.contains("objectActedOn") && text.lines().count() == FRACTIONS.len() + 3, "{text}");
        assert!(holdout_eval(&segs, "NoSuchAction", "m", &params, 3, &FRACTIONS).is_err());
    }
}
