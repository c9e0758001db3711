//! Paper IV: the clustering procedure.
//!
//! [`cluster_traj`] is CLUSTERTRAJ (Fig. 5): outlier removal (eq. 12), Hopkins indices (eq. 10),
//! cohesion (eq. 11), centroid, the stopping test, and 2-means on the components with a high
//! Hopkins index (`two_means.rs`). [`ClusterModel::classify`] is CLASSIFYTRAJ (Fig. 6).

mod classify;
mod cohesion;
mod model;
mod outliers;
mod params;
mod prepared;
mod primitives;
mod stop;
mod tree;
mod two_means;

pub use classify::{Classification, ClassifyRule};
pub use cohesion::{cohesion, member_mean_distances, Cohesion, Sampling};
pub use model::{Assignment, ClusterModel, Node, MODEL_VERSION};
pub use outliers::{outliers, OutlierRule};
pub use params::{ClusterParams, ClusterParamsBuilder};
pub use prepared::Prepared;
pub use stop::{separation, SeparationParams, SplitTest, StopRule, MIN_CLUSTER_SHARE};
pub use tree::{
    cluster_steps, cluster_steps_with_progress, cluster_traj, cluster_traj_with_progress, Clustering, Progress,
};
pub use two_means::{
    split_components, two_means, SplitComponents, TwoMeans, TwoMeansParams, PRE_STARTS, SAMPLED_STARTS, WHOLE_NODE,
};
