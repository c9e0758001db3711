//! Labels and observables of motion-capture movements: from the file name, or from a manifest.
//!
//! **File-name pattern**: a regular expression (Rust `regex` syntax) matched against the file's
//! name without its extension; its named groups become the labels:
//!
//! * `action`: the segment's action class (else the default action, `Reaching`);
//! * `arm` or `hand`: `L`/`R`/`Left`/`Right`/`LeftHand`/`RightHand` (any case): the observable
//!   `bodyPartsUsed` = `LeftHand` / `RightHand`, and which hand's markers make the trajectory;
//! * every other group: an observable of that name with the matched text.
//!
//! The default pattern [`UE_ADL_PATTERN`] reads UE_ADL names such as `ADL001FL1` and
//! `ADL003_AL1`: `participant` (`ADL001`), `task`, `arm`, `trial`; for this default only the task
//! code is spelled out ([`UE_ADL_TASKS`]: `F` -> `ReachForward`, ...). Files whose name matches
//! the skip pattern (default [`DEFAULT_SKIP`]: `..._static`, calibration trials) are not loaded.
//!
//! **Manifest** (`--manifest FILE.csv`): one movement per line, `#` lines are comments, an
//! optional header line starting with `file,`:
//!
//! ```text
//! file,start,end,action,observable=value...
//! ADL001/ADL001FL1.csv,120,260,Reaching,bodyPartsUsed=RightHand,objectActedOn=Target
//! session2.c3d,,,Reaching,bodyPartsUsed=LeftHand
//! ```
//!
//! `file` is relative to the manifest's directory; `start` and `end` are frame numbers of the
//! file (inclusive); both empty means "segment the file automatically" (every movement found gets
//! the line's labels); `action` empty means the default action. `bodyPartsUsed` picks the hand
//! as `arm` does. A file may appear on several lines.

use crate::tum_vocab::HandNames;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use regex::Regex;

use crate::error::{Error, Result};
use howmodels_core::trajectory::{observable, Hand};

/// The default file-name pattern, for UE_ADL names (`ADL001FL1`, `ADL003_AL1`).
pub const UE_ADL_PATTERN: &str = r"^(?P<participant>ADL\d+)_?(?P<task>[FADC])(?P<arm>[LR])(?P<trial>\d+)$";

/// The task codes of UE_ADL and the names the default pattern gives them.
pub const UE_ADL_TASKS: [(&str, &str); 4] =
    [("F", "ReachForward"), ("A", "ReachAcross"), ("D", "Drinking"), ("C", "CombingHair")];

/// Files whose name (without extension) matches this are skipped: calibration trials.
pub const DEFAULT_SKIP: &str = r"(?i)_static$";

/// The action class given when no label names one.
pub const DEFAULT_ACTION: &str = "Reaching";

/// The labels of one movement (or of all movements of a file).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Labels {
    /// Action class, if a label gives it.
    pub action: Option<String>,
    /// The moving hand, if a label gives it.
    pub hand: Option<Hand>,
    /// Observables (including `bodyPartsUsed` when the hand is known).
    pub observables: BTreeMap<String, String>,
}

/// Reads a hand from `L`, `R`, `Left`, `Right`, `LeftHand`, `RightHand` (any case).
pub fn parse_hand(s: &str) -> Option<Hand> {
    match s.trim().to_ascii_lowercase().as_str() {
        "l" | "left" | "lefthand" => Some(Hand::Left),
        "r" | "right" | "righthand" => Some(Hand::Right),
        _ => None,
    }
}

/// A file-name pattern with named groups.
#[derive(Clone, Debug)]
pub struct NamePattern {
    regex: Regex,
    /// Value spellings per group (only the default pattern has some: the task codes).
    values: BTreeMap<String, BTreeMap<String, String>>,
}

impl NamePattern {
    /// A user pattern; errors name the option.
    pub fn new(pattern: &str) -> Result<Self> {
        let regex = Regex::new(pattern).map_err(|e| Error::param("label-pattern", e.to_string()))?;
        if regex.capture_names().flatten().next().is_none() {
            return Err(Error::param("label-pattern", format!("`{pattern}` has no named group `(?P<name>...)`")));
        }
        Ok(NamePattern { regex, values: BTreeMap::new() })
    }

