//! The core's error type: what is wrong with the data or the parameters handed to an
//! algorithm. The core reads no files, so no variant carries a path; the crates that read
//! files (`howmodels-io`) wrap this type with the file and line.

/// Errors of the paper's algorithms. Each message names the segment, parameter or model at
/// fault.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A segment that cannot be used (too short, non-finite values, inconsistent arrays).
    #[error("segment {id}: {message}")]
    Segment {
        /// The segment's id.
        id: String,
        /// What is wrong with it.
        message: String,
    },
    /// A parameter outside its valid range.
    #[error("invalid parameter {name}: {message}")]
    Param {
        /// The parameter's name, as the params builders and the command line spell it.
        name: &'static str,
        /// Why its value is refused.
        message: String,
    },
    /// Nothing to work on: no segments, no held-out data, an empty trajectory.
    #[error("no {what}")]
    Empty {
        /// What is missing ("segments to cluster", ...).
        what: &'static str,
    },
    /// Inputs that must pair up element by element do not.
    #[error("{what}: {left} vs {right}, one of each is needed per segment")]
    Lengths {
        /// What is being paired ("segments and assignments", ...).
        what: &'static str,
        /// Length of the first input.
        left: usize,
        /// Length of the second input.
        right: usize,
    },
    /// A trajectory whose point count is not the model's (after preprocessing).
    #[error("{found} points after preprocessing, the model has {expected} per trajectory")]
    Points {
        /// Points of the trajectory.
        found: usize,
        /// Points per trajectory of the model (its components + 1).
        expected: usize,
    },
    /// A clustering tree or an action model that is not consistent (as read back from a file or
    /// a store): the message names the node, row or rule.
    #[error("{message}")]
    InvalidModel {
        /// What is inconsistent.
        message: String,
    },
    /// A cluster id that the clustering does not have.
    #[error("the cluster model has no cluster {cluster} (clusters 1..={n_clusters})")]
    UnknownCluster {
        /// The id asked for.
        cluster: usize,
        /// The clustering's leaves are `1..=n_clusters`.
        n_clusters: usize,
    },
    /// An action model cannot be learned from the training data given.
    #[error("{model}: {message}")]
    Training {
        /// The model's name.
        model: String,
        /// Why.
        message: String,
    },
}

/// Result alias for the core.
pub type Result<T, E = Error> = std::result::Result<T, E>;

impl Error {
    /// A parameter error.
    pub fn param(name: &'static str, message: impl Into<String>) -> Self {
        Error::Param { name, message: message.into() }
    }
    /// A segment error.
    pub fn segment(id: impl Into<String>, message: impl Into<String>) -> Self {
        Error::Segment { id: id.into(), message: message.into() }
    }
}
