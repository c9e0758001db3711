//! Fig. 6: CLASSIFYTRAJ, unseen trajectories down the tree.

use super::model::{ClusterModel, Node};
use super::two_means::Centroid;
use crate::error::{Error, Result};
use crate::trajectory::{step_vectors, Point, Segment, StepSet};

/// Where an unseen trajectory ended up.
#[derive(Clone, Debug, PartialEq)]
pub struct Classification {
    /// The leaf's cluster id.
    pub cluster: usize,
    /// The decisions taken from the root: `false` = left, `true` = right.
    pub path: Vec<bool>,
    /// At each decision, how clearly the trajectory chose: `(d_other - d_chosen)`, in `[0, 1]`.
    pub margins: Vec<f64>,
}

impl ClusterModel {
    /// CLASSIFYTRAJ of a raw segment: preprocessed as the training data was.
    pub fn classify(&self, seg: &Segment) -> Result<usize> {
        Ok(self.classify_detailed(seg, None)?.cluster)
    }

    /// CLASSIFYTRAJ with the path taken. With `known = Some(c)` only the first `c` step
    /// components count (a trajectory observed in part): at a node whose dims are all unknown
    /// the larger child is taken (the prior).
    pub fn classify_detailed(&self, seg: &Segment, known: Option<usize>) -> Result<Classification> {
        let pts = self.preprocess.apply(seg)?;
        self.classify_points(&pts, known).map_err(|e| match e {
            Error::Model(m) => Error::Segment { id: seg.id.clone(), message: m },
            e => e,
        })
    }

    /// CLASSIFYTRAJ of an already preprocessed trajectory.
    pub fn classify_points(&self, pts: &[Point], known: Option<usize>) -> Result<Classification> {
        if pts.len() != self.components + 1 {
            return Err(Error::Model(format!(
                "{} points after preprocessing, the model has {} per trajectory",
                pts.len(),
                self.components + 1
            )));
        }
        let mut one = StepSet::with_components(self.components);
        one.push(&step_vectors(pts));
        Ok(self.classify_in(&one, 0, known))
    }

    /// CLASSIFYTRAJ of trajectory `i` of a step set with the model's component count.
    pub fn classify_in(&self, set: &StepSet, i: usize, known: Option<usize>) -> Classification {
        assert_eq!(set.components(), self.components, "step set and model disagree on components");
        let metric = self.params.metric;
        let mut node: &Node = &self.root;
        let mut path = Vec::new();
        let mut margins = Vec::new();
        while let Some(ch) = &node.children {
            let dims: Vec<usize> = match known {
                Some(c) => node.dims.iter().copied().filter(|&d| d < c).collect(),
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
            path.push(right);
            node = &ch[usize::from(right)];
        }
        Classification { cluster: node.cluster_id.expect("leaves carry cluster ids"), path, margins }
    }

    /// The leaf with cluster id `id`.
    pub fn leaf(&self, id: usize) -> Option<&Node> {
        self.root.leaves().into_iter().find(|n| n.cluster_id == Some(id))
    }

    /// Reads a model from JSON, checking its version and shape.
    pub fn from_json(text: &str) -> Result<Self> {
        let m: ClusterModel =
            serde_json::from_str(text).map_err(|e| Error::parse("model", e.line(), format!("column {}: {}", e.column(), crate::io::json_message(&e))))?;
        if m.version != super::MODEL_VERSION {
            return Err(Error::Model(format!("model version {} is not supported (expected {})", m.version, super::MODEL_VERSION)));
        }
        m.preprocess.validate()?;
        m.check()?;
        Ok(m)
    }

    /// The model as pretty JSON (byte-identical for identical trees).
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).expect("models serialise")
    }

    /// Structural checks of a loaded model: every inner node has dims inside the component
    /// range and centroids of the right length; leaf ids are 1..=n_clusters, each once.
    pub fn check(&self) -> Result<()> {
        let mut ids = Vec::new();
        for n in self.root.walk() {
            if n.centroid_steps.len() != self.components {
                return Err(Error::Model(format!("a node has {} centroid steps, expected {}", n.centroid_steps.len(), self.components)));
            }
            match (&n.children, n.cluster_id) {
                (Some(_), _) if n.dims.is_empty() || n.dims.iter().any(|&d| d >= self.components) => {
                    return Err(Error::Model(format!("an inner node has dims {:?} outside 0..{}", n.dims, self.components)));
                }
                (None, Some(id)) => ids.push(id),
                (None, None) => return Err(Error::Model("a leaf has no cluster id".into())),
                _ => {}
            }
        }
        ids.sort_unstable();
        if ids != (1..=self.n_clusters).collect::<Vec<_>>() {
            return Err(Error::Model(format!("leaf ids {ids:?} are not 1..={}", self.n_clusters)));
        }
        Ok(())
    }
}
