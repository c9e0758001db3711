//! Fig. 8: the clustering tree, drawn downwards as an indented tree: one row per node in
//! pre-order (the root first, every child below its parent and indented one step, the left
//! child first), joined by elbow lines. The width grows with the depth only and the indentation
//! narrows for deep trees, so that the figure stays within [`MAX_WIDTH`] at any number of
//! leaves (the paper's side-by-side layout needs a box's width per leaf: 14,000 px for a few
//! dozen leaves, whose text no zoom that fits a page can read); the height grows with the nodes.
//!
//! Each inner node shows its name (its path from the root, as Fig. 4 names its panels), size,
//! cohesion (eq. 11) and the components 2-means split it on (1-based as in the paper, in runs);
//! each leaf its cluster id, size and cohesion, coloured like the cluster in the other figures,
//! and, when the classes of the members are known, the majority class and its share (purity).
//! The title states the stop rule and the parameters the model holds ([`crate::describe`]).

use std::path::Path;

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::clusters::ClusterInfo;
use super::describe::{components_label, split_rule, stop_rule, wrap};
use super::style::{chars_in, cluster_colour, draw_err, font, text_width, TEXT_PX};
use super::{legend, Figure};
use crate::error::Result;
use howmodels_core::cluster::{ClusterModel, Node};

/// The widest the figure gets (at up to ~60 levels): it is shown at 100% in the report's
/// column (1,450 px).
pub const MAX_WIDTH: i32 = 1400;
/// The narrowest (room for the title).
const MIN_WIDTH: i32 = 900;
/// The widest a node's box gets; longer lines are wrapped.
const BOX_MAX: i32 = 960;
/// Deep trees wrap their boxes' lines at this width at least.
const BOX_MIN_WRAP: i32 = 480;
const INDENT: i32 = 30;
const MIN_INDENT: i32 = 12;
const MARGIN: i32 = 20;
const LINE: i32 = 18;
const PAD: i32 = 6;
const GAP: i32 = 8;

/// A node as a row of the figure.
#[derive(Clone, Debug, PartialEq)]
pub struct Row<'a> {
    /// The node.
    pub node: &'a Node,
    /// Its depth (the root 0).
    pub depth: usize,
    /// Its path from the root (`root`, `root/L`, `root/L/R`, ...).
    pub name: String,
    /// Index of its parent's row.
    pub parent: Option<usize>,
    /// Its text lines (the first in bold).
    pub lines: Vec<String>,
}

/// The text of a node: the first line its identity and size, the next the split components
/// or, for a leaf with known classes, the majority class (wrapped to `chars`).
fn node_lines(n: &Node, name: &str, components: usize, info: Option<&ClusterInfo>, chars: usize) -> Vec<String> {
    match (n.cluster_id, &n.children) {
        (Some(id), None) => {
            let mut l = vec![format!("cluster {id} · n = {} · cohesion {:.3}", n.size, n.cohesion)];
            if let Some(m) = info.and_then(ClusterInfo::majority_text) {
                l.extend(wrap(&format!("majority {m}"), chars));
            }
            l
        }
        _ => {
            let mut l = vec![format!("{name} · n = {} · cohesion {:.3}", n.size, n.cohesion)];
            let k = n.dims.len();
            let s = if k == 1 { "" } else { "s" };
            l.extend(wrap(&format!("split on {k} component{s}: {}", components_label(&n.dims, components)), chars));
            l
        }
    }
}

