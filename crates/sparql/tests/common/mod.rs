//! The servers of the integration tests: started by `scripts/sparql-servers.sh` on loopback in
//! a temporary directory, stopped when dropped. A server that cannot be installed or started
//! is a missing prerequisite (`tests/common/prereq.rs`): a logged skip, a failure in CI.

#![allow(dead_code)]

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::Command;

use howmodels_sparql::{Client, Credentials, Endpoint};

#[path = "../../../../tests/common/prereq.rs"]
mod prereq;

pub const SCRIPT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scripts/sparql-servers.sh");

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Oxigraph,
    Virtuoso,
}

impl Kind {
    pub fn name(self) -> &'static str {
        match self {
            Kind::Oxigraph => "oxigraph",
            Kind::Virtuoso => "virtuoso",
        }
    }
}

pub struct Server {
    pub kind: Kind,
    pub env: HashMap<String, String>,
    dir: PathBuf,
    _tmp: Option<tempfile::TempDir>,
}

impl Server {
    /// Starts a server of `kind` (extra arguments: `--read-only`), or `None` (skip) with a
    /// message; panics under CI=true.
    pub fn start(kind: Kind, extra: &[&str]) -> Option<Server> {
        let tmp = tempfile::tempdir().expect("temporary directory");
        let dir = tmp.path().to_owned();
        match run_start(kind, &dir, extra) {
            Ok(env) => Some(Server { kind, env, dir, _tmp: Some(tmp) }),
            Err(why) => {
                prereq::missing_prerequisite(&format!(
                    "the {} server could not be started ({why}; bash scripts/sparql-servers.sh install)",
                    kind.name()
                ));
                None
            }
        }
    }

    /// Stops the server (its data directory stays until the `Server` is dropped).
    pub fn stop(&self) {
        let _ = Command::new("bash").arg(SCRIPT).arg("stop").arg(&self.dir).status();
    }

    /// Starts it again on the same directory and ports.
    pub fn restart(&mut self) {
        self.env = run_start(self.kind, &self.dir, &[]).expect("restart");
    }

    pub fn url(&self, key: &str) -> String {
        self.env.get(key).cloned().unwrap_or_else(|| panic!("no {key} in the server's env"))
    }

    /// The anonymous endpoint (query, update, store).
    pub fn endpoint(&self) -> Endpoint {
        Endpoint {
            query: self.url("query"),
            update: Some(self.url("update")),
            store: Some(self.url("store")),
            credentials: None,
            timeout: None,
        }
    }

    /// The authenticated endpoint (Virtuoso's `-auth` URLs) with `password`.
    pub fn auth_endpoint(&self, password: &str) -> Endpoint {
        Endpoint {
            query: self.url("auth_query"),
            update: Some(self.url("auth_update")),
            store: Some(self.url("auth_store")),
            credentials: Some(Credentials::new(self.url("user"), password)),
            timeout: None,
        }
    }

    pub fn client(&self) -> Client {
        Client::new(self.endpoint()).expect("client")
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        self.stop();
    }
}

fn run_start(kind: Kind, dir: &Path, extra: &[&str]) -> Result<HashMap<String, String>, String> {
    let out = Command::new("bash")
        .arg(SCRIPT)
        .arg("start")
        .arg(kind.name())
        .arg(dir)
        .args(extra)
        .output()
        .map_err(|e| format!("cannot run {SCRIPT}: {e}"))?;
    if !out.status.success() {
        return Err(String::from_utf8_lossy(&out.stderr).trim().to_owned());
    }
    let line = String::from_utf8_lossy(&out.stdout);
    Ok(line.split_whitespace().filter_map(|kv| kv.split_once('=')).map(|(k, v)| (k.to_owned(), v.to_owned())).collect())
}

/// Both servers, each `None` when skipped.
pub fn both() -> Vec<Server> {
    [Kind::Oxigraph, Kind::Virtuoso].into_iter().filter_map(|k| Server::start(k, &[])).collect()
}
