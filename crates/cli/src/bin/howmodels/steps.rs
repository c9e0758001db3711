//! `howmodels steps INPUT.jsonl --out STEPS.csv`: the step vectors (eq. 2) of every segment after
//! the default preprocessing, flattened, one row per segment: the very representation that
//! CLUSTERTRAJ clusters, for other tools to cluster the same data (bench/peers).

use std::io::Write;
use std::path::{Path, PathBuf};

use howmodels_cli::Error;
use howmodels_core::trajectory::step_vectors;
use howmodels_core::{Preprocess, Segment};
use rayon::prelude::*;

/// Preprocesses every segment of a segments file as `howmodels cluster` does by default (trim
/// 16% / 9%, smoothing-spline resampling to 100 points, shoulder frame, end at the origin) and
/// writes its 99 step vectors (eq. 2) as CSV: `id,d0_x,d0_y,d0_z,d1_x,...,d98_z`. Values are
/// written in `f32`, the precision the clustering kernels use.
#[derive(clap::Args)]
pub struct Args {
    /// Segments file (JSON Lines), or motion capture (a Vicon `.csv`, `.c3d` or `.bvh` file or
    /// a directory of them).
    input: PathBuf,
    /// Where to write the step vectors: CSV, or with the extension `.npy` a NumPy float32 array
    /// `(segments, 3 x 99)` in file order (what `howmodels cluster` reads back).
    #[arg(long)]
    out: PathBuf,
    #[command(flatten)]
    mocap: crate::mocap::MocapArgs,
}

pub fn run(a: Args) -> howmodels_cli::Result<()> {
    // Read and preprocessed chunk by chunk: only the step vectors are held.
    let (mut ids, mut rows) = (Vec::new(), Vec::new());
    if a.mocap.applies(&a.input) {
        let segs = a.mocap.read(&a.input)?;
        rows = step_rows(&segs, &Preprocess::default(), None)?;
        ids = segs.into_iter().map(|s| s.id).collect();
    } else {
        howmodels_io::segments::for_each_chunk(&a.input, howmodels_io::segments::CHUNK_LINES, |chunk| {
            let r = step_rows(&chunk, &Preprocess::default(), rows.first().map(Vec::len))?;
            ids.extend(chunk.into_iter().map(|s| s.id));
            rows.extend(r);
            Ok(())
        })?;
    }
    if a.out.extension().is_some_and(|e| e == "npy") {
        howmodels_io::steps::write_npy(&a.out, &rows)?;
    } else {
        write_rows(&a.out, &ids, &rows)?;
    }
    let components = rows.first().map_or(0, Vec::len);
    crate::common::emit(&format!(
        "{} segments, {components} step vectors each, written to {}\n",
        rows.len(),
        a.out.display()
    ))
}

/// The step vectors of every preprocessed segment; all segments must end up with the same
/// number of points (they do whenever `preprocess` resamples): `first`, the count of the file's
/// first segment when it came in an earlier chunk, else this chunk's first.
pub fn step_rows(
    segments: &[Segment],
    preprocess: &Preprocess,
    first: Option<usize>,
) -> howmodels_core::Result<Vec<Vec<[f64; 3]>>> {
    preprocess.validate()?;
    let rows: Vec<Vec<[f64; 3]>> = segments
        .par_iter()
        .map(|s| preprocess.apply(s).map(|p| step_vectors(&p)))
        .collect::<howmodels_core::Result<_>>()?;
    if let Some(first) = first.or_else(|| rows.first().map(Vec::len)) {
        if let Some((s, r)) = segments.iter().zip(&rows).find(|(_, r)| r.len() != first) {
            return Err(howmodels_core::Error::segment(
                s.id.clone(),
                format!("{} step vectors after preprocessing, the first segment has {first}", r.len()),
            ));
        }
    }
    Ok(rows)
}

/// Writes the CSV: a header, then `id` and the flattened step vectors of each segment.
fn write_rows(path: &Path, ids: &[String], rows: &[Vec<[f64; 3]>]) -> howmodels_cli::Result<()> {
    let io = |e: std::io::Error| Error::io(path, e);
    let f = std::fs::File::create(path).map_err(io)?;
    let mut w = std::io::BufWriter::new(f);
    let components = rows.first().map_or(0, Vec::len);
    let mut header = String::from("id");
    for k in 0..components {
        header.push_str(&format!(",d{k}_x,d{k}_y,d{k}_z"));
    }
    writeln!(w, "{header}").map_err(io)?;
    for (id, r) in ids.iter().zip(rows) {
        // Ids come from JSON and may hold anything: quote them as CSV requires.
        let mut line = csv_field(id);
        for d in r {
            for v in d {
                line.push(',');
                line.push_str(&(*v as f32).to_string());
            }
        }
        writeln!(w, "{line}").map_err(io)?;
    }
    w.flush().map_err(io)
}

/// A CSV field, quoted when it holds a comma, quote or line break.
fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use howmodels_core::eval::families::{families, ALL};

    #[test]
    fn rows_are_the_step_vectors_of_the_preprocessed_points() {
        let dir = tempfile::tempdir().unwrap();
        let (input, out) = (dir.path().join("s.jsonl"), dir.path().join("steps.csv"));
        let (segs, _) = families(&ALL, 2, 0, 3);
        howmodels_io::segments::write_segments(&input, &segs).unwrap();
        run(Args { input, out: out.clone(), mocap: crate::mocap::MocapArgs::default() }).unwrap();
        let text = std::fs::read_to_string(out).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        assert_eq!(lines.len(), 9);
        let header: Vec<&str> = lines[0].split(',').collect();
        assert_eq!(header.len(), 1 + 99 * 3);
        assert_eq!((header[0], header[1], header[297]), ("id", "d0_x", "d98_z"));
        let pts = Preprocess::default().apply(&segs[5]).unwrap();
        let row: Vec<&str> = lines[6].split(',').collect();
        assert_eq!(row[0], segs[5].id);
        for k in [0, 40, 98] {
            for c in 0..3 {
                let v: f32 = row[1 + 3 * k + c].parse().unwrap();
                assert_eq!(v, (pts[k + 1][c] - pts[k][c]) as f32, "step {k} coordinate {c}");
            }
        }
        // The steps add up to the whole motion, which ends at the origin (align_end).
        let sum: f64 = (0..99).map(|k| row[1 + 3 * k].parse::<f64>().unwrap()).sum();
        assert!((sum + pts[0][0]).abs() < 1e-4, "{sum} vs {}", pts[0][0]);
    }

    #[test]
    fn a_segment_too_short_is_named() {
        let mut segs = families(&ALL, 1, 0, 1).0;
        segs[2].points.truncate(4);
        let e = step_rows(&segs, &Preprocess::default(), None).unwrap_err().to_string();
        assert!(e.contains(&segs[2].id), "{e}");
    }

    #[test]
    fn ids_with_commas_are_quoted() {
        assert_eq!(csv_field("a,b"), "\"a,b\"");
        assert_eq!(csv_field("a\"b"), "\"a\"\"b\"");
        assert_eq!(csv_field("t1"), "t1");
    }
}
