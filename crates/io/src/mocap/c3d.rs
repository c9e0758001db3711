//! C3D, the binary format of Vicon, Qualisys, OptiTrack and others, read with the `c3dio` crate.
//!
//! Marker names are `POINT:LABELS` (trimmed; a `Subject:` prefix is dropped as for Vicon), the
//! unit `POINT:UNITS` (`mm`, `cm`, `m`; positions are converted to millimetres), the frame rate
//! the header's, frame numbers count from the header's first frame. A point whose residual is
//! negative is "not seen" (the C3D convention), as an empty Vicon field. A file whose data
//! section holds fewer frames than its header announces is **truncated** and refused (`c3dio`
//! itself would silently read the frames that are there).

use std::collections::HashMap;
use std::path::Path;

use c3dio::C3d;

use crate::error::{Error, Result};

use super::Recording;

pub use crate::limits::C3D_FILE_BYTES as MAX_FILE_BYTES;

/// Reads a C3D file.
pub fn read(path: &Path) -> Result<Recording> {
    let file = path.display().to_string();
    let meta = std::fs::metadata(path).map_err(|e| Error::io(path, e))?;
    if meta.len() > MAX_FILE_BYTES {
        return Err(Error::parse(file, 0, format!("{} bytes is over the limit of {MAX_FILE_BYTES} bytes", meta.len())));
    }
    let bytes = std::fs::read(path).map_err(|e| Error::io(path, e))?;
    parse(&bytes, &file)
}

/// Parses the bytes of a C3D file; `file` names it in errors.
pub fn parse(bytes: &[u8], file: &str) -> Result<Recording> {
    precheck(bytes, file)?;
    let c3d = super::guarded(file, "c3dio", || C3d::from_bytes(bytes).map_err(Box::new))?
        .map_err(|e| Error::parse(file, 0, format!("not a readable C3D file: {e:?}")))?;
    let pts = &c3d.points;
    let rate = pts.frame_rate as f64;
    if !(rate.is_finite() && rate > 0.0) {
        return Err(Error::parse(file, 0, format!("frame rate {rate} in the header is not positive")));
    }
    let (frames, markers) = (pts.rows(), pts.cols());
    if markers == 0 {
        return Err(Error::parse(file, 0, "no points (POINT:USED is 0)"));
    }
    let announced = (pts.last_frame as i64 - pts.first_frame as i64 + 1).max(0) as usize;
    if frames < announced {
        return Err(Error::parse(
            file,
            0,
            format!(
                "truncated: the header announces {announced} frames ({}-{}), the data holds {frames}",
                pts.first_frame, pts.last_frame
            ),
        ));
    }
    let unit: String = pts.units.iter().collect::<String>().trim().trim_matches('\0').to_string();
    let scale = match unit.as_str() {
        "mm" => 1.0,
        "cm" => 10.0,
        "m" => 1000.0,
        _ => return Err(Error::parse(file, 0, format!("POINT:UNITS `{unit}` is not mm, cm or m"))),
    };
    let mut names: Vec<String> = Vec::with_capacity(markers);
    for j in 0..markers {
        let raw = pts.labels.get(j).map(|s| s.trim().to_string()).unwrap_or_default();
        let name = if raw.is_empty() { format!("point{}", j + 1) } else { super::markers::bare_name(&raw).to_string() };
        if names.iter().any(|n| n.eq_ignore_ascii_case(&name)) {
            return Err(Error::parse(file, 0, format!("POINT:LABELS: marker `{name}` appears twice")));
        }
        names.push(name);
    }
    let first = pts.first_frame as i64;
    let mut positions = vec![Vec::with_capacity(frames); markers];
    for i in 0..frames {
        for (j, track) in positions.iter_mut().enumerate() {
            let m = &pts[i][j];
            let p = [m.point[0] as f64 * scale, m.point[1] as f64 * scale, m.point[2] as f64 * scale];
            if !p.iter().all(|v| v.is_finite()) {
                return Err(Error::parse(
                    file,
                    0,
                    format!("frame {}, marker `{}`: non-finite position {p:?}", first + i as i64, names[j]),
                ));
            }
            track.push((m.residual >= 0.0).then_some(p));
        }
    }
    Ok(Recording {
        file: file.to_string(),
        frame_rate: rate,
        frames: (0..frames as i64).map(|i| first + i).collect(),
        lines: vec![0; frames],
        markers: names,
        positions,
    })
}

/// The groups c3dio 0.8 adds when a file lacks them, in its order (`REQUIRED_GROUPS`).
const CRATE_GROUPS: [&str; 8] =
    ["POINT", "ANALOG", "FORCE_PLATFORM", "EVENT", "EVENT_CONTEXT", "TRIAL", "MANUFACTURER", "SEG"];

