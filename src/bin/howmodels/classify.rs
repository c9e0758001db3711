//! `howmodels classify MODEL.json INPUT`.

use std::path::PathBuf;

use howmodels::{Assignment, ClusterModel, Error};
use rayon::prelude::*;

use crate::common;

/// CLASSIFYTRAJ: unseen segments down a saved tree. Writes `id,cluster,outlier` (outlier is
/// always false for unseen segments) to --assignments, or to stdout.
#[derive(clap::Args)]
pub struct Args {
    /// A model written by `howmodels cluster`.
    model: PathBuf,
    /// Segments file (JSON Lines).
    input: PathBuf,
    /// Where to write the CSV (default: stdout).
    #[arg(long)]
    assignments: Option<PathBuf>,
}

pub fn run(a: Args) -> howmodels::Result<()> {
    let text = std::fs::read_to_string(&a.model).map_err(|e| Error::io(&a.model, e))?;
    let model = ClusterModel::from_json(&text).map_err(|e| match e {
        Error::Parse { line, message, .. } => Error::parse(a.model.display().to_string(), line, message),
        Error::Model(m) => Error::Model(format!("{}: {m}", a.model.display())),
        Error::Param { name, message } => Error::Param { name, message: format!("{}: {message}", a.model.display()) },
        e => e,
    })?;
    let segments = howmodels::io::segments::read_segments(&a.input)?;
    let rows: Vec<Assignment> = segments
        .par_iter()
        .map(|s| Ok(Assignment { id: s.id.clone(), cluster: model.classify(s)?, outlier: false }))
        .collect::<howmodels::Result<_>>()?;
    match &a.assignments {
        Some(p) => common::write_assignments(p, &rows)?,
        None => {
            let mut out = String::from("id,cluster,outlier\n");
            for r in rows {
                out.push_str(&format!("{},{},false\n", r.id, r.cluster));
            }
            common::emit(&out)?;
        }
    }
    Ok(())
}
