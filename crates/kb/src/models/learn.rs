//! Learning an action model from its spec and training set (CLUSTERTRAJ + the rule learner),
//! written back as OWL in one atomic write with the answers of its predictions; a model learned
//! in an earlier session read back from its stored JSON (its primitives from the cluster
//! classes' literals); when a model is stale.
//!
//! # When a model (re)learns
//! - **Eagerly, on a spec change** (see `trigger.rs`).
//! - **Lazily, on new data.** Any other change (new training instances, `kb_load`, ...) only bumps
//!   the store's generation; the next query of the model (select, classify, predict, rules,
//!   clusters) compares the training set's fingerprint with the one it was learned from, and
//!   relearns first when they differ. [`Models::status`] reports `Stale` without relearning.
//!
//! A failure (e.g. no training data yet) is recorded: the model's status becomes
//! `Failed(message)`, and `Stale` once the store changes (the next query tries again); its
//! predictions get a `predictionError`.

use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Arc;

use oxigraph::model::{Literal, NamedNode, NamedNodeRef, NamedOrBlankNode, Term, Triple};

use super::predict::{answers, error_answer};
use super::state::{LearnedModel, ModelEntry, Models, Status};
use crate::error::{Error, Result};
use crate::graph::TrainingSet;
use crate::graph::{Graph, ModelSpec};
use crate::owl::{learned_triples, ModelTerms};
use crate::storage::Storage;
use crate::vocab::{self, howmodels, learned_graph, prediction_graph, xsd};
use howmodels_core::how_model::{learn_how_model, HowModel, HowModelParams};

/// The cluster model as the store keeps its JSON: without the primitives, which are the
/// cluster classes' `hm:movementPrimitive` literals (read back by `Graph::cluster_promps`), so
/// that a store holds each once.
fn without_promps(c: &howmodels_core::cluster::ClusterModel) -> howmodels_core::cluster::ClusterModel {
    howmodels_core::cluster::ClusterModel { promps: Vec::new(), ..c.clone() }
}

/// The IRIs a model of spec `ms` is written with: its action class, the restriction of a
/// `someValuesFrom` training set, its observables' properties and its values' classes in the
/// training data; a KnowRob term in the knowledge base's KnowRob namespace, whichever the spec
/// or the data used (as the loaders write and short names resolve), other terms as they are
/// (SOMA's, DUL's).
fn model_terms(g: &Graph<'_>, ms: &ModelSpec) -> Result<ModelTerms> {
    let ns = g.names().knowrob();
    let kr = |n: &NamedNode| vocab::knowrob_in(n.as_str(), ns).map_or_else(|| n.clone(), NamedNode::new_unchecked);
    Ok(ModelTerms {
        action: Some(kr(&ms.action_class)),
        restriction: match &ms.training {
            TrainingSet::SomeValuesFrom(p, c) => Some((kr(p), kr(c))),
            _ => None,
        },
        properties: ms.spec.observables.iter().cloned().zip(ms.observables.iter().map(kr)).collect(),
        values: g.value_classes(ms)?.into_iter().map(|(k, c)| (k, kr(&c))).collect(),
    })
}

/// `ModelSpec` or the error that says what the spec lacks.
fn complete(m: &NamedNode, spec: std::result::Result<ModelSpec, Vec<String>>, what: &str) -> Result<ModelSpec> {
    spec.map_err(|missing| Error::model(m.as_str(), format!("{what}, missing {}", missing.join(", "))))
}

impl Models {
    /// Learns (or relearns) a model now and writes the result in one atomic write.
    pub fn learn(&self, st: &Storage, m: &NamedNode) -> Result<Status> {
        let _guard = self.learning();
        let r = self.learn_locked(st, m);
        if let Err(e) = &r {
            // Its predictions lose their answers (and say why) rather than keep an old model's;
            // written first, so that the failure is recorded at the generation after it.
            if let Err(e2) = self.fail_predictions(st, m, &e.to_string()) {
                log::warn!("clearing the predictions of {} failed: {e2}", m.as_str());
            }
            self.record(m, ModelEntry::Failed(e.to_string(), st.generation()));
        }
        r
    }

