//! `kb_open([sparql(URL), ...])`: the knowledge base on a SPARQL 1.1 server (see
//! `howmodels_kb::storage`). The options arrive from `prolog/how_models.pl` as a list of
//! `Key=Value` (checked there); credentials not given as options come from the environment
//! (`HOWMODELS_SPARQL_USER`, `HOWMODELS_SPARQL_PASSWORD`).

use std::sync::Arc;
use std::time::Duration;

use howmodels_sparql::{Credentials, Endpoint};
use oxigraph::model::NamedNode;
use swipl::prelude::*;

use super::handle::new_handle;
use super::preds::{text, R};
use super::term::{read, Pl};
use super::{raise, replace, Fail};
use howmodels_kb::storage::DEFAULT_GRAPH;
use howmodels_kb::{Error, Kb};

fn bad(message: String) -> Fail {
    Fail::Lib(Error::Option { message })
}

/// The server's endpoint and the knowledge base's graph from the option pairs.
fn endpoint_of(opts: &Pl) -> R<(Endpoint, NamedNode)> {
    let Pl::List(items) = opts else { return Err(bad("kb_open: the SPARQL options are not a list".into())) };
    let mut ep = Endpoint::new(String::new());
    let (mut user, mut password, mut graph) = (None, None, DEFAULT_GRAPH.to_owned());
    for item in items {
        let Pl::Compound(eq, kv) = item else { return Err(bad(format!("kb_open: bad SPARQL option {item:?}"))) };
        let [Pl::Atom(k), v] = kv.as_slice() else { return Err(bad(format!("kb_open: bad SPARQL option {item:?}"))) };
        if eq != "=" {
            return Err(bad(format!("kb_open: bad SPARQL option {item:?}")));
        }
        match k.as_str() {
            "sparql" => ep.query = text(v, "endpoint URL")?,
            "update" => ep.update = Some(text(v, "update URL")?),
            "store" => ep.store = Some(text(v, "Graph Store URL")?),
            "user" => user = Some(text(v, "user")?),
            "password" => password = Some(text(v, "password")?),
            "graph" => graph = text(v, "graph IRI")?,
            "timeout" => {
                let s = match v {
                    Pl::Int(i) => *i as f64,
                    Pl::Float(f) => *f,
                    _ => return Err(bad(format!("kb_open: timeout({v:?}) is not a number of seconds"))),
                };
                if !(s.is_finite() && s > 0.0) {
                    return Err(bad(format!("kb_open: timeout({s}) must be a positive number of seconds")));
                }
                ep.timeout = Some(Duration::from_secs_f64(s));
            }
            _ => return Err(bad(format!("kb_open: unknown SPARQL option {k}"))),
        }
    }
    ep.credentials = match user {
        Some(u) => Some(Credentials::new(u, password.unwrap_or_default())),
        None => Credentials::from_env(),
    };
    let graph = NamedNode::new(&graph).map_err(|e| bad(format!("kb_open: graph({graph}): not an IRI: {e}")))?;
    Ok((ep, graph))
}

fn open(opts: &Pl) -> R<Kb> {
    let (ep, graph) = endpoint_of(opts)?;
    Ok(Kb::sparql_server(ep, graph)?)
}

predicates! {
    /// Replaces the default knowledge base by one on a server; the old one stays when the
    /// server cannot be reached.
    semidet fn hm_open_sparql(context, options) {
        let o = read(context, options)?;
        match open(&o) {
            Ok(kb) => {
                replace(Some(kb));
                Ok(())
            }
            Err(e) => raise(context, "kb_open", 1, e),
        }
    }

    /// A handle on a knowledge base on a server.
    semidet fn hm_open_sparql_handle(context, options, handle) {
        let o = read(context, options)?;
        match open(&o) {
            Ok(kb) => handle.unify(new_handle(Arc::new(kb))),
            Err(e) => raise(context, "kb_open", 2, e),
        }
    }
}

pub(super) fn register_all() {
    register_hm_open_sparql();
    register_hm_open_sparql_handle();
}
