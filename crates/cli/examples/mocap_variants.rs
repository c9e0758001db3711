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
use howmodels_io::mocap::MocapOptions;

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let dir = std::path::PathBuf::from(args.first().ok_or("usage: mocap_variants DIR VARIANT...")?);
    for spec in &args[1..] {
        let e = mx::run(&dir, &MocapOptions::default(), &mx::variant(spec)?, true).map_err(|e| e.to_string())?;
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
