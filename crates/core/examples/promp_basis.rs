//! How many basis functions a cluster's primitive needs (`promp::DEFAULT_BASIS`): every
//! trajectory of the simulator's four movement families (`eval::families`, the data `make demo`
//! clusters; no recording of real people is used), preprocessed at the defaults, fitted alone by
//! the primitive's ridge regression with J basis functions; the residual per family, relative to
//! the trajectory's path length.
//!
//! `cargo run --release -p howmodels-core --example promp_basis`

use howmodels_core::eval::families::{families, ALL};
use howmodels_core::promp::{PrompFitter, PrompParams};
use howmodels_core::Preprocess;

fn main() -> howmodels_core::Result<()> {
    let (segs, fams) = families(&ALL, 100, 0, 0);
    let pre = Preprocess::default();
    let trajs: Vec<Vec<[f64; 3]>> = segs.iter().map(|s| pre.apply(s)).collect::<howmodels_core::Result<_>>()?;
    println!("J   family      RMS residual / path length   worst point / path length");
    for j in [8, 10, 12, 15, 20, 25] {
        for fam in ALL {
            let (mut rms, mut worst, mut n) = (0.0f64, 0.0f64, 0usize);
            for (t, _) in trajs.iter().zip(&fams).filter(|(_, f)| **f == fam) {
                let mut f = PrompFitter::new(t.len(), &PrompParams { basis: j })?;
                f.push(t)?;
                let back = f.finish()?.mean_trajectory(t.len());
                let len: f64 =
                    t.windows(2).map(|w| (0..3).map(|d| (w[1][d] - w[0][d]).powi(2)).sum::<f64>().sqrt()).sum();
                let e: Vec<f64> = back
                    .iter()
                    .zip(t)
                    .map(|(a, b)| (0..3).map(|d| (a[d] - b[d]).powi(2)).sum::<f64>().sqrt())
                    .collect();
                rms += (e.iter().map(|v| v * v).sum::<f64>() / e.len() as f64).sqrt() / len;
                worst = worst.max(e.iter().copied().fold(0.0, f64::max) / len);
                n += 1;
            }
            println!("{j:<4}{:<12}{:>10.4}%{:>30.4}%", format!("{fam:?}"), 100.0 * rms / n as f64, 100.0 * worst);
        }
    }
    Ok(())
}
