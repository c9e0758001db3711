//! Minimal rules from a pruned tree.
//!
//! Every root-to-leaf path is a rule. A condition is then dropped when the more general rule
//! still covers only observed combinations the tree gives the rule's cluster, so that no
//! covered prediction changes (greedily: of the droppable conditions, the one whose removal
//! covers the most training instances; ties by observable order). On Table I this turns
//! `bodyPartsUsed = LeftHand ∧ objectActedOn = Cup -> 4` and its right-hand twin into the
//! single `objectActedOn = Cup -> 4`. Duplicates and rules subsumed by a more general rule of
//! the same cluster are removed.
//!
//! Consequence, relied on by `select` and by the OWL form: on every observed combination all
//! covering rules predict the tree's cluster, and at least one rule covers it.

use super::c45::{Data, Node};

/// A rule over attribute / value indices; conditions sorted by attribute.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct IndexRule {
    pub conds: Vec<(usize, u32)>,
    pub class: usize,
}

fn covers(conds: &[(usize, u32)], row: &[u32]) -> bool {
    conds.iter().all(|&(a, v)| row[a] == v)
}

/// The minimal rules of `tree` on the grouped data it was learned from.
pub(crate) fn minimal_rules(tree: &Node, data: &Data) -> Vec<IndexRule> {
    let reference: Vec<usize> =
        data.rows.iter().map(|r| tree.predict(r).expect("an observed combination reaches a leaf")).collect();
    let weight: Vec<usize> = data.counts.iter().map(|c| c.iter().sum()).collect();
    let consistent = |conds: &[(usize, u32)], class: usize| {
        data.rows.iter().zip(&reference).all(|(row, &p)| p == class || !covers(conds, row))
    };
    let coverage = |conds: &[(usize, u32)]| -> usize {
        data.rows.iter().zip(&weight).filter(|(row, _)| covers(conds, row)).map(|(_, w)| w).sum()
    };
    let mut rules: Vec<IndexRule> = Vec::new();
    for (mut conds, class) in tree.paths() {
        conds.sort_unstable();
        loop {
            let mut best: Option<(usize, usize)> = None; // (index to drop, coverage)
            for j in 0..conds.len() {
                let mut cand = conds.clone();
                cand.remove(j);
                if consistent(&cand, class) {
                    let c = coverage(&cand);
                    if best.is_none_or(|(_, bc)| c > bc) {
                        best = Some((j, c));
                    }
                }
            }
            match best {
                Some((j, _)) => {
                    conds.remove(j);
                }
                None => break,
            }
        }
        let rule = IndexRule { conds, class };
        if !rules.contains(&rule) {
            rules.push(rule);
        }
    }
    // Drop rules subsumed by a strictly more general rule of the same class.
    let subsumed = |r: &IndexRule, by: &IndexRule| {
        by.class == r.class && by.conds.len() < r.conds.len() && by.conds.iter().all(|c| r.conds.contains(c))
    };
    let keep: Vec<bool> = rules.iter().map(|r| !rules.iter().any(|o| subsumed(r, o))).collect();
    rules.into_iter().zip(keep).filter(|(_, k)| *k).map(|(r, _)| r).collect()
}

#[cfg(test)]
mod tests {
    use super::super::c45::grow;
    use super::*;

    #[test]
    fn a_condition_stays_only_where_it_changes_the_class() {
        // attr 0: hand (0 left, 1 right); attr 1: object (0 cup, 1 fork). Cups are class 0 for
        // both hands; forks are class 1 (left) and 2 (right). Ten instances each.
        let data = Data {
            rows: vec![vec![0, 0], vec![1, 0], vec![0, 1], vec![1, 1]],
            counts: vec![vec![10, 0, 0], vec![10, 0, 0], vec![0, 10, 0], vec![0, 0, 10]],
            n_attrs: 2,
            n_classes: 3,
        };
        let rules = minimal_rules(&grow(&data, 2), &data);
        assert!(rules.contains(&IndexRule { conds: vec![(1, 0)], class: 0 }), "{rules:?}");
        assert!(rules.contains(&IndexRule { conds: vec![(0, 0), (1, 1)], class: 1 }), "{rules:?}");
        assert!(rules.contains(&IndexRule { conds: vec![(0, 1), (1, 1)], class: 2 }), "{rules:?}");
        assert_eq!(rules.len(), 3, "{rules:?}");
    }
}
