//! Eq. 2: step vectors delta, and the flat set of them that the kernels work on.

use super::Point;

/// Eq. 2: `delta^k = pi^{k+1} - pi^k`, the m-1 step vectors of a trajectory of m points.
pub fn step_vectors(points: &[Point]) -> Vec<Point> {
    points.windows(2).map(|w| [w[1][0] - w[0][0], w[1][1] - w[0][1], w[1][2] - w[0][2]]).collect()
}

/// The step vectors of n trajectories with the same number of components c, stored in `f32`
/// as structure of arrays per trajectory: `c` x, `c` y and `c` z of the unit directions, then
/// the `c` lengths, so that the metric kernel runs over contiguous lanes (SIMD). Zero vectors
/// keep a zero "direction".
///
/// `f32` costs no accuracy that matters: the angle of two unit vectors in `f32` is accurate to
/// about 1e-4 rad, far below any distance that matters for clustering (thresholds are ~0.15).
#[derive(Clone, Debug, Default)]
pub struct StepSet {
    n: usize,
    components: usize,
    data: Vec<f32>,
}

impl StepSet {
    /// An empty set whose trajectories have `components` step vectors each.
    pub fn with_components(components: usize) -> Self {
        StepSet { components, ..Default::default() }
    }

    /// Makes room for `additional` more trajectories (no reallocation while they are pushed).
    pub fn reserve(&mut self, additional: usize) {
        self.data.reserve_exact(additional * self.components * 4);
    }

    /// Builds the set from preprocessed trajectories of equal length (`components + 1` points).
    pub fn from_trajectories<'a>(trajs: impl IntoIterator<Item = &'a [Point]>, components: usize) -> Self {
        let mut set = StepSet::with_components(components);
        for t in trajs {
            set.push(&step_vectors(t));
        }
        set
    }

    /// Appends one trajectory's step vectors; panics if the count differs from `components`.
    pub fn push(&mut self, deltas: &[Point]) {
        let c = self.components;
        assert_eq!(deltas.len(), c, "every trajectory needs the same number of components");
        let base = self.data.len();
        self.data.resize(base + 4 * c, 0.0);
        let block = &mut self.data[base..];
        for (k, d) in deltas.iter().enumerate() {
            let v = [d[0] as f32, d[1] as f32, d[2] as f32];
            let norm = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            block[3 * c + k] = norm;
            if norm > 0.0 && norm.is_finite() {
                for (j, x) in v.iter().enumerate() {
                    block[j * c + k] = x / norm;
                }
            }
        }
        self.n += 1;
    }

    /// Number of trajectories.
    pub fn len(&self) -> usize {
        self.n
    }
    /// True when the set holds no trajectory.
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }
    /// Step vectors per trajectory (m - 1).
    pub fn components(&self) -> usize {
        self.components
    }
    /// The step vectors of trajectory i, as the metric reads them.
    #[inline]
    pub fn view(&self, i: usize) -> Steps<'_> {
        let c = self.components;
        let b = &self.data[4 * c * i..4 * c * (i + 1)];
        Steps { x: &b[..c], y: &b[c..2 * c], z: &b[2 * c..3 * c], len: &b[3 * c..] }
    }
    /// Unit direction of step k of trajectory i (zero for a zero step).
    #[inline]
    pub fn unit(&self, i: usize, k: usize) -> [f32; 3] {
        let v = self.view(i);
        [v.x[k], v.y[k], v.z[k]]
    }
    /// Length of step k of trajectory i.
    #[inline]
    pub fn norm(&self, i: usize, k: usize) -> f32 {
        self.data[4 * self.components * i + 3 * self.components + k]
    }
    /// Step vector k of trajectory i (direction times length).
    #[inline]
    pub fn step(&self, i: usize, k: usize) -> [f32; 3] {
        let u = self.unit(i, k);
        let l = self.norm(i, k);
        [u[0] * l, u[1] * l, u[2] * l]
    }
    /// A new set with the trajectories at `idx`, in that order.
    pub fn subset(&self, idx: &[usize]) -> StepSet {
        let w = 4 * self.components;
        let mut data = Vec::with_capacity(idx.len() * w);
        for &i in idx {
            data.extend_from_slice(&self.data[i * w..(i + 1) * w]);
        }
        StepSet { n: idx.len(), components: self.components, data }
    }
    /// Bytes held by the set.
    pub fn heap_bytes(&self) -> usize {
        4 * self.data.len()
    }
}

/// One trajectory's step vectors as structure of arrays: unit directions `x`, `y`, `z` and
/// lengths `len`, all of the same length (the components).
#[derive(Clone, Copy, Debug)]
pub struct Steps<'a> {
    pub x: &'a [f32],
    pub y: &'a [f32],
    pub z: &'a [f32],
    pub len: &'a [f32],
}

impl<'a> Steps<'a> {
    /// The first `c` components (all of them when `c` is at least their number).
    pub fn prefix(self, c: usize) -> Steps<'a> {
        let c = c.min(self.len.len());
        Steps { x: &self.x[..c], y: &self.y[..c], z: &self.z[..c], len: &self.len[..c] }
    }

    /// The components `range` (panics where it is out of bounds, as slicing does).
    pub fn range(self, range: std::ops::Range<usize>) -> Steps<'a> {
        Steps { x: &self.x[range.clone()], y: &self.y[range.clone()], z: &self.z[range.clone()], len: &self.len[range] }
    }
}

/// Owned [`Steps`] (e.g. a centroid).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct OwnedSteps {
    pub x: Vec<f32>,
    pub y: Vec<f32>,
    pub z: Vec<f32>,
    pub len: Vec<f32>,
}

impl OwnedSteps {
    /// From step vectors in `f64`.
    pub fn from_steps(steps: &[Point]) -> Self {
        let mut o = OwnedSteps::default();
        for s in steps {
            let l = (s[0] * s[0] + s[1] * s[1] + s[2] * s[2]).sqrt();
            let u = if l > 0.0 && l.is_finite() { [s[0] / l, s[1] / l, s[2] / l] } else { [0.0; 3] };
            o.x.push(u[0] as f32);
            o.y.push(u[1] as f32);
            o.z.push(u[2] as f32);
            o.len.push(l as f32);
        }
        o
    }
    /// Borrowed view.
    pub fn view(&self) -> Steps<'_> {
        Steps { x: &self.x, y: &self.y, z: &self.z, len: &self.len }
    }
}
