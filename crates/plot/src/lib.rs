//! The paper's figures as SVG (plotters), for any model written by `howmodels cluster`.
//!
//! One module per figure:
//! * [`trajectories`]: Fig. 1 / Fig. 7, the trajectories coloured by cluster in a top and a side
//!   view, once as raw world-frame points (with the mean end point per `objectActedOn` marked as
//!   the object's position: the data has no object coordinates) and once preprocessed (shoulder
//!   frame, end points aligned) with the cluster centroids;
//! * [`fir`]: Fig. 2, the "fir branch" of each cluster: the centroid path with the members' unit
//!   step vectors delta as needles;
//! * [`hopkins`]: Fig. 4 (right), the Hopkins index per component of every inner node, with the
//!   0.5 line and the chosen components marked;
//! * [`tree`]: Fig. 8, the clustering tree as an indented tree that fits a page: size, cohesion
//!   and split components of every node, cluster id (and majority class) of every leaf, the
//!   stop rule and parameters the model holds in its title.
//!
//! Components are numbered from 1 in every figure, as in the paper (the model stores them from
//! 0: component `k` of a figure is `node.dims[..] == k - 1`). [`render`] writes every figure
//! and an `index.html` report ([`index`]): a summary (counts, ARI, the learned table) and the
//! figures with one-line captions. What the figures say beyond the model comes with
//! [`Inputs`]: the segments, their clusters, their known classes (legends list each cluster's
//! classes with counts, the tree's leaves their majority class) and the learned rules (legends
//! name the rule that selects each cluster). [`render_all`] is [`render`] with segments and
//! assignments only.
//!
//! # Example
//!
//! ```
//! use howmodels_core::cluster::{cluster_traj, ClusterParams};
//! use howmodels_core::eval::families::{families, ALL};
//! use howmodels_core::Preprocess;
//!
//! let (segments, _) = families(&ALL, 20, 0, 1);
//! let c = cluster_traj(&segments, &ClusterParams::default(), &Preprocess::default())?;
//! let out = std::env::temp_dir().join(format!("howmodels-plot-doc-{}", std::process::id()));
//! let rendered = howmodels_plot::render_all(&c.model, Some(&segments), None, &out)?;
//! assert!(rendered.index.exists() && !rendered.figures.is_empty());
//! std::fs::remove_dir_all(&out)?;
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod clusters;
mod corridor;
pub mod describe;
pub mod error;
pub mod fir;
pub mod hopkins;
pub mod index;
pub mod legend;
pub mod style;
pub mod trajectories;
pub mod tree;

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

pub use clusters::ClusterInfo;
pub use error::{Error, Result};
use howmodels_core::cluster::ClusterModel;
use howmodels_core::gram::ActionModel;
use howmodels_core::trajectory::{Point, Segment};
pub use index::{Section, Summary};

/// A written figure: its file name inside the output directory and its caption.
#[derive(Clone, Debug, PartialEq)]
pub struct Figure {
    /// File name (no directory).
    pub file: String,
    /// Caption for index.html (one sentence).
    pub caption: String,
}

/// One input segment with its cluster and preprocessed points.
#[derive(Clone, Debug)]
pub struct Member<'a> {
    /// The segment as read.
    pub segment: &'a Segment,
    /// Its leaf cluster id.
    pub cluster: usize,
    /// Its points after the model's preprocessing (`components + 1` of them).
    pub pre: Vec<Point>,
}

