//! `io::points::parse_points` on arbitrary text (see `fuzz/entries.rs`, `entries::points`).
#![no_main]

#[path = "../entries.rs"]
mod entries;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let _ = entries::points(data);
});
