//! Fig. 8: the clustering tree. Each inner node shows its dims set (the components used for
//! 2-means, 1-based as in the paper) and its size, each leaf its cluster id and size, coloured
//! like the cluster in the other figures. Left child on the left.

use std::path::Path;

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::style::{cluster_colour, draw_err, FONT};
use super::{dims_label, Figure};
use crate::error::Result;
use howmodels_core::cluster::{ClusterModel, Node};

const LEVEL: i32 = 110;
const BOX_H: i32 = 46;
const TOP: i32 = 70;

/// Position of every node: (node, depth, x in leaf units), pre-order.
fn layout(root: &Node) -> Vec<(&Node, usize, f64)> {
    fn go<'a>(n: &'a Node, depth: usize, next_leaf: &mut usize, out: &mut Vec<(&'a Node, usize, f64)>) -> f64 {
        let k = out.len();
        out.push((n, depth, 0.0));
        let x = match &n.children {
            None => {
                *next_leaf += 1;
                (*next_leaf - 1) as f64
            }
            Some(ch) => {
                let l = go(&ch[0], depth + 1, next_leaf, out);
                let r = go(&ch[1], depth + 1, next_leaf, out);
                0.5 * (l + r)
            }
        };
        out[k].2 = x;
        x
    }
    let mut out = Vec::new();
    go(root, 0, &mut 0, &mut out);
    out
}

/// The two text lines of a node's box.
fn node_text(n: &Node) -> (String, String) {
    match n.cluster_id {
        Some(id) if n.is_leaf() => (format!("cluster {id}"), format!("n={}", n.size)),
        _ => (format!("dims {}", dims_label(&n.dims)), format!("n={}", n.size)),
    }
}

/// Rough width of a text in pixels at font size 13.
fn text_width(s: &str) -> i32 {
    7 * s.chars().count() as i32
}

/// Writes `fig8_tree.svg`.
pub fn draw(model: &ClusterModel, out: &Path) -> Result<Figure> {
    let file = "fig8_tree.svg";
    let path = out.join(file);
    let err = draw_err(&path);
    let nodes = layout(&model.root);
    let box_w: i32 =
        nodes.iter().map(|(n, _, _)| text_width(&node_text(n).0).max(text_width(&node_text(n).1))).max().unwrap_or(60)
            + 18;
    let spacing = (box_w + 24).max(110);
    let leaves = nodes.iter().filter(|(n, _, _)| n.is_leaf()).count() as i32;
    let depth = nodes.iter().map(|(_, d, _)| *d).max().unwrap_or(0) as i32;
    let width = (leaves * spacing + 80).max(640);
    let height = TOP + depth * LEVEL + BOX_H + 30;
    let x0 = (width - leaves * spacing) / 2 + spacing / 2;
    let centre = |x: f64, d: usize| (x0 + (x * spacing as f64).round() as i32, TOP + d as i32 * LEVEL + BOX_H / 2);
    let root = SVGBackend::new(&path, (width as u32, height as u32)).into_drawing_area();
    root.fill(&WHITE).map_err(&err)?;
    let title = format!(
        "Clustering tree{}: {} clusters, thr = {}, d = {}",
        model.action.as_ref().map_or(String::new(), |a| format!(" for {a}")),
        model.n_clusters,
        model.params.threshold(),
        model.params.dims()
    );
    let centred = |size: u32| TextStyle::from((FONT, size).into_font()).pos(Pos::new(HPos::Center, VPos::Center));
    root.draw(&Text::new(title, (width / 2, 25), centred(18))).map_err(&err)?;
    // edges first, under the boxes
    for (k, (n, d, x)) in nodes.iter().enumerate() {
        if n.children.is_none() {
            continue;
        }
        let (px, py) = centre(*x, *d);
        // children of node k are the next node and the first node after its left subtree
        let left = k + 1;
        let right = left + nodes[left].0.walk().len();
        for c in [left, right] {
            let (cx, cy) = centre(nodes[c].2, nodes[c].1);
            root.draw(&PathElement::new(vec![(px, py + BOX_H / 2), (cx, cy - BOX_H / 2)], BLACK.stroke_width(1)))
                .map_err(&err)?;
        }
    }
    for (n, d, x) in &nodes {
        let (cx, cy) = centre(*x, *d);
        let (a, b) = ((cx - box_w / 2, cy - BOX_H / 2), (cx + box_w / 2, cy + BOX_H / 2));
        let fill = match n.cluster_id {
            Some(id) if n.is_leaf() => cluster_colour(id).mix(0.35).filled(),
            _ => WHITE.filled(),
        };
        root.draw(&Rectangle::new([a, b], fill)).map_err(&err)?;
        root.draw(&Rectangle::new([a, b], BLACK.stroke_width(1))).map_err(&err)?;
        let (l1, l2) = node_text(n);
        root.draw(&Text::new(l1, (cx, cy - 10), centred(13))).map_err(&err)?;
        root.draw(&Text::new(l2, (cx, cy + 10), centred(13))).map_err(&err)?;
    }
    root.present().map_err(&err)?;
    let inner = nodes.len() as i32 - leaves;
    Ok(Figure {
        file: file.into(),
        caption: format!(
            "Fig. 8: the clustering tree ({inner} inner nodes, {leaves} leaves). Inner nodes: the dims set (components \
             used for 2-means, numbered from 1) and the number of trajectories; leaves: the cluster id and size."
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

    #[test]
    fn inner_nodes_sit_between_their_children() {
        let mut inner = leaf(0);
        inner.cluster_id = None;
        inner.children = Some(Box::new([leaf(2), leaf(3)]));
        let mut root = leaf(0);
        root.cluster_id = None;
        root.children = Some(Box::new([leaf(1), inner]));
        let l = layout(&root);
        let xs: Vec<f64> = l.iter().map(|t| t.2).collect();
        assert_eq!(xs, [0.75, 0.0, 1.5, 1.0, 2.0]);
        let depths: Vec<usize> = l.iter().map(|t| t.1).collect();
        assert_eq!(depths, [0, 1, 1, 2, 2]);
    }
}
