//! The options of a motion-capture load by name: the one parser and checker of
//! [`MocapOptions`] that the command line (`--max-gap 20`) and Prolog (`kb_load_mocap/2`'s
//! `max_gap(20)`) both go through, so that neither can accept what the other refuses or
//! miss an option the other has.
//!
//! | name | value | what |
//! |---|---|---|
//! | `markers` | text | roles of the marker map, `right_hand=RFTP,left_hand=LFTP` ([`super::markers`]) |
//! | `marker_map` | file | a marker-map file; `markers` wins where both give a role |
//! | `label_pattern` | regex | file-name pattern with named groups ([`super::labels`]) |
//! | `manifest` | file | a manifest CSV instead of file-name labels (excludes `label_pattern`) |
//! | `unlabelled` | bool | load files whose name does not match the pattern, without labels |
//! | `skip` | regex | skip files whose name (without extension) matches |
//! | `action` | name | the action of movements no label names |
//! | `max_gap` | frames | longest marker gap the spline fills (beyond: the rigid-body fit) |
//! | `speed_share`, `min_peak_speed`, `smooth_frames`, `min_rest`, `min_peak_share`, `keep_incomplete` | | the movement segmentation ([`howmodels_core::trajectory::segmentation`]) |
//! | `segment` | bool | `false`: each recording (or manifest range) is one movement |
//! | `bvh_unit_mm` | number | millimetres per BVH unit |
//! | `strict` | bool | abort a directory load at the first file that cannot be used |
//!
//! A value of the wrong kind or an unknown name is an [`OptionError`] naming the option; a value
//! of the right kind that is out of range (a share outside (0, 1), a regex that does not compile,
//! a marker map that cannot be read) is the library's error for it, from [`MocapOptionsBuilder::set`]
//! or [`MocapOptionsBuilder::build`].

use std::path::PathBuf;

use regex::Regex;

use super::labels::NamePattern;
use super::markers::MarkerOverrides;
use super::{LabelSource, MocapOptions};
use crate::error::{Error, Result};
use howmodels_core::trajectory::segmentation::Segmentation;

/// An option's value as the caller has it: text (a Prolog atom or string, a command-line
/// argument), a truth value, or a number. A truth value may also come as the text `true` /
/// `false`, a frame count as an integral number.
#[derive(Clone, Debug, PartialEq)]
pub enum OptionValue {
    /// Text: a name, a regex, a file, a marker list, or `true` / `false`.
    Text(String),
    /// A truth value.
    Bool(bool),
    /// A number.
    Number(f64),
}

/// What an option takes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// Text.
    Text,
    /// `true` or `false`.
    Bool,
    /// A finite number.
    Number,
    /// A whole number >= 0.
    Count,
}

impl Kind {
    /// What a value of this kind is, for messages.
    pub fn expected(self) -> &'static str {
        match self {
            Kind::Text => "an atom or string",
            Kind::Bool => "true or false",
            Kind::Number => "a number",
            Kind::Count => "a whole number >= 0",
        }
    }
}

/// Every option, with the kind of value it takes (module documentation).
pub const OPTIONS: [(&str, Kind); 17] = [
    ("markers", Kind::Text),
    ("marker_map", Kind::Text),
    ("label_pattern", Kind::Text),
    ("manifest", Kind::Text),
    ("unlabelled", Kind::Bool),
    ("skip", Kind::Text),
    ("action", Kind::Text),
    ("max_gap", Kind::Count),
    ("speed_share", Kind::Number),
    ("min_peak_speed", Kind::Number),
    ("smooth_frames", Kind::Count),
    ("min_rest", Kind::Number),
    ("min_peak_share", Kind::Number),
    ("keep_incomplete", Kind::Bool),
    ("segment", Kind::Bool),
    ("bvh_unit_mm", Kind::Number),
    ("strict", Kind::Bool),
];

