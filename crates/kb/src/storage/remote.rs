//! The remote backend: the knowledge base on a SPARQL 1.1 server (issue 14), the store's reads
//! and writes as requests of the SPARQL 1.1 Protocol, Update and Graph Store protocols
//! ([`howmodels_sparql`]), so that many processes (a fleet of robots, a lab's tools) share
//! one knowledge base on a server they already run (Oxigraph server, Virtuoso, ...).
//!
//! # The knowledge base's graph
//! What the embedded store keeps in its default graph lives in one named graph on the server,
//! its `graph` (`kb_open([sparql(URL), graph(IRI)])`, default [`DEFAULT_GRAPH`]): servers
//! differ in what their default graph is (Virtuoso's is the union of all graphs and takes no
//! `INSERT DATA` without a graph), and a named graph lets several knowledge bases share one
//! server. A triple pattern reads `GRAPH <g> { ... }`; a `kb_sparql/2` query is sent with
//! `default-graph-uri=<g>`, so it reads that graph as its default graph, as on the embedded
//! store; a `kb_sparql_update/1` update is rewritten so that its default graph is that graph
//! (see [`Remote::in_graph`]). The learned models' own graphs (see `vocab::learned_graph`) are
//! named graphs on the server too.
//!
//! # Batches and atomicity
//! Each write of the knowledge base API is one request: a triple, a list
//! (`owl_assert_all/1`), a file (`kb_load/1`, parsed here, sent as one Graph Store POST, or one
//! `INSERT DATA` without a Graph Store URL, see `Remote::send_all`), and a learned model
//! (`replace_graphs`: the old model's triples deleted and the new ones inserted by
//! one request of several operations). Both servers apply one request as one
//! transaction, so another process sees the old model or the new one, never half, and a learn
//! whose request does not arrive whole (the server killed meanwhile) changes nothing.
//!
//! # Two writers
//! Asserting a triple is idempotent (`INSERT DATA` of a triple that is there changes nothing),
//! so two processes asserting the same spec at once leave one copy of each triple. Two
//! processes learning the same model at once each send one replacement request; the server
//! applies them one after the other, so the model on the server is whole, the one of the
//! request that came last (last writer wins).
//!
//! # Blank nodes
//! A blank node read from the server cannot be named in a later request (in SPARQL a blank
//! node in a pattern is a variable, in `DELETE DATA` it is not allowed): a pattern or a
//! retraction with a blank node raises an error saying so, rather than answering about some
//! other node. Blank nodes written in one request (an OWL restriction of a learned model, a
//! file's) stay connected on the server.

use oxigraph::model::{NamedNode, NamedOrBlankNode, Term, Triple};
use spargebra::algebra::{GraphPattern, GraphTarget};
use spargebra::term::{GraphName, GraphNamePattern, NamedNodePattern};
use spargebra::GraphUpdateOperation;

use howmodels_sparql::{Answer, Client, Endpoint};

use super::backend::{Backend, Capabilities, Query, Update};
use super::cursor::{BoxedTriples, SolutionSource, TripleSource};
use crate::error::{Error, Result};

/// The named graph of a knowledge base on a server when `graph(IRI)` is not given.
pub const DEFAULT_GRAPH: &str = "http://howmodels.org/kb/graph";

/// A knowledge base's connection to a SPARQL server.
pub(crate) struct Remote {
    client: Client,
    graph: NamedNode,
}

/// A SPARQL client error as the knowledge base's error (its message names the endpoint).
fn sparql_err(e: howmodels_sparql::Error) -> Error {
    Error::Sparql(e)
}

/// An answer of the server that is not what the query asks for.
fn bad_answer(url: &str, cause: String) -> Error {
    Error::Sparql(howmodels_sparql::Error::BadAnswer { endpoint: url.to_owned(), expected: "SPARQL results", cause })
}

/// `t` in N-Triples / SPARQL syntax, or an error for a blank node (see the module doc).
fn ground(t: &Term, what: &str) -> Result<String> {
    if let Term::BlankNode(b) = t {
        return Err(Error::name(format!(
            "{what}: the blank node {b} of a knowledge base on a SPARQL server cannot be named in a request (name it with an IRI)"
        )));
    }
    Ok(t.to_string())
}

