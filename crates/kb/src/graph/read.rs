//! [`Graph`]: the knowledge base's triples read as RDF, over a [`Storage`] whatever its backend,
//! with the name resolution ([`Names`]) of the knowledge base. The other files of this layer
//! read specs, training sets, values and predictions through it.

use oxigraph::model::{NamedNode, NamedNodeRef, NamedOrBlankNode, Term, Triple};

use crate::error::Result;
use crate::names::Names;
use crate::storage::{Storage, Triples};

/// Reads of the knowledge base's default graph.
#[derive(Clone, Copy)]
pub struct Graph<'a> {
    storage: &'a Storage,
    names: Names,
}

impl<'a> Graph<'a> {
    /// The graph of `storage`, names resolved with `names`.
    pub fn new(storage: &'a Storage, names: Names) -> Graph<'a> {
        Graph { storage, names }
    }

    /// The storage read.
    pub fn storage(&self) -> &'a Storage {
        self.storage
    }

    /// The name resolution (its KnowRob namespace).
    pub fn names(&self) -> Names {
        self.names
    }

    /// The triples matching a pattern (`None` = any), one at a time.
    pub fn pattern(&self, s: Option<&NamedOrBlankNode>, p: Option<&NamedNode>, o: Option<&Term>) -> Triples {
        self.storage.pattern(s, p, o)
    }

    /// The triples matching a pattern, in store order.
    pub fn triples(
        &self,
        s: Option<&NamedOrBlankNode>,
        p: Option<&NamedNode>,
        o: Option<&Term>,
    ) -> Result<Vec<Triple>> {
        self.pattern(s, p, o).collect()
    }

    /// True when some triple matches the pattern (reads one answer).
    pub fn any(&self, s: Option<&NamedOrBlankNode>, p: Option<&NamedNode>, o: Option<&Term>) -> Result<bool> {
        Ok(self.pattern(s, p, o).next().transpose()?.is_some())
    }

    /// True when the graph holds `t`.
    pub fn contains(&self, t: &Triple) -> Result<bool> {
        self.storage.contains(t)
    }

    /// Objects of `(s, p, ?)`.
    pub fn objects(&self, s: &NamedOrBlankNode, p: NamedNodeRef<'_>) -> Result<Vec<Term>> {
        Ok(self.triples(Some(s), Some(&p.into_owned()), None)?.into_iter().map(|t| t.object).collect())
    }

    /// Subjects of `(?, p, o)`.
    pub fn subjects(&self, p: NamedNodeRef<'_>, o: &Term) -> Result<Vec<NamedOrBlankNode>> {
        Ok(self.triples(None, Some(&p.into_owned()), Some(o))?.into_iter().map(|t| t.subject).collect())
    }
}

/// A term that is a node, as a node.
pub fn as_node(t: &Term) -> Option<NamedOrBlankNode> {
    match t {
        Term::NamedNode(n) => Some(n.clone().into()),
        Term::BlankNode(b) => Some(b.clone().into()),
        _ => None,
    }
}
