//! Name and IRI resolution (`kb::names`) on arbitrary text: errors, never panics; what resolves
//! is a valid IRI that contains no character that could end it in N-Triples or SPARQL.
#![no_main]
use howmodels::kb::names::{local_name, resolve_name, resolve_object, short};
use howmodels::kb::Arg;
use libfuzzer_sys::fuzz_target;
use oxigraph::model::NamedOrBlankNode;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    if let Ok(NamedOrBlankNode::NamedNode(n)) = resolve_name(text) {
        assert!(!n.as_str().contains(['<', '>', '"', ' ', '\n', '{', '}']), "{n}");
        let _ = short(n.as_str());
    }
    let (a, b) = text.split_at(text.char_indices().nth(text.chars().count() / 2).map_or(0, |(i, _)| i));
    let _ = resolve_object(&Arg::Prefixed(a.to_string(), b.to_string()));
    let _ = resolve_object(&Arg::Typed(a.to_string(), Box::new(Arg::Atom(b.to_string()))));
    let _ = resolve_object(&Arg::Lang(a.to_string(), b.to_string()));
    let _ = resolve_object(&Arg::Str(text.to_string()));
    let _ = local_name(text);
    let _ = short(text);
});
