//! The trajectory literal readers on arbitrary text (see `fuzz/entries.rs`, `entries::trajectory`).
#![no_main]

#[path = "../entries.rs"]
mod entries;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let _ = entries::trajectory(data);
});
