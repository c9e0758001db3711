//! Fig. 1 / Fig. 7: the trajectories of each cluster, coloured by cluster, in a top (x-y) and a
//! side view.
//!
//! [`world`] draws the raw hand points (world frame, as Fig. 1; side view x-z) and marks, for
//! each `objectActedOn`, the mean end point of its segments as that object's position (the data
//! has no object coordinates). [`preprocessed`] draws what is clustered (trimmed, resampled,
//! shoulder frame, end points aligned at the origin; side view y-z, y being "forward") with each
//! leaf's centroid as a bold line.
//!
//! Both are titled by what was clustered ([`Scene::subject`]: the tasks of a motion-capture
//! directory, else the action) and carry a legend band under the panels that names every
//! cluster's known classes with their counts and the learned rules that select it.

use std::collections::BTreeMap;
use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;

use super::corridor::{self, Band};
use super::legend::{self, Entry};
use super::style::{cluster_colour, draw_err, equal_ranges, font, tick, View, TITLE_PX};
use super::{Figure, Member, Scene};
use crate::error::Result;
use howmodels_core::cluster::ClusterModel;
use howmodels_core::trajectory::Point;

/// Opacity of a corridor band.
const BAND_ALPHA: f64 = 0.15;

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

/// One panel: the lines (in their order: later ones on top) and markers in `view`, axes in
/// equal scale.
pub(crate) fn panel(
    area: &DrawingArea<SVGBackend, Shift>,
    path: &Path,
    spec: Spec,
    lines: &[Line],
    markers: &[Marker],
) -> Result<()> {
    layered_panel(area, path, spec, Layers { below: lines, bands: &[], above: &[] }, markers)
}

/// What a panel draws, bottom to top: lines, translucent corridor bands, lines.
pub(crate) struct Layers<'a> {
    pub below: &'a [Line<'a>],
    pub bands: &'a [Band],
    pub above: &'a [Line<'a>],
}

/// [`panel`] with corridor bands between two layers of lines.
pub(crate) fn layered_panel(
    area: &DrawingArea<SVGBackend, Shift>,
    path: &Path,
    spec: Spec,
    layers: Layers,
    markers: &[Marker],
) -> Result<()> {
    let Layers { below, bands, above } = layers;
    let Spec { title, view, unit } = spec;
    let err = draw_err(path);
    let (w, h) = area.dim_in_pixel();
    let (xl, yl) = (40u32, 60u32);
    let pw = (w as f64 - yl as f64 - 30.0).max(50.0);
    let ph = (h as f64 - xl as f64 - 50.0).max(50.0);
    let all = below.iter().chain(above).flat_map(|l| l.points.iter()).chain(markers.iter().map(|m| &m.at));
    let ((x0, x1), (y0, y1)) = equal_ranges(all, view, pw, ph);
    let mut chart = ChartBuilder::on(area)
        .caption(title, font(TITLE_PX))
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
        .label_style(font(12.0))
        .axis_desc_style(font(13.0))
        .draw()
        .map_err(&err)?;
    let draw = |chart: &mut ChartContext<'_, SVGBackend, _>, lines: &[Line]| -> Result<()> {
        for l in lines {
            let style = l.colour.mix(l.alpha).stroke_width(l.width);
            chart.draw_series(LineSeries::new(l.points.iter().map(|p| view.project(p)), style)).map_err(&err)?;
        }
        Ok(())
    };
    draw(&mut chart, below)?;
    for b in bands {
        let fill = b.colour.mix(BAND_ALPHA).filled();
        chart.draw_series(std::iter::once(Polygon::new(corridor::outline(b, view), fill))).map_err(&err)?;
    }
    draw(&mut chart, above)?;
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
            + Text::new(m.label.clone(), (7, dy), font(13.0).color(&BLACK));
        chart.draw_series(std::iter::once(el)).map_err(&err)?;
    }
    Ok(())
}