/// The rows of the tree of `model` in pre-order (named by [`crate::node_names`]); `infos` (by
/// cluster id) add the leaves' classes.
pub fn rows<'a>(model: &'a ClusterModel, infos: &[ClusterInfo]) -> Vec<Row<'a>> {
    fn go(n: &Node, depth: usize, parent: Option<usize>, out: &mut Vec<(usize, Option<usize>)>) {
        let me = out.len();
        out.push((depth, parent));
        if let Some(ch) = &n.children {
            go(&ch[0], depth + 1, Some(me), out);
            go(&ch[1], depth + 1, Some(me), out);
        }
    }
    let mut shape = Vec::new();
    go(&model.root, 0, None, &mut shape);
    // Boxes as wide as the deepest row leaves room for (at the full indentation), so that long
    // component lists wrap as little as the width allows.
    let deepest = shape.iter().map(|s| s.0).max().unwrap_or(0) as i32;
    let box_max = (MAX_WIDTH - 2 * MARGIN - deepest * INDENT).clamp(BOX_MIN_WRAP, BOX_MAX);
    let chars = chars_in((box_max - 2 * PAD - 4) as f64, TEXT_PX);
    crate::node_names(model)
        .into_iter()
        .zip(shape)
        .map(|((name, node), (depth, parent))| {
            let info = node.cluster_id.and_then(|id| infos.iter().find(|i| i.id == id));
            let lines = node_lines(node, &name, model.components, info, chars);
            Row { node, depth, name, parent, lines }
        })
        .collect()
}

/// The figure's geometry: box width, indentation, width.
fn geometry(rows: &[Row]) -> (i32, i32, i32) {
    let widest = rows
        .iter()
        .flat_map(|r| r.lines.iter().enumerate().map(|(k, l)| text_width(l, TEXT_PX) * if k == 0 { 1.1 } else { 1.0 }))
        .fold(0.0, f64::max);
    let box_w = ((widest.ceil() as i32) + 2 * PAD + 4).clamp(200, BOX_MAX);
    let depth = rows.iter().map(|r| r.depth).max().unwrap_or(0) as i32;
    let room = MAX_WIDTH - 2 * MARGIN - box_w;
    let indent = if depth == 0 { INDENT } else { (room / depth).clamp(MIN_INDENT, INDENT) };
    let width = (2 * MARGIN + depth * indent + box_w).max(MIN_WIDTH);
    (box_w, indent, width)
}

/// The title: what is clustered, how many clusters and nodes.
fn title(model: &ClusterModel, subject: &str) -> String {
    let inner = model.root.walk().iter().filter(|n| !n.is_leaf()).count();
    let splits = if inner == 1 { "split" } else { "splits" };
    format!(
        "Fig. 8 · Clustering tree of {subject}: {} clusters, {inner} {splits}, {} trajectories at the root",
        model.n_clusters, model.root.size
    )
}

