//! Reading an assignments CSV back: `id,cluster,outlier` (segments files) or
//! `episode,hand,action,start,end,objectActedOn,cluster,outlier` (TUM directories; the id is then
//! [`crate::tum::segment_id`] of episode, hand and start). Columns are found by name.

use std::collections::BTreeMap;
use std::path::Path;

use crate::error::{Error, Result};
use crate::tum::segment_id;

/// Segment id -> cluster, checked against `n_clusters` (ids `1..=n_clusters`).
pub fn read_assignments(path: &Path, n_clusters: usize) -> Result<BTreeMap<String, usize>> {
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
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
    for (k, rec) in records.enumerate() {
        let line = k + 2;
        let rec = rec.map_err(|e| Error::parse(&file, line, e.to_string()))?;
        let id = match key {
            Key::Id(i) => rec[i].to_string(),
            Key::Tum(e, h, s) => {
                let start: i64 =
                    rec[s].parse().map_err(|_| Error::parse(&file, line, format!("column start: `{}` is not an integer", &rec[s])))?;
                segment_id(&rec[e], &rec[h], start)
            }
        };
        let c = &rec[cluster_col];
        let cluster: usize = c.parse().map_err(|_| Error::parse(&file, line, format!("column cluster: `{c}` is not a cluster id")))?;
        if cluster == 0 || cluster > n_clusters {
            return Err(Error::parse(&file, line, format!("column cluster: {cluster} is not a cluster of the model (1..={n_clusters})")));
        }
        if out.insert(id.clone(), cluster).is_some() {
            return Err(Error::parse(&file, line, format!("segment `{id}` appears twice")));
        }
    }
    Ok(out)
}
