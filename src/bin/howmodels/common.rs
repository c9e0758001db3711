//! Shared helpers of the subcommands: errors, exit codes, progress, logging.

use howmodels::Error;

/// 2 for bad input and parameters, 1 for anything else.
pub fn exit_code(e: &Error) -> i32 {
    match e {
        Error::Parse { .. } | Error::Segment { .. } | Error::Param { .. } | Error::Model(_) => 2,
        Error::Io { source, .. } if source.kind() == std::io::ErrorKind::NotFound => 2,
        _ => 1,
    }
}

/// Sends `log` records to stderr (`HOWMODELS_LOG` sets the level).
pub fn init_logging() {
    howmodels::logging::log_to_stderr();
}

/// A progress bar on a terminal, hidden otherwise.
pub fn progress(len: u64, what: &str) -> indicatif::ProgressBar {
    use std::io::IsTerminal;
    if !std::io::stderr().is_terminal() {
        return indicatif::ProgressBar::hidden();
    }
    let pb = indicatif::ProgressBar::new(len);
    pb.set_style(
        indicatif::ProgressStyle::with_template("{spinner} {msg} [{bar:30}] {pos}/{len} ({elapsed})")
            .expect("valid template")
            .progress_chars("=> "),
    );
    pb.set_message(what.to_string());
    pb
}

/// Writes `id,cluster,outlier` rows.
pub fn write_assignments(path: &std::path::Path, rows: &[howmodels::Assignment]) -> howmodels::Result<()> {
    let io = |e: csv::Error| Error::io(path, std::io::Error::other(e));
    let mut w = csv::Writer::from_path(path).map_err(io)?;
    w.write_record(["id", "cluster", "outlier"]).map_err(io)?;
    for a in rows {
        w.write_record([a.id.as_str(), &a.cluster.to_string(), if a.outlier { "true" } else { "false" }]).map_err(io)?;
    }
    w.flush().map_err(|e| Error::io(path, e))
}

/// Writes a command's output to stdout; a closed pipe (`| head`) is not an error.
pub fn emit(text: &str) -> howmodels::Result<()> {
    use std::io::Write;
    match std::io::stdout().lock().write_all(text.as_bytes()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(Error::io("stdout", e)),
        _ => Ok(()),
    }
}
