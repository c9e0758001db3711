//! Evaluation: agreement with known labels, and labelled trajectory families to measure it on
//! (used by the tests, the benchmarks and the peer comparison).

mod ari;
pub mod families;
pub mod lopo;

pub use ari::adjusted_rand_index;
