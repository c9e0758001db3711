//! Faults that need no real server: nothing listening, a server that never answers, and one
//! that answers something that is not SPARQL results. Each is a typed error naming the URL.

use std::io::{Read, Write};
use std::net::TcpListener;
use std::time::Duration;

use howmodels_sparql::{Client, Endpoint, Error};

/// A URL on a loopback port where nothing listens (bound, then closed).
fn dead_url() -> String {
    let l = TcpListener::bind("127.0.0.1:0").unwrap();
    let port = l.local_addr().unwrap().port();
    drop(l);
    format!("http://127.0.0.1:{port}/sparql")
}

/// A server answering each connection with `answer` (after reading the request head), or
/// never when `answer` is `None`.
fn fake_server(answer: Option<&'static str>) -> String {
    let l = TcpListener::bind("127.0.0.1:0").unwrap();
    let url = format!("http://127.0.0.1:{}/sparql", l.local_addr().unwrap().port());
    std::thread::spawn(move || {
        let mut held = Vec::new();
        for mut s in l.incoming().flatten() {
            let mut buf = [0u8; 4096];
            let _ = s.read(&mut buf);
            match answer {
                Some(a) => {
                    let _ = s.write_all(a.as_bytes());
                }
                None => held.push(s),
            }
        }
    });
    url
}

#[test]
fn nothing_listening_is_unreachable_naming_the_url() {
    let url = dead_url();
    let e = Client::new(Endpoint::new(&url)).unwrap().ask("ASK {}").err().unwrap();
    assert!(matches!(&e, Error::Unreachable { endpoint, .. } if *endpoint == url), "{e:?}");
    assert!(e.to_string().contains(&url), "{e}");
}

#[test]
fn a_server_that_never_answers_times_out() {
    let url = fake_server(None);
    let mut ep = Endpoint::new(&url);
    ep.timeout = Some(Duration::from_millis(300));
    let e = Client::new(ep).unwrap().select("SELECT * {}").err().unwrap();
    assert!(
        matches!(&e, Error::Timeout { endpoint, timeout } if *endpoint == url && *timeout == Duration::from_millis(300)),
        "{e:?}"
    );
}

#[test]
fn an_html_answer_is_not_sparql_results() {
    let url = fake_server(Some(
        "HTTP/1.1 200 OK\r\nContent-Type: text/html\r\nContent-Length: 7\r\nConnection: close\r\n\r\n<html/>",
    ));
    let e = Client::new(Endpoint::new(&url)).unwrap().select("SELECT * {}").err().unwrap();
    assert!(matches!(&e, Error::BadAnswer { endpoint, .. } if *endpoint == url), "{e:?}");
}

#[test]
fn malformed_json_results_are_a_bad_answer() {
    let url = fake_server(Some(
        "HTTP/1.1 200 OK\r\nContent-Type: application/sparql-results+json\r\nContent-Length: 9\r\nConnection: close\r\n\r\n{\"head\":[",
    ));
    let e = Client::new(Endpoint::new(&url)).unwrap().select("SELECT * {}").err().unwrap();
    assert!(matches!(&e, Error::BadAnswer { endpoint, .. } if *endpoint == url), "{e:?}");
}

#[test]
fn an_error_status_keeps_an_excerpt_of_the_body() {
    let url = fake_server(Some(
        "HTTP/1.1 503 Service Unavailable\r\nContent-Type: text/plain\r\nContent-Length: 14\r\nConnection: close\r\n\r\nread-only now\n",
    ));
    let e = Client::new(Endpoint::new(&url)).unwrap().update("CLEAR ALL").err().unwrap();
    assert_eq!(e, Error::Status { endpoint: url, status: 503, body: "read-only now".into() });
}

#[test]
fn a_server_going_away_mid_answer_is_unreachable_at_the_next_solution() {
    // Headers promise 4000 bytes; one solution arrives, then the connection closes.
    let url = fake_server(Some(
        "HTTP/1.1 200 OK\r\nContent-Type: application/sparql-results+json\r\nContent-Length: 4000\r\nConnection: close\r\n\r\n\
         {\"head\":{\"vars\":[\"s\"]},\"results\":{\"bindings\":[{\"s\":{\"type\":\"uri\",\"value\":\"http://a\"}},",
    ));
    let mut sols = Client::new(Endpoint::new(&url)).unwrap().select("SELECT * {}").unwrap();
    assert!(sols.next().unwrap().is_ok(), "the first solution arrived whole");
    let e = sols.find_map(|r| r.err()).expect("an error once the connection is gone");
    assert!(
        matches!(&e, Error::Unreachable { endpoint, cause } if *endpoint == url && cause.contains("broke")),
        "{e:?}"
    );
}
