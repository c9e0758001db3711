//! The synthetic kitchen (TUM Kitchen layout). Filled in by the experiment work.
