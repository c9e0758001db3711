//! Answers read while they arrive: solutions of a SELECT, triples of a CONSTRUCT, DESCRIBE or
//! Graph Store GET. The HTTP body is parsed incrementally; nothing is buffered whole.

use std::io::Read;
use std::sync::Arc;

use oxrdf::{Triple, Variable};
use oxrdfio::{RdfFormat, RdfParseError, RdfParser, ReaderQuadParser};
use sparesults::{
    QueryResultsFormat, QueryResultsParseError, QueryResultsParser, QuerySolution, ReaderQueryResultsParserOutput,
    ReaderSolutionsParser,
};

use crate::error::Error;

/// The body of an answer, read as it arrives.
pub(crate) type Body = Box<dyn Read + Send>;

/// What a query answered.
pub enum Answer {
    /// A SELECT's solutions.
    Solutions(Solutions),
    /// An ASK's answer.
    Boolean(bool),
    /// A CONSTRUCT's or DESCRIBE's triples.
    Graph(Triples),
}

/// The solutions of a SELECT, parsed one at a time from the answer as it arrives.
pub struct Solutions {
    endpoint: String,
    variables: Arc<[Variable]>,
    parser: UntilError<ReaderSolutionsParser<Body>>,
}

impl Solutions {
    /// The projected variables, in the answer's order.
    pub fn variables(&self) -> &[Variable] {
        &self.variables
    }
}

impl Iterator for Solutions {
    type Item = Result<QuerySolution, Error>;

    fn next(&mut self) -> Option<Self::Item> {
        let endpoint = &self.endpoint;
        self.parser.next_with(|item| item.map_err(|e| results_error(endpoint, e)))
    }
}

/// Triples parsed one at a time from an RDF answer as it arrives.
pub struct Triples {
    endpoint: String,
    parser: UntilError<ReaderQuadParser<Body>>,
}

impl Iterator for Triples {
    type Item = Result<Triple, Error>;

    fn next(&mut self) -> Option<Self::Item> {
        let endpoint = &self.endpoint;
        self.parser.next_with(|item| item.map(Triple::from).map_err(|e| rdf_error(endpoint, e)))
    }
}

/// A parser's items up to and including its first error: after a syntax error in the middle of
/// an answer the rest of the stream cannot be read soundly.
struct UntilError<I> {
    inner: I,
    failed: bool,
}

impl<I> UntilError<I> {
    fn new(inner: I) -> UntilError<I> {
        UntilError { inner, failed: false }
    }
}

impl<T, E, I: Iterator<Item = Result<T, E>>> UntilError<I> {
    /// The next item, converted by `f`; `None` after the first error.
    fn next_with<U>(&mut self, f: impl FnOnce(Result<T, E>) -> Result<U, Error>) -> Option<Result<U, Error>> {
        if self.failed {
            return None;
        }
        let item = self.inner.next()?;
        self.failed = item.is_err();
        Some(f(item))
    }
}

/// The media type of a `Content-Type` value (without parameters), lower-cased.
pub(crate) fn media_type(content_type: &str) -> String {
    content_type.split(';').next().unwrap_or("").trim().to_ascii_lowercase()
}

/// The answer to a SELECT or ASK, `content_type` naming its format.
pub(crate) fn results(endpoint: &str, content_type: &str, body: Body) -> Result<Answer, Error> {
    let format = QueryResultsFormat::from_media_type(&media_type(content_type)).ok_or_else(|| Error::BadAnswer {
        endpoint: endpoint.to_owned(),
        expected: "SPARQL results",
        cause: format!("the media type {content_type:?} is not a SPARQL results format"),
    })?;
    let body: Body = match format {
        QueryResultsFormat::Json => Box::new(VirtuosoBlankNodes::new(body, VIRTUOSO_JSON_BNODE)),
        QueryResultsFormat::Xml => Box::new(VirtuosoBlankNodes::new(body, VIRTUOSO_XML_BNODE)),
        _ => body,
    };
    match QueryResultsParser::from_format(format).for_reader(body) {
        Ok(ReaderQueryResultsParserOutput::Boolean(b)) => Ok(Answer::Boolean(b)),
        Ok(ReaderQueryResultsParserOutput::Solutions(parser)) => Ok(Answer::Solutions(Solutions {
            endpoint: endpoint.to_owned(),
            variables: parser.variables().into(),
            parser: UntilError::new(parser),
        })),
        Err(e) => Err(results_error(endpoint, e)),
    }
}

/// The triples of an RDF answer, `content_type` naming its syntax.
pub(crate) fn triples(endpoint: &str, content_type: &str, body: Body) -> Result<Triples, Error> {
    let format = RdfFormat::from_media_type(&media_type(content_type)).ok_or_else(|| Error::BadAnswer {
        endpoint: endpoint.to_owned(),
        expected: "RDF",
        cause: format!("the media type {content_type:?} is not an RDF syntax"),
    })?;
    let parser = RdfParser::from_format(format).for_reader(body);
    Ok(Triples { endpoint: endpoint.to_owned(), parser: UntilError::new(parser) })
}

