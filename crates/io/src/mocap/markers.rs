//! The marker map: which markers (or BVH joints) make the hand point and the two shoulders.
//!
//! Each of the four roles (`left_hand`, `right_hand`, `left_shoulder`, `right_shoulder`) is the
//! **centroid** of one or more markers, taken per frame. Built-in sets ([`BUILTIN`]), tried in
//! order; the first one whose shoulders and at least one hand are all in the recording is used:
//!
//! | set | left_hand | right_hand | left_shoulder | right_shoulder |
//! |---|---|---|---|---|
//! | `vicon-upper-limb` (UE_ADL) | LHAN1-4 | RHAN1-4 | LSHO1-4 | RSHO1-4 |
//! | `tum` (TUM Kitchen) | HAL | HAR | SBL | SBR |
//! | `bvh` (the usual joint names) | LeftHand | RightHand | LeftShoulder | RightShoulder |
//!
//! Marker names match ignoring ASCII case and a `Subject:` prefix (Vicon writes
//! `ADL001:RHAN1`, Mixamo BVH `mixamorig:RightHand`).
//!
//! **Overrides** replace single roles of whatever set is detected (or make up a whole map when
//! none fits). On the command line: `--markers right_hand=RFTP,left_hand=LFTP`; in a file
//! (`--marker-map FILE`), one role per line, `#` starts a comment:
//!
//! ```text
//! # hand = fingertip instead of the hand cluster
//! right_hand = RFTP
//! left_hand  = LFTP
//! left_shoulder = LSHO1 LSHO2 LSHO3 LSHO4
//! ```
//!
//! Several markers of one role are separated by spaces or `+` (`RSHO1+RSHO2`).

use std::collections::BTreeMap;
use std::path::Path;

use crate::error::{Error, Result};
use howmodels_core::trajectory::Hand;

/// The four points a segment needs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Role {
    /// The left hand point.
    LeftHand,
    /// The right hand point.
    RightHand,
    /// The left shoulder point.
    LeftShoulder,
    /// The right shoulder point.
    RightShoulder,
}

impl Role {
    /// All roles, in the order of the table above.
    pub const ALL: [Role; 4] = [Role::LeftHand, Role::RightHand, Role::LeftShoulder, Role::RightShoulder];

    /// The role's key in a marker-map file and `--markers`.
    pub fn key(self) -> &'static str {
        match self {
            Role::LeftHand => "left_hand",
            Role::RightHand => "right_hand",
            Role::LeftShoulder => "left_shoulder",
            Role::RightShoulder => "right_shoulder",
        }
    }

    /// The role of a key (ignoring ASCII case).
    pub fn from_key(key: &str) -> Option<Role> {
        Role::ALL.into_iter().find(|r| r.key().eq_ignore_ascii_case(key.trim()))
    }

    /// The hand role of `hand`.
    pub fn hand(hand: Hand) -> Role {
        match hand {
            Hand::Left => Role::LeftHand,
            Hand::Right => Role::RightHand,
        }
    }
}

/// A complete marker set: markers per role.
#[derive(Clone, Debug, PartialEq)]
pub struct MarkerSet {
    /// Name, e.g. `vicon-upper-limb`.
    pub name: &'static str,
    /// Markers of each role, in [`Role::ALL`] order.
    pub markers: [&'static [&'static str]; 4],
}

/// The built-in marker sets, tried in this order.
pub const BUILTIN: [MarkerSet; 3] = [
    MarkerSet {
        name: "vicon-upper-limb",
        markers: [
            &["LHAN1", "LHAN2", "LHAN3", "LHAN4"],
            &["RHAN1", "RHAN2", "RHAN3", "RHAN4"],
            &["LSHO1", "LSHO2", "LSHO3", "LSHO4"],
            &["RSHO1", "RSHO2", "RSHO3", "RSHO4"],
        ],
    },
    MarkerSet { name: "tum", markers: [&["HAL"], &["HAR"], &["SBL"], &["SBR"]] },
    MarkerSet { name: "bvh", markers: [&["LeftHand"], &["RightHand"], &["LeftShoulder"], &["RightShoulder"]] },
];

/// Roles given explicitly, replacing those of the detected set.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MarkerOverrides {
    /// Role -> markers (at least one each).
    pub roles: BTreeMap<Role, Vec<String>>,
}

impl MarkerOverrides {
    /// Parses `role=M1+M2,role=M3` (the `--markers` option); `what` names the source in errors.
    pub fn parse_arg(s: &str) -> Result<Self> {
        let mut out = MarkerOverrides::default();
        for (i, entry) in s.split(',').enumerate().filter(|(_, e)| !e.trim().is_empty()) {
            out.add(entry).map_err(|m| Error::param("markers", format!("entry {} `{entry}`: {m}", i + 1)))?;
        }
        Ok(out)
    }

