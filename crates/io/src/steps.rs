//! Step-vector files: NumPy `.npy` arrays of already preprocessed trajectories as eq. 2's step
//! vectors, one row per trajectory: `(n, 3c)` values `d0_x, d0_y, d0_z, d1_x, ...`, `float32` or
//! `float64`, little-endian, C order. This is what `howmodels steps --out X.npy` writes and
//! what the peer tools of `bench/peers` cluster, so that howmodels can cluster the very same
//! array. Rows are named by their index (`0`, `1`, ...).
//!
//! Rows are streamed (the file is never held whole). The `.npy` header (NumPy's format
//! specification: magic `\x93NUMPY`, version, header length, a Python dict literal with
//! `descr`, `fortran_order` and `shape`) is read here rather than with a crate: the one crate
//! for it (`npyz`) pulls in a parser generator and `stacker`, whose build dependencies change
//! the feature set of `cc` and with it force a 30-60 minute rebuild of RocksDB.

use std::io::{BufReader, Read, Write};
use std::path::Path;

use crate::error::{Error, Result};
use howmodels_core::trajectory::Point;

use crate::limits::STEPS_HEADER_BYTES as MAX_HEADER;

/// What an `.npy` header says.
#[derive(Clone, Debug, PartialEq, Eq)]
struct Header {
    descr: String,
    fortran_order: bool,
    shape: Vec<u64>,
}

/// Reads the header; the reader is left at the first data byte.
fn read_header(r: &mut impl Read) -> std::result::Result<Header, String> {
    let mut magic = [0u8; 8];
    r.read_exact(&mut magic).map_err(|_| "shorter than an .npy header".to_string())?;
    if &magic[..6] != b"\x93NUMPY" {
        return Err("no \\x93NUMPY magic".into());
    }
    let len = match magic[6] {
        1 => {
            let mut b = [0u8; 2];
            r.read_exact(&mut b).map_err(|_| "header length missing".to_string())?;
            usize::from(u16::from_le_bytes(b))
        }
        2 | 3 => {
            let mut b = [0u8; 4];
            r.read_exact(&mut b).map_err(|_| "header length missing".to_string())?;
            u32::from_le_bytes(b) as usize
        }
        v => return Err(format!("format version {v}.{} is not supported", magic[7])),
    };
    if len > MAX_HEADER {
        return Err(format!("header of {len} bytes is over the limit of {MAX_HEADER}"));
    }
    let mut h = vec![0u8; len];
    r.read_exact(&mut h).map_err(|_| "the header is cut short".to_string())?;
    let h = String::from_utf8(h).map_err(|_| "the header is not text".to_string())?;
    let value = |key: &str| -> std::result::Result<&str, String> {
        let at = h.find(&format!("'{key}'")).ok_or_else(|| format!("the header has no '{key}'"))?;
        let rest = h[at + key.len() + 2..]
            .trim_start()
            .strip_prefix(':')
            .ok_or_else(|| format!("'{key}' has no value"))?
            .trim_start();
        let end = if rest.starts_with('(') { rest.find(')').map(|e| e + 1) } else { rest.find([',', '}']) };
        Ok(rest[..end.ok_or_else(|| format!("'{key}' has no end"))?].trim())
    };
    let descr = value("descr")?.trim_matches(['\'', '"']).to_string();
    let fortran_order = match value("fortran_order")? {
        "False" => false,
        "True" => true,
        v => return Err(format!("fortran_order {v} is neither True nor False")),
    };
    let shape = value("shape")?
        .trim_matches(['(', ')'])
        .split(',')
        .map(str::trim)
        .filter(|d| !d.is_empty())
        .map(|d| d.parse::<u64>().map_err(|_| format!("shape entry `{d}` is no count")))
        .collect::<std::result::Result<Vec<_>, _>>()?;
    Ok(Header { descr, fortran_order, shape })
}