/// Virtuoso names the blank nodes of its results `nodeID://b10003`, which is no blank node
/// label (the results parser refuses the whole answer): the results read through this with
/// the `nodeID://` of every such label dropped (`b10003`, as distinct as the names were). The
/// prefix is dropped only where Virtuoso writes it, right after the opening of a bnode value,
/// in its JSON (`"type": "bnode", "value": "`) and XML (`<bnode>`) results, each rewrite in
/// its own format only: there a literal holding that text has its quotes (JSON) or its `<`
/// (XML) escaped, so it is not changed.
struct VirtuosoBlankNodes {
    inner: Body,
    /// Read and rewritten, not yet handed out.
    out: Vec<u8>,
    out_pos: usize,
    /// The last bytes read, which may be the beginning of a prefix that the next read ends.
    pending: Vec<u8>,
    eof: bool,
    /// A failed read of `inner`: returned once what was read before it is handed out (the
    /// solutions that arrived whole before a connection broke are answers).
    failed: Option<std::io::Error>,
    /// What Virtuoso writes, what it is rewritten to.
    rewrite: (&'static [u8], &'static [u8]),
}

const VIRTUOSO_JSON_BNODE: (&[u8], &[u8]) =
    (b"\"type\": \"bnode\", \"value\": \"nodeID://", b"\"type\": \"bnode\", \"value\": \"");
const VIRTUOSO_XML_BNODE: (&[u8], &[u8]) = (b"<bnode>nodeID://", b"<bnode>");

impl VirtuosoBlankNodes {
    fn new(inner: Body, rewrite: (&'static [u8], &'static [u8])) -> Self {
        VirtuosoBlankNodes {
            inner,
            out: Vec::new(),
            out_pos: 0,
            pending: Vec::new(),
            eof: false,
            failed: None,
            rewrite,
        }
    }
}

/// `text` with every occurrence of `from` rewritten to `to`.
fn rewrite_all(text: &[u8], (from, to): (&[u8], &[u8])) -> Vec<u8> {
    let mut out = Vec::with_capacity(text.len());
    let mut i = 0;
    while i < text.len() {
        if text[i..].starts_with(from) {
            out.extend_from_slice(to);
            i += from.len();
        } else {
            out.push(text[i]);
            i += 1;
        }
    }
    out
}

impl Read for VirtuosoBlankNodes {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        let longest = self.rewrite.0.len();
        loop {
            if self.out_pos < self.out.len() {
                let n = buf.len().min(self.out.len() - self.out_pos);
                buf[..n].copy_from_slice(&self.out[self.out_pos..self.out_pos + n]);
                self.out_pos += n;
                return Ok(n);
            }
            if self.eof {
                if self.pending.is_empty() {
                    return self.failed.take().map_or(Ok(0), Err);
                }
                self.out = std::mem::take(&mut self.pending);
                self.out_pos = 0;
                continue;
            }
            let mut chunk = [0u8; 16384];
            let n = match self.inner.read(&mut chunk) {
                Ok(n) => n,
                Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
                Err(e) => {
                    self.failed = Some(e);
                    0
                }
            };
            if n == 0 {
                self.eof = true;
                continue;
            }
            self.pending.extend_from_slice(&chunk[..n]);
            let mut text = rewrite_all(&self.pending, self.rewrite);
            // Kept back: the bytes that may begin a prefix the next read completes.
            let keep = text.len().min(longest - 1);
            self.pending = text.split_off(text.len() - keep);
            self.out = text;
            self.out_pos = 0;
        }
    }
}

fn results_error(endpoint: &str, e: QueryResultsParseError) -> Error {
    match e {
        QueryResultsParseError::Io(e) => broken(endpoint, e),
        e => Error::BadAnswer { endpoint: endpoint.to_owned(), expected: "SPARQL results", cause: e.to_string() },
    }
}

fn rdf_error(endpoint: &str, e: RdfParseError) -> Error {
    match e {
        RdfParseError::Io(e) => broken(endpoint, e),
        e => Error::BadAnswer { endpoint: endpoint.to_owned(), expected: "RDF", cause: e.to_string() },
    }
}

