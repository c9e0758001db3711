//! Shared helpers of the subcommands: errors, exit codes, progress, logging.

use howmodels_cli::Error;

/// Lines printed on stderr when the command ends (successful or not): summaries that belong
/// after the run's own output, such as the files a directory load skipped.
static AT_END: std::sync::Mutex<Vec<String>> = std::sync::Mutex::new(Vec::new());

/// Prints `line` on stderr when the command ends ([`print_at_end`]).
pub fn at_end(line: String) {
    AT_END.lock().unwrap_or_else(|e| e.into_inner()).push(line);
}

/// Prints the lines of [`at_end`], once.
pub fn print_at_end() {
    for line in std::mem::take(&mut *AT_END.lock().unwrap_or_else(|e| e.into_inner())) {
        eprintln!("{line}");
    }
}

/// Sends `log` records to stderr (`HOWMODELS_LOG` sets the level).
pub fn init_logging() {
    howmodels_cli::logging::log_to_stderr();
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

/// Writes a command's output to stdout; a closed pipe (`| head`) is not an error.
pub fn emit(text: &str) -> howmodels_cli::Result<()> {
    use std::io::Write;
    match std::io::stdout().lock().write_all(text.as_bytes()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => Err(Error::io("stdout", e)),
        _ => Ok(()),
    }
}

/// Reads the segments of INPUT: motion capture (a Vicon CSV, C3D or BVH file, or a directory of
/// them: `mocap`), a TUM Kitchen directory (an episode or a root of episodes; only the segments
/// of `action`, default `Reaching`) or a segments JSON Lines file (only those of `action` when
/// given). Returns the segments and whether INPUT was a TUM directory.
pub fn read_input(
    input: &std::path::Path,
    action: Option<&str>,
    mocap: &crate::mocap::MocapArgs,
) -> howmodels_cli::Result<(Vec<howmodels_core::Segment>, bool)> {
    let name = input.display().to_string();
    let none = |action: &str| Error::parse(name.clone(), 0, format!("no segment has action `{action}`"));
    if mocap.applies(input) {
        let mut segs = mocap.read(input)?;
        if let Some(action) = action {
            segs.retain(|s| s.action == action);
            if segs.is_empty() {
                return Err(none(action));
            }
        }
        return Ok((segs, false));
    }
    if input.is_dir() {
        let data = howmodels_io::tum::read_dataset(input)?;
        for w in data.report.warnings() {
            eprintln!("howmodels: warning: {name}: {w}");
        }
        let action = action.unwrap_or("Reaching");
        let segs = howmodels_io::tum::filter_action(data.segments, action)?;
        if segs.is_empty() {
            return Err(none(action));
        }
        return Ok((segs, true));
    }
    let mut segs = howmodels_io::segments::read_segments(input)?;
    if let Some(action) = action {
        segs.retain(|s| s.action == action);
        if segs.is_empty() {
            return Err(none(action));
        }
    }
    Ok((segs, false))
}
