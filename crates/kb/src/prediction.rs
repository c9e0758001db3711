//! Asking a model through the knowledge base, as AM-EvA did: `Prediction` individuals
//! (vocabulary `http://ias.cs.tum.edu/kb/actionmodel.owl#`).
//!
//! # The question
//! `P a am:Prediction ; am:byActionmodel M` and one of
//! - `am:forSituation S`, S a node carrying observable values of M (`S knowrob:objectActedOn
//!   cup_3`, or a class `knowrob:Cup` as the value): the **context question**;
//! - `am:forAction A`, an action individual: with a `howmodels:trajectory` literal it is the
//!   **trajectory question** (an observed human); without one, its observable values make it a
//!   context question.
//!
//! Values are read as training data are ([`Kb::context_of`], both KnowRob namespaces).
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
//!   value is the class in the knowledge base's KnowRob namespace, other values plain literals,
//!   and an unknown value is left out;
//! - no answer (no learnable model, no rule for the context, ...): `P howmodels:predictionError
//!   "why"` and nothing else.
//!
//! # Materialised, not computed on query
//! The answers are triples in the store, so owl_has/3, SPARQL and (after kb_to_rdf_db/0)
//! rdf_db see them like any other. They are written, each prediction in its own named graph
//! ([`prediction_graph`]) so that exactly they are replaced:
//! - when a change touches the prediction: an assert or retract whose subject is P (or that types
//!   it `am:Prediction`), its `forAction` / `forSituation` node, or an individual that node
//!   points to (the `cup_3` of `objectActedOn cup_3`);
//! - whenever its model (re)learns, in the same transaction as the new model (a model that fails
//!   to learn gives its predictions a `predictionError`).
//!
//! New training data make a model stale without relearning it (see [`super::model`]); until its
//! next query (or `action_model_learn/1`) relearns it, the answers are the last learned model's.
//! Answering a prediction is such a query: a change that touches a prediction of a stale model
//! relearns the model first.

use std::collections::BTreeMap;

use oxigraph::model::{BlankNode, Literal, NamedNode, NamedNodeRef, NamedOrBlankNode, Term, Triple};

use super::model::graph_name;
use super::owl::cluster_class as cluster_iri;
use super::owl::{is_class_name, term_iri};
use super::spec::ModelSpec;
use super::store::Kb;
use super::vocab::{actionmodel as am, howmodels, rdf, PREDICTION_GRAPH_PREFIX};
use crate::error::{Error, Result};
use howmodels_core::cluster::ClusterModel;
use howmodels_core::gram::ActionModel;
use howmodels_core::gram::UNKNOWN;

fn nn(s: &str) -> NamedNode {
    NamedNode::new_unchecked(s)
}

fn node_text(p: &NamedOrBlankNode) -> String {
    match p {
        NamedOrBlankNode::NamedNode(n) => n.as_str().to_string(),
        NamedOrBlankNode::BlankNode(b) => format!("_:{}", b.as_str()),
    }
}

fn as_term(p: &NamedOrBlankNode) -> Term {
    match p {
        NamedOrBlankNode::NamedNode(n) => n.clone().into(),
        NamedOrBlankNode::BlankNode(b) => b.clone().into(),
    }
}

fn as_node(t: &Term) -> Option<NamedOrBlankNode> {
    match t {
        Term::NamedNode(n) => Some(n.clone().into()),
        Term::BlankNode(b) => Some(b.clone().into()),
        _ => None,
    }
}

/// The named graph holding the answers written for prediction `p`.
pub fn prediction_graph(p: &NamedOrBlankNode) -> NamedNode {
    graph_name(PREDICTION_GRAPH_PREFIX, &node_text(p))
}

