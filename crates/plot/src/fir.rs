//! Fig. 2: the "fir branch" of a cluster. Left: the members' trajectories as clustered
//! (preprocessed points pi, eq. 1); right: the centroid path (`node.centroid_points`) as a bold
//! line with every member's step vector delta^k (eq. 2) as a needle of fixed length (the paper
//! normalises them to 1; here to 10% of the centroid's extent, so they fit the plot) at centroid
//! point k. A cohesive cluster has a tidy branch, a frayed one many crossing needles.
//! Top (x-y) and side (y-z) view; one file per leaf. Without input segments only the centroid
//! is drawn.

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;

use super::clusters::ClusterInfo;
use super::legend::{self, Entry};
use super::style::{cluster_colour, draw_err, equal_ranges, font, tick, View, TITLE_PX};
use super::trajectories::{panel, Line, Spec};
use super::{Figure, Member, Scene};
use crate::error::Result;
use howmodels_core::cluster::Node;
use howmodels_core::trajectory::{step_vectors, Point};

/// Largest number of members whose needles are drawn per cluster (the first ones in input order).
pub const MAX_NEEDLE_MEMBERS: usize = 150;

/// One fir-branch figure per leaf of the model.
pub fn all(scene: &Scene, out: &Path) -> Result<Vec<Figure>> {
    let model = scene.model;
    model
        .root
        .leaves()
        .into_iter()
        .map(|leaf| {
            let info = scene.infos.iter().find(|i| Some(i.id) == leaf.cluster_id);
            draw(leaf, info, scene, out)
        })
        .collect()
}

/// The needles of a cluster: (from, to) for every member step at every centroid point.
pub fn needles(leaf: &Node, members: &[&Member]) -> Vec<(Point, Point)> {
    let c = &leaf.centroid_points;
    let len = needle_length(c);
    let mut out = Vec::new();
    for m in members.iter().take(MAX_NEEDLE_MEMBERS) {
        for (k, d) in step_vectors(&m.pre).iter().enumerate().take(c.len().saturating_sub(1)) {
            let n = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
            if n > 0.0 && n.is_finite() {
                let p = c[k];
                out.push((p, [p[0] + len * d[0] / n, p[1] + len * d[1] / n, p[2] + len * d[2] / n]));
            }
        }
    }
    out
}

/// 10% of the largest coordinate extent of the centroid path (1 if it has none).
fn needle_length(c: &[Point]) -> f64 {
    let ext = (0..3)
        .map(|d| {
            let (lo, hi) =
                c.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| (lo.min(p[d]), hi.max(p[d])));
            hi - lo
        })
        .fold(0.0, f64::max);
    if ext > 0.0 && ext.is_finite() {
        0.1 * ext
    } else {
        1.0
    }
}

fn branch_panel(
    area: &DrawingArea<SVGBackend, Shift>,
    path: &Path,
    spec: Spec,
    leaf: &Node,
    needles: &[(Point, Point)],
    colour: RGBColor,
) -> Result<()> {
    let Spec { title, view, unit } = spec;
    let err = draw_err(path);
    let (w, h) = area.dim_in_pixel();
    let all = leaf.centroid_points.iter().chain(needles.iter().map(|n| &n.1));
    let ((x0, x1), (y0, y1)) = equal_ranges(all, view, (w as f64 - 90.0).max(50.0), (h as f64 - 90.0).max(50.0));
    let mut chart = ChartBuilder::on(area)
        .caption(title, font(TITLE_PX))
        .margin(10)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(&err)?;
    let (hn, vn) = view.names();
    chart
        .configure_mesh()
        .x_desc(format!("{hn}{unit}"))
        .y_desc(format!("{vn}{unit}"))
        .x_labels(6)
        .y_labels(6)
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .light_line_style(WHITE.mix(0.0))
        .label_style(font(12.0))
        .axis_desc_style(font(13.0))
        .draw()
        .map_err(&err)?;
    let style = colour.mix(0.35).stroke_width(1);
    chart
        .draw_series(needles.iter().map(|(a, b)| PathElement::new(vec![view.project(a), view.project(b)], style)))
        .map_err(&err)?;
    chart
        .draw_series(LineSeries::new(leaf.centroid_points.iter().map(|p| view.project(p)), BLACK.stroke_width(3)))
        .map_err(&err)?;
    Ok(())
}

