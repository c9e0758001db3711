//! AM-EvA's `Prediction` individuals read from the graph (vocabulary
//! `http://ias.cs.tum.edu/kb/actionmodel.owl#`): which model a prediction asks, its question, and
//! which predictions a change touches. The answers are computed by `models/predict.rs` and
//! written by the models layer; the module doc there says what they are.
//!
//! # The question
//! `P a am:Prediction ; am:byActionmodel M` and one of
//! - `am:forSituation S`, S a node carrying observable values of M (`S knowrob:objectActedOn
//!   cup_3`, or a class `knowrob:Cup` as the value): the **context question**;
//! - `am:forAction A`, an action individual: with a `howmodels:trajectory` literal it is the
//!   **trajectory question** (an observed human); without one, its observable values make it a
//!   context question.
//!
//! Values are read as training data are (`Graph::context_of`, both KnowRob namespaces).
//!
//! # What touches a prediction
//! An assert or retract whose subject is P (or that types it `am:Prediction`), its `forAction` /
//! `forSituation` node, or an individual that node points to (the `cup_3` of `objectActedOn
//! cup_3`): [`Graph::touched_predictions`] for one triple (`Graph::touched_predictions_of` for a
//! batch), [`Graph::prediction_view`] for a
//! change whose triples are not known one by one (a SPARQL Update).

use std::collections::{BTreeMap, BTreeSet};

use oxigraph::model::{NamedNode, NamedNodeRef, NamedOrBlankNode, Term, Triple};

use super::read::{as_node, Graph};
use super::spec::ModelSpec;
use crate::error::{Error, Result};
use crate::vocab::{actionmodel as am, howmodels, node_text, rdf, situation_iri, PREDICTION_ANSWERS};
use howmodels_core::trajectory::Segment;

/// Where a prediction's question is.
#[derive(Clone, Debug, PartialEq)]
pub enum QuestionNode {
    /// A node carrying observable values.
    Context(NamedOrBlankNode),
    /// An action individual with a trajectory.
    Trajectory(NamedOrBlankNode),
}

/// A prediction's question, read for a model's spec: what the models answer.
#[derive(Clone, Debug, PartialEq)]
pub enum Question {
    /// Observable local name -> value local name (`UNKNOWN` when the node has none).
    Context(BTreeMap<String, String>),
    /// An observed trajectory.
    Trajectory(Segment),
}

impl Graph<'_> {
    /// True when `s` is typed `am:Prediction`.
    pub fn is_prediction(&self, s: &NamedOrBlankNode) -> Result<bool> {
        self.contains(&Triple::new(s.clone(), rdf::TYPE.into_owned(), am::PREDICTION.into_owned()))
    }

    /// Every individual typed `am:Prediction`.
    pub fn predictions(&self) -> Result<Vec<NamedOrBlankNode>> {
        let mut v = self.subjects(rdf::TYPE, &am::PREDICTION.into_owned().into())?;
        v.sort_by_key(node_text);
        v.dedup();
        Ok(v)
    }

    /// The predictions asking model `m`.
    pub fn predictions_of(&self, m: &NamedNode) -> Result<Vec<NamedOrBlankNode>> {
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
    pub fn touched_predictions(&self, t: &Triple) -> Result<Vec<NamedOrBlankNode>> {
        self.touched_predictions_of(std::slice::from_ref(t))
    }

    /// The predictions any of the changed triples `ts` touches, each once, in the order of the
    /// predictions (newly typed ones first): one pass over the predictions for the whole batch
    /// (`owl_assert_all/1` of many questions reads each prediction's question once, not once
    /// per triple).
    pub fn touched_predictions_of(&self, ts: &[Triple]) -> Result<Vec<NamedOrBlankNode>> {
        let subjects: std::collections::HashSet<&NamedOrBlankNode> = ts.iter().map(|t| &t.subject).collect();
        let mut out: Vec<NamedOrBlankNode> = Vec::new();
        for t in ts {
            if t.predicate.as_str() == rdf::TYPE
                && t.object == Term::from(am::PREDICTION.into_owned())
                && !out.contains(&t.subject)
            {
                out.push(t.subject.clone());
            }
        }
        for p in self.predictions()? {
            if out.contains(&p) {
                continue;
            }
            if subjects.contains(&p) {
                out.push(p);
                continue;
            }
            let nodes = self.question_nodes(&p)?;
            let mut hit = nodes.iter().any(|n| subjects.contains(n));
            for n in &nodes {
                if hit {
                    break;
                }
                hit = self
                    .triples(Some(n), None, None)?
                    .iter()
                    .any(|x| as_node(&x.object).is_some_and(|o| subjects.contains(&o)));
            }
            if hit {
                out.push(p);
            }
        }
        Ok(out)
    }

    /// Every triple whose change would touch each prediction (see the module doc), as text:
    /// the prediction's own triples, its question nodes' and those of the nodes they point to.
    /// Two views that differ for a prediction mean a change touched it.
    pub fn prediction_view(&self) -> Result<BTreeMap<String, BTreeSet<String>>> {
        let mut out = BTreeMap::new();
        for p in self.predictions()? {
            let mut seen = BTreeSet::new();
            let mut add = |ts: Vec<Triple>| seen.extend(ts.iter().map(Triple::to_string));
            add(self.triples(Some(&p), None, None)?);
            for n in self.question_nodes(&p)? {
                let ts = self.triples(Some(&n), None, None)?;
                for o in ts.iter().filter_map(|t| as_node(&t.object)) {
                    add(self.triples(Some(&o), None, None)?);
                }
                add(ts);
            }
            out.insert(node_text(&p), seen);
        }
        Ok(out)
    }

    /// The model a prediction asks and where its question is, or why it has none yet.
    pub fn question(&self, p: &NamedOrBlankNode) -> Result<std::result::Result<(NamedNode, QuestionNode), String>> {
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
            return Ok(Ok((m, if has_trajectory { QuestionNode::Trajectory(a) } else { QuestionNode::Context(a) })));
        }
        if let Some(s) = first(am::FOR_SITUATION)? {
            return Ok(Ok((m, QuestionNode::Context(s))));
        }
        Ok(Err("neither am:forAction nor am:forSituation".into()))
    }

    /// The question at `node`, read for the spec `ms`: its context's values, or its trajectory.
    pub fn read_question(&self, node: &QuestionNode, ms: &ModelSpec) -> Result<Question> {
        Ok(match node {
            QuestionNode::Context(x) => Question::Context(self.context_of(x, ms)?),
            QuestionNode::Trajectory(x) => Question::Trajectory(
                self.segment_of(x, None)?.ok_or_else(|| Error::model(node_text(x), "no howmodels:trajectory"))?,
            ),
        })
    }

    /// Answers written outside the prediction's graph that answering it anew must remove too (a
    /// knowledge base saved and loaded again keeps the answers as plain triples): `p`'s answer
    /// triples and its named situation node's triples.
    pub fn old_answers(&self, p: &NamedOrBlankNode) -> Result<Vec<Triple>> {
        let mut v = Vec::new();
        for a in PREDICTION_ANSWERS {
            v.extend(self.triples(Some(p), Some(&a.into_owned()), None)?);
        }
        if let Some(s) = situation_iri(p) {
            v.extend(self.triples(Some(&s.into()), None, None)?);
        }
        Ok(v)
    }
}
