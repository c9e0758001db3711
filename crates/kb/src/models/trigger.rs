//! The writes of the knowledge base and the trigger that learns when a spec is complete.
//!
//! # When a model relearns at once
//! Every [`Models::assert_triple`] / [`Models::retract_triple`] whose subject is an
//! `am:ActionModel` (or that types one), or the `forAction` description of one, relearns that
//! model at once if its spec is complete: `rdf:type am:ActionModel`, a `forAction` that is a
//! class or an `owl:Restriction` with `owl:onProperty` and `owl:hasValue` or
//! `owl:someValuesFrom`, at least one
//! `observable` and a `predictable`. With the paper's listing that is its eighth line. A failure
//! (e.g. no training data yet) does not fail the assert (see `learn.rs`). [`Models::assert_all`]
//! runs the trigger once for every model its triples touch. A SPARQL Update
//! ([`Models::sparql_update`]) relearns every model whose spec it changed: the specs are read
//! before and after it (an update's triples are not known one by one, on a server not at all).
//! The predictions a change touches are answered anew (see `graph/question.rs`).
//!
//! Any other change (training data, a file) only makes models stale (see `learn.rs`).

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;
use std::sync::atomic::Ordering;

use oxigraph::model::{NamedNode, NamedNodeRef, NamedOrBlankNode, Term, Triple};

use super::state::Models;
use crate::error::Result;
use crate::graph::{Graph, ModelSpec};
use crate::storage::Storage;
use crate::vocab::{actionmodel as am, node_text, rdf};

/// Whether a store holding `t` may give the trigger something to do: `t` types an
/// `am:ActionModel` or an `am:Prediction`, or is an `am:forAction` (what `trigger_idle` looks
/// for).
pub(crate) fn is_trigger_target(t: &Triple) -> bool {
    let p = t.predicate.as_ref();
    p == am::FOR_ACTION
        || (p == rdf::TYPE
            && matches!(&t.object, Term::NamedNode(o) if o.as_ref() == am::ACTION_MODEL || o.as_ref() == am::PREDICTION))
}

/// What the trigger reads, before and after a change whose triples are not known: each model's
/// spec (or what it lacks) and each prediction's view (`Graph::prediction_view`).
#[derive(Default, PartialEq)]
struct View {
    specs: BTreeMap<NamedNode, std::result::Result<ModelSpec, Vec<String>>>,
    predictions: BTreeMap<String, BTreeSet<String>>,
    nodes: BTreeMap<String, NamedOrBlankNode>,
}

impl Models {
    /// Adds a triple without running the trigger; true when it was new.
    pub fn insert(&self, st: &Storage, t: &Triple) -> Result<bool> {
        let new = st.insert(t)?;
        // After the write: a check of the trigger's state that began before it sees the epoch
        // move and does not vouch for a store it may have read without this triple.
        if new && is_trigger_target(t) {
            self.trigger.note_additions();
        }
        Ok(new)
    }

    /// Adds many triples in one atomic write, without the trigger.
    pub fn insert_all(&self, st: &Storage, ts: &[Triple]) -> Result<()> {
        st.insert_all(ts)?;
        // A batch of data only (no model, prediction or forAction) leaves the trigger idle, as a
        // single insert of such a triple does.
        if ts.iter().any(is_trigger_target) {
            self.trigger.note_additions();
        }
        Ok(())
    }

    /// Loads an RDF file in one atomic write (see `Storage::load`), without the trigger.
    pub fn load(&self, st: &Storage, path: &Path) -> Result<usize> {
        let n = st.load(path)?;
        if n > 0 {
            self.trigger.note_additions();
        }
        Ok(n)
    }

    /// Adds a triple and runs the trigger (see the module doc). Returns whether it was new.
    pub fn assert_triple(&self, st: &Storage, t: &Triple) -> Result<bool> {
        let new = self.insert(st, t)?;
        self.after_change(st, t)?;
        Ok(new)
    }

    /// Removes a triple and runs the trigger. Returns whether it was there.
    pub fn retract_triple(&self, st: &Storage, t: &Triple) -> Result<bool> {
        let had = st.remove(t)?;
        self.after_change(st, t)?;
        Ok(had)
    }

    /// Adds many triples in one atomic write (all or nothing), then runs the trigger once for
    /// every model they touch (`owl_assert_all/1`).
    pub fn assert_all(&self, st: &Storage, ts: &[Triple]) -> Result<()> {
        self.insert_all(st, ts)?;
        if self.trigger_idle(st)? {
            return Ok(());
        }
        let g = self.graph(st);
        let mut touched = BTreeSet::new();
        for t in ts {
            touched_models(&g, t, ts, &mut touched)?;
        }
        let predictions = g.touched_predictions_of(ts)?;
        self.learn_touched(st, touched, predictions)
    }

