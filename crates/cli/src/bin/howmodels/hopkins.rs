//! `howmodels hopkins POINTS.csv`.

use std::path::PathBuf;

use howmodels_core::hopkins::{hopkins_index, Frame, HopkinsParams};

/// The extended Hopkins index of the points in a CSV file (one point per row, any dimension,
/// optional header). Prints the index as the last line: ~1 clustered, ~0.5 random, ~0 regular.
#[derive(clap::Args)]
pub struct Args {
    /// The CSV file of points.
    points: PathBuf,
    /// Neighbours per sample point (1 = the classical index).
    #[arg(long, default_value_t = 1)]
    k: usize,
    /// Sample size m of S and R (default: clamp(n/10, 10, 100)).
    #[arg(long)]
    samples: Option<usize>,
    /// Draws averaged.
    #[arg(long, default_value_t = 10)]
    repeats: usize,
    /// Where the reference points are drawn: hull (uniform in the convex hull) or bbox.
    #[arg(long, default_value = "hull")]
    frame: Frame,
    /// Seed of the random draws.
    #[arg(long, default_value_t = 0)]
    seed: u64,
}

pub fn run(a: Args) -> howmodels_cli::Result<()> {
    let (data, dim) = howmodels_io::points::read_points(&a.points)?;
    let params =
        HopkinsParams { k: a.k, samples: a.samples, repeats: a.repeats, frame: a.frame, max_points: usize::MAX };
    let h = hopkins_index(&data, dim, &params, a.seed)?;
    crate::common::emit(&format!(
        "points: {}, dimension: {dim}, k: {}, samples: {}\n{h:.6}\n",
        data.len() / dim,
        a.k,
        params.sample_size(data.len() / dim)
    ))
}
