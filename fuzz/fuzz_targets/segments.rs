//! `io::segments::parse_segments` on arbitrary text: errors, never panics.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        if let Ok(segs) = howmodels::io::segments::parse_segments(text, "fuzz.jsonl") {
            for s in &segs {
                assert!(s.validate().is_ok());
            }
        }
    }
});
