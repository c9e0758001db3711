//! The command line's error: any crate's error, and [`Error::exit_code`], the one place where
//! an error becomes the process's exit status.

use std::path::PathBuf;

/// Errors of the `howmodels` command and its pipelines.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// The core refused a segment, a parameter or a training set.
    #[error(transparent)]
    Core(#[from] howmodels_core::Error),
    /// A file could not be read, parsed or written.
    #[error(transparent)]
    Format(#[from] howmodels_io::Error),
    /// The knowledge base failed.
    #[error(transparent)]
    Kb(#[from] howmodels_kb::Error),
    /// A figure could not be drawn.
    #[error(transparent)]
    Plot(#[from] howmodels_plot::Error),
}

/// Result alias for the command line.
pub type Result<T, E = Error> = std::result::Result<T, E>;

impl Error {
    /// An I/O error on `path`.
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        howmodels_io::Error::io(path, source).into()
    }
    /// A parse error at `file:line`.
    pub fn parse(file: impl Into<String>, line: usize, message: impl Into<String>) -> Self {
        howmodels_io::Error::parse(file, line, message).into()
    }
    /// A parameter error.
    pub fn param(name: &'static str, message: impl Into<String>) -> Self {
        howmodels_core::Error::param(name, message).into()
    }

    /// The exit status: 2 for bad input (a file that is missing or malformed, a segment, a
    /// parameter or a model that does not fit), 1 for anything else (a failed write, the store).
    pub fn exit_code(&self) -> i32 {
        use howmodels_io::Error as F;
        let missing = |e: &std::io::Error| if e.kind() == std::io::ErrorKind::NotFound { 2 } else { 1 };
        match self {
            Error::Core(_) => 2,
            Error::Format(F::Io { source, .. }) => missing(source),
            Error::Format(_) => 2,
            Error::Kb(howmodels_kb::Error::Io { source, .. }) => missing(source),
            Error::Kb(e) => match e.kind() {
                "kb" => 1,
                "io" => match e {
                    howmodels_kb::Error::Format(F::Io { source, .. }) => missing(source),
                    _ => 1,
                },
                _ => 2,
            },
            Error::Plot(howmodels_plot::Error::Io { source, .. }) => missing(source),
            Error::Plot(_) => 1,
        }
    }
}
