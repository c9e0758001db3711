//! `howmodels synth --out DIR`: the synthetic kitchen data set.

use std::path::PathBuf;

use howmodels_synth::{write_dataset, NoiseParams, SynthParams};

/// Simulate table-setting episodes in the TUM Kitchen Data Set layout: `DIR/<subject>-<n>/`
/// {poses,labels,objects}.csv per episode, plus DIR/ground_truth.csv (one row per labelled
/// segment: episode,hand,action,start,end,objectActedOn,family), DIR/glitches.csv (tracking
/// glitches) and DIR/subjects.csv. The same seed gives byte-identical files.
#[derive(clap::Args)]
pub struct Args {
    /// Output directory (created if needed; existing episode files are overwritten).
    #[arg(long)]
    out: PathBuf,
    #[command(flatten)]
    sim: SimArgs,
}

/// What to simulate (shared by `synth` and `experiment`).
#[derive(clap::Args)]
pub struct SimArgs {
    /// Number of episodes, assigned to the subjects in contiguous blocks.
    #[arg(long, default_value_t = SynthParams::default().episodes)]
    pub episodes: usize,
    /// Number of subjects (1-64): the first four are the default roster, more are drawn around
    /// them, each with a personal way of reaching.
    #[arg(long, default_value_t = SynthParams::default().subjects)]
    pub subjects: usize,
    /// Seed of every random choice.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Per-joint tracking noise (drifting part), standard deviation in mm.
    #[arg(long, default_value_t = NoiseParams::default().drift_sd)]
    pub noise_mm: f64,
    /// Probability that a labelled segment contains a tracking glitch.
    #[arg(long, default_value_t = NoiseParams::default().glitch_rate)]
    pub glitch_rate: f64,
    /// Label runs match the motions exactly (no boundary noise).
    #[arg(long)]
    pub exact_labels: bool,
}

impl SimArgs {
    /// The simulator's parameters.
    pub fn params(&self) -> SynthParams {
        let mut p = SynthParams {
            episodes: self.episodes,
            subjects: self.subjects,
            seed: self.seed,
            label_noise: !self.exact_labels,
            ..SynthParams::default()
        };
        p.noise.drift_sd = self.noise_mm;
        p.noise.glitch_rate = self.glitch_rate;
        p
    }
}

pub fn run(a: Args) -> howmodels_cli::Result<()> {
    let p = a.sim.params();
    let s = write_dataset(&a.out, &p)?;
    crate::common::emit(&format!(
        "{}: {} episodes, {} frames, {} labelled segments ({} Reaching), {} glitches\n",
        a.out.display(),
        s.episodes,
        s.frames,
        s.segments,
        s.reaching,
        s.glitches
    ))
}
