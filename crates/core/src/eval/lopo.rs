//! Validation leaving one group (a participant) out: does a clustering, with parameters chosen
//! on some people, hold for a person it has never seen?
//!
//! What "evaluated on the held-out participant" means here (the demanding reading: the model
//! must transfer to new people): for each participant p in turn,
//! 1. every candidate parameter set clusters the movements of the *other* participants and is
//!    scored by the adjusted Rand index (ARI) against their known classes; the best candidate
//!    is chosen (ties: the first in the given order), so p's movements play no part in it;
//! 2. the chosen model (learned without p) classifies p's movements with CLASSIFYTRAJ, as it
//!    would classify a new person's, and the fold's figure is the ARI of those classifications
//!    against p's classes; the fold's cluster count is that model's.
//!
//! A fold fails (an error naming the participant) when the held-out person has no movements or
//! fewer than two participants are given.

use std::collections::BTreeSet;

use crate::cluster::cluster_traj;
use crate::error::{Error, Result};
use crate::eval::adjusted_rand_index;
use crate::{ClusterParams, Preprocess, Segment};

/// One candidate parameter set, with the name it is reported by.
#[derive(Clone, Debug)]
pub struct Candidate {
    pub name: String,
    pub params: ClusterParams,
}

/// One fold's outcome.
#[derive(Clone, Debug, PartialEq)]
pub struct Fold {
    /// The held-out participant.
    pub held_out: String,
    /// The candidate chosen on the other participants.
    pub chosen: String,
    /// Movements clustered (the others') and classified (the held-out person's).
    pub train: usize,
    pub test: usize,
    /// Clusters of the chosen model.
    pub clusters: usize,
    /// ARI of the chosen model on the movements it was learned on.
    pub train_ari: f64,
    /// ARI of the held-out person's movements, classified by that model.
    pub held_out_ari: f64,
}

/// [`Fold`] for every participant in `groups` (sorted), with the candidate chosen per fold.
/// `classes[i]` and `groups[i]` are the known class and the participant of `segments[i]`.
pub fn leave_one_group_out(
    segments: &[Segment],
    classes: &[String],
    groups: &[String],
    candidates: &[Candidate],
    preprocess: &Preprocess,
) -> Result<Vec<Fold>> {
    if classes.len() != segments.len() || groups.len() != segments.len() {
        let right = if classes.len() != segments.len() { classes.len() } else { groups.len() };
        return Err(Error::Lengths { what: "segments and their classes and groups", left: segments.len(), right });
    }
    if candidates.is_empty() {
        return Err(Error::Empty { what: "candidate parameters to choose from" });
    }
    let people: BTreeSet<&String> = groups.iter().collect();
    if people.len() < 2 {
        return Err(Error::param(
            "groups",
            format!("{} participant(s): leaving one out needs at least two", people.len()),
        ));
    }
    people.into_iter().map(|p| fold(segments, classes, groups, p, candidates, preprocess)).collect()
}

fn fold(
    segments: &[Segment],
    classes: &[String],
    groups: &[String],
    held_out: &str,
    candidates: &[Candidate],
    preprocess: &Preprocess,
) -> Result<Fold> {
    let (train, test): (Vec<usize>, Vec<usize>) = (0..segments.len()).partition(|&i| groups[i] != held_out);
    if train.len() < 2 || test.is_empty() {
        return Err(Error::Training {
            model: format!("participant {held_out}"),
            message: format!("{} movements of the others, {} of theirs", train.len(), test.len()),
        });
    }
    let train_segs: Vec<Segment> = train.iter().map(|&i| segments[i].clone()).collect();
    let train_classes: Vec<&String> = train.iter().map(|&i| &classes[i]).collect();
    let mut best: Option<(f64, &Candidate, crate::cluster::Clustering)> = None;
    for c in candidates {
        let cl = cluster_traj(&train_segs, &c.params, preprocess)?;
        let got: Vec<usize> = cl.assignments.iter().map(|a| a.cluster).collect();
        let ari = adjusted_rand_index(&got, &train_classes);
        if best.as_ref().is_none_or(|(b, ..)| ari > *b) {
            best = Some((ari, c, cl));
        }
    }
    let (train_ari, chosen, cl) = best.expect("at least one candidate");
    let got: Vec<usize> = test.iter().map(|&i| cl.model.classify(&segments[i])).collect::<Result<_>>()?;
    let want: Vec<&String> = test.iter().map(|&i| &classes[i]).collect();
    Ok(Fold {
        held_out: held_out.to_string(),
        chosen: chosen.name.clone(),
        train: train.len(),
        test: test.len(),
        clusters: cl.model.n_clusters,
        train_ari,
        held_out_ari: adjusted_rand_index(&got, &want),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::eval::families::{families, Family};

    #[test]
    fn folds_choose_on_the_others_and_classify_the_held_out() {
        let fams = [Family::Straight, Family::Up];
        let (segs, labels) = families(&fams, 24, 0, 5);
        let classes: Vec<String> = labels.iter().map(|f| format!("{f:?}")).collect();
        let groups: Vec<String> = (0..segs.len()).map(|i| format!("p{}", i % 3)).collect();
        let cands = [
            Candidate {
                name: "one leaf".into(),
                params: ClusterParams { min_split_size: 10_000, ..ClusterParams::default() },
            },
            Candidate { name: "default".into(), params: ClusterParams::default() },
        ];
        let folds = leave_one_group_out(&segs, &classes, &groups, &cands, &Preprocess::default()).unwrap();
        assert_eq!(folds.len(), 3);
        for f in &folds {
            assert_eq!(f.chosen, "default", "{f:?}");
            assert_eq!(f.train + f.test, segs.len());
            assert!(f.held_out_ari > 0.9, "{f:?}");
        }
        assert!(leave_one_group_out(&segs, &classes, &vec!["p".into(); segs.len()], &cands, &Preprocess::default())
            .is_err());
        assert!(leave_one_group_out(&segs, &classes[1..], &groups, &cands, &Preprocess::default()).is_err());
    }
}
