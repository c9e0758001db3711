//! Leaving one participant out at parameters other than the defaults (the variants README "Real
//! motion capture" quotes), on the same loading and folds as `howmodels experiment --mocap`:
//!
//! ```sh
//! cargo run --release -p howmodels-cli --example mocap_variants -- ../shared/data/ue_adl \
//!     "" "split=top" "stop=paper split=top"
//! ```
//!
//! Each argument after the directory is one variant, `key=value` pairs separated by spaces
//! (`stop`, `split`, `d`, `rel`, `thr`; "" = the defaults); prints the clusters and ARI of all
//! movements and the held-out folds at that variant.
use howmodels_cli::mocap_experiment as mx;
use howmodels_core::ClusterParams;
use howmodels_io::mocap::MocapOptions;

fn params(spec: &str) -> Result<ClusterParams, String> {
    let mut b = ClusterParams::builder();
    for kv in spec.split_whitespace() {
        let (k, v) = kv.split_once('=').ok_or(format!("`{kv}`: expected key=value"))?;
        let num = |v: &str| v.parse::<f64>().map_err(|e| format!("{k}: {e}"));
        b = match k {
            "stop" => b.stop(v.parse()?),
            "split" => b.split_components(v.parse()?),
            "d" => b.dims(v.parse().map_err(|e| format!("d: {e}"))?),
            "rel" => b.relative_threshold(num(v)?),
            "floor" => b.relative_floor(num(v)?),
            "thr" => b.threshold(num(v)?),
            _ => return Err(format!("unknown key `{k}` (stop, split, d, rel, floor, thr)")),
        };
    }
    b.build().map_err(|e| e.to_string())
}

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let dir = std::path::PathBuf::from(args.first().ok_or("usage: mocap_variants DIR VARIANT...")?);
    for spec in &args[1..] {
        let e = mx::run(&dir, &MocapOptions::default(), &params(spec)?, true).map_err(|e| e.to_string())?;
        let name = if spec.is_empty() { "defaults" } else { spec.as_str() };
        println!(
            "{name}: all {} movements: {} clusters, ARI {:.3}",
            e.all.segments.len(),
            e.all.clustering.model.n_clusters,
            e.all.ari().unwrap_or(f64::NAN)
        );
        print!("{}", mx::folds_text(name, &e.default_folds));
    }
    Ok(())
}
