//! Paper IV-A, eq. 7-10: the extended Hopkins index.
//!
//! Readings (see `notes/paper-readings.md`), chosen and tested here:
//! - **k nearest neighbours.** For each sample point we take the *mean* Euclidean distance to its
//!   k nearest neighbours in X (`k = 1` is exactly the classical index of eq. 7-8). The mean is
//!   smoother than the k-th distance alone and still sees that a pair of points is no cluster.
//! - **S is drawn from X**, so a point of S is not its own neighbour: its own index is excluded.
//! - **p** of eq. 9 is the dimension of the data, as in the classical index.
//! - **R is drawn uniformly inside the convex hull of X** (qhull, triangulated into simplices
//!   from an interior point, each chosen by volume, then a flat Dirichlet draw inside it). The
//!   bounding box is offered as [`Frame::BoundingBox`]; it inflates the index because its corners
//!   are empty. A hull that qhull cannot build (all points on a plane or a line) is joggled;
//!   if that fails too the bounding box is used.
//! - Several draws are averaged (`repeats`); convention as eq. 9: ~1 clustered, ~0.5 random,
//!   ~0 regular. A set with no spread at all gives 0.5 (no evidence either way).
//! - Sets larger than `max_points` are subsampled (uniformly, without replacement) first: the
//!   index of a random subsample estimates the index of the set, and the hull stays cheap.

use std::num::NonZero;

use kiddo::{ImmutableKdTree, SquaredEuclidean};
use rand::seq::index::sample;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::seed::mix;
use crate::trajectory::StepSet;

/// Where the reference points R are drawn from.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Frame {
    /// Uniformly inside the convex hull (the paper's choice).
    #[default]
    Hull,
    /// Uniformly inside the axis-aligned bounding box (a cheaper, inflating approximation).
    BoundingBox,
}

impl std::str::FromStr for Frame {
    type Err = String;
    fn from_str(s: &str) -> std::result::Result<Self, String> {
        match s {
            "hull" => Ok(Frame::Hull),
            "bbox" | "bounding-box" => Ok(Frame::BoundingBox),
            _ => Err(format!("unknown frame `{s}` (hull | bbox)")),
        }
    }
}

/// Parameters of the extended Hopkins index.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct HopkinsParams {
    /// Neighbours per sample point (1 = classical index). Capped at n - 1.
    pub k: usize,
    /// Sample size m of S and R; `None` = `clamp(n / 10, 10, 100)`. Capped at n.
    pub samples: Option<usize>,
    /// Draws of S and R averaged.
    pub repeats: usize,
    /// Where R is drawn from.
    pub frame: Frame,
    /// Sets larger than this are subsampled to this size first.
    pub max_points: usize,
}

impl Default for HopkinsParams {
    fn default() -> Self {
        HopkinsParams { k: 10, samples: None, repeats: 10, frame: Frame::Hull, max_points: 2000 }
    }
}

/// Largest k accepted.
pub const MAX_K: usize = 10_000;

impl HopkinsParams {
    /// Checks the ranges.
    pub fn validate(&self) -> Result<()> {
        if self.k == 0 || self.k > MAX_K {
            return Err(Error::param("k", format!("{} must be in 1..={MAX_K}", self.k)));
        }
        if let Some(m) = self.samples {
            if m == 0 || m > 1_000_000 {
                return Err(Error::param("samples", format!("{m} must be in 1..=1000000")));
            }
        }
        if self.repeats == 0 || self.repeats > 10_000 {
            return Err(Error::param("repeats", format!("{} must be in 1..=10000", self.repeats)));
        }
        if self.max_points < 16 {
            return Err(Error::param("max_points", "must be at least 16"));
        }
        Ok(())
    }

    /// The sample size m used for a set of n points.
    pub fn sample_size(&self, n: usize) -> usize {
        self.samples.unwrap_or_else(|| (n / 10).clamp(10, 100)).min(n)
    }
}