/// Whether the members carry shoulders (then the figure is in the shoulder frame).
fn leaf_model_frame(members: Option<&[Member]>) -> bool {
    members.is_some_and(|m| !m.is_empty() && m.iter().all(|m| m.segment.left_shoulder.is_some()))
}

/// Fig. 2 for one leaf, described by `info` (its classes and rules), titled by the scene's
/// subject; the scene's members give the trajectories and needles.
pub fn draw(leaf: &Node, info: Option<&ClusterInfo>, scene: &Scene, out: &Path) -> Result<Figure> {
    let members = scene.members;
    let shoulder_frame = scene.model.preprocess.shoulder_frame;
    let id = leaf.cluster_id.unwrap_or(0);
    let file = format!("fig2_fir_cluster_{id}.svg");
    let path = out.join(&file);
    let err = draw_err(&path);
    let colour = cluster_colour(id);
    let mine: Vec<&Member> = members.unwrap_or(&[]).iter().filter(|m| m.cluster == id).collect();
    let needles = needles(leaf, &mine);
    let with_members = members.is_some();
    let views = [(View::TOP, "top view (x-y)"), (View::SIDE_YZ, "side view (y-z)")];
    let unit = super::trajectories::preprocessed_unit(shoulder_frame && leaf_model_frame(members));
    let title = format!(
        "Fig. 2 · {}: cluster {id}, {}",
        scene.subject,
        if with_members { "its trajectories and its fir branch" } else { "its centroid" }
    );
    let subtitle = vec![format!(
        "{} trajectories in the model, cohesion {:.3}{}.",
        leaf.size,
        leaf.cohesion,
        if mine.len() > MAX_NEEDLE_MEMBERS {
            format!("; needles of the first {MAX_NEEDLE_MEMBERS} members")
        } else {
            String::new()
        }
    )];
    let entries: Vec<Entry> = info.map(|i| Entry { colour, width: 3, text: i.legend() }).into_iter().collect();
    let body_h = if with_members { 1000 } else { 520 };
    let (root, body) = legend::frame(&path, 1200, body_h, &title, &subtitle, &entries)?;
    if with_members {
        let p = body.split_evenly((2, 2));
        for (row, (view, vname)) in views.iter().enumerate() {
            let lines: Vec<Line> = mine.iter().map(|m| Line { points: &m.pre, colour, width: 1, alpha: 0.6 }).collect();
            let (t1, t2) = (format!("trajectories, {vname}"), format!("fir branch, {vname}"));
            panel(&p[2 * row], &path, Spec { title: &t1, view: *view, unit }, &lines, &[])?;
            branch_panel(&p[2 * row + 1], &path, Spec { title: &t2, view: *view, unit }, leaf, &needles, colour)?;
        }
    } else {
        let p = body.split_evenly((1, 2));
        for (col, (view, vname)) in views.iter().enumerate() {
            let t = format!("centroid, {vname}");
            branch_panel(&p[col], &path, Spec { title: &t, view: *view, unit }, leaf, &[], colour)?;
        }
    }
    root.present().map_err(&err)?;
    let caption = if with_members {
        format!(
            "Fig. 2, cluster {id}: its {} trajectories as clustered (left) and its fir branch, the centroid with the \
             members' step vectors as needles of equal length (right).",
            mine.len()
        )
    } else {
        format!("Fig. 2, cluster {id}: the centroid path only (no input segments, so no needles).")
    };
    Ok(Figure { file, caption })
}
