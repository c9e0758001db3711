//! Errors of drawing the figures: the figure's file and the cause.

use std::path::PathBuf;

/// Errors of the plots.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A figure or its directory could not be written.
    #[error("{path}: {source}")]
    Io {
        /// The file or directory.
        path: PathBuf,
        /// The operating system's error.
        #[source]
        source: std::io::Error,
    },
    /// plotters failed to draw a figure.
    #[error("{path}: drawing failed: {message}")]
    Draw {
        /// The figure's file.
        path: PathBuf,
        /// plotters' message (its error type is generic over the backend).
        message: String,
    },
}

/// Result alias for the plots.
pub type Result<T, E = Error> = std::result::Result<T, E>;

impl Error {
    /// An I/O error on `path`.
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Error::Io { path: path.into(), source }
    }
}
