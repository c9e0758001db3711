//! The RDF knowledge base (oxigraph). Filled in by the knowledge-base work.
