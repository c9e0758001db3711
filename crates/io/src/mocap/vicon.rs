//! The Vicon Nexus "Trajectories" CSV export.
//!
//! ```text
//! ﻿Trajectories                      <- a UTF-8 byte-order mark may come first
//! 100                               <- frames per second
//! ,,ADL001:RSHO1,,,ADL001:RSHO2,,,  <- marker names, `Subject:MARKER`, one per X,Y,Z triple
//! Frame,Sub Frame,X,Y,Z,X,Y,Z,...
//! ,,mm,mm,mm,mm,mm,mm,...           <- units per column: mm, cm or m
//! 1,0,128.88,-275.60,357.32,...     <- one line per frame; a marker not seen is three empty fields
//! ```
//!
//! A file may hold other sections (`Devices`, `Model Outputs`) before or after; only the
//! `Trajectories` section is read, up to the first blank line. Positions are converted to
//! millimetres (the unit of the TUM data and of the rest of the project). Errors name the file,
//! the line, and the marker and field at fault.

use crate::error::{Error, Result};
use howmodels_core::trajectory::Point;

use super::Recording;

pub use crate::limits::VICON_FILE_BYTES as MAX_FILE_BYTES;

/// Reads a Vicon trajectories CSV file.
pub fn read(path: &std::path::Path) -> Result<Recording> {
    let text = crate::read_text(path, MAX_FILE_BYTES)?;
    parse(&text, &path.display().to_string())
}

/// Millimetres per unit.
fn unit_scale(unit: &str) -> Option<f64> {
    match unit.trim() {
        "mm" => Some(1.0),
        "cm" => Some(10.0),
        "m" => Some(1000.0),
        _ => None,
    }
}

