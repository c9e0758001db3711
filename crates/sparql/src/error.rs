//! The errors of the client: each names the endpoint URL it was talking to and the cause.

use std::time::Duration;

/// What went wrong talking to a SPARQL endpoint.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// No connection could be made, or it broke before the answer's headers arrived.
    #[error("SPARQL endpoint {endpoint} is not reachable: {cause}")]
    Unreachable { endpoint: String, cause: String },
    /// The server took longer than the time-out to start answering.
    #[error("SPARQL endpoint {endpoint} did not answer within {timeout:?}")]
    Timeout { endpoint: String, timeout: Duration },
    /// The server answered with an HTTP error status; `body` is the start of its message.
    #[error("SPARQL endpoint {endpoint} answered HTTP {status}: {body}")]
    Status { endpoint: String, status: u16, body: String },
    /// The answer is not what the protocol promises (bad syntax, unknown media type), or the
    /// connection broke while it was being read.
    #[error("SPARQL endpoint {endpoint} sent an answer that is not valid {expected}: {cause}")]
    BadAnswer { endpoint: String, expected: &'static str, cause: String },
    /// The request cannot be made as configured (no Graph Store URL, a malformed URL...).
    #[error("SPARQL endpoint {endpoint}: {cause}")]
    Config { endpoint: String, cause: String },
}

impl Error {
    /// The endpoint URL the error is about.
    pub fn endpoint(&self) -> &str {
        match self {
            Error::Unreachable { endpoint, .. }
            | Error::Timeout { endpoint, .. }
            | Error::Status { endpoint, .. }
            | Error::BadAnswer { endpoint, .. }
            | Error::Config { endpoint, .. } => endpoint,
        }
    }
}

/// Longest excerpt of an error answer's body kept in [`Error::Status`] (bytes, cut at a
/// character boundary).
pub(crate) const BODY_EXCERPT: usize = 600;

/// The first [`BODY_EXCERPT`] bytes of `body`, whitespace runs folded to one space.
pub(crate) fn excerpt(body: &[u8]) -> String {
    let text = String::from_utf8_lossy(&body[..body.len().min(BODY_EXCERPT * 2)]);
    let folded = text.split_whitespace().collect::<Vec<_>>().join(" ");
    if folded.len() <= BODY_EXCERPT {
        return folded;
    }
    let mut end = BODY_EXCERPT;
    while !folded.is_char_boundary(end) {
        end -= 1;
    }
    format!("{}...", &folded[..end])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn excerpt_folds_whitespace_and_cuts_at_a_char_boundary() {
        assert_eq!(excerpt(b"  a\n\n b\t"), "a b");
        let long = "\u{e9}".repeat(BODY_EXCERPT);
        let cut = excerpt(long.as_bytes());
        assert!(cut.ends_with("..."));
        assert_eq!(cut.len(), BODY_EXCERPT + 3);
    }

    #[test]
    fn every_error_names_its_endpoint() {
        let e = Error::Timeout { endpoint: "http://h/q".into(), timeout: Duration::from_secs(2) };
        assert_eq!(e.endpoint(), "http://h/q");
        assert!(e.to_string().contains("http://h/q"), "{e}");
    }
}
