//! Errors of the file formats: every variant names the file, and where it is known the line,
//! the frame or the marker at fault. The core's errors (a segment or a parameter refused by an
//! algorithm) pass through unchanged, as their source.

use std::path::PathBuf;

/// Errors of reading and writing howmodels' files.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// A file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        /// The file.
        path: PathBuf,
        /// The operating system's error.
        #[source]
        source: std::io::Error,
    },
    /// A malformed record: `file:line: message` (line 0: the file as a whole; in a
    /// motion-capture file the message names the frame and marker).
    #[error("{file}:{line}: {message}")]
    Parse {
        /// The file (or the source of the text, e.g. a store's literal).
        file: String,
        /// The 1-based line, 0 for the file as a whole.
        line: usize,
        /// What is wrong, naming the field, column, frame or marker.
        message: String,
    },
    /// A model read back from `file` that is not consistent.
    #[error("{file}: {source}")]
    Model {
        /// The file or store the model came from.
        file: String,
        /// What the core's check found.
        #[source]
        source: howmodels_core::Error,
    },
    /// A segment, a parameter or data the core's algorithms refuse.
    #[error(transparent)]
    Core(#[from] howmodels_core::Error),
}

/// Result alias for the formats.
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
    /// A parameter error (the core's [`howmodels_core::Error::Param`]).
    pub fn param(name: &'static str, message: impl Into<String>) -> Self {
        Error::Core(howmodels_core::Error::param(name, message))
    }
    /// A segment error (the core's [`howmodels_core::Error::Segment`]).
    pub fn segment(id: impl Into<String>, message: impl Into<String>) -> Self {
        Error::Core(howmodels_core::Error::segment(id, message))
    }
}
