//! The clustering tree of Fig. 5 as a serialisable model.

use serde::{Deserialize, Serialize};

use super::ClusterParams;
use crate::error::{Error, Result};
use crate::promp::Promp;
use crate::trajectory::{Point, Preprocess};

/// Version of the model's JSON layout.
pub const MODEL_VERSION: u32 = 1;

/// A learned clustering tree with everything needed to classify unseen segments.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ClusterModel {
    /// JSON layout version ([`MODEL_VERSION`]).
    pub version: u32,
    /// Action class the model was learned for, if any.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub action: Option<String>,
    /// Preprocessing applied to every segment (also to unseen ones).
    pub preprocess: Preprocess,
    /// Parameters the tree was built with.
    pub params: ClusterParams,
    /// Step vectors per trajectory.
    pub components: usize,
    /// Number of leaves (cluster ids are `1..=n_clusters`).
    pub n_clusters: usize,
    /// The tree.
    pub root: Node,
    /// The probabilistic movement primitive of every cluster (`promps[k - 1]` is cluster k's),
    /// learned from the leaf's members (those its centroid is the mean of; [`crate::promp`]).
    /// Empty in a model learned without them (`promp_basis` 0, or a model file older than them).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub promps: Vec<Promp>,
}

impl ClusterModel {
    /// Checks a model read back from a file or a store: its layout version, its preprocessing
    /// and parameters, and its tree ([`ClusterModel::check`]).
    pub fn validate(&self) -> Result<()> {
        if self.version != MODEL_VERSION {
            return Err(Error::InvalidModel {
                message: format!("model version {} is not supported (expected {MODEL_VERSION})", self.version),
            });
        }
        self.preprocess.validate()?;
        self.params.validate()?;
        self.check()?;
        self.check_promps()
    }

    /// The primitive of cluster `k`, if the model has primitives.
    pub fn promp(&self, k: usize) -> Option<&Promp> {
        k.checked_sub(1).and_then(|i| self.promps.get(i))
    }

    /// The primitives, if any, are one per cluster, each valid ([`Promp::validate`]).
    pub fn check_promps(&self) -> Result<()> {
        if self.promps.is_empty() {
            return Ok(());
        }
        if self.promps.len() != self.n_clusters {
            return Err(Error::InvalidModel {
                message: format!("{} primitives for {} clusters", self.promps.len(), self.n_clusters),
            });
        }
        for (i, p) in self.promps.iter().enumerate() {
            p.validate(&format!("the primitive of cluster {}", i + 1))?;
        }
        Ok(())
    }

    /// Structural checks of a loaded model: every inner node has dims inside the component
    /// range and centroids of the right length; leaf ids are 1..=n_clusters, each once.
    pub fn check(&self) -> Result<()> {
        let mut ids = Vec::new();
        for n in self.root.walk() {
            if n.centroid_steps.len() != self.components {
                return Err(Error::InvalidModel {
                    message: format!(
                        "a node has {} centroid steps, expected {}",
                        n.centroid_steps.len(),
                        self.components
                    ),
                });
            }
            match (&n.children, n.cluster_id) {
                (Some(_), _) if n.dims.is_empty() || n.dims.iter().any(|&d| d >= self.components) => {
                    return Err(Error::InvalidModel {
                        message: format!("an inner node has dims {:?} outside 0..{}", n.dims, self.components),
                    });
                }
                (None, Some(id)) => ids.push(id),
                (None, None) => return Err(Error::InvalidModel { message: "a leaf has no cluster id".into() }),
                _ => {}
            }
        }
        ids.sort_unstable();
        if ids != (1..=self.n_clusters).collect::<Vec<_>>() {
            return Err(Error::InvalidModel { message: format!("leaf ids {ids:?} are not 1..={}", self.n_clusters) });
        }
        Ok(())
    }

    /// The cohesion below which the tree made a node a leaf (Fig. 5 step 5): the paper's
    /// absolute threshold, or with [`StopRule::Relative`](super::StopRule) the share of the
    /// root's cohesion (stored in the root node) above the floor, as the build computed it.
    pub fn cohesion_threshold(&self) -> f64 {
        super::stop::cohesion_threshold(&self.params, self.root.cohesion)
    }
}

/// One node of the clustering tree.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Node {
    /// Trajectories in the node after outlier removal.
    pub size: usize,
    /// Cohesion (eq. 11) of those trajectories.
    pub cohesion: f64,
    /// Bound on the cohesion's error: 0 when exact, else three standard errors of the estimate.
    pub cohesion_error: f64,
    /// Hopkins index of every component (eq. 10).
    pub hopkins: Vec<f64>,
    /// Centroid as step vectors (component-wise mean of delta).
    pub centroid_steps: Vec<Point>,
    /// Centroid as points (component-wise mean of the preprocessed points).
    pub centroid_points: Vec<Point>,
    /// Ids of the trajectories this node removed as outliers (eq. 12).
    pub outliers: Vec<String>,
    /// The components used to split (empty for a leaf).
    pub dims: Vec<usize>,
    /// The separation test of the node's 2-means split ([`StopRule::Separation`](super::StopRule)):
    /// the statistic and its reference, and whether the split was made. None where the test did
    /// not run (the paper's rule, or a node that stopped before splitting).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub split_test: Option<super::SplitTest>,
    /// Cluster id of a leaf (numbered in the order leaves are created, from 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cluster_id: Option<usize>,
    /// Left and right subtree of an inner node.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub children: Option<Box<[Node; 2]>>,
}

impl Node {
    /// True for a leaf.
    pub fn is_leaf(&self) -> bool {
        self.children.is_none()
    }

    /// The number of leaves of the subtree.
    pub fn leaf_count(&self) -> usize {
        match &self.children {
            None => 1,
            Some(ch) => ch[0].leaf_count() + ch[1].leaf_count(),
        }
    }

    /// All nodes, depth first, pre-order.
    pub fn walk(&self) -> Vec<&Node> {
        let mut out = vec![self];
        if let Some(ch) = &self.children {
            out.extend(ch[0].walk());
            out.extend(ch[1].walk());
        }
        out
    }

    /// The leaves, in cluster id order.
    pub fn leaves(&self) -> Vec<&Node> {
        let mut l: Vec<&Node> = self.walk().into_iter().filter(|n| n.is_leaf()).collect();
        l.sort_by_key(|n| n.cluster_id);
        l
    }
}

/// The cluster of one input segment.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Assignment {
    /// Segment id.
    pub id: String,
    /// Leaf cluster id.
    pub cluster: usize,
    /// True when a node removed the segment as an outlier (eq. 12); its cluster is then the one
    /// CLASSIFYTRAJ gives it with the finished tree, as for an unseen segment.
    pub outlier: bool,
}
