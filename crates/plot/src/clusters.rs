//! What the figures say about each cluster beyond the model: the known classes of its members
//! with their counts (a simulator's families, a recording's task and arm), its majority class
//! and purity, and the learned rules that select it. Every figure's legend, the tree's leaves
//! and the report's summary read the same [`ClusterInfo`].

use std::collections::BTreeMap;

use super::Member;
use howmodels_core::cluster::ClusterModel;
use howmodels_core::gram::{ActionModel, Rule};

/// Classes listed per cluster in a legend line; the rest are summed up as "+k more".
pub const LEGEND_CLASSES: usize = 4;

/// Rules listed per cluster in a legend line.
pub const LEGEND_RULES: usize = 3;

/// One cluster (a leaf of the model) as the figures describe it.
#[derive(Clone, Debug, PartialEq)]
pub struct ClusterInfo {
    /// The cluster id.
    pub id: usize,
    /// Its members among the input segments; without input, the leaf's size in the model.
    pub n: usize,
    /// The known classes of its members with their counts, most first (ties by name); empty
    /// when no classes are known.
    pub classes: Vec<(String, usize)>,
    /// The learned rules that select it, as text (`task = Drinking and bodyPartsUsed =
    /// LeftArm`), when rules are known (empty when none selects it).
    pub rules: Option<Vec<String>>,
}

impl ClusterInfo {
    /// The majority class, its count and its share of the labelled members (purity).
    pub fn majority(&self) -> Option<(&str, usize, f64)> {
        let labelled: usize = self.classes.iter().map(|(_, c)| c).sum();
        self.classes.first().map(|(c, k)| (c.as_str(), *k, *k as f64 / labelled as f64))
    }

    /// `ReachForward LeftArm: 17 of 20 (85%)`, or None without classes.
    pub fn majority_text(&self) -> Option<String> {
        let labelled: usize = self.classes.iter().map(|(_, c)| c).sum();
        self.majority().map(|(c, k, p)| format!("{c}: {k} of {labelled} ({:.0}%)", 100.0 * p))
    }

    /// The classes with their counts: `ReachForward LeftArm 20, ReachForward RightArm 18, +2
    /// more (3)` (at most `max` named).
    pub fn classes_text(&self, max: usize) -> String {
        let mut parts: Vec<String> = self.classes.iter().take(max).map(|(c, k)| format!("{c} {k}")).collect();
        if self.classes.len() > max {
            let rest: usize = self.classes[max..].iter().map(|(_, k)| k).sum();
            parts.push(format!("+{} more ({rest})", self.classes.len() - max));
        }
        parts.join(", ")
    }

    /// The rules that select the cluster, joined by "or" (at most `max`, then "or k more").
    pub fn rules_text(&self, max: usize) -> String {
        let rules = self.rules.as_deref().unwrap_or(&[]);
        let mut s = rules.iter().take(max).cloned().collect::<Vec<_>>().join(" or ");
        if rules.len() > max {
            s += &format!(" or {} more", rules.len() - max);
        }
        s
    }

    /// A legend line: `cluster 7 (n=40): ReachForward LeftArm 20, ReachForward RightArm 20;
    /// rule: task = ReachForward` (`; no rule selects it` when rules are known but none does).
    pub fn legend(&self) -> String {
        let mut s = format!("cluster {} (n={})", self.id, self.n);
        if !self.classes.is_empty() {
            s += &format!(": {}", self.classes_text(LEGEND_CLASSES));
        }
        match self.rules.as_ref().map(Vec::len) {
            None => {}
            Some(0) => s += "; no rule selects it",
            Some(1) => s += &format!("; rule: {}", self.rules_text(LEGEND_RULES)),
            Some(_) => s += &format!("; rules: {}", self.rules_text(LEGEND_RULES)),
        }
        s
    }
}

/// A rule's conditions as text; `(always)` for a rule without conditions.
pub fn rule_text(r: &Rule) -> String {
    if r.conditions.is_empty() {
        return "(always)".into();
    }
    r.conditions.iter().map(|(o, v)| format!("{o} = {v}")).collect::<Vec<_>>().join(" and ")
}

/// One [`ClusterInfo`] per leaf of `model`, in id order. `members` (with their clusters) give
/// the counts and, with `classes` (segment id -> class), the classes; `rules` the rules.
pub fn infos(
    model: &ClusterModel,
    members: Option<&[Member]>,
    classes: Option<&BTreeMap<String, String>>,
    rules: Option<&ActionModel>,
) -> Vec<ClusterInfo> {
    model
        .root
        .leaves()
        .into_iter()
        .map(|leaf| {
            let id = leaf.cluster_id.unwrap_or(0);
            let mine: Vec<&Member> = members.unwrap_or(&[]).iter().filter(|m| m.cluster == id).collect();
            let n = if members.is_some() { mine.len() } else { leaf.size };
            let mut counts: BTreeMap<&str, usize> = BTreeMap::new();
            if let Some(cl) = classes {
                for m in &mine {
                    if let Some(c) = cl.get(&m.segment.id) {
                        *counts.entry(c.as_str()).or_default() += 1;
                    }
                }
            }
            let mut classes: Vec<(String, usize)> = counts.into_iter().map(|(c, k)| (c.to_string(), k)).collect();
            classes.sort_by(|a, b| b.1.cmp(&a.1).then_with(|| a.0.cmp(&b.0)));
            let rules = rules.map(|m| m.rules.iter().filter(|r| r.cluster == id).map(rule_text).collect());
            ClusterInfo { id, n, classes, rules }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn info(classes: &[(&str, usize)], rules: Option<&[&str]>) -> ClusterInfo {
        ClusterInfo {
            id: 7,
            n: classes.iter().map(|c| c.1).sum(),
            classes: classes.iter().map(|(c, k)| (c.to_string(), *k)).collect(),
            rules: rules.map(|r| r.iter().map(|r| r.to_string()).collect()),
        }
    }

    #[test]
    fn legend_names_classes_counts_and_rules() {
        let i = info(&[("ReachForward LeftArm", 20), ("ReachForward RightArm", 18)], Some(&["task = ReachForward"]));
        assert_eq!(
            i.legend(),
            "cluster 7 (n=38): ReachForward LeftArm 20, ReachForward RightArm 18; rule: task = ReachForward"
        );
        assert_eq!(i.majority_text().unwrap(), "ReachForward LeftArm: 20 of 38 (53%)");
        let many = info(&[("a", 5), ("b", 4), ("c", 3), ("d", 2), ("e", 1), ("f", 1)], Some(&["x = 1", "y = 2"]));
        assert_eq!(many.legend(), "cluster 7 (n=16): a 5, b 4, c 3, d 2, +2 more (2); rules: x = 1 or y = 2");
        let bare = info(&[], None);
        assert_eq!(bare.legend(), "cluster 7 (n=0)");
        assert_eq!(bare.majority_text(), None);
        assert_eq!(info(&[("a", 3)], Some(&[])).legend(), "cluster 7 (n=3): a 3; no rule selects it");
    }
}