/// Writes `fig8_tree.svg`: the tree of `model` (see the module doc), titled by `subject` (what
/// was clustered), the leaves described by `infos`.
pub fn draw(model: &ClusterModel, subject: &str, infos: &[ClusterInfo], out: &Path) -> Result<Figure> {
    let file = "fig8_tree.svg";
    let path = out.join(file);
    let err = draw_err(&path);
    let rows = rows(model, infos);
    let (box_w, indent, width) = geometry(&rows);
    let title = title(model, subject);
    let (kind, stop) = stop_rule(model);
    let subtitle = [format!("Stop rule ({kind}): {stop}."), format!("Split: {}.", split_rule(model))];
    let top = legend::title_height(&title, &subtitle, width as u32) as i32 + GAP;
    let heights: Vec<i32> = rows.iter().map(|r| r.lines.len() as i32 * LINE + 2 * PAD).collect();
    let mut ys = Vec::with_capacity(rows.len());
    let mut y = top;
    for h in &heights {
        ys.push(y);
        y += h + GAP;
    }
    let height = y + MARGIN;
    let root = SVGBackend::new(&path, (width as u32, height as u32)).into_drawing_area();
    root.fill(&WHITE).map_err(&err)?;
    legend::draw_title(&root, &path, &title, &subtitle)?;
    let x_of = |r: &Row| MARGIN + r.depth as i32 * indent;
    let stem = indent / 2;
    // Elbows first, under the boxes: from below the parent's box down to the child's middle,
    // then right to the child's box.
    for (k, r) in rows.iter().enumerate() {
        let Some(p) = r.parent else { continue };
        let px = x_of(&rows[p]) + stem;
        let mid = ys[k] + heights[k] / 2;
        root.draw(&PathElement::new(vec![(px, ys[p] + heights[p]), (px, mid), (x_of(r), mid)], BLACK.stroke_width(1)))
            .map_err(&err)?;
    }
    let left = Pos::new(HPos::Left, VPos::Center);
    let plain = TextStyle::from(font(TEXT_PX)).pos(left);
    let bold = TextStyle::from(font(TEXT_PX).style(FontStyle::Bold)).pos(left);
    for (k, r) in rows.iter().enumerate() {
        let (x, y) = (x_of(r), ys[k]);
        let (a, b) = ((x, y), (x + box_w, y + heights[k]));
        let fill = match r.node.cluster_id {
            Some(id) if r.node.is_leaf() => cluster_colour(id).mix(0.3).filled(),
            _ => RGBColor(246, 246, 246).filled(),
        };
        root.draw(&Rectangle::new([a, b], fill)).map_err(&err)?;
        root.draw(&Rectangle::new([a, b], BLACK.stroke_width(1))).map_err(&err)?;
        for (j, l) in r.lines.iter().enumerate() {
            let style = if j == 0 { bold.clone() } else { plain.clone() };
            root.draw(&Text::new(l.clone(), (x + PAD + 2, y + PAD + j as i32 * LINE + LINE / 2), style))
                .map_err(&err)?;
        }
    }
    root.present().map_err(&err)?;
    let leaves = model.n_clusters;
    let with_classes = infos.iter().any(|i| !i.classes.is_empty());
    Ok(Figure {
        file: file.into(),
        caption: format!(
            "Fig. 8: the clustering tree ({} nodes, {leaves} leaves), one row per node, children indented below \
             their parent: size n (after outlier removal), cohesion and split components of every split, cluster \
             id{} of every leaf.",
            rows.len(),
            if with_classes {
                " and the majority class among its members (outliers placed there included)"
            } else {
                ""
            }
        ),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn leaf(id: usize) -> Node {
        Node {
            size: 1,
            cohesion: 0.0,
            cohesion_error: 0.0,
            hopkins: vec![],
            centroid_steps: vec![],
            centroid_points: vec![],
            outliers: vec![],
            dims: vec![],
            split_test: None,
            cluster_id: Some(id),
            children: None,
        }
    }

    fn inner(a: Node, b: Node) -> Node {
        Node { cluster_id: None, dims: vec![1, 2, 3], children: Some(Box::new([a, b])), ..leaf(0) }
    }

    fn model(root: Node) -> ClusterModel {
        ClusterModel {
            version: howmodels_core::cluster::MODEL_VERSION,
            action: None,
            preprocess: Default::default(),
            params: Default::default(),
            components: 9,
            n_clusters: root.leaf_count(),
            root,
            promps: Vec::new(),
        }
    }

    #[test]
    fn rows_are_pre_order_with_parents_and_names() {
        let m = model(inner(leaf(1), inner(leaf(2), leaf(3))));
        let r = rows(&m, &[]);
        let names: Vec<&str> = r.iter().map(|r| r.name.as_str()).collect();
        assert_eq!(names, ["root", "root/L", "root/R", "root/R/L", "root/R/R"]);
        let parents: Vec<Option<usize>> = r.iter().map(|r| r.parent).collect();
        assert_eq!(parents, [None, Some(0), Some(0), Some(2), Some(2)]);
        assert_eq!(r[0].lines[1], "split on 3 components: 2-4");
        assert!(r[1].lines[0].starts_with("cluster 1 · n = 1"));
    }

    #[test]
    fn a_deep_tree_stays_within_the_width() {
        // A chain 60 levels deep: the indentation narrows, the width stays bounded.
        let mut root = leaf(61);
        for k in (1..=60).rev() {
            root = inner(leaf(k), root);
        }
        let m = model(root);
        let r = rows(&m, &[]);
        let (_, indent, width) = geometry(&r);
        assert!((MIN_INDENT..INDENT).contains(&indent), "{indent}");
        assert!(width <= MAX_WIDTH, "{width}");
        let shallow = model(inner(leaf(1), leaf(2)));
        let (_, indent, width) = geometry(&rows(&shallow, &[]));
        assert_eq!((indent, width), (INDENT, MIN_WIDTH));
    }
}
