//! `ClusterModel::from_json` on arbitrary text: errors, never panics; a model that loads
//! classifies a fixed segment without panicking and survives a JSON round trip.
#![no_main]
use howmodels::{ClusterModel, Segment};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    if let Ok(m) = ClusterModel::from_json(text) {
        let seg = Segment::new("fuzz", (0..20).map(|i| [i as f64 * 0.05, (i as f64 * 0.3).sin() * 0.2, 0.0]).collect());
        let _ = m.classify(&seg);
        let back = ClusterModel::from_json(&m.to_json()).expect("a loaded model reloads");
        assert_eq!(back.to_json(), m.to_json());
    }
});
