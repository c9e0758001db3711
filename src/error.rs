//! The crate's error type: every variant names what is at fault (file, line, field, term).

use std::path::PathBuf;

/// Errors of the howmodels library. Each message names the input at fault.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A file could not be read or written.
    #[error("{path}: {source}")]
    Io { path: PathBuf, #[source] source: std::io::Error },
    /// A malformed record in an input file: `file:line: field: message`.
    #[error("{file}:{line}: {message}")]
    Parse { file: String, line: usize, message: String },
    /// A segment that cannot be used (too short, non-finite values, inconsistent arrays).
    #[error("segment {id}: {message}")]
    Segment { id: String, message: String },
    /// A parameter outside its valid range.
    #[error("invalid parameter {name}: {message}")]
    Param { name: &'static str, message: String },
    /// A model that does not fit the data it is asked about, or is not ready.
    #[error("model: {0}")]
    Model(String),
    /// Knowledge-base errors (RDF store, names, terms).
    #[error("knowledge base: {0}")]
    Kb(String),
}

/// Result alias for the crate.
pub type Result<T, E = Error> = std::result::Result<T, E>;

impl Error {
    /// An I/O error on `path`.
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Error::Io { path: path.into(), source }
    }
    /// A parse error at `file:line`.
    pub fn parse(file: impl Into<String>, line: usize, message: impl Into<String>) -> Self {
        Error::Parse { file: file.into(), line, message: message.into() }
    }
    /// A parameter error.
    pub fn param(name: &'static str, message: impl Into<String>) -> Self {
        Error::Param { name, message: message.into() }
    }
}
