//! The segments file: JSON Lines, one [`Segment`] per line.
//!
//! `{"id": "s17", "action": "Reaching", "points": [[x,y,z], ...], "left_shoulder": [...],
//! "right_shoulder": [...], "observables": {"bodyPartsUsed": "LeftHand"}}`; unknown keys are
//! ignored, blank lines skipped, ids must be unique.

use std::collections::HashSet;
use std::io::Write;
use std::path::Path;

use crate::error::{Error, Result};
use crate::trajectory::Segment;

/// Largest segments file accepted (bytes).
pub const MAX_FILE_BYTES: u64 = 4 << 30;

/// Most points accepted in one segment (`points`; the shoulders must match it).
pub const MAX_POINTS_PER_SEGMENT: usize = 1_000_000;

/// Reads and validates a segments file.
pub fn read_segments(path: &Path) -> Result<Vec<Segment>> {
    let text = super::read_text(path, MAX_FILE_BYTES)?;
    parse_segments(&text, &path.display().to_string())
}

/// [`read_segments`] on text; `file` names it in errors.
pub fn parse_segments(text: &str, file: &str) -> Result<Vec<Segment>> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut out: Vec<Segment> = Vec::new();
    let mut seen = HashSet::new();
    for (i, line) in text.lines().enumerate() {
        let line_no = i + 1;
        if line.trim().is_empty() {
            continue;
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
        if !seen.insert(seg.id.clone()) {
            return Err(Error::parse(file, line_no, format!("id: `{}` appears twice", seg.id)));
        }
        out.push(seg);
    }
    if out.is_empty() {
        return Err(Error::parse(file, 1, "no segments in the file"));
    }
    Ok(out)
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