    /// Parses a marker-map file's text (format in the module documentation).
    pub fn parse_file_text(text: &str, file: &str) -> Result<Self> {
        let mut out = MarkerOverrides::default();
        for (i, line) in text.lines().enumerate() {
            let line = line.split('#').next().unwrap_or("").trim();
            if line.is_empty() {
                continue;
            }
            out.add(line).map_err(|m| Error::parse(file, i + 1, m))?;
        }
        if out.roles.is_empty() {
            return Err(Error::parse(file, 1, "no role given (expected lines like `right_hand = RHAN1 RHAN2`)"));
        }
        Ok(out)
    }

    /// Reads a marker-map file.
    pub fn read_file(path: &Path) -> Result<Self> {
        let text = super::super::read_text(path, 1 << 20)?;
        Self::parse_file_text(&text, &path.display().to_string())
    }

    /// Adds (or, for a role given before, replaces) one `role = markers` entry.
    fn add(&mut self, entry: &str) -> std::result::Result<(), String> {
        let (key, markers) = entry.split_once('=').ok_or("expected `role = markers`")?;
        let role = Role::from_key(key)
            .ok_or_else(|| format!("unknown role `{}` (one of {})", key.trim(), Role::ALL.map(Role::key).join(", ")))?;
        let names: Vec<String> = markers
            .split(|c: char| c.is_whitespace() || c == '+')
            .filter(|m| !m.is_empty())
            .map(str::to_string)
            .collect();
        if names.is_empty() {
            return Err(format!("role `{}` names no marker", role.key()));
        }
        self.roles.insert(role, names);
        Ok(())
    }

    /// Combines two sets of overrides; `other`'s roles win.
    pub fn merged(mut self, other: MarkerOverrides) -> Self {
        self.roles.extend(other.roles);
        self
    }
}

/// A marker name without its `Subject:` prefix.
pub fn bare_name(name: &str) -> &str {
    name.rsplit(':').next().unwrap_or(name).trim()
}

/// The column indices of each role's markers in a recording whose markers are `names`.
#[derive(Clone, Debug, PartialEq)]
pub struct ResolvedMap {
    /// The built-in set used (`None` when the overrides gave every needed role).
    pub set: Option<&'static str>,
    /// Role -> (marker name as in the recording, index into the recording's markers).
    pub roles: BTreeMap<Role, Vec<(String, usize)>>,
}

impl ResolvedMap {
    /// The markers of `role`, if the map has it.
    pub fn role(&self, role: Role) -> Option<&[(String, usize)]> {
        self.roles.get(&role).map(Vec::as_slice)
    }
}

/// Resolves the marker map against a recording's marker names: the first built-in set whose
/// shoulders and at least one hand are present, with `overrides` replacing roles. Errors (naming
/// `file`) when an overridden marker is absent, or when the shoulders and a hand cannot all be
/// found.
pub fn resolve(names: &[String], overrides: &MarkerOverrides, file: &str) -> Result<ResolvedMap> {
    let find = |m: &str| names.iter().position(|n| bare_name(n).eq_ignore_ascii_case(bare_name(m)));
    let lookup = |ms: &[&str]| -> Option<Vec<(String, usize)>> {
        ms.iter().map(|m| find(m).map(|i| (bare_name(&names[i]).to_string(), i))).collect()
    };
    let mut roles = BTreeMap::new();
    for (role, ms) in &overrides.roles {
        let ms: Vec<&str> = ms.iter().map(String::as_str).collect();
        match lookup(&ms) {
            Some(found) => {
                roles.insert(*role, found);
            }
            None => {
                let absent = ms.iter().find(|m| find(m).is_none()).expect("one is absent");
                return Err(Error::parse(
                    file,
                    0,
                    format!("marker `{absent}` ({}) is not in the file ({})", role.key(), listing(names)),
                ));
            }
        }
    }
    let complete = |r: &BTreeMap<Role, Vec<(String, usize)>>| {
        r.contains_key(&Role::LeftShoulder)
            && r.contains_key(&Role::RightShoulder)
            && (r.contains_key(&Role::LeftHand) || r.contains_key(&Role::RightHand))
    };
    for set in &BUILTIN {
        let mut r = roles.clone();
        for (role, ms) in Role::ALL.into_iter().zip(set.markers) {
            if let std::collections::btree_map::Entry::Vacant(slot) = r.entry(role) {
                if let Some(found) = lookup(ms) {
                    slot.insert(found);
                }
            }
        }
        if complete(&r) {
            return Ok(ResolvedMap { set: Some(set.name), roles: r });
        }
    }
    if complete(&roles) {
        return Ok(ResolvedMap { set: None, roles });
    }
    // The built-in set the file comes closest to: name its absent markers.
    let present = |set: &MarkerSet| set.markers.iter().flat_map(|m| m.iter()).filter(|m| find(m).is_some()).count();
    if let Some(set) = BUILTIN.iter().filter(|s| present(s) > 0).max_by_key(|s| present(s)) {
        // Only the roles still needed: both shoulders, and the hands when neither is there.
        let has = |role: Role, ms: &[&str]| roles.contains_key(&role) || ms.iter().all(|m| find(m).is_some());
        let a_hand = has(Role::LeftHand, set.markers[0]) || has(Role::RightHand, set.markers[1]);
        let absent: Vec<String> = Role::ALL
            .into_iter()
            .zip(set.markers)
            .filter(|(role, _)| !roles.contains_key(role))
            .filter(|(role, _)| !(a_hand && matches!(role, Role::LeftHand | Role::RightHand)))
            .flat_map(|(role, ms)| {
                ms.iter().filter(|m| find(m).is_none()).map(move |m| format!("`{m}` ({})", role.key()))
            })
            .collect();
        return Err(Error::parse(
            file,
            0,
            format!(
                "marker set {}: marker {} not in the file; give --markers / --marker-map for the roles ({})",
                set.name,
                absent.join(", "),
                listing(names)
            ),
        ));
    }
    let missing: Vec<&str> = [Role::LeftShoulder, Role::RightShoulder]
        .into_iter()
        .filter(|r| !roles.contains_key(r))
        .map(Role::key)
        .chain((!roles.contains_key(&Role::LeftHand) && !roles.contains_key(&Role::RightHand)).then_some("a hand"))
        .collect();
    Err(Error::parse(
        file,
        0,
        format!(
            "no built-in marker set ({}) fits and no --markers / --marker-map gives {} ({})",
            BUILTIN.iter().map(|s| s.name).collect::<Vec<_>>().join(", "),
            missing.join(", "),
            listing(names)
        ),
    ))
}

