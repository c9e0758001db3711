//! `howmodels learn INPUT --observables a,b --out DIR`.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use howmodels_cli::Error;
use howmodels_core::gram::{LearnParams, Spec, TRAJECTORY_MEAN};
use howmodels_core::{learn_how_model, ClusterParams, HowModel, HowModelParams, Preprocess};
use howmodels_kb::owl;

use crate::common;
use crate::common::emit;

/// GrAM (paper V): clusters the segments of INPUT (CLUSTERTRAJ with default parameters) and
/// learns rules from their observable values to their clusters. Prints the rules (with
/// support and confidence) and the full table of observed combinations (Table I), and writes
/// DIR/model.json (cluster model), DIR/action_model.json (rules) and the rules as OWL classes in
/// DIR/NAME.ttl (Turtle) and DIR/NAME.owl (RDF/XML). Observable values are used as they are
/// in the segments (class names such as `Cup`; resolving individuals such as `cup_3` to their
/// classes is the knowledge base's job); a segment without a value has the value `unknown`.
#[derive(clap::Args)]
pub struct Args {
    /// Segments file (JSON Lines) with `observables` on every segment, a directory in the
    /// TUM Kitchen layout (then `--action` defaults to Reaching), or motion capture (a Vicon
    /// `.csv`, `.c3d` or `.bvh` file or a directory of them; labels from the file names).
    input: PathBuf,
    /// Observable properties to learn from, comma-separated (e.g. objectActedOn,bodyPartsUsed).
    #[arg(long, value_delimiter = ',', required = true)]
    observables: Vec<String>,
    /// Output directory (created if missing).
    #[arg(long)]
    out: PathBuf,
    /// Use only the segments of this action class (default: the one action all segments share).
    #[arg(long)]
    action: Option<String>,
    /// Model name (default: the action's name in lower camel case + `TrajModel`,
    /// e.g. reachingTrajModel).
    #[arg(long)]
    name: Option<String>,
    /// Seed of every random step (clustering).
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Basis functions per coordinate of every cluster's movement primitive (docs/promp.md);
    /// 0 learns none.
    #[arg(long, default_value_t = ClusterParams::default().promp().basis)]
    promp_basis: usize,
    /// Fewest instances in two branches of a split (C4.5's minimum support).
    #[arg(long, default_value_t = LearnParams::default().min_support)]
    min_support: usize,
    /// Confidence factor of the pruning, in (0, 0.5]; smaller prunes more.
    #[arg(long, default_value_t = LearnParams::default().confidence_factor)]
    confidence_factor: f64,
    #[command(flatten)]
    mocap: crate::mocap::MocapArgs,
}

fn write(path: &Path, text: &str) -> howmodels_cli::Result<()> {
    std::fs::write(path, text).map_err(|e| Error::io(path, e))
}

pub fn run(a: Args) -> howmodels_cli::Result<()> {
    let mut buf = String::new();
    let file = a.input.display().to_string();
    let (segments, tum) = common::read_input(&a.input, a.action.as_deref(), &a.mocap)?;
    let action = match &a.action {
        Some(action) => action.clone(),
        None if tum => "Reaching".to_string(),
        None => {
            let actions: std::collections::BTreeSet<&str> = segments.iter().map(|s| s.action.as_str()).collect();
            match actions.into_iter().collect::<Vec<_>>()[..] {
                [one] if !one.is_empty() => one.to_string(),
                [] | [_] => {
                    return Err(Error::param("action", format!("the segments of {file} name no action; give --action")))
                }
                ref many => {
                    return Err(Error::param(
                        "action",
                        format!("the segments of {file} have actions {}; choose one with --action", many.join(", ")),
                    ))
                }
            }
        }
    };
    if segments.len() < 2 {
        return Err(Error::parse(
            file,
            0,
            format!("{} segment(s) of {action}, at least two trajectories are needed", segments.len()),
        ));
    }
    let name = a.name.clone().unwrap_or_else(|| {
        let mut c = action.chars();
        let first = c.next().map(|f| f.to_lowercase().collect::<String>()).unwrap_or_default();
        format!("{first}{}TrajModel", c.as_str())
    });
    let spec = Spec { name, action, observables: a.observables.clone(), predictable: TRAJECTORY_MEAN.to_string() };
    let params = LearnParams { min_support: a.min_support, confidence_factor: a.confidence_factor, seed: a.seed };

    let cluster = ClusterParams::builder()
        .seed(a.seed)
        .promp(howmodels_core::promp::PrompParams { basis: a.promp_basis })
        .build()?;
    let pb = common::progress(segments.len() as u64, "clustering");
    let hm_params = HowModelParams { cluster: &cluster, preprocess: &Preprocess::default(), learn: &params };
    let HowModel { clustering, model } = learn_how_model(&segments, &spec, hm_params, &|n| pb.inc(n))?;
    pb.finish_and_clear();
    for w in &clustering.warnings {
        eprintln!("howmodels: warning: {w}");
    }
    let triples = owl::model_triples(&spec, &model, &clustering.model);

    std::fs::create_dir_all(&a.out).map_err(|e| Error::io(&a.out, e))?;
    write(&a.out.join("model.json"), &howmodels_io::model::cluster_model_to_json(&clustering.model))?;
    write(&a.out.join("action_model.json"), &howmodels_io::model::action_model_to_json(&model))?;
    let ttl = a.out.join(format!("{}.ttl", spec.name));
    let rdf = a.out.join(format!("{}.owl", spec.name));
    write(&ttl, &owl::to_turtle(&triples)?)?;
    write(&rdf, &owl::to_rdf_xml(&triples)?)?;

    let _ = writeln!(
        buf,
        "{}: {} {} segments, {} clusters, {} outliers, {} rules",
        spec.name,
        segments.len(),
        spec.action,
        clustering.model.n_clusters,
        model.n_outliers,
        model.rules.len()
    );
    let _ = writeln!(buf, "\nrules:");
    let _ = write!(buf, "{}", model.rules_text());
    let _ = writeln!(buf, "\nall observed combinations:");
    let _ = write!(buf, "{}", model.table_text());
    let _ = writeln!(
        buf,
        "\nwritten: {}, {}, {}, {}",
        a.out.join("model.json").display(),
        a.out.join("action_model.json").display(),
        ttl.display(),
        rdf.display()
    );
    emit(&buf)
}
