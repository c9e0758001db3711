//! The entry points of the fuzz targets, one function per target, shared by the targets
//! (`fuzz/fuzz_targets/*.rs`, each `#[path]`-includes this file) and by the corpus replay test
//! (`tests/fuzz_corpus.rs`), so that a corpus file is replayed through exactly the code the
//! fuzzer ran.
//!
//! Each function takes the raw fuzz input and **panics** when the code under test misbehaves:
//! a panic inside it, an accepted input that breaks the parser's promises, or an error that does
//! not name where the input is wrong (its file and line, or the field / term). Otherwise it
//! returns what became of the input. Input that is not UTF-8 is skipped: the disk readers
//! reject it before parsing (`io::read_text`).
#![allow(dead_code)]

use std::path::Path;

use howmodels_core::Segment;
use howmodels_io::model::{cluster_model_from_json, cluster_model_to_json};
use howmodels_io::tum::{self, EpisodeText};
use howmodels_io::Error;
use howmodels_kb::names::{local_name, resolve_name, resolve_object, short};
use howmodels_kb::Arg;
use oxigraph::model::NamedOrBlankNode;

/// What became of one input.
#[derive(Debug)]
pub enum Outcome {
    /// Not UTF-8: not given to the parser.
    Skipped,
    /// Accepted (and its invariants held).
    Parsed,
    /// Rejected with this error (which names its place).
    Rejected(String),
}

/// An entry point: the raw fuzz input in, what became of it out.
pub type Entry = fn(&[u8]) -> Outcome;

/// The target names, as in `fuzz/Cargo.toml`, with their entry points.
pub const TARGETS: [(&str, Entry); 9] = [
    ("segments", segments),
    ("points", points),
    ("trajectory", trajectory),
    ("names", names),
    ("model_json", model_json),
    ("tum", tum),
    ("vicon", vicon),
    ("c3d", c3d),
    ("bvh", bvh),
];

/// Number of lines of `text` as a CSV reader sees them: a line ends at `\n`, `\r\n` or a
/// lone `\r` (a final line without an end counts). An upper bound for every reader's count.
fn lines(text: &str) -> usize {
    let b = text.as_bytes();
    let ends =
        b.iter().enumerate().filter(|&(i, &c)| c == b'\n' || (c == b'\r' && b.get(i + 1) != Some(&b'\n'))).count();
    ends + 1
}

/// Asserts that `e` is a parse error of `file` at a line of `text` (or just after its last
/// line, where a file ends too early) and returns its message.
fn parse_error_of(e: Error, file: &str, text: &str) -> String {
    let msg = e.to_string();
    match &e {
        Error::Parse { file: f, line, .. } => {
            assert_eq!(f, file, "error names the wrong file: {msg}");
            assert!(
                (1..=lines(text) + 1).contains(line),
                "line {line} is not a line of the input ({} lines): {msg}",
                lines(text)
            );
        }
        other => panic!("not a file:line error: {other:?}"),
    }
    msg
}

/// `io::segments::parse_segments`: accepted segments are valid.
pub fn segments(data: &[u8]) -> Outcome {
    let Ok(text) = std::str::from_utf8(data) else { return Outcome::Skipped };
    match howmodels_io::segments::parse_segments(text, "fuzz.jsonl") {
        Ok(segs) => {
            assert!(!segs.is_empty(), "an accepted file has segments");
            for s in &segs {
                assert!(s.validate().is_ok(), "accepted segment {} is invalid", s.id);
            }
            Outcome::Parsed
        }
        Err(e) => Outcome::Rejected(parse_error_of(e, "fuzz.jsonl", text)),
    }
}

/// `io::points::parse_points`: accepted input is a whole number of finite points.
pub fn points(data: &[u8]) -> Outcome {
    let Ok(text) = std::str::from_utf8(data) else { return Outcome::Skipped };
    match howmodels_io::points::parse_points(text, "fuzz.csv") {
        Ok((values, dim)) => {
            assert!(dim > 0 && values.len() % dim == 0);
            assert!(values.iter().all(|v| v.is_finite()));
            Outcome::Parsed
        }
        Err(e) => Outcome::Rejected(parse_error_of(e, "fuzz.csv", text)),
    }
}

