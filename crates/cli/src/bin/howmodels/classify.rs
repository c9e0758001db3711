//! `howmodels classify MODEL.json INPUT`.

use std::path::PathBuf;

use howmodels_core::Assignment;
use rayon::prelude::*;

use crate::common;

/// CLASSIFYTRAJ: unseen segments down a saved tree. Writes `id,cluster,outlier` (outlier is
/// always false for unseen segments) to --assignments, or to stdout.
#[derive(clap::Args)]
pub struct Args {
    /// A model written by `howmodels cluster`.
    model: PathBuf,
    /// Segments file (JSON Lines), or motion capture (a Vicon `.csv`, `.c3d` or `.bvh` file or
    /// a directory of them).
    input: PathBuf,
    /// Where to write the CSV (default: stdout).
    #[arg(long)]
    assignments: Option<PathBuf>,
    #[command(flatten)]
    mocap: crate::mocap::MocapArgs,
}

pub fn run(a: Args) -> howmodels_cli::Result<()> {
    let model = howmodels_io::model::read_cluster_model(&a.model)?;
    let segments = if a.mocap.applies(&a.input) {
        a.mocap.read(&a.input)?
    } else {
        howmodels_io::segments::read_segments(&a.input)?
    };
    let rows: Vec<Assignment> = segments
        .par_iter()
        .map(|s| Ok(Assignment { id: s.id.clone(), cluster: model.classify(s)?, outlier: false }))
        .collect::<howmodels_cli::Result<_>>()?;
    match &a.assignments {
        Some(p) => howmodels_io::assignments::write_assignments(p, &rows)?,
        None => common::emit(&howmodels_io::assignments::to_csv(&rows))?,
    }
    Ok(())
}