/// Eq. 9 on the flat point set `data` (`n * dim` values, row-major), averaged over
/// `params.repeats` draws; deterministic in `seed`. Needs at least 2 points.
pub fn hopkins_index(data: &[f64], dim: usize, params: &HopkinsParams, seed: u64) -> Result<f64> {
    params.validate()?;
    if dim == 0 || !data.len().is_multiple_of(dim) {
        return Err(Error::param("dim", format!("{} values do not form points of dimension {dim}", data.len())));
    }
    let n = data.len() / dim;
    if n < 2 {
        return Err(Error::param("points", format!("{n} point(s): the Hopkins index needs at least 2")));
    }
    if let Some(i) = data.iter().position(|v| !v.is_finite()) {
        return Err(Error::param("points", format!("point {} has a non-finite coordinate", i / dim)));
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let owned;
    let data = if n > params.max_points {
        let idx = sample(&mut rng, n, params.max_points);
        owned = idx.iter().flat_map(|i| data[i * dim..(i + 1) * dim].iter().copied()).collect::<Vec<_>>();
        &owned[..]
    } else {
        data
    };
    Ok(with_knn(data, dim, false, |knn| index_with(knn, data, dim, params, &mut rng)))
}

/// Eq. 10: the Hopkins index of each component of the trajectories `members` of `set`, computed
/// in parallel; deterministic in `seed` whatever the thread count.
pub fn hopkins_components(set: &StepSet, members: &[usize], params: &HopkinsParams, seed: u64) -> Vec<f64> {
    let n = members.len();
    if n < 2 {
        return vec![0.5; set.components()];
    }
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let chosen: Vec<usize> = if n > params.max_points {
        let mut v: Vec<usize> = sample(&mut rng, n, params.max_points).into_iter().map(|i| members[i]).collect();
        v.sort_unstable();
        v
    } else {
        members.to_vec()
    };
    (0..set.components())
        .into_par_iter()
        .map(|k| {
            let data: Vec<f64> = chosen.iter().flat_map(|&i| set.step(i, k)).map(f64::from).collect();
            let mut rng = ChaCha8Rng::seed_from_u64(mix(seed, k as u64));
            with_knn(&data, 3, true, |knn| index_with(knn, &data, 3, params, &mut rng))
        })
        .collect()
}

/// Mean distance from a query to its k nearest points of X, skipping the point `skip`.
trait Knn {
    fn mean_knn(&self, q: &[f64], k: usize, skip: Option<usize>) -> f64;
}

struct Brute<'a> {
    data: &'a [f64],
    dim: usize,
}

impl Knn for Brute<'_> {
    fn mean_knn(&self, q: &[f64], k: usize, skip: Option<usize>) -> f64 {
        let dist = |p: &[f64]| p.iter().zip(q).map(|(a, b)| (a - b) * (a - b)).sum::<f64>();
        let n = self.data.len() / self.dim;
        let k = k.min(n - usize::from(skip.is_some())).max(1);
        if k <= SMALL_K {
            // The k smallest kept sorted while scanning (no buffer per query), summed in
            // ascending order.
            let mut best = [f64::INFINITY; SMALL_K];
            let best = &mut best[..k];
            for (i, p) in self.data.chunks_exact(self.dim).enumerate() {
                let d = dist(p);
                if d < best[k - 1] && Some(i) != skip {
                    let mut j = k - 1;
                    while j > 0 && best[j - 1] > d {
                        best[j] = best[j - 1];
                        j -= 1;
                    }
                    best[j] = d;
                }
            }
            return best.iter().map(|v| v.sqrt()).sum::<f64>() / k as f64;
        }
        let mut d: Vec<f64> = self
            .data
            .chunks_exact(self.dim)
            .enumerate()
            .filter(|(i, _)| Some(*i) != skip)
            .map(|(_, p)| dist(p))
            .collect();
        d.select_nth_unstable_by(k - 1, f64::total_cmp);
        d[..k].iter().map(|v| v.sqrt()).sum::<f64>() / k as f64
    }
}

