//! Errors of the knowledge base. oxigraph's errors are kept as the source (their kind is not
//! lost to a string); the formats' and the core's errors pass through. [`Error::kind`] is the
//! short name the Prolog layer raises as `howmodels_error(Kind)`.

use std::path::PathBuf;

/// Any error oxigraph returns (storage, SPARQL syntax and evaluation, RDF parsing and
/// serialisation), kept with its type.
pub type Source = Box<dyn std::error::Error + Send + Sync + 'static>;

/// Errors of the knowledge base.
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
    /// A directory could not be created or read (a persistent store's, a recording's).
    #[error("{path}: {source}")]
    Dir {
        /// The directory.
        path: PathBuf,
        /// The operating system's error.
        #[source]
        source: std::io::Error,
    },
    /// A syntax error in a text of a language the knowledge base reads (SPARQL).
    #[error("{language} syntax error at line {line}, column {column}: {message}")]
    Syntax {
        /// The language (`sparql`).
        language: &'static str,
        /// What was expected.
        message: String,
        /// Line of the error (1-based).
        line: usize,
        /// Column of the error (1-based, in characters).
        column: usize,
        /// Characters before the error in the text (0-based).
        offset: usize,
    },
    /// A SPARQL text of the wrong form: an update given as a query, a query as an update, or a
    /// query form the knowledge base does not answer (CONSTRUCT, DESCRIBE).
    #[error("{}", query_form_message(form, expected))]
    QueryForm {
        /// What the text is (`update`, `query`, `CONSTRUCT or DESCRIBE`).
        form: &'static str,
        /// What was expected (`sparql_query`: a SELECT or ASK; `sparql_update`).
        expected: &'static str,
    },
    /// An operation of the RDF store failed (storage, a transaction, a SPARQL query, an RDF
    /// file's syntax): `what` says which, the source is oxigraph's error.
    #[error("knowledge base: {what}: {source}")]
    Store {
        /// The operation and its input ("SPARQL syntax", "insert", a file name, ...).
        what: String,
        /// oxigraph's error.
        #[source]
        source: Source,
    },
    /// A name, term or literal that does not denote an RDF term (an unknown prefix, an invalid
    /// IRI, a blank node where none is allowed, ...).
    #[error("knowledge base: {message}")]
    Name {
        /// What is wrong, quoting the name.
        message: String,
    },
    /// A prefix `P:` that is not one of the knowledge base's ([`crate::names::PREFIXES`]).
    #[error("knowledge base: {message}")]
    UnknownPrefix {
        /// The prefix, without `:`.
        prefix: String,
        /// What is wrong, quoting the name.
        message: String,
    },
    /// A value outside the ones that make sense where it is given: an IRI that does not parse,
    /// a local name or language tag that is not one, a namespace that is not KnowRob's.
    #[error("knowledge base: {message}")]
    Domain {
        /// The domain, as SWI-Prolog's `domain_error/2` names it (`iri`, `rdf_local_name`,
        /// `language_tag`, `blank_node`, `knowrob_namespace`).
        domain: &'static str,
        /// The value.
        culprit: String,
        /// What is wrong.
        message: String,
    },
    /// An option of the knowledge base that it does not know or whose value is invalid.
    #[error("knowledge base: {message}")]
    Option {
        /// What is wrong, naming the option.
        message: String,
    },
    /// What the knowledge base does not do (a CONSTRUCT query, a persistent store in a build
    /// without RocksDB, an unknown RDF format).
    #[error("knowledge base: {message}")]
    Unsupported {
        /// What, and what to do instead.
        message: String,
    },
    /// A knowledge-base handle used after it was closed.
    #[error("knowledge base: the knowledge base handle is closed")]
    Closed,
    /// An action model that is incomplete, not learned, or cannot answer the question asked.
    #[error("model: {model}: {message}")]
    Model {
        /// The model's IRI or name.
        model: String,
        /// What is wrong.
        message: String,
    },
    /// A learning that failed earlier, as it was recorded then.
    #[error("model: {0}")]
    Failed(String),
    /// A file format's error (segments, TUM, motion capture, a stored model's JSON).
    #[error(transparent)]
    Format(#[from] howmodels_io::Error),
    /// The core's error (a segment, a parameter, a training set refused).
    #[error(transparent)]
    Core(#[from] howmodels_core::Error),
    /// A SPARQL server's error (unreachable, a time-out, an error answer, an answer that is
    /// not SPARQL results), naming the endpoint (see `storage/remote.rs`).
    #[error("knowledge base: {0}")]
    Sparql(#[from] howmodels_sparql::Error),
}

fn query_form_message(form: &str, expected: &str) -> String {
    match (form, expected) {
        ("update", _) => "a SPARQL Update is not a query: kb_sparql_update/1,2 (Kb::sparql_update) runs it".into(),
        ("query", _) => "a SPARQL query is not an update: kb_sparql/2,3 (Kb::sparql) answers it".into(),
        (form, _) => format!("{form} queries are not supported: use SELECT or ASK"),
    }
}

/// Result alias for the knowledge base.
pub type Result<T, E = Error> = std::result::Result<T, E>;

impl Error {
    /// An I/O error on the file `path`.
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Error::Io { path: path.into(), source }
    }
    /// An I/O error on the directory `path`.
    pub fn dir(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Error::Dir { path: path.into(), source }
    }
    /// A store operation `what` failed with oxigraph's `source`.
    pub fn store(what: impl Into<String>, source: impl Into<Source>) -> Self {
        Error::Store { what: what.into(), source: source.into() }
    }
    /// A bad name or term.
    pub fn name(message: impl Into<String>) -> Self {
        Error::Name { message: message.into() }
    }
    /// A value outside `domain`.
    pub fn domain(domain: &'static str, culprit: impl Into<String>, message: impl Into<String>) -> Self {
        Error::Domain { domain, culprit: culprit.into(), message: message.into() }
    }
    /// A model error.
    pub fn model(model: impl Into<String>, message: impl Into<String>) -> Self {
        Error::Model { model: model.into(), message: message.into() }
    }

    /// The kind of the error, as the Prolog layer raises it (`howmodels_error(Kind)`) where no
    /// ISO or SWI-Prolog error term fits: `io`, `parse`, `segment`, `param`, `model`, `kb` or
    /// `sparql`.
    pub fn kind(&self) -> &'static str {
        use howmodels_core::Error as Core;
        use howmodels_io::Error as Format;
        fn core(e: &Core) -> &'static str {
            match e {
                Core::Segment { .. } | Core::Points { .. } => "segment",
                Core::Param { .. } => "param",
                _ => "model",
            }
        }
        match self {
            Error::Io { .. } | Error::Dir { .. } => "io",
            Error::Syntax { .. } | Error::QueryForm { .. } => "kb",
            Error::Store { .. }
            | Error::Name { .. }
            | Error::UnknownPrefix { .. }
            | Error::Domain { .. }
            | Error::Option { .. }
            | Error::Unsupported { .. }
            | Error::Closed => "kb",
            Error::Model { .. } | Error::Failed(_) => "model",
            Error::Format(Format::Io { .. }) => "io",
            Error::Format(Format::Parse { .. }) => "parse",
            Error::Format(Format::Model { .. }) => "model",
            Error::Format(Format::Core(e)) | Error::Core(e) => core(e),
            Error::Format(_) => "parse",
            Error::Sparql(_) => "sparql",
        }
    }
}
