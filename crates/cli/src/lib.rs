//! # howmodels-cli
//!
//! The `howmodels` command (`src/bin/howmodels`) and the pipelines it runs: [`experiment`], the
//! paper's experiment end to end on the simulated kitchen (the main job, `make demo`), and
//! [`mocap_experiment`], the same on real motion capture validated leaving one participant out.

pub mod error;
pub mod experiment;
pub mod logging;
pub mod mocap_experiment;

pub use error::{Error, Result};
