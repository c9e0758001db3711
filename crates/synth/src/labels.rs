//! The label vocabularies and the labelled segments of an episode.

use super::kitchen::Obj;
use super::subject::Hand;

/// The hand action labels of labels.csv (KnowRob class local names).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[allow(missing_docs)]
pub enum HandLabel {
    Reaching,
    TakingSomething,
    LoweringAnObject,
    ReleasingGraspOfSomething,
    OpeningADoor,
    ClosingADoor,
    OpeningADrawer,
    ClosingADrawer,
    CarryingWhileLocomoting,
}

impl HandLabel {
    /// Every hand label.
    pub const ALL: [HandLabel; 9] = [
        HandLabel::Reaching,
        HandLabel::TakingSomething,
        HandLabel::LoweringAnObject,
        HandLabel::ReleasingGraspOfSomething,
        HandLabel::OpeningADoor,
        HandLabel::ClosingADoor,
        HandLabel::OpeningADrawer,
        HandLabel::ClosingADrawer,
        HandLabel::CarryingWhileLocomoting,
    ];

    /// The class local name.
    pub fn as_str(self) -> &'static str {
        match self {
            HandLabel::Reaching => "Reaching",
            HandLabel::TakingSomething => "TakingSomething",
            HandLabel::LoweringAnObject => "LoweringAnObject",
            HandLabel::ReleasingGraspOfSomething => "ReleasingGraspOfSomething",
            HandLabel::OpeningADoor => "OpeningADoor",
            HandLabel::ClosingADoor => "ClosingADoor",
            HandLabel::OpeningADrawer => "OpeningADrawer",
            HandLabel::ClosingADrawer => "ClosingADrawer",
            HandLabel::CarryingWhileLocomoting => "CarryingWhileLocomoting",
        }
    }
}

/// The trunk labels of labels.csv; every frame has one.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[allow(missing_docs)]
pub enum TrunkLabel {
    StandingStill,
    HumanWalkingProcess,
}

impl TrunkLabel {
    /// The class local name.
    pub fn as_str(self) -> &'static str {
        match self {
            TrunkLabel::StandingStill => "StandingStill",
            TrunkLabel::HumanWalkingProcess => "HumanWalkingProcess",
        }
    }
}

/// One labelled hand segment: a maximal run of frames with one label in labels.csv.
#[derive(Clone, Debug, PartialEq)]
pub struct LabelledSegment {
    /// The hand.
    pub hand: Hand,
    /// The label.
    pub action: HandLabel,
    /// First frame of the label run (= `instance`), after boundary noise.
    pub start: usize,
    /// Last frame of the label run, inclusive.
    pub end: usize,
    /// First and last frame of the motion that generated it (the true boundaries).
    pub motion: (usize, usize),
    /// The object acted on (ground truth).
    pub object: Obj,
    /// Whether objects.csv names the object during this segment. Only `Reaching` segments for
    /// an object may leave it empty (the loader takes it from the following TakingSomething).
    pub object_in_file: bool,
    /// The shape family that generated the hand path, e.g. `reach-shelf`.
    pub family: &'static str,
}

impl LabelledSegment {
    /// Number of frames.
    pub fn len(&self) -> usize {
        self.end + 1 - self.start
    }
    /// Never true (a segment has at least one frame); for clippy's sake.
    pub fn is_empty(&self) -> bool {
        false
    }
}
