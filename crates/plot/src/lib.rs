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
//! * [`tree`]: Fig. 8, the clustering tree with the dims of the inner nodes and the cluster ids
//!   of the leaves.
//!
//! Components are numbered from 1 in every figure, as in the paper (the model stores them from
//! 0: component `k` of a figure is `node.dims[..] == k - 1`). [`render_all`] writes every figure
//! and an `index.html` that shows them with captions.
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

pub mod error;
pub mod fir;
pub mod hopkins;
pub mod index;
pub mod style;
pub mod trajectories;
pub mod tree;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

pub use error::{Error, Result};
use howmodels_core::cluster::ClusterModel;
use howmodels_core::trajectory::{Point, Segment};

/// A written figure: its file name inside the output directory and its caption.
#[derive(Clone, Debug, PartialEq)]
pub struct Figure {
    /// File name (no directory).
    pub file: String,
    /// Caption for index.html.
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

/// What [`render_all`] wrote.
#[derive(Clone, Debug, PartialEq)]
pub struct Rendered {
    /// The figures, in the order of index.html.
    pub figures: Vec<Figure>,
    /// The index page.
    pub index: PathBuf,
    /// Things the user should know (segments left out, figures without data).
    pub warnings: Vec<String>,
}

/// Writes every figure of `model` into `out` (created if needed) and `index.html`. With
/// `segments`, the trajectory figures and the fir branches' needles are drawn from them (their
/// clusters from `assignments` where given, else classified with the model); without, only the
/// figures of the model itself (centroids, Hopkins indices, tree).
pub fn render_all(
    model: &ClusterModel,
    segments: Option<&[Segment]>,
    assignments: Option<&BTreeMap<String, usize>>,
    out: &Path,
) -> Result<Rendered> {
    std::fs::create_dir_all(out).map_err(|e| Error::io(out, e))?;
    let mut warnings = Vec::new();
    let mut figures = Vec::new();
    let members = match segments {
        Some(s) => {
            let (m, w) = members(model, s, assignments);
            warnings.extend(w);
            if m.is_empty() {
                warnings.push("no input segment could be drawn: trajectory figures left out".into());
            }
            Some(m)
        }
        None => None,
    };
    if let Some(m) = members.as_deref().filter(|m| !m.is_empty()) {
        figures.push(trajectories::world(model, m, out)?);
        figures.push(trajectories::preprocessed(model, m, out)?);
    }
    figures.extend(fir::all(model, members.as_deref(), out)?);
    figures.push(hopkins::draw(model, out)?);
    figures.push(tree::draw(model, out)?);
    let index = index::write(model, &figures, out)?;
    Ok(Rendered { figures, index, warnings })
}

/// A node's name by its path from the root: `root`, `root/L`, `root/R/L`, ...
pub fn node_names(model: &ClusterModel) -> Vec<(String, &howmodels_core::Node)> {
    fn go<'a>(n: &'a howmodels_core::Node, name: String, out: &mut Vec<(String, &'a howmodels_core::Node)>) {
        out.push((name.clone(), n));
        if let Some(ch) = &n.children {
            go(&ch[0], format!("{name}/L"), out);
            go(&ch[1], format!("{name}/R"), out);
        }
    }
    let mut out = Vec::new();
    go(&model.root, "root".into(), &mut out);
    out
}

/// Components as the paper writes them: 1-based, e.g. `{2, 3, 4}`.
pub fn dims_label(dims: &[usize]) -> String {
    let v: Vec<String> = dims.iter().map(|d| (d + 1).to_string()).collect();
    format!("{{{}}}", v.join(", "))
}