/// A read of the answer failed: the server went away (or the connection broke) mid-answer.
fn broken(endpoint: &str, e: std::io::Error) -> Error {
    Error::Unreachable {
        endpoint: endpoint.to_owned(),
        cause: format!("the connection broke while the answer was read: {e}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn body(s: &'static str) -> Body {
        Box::new(s.as_bytes())
    }

    #[test]
    fn json_solutions_stream_with_their_variables() {
        let json = r#"{"head":{"vars":["s","o"]},"results":{"bindings":[
            {"s":{"type":"uri","value":"http://a"},"o":{"type":"literal","value":"1"}},
            {"s":{"type":"uri","value":"http://b"}}]}}"#;
        let Answer::Solutions(s) =
            results("http://h/q", "application/sparql-results+json; charset=utf-8", body(json)).unwrap()
        else {
            panic!("not solutions")
        };
        assert_eq!(s.variables().iter().map(|v| v.as_str()).collect::<Vec<_>>(), ["s", "o"]);
        let rows: Vec<_> = s.collect::<Result<_, _>>().unwrap();
        assert_eq!(rows.len(), 2);
        assert!(rows[1].get("o").is_none());
    }

    #[test]
    fn a_truncated_answer_is_an_error_naming_the_endpoint() {
        let json = r#"{"head":{"vars":["s"]},"results":{"bindings":[{"s":{"type":"uri","value":"http://a"}},"#;
        let Answer::Solutions(s) = results("http://h/q", "application/sparql-results+json", body(json)).unwrap() else {
            panic!("not solutions")
        };
        let items: Vec<_> = s.collect();
        let last = items.last().unwrap().as_ref().unwrap_err();
        assert_eq!(last.endpoint(), "http://h/q");
        assert!(matches!(last, Error::BadAnswer { .. }), "{last:?}");
    }

    #[test]
    fn html_is_not_accepted_as_results_or_rdf() {
        let e = results("http://h/q", "text/html", body("<html/>")).err().unwrap();
        assert!(matches!(e, Error::BadAnswer { expected: "SPARQL results", .. }), "{e:?}");
        let e = triples("http://h/q", "text/html", body("<html/>")).err().unwrap();
        assert!(matches!(e, Error::BadAnswer { expected: "RDF", .. }), "{e:?}");
    }

    #[test]
    fn ntriples_stream_as_triples() {
        let t: Vec<_> =
            triples("e", "application/n-triples", body("<http://a> <http://b> \"c\" .\n<http://a> <http://b> _:x .\n"))
                .unwrap()
                .collect::<Result<_, _>>()
                .unwrap();
        assert_eq!(t.len(), 2);
    }

    /// A reader that hands out one byte per read: every prefix straddles reads.
    struct Trickle(&'static [u8]);

    impl Read for Trickle {
        fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
            match (self.0.split_first(), buf.is_empty()) {
                (Some((b, rest)), false) => {
                    buf[0] = *b;
                    self.0 = rest;
                    Ok(1)
                }
                _ => Ok(0),
            }
        }
    }

    #[test]
    fn virtuosos_blank_node_names_are_read_and_literals_holding_them_kept() {
        use oxrdf::Term;
        // As Virtuoso 7 writes them (JSON and XML); the literals hold the other format's
        // pattern and the unescaped text of their own.
        let json = r#"{ "head": { "link": [], "vars": ["s", "o"] },
  "results": { "distinct": false, "ordered": true, "bindings": [
    { "s": { "type": "bnode", "value": "nodeID://b10003" }	, "o": { "type": "literal", "value": "<bnode>nodeID://b1" }},
    { "s": { "type": "bnode", "value": "nodeID://b10004" }	, "o": { "type": "literal", "value": "\"type\": \"bnode\", \"value\": \"nodeID://b2" }} ] } }"#;
        let xml = r#"<sparql xmlns="http://www.w3.org/2005/sparql-results#"><head><variable name="s"/><variable name="o"/></head>
 <results distinct="false" ordered="true">
  <result><binding name="s"><bnode>nodeID://b10003</bnode></binding><binding name="o"><literal>"type": "bnode", "value": "nodeID://b1</literal></binding></result>
  <result><binding name="s"><bnode>nodeID://b10004</bnode></binding><binding name="o"><literal>&lt;bnode>nodeID://b2</literal></binding></result>
 </results></sparql>"#;
        for (media, text, literals) in [
            (
                "application/sparql-results+json",
                json,
                ["<bnode>nodeID://b1", "\"type\": \"bnode\", \"value\": \"nodeID://b2"],
            ),
            (
                "application/sparql-results+xml",
                xml,
                ["\"type\": \"bnode\", \"value\": \"nodeID://b1", "<bnode>nodeID://b2"],
            ),
        ] {
            for b in [body(text), Box::new(Trickle(text.as_bytes())) as Body] {
                let Answer::Solutions(s) = results("http://h/q", media, b).unwrap() else { panic!("not solutions") };
                let rows: Vec<_> = s.collect::<Result<_, _>>().unwrap();
                assert_eq!(rows.len(), 2, "{media}");
                let subjects: Vec<_> = rows.iter().map(|r| r.get("s").cloned().unwrap()).collect();
                assert!(subjects.iter().all(|s| matches!(s, Term::BlankNode(_))), "{media}: {subjects:?}");
                assert_ne!(subjects[0], subjects[1], "{media}");
                for (r, l) in rows.iter().zip(literals) {
                    let Some(Term::Literal(lit)) = r.get("o") else { panic!("{media}: no literal") };
                    assert_eq!(lit.value(), l, "{media}");
                }
            }
        }
    }
}
