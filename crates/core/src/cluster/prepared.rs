//! The input of CLUSTERTRAJ (Fig. 5) built up chunk by chunk: segments preprocessed (paper III)
//! into the step set of eq. 2, with their ids and end points.

use rayon::prelude::*;

use super::tree::{cluster_steps_with_progress, Clustering, Progress};
use super::ClusterParams;
use crate::error::{Error, Result};
use crate::trajectory::{Point, Preprocess, Segment, StepSet};

/// Segments preprocessed at a time.
const PREPROCESS_CHUNK: usize = 4096;

/// Segments preprocessed into the step set CLUSTERTRAJ works on, added chunk by chunk: the raw
/// segments (and their 100-point trajectories) need never be held all at once, e.g. when a
/// segments file is read in chunks (`howmodels_io::segments::for_each_chunk`).
pub struct Prepared {
    preprocess: Preprocess,
    set: Option<StepSet>,
    ids: Vec<String>,
    last: Vec<Point>,
    actions: std::collections::BTreeSet<String>,
}

impl Prepared {
    /// An empty set that will preprocess with `preprocess` (validated here).
    pub fn new(preprocess: &Preprocess) -> Result<Self> {
        preprocess.validate()?;
        Ok(Prepared {
            preprocess: preprocess.clone(),
            set: None,
            ids: Vec::new(),
            last: Vec::new(),
            actions: Default::default(),
        })
    }

    /// Preprocesses `segments` (in parallel) and adds them. Every trajectory must have as many
    /// points after preprocessing as the first one.
    pub fn push(&mut self, segments: &[Segment]) -> Result<()> {
        for chunk in segments.chunks(PREPROCESS_CHUNK) {
            self.push_chunk(chunk)?;
        }
        Ok(())
    }

    /// Makes room for `additional` more trajectories once their step count is known (after the
    /// first push), so that the step set is not reallocated (and briefly held twice) as it grows.
    pub fn reserve(&mut self, additional: usize) {
        if let Some(set) = &mut self.set {
            set.reserve(additional);
        }
        self.ids.reserve(additional);
        self.last.reserve(additional);
    }

    fn push_chunk(&mut self, segments: &[Segment]) -> Result<()> {
        let trajs: Vec<Vec<Point>> = segments.par_iter().map(|s| self.preprocess.apply(s)).collect::<Result<_>>()?;
        for (seg, t) in segments.iter().zip(&trajs) {
            let set = self.set.get_or_insert_with(|| StepSet::with_components(t.len().saturating_sub(1)));
            if t.len() != set.components() + 1 {
                return Err(Error::Segment {
                    id: seg.id.clone(),
                    message: format!(
                        "{} points after preprocessing, the first segment has {}; resample to a common length",
                        t.len(),
                        set.components() + 1
                    ),
                });
            }
            set.push(&crate::trajectory::step_vectors(t));
            self.last.push(t[t.len() - 1]);
            self.ids.push(seg.id.clone());
            if !seg.action.is_empty() {
                self.actions.insert(seg.action.clone());
            }
        }
        Ok(())
    }

    /// Trajectories added so far.
    pub fn len(&self) -> usize {
        self.ids.len()
    }

    /// True before anything was added.
    pub fn is_empty(&self) -> bool {
        self.ids.is_empty()
    }

    /// CLUSTERTRAJ on everything added; the model records the preprocessing and, when every
    /// segment had the same action class, that class.
    pub fn cluster(&self, params: &ClusterParams, progress: Progress<'_>) -> Result<Clustering> {
        let Some(set) = &self.set else {
            return Err(Error::Empty { what: "segments to cluster" });
        };
        let mut c = cluster_steps_with_progress(set, &self.ids, &self.last, params, progress)?;
        c.model.preprocess = self.preprocess.clone();
        if self.actions.len() == 1 {
            c.model.action = self.actions.iter().next().cloned();
        }
        Ok(c)
    }
}
