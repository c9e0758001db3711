//! The TUM Kitchen loader on one in-memory episode: poses.csv NUL labels.csv NUL objects.csv
//! (see `fuzz/entries.rs`, `entries::tum`).
#![no_main]

#[path = "../entries.rs"]
mod entries;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let _ = entries::tum(data);
});
