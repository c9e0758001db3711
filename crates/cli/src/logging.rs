//! A minimal `log` backend for the command line and the examples: records to stderr.

struct StderrLogger(log::LevelFilter);

impl log::Log for StderrLogger {
    fn enabled(&self, m: &log::Metadata) -> bool {
        m.level() <= self.0
    }
    fn log(&self, r: &log::Record) {
        if self.enabled(r.metadata()) {
            eprintln!("howmodels: {}: {}", r.level().as_str().to_lowercase(), r.args());
        }
    }
    fn flush(&self) {}
}

/// Sends `log` records to stderr; the level comes from `HOWMODELS_LOG`
/// (`off|error|warn|info|debug|trace`, default `warn`). Does nothing if a logger is set already.
pub fn log_to_stderr() {
    let level = std::env::var("HOWMODELS_LOG").ok().and_then(|s| s.parse().ok()).unwrap_or(log::LevelFilter::Warn);
    if log::set_boxed_logger(Box::new(StderrLogger(level))).is_ok() {
        log::set_max_level(level);
    }
}
