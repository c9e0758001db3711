//! Fig. 1 / Fig. 7: the trajectories of each cluster, coloured by cluster, in a top (x-y) and a
//! side view.
//!
//! [`world`] draws the raw hand points (world frame, as Fig. 1; side view x-z) and marks, for
//! each `objectActedOn`, the mean end point of its segments as that object's position (the data
//! has no object coordinates). [`preprocessed`] draws what is clustered (trimmed, resampled,
//! shoulder frame, end points aligned at the origin; side view y-z, y being "forward") with each
//! leaf's centroid as a bold line.

use std::collections::BTreeMap;
use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;

use super::style::{cluster_colour, draw_err, equal_ranges, tick, View, FONT};
use super::{Figure, Member};
use crate::error::Result;
use howmodels_core::cluster::ClusterModel;
use howmodels_core::trajectory::Point;

/// A polyline to draw: points, colour, stroke width.
pub(crate) struct Line<'a> {
    pub points: &'a [Point],
    pub colour: RGBColor,
    pub width: u32,
    pub alpha: f64,
}

/// A labelled point marker.
pub(crate) struct Marker {
    pub at: Point,
    pub label: String,
}

/// Title, view and axis-label suffix of a panel.
#[derive(Clone, Copy)]
pub(crate) struct Spec<'a> {
    pub title: &'a str,
    pub view: View,
    pub unit: &'a str,
}

/// One panel: the lines and markers in `view`, axes in equal scale, and a legend of
/// `legend` (label, colour) entries.
pub(crate) fn panel(
    area: &DrawingArea<SVGBackend, Shift>,
    path: &Path,
    spec: Spec,
    lines: &[Line],
    markers: &[Marker],
    legend: &[(String, RGBColor)],
) -> Result<()> {
    let Spec { title, view, unit } = spec;
    let err = draw_err(path);
    let (w, h) = area.dim_in_pixel();
    let (xl, yl) = (40u32, 60u32);
    let pw = (w as f64 - yl as f64 - 30.0).max(50.0);
    let ph = (h as f64 - xl as f64 - 50.0).max(50.0);
    let all = lines.iter().flat_map(|l| l.points.iter()).chain(markers.iter().map(|m| &m.at));
    let ((x0, x1), (y0, y1)) = equal_ranges(all, view, pw, ph);
    let mut chart = ChartBuilder::on(area)
        .caption(title, (FONT, 18))
        .margin(10)
        .x_label_area_size(xl)
        .y_label_area_size(yl)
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
        .label_style((FONT, 12))
        .draw()
        .map_err(&err)?;
    for l in lines {
        let style = l.colour.mix(l.alpha).stroke_width(l.width);
        chart.draw_series(LineSeries::new(l.points.iter().map(|p| view.project(p)), style)).map_err(&err)?;
    }
    // A label that would overlap a cross or an earlier label tries the next line above or below.
    let pix: Vec<(i32, i32)> = markers.iter().map(|m| chart.backend_coord(&view.project(&m.at))).collect();
    let mut placed: Vec<(i32, i32, i32, i32)> = pix.iter().map(|&(x, y)| (x - 7, y - 7, x + 7, y + 7)).collect();
    for (m, &(px, py)) in markers.iter().zip(&pix) {
        let (x, y) = view.project(&m.at);
        let w = 7 * m.label.chars().count() as i32;
        let free = |dy: i32, placed: &[(i32, i32, i32, i32)]| {
            let b = (px + 7, py + dy, px + 7 + w, py + dy + 15);
            !placed.iter().any(|p| b.0 < p.2 && p.0 < b.2 && b.1 < p.3 && p.1 < b.3)
        };
        let candidates = (0..12).map(|k| if k % 2 == 0 { -16 - 15 * (k / 2) } else { 2 + 15 * (k / 2) });
        let dy = candidates.clone().find(|&dy| free(dy, &placed)).unwrap_or(-16);
        placed.push((px + 7, py + dy, px + 7 + w, py + dy + 15));
        let el = EmptyElement::at((x, y))
            + Cross::new((0, 0), 6, BLACK.stroke_width(2))
            + Text::new(m.label.clone(), (7, dy), (FONT, 13).into_font().color(&BLACK));
        chart.draw_series(std::iter::once(el)).map_err(&err)?;
    }
    if !legend.is_empty() {
        for (label, c) in legend {
            let c = *c;
            chart
                .draw_series(std::iter::empty::<PathElement<(f64, f64)>>())
                .map_err(&err)?
                .label(label.clone())
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], c.stroke_width(3)));
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .label_font((FONT, 12))
            .draw()
            .map_err(&err)?;
    }
    Ok(())
}

/// Legend entries `cluster c (n)` for the clusters present in `members`.
pub(crate) fn cluster_legend(members: &[Member]) -> Vec<(String, RGBColor)> {
    let mut n: BTreeMap<usize, usize> = BTreeMap::new();
    for m in members {
        *n.entry(m.cluster).or_default() += 1;
    }
    n.into_iter().map(|(c, k)| (format!("cluster {c} (n={k})"), cluster_colour(c))).collect()
}

fn member_lines<'a>(members: &'a [Member], pre: bool) -> Vec<Line<'a>> {
    members
        .iter()
        .map(|m| Line {
            points: if pre { &m.pre } else { &m.segment.points },
            colour: cluster_colour(m.cluster),
            width: 1,
            alpha: 0.65,
        })
        .collect()
}

