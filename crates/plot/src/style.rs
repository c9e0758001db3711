//! Shared look of the figures: cluster colours, fonts, axis ranges, error mapping.

use std::path::Path;

use plotters::style::RGBColor;

use crate::error::Error;
use howmodels_core::trajectory::Point;

/// Ten distinguishable colours (the "tab10" set); cluster `c` (from 1) gets `CLUSTER[(c-1) % 10]`.
const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];

/// The colour of cluster `id` (ids start at 1; 0 maps to grey).
pub fn cluster_colour(id: usize) -> RGBColor {
    if id == 0 {
        return RGBColor(160, 160, 160);
    }
    PALETTE[(id - 1) % PALETTE.len()]
}

/// Font family of every text.
pub const FONT: &str = "sans-serif";

/// plotters' SVG backend writes a font size of `size / 1.24` (plotters-svg 0.3); [`font`] undoes
/// it, so that the figures' sizes are CSS pixels as the browser renders them at 100%.
const PLOTTERS_FONT_SCALE: f64 = 1.24;

/// The text style of `px` CSS pixels (the em size the SVG will carry).
pub fn font(px: f64) -> plotters::style::FontDesc<'static> {
    use plotters::style::IntoFont;
    (FONT, px * PLOTTERS_FONT_SCALE).into_font()
}

/// The font size of the node and legend texts, in CSS pixels: readable at 100% (the report's
/// browser test asserts at least 9 px as rendered).
pub const TEXT_PX: f64 = 13.0;

/// Titles, in CSS pixels.
pub const TITLE_PX: f64 = 17.0;

/// Estimated width in pixels of `s` at `px`: 0.6 em a character, the mean advance of DejaVu
/// Sans over mixed text (fontconfig's sans-serif on Debian; Chromium's default, Arial, maps to
/// the narrower Liberation Sans where that is installed, about 0.5 em): an upper bound, so that
/// boxes and wrapped lines hold their text in either; the browser test checks that no text
/// leaves its figure.
pub fn text_width(s: &str, px: f64) -> f64 {
    0.6 * px * s.chars().count() as f64
}

/// How many characters of [`text_width`] fit into `width` pixels at `px`.
pub fn chars_in(width: f64, px: f64) -> usize {
    ((width / (0.6 * px)).floor() as usize).max(8)
}

/// Maps a plotting error to [`Error::Draw`] on the figure's file.
pub fn draw_err<E: std::fmt::Display>(path: &Path) -> impl Fn(E) -> Error + '_ {
    move |e| Error::Draw { path: path.to_path_buf(), message: e.to_string() }
}

/// A view of 3-D points onto two axes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct View {
    /// Horizontal axis (0 = x, 1 = y, 2 = z).
    pub h: usize,
    /// Vertical axis.
    pub v: usize,
}

impl View {
    /// Top view: x right, y up.
    pub const TOP: View = View { h: 0, v: 1 };
    /// Side view along y: x right, z up.
    pub const SIDE_XZ: View = View { h: 0, v: 2 };
    /// Side view along x: y right, z up.
    pub const SIDE_YZ: View = View { h: 1, v: 2 };

    /// The two coordinates of `p` in this view.
    pub fn project(self, p: &Point) -> (f64, f64) {
        (p[self.h], p[self.v])
    }

    /// Axis names, e.g. `("x", "y")`.
    pub fn names(self) -> (&'static str, &'static str) {
        const N: [&str; 3] = ["x", "y", "z"];
        (N[self.h], N[self.v])
    }
}

/// Axis ranges enclosing `pts` (projected by `view`) with a 5% margin, widened so that one unit
/// has the same length on both axes in a plot area of `w` x `h` pixels (no distorted shapes).
pub fn equal_ranges<'a>(
    pts: impl IntoIterator<Item = &'a Point>,
    view: View,
    w: f64,
    h: f64,
) -> ((f64, f64), (f64, f64)) {
    let (mut x0, mut x1, mut y0, mut y1) = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
    for p in pts {
        let (a, b) = view.project(p);
        if a.is_finite() && b.is_finite() {
            x0 = x0.min(a);
            x1 = x1.max(a);
            y0 = y0.min(b);
            y1 = y1.max(b);
        }
    }
    if !x0.is_finite() {
        return ((-1.0, 1.0), (-1.0, 1.0));
    }
    let (cx, cy) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
    let mut sx = (x1 - x0).max(1e-9) * 1.1;
    let mut sy = (y1 - y0).max(1e-9) * 1.1;
    if sx < 1e-6 && sy < 1e-6 {
        (sx, sy) = (1.0, 1.0);
    }
    // units per pixel must agree
    let upp = (sx / w).max(sy / h);
    sx = upp * w;
    sy = upp * h;
    ((cx - sx / 2.0, cx + sx / 2.0), (cy - sy / 2.0, cy + sy / 2.0))
}

/// A tick label: at most 3 decimals, trailing zeros dropped (`400`, `0.15`).
pub fn tick(v: &f64) -> String {
    let s = format!("{v:.3}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" {
        "0".into()
    } else {
        s.into()
    }
}

/// Escapes text for HTML / XML.
pub fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_have_equal_scale() {
        let pts = [[0.0, 0.0, 0.0], [10.0, 1.0, 0.0]];
        let ((x0, x1), (y0, y1)) = equal_ranges(&pts, View::TOP, 400.0, 200.0);
        assert!(((x1 - x0) / 400.0 - (y1 - y0) / 200.0).abs() < 1e-12);
        assert!(x0 < 0.0 && x1 > 10.0 && y0 < 0.0 && y1 > 1.0);
    }

    #[test]
    fn ticks_are_short() {
        assert_eq!(tick(&400.0), "400");
        assert_eq!(tick(&0.15), "0.15");
        assert_eq!(tick(&-0.0001), "0");
    }

    #[test]
    fn colours_cycle() {
        assert_eq!(cluster_colour(1), cluster_colour(11));
        assert_ne!(cluster_colour(1), cluster_colour(2));
    }
}
