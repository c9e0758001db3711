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
    parser: ReaderSolutionsParser<Body>,
    failed: bool,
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
        if self.failed {
            return None;
        }
        let item = self.parser.next()?;
        if item.is_err() {
            self.failed = true;
        }
        Some(item.map_err(|e| results_error(&self.endpoint, e)))
    }
}

/// Triples parsed one at a time from an RDF answer as it arrives.
pub struct Triples {
    endpoint: String,
    parser: ReaderQuadParser<Body>,
    failed: bool,
}

impl Iterator for Triples {
    type Item = Result<Triple, Error>;

    fn next(&mut self) -> Option<Self::Item> {
        if self.failed {
            return None;
        }
        let item = self.parser.next()?;
        if item.is_err() {
            self.failed = true;
        }
        Some(item.map(Triple::from).map_err(|e| rdf_error(&self.endpoint, e)))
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
    match QueryResultsParser::from_format(format).for_reader(body) {
        Ok(ReaderQueryResultsParserOutput::Boolean(b)) => Ok(Answer::Boolean(b)),
        Ok(ReaderQueryResultsParserOutput::Solutions(parser)) => Ok(Answer::Solutions(Solutions {
            endpoint: endpoint.to_owned(),
            variables: parser.variables().into(),
            parser,
            failed: false,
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
    Ok(Triples { endpoint: endpoint.to_owned(), parser, failed: false })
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
}