/// Byte order of a C3D file, from its parameter block's processor byte.
#[derive(Clone, Copy)]
enum Processor {
    Intel,
    Dec,
    Sgi,
}

impl Processor {
    fn u16(self, b: &[u8]) -> u16 {
        match self {
            Processor::Sgi => u16::from_be_bytes([b[0], b[1]]),
            _ => u16::from_le_bytes([b[0], b[1]]),
        }
    }
    fn i16(self, b: &[u8]) -> i16 {
        self.u16(b) as i16
    }
    /// As c3dio decodes a float (DEC: the VAX F layout, words swapped, exponent bias 128).
    fn f32(self, b: &[u8]) -> f32 {
        match self {
            Processor::Intel => f32::from_le_bytes([b[0], b[1], b[2], b[3]]),
            Processor::Sgi => f32::from_be_bytes([b[0], b[1], b[2], b[3]]),
            Processor::Dec => f32::from_le_bytes([b[2], b[3], b[0], b[1].saturating_sub(1)]),
        }
    }
}

/// A parameter as c3dio 0.8 stores it: data type (-1 char, 1 byte, 2 integer, 4 float), its
/// dimensions after c3dio drops the 0s (and, but for chars, the 1s), and its data.
struct Param<'a> {
    ty: i8,
    dims: Vec<usize>,
    data: &'a [u8],
}

