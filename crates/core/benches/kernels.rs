//! Speed of the kernels (criterion): `cargo bench --bench kernels` (or `make bench`).
//!
//! - `d_tau`: the trajectory distance (eq. 5 / 6) of 1000 pairs of 99 components, single thread
//!   (throughput in components), next to a plain dot-product loop over the same data as the
//!   reference of what the memory and SIMD units allow;
//! - `hopkins`: one extended Hopkins index (eq. 9) of a component, n = 1,000 / 10,000;
//! - `two_means`: one 2-means split on 5 components, n = 10,000;
//! - `cluster_traj`: CLUSTERTRAJ end to end at n = 1,000 / 10,000 (100,000 with
//!   `HOWMODELS_BENCH_LARGE=1`; or run `cargo run --release --example scale -- 100000`, which
//!   also prints the peak memory);
//! - `classify`: CLASSIFYTRAJ throughput.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use howmodels_core::cluster::{cluster_traj, two_means, TwoMeansParams};
use howmodels_core::eval::families::{families, ALL};
use howmodels_core::hopkins::{hopkins_index, HopkinsParams};
use howmodels_core::trajectory::Steps;
use howmodels_core::{ClusterParams, Metric, Preprocess, StepSet};

fn step_set(n: usize) -> StepSet {
    let (segs, _) = families(&ALL, n.div_ceil(4), 0, 1);
    let p = Preprocess::default();
    let trajs: Vec<Vec<[f64; 3]>> = segs.iter().map(|s| p.apply(s).unwrap()).collect();
    StepSet::from_trajectories(trajs.iter().map(|t| &t[..]), 99)
}

/// A plain SIMD-friendly loop over the same data: the three loads and the dot product of each
/// component, then one square root, in the same 8 lanes as the kernel.
#[inline(always)]
fn reference_lanes(a: Steps<'_>, b: Steps<'_>) -> f32 {
    let c = a.len.len();
    let (ax, ay, az) = (&a.x[..c], &a.y[..c], &a.z[..c]);
    let (bx, by, bz) = (&b.x[..c], &b.y[..c], &b.z[..c]);
    let mut acc = [0.0f32; 8];
    for base in (0..c - c % 8).step_by(8) {
        let chunk = |s: &[f32]| -> [f32; 8] { s[base..base + 8].try_into().expect("8 lanes") };
        let (x1, y1, z1, x2, y2, z2) = (chunk(ax), chunk(ay), chunk(az), chunk(bx), chunk(by), chunk(bz));
        for l in 0..8 {
            let d = x1[l] * x2[l] + y1[l] * y2[l] + z1[l] * z2[l];
            acc[l] += (1.0 - d.abs().min(1.0)).sqrt();
        }
    }
    acc.iter().sum::<f32>()
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn reference_avx2(a: Steps<'_>, b: Steps<'_>) -> f32 {
    reference_lanes(a, b)
}

fn reference(a: Steps<'_>, b: Steps<'_>) -> f32 {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2.
        return unsafe { reference_avx2(a, b) };
    }
    reference_lanes(a, b)
}

fn d_tau(c: &mut Criterion) {
    let set = step_set(2000);
    let pairs: Vec<(usize, usize)> = (0..1000).map(|i| (i, 1999 - i)).collect();
    let mut g = c.benchmark_group("d_tau");
    g.throughput(Throughput::Elements(1000 * 99));
    for m in [Metric::Angle, Metric::AngleLength] {
        g.bench_function(format!("{m:?}"), |b| {
            b.iter(|| pairs.iter().map(|&(i, j)| m.distance(set.view(i), set.view(j))).sum::<f32>())
        });
    }
    // Reference: the same loads and dot products, a square root, nothing else, compiled for the
    // same vector unit as the kernel (AVX2 when the CPU has it).
    g.bench_function("reference dot+sqrt", |b| {
        b.iter(|| pairs.iter().map(|&(i, j)| reference(set.view(i), set.view(j))).sum::<f32>())
    });
    g.finish();
}

fn hopkins(c: &mut Criterion) {
    let mut g = c.benchmark_group("hopkins");
    g.sample_size(10);
    for n in [1000, 10_000] {
        let set = step_set(n);
        let data: Vec<f64> = (0..n).flat_map(|i| set.step(i, 20)).map(f64::from).collect();
        g.bench_with_input(BenchmarkId::from_parameter(n), &data, |b, d| {
            b.iter(|| hopkins_index(black_box(d), 3, &HopkinsParams::default(), 1).unwrap())
        });
    }
    g.finish();
}

fn split(c: &mut Criterion) {
    let set = step_set(10_000);
    let members: Vec<usize> = (0..set.len()).collect();
    let mut g = c.benchmark_group("two_means");
    g.sample_size(10);
    g.bench_function("10000", |b| {
        b.iter(|| {
            two_means(&set, &members, &[10, 20, 25, 30, 40], &TwoMeansParams::new(Metric::Angle, 0.1, 50).unwrap(), 1)
        })
    });
    g.finish();
}

fn clustering(c: &mut Criterion) {
    let mut g = c.benchmark_group("cluster_traj");
    g.sample_size(10);
    let mut sizes = vec![1000, 10_000];
    if std::env::var_os("HOWMODELS_BENCH_LARGE").is_some() {
        sizes.push(100_000);
    }
    for n in sizes {
        let (segs, _) = families(&ALL, n / 4, n / 200, 1);
        g.throughput(Throughput::Elements(n as u64));
        g.bench_with_input(BenchmarkId::from_parameter(n), &segs, |b, s| {
            b.iter(|| cluster_traj(s, &ClusterParams::default(), &Preprocess::default()).unwrap())
        });
    }
    g.finish();
}

fn classify(c: &mut Criterion) {
    let (segs, _) = families(&ALL, 250, 0, 1);
    let model = cluster_traj(&segs, &ClusterParams::default(), &Preprocess::default()).unwrap().model;
    let (test, _) = families(&ALL, 250, 0, 2);
    let mut g = c.benchmark_group("classify");
    g.throughput(Throughput::Elements(test.len() as u64));
    g.bench_function("1000 segments", |b| b.iter(|| test.iter().map(|s| model.classify(s).unwrap()).sum::<usize>()));
    g.finish();
}

criterion_group!(benches, d_tau, hopkins, split, clustering, classify);
criterion_main!(benches);
