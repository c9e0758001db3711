//! `io::points::parse_points` on arbitrary text: errors, never panics; accepted input is a
//! whole number of finite points.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        if let Ok((values, dim)) = howmodels::io::points::parse_points(text, "fuzz.csv") {
            assert!(dim > 0 && values.len() % dim == 0);
            assert!(values.iter().all(|v| v.is_finite()));
        }
    }
});