    /// Runs a SPARQL 1.1 Update (atomic; see `Storage::sparql_update`), then relearns the
    /// models whose spec it changed and answers anew the predictions it touched.
    pub fn sparql_update(&self, st: &Storage, update: &str) -> Result<()> {
        let before = self.view(st)?;
        st.sparql_update(update, self.names())?;
        self.trigger.note_additions();
        if self.trigger_idle(st)? {
            return Ok(());
        }
        let after = self.view(st)?;
        let mut touched = BTreeSet::new();
        for (m, spec) in &after.specs {
            if before.specs.get(m) != Some(spec) {
                touched.insert(m.clone());
            }
        }
        let mut predictions = Vec::new();
        for (key, node) in before.nodes.iter().chain(&after.nodes) {
            if before.predictions.get(key) != after.predictions.get(key) && !predictions.contains(node) {
                predictions.push(node.clone());
            }
        }
        self.learn_touched(st, touched, predictions)
    }

    /// What the trigger reads now (empty while it is idle: there is nothing to read).
    fn view(&self, st: &Storage) -> Result<View> {
        if self.trigger_idle(st)? {
            return Ok(View::default());
        }
        let g = self.graph(st);
        let mut v = View::default();
        for m in g.models()? {
            let spec = g.model_spec(&m)?;
            v.specs.insert(m, spec);
        }
        v.predictions = g.prediction_view()?;
        for p in g.predictions()? {
            v.nodes.insert(node_text(&p), p);
        }
        Ok(v)
    }

    fn after_change(&self, st: &Storage, t: &Triple) -> Result<()> {
        if self.trigger_idle(st)? {
            return Ok(());
        }
        let g = self.graph(st);
        let mut touched: BTreeSet<NamedNode> = BTreeSet::new();
        touched_models(&g, t, std::slice::from_ref(t), &mut touched)?;
        let predictions = g.touched_predictions(t)?;
        self.learn_touched(st, touched, predictions)
    }

    /// True when the store holds nothing the trigger reads (no `am:ActionModel`, no
    /// `am:forAction`, no `am:Prediction`), so that no change can touch a model or a
    /// prediction: asserting data into a store without models then costs one insert, not the
    /// trigger's three lookups per triple. Known from the trigger's cache without a lookup while
    /// no write has added triples since the last check that found none; always false on a
    /// shared store (other processes write there).
    pub(crate) fn trigger_idle(&self, st: &Storage) -> Result<bool> {
        if st.capabilities().shared {
            return Ok(false);
        }
        let epoch = self.trigger.epoch.load(Ordering::SeqCst);
        if self.trigger.idle_at.load(Ordering::SeqCst) == epoch {
            return Ok(true);
        }
        let g = self.graph(st);
        let any = |p: NamedNodeRef<'_>, o: Option<Term>| g.any(None, Some(&p.into_owned()), o.as_ref());
        let idle = !any(rdf::TYPE, Some(am::ACTION_MODEL.into_owned().into()))?
            && !any(rdf::TYPE, Some(am::PREDICTION.into_owned().into()))?
            && !any(am::FOR_ACTION, None)?;
        if idle {
            // `epoch` was read before the lookups: a write that added triples meanwhile has
            // moved it on (writers note their additions after writing), so this vouches only
            // for the store the lookups read.
            self.trigger.idle_at.store(epoch, Ordering::SeqCst);
        }
        Ok(idle)
    }

    /// Relearns the touched models, then answers the touched predictions anew.
    fn learn_touched(
        &self,
        st: &Storage,
        touched: BTreeSet<NamedNode>,
        predictions: Vec<NamedOrBlankNode>,
    ) -> Result<()> {
        let g = self.graph(st);
        for m in touched {
            if g.model_spec(&m)?.is_ok() {
                if let Err(e) = self.learn(st, &m) {
                    log::warn!("learning {} failed: {e}", m.as_str());
                }
            }
        }
        for p in predictions {
            if let Err(e) = self.update_prediction(st, &p) {
                log::warn!("answering the prediction {p} failed: {e}");
            }
        }
        Ok(())
    }
}

