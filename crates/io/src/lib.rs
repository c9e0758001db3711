//! File formats: segments JSON Lines, point CSVs, the TUM Kitchen layout ([`tum`]),
//! motion-capture recordings ([`mocap`]: Vicon CSV, C3D, BVH).
//!
//! # Example
//!
//! ```
//! let text = r#"{"id": "r1", "action": "Reaching", "points": [[0, 0, 0], [0.1, 0, 0.02], [0.2, 0.01, 0.05], [0.3, 0.02, 0.06]]}"#;
//! let segments = howmodels_io::segments::parse_segments(text, "reaches.jsonl")?;
//! assert_eq!(segments[0].id, "r1");
//!
//! // Errors name the file and the line.
//! let err = howmodels_io::segments::parse_segments("{\"id\": 1}", "bad.jsonl").unwrap_err();
//! assert!(err.to_string().starts_with("bad.jsonl:1:"), "{err}");
//! # Ok::<(), howmodels_io::Error>(())
//! ```
//!
//! Every reader goes through [`read_text`]: a size limit checked before reading, and invalid
//! UTF-8 reported as `file:line: invalid UTF-8 at byte N` (a parse error, not an I/O error).

pub mod assignments;
pub mod error;
pub mod limits;
pub mod mocap;
pub mod model;
pub mod points;
pub mod segments;
pub mod steps;
pub mod tum;
pub mod tum_vocab;

use std::path::Path;

pub use error::{Error, Result};

/// Reads `path` as UTF-8 text of at most `max_bytes` bytes (a leading byte-order mark is
/// dropped). Errors name the file, and for bad UTF-8 the line and byte offset.
pub fn read_text(path: &Path, max_bytes: u64) -> Result<String> {
    let file = path.display().to_string();
    check_size(path, max_bytes)?;
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    let mut text = String::from_utf8(bytes).map_err(|e| {
        let pos = e.utf8_error().valid_up_to();
        let line = e.as_bytes()[..pos].iter().filter(|&&b| b == b'\n').count() + 1;
        Error::parse(file.clone(), line, format!("invalid UTF-8 at byte {pos}"))
    })?;
    if text.starts_with('\u{feff}') {
        text.drain(..'\u{feff}'.len_utf8());
    }
    Ok(text)
}

/// Checks that `path` exists and holds at most `max_bytes` bytes, before it is read (the error
/// names the file and the limit).
pub fn check_size(path: &Path, max_bytes: u64) -> Result<()> {
    let len = std::fs::metadata(path).map_err(|e| Error::io(path, e))?.len();
    if len > max_bytes {
        return Err(Error::parse(
            path.display().to_string(),
            0,
            format!("{len} bytes is over the limit of {max_bytes} bytes"),
        ));
    }
    Ok(())
}

/// A serde_json error's message without its ` at line L column C` suffix (the callers name
/// the file line themselves; serde's line is the line inside the parsed text).
pub fn json_message(e: &serde_json::Error) -> String {
    let s = e.to_string();
    let suffix = format!(" at line {} column {}", e.line(), e.column());
    match s.strip_suffix(&suffix) {
        Some(m) => m.to_string(),
        None => s,
    }
}

/// Line numbers of the records of a CSV text. The csv crate's own `Position::line` counts the
/// blank lines it skips before a record, and CRLF line ends, wrongly; this counts `\n`s up to
/// the record's first byte. Offsets are asked in increasing order, so the whole text is scanned
/// once.
pub(crate) struct LineCursor<'a> {
    text: &'a [u8],
    /// Byte offset counted up to, and the line it is on.
    at: usize,
    line: usize,
}

impl<'a> LineCursor<'a> {
    /// A cursor at the start of `text` (line 1).
    pub(crate) fn new(text: &'a [u8]) -> Self {
        LineCursor { text, at: 0, line: 1 }
    }

    /// The line of the record whose position is `byte` (the blank lines the reader skipped
    /// before it, if the position includes them, are passed over).
    pub(crate) fn line_of(&mut self, byte: usize) -> usize {
        let mut b = byte.clamp(self.at, self.text.len());
        while b < self.text.len() && matches!(self.text[b], b'\n' | b'\r') {
            b += 1;
        }
        self.line += self.text[self.at..b].iter().filter(|&&c| c == b'\n').count();
        self.at = b;
        self.line
    }
}
