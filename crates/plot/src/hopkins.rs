//! Fig. 4 (right): the Hopkins index of every trajectory component (eq. 10), one panel per
//! inner node of the tree (the root first, pre-order; the root also when it is a leaf), with the
//! 0.5 line (no cluster structure) and the components chosen for 2-means (`node.dims`) marked.
//! Components are numbered from 1, as in the paper.

use std::path::Path;

use plotters::prelude::*;

use super::describe::components_label;
use super::style::{draw_err, font};
use super::{node_names, Figure};
use crate::error::Result;
use howmodels_core::cluster::ClusterModel;

/// Most panels drawn (the first inner nodes in pre-order).
pub const MAX_PANELS: usize = 24;

/// Writes `fig4_hopkins.svg`.
pub fn draw(model: &ClusterModel, out: &Path) -> Result<Figure> {
    let file = "fig4_hopkins.svg";
    let path = out.join(file);
    let err = draw_err(&path);
    let all = node_names(model);
    let total_inner = all.iter().filter(|(_, n)| !n.is_leaf()).count();
    let mut nodes: Vec<_> = all.into_iter().filter(|(name, n)| !n.is_leaf() || name == "root").collect();
    nodes.truncate(MAX_PANELS);
    let cols = if nodes.len() > 1 { 2 } else { 1 };
    let rows = nodes.len().div_ceil(cols);
    let (pw, ph) = (if cols == 1 { 1000 } else { 700 }, 300);
    let root = SVGBackend::new(&path, ((pw * cols) as u32, (ph * rows) as u32)).into_drawing_area();
    root.fill(&WHITE).map_err(&err)?;
    let panels = root.split_evenly((rows, cols));
    for ((name, node), area) in nodes.iter().zip(&panels) {
        let c = node.hopkins.len().max(1);
        let title = if node.is_leaf() {
            format!("{name} (n={}, a leaf: no split)", node.size)
        } else {
            format!("{name} (n={}): split on {}", node.size, components_label(&node.dims, model.components))
        };
        let mut chart = ChartBuilder::on(area)
            .caption(title, font(15.0))
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(50)
            .build_cartesian_2d(0.5f64..c as f64 + 0.5, 0.0f64..1.0)
            .map_err(&err)?;
        chart
            .configure_mesh()
            .x_desc("component")
            .y_desc("Hopkins index")
            .x_labels(10)
            .y_labels(6)
            .x_label_formatter(&|v| format!("{v:.0}"))
            .light_line_style(WHITE.mix(0.0))
            .label_style(font(12.0))
            .axis_desc_style(font(13.0))
            .draw()
            .map_err(&err)?;
        // the 0.5 line: no more cluster structure than random data
        chart
            .draw_series(DashedLineSeries::new(
                [(0.5, 0.5), (c as f64 + 0.5, 0.5)],
                6,
                4,
                RGBColor(120, 120, 120).stroke_width(1),
            ))
            .map_err(&err)?;
        // the chosen components
        let red = RGBColor(214, 39, 40);
        chart
            .draw_series(node.dims.iter().map(|&d| {
                let x = d as f64 + 1.0;
                PathElement::new(vec![(x, 0.0), (x, 1.0)], red.mix(0.35).stroke_width(2))
            }))
            .map_err(&err)?;
        let blue = RGBColor(31, 119, 180);
        let pts: Vec<(f64, f64)> =
            node.hopkins.iter().enumerate().map(|(k, h)| (k as f64 + 1.0, h.clamp(0.0, 1.0))).collect();
        chart.draw_series(LineSeries::new(pts.iter().copied(), blue.stroke_width(2))).map_err(&err)?;
        chart.draw_series(pts.iter().map(|&p| Circle::new(p, 2, blue.filled()))).map_err(&err)?;
        chart
            .draw_series(node.dims.iter().filter_map(|&d| pts.get(d)).map(|&p| Circle::new(p, 5, red.filled())))
            .map_err(&err)?;
    }
    root.present().map_err(&err)?;
    let shown = nodes.len();
    Ok(Figure {
        file: file.into(),
        caption: format!(
            "Fig. 4: the Hopkins index of every component (1-based) at {}; dashed: 0.5 (no cluster structure), red: \
             the components the split used.{}",
            if total_inner == 0 {
                "the root (a leaf: one cluster)".to_string()
            } else {
                format!("each of the {total_inner} splits, named by the path from the root")
            },
            if total_inner > shown { format!(" The first {shown} are shown.") } else { String::new() }
        ),
    })
}
