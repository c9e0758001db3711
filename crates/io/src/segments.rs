//! The segments file: JSON Lines, one [`Segment`] per line.
//!
//! `{"id": "s17", "action": "Reaching", "points": [[x,y,z], ...], "left_shoulder": [...],
//! "right_shoulder": [...], "observables": {"bodyPartsUsed": "LeftHand"}}`; unknown keys are
//! ignored, blank lines skipped, ids must be unique.

use std::collections::HashSet;
use std::io::{BufRead, Write};
use std::path::Path;

use crate::error::{Error, Result};
use rayon::prelude::*;

use howmodels_core::trajectory::Segment;

pub use crate::limits::SEGMENTS_FILE_BYTES as MAX_FILE_BYTES;

pub use crate::limits::SEGMENT_POINTS as MAX_POINTS_PER_SEGMENT;

/// Lines parsed at a time by [`for_each_chunk`] (in parallel within a chunk).
pub const CHUNK_LINES: usize = 4096;

/// Reads and validates a segments file.
pub fn read_segments(path: &Path) -> Result<Vec<Segment>> {
    let mut out = Vec::new();
    for_each_chunk(path, CHUNK_LINES, |chunk| {
        out.extend(chunk);
        Ok(())
    })?;
    Ok(out)
}

/// Reads a segments file chunk by chunk, so that it is never held whole: about `chunk_lines`
/// lines are read, parsed and validated in parallel, and handed to `f` in file order. Errors
/// are those of [`read_segments`] (the first bad line in file order, named `file:line`);
/// returns the number of segments.
pub fn for_each_chunk(path: &Path, chunk_lines: usize, f: impl FnMut(Vec<Segment>) -> Result<()>) -> Result<usize> {
    let file = path.display().to_string();
    let meta = std::fs::metadata(path).map_err(|e| Error::io(path, e))?;
    if meta.len() > MAX_FILE_BYTES {
        return Err(Error::parse(file, 0, format!("{} bytes is over the limit of {MAX_FILE_BYTES} bytes", meta.len())));
    }
    let r = std::io::BufReader::with_capacity(1 << 20, std::fs::File::open(path).map_err(|e| Error::io(path, e))?);
    read_chunks(r, &file, chunk_lines, f)
}

/// [`read_segments`] on text; `file` names it in errors.
pub fn parse_segments(text: &str, file: &str) -> Result<Vec<Segment>> {
    let mut out = Vec::new();
    read_chunks(text.as_bytes(), file, CHUNK_LINES, |chunk| {
        out.extend(chunk);
        Ok(())
    })?;
    Ok(out)
}

/// The reader behind [`for_each_chunk`] and [`parse_segments`]: lines in chunks, parsed in
/// parallel, checked in order (UTF-8, a leading byte-order mark dropped, unique ids).
fn read_chunks(
    mut r: impl BufRead,
    file: &str,
    chunk_lines: usize,
    mut f: impl FnMut(Vec<Segment>) -> Result<()>,
) -> Result<usize> {
    let mut seen = HashSet::new();
    let (mut line_no, mut offset, mut total) = (0usize, 0usize, 0usize);
    loop {
        let mut lines: Vec<(usize, String)> = Vec::with_capacity(chunk_lines);
        while lines.len() < chunk_lines.max(1) {
            let mut buf = Vec::new();
            let got = r.read_until(b'\n', &mut buf).map_err(|e| Error::io(Path::new(file), e))?;
            if got == 0 {
                break;
            }
            line_no += 1;
            let text = String::from_utf8(buf).map_err(|e| {
                Error::parse(file, line_no, format!("invalid UTF-8 at byte {}", offset + e.utf8_error().valid_up_to()))
            })?;
            offset += got;
            let text =
                if line_no == 1 { text.strip_prefix('\u{feff}').map(str::to_string).unwrap_or(text) } else { text };
            lines.push((line_no, text));
        }
        if lines.is_empty() {
            break;
        }
        let parsed: Vec<Result<Option<Segment>>> = lines.par_iter().map(|(no, l)| parse_line(l, file, *no)).collect();
        let mut chunk = Vec::with_capacity(parsed.len());
        for ((no, _), seg) in lines.iter().zip(parsed) {
            if let Some(seg) = seg? {
                if !seen.insert(seg.id.clone()) {
                    return Err(Error::parse(file, *no, format!("id: `{}` appears twice", seg.id)));
                }
                chunk.push(seg);
            }
        }
        total += chunk.len();
        if !chunk.is_empty() {
            f(chunk)?;
        }
    }
    if total == 0 {
        return Err(Error::parse(file, 1, "no segments in the file"));
    }
    Ok(total)
}

/// One line of a segments file: `None` for a blank line, else a validated segment.
fn parse_line(line: &str, file: &str, line_no: usize) -> Result<Option<Segment>> {
    if line.trim().is_empty() {
        return Ok(None);
    }
    if !line.trim_start().starts_with('{') {
        return Err(Error::parse(file, line_no, "a segment must be a JSON object `{...}`"));
    }
    let seg: Segment = serde_json::from_str(line)
        .map_err(|e| Error::parse(file, line_no, format!("column {}: {}", e.column(), super::json_message(&e))))?;
    if seg.points.len() > MAX_POINTS_PER_SEGMENT {
        return Err(Error::parse(
            file,
            line_no,
            format!("segment {}: {} points is over the limit of {MAX_POINTS_PER_SEGMENT}", seg.id, seg.points.len()),
        ));
    }
    seg.validate().map_err(|e| Error::parse(file, line_no, e.to_string()))?;
    Ok(Some(seg))
}

/// Writes segments as JSON Lines.
pub fn write_segments(path: &Path, segments: &[Segment]) -> Result<()> {
    let f = std::fs::File::create(path).map_err(|e| Error::io(path, e))?;
    let mut w = std::io::BufWriter::new(f);
    for s in segments {
        serde_json::to_writer(&mut w, s).map_err(|e| Error::io(path, e.into()))?;
        w.write_all(b"\n").map_err(|e| Error::io(path, e))?;
    }
    w.flush().map_err(|e| Error::io(path, e))
}

#[cfg(test)]
mod tests {
    use super::*;

    const OK: &str = r#"{"id":"a","action":"Reaching","points":[[0,0,0],[1,0,0],[2,0,0],[3,1,0]],"extra":1}"#;

    #[test]
    fn reads_and_ignores_unknown_keys() {
        let s = parse_segments(&format!("{OK}\n\n"), "f").unwrap();
        assert_eq!(s[0].id, "a");
        assert_eq!(s[0].points.len(), 4);
    }

    #[test]
    fn errors_name_file_line_and_field() {
        let short = r#"{"id":"b","points":[[0,0,0],[1,0,0]]}"#;
        let e = parse_segments(&format!("{OK}\n{short}\n"), "f.jsonl").unwrap_err().to_string();
        assert!(e.starts_with("f.jsonl:2:") && e.contains("points"), "{e}");
        let e = parse_segments(&format!("{OK}\n{OK}\n"), "f").unwrap_err().to_string();
        assert!(e.contains("f:2") && e.contains("twice"), "{e}");
        let e = parse_segments("{\"id\": 3}", "f").unwrap_err().to_string();
        assert!(e.starts_with("f:1:"), "{e}");
        let bad_sh = r#"{"id":"c","points":[[0,0,0],[1,0,0],[2,0,0],[3,1,0]],"left_shoulder":[[0,0,0]],"right_shoulder":[[0,0,0]]}"#;
        assert!(parse_segments(bad_sh, "f").unwrap_err().to_string().contains("left_shoulder"));
    }
}
