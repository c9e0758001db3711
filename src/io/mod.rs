//! File formats: segments JSON Lines, point CSVs, the TUM Kitchen layout ([`tum`]).

pub mod points;
pub mod segments;
pub mod tum;