fn subject_term(s: &NamedOrBlankNode) -> Term {
    match s {
        NamedOrBlankNode::NamedNode(n) => n.clone().into(),
        NamedOrBlankNode::BlankNode(b) => b.clone().into(),
    }
}

/// The triples of `ts` as the lines of an `INSERT DATA` / `DELETE DATA` block.
fn data(ts: &[Triple]) -> String {
    let mut out = String::with_capacity(ts.len() * 96);
    for t in ts {
        out.push_str(&t.to_string());
        out.push_str(" .\n");
    }
    out
}

fn has_blank(ts: &[Triple]) -> bool {
    ts.iter().any(|t| matches!(t.subject, NamedOrBlankNode::BlankNode(_)) || matches!(t.object, Term::BlankNode(_)))
}

/// The operation inserting `blocks` (`GRAPH <g> { ... }` blocks): `INSERT DATA`, or with blank
/// nodes `INSERT { ... } WHERE {}`, which Virtuoso takes (it refuses blank nodes in `INSERT
/// DATA`); a template's blank node label is one fresh node in all its graphs.
fn insert_op(blocks: &str, blank: bool) -> String {
    if blank {
        format!("INSERT {{\n{blocks}}} WHERE {{}}")
    } else {
        format!("INSERT DATA {{\n{blocks}}}")
    }
}

/// Quads as the blocks of an update's data or template: `GRAPH <g> { s p o . ... }` for each
/// graph in the order first named, the default graph's triples bare. (spargebra writes
/// `GRAPH <g> { ... } .`, which Virtuoso refuses in a template.)
fn blocks<'a>(quads: impl Iterator<Item = (String, [String; 3])> + 'a) -> String {
    let mut graphs: Vec<(String, String)> = Vec::new();
    for (g, [s, p, o]) in quads {
        let line = format!("{s} {p} {o} .\n");
        match graphs.iter_mut().find(|(name, _)| *name == g) {
            Some((_, text)) => text.push_str(&line),
            None => graphs.push((g, line)),
        }
    }
    graphs.into_iter().map(|(g, text)| if g.is_empty() { text } else { format!("GRAPH {g} {{\n{text}}}\n") }).collect()
}

fn graph_text(g: &GraphName) -> String {
    match g {
        GraphName::NamedNode(n) => n.to_string(),
        GraphName::DefaultGraph => String::new(),
    }
}

fn pattern_graph_text(g: &GraphNamePattern) -> String {
    match g {
        GraphNamePattern::NamedNode(n) => n.to_string(),
        GraphNamePattern::Variable(v) => v.to_string(),
        GraphNamePattern::DefaultGraph => String::new(),
    }
}

/// An update operation as the text sent to the server (see [`blocks`]): `INSERT DATA` with
/// blank nodes as `INSERT { ... } WHERE {}` ([`insert_op`]), a `DELETE` / `INSERT` with its
/// `WHERE` written by spargebra's pattern writer, the graph management operations as spargebra
/// writes them.
fn op_text(op: &GraphUpdateOperation) -> String {
    use GraphUpdateOperation as Op;
    match op {
        Op::InsertData { data } => {
            let blank = data
                .iter()
                .any(|q| matches!(q.subject, NamedOrBlankNode::BlankNode(_)) || matches!(q.object, Term::BlankNode(_)));
            let b = blocks(data.iter().map(|q| {
                (graph_text(&q.graph_name), [q.subject.to_string(), q.predicate.to_string(), q.object.to_string()])
            }));
            insert_op(&b, blank)
        }
        Op::DeleteData { data } => {
            let b = blocks(data.iter().map(|q| {
                (graph_text(&q.graph_name), [q.subject.to_string(), q.predicate.to_string(), q.object.to_string()])
            }));
            format!("DELETE DATA {{\n{b}}}")
        }
        Op::DeleteInsert { delete, insert, using, pattern } => {
            let mut text = String::new();
            if !delete.is_empty() {
                let b = blocks(delete.iter().map(|q| {
                    (
                        pattern_graph_text(&q.graph_name),
                        [q.subject.to_string(), q.predicate.to_string(), q.object.to_string()],
                    )
                }));
                text += &format!("DELETE {{\n{b}}}\n");
            }
            if !insert.is_empty() {
                let b = blocks(insert.iter().map(|q| {
                    (
                        pattern_graph_text(&q.graph_name),
                        [q.subject.to_string(), q.predicate.to_string(), q.object.to_string()],
                    )
                }));
                text += &format!("INSERT {{\n{b}}}\n");
            }
            if let Some(using) = using {
                for d in &using.default {
                    text += &format!("USING {d}\n");
                }
                for n in using.named.iter().flatten() {
                    text += &format!("USING NAMED {n}\n");
                }
            }
            text + &format!("WHERE {{ {pattern} }}")
        }
        other => spargebra::Update { base_iri: None, operations: vec![other.clone()] }.to_string(),
    }
}

