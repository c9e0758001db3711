//! # howmodels-core
//!
//! The algorithms of Nyga, Tenorth and Beetz, "How-Models of Human Reaching Movements in the
//! Context of Everyday Manipulation Activities": trajectories as step vectors
//! ([`trajectory`], eq. 1-3), the angle distance ([`metric`], eq. 4-6), the extended Hopkins
//! index ([`hopkins`], eq. 7-10), CLUSTERTRAJ and CLASSIFYTRAJ with cohesion and outlier removal
//! ([`cluster`], eq. 11-12, Fig. 5-6) and the GrAM action models learned from the clusters
//! ([`gram`], paper V). [`eval`] holds the measures the project is judged by.
//!
//! This crate knows nothing of files, RDF or Prolog: formats are in `howmodels-io`, the
//! knowledge base in `howmodels-kb`.

pub mod error;
pub mod trajectory;
pub mod metric;
pub mod hopkins;
pub mod cluster;
pub mod gram;
pub mod eval;

pub use cluster::{Assignment, ClusterModel, ClusterParams, Node};
pub use error::{Error, Result};
pub use metric::Metric;
pub use trajectory::{Preprocess, Segment, SegmentSource, StepSet};