/// An option the parser does not take as given.
#[derive(Debug, thiserror::Error)]
pub enum OptionError {
    /// No option has this name.
    #[error("unknown motion-capture option `{0}` (one of {list})", list = OPTIONS.map(|o| o.0).join(", "))]
    Unknown(String),
    /// The value is not of the option's kind.
    #[error("motion-capture option `{name}` needs {}", kind.expected())]
    Kind {
        /// The option.
        name: &'static str,
        /// What it takes.
        kind: Kind,
    },
    /// The value is of the right kind but refused (out of range, a file that cannot be read).
    #[error(transparent)]
    Invalid(#[from] Error),
}

/// [`MocapOptions`] built option by option ([`set`](Self::set)) from the defaults, checked by
/// [`build`](Self::build).
#[derive(Clone, Debug)]
pub struct MocapOptionsBuilder {
    opts: MocapOptions,
    markers: MarkerOverrides,
    marker_map: MarkerOverrides,
    label_pattern: Option<NamePattern>,
    manifest: Option<PathBuf>,
    segmentation: Segmentation,
    segment: bool,
}

impl Default for MocapOptionsBuilder {
    fn default() -> Self {
        let opts = MocapOptions::default();
        let segmentation = opts.segmentation.clone().unwrap_or_default();
        MocapOptionsBuilder {
            opts,
            markers: MarkerOverrides::default(),
            marker_map: MarkerOverrides::default(),
            label_pattern: None,
            manifest: None,
            segmentation,
            segment: true,
        }
    }
}

impl MocapOptionsBuilder {
    /// The defaults.
    pub fn new() -> Self {
        Self::default()
    }

    /// Sets option `name` (module documentation). A later `markers` adds to (and for the same
    /// role replaces) an earlier one; any other option given twice takes the later value.
    pub fn set(&mut self, name: &str, value: OptionValue) -> std::result::Result<(), OptionError> {
        let (name, kind) =
            OPTIONS.iter().copied().find(|o| o.0 == name).ok_or_else(|| OptionError::Unknown(name.into()))?;
        let wrong = || OptionError::Kind { name, kind };
        let text = || match &value {
            OptionValue::Text(s) => Ok(s.clone()),
            _ => Err(wrong()),
        };
        let flag = || match &value {
            OptionValue::Bool(b) => Ok(*b),
            OptionValue::Text(t) if t == "true" => Ok(true),
            OptionValue::Text(t) if t == "false" => Ok(false),
            _ => Err(wrong()),
        };
        let number = || match value {
            OptionValue::Number(x) if x.is_finite() => Ok(x),
            _ => Err(wrong()),
        };
        let count = || match value {
            OptionValue::Number(x) if x >= 0.0 && x.fract() == 0.0 && x <= u32::MAX as f64 => Ok(x as usize),
            _ => Err(wrong()),
        };
        match name {
            "markers" => self.markers = std::mem::take(&mut self.markers).merged(MarkerOverrides::parse_arg(&text()?)?),
            "marker_map" => self.marker_map = MarkerOverrides::read_file(&PathBuf::from(text()?))?,
            "label_pattern" => self.label_pattern = Some(NamePattern::new(&text()?)?),
            "manifest" => self.manifest = Some(PathBuf::from(text()?)),
            "unlabelled" => self.opts.require_labels = !flag()?,
            "skip" => self.opts.skip = Regex::new(&text()?).map_err(|e| Error::param("skip", e.to_string()))?,
            "action" => {
                let a = text()?;
                if a.trim().is_empty() {
                    return Err(Error::param("action", "the action name is empty").into());
                }
                self.opts.action = a;
            }
            "max_gap" => self.opts.max_gap = count()?,
            "speed_share" => self.segmentation.speed_share = number()?,
            "min_peak_speed" => self.segmentation.min_peak_speed = number()?,
            "smooth_frames" => self.segmentation.smooth_frames = count()?,
            "min_rest" => self.segmentation.min_rest = number()?,
            "min_peak_share" => self.segmentation.min_peak_share = number()?,
            "keep_incomplete" => self.segmentation.keep_incomplete = flag()?,
            "segment" => self.segment = flag()?,
            "bvh_unit_mm" => self.opts.bvh_unit_mm = number()?,
            "strict" => self.opts.strict = flag()?,
            _ => unreachable!("every name of OPTIONS is handled"),
        }
        Ok(())
    }

