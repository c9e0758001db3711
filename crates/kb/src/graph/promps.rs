//! The movement primitives of a learned model read back from its cluster classes: the
//! `hm:movementPrimitive` literal on each (written by [`crate::owl`]), so that a model a store
//! kept, or a saved knowledge base loaded again, has its primitives (docs/promp.md).

use oxigraph::model::{NamedNode, NamedOrBlankNode, Term};

use super::read::Graph;
use crate::error::Result;
use crate::owl::{cluster_class, parse_promp, MOVEMENT_PRIMITIVE};
use howmodels_core::promp::Promp;

impl Graph<'_> {
    /// The primitives of clusters `1..=n_clusters` of model `m`, in cluster order, read from the
    /// `hm:movementPrimitive` literal of each cluster class (the first, when a class has
    /// several). `None` when some class has none (a model learned without primitives, or
    /// stored before they were written to OWL); a literal that does not read back is an error
    /// naming its class.
    pub fn cluster_promps(&self, m: &NamedNode, n_clusters: usize) -> Result<Option<Vec<Promp>>> {
        let mut out = Vec::with_capacity(n_clusters);
        for k in 1..=n_clusters {
            let class = cluster_class(m, k);
            let s: NamedOrBlankNode = class.clone().into();
            let lit = self.objects(&s, MOVEMENT_PRIMITIVE)?.into_iter().find_map(|o| match o {
                Term::Literal(l) => Some(l),
                _ => None,
            });
            let Some(l) = lit else { return Ok(None) };
            out.push(parse_promp(l.value(), class.as_str())?);
        }
        Ok(Some(out))
    }
}