/// The trajectory literal, `kb::owl::parse_trajectory` (the store's reader too): accepted
/// literals are finite points that format back to a literal read as the same points; errors
/// name the point.
pub fn trajectory(data: &[u8]) -> Outcome {
    let Ok(text) = std::str::from_utf8(data) else { return Outcome::Skipped };
    match howmodels_kb::owl::parse_trajectory(text) {
        Ok(p) => {
            assert!(p.iter().flatten().all(|v| v.is_finite()));
            let back = howmodels_kb::owl::parse_trajectory(&howmodels_kb::owl::format_trajectory(&p))
                .expect("a formatted literal reads back");
            assert_eq!(back, p);
            Outcome::Parsed
        }
        Err(e) => {
            let msg = e.to_string();
            assert!(msg.contains("trajectory literal: point "), "error does not name the point: {msg}");
            Outcome::Rejected(msg)
        }
    }
}

/// Name and IRI resolution (`kb::names`): what resolves is an IRI without a character that
/// could end it in N-Triples or SPARQL; errors are knowledge-base errors naming the term.
pub fn names(data: &[u8]) -> Outcome {
    let Ok(text) = std::str::from_utf8(data) else { return Outcome::Skipped };
    let resolved = resolve_name(text);
    if let Ok(NamedOrBlankNode::NamedNode(n)) = &resolved {
        assert!(!n.as_str().contains(['<', '>', '"', ' ', '\n', '{', '}']), "{n}");
        let _ = short(n.as_str());
    }
    let mid = text.char_indices().nth(text.chars().count() / 2).map_or(0, |(i, _)| i);
    let (a, b) = text.split_at(mid);
    let _ = resolve_object(&Arg::Prefixed(a.to_string(), b.to_string()));
    let _ = resolve_object(&Arg::Typed(a.to_string(), Box::new(Arg::Atom(b.to_string()))));
    let _ = resolve_object(&Arg::Lang(a.to_string(), b.to_string()));
    let _ = resolve_object(&Arg::Str(text.to_string()));
    let _ = local_name(text);
    let _ = short(text);
    match resolved {
        Ok(_) => Outcome::Parsed,
        Err(
            howmodels_kb::Error::Name { message: m }
            | howmodels_kb::Error::UnknownPrefix { message: m, .. }
            | howmodels_kb::Error::Domain { message: m, .. },
        ) => {
            // The error names the term at fault: the name, its local part, or the IRI it makes.
            let local = text.split_once(':').map(|(_, l)| format!("{l:?}"));
            let named = m.contains(&format!("{text:?}"))
                || local.is_some_and(|l| m.contains(&l))
                || m.contains(&format!("<{text}>"))
                || (text.is_empty() && m == "empty name");
            assert!(named, "the error does not name the term {text:?}: {m}");
            Outcome::Rejected(m)
        }
        Err(e) => panic!("not a knowledge-base error: {e:?}"),
    }
}

/// How the structural errors of a model (`ClusterModel::check`, the version check) name the
/// field at fault: `version`, `centroid_steps`, `dims`, `cluster_id` (a leaf's, or the leaf ids
/// against `n_clusters`).
const MODEL_FIELDS: [&str; 5] = ["model version", "centroid steps", "dims", "cluster id", "leaf ids"];

