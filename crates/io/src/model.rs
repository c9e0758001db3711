//! The saved models as JSON: a clustering tree ([`ClusterModel`], `howmodels cluster --out`) and
//! a GrAM action model ([`ActionModel`]). Writing is serde's pretty JSON, byte-identical for
//! identical models; reading checks the layout version and the model's consistency
//! (`validate()` of the core), and every error names the file (or store) and the line.

use std::path::Path;

use howmodels_core::cluster::ClusterModel;
use howmodels_core::gram::ActionModel;

use crate::error::{Error, Result};
use crate::{json_message, read_text};

pub use crate::limits::MODEL_FILE_BYTES as MAX_MODEL_BYTES;

/// A clustering tree as pretty JSON.
pub fn cluster_model_to_json(m: &ClusterModel) -> String {
    serde_json::to_string_pretty(m).expect("a cluster model serialises")
}

/// An action model as pretty JSON.
pub fn action_model_to_json(m: &ActionModel) -> String {
    serde_json::to_string_pretty(m).expect("an action model serialises")
}

/// A clustering tree from JSON `text`; `file` names the source in errors.
pub fn cluster_model_from_json(text: &str, file: &str) -> Result<ClusterModel> {
    let m: ClusterModel = serde_json::from_str(text)
        .map_err(|e| Error::parse(file, e.line(), format!("column {}: {}", e.column(), json_message(&e))))?;
    m.validate().map_err(|source| Error::Model { file: file.to_string(), source })?;
    Ok(m)
}

/// An action model from JSON `text`; `file` names the source in errors.
pub fn action_model_from_json(text: &str, file: &str) -> Result<ActionModel> {
    let m: ActionModel = serde_json::from_str(text)
        .map_err(|e| Error::parse(file, e.line(), format!("column {}: {}", e.column(), json_message(&e))))?;
    m.validate().map_err(|source| Error::Model { file: file.to_string(), source })?;
    Ok(m)
}

/// Reads a clustering tree from a JSON file.
pub fn read_cluster_model(path: &Path) -> Result<ClusterModel> {
    cluster_model_from_json(&read_text(path, MAX_MODEL_BYTES)?, &path.display().to_string())
}

/// Reads an action model from a JSON file.
pub fn read_action_model(path: &Path) -> Result<ActionModel> {
    action_model_from_json(&read_text(path, MAX_MODEL_BYTES)?, &path.display().to_string())
}
