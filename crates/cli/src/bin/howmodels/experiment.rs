//! `howmodels experiment --out DIR`: the paper's experiment (section VI) end to end.

use std::path::PathBuf;
use std::time::Instant;

use howmodels_cli::experiment::{self, ACTIONS};
use howmodels_cli::Error;
use howmodels_core::ClusterParams;

use crate::common::emit;

/// The paper's experiment: simulates table-setting episodes in the TUM Kitchen layout (or reads
/// recorded ones with --data), cuts them into segments, clusters the Reaching and
/// LoweringAnObject trajectories (CLUSTERTRAJ), learns which context uses which cluster (GrAM),
/// prints the clustering tree (Fig. 8) and the learned table (Table I) with the adjusted Rand
/// index against the simulator's families, evaluates human use on held-out Reaching segments
/// (cluster and objectActedOn accuracy when only the first 10%..100% of a trajectory is seen),
/// and writes the models (JSON), the OWL (Turtle and RDF/XML; the triple counts are printed)
/// and the figures with an index.html into DIR.
#[derive(clap::Args)]
pub struct Args {
    /// Output directory (created if missing).
    #[arg(long)]
    out: PathBuf,
    /// Use the episodes in this TUM-layout directory instead of simulating.
    #[arg(long)]
    data: Option<PathBuf>,
    /// The simulation (its seed also seeds the clustering).
    #[command(flatten)]
    sim: crate::synth::SimArgs,
    /// Skip the figures.
    #[arg(long)]
    no_plots: bool,
    /// Real motion capture instead (README "Real motion capture"): a directory of recordings
    /// (e.g. ../shared/data/ue_adl), labelled by file name (task, arm, participant); clusters
    /// every movement at the defaults, learns rules from the task and bodyPartsUsed, prints the
    /// tree, the table and the ARI against task x arm (also for the reaching tasks alone), the
    /// validation leaving one participant out, and writes models, OWL and figures into DIR.
    #[arg(long, value_name = "DIR", conflicts_with = "data")]
    mocap: Option<PathBuf>,
    /// With --mocap: skip the validation leaving one participant out.
    #[arg(long, requires = "mocap")]
    no_lopo: bool,
    /// How the recordings of --mocap are read.
    #[command(flatten)]
    mocap_args: crate::mocap::MocapArgs,
}

pub fn run(a: Args) -> howmodels_cli::Result<()> {
    let mut out = String::new();
    std::fs::create_dir_all(&a.out).map_err(|e| Error::io(&a.out, e))?;
    if let Some(dir) = &a.mocap {
        return run_mocap(&a, dir);
    }
    let data = match &a.data {
        Some(d) => d.clone(),
        None => {
            let dir = a.out.join("data");
            let t = Instant::now();
            let p = a.sim.params();
            let s = howmodels_synth::write_dataset(&dir, &p)?;
            out += &format!(
                "Simulated {} episodes ({} frames, {} labelled segments) into {} in {:.2} s\n\n",
                s.episodes,
                s.frames,
                s.segments,
                dir.display(),
                t.elapsed().as_secs_f64()
            );
            dir
        }
    };
    let t = Instant::now();
    let loaded = howmodels_io::tum::read_dataset(&data)?;
    for w in loaded.report.warnings() {
        eprintln!("howmodels: warning: {}: {w}", data.display());
    }
    let gt_path = data.join("ground_truth.csv");
    let families = if gt_path.exists() { Some(experiment::read_ground_truth(&gt_path)?) } else { None };
    let load_time = t.elapsed();
    let params = ClusterParams::builder().seed(a.sim.seed).build()?;
    let mut results = Vec::new();
    let mut owl_files = Vec::new();
    let mut owl_counts = Vec::new();
    for (action, name) in ACTIONS {
        let r = experiment::run_action(&loaded.segments, action, name, families.as_ref(), &params)?;
        for w in &r.clustering.warnings {
            eprintln!("howmodels: warning: {action}: {w}");
        }
        out += &experiment::report(&r);
        out += &experiment::robot_paths(&r)?;
        let models = a.out.join("models");
        std::fs::create_dir_all(&models).map_err(|e| Error::io(&models, e))?;
        let mj = models.join(format!("{name}.clusters.json"));
        std::fs::write(&mj, howmodels_io::model::cluster_model_to_json(&r.clustering.model))
            .map_err(|e| Error::io(&mj, e))?;
        let aj = models.join(format!("{name}.rules.json"));
        std::fs::write(&aj, howmodels_io::model::action_model_to_json(&r.model)).map_err(|e| Error::io(&aj, e))?;
        let (files, n) = experiment::write_owl_counted(&r, &a.out.join("owl"))?;
        owl_files.extend(files);
        owl_counts.push(format!("OWL triples: {name} {n}\n"));
        if action == "Reaching" {
            let e =
                experiment::holdout_eval(&loaded.segments, action, name, &params, a.sim.seed, &experiment::FRACTIONS)?;
            out += &experiment::holdout_text(&e);
            out += "\n";
        }
        results.push(r);
    }
    let pipeline = t.elapsed();
    if !a.no_plots {
        let data_fact = match &a.data {
            Some(d) => format!("the TUM Kitchen episodes in {}", d.display()),
            None => {
                let p = a.sim.params();
                format!(
                    "{} table-setting episodes of {} subjects simulated in the TUM Kitchen layout (seed {}), in {}",
                    p.episodes,
                    p.subjects,
                    p.seed,
                    data.display()
                )
            }
        };
        let mut rendered = Vec::new();
        for r in &results {
            let dir = a.out.join("figures").join(&r.action);
            let facts = [("Data".to_string(), data_fact.clone())];
            rendered.push((dir.clone(), experiment::render_figures(r, "the simulator's families", &facts, &dir)?));
        }
        let intro = [format!(
            "The paper's experiment (section VI): the Reaching and LoweringAnObject segments of {data_fact}, clustered \
             with CLUSTERTRAJ; rules learned from objectActedOn and bodyPartsUsed."
        )];
        let title = "How-models of reaching and lowering trajectories";
        let index = experiment::write_index(&a.out, title, &intro, &rendered)?;
        out += &format!("Figures: {}\n", index.display());
    }
    out += &owl_counts.concat();
    out += &format!("OWL: {}\n", owl_files.iter().map(|p| p.display().to_string()).collect::<Vec<_>>().join(", "));
    out += &format!(
        "Pipeline without simulation and figures (load {:.3} s, cluster + learn + OWL + held-out evaluation): {:.3} s\n",
        load_time.as_secs_f64(),
        pipeline.as_secs_f64()
    );
    emit(&out)
}