    /// The UE_ADL default ([`UE_ADL_PATTERN`], task codes spelled out).
    pub fn ue_adl() -> Self {
        let mut p = NamePattern::new(UE_ADL_PATTERN).expect("valid pattern");
        p.values.insert(
            observable::TASK.into(),
            UE_ADL_TASKS.iter().map(|(k, v)| (k.to_string(), v.to_string())).collect(),
        );
        p
    }

    /// The pattern's text.
    pub fn as_str(&self) -> &str {
        self.regex.as_str()
    }

    /// The labels of a file named `stem` (no extension), or `None` when it does not match.
    /// Errors (naming `file`) for an `arm` / `hand` group that is no hand.
    pub fn labels(&self, stem: &str, file: &str) -> Result<Option<Labels>> {
        let Some(caps) = self.regex.captures(stem) else { return Ok(None) };
        let mut out = Labels::default();
        for name in self.regex.capture_names().flatten() {
            let Some(m) = caps.name(name) else { continue };
            let text = m.as_str();
            match name {
                "action" => out.action = Some(text.to_string()),
                "arm" | "hand" => {
                    let hand = parse_hand(text).ok_or_else(|| {
                        Error::parse(
                            file,
                            0,
                            format!("file name group `{name}` is `{text}`, not a hand (L, R, Left, Right)"),
                        )
                    })?;
                    out.hand = Some(hand);
                    out.observables.insert(observable::BODY_PARTS_USED.into(), hand.body_part().into());
                }
                _ => {
                    let value = self.values.get(name).and_then(|m| m.get(text)).map_or(text, String::as_str);
                    out.observables.insert(name.to_string(), value.to_string());
                }
            }
        }
        Ok(Some(out))
    }
}

/// One line of a manifest.
#[derive(Clone, Debug, PartialEq)]
pub struct ManifestEntry {
    /// The recording (resolved against the manifest's directory).
    pub file: PathBuf,
    /// First and last frame number (inclusive), or `None` to segment automatically.
    pub range: Option<(i64, i64)>,
    /// The labels of the line.
    pub labels: Labels,
    /// Line in the manifest.
    pub line: usize,
}

/// Reads a manifest file (format in the module documentation).
pub fn read_manifest(path: &Path) -> Result<Vec<ManifestEntry>> {
    let text = super::super::read_text(path, 64 << 20)?;
    let dir = path.parent().unwrap_or(Path::new("."));
    parse_manifest(&text, &path.display().to_string(), dir)
}

