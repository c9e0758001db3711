//! Which store to open ([`Backing`]) and the options that choose it (`kb_open/1`'s in Prolog),
//! checked here for every backend, so that a new backend adds its options here and not in the
//! layers above: `memory`, `directory(Dir)` (the embedded store), and the SPARQL server's
//! (`sparql`, `update`, `store`, `graph`, `user`, `password`, `timeout`).

use std::path::PathBuf;
use std::time::Duration;

use howmodels_sparql::{Credentials, Endpoint};
use oxigraph::model::NamedNode;

use super::remote::DEFAULT_GRAPH;

/// Which store to open.
#[derive(Clone, Debug)]
pub enum Backing {
    /// A fresh store in memory (lost on close).
    Memory,
    /// A RocksDB directory (feature `rocksdb`), created if needed.
    Directory(PathBuf),
    /// The graph `graph` of the SPARQL 1.1 server at `endpoint` (see `remote.rs`).
    Sparql {
        /// The server's endpoints, credentials and time-out.
        endpoint: howmodels_sparql::Endpoint,
        /// The named graph that holds the knowledge base there.
        graph: NamedNode,
    },
}

/// A value of a store option.
#[derive(Clone, Debug, PartialEq)]
pub enum OptionValue {
    /// An atom or a string (or a number where text is asked for, as its text).
    Text(String),
    /// A number.
    Number(f64),
}

/// Why an option was refused.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum OptionFault {
    /// No backend knows it.
    Unknown,
    /// Its value is not of this type (`number`, `atomic`).
    Type(&'static str),
    /// Its value is outside this domain (`positive_number`, `iri`).
    Domain(&'static str),
}

/// An option refused: its index in the list given, why, and a message naming it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BadOption {
    /// Which option of the list.
    pub index: usize,
    /// Why.
    pub fault: OptionFault,
    /// What is wrong, naming the option.
    pub message: String,
}

/// The options of the SPARQL server backend.
const SERVER: [&str; 7] = ["sparql", "update", "store", "graph", "user", "password", "timeout"];

/// True when `name` is an option of a store (with a value, except `memory`).
pub fn is_store_option(name: &str) -> bool {
    name == "memory" || name == "directory" || SERVER.contains(&name)
}

fn text(index: usize, name: &str, v: &Option<OptionValue>) -> Result<String, BadOption> {
    match v {
        Some(OptionValue::Text(t)) => Ok(t.clone()),
        Some(OptionValue::Number(n)) => Ok(n.to_string()),
        None => Err(BadOption { index, fault: OptionFault::Type("atomic"), message: format!("{name} needs a value") }),
    }
}

