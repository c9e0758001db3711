//! File formats: segments JSON Lines, point CSVs, the TUM Kitchen layout.

pub mod points;
pub mod segments;
