//! Fig. 6: CLASSIFYTRAJ, unseen trajectories down the tree.
//!
//! Two rules ([`ClassifyRule`]): the paper's descent comparing the children's centroids on each
//! node's d split components, and (the default) the nearest leaf centroid by d_tau over all
//! components. Both also place the outliers CLUSTERTRAJ removed (eq. 12) in the subtree of the
//! node that removed them.

use serde::{Deserialize, Serialize};

use super::model::{ClusterModel, Node};
use super::two_means::Centroid;
use crate::error::{Error, Result};
use crate::metric::Metric;
use crate::trajectory::{step_vectors, OwnedSteps, Point, Segment, StepSet};

/// How CLASSIFYTRAJ picks the leaf of a trajectory.
///
/// Fig. 6 walks from the root and, at each node, compares the trajectory with the two
/// children's centroids on that node's d split components only. Those components are where the
/// children differ most on average, but five components of one trajectory are few: a tracking
/// glitch or a trajectory from the tail of its cluster (what eq. 12 removes) is easily sent the
/// wrong way. Measured on the four noisy families (`examples/classify_rules.rs`, n = 10,000,
/// seed 0): of the 894 outliers CLUSTERTRAJ removed, Fig. 6 put 817 in their family's cluster
/// and the nearest leaf centroid on all 99 components 894 (ARI 0.980 -> 1.000); of 4,000 unseen
/// trajectories (10 % glitched) Fig. 6 classified 94.6 % right (a descent comparing the
/// children on all components, measured once, 97.5 %), the nearest leaf 100 %. So the nearest
/// leaf is the default, and `Tree` keeps the paper's rule.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ClassifyRule {
    /// The leaf whose centroid is nearest by d_tau over all (known) components.
    #[default]
    NearestLeaf,
    /// Fig. 6 verbatim: down the tree, comparing the children on the node's split components.
    Tree,
}

impl std::str::FromStr for ClassifyRule {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        match s {
            "nearest-leaf" | "nearest" => Ok(ClassifyRule::NearestLeaf),
            "tree" | "fig6" => Ok(ClassifyRule::Tree),
            _ => Err(format!("unknown classify rule `{s}` (nearest-leaf | tree)")),
        }
    }
}

/// Where a trajectory lands in a (sub)tree.
pub(crate) struct Route<'a> {
    /// The leaf.
    pub leaf: &'a Node,
    /// Its index among the subtree's leaves in pre-order (Fig. 5's numbering).
    pub index: usize,
    /// From the subtree's root: `false` = left, `true` = right.
    pub path: Vec<bool>,
    /// See [`Classification::margins`].
    pub margins: Vec<f64>,
}

/// CLASSIFYTRAJ by `rule` in the subtree `root`, for any number of trajectories: the leaves'
/// centroids are prepared once.
pub(crate) struct Router<'a> {
    root: &'a Node,
    metric: Metric,
    rule: ClassifyRule,
    /// With [`ClassifyRule::NearestLeaf`]: the leaves in pre-order, their paths and centroids.
    leaves: Vec<(&'a Node, Vec<bool>, OwnedSteps)>,
}

impl<'a> Router<'a> {
    pub fn new(root: &'a Node, metric: Metric, rule: ClassifyRule) -> Self {
        let mut leaves = Vec::new();
        if rule == ClassifyRule::NearestLeaf {
            collect_leaves(root, &mut Vec::new(), &mut leaves);
        }
        let leaves = leaves.into_iter().map(|(n, path)| (n, path, OwnedSteps::from_steps(&n.centroid_steps))).collect();
        Router { root, metric, rule, leaves }
    }

    /// Trajectory `i` of `set`; `known` as in [`ClusterModel::classify_detailed`].
    pub fn route(&self, set: &StepSet, i: usize, known: Option<usize>) -> Route<'a> {
        match self.rule {
            ClassifyRule::Tree => descend(self.root, set, i, self.metric, known),
            ClassifyRule::NearestLeaf => nearest_leaf(&self.leaves, set, i, self.metric, known),
        }
    }
}

/// Fig. 6, with the partial-trajectory fallback documented at
/// [`ClusterModel::classify_detailed`].
fn descend<'a>(root: &'a Node, set: &StepSet, i: usize, metric: Metric, known: Option<usize>) -> Route<'a> {
    let components = set.components();
    let (mut node, mut index) = (root, 0);
    let (mut path, mut margins) = (Vec::new(), Vec::new());
    while let Some(ch) = &node.children {
        let dims: Vec<usize> = match known {
            Some(c) => {
                let split: Vec<usize> = node.dims.iter().copied().filter(|&d| d < c).collect();
                if split.is_empty() {
                    (0..c.min(components)).collect()
                } else {
                    split
                }
            }
            None => node.dims.clone(),
        };
        let right = if dims.is_empty() {
            margins.push(0.0);
            ch[1].size > ch[0].size
        } else {
            let l = Centroid::from_steps(&ch[0].centroid_steps).distance(metric, &dims, set, i);
            let r = Centroid::from_steps(&ch[1].centroid_steps).distance(metric, &dims, set, i);
            margins.push(f64::from((l - r).abs()));
            r < l
        };
        if right {
            index += ch[0].leaf_count();
        }
        path.push(right);
        node = &ch[usize::from(right)];
    }
    Route { leaf: node, index, path, margins }
}

