//! Values of observables read back (see `actions.rs` for how segments write them): the value
//! of an observable is the local name of the most specific `rdf:type` of the object individual
//! (types in the rdf, rdfs and owl namespaces do not count), or the object's own local name when
//! it has no such type (a class used directly), or a literal's text. The same reading turns a
//! context of `select` into values, so a context may name classes (`'Cup'`) or individuals
//! (`cup_3`).

use oxigraph::model::{NamedNode, NamedOrBlankNode, Term};

use super::read::{as_node, Graph};
use crate::error::Result;
use crate::names::{local_name, term_local};
use crate::vocab::{owl, rdf, rdfs};

fn nn(s: &str) -> NamedNode {
    NamedNode::new_unchecked(s)
}

/// Types that say what kind of RDF resource something is (`owl:Class`, `owl:NamedIndividual`,
/// `rdfs:Class`, ...), not which class of things it belongs to: the rdf, rdfs and owl namespaces.
fn is_meta(iri: &str) -> bool {
    iri.starts_with(owl::NS) || iri.starts_with(rdfs::NS) || iri.starts_with(rdf::NS)
}

impl Graph<'_> {
    /// The value of an observable object (see the module doc). A class used as the value (typed
    /// only `owl:Class` and the like, e.g. `knowrob:Cup` once knowrob.owl is loaded) is its own
    /// local name, as is an individual without a type.
    pub fn value_of(&self, o: &Term) -> Result<String> {
        Ok(match self.value_class_of(o)? {
            Some(c) => local_name(c.as_str()).to_string(),
            None => term_local(o),
        })
    }

    /// The class whose local name [`Graph::value_of`] gives: the most specific type of the
    /// object individual, or the object itself when it is a named node without such a type (a
    /// class used as the value); `None` for a literal or an untyped blank node.
    pub fn value_class_of(&self, o: &Term) -> Result<Option<NamedNode>> {
        let Some(s) = as_node(o) else { return Ok(None) };
        let mut types: Vec<String> = self
            .objects(&s, rdf::TYPE)?
            .into_iter()
            .filter_map(|t| match t {
                Term::NamedNode(n) if !is_meta(n.as_str()) => Some(n.into_string()),
                _ => None,
            })
            .collect();
        types.sort();
        if types.is_empty() {
            return Ok(match o {
                Term::NamedNode(n) => Some(n.clone()),
                _ => None,
            });
        }
        // Most specific: a type that is no (direct) superclass of another of the types.
        let sub_class_of = rdfs::SUB_CLASS_OF.into_owned();
        let specific = types
            .iter()
            .find(|t| {
                !types.iter().any(|u| {
                    u != *t
                        && self
                            .any(Some(&NamedOrBlankNode::from(nn(u))), Some(&sub_class_of), Some(&nn(t).into()))
                            .unwrap_or(false)
                })
            })
            .unwrap_or(&types[0]);
        Ok(Some(nn(specific)))
    }
}
