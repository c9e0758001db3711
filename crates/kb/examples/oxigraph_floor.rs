//! What oxigraph's in-memory store costs on its own, without this project's code: the floor
//! under the howmodels column of `make bench-kb` (bench/kb/bench.pl), on the same triples.
//!
//! ```text
//! cargo run --release -p howmodels-kb --example oxigraph_floor -- [N ...]   (default 50000 500000)
//! ```
//!
//! For each N: N/5 subjects with five triples each (a type, 2,000 of them knowrob:Reaching; an
//! object property; a label; an integer; another object property), inserted one at a time into
//! `oxigraph::store::Store::new()` (the embedded in-memory store of `kb_open([])`), then the
//! reads of the benchmark's rows straight from `Store::quads_for_pattern`, each decoded into an
//! owned quad (the only form oxigraph's public API gives). "First answer + read-ahead" decodes
//! the second answer too, which `owl_has/3` needs to leave no choice point after the last one.
//! Times are the best of five runs (wall clock of one thread); memory is the growth of the
//! process's resident set while inserting.

use std::hint::black_box;
use std::time::Instant;

use oxigraph::model::{GraphNameRef, Literal, NamedNode, NamedNodeRef, QuadRef, TermRef};
use oxigraph::store::Store;

const INST: &str = "http://howmodels.org/kb/instance#";
const RDF_TYPE: &str = "http://www.w3.org/1999/02/22-rdf-syntax-ns#type";
const REACHING: &str = "http://ias.cs.tum.edu/kb/knowrob.owl#Reaching";
const LABEL: &str = "http://www.w3.org/2000/01/rdf-schema#label";
const XSD_INTEGER: &str = "http://www.w3.org/2001/XMLSchema#integer";

fn iri(local: &str) -> NamedNode {
    NamedNode::new(format!("{INST}{local}")).expect("a valid IRI")
}

fn subject(k: usize) -> NamedNode {
    iri(&format!("e{k}"))
}

/// Resident set size of this process, in KiB.
fn rss_kib() -> u64 {
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    status
        .lines()
        .find_map(|l| l.strip_prefix("VmRSS:"))
        .and_then(|v| v.split_whitespace().next())
        .and_then(|v| v.parse().ok())
        .unwrap_or(0)
}

/// Best of five runs of `f`, in seconds.
fn best(mut f: impl FnMut()) -> f64 {
    (0..5)
        .map(|_| {
            let t = Instant::now();
            f();
            t.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min)
}

fn fill(store: &Store, m: usize) {
    let ty = NamedNodeRef::new_unchecked(RDF_TYPE);
    let label = NamedNodeRef::new_unchecked(LABEL);
    let integer = NamedNodeRef::new_unchecked(XSD_INTEGER);
    let (p1, p2, p3) = (iri("p1"), iri("p2"), iri("p3"));
    let g = GraphNameRef::DefaultGraph;
    for k in 0..m {
        let s = subject(k);
        let class = if k < 2000 { NamedNode::new_unchecked(REACHING) } else { iri(&format!("Class{}", k % 100)) };
        let next = subject((k + 1) % m);
        let text = Literal::new_simple_literal(format!("label {k}"));
        let number = Literal::new_typed_literal(k.to_string(), integer);
        let other = iri(&format!("o{}", k % 1000));
        for (p, o) in [
            (ty, TermRef::from(class.as_ref())),
            (p1.as_ref(), next.as_ref().into()),
            (label, text.as_ref().into()),
            (p2.as_ref(), number.as_ref().into()),
            (p3.as_ref(), other.as_ref().into()),
        ] {
            store.insert(QuadRef::new(s.as_ref(), p, o, g)).expect("an in-memory insert");
        }
    }
}

fn run(n: usize) {
    let m = n / 5;
    let store = Store::new().expect("an in-memory store");
    let r0 = rss_kib();
    let t = Instant::now();
    fill(&store, m);
    let insert = t.elapsed().as_secs_f64();
    let bytes = (rss_kib().saturating_sub(r0) * 1024) as f64 / n as f64;
    let g = Some(GraphNameRef::DefaultGraph);
    let ty = NamedNodeRef::new_unchecked(RDF_TYPE);
    let reaching = NamedNodeRef::new_unchecked(REACHING);
    let subjects: Vec<NamedNode> = (1..=5000).map(|i| subject((i * 7919) % m)).collect();

    let calls = 100_000;
    let first = best(|| {
        for _ in 0..calls {
            black_box(store.quads_for_pattern(None, None, None, g).next());
        }
    }) / calls as f64;
    let ahead = best(|| {
        for _ in 0..calls {
            let mut it = store.quads_for_pattern(None, None, None, g);
            black_box(it.next());
            black_box(it.next());
        }
    }) / calls as f64;
    let bound = best(|| {
        for s in &subjects {
            let mut it = store.quads_for_pattern(Some(s.as_ref().into()), None, None, g);
            black_box(it.next());
            black_box(it.next());
        }
    });
    let all = best(|| {
        for _ in 0..10 {
            let c = store.quads_for_pattern(None, Some(ty), Some(reaching.into()), g).count();
            assert_eq!(c, 2000);
        }
    });
    println!("\n## oxigraph's in-memory store alone, {n} triples\n");
    println!("| operation | oxigraph's Store |\n|---|---:|");
    println!("| {n} inserts, one at a time | {:.3} ms |", insert * 1e3);
    println!("| 5,000 lookups with the subject bound, first answer + read-ahead | {:.3} ms |", bound * 1e3);
    println!("| first answer of (?, ?, ?), per call | {:.2} us |", first * 1e6);
    println!("| first answer + read-ahead of (?, ?, ?), per call | {:.2} us |", ahead * 1e6);
    println!("| 10 x all 2,000 answers of (?, rdf:type, knowrob:Reaching) | {:.3} ms |", all * 1e3);
    println!("| memory per triple (resident set growth while inserting) | {bytes:.0} bytes |");
}

fn main() {
    let sizes: Vec<usize> = std::env::args().skip(1).filter_map(|a| a.parse().ok()).collect();
    let sizes = if sizes.is_empty() { vec![50_000, 500_000] } else { sizes };
    for n in sizes {
        run(n.max(5));
    }
}