/// `io::model::cluster_model_from_json`: a model that loads classifies a fixed segment and survives a
/// JSON round trip; errors are `model:<line>` JSON errors or name the model field at fault.
pub fn model_json(data: &[u8]) -> Outcome {
    let Ok(text) = std::str::from_utf8(data) else { return Outcome::Skipped };
    match cluster_model_from_json(text, "model") {
        Ok(m) => {
            let pts = (0..20).map(|i| [i as f64 * 0.05, (i as f64 * 0.3).sin() * 0.2, 0.0]).collect();
            let _ = m.classify(&Segment::new("fuzz", pts));
            let json = cluster_model_to_json(&m);
            let back = cluster_model_from_json(&json, "model").expect("a loaded model reloads");
            assert_eq!(cluster_model_to_json(&back), json);
            Outcome::Parsed
        }
        Err(e @ Error::Parse { .. }) => Outcome::Rejected(parse_error_of(e, "model", text)),
        Err(Error::Model { source: howmodels_core::Error::InvalidModel { message: m }, .. }) => {
            // A structural error names the field of the model at fault.
            let field = MODEL_FIELDS.iter().any(|f| m.contains(f));
            assert!(field, "the model error names none of the fields {MODEL_FIELDS:?}: {m}");
            Outcome::Rejected(m)
        }
        Err(Error::Model { source: e @ howmodels_core::Error::Param { .. }, .. }) => {
            let howmodels_core::Error::Param { name, .. } = &e else { unreachable!() };
            let msg = e.to_string();
            assert!(!name.is_empty() && msg.contains(name), "the parameter error does not name its parameter: {msg}");
            Outcome::Rejected(msg)
        }
        Err(e) => panic!("unexpected kind of model error: {e:?}"),
    }
}

/// The byte that separates the three files of a `tum` input.
pub const TUM_SEPARATOR: u8 = 0;

/// A `tum` input from the text of an episode's three files: `poses`, NUL, `labels`, NUL,
/// `objects` (how the seeds are made).
pub fn tum_input(poses: &str, labels: &str, objects: &str) -> Vec<u8> {
    let sep = TUM_SEPARATOR as char;
    format!("{poses}{sep}{labels}{sep}{objects}").into_bytes()
}

/// The TUM Kitchen loader without the disk: the input is split at [`TUM_SEPARATOR`] into
/// `poses.csv`, `labels.csv` and `objects.csv` (missing parts are empty files), parsed with
/// `io::tum::parse_episode` and cut into segments with `io::tum::segments_of`. An accepted
/// episode has per-frame arrays of one length, a finite positive frame rate, and valid segments
/// that cover their label runs; errors name `ep/<file>.csv:<line>`.
pub fn tum(data: &[u8]) -> Outcome {
    let mut parts = data.splitn(3, |&b| b == TUM_SEPARATOR).map(std::str::from_utf8);
    let mut next = || parts.next().unwrap_or(Ok(""));
    let (Ok(poses), Ok(labels), Ok(objects)) = (next(), next(), next()) else { return Outcome::Skipped };
    let dir = Path::new("ep");
    match tum::parse_episode("fuzz", dir, EpisodeText { poses, labels, objects }) {
        Ok(ep) => {
            let n = ep.len();
            assert!(n >= 2, "an episode has at least 2 frames");
            assert!(ep.instances.windows(2).all(|w| w[0] < w[1]));
            assert!(ep.times.windows(2).all(|w| w[0] < w[1]) && ep.times.iter().all(|t| t.is_finite()));
            assert!(ep.frame_rate.is_finite() && ep.frame_rate > 0.0, "frame rate {}", ep.frame_rate);
            assert_eq!(ep.times.len(), n);
            assert_eq!(ep.trunk.len(), n);
            for h in 0..2 {
                assert_eq!(ep.labels[h].len(), n);
                assert_eq!(ep.objects[h].len(), n);
            }
            for j in tum::NEEDED_JOINTS {
                assert!(ep.joint(j).is_some(), "joint {j}");
            }
            for (j, p) in &ep.joints {
                assert_eq!(p.len(), n, "joint {j}");
                assert!(p.iter().flatten().all(|v| v.is_finite()), "joint {j}");
            }
            let (segs, skipped) = tum::segments_of(&ep);
            for s in &segs {
                assert!(s.validate().is_ok(), "segment {} is invalid", s.id);
                let src = s.source.as_ref().expect("a TUM segment has a source");
                assert!(src.start <= src.end);
                assert_eq!(s.id, tum::segment_id("fuzz", &src.hand, src.start));
                assert!(tum::canonical_label(&s.action) == Some(s.action.as_str()));
            }
            assert!(skipped.iter().all(|s| s.start <= s.end));
            Outcome::Parsed
        }
        Err(e) => {
            let Error::Parse { file, .. } = &e else { panic!("not a file:line error: {e:?}") };
            let name = Path::new(file).file_name().and_then(|f| f.to_str()).unwrap_or_default();
            let text = match name {
                "poses.csv" => poses,
                "labels.csv" => labels,
                "objects.csv" => objects,
                _ => panic!("error names no episode file: {e}"),
            };
            let expected = dir.join(name).display().to_string();
            Outcome::Rejected(parse_error_of(e, &expected, text))
        }
    }
}

