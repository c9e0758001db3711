//! Paper III: the trajectory representation.
//!
//! A [`Segment`] is a labelled piece of a hand's motion: a sequence of 3-D points (any unit) with
//! optional per-frame shoulder positions and the observable context of the action.
//! [`Preprocess`] turns it into the paper's representation (trim, spline resampling, shoulder
//! frame, end-point alignment), and [`StepSet`] holds the step vectors delta (eq. 2) of a whole set
//! in the flat layout the clustering kernels use.

mod hand;
mod preprocess;
pub mod segmentation;
mod spline;
mod steps;

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};

pub use hand::Hand;
pub use preprocess::Preprocess;
pub use spline::{resample_natural_cubic, resample_smoothing};
pub use steps::{step_vectors, OwnedSteps, StepSet, Steps};

/// The keys of [`Segment::observables`] that the loaders write and the experiments learn from,
/// each the local name of its KnowRob property: one place for each name.
pub mod observable {
    /// The object the action acted on (`knowrob:objectActedOn`).
    pub const OBJECT_ACTED_ON: &str = "objectActedOn";
    /// The hand used (`knowrob:bodyPartsUsed`; `LeftHand` or `RightHand`).
    pub const BODY_PARTS_USED: &str = "bodyPartsUsed";
    /// The task of a motion-capture recording (its labels' `task`, e.g. `ReachForward`).
    pub const TASK: &str = "task";
}

/// A 3-D point.
pub type Point = [f64; 3];

/// Where a segment came from in a recorded episode (TUM Kitchen layout).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct SegmentSource {
    /// Episode name, e.g. `0-3`.
    pub episode: String,
    /// `lefthand` or `righthand`, as in labels.csv.
    pub hand: String,
    /// First `instance` of the labelled segment (before trimming).
    pub start: i64,
    /// Last `instance` of the labelled segment (before trimming).
    pub end: i64,
}

/// One labelled trajectory segment (one line of the segments JSON Lines format).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Segment {
    /// Unique id of the segment.
    pub id: String,
    /// Action class local name, e.g. `Reaching`.
    #[serde(default)]
    pub action: String,
    /// Hand positions, one per frame.
    pub points: Vec<Point>,
    /// Left shoulder (SBL) per frame, if known.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub left_shoulder: Option<Vec<Point>>,
    /// Right shoulder (SBR) per frame, if known.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub right_shoulder: Option<Vec<Point>>,
    /// Observable context: property local name -> value (class local name or literal).
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub observables: BTreeMap<String, String>,
    /// Origin in a recorded episode, when loaded from one.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub source: Option<SegmentSource>,
}

/// The fewest points a segment may have.
pub const MIN_POINTS: usize = 4;

impl Segment {
    /// A segment with just an id and points.
    pub fn new(id: impl Into<String>, points: Vec<Point>) -> Self {
        Segment {
            id: id.into(),
            action: String::new(),
            points,
            left_shoulder: None,
            right_shoulder: None,
            observables: BTreeMap::new(),
            source: None,
        }
    }

    /// Checks the invariants every algorithm relies on: at least [`MIN_POINTS`] points, all
    /// coordinates finite, shoulder arrays (if any) of one position per point, both or neither.
    pub fn validate(&self) -> Result<()> {
        let err = |message: String| Err(Error::Segment { id: self.id.clone(), message });
        if self.points.len() < MIN_POINTS {
            return err(format!("points: {} points, at least {MIN_POINTS} are needed", self.points.len()));
        }
        let arrays = [
            ("points", Some(&self.points)),
            ("left_shoulder", self.left_shoulder.as_ref()),
            ("right_shoulder", self.right_shoulder.as_ref()),
        ];
        for (field, arr) in arrays {
            let Some(arr) = arr else { continue };
            if arr.len() != self.points.len() {
                return err(format!("{field}: {} positions, but there are {} points", arr.len(), self.points.len()));
            }
            if let Some((i, p)) = arr.iter().enumerate().find(|(_, p)| p.iter().any(|v| !v.is_finite())) {
                return err(format!("{field}[{i}]: non-finite coordinate {p:?}"));
            }
        }
        if self.left_shoulder.is_some() != self.right_shoulder.is_some() {
            return err("left_shoulder and right_shoulder must be given together".into());
        }
        Ok(())
    }
}
