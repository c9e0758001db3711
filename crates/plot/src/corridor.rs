//! The corridor of a cluster's movement primitive (docs/promp.md) as a band in a 2-D view:
//! mean +- 2 standard deviations, across the path.
//!
//! At each point the band is as wide as the primitive's covariance is in the direction normal
//! to the projected path there (`2 sqrt(n^T C n)` either side, with `C` the covariance of the
//! two coordinates of the view and `n` the unit normal of the path's tangent), so a corridor
//! that is wide along the path (where people differ in timing, not in place) does not look wide.

use howmodels_core::cluster::ClusterModel;
use howmodels_core::promp::Cov3;
use howmodels_core::trajectory::Point;
use plotters::style::RGBColor;

use super::style::{cluster_colour, View};

/// One cluster's corridor: the primitive's mean and covariance at each of the model's points.
pub(crate) struct Band {
    pub mean: Vec<Point>,
    pub cov: Vec<Cov3>,
    pub colour: RGBColor,
}

/// Standard deviations either side of the mean.
pub(crate) const SDS: f64 = 2.0;

/// The corridor of every leaf that has a primitive, at the model's points (none for a model
/// without primitives, e.g. an older file).
pub(crate) fn bands(model: &ClusterModel) -> Vec<Band> {
    model
        .root
        .leaves()
        .into_iter()
        .filter_map(|leaf| {
            let k = leaf.cluster_id?;
            let c = model.promp(k)?.corridor(model.components + 1);
            Some(Band { mean: c.mean, cov: c.cov, colour: cluster_colour(k) })
        })
        .collect()
}

/// The band's outline in `view`: the upper side along the path, then the lower side back.
pub(crate) fn outline(band: &Band, view: View) -> Vec<(f64, f64)> {
    let pts: Vec<(f64, f64)> = band.mean.iter().map(|p| view.project(p)).collect();
    let n = pts.len();
    let mut upper = Vec::with_capacity(n);
    let mut lower = Vec::with_capacity(n);
    for i in 0..n {
        let (a, b) = (pts[i.saturating_sub(1)], pts[(i + 1).min(n - 1)]);
        let (tx, ty) = (b.0 - a.0, b.1 - a.1);
        let len = (tx * tx + ty * ty).sqrt();
        let c = &band.cov[i];
        let (chh, chv, cvv) = (c[view.h][view.h], c[view.h][view.v], c[view.v][view.v]);
        let (nx, ny, var) = if len > 0.0 {
            let (nx, ny) = (-ty / len, tx / len);
            (nx, ny, nx * nx * chh + 2.0 * nx * ny * chv + ny * ny * cvv)
        } else {
            // No direction here (a path standing still): the widest the covariance is.
            let tr = chh + cvv;
            let det = chh * cvv - chv * chv;
            (0.0, 1.0, 0.5 * tr + (0.25 * tr * tr - det).max(0.0).sqrt())
        };
        let half = SDS * var.max(0.0).sqrt();
        upper.push((pts[i].0 + half * nx, pts[i].1 + half * ny));
        lower.push((pts[i].0 - half * nx, pts[i].1 - half * ny));
    }
    upper.extend(lower.into_iter().rev());
    upper
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_band_is_two_sds_across_the_path_and_ignores_the_spread_along_it() {
        // A straight path along x; variance 4 along x (timing), 1 along y (place).
        let mean: Vec<Point> = (0..5).map(|i| [i as f64, 0.0, 0.0]).collect();
        let cov = vec![[[4.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 9.0]]; 5];
        let band = Band { mean, cov, colour: RGBColor(0, 0, 0) };
        let top = outline(&band, View::TOP);
        assert_eq!(top.len(), 10);
        for (i, &(x, y)) in top[..5].iter().enumerate() {
            assert!((x - i as f64).abs() < 1e-12 && (y - 2.0).abs() < 1e-12, "{i}: ({x}, {y})");
        }
        for &(_, y) in &top[5..] {
            assert!((y + 2.0).abs() < 1e-12, "{y}");
        }
        // Seen from the side (y-z), the path stands still: the widest spread of that view, 3 sd.
        let side = outline(&band, View::SIDE_YZ);
        assert!(side[..5].iter().all(|&(_, z)| (z - 6.0).abs() < 1e-12), "{side:?}");
    }
}
