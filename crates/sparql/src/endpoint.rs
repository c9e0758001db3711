//! Where a server is and how to talk to it.

use std::fmt;
use std::time::Duration;

use oxrdf::NamedNode;

/// Environment variable read by [`Credentials::from_env`] for the user name.
pub const USER_VAR: &str = "HOWMODELS_SPARQL_USER";
/// Environment variable read by [`Credentials::from_env`] for the password.
pub const PASSWORD_VAR: &str = "HOWMODELS_SPARQL_PASSWORD";

/// The URLs of one server's three operations, its credentials and the time-out.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Endpoint {
    /// The SPARQL 1.1 Protocol query URL (Oxigraph server: `/query`, Virtuoso: `/sparql`).
    pub query: String,
    /// The update URL; `None` is the query URL (the protocol allows one URL for both, as
    /// Virtuoso does; Oxigraph server's is `/update`).
    pub update: Option<String>,
    /// The Graph Store HTTP Protocol URL (Oxigraph server: `/store`, Virtuoso:
    /// `/sparql-graph-crud`); `None`: the graph operations answer [`crate::Error::Config`].
    pub store: Option<String>,
    /// User and password, sent as the server's `WWW-Authenticate` challenge asks (basic or
    /// digest); `None`: no authentication.
    pub credentials: Option<Credentials>,
    /// Longest wait for a server to connect, take the request and start answering (the
    /// answer's headers); `None`: wait as long as the OS lets a connection live. The reading of
    /// a streamed answer's body is not bounded: the caller reads it at its own pace.
    pub timeout: Option<Duration>,
}

impl Endpoint {
    /// An endpoint whose query and update URL is `query`, no Graph Store, no credentials and no
    /// time-out.
    pub fn new(query: impl Into<String>) -> Self {
        Endpoint { query: query.into(), update: None, store: None, credentials: None, timeout: None }
    }

    /// The URL updates are sent to.
    pub fn update_url(&self) -> &str {
        self.update.as_deref().unwrap_or(&self.query)
    }
}

/// A user name and password. `Debug` does not show the password.
#[derive(Clone, PartialEq, Eq)]
pub struct Credentials {
    pub user: String,
    pub password: String,
}

impl Credentials {
    pub fn new(user: impl Into<String>, password: impl Into<String>) -> Self {
        Credentials { user: user.into(), password: password.into() }
    }

    /// [`USER_VAR`] and [`PASSWORD_VAR`] from the environment, when the user is set (a missing
    /// password is the empty one).
    pub fn from_env() -> Option<Self> {
        let user = std::env::var(USER_VAR).ok().filter(|u| !u.is_empty())?;
        let password = std::env::var(PASSWORD_VAR).unwrap_or_default();
        Some(Credentials { user, password })
    }
}

impl fmt::Debug for Credentials {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Credentials").field("user", &self.user).field("password", &"***").finish()
    }
}

/// The graph a Graph Store operation is about.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum GraphTarget {
    /// The default graph (`?default`).
    Default,
    /// A named graph (`?graph=IRI`).
    Named(NamedNode),
}

impl GraphTarget {
    /// The query string of the Graph Store URL that names this graph.
    pub(crate) fn query_string(&self) -> String {
        match self {
            GraphTarget::Default => "default".to_owned(),
            GraphTarget::Named(g) => format!("graph={}", crate::encode::percent(g.as_str())),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn debug_hides_the_password() {
        let c = Credentials::new("u", "secret");
        let shown = format!("{c:?}");
        assert!(shown.contains("\"u\"") && !shown.contains("secret"), "{shown}");
    }

    #[test]
    fn update_url_defaults_to_the_query_url() {
        let mut e = Endpoint::new("http://h/sparql");
        assert_eq!(e.update_url(), "http://h/sparql");
        e.update = Some("http://h/update".into());
        assert_eq!(e.update_url(), "http://h/update");
    }

    #[test]
    fn graph_targets_name_the_protocol_parameters() {
        assert_eq!(GraphTarget::Default.query_string(), "default");
        let g = GraphTarget::Named(NamedNode::new("http://x/g?a=1").unwrap());
        assert_eq!(g.query_string(), "graph=http%3A%2F%2Fx%2Fg%3Fa%3D1");
    }
}