/// Checks what c3dio 0.8 assumes of a file before it is given one, so that bad input is an
/// error naming the file and its fault, not a panic or an abort inside the crate (see
/// [`super::guarded`]). From a reading of its source:
///
/// - the header: the parameters must start at block 2 (c3dio reads the processor byte from the
///   block the header names but the parameters from block 2) and the data after them (a data
///   block number below 3 underflows its slicing); the last frame not before the first and at
///   most 65,535 frames (c3dio allocates `last - first + 1` frames x markers from the header
///   before reading data: such an allocation also bounds the header against the data, so a
///   **truncated** file is refused here); at most 65,535 point bytes per frame (it computes a
///   point's byte offset in `u16`);
/// - the parameter records: every name, offset, type, dimension, data and description must lie
///   inside the parameter blocks (c3dio indexes them unchecked), no length or group id of
///   -128 (`abs` overflows), a dimension product that fits, and group ids that leave room for
///   the groups c3dio adds;
/// - the parameters it then indexes: `POINT:FRAMES` / `LONG_FRAMES` (as a float, cast to a
///   frame count) below 2^32, `TRIAL:ACTUAL_START_FIELD` / `ACTUAL_END_FIELD` high words of 0
///   or 1 (it multiplies them by 65,535 in `u16`) and the end not before the start,
///   `EVENT:USED` at most 52 (it reads event times from the header's 512 bytes),
///   `ANALOG:USED` x the header's samples per channel = its analog samples per frame (it
///   allocates the analog grid before it compares them), and `FORCE_PLATFORM:CHANNEL` wherever
///   `FORCE_PLATFORM:USED` is not 0 (it unwraps it).
///
/// The records are walked exactly as c3dio walks them (from byte 4 of the parameter blocks,
/// each record's offset word relative to its own position, up to a group id of 0), and later
/// records win as in c3dio's maps.
fn precheck(bytes: &[u8], file: &str) -> Result<()> {
    let err = |msg: String| Error::parse(file, 0, msg);
    if bytes.len() < 1024 {
        return Err(err(format!(
            "{} bytes: a C3D file has a 512-byte header and at least one parameter block",
            bytes.len()
        )));
    }
    let h = &bytes[..512];
    if h[0] != 2 {
        return Err(err(format!(
            "the header puts the parameters at block {} (read: block 2, where the C3D standard puts them)",
            h[0]
        )));
    }
    let proc = match bytes[512 + 3] {
        0x54 => Processor::Intel,
        0x55 => Processor::Dec,
        0x56 => Processor::Sgi,
        b => {
            return Err(err(format!(
                "processor byte {b:#04x} of the parameter block is not 0x54 (Intel), 0x55 (DEC) or 0x56 (SGI)"
            )))
        }
    };
    let data_block = proc.u16(&h[16..]) as usize;
    if data_block < 3 {
        return Err(err(format!(
            "the header puts the data at block {data_block}: no room for the parameters (block 2 on)"
        )));
    }
    let (markers, analog_per_frame) = (proc.u16(&h[2..]) as usize, proc.u16(&h[4..]) as usize);
    let (first, last) = (proc.u16(&h[6..]), proc.u16(&h[8..]));
    let analog_per_channel = proc.u16(&h[18..]) as usize;
    let float = proc.f32(&h[12..]) <= 0.0;
    if last < first || last - first == u16::MAX {
        return Err(err(format!("the header's frames {first}-{last} are not a range of at most 65,535 frames")));
    }
    if markers == 0 {
        return Err(err("no points (the header counts 0 markers)".to_string()));
    }
    let (point_bytes, analog_bytes) = if float { (16, 4) } else { (8, 2) };
    if markers * point_bytes > u16::MAX as usize {
        return Err(err(format!(
            "{markers} markers per frame: c3dio reads at most {}",
            u16::MAX as usize / point_bytes
        )));
    }
    let frame_bytes = markers * point_bytes + analog_per_frame * analog_bytes;
    let announced = (last - first) as usize + 1;
    let data_start = 512 * (data_block - 1);
    let held = bytes.len().saturating_sub(data_start) / frame_bytes;
    if held < announced {
        return Err(err(format!(
            "truncated: the header announces {announced} frames ({first}-{last}), the data holds {held}"
        )));
    }
    let params = parameters(&bytes[512..data_start], proc)
        .map_err(|(at, msg)| err(format!("parameter section, byte {}: {msg}", 512 + at)))?;
    let get = |g: &str, p: &str| params.get(&(g.to_string(), p.to_string()));
    let int = |p: &Param| (p.ty == 2 && p.data.len() == 2).then(|| proc.i16(p.data));
    for name in ["FRAMES", "LONG_FRAMES"] {
        if let Some(p) = get("POINT", name).filter(|p| p.ty == 4 && p.data.len() >= 4) {
            let v = proc.f32(p.data);
            if v >= 4_294_967_296.0 {
                return Err(err(format!("POINT:{name} = {v} frames is not a frame count")));
            }
        }
    }
    let mut fields = [None, None];
    for (k, name) in ["ACTUAL_START_FIELD", "ACTUAL_END_FIELD"].into_iter().enumerate() {
        if let Some(p) = get("TRIAL", name).filter(|p| p.ty == 2 && p.dims.len() == 1 && p.data.len() == 4) {
            let (lo, hi) = (proc.u16(p.data) as usize, proc.u16(&p.data[2..]));
            if hi > 1 {
                return Err(err(format!(
                    "TRIAL:{name}: more than 131,070 frames (high word {hi}; c3dio 0.8 miscounts them)"
                )));
            }
            fields[k] = Some(lo + hi as usize * 65535);
        }
    }
    if let [Some(start), Some(end)] = fields {
        if end < start {
            return Err(err(format!("TRIAL:ACTUAL_END_FIELD {end} is before TRIAL:ACTUAL_START_FIELD {start}")));
        }
    }
    if let Some(used) = get("EVENT", "USED").and_then(int) {
        if !(0..=52).contains(&used) {
            return Err(err(format!(
                "EVENT:USED = {used} events: c3dio reads event times from the header, which holds at most 52"
            )));
        }
    }
    if let Some(used) = get("ANALOG", "USED").and_then(int).map(|u| u as u16 as usize).filter(|&u| u > 0) {
        if used * analog_per_channel != analog_per_frame {
            return Err(err(format!(
                "ANALOG:USED = {used} channels x {analog_per_channel} samples per channel and frame is not the header's {analog_per_frame} analog samples per frame"
            )));
        }
    }
    if get("FORCE_PLATFORM", "USED").and_then(int).is_some_and(|u| u != 0) && get("FORCE_PLATFORM", "CHANNEL").is_none()
    {
        return Err(err("FORCE_PLATFORM:USED is not 0 but FORCE_PLATFORM:CHANNEL is missing".to_string()));
    }
    Ok(())
}

