//! Does the clustering hold as the number of people grows (issue 22)? The same movement classes
//! performed by more people should give about as many clusters, with about as few outliers.
//!
//! Two studies, both printed by `cargo run --release -p howmodels-cli --example stability`
//! (docs/mocap.md has the figures) and asserted by the tests:
//! - [`subsets`]: every non-empty subset of the participants of a labelled set (the shared
//!   UE-ADL recordings: 15 subsets of 1-4 people), clustered alone;
//! - [`simulated`]: the simulator's Reaching at 4, 8, 16 subjects (five episodes each; beyond
//!   the roster, people with personal ways of reaching, `howmodels_synth::Subject::population`).
//!
//! Each row gives the movements, the classes, the clusters and whether they are within a factor
//! 1.5 of the classes, the ARI against the classes, and the share of movements eq. 12 called
//! outliers.

use std::collections::BTreeSet;
use std::fmt::Write as _;

use crate::error::Result;
use howmodels_core::cluster::cluster_traj;
use howmodels_core::eval::adjusted_rand_index;
use howmodels_core::{ClusterParams, Preprocess, Segment};

/// One clustered set.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    /// What was clustered (the people, or the simulator's subjects and seed).
    pub name: String,
    /// Movements.
    pub n: usize,
    /// Known classes among them.
    pub classes: usize,
    /// Clusters found.
    pub clusters: usize,
    /// Adjusted Rand index of the clusters against the classes.
    pub ari: f64,
    /// Movements eq. 12 removed as outliers at some node.
    pub outliers: usize,
    /// Where it is known which movements are outliers (the simulator's tracking glitches):
    /// how many are, and how many of those eq. 12 removed.
    pub known_outliers: Option<(usize, usize)>,
}

impl Row {
    /// True when the cluster count is within a factor `f` of the class count.
    pub fn within(&self, f: f64) -> bool {
        let (k, c) = (self.clusters as f64, self.classes as f64);
        k <= f * c && k * f >= c
    }

    /// The share of the movements called outliers.
    pub fn outlier_share(&self) -> f64 {
        self.outliers as f64 / self.n.max(1) as f64
    }
}

/// Clusters `segments` (whose known classes are `classes`, and, where known, which are
/// outliers) at `params` into a [`Row`].
pub fn row(
    name: String,
    segments: &[Segment],
    classes: &[String],
    outliers: Option<&[bool]>,
    params: &ClusterParams,
) -> Result<Row> {
    let c = cluster_traj(segments, params, &Preprocess::default())?;
    let got: Vec<usize> = c.assignments.iter().map(|a| a.cluster).collect();
    let known_outliers = outliers.map(|o| {
        let flagged = c.assignments.iter().zip(o).filter(|(a, &o)| a.outlier && o).count();
        (o.iter().filter(|&&o| o).count(), flagged)
    });
    Ok(Row {
        name,
        n: segments.len(),
        classes: classes.iter().collect::<BTreeSet<_>>().len(),
        clusters: c.model.n_clusters,
        ari: adjusted_rand_index(&got, classes),
        outliers: c.assignments.iter().filter(|a| a.outlier).count(),
        known_outliers,
    })
}

/// Every non-empty subset of the groups (`groups[i]` is segment i's participant), clustered
/// alone at `params`, smallest subsets first.
pub fn subsets(
    segments: &[Segment],
    classes: &[String],
    groups: &[String],
    params: &ClusterParams,
) -> Result<Vec<Row>> {
    let people: Vec<&String> = groups.iter().collect::<BTreeSet<_>>().into_iter().collect();
    let mut masks: Vec<u32> = (1..1u32 << people.len()).collect();
    masks.sort_by_key(|m| (m.count_ones(), *m));
    masks
        .into_iter()
        .map(|m| {
            let chosen: Vec<&str> =
                people.iter().enumerate().filter(|(k, _)| m >> k & 1 == 1).map(|(_, p)| p.as_str()).collect();
            let keep: Vec<usize> = (0..segments.len()).filter(|&i| chosen.contains(&groups[i].as_str())).collect();
            let segs: Vec<Segment> = keep.iter().map(|&i| segments[i].clone()).collect();
            let cls: Vec<String> = keep.iter().map(|&i| classes[i].clone()).collect();
            row(chosen.join("+"), &segs, &cls, None, params)
        })
        .collect()
}

/// The simulator's Reaching movements of `subjects` people (five episodes each) with `seed`,
/// clustered at `params`; the classes are the generating families, the known outliers the
/// movements with a tracking glitch of the moving hand's wrist.
pub fn simulated(subjects: usize, seed: u64, params: &ClusterParams) -> Result<Row> {
    use howmodels_synth::{skeleton, HandLabel};
    let p = howmodels_synth::SynthParams { episodes: 5 * subjects, subjects, seed, ..Default::default() };
    let ds = howmodels_synth::generate(&p)?;
    let mut segs = Vec::new();
    let mut classes = Vec::new();
    let mut glitched = Vec::new();
    for e in &ds.episodes {
        for s in e.segments.iter().filter(|s| s.action == HandLabel::Reaching) {
            let wrist = skeleton::arm_joints(s.hand)[3];
            segs.push(e.to_segment(s));
            classes.push(s.family.to_string());
            glitched.push(e.glitches.iter().any(|g| g.joint == wrist && g.start <= s.end && g.end >= s.start));
        }
    }
    row(format!("{subjects} subjects, seed {seed}"), &segs, &classes, Some(&glitched), params)
}

/// The rows as a table.
pub fn table(rows: &[Row]) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{:<28}{:>6}{:>9}{:>10}{:>8}{:>8}{:>10}  glitched (removed)",
        "set", "n", "classes", "clusters", "1.5x", "ARI", "outliers"
    );
    for r in rows {
        let known = r.known_outliers.map(|(k, f)| format!("  {k} ({f})")).unwrap_or_default();
        let _ = writeln!(
            s,
            "{:<28}{:>6}{:>9}{:>10}{:>8}{:>8.3}{:>9.1}%{known}",
            r.name,
            r.n,
            r.classes,
            r.clusters,
            if r.within(1.5) { "yes" } else { "NO" },
            r.ari,
            100.0 * r.outlier_share()
        );
    }
    s
}
