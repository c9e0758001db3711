//! The client: one [`ureq::Agent`] (keep-alive connections) per endpoint, requests built per
//! the SPARQL 1.1 Protocol (queries and updates as `application/x-www-form-urlencoded` POSTs,
//! which Oxigraph server and Virtuoso both take; Virtuoso 7 does not answer a query POSTed
//! directly as `application/sparql-query`) and the Graph Store HTTP Protocol.

use std::io::Read;
use std::sync::Mutex;
use std::time::Duration;

use oxrdf::Triple;
use oxrdfio::{RdfFormat, RdfSerializer};
use ureq::http::{Method, Request, Response};

use crate::auth::{self, Challenge};
use crate::encode;
use crate::endpoint::{Endpoint, GraphTarget};
use crate::error::{excerpt, Error, BODY_EXCERPT};
use crate::stream::{self, Answer, Solutions, Triples};
use crate::Result;

const RESULTS: &str = "application/sparql-results+json, application/sparql-results+xml;q=0.9";
const RDF: &str = "application/n-triples, text/turtle;q=0.9, application/rdf+xml;q=0.8";
const ANY: &str = "application/sparql-results+json, application/sparql-results+xml;q=0.9, \
                   application/n-triples;q=0.8, text/turtle;q=0.7";
const FORM: &str = "application/x-www-form-urlencoded";

/// A connection to one SPARQL server. Safe to share between threads.
pub struct Client {
    endpoint: Endpoint,
    agent: ureq::Agent,
    /// The server's last authentication challenge (see [`crate::auth`]).
    challenge: Mutex<Option<Challenge>>,
}

impl Client {
    /// A client of `endpoint`; checks that its URLs are `http://` URLs (no request is made).
    pub fn new(endpoint: Endpoint) -> Result<Self> {
        for url in [Some(&endpoint.query), endpoint.update.as_ref(), endpoint.store.as_ref()].into_iter().flatten() {
            check_url(url)?;
        }
        let t = endpoint.timeout;
        let agent = ureq::Agent::config_builder()
            .http_status_as_error(false)
            .timeout_connect(t)
            .timeout_send_request(t)
            .timeout_send_body(t)
            .timeout_recv_response(t)
            .build()
            .new_agent();
        Ok(Client { endpoint, agent, challenge: Mutex::new(None) })
    }

    /// The endpoint this client talks to.
    pub fn endpoint(&self) -> &Endpoint {
        &self.endpoint
    }

    /// Runs a query of any form. The form is read from the query (SELECT and ASK ask for
    /// SPARQL results, CONSTRUCT and DESCRIBE for RDF: Virtuoso answers a CONSTRUCT with
    /// JSON results when both are acceptable); a query that does not parse as SPARQL 1.1 (a
    /// server's own extension) asks for either, the answer's media type telling which.
    pub fn query(&self, query: &str) -> Result<Answer> {
        match spargebra::SparqlParser::new().parse_query(query) {
            Ok(spargebra::Query::Select { .. } | spargebra::Query::Ask { .. }) => return self.results(query),
            Ok(_) => return self.construct(query).map(Answer::Graph),
            Err(_) => {}
        }
        let url = &self.endpoint.query;
        let (content_type, body) =
            self.send(Method::POST, url, None, Some(FORM), ANY, encode::form("query", query).into_bytes())?;
        let media = stream::media_type(&content_type);
        if sparesults::QueryResultsFormat::from_media_type(&media).is_some() {
            stream::results(url, &content_type, body)
        } else {
            stream::triples(url, &content_type, body).map(Answer::Graph)
        }
    }

    /// Runs a SELECT query; its solutions stream.
    pub fn select(&self, query: &str) -> Result<Solutions> {
        match self.results(query)? {
            Answer::Solutions(s) => Ok(s),
            _ => Err(self.unexpected("solutions", "a boolean")),
        }
    }

    /// Runs an ASK query.
    pub fn ask(&self, query: &str) -> Result<bool> {
        match self.results(query)? {
            Answer::Boolean(b) => Ok(b),
            _ => Err(self.unexpected("a boolean", "solutions")),
        }
    }

    /// Runs a CONSTRUCT or DESCRIBE query; its triples stream.
    pub fn construct(&self, query: &str) -> Result<Triples> {
        let url = &self.endpoint.query;
        let (content_type, body) =
            self.send(Method::POST, url, None, Some(FORM), RDF, encode::form("query", query).into_bytes())?;
        stream::triples(url, &content_type, body)
    }