/// The object positions: the mean last point of the segments per `objectActedOn`.
pub fn object_positions(members: &[Member]) -> Vec<(String, Point, usize)> {
    let mut acc: BTreeMap<&str, ([f64; 3], usize)> = BTreeMap::new();
    for m in members {
        let (Some(obj), Some(last)) = (m.segment.observables.get("objectActedOn"), m.segment.points.last()) else {
            continue;
        };
        let e = acc.entry(obj).or_insert(([0.0; 3], 0));
        for (s, v) in e.0.iter_mut().zip(last) {
            *s += v;
        }
        e.1 += 1;
    }
    acc.into_iter().map(|(o, (s, n))| (o.to_string(), [s[0] / n as f64, s[1] / n as f64, s[2] / n as f64], n)).collect()
}

/// Axis unit suffix of the world figure: millimetres for TUM segments, else none.
pub(crate) fn world_unit(members: &[Member]) -> &'static str {
    if members.iter().all(|m| m.segment.source.is_some()) {
        " [mm]"
    } else {
        ""
    }
}

/// Axis suffix of preprocessed figures.
pub(crate) fn preprocessed_unit(shoulder_frame: bool) -> &'static str {
    if shoulder_frame {
        " (shoulder frame)"
    } else {
        ""
    }
}

fn action_of(model: &ClusterModel) -> String {
    model.action.clone().unwrap_or_else(|| "all actions".to_string())
}

/// Fig. 1: raw world-frame trajectories by cluster, top (x-y) and side (x-z), objects marked.
pub fn world(model: &ClusterModel, members: &[Member], out: &Path) -> Result<Figure> {
    let file = "fig1_trajectories_world.svg";
    let path = out.join(file);
    let root = SVGBackend::new(&path, (1400, 700)).into_drawing_area();
    let err = draw_err(&path);
    root.fill(&WHITE).map_err(&err)?;
    let panels = root.split_evenly((1, 2));
    let lines = member_lines(members, false);
    let markers: Vec<Marker> =
        object_positions(members).into_iter().map(|(o, at, n)| Marker { at, label: format!("{o} ({n})") }).collect();
    let legend = cluster_legend(members);
    let action = action_of(model);
    let unit = world_unit(members);
    let top = format!("{action}: top view (world frame)");
    let side = format!("{action}: side view (world frame)");
    panel(&panels[0], &path, Spec { title: &top, view: View::TOP, unit }, &lines, &markers, &legend)?;
    panel(&panels[1], &path, Spec { title: &side, view: View::SIDE_XZ, unit }, &lines, &markers, &[])?;
    root.present().map_err(&err)?;
    Ok(Figure {
        file: file.into(),
        caption: format!(
            "Fig. 1: {} {action} trajectories (raw hand points, world frame) coloured by cluster; top view x-y (left) \
             and side view x-z (right). Crosses: mean end point of the segments acting on each object (the data \
             has no object coordinates), with the number of segments.",
            members.len()
        ),
    })
}

/// Fig. 7: preprocessed trajectories (shoulder frame, end-aligned) by cluster with centroids.
pub fn preprocessed(model: &ClusterModel, members: &[Member], out: &Path) -> Result<Figure> {
    let file = "fig7_trajectories_preprocessed.svg";
    let path = out.join(file);
    let root = SVGBackend::new(&path, (1400, 700)).into_drawing_area();
    let err = draw_err(&path);
    root.fill(&WHITE).map_err(&err)?;
    let panels = root.split_evenly((1, 2));
    let mut lines = member_lines(members, true);
    let leaves = model.root.leaves();
    for leaf in &leaves {
        lines.push(Line { points: &leaf.centroid_points, colour: RGBColor(0, 0, 0), width: 4, alpha: 1.0 });
        lines.push(Line {
            points: &leaf.centroid_points,
            colour: cluster_colour(leaf.cluster_id.unwrap_or(0)),
            width: 2,
            alpha: 1.0,
        });
    }
    let mut legend = cluster_legend(members);
    legend.push(("centroids (bold)".into(), RGBColor(0, 0, 0)));
    let action = action_of(model);
    let shoulders = members.iter().all(|m| m.segment.left_shoulder.is_some());
    let unit = preprocessed_unit(model.preprocess.shoulder_frame && shoulders);
    let top = format!("{action}: top view, preprocessed");
    let side = format!("{action}: side view, preprocessed");
    panel(&panels[0], &path, Spec { title: &top, view: View::TOP, unit }, &lines, &[], &legend)?;
    panel(&panels[1], &path, Spec { title: &side, view: View::SIDE_YZ, unit }, &lines, &[], &[])?;
    root.present().map_err(&err)?;
    let frame = if unit.is_empty() {
        String::new()
    } else {
        "in the shoulder frame (x towards the right shoulder, y forward, z up), ".to_string()
    };
    Ok(Figure {
        file: file.into(),
        caption: format!(
            "Fig. 7: the same {} trajectories as clustered: trimmed {:.0}% / {:.0}%, resampled to {} points, {frame}\
             {}; top view x-y (left), side view y-z (right). Bold: the centroid of each \
             of the {} clusters.",
            members.len(),
            100.0 * model.preprocess.trim_start,
            100.0 * model.preprocess.trim_end,
            model.components + 1,
            if model.preprocess.align_end {
                "shifted to a common end point (the origin)"
            } else {
                "end points not aligned"
            },
            leaves.len()
        ),
    })
}