/// The legend band's entries: every cluster described ([`crate::clusters::ClusterInfo::legend`]).
pub(crate) fn cluster_entries(scene: &Scene) -> Vec<Entry> {
    scene.infos.iter().map(|i| Entry { colour: cluster_colour(i.id), width: 3, text: i.legend() }).collect()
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
        let (Some(obj), Some(last)) = (
            m.segment.observables.get(howmodels_core::trajectory::observable::OBJECT_ACTED_ON),
            m.segment.points.last(),
        ) else {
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

/// The height of the two side-by-side panels of Fig. 1 and Fig. 7.
const PANELS_H: u32 = 640;
/// Their width.
const WIDTH: u32 = 1400;

/// Fig. 1: raw world-frame trajectories by cluster, top (x-y) and side (x-z), objects marked.
pub fn world(scene: &Scene, members: &[Member], out: &Path) -> Result<Figure> {
    let file = "fig1_trajectories_world.svg";
    let path = out.join(file);
    let err = draw_err(&path);
    let subject = &scene.subject;
    let lines = member_lines(members, false);
    let markers: Vec<Marker> =
        object_positions(members).into_iter().map(|(o, at, n)| Marker { at, label: format!("{o} ({n})") }).collect();
    let title = format!("Fig. 1 · {subject}: {} trajectories by cluster, raw hand points (world frame)", members.len());
    let subtitle: Vec<String> = if markers.is_empty() {
        Vec::new()
    } else {
        vec!["Crosses: the mean end point of the segments acting on each object, with their number.".into()]
    };
    let (root, body) = legend::frame(&path, WIDTH, PANELS_H, &title, &subtitle, &cluster_entries(scene))?;
    let panels = body.split_evenly((1, 2));
    let unit = world_unit(members);
    panel(&panels[0], &path, Spec { title: "top view (x-y)", view: View::TOP, unit }, &lines, &markers)?;
    panel(&panels[1], &path, Spec { title: "side view (x-z)", view: View::SIDE_XZ, unit }, &lines, &markers)?;
    root.present().map_err(&err)?;
    Ok(Figure {
        file: file.into(),
        caption: format!(
            "Fig. 1: the {} trajectories of {subject} as recorded (world frame), coloured by cluster; top and side view{}.",
            members.len(),
            if markers.is_empty() { "" } else { ", crosses at the objects" }
        ),
    })
}

/// The centroid of every leaf as a bold line (black under the cluster's colour).
fn centroid_lines(model: &ClusterModel) -> Vec<Line<'_>> {
    let mut lines = Vec::new();
    for leaf in model.root.leaves() {
        lines.push(Line { points: &leaf.centroid_points, colour: RGBColor(0, 0, 0), width: 4, alpha: 1.0 });
        let colour = cluster_colour(leaf.cluster_id.unwrap_or(0));
        lines.push(Line { points: &leaf.centroid_points, colour, width: 2, alpha: 1.0 });
    }
    lines
}

/// Fig. 7: preprocessed trajectories (shoulder frame, end-aligned) by cluster with centroids.
/// The members are drawn first and the centroids on top; a cluster's corridor (a band around
/// its mean) belongs between the two.
pub fn preprocessed(scene: &Scene, members: &[Member], out: &Path) -> Result<Figure> {
    let model = scene.model;
    let file = "fig7_trajectories_preprocessed.svg";
    let path = out.join(file);
    let err = draw_err(&path);
    let subject = &scene.subject;
    let lines = member_lines(members, true);
    let centroids = centroid_lines(model);
    let bands = corridor::bands(model);
    let shoulders = members.iter().all(|m| m.segment.left_shoulder.is_some());
    let unit = preprocessed_unit(model.preprocess.shoulder_frame && shoulders);
    let frame = if unit.is_empty() {
        String::new()
    } else {
        "in the shoulder frame (x towards the right shoulder, y forward, z up), ".to_string()
    };
    let title = format!(
        "Fig. 7 · {subject}: the {} trajectories as clustered, by cluster, with the centroids{}",
        members.len(),
        if bands.is_empty() { "" } else { " and corridors" }
    );
    let subtitle = vec![format!(
        "Trimmed {:.0}% / {:.0}%, resampled to {} points, {frame}{}.",
        100.0 * model.preprocess.trim_start,
        100.0 * model.preprocess.trim_end,
        model.components + 1,
        if model.preprocess.align_end {
            "shifted to a common end point (the origin)"
        } else {
            "end points not aligned"
        },
    )];
    let mut entries = cluster_entries(scene);
    entries.push(Entry { colour: RGBColor(0, 0, 0), width: 4, text: "bold: the centroid of each cluster".into() });
    if !bands.is_empty() {
        entries.push(Entry {
            colour: RGBColor(150, 150, 150),
            width: 10,
            text: format!(
                "band: each cluster's corridor, its movement primitive's mean +- {} sd across the path",
                corridor::SDS
            ),
        });
    }
    let (root, body) = legend::frame(&path, WIDTH, PANELS_H, &title, &subtitle, &entries)?;
    let panels = body.split_evenly((1, 2));
    let layers = || Layers { below: &lines, bands: &bands, above: &centroids };
    layered_panel(&panels[0], &path, Spec { title: "top view (x-y)", view: View::TOP, unit }, layers(), &[])?;
    layered_panel(&panels[1], &path, Spec { title: "side view (y-z)", view: View::SIDE_YZ, unit }, layers(), &[])?;
    root.present().map_err(&err)?;
    Ok(Figure {
        file: file.into(),
        caption: format!(
            "Fig. 7: the same {} trajectories as clustered (preprocessed{}), with the centroid of each of the {} \
             clusters in bold{}.",
            members.len(),
            if unit.is_empty() { "" } else { ", shoulder frame" },
            model.n_clusters,
            if bands.is_empty() { "" } else { " and its corridor (mean +- 2 sd of its movement primitive) as a band" }
        ),
    })
}
