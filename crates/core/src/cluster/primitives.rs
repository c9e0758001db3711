//! The probabilistic movement primitive of every leaf ([`crate::promp`]), learned with the tree
//! from the step vectors and end points it was built from (no pass over the input segments).

use rayon::prelude::*;

use crate::error::{Error, Result};
use crate::promp::{Promp, PrompFitter, PrompParams};
use crate::trajectory::{Point, StepSet};

/// Trajectory `i` of `set` as points: it ends at `last` and walks back by its steps (the
/// preprocessed points, up to the step vectors' `f32` rounding: below a micrometre on a reach).
pub(crate) fn points_of(set: &StepSet, i: usize, last: Point) -> Vec<Point> {
    let c = set.components();
    let mut pts = vec![last; c + 1];
    for k in (0..c).rev() {
        let s = set.step(i, k);
        for d in 0..3 {
            pts[k][d] = pts[k + 1][d] - f64::from(s[d]);
        }
    }
    pts
}

/// One primitive per leaf `0..leaves`: `placed` holds `(trajectory, leaf, outlier)` for every
/// trajectory. A leaf's primitive is learned from its members, the trajectories the leaf's
/// centroid is the mean of (outliers excluded); a leaf whose members were all outliers (which
/// eq. 12's test at two standard deviations does not produce) from the outliers placed in it.
/// Each leaf is learned on one thread, so the result does not depend on the thread count.
/// Trajectories whose primitive weights are fitted in one matrix product.
const PROMP_BATCH: usize = 512;

pub(crate) fn leaf_promps(
    set: &StepSet,
    last: &[Point],
    placed: &[(usize, usize, bool)],
    leaves: usize,
    params: &PrompParams,
) -> Result<Vec<Promp>> {
    let mut members: Vec<Vec<usize>> = vec![Vec::new(); leaves];
    let mut outliers: Vec<Vec<usize>> = vec![Vec::new(); leaves];
    for &(i, leaf, outlier) in placed {
        if outlier { &mut outliers[leaf] } else { &mut members[leaf] }.push(i);
    }
    (0..leaves)
        .into_par_iter()
        .map(|leaf| {
            let idx = if members[leaf].is_empty() { &outliers[leaf] } else { &members[leaf] };
            let mut fit = PrompFitter::new(set.components() + 1, params)?;
            // In batches: one matrix product per batch, and a bounded buffer of points.
            for chunk in idx.chunks(PROMP_BATCH) {
                let points: Vec<Vec<Point>> = chunk.iter().map(|&i| points_of(set, i, last[i])).collect();
                let demos: Vec<&[Point]> = points.iter().map(Vec::as_slice).collect();
                fit.push_batch(&demos)?;
            }
            fit.finish().map_err(|e| match e {
                Error::Empty { .. } => {
                    Error::InvalidModel { message: format!("cluster {} has no trajectory", leaf + 1) }
                }
                e => e,
            })
        })
        .collect()
}