    /// Checks the options together and gives the [`MocapOptions`].
    pub fn build(self) -> Result<MocapOptions> {
        let mut o = self.opts;
        o.labels = match (self.manifest, self.label_pattern) {
            (Some(_), Some(_)) => {
                return Err(Error::param("manifest", "a manifest gives the labels: it excludes label_pattern"))
            }
            (Some(m), None) => LabelSource::Manifest(m),
            (None, Some(p)) => LabelSource::Pattern(p),
            (None, None) => o.labels,
        };
        o.markers = self.marker_map.merged(self.markers);
        self.segmentation.validate()?;
        o.segmentation = self.segment.then_some(self.segmentation);
        if !(o.bvh_unit_mm.is_finite() && o.bvh_unit_mm > 0.0) {
            return Err(Error::param("bvh_unit_mm", format!("{} must be a number > 0", o.bvh_unit_mm)));
        }
        Ok(o)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use OptionValue::{Bool, Number, Text};

    fn build(opts: &[(&str, OptionValue)]) -> std::result::Result<MocapOptions, String> {
        let mut b = MocapOptionsBuilder::new();
        for (k, v) in opts {
            b.set(k, v.clone()).map_err(|e| e.to_string())?;
        }
        b.build().map_err(|e| e.to_string())
    }

    #[test]
    fn every_option_is_read() {
        let dir = std::env::temp_dir().join(format!("hm-opts-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let map = dir.join("map.txt");
        std::fs::write(&map, "right_hand = A B\nleft_hand = C\n").unwrap();
        let o = build(&[
            ("marker_map", Text(map.display().to_string())),
            ("markers", Text("right_hand=RFTP".into())),
            ("label_pattern", Text("^(?P<task>[A-Z])$".into())),
            ("unlabelled", Text("true".into())),
            ("skip", Text("cal$".into())),
            ("action", Text("Combing".into())),
            ("max_gap", Number(20.0)),
            ("speed_share", Number(0.1)),
            ("min_peak_speed", Number(50.0)),
            ("smooth_frames", Number(7.0)),
            ("min_rest", Number(1.0)),
            ("min_peak_share", Number(0.3)),
            ("keep_incomplete", Bool(true)),
            ("bvh_unit_mm", Number(1.0)),
            ("strict", Bool(true)),
        ])
        .unwrap();
        std::fs::remove_dir_all(&dir).unwrap();
        let s = o.segmentation.as_ref().unwrap();
        assert_eq!(
            (s.speed_share, s.min_peak_speed, s.smooth_frames, s.min_rest, s.min_peak_share, s.keep_incomplete),
            (0.1, 50.0, 7, 1.0, 0.3, true)
        );
        assert_eq!((o.max_gap, o.bvh_unit_mm, o.strict, o.require_labels), (20, 1.0, true, false));
        assert_eq!(o.action, "Combing");
        assert!(o.skip.is_match("xcal"));
        assert!(matches!(&o.labels, LabelSource::Pattern(p) if p.as_str() == "^(?P<task>[A-Z])$"));
        // `markers` wins over the map where both give a role.
        use super::super::markers::Role;
        assert_eq!(o.markers.roles[&Role::RightHand], vec!["RFTP"]);
        assert_eq!(o.markers.roles[&Role::LeftHand], vec!["C"]);
        assert!(build(&[("segment", Text("false".into()))]).unwrap().segmentation.is_none());
    }

    #[test]
    fn wrong_kinds_unknown_names_and_bad_values_are_named() {
        let e = build(&[("max_gap", Number(2.5))]).unwrap_err();
        assert!(e.contains("`max_gap` needs a whole number"), "{e}");
        let e = build(&[("strict", Text("yes".into()))]).unwrap_err();
        assert!(e.contains("`strict` needs true or false"), "{e}");
        let e = build(&[("speed", Number(1.0))]).unwrap_err();
        assert!(e.contains("unknown motion-capture option `speed`") && e.contains("smooth_frames"), "{e}");
        let e = build(&[("speed_share", Number(1.5))]).unwrap_err();
        assert!(e.contains("speed_share") && e.contains("(0, 1)"), "{e}");
        let e = build(&[("skip", Text("(".into()))]).unwrap_err();
        assert!(e.contains("skip"), "{e}");
        let e = build(&[("manifest", Text("m.csv".into())), ("label_pattern", Text("(?P<x>.)".into()))]).unwrap_err();
        assert!(e.contains("excludes label_pattern"), "{e}");
        let e = build(&[("bvh_unit_mm", Number(0.0))]).unwrap_err();
        assert!(e.contains("bvh_unit_mm"), "{e}");
        let e = build(&[("smooth_frames", Number(0.0))]).unwrap_err();
        assert!(e.contains("smooth_frames"), "{e}");
    }
}
