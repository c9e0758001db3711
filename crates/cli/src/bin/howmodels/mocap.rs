//! The motion-capture options every subcommand that reads INPUT shares (`--markers`, ...).

use std::path::{Path, PathBuf};

use howmodels_cli::Error;
use howmodels_core::trajectory::segmentation::Segmentation;
use howmodels_core::Segment;
use howmodels_io::mocap::{self, labels, MocapOptions, MocapOptionsBuilder, OptionError, OptionValue};

/// How a motion-capture INPUT (a Vicon Nexus trajectories `.csv`, a `.c3d`, a `.bvh`, or a
/// directory of them at any depth) becomes segments: the marker map gives the hand point and
/// the shoulders (centroids of markers), labels come from the file name or a manifest, each
/// recording is cut into movements where the smoothed hand speed exceeds a share of its peak.
#[derive(clap::Args, Clone, Debug)]
#[command(next_help_heading = "Motion-capture input (.csv Vicon, .c3d, .bvh, or a directory of them)")]
pub struct MocapArgs {
    /// Marker map roles, replacing those of the built-in set detected (vicon-upper-limb:
    /// L/RHAN1-4, L/RSHO1-4; tum: HAL, HAR, SBL, SBR; bvh: LeftHand, RightHand, LeftShoulder,
    /// RightShoulder): `role=M1+M2,...`, roles left_hand, right_hand, left_shoulder,
    /// right_shoulder; several markers make a centroid. E.g. `--markers right_hand=RFTP,left_hand=LFTP`.
    #[arg(long, value_name = "ROLE=M1+M2,...")]
    pub markers: Option<String>,
    /// A marker-map file: one `role = M1 M2 ...` per line, `#` comments (--markers wins).
    #[arg(long, value_name = "FILE")]
    pub marker_map: Option<PathBuf>,
    /// File-name pattern (regex on the name without extension) whose named groups are the
    /// labels: `action`; `arm`/`hand` (L, R, Left, Right -> bodyPartsUsed, and which hand's
    /// markers); any other group is an observable of that name. Default: the UE_ADL names
    /// (ADL001FL1, ADL003_AL1 -> participant, task, arm, trial).
    #[arg(long, value_name = "REGEX", conflicts_with = "manifest")]
    pub label_pattern: Option<String>,
    /// Load files whose name does not match the label pattern, without labels (the moving hand
    /// is then the one that travels farther), instead of failing.
    #[arg(long)]
    pub unlabelled: bool,
    /// A manifest CSV instead of file-name labels: `file,start,end,action,observable=value...`
    /// per movement (file relative to the manifest; start/end frame numbers, inclusive, or both
    /// empty to segment the file; action empty = the default action). INPUT is then ignored.
    #[arg(long, value_name = "FILE.csv")]
    pub manifest: Option<PathBuf>,
    /// Skip files whose name (without extension) matches this regex (calibration trials).
    #[arg(long, value_name = "REGEX", default_value = labels::DEFAULT_SKIP)]
    pub skip: String,
    /// Action class of the movements when no label gives one.
    #[arg(long, value_name = "NAME", default_value = labels::DEFAULT_ACTION)]
    pub mocap_action: String,
    /// Longest marker gap filled by a cubic spline, in frames; a longer one is filled by the
    /// rigid-body fit of the marker's cluster to its markers seen (at least three), else it
    /// refuses the file with the marker and frames named.
    #[arg(long, value_name = "FRAMES", default_value_t = mocap::gaps::DEFAULT_MAX_GAP)]
    pub max_gap: usize,
    /// A movement is where the smoothed hand speed exceeds this share of the recording's peak.
    #[arg(long, value_name = "SHARE", default_value_t = Segmentation::default().speed_share)]
    pub speed_share: f64,
    /// A recording whose hand speed (smoothed) never reaches this, in mm/s, holds no movement
    /// (its hand only jitters at rest).
    #[arg(long, value_name = "MM_PER_S", default_value_t = Segmentation::default().min_peak_speed)]
    pub min_peak_speed: f64,
    /// Frames of the moving average that smooths the hand speed.
    #[arg(long, value_name = "FRAMES", default_value_t = Segmentation::default().smooth_frames)]
    pub smooth_frames: usize,
    /// Shortest rest (seconds below the speed threshold) that separates two movements.
    #[arg(long, value_name = "SECONDS", default_value_t = Segmentation::default().min_rest)]
    pub min_rest: f64,
    /// A run of speed whose peak is below this share of the recording's peak is a twitch, not a
    /// movement.
    #[arg(long, value_name = "SHARE", default_value_t = Segmentation::default().min_peak_share)]
    pub min_peak_share: f64,
    /// Keep movements cut by the start or end of the recording (dropped by default).
    #[arg(long)]
    pub keep_incomplete: bool,
    /// Use each whole recording (or manifest range) as one movement: no segmentation.
    #[arg(long)]
    pub no_segment: bool,
    /// Millimetres per BVH unit (BVH does not say; 10 = centimetres).
    #[arg(long, value_name = "MM", default_value_t = mocap::bvh::DEFAULT_UNIT_MM)]
    pub bvh_unit_mm: f64,
    /// Abort at the first file of a directory that cannot be used (by default it is skipped
    /// with a warning, and the run ends with a summary of the files skipped).
    #[arg(long)]
    pub strict: bool,
}

