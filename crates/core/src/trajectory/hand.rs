//! Which hand a trajectory belongs to, with its names in the TUM layout and in KnowRob.

/// Left or right, as the two hand columns of the TUM Kitchen labels.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Hand {
    /// The left hand (`lefthand`, joint HAL).
    Left,
    /// The right hand (`righthand`, joint HAR).
    Right,
}

impl Hand {
    /// Both hands, left first (the column order of labels.csv).
    pub const BOTH: [Hand; 2] = [Hand::Left, Hand::Right];

    /// The column name in labels.csv / objects.csv: `lefthand` or `righthand`.
    pub fn column(self) -> &'static str {
        match self {
            Hand::Left => "lefthand",
            Hand::Right => "righthand",
        }
    }

    /// The hand joint of the skeleton (`HAL`, `HAR`).
    pub fn joint(self) -> &'static str {
        match self {
            Hand::Left => "HAL",
            Hand::Right => "HAR",
        }
    }

    /// KnowRob's body part: `LeftHand` or `RightHand` (the `bodyPartsUsed` of Table I).
    pub fn body_part(self) -> &'static str {
        match self {
            Hand::Left => "LeftHand",
            Hand::Right => "RightHand",
        }
    }

    /// 0 for left, 1 for right.
    pub fn index(self) -> usize {
        self as usize
    }

    /// The other hand.
    pub fn other(self) -> Hand {
        match self {
            Hand::Left => Hand::Right,
            Hand::Right => Hand::Left,
        }
    }

    /// -1 for left, +1 for right: the sign of the hand's side in the body's x (right) axis.
    pub fn side(self) -> f64 {
        match self {
            Hand::Left => -1.0,
            Hand::Right => 1.0,
        }
    }
}
