//! The vocabulary of the TUM Kitchen Data Set layout (`../shared/notes/tum-kitchen-format.md`),
//! written once: the 28 joints of the skeleton in the column order of `poses.csv`, the hand
//! and trunk labels of `labels.csv` (KnowRob class local names), and the names of the two hands
//! in the columns of `labels.csv` / `objects.csv`, on the skeleton and in KnowRob. The loader
//! ([`crate::tum`]) reads with it and the simulator (`howmodels-synth`) writes with it.

use howmodels_core::trajectory::Hand;

/// Number of joints of the skeleton.
pub const NUM_JOINTS: usize = 28;

/// The joints of the TUM Kitchen skeleton, in the order of the poses file.
pub const JOINTS: [&str; NUM_JOINTS] = [
    "BEC", "ULW", "OLW", "UBW", "OBW", "UHW", "BRK", "OHW", "KO", "SEH", "OSL", "USL", "FUL", "FBL", "OSR", "USR",
    "FUR", "FBR", "SBL", "OAL", "UAL", "HAL", "FIL", "SBR", "OAR", "UAR", "HAR", "FIR",
];

/// Joint indices into [`JOINTS`] (a test checks each against its name).
#[allow(missing_docs)]
pub mod j {
    pub const BEC: usize = 0;
    pub const ULW: usize = 1;
    pub const OLW: usize = 2;
    pub const UBW: usize = 3;
    pub const OBW: usize = 4;
    pub const UHW: usize = 5;
    pub const BRK: usize = 6;
    pub const OHW: usize = 7;
    pub const KO: usize = 8;
    pub const SEH: usize = 9;
    pub const OSL: usize = 10;
    pub const USL: usize = 11;
    pub const FUL: usize = 12;
    pub const FBL: usize = 13;
    pub const OSR: usize = 14;
    pub const USR: usize = 15;
    pub const FUR: usize = 16;
    pub const FBR: usize = 17;
    pub const SBL: usize = 18;
    pub const OAL: usize = 19;
    pub const UAL: usize = 20;
    pub const HAL: usize = 21;
    pub const FIL: usize = 22;
    pub const SBR: usize = 23;
    pub const OAR: usize = 24;
    pub const UAR: usize = 25;
    pub const HAR: usize = 26;
    pub const FIR: usize = 27;
}

/// The joints a segment needs: both hands and both shoulders.
pub const NEEDED_JOINTS: [&str; 4] = ["HAL", "HAR", "SBL", "SBR"];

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
    /// Every hand label, in the order of [`HAND_LABELS`].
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

    /// The class local name (its canonical spelling in labels.csv).
    pub fn as_str(self) -> &'static str {
        HAND_LABELS[self as usize]
    }
}

/// The hand labels' canonical spellings, in the order of [`HandLabel::ALL`].
pub const HAND_LABELS: [&str; 9] = [
    "Reaching",
    "TakingSomething",
    "LoweringAnObject",
    "ReleasingGraspOfSomething",
    "OpeningADoor",
    "ClosingADoor",
    "OpeningADrawer",
    "ClosingADrawer",
    "CarryingWhileLocomoting",
];

/// The canonical spelling of a hand label, matched ignoring ASCII case.
pub fn canonical_label(label: &str) -> Option<&'static str> {
    HAND_LABELS.iter().copied().find(|l| l.eq_ignore_ascii_case(label.trim()))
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

/// The names of a hand in the data set's files and in KnowRob.
pub trait HandNames {
    /// The column of labels.csv / objects.csv: `lefthand` or `righthand`.
    fn column(self) -> &'static str;
    /// The hand joint of the skeleton: `HAL` or `HAR`.
    fn joint(self) -> &'static str;
    /// KnowRob's body part, the `bodyPartsUsed` of Table I: `LeftHand` or `RightHand`.
    fn body_part(self) -> &'static str;
}

impl HandNames for Hand {
    fn column(self) -> &'static str {
        match self {
            Hand::Left => "lefthand",
            Hand::Right => "righthand",
        }
    }
    fn joint(self) -> &'static str {
        match self {
            Hand::Left => "HAL",
            Hand::Right => "HAR",
        }
    }
    fn body_part(self) -> &'static str {
        match self {
            Hand::Left => "LeftHand",
            Hand::Right => "RightHand",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn joint_indices_name_their_joints() {
        let idx = [
            ("BEC", j::BEC),
            ("ULW", j::ULW),
            ("OLW", j::OLW),
            ("UBW", j::UBW),
            ("OBW", j::OBW),
            ("UHW", j::UHW),
            ("BRK", j::BRK),
            ("OHW", j::OHW),
            ("KO", j::KO),
            ("SEH", j::SEH),
            ("OSL", j::OSL),
            ("USL", j::USL),
            ("FUL", j::FUL),
            ("FBL", j::FBL),
            ("OSR", j::OSR),
            ("USR", j::USR),
            ("FUR", j::FUR),
            ("FBR", j::FBR),
            ("SBL", j::SBL),
            ("OAL", j::OAL),
            ("UAL", j::UAL),
            ("HAL", j::HAL),
            ("FIL", j::FIL),
            ("SBR", j::SBR),
            ("OAR", j::OAR),
            ("UAR", j::UAR),
            ("HAR", j::HAR),
            ("FIR", j::FIR),
        ];
        assert_eq!(idx.len(), NUM_JOINTS);
        for (name, i) in idx {
            assert_eq!(JOINTS[i], name);
        }
        for n in NEEDED_JOINTS {
            assert!(JOINTS.contains(&n), "{n}");
        }
    }

    #[test]
    fn hand_labels_spell_their_variants() {
        for (l, s) in HandLabel::ALL.iter().zip(HAND_LABELS) {
            assert_eq!(format!("{l:?}"), s);
            assert_eq!(l.as_str(), s);
            assert_eq!(canonical_label(&s.to_uppercase()), Some(s));
        }
        assert_eq!(canonical_label("TakingSomeThing"), Some("TakingSomething"));
        assert_eq!(canonical_label("Taking"), None);
    }

    #[test]
    fn hands_are_named_as_the_files_and_knowrob_name_them() {
        assert_eq!((Hand::Left.column(), Hand::Left.joint(), Hand::Left.body_part()), ("lefthand", "HAL", "LeftHand"));
        assert_eq!(
            (Hand::Right.column(), Hand::Right.joint(), Hand::Right.body_part()),
            ("righthand", "HAR", "RightHand")
        );
    }
}
