//! `ClusterModel::from_json` on arbitrary text (see `fuzz/entries.rs`, `entries::model_json`).
#![no_main]

#[path = "../entries.rs"]
mod entries;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let _ = entries::model_json(data);
});
