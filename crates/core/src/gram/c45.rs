//! A C4.5-style decision tree over categorical features (Quinlan 1993; Weka's J48), the kind
//! of classifier GrAM learned its rules with.
//!
//! - multiway splits: one branch per value present at the node;
//! - split choice by gain ratio among the attributes whose information gain is at least the
//!   average gain of the admissible ones (C4.5's guard against many-valued attributes);
//! - minimum support: a split is admissible only if at least two branches hold `min_support`
//!   instances, and a node with fewer than `2 * min_support` instances is a leaf;
//! - pessimistic-error pruning (subtree replacement): the estimated errors of a leaf are
//!   `e + N * U_CF(e, N) - e`, the upper limit of the binomial confidence interval at
//!   confidence factor `CF` (normal approximation, C4.5's `addErrs`); a subtree is replaced by a
//!   leaf when the leaf's estimate is not above the subtree's (plus 0.1, as C4.5 does);
//! - siblings that are all leaves predicting the same class are merged into their parent.
//!
//! The data are grouped: a row is one observed combination of values with its class counts,
//! so the tree's cost depends on the number of distinct combinations, not of instances.
//! Ties are broken by the lowest attribute / value / class index, so the tree is deterministic.

/// Grouped training data: `rows[r]` are value indices (one per attribute), `counts[r]` the
/// instances per class with those values.
#[derive(Clone, Debug)]
pub(crate) struct Data {
    pub rows: Vec<Vec<u32>>,
    pub counts: Vec<Vec<usize>>,
    pub n_attrs: usize,
    pub n_classes: usize,
}

/// A node: its class counts, majority class, and (inner nodes) the split attribute and one
/// child per value.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Node {
    pub counts: Vec<usize>,
    pub class: usize,
    pub split: Option<(usize, Vec<(u32, Node)>)>,
}

impl Node {
    fn leaf(counts: Vec<usize>) -> Node {
        let class = majority(&counts);
        Node { counts, class, split: None }
    }

    fn n(&self) -> usize {
        self.counts.iter().sum()
    }

    fn errors(&self) -> usize {
        self.n() - self.counts[self.class]
    }

    /// The class predicted for a combination of value indices, `None` where a split has no
    /// branch for the combination's value (a value never seen at that node).
    pub fn predict(&self, values: &[u32]) -> Option<usize> {
        match &self.split {
            None => Some(self.class),
            Some((a, children)) => children.iter().find(|(v, _)| *v == values[*a]).and_then(|(_, c)| c.predict(values)),
        }
    }

    /// Every root-to-leaf path as `(attribute, value)` conditions with the leaf's class, in
    /// tree order.
    pub fn paths(&self) -> Vec<(Vec<(usize, u32)>, usize)> {
        let mut out = Vec::new();
        self.collect_paths(&mut Vec::new(), &mut out);
        out
    }

    fn collect_paths(&self, prefix: &mut Vec<(usize, u32)>, out: &mut Vec<(Vec<(usize, u32)>, usize)>) {
        match &self.split {
            None => out.push((prefix.clone(), self.class)),
            Some((a, children)) => {
                for (v, c) in children {
                    prefix.push((*a, *v));
                    c.collect_paths(prefix, out);
                    prefix.pop();
                }
            }
        }
    }

    /// Merges an inner node whose children are all leaves of one class into a leaf.
    fn merge_uniform_children(&mut self) {
        if let Some((_, children)) = &self.split {
            let first = children[0].1.class;
            if children.iter().all(|(_, c)| c.split.is_none() && c.class == first) {
                self.split = None;
            }
        }
    }
}

/// Majority class; ties go to the lowest index.
pub(crate) fn majority(counts: &[usize]) -> usize {
    let mut best = 0;
    for (i, &c) in counts.iter().enumerate() {
        if c > counts[best] {
            best = i;
        }
    }
    best
}

/// Entropy in bits of a count vector.
fn info(counts: &[usize]) -> f64 {
    let n: usize = counts.iter().sum();
    if n == 0 {
        return 0.0;
    }
    let n = n as f64;
    counts
        .iter()
        .filter(|&&c| c > 0)
        .map(|&c| {
            let p = c as f64 / n;
            -p * p.log2()
        })
        .sum()
}

fn sum_counts(data: &Data, rows: &[usize]) -> Vec<usize> {
    let mut counts = vec![0; data.n_classes];
    for &r in rows {
        for (t, c) in counts.iter_mut().zip(&data.counts[r]) {
            *t += c;
        }
    }
    counts
}

