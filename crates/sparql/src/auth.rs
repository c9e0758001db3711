//! HTTP authentication: basic (RFC 7617) and digest (RFC 7616 with MD5 and `qop=auth`, or the
//! RFC 2069 form without `qop`), chosen by the server's `WWW-Authenticate` challenge.
//!
//! The client remembers the last challenge: later requests authenticate at once (basic: the
//! same header; digest: the same nonce with the next nonce count) instead of being refused
//! first. A refused request (a stale nonce) is answered with the new challenge and sent once
//! more.

use std::collections::HashMap;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{SystemTime, UNIX_EPOCH};

use base64::engine::general_purpose::STANDARD;
use base64::Engine;
use md5::{Digest, Md5};

use crate::endpoint::Credentials;

/// A challenge of the server, as far as it is needed to answer it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) enum Challenge {
    Basic,
    Digest { realm: String, nonce: String, opaque: Option<String>, qop_auth: bool, nc: u32 },
}

/// Parses a `WWW-Authenticate` value; `None` for a scheme this client cannot answer (or a
/// digest challenge with an algorithm other than MD5).
pub(crate) fn parse_challenge(header: &str) -> Option<Challenge> {
    let header = header.trim();
    let (scheme, rest) = header.split_once(char::is_whitespace).unwrap_or((header, ""));
    if scheme.eq_ignore_ascii_case("basic") {
        return Some(Challenge::Basic);
    }
    if !scheme.eq_ignore_ascii_case("digest") {
        return None;
    }
    let params = parse_params(rest);
    if let Some(alg) = params.get("algorithm") {
        if !alg.eq_ignore_ascii_case("md5") {
            return None;
        }
    }
    let qop_auth = match params.get("qop") {
        None => false,
        Some(q) => {
            if !q.split(',').any(|o| o.trim().eq_ignore_ascii_case("auth")) {
                return None;
            }
            true
        }
    };
    Some(Challenge::Digest {
        realm: params.get("realm")?.clone(),
        nonce: params.get("nonce")?.clone(),
        opaque: params.get("opaque").cloned(),
        qop_auth,
        nc: 0,
    })
}

/// `k=v, k="quoted, v"` pairs, keys lower-cased.
fn parse_params(s: &str) -> HashMap<String, String> {
    let mut out = HashMap::new();
    let mut chars = s.chars().peekable();
    loop {
        while chars.peek().is_some_and(|c| c.is_whitespace() || *c == ',') {
            chars.next();
        }
        let key: String = chars.by_ref().take_while(|c| *c != '=').collect();
        if key.is_empty() {
            return out;
        }
        let mut value = String::new();
        if chars.peek() == Some(&'"') {
            chars.next();
            while let Some(c) = chars.next() {
                match c {
                    '\\' => value.extend(chars.next()),
                    '"' => break,
                    c => value.push(c),
                }
            }
        } else {
            while let Some(c) = chars.peek().copied() {
                if c == ',' {
                    break;
                }
                value.push(c);
                chars.next();
            }
        }
        out.insert(key.trim().to_ascii_lowercase(), value.trim().to_owned());
    }
}

fn md5_hex(s: &str) -> String {
    Md5::digest(s.as_bytes()).iter().map(|b| format!("{b:02x}")).collect()
}

static CNONCE: AtomicU64 = AtomicU64::new(0);

/// A client nonce: the hash of the time, the process id and a counter.
fn cnonce() -> String {
    let nanos = SystemTime::now().duration_since(UNIX_EPOCH).map(|d| d.as_nanos()).unwrap_or(0);
    let n = CNONCE.fetch_add(1, Ordering::Relaxed);
    md5_hex(&format!("{nanos}:{}:{n}", std::process::id()))[..16].to_owned()
}