impl Remote {
    /// Connects to `endpoint` and checks that it answers (an `ASK` query): an unreachable
    /// server or refused credentials fail here, at `kb_open`.
    pub(crate) fn connect(endpoint: Endpoint, graph: NamedNode) -> Result<Remote> {
        let client = Client::new(endpoint).map_err(sparql_err)?;
        let r = Remote { client, graph };
        r.client.ask(&format!("ASK {{ GRAPH {} {{ ?s ?p ?o }} }}", r.graph)).map_err(sparql_err)?;
        Ok(r)
    }

    /// The query endpoint URL.
    fn url(&self) -> &str {
        &self.client.endpoint().query
    }

    fn send(&self, u: &str) -> Result<()> {
        self.client.update(u).map_err(sparql_err)
    }

    fn ask(&self, q: &str) -> Result<bool> {
        self.client.ask(q).map_err(sparql_err)
    }

    /// The graph's triples matching a pattern, streamed from the server.
    fn stream(&self, s: Option<&NamedOrBlankNode>, p: Option<&NamedNode>, o: Option<&Term>) -> Result<BoxedTriples> {
        let st = s.map(subject_term);
        let pt = p.map(|p| Term::from(p.clone()));
        let pos = |t: &Option<Term>, var: &str| -> Result<String> {
            t.as_ref().map_or(Ok(var.to_owned()), |t| ground(t, "triple pattern"))
        };
        let q = format!(
            "SELECT * WHERE {{ GRAPH {} {{ {} {} {} }} }}",
            self.graph,
            pos(&st, "?s")?,
            pos(&pt, "?p")?,
            pos(&o.cloned(), "?o")?
        );
        let sols = self.client.select(&q).map_err(sparql_err)?;
        let (s, p, o) = (st, p.cloned(), o.cloned());
        let url = self.url().to_owned();
        Ok(Box::new(sols.map(move |row| {
            let row = row.map_err(sparql_err)?;
            let subject = match s.clone().or_else(|| row.get("s").cloned()) {
                Some(Term::NamedNode(n)) => NamedOrBlankNode::from(n),
                Some(Term::BlankNode(b)) => NamedOrBlankNode::from(b),
                other => return Err(bad_answer(&url, format!("a subject that is not a node: {other:?}"))),
            };
            let predicate = match p.clone().map(Term::from).or_else(|| row.get("p").cloned()) {
                Some(Term::NamedNode(n)) => n,
                other => return Err(bad_answer(&url, format!("a predicate that is not an IRI: {other:?}"))),
            };
            let object = o
                .clone()
                .or_else(|| row.get("o").cloned())
                .ok_or_else(|| bad_answer(&url, "a solution without its object".into()))?;
            Ok(Triple::new(subject, predicate, object))
        })))
    }

    /// True when the graph holds `t`.
    fn holds(&self, t: &Triple) -> Result<bool> {
        let s = ground(&subject_term(&t.subject), "contains")?;
        let o = ground(&t.object, "contains")?;
        self.ask(&format!("ASK {{ GRAPH {} {{ {s} {} {o} }} }}", self.graph, t.predicate))
    }