/// The first few marker names of a file, for error messages.
fn listing(names: &[String]) -> String {
    let shown: Vec<&str> = names.iter().take(12).map(|n| bare_name(n)).collect();
    let more = if names.len() > shown.len() { format!(", ... {} in all", names.len()) } else { String::new() };
    format!("markers: {}{more}", shown.join(", "))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(ms: &[&str]) -> Vec<String> {
        ms.iter().map(|m| format!("S:{m}")).collect()
    }

    #[test]
    fn detects_the_vicon_set_and_an_override_replaces_a_role() {
        let mut ms: Vec<&str> = BUILTIN[0].markers.iter().flat_map(|m| m.iter().copied()).collect();
        ms.push("RFTP");
        let n = names(&ms);
        let r = resolve(&n, &MarkerOverrides::default(), "f").unwrap();
        assert_eq!(r.set, Some("vicon-upper-limb"));
        assert_eq!(r.role(Role::RightHand).unwrap().iter().map(|x| x.1).collect::<Vec<_>>(), vec![4, 5, 6, 7]);
        let o = MarkerOverrides::parse_arg("right_hand=rftp").unwrap();
        let r = resolve(&n, &o, "f").unwrap();
        assert_eq!(r.role(Role::RightHand).unwrap(), &[("RFTP".to_string(), 16)]);
        assert_eq!(r.role(Role::LeftHand).unwrap().len(), 4);
    }

    #[test]
    fn tum_and_bvh_names_are_detected() {
        let r = resolve(&names(&["HAL", "HAR", "SBL", "SBR"]), &MarkerOverrides::default(), "f").unwrap();
        assert_eq!(r.set, Some("tum"));
        let n: Vec<String> =
            ["Hips", "mixamorig:RightHand", "LeftShoulder", "RightShoulder"].map(String::from).to_vec();
        let r = resolve(&n, &MarkerOverrides::default(), "f").unwrap();
        assert_eq!((r.set, r.role(Role::LeftHand)), (Some("bvh"), None));
        assert_eq!(r.role(Role::RightHand).unwrap()[0].1, 1);
    }

    #[test]
    fn a_file_map_is_parsed_and_bad_lines_are_named() {
        let o = MarkerOverrides::parse_file_text("# c\nright_hand = A B+C\n\nLEFT_SHOULDER=D # x\n", "m.txt").unwrap();
        assert_eq!(o.roles[&Role::RightHand], vec!["A", "B", "C"]);
        assert_eq!(o.roles[&Role::LeftShoulder], vec!["D"]);
        let e = MarkerOverrides::parse_file_text("right_hand = A\nelbow = E\n", "m.txt").unwrap_err().to_string();
        assert!(e.starts_with("m.txt:2:") && e.contains("elbow"), "{e}");
        let e = MarkerOverrides::parse_arg("right_hand=").unwrap_err().to_string();
        assert!(e.contains("names no marker"), "{e}");
    }

    #[test]
    fn absent_markers_are_named() {
        let n = names(&["HAL", "HAR", "SBL"]);
        let e = resolve(&n, &MarkerOverrides::default(), "f.csv").unwrap_err().to_string();
        assert!(
            e.contains("f.csv") && e.contains("marker set tum: marker `SBR` (right_shoulder) not in the file"),
            "{e}"
        );
        let e = resolve(&names(&["A", "B"]), &MarkerOverrides::default(), "f.csv").unwrap_err().to_string();
        assert!(e.contains("no built-in marker set") && e.contains("left_shoulder, right_shoulder, a hand"), "{e}");
        let o = MarkerOverrides::parse_arg("right_shoulder=XYZ").unwrap();
        let e = resolve(&n, &o, "f.csv").unwrap_err().to_string();
        assert!(e.contains("marker `XYZ` (right_shoulder) is not in the file"), "{e}");
    }
}