/// Grows the tree on all rows (multiway splits; each attribute at most once on a path).
pub(crate) fn grow(data: &Data, min_support: usize) -> Node {
    let rows: Vec<usize> = (0..data.rows.len()).collect();
    let mut used = vec![false; data.n_attrs];
    grow_node(data, &rows, &mut used, min_support.max(1))
}

fn grow_node(data: &Data, rows: &[usize], used: &mut [bool], min_support: usize) -> Node {
    let counts = sum_counts(data, rows);
    let n: usize = counts.iter().sum();
    let mut node = Node::leaf(counts);
    if node.errors() == 0 || n < 2 * min_support {
        return node;
    }
    let Some((attr, parts)) = best_split(data, rows, used, &node.counts, min_support) else {
        return node;
    };
    used[attr] = true;
    let children = parts.into_iter().map(|(v, rs)| (v, grow_node(data, &rs, used, min_support))).collect();
    used[attr] = false;
    node.split = Some((attr, children));
    node.merge_uniform_children();
    node
}

type Partition = Vec<(u32, Vec<usize>)>;

/// C4.5's choice: the highest gain ratio among admissible attributes whose gain is at least
/// the average gain of the admissible ones.
fn best_split(
    data: &Data,
    rows: &[usize],
    used: &[bool],
    counts: &[usize],
    min_support: usize,
) -> Option<(usize, Partition)> {
    let n: f64 = counts.iter().sum::<usize>() as f64;
    let base = info(counts);
    let mut cands: Vec<(usize, f64, f64, Partition)> = Vec::new();
    for a in (0..data.n_attrs).filter(|&a| !used[a]) {
        let mut parts: std::collections::BTreeMap<u32, Vec<usize>> = std::collections::BTreeMap::new();
        for &r in rows {
            parts.entry(data.rows[r][a]).or_default().push(r);
        }
        if parts.len() < 2 {
            continue;
        }
        let sizes: Vec<(usize, Vec<usize>)> = parts
            .values()
            .map(|rs| {
                let c = sum_counts(data, rs);
                (c.iter().sum(), c)
            })
            .collect();
        if sizes.iter().filter(|(s, _)| *s >= min_support).count() < 2 {
            continue;
        }
        let rest: f64 = sizes.iter().map(|(s, c)| *s as f64 / n * info(c)).sum();
        let gain = base - rest;
        let split_info: f64 = sizes
            .iter()
            .map(|(s, _)| {
                let p = *s as f64 / n;
                -p * p.log2()
            })
            .sum();
        if gain <= 1e-10 || split_info <= 1e-10 {
            continue;
        }
        cands.push((a, gain, gain / split_info, parts.into_iter().collect()));
    }
    if cands.is_empty() {
        return None;
    }
    let avg = cands.iter().map(|c| c.1).sum::<f64>() / cands.len() as f64;
    let mut best: Option<usize> = None;
    for (i, c) in cands.iter().enumerate() {
        if c.1 + 1e-10 < avg {
            continue;
        }
        if best.is_none_or(|b| c.2 > cands[b].2 + 1e-12) {
            best = Some(i);
        }
    }
    let (a, _, _, parts) = cands.swap_remove(best.expect("the highest gain is at least the average"));
    Some((a, parts))
}

/// Pessimistic-error pruning bottom up; returns the subtree's estimated errors.
pub(crate) fn prune(node: &mut Node, cf: f64) -> f64 {
    let leaf_est = node.errors() as f64 + add_errs(node.n() as f64, node.errors() as f64, cf);
    let Some((_, children)) = &mut node.split else {
        return leaf_est;
    };
    let subtree: f64 = children.iter_mut().map(|(_, c)| prune(c, cf)).sum();
    if leaf_est <= subtree + 0.1 {
        node.split = None;
        return leaf_est;
    }
    node.merge_uniform_children();
    if node.split.is_none() {
        leaf_est
    } else {
        subtree
    }
}

/// C4.5's extra errors: `N * U_CF(e, N) - e`, with `U_CF` the upper limit of the confidence
/// interval of the error rate `e / N` at confidence factor `cf`.
pub(crate) fn add_errs(n: f64, e: f64, cf: f64) -> f64 {
    if n <= 0.0 {
        return 0.0;
    }
    if e < 1.0 {
        // Exact binomial for zero errors: (1 - U)^N = CF.
        let base = n * (1.0 - cf.powf(1.0 / n));
        if e == 0.0 {
            return base;
        }
        return base + e * (add_errs(n, 1.0, cf) - base);
    }
    if e + 0.5 >= n {
        return (n - e).max(0.0);
    }
    let z = inv_normal(1.0 - cf);
    let f = (e + 0.5) / n;
    let r = (f + z * z / (2.0 * n) + z * (f / n - f * f / n + z * z / (4.0 * n * n)).sqrt()) / (1.0 + z * z / n);
    r * n - e
}