/// The leaf of the subtree whose centroid is nearest on the known components (all with
/// `known = None`; ties go to the earlier leaf). With no known component the largest leaf is
/// taken (the prior). The one margin is the runner-up's distance minus the nearest's.
fn nearest_leaf<'a>(
    leaves: &[(&'a Node, Vec<bool>, OwnedSteps)],
    set: &StepSet,
    i: usize,
    metric: Metric,
    known: Option<usize>,
) -> Route<'a> {
    let c = known.unwrap_or(usize::MAX).min(set.components());
    let t = set.view(i).prefix(c);
    let mut best: Option<(usize, f32)> = None;
    let mut second = f32::INFINITY;
    for (k, (leaf, _, centroid)) in leaves.iter().enumerate() {
        let d = if c == 0 {
            // The prior: the larger the leaf, the "nearer".
            -(leaf.size as f32)
        } else {
            metric.distance(t, centroid.view().prefix(c))
        };
        match best {
            Some((_, bd)) if d >= bd => second = second.min(d),
            _ => {
                if let Some((_, bd)) = best {
                    second = second.min(bd);
                }
                best = Some((k, d));
            }
        }
    }
    let (k, d) = best.expect("a tree has at least one leaf");
    let (leaf, path, _) = &leaves[k];
    let margin = if c == 0 || !second.is_finite() { 0.0 } else { f64::from(second - d) };
    Route { leaf, index: k, path: path.clone(), margins: vec![margin] }
}

/// The leaves of `node` in pre-order with their paths.
fn collect_leaves<'a>(node: &'a Node, path: &mut Vec<bool>, out: &mut Vec<(&'a Node, Vec<bool>)>) {
    match &node.children {
        None => out.push((node, path.clone())),
        Some(ch) => {
            for (side, child) in ch.iter().enumerate() {
                path.push(side == 1);
                collect_leaves(child, path, out);
                path.pop();
            }
        }
    }
}

/// Where an unseen trajectory ended up.
#[derive(Clone, Debug, PartialEq)]
pub struct Classification {
    /// The leaf's cluster id.
    pub cluster: usize,
    /// The decisions taken from the root: `false` = left, `true` = right.
    pub path: Vec<bool>,
    /// How clearly the trajectory chose, in `[0, 1]`: with [`ClassifyRule::Tree`] one value per
    /// decision, `d_other - d_chosen`; with [`ClassifyRule::NearestLeaf`] one value, the
    /// runner-up leaf's distance minus the nearest's (0 for a one-leaf tree).
    pub margins: Vec<f64>,
}

impl ClusterModel {
    /// CLASSIFYTRAJ of a raw segment: preprocessed as the training data was.
    pub fn classify(&self, seg: &Segment) -> Result<usize> {
        Ok(self.classify_detailed(seg, None)?.cluster)
    }

    /// CLASSIFYTRAJ with the path taken. With `known = Some(c)` only the first `c` step
    /// components count (a trajectory observed in part). [`ClassifyRule::NearestLeaf`] compares
    /// the leaves on those components. [`ClassifyRule::Tree`]: at each node the children's centroids
    /// are compared on the node's split dims that are known; at a node none of whose split dims
    /// is known, on all known components `0..c` instead (the centroids are means over every
    /// component, so the observed beginning still says which child the trajectory resembles;
    /// the split dims are only where the children differ most). Only with no known component
    /// at all (`c = 0`) is the larger child taken (the prior). `known = None`, or `c` at least
    /// the component count, is the full rule (with `Tree`, Fig. 6 itself).
    pub fn classify_detailed(&self, seg: &Segment, known: Option<usize>) -> Result<Classification> {
        let pts = self.preprocess.apply(seg)?;
        self.classify_points(&pts, known).map_err(|e| match e {
            e @ Error::Points { .. } => Error::segment(seg.id.clone(), e.to_string()),
            e => e,
        })
    }

    /// CLASSIFYTRAJ of an already preprocessed trajectory.
    pub fn classify_points(&self, pts: &[Point], known: Option<usize>) -> Result<Classification> {
        if pts.len() != self.components + 1 {
            return Err(Error::Points { found: pts.len(), expected: self.components + 1 });
        }
        let mut one = StepSet::with_components(self.components);
        one.push(&step_vectors(pts));
        Ok(self.classify_in(&one, 0, known))
    }

