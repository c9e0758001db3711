//! The client against the real servers (Oxigraph server and Virtuoso 7 on loopback, started by
//! scripts/sparql-servers.sh): query forms, update batches, the Graph Store, credentials and
//! the faults of a server that stops or refuses.

mod common;

use common::{both, Kind, Server};
use howmodels_sparql::oxrdf::{Literal, NamedNode, Term, Triple};
use howmodels_sparql::{Answer, Client, Endpoint, Error, GraphTarget};

fn iri(s: &str) -> NamedNode {
    NamedNode::new(s).unwrap()
}

const G: &str = "http://example.org/howmodels/test";

#[test]
fn an_update_batch_is_read_back_with_every_kind_of_term() {
    for server in both() {
        let c = server.client();
        c.update(&format!(
            "CLEAR SILENT GRAPH <{G}> ;
             INSERT DATA {{ GRAPH <{G}> {{
               <http://ex/a> <http://ex/p> \"caf\\u00e9 \\\"q\\\"\"@fr .
               <http://ex/a> <http://ex/n> \"2.5\"^^<http://www.w3.org/2001/XMLSchema#double> .
               <http://ex/a> <http://ex/r> <http://ex/b> }} }} ;
             INSERT DATA {{ GRAPH <{G}> {{ <http://ex/b> <http://ex/p> \"second op\" }} }}"
        ))
        .unwrap();
        let rows: Vec<_> = c
            .select(&format!("SELECT ?s ?p ?o WHERE {{ GRAPH <{G}> {{ ?s ?p ?o }} }} ORDER BY ?s ?p"))
            .unwrap()
            .collect::<Result<_, _>>()
            .unwrap();
        let kind = server.kind;
        assert_eq!(rows.len(), 4, "{kind:?}: {rows:?}");
        let o = |i: usize| rows[i].get("o").cloned().unwrap();
        // Ordered by ?s then ?p: a/n, a/p, a/r, b/p.
        assert_eq!(
            o(0),
            Term::from(Literal::new_typed_literal("2.5", iri("http://www.w3.org/2001/XMLSchema#double"))),
            "{kind:?}"
        );
        assert_eq!(o(1), Term::from(Literal::new_language_tagged_literal("café \"q\"", "fr").unwrap()), "{kind:?}");
        assert_eq!(o(2), Term::from(iri("http://ex/b")), "{kind:?}");
        assert_eq!(o(3), Term::from(Literal::new_simple_literal("second op")), "{kind:?}");
    }
}

#[test]
fn ask_construct_and_query_answer_in_their_forms() {
    for server in both() {
        let c = server.client();
        c.update(&format!(
            "CLEAR SILENT GRAPH <{G}> ; INSERT DATA {{ GRAPH <{G}> {{ <http://ex/a> <http://ex/p> <http://ex/b> }} }}"
        ))
        .unwrap();
        assert!(c.ask(&format!("ASK {{ GRAPH <{G}> {{ <http://ex/a> ?p ?o }} }}")).unwrap(), "{:?}", server.kind);
        assert!(!c.ask(&format!("ASK {{ GRAPH <{G}> {{ <http://ex/zz> ?p ?o }} }}")).unwrap(), "{:?}", server.kind);
        let q = format!("CONSTRUCT {{ ?o <http://ex/inv> ?s }} WHERE {{ GRAPH <{G}> {{ ?s ?p ?o }} }}");
        let t: Vec<Triple> = c.construct(&q).unwrap().collect::<Result<_, _>>().unwrap();
        assert_eq!(t, [Triple::new(iri("http://ex/b"), iri("http://ex/inv"), iri("http://ex/a"))], "{:?}", server.kind);
        assert!(matches!(c.query(&q).unwrap(), Answer::Graph(_)), "{:?}", server.kind);
        assert!(matches!(c.query("ASK {}").unwrap(), Answer::Boolean(true)), "{:?}", server.kind);
    }
}

#[test]
fn the_graph_store_puts_posts_gets_and_deletes_a_graph() {
    for server in both() {
        let c = server.client();
        let g = GraphTarget::Named(iri("http://example.org/howmodels/gsp"));
        let t1 = Triple::new(iri("http://ex/a"), iri("http://ex/p"), Literal::new_simple_literal("line\nbreak"));
        let t2 = Triple::new(iri("http://ex/a"), iri("http://ex/p"), iri("http://ex/c"));
        c.put_graph(&g, &[t1.clone(), t2.clone()]).unwrap();
        c.put_graph(&g, std::slice::from_ref(&t1)).unwrap(); // replaces
        c.post_graph(&g, std::slice::from_ref(&t2)).unwrap(); // adds
        let mut got: Vec<Triple> = c.get_graph(&g).unwrap().collect::<Result<_, _>>().unwrap();
        got.sort_by_key(|t| t.to_string());
        let mut want = vec![t1, t2];
        want.sort_by_key(|t| t.to_string());
        assert_eq!(got, want, "{:?}", server.kind);
        assert!(c.delete_graph(&g).unwrap(), "{:?}", server.kind);
        assert!(!c.delete_graph(&g).unwrap(), "{:?}: a second delete finds no graph", server.kind);
        let e = c.get_graph(&g).err().unwrap();
        assert!(matches!(e, Error::Status { status: 404, .. }), "{:?}: {e:?}", server.kind);
    }
}

#[test]
fn a_syntax_error_is_an_http_status_naming_the_endpoint_and_the_servers_message() {
    for server in both() {
        let c = server.client();
        let e = c.select("SELECT WHERE {{{").err().unwrap();
        match &e {
            Error::Status { endpoint, status, body } => {
                assert_eq!(endpoint, &server.url("query"));
                assert!((400..600).contains(status), "{e}");
                assert!(!body.is_empty(), "{e}");
            }
            e => panic!("{:?}: {e:?}", server.kind),
        }
    }
}

#[test]
fn a_stopped_server_is_unreachable_and_the_same_client_works_after_its_restart() {
    for mut server in both() {
        let c = server.client();
        c.update(&format!("INSERT DATA {{ GRAPH <{G}> {{ <http://ex/kept> <http://ex/p> \"1\" }} }}")).unwrap();
        server.stop();
        let e = c.ask("ASK {}").err().unwrap();
        assert!(matches!(&e, Error::Unreachable { endpoint, .. } if *endpoint == server.url("query")), "{e:?}");
        server.restart();
        assert!(
            c.ask(&format!("ASK {{ GRAPH <{G}> {{ <http://ex/kept> ?p ?o }} }}")).unwrap(),
            "{:?}: the data persisted and the client reconnected",
            server.kind
        );
    }
}

#[test]
fn a_read_only_oxigraph_server_refuses_updates_with_an_error_status() {
    let Some(server) = Server::start(Kind::Oxigraph, &["--read-only"]) else {
        return;
    };
    let e = server.client().update("INSERT DATA { <http://ex/a> <http://ex/p> <http://ex/b> }").err().unwrap();
    assert!(matches!(e, Error::Status { status: 400..=599, .. }), "{e:?}");
}

#[test]
fn virtuosos_anonymous_endpoint_without_the_grant_refuses_updates() {
    let Some(server) = Server::start(Kind::Virtuoso, &["--read-only"]) else {
        return;
    };
    let e = server
        .client()
        .update("INSERT DATA { GRAPH <http://ex/g> { <http://ex/a> <http://ex/p> <http://ex/b> } }")
        .err()
        .unwrap();
    assert!(matches!(e, Error::Status { status: 400..=599, .. }), "{e:?}");
}

#[test]
fn virtuosos_digest_endpoint_takes_the_right_password_and_refuses_a_wrong_one() {
    let Some(server) = Server::start(Kind::Virtuoso, &[]) else {
        return;
    };
    let good = Client::new(server.auth_endpoint(&server.url("password"))).unwrap();
    for i in 0..3 {
        // The later requests reuse the challenge (nonce count 2, 3).
        good.update(&format!("INSERT DATA {{ GRAPH <{G}> {{ <http://ex/auth> <http://ex/n> {i} }} }}")).unwrap();
    }
    let n = good
        .select(&format!("SELECT ?n WHERE {{ GRAPH <{G}> {{ <http://ex/auth> <http://ex/n> ?n }} }}"))
        .unwrap()
        .count();
    assert_eq!(n, 3);
    let bad = Client::new(server.auth_endpoint("not the password")).unwrap();
    let e = bad.ask("ASK {}").err().unwrap();
    assert!(
        matches!(&e, Error::Status { status: 401, endpoint, .. } if *endpoint == server.url("auth_query")),
        "{e:?}"
    );
}

/// HTTP basic authentication end to end: Oxigraph server behind nginx's `auth_basic` (as
/// `scripts/sparql-servers.sh` starts it): the client answers the basic challenge for a query,
/// an update and the Graph Store with the right password, and a wrong one is refused with the
/// 401 naming the endpoint.
#[test]
fn oxigraph_behind_basic_authentication_takes_the_right_password_and_refuses_a_wrong_one() {
    let Some(server) = Server::start(Kind::Oxigraph, &[]) else {
        return;
    };
    let good = Client::new(server.auth_endpoint(&server.url("password"))).unwrap();
    for i in 0..3 {
        // The later requests send the credentials at once (the challenge is remembered).
        good.update(&format!("INSERT DATA {{ GRAPH <{G}> {{ <http://ex/basic> <http://ex/n> {i} }} }}")).unwrap();
    }
    let n = good
        .select(&format!("SELECT ?n WHERE {{ GRAPH <{G}> {{ <http://ex/basic> <http://ex/n> ?n }} }}"))
        .unwrap()
        .count();
    assert_eq!(n, 3);
    let graph = GraphTarget::Named(iri(G));
    assert_eq!(good.get_graph(&graph).unwrap().count(), 3);
    let bad = Client::new(server.auth_endpoint("not the password")).unwrap();
    let e = bad.ask("ASK {}").err().unwrap();
    assert!(
        matches!(&e, Error::Status { status: 401, endpoint, .. } if *endpoint == server.url("auth_query")),
        "{e:?}"
    );
    // Without credentials the front refuses too: the server is not reachable around it.
    let none = Client::new(Endpoint::new(server.url("auth_query"))).unwrap();
    assert!(matches!(none.ask("ASK {}"), Err(Error::Status { status: 401, .. })));
}

#[test]
fn a_query_in_a_graph_sees_that_graph_as_its_default_graph() {
    for server in both() {
        let c = server.client();
        c.update(&format!(
            "CLEAR SILENT GRAPH <{G}> ; CLEAR SILENT GRAPH <{G}2> ;
             INSERT DATA {{ GRAPH <{G}> {{ <http://ex/in> <http://ex/p> 1 }} GRAPH <{G}2> {{ <http://ex/out> <http://ex/p> 2 }} }}"
        ))
        .unwrap();
        let Answer::Solutions(s) = c.results_in("SELECT ?s WHERE { ?s <http://ex/p> ?o }", &iri(G)).unwrap() else {
            panic!("{:?}: not solutions", server.kind)
        };
        let subjects: Vec<Term> = s.map(|r| r.unwrap().get("s").cloned().unwrap()).collect();
        assert_eq!(subjects, [Term::from(iri("http://ex/in"))], "{:?}", server.kind);
    }
}
