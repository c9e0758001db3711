//! Seeds: every randomised step of the project takes one, and sub-tasks derive theirs from it,
//! so that the same seed gives the same result whatever the thread count (each parallel task
//! draws from its own generator, seeded by its index).

/// A seed for sub-task `k` of the task seeded with `seed` (the SplitMix64 finaliser: distinct
/// `k` give independent-looking seeds).
pub fn mix(seed: u64, k: u64) -> u64 {
    let mut z = seed ^ k.wrapping_add(1).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sub_seeds_differ_and_repeat() {
        let s: Vec<u64> = (0..100).map(|k| mix(7, k)).collect();
        let mut d = s.clone();
        d.sort_unstable();
        d.dedup();
        assert_eq!(d.len(), 100);
        assert_eq!(s, (0..100).map(|k| mix(7, k)).collect::<Vec<_>>());
        assert_ne!(mix(7, 0), mix(8, 0));
    }
}
