//! A blocking client of the SPARQL 1.1 protocols, knowing nothing of what the triples mean:
//!
//! - [`Client::select`], [`Client::ask`], [`Client::construct`]: the SPARQL 1.1 Protocol's query
//!   operation, answers parsed as a stream while they arrive (`sparesults`, `oxrdfio`);
//! - [`Client::update`]: the update operation, one HTTP request per call, so a batch of
//!   operations is one request and the server applies it as one (see [`Client::update`]);
//! - [`Client::get_graph`], [`Client::put_graph`], [`Client::post_graph`],
//!   [`Client::delete_graph`]: the Graph Store HTTP Protocol;
//! - [`Credentials`]: HTTP basic or digest authentication, whichever the server asks for;
//! - a time-out per request ([`Endpoint::timeout`]);
//! - [`Error`]: typed errors naming the endpoint URL and the cause.
//!
//! Plain HTTP only (no TLS): the servers this is meant for run next to the robots, or behind a
//! TLS-terminating proxy.

mod auth;
mod client;
mod encode;
mod endpoint;
mod error;
mod stream;

pub use client::Client;
pub use endpoint::{Credentials, Endpoint, GraphTarget, PASSWORD_VAR, USER_VAR};
pub use error::Error;
pub use stream::{Answer, Solutions, Triples};

pub use oxrdf;

/// The result of this crate's operations.
pub type Result<T, E = Error> = std::result::Result<T, E>;