    /// Runs `update` (one or more operations separated by `;`) as ONE request. The SPARQL 1.1
    /// Update spec has a request's operations applied in order and, by both servers here, as
    /// one transaction: another client sees all of them or none.
    pub fn update(&self, update: &str) -> Result<()> {
        let url = self.endpoint.update_url();
        let (_, mut body) =
            self.send(Method::POST, url, None, Some(FORM), RESULTS, encode::form("update", update).into_bytes())?;
        drain(&mut body);
        Ok(())
    }

    /// The triples of a graph (Graph Store GET); a graph that does not exist is
    /// [`Error::Status`] 404.
    pub fn get_graph(&self, graph: &GraphTarget) -> Result<Triples> {
        let url = self.store()?;
        let (content_type, body) = self.send(Method::GET, url, Some(&graph.query_string()), None, RDF, Vec::new())?;
        stream::triples(url, &content_type, body)
    }

    /// Replaces a graph's triples by `triples` (Graph Store PUT).
    pub fn put_graph(&self, graph: &GraphTarget, triples: &[Triple]) -> Result<()> {
        self.write_graph(Method::PUT, graph, triples)
    }

    /// Adds `triples` to a graph (Graph Store POST).
    pub fn post_graph(&self, graph: &GraphTarget, triples: &[Triple]) -> Result<()> {
        self.write_graph(Method::POST, graph, triples)
    }

    /// Deletes a graph (Graph Store DELETE); false when it did not exist (404).
    pub fn delete_graph(&self, graph: &GraphTarget) -> Result<bool> {
        let url = self.store()?;
        match self.send(Method::DELETE, url, Some(&graph.query_string()), None, "*/*", Vec::new()) {
            Ok((_, mut body)) => {
                drain(&mut body);
                Ok(true)
            }
            Err(Error::Status { status: 404, .. }) => Ok(false),
            Err(e) => Err(e),
        }
    }

    /// The triples are sent as N-Triples labelled `text/turtle` (N-Triples is a subset of
    /// Turtle): Virtuoso's Graph Store does not take `application/n-triples`, Oxigraph takes
    /// both.
    fn write_graph(&self, method: Method, graph: &GraphTarget, triples: &[Triple]) -> Result<()> {
        let url = self.store()?;
        let mut serializer = RdfSerializer::from_format(RdfFormat::NTriples).for_writer(Vec::new());
        for t in triples {
            serializer.serialize_triple(t).map_err(|e| self.config(url, format!("cannot serialise a triple: {e}")))?;
        }
        let data = serializer.finish().map_err(|e| self.config(url, format!("cannot serialise: {e}")))?;
        let (_, mut body) = self.send(method, url, Some(&graph.query_string()), Some("text/turtle"), "*/*", data)?;
        drain(&mut body);
        Ok(())
    }

    fn results(&self, query: &str) -> Result<Answer> {
        self.results_on(query, None)
    }

    /// Runs a SELECT or ASK query whose default graph is `graph` (the protocol's
    /// `default-graph-uri`: the query sees that graph's triples outside `GRAPH`, and no named
    /// graphs); solutions stream.
    pub fn results_in(&self, query: &str, graph: &oxrdf::NamedNode) -> Result<Answer> {
        self.results_on(query, Some(graph))
    }

    fn results_on(&self, query: &str, graph: Option<&oxrdf::NamedNode>) -> Result<Answer> {
        let url = &self.endpoint.query;
        let mut form = encode::form("query", query);
        if let Some(g) = graph {
            form += "&";
            form += &encode::form("default-graph-uri", g.as_str());
        }
        let (content_type, body) = self.send(Method::POST, url, None, Some(FORM), RESULTS, form.into_bytes())?;
        stream::results(url, &content_type, body)
    }

    fn store(&self) -> Result<&str> {
        self.endpoint.store.as_deref().ok_or_else(|| {
            self.config(&self.endpoint.query, "no Graph Store URL is configured (store(URL))".to_owned())
        })
    }

    fn config(&self, url: &str, cause: String) -> Error {
        Error::Config { endpoint: url.to_owned(), cause }
    }

    fn unexpected(&self, wanted: &str, got: &str) -> Error {
        Error::BadAnswer {
            endpoint: self.endpoint.query.clone(),
            expected: "SPARQL results",
            cause: format!("expected {wanted}, the server sent {got}"),
        }
    }