/// [`read_manifest`] on text; `dir` resolves the file names.
pub fn parse_manifest(text: &str, file: &str, dir: &Path) -> Result<Vec<ManifestEntry>> {
    let mut out = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let no = i + 1;
        let t = line.trim();
        if t.is_empty() || t.starts_with('#') || (out.is_empty() && t.to_ascii_lowercase().starts_with("file,")) {
            continue;
        }
        let fields: Vec<&str> = t.split(',').map(str::trim).collect();
        if fields.len() < 4 {
            return Err(Error::parse(
                file,
                no,
                format!("{} fields, expected file,start,end,action[,observable=value...]", fields.len()),
            ));
        }
        if fields[0].is_empty() {
            return Err(Error::parse(file, no, "file: empty"));
        }
        let frame = |k: usize, what: &str| -> Result<Option<i64>> {
            if fields[k].is_empty() {
                return Ok(None);
            }
            fields[k]
                .parse::<i64>()
                .map(Some)
                .map_err(|_| Error::parse(file, no, format!("{what}: `{}` is not a frame number", fields[k])))
        };
        let range = match (frame(1, "start")?, frame(2, "end")?) {
            (Some(a), Some(b)) if a <= b => Some((a, b)),
            (Some(a), Some(b)) => return Err(Error::parse(file, no, format!("start {a} is after end {b}"))),
            (None, None) => None,
            _ => return Err(Error::parse(file, no, "start and end: give both or neither")),
        };
        let mut labels = Labels { action: (!fields[3].is_empty()).then(|| fields[3].to_string()), ..Labels::default() };
        for f in &fields[4..] {
            if f.is_empty() {
                continue;
            }
            let (k, v) =
                f.split_once('=').ok_or_else(|| Error::parse(file, no, format!("`{f}`: expected observable=value")))?;
            let (k, v) = (k.trim(), v.trim());
            if k.is_empty() || v.is_empty() {
                return Err(Error::parse(file, no, format!("`{f}`: empty observable or value")));
            }
            if k == observable::BODY_PARTS_USED || k == "arm" || k == "hand" {
                let hand = parse_hand(v)
                    .ok_or_else(|| Error::parse(file, no, format!("{k}: `{v}` is not a hand (LeftHand, RightHand)")))?;
                labels.hand = Some(hand);
                labels.observables.insert(observable::BODY_PARTS_USED.into(), hand.body_part().into());
            } else {
                labels.observables.insert(k.to_string(), v.to_string());
            }
        }
        out.push(ManifestEntry { file: dir.join(fields[0]), range, labels, line: no });
    }
    if out.is_empty() {
        return Err(Error::parse(file, 1, "no movement in the manifest"));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_pattern_reads_ue_adl_names() {
        let p = NamePattern::ue_adl();
        let l = p.labels("ADL003_AL1", "f").unwrap().unwrap();
        assert_eq!(l.hand, Some(Hand::Left));
        assert_eq!(l.observables["task"], "ReachAcross");
        assert_eq!(l.observables["participant"], "ADL003");
        assert_eq!(l.observables["trial"], "1");
        assert_eq!(l.observables["bodyPartsUsed"], "LeftHand");
        let l = p.labels("ADL001DR5", "f").unwrap().unwrap();
        assert_eq!((l.hand, l.observables["task"].as_str()), (Some(Hand::Right), "Drinking"));
        assert!(p.labels("ADL001_static", "f").unwrap().is_none());
    }

    #[test]
    fn a_user_pattern_gives_action_and_raw_values() {
        let p = NamePattern::new(r"^(?P<subject>s\d+)-(?P<action>[A-Za-z]+)-(?P<hand>left|right)$").unwrap();
        let l = p.labels("s2-Drinking-left", "f").unwrap().unwrap();
        assert_eq!(l.action.as_deref(), Some("Drinking"));
        assert_eq!(l.observables["subject"], "s2");
        assert_eq!(l.observables["bodyPartsUsed"], "LeftHand");
        let p = NamePattern::new(r"^(?P<arm>\w)$").unwrap();
        assert!(p.labels("x", "f.csv").unwrap_err().to_string().contains("not a hand"));
        assert!(NamePattern::new("abc").unwrap_err().to_string().contains("no named group"));
    }

    #[test]
    fn a_manifest_is_parsed_and_bad_lines_are_named() {
        let text = "file,start,end,action\n# c\na.csv,10,20,Reaching,bodyPartsUsed=RightHand,objectActedOn=Cup\nb.c3d,,,,task=X\n";
        let m = parse_manifest(text, "m.csv", Path::new("/d")).unwrap();
        assert_eq!(m.len(), 2);
        assert_eq!((m[0].file.clone(), m[0].range, m[0].line), (PathBuf::from("/d/a.csv"), Some((10, 20)), 3));
        assert_eq!(m[0].labels.hand, Some(Hand::Right));
        assert_eq!(m[0].labels.observables["objectActedOn"], "Cup");
        assert_eq!((m[1].range, m[1].labels.action.clone()), (None, None));
        for (bad, what) in [
            ("a.csv,x,2,R", "start"),
            ("a.csv,5,2,R", "after end"),
            ("a.csv,5,,R", "both"),
            ("a.csv,1,2,R,zz", "observable=value"),
            ("a.csv,1,2,R,arm=up", "not a hand"),
        ] {
            let e = parse_manifest(bad, "m.csv", Path::new(".")).unwrap_err().to_string();
            assert!(e.starts_with("m.csv:1:") && e.contains(what), "{bad}: {e}");
        }
    }
}