/// Writes a version 1.0 header, padded to a multiple of 64 bytes as NumPy does.
fn write_header(w: &mut impl Write, h: &Header) -> std::io::Result<()> {
    let shape = match h.shape.len() {
        1 => format!("({},)", h.shape[0]),
        _ => format!("({})", h.shape.iter().map(u64::to_string).collect::<Vec<_>>().join(", ")),
    };
    let mut dict = format!(
        "{{'descr': '{}', 'fortran_order': {}, 'shape': {shape}, }}",
        h.descr,
        if h.fortran_order { "True" } else { "False" }
    );
    while (10 + dict.len() + 1) % 64 != 0 {
        dict.push(' ');
    }
    dict.push('\n');
    w.write_all(b"\x93NUMPY\x01\x00")?;
    w.write_all(&(dict.len() as u16).to_le_bytes())?;
    w.write_all(dict.as_bytes())
}

pub use crate::limits::STEPS_FILE_BYTES as MAX_FILE_BYTES;

pub use crate::limits::STEPS_COMPONENTS as MAX_COMPONENTS;

/// Reads a step-vector `.npy` file, calling `f(steps)` for each row in order; returns the
/// number of rows and of step vectors per row. Errors name the file and, for bad values, the
/// row and column.
pub fn for_each_row(path: &Path, mut f: impl FnMut(&[Point]) -> Result<()>) -> Result<(usize, usize)> {
    let file = path.display().to_string();
    let bad = |msg: String| Error::parse(file.clone(), 0, msg);
    let meta = std::fs::metadata(path).map_err(|e| Error::io(path, e))?;
    if meta.len() > MAX_FILE_BYTES {
        return Err(bad(format!("{} bytes is over the limit of {MAX_FILE_BYTES} bytes", meta.len())));
    }
    let mut r = BufReader::with_capacity(1 << 20, std::fs::File::open(path).map_err(|e| Error::io(path, e))?);
    let h = read_header(&mut r).map_err(|e| bad(format!("not a NumPy .npy array: {e}")))?;
    let (rows, width) = match h.shape[..] {
        [r, w] => (r as usize, w as usize),
        _ => return Err(bad(format!("shape {:?}: expected 2 dimensions (trajectories, 3 x step vectors)", h.shape))),
    };
    if h.fortran_order {
        return Err(bad("Fortran order: write the array in C order (numpy's default)".into()));
    }
    if rows == 0 || width == 0 || width % 3 != 0 || width / 3 > MAX_COMPONENTS {
        return Err(bad(format!(
            "shape ({rows}, {width}): expected at least one row of 3 x c values, c in 1..={MAX_COMPONENTS}"
        )));
    }
    let size = match h.descr.as_str() {
        "<f8" => 8,
        "<f4" => 4,
        other => {
            return Err(bad(format!("dtype '{other}': expected little-endian float32 or float64 ('<f4' or '<f8')")))
        }
    };
    let mut bytes = vec![0u8; width * size];
    let mut row = vec![[0.0f64; 3]; width / 3];
    for i in 0..rows {
        r.read_exact(&mut bytes).map_err(|_| bad(format!("row {i}: the file ends early ({rows} rows announced)")))?;
        for j in 0..width {
            let b = &bytes[j * size..(j + 1) * size];
            let v = if size == 8 {
                f64::from_le_bytes(b.try_into().expect("8 bytes"))
            } else {
                f64::from(f32::from_le_bytes(b.try_into().expect("4 bytes")))
            };
            if !v.is_finite() {
                return Err(bad(format!("row {i}, column {j}: value {v} is not finite")));
            }
            row[j / 3][j % 3] = v;
        }
        f(&row)?;
    }
    Ok((rows, width / 3))
}