    /// Adds triples in ONE request (all or nothing): a Graph Store POST to the graph when the
    /// server has a Graph Store (`store(URL)`), else an `INSERT DATA`. Virtuoso compiles an
    /// update to SQL and refuses one of a few thousand triples ("SP031: The length of generated
    /// SQL text has exceeded 10000 lines"); its Graph Store takes a file of any size.
    fn send_all(&self, ts: &[Triple]) -> Result<()> {
        if ts.is_empty() {
            return Ok(());
        }
        if ts.len() > 1 && self.client.endpoint().store.is_some() {
            let g = howmodels_sparql::GraphTarget::Named(self.graph.clone());
            return self.client.post_graph(&g, ts).map_err(sparql_err);
        }
        self.send(&insert_op(&format!("GRAPH {} {{\n{}}}", self.graph, data(ts)), has_blank(ts)))
    }

    /// Number of triples in the graph.
    fn size(&self) -> Result<usize> {
        let q = format!("SELECT (COUNT(*) AS ?n) WHERE {{ GRAPH {} {{ ?s ?p ?o }} }}", self.graph);
        let mut sols = self.client.select(&q).map_err(sparql_err)?;
        let row = sols.next().ok_or_else(|| bad_answer(self.url(), "COUNT gave no solution".into()))?;
        match row.map_err(sparql_err)?.get("n") {
            Some(Term::Literal(l)) => {
                l.value().parse().map_err(|e| bad_answer(self.url(), format!("COUNT gave {:?}: {e}", l.value())))
            }
            other => Err(bad_answer(self.url(), format!("COUNT gave {other:?}"))),
        }
    }

    /// An update operation of `kb_sparql_update/1` with the knowledge base's graph as its
    /// default graph, as the embedded store runs it: a quad of the default graph in `INSERT DATA`,
    /// `DELETE DATA` or a template goes to the knowledge base's graph; the `WHERE` of a `DELETE` /
    /// `INSERT` without `USING` is matched in it (`GRAPH <g> { ... }`; a `GRAPH` inside still
    /// reads the server's other graphs); `CLEAR`, `DROP` and `LOAD` of the default graph are of
    /// it. `CLEAR` / `DROP` of `ALL` or `NAMED` are refused: the server's other graphs are not
    /// this knowledge base's.
    fn in_graph(&self, op: &GraphUpdateOperation) -> Result<GraphUpdateOperation> {
        use GraphUpdateOperation as Op;
        let g = || self.graph.clone();
        let name = |n: &GraphName| match n {
            GraphName::DefaultGraph => GraphName::NamedNode(g()),
            other => other.clone(),
        };
        let pat = |n: &GraphNamePattern| match n {
            GraphNamePattern::DefaultGraph => GraphNamePattern::NamedNode(g()),
            other => other.clone(),
        };
        Ok(match op {
            Op::InsertData { data } => {
                let mut data = data.clone();
                for q in &mut data {
                    q.graph_name = name(&q.graph_name);
                }
                Op::InsertData { data }
            }
            Op::DeleteData { data } => {
                let mut data = data.clone();
                for q in &mut data {
                    q.graph_name = name(&q.graph_name);
                }
                Op::DeleteData { data }
            }
            Op::DeleteInsert { delete, insert, using, pattern } => {
                let mut delete = delete.clone();
                for q in &mut delete {
                    q.graph_name = pat(&q.graph_name);
                }
                let mut insert = insert.clone();
                for q in &mut insert {
                    q.graph_name = pat(&q.graph_name);
                }
                let pattern = match using {
                    Some(_) => pattern.clone(),
                    None => {
                        Box::new(GraphPattern::Graph { name: NamedNodePattern::NamedNode(g()), inner: pattern.clone() })
                    }
                };
                Op::DeleteInsert { delete, insert, using: using.clone(), pattern }
            }
            Op::Load { silent, source, destination } => {
                Op::Load { silent: *silent, source: source.clone(), destination: name(destination) }
            }
            Op::Clear { silent, graph } => Op::Clear { silent: *silent, graph: self.target(graph)? },
            Op::Drop { silent, graph } => Op::Drop { silent: *silent, graph: self.target(graph)? },
            Op::Create { .. } => op.clone(),
        })
    }

