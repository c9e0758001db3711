//! Which hand a trajectory belongs to (its names in the TUM layout and in KnowRob are
//! `howmodels_io::tum_vocab::HandNames`).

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
