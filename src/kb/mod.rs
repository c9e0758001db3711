//! The RDF knowledge base (oxigraph): vocabularies, the store, actions and learned models as
//! triples. Knows the core's types, not Prolog.

pub mod vocab;
pub mod owl;
