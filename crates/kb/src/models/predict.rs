//! The answers of AM-EvA's `Prediction` individuals: a pure function of the question (read by
//! `graph/question.rs`), the model's spec and its learned models.
//!
//! # The answers
//! - context question: `P am:toAction C`, C the cluster class the learned rules select for the
//!   context (as `select_trajectory/4`); its mean trajectory is C's `howmodels:trajectory-Mean`
//!   literal, already in the store; `P am:withProbability` the selected rule's confidence;
//! - trajectory question: `P am:toAction C`, C the cluster class CLASSIFYTRAJ gives the
//!   trajectory; `P am:toSituation S'` with `S' = <P>_situation` (a fresh blank node when P is
//!   one) carrying, for each observable, the value of the most probable whole context among
//!   C's training instances (Table I's rows; ties: the first row); `P am:withProbability` that
//!   context's share of C's instances (a joint probability, not one per observable). A class
//!   value is the class the training data's values had (`soma:Cup` for SOMA-described data), or
//!   the class of that name in the knowledge base's KnowRob namespace, other values plain
//!   literals, and an unknown value is left out;
//! - no answer (no learnable model, no rule for the context, ...): `P howmodels:predictionError
//!   "why"` and nothing else.
//!
//! # Materialised, not computed on query
//! The answers are triples in the store, so owl_has/3, SPARQL and (after kb_to_rdf_db/0)
//! rdf_db see them like any other. They are written, each prediction in its own named graph
//! (`vocab::prediction_graph`) so that exactly they are replaced:
//! - when a change touches the prediction (see `graph/question.rs`);
//! - whenever its model (re)learns, in the same transaction as the new model (a model that fails
//!   to learn gives its predictions a `predictionError`).
//!
//! New training data make a model stale without relearning it (see `learn.rs`); until its
//! next query (or `action_model_learn/1`) relearns it, the answers are the last learned model's.
//! Answering a prediction is such a query: a change that touches a prediction of a stale model
//! relearns the model first.

use oxigraph::model::{BlankNode, Literal, NamedNode, NamedOrBlankNode, Term, Triple};

use crate::error::{Error, Result};
use crate::graph::{ModelSpec, Question};
use crate::owl::{cluster_class, is_class_name, term_iri, ModelTerms};
use crate::vocab::{actionmodel as am, howmodels, situation_iri};
use howmodels_core::cluster::ClusterModel;
use howmodels_core::gram::{ActionModel, TableRow, UNKNOWN};

/// The answer of a prediction that has none: why.
pub fn error_answer(p: &NamedOrBlankNode, why: &str) -> Vec<Triple> {
    vec![Triple::new(p.clone(), howmodels::PREDICTION_ERROR.into_owned(), Literal::new_simple_literal(why))]
}

/// The answers of prediction `p` to `question` from the learned models of spec `ms` (see the
/// module doc), class values those of `terms`, else in the KnowRob namespace `knowrob`.
pub fn answers(
    p: &NamedOrBlankNode,
    question: &Question,
    ms: &ModelSpec,
    learned: &ActionModel,
    clusters: &ClusterModel,
    knowrob: &str,
    terms: &ModelTerms,
) -> Result<Vec<Triple>> {
    let m = &ms.iri;
    let prob = |x: f64| -> Term { Literal::from(x).into() };
    let mut out = Vec::new();
    match question {
        Question::Context(context) => {
            let sel = learned.select(context)?;
            let Some(k) = sel.cluster else {
                return Err(Error::model(&ms.spec.name, format!("no rule covers the context {context:?}")));
            };
            out.push(Triple::new(p.clone(), am::TO_ACTION.into_owned(), cluster_class(m, k)));
            out.push(Triple::new(p.clone(), am::WITH_PROBABILITY.into_owned(), prob(sel.confidence)));
        }
        Question::Trajectory(seg) => {
            let k = clusters.classify(seg)?;
            out.push(Triple::new(p.clone(), am::TO_ACTION.into_owned(), cluster_class(m, k)));
            // The most probable whole context among the cluster's training instances.
            let total: usize = learned.table.iter().map(|r| r.counts.get(&k).copied().unwrap_or(0)).sum();
            let mut best: Option<(&TableRow, usize)> = None;
            for row in &learned.table {
                let c = row.counts.get(&k).copied().unwrap_or(0);
                if c > best.map_or(0, |b| b.1) {
                    best = Some((row, c));
                }
            }
            let Some((row, count)) = best else {
                return Err(Error::model(&ms.spec.name, format!("cluster {k} has no training instances")));
            };
            let sit: NamedOrBlankNode = match situation_iri(p) {
                Some(n) => n.into(),
                None => BlankNode::default().into(),
            };
            out.push(Triple::new(p.clone(), am::TO_SITUATION.into_owned(), Term::from(sit.clone())));
            for (name, v) in &row.values {
                if v == UNKNOWN {
                    continue;
                }
                let Some(i) = ms.spec.observables.iter().position(|o| o == name) else { continue };
                let value: Term = if let Some(c) = terms.values.get(&(name.clone(), v.clone())) {
                    c.clone().into()
                } else if is_class_name(v) {
                    NamedNode::new_unchecked(term_iri(knowrob, v)).into()
                } else {
                    Literal::new_simple_literal(v).into()
                };
                out.push(Triple::new(sit.clone(), ms.observables[i].clone(), value));
            }
            out.push(Triple::new(p.clone(), am::WITH_PROBABILITY.into_owned(), prob(count as f64 / total as f64)));
        }
    }
    Ok(out)
}
