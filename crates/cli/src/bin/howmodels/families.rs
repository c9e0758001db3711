//! `howmodels families --per-family N --out SEGMENTS.jsonl --labels LABELS.csv`: labelled
//! synthetic trajectory families (`howmodels_core::eval::families`) for benchmarks and the peer
//! comparison (bench/peers), with their known family as ground truth.

use std::path::{Path, PathBuf};

use howmodels_cli::Error;
use howmodels_core::eval::families::{families, Family, ALL};

/// Writes `N` noisy segments of each of the four reaching-like families (straight, curved to
/// the left, up, down; random speed, length, scale and placement) as a segments file, and
/// every segment's family as `id,family` CSV. Same seed, same files.
#[derive(clap::Args)]
pub struct Args {
    /// Segments per family (the file holds 4 x N segments, ids `t0`, `t1`, ...).
    #[arg(long)]
    per_family: usize,
    /// Segments that get a tracking glitch (a run of frames jumping away), i.e. outliers.
    #[arg(long, default_value_t = 0)]
    glitches: usize,
    /// Seed of every random draw.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Where to write the segments (JSON Lines).
    #[arg(long)]
    out: PathBuf,
    /// Where to write the known families: `id,family`.
    #[arg(long)]
    labels: PathBuf,
}

/// The name of a family in the labels file.
pub fn family_name(f: Family) -> &'static str {
    match f {
        Family::Straight => "straight",
        Family::CurvedLeft => "curved_left",
        Family::Up => "up",
        Family::Down => "down",
    }
}

pub fn run(a: Args) -> howmodels_cli::Result<()> {
    if a.per_family == 0 {
        return Err(Error::param("per-family", "at least 1 segment per family is needed"));
    }
    let (segs, labels) = families(&ALL, a.per_family, a.glitches, a.seed);
    howmodels_io::segments::write_segments(&a.out, &segs)?;
    let ids: Vec<&str> = segs.iter().map(|s| s.id.as_str()).collect();
    write_labels(&a.labels, &ids, &labels)?;
    crate::common::emit(&format!(
        "{} segments ({} families x {}, {} glitches) written to {}, labels to {}\n",
        segs.len(),
        ALL.len(),
        a.per_family,
        a.glitches.min(segs.len()),
        a.out.display(),
        a.labels.display()
    ))
}

/// Writes `id,family` rows.
fn write_labels(path: &Path, ids: &[&str], labels: &[Family]) -> howmodels_cli::Result<()> {
    let io = |e: csv::Error| Error::io(path, std::io::Error::other(e));
    let mut w = csv::Writer::from_path(path).map_err(io)?;
    w.write_record(["id", "family"]).map_err(io)?;
    for (id, f) in ids.iter().zip(labels) {
        w.write_record([*id, family_name(*f)]).map_err(io)?;
    }
    w.flush().map_err(|e| Error::io(path, e))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run_in(dir: &Path, per_family: usize, seed: u64) -> howmodels_cli::Result<(String, String)> {
        let (out, labels) = (dir.join("s.jsonl"), dir.join("l.csv"));
        run(Args { per_family, glitches: 2, seed, out: out.clone(), labels: labels.clone() })?;
        Ok((std::fs::read_to_string(out).unwrap(), std::fs::read_to_string(labels).unwrap()))
    }

    #[test]
    fn writes_segments_and_matching_labels() {
        let dir = tempfile::tempdir().unwrap();
        let (segs, labels) = run_in(dir.path(), 3, 7).unwrap();
        let parsed = howmodels_io::segments::parse_segments(&segs, "s.jsonl").unwrap();
        assert_eq!(parsed.len(), 12);
        let rows: Vec<&str> = labels.lines().collect();
        assert_eq!(rows[0], "id,family");
        assert_eq!(rows.len(), 13);
        // Row i names segment i; the families cycle in the order of ALL.
        for (i, (row, seg)) in rows[1..].iter().zip(&parsed).enumerate() {
            assert_eq!(*row, format!("{},{}", seg.id, family_name(ALL[i % 4])));
        }
    }

    #[test]
    fn same_seed_same_files_other_seed_other_segments() {
        let (d1, d2, d3) = (tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap(), tempfile::tempdir().unwrap());
        let a = run_in(d1.path(), 2, 5).unwrap();
        assert_eq!(a, run_in(d2.path(), 2, 5).unwrap());
        let c = run_in(d3.path(), 2, 6).unwrap();
        assert_ne!(a.0, c.0);
        assert_eq!(a.1, c.1);
    }

    #[test]
    fn zero_per_family_is_a_parameter_error() {
        let dir = tempfile::tempdir().unwrap();
        let e = run_in(dir.path(), 0, 1).unwrap_err();
        assert!(matches!(e, Error::Core(howmodels_core::Error::Param { .. })), "{e}");
        assert!(e.to_string().contains("per-family"), "{e}");
    }
}
