//! SPARQL text of the knowledge base: parsed here, once, with the knowledge base's prefixes
//! predeclared, for every backend (the same syntax errors whatever the store, and a server is
//! sent only what parsed). A syntax error is [`Error::Syntax`] with its line, column and
//! character offset in the text as given; a query given where an update is expected, or the
//! other way round, is [`Error::QueryForm`].

use spargebra::SparqlParser;

use super::backend::{Query, Update};
use crate::error::{Error, Result};
use crate::names::Names;

/// A parser with the prefixes of `names` declared, and the same declarations as text.
fn parser(names: Names) -> Result<(SparqlParser, String)> {
    let mut parser = SparqlParser::new();
    let mut prologue = String::new();
    for (p, ns) in names.prefixes() {
        parser = parser.with_prefix(p, ns).map_err(|e| Error::store("prefix", e))?;
        prologue += &format!("PREFIX {p}: <{ns}>\n");
    }
    Ok((parser, prologue))
}

/// A SELECT or ASK query. An update is refused naming `kb_sparql_update`, a CONSTRUCT or
/// DESCRIBE query as not supported.
pub(crate) fn query(text: &str, names: Names) -> Result<Query> {
    let (p, prologue) = parser(names)?;
    match p.parse_query(text) {
        Ok(spargebra::Query::Construct { .. } | spargebra::Query::Describe { .. }) => {
            Err(Error::QueryForm { form: "CONSTRUCT or DESCRIBE", expected: "sparql_query" })
        }
        Ok(parsed) => Ok(Query { parsed, text: format!("{prologue}{text}") }),
        Err(e) => {
            let (p, _) = parser(names)?;
            match p.parse_update(text) {
                Ok(_) => Err(Error::QueryForm { form: "update", expected: "sparql_query" }),
                Err(u) => Err(furthest(syntax(text, &e.to_string()), syntax(text, &u.to_string()))),
            }
        }
    }
}

/// A SPARQL 1.1 Update. A query is refused naming `kb_sparql`.
pub(crate) fn update(text: &str, names: Names) -> Result<Update> {
    let (p, _) = parser(names)?;
    match p.parse_update(text) {
        Ok(parsed) => Ok(Update { parsed }),
        Err(e) => {
            let (p, _) = parser(names)?;
            match p.parse_query(text) {
                Ok(_) => Err(Error::QueryForm { form: "query", expected: "sparql_update" }),
                Err(q) => Err(furthest(syntax(text, &e.to_string()), syntax(text, &q.to_string()))),
            }
        }
    }
}

/// Of the errors of the two parses (as a query, as an update), the one further into the text:
/// the parse that got further read the form the text was meant to be (`INSERT DATA {` given
/// to `kb_sparql` is an update's syntax error, not a query's at its first word); the first on
/// a tie.
fn furthest(first: Error, second: Error) -> Error {
    let at = |e: &Error| if let Error::Syntax { offset, .. } = e { *offset } else { 0 };
    if at(&second) > at(&first) {
        second
    } else {
        first
    }
}

/// The syntax error of spargebra's message (`error at LINE:COLUMN: expected ...`), its position
/// located in `text`; a message without a position (a blank node shared by two blocks) is at
/// the start.
fn syntax(text: &str, message: &str) -> Error {
    let located = message.strip_prefix("error at ").and_then(|rest| {
        let (pos, what) = rest.split_once(": ")?;
        let (line, column) = pos.split_once(':')?;
        Some((line.parse::<usize>().ok()?, column.parse::<usize>().ok()?, what))
    });
    let (line, column, what) = located.unwrap_or((1, 1, message));
    Error::Syntax {
        language: "sparql",
        message: what.to_string(),
        line,
        column,
        offset: char_offset(text, line, column),
    }
}

/// The character offset (0-based) of `line`:`column` (1-based; the column counts characters).
fn char_offset(text: &str, line: usize, column: usize) -> usize {
    let mut offset = 0;
    for (i, l) in text.split_inclusive('\n').enumerate() {
        if i + 1 == line {
            return offset + (column - 1).min(l.chars().count());
        }
        offset += l.chars().count();
    }
    text.chars().count()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_syntax_error_is_located_in_the_text_as_given() {
        let text = "SELECT ?s\nWHERE { ?s ?p ?o }\nLIMT 3";
        match query(text, Names::default()).err().unwrap() {
            Error::Syntax { language, line, column, offset, message } => {
                assert_eq!(language, "sparql");
                // on the third line, where spargebra's parser gave up (the position is its)
                assert_eq!(line, 3, "{message}");
                assert_eq!(offset, "SELECT ?s\nWHERE { ?s ?p ?o }\n".len() + column - 1);
                assert!(message.contains("expected"), "{message}");
            }
            other => panic!("{other:?}"),
        }
        assert_eq!(char_offset("ab\ncd", 2, 2), 4);
        assert_eq!(char_offset("é\nx", 2, 1), 2, "characters, not bytes");
    }

    #[test]
    fn a_syntax_error_is_the_one_of_the_form_the_text_was_meant_to_be() {
        // An update given to `query`: its error is where the update goes wrong, not at the
        // first word (where a query would start).
        let errors = [
            ("update to query", query("INSERT DATA { <http://a> <http://b> }", Names::default()).err()),
            ("query to update", update("SELECT ?s WHERE { ?s ?p ?o } LIMT 3", Names::default()).err()),
        ];
        for (what, e) in errors {
            match e {
                Some(Error::Syntax { offset, .. }) => assert!(offset > 20, "{what}: at {offset}"),
                other => panic!("{what}: {other:?}"),
            }
        }
    }

    #[test]
    fn an_update_is_no_query_and_a_query_no_update() {
        let ins = "INSERT DATA { <http://a> <http://b> <http://c> }";
        assert!(matches!(query(ins, Names::default()), Err(Error::QueryForm { form: "update", .. })));
        assert!(update(ins, Names::default()).is_ok());
        let sel = "SELECT * WHERE { ?s ?p ?o }";
        assert!(matches!(update(sel, Names::default()), Err(Error::QueryForm { form: "query", .. })));
        let construct = "CONSTRUCT { ?s ?p ?o } WHERE { ?s ?p ?o }";
        assert!(matches!(
            query(construct, Names::default()),
            Err(Error::QueryForm { form: "CONSTRUCT or DESCRIBE", .. })
        ));
        // the prefixes are declared: knowrob: parses
        assert!(query("SELECT ?a WHERE { ?a a knowrob:Cup }", Names::default()).is_ok());
    }
}
