//! `io::segments::parse_segments` on arbitrary text (see `fuzz/entries.rs`, `entries::segments`).
#![no_main]

#[path = "../entries.rs"]
mod entries;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let _ = entries::segments(data);
});