/// The parameters of the parameter blocks `pb` (from the start of block 2), by (group name,
/// upper-cased parameter name), as c3dio 0.8 reads them; an error is (offset in `pb`, message).
fn parameters(
    pb: &[u8],
    proc: Processor,
) -> std::result::Result<HashMap<(String, String), Param<'_>>, (usize, String)> {
    let mut groups: Vec<(i8, String)> = Vec::new();
    let mut params: Vec<(i8, String, Param)> = Vec::new();
    let mut index = 4;
    while index + 1 < pb.len() && pb[index + 1] != 0 {
        let at = index;
        let (len, id) = (pb[index] as i8, pb[index + 1] as i8);
        let kind = if id < 0 { "group" } else { "parameter" };
        if len == i8::MIN || id == i8::MIN {
            return Err((at, format!("a {kind} record with a name length or group id of -128")));
        }
        let past = |what: &str| (at, format!("the {kind} record's {what} runs past the end of the parameter blocks"));
        let mut i = index + 2;
        let name: String = pb
            .get(i..i + len.unsigned_abs() as usize)
            .ok_or_else(|| past("name"))?
            .iter()
            .map(|&b| b as char)
            .collect();
        i += len.unsigned_abs() as usize;
        let next = proc.u16(pb.get(i..i + 2).ok_or_else(|| past("offset"))?) as usize + i;
        i += 2;
        if id < 0 {
            groups.push((id.abs(), name));
        } else {
            let ty = *pb.get(i).ok_or_else(|| past("type"))? as i8;
            let size: usize = match ty {
                -1 | 1 => 1,
                2 => 2,
                4 => 4,
                _ => return Err((at, format!("parameter `{name}`: data type {ty} is not -1, 1, 2 or 4"))),
            };
            let n = *pb.get(i + 1).ok_or_else(|| past("dimension count"))? as usize;
            i += 2;
            let raw = pb.get(i..i + n).ok_or_else(|| past("dimensions"))?;
            i += n;
            let mut dims: Vec<usize> =
                raw.iter().map(|&d| d as usize).filter(|&d| d != 0 && (ty == -1 || d != 1)).collect();
            if dims.is_empty() {
                dims.push(1);
            }
            let bytes = dims
                .iter()
                .try_fold(size, |a, &d| a.checked_mul(d))
                .filter(|&b| b <= pb.len())
                .ok_or_else(|| past("data"))?;
            let data = pb.get(i..i + bytes).ok_or_else(|| past("data"))?;
            i += bytes;
            params.push((id, name.to_ascii_uppercase(), Param { ty, dims, data }));
        }
        let desc = *pb.get(i).ok_or_else(|| past("description length"))? as usize;
        pb.get(i + 1..i + 1 + desc).ok_or_else(|| past("description"))?;
        index = next;
    }
    let mut names: HashMap<i8, String> = HashMap::new();
    for (id, name) in &groups {
        names.insert(*id, name.clone());
    }
    let mut top = names.keys().copied().max().unwrap_or(0);
    for g in CRATE_GROUPS {
        if !groups.iter().any(|(_, n)| n == g) {
            top = top
                .checked_add(1)
                .ok_or((0, format!("group ids up to 127 leave no id for the {g} group c3dio adds")))?;
            names.insert(top, g.to_string());
        }
    }
    let mut out = HashMap::new();
    for (id, name, p) in params {
        let group = names.get(&id).cloned().unwrap_or_else(|| id.to_string());
        out.insert((group, name), p);
    }
    Ok(out)
}