impl Default for MocapArgs {
    /// The defaults of the command line.
    fn default() -> Self {
        let s = Segmentation::default();
        MocapArgs {
            markers: None,
            marker_map: None,
            label_pattern: None,
            unlabelled: false,
            manifest: None,
            skip: labels::DEFAULT_SKIP.to_string(),
            mocap_action: labels::DEFAULT_ACTION.to_string(),
            max_gap: mocap::gaps::DEFAULT_MAX_GAP,
            speed_share: s.speed_share,
            min_peak_speed: s.min_peak_speed,
            smooth_frames: s.smooth_frames,
            min_rest: s.min_rest,
            min_peak_share: s.min_peak_share,
            keep_incomplete: s.keep_incomplete,
            no_segment: false,
            bvh_unit_mm: mocap::bvh::DEFAULT_UNIT_MM,
            strict: false,
        }
    }
}

impl MocapArgs {
    /// The library options these arguments give, through the parser Prolog's
    /// `kb_load_mocap/2` uses too ([`mocap::options`]).
    pub fn options(&self) -> howmodels_cli::Result<MocapOptions> {
        use OptionValue::{Bool, Number, Text};
        let text = |s: &str| Text(s.to_string());
        let path = |p: &Path| Text(p.display().to_string());
        let mut given: Vec<(&str, OptionValue)> = Vec::new();
        if let Some(f) = &self.marker_map {
            given.push(("marker_map", path(f)));
        }
        if let Some(m) = &self.markers {
            given.push(("markers", text(m)));
        }
        if let Some(m) = &self.manifest {
            given.push(("manifest", path(m)));
        }
        if let Some(p) = &self.label_pattern {
            given.push(("label_pattern", text(p)));
        }
        given.extend([
            ("unlabelled", Bool(self.unlabelled)),
            ("skip", text(&self.skip)),
            ("action", text(&self.mocap_action)),
            ("max_gap", Number(self.max_gap as f64)),
            ("speed_share", Number(self.speed_share)),
            ("min_peak_speed", Number(self.min_peak_speed)),
            ("smooth_frames", Number(self.smooth_frames as f64)),
            ("min_rest", Number(self.min_rest)),
            ("min_peak_share", Number(self.min_peak_share)),
            ("keep_incomplete", Bool(self.keep_incomplete)),
            ("segment", Bool(!self.no_segment)),
            ("bvh_unit_mm", Number(self.bvh_unit_mm)),
            ("strict", Bool(self.strict)),
        ]);
        let mut b = MocapOptionsBuilder::new();
        for (name, value) in given {
            b.set(name, value).map_err(|e| match e {
                OptionError::Invalid(e) => Error::from(e),
                other => Error::param("mocap", other.to_string()),
            })?;
        }
        Ok(b.build()?)
    }

    /// True when INPUT is to be read as motion capture (or a manifest is given).
    pub fn applies(&self, input: &Path) -> bool {
        self.manifest.is_some() || mocap::is_mocap_input(input)
    }

    /// The segments of a motion-capture INPUT. Warnings go to stderr: one per file skipped
    /// (its error), the others; the summary of the files skipped is printed when the run ends
    /// ([`crate::common::at_end`]).
    pub fn read(&self, input: &Path) -> howmodels_cli::Result<Vec<Segment>> {
        let data = mocap::load(input, &self.options()?)?;
        for u in &data.report.unusable {
            eprintln!("howmodels: warning: skipped {}", u.error);
        }
        for w in data.report.warnings() {
            eprintln!("howmodels: warning: {}: {w}", input.display());
        }
        if let Some(s) = data.report.summary() {
            crate::common::at_end(format!("howmodels: warning: {}: {s}", input.display()));
        }
        Ok(data.segments)
    }
}