/// Members of the model's clusters: every segment the model can preprocess, with its cluster
/// from `assignments` (segment id -> cluster) or, when it is not there, from CLASSIFYTRAJ.
/// Segments that cannot be preprocessed are left out; returns the members and warnings.
pub fn members<'a>(
    model: &ClusterModel,
    segments: &'a [Segment],
    assignments: Option<&BTreeMap<String, usize>>,
) -> (Vec<Member<'a>>, Vec<String>) {
    let mut out = Vec::new();
    let mut warnings = Vec::new();
    let mut unusable = Vec::new();
    let mut classified = 0usize;
    for seg in segments {
        let pre = match model.preprocess.apply(seg) {
            Ok(p) if p.len() == model.components + 1 => p,
            Ok(p) => {
                unusable.push(format!(
                    "{} ({} points after preprocessing, the model has {})",
                    seg.id,
                    p.len(),
                    model.components + 1
                ));
                continue;
            }
            Err(e) => {
                unusable.push(e.to_string());
                continue;
            }
        };
        let cluster = match assignments.and_then(|a| a.get(&seg.id)) {
            Some(&c) => c,
            None => match model.classify_points(&pre, None) {
                Ok(c) => {
                    classified += 1;
                    c.cluster
                }
                Err(e) => {
                    unusable.push(format!("{}: {e}", seg.id));
                    continue;
                }
            },
        };
        out.push(Member { segment: seg, cluster, pre });
    }
    if assignments.is_some() && classified > 0 {
        warnings.push(format!("{classified} segment(s) not in the assignments file were classified with the model"));
    }
    if !unusable.is_empty() {
        warnings.push(format!("{} segment(s) left out of the figures, e.g. {}", unusable.len(), unusable[0]));
    }
    (out, warnings)
}

/// What the figures and the report know beyond the model. Everything is optional; each item
/// adds to the figures what it can.
#[derive(Clone, Copy, Debug, Default)]
pub struct Inputs<'a> {
    /// The segments to draw: the trajectory figures (Fig. 1, 7) and the fir branches' needles
    /// need them.
    pub segments: Option<&'a [Segment]>,
    /// Segment id -> cluster; segments not in it are classified with the model (CLASSIFYTRAJ).
    pub assignments: Option<&'a BTreeMap<String, usize>>,
    /// Segment id -> its known class (a simulator's family, a recording's task and arm): the
    /// legends list each cluster's classes with counts, the tree's leaves show their majority
    /// class and purity, the summary the adjusted Rand index and each table row's class.
    pub classes: Option<&'a BTreeMap<String, String>>,
    /// What the classes are, for the summary (`the simulator's families`, `task x arm`).
    pub class_kind: Option<&'a str>,
    /// The rules learned for the clusters: the legends name the rules that select each cluster,
    /// the summary prints the learned table and the rules.
    pub rules: Option<&'a ActionModel>,
    /// What was clustered, for the titles; by default [`subject`] of the segments.
    pub subject: Option<&'a str>,
    /// Facts for the top of the summary, as (label, text): where the data came from, ...
    pub facts: &'a [(String, String)],
}

/// What every figure is drawn from.
#[derive(Clone, Debug)]
pub struct Scene<'a> {
    /// The model.
    pub model: &'a ClusterModel,
    /// The input segments with their clusters, when segments were given.
    pub members: Option<&'a [Member<'a>]>,
    /// Every cluster described (classes, rules), in id order.
    pub infos: Vec<ClusterInfo>,
    /// What was clustered, for the titles.
    pub subject: String,
}

/// The observable that names a segment's task (motion capture labels it: `ReachForward`,
/// `Drinking`, ...; the segments' action is then the same for all, e.g. `Reaching`).
pub const TASK: &str = howmodels_core::trajectory::observable::TASK;

/// What was clustered, for the figures' titles: the tasks of the segments when every segment
/// has one ([`TASK`], sorted, joined by commas), else their actions, else the model's action.
pub fn subject(model: &ClusterModel, segments: Option<&[Segment]>) -> String {
    let segs = segments.unwrap_or(&[]);
    let tasks: Option<BTreeSet<&str>> =
        segs.iter().map(|s| s.observables.get(TASK).map(String::as_str).filter(|t| !t.is_empty())).collect();
    if let Some(t) = tasks.filter(|t| !t.is_empty()) {
        return t.into_iter().collect::<Vec<_>>().join(", ");
    }
    let actions: BTreeSet<&str> = segs.iter().map(|s| s.action.as_str()).filter(|a| !a.is_empty()).collect();
    if !actions.is_empty() {
        return actions.into_iter().collect::<Vec<_>>().join(", ");
    }
    model.action.clone().unwrap_or_else(|| "all actions".to_string())
}