    /// The graph of a `CLEAR` / `DROP` (see [`Remote::in_graph`]).
    fn target(&self, t: &GraphTarget) -> Result<GraphTarget> {
        match t {
            GraphTarget::DefaultGraph => Ok(GraphTarget::NamedNode(self.graph.clone())),
            GraphTarget::NamedNode(n) => Ok(GraphTarget::NamedNode(n.clone())),
            GraphTarget::NamedGraphs | GraphTarget::AllGraphs => Err(Error::Unsupported {
                message: format!(
                    "SPARQL Update: CLEAR / DROP of ALL or NAMED graphs on the server {}: its other graphs are not this knowledge base's (name the graph, or DEFAULT for the knowledge base's graph {})",
                    self.url(),
                    self.graph
                ),
            }),
        }
    }
}

impl Backend for Remote {
    fn capabilities(&self) -> Capabilities {
        Capabilities { shared: true, stable_blank_nodes: false }
    }

    /// Adds `t`; true when it was not there (an `ASK`, then one `INSERT DATA`). A triple with
    /// a blank node is refused before anything is written, as `contains` and `remove` refuse
    /// it: the server would make the node a fresh one, which no later request could name
    /// (`owl_has/3` and `owl_retract/3` of the same name would refuse it). Blank nodes written
    /// together in one request (`owl_assert_all/1`, a file) are `insert_all`'s.
    fn insert(&self, t: &Triple) -> Result<bool> {
        ground(&subject_term(&t.subject), "assert")?;
        ground(&t.object, "assert")?;
        let new = !self.holds(t)?;
        self.send_all(std::slice::from_ref(t))?;
        Ok(new)
    }

    fn insert_all(&self, ts: &[Triple]) -> Result<()> {
        self.send_all(ts)
    }

    /// Parsed here, sent as one request.
    fn load(&self, triples: &mut dyn Iterator<Item = Result<Triple>>) -> Result<usize> {
        let ts: Vec<Triple> = triples.collect::<Result<_>>()?;
        self.send_all(&ts)?;
        Ok(ts.len())
    }

    fn remove(&self, t: &Triple) -> Result<bool> {
        let had = self.holds(t)?;
        if had {
            self.send(&format!("DELETE DATA {{ GRAPH {} {{\n{}}} }}", self.graph, data(std::slice::from_ref(t))))?;
        }
        Ok(had)
    }

    fn contains(&self, t: &Triple) -> Result<bool> {
        self.holds(t)
    }

    fn pattern(&self, s: Option<&NamedOrBlankNode>, p: Option<&NamedNode>, o: Option<&Term>) -> TripleSource {
        TripleSource::Boxed(self.stream(s, p, o).unwrap_or_else(|e| Box::new(std::iter::once(Err(e)))))
    }

    fn len(&self) -> Result<usize> {
        self.size()
    }

    /// The query as given (prefix declarations prepended) on the graph as its default graph;
    /// its variables and rows stream.
    fn query(&self, q: &Query) -> Result<SolutionSource> {
        match self.client.results_in(&q.text, &self.graph).map_err(sparql_err)? {
            Answer::Solutions(s) => {
                let variables: Vec<String> = s.variables().iter().map(|v| v.as_str().to_owned()).collect();
                let vars = variables.clone();
                let rows = s.map(move |r| {
                    let r = r.map_err(sparql_err)?;
                    Ok(vars.iter().map(|v| r.get(v.as_str()).cloned()).collect())
                });
                Ok(SolutionSource::Rows(variables, Box::new(rows)))
            }
            Answer::Boolean(b) => Ok(SolutionSource::Boolean(b)),
            Answer::Graph(_) => Err(Error::QueryForm { form: "CONSTRUCT or DESCRIBE", expected: "sparql_query" }),
        }
    }

