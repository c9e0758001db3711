//! `howmodels predict DIR INPUT [--fraction 0.33]`.

use std::fmt::Write as _;
use std::path::PathBuf;

use howmodels_core::gram;

use crate::common::emit;
use crate::select::load;

/// Human use of a model written by `howmodels learn`: each segment of INPUT (perhaps only its
/// first --fraction) is classified (CLASSIFYTRAJ) and the distribution of the observables in
/// its cluster printed as CSV `id,cluster,observable,value,probability`. With --evaluate,
/// instead prints how the cluster and the most probable values agree with the whole
/// trajectory's cluster and the segments' own observables as the observed share grows.
#[derive(clap::Args)]
pub struct Args {
    /// Directory written by `howmodels learn`.
    dir: PathBuf,
    /// Segments file (JSON Lines), or motion capture (a Vicon `.csv`, `.c3d` or `.bvh` file or
    /// a directory of them).
    input: PathBuf,
    /// Observed share of each trajectory, in (0, 1] (default: all of it).
    #[arg(long)]
    fraction: Option<f64>,
    /// Print accuracy against the observed share (0.1, 0.2, ..., 1) instead (INPUT should be
    /// held-out data with observables).
    #[arg(long)]
    evaluate: bool,
    #[command(flatten)]
    mocap: crate::mocap::MocapArgs,
}

pub fn run(a: Args) -> howmodels_cli::Result<()> {
    let mut buf = String::new();
    let (clusters, model) = load(&a.dir)?;
    let segments = if a.mocap.applies(&a.input) {
        a.mocap.read(&a.input)?
    } else {
        howmodels_io::segments::read_segments(&a.input)?
    };
    if a.evaluate {
        let fractions: Vec<f64> = (1..=10).map(|i| f64::from(i) / 10.0).collect();
        let rows = gram::accuracy_by_fraction(&model, &clusters, &segments, &fractions)?;
        let obs = &model.spec.observables;
        let _ = writeln!(
            buf,
            "fraction,components,n,cluster_accuracy,{}",
            obs.iter().map(|o| format!("{o}_accuracy")).collect::<Vec<_>>().join(",")
        );
        for r in rows {
            let accs: Vec<String> = obs.iter().map(|o| format!("{:.3}", r.observable_accuracy[o])).collect();
            let _ = writeln!(buf, "{},{},{},{:.3},{}", r.fraction, r.known, r.n, r.cluster_accuracy, accs.join(","));
        }
        return emit(&buf);
    }
    let known = a.fraction.map(|f| gram::known_components(&clusters, f)).transpose()?;
    let _ = writeln!(buf, "id,cluster,observable,value,probability");
    for seg in &segments {
        let p = gram::classify_and_predict(&model, &clusters, seg, known)?;
        for (o, dist) in &p.distribution {
            for (v, q) in dist {
                let _ = writeln!(buf, "{},{},{},{},{}", seg.id, p.cluster, o, v, q);
            }
        }
        if p.distribution.is_empty() {
            let _ = writeln!(buf, "{},{},,,", seg.id, p.cluster);
        }
    }
    emit(&buf)
}