/// The answer properties (what a recomputation replaces).
const ANSWERS: [NamedNodeRef<'static>; 4] =
    [am::TO_ACTION, am::TO_SITUATION, am::WITH_PROBABILITY, howmodels::PREDICTION_ERROR];

/// The answer of a prediction that has none: why.
pub fn error_answer(p: &NamedOrBlankNode, why: &str) -> Vec<Triple> {
    vec![Triple::new(p.clone(), howmodels::PREDICTION_ERROR.into_owned(), Literal::new_simple_literal(why))]
}

/// The named situation node of a named prediction (`<P>_situation`).
fn situation_iri(p: &NamedOrBlankNode) -> Option<NamedNode> {
    match p {
        NamedOrBlankNode::NamedNode(n) => NamedNode::new(format!("{}_situation", n.as_str())).ok(),
        NamedOrBlankNode::BlankNode(_) => None,
    }
}

/// What a prediction asks.
enum Question {
    Context(NamedOrBlankNode),
    Trajectory(NamedOrBlankNode),
}

impl Kb {
    fn is_prediction(&self, s: &NamedOrBlankNode) -> Result<bool> {
        Ok(!self.triples(Some(s), Some(&rdf::TYPE.into_owned()), Some(&am::PREDICTION.into_owned().into()))?.is_empty())
    }

    /// Every individual typed `am:Prediction`.
    pub fn predictions(&self) -> Result<Vec<NamedOrBlankNode>> {
        let mut v = self.subjects(rdf::TYPE, &am::PREDICTION.into_owned().into())?;
        v.sort_by_key(node_text);
        v.dedup();
        Ok(v)
    }

    /// The predictions asking model `m`.
    pub(crate) fn predictions_of(&self, m: &NamedNode) -> Result<Vec<NamedOrBlankNode>> {
        let mut out = Vec::new();
        for p in self.predictions()? {
            if self.objects(&p, am::BY_ACTIONMODEL)?.contains(&m.clone().into()) {
                out.push(p);
            }
        }
        Ok(out)
    }

    /// The nodes a prediction's question reads: its `forAction` / `forSituation` objects.
    fn question_nodes(&self, p: &NamedOrBlankNode) -> Result<Vec<NamedOrBlankNode>> {
        let mut v = Vec::new();
        for prop in [am::FOR_ACTION, am::FOR_SITUATION] {
            v.extend(self.objects(p, prop)?.iter().filter_map(as_node));
        }
        Ok(v)
    }

    /// The predictions a changed triple touches (see the module doc).
    pub(crate) fn touched_predictions(&self, t: &Triple) -> Result<Vec<NamedOrBlankNode>> {
        let s = &t.subject;
        let mut out = Vec::new();
        if t.predicate.as_str() == rdf::TYPE && t.object == Term::from(am::PREDICTION.into_owned()) {
            out.push(s.clone());
        }
        for p in self.predictions()? {
            if &p == s || out.contains(&p) {
                if !out.contains(&p) {
                    out.push(p);
                }
                continue;
            }
            let nodes = self.question_nodes(&p)?;
            let mut hit = nodes.contains(s);
            for n in &nodes {
                if hit {
                    break;
                }
                hit = self.triples(Some(n), None, None)?.iter().any(|x| as_node(&x.object).as_ref() == Some(s));
            }
            if hit {
                out.push(p);
            }
        }
        Ok(out)
    }

    /// The model a prediction asks and its question, or why it has none yet.
    fn question(&self, p: &NamedOrBlankNode) -> Result<std::result::Result<(NamedNode, Question), String>> {
        if !self.is_prediction(p)? {
            return Ok(Err("not an am:Prediction".into()));
        }
        let mut models: Vec<NamedNode> = self
            .objects(p, am::BY_ACTIONMODEL)?
            .into_iter()
            .filter_map(|t| if let Term::NamedNode(n) = t { Some(n) } else { None })
            .collect();
        models.sort();
        let Some(m) = models.into_iter().next() else { return Ok(Err("no am:byActionmodel".into())) };
        let first = |prop: NamedNodeRef<'_>| -> Result<Option<NamedOrBlankNode>> {
            let mut v: Vec<NamedOrBlankNode> = self.objects(p, prop)?.iter().filter_map(as_node).collect();
            v.sort_by_key(node_text);
            Ok(v.into_iter().next())
        };
        if let Some(a) = first(am::FOR_ACTION)? {
            let has_trajectory = !self.objects(&a, howmodels::TRAJECTORY)?.is_empty();
            return Ok(Ok((m, if has_trajectory { Question::Trajectory(a) } else { Question::Context(a) })));
        }
        if let Some(s) = first(am::FOR_SITUATION)? {
            return Ok(Ok((m, Question::Context(s))));
        }
        Ok(Err("neither am:forAction nor am:forSituation".into()))
    }

    /// The answers of prediction `p` from a learned model of spec `ms` (see the module doc).
    pub(crate) fn prediction_answers(
        &self,
        p: &NamedOrBlankNode,
        ms: &ModelSpec,
        learned: &ActionModel,
        clusters: &ClusterModel,
    ) -> Result<Vec<Triple>> {
        let question = match self.question(p)? {
            Ok((_, q)) => q,
            Err(why) => return Err(Error::model(node_text(p), why)),
        };
        let m = &ms.iri;
        let prob = |x: f64| -> Term { Literal::from(x).into() };
        let mut out = Vec::new();
        match question {
            Question::Context(x) => {
                let context: BTreeMap<String, String> = self.context_of(&x, ms)?;
                let sel = learned.select(&context)?;
                let Some(k) = sel.cluster else {
                    return Err(Error::model(&ms.spec.name, format!("no rule covers the context {context:?}")));
                };
                out.push(Triple::new(p.clone(), am::TO_ACTION.into_owned(), cluster_iri(m, k)));
                out.push(Triple::new(p.clone(), am::WITH_PROBABILITY.into_owned(), prob(sel.confidence)));
            }
            Question::Trajectory(x) => {
                let seg =
                    self.segment_of(&x, None)?.ok_or_else(|| Error::model(node_text(&x), "no howmodels:trajectory"))?;
                let k = clusters.classify(&seg)?;
                out.push(Triple::new(p.clone(), am::TO_ACTION.into_owned(), cluster_iri(m, k)));
                // The most probable whole context among the cluster's training instances.
                let total: usize = learned.table.iter().map(|r| r.counts.get(&k).copied().unwrap_or(0)).sum();
                let mut best: Option<(&howmodels_core::gram::TableRow, usize)> = None;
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
                out.push(Triple::new(p.clone(), am::TO_SITUATION.into_owned(), as_term(&sit)));
                let kr = self.names().knowrob();
                for (name, v) in &row.values {
                    if v == UNKNOWN {
                        continue;
                    }
                    let Some(i) = ms.spec.observables.iter().position(|o| o == name) else { continue };
                    let value: Term = if is_class_name(v) {
                        nn(&term_iri(kr, v)).into()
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

    /// Answers written outside the prediction's graph that a recomputation must remove too (a
    /// knowledge base saved and loaded again keeps the answers as plain triples): `p`'s answer
    /// triples and its named situation node's triples.
    pub(crate) fn old_answers(&self, p: &NamedOrBlankNode) -> Result<Vec<Triple>> {
        let mut v = Vec::new();
        for a in ANSWERS {
            v.extend(self.triples(Some(p), Some(&a.into_owned()), None)?);
        }
        if let Some(s) = situation_iri(p) {
            v.extend(self.triples(Some(&s.into()), None, None)?);
        }
        Ok(v)
    }

    /// Recomputes and writes the answers of `p` now, learning its model first when it is stale
    /// or not learned; a prediction that is incomplete or no prediction any more loses its
    /// answers. A failure to answer is written as `howmodels:predictionError` (and returned).
    pub fn update_prediction(&self, p: &NamedOrBlankNode) -> Result<()> {
        let answers = match self.question(p)? {
            Err(_) => Ok(Vec::new()),
            Ok((m, _)) => match self.model_spec(&m)? {
                Err(missing) => {
                    Err(Error::model(m.as_str(), format!("incomplete action model, missing {}", missing.join(", "))))
                }
                Ok(ms) => {
                    self.ensure_learned(&m).and_then(|lm| self.prediction_answers(p, &ms, &lm.learned, &lm.clusters))
                }
            },
        };
        let stale = self.old_answers(p)?;
        match answers {
            Ok(a) => self.replace_graphs(&[(prediction_graph(p), a)], &stale),
            Err(e) => {
                self.replace_graphs(&[(prediction_graph(p), error_answer(p, &e.to_string()))], &stale)?;
                Err(e)
            }
        }
    }

    /// Replaces the answers of every prediction of `m` by `why` (its learning failed).
    pub(crate) fn fail_predictions(&self, m: &NamedNode, why: &str) -> Result<()> {
        let mut parts = Vec::new();
        let mut stale = Vec::new();
        for p in self.predictions_of(m)? {
            stale.extend(self.old_answers(&p)?);
            parts.push((prediction_graph(&p), error_answer(&p, why)));
        }
        if parts.is_empty() {
            return Ok(());
        }
        self.replace_graphs(&parts, &stale)
    }
}