/// The store the options `(name, value)` choose: a SPARQL server when `sparql(URL)` is among
/// them (its other options with it), else a RocksDB directory when `directory(Dir)` is (made
/// absolute against the working directory, so that the location names it whatever the
/// working directory later is), else memory. Every option is checked, whichever store is
/// chosen; credentials not given come from the environment (`HOWMODELS_SPARQL_USER`,
/// `HOWMODELS_SPARQL_PASSWORD`).
pub fn backing(options: &[(String, Option<OptionValue>)]) -> Result<Backing, BadOption> {
    let mut dir = None;
    let mut ep = Endpoint::new(String::new());
    let mut sparql = false;
    let (mut user, mut password, mut graph) = (None, None, (usize::MAX, DEFAULT_GRAPH.to_owned()));
    for (i, (name, v)) in options.iter().enumerate() {
        match (name.as_str(), v) {
            ("memory", None) => {}
            ("directory", _) => dir = Some(PathBuf::from(text(i, name, v)?)),
            ("timeout", Some(OptionValue::Number(s))) => {
                if !(s.is_finite() && *s > 0.0) {
                    return Err(BadOption {
                        index: i,
                        fault: OptionFault::Domain("positive_number"),
                        message: format!("timeout({s}) must be a positive number of seconds"),
                    });
                }
                ep.timeout = Some(Duration::from_secs_f64(*s));
            }
            ("timeout", _) => {
                return Err(BadOption {
                    index: i,
                    fault: OptionFault::Type("number"),
                    message: "timeout(Seconds) needs a number".into(),
                })
            }
            ("sparql", _) => {
                ep.query = text(i, name, v)?;
                sparql = true;
            }
            ("update", _) => ep.update = Some(text(i, name, v)?),
            ("store", _) => ep.store = Some(text(i, name, v)?),
            ("graph", _) => graph = (i, text(i, name, v)?),
            ("user", _) => user = Some(text(i, name, v)?),
            ("password", _) => password = Some(text(i, name, v)?),
            _ => {
                return Err(BadOption {
                    index: i,
                    fault: OptionFault::Unknown,
                    message: format!("unknown option {name}"),
                })
            }
        }
    }
    let graph = NamedNode::new(&graph.1).map_err(|e| BadOption {
        index: graph.0,
        fault: OptionFault::Domain("iri"),
        message: format!("graph({}): not an IRI: {e}", graph.1),
    })?;
    Ok(if sparql {
        ep.credentials = match user {
            Some(u) => Some(Credentials::new(u, password.unwrap_or_default())),
            None => Credentials::from_env(),
        };
        Backing::Sparql { endpoint: ep, graph }
    } else if let Some(d) = dir {
        Backing::Directory(std::path::absolute(&d).unwrap_or(d))
    } else {
        Backing::Memory
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn opts(v: &[(&str, Option<OptionValue>)]) -> Vec<(String, Option<OptionValue>)> {
        v.iter().map(|(n, v)| (n.to_string(), v.clone())).collect()
    }

    fn text(s: &str) -> Option<OptionValue> {
        Some(OptionValue::Text(s.into()))
    }

    #[test]
    fn the_options_choose_the_store_a_server_first() {
        assert!(matches!(backing(&opts(&[])), Ok(Backing::Memory)));
        assert!(matches!(backing(&opts(&[("memory", None)])), Ok(Backing::Memory)));
        match backing(&opts(&[("directory", text("rel/kb"))])) {
            Ok(Backing::Directory(d)) => assert!(d.is_absolute() && d.ends_with("rel/kb"), "{d:?}"),
            other => panic!("{other:?}"),
        }
        let server = opts(&[
            ("directory", text("/tmp/x")),
            ("sparql", text("http://h/q")),
            ("update", text("http://h/u")),
            ("graph", text("http://g")),
            ("timeout", Some(OptionValue::Number(2.5))),
            ("user", text("u")),
        ]);
        match backing(&server) {
            Ok(Backing::Sparql { endpoint, graph }) => {
                assert_eq!(endpoint.query, "http://h/q");
                assert_eq!(endpoint.update.as_deref(), Some("http://h/u"));
                assert_eq!(endpoint.timeout, Some(Duration::from_millis(2500)));
                assert!(endpoint.credentials.is_some());
                assert_eq!(graph.as_str(), "http://g");
            }
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn a_bad_option_is_named_by_its_index_and_fault() {
        let fault = |v: &[(&str, Option<OptionValue>)]| backing(&opts(v)).err().map(|b| (b.index, b.fault));
        assert_eq!(
            fault(&[("memory", None), ("timeout", Some(OptionValue::Number(0.0)))]),
            Some((1, OptionFault::Domain("positive_number")))
        );
        assert_eq!(fault(&[("timeout", text("soon"))]), Some((0, OptionFault::Type("number"))));
        assert_eq!(
            fault(&[("sparql", text("http://h/q")), ("graph", text("not an iri"))]),
            Some((1, OptionFault::Domain("iri")))
        );
        assert_eq!(fault(&[("memory", text("x"))]), Some((0, OptionFault::Unknown)));
        assert_eq!(fault(&[("directory", None)]), Some((0, OptionFault::Type("atomic"))));
        assert!(is_store_option("timeout") && !is_store_option("knowrob_namespace"));
    }
}
