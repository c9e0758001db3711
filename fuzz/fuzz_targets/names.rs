//! Name and IRI resolution on arbitrary text (see `fuzz/entries.rs`, `entries::names`).
#![no_main]

#[path = "../entries.rs"]
mod entries;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let _ = entries::names(data);
});