    /// One request, authenticated as the last challenge asked (once more with the new
    /// challenge when refused); a success's `Content-Type` and body.
    fn send(
        &self,
        method: Method,
        url: &str,
        query: Option<&str>,
        content_type: Option<&str>,
        accept: &str,
        body: Vec<u8>,
    ) -> Result<(String, stream::Body)> {
        let full = match query {
            Some(q) if url.contains('?') => format!("{url}&{q}"),
            Some(q) => format!("{url}?{q}"),
            None => url.to_owned(),
        };
        let target = request_target(&full);
        let mut retried = false;
        loop {
            let mut builder = Request::builder().method(method.clone()).uri(&full).header("Accept", accept);
            if let Some(ct) = content_type {
                builder = builder.header("Content-Type", ct);
            }
            if let Some(creds) = &self.endpoint.credentials {
                let mut challenge = self.challenge.lock().unwrap_or_else(|p| p.into_inner());
                if let Some(ch) = challenge.as_mut() {
                    builder = builder.header("Authorization", auth::authorization(ch, creds, method.as_str(), target));
                }
            }
            let request = builder.body(body.clone()).map_err(|e| self.config(url, e.to_string()))?;
            let response = self.agent.run(request).map_err(|e| self.transport(url, e))?;
            let status = response.status().as_u16();
            if (200..300).contains(&status) {
                let content_type = header(&response, "content-type").unwrap_or_default();
                return Ok((content_type, Box::new(response.into_body().into_reader())));
            }
            if status == 401 && !retried && self.endpoint.credentials.is_some() {
                if let Some(ch) = header(&response, "www-authenticate").and_then(|h| auth::parse_challenge(&h)) {
                    *self.challenge.lock().unwrap_or_else(|p| p.into_inner()) = Some(ch);
                    retried = true;
                    drain(&mut response.into_body().into_reader());
                    continue;
                }
            }
            let mut excerpt_bytes = Vec::new();
            let _ = response.into_body().into_reader().take(BODY_EXCERPT as u64 * 2).read_to_end(&mut excerpt_bytes);
            return Err(Error::Status { endpoint: url.to_owned(), status, body: excerpt(&excerpt_bytes) });
        }
    }

    fn transport(&self, url: &str, e: ureq::Error) -> Error {
        match e {
            ureq::Error::Timeout(_) => {
                Error::Timeout { endpoint: url.to_owned(), timeout: self.endpoint.timeout.unwrap_or(Duration::ZERO) }
            }
            ureq::Error::BadUri(cause) => self.config(url, format!("bad URL: {cause}")),
            e => Error::Unreachable { endpoint: url.to_owned(), cause: e.to_string() },
        }
    }
}

fn header<B>(response: &Response<B>, name: &str) -> Option<String> {
    response.headers().get(name).and_then(|v| v.to_str().ok()).map(str::to_owned)
}

/// Reads what is left of a body, so the connection can be reused.
fn drain(body: &mut impl Read) {
    let _ = std::io::copy(body, &mut std::io::sink());
}

/// The path and query of an absolute URL (the digest `uri`).
fn request_target(url: &str) -> &str {
    let rest = url.split_once("://").map_or(url, |(_, r)| r);
    rest.find('/').map_or("/", |i| &rest[i..])
}

fn check_url(url: &str) -> Result<()> {
    let ok = url
        .strip_prefix("http://")
        .is_some_and(|rest| !rest.is_empty() && !rest.starts_with('/') && !rest.contains(char::is_whitespace));
    if ok {
        Ok(())
    } else {
        Err(Error::Config {
            endpoint: url.to_owned(),
            cause: "not an http:// URL (this client speaks plain HTTP only)".to_owned(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn request_target_is_path_and_query() {
        assert_eq!(request_target("http://h:1/sparql-auth?graph=x"), "/sparql-auth?graph=x");
        assert_eq!(request_target("http://h:1"), "/");
    }

    #[test]
    fn only_http_urls_are_accepted() {
        assert!(Client::new(Endpoint::new("http://127.0.0.1:1/q")).is_ok());
        for bad in ["https://h/q", "h/q", "http:///q", "http://h /q"] {
            let e = Client::new(Endpoint::new(bad)).err().unwrap();
            assert!(matches!(&e, Error::Config { endpoint, .. } if endpoint == bad), "{bad}: {e:?}");
        }
    }
}
