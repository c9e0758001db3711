//! RDF/XML preprocessing: expansion of internal `<!ENTITY>` declarations.
//!
//! SWI-Prolog's `rdf_save/2` (and many OWL files, KnowRob's included) start with
//! `<!DOCTYPE rdf:RDF [ <!ENTITY owl 'http://www.w3.org/2002/07/owl#'> ... ]>` and then write
//! `rdf:resource="&owl;Class"`. oxigraph's RDF/XML parser rejects the single-quoted entity
//! declarations, so [`expand_doctype`] removes the DOCTYPE and substitutes each declared entity
//! reference `&name;` in the rest of the document. The five predefined XML entities (`&amp;` ...)
//! and character references are left alone; external entities (`SYSTEM` / `PUBLIC`) are refused.

use crate::error::{Error, Result};

/// Longest entity value accepted after expansion (bytes). Entity values may refer to earlier
/// entities; this bound (with [`MAX_EXPANDED_BYTES`]) stops "billion laughs" documents.
pub const MAX_ENTITY_BYTES: usize = 64 << 10;

/// Longest document accepted after entity expansion (bytes).
pub const MAX_EXPANDED_BYTES: usize = 512 << 20;

/// The document with its DOCTYPE removed and its internal entities expanded; unchanged when it
/// has no DOCTYPE. `file` names the input in errors.
pub fn expand_doctype(text: &str, file: &str) -> Result<String> {
    let Some(start) = text.find("<!DOCTYPE") else {
        return Ok(text.to_string());
    };
    let line_of = |pos: usize| text[..pos].matches('\n').count() + 1;
    let err = |pos: usize, msg: String| Error::Format(howmodels_io::Error::parse(file, line_of(pos), msg));
    let bytes = text.as_bytes();
    let mut i = start + "<!DOCTYPE".len();
    let mut entities: Vec<(String, String)> = Vec::new();
    // Skip to the internal subset `[` or the end `>`.
    while i < bytes.len() && bytes[i] != b'[' && bytes[i] != b'>' {
        i += 1;
    }
    if i < bytes.len() && bytes[i] == b'[' {
        i += 1;
        loop {
            while i < bytes.len() && bytes[i].is_ascii_whitespace() {
                i += 1;
            }
            if i >= bytes.len() {
                return Err(err(start, "unterminated DOCTYPE internal subset".into()));
            }
            if bytes[i] == b']' {
                i += 1;
                break;
            }
            if text[i..].starts_with("<!--") {
                let end = text[i..].find("-->").ok_or_else(|| err(i, "unterminated comment in DOCTYPE".into()))?;
                i += end + 3;
                continue;
            }
            if text[i..].starts_with("<!ENTITY") {
                let decl_start = i;
                i += "<!ENTITY".len();
                let rest = &text[i..];
                let name_start = rest.len() - rest.trim_start().len();
                let rest = rest.trim_start();
                if rest.starts_with('%') {
                    return Err(err(decl_start, "parameter entities are not supported".into()));
                }
                let name_len =
                    rest.find(|c: char| c.is_whitespace()).ok_or_else(|| err(decl_start, "malformed ENTITY".into()))?;
                let name = &rest[..name_len];
                let after = rest[name_len..].trim_start();
                let q = after.chars().next().ok_or_else(|| err(decl_start, "malformed ENTITY".into()))?;
                if q != '\'' && q != '"' {
                    return Err(err(
                        decl_start,
                        format!("entity {name}: only internal entities with a quoted value are supported"),
                    ));
                }
                let val_end =
                    after[1..].find(q).ok_or_else(|| err(decl_start, format!("entity {name}: unterminated value")))?;
                let value = &after[1..1 + val_end];
                let consumed = (text.len() - i) - after.len() + val_end + 2; // from i to after the closing quote
                let _ = name_start;
                i += consumed;
                let close =
                    text[i..].find('>').ok_or_else(|| err(decl_start, format!("entity {name}: missing '>'")))?;
                if !text[i..i + close].trim().is_empty() {
                    return Err(err(decl_start, format!("entity {name}: unexpected text after the value")));
                }
                i += close + 1;
                // Values may refer to earlier entities.
                let value = substitute(value, &entities, MAX_ENTITY_BYTES).ok_or_else(|| {
                    err(decl_start, format!("entity {name}: expands to more than {MAX_ENTITY_BYTES} bytes"))
                })?;
                entities.push((name.to_string(), value));
                continue;
            }
            if text[i..].starts_with("<!") || text[i..].starts_with("<?") {
                // ATTLIST / ELEMENT / processing instruction: skip it.
                let end = text[i..].find('>').ok_or_else(|| err(i, "unterminated declaration in DOCTYPE".into()))?;
                i += end + 1;
                continue;
            }
            return Err(err(i, "unexpected text in DOCTYPE internal subset".into()));
        }
    }
    while i < bytes.len() && bytes[i].is_ascii_whitespace() {
        i += 1;
    }
    if i >= bytes.len() || bytes[i] != b'>' {
        return Err(err(start, "DOCTYPE not closed by '>'".into()));
    }
    let body = substitute(&text[i + 1..], &entities, MAX_EXPANDED_BYTES)
        .ok_or_else(|| err(start, format!("the document expands to more than {MAX_EXPANDED_BYTES} bytes")))?;
    Ok(format!("{}{}", &text[..start], body))
}

