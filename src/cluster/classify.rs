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
    /// components count (a trajectory observed in part). At each node the children's centroids
    /// are compared on the node's split dims that are known; at a node none of whose split dims
    /// is known, on all known components `0..c` instead (the centroids are means over every
    /// component, so the observed beginning still says which child the trajectory resembles;
    /// the split dims are only where the children differ most). Only with no known component
    /// at all (`c = 0`) is the larger child taken (the prior). `known = None`, or `c` at least
    /// the component count, is the full CLASSIFYTRAJ of Fig. 6.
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
                Some(c) => {
                    let split: Vec<usize> = node.dims.iter().copied().filter(|&d| d < c).collect();
                    if split.is_empty() { (0..c.min(self.components)).collect() } else { split }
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

    /// Reads a model from a JSON file; errors name the file (and line).
    pub fn read(path: &std::path::Path) -> Result<Self> {
        let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
        Self::from_json(&text).map_err(|e| match e {
            Error::Parse { line, message, .. } => Error::parse(path.display().to_string(), line, message),
            Error::Model(m) => Error::Model(format!("{}: {m}", path.display())),
            Error::Param { name, message } => Error::Param { name, message: format!("{}: {message}", path.display()) },
            e => e,
        })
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
            cluster_id: id,
            children: None,
        }
    }

    /// Root split on component 1 only; the larger child 1 goes +x then +y, the smaller child 2
    /// goes -x then -y.
    fn model() -> ClusterModel {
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
}