/// A read motion-capture recording keeps its promises, and turning it into segments (right
/// hand, default marker map, gap filling and segmentation) gives valid segments or an error
/// naming the file.
fn mocap_recording(rec: &howmodels_io::mocap::Recording, file: &str) -> Outcome {
    use howmodels_io::mocap::{labels::Labels, segments_of, MocapOptions};
    assert_eq!(rec.file, file);
    assert!(rec.frame_rate.is_finite() && rec.frame_rate > 0.0, "frame rate {}", rec.frame_rate);
    assert_eq!(rec.lines.len(), rec.frames.len());
    assert!(rec.frames.windows(2).all(|w| w[0] < w[1]), "frames not increasing");
    assert_eq!(rec.positions.len(), rec.markers.len());
    for (m, t) in rec.markers.iter().zip(&rec.positions) {
        assert_eq!(t.len(), rec.frames.len(), "marker {m}");
        assert!(t.iter().flatten().all(|p| p.iter().all(|v| v.is_finite())), "marker {m}: non-finite position");
    }
    let labels = Labels { hand: Some(howmodels_core::trajectory::Hand::Right), ..Labels::default() };
    match segments_of(rec, "fuzz", labels, &MocapOptions::default()) {
        Ok(segs) => {
            for s in &segs {
                assert!(s.validate().is_ok(), "segment {} is invalid", s.id);
            }
            Outcome::Parsed
        }
        Err(e @ Error::Parse { .. }) => {
            let msg = e.to_string();
            assert!(msg.starts_with(file), "error does not name the file: {msg}");
            Outcome::Rejected(msg)
        }
        Err(e @ Error::Core(howmodels_core::Error::Param { .. })) => Outcome::Rejected(e.to_string()),
        Err(other) => panic!("not a file error: {other:?}"),
    }
}

/// `io::mocap::vicon::parse` (Vicon Nexus trajectories CSV), then the segments of the recording.
pub fn vicon(data: &[u8]) -> Outcome {
    let Ok(text) = std::str::from_utf8(data) else { return Outcome::Skipped };
    match howmodels_io::mocap::vicon::parse(text, "fuzz.csv") {
        Ok(rec) => mocap_recording(&rec, "fuzz.csv"),
        Err(e) => Outcome::Rejected(parse_error_of(e, "fuzz.csv", text)),
    }
}

/// `io::mocap::c3d::parse` (C3D through c3dio), then the segments of the recording. Binary:
/// errors name the file (no line).
pub fn c3d(data: &[u8]) -> Outcome {
    match howmodels_io::mocap::c3d::parse(data, "fuzz.c3d") {
        Ok(rec) => mocap_recording(&rec, "fuzz.c3d"),
        Err(e @ Error::Parse { .. }) => {
            let msg = e.to_string();
            assert!(msg.starts_with("fuzz.c3d:"), "{msg}");
            Outcome::Rejected(msg)
        }
        Err(other) => panic!("not a file error: {other:?}"),
    }
}

/// `io::mocap::bvh::parse` (BVH through bvh_anim, forward kinematics), then the segments.
pub fn bvh(data: &[u8]) -> Outcome {
    let Ok(text) = std::str::from_utf8(data) else { return Outcome::Skipped };
    match howmodels_io::mocap::bvh::parse(text, "fuzz.bvh", 10.0) {
        Ok(rec) => mocap_recording(&rec, "fuzz.bvh"),
        Err(e @ Error::Parse { .. }) => {
            let msg = e.to_string();
            assert!(msg.starts_with("fuzz.bvh:"), "{msg}");
            Outcome::Rejected(msg)
        }
        Err(other) => panic!("not a file error: {other:?}"),
    }
}
