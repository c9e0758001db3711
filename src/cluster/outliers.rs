//! Eq. 12: outlier detection.

/// Eq. 12, read as in `notes/paper-readings.md`: `x_k` is trajectory k's mean distance to the
/// other members (the row mean of eq. 11's distance matrix, "the mean distances within a cluster
/// computed by (11) are used"), and k is an outlier when `x_k` lies more than `sigma` standard
/// deviations *above* the mean of those values. (A component-wise two-sided 2-sigma test over ~99
/// step components would flag most trajectories of any data set; and being unusually *close* to
/// everyone is no tracking error.) Returns the positions in `x` of the outliers, ascending.
///
/// Sets smaller than `min_n` are not tested: a standard deviation of a handful of values says
/// nothing. A set without spread (`sigma = 0`) has no outliers.
pub fn outliers(x: &[f64], sigma: f64, min_n: usize) -> Vec<usize> {
    let n = x.len();
    if n < min_n.max(3) {
        return Vec::new();
    }
    let mean = x.iter().sum::<f64>() / n as f64;
    let sd = (x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n as f64).sqrt();
    if sd <= 1e-12 {
        return Vec::new();
    }
    (0..n).filter(|&k| (x[k] - mean) / sd > sigma).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flags_only_the_far_one() {
        let mut x = vec![0.1, 0.11, 0.09, 0.1, 0.12, 0.1, 0.08, 0.1, 0.11, 0.1];
        x.push(0.6);
        assert_eq!(outliers(&x, 2.0, 10), vec![10]);
    }

    #[test]
    fn unusually_close_is_no_outlier() {
        let mut x = vec![0.5; 20];
        x[3] = 0.0;
        assert!(outliers(&x, 2.0, 10).is_empty());
    }

    #[test]
    fn small_or_flat_sets_have_none() {
        assert!(outliers(&[0.1, 0.9, 0.1], 2.0, 10).is_empty());
        assert!(outliers(&[0.3; 50], 2.0, 10).is_empty());
    }
}