/// 3-D points in `f32` searched by brute force, as three coordinate arrays (the squared
/// distances to all points are one vectorised pass, then the k smallest are selected). For the
/// few hundred points of a node's subsample (`cluster::stop::node_hopkins`) this is cheaper than
/// building a k-d tree per component and querying it, and it gives the same neighbours: the
/// squared distance is summed in the same order in `f32`, and the k smallest are summed in
/// ascending order as [`Tree`] does.
struct Brute3 {
    xs: Vec<f32>,
    ys: Vec<f32>,
    zs: Vec<f32>,
    /// Reused for every query (one component's points are queried by one thread).
    scratch: std::cell::RefCell<Vec<f32>>,
}

impl Brute3 {
    fn new(data: &[f64]) -> Self {
        let n = data.len() / 3;
        let (mut xs, mut ys, mut zs) = (Vec::with_capacity(n), Vec::with_capacity(n), Vec::with_capacity(n));
        for p in data.chunks_exact(3) {
            xs.push(p[0] as f32);
            ys.push(p[1] as f32);
            zs.push(p[2] as f32);
        }
        Brute3 { xs, ys, zs, scratch: std::cell::RefCell::new(Vec::with_capacity(n)) }
    }
}

impl Knn for Brute3 {
    fn mean_knn(&self, q: &[f64], k: usize, skip: Option<usize>) -> f64 {
        let (qx, qy, qz) = (q[0] as f32, q[1] as f32, q[2] as f32);
        let n = self.xs.len();
        let k = k.min(n - usize::from(skip.is_some())).max(1);
        let dist = |i: usize| {
            let (a, b, c) = (self.xs[i] - qx, self.ys[i] - qy, self.zs[i] - qz);
            a * a + b * b + c * c
        };
        let sum_sorted =
            |nearest: &[f32]| nearest.iter().map(|&v| f64::from(v).max(0.0).sqrt()).sum::<f64>() / k as f64;
        let mut d = self.scratch.borrow_mut();
        d.clear();
        d.extend((0..n).map(dist));
        if let Some(i) = skip {
            d[i] = f32::INFINITY;
        }
        if k < d.len() {
            d.select_nth_unstable_by(k - 1, f32::total_cmp);
        }
        let nearest = &mut d[..k];
        nearest.sort_unstable_by(f32::total_cmp);
        sum_sorted(nearest)
    }
}

/// Up to this many neighbours [`Brute`] keeps the nearest in a sorted array while scanning
/// (the Hopkins index of a node asks for at most its own k, 10).
const SMALL_K: usize = 32;

/// Step-vector point sets up to this size are searched by [`Brute3`], larger ones by a k-d tree.
const BRUTE3_MAX: usize = 1024;

/// A k-d tree over the points in `A` (`f64`, or `f32` for step vectors, which are stored in
/// `f32` anyway: half the memory traffic per candidate); distances are summed in `f64`.
struct Tree<A: kiddo::float::kdtree::Axis, const K: usize> {
    tree: ImmutableKdTree<A, K>,
}

impl<A, const K: usize> Knn for Tree<A, K>
where
    A: kiddo::float::kdtree::Axis
        + kiddo::float_leaf_slice::leaf_slice::LeafSliceFloat<u64>
        + kiddo::float_leaf_slice::leaf_slice::LeafSliceFloatChunk<u64, K>
        + Into<f64>
        + FromF64,
{
    fn mean_knn(&self, q: &[f64], k: usize, skip: Option<usize>) -> f64 {
        let mut qa = [A::zero(); K];
        for (a, &v) in qa.iter_mut().zip(q) {
            *a = A::from_f64(v);
        }
        let want = k + usize::from(skip.is_some());
        // Unsorted (a binary heap inside kiddo: O(log k) per candidate, where the sorted
        // collection shifts a vector); sorted here afterwards, so the sum is taken in ascending
        // order, whatever order kiddo returns them in.
        let found = self.tree.nearest_n_within::<SquaredEuclidean>(
            &qa,
            A::infinity(),
            NonZero::new(want).expect("k >= 1"),
            false,
        );
        let mut d: Vec<(f64, u64)> = found.into_iter().map(|nn| (nn.distance.into().max(0.0), nn.item)).collect();
        d.sort_unstable_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
        let mut sum = 0.0;
        let mut got = 0;
        for (dist, item) in d {
            if Some(item as usize) == skip {
                continue;
            }
            if got == k {
                break;
            }
            sum += dist.sqrt();
            got += 1;
        }
        sum / got.max(1) as f64
    }
}

