//! `index.html`: every figure with its caption, in one page.

use std::path::{Path, PathBuf};

use super::style::escape;
use super::Figure;
use crate::error::{Error, Result};
use howmodels_core::cluster::ClusterModel;

/// Writes `index.html` into `out` and returns its path.
pub fn write(model: &ClusterModel, figures: &[Figure], out: &Path) -> Result<PathBuf> {
    let path = out.join("index.html");
    let title = format!("How-model figures{}", model.action.as_ref().map_or(String::new(), |a| format!(": {a}")));
    let mut html = format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{t}</title>\n<style>\n\
         body {{ font-family: sans-serif; max-width: 1450px; margin: 1em auto; }}\n\
         figure {{ margin: 2em 0; }} img {{ max-width: 100%; border: 1px solid #ccc; }}\n\
         figcaption {{ margin-top: .5em; }}\n</style>\n</head>\n<body>\n<h1>{t}</h1>\n\
         <p>{} clusters, {} components per trajectory, threshold {}, d = {}, metric {}.</p>\n",
        model.n_clusters,
        model.components,
        model.params.threshold(),
        model.params.dims(),
        serde_json::to_string(&model.params.metric()).unwrap_or_default().trim_matches('"'),
        t = escape(&title),
    );
    for f in figures {
        html += &format!(
            "<figure>\n<img src=\"{src}\" alt=\"{src}\">\n<figcaption>{}</figcaption>\n</figure>\n",
            escape(&f.caption),
            src = escape(&f.file)
        );
    }
    html += "</body>\n</html>\n";
    std::fs::write(&path, html).map_err(|e| Error::io(&path, e))?;
    Ok(path)
}
