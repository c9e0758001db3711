//! `howmodels predict DIR INPUT [--fraction 0.33] [--method classify|promp]`.

use std::fmt::Write as _;
use std::path::PathBuf;

use howmodels_core::gram;

use crate::common::emit;
use crate::select::load;

/// Human use of a model written by `howmodels learn`: each segment of INPUT (perhaps only its
/// first --fraction) is classified (CLASSIFYTRAJ) and the distribution of the observables in
/// its cluster printed as CSV `id,cluster,observable,value,probability`. With --evaluate,
/// instead prints how the cluster and the most probable values agree with the whole
/// trajectory's cluster and the segments' own observables as the observed share grows. With
/// --method promp the clusters' movement primitives predict instead (the posterior of every
/// cluster given the observed beginning, its phase and position unknown; the distribution mixed
/// over the clusters by it; docs/promp.md), and --posterior prints that posterior as
/// `id,cluster,log_likelihood,probability`.
#[derive(clap::Args)]
pub struct Args {
    /// Directory written by `howmodels learn`.
    dir: PathBuf,
    /// Segments file (JSON Lines), a directory in the TUM Kitchen layout (the segments of the
    /// model's action), or motion capture (a Vicon `.csv`, `.c3d` or `.bvh` file or a directory
    /// of them).
    input: PathBuf,
    /// Observed share of each trajectory, in (0, 1] (default: all of it).
    #[arg(long)]
    fraction: Option<f64>,
    /// Print accuracy against the observed share (0.1, 0.2, ..., 1) instead (INPUT should be
    /// held-out data with observables).
    #[arg(long)]
    evaluate: bool,
    /// How the trajectory predicts: classify (CLASSIFYTRAJ, the paper's) or promp (the
    /// clusters' movement primitives).
    #[arg(long, default_value = "classify")]
    method: gram::PredictMethod,
    /// With --method promp: print every cluster's posterior instead of the distribution.
    #[arg(long, conflicts_with = "evaluate")]
    posterior: bool,
    #[command(flatten)]
    mocap: crate::mocap::MocapArgs,
}

pub fn run(a: Args) -> howmodels_cli::Result<()> {
    let mut buf = String::new();
    let (clusters, model) = load(&a.dir)?;
    let segments = if a.mocap.applies(&a.input) {
        a.mocap.read(&a.input)?
    } else if a.input.is_dir() {
        // A TUM Kitchen directory: the segments of the model's action.
        crate::common::read_input(&a.input, clusters.action.as_deref(), &a.mocap)?.0
    } else {
        howmodels_io::segments::read_segments(&a.input)?
    };
    if a.evaluate {
        let fractions: Vec<f64> = (1..=10).map(|i| f64::from(i) / 10.0).collect();
        let rows = gram::accuracy_by_fraction_with(&model, &clusters, &segments, &fractions, a.method)?;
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
    if a.posterior {
        if a.method != gram::PredictMethod::Promp {
            return Err(howmodels_cli::Error::param("posterior", "--posterior needs --method promp"));
        }
        let _ = writeln!(buf, "id,cluster,log_likelihood,probability");
        for seg in &segments {
            for c in gram::predict_with(&model, &clusters, seg, known, a.method)?.posterior {
                let _ = writeln!(buf, "{},{},{},{}", seg.id, c.cluster, c.log_likelihood, c.probability);
            }
        }
        return emit(&buf);
    }
    let _ = writeln!(buf, "id,cluster,observable,value,probability");
    for seg in &segments {
        let p = gram::predict_with(&model, &clusters, seg, known, a.method)?;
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
