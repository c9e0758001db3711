//! C3D, the binary format of Vicon, Qualisys, OptiTrack and others, read with the `c3dio` crate.
//!
//! Marker names are `POINT:LABELS` (trimmed; a `Subject:` prefix is dropped as for Vicon), the
//! unit `POINT:UNITS` (`mm`, `cm`, `m`; positions are converted to millimetres), the frame rate
//! the header's, frame numbers count from the header's first frame. A point whose residual is
//! negative is "not seen" (the C3D convention), as an empty Vicon field. A file whose data
//! section holds fewer frames than its header announces is **truncated** and refused (`c3dio`
//! itself would silently read the frames that are there).

use std::path::Path;

use c3dio::C3d;

use crate::error::{Error, Result};

use super::Recording;

/// Largest file read (bytes).
pub const MAX_FILE_BYTES: u64 = 1 << 31;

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
    // c3dio indexes slices without checking them on some malformed inputs: a panic there is a
    // malformed file, not a crash.
    let parsed = std::panic::catch_unwind(|| C3d::from_bytes(bytes).map_err(Box::new))
        .map_err(|_| Error::parse(file, 0, "malformed C3D file (its blocks do not fit together)"))?;
    let c3d = parsed.map_err(|e| Error::parse(file, 0, format!("not a readable C3D file: {e:?}")))?;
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
            format!("truncated: the header announces {announced} frames ({}-{}), the data holds {frames}", pts.first_frame, pts.last_frame),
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
                return Err(Error::parse(file, 0, format!("frame {}, marker `{}`: non-finite position {p:?}", first + i as i64, names[j])));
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
