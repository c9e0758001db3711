//! # howmodels-cli
//!
//! The `howmodels` command (`src/bin/howmodels`) and the pipelines it runs: [`experiment`], the
//! paper's experiment end to end on the simulated kitchen (the main job, `make demo`), and
//! [`mocap_experiment`], the same on real motion capture validated leaving one participant out,
//! and [`stability`], the cluster count and outlier share as the number of people grows.

//!
//! # Example
//!
//! The one place an error becomes the exit status: bad input is 2.
//!
//! ```
//! let e = howmodels_cli::Error::param("dims", "at least one component is needed");
//! assert_eq!(e.exit_code(), 2);
//! ```

pub mod error;
pub mod experiment;
pub mod logging;
pub mod mocap_experiment;
pub mod stability;

pub use error::{Error, Result};
