//! # howmodels-core
//!
//! The algorithms of Nyga, Tenorth and Beetz, "How-Models of Human Reaching Movements in the
//! Context of Everyday Manipulation Activities": trajectories as step vectors
//! ([`trajectory`], eq. 1-3), the angle distance ([`metric`], eq. 4-6), the extended Hopkins
//! index ([`hopkins`], eq. 7-10), CLUSTERTRAJ and CLASSIFYTRAJ with cohesion and outlier removal
//! ([`cluster`], eq. 11-12, Fig. 5-6) and the GrAM action models learned from the clusters
//! ([`gram`], paper V); [`how_model`] runs the three as one pipeline. [`eval`] holds the
//! measures the project is judged by. Beyond the paper, [`promp`] learns each cluster as a
//! probabilistic movement primitive that a robot conditions on its start and goal.
//!
//! This crate knows nothing of files, RDF or Prolog: formats are in `howmodels-io`, the
//! knowledge base in `howmodels-kb`.
//!
//! # Example
//!
//! Four families of labelled trajectories clustered with CLUSTERTRAJ through the checked
//! parameters, and the clustering compared with the families:
//!
//! ```
//! use howmodels_core::cluster::{cluster_traj, ClusterParams};
//! use howmodels_core::eval::adjusted_rand_index;
//! use howmodels_core::eval::families::{families, ALL};
//! use howmodels_core::Preprocess;
//!
//! let (segments, truth) = families(&ALL, 30, 0, 1);
//! let params = ClusterParams::builder().seed(7).build()?;
//! let clustering = cluster_traj(&segments, &params, &Preprocess::default())?;
//! let found: Vec<usize> = clustering.assignments.iter().map(|a| a.cluster).collect();
//! assert_eq!(clustering.model.n_clusters, 4);
//! assert!(adjusted_rand_index(&found, &truth) > 0.95);
//!
//! // Parameters out of range are refused when they are built, naming the parameter.
//! let err = ClusterParams::builder().dims(0).build().unwrap_err();
//! assert_eq!(err.to_string(), "invalid parameter dims: at least one component is needed");
//! # Ok::<(), howmodels_core::Error>(())
//! ```

pub mod cluster;
pub mod error;
pub mod eval;
pub mod gram;
pub mod hopkins;
pub mod how_model;
pub mod metric;
pub mod promp;
pub mod seed;
pub mod stats;
pub mod trajectory;

pub use cluster::{Assignment, ClusterModel, ClusterParams, Node};
pub use error::{Error, Result};
pub use how_model::{learn_how_model, HowModel, HowModelParams};
pub use metric::Metric;
pub use trajectory::{Preprocess, Segment, SegmentSource, StepSet};