/// Parses the text of a Vicon trajectories CSV export; `file` names it in errors.
pub fn parse(text: &str, file: &str) -> Result<Recording> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut lines = text.lines().enumerate().map(|(i, l)| (i + 1, l.strip_suffix('\r').unwrap_or(l))).peekable();
    let first_field = |l: &str| l.split(',').next().unwrap_or("").trim().to_string();
    // The section header.
    let mut header_line = None;
    for (no, l) in lines.by_ref() {
        if first_field(l).eq_ignore_ascii_case("trajectories") {
            header_line = Some(no);
            break;
        }
    }
    let Some(header_line) = header_line else {
        let first = text.lines().next().unwrap_or("");
        let shown: String = first.chars().take(40).collect();
        return Err(Error::parse(
            file,
            1,
            format!("no `Trajectories` section: not a Vicon Nexus trajectories export (line 1 is `{shown}`)"),
        ));
    };
    let mut next = |what: &str| {
        lines.next().ok_or_else(|| Error::parse(file, header_line, format!("the file ends before the {what} line")))
    };
    let (no, rate_line) = next("frame rate")?;
    let rate_text = first_field(rate_line);
    let frame_rate: f64 = rate_text
        .parse()
        .ok()
        .filter(|r: &f64| r.is_finite() && *r > 0.0)
        .ok_or_else(|| Error::parse(file, no, format!("frame rate: `{rate_text}` is not a positive number")))?;
    let (names_no, names_line) = next("marker names")?;
    let name_fields: Vec<&str> = names_line.split(',').collect();
    let mut markers: Vec<String> = Vec::new();
    let mut columns: Vec<usize> = Vec::new();
    for (c, f) in name_fields.iter().enumerate().skip(2) {
        let f = f.trim();
        if f.is_empty() {
            continue;
        }
        let bare = super::markers::bare_name(f);
        if let Some(k) = markers.iter().position(|m| m.eq_ignore_ascii_case(bare)) {
            return Err(Error::parse(
                file,
                names_no,
                format!("marker `{bare}` appears twice (columns {} and {})", columns[k] + 1, c + 1),
            ));
        }
        markers.push(bare.to_string());
        columns.push(c);
    }
    if markers.is_empty() {
        return Err(Error::parse(file, names_no, "no marker names (expected `,,Subject:MARKER,,,...`)"));
    }
    for (k, c) in columns.iter().enumerate() {
        if let Some(&next_c) = columns.get(k + 1) {
            if next_c < c + 3 {
                return Err(Error::parse(
                    file,
                    names_no,
                    format!("marker `{}` at column {} leaves no room for its X, Y, Z", markers[k], c + 1),
                ));
            }
        }
    }
    let (axes_no, axes_line) = next("`Frame,Sub Frame,X,Y,Z` header")?;
    let axes: Vec<&str> = axes_line.split(',').map(str::trim).collect();
    if !axes.first().is_some_and(|a| a.eq_ignore_ascii_case("frame")) {
        return Err(Error::parse(
            file,
            axes_no,
            format!("expected `Frame,Sub Frame,X,Y,Z,...`, found `{}`", axes.first().unwrap_or(&"")),
        ));
    }
    for (m, &c) in markers.iter().zip(&columns) {
        for (d, want) in ["X", "Y", "Z"].iter().enumerate() {
            let got = axes.get(c + d).copied().unwrap_or("");
            if !got.eq_ignore_ascii_case(want) {
                return Err(Error::parse(
                    file,
                    axes_no,
                    format!("marker `{m}`: column {} is `{got}`, expected `{want}`", c + d + 1),
                ));
            }
        }
    }
    let (units_no, units_line) = next("units")?;
    let units: Vec<&str> = units_line.split(',').collect();
    let mut scales = Vec::with_capacity(markers.len());
    for (m, &c) in markers.iter().zip(&columns) {
        let unit = units.get(c).copied().unwrap_or("").trim();
        let s = unit_scale(unit).ok_or_else(|| {
            Error::parse(file, units_no, format!("marker `{m}`: unit `{unit}` (column {}) is not mm, cm or m", c + 1))
        })?;
        scales.push(s);
    }
    let count = markers.len();
    let mut rec = Recording {
        file: file.to_string(),
        frame_rate,
        frames: Vec::new(),
        lines: Vec::new(),
        markers,
        positions: vec![Vec::new(); count],
    };
    // Nexus writes every field of every frame (three empty ones for a marker not seen): a last
    // line with fewer is a file cut short while it was written or copied.
    let width = columns.last().map_or(0, |c| c + 3);
    while let Some((no, l)) = lines.next() {
        if l.trim().is_empty() {
            break; // the end of the section
        }
        let fields: Vec<&str> = l.split(',').collect();
        let frame_text = fields[0].trim();
        if fields.len() < width && lines.peek().is_none() {
            return Err(Error::parse(
                file,
                no,
                format!(
                    "the file ends inside the line of frame `{frame_text}` ({} of its {width} fields): it is truncated",
                    fields.len()
                ),
            ));
        }
        let frame: i64 = frame_text
            .parse()
            .map_err(|_| Error::parse(file, no, format!("Frame: `{frame_text}` is not a frame number")))?;
        if let Some(&last) = rec.frames.last() {
            if frame <= last {
                return Err(Error::parse(file, no, format!("Frame: {frame} does not follow frame {last}")));
            }
        }
        for (k, &c) in columns.iter().enumerate() {
            let get = |d: usize| fields.get(c + d).map_or("", |f| f.trim());
            let raw = [get(0), get(1), get(2)];
            let empty = raw.iter().filter(|f| f.is_empty()).count();
            let p = match empty {
                3 => None,
                0 => {
                    let mut p: Point = [0.0; 3];
                    for d in 0..3 {
                        let v: f64 = raw[d].parse().ok().filter(|v: &f64| v.is_finite()).ok_or_else(|| {
                            Error::parse(
                                file,
                                no,
                                format!(
                                    "frame {frame}, marker `{}`: {} = `{}` is not a number",
                                    rec.markers[k],
                                    ["X", "Y", "Z"][d],
                                    raw[d]
                                ),
                            )
                        })?;
                        p[d] = v * scales[k];
                    }
                    Some(p)
                }
                _ => {
                    return Err(Error::parse(
                        file,
                        no,
                        format!(
                            "frame {frame}, marker `{}`: some of X, Y, Z are empty, not all (`{}`)",
                            rec.markers[k],
                            raw.join(",")
                        ),
                    ))
                }
            };
            rec.positions[k].push(p);
        }
        rec.frames.push(frame);
        rec.lines.push(no);
    }
    if rec.frames.is_empty() {
        return Err(Error::parse(file, units_no + 1, "no frames after the units line"));
    }
    Ok(rec)
}