/// `experiment --mocap DIR`: the main job on real recordings.
fn run_mocap(a: &Args, dir: &std::path::Path) -> howmodels_cli::Result<()> {
    use howmodels_cli::mocap_experiment as mx;
    let t = Instant::now();
    let params = ClusterParams::builder().seed(a.sim.seed).build()?;
    let e = mx::run(dir, &a.mocap_args.options()?, &params, !a.no_lopo)?;
    for w in &e.warnings {
        eprintln!("howmodels: warning: {}: {w}", dir.display());
    }
    let mut out = format!("Real motion capture: {} ({} movements)\n\n", dir.display(), e.all.segments.len());
    let mut indexed = Vec::new();
    for (tag, r) in [("all", Some(&e.all)), ("reaching", e.reaching.as_ref())] {
        let Some(r) = r else { continue };
        out += &format!("-- {tag} tasks --\n");
        out += &experiment::report(r);
        let models = a.out.join("models").join(tag);
        std::fs::create_dir_all(&models).map_err(|e| Error::io(&models, e))?;
        let mj = models.join(format!("{}.clusters.json", r.spec.name));
        std::fs::write(&mj, howmodels_io::model::cluster_model_to_json(&r.clustering.model))
            .map_err(|e| Error::io(&mj, e))?;
        let aj = models.join(format!("{}.rules.json", r.spec.name));
        std::fs::write(&aj, howmodels_io::model::action_model_to_json(&r.model)).map_err(|e| Error::io(&aj, e))?;
        let (files, n) = experiment::write_owl_counted(r, &a.out.join("owl").join(tag))?;
        out += &format!(
            "OWL triples: {n} ({})\n\n",
            files.iter().map(|p| p.display().to_string()).collect::<Vec<_>>().join(", ")
        );
        if !a.no_plots {
            let fig = a.out.join("figures").join(tag);
            let people: std::collections::BTreeSet<&str> =
                r.segments.iter().filter_map(|s| s.observables.get(mx::PARTICIPANT).map(String::as_str)).collect();
            let facts = [(
                "Data".to_string(),
                format!(
                    "{} movements of {} participants recorded in {}",
                    r.segments.len(),
                    people.len(),
                    dir.display()
                ),
            )];
            indexed.push((fig.clone(), experiment::render_figures(r, "task x arm", &facts, &fig)?));
        }
    }
    if !e.folds.is_empty() {
        out += &mx::folds_text("All tasks (classes task x arm), at the defaults", &e.default_folds);
        out += "\n";
        out += &mx::folds_text("Reaching tasks alone, at the defaults", &e.default_reaching_folds);
        out += "\n";
        out += &mx::folds_text("All tasks, parameters chosen per fold", &e.folds);
        out += "\n";
        out += &mx::folds_text("Reaching tasks alone, parameters chosen per fold", &e.reaching_folds);
        out += "\n";
    }
    if !indexed.is_empty() {
        let mut intro = vec![format!(
            "Real motion capture: the movements in {}, clustered with CLUSTERTRAJ at the defaults; rules learned \
             from the task and the arm (bodyPartsUsed); the classes are task x arm.",
            dir.display()
        )];
        for (title, folds) in [("all tasks", &e.default_folds), ("the reaching tasks", &e.default_reaching_folds)] {
            if !folds.is_empty() {
                let f: Vec<String> = folds.iter().map(|f| format!("{} {:.3}", f.held_out, f.held_out_ari)).collect();
                intro.push(format!(
                    "Leaving one participant out, {title}, at the defaults: adjusted Rand index of the held-out \
                     person's movements {}.",
                    f.join(", ")
                ));
            }
        }
        let title = format!("How-models of real motion capture: {}", dir.display());
        out += &format!("Figures: {}\n", experiment::write_index(&a.out, &title, &intro, &indexed)?.display());
    }
    out += &format!("Took {:.2} s\n", t.elapsed().as_secs_f64());
    emit(&out)
}
