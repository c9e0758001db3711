//! A ProMP as one compact text literal (e.g. an RDF literal on the cluster's OWL class, next to
//! its mean trajectory), and back, exactly.

use super::{basis_width, Promp};
use crate::error::{Error, Result};

/// The literal's first token: the format and its version.
pub const LITERAL_TAG: &str = "promp/1";

/// The shorter of `v`'s plain and exponent forms; both read back as exactly `v`.
fn num(v: f64) -> String {
    let plain = format!("{v}");
    let exp = format!("{v:e}");
    if exp.len() < plain.len() {
        exp
    } else {
        plain
    }
}

fn list(v: &[f64]) -> String {
    v.iter().map(|&x| num(x)).collect::<Vec<_>>().join(",")
}

impl Promp {
    /// The primitive as one line: `promp/1 basis=J noise=V n=N shrinkage=A mean=m1,...
    /// cov=c11,c21,c22,...` (the covariance's lower triangle row by row, as in the JSON), every
    /// number in the shortest form that reads back exactly. The basis width is implied by `J`.
    pub fn to_literal(&self) -> String {
        format!(
            "{LITERAL_TAG} basis={} noise={} n={} shrinkage={} mean={} cov={}",
            self.basis,
            num(self.noise),
            self.demonstrations,
            num(self.shrinkage),
            list(&self.mean),
            list(&self.cov)
        )
    }

    /// Reads [`Promp::to_literal`]'s format back and validates it ([`Promp::validate`]); the
    /// error names the token at fault.
    pub fn from_literal(text: &str) -> Result<Promp> {
        let bad = |message: String| Error::InvalidModel { message: format!("ProMP literal: {message}") };
        let mut tokens = text.split_whitespace();
        match tokens.next() {
            Some(LITERAL_TAG) => {}
            Some(t) => return Err(bad(format!("starts with `{t}`, expected `{LITERAL_TAG}`"))),
            None => return Err(bad("empty".into())),
        }
        let mut field = |key: &str| -> Result<&str> {
            let t = tokens.next().ok_or_else(|| bad(format!("`{key}=` is missing")))?;
            t.strip_prefix(key)
                .and_then(|r| r.strip_prefix('='))
                .ok_or_else(|| bad(format!("`{t}` where `{key}=` was expected")))
        };
        let int = |key: &str, v: &str| v.parse::<usize>().map_err(|_| bad(format!("{key}=`{v}` is not a count")));
        let float = |key: &str, v: &str| v.parse::<f64>().map_err(|_| bad(format!("{key}=`{v}` is not a number")));
        let floats = |key: &str, v: &str| -> Result<Vec<f64>> {
            v.split(',').enumerate().map(|(i, x)| float(&format!("{key}[{i}]"), x)).collect()
        };
        let basis = int("basis", field("basis")?)?;
        let noise = float("noise", field("noise")?)?;
        let demonstrations = int("n", field("n")?)?;
        let shrinkage = float("shrinkage", field("shrinkage")?)?;
        let mean = floats("mean", field("mean")?)?;
        let cov = floats("cov", field("cov")?)?;
        if let Some(t) = tokens.next() {
            return Err(bad(format!("unexpected `{t}` after the covariance")));
        }
        let p = Promp { basis, width: basis_width(basis), noise, demonstrations, shrinkage, mean, cov };
        p.validate("ProMP literal")?;
        Ok(p)
    }
}