/// A query coordinate in the tree's precision.
trait FromF64 {
    fn from_f64(v: f64) -> Self;
}

impl FromF64 for f64 {
    fn from_f64(v: f64) -> Self {
        v
    }
}

impl FromF64 for f32 {
    fn from_f64(v: f64) -> Self {
        v as f32
    }
}

/// Runs `f` with the best neighbour index for the data: a k-d tree (kiddo) for dimensions 1-8
/// and more than 64 points, brute force otherwise; step vectors (`single`, 3-D) of 65 to
/// [`BRUTE3_MAX`] points by brute force in `f32` (the tree's precision for them).
/// With `single`, 3-D points go into an `f32` tree (step vectors, stored in `f32` anyway).
fn with_knn<R>(data: &[f64], dim: usize, single: bool, f: impl FnOnce(&dyn Knn) -> R) -> R {
    let n = data.len() / dim;
    macro_rules! tree {
        ($k:literal) => {{
            let pts: Vec<[f64; $k]> = data.chunks_exact($k).map(|c| c.try_into().expect("chunk of dim")).collect();
            f(&Tree::<f64, $k> { tree: ImmutableKdTree::new_from_slice(&pts) })
        }};
    }
    if n <= 64 {
        return f(&Brute { data, dim });
    }
    if single && dim == 3 && n <= BRUTE3_MAX {
        return f(&Brute3::new(data));
    }
    if single && dim == 3 {
        let pts: Vec<[f32; 3]> = data.chunks_exact(3).map(|c| [c[0] as f32, c[1] as f32, c[2] as f32]).collect();
        return f(&Tree::<f32, 3> { tree: ImmutableKdTree::new_from_slice(&pts) });
    }
    match dim {
        1 => tree!(1),
        2 => tree!(2),
        3 => tree!(3),
        4 => tree!(4),
        5 => tree!(5),
        6 => tree!(6),
        7 => tree!(7),
        8 => tree!(8),
        _ => f(&Brute { data, dim }),
    }
}

/// The averaged index over `params.repeats` draws.
fn index_with(knn: &dyn Knn, data: &[f64], dim: usize, params: &HopkinsParams, rng: &mut ChaCha8Rng) -> f64 {
    let n = data.len() / dim;
    let m = params.sample_size(n);
    let k = params.k.min(n - 1);
    let sampler = RefSampler::new(data, dim, params.frame);
    let p = dim as i32;
    let mut total = 0.0;
    let mut r = vec![0.0; dim];
    // A data point's term does not depend on the draw: computed once, however often S draws it.
    let mut own: Vec<Option<f64>> = vec![None; n];
    for _ in 0..params.repeats {
        let (mut sr, mut ss) = (0.0, 0.0);
        for i in sample(rng, n, m) {
            ss += *own[i].get_or_insert_with(|| knn.mean_knn(&data[i * dim..(i + 1) * dim], k, Some(i)).powi(p));
        }
        for _ in 0..m {
            sampler.draw(rng, &mut r);
            sr += knn.mean_knn(&r, k, None).powi(p);
        }
        total += if sr + ss > 0.0 { sr / (sr + ss) } else { 0.5 };
    }
    total / params.repeats as f64
}

