//! The `howmodels` command line: thin over the library.
//!
//! Each subcommand lives in its own module with an `Args` struct (clap) and a `run` function.
//! Exit codes: 0 success, 2 bad input or usage (the message names the file, line and field),
//! 1 any other failure.

mod classify;
mod cluster;
mod common;
mod experiment;
mod families;
mod hopkins;
mod learn;
mod mocap;
mod plot;
mod predict;
mod select;
mod steps;
mod synth;

use clap::{Parser, Subcommand};

/// How-models of human reaching movements: cluster trajectories (CLUSTERTRAJ), classify
/// unseen ones (CLASSIFYTRAJ), learn semantic action models and serve them as OWL.
#[derive(Parser)]
#[command(name = "howmodels", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// The paper's experiment end to end: simulate, cluster, learn, OWL, figures.
    Experiment(experiment::Args),
    /// The extended Hopkins index (eq. 7-9) of a point set.
    Hopkins(hopkins::Args),
    /// CLUSTERTRAJ (Fig. 5): cluster segments into a tree, write the model and assignments.
    Cluster(cluster::Args),
    /// CLASSIFYTRAJ (Fig. 6): assign unseen segments to the leaves of a saved model.
    Classify(classify::Args),
    /// The paper's figures (Fig. 1, 2, 4, 7, 8) of a model as SVG with an index.html.
    Plot(plot::Args),
    /// GrAM (paper V): cluster, learn rules from observables to clusters, write them as OWL.
    Learn(learn::Args),
    /// Robot use of a learned model: context -> cluster and its mean trajectory.
    Select(select::Args),
    /// Human use of a learned model: trajectory -> cluster -> distribution over the context.
    Predict(predict::Args),
    /// Simulate a table-setting data set in the TUM Kitchen layout (with ground truth).
    Synth(synth::Args),
    /// Labelled synthetic trajectory families (segments file + `id,family` CSV).
    Families(families::Args),
    /// The flattened step vectors (eq. 2) of preprocessed segments as CSV, for other tools.
    Steps(steps::Args),
}

fn main() {
    env_logger_init();
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Experiment(a) => experiment::run(a),
        Command::Hopkins(a) => hopkins::run(a),
        Command::Cluster(a) => cluster::run(a),
        Command::Classify(a) => classify::run(a),
        Command::Plot(a) => plot::run(a),
        Command::Learn(a) => learn::run(a),
        Command::Select(a) => select::run(a),
        Command::Predict(a) => predict::run(a),
        Command::Synth(a) => synth::run(a),
        Command::Families(a) => families::run(a),
        Command::Steps(a) => steps::run(a),
    };
    common::print_at_end();
    if let Err(e) = result {
        eprintln!("howmodels: error: {e}");
        std::process::exit(e.exit_code());
    }
}

/// Warnings of the library go to stderr (level from `HOWMODELS_LOG`, default `warn`).
fn env_logger_init() {
    common::init_logging();
}