    fn learn_locked(&self, st: &Storage, m: &NamedNode) -> Result<Status> {
        let g = self.graph(st);
        let ms = complete(m, g.model_spec(m)?, "incomplete spec")?;
        let generation = st.generation();
        let (segs, fingerprint) = g.training_data(&ms)?;
        let cfg = self.config();
        let params = HowModelParams { cluster: &cfg.cluster, preprocess: &cfg.preprocess, learn: &cfg.learn };
        let HowModel { clustering, model: learned } = learn_how_model(&segs, &ms.spec, params, &|_| {})?;
        for w in &clustering.warnings {
            log::warn!("{}: {w}", ms.spec.name);
        }
        let terms = model_terms(&g, &ms)?;
        let mut triples = learned_triples(m, &ms.spec, &learned, &clustering.model, cfg.names.knowrob(), &terms);
        let ms_node: NamedOrBlankNode = m.clone().into();
        let lit = |s: String| -> Term { Literal::new_simple_literal(s).into() };
        triples.push(Triple::new(
            ms_node.clone(),
            howmodels::CLUSTER_MODEL_JSON.into_owned(),
            lit(howmodels_io::model::cluster_model_to_json(&without_promps(&clustering.model))),
        ));
        triples.push(Triple::new(
            ms_node.clone(),
            howmodels::ACTION_MODEL_JSON.into_owned(),
            lit(howmodels_io::model::action_model_to_json(&learned)),
        ));
        triples.push(Triple::new(
            ms_node.clone(),
            howmodels::TRAINING_FINGERPRINT.into_owned(),
            lit(fingerprint.clone()),
        ));
        triples.push(Triple::new(
            ms_node,
            howmodels::TRAINING_SIZE.into_owned(),
            Term::from(Literal::new_typed_literal(segs.len().to_string(), xsd::INTEGER.into_owned())),
        ));
        // The model's predictions are answered anew in the same write.
        let mut parts = vec![(learned_graph(m), triples)];
        let mut stale = Vec::new();
        for p in g.predictions_of(m)? {
            let a = g
                .question(&p)?
                .map_err(|why| Error::model(crate::vocab::node_text(&p), why))
                .and_then(|(_, node)| g.read_question(&node, &ms))
                .and_then(|q| answers(&p, &q, &ms, &learned, &clustering.model, cfg.names.knowrob(), &terms))
                .unwrap_or_else(|e| error_answer(&p, &e.to_string()));
            stale.extend(g.old_answers(&p)?);
            parts.push((prediction_graph(&p), a));
        }
        self.replace(st, &parts, &stale)?;
        let status = Status::Learned {
            instances: segs.len(),
            clusters: clustering.model.n_clusters,
            rules: learned.rules.len(),
        };
        let entry = LearnedModel {
            iri: m.clone(),
            spec: ms.spec,
            clusters: clustering.model,
            learned,
            fingerprint,
            n_instances: segs.len(),
            terms,
            checked_generation: AtomicU64::new(generation),
        };
        self.record(m, ModelEntry::Learned(Arc::new(entry)));
        Ok(status)
    }

    /// The storage's `replace_graphs`, noted for the trigger (it may add models' triples).
    fn replace(&self, st: &Storage, parts: &[(NamedNode, Vec<Triple>)], also_remove: &[Triple]) -> Result<()> {
        st.replace_graphs(parts, also_remove)?;
        self.trigger.note_additions();
        Ok(())
    }

