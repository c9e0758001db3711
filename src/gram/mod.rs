//! Paper V: semantic action models (GrAM). Filled in by the GrAM work.