/// Draws reference points uniformly inside the hull (or box) of the data.
enum RefSampler {
    Box {
        lo: Vec<f64>,
        hi: Vec<f64>,
    },
    /// Simplices as `dim + 1` vertices each (flat), with cumulative volumes.
    Simplices {
        dim: usize,
        vertices: Vec<f64>,
        cumulative: Vec<f64>,
    },
}

impl RefSampler {
    fn new(data: &[f64], dim: usize, frame: Frame) -> Self {
        let mut lo = vec![f64::INFINITY; dim];
        let mut hi = vec![f64::NEG_INFINITY; dim];
        for p in data.chunks_exact(dim) {
            for c in 0..dim {
                lo[c] = lo[c].min(p[c]);
                hi[c] = hi[c].max(p[c]);
            }
        }
        // At most `dim` points have no `dim`-dimensional hull (qhull needs dim + 1 in general
        // position): their bounding box is the frame, as qhull's failure would make it anyway.
        let too_few = data.len() / dim <= dim;
        if frame == Frame::BoundingBox || dim == 1 || too_few || lo.iter().zip(&hi).any(|(a, b)| a == b) {
            return RefSampler::Box { lo, hi };
        }
        match hull_simplices(data, dim, false).or_else(|| hull_simplices(data, dim, true)) {
            Some((vertices, cumulative)) => RefSampler::Simplices { dim, vertices, cumulative },
            None => {
                log::warn!("convex hull of {} points in {dim}-D failed; sampling the bounding box", data.len() / dim);
                RefSampler::Box { lo, hi }
            }
        }
    }

    fn draw(&self, rng: &mut ChaCha8Rng, out: &mut [f64]) {
        match self {
            RefSampler::Box { lo, hi } => {
                for c in 0..out.len() {
                    out[c] = if hi[c] > lo[c] { rng.random_range(lo[c]..hi[c]) } else { lo[c] };
                }
            }
            RefSampler::Simplices { dim, vertices, cumulative } => {
                let total = *cumulative.last().expect("at least one simplex");
                let u = rng.random::<f64>() * total;
                let s = cumulative.partition_point(|&c| c < u).min(cumulative.len() - 1);
                // Flat Dirichlet weights: normalised exponentials.
                let mut w = [0.0f64; 17];
                let w = &mut w[..=*dim];
                let mut sum = 0.0;
                for x in w.iter_mut() {
                    *x = -(1.0 - rng.random::<f64>()).ln();
                    sum += *x;
                }
                out.iter_mut().for_each(|o| *o = 0.0);
                let base = s * (dim + 1) * dim;
                for (j, wj) in w.iter().enumerate() {
                    let v = &vertices[base + j * dim..base + (j + 1) * dim];
                    for c in 0..*dim {
                        out[c] += wj / sum * v[c];
                    }
                }
            }
        }
    }
}

