//! The cluster count, ARI and outlier share as the number of people grows (issue 22,
//! `howmodels_cli::stability`): every subset of the shared people, and the simulator's Reaching
//! at 4, 8 and 16 subjects (seeds 0-3).
//!
//! ```sh
//! cargo run --release -p howmodels-cli --example stability -- ../shared/data/ue_adl "" "stop=paper split=top"
//! ```
//!
//! Each argument after the directory is one variant of the parameters (as `mocap_variants`
//! takes them; "" = the defaults).
use howmodels_cli::{mocap_experiment as mx, stability};
use howmodels_io::mocap::{self, MocapOptions};

fn main() -> Result<(), String> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let dir = std::path::PathBuf::from(args.first().ok_or("usage: stability DIR VARIANT...")?);
    let data = mocap::load(&dir, &MocapOptions::default()).map_err(|e| e.to_string())?;
    let (classes, people) = mx::classes_and_people(&data.segments).map_err(|e| e.to_string())?;
    let variants: Vec<&str> = if args.len() > 1 { args[1..].iter().map(String::as_str).collect() } else { vec![""] };
    for spec in variants {
        let params = mx::variant(spec)?;
        let name = if spec.is_empty() { "defaults" } else { spec };
        println!("{name}: subsets of the people of {}", dir.display());
        let rows = stability::subsets(&data.segments, &classes, &people, &params).map_err(|e| e.to_string())?;
        print!("{}", stability::table(&rows));
        println!("{name}: the simulator's Reaching (5 families), five episodes per subject");
        let mut rows = Vec::new();
        for subjects in [4, 8, 16] {
            for seed in 0..4 {
                rows.push(stability::simulated(subjects, seed, &params).map_err(|e| e.to_string())?);
            }
        }
        print!("{}", stability::table(&rows));
    }
    Ok(())
}
