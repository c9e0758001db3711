//! The basis of a ProMP (Paraschos et al. 2013, sec. 2.1): normalised Gaussian radial basis
//! functions over the phase.

/// Two neighbouring basis functions cross at this share of their peak, midway between their
/// centres: the `overlap` default of Python's `movement-primitives` (0.7), so that the class-level
/// ProMP of `bench/peers` and ours have the same basis.
pub const OVERLAP: f64 = 0.7;

/// The standard deviation (phase units) of each of `count` Gaussian basis functions with centres
/// evenly over `[0, 1]` (spacing `1 / (count - 1)`): `spacing / (2 sqrt(-2 ln OVERLAP))`, so that
/// neighbours cross at [`OVERLAP`] of their peak.
pub fn basis_width(count: usize) -> f64 {
    let spacing = 1.0 / (count.max(2) - 1) as f64;
    spacing / (2.0 * (-2.0 * OVERLAP.ln()).sqrt())
}

/// `phi(z)`: the `count` normalised basis functions at phase `z`,
/// `b_j(z) = exp(-(z - c_j)^2 / (2 width^2))`, `phi_j = b_j / sum_k b_k`, centres
/// `c_j = j / (count - 1)`. They sum to one at every phase, so a constant trajectory has equal
/// weights.
pub fn basis_row(count: usize, width: f64, z: f64) -> Vec<f64> {
    let last = (count.max(2) - 1) as f64;
    // Subtracting the largest exponent (the nearest centre's) keeps the sum away from underflow
    // for a phase far outside [0, 1].
    let e: Vec<f64> = (0..count)
        .map(|j| {
            let d = z - j as f64 / last;
            -d * d / (2.0 * width * width)
        })
        .collect();
    let top = e.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let b: Vec<f64> = e.iter().map(|v| (v - top).exp()).collect();
    let s: f64 = b.iter().sum();
    b.into_iter().map(|v| v / s).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn neighbours_cross_at_the_overlap() {
        let j = 11;
        let w = basis_width(j);
        let mid = 0.5 / (j - 1) as f64;
        let b = (-(mid * mid) / (2.0 * w * w)).exp();
        assert!((b - OVERLAP).abs() < 1e-12, "{b}");
    }

    #[test]
    fn the_basis_is_normalised_everywhere() {
        for z in [-3.0, 0.0, 0.123, 0.5, 1.0, 7.0] {
            let r = basis_row(15, basis_width(15), z);
            assert!((r.iter().sum::<f64>() - 1.0).abs() < 1e-12);
            assert!(r.iter().all(|v| v.is_finite() && *v >= 0.0));
        }
        // At a centre its own function is the largest.
        let r = basis_row(15, basis_width(15), 3.0 / 14.0);
        let best = r.iter().enumerate().fold((0, 0.0), |b, (i, &v)| if v > b.1 { (i, v) } else { b });
        assert_eq!(best.0, 3);
    }
}