    /// The registry entry, loading a model learned in an earlier session from its stored JSON.
    fn entry(&self, g: &Graph<'_>, m: &NamedNode) -> Result<Option<ModelEntry>> {
        if let Some(e) = self.cached(m) {
            return Ok(Some(e));
        }
        let s: NamedOrBlankNode = m.clone().into();
        let text = |p: NamedNodeRef<'_>| -> Result<Option<String>> {
            Ok(g.objects(&s, p)?.into_iter().find_map(|o| {
                if let Term::Literal(l) = o {
                    Some(l.value().to_string())
                } else {
                    None
                }
            }))
        };
        let (Some(cj), Some(aj), Some(fp)) = (
            text(howmodels::CLUSTER_MODEL_JSON)?,
            text(howmodels::ACTION_MODEL_JSON)?,
            text(howmodels::TRAINING_FINGERPRINT)?,
        ) else {
            return Ok(None);
        };
        let mut clusters =
            howmodels_io::model::cluster_model_from_json(&cj, "stored cluster model (howmodels:clusterModelJson)")?;
        // The primitives are the cluster classes' literals (a JSON of before them may hold them).
        if let Some(promps) = g.cluster_promps(m, clusters.n_clusters)? {
            clusters.promps = promps;
            clusters.check_promps()?;
        }
        let learned =
            howmodels_io::model::action_model_from_json(&aj, "stored action model (howmodels:actionModelJson)")?;
        let terms = match g.model_spec(m)? {
            Ok(ms) => model_terms(g, &ms)?,
            Err(_) => ModelTerms::default(),
        };
        let entry = Arc::new(LearnedModel {
            iri: m.clone(),
            spec: learned.spec.clone(),
            n_instances: learned.n_instances,
            clusters,
            learned,
            fingerprint: fp,
            terms,
            checked_generation: AtomicU64::new(u64::MAX),
        });
        let e = ModelEntry::Learned(entry);
        self.record(m, e.clone());
        Ok(Some(e))
    }

    fn is_fresh(&self, g: &Graph<'_>, lm: &LearnedModel, ms: &ModelSpec) -> Result<bool> {
        let st = g.storage();
        let generation = st.generation();
        // On a shared store other processes write too: this process's generation does not tell.
        if !st.capabilities().shared && lm.checked_generation.load(Ordering::SeqCst) == generation {
            return Ok(true);
        }
        let (_, fp) = g.training_data(ms)?;
        if fp == lm.fingerprint {
            lm.checked_generation.store(generation, Ordering::SeqCst);
            return Ok(true);
        }
        Ok(false)
    }

    /// The model's status (never learns).
    pub fn status(&self, st: &Storage, m: &NamedNode) -> Result<Status> {
        let g = self.graph(st);
        if !g.is_model(&m.clone().into())? {
            return Ok(Status::NotAModel);
        }
        let ms = match g.model_spec(m)? {
            Ok(ms) => ms,
            Err(missing) => return Ok(Status::Incomplete(missing)),
        };
        Ok(match self.entry(&g, m)? {
            None => Status::NotLearned,
            // The store changed since the failure: the next query tries again.
            Some(ModelEntry::Failed(_, at)) if at != st.generation() => Status::Stale,
            Some(ModelEntry::Failed(msg, _)) => Status::Failed(msg),
            Some(ModelEntry::Learned(lm)) => {
                if self.is_fresh(&g, &lm, &ms)? {
                    Status::Learned {
                        instances: lm.n_instances,
                        clusters: lm.clusters.n_clusters,
                        rules: lm.learned.rules.len(),
                    }
                } else {
                    Status::Stale
                }
            }
        })
    }

    /// The learned model, relearning first when it is stale or not learned yet.
    pub fn ensure_learned(&self, st: &Storage, m: &NamedNode) -> Result<Arc<LearnedModel>> {
        let g = self.graph(st);
        let ms = complete(m, g.model_spec(m)?, "incomplete action model")?;
        if let Some(ModelEntry::Learned(lm)) = self.entry(&g, m)? {
            if self.is_fresh(&g, &lm, &ms)? {
                return Ok(lm);
            }
        }
        self.learn(st, m)?;
        match self.entry(&g, m)? {
            Some(ModelEntry::Learned(lm)) => Ok(lm),
            Some(ModelEntry::Failed(msg, _)) => Err(Error::Failed(msg)),
            None => Err(Error::model(m.as_str(), "not learned")),
        }
    }

    /// Recomputes and writes the answers of `p` now, learning its model first when it is stale
    /// or not learned; a prediction that is incomplete or no prediction any more loses its
    /// answers. A failure to answer is written as `howmodels:predictionError` (and returned).
    pub fn update_prediction(&self, st: &Storage, p: &NamedOrBlankNode) -> Result<()> {
        let g = self.graph(st);
        let answered = match g.question(p)? {
            Err(_) => Ok((Vec::new(), None)),
            Ok((m, node)) => complete(&m, g.model_spec(&m)?, "incomplete action model").and_then(|ms| {
                let lm = self.ensure_learned(st, &m)?;
                let q = g.read_question(&node, &ms)?;
                answers(p, &q, &ms, &lm.learned, &lm.clusters, g.names().knowrob(), &lm.terms).map(|a| (a, Some(lm)))
            }),
        };
        let stale = g.old_answers(p)?;
        match answered {
            Ok((a, lm)) => {
                let before = st.generation();
                self.replace(st, &[(prediction_graph(p), a)], &stale)?;
                // The answers are no training data: the model found fresh at `before` is fresh
                // after this write, so the next prediction (of a batch) does not read the training
                // set again. A generation of `before + 1` can only be after this one write, since
                // it bumped the counter before returning; any other write moves it further.
                if let Some(lm) = lm {
                    let _ =
                        lm.checked_generation.compare_exchange(before, before + 1, Ordering::SeqCst, Ordering::SeqCst);
                }
                Ok(())
            }
            Err(e) => {
                self.replace(st, &[(prediction_graph(p), error_answer(p, &e.to_string()))], &stale)?;
                Err(e)
            }
        }
    }

    /// Replaces the answers of every prediction of `m` by `why` (its learning failed).
    fn fail_predictions(&self, st: &Storage, m: &NamedNode, why: &str) -> Result<()> {
        let g = self.graph(st);
        let mut parts = Vec::new();
        let mut stale = Vec::new();
        for p in g.predictions_of(m)? {
            stale.extend(g.old_answers(&p)?);
            parts.push((prediction_graph(&p), error_answer(&p, why)));
        }
        if parts.is_empty() {
            return Ok(());
        }
        self.replace(st, &parts, &stale)
    }
}
