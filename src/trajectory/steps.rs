//! Eq. 2: step vectors delta, and the flat set of them that the kernels work on.

use super::Point;

/// Eq. 2: `delta^k = pi^{k+1} - pi^k`, the m-1 step vectors of a trajectory of m points.
pub fn step_vectors(points: &[Point]) -> Vec<Point> {
    points.windows(2).map(|w| [w[1][0] - w[0][0], w[1][1] - w[0][1], w[1][2] - w[0][2]]).collect()
}

/// The step vectors of n trajectories with the same number of components, stored flat in `f32`
/// as unit direction (index `(i * components + k) * 3`) and length (`i * components + k`), so
/// that the angle metric is a dot product. Zero vectors keep a zero "direction".
///
/// `f32` storage halves memory traffic; the angle of two unit vectors in `f32` is accurate to
/// about 1e-4 rad, far below any distance that matters for clustering (thresholds are ~0.15).
#[derive(Clone, Debug, Default)]
pub struct StepSet {
    n: usize,
    components: usize,
    units: Vec<f32>,
    norms: Vec<f32>,
}

impl StepSet {
    /// An empty set whose trajectories have `components` step vectors each.
    pub fn with_components(components: usize) -> Self {
        StepSet { components, ..Default::default() }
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
        assert_eq!(deltas.len(), self.components, "every trajectory needs the same number of components");
        for d in deltas {
            let v = [d[0] as f32, d[1] as f32, d[2] as f32];
            let norm = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            self.norms.push(norm);
            if norm > 0.0 && norm.is_finite() {
                self.units.extend(v.iter().map(|x| x / norm));
            } else {
                self.units.extend_from_slice(&[0.0; 3]);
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
    /// Step vector k of trajectory i (direction times length).
    #[inline]
    pub fn step(&self, i: usize, k: usize) -> [f32; 3] {
        let u = self.unit(i, k);
        let l = self.norm(i, k);
        [u[0] * l, u[1] * l, u[2] * l]
    }
    /// Unit direction of step k of trajectory i (zero for a zero step).
    #[inline]
    pub fn unit(&self, i: usize, k: usize) -> [f32; 3] {
        let o = (i * self.components + k) * 3;
        [self.units[o], self.units[o + 1], self.units[o + 2]]
    }
    /// Length of step k of trajectory i.
    #[inline]
    pub fn norm(&self, i: usize, k: usize) -> f32 {
        self.norms[i * self.components + k]
    }
    /// All unit directions of trajectory i, flat (`components * 3`).
    #[inline]
    pub fn units_of(&self, i: usize) -> &[f32] {
        let c = self.components * 3;
        &self.units[i * c..(i + 1) * c]
    }
    /// All lengths of trajectory i.
    #[inline]
    pub fn norms_of(&self, i: usize) -> &[f32] {
        &self.norms[i * self.components..(i + 1) * self.components]
    }
    /// A new set with the trajectories at `idx`, in that order.
    pub fn subset(&self, idx: &[usize]) -> StepSet {
        let c = self.components;
        let mut out = StepSet { n: idx.len(), components: c, ..Default::default() };
        out.units.reserve(idx.len() * c * 3);
        out.norms.reserve(idx.len() * c);
        for &i in idx {
            out.units.extend_from_slice(&self.units[i * c * 3..(i + 1) * c * 3]);
            out.norms.extend_from_slice(&self.norms[i * c..(i + 1) * c]);
        }
        out
    }
    /// Bytes held by the set.
    pub fn heap_bytes(&self) -> usize {
        4 * (self.units.len() + self.norms.len())
    }
}