    /// CLASSIFYTRAJ of trajectory `i` of a step set with the model's component count, by the
    /// model's [`ClassifyRule`].
    pub fn classify_in(&self, set: &StepSet, i: usize, known: Option<usize>) -> Classification {
        assert_eq!(set.components(), self.components, "step set and model disagree on components");
        let r = Router::new(&self.root, self.params.metric, self.params.classify).route(set, i, known);
        Classification {
            cluster: r.leaf.cluster_id.expect("leaves carry cluster ids"),
            path: r.path,
            margins: r.margins,
        }
    }

    /// The leaf with cluster id `id`.
    pub fn leaf(&self, id: usize) -> Option<&Node> {
        self.root.leaves().into_iter().find(|n| n.cluster_id == Some(id))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cluster::{ClusterParams, MODEL_VERSION};
    use crate::Preprocess;

    fn node(size: usize, steps: Vec<Point>, id: Option<usize>) -> Node {
        Node {
            size,
            cohesion: 0.1,
            cohesion_error: 0.0,
            hopkins: vec![0.5, 0.5],
            centroid_points: vec![[0.0; 3]; steps.len() + 1],
            centroid_steps: steps,
            outliers: vec![],
            dims: vec![],
            split_test: None,
            cluster_id: id,
            children: None,
        }
    }

    /// Root split on component 1 only; the larger child 1 goes +x then +y, the smaller child 2
    /// goes -x then -y.
    fn model() -> ClusterModel {
        ClusterModel {
            params: ClusterParams { classify: ClassifyRule::Tree, ..ClusterParams::default() },
            ..nearest_model()
        }
    }

    fn nearest_model() -> ClusterModel {
        let big = node(20, vec![[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]], Some(1));
        let small = node(5, vec![[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]], Some(2));
        let root = Node { dims: vec![1], children: Some(Box::new([big, small])), ..node(25, vec![[0.0; 3]; 2], None) };
        ClusterModel {
            version: MODEL_VERSION,
            action: None,
            preprocess: Preprocess::default(),
            params: ClusterParams::default(),
            components: 2,
            n_clusters: 2,
            root,
            promps: Vec::new(),
        }
    }

    #[test]
    fn unknown_split_dims_fall_back_to_the_known_components() {
        let m = model();
        // Starts like the small child (-x), ends like the big one (+y).
        let pts = [[0.0, 0.0, 0.0], [-1.0, 0.0, 0.0], [-1.0, 1.0, 0.0]];
        // The split dim 1 is unknown with one known component: component 0 decides.
        let c = m.classify_points(&pts, Some(1)).unwrap();
        assert_eq!(c.cluster, 2);
        assert!(c.margins[0] > 0.0, "{c:?}");
        // Nothing known: the prior, the larger child.
        assert_eq!(m.classify_points(&pts, Some(0)).unwrap().cluster, 1);
        // Split dim known, or the whole trajectory: the split dim alone decides, as before.
        assert_eq!(m.classify_points(&pts, Some(2)).unwrap().cluster, 1);
        assert_eq!(m.classify_points(&pts, None).unwrap(), m.classify_points(&pts, Some(5)).unwrap());
        assert_eq!(m.classify_points(&pts, None).unwrap().cluster, 1);
        // A beginning like the big child's follows it.
        let pts = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, -1.0, 0.0]];
        assert_eq!(m.classify_points(&pts, Some(1)).unwrap().cluster, 1);
        assert_eq!(m.classify_points(&pts, None).unwrap().cluster, 2);
    }

    #[test]
    fn nearest_leaf_uses_every_component() {
        let m = nearest_model();
        // Component 0 like the small child (-x), component 1 (+x, a little +y) about orthogonal
        // to both: all components make it the small child's although the split dim 1 alone is
        // (just) nearer the big child.
        let pts = [[0.0, 0.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 0.01, 0.0]];
        let c = m.classify_points(&pts, None).unwrap();
        assert_eq!(c.cluster, 2, "{c:?}");
        assert_eq!(c.path, vec![true]);
        assert_eq!(c.margins.len(), 1);
        assert!(c.margins[0] > 0.2, "{c:?}");
        // The paper's descent decides on dim 1 alone: the big child.
        assert_eq!(model().classify_points(&pts, None).unwrap().cluster, 1);
        // Known prefix: component 0 alone, the small child; nothing known: the larger leaf.
        assert_eq!(m.classify_points(&pts, Some(1)).unwrap().cluster, 2);
        let prior = m.classify_points(&pts, Some(0)).unwrap();
        assert_eq!((prior.cluster, prior.path.clone(), prior.margins.clone()), (1, vec![false], vec![0.0]));
    }

    #[test]
    fn rules_parse_and_serialise() {
        assert_eq!("tree".parse::<ClassifyRule>().unwrap(), ClassifyRule::Tree);
        assert_eq!("nearest-leaf".parse::<ClassifyRule>().unwrap(), ClassifyRule::NearestLeaf);
        assert!("nearest-neighbour".parse::<ClassifyRule>().unwrap_err().contains("nearest-leaf | tree"));
        assert_eq!(serde_json::to_string(&ClassifyRule::NearestLeaf).unwrap(), "\"nearest-leaf\"");
    }
}
