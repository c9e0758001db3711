//! The trajectory literal (`kb::owl::parse_trajectory`, and the store's reader in `kb::compat`)
//! on arbitrary text: errors, never panics.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = howmodels::kb::owl::parse_trajectory(text);
        let _ = howmodels::kb::compat::parse_trajectory(text);
    }
});
