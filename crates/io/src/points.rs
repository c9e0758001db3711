//! POINTS.csv: one point per row, any dimension, optional header.

use std::path::Path;

use crate::error::{Error, Result};

pub use crate::limits::POINTS_FILE_BYTES as MAX_FILE_BYTES;

pub use crate::limits::POINTS_ROWS as MAX_POINTS;

/// Reads points from a CSV file: one point per row, every row of the same width, numbers
/// only; a first row that is not numeric is taken as a header. Returns `(flat values, dim)`.
pub fn read_points(path: &Path) -> Result<(Vec<f64>, usize)> {
    let file = path.display().to_string();
    let text = super::read_text(path, MAX_FILE_BYTES)?;
    parse_points(&text, &file)
}

/// [`read_points`] on text; `file` names it in errors.
pub fn parse_points(text: &str, file: &str) -> Result<(Vec<f64>, usize)> {
    let mut rdr =
        csv::ReaderBuilder::new().has_headers(false).flexible(true).trim(csv::Trim::All).from_reader(text.as_bytes());
    let mut values = Vec::new();
    let mut dim = 0usize;
    let mut rows = 0usize;
    // Lines counted from the records' byte offsets (blank lines and quoted line breaks before a
    // record count; the csv crate's own line numbers do not).
    let mut lines = super::LineCursor::new(text.as_bytes());
    for (i, rec) in rdr.records().enumerate() {
        let rec = rec.map_err(|e| {
            let line = e.position().map_or(i + 1, |p| lines.line_of(p.byte() as usize));
            Error::parse(file, line, e.to_string())
        })?;
        let line = rec.position().map_or(i + 1, |p| lines.line_of(p.byte() as usize));
        if rec.iter().all(|f| f.is_empty()) {
            continue;
        }
        let parsed: std::result::Result<Vec<f64>, _> = rec.iter().map(str::parse::<f64>).collect();
        let row = match parsed {
            Ok(r) => r,
            Err(_) if rows == 0 && dim == 0 && values.is_empty() && line == 1 => continue, // header
            Err(_) => {
                let (col, bad) =
                    rec.iter().enumerate().find(|(_, f)| f.parse::<f64>().is_err()).expect("one field fails");
                return Err(Error::parse(file, line, format!("column {}: `{bad}` is not a number", col + 1)));
            }
        };
        if let Some(col) = row.iter().position(|v| !v.is_finite()) {
            return Err(Error::parse(file, line, format!("column {}: non-finite value", col + 1)));
        }
        if dim == 0 {
            dim = row.len();
        } else if row.len() != dim {
            return Err(Error::parse(file, line, format!("{} values, earlier rows have {dim}", row.len())));
        }
        if rows == MAX_POINTS {
            return Err(Error::parse(file, line, format!("more than {MAX_POINTS} points (the limit)")));
        }
        values.extend(row);
        rows += 1;
    }
    if rows == 0 {
        return Err(Error::parse(file, 1, "no points in the file"));
    }
    Ok((values, dim))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn header_and_rows() {
        let (v, d) = parse_points("x,y\n1,2\n3,4\n", "p.csv").unwrap();
        assert_eq!((v, d), (vec![1.0, 2.0, 3.0, 4.0], 2));
    }

    #[test]
    fn errors_name_the_true_line_after_blank_lines() {
        let e = parse_points("x,y\n\n\n1,a\n", "p.csv").unwrap_err().to_string();
        assert!(e.starts_with("p.csv:4:"), "{e}");
        let e = parse_points("1,2\n\"3\n\",4\n5,b\n", "p.csv").unwrap_err().to_string();
        assert!(e.starts_with("p.csv:4:"), "{e}");
    }

    #[test]
    fn errors_name_the_line() {
        let e = parse_points("1,2\n3\n", "p.csv").unwrap_err().to_string();
        assert!(e.starts_with("p.csv:2:"), "{e}");
        let e = parse_points("1,2\n3,abc\n", "p.csv").unwrap_err().to_string();
        assert!(e.contains("p.csv:2: column 2"), "{e}");
        assert!(parse_points("", "p.csv").is_err());
        assert!(parse_points("1,NaN\n", "p.csv").unwrap_err().to_string().contains("non-finite"));
    }
}
