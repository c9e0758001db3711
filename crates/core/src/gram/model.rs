//! The extensional action model and [`learn`] (paper V, Table I).

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use super::c45::{self, majority, Data};
use super::rules::minimal_rules;
use super::{Instance, Rule, Spec, TableRow};
use crate::error::{Error, Result};

/// Version of the action model's JSON layout.
pub const ACTION_MODEL_VERSION: u32 = 1;

/// Parameters of the rule learner (C4.5 / J48 defaults).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct LearnParams {
    /// Fewest instances in at least two branches of a split (J48's `minNumObj`, default 2).
    pub min_support: usize,
    /// Confidence factor of the pessimistic-error pruning, in (0, 0.5] (default 0.25; smaller
    /// prunes more).
    pub confidence_factor: f64,
    /// Seed of random steps. The learner itself has none (ties are broken by order), so the
    /// same data give the same model for every seed; evaluation splits use it.
    pub seed: u64,
}

impl Default for LearnParams {
    fn default() -> Self {
        LearnParams { min_support: 2, confidence_factor: 0.25, seed: 0 }
    }
}

impl LearnParams {
    /// Checks the parameters.
    pub fn validate(&self) -> Result<()> {
        if self.min_support == 0 {
            return Err(Error::param("min_support", "must be at least 1"));
        }
        let cf = self.confidence_factor;
        if !(cf.is_finite() && cf > 0.0 && cf <= 0.5) {
            return Err(Error::param("confidence_factor", format!("{cf} is outside (0, 0.5]")));
        }
        Ok(())
    }
}

/// The learned (extensional) model: rules from observable values to clusters, and the table of
/// every observed combination (Table I).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ActionModel {
    /// JSON layout version ([`ACTION_MODEL_VERSION`]).
    pub version: u32,
    /// The intensional model it was learned for.
    pub spec: Spec,
    /// Parameters it was learned with.
    pub params: LearnParams,
    /// Minimal rules, ordered by cluster, then fewer conditions, then higher support, then
    /// condition values.
    pub rules: Vec<Rule>,
    /// Every observed combination of values, in the order of the values (spec order).
    pub table: Vec<TableRow>,
    /// Training instances.
    pub n_instances: usize,
    /// Of which flagged as outliers by the clustering (they are learned from like the others).
    pub n_outliers: usize,
    /// Observed values of every observable (sorted; [`UNKNOWN`](super::UNKNOWN) included when
    /// it occurred).
    pub domains: BTreeMap<String, Vec<String>>,
    /// Clusters of the training instances (sorted).
    pub clusters: Vec<usize>,
}