    /// The update with the knowledge base's graph as its default graph ([`Remote::in_graph`]),
    /// in one request: the server applies it whole or not at all.
    fn update(&self, u: &Update) -> Result<()> {
        let ops: Vec<String> =
            u.parsed.operations.iter().map(|op| self.in_graph(op).map(|op| op_text(&op))).collect::<Result<_>>()?;
        self.send(&ops.join(" ;\n"))
    }

    /// In ONE update request: for each `(graph, triples)`, the triples last written through
    /// that graph deleted from the knowledge base's graph and from it, then `triples` inserted
    /// into both, except those the knowledge base's graph holds otherwise (asserted by someone
    /// else: not the model's to retract later); and `also_remove` deleted.
    fn replace_graphs(&self, parts: &[(NamedNode, Vec<Triple>)], also_remove: &[Triple]) -> Result<()> {
        let kb = &self.graph;
        // What the graph holds besides the parts' old triples (read before the request: a
        // triple asserted meanwhile is recorded as the model's, as if asserted after it).
        let mut held = std::collections::HashSet::new();
        // Asked by subject (IRIs), the objects compared here: a VALUES row of a long literal
        // (a model's JSON) is refused by Virtuoso ("Value of ANY type column too long").
        let mut subjects: Vec<&NamedNode> = parts
            .iter()
            .flat_map(|(_, ts)| ts)
            .filter(|t| !matches!(t.object, Term::BlankNode(_)))
            .filter_map(|t| match &t.subject {
                NamedOrBlankNode::NamedNode(n) => Some(n),
                NamedOrBlankNode::BlankNode(_) => None,
            })
            .collect();
        subjects.sort();
        subjects.dedup();
        if !subjects.is_empty() {
            let values: String = subjects.iter().map(|s| format!("{s}\n")).collect();
            let not_ours: String =
                parts.iter().map(|(g, _)| format!("FILTER NOT EXISTS {{ GRAPH {g} {{ ?s ?p ?o }} }}\n")).collect();
            let q =
                format!("SELECT ?s ?p ?o WHERE {{ VALUES ?s {{\n{values}}}\nGRAPH {kb} {{ ?s ?p ?o }}\n{not_ours}}}");
            for row in self.client.select(&q).map_err(sparql_err)? {
                let row = row.map_err(sparql_err)?;
                held.insert((row.get("s").cloned(), row.get("p").cloned(), row.get("o").cloned()));
            }
        }
        let mut ops: Vec<String> = Vec::new();
        let removable: Vec<Triple> = also_remove
            .iter()
            .filter(|t| !matches!(t.subject, NamedOrBlankNode::BlankNode(_)) && !matches!(t.object, Term::BlankNode(_)))
            .cloned()
            .collect();
        if !removable.is_empty() {
            ops.push(format!("DELETE DATA {{ GRAPH {kb} {{\n{}}} }}", data(&removable)));
        }
        let mut insert = String::new();
        for (g, triples) in parts {
            ops.push(format!("DELETE {{ GRAPH {kb} {{ ?s ?p ?o }} }} WHERE {{ GRAPH {g} {{ ?s ?p ?o }} }}"));
            ops.push(format!("CLEAR SILENT GRAPH {g}"));
            let mine: Vec<Triple> = triples
                .iter()
                .filter(|t| {
                    !held.contains(&(
                        Some(subject_term(&t.subject)),
                        Some(t.predicate.clone().into()),
                        Some(t.object.clone()),
                    ))
                })
                .cloned()
                .collect();
            if !mine.is_empty() {
                let d = data(&mine);
                insert += &format!("GRAPH {kb} {{\n{d}}}\nGRAPH {g} {{\n{d}}}\n");
            }
        }
        if !insert.is_empty() {
            // One operation: a blank node label names the same node in both graphs.
            let blank = parts.iter().any(|(_, ts)| has_blank(ts));
            ops.push(insert_op(&insert, blank));
        }
        if ops.is_empty() {
            return Ok(());
        }
        self.send(&ops.join(" ;\n"))
    }
}