/// What [`render`] wrote.
#[derive(Clone, Debug, PartialEq)]
pub struct Rendered {
    /// The figures, in the order of index.html.
    pub figures: Vec<Figure>,
    /// The index page.
    pub index: PathBuf,
    /// The summary at its top (for a report of several models: [`index::write_page`]).
    pub summary: Summary,
    /// Things the user should know (segments left out, figures without data).
    pub warnings: Vec<String>,
}

/// Writes every figure of `model` into `out` (created if needed) and `index.html`, a report of
/// the summary and the figures (see [`Inputs`] for what each input adds).
pub fn render(model: &ClusterModel, inputs: &Inputs, out: &Path) -> Result<Rendered> {
    std::fs::create_dir_all(out).map_err(|e| Error::io(out, e))?;
    let mut warnings = Vec::new();
    let members = match inputs.segments {
        Some(s) => {
            let (m, w) = members(model, s, inputs.assignments);
            warnings.extend(w);
            if m.is_empty() {
                warnings.push("no input segment could be drawn: trajectory figures left out".into());
            }
            Some(m)
        }
        None => None,
    };
    let scene = Scene {
        model,
        members: members.as_deref(),
        infos: clusters::infos(model, members.as_deref(), inputs.classes, inputs.rules),
        subject: inputs.subject.map_or_else(|| subject(model, inputs.segments), str::to_string),
    };
    let mut figures = vec![tree::draw(model, &scene.subject, &scene.infos, out)?];
    if let Some(m) = scene.members.filter(|m| !m.is_empty()) {
        figures.push(trajectories::world(&scene, m, out)?);
        figures.push(trajectories::preprocessed(&scene, m, out)?);
    }
    figures.push(hopkins::draw(model, out)?);
    figures.extend(fir::all(&scene, out)?);
    let summary = index::summarise(&scene, inputs);
    let title = format!("How-model of {}", scene.subject);
    let rendered = Rendered { figures, index: out.join("index.html"), summary, warnings };
    index::write_page(&rendered.index, &title, &[], &[Section { dir: String::new(), rendered: &rendered }])?;
    Ok(rendered)
}

/// [`render`] with the segments and their clusters only (no classes, no rules).
pub fn render_all(
    model: &ClusterModel,
    segments: Option<&[Segment]>,
    assignments: Option<&BTreeMap<String, usize>>,
    out: &Path,
) -> Result<Rendered> {
    render(model, &Inputs { segments, assignments, ..Inputs::default() }, out)
}

/// A node's name by its path from the root: `root`, `root/L`, `root/R/L`, ...; in pre-order.
/// Past 12 levels, runs of one side are counted (`root/L/R×14/L`) so that names stay short.
pub fn node_names(model: &ClusterModel) -> Vec<(String, &howmodels_core::Node)> {
    fn go<'a>(n: &'a howmodels_core::Node, path: String, out: &mut Vec<(String, &'a howmodels_core::Node)>) {
        out.push((path.clone(), n));
        if let Some(ch) = &n.children {
            go(&ch[0], format!("{path}L"), out);
            go(&ch[1], format!("{path}R"), out);
        }
    }
    let mut out = Vec::new();
    go(&model.root, String::new(), &mut out);
    out.into_iter().map(|(path, n)| (path_name(&path), n)).collect()
}

/// `root/L/R` from the path `LR` (see [`node_names`]).
fn path_name(path: &str) -> String {
    let mut name = String::from("root");
    if path.len() <= 12 {
        for c in path.chars() {
            name.push('/');
            name.push(c);
        }
        return name;
    }
    let b = path.as_bytes();
    let mut i = 0;
    while i < b.len() {
        let j = (i..b.len()).find(|&j| b[j] != b[i]).unwrap_or(b.len());
        name.push('/');
        name.push(b[i] as char);
        if j - i > 1 {
            name += &format!("×{}", j - i);
        }
        i = j;
    }
    name
}

#[cfg(test)]
mod tests {
    use super::path_name;

    #[test]
    fn node_names_are_paths_counted_when_deep() {
        assert_eq!(path_name(""), "root");
        assert_eq!(path_name("LRR"), "root/L/R/R");
        assert_eq!(path_name("LRRRRRRRRRRRRRRL"), "root/L/R×14/L");
    }
}