/// `text` with the entity references replaced; `None` when the result would exceed `limit` bytes.
fn substitute(text: &str, entities: &[(String, String)], limit: usize) -> Option<String> {
    if entities.is_empty() || !text.contains('&') {
        return Some(text.to_string());
    }
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(p) = rest.find('&') {
        out.push_str(&rest[..p]);
        let tail = &rest[p + 1..];
        let hit = tail.find(';').and_then(|e| {
            let name = &tail[..e];
            entities.iter().rev().find(|(n, _)| n == name).map(|(_, v)| (e, v))
        });
        match hit {
            Some((e, v)) => {
                if out.len() + v.len() > limit {
                    return None;
                }
                out.push_str(v);
                rest = &tail[e + 1..];
            }
            None => {
                out.push('&');
                rest = tail;
            }
        }
    }
    out.push_str(rest);
    (out.len() <= limit).then_some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn expands_single_quoted_entities() {
        let doc = "<?xml version='1.0'?>\n<!DOCTYPE rdf:RDF [\n    <!ENTITY owl 'http://www.w3.org/2002/07/owl#'>\n    <!ENTITY x \"&owl;X\">\n]>\n<rdf:RDF a=\"&owl;Class\" b=\"&x;\" c=\"&amp;\"/>";
        let out = expand_doctype(doc, "t.rdf").unwrap();
        assert!(!out.contains("DOCTYPE"));
        assert!(out.contains("a=\"http://www.w3.org/2002/07/owl#Class\""));
        assert!(out.contains("b=\"http://www.w3.org/2002/07/owl#X\""));
        assert!(out.contains("c=\"&amp;\""));
    }

    #[test]
    fn refuses_exponential_entities() {
        let mut doc = String::from("<!DOCTYPE r [ <!ENTITY l0 'lollollollol'>");
        for i in 1..10 {
            doc += &format!(" <!ENTITY l{i} '{}'>", format!("&l{};", i - 1).repeat(10));
        }
        doc += " ]><r>&l9;</r>";
        let e = expand_doctype(&doc, "t.rdf").unwrap_err().to_string();
        assert!(e.contains("t.rdf:1: entity l4: expands to more than 65536 bytes"), "{e}");
    }

    #[test]
    fn refuses_external_entities() {
        let doc = "<!DOCTYPE r [ <!ENTITY e SYSTEM \"file:///etc/passwd\"> ]><r>&e;</r>";
        assert!(expand_doctype(doc, "t.rdf").is_err());
    }
}
