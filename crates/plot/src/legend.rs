//! The legend band under a figure's panels and the title band above them: full-width rows of
//! text (a colour swatch and a cluster's description, wrapped to the figure's width), so that a
//! legend of many clusters with their classes and rules never covers the data.

use std::path::Path;

/// A figure's drawing areas: the whole (to `present`) and the body between title and legend.
pub type Framed<'a> = (DrawingArea<SVGBackend<'a>, Shift>, DrawingArea<SVGBackend<'a>, Shift>);

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::style::{chars_in, draw_err, font, TEXT_PX, TITLE_PX};
use crate::describe::wrap;
use crate::error::Result;

/// One legend row: a swatch of `colour` (a line `width` px thick) and its text.
#[derive(Clone, Debug)]
pub struct Entry {
    /// The swatch's colour.
    pub colour: RGBColor,
    /// The swatch's stroke width.
    pub width: u32,
    /// The text (wrapped to the band's width).
    pub text: String,
}

const LINE: i32 = 19;
const SWATCH: i32 = 26;
const LEFT: i32 = 20;
const PAD: i32 = 10;

/// The wrapped lines of `entries` in a band `width` px wide.
fn lines(entries: &[Entry], width: u32) -> Vec<Vec<String>> {
    let chars = chars_in(width as f64 - (LEFT + SWATCH + 8 + LEFT) as f64, TEXT_PX);
    entries.iter().map(|e| wrap(&e.text, chars)).collect()
}

/// The height of the band of `entries` at `width` (0 without entries).
pub fn height(entries: &[Entry], width: u32) -> u32 {
    let n: usize = lines(entries, width).iter().map(Vec::len).sum();
    if n == 0 {
        0
    } else {
        (2 * PAD + n as i32 * LINE) as u32
    }
}

/// Draws `entries` into `area` (as high as [`height`] says).
pub fn draw(area: &DrawingArea<SVGBackend, Shift>, path: &Path, entries: &[Entry]) -> Result<()> {
    let err = draw_err(path);
    let (w, _) = area.dim_in_pixel();
    let style = TextStyle::from(font(TEXT_PX)).pos(Pos::new(HPos::Left, VPos::Center));
    let mut y = PAD + LINE / 2;
    for (e, lines) in entries.iter().zip(lines(entries, w)) {
        area.draw(&PathElement::new(vec![(LEFT, y), (LEFT + SWATCH, y)], e.colour.stroke_width(e.width)))
            .map_err(&err)?;
        for l in lines {
            area.draw(&Text::new(l, (LEFT + SWATCH + 8, y), style.clone())).map_err(&err)?;
            y += LINE;
        }
    }
    Ok(())
}

/// A title band's lines: the bold `title` and the `subtitle` lines, each wrapped to `width`
/// (bold characters are taken as 10% wider).
fn title_lines(title: &str, subtitle: &[String], width: u32) -> (Vec<String>, Vec<String>) {
    let inner = width as f64 - 2.0 * LEFT as f64;
    let t = wrap(title, chars_in(inner, 1.1 * TITLE_PX));
    let chars = chars_in(inner, TEXT_PX);
    (t, subtitle.iter().flat_map(|s| wrap(s, chars)).collect())
}

const TITLE_LINE: i32 = 24;

/// The height of the title band of [`draw_title`].
pub fn title_height(title: &str, subtitle: &[String], width: u32) -> u32 {
    let (t, s) = title_lines(title, subtitle, width);
    (PAD + t.len() as i32 * TITLE_LINE + s.len() as i32 * LINE + PAD) as u32
}

/// Draws the bold `title` and the `subtitle` lines (each wrapped) at the top of `area`, left
/// aligned.
pub fn draw_title(area: &DrawingArea<SVGBackend, Shift>, path: &Path, title: &str, subtitle: &[String]) -> Result<()> {
    let err = draw_err(path);
    let (w, _) = area.dim_in_pixel();
    let (t, s) = title_lines(title, subtitle, w);
    let bold = TextStyle::from(font(TITLE_PX).style(FontStyle::Bold)).pos(Pos::new(HPos::Left, VPos::Center));
    let style = TextStyle::from(font(TEXT_PX)).pos(Pos::new(HPos::Left, VPos::Center));
    let mut y = PAD + TITLE_LINE / 2;
    for l in t {
        area.draw(&Text::new(l, (LEFT, y), bold.clone())).map_err(&err)?;
        y += TITLE_LINE;
    }
    y += (LINE - TITLE_LINE) / 2;
    for l in s {
        area.draw(&Text::new(l, (LEFT, y), style.clone())).map_err(&err)?;
        y += LINE;
    }
    Ok(())
}

/// A figure `width` px wide at `path`: the title band (`title`, `subtitle`), a body of
/// `body_height` px for the panels, and the legend band of `entries` below; draws the title and
/// the legend and returns the whole area and the body.
pub fn frame<'a>(
    path: &'a Path,
    width: u32,
    body_height: u32,
    title: &str,
    subtitle: &[String],
    entries: &[Entry],
) -> Result<Framed<'a>> {
    let err = draw_err(path);
    let top = title_height(title, subtitle, width);
    let bottom = height(entries, width);
    let root = SVGBackend::new(path, (width, top + body_height + bottom)).into_drawing_area();
    root.fill(&WHITE).map_err(&err)?;
    draw_title(&root, path, title, subtitle)?;
    let (_, rest) = root.split_vertically(top);
    let (body, below) = rest.split_vertically(body_height);
    draw(&below, path, entries)?;
    Ok((root, body))
}