/// Writes step vectors as a `float32` `.npy` array `(rows, 3c)` (the precision the clustering
/// kernels use).
pub fn write_npy(path: &Path, rows: &[Vec<Point>]) -> Result<()> {
    let io = |e: std::io::Error| Error::io(path, e);
    let width = rows.first().map_or(0, |r| 3 * r.len());
    let mut w = std::io::BufWriter::new(std::fs::File::create(path).map_err(io)?);
    write_header(
        &mut w,
        &Header { descr: "<f4".into(), fortran_order: false, shape: vec![rows.len() as u64, width as u64] },
    )
    .map_err(io)?;
    for r in rows {
        for d in r {
            for v in d {
                w.write_all(&(*v as f32).to_le_bytes()).map_err(io)?;
            }
        }
    }
    w.flush().map_err(io)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rows_of(path: &Path) -> Result<Vec<Vec<Point>>> {
        let mut out = Vec::new();
        for_each_row(path, |r| {
            out.push(r.to_vec());
            Ok(())
        })?;
        Ok(out)
    }

    #[test]
    fn round_trips_in_f32() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("s.npy");
        let rows = vec![vec![[1.0, 2.0, 3.0], [0.5, -0.25, 0.0]], vec![[0.0; 3], [1e-3, 2.0, -7.0]]];
        write_npy(&p, &rows).unwrap();
        let back = rows_of(&p).unwrap();
        assert_eq!(back.len(), 2);
        for (a, b) in rows.iter().zip(&back) {
            for (x, y) in a.iter().zip(b) {
                for c in 0..3 {
                    assert_eq!(x[c] as f32, y[c] as f32);
                }
            }
        }
    }

    /// An array file with any header values.
    fn array(p: &Path, descr: &str, shape: &[u64], fortran_order: bool, data: &[u8]) {
        let mut f = std::fs::File::create(p).unwrap();
        write_header(&mut f, &Header { descr: descr.into(), fortran_order, shape: shape.to_vec() }).unwrap();
        f.write_all(data).unwrap();
    }

    fn f64s(v: &[f64]) -> Vec<u8> {
        v.iter().flat_map(|x| x.to_le_bytes()).collect()
    }

    #[test]
    fn headers_are_numpys() {
        // What numpy 1.x/2.x writes for np.save(f, np.zeros((2, 6))).
        let mut v = Vec::new();
        write_header(&mut v, &Header { descr: "<f8".into(), fortran_order: false, shape: vec![2, 6] }).unwrap();
        assert_eq!(v.len() % 64, 0);
        assert!(String::from_utf8_lossy(&v).contains("{'descr': '<f8', 'fortran_order': False, 'shape': (2, 6), }"));
        let h = read_header(&mut &v[..]).unwrap();
        assert_eq!(h, Header { descr: "<f8".into(), fortran_order: false, shape: vec![2, 6] });
        // Keys in another order, version 2.0.
        let dict = "{'shape': (3, 3), 'fortran_order': False, 'descr': '<f4'}\n";
        let mut v = b"\x93NUMPY\x02\x00".to_vec();
        v.extend((dict.len() as u32).to_le_bytes());
        v.extend(dict.as_bytes());
        assert_eq!(read_header(&mut &v[..]).unwrap().shape, vec![3, 3]);
    }

    #[test]
    fn bad_files_are_named() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("bad.npy");
        let err = |p: &Path| rows_of(p).unwrap_err().to_string();
        std::fs::write(&p, b"not numpy").unwrap();
        let e = err(&p);
        assert!(e.contains("bad.npy") && e.contains("not a NumPy"), "{e}");
        array(&p, "<f8", &[3], false, &f64s(&[1.0, 2.0, 3.0]));
        assert!(err(&p).contains("expected 2 dimensions"));
        array(&p, "<f8", &[1, 4], false, &f64s(&[1.0, 2.0, 3.0, 4.0]));
        assert!(err(&p).contains("shape (1, 4)"));
        array(&p, "<f8", &[1, 3], true, &f64s(&[1.0, 2.0, 3.0]));
        assert!(err(&p).contains("Fortran order"));
        array(&p, "<f8", &[2, 3], false, &f64s(&[1.0, 2.0, 3.0, 4.0, f64::NAN, 6.0]));
        let e = err(&p);
        assert!(e.contains("row 1, column 1") && e.contains("not finite"), "{e}");
        array(&p, "<f8", &[2, 3], false, &f64s(&[1.0, 2.0, 3.0]));
        assert!(err(&p).contains("row 1: the file ends early"));
        array(&p, "<i4", &[1, 3], false, &[0u8; 12]);
        assert!(err(&p).contains("dtype '<i4'"));
    }
}