/// Triangulates the convex hull of `data` into simplices (an interior point joined to each
/// triangulated facet). Returns their vertices and cumulative volumes, or `None` if qhull fails
/// or the hull has no volume. Dimensions up to 16.
fn hull_simplices(data: &[f64], dim: usize, joggle: bool) -> Option<(Vec<f64>, Vec<f64>)> {
    if dim > 16 {
        return None;
    }
    let mut builder = qhull::Qh::builder().compute(true).triangulate(true).capture_stdout(true).capture_stderr(true);
    if joggle {
        builder = builder.qhull_args(["QJ"]).ok()?;
    }
    let qh = builder.build_from_iter(data.chunks_exact(dim).map(|p| p.to_vec())).ok()?;
    let mut facets: Vec<Vec<f64>> = Vec::new();
    let mut center = vec![0.0; dim];
    let mut count = 0usize;
    for f in qh.facets() {
        let verts = f.vertices()?;
        let pts: Vec<&[f64]> = verts.iter().filter_map(|v| v.point()).collect();
        if pts.len() != dim {
            return None;
        }
        let mut flat = Vec::with_capacity(dim * dim);
        for p in pts {
            flat.extend_from_slice(&p[..dim]);
            for c in 0..dim {
                center[c] += p[c];
            }
            count += 1;
        }
        facets.push(flat);
    }
    if facets.is_empty() {
        return None;
    }
    center.iter_mut().for_each(|c| *c /= count as f64);
    let mut vertices = Vec::with_capacity(facets.len() * (dim + 1) * dim);
    let mut cumulative = Vec::with_capacity(facets.len());
    let mut acc = 0.0;
    for f in &facets {
        let m = nalgebra::DMatrix::from_fn(dim, dim, |r, c| f[r * dim + c] - center[c]);
        acc += m.determinant().abs();
        cumulative.push(acc);
        vertices.extend_from_slice(&center);
        vertices.extend_from_slice(f);
    }
    (acc > 0.0 && acc.is_finite()).then_some((vertices, cumulative))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn hull_samples_stay_inside_a_triangle() {
        let mut data = vec![0.0, 0.0, 1.0, 0.0, 0.0, 1.0];
        for i in 0..30 {
            let t = i as f64 / 30.0;
            data.extend_from_slice(&[0.3 * t, 0.3 * (1.0 - t)]);
        }
        let s = RefSampler::new(&data, 2, Frame::Hull);
        assert!(matches!(s, RefSampler::Simplices { .. }));
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let mut p = [0.0; 2];
        let mut mean = [0.0; 2];
        for _ in 0..4000 {
            s.draw(&mut rng, &mut p);
            assert!(p[0] >= -1e-9 && p[1] >= -1e-9 && p[0] + p[1] <= 1.0 + 1e-9, "{p:?}");
            mean[0] += p[0] / 4000.0;
            mean[1] += p[1] / 4000.0;
        }
        // The centroid of a uniform triangle is (1/3, 1/3).
        assert!((mean[0] - 1.0 / 3.0).abs() < 0.02 && (mean[1] - 1.0 / 3.0).abs() < 0.02, "{mean:?}");
    }

    #[test]
    fn brute_force_and_tree_find_the_same_neighbours() {
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        // Two blobs and some duplicates, as step vectors are (f32 precision).
        let mut data: Vec<f64> = (0..300)
            .flat_map(|i| {
                let c = if i % 2 == 0 { 0.0 } else { 3.0 };
                [c + rng.random::<f64>(), rng.random::<f64>(), c * 0.5 + rng.random::<f64>()]
            })
            .collect();
        let duplicates = data[..30].to_vec();
        data.extend(duplicates);
        let pts: Vec<[f32; 3]> = data.chunks_exact(3).map(|c| [c[0] as f32, c[1] as f32, c[2] as f32]).collect();
        let tree = Tree::<f32, 3> { tree: ImmutableKdTree::new_from_slice(&pts) };
        let brute = Brute3::new(&data);
        for (i, q) in data.chunks_exact(3).enumerate().step_by(7) {
            for k in [1, 5, 10, 40] {
                assert_eq!(tree.mean_knn(q, k, Some(i)), brute.mean_knn(q, k, Some(i)), "point {i}, k {k}");
                let r = [q[0] + 0.01, q[1] - 0.02, q[2]];
                assert_eq!(tree.mean_knn(&r, k, None), brute.mean_knn(&r, k, None), "query near {i}, k {k}");
            }
        }
    }

    #[test]
    fn flat_point_sets_do_not_fail() {
        // All points on the plane z = 0: qhull needs joggling or the box.
        let data: Vec<f64> = (0..200).flat_map(|i| [(i % 17) as f64, (i / 17) as f64, 0.0]).collect();
        let h = hopkins_index(&data, 3, &HopkinsParams::default(), 3).unwrap();
        assert!(h.is_finite() && (0.0..=1.0).contains(&h));
    }

    #[test]
    fn identical_points_give_one_half() {
        let data = vec![1.0; 3 * 50];
        assert_eq!(hopkins_index(&data, 3, &HopkinsParams::default(), 0).unwrap(), 0.5);
    }
}
