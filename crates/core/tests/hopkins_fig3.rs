//! Fig. 3 of the paper as a reproducible check (n = 1000, m = 10): random data ~0.5, two
//! Gaussians ~1, a periodic grid ~0, and the "small clusters" of point pairs where the classical
//! index (k = 1) is ~1 but the extended index (k = m) is clearly lower.

use howmodels_core::hopkins::{hopkins_index, Frame, HopkinsParams};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};

const N: usize = 1000;
const M: usize = 10;

fn params(k: usize, frame: Frame) -> HopkinsParams {
    HopkinsParams { k, samples: Some(M), repeats: 50, frame, max_points: usize::MAX }
}

fn random(seed: u64) -> Vec<f64> {
    let mut r = ChaCha8Rng::seed_from_u64(seed);
    (0..2 * N).map(|_| r.random::<f64>()).collect()
}

fn two_gaussians(seed: u64) -> Vec<f64> {
    let mut r = ChaCha8Rng::seed_from_u64(seed);
    let g = Normal::new(0.0, 0.03).unwrap();
    (0..N)
        .flat_map(|i| {
            let c = if i % 2 == 0 { [0.25, 0.25] } else { [0.75, 0.7] };
            [c[0] + g.sample(&mut r), c[1] + g.sample(&mut r)]
        })
        .collect()
}

fn grid() -> Vec<f64> {
    // 40 x 25 = 1000 points on a regular lattice.
    (0..N).flat_map(|i| [(i % 40) as f64 / 39.0, (i / 40) as f64 / 24.0 * 0.625]).collect()
}

fn pairs(seed: u64) -> Vec<f64> {
    let mut r = ChaCha8Rng::seed_from_u64(seed);
    let mut v = Vec::new();
    for _ in 0..N / 2 {
        let (x, y) = (r.random::<f64>(), r.random::<f64>());
        let a: f64 = r.random_range(0.0..std::f64::consts::TAU);
        v.extend_from_slice(&[x, y, x + 0.002 * a.cos(), y + 0.002 * a.sin()]);
    }
    v
}

#[test]
fn random_data_is_about_one_half() {
    for seed in 0..3 {
        let h = hopkins_index(&random(seed), 2, &params(1, Frame::Hull), seed).unwrap();
        assert!((0.4..0.6).contains(&h), "seed {seed}: {h}");
        let h = hopkins_index(&random(seed), 2, &params(M, Frame::Hull), seed).unwrap();
        assert!((0.4..0.6).contains(&h), "extended, seed {seed}: {h}");
    }
}

#[test]
fn two_gaussians_are_near_one() {
    for k in [1, M] {
        let h = hopkins_index(&two_gaussians(4), 2, &params(k, Frame::Hull), 1).unwrap();
        assert!(h > 0.9, "k = {k}: {h}");
    }
}

#[test]
fn a_periodic_grid_is_near_zero() {
    let h = hopkins_index(&grid(), 2, &params(1, Frame::Hull), 2).unwrap();
    assert!(h < 0.25, "{h}");
}

#[test]
fn small_clusters_fool_the_classical_index_but_not_the_extended_one() {
    let data = pairs(5);
    let classical = hopkins_index(&data, 2, &params(1, Frame::Hull), 3).unwrap();
    let extended = hopkins_index(&data, 2, &params(M, Frame::Hull), 3).unwrap();
    assert!(classical > 0.95, "classical {classical}");
    assert!(extended < 0.7 && classical - extended > 0.25, "extended {extended} vs classical {classical}");
}

#[test]
fn the_bounding_box_inflates_the_index_of_a_triangle() {
    // Uniform data in a triangle: random within its hull, but the box's empty half adds distance.
    let mut r = ChaCha8Rng::seed_from_u64(8);
    let mut v = Vec::new();
    while v.len() < 2 * N {
        let (x, y) = (r.random::<f64>(), r.random::<f64>());
        if x + y <= 1.0 {
            v.extend_from_slice(&[x, y]);
        }
    }
    let hull = hopkins_index(&v, 2, &params(1, Frame::Hull), 1).unwrap();
    let bbox = hopkins_index(&v, 2, &params(1, Frame::BoundingBox), 1).unwrap();
    assert!((0.4..0.6).contains(&hull), "hull {hull}");
    assert!(bbox > hull + 0.1, "bbox {bbox} vs hull {hull}");
}

#[test]
fn same_seed_same_index() {
    let d = random(1);
    let a = hopkins_index(&d, 2, &params(3, Frame::Hull), 11).unwrap();
    let b = hopkins_index(&d, 2, &params(3, Frame::Hull), 11).unwrap();
    assert_eq!(a, b);
}

#[test]
fn bad_parameters_are_errors() {
    let d = random(1);
    assert!(hopkins_index(&d, 2, &params(0, Frame::Hull), 0).is_err());
    assert!(hopkins_index(&d, 2, &HopkinsParams { repeats: 0, ..params(1, Frame::Hull) }, 0).is_err());
    assert!(hopkins_index(&d[..2], 2, &params(1, Frame::Hull), 0).is_err());
    assert!(hopkins_index(&[0.0, f64::NAN, 1.0, 1.0], 2, &params(1, Frame::Hull), 0).is_err());
}