/// Writes a recording as a C3D file (float data; unseen markers get residual -1), for tests and
/// for converting other formats.
pub fn write(rec: &Recording, path: &Path) -> Result<()> {
    use c3dio::{DataFormat, MarkerPoint};
    let mut c3d = C3d::new();
    // c3dio writes every group's parameters and needs the groups to exist.
    for g in ["POINT", "ANALOG", "FORCE_PLATFORM", "EVENT", "EVENT_CONTEXT", "MANUFACTURER", "SEG"] {
        c3d.parameters.insert_group(g, String::new());
    }
    let n = rec.len();
    let mut grid = grid::Grid::new(n, rec.markers.len());
    for (j, track) in rec.positions.iter().enumerate() {
        for (i, p) in track.iter().enumerate() {
            grid[(i, j)] = match p {
                Some(p) => MarkerPoint::new(p[0] as f32, p[1] as f32, p[2] as f32),
                None => {
                    let mut m = MarkerPoint::new(0.0, 0.0, 0.0);
                    m.residual = -1.0;
                    m
                }
            };
        }
    }
    c3d.points.points = grid;
    c3d.points.labels = rec.markers.clone();
    c3d.points.descriptions = rec.markers.iter().map(|_| String::new()).collect();
    c3d.points.units = ['m', 'm', ' ', ' '];
    c3d.points.frame_rate = rec.frame_rate as f32;
    c3d.points.scale_factor = 1.0;
    c3d.points.format = DataFormat::Float;
    let first = rec.frames.first().copied().unwrap_or(1).clamp(1, u16::MAX as i64) as u16;
    c3d.points.first_frame = first;
    c3d.points.last_frame = first.saturating_add(n.saturating_sub(1) as u16);
    c3d.write_path(path.to_path_buf()).map_err(|e| Error::io(path, std::io::Error::other(format!("{e:?}"))))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A small valid C3D file (3 markers, 40 frames at 100 Hz, written by c3dio).
    fn file() -> Vec<u8> {
        let n = 40;
        let rec = Recording {
            file: "a.c3d".into(),
            frame_rate: 100.0,
            frames: (1..=n as i64).collect(),
            lines: vec![0; n],
            markers: vec!["RHAN".into(), "RSHO".into(), "LSHO".into()],
            positions: (0..3).map(|j| (0..n).map(|i| Some([i as f64, j as f64 * 100.0, 1000.0])).collect()).collect(),
        };
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("a.c3d");
        write(&rec, &p).unwrap();
        std::fs::read(&p).unwrap()
    }

    /// The byte offset in the file of parameter `group:name`'s data.
    fn data_at(bytes: &[u8], group: &str, name: &str) -> usize {
        let end = 512 * (u16::from_le_bytes([bytes[16], bytes[17]]) as usize - 1);
        let pb = &bytes[512..end];
        let params = parameters(pb, Processor::Intel).unwrap();
        let p = &params[&(group.to_string(), name.to_string())];
        512 + (p.data.as_ptr() as usize - pb.as_ptr() as usize)
    }

    fn refused(bytes: &[u8]) -> String {
        parse(bytes, "a.c3d").unwrap_err().to_string()
    }

    #[test]
    fn the_test_file_is_read() {
        let r = parse(&file(), "a.c3d").unwrap();
        assert_eq!((r.markers.len(), r.len()), (3, 40));
    }

    /// Each mutation reaches a place where c3dio 0.8 indexes, allocates or does arithmetic
    /// without checking; the pre-check refuses it with what is wrong.
    #[test]
    fn the_precheck_refuses_what_c3dio_would_panic_on() {
        let ok = file();
        let with = |f: &dyn Fn(&mut Vec<u8>)| {
            let mut b = ok.clone();
            f(&mut b);
            refused(&b)
        };
        let cases: Vec<(String, &str)> = vec![
            (with(&|b| b.truncate(700)), "a.c3d:0: 700 bytes: a C3D file has a 512-byte header"),
            (with(&|b| b[0] = 3), "a.c3d:0: the header puts the parameters at block 3"),
            (with(&|b| b[515] = 0x99), "a.c3d:0: processor byte 0x99 of the parameter block"),
            (with(&|b| b[16..18].copy_from_slice(&1u16.to_le_bytes())), "a.c3d:0: the header puts the data at block 1"),
            (
                with(&|b| b[6..8].copy_from_slice(&50u16.to_le_bytes())),
                "a.c3d:0: the header's frames 50-40 are not a range",
            ),
            (
                with(&|b| b[2..4].copy_from_slice(&5000u16.to_le_bytes())),
                "a.c3d:0: 5000 markers per frame: c3dio reads at most 4095",
            ),
            (
                with(&|b| b[2..4].copy_from_slice(&4000u16.to_le_bytes())),
                "a.c3d:0: truncated: the header announces 40 frames (1-40), the data holds 0",
            ),
            (
                with(&|b| {
                    // POINT:LABELS' dimensions (its data follows them) made 255 x 255.
                    let at = data_at(b, "POINT", "LABELS");
                    b[at - 2] = 255;
                    b[at - 1] = 255;
                }),
                "runs past the end of the parameter blocks",
            ),
            (
                with(&|b| {
                    let at = data_at(b, "EVENT", "USED");
                    b[at..at + 2].copy_from_slice(&200i16.to_le_bytes());
                }),
                "a.c3d:0: EVENT:USED = 200 events: c3dio reads event times from the header",
            ),
            (
                with(&|b| {
                    let at = data_at(b, "EVENT", "USED");
                    b[at..at + 2].copy_from_slice(&(-1i16).to_le_bytes());
                }),
                "a.c3d:0: EVENT:USED = -1 events",
            ),
            (
                with(&|b| {
                    let at = data_at(b, "ANALOG", "USED");
                    b[at..at + 2].copy_from_slice(&3i16.to_le_bytes());
                    b[18..20].copy_from_slice(&1u16.to_le_bytes());
                }),
                "a.c3d:0: ANALOG:USED = 3 channels x 1 samples per channel and frame is not the header's 0",
            ),
        ];
        for (got, want) in cases {
            assert!(got.contains(want), "got {got}\nwant {want}");
        }
    }

    #[test]
    fn a_panic_inside_the_crate_is_a_parse_error_naming_the_file() {
        let e = crate::mocap::guarded("a.c3d", "c3dio", || -> u8 { panic!("index out of bounds") }).unwrap_err();
        assert_eq!(e.to_string(), "a.c3d:0: malformed file: the `c3dio` reader failed on it (index out of bounds)");
    }
}