/// The models whose spec a change of `t` (one of the triples `batch` written together) may
/// change: its subject if that is a model, and the models whose `forAction` it is. Where blank
/// nodes cannot be named in a later call (a SPARQL server, see `storage/remote.rs`), a blank
/// subject is a node of `batch`'s request only: its models are found in `batch`.
fn touched_models(g: &Graph<'_>, t: &Triple, batch: &[Triple], touched: &mut BTreeSet<NamedNode>) -> Result<()> {
    let s = &t.subject;
    if let NamedOrBlankNode::NamedNode(n) = s {
        if (t.predicate.as_str() == rdf::TYPE && t.object == Term::from(am::ACTION_MODEL.into_owned()))
            || g.is_model(s)?
        {
            touched.insert(n.clone());
        }
    }
    let as_obj = Term::from(s.clone());
    if !g.storage().capabilities().stable_blank_nodes && matches!(s, NamedOrBlankNode::BlankNode(_)) {
        for m in batch {
            if m.predicate == am::FOR_ACTION && m.object == as_obj {
                if let NamedOrBlankNode::NamedNode(n) = &m.subject {
                    touched.insert(n.clone());
                }
            }
        }
        return Ok(());
    }
    for m in g.pattern(None, Some(&am::FOR_ACTION.into_owned()), Some(&as_obj)) {
        if let NamedOrBlankNode::NamedNode(n) = m?.subject {
            touched.insert(n);
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::storage::Backing;

    fn nn(s: &str) -> NamedNode {
        NamedNode::new(format!("http://example.org/t#{s}")).unwrap()
    }

    fn t(s: &str, p: NamedNodeRef<'_>, o: impl Into<Term>) -> Triple {
        Triple::new(nn(s), p.into_owned(), o.into())
    }

    /// The trigger's cache: idle on data alone, busy as soon as a model, a prediction or a
    /// `forAction` is in the store (whichever write put it there), idle again once they are gone.
    #[test]
    fn the_trigger_is_idle_exactly_while_no_model_prediction_or_for_action_is_stored() {
        let st = Storage::open(&Backing::Memory).unwrap();
        let kb = Models::default();
        assert!(kb.trigger_idle(&st).unwrap(), "an empty store");
        for i in 0..10 {
            kb.assert_triple(&st, &t(&format!("x{i}"), rdf::TYPE, nn("Thing"))).unwrap();
        }
        assert!(kb.trigger_idle(&st).unwrap(), "data only");
        // Data only, one at a time or in a batch, does not move the epoch: no lookups after it.
        let epoch = kb.trigger.epoch.load(Ordering::SeqCst);
        kb.assert_all(&st, &[t("b1", rdf::TYPE, nn("Thing")), t("b2", am::PREDICTABLE, nn("Thing"))]).unwrap();
        kb.assert_triple(&st, &t("x0", rdf::TYPE, nn("Other"))).unwrap();
        assert_eq!(kb.trigger.epoch.load(Ordering::SeqCst), epoch, "data only, single and batch");
        assert!(kb.trigger_idle(&st).unwrap());
        let targets = [
            t("m", rdf::TYPE, am::ACTION_MODEL.into_owned()),
            t("p", rdf::TYPE, am::PREDICTION.into_owned()),
            t("m", am::FOR_ACTION, nn("Reaching")),
        ];
        for target in &targets {
            assert!(is_trigger_target(target));
            // one at a time, by a single assert and by a batch
            kb.assert_triple(&st, target).unwrap();
            assert!(!kb.trigger_idle(&st).unwrap(), "after asserting {target}");
            kb.retract_triple(&st, target).unwrap();
            assert!(kb.trigger_idle(&st).unwrap(), "after retracting {target}");
            kb.assert_all(&st, &[t("y", rdf::TYPE, nn("Thing")), target.clone()]).unwrap();
            assert!(!kb.trigger_idle(&st).unwrap(), "after owl_assert_all of {target}");
            kb.retract_triple(&st, target).unwrap();
            assert!(kb.trigger_idle(&st).unwrap());
        }
        assert!(!is_trigger_target(&t("m", rdf::TYPE, nn("Thing"))));
        assert!(!is_trigger_target(&t("m", am::PREDICTABLE, nn("Thing"))));
        // A load adds triples the cache has not seen: it looks again.
        let dir = tempfile::tempdir().unwrap();
        let f = dir.path().join("m.nt");
        std::fs::write(
            &f,
            format!("<{}> <{}> <{}> .\n", nn("m2").as_str(), rdf::TYPE.as_str(), am::ACTION_MODEL.as_str()),
        )
        .unwrap();
        kb.load(&st, &f).unwrap();
        assert!(!kb.trigger_idle(&st).unwrap(), "after a load that adds a model");
    }
}