/// The standard normal quantile (P. J. Acklam's rational approximation, relative error below
/// 1.2e-9), for `p` in (0, 1).
pub(crate) fn inv_normal(p: f64) -> f64 {
    const A: [f64; 6] = [
        -3.969683028665376e1,
        2.209460984245205e2,
        -2.759285104469687e2,
        1.38357751867269e2,
        -3.066479806614716e1,
        2.506628277459239,
    ];
    const B: [f64; 5] =
        [-5.447609879822406e1, 1.615858368580409e2, -1.556989798598866e2, 6.680131188771972e1, -1.328068155288572e1];
    const C: [f64; 6] = [
        -7.784894002430293e-3,
        -3.223964580411365e-1,
        -2.400758277161838,
        -2.549732539343734,
        4.374664141464968,
        2.938163982698783,
    ];
    const D: [f64; 4] = [7.784695709041462e-3, 3.224671290700398e-1, 2.445134137142996, 3.754408661907416];
    const LOW: f64 = 0.02425;
    let tail = |q: f64| {
        (((((C[0] * q + C[1]) * q + C[2]) * q + C[3]) * q + C[4]) * q + C[5])
            / ((((D[0] * q + D[1]) * q + D[2]) * q + D[3]) * q + 1.0)
    };
    if p < LOW {
        tail((-2.0 * p.ln()).sqrt())
    } else if p > 1.0 - LOW {
        -tail((-2.0 * (1.0 - p).ln()).sqrt())
    } else {
        let q = p - 0.5;
        let r = q * q;
        (((((A[0] * r + A[1]) * r + A[2]) * r + A[3]) * r + A[4]) * r + A[5]) * q
            / (((((B[0] * r + B[1]) * r + B[2]) * r + B[3]) * r + B[4]) * r + 1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normal_quantiles() {
        assert!((inv_normal(0.75) - 0.674_489_750_196_081_7).abs() < 1e-8);
        assert!((inv_normal(0.975) - 1.959_963_984_540_054).abs() < 1e-8);
        assert!((inv_normal(0.01) + 2.326_347_874_040_841).abs() < 1e-8);
        assert!(inv_normal(0.5).abs() < 1e-12);
    }

    #[test]
    fn pessimistic_errors_grow_with_uncertainty() {
        // Zero errors in 6: 6 * (1 - 0.25^(1/6)) = 1.2378...
        assert!((add_errs(6.0, 0.0, 0.25) - 6.0 * (1.0 - 0.25f64.powf(1.0 / 6.0))).abs() < 1e-12);
        // More data, same error rate: smaller extra error rate.
        assert!(add_errs(100.0, 10.0, 0.25) / 100.0 < add_errs(10.0, 1.0, 0.25) / 10.0);
        assert!(add_errs(10.0, 1.0, 0.1) > add_errs(10.0, 1.0, 0.25));
    }

    fn data(rows: &[(&[u32], &[usize])]) -> Data {
        Data {
            rows: rows.iter().map(|r| r.0.to_vec()).collect(),
            counts: rows.iter().map(|r| r.1.to_vec()).collect(),
            n_attrs: rows[0].0.len(),
            n_classes: rows[0].1.len(),
        }
    }

    #[test]
    fn splits_on_the_informative_attribute_and_merges_uniform_leaves() {
        // Attribute 1 decides; attribute 0 is noise.
        let d = data(&[(&[0, 0], &[5, 0]), (&[1, 0], &[5, 0]), (&[0, 1], &[0, 5]), (&[1, 1], &[0, 5])]);
        let t = grow(&d, 2);
        assert_eq!(t.split.as_ref().map(|s| s.0), Some(1));
        assert_eq!(t.paths(), vec![(vec![(1, 0)], 0), (vec![(1, 1)], 1)]);
    }

    #[test]
    fn min_support_blocks_tiny_splits() {
        let d = data(&[(&[0], &[1, 0]), (&[1], &[0, 1])]);
        assert!(grow(&d, 2).split.is_none());
        assert!(grow(&d, 1).split.is_some());
    }

    #[test]
    fn pruning_removes_a_split_that_only_fits_noise() {
        // 18 instances of class 0; a third value of attribute 0 carries one stray class-1
        // instance, which the grown tree fits with its own leaf.
        let d = data(&[(&[0], &[9, 0]), (&[1], &[9, 0]), (&[2], &[0, 1])]);
        let mut t = grow(&d, 1);
        assert!(t.split.is_some());
        prune(&mut t, 0.25);
        assert!(t.split.is_none());
        assert_eq!(t.class, 0);
    }
}