/// The `Authorization` value answering `challenge` for `method` on `uri` (the request's path
/// and query); bumps the digest nonce count.
pub(crate) fn authorization(challenge: &mut Challenge, credentials: &Credentials, method: &str, uri: &str) -> String {
    match challenge {
        Challenge::Basic => {
            let pair = format!("{}:{}", credentials.user, credentials.password);
            format!("Basic {}", STANDARD.encode(pair))
        }
        Challenge::Digest { realm, nonce, opaque, qop_auth, nc } => {
            *nc += 1;
            let ha1 = md5_hex(&format!("{}:{realm}:{}", credentials.user, credentials.password));
            let ha2 = md5_hex(&format!("{method}:{uri}"));
            let mut header = format!(
                "Digest username=\"{}\", realm=\"{realm}\", nonce=\"{nonce}\", uri=\"{uri}\", algorithm=MD5",
                quote(&credentials.user)
            );
            if *qop_auth {
                let cnonce = cnonce();
                let nc = format!("{nc:08x}");
                let response = md5_hex(&format!("{ha1}:{nonce}:{nc}:{cnonce}:auth:{ha2}"));
                header += &format!(", qop=auth, nc={nc}, cnonce=\"{cnonce}\", response=\"{response}\"");
            } else {
                let response = md5_hex(&format!("{ha1}:{nonce}:{ha2}"));
                header += &format!(", response=\"{response}\"");
            }
            if let Some(o) = opaque {
                header += &format!(", opaque=\"{o}\"");
            }
            header
        }
    }
}

fn quote(s: &str) -> String {
    s.replace('\\', "\\\\").replace('"', "\\\"")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn basic_authorization_is_rfc_7617s_example() {
        let c = Credentials::new("Aladdin", "open sesame");
        assert_eq!(authorization(&mut Challenge::Basic, &c, "GET", "/"), "Basic QWxhZGRpbjpvcGVuIHNlc2FtZQ==");
    }

    #[test]
    fn virtuosos_digest_challenge_parses() {
        let h = r#"Digest realm="SPARQL", domain="/sparql-auth", nonce="22f2", opaque="5ebe", stale="false", qop="auth", algorithm="MD5""#;
        assert_eq!(
            parse_challenge(h),
            Some(Challenge::Digest {
                realm: "SPARQL".into(),
                nonce: "22f2".into(),
                opaque: Some("5ebe".into()),
                qop_auth: true,
                nc: 0
            })
        );
        assert_eq!(parse_challenge("Basic realm=\"x\""), Some(Challenge::Basic));
        assert_eq!(parse_challenge("Bearer x"), None);
        assert_eq!(parse_challenge("Digest realm=\"r\", nonce=\"n\", algorithm=SHA-256"), None);
    }

    /// RFC 2617 section 3.5's example (qop=auth): the response for its fixed cnonce.
    #[test]
    fn digest_response_matches_rfc_2617s_example() {
        let ha1 = md5_hex("Mufasa:testrealm@host.com:Circle Of Life");
        let ha2 = md5_hex("GET:/dir/index.html");
        let r = md5_hex(&format!("{ha1}:dcd98b7102dd2f0e8b11d0f600bfb0c093:00000001:0a4f113b:auth:{ha2}"));
        assert_eq!(r, "6629fae49393a05397450978507c4ef1");
        let mut ch = parse_challenge(
            r#"Digest realm="testrealm@host.com", qop="auth,auth-int", nonce="dcd98b7102dd2f0e8b11d0f600bfb0c093", opaque="5ccc069c403ebaf9f0171e9517f40e41""#,
        )
        .unwrap();
        let c = Credentials::new("Mufasa", "Circle Of Life");
        let first = authorization(&mut ch, &c, "GET", "/dir/index.html");
        let second = authorization(&mut ch, &c, "GET", "/dir/index.html");
        assert!(first.contains("nc=00000001") && second.contains("nc=00000002"), "{first} / {second}");
        assert!(first.contains("opaque=\"5ccc069c403ebaf9f0171e9517f40e41\""), "{first}");
    }
}