#[cfg(test)]
mod tests {
    use super::*;

    const OK: &str = "\u{feff}Trajectories\n100\n,,S:A,,,S:B,,\nFrame,Sub Frame,X,Y,Z,X,Y,Z\n,,mm,mm,mm,m,m,m\n1,0,1,2,3,0.5,0.25,1\n2,0,4,5,6,,,\n";

    #[test]
    fn reads_markers_frames_units_and_unseen_markers() {
        let r = parse(OK, "f.csv").unwrap();
        assert_eq!(r.frame_rate, 100.0);
        assert_eq!(r.markers, vec!["A", "B"]);
        assert_eq!(r.frames, vec![1, 2]);
        assert_eq!(r.lines, vec![6, 7]);
        assert_eq!(r.positions[0], vec![Some([1.0, 2.0, 3.0]), Some([4.0, 5.0, 6.0])]);
        assert_eq!(r.positions[1], vec![Some([500.0, 250.0, 1000.0]), None]);
    }

    #[test]
    fn errors_name_line_frame_marker_and_field() {
        let e = parse(&OK.replace("4,5,6", "4,x5,6"), "f.csv").unwrap_err().to_string();
        assert!(
            e.starts_with("f.csv:7:") && e.contains("frame 2") && e.contains("`A`") && e.contains("Y = `x5`"),
            "{e}"
        );
        let e = parse(&OK.replace(",,mm,mm,mm,m", ",,mm,mm,mm,in"), "f.csv").unwrap_err().to_string();
        assert!(e.starts_with("f.csv:5:") && e.contains("`B`") && e.contains("`in`"), "{e}");
        let e = parse(&OK.replace("4,5,6", "4,,6"), "f.csv").unwrap_err().to_string();
        assert!(e.starts_with("f.csv:7:") && e.contains("some of X, Y, Z"), "{e}");
        let e = parse("Frame,X\n1,2\n", "f.csv").unwrap_err().to_string();
        assert!(e.contains("no `Trajectories` section"), "{e}");
        let e = parse(&OK.replace("\n100\n", "\nfast\n"), "f.csv").unwrap_err().to_string();
        assert!(e.starts_with("f.csv:2:") && e.contains("frame rate"), "{e}");
        let e = parse(&OK.replace("2,0,4", "1,0,4"), "f.csv").unwrap_err().to_string();
        assert!(e.starts_with("f.csv:7:") && e.contains("does not follow"), "{e}");
        let e = parse("Trajectories\n100\n", "f.csv").unwrap_err().to_string();
        assert!(e.contains("ends before the marker names"), "{e}");
        // Cut inside the last line: named as a truncated file, wherever the cut falls.
        for cut in ["2,0,4,5,6,", "2,0,4,5", "2,0,4,5,6"] {
            let e = parse(&OK.replace("2,0,4,5,6,,,\n", cut), "f.csv").unwrap_err().to_string();
            assert!(e.starts_with("f.csv:7:") && e.contains("truncated"), "{cut}: {e}");
        }
    }

    #[test]
    fn other_sections_are_skipped() {
        let text = format!(
            "Devices\n1000\n,,Force\nFrame,Sub Frame,Fx\n,,N\n1,0,3\n\n{}\n\nModel Outputs\n",
            OK.trim_start_matches('\u{feff}')
        );
        let r = parse(&text, "f.csv").unwrap();
        assert_eq!((r.frames.len(), r.markers.len()), (2, 2));
    }
}