/// Learns the extensional model of `spec` from clustered instances: a C4.5 tree over the
/// observables (see `c45`), pruned, read off as minimal rules (see `rules`).
///
/// Errors: an invalid spec or parameters; fewer than two instances; an observable that no
/// instance has a value for.
pub fn learn(instances: &[Instance], spec: &Spec, params: &LearnParams) -> Result<ActionModel> {
    spec.validate()?;
    params.validate()?;
    if instances.len() < 2 {
        return Err(Error::Training {
            model: spec.name.clone(),
            message: format!("{} training instance(s), at least two are needed", instances.len()),
        });
    }
    for o in &spec.observables {
        if instances.iter().all(|i| i.value(o) == super::UNKNOWN) {
            return Err(Error::Training {
                model: spec.name.clone(),
                message: format!("no training instance has a value for observable `{o}`"),
            });
        }
    }
    let domains: Vec<Vec<String>> = spec
        .observables
        .iter()
        .map(|o| {
            let set: std::collections::BTreeSet<&str> = instances.iter().map(|i| i.value(o)).collect();
            set.into_iter().map(str::to_string).collect()
        })
        .collect();
    let clusters: Vec<usize> =
        instances.iter().map(|i| i.cluster).collect::<std::collections::BTreeSet<_>>().into_iter().collect();
    let class_of = |c: usize| clusters.binary_search(&c).expect("cluster collected above");
    let mut grouped: BTreeMap<Vec<u32>, Vec<usize>> = BTreeMap::new();
    for inst in instances {
        let row: Vec<u32> = spec
            .observables
            .iter()
            .zip(&domains)
            .map(|(o, d)| d.binary_search_by(|x| x.as_str().cmp(inst.value(o))).expect("value collected above") as u32)
            .collect();
        grouped.entry(row).or_insert_with(|| vec![0; clusters.len()])[class_of(inst.cluster)] += 1;
    }
    let (rows, counts): (Vec<_>, Vec<_>) = grouped.into_iter().unzip();
    let data = Data { rows, counts, n_attrs: spec.observables.len(), n_classes: clusters.len() };
    let mut tree = c45::grow(&data, params.min_support);
    c45::prune(&mut tree, params.confidence_factor);

    let name = |a: usize, v: u32| (spec.observables[a].clone(), domains[a][v as usize].clone());
    let mut rules: Vec<Rule> = minimal_rules(&tree, &data)
        .into_iter()
        .map(|r| {
            let (mut support, mut hits) = (0, 0);
            for (row, cnt) in data.rows.iter().zip(&data.counts) {
                if r.conds.iter().all(|&(a, v)| row[a] == v) {
                    support += cnt.iter().sum::<usize>();
                    hits += cnt[r.class];
                }
            }
            Rule {
                conditions: r.conds.iter().map(|&(a, v)| name(a, v)).collect(),
                cluster: clusters[r.class],
                support,
                confidence: if support == 0 { 0.0 } else { hits as f64 / support as f64 },
            }
        })
        .collect();
    rules.sort_by(|a, b| {
        a.cluster
            .cmp(&b.cluster)
            .then(a.conditions.len().cmp(&b.conditions.len()))
            .then(b.support.cmp(&a.support))
            .then(a.conditions.cmp(&b.conditions))
    });

    let table: Vec<TableRow> = data
        .rows
        .iter()
        .zip(&data.counts)
        .map(|(row, cnt)| TableRow {
            values: row.iter().enumerate().map(|(a, &v)| name(a, v)).collect(),
            cluster: clusters[majority(cnt)],
            support: cnt.iter().sum(),
            counts: cnt.iter().enumerate().filter(|(_, &c)| c > 0).map(|(k, &c)| (clusters[k], c)).collect(),
            predicted: clusters[tree.predict(row).expect("an observed combination reaches a leaf")],
        })
        .collect();

    Ok(ActionModel {
        version: ACTION_MODEL_VERSION,
        spec: spec.clone(),
        params: params.clone(),
        rules,
        table,
        n_instances: instances.len(),
        n_outliers: instances.iter().filter(|i| i.outlier).count(),
        domains: spec.observables.iter().cloned().zip(domains).collect(),
        clusters,
    })
}

impl ActionModel {
    /// Human use (paper V): the distribution of every observable's values among the training
    /// instances of `cluster`, e.g. `P(objectActedOn = Cup | cluster 4)`. Empty for a cluster
    /// without training instances.
    pub fn predict(&self, cluster: usize) -> BTreeMap<String, BTreeMap<String, f64>> {
        let mut counts: BTreeMap<&str, BTreeMap<&str, usize>> = BTreeMap::new();
        let mut total = 0;
        for row in &self.table {
            let Some(&c) = row.counts.get(&cluster) else { continue };
            total += c;
            for (o, v) in &row.values {
                *counts.entry(o).or_default().entry(v).or_default() += c;
            }
        }
        counts
            .into_iter()
            .map(|(o, vs)| {
                (o.to_string(), vs.into_iter().map(|(v, c)| (v.to_string(), c as f64 / total as f64)).collect())
            })
            .collect()
    }

    /// Training instances per cluster.
    pub fn cluster_sizes(&self) -> BTreeMap<usize, usize> {
        let mut out = BTreeMap::new();
        for row in &self.table {
            for (&k, &c) in &row.counts {
                *out.entry(k).or_default() += c;
            }
        }
        out
    }

    /// Checks a model read back from a file or a store: its layout version, its spec, its
    /// parameters (the checks [`learn`] makes) and its table and rules ([`ActionModel::check`]).
    pub fn validate(&self) -> Result<()> {
        if self.version != ACTION_MODEL_VERSION {
            return Err(Error::InvalidModel {
                message: format!(
                    "action model version {} is not supported (expected {ACTION_MODEL_VERSION})",
                    self.version
                ),
            });
        }
        self.spec.validate()?;
        self.params.validate()?;
        self.check()
    }

    /// Consistency of a loaded model: every table row gives one value per observable, in the
    /// spec's order, and every rule condition names an observable.
    pub fn check(&self) -> Result<()> {
        let obs = &self.spec.observables;
        for (i, row) in self.table.iter().enumerate() {
            if row.values.len() != obs.len() || row.values.iter().zip(obs).any(|((o, _), s)| o != s) {
                return Err(Error::InvalidModel {
                    message: format!("table row {}: its values do not follow the observables {obs:?}", i + 1),
                });
            }
        }
        for (i, r) in self.rules.iter().enumerate() {
            if let Some((o, _)) = r.conditions.iter().find(|(o, _)| !obs.contains(o)) {
                return Err(Error::InvalidModel { message: format!("rule {}: `{o}` is not an observable", i + 1) });
            }
        }
        Ok(())
    }
}
