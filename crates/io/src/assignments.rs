//! The assignments CSV, written and read here only: `id,cluster,outlier` (segments files) or
//! `episode,hand,action,start,end,objectActedOn,cluster,outlier` (TUM directories; the id is then
//! [`crate::tum::segment_id`] of episode, hand and start). The reader finds the columns by name
//! and names the file line of a bad record (the crate's line cursor: blank lines and CRLF line
//! ends counted as the file has them).

use std::collections::BTreeMap;
use std::path::Path;

use howmodels_core::trajectory::observable;
use howmodels_core::{Assignment, Segment};

use crate::error::{Error, Result};
use crate::tum::segment_id;
use crate::LineCursor;

/// The header of a segments file's assignments.
pub const HEADER: [&str; 3] = ["id", "cluster", "outlier"];

/// The header of a TUM directory's assignments.
pub const TUM_HEADER: [&str; 8] =
    ["episode", "hand", "action", "start", "end", observable::OBJECT_ACTED_ON, "cluster", "outlier"];

fn flag(outlier: bool) -> &'static str {
    if outlier {
        "true"
    } else {
        "false"
    }
}

/// The `id,cluster,outlier` rows as CSV text (header included).
pub fn to_csv(rows: &[Assignment]) -> String {
    let mut w = csv::Writer::from_writer(Vec::new());
    let mut put = |r: [&str; 3]| w.write_record(r).expect("writing to memory");
    put(HEADER);
    for a in rows {
        put([a.id.as_str(), &a.cluster.to_string(), flag(a.outlier)]);
    }
    String::from_utf8(w.into_inner().expect("writing to memory")).expect("UTF-8 in, UTF-8 out")
}

/// Writes `id,cluster,outlier` rows to `path`.
pub fn write_assignments(path: &Path, rows: &[Assignment]) -> Result<()> {
    std::fs::write(path, to_csv(rows)).map_err(|e| Error::io(path, e))
}

/// Writes `episode,hand,action,start,end,objectActedOn,cluster,outlier` for segments loaded from
/// a TUM directory; `assignments[i]` belongs to `segments[i]`.
pub fn write_tum_assignments(path: &Path, segments: &[Segment], assignments: &[Assignment]) -> Result<()> {
    let io = |e: csv::Error| Error::io(path, std::io::Error::other(e));
    let mut w = csv::Writer::from_path(path).map_err(io)?;
    w.write_record(TUM_HEADER).map_err(io)?;
    for (s, a) in segments.iter().zip(assignments) {
        let (ep, hand, start, end) = match &s.source {
            Some(src) => (src.episode.as_str(), src.hand.as_str(), src.start.to_string(), src.end.to_string()),
            None => ("", "", String::new(), String::new()),
        };
        let obj = s.observables.get(observable::OBJECT_ACTED_ON).map_or("", String::as_str);
        let cluster = a.cluster.to_string();
        w.write_record([ep, hand, s.action.as_str(), &start, &end, obj, &cluster, flag(a.outlier)]).map_err(io)?;
    }
    w.flush().map_err(|e| Error::io(path, e))
}

pub use crate::limits::ASSIGNMENTS_FILE_BYTES as MAX_BYTES;

/// Segment id -> cluster, checked against `n_clusters` (ids `1..=n_clusters`).
pub fn read_assignments(path: &Path, n_clusters: usize) -> Result<BTreeMap<String, usize>> {
    let file = path.display().to_string();
    let text = crate::read_text(path, MAX_BYTES)?;
    let mut lines = LineCursor::new(text.as_bytes());
    let mut rdr = csv::ReaderBuilder::new().has_headers(false).trim(csv::Trim::All).from_reader(text.as_bytes());
    let mut records = rdr.records();
    let header: Vec<String> = match records.next() {
        Some(Ok(h)) => h.iter().map(str::to_string).collect(),
        Some(Err(e)) => return Err(Error::parse(&file, 1, e.to_string())),
        None => return Err(Error::parse(&file, 1, "empty file, expected a header")),
    };
    let col = |name: &str| header.iter().position(|h| h == name);
    let cluster_col = col("cluster").ok_or_else(|| Error::parse(&file, 1, "header: no column `cluster`"))?;
    enum Key {
        Id(usize),
        Tum(usize, usize, usize),
    }
    let key = match (col("id"), col("episode"), col("hand"), col("start")) {
        (Some(i), _, _, _) => Key::Id(i),
        (None, Some(e), Some(h), Some(s)) => Key::Tum(e, h, s),
        _ => return Err(Error::parse(&file, 1, "header: needs `id` or `episode`, `hand` and `start`")),
    };
    let mut out = BTreeMap::new();
    for rec in records {
        let rec = match rec {
            Ok(r) => r,
            Err(e) => {
                let line = e.position().map_or(0, |p| lines.line_of(p.byte() as usize));
                return Err(Error::parse(&file, line, e.to_string()));
            }
        };
        let line = rec.position().map_or(0, |p| lines.line_of(p.byte() as usize));
        let id = match key {
            Key::Id(i) => rec[i].to_string(),
            Key::Tum(e, h, s) => {
                let start: i64 = rec[s]
                    .parse()
                    .map_err(|_| Error::parse(&file, line, format!("column start: `{}` is not an integer", &rec[s])))?;
                segment_id(&rec[e], &rec[h], start)
            }
        };
        let c = &rec[cluster_col];
        let cluster: usize =
            c.parse().map_err(|_| Error::parse(&file, line, format!("column cluster: `{c}` is not a cluster id")))?;
        if cluster == 0 || cluster > n_clusters {
            return Err(Error::parse(
                &file,
                line,
                format!("column cluster: {cluster} is not a cluster of the model (1..={n_clusters})"),
            ));
        }
        if out.insert(id.clone(), cluster).is_some() {
            return Err(Error::parse(&file, line, format!("segment `{id}` appears twice")));
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rows() -> Vec<Assignment> {
        vec![
            Assignment { id: "a".into(), cluster: 2, outlier: false },
            Assignment { id: "b,1".into(), cluster: 1, outlier: true },
        ]
    }

    #[test]
    fn written_rows_read_back() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("a.csv");
        write_assignments(&p, &rows()).unwrap();
        assert_eq!(std::fs::read_to_string(&p).unwrap(), "id,cluster,outlier\na,2,false\n\"b,1\",1,true\n");
        let back = read_assignments(&p, 2).unwrap();
        assert_eq!(back, BTreeMap::from([("a".to_string(), 2), ("b,1".to_string(), 1)]));
    }

    #[test]
    fn a_bad_record_names_its_file_line_past_blank_lines_and_crlf() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("a.csv");
        std::fs::write(&p, "id,cluster,outlier\r\na,1,false\r\n\r\n\r\nb,7,false\r\n").unwrap();
        let e = read_assignments(&p, 3).unwrap_err().to_string();
        assert!(e.ends_with("a.csv:5: column cluster: 7 is not a cluster of the model (1..=3)"), "{e}");
    }
}
