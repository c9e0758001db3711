//! What oxigraph's in-memory store costs on its own, without this project's code: the floor
//! under the howmodels column of `make bench-kb` (bench/kb/bench.pl), on the same triples.
//!
//! ```text
//! cargo run --release -p howmodels-kb --example oxigraph_floor -- [--tsv] [N ...]   (default 50000 500000)
//! cargo run --release -p howmodels-kb --example oxigraph_floor -- [--tsv] --load FILE.nt
//! ```
//!
//! For each N: N/5 subjects with five triples each (a type, 2,000 of them knowrob:Reaching; an
//! object property; a label; an integer; another object property), inserted one at a time into
//! `oxigraph::store::Store::new()` (the embedded in-memory store of `kb_open([])`), then the
//! reads of the benchmark's rows straight from `Store::quads_for_pattern`, each decoded into an
//! owned quad (the only form oxigraph's public API gives). "First answer + read-ahead" decodes
//! the second answer too, which `owl_has/3` needs to leave no choice point after the last one.
//! "100 x first answer of (?, rdf:type, knowrob:Reaching)" reads ahead too. The load row writes
//! the same triples as N-Triples to a temporary file and times `Store::load_from_reader` of it
//! into a new store (after the first store is dropped). `--load FILE` only loads FILE into a new
//! store, in a process of its own: its resident set growth is the memory a load costs (in the
//! first mode the allocator reuses what the dropped store held). `--load-kb FILE` loads it
//! through the knowledge base's `Kb::load` instead (what `kb_load/1` calls, without Prolog).
//! Times are the best of five runs (wall clock of one thread; a load: one run); memory is the
//! growth of the process's resident set while inserting (or loading).
//!
//! With `--tsv` each figure is a line `name<TAB>value` (seconds, microseconds or bytes, as the
//! name says), the form `make bench-kb` hands to bench/kb/bench.pl for its floor column.

use std::hint::black_box;
use std::time::Instant;

use std::io::{BufReader, BufWriter, Write};
use std::path::Path;

use oxigraph::io::RdfFormat;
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
    let once_type = best(|| {
        for _ in 0..100 {
            let mut it = store.quads_for_pattern(None, Some(ty), Some(reaching.into()), g);
            black_box(it.next());
            black_box(it.next());
        }
    });
    let nt = std::env::temp_dir().join(format!("oxigraph_floor_{}_{n}.nt", std::process::id()));
    write_ntriples(&store, &nt);
    drop(store);
    let (load, _) = load_file(&nt);
    std::fs::remove_file(&nt).ok();
    let rows = [
        ("insert_s", insert, "{n} inserts, one at a time", "s"),
        ("bound_s", bound, "5,000 lookups with the subject bound, first answer + read-ahead", "s"),
        ("first_us", first * 1e6, "first answer of (?, ?, ?), per call", "us"),
        ("ahead_us", ahead * 1e6, "first answer + read-ahead of (?, ?, ?), per call", "us"),
        ("once_type_s", once_type, "100 x first answer + read-ahead of (?, rdf:type, knowrob:Reaching)", "s"),
        ("all_s", all, "10 x all 2,000 answers of (?, rdf:type, knowrob:Reaching)", "s"),
        ("load_s", load, "load {n} N-Triples (`Store::load_from_reader`)", "s"),
        ("insert_bytes", bytes, "memory per triple (resident set growth while inserting)", "bytes"),
    ];
    print_rows(&format!("oxigraph's in-memory store alone, {n} triples"), n, &rows);
}

/// The store's triples as N-Triples in `path`.
fn write_ntriples(store: &Store, path: &Path) {
    let mut w = BufWriter::new(std::fs::File::create(path).expect("a temporary file"));
    for q in store.quads_for_pattern(None, None, None, None) {
        let q = q.expect("an in-memory read");
        writeln!(w, "{} {} {} .", q.subject, q.predicate, q.object).expect("a temporary file");
    }
    w.flush().expect("a temporary file");
}

/// Loads `path` (N-Triples) into a new store: the time it took and the resident set growth
/// per triple.
fn load_file(path: &Path) -> (f64, f64) {
    let store = Store::new().expect("an in-memory store");
    measured(|| {
        let file = std::fs::File::open(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        store.load_from_reader(RdfFormat::NTriples, BufReader::new(file)).expect("an N-Triples file");
        store.len().expect("an in-memory store")
    })
}

/// Runs `load` (which returns the number of triples it loaded): its wall time and the
/// resident set growth per triple.
fn measured(load: impl FnOnce() -> usize) -> (f64, f64) {
    let r0 = rss_kib();
    let t = Instant::now();
    let n = load().max(1);
    let secs = t.elapsed().as_secs_f64();
    (secs, (rss_kib().saturating_sub(r0) * 1024) as f64 / n as f64)
}

/// A Markdown table of the rows, or (with `--tsv`) `name<TAB>value` lines.
fn print_rows(title: &str, n: usize, rows: &[(&str, f64, &str, &str)]) {
    if std::env::args().any(|a| a == "--tsv") {
        for (name, v, _, _) in rows {
            println!("{name}\t{v}");
        }
        return;
    }
    println!("\n## {title}\n");
    println!("| operation | oxigraph's Store |\n|---|---:|");
    for (_, v, what, unit) in rows {
        let what = what.replace("{n}", &n.to_string());
        match *unit {
            "s" => println!("| {what} | {:.3} ms |", v * 1e3),
            "us" => println!("| {what} | {v:.2} us |"),
            _ => println!("| {what} | {v:.0} bytes |"),
        }
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if let Some(i) = args.iter().position(|a| a == "--load") {
        let path = Path::new(args.get(i + 1).expect("--load FILE"));
        let (secs, bytes) = load_file(path);
        let rows = [
            ("load_s", secs, "load of the file (`Store::load_from_reader`)", "s"),
            ("load_bytes", bytes, "memory per triple (resident set growth while loading)", "bytes"),
        ];
        print_rows(&format!("oxigraph's in-memory store alone, {}", path.display()), 0, &rows);
        return;
    }
    if let Some(i) = args.iter().position(|a| a == "--load-kb") {
        // The same load through the knowledge base (`Kb::load`, what `kb_load/1` calls), to
        // tell the store's part of a load's cost from the Prolog layer's.
        let path = Path::new(args.get(i + 1).expect("--load-kb FILE"));
        let kb = howmodels_kb::Kb::memory().expect("an in-memory knowledge base");
        let (secs, bytes) = measured(|| kb.load(path).unwrap_or_else(|e| panic!("{e}")));
        let rows = [
            ("kb_load_s", secs, "load of the file (`Kb::load`)", "s"),
            ("kb_load_bytes", bytes, "memory per triple (resident set growth while loading)", "bytes"),
        ];
        print_rows(&format!("the knowledge base (Kb::load), {}", path.display()), 0, &rows);
        return;
    }
    let sizes: Vec<usize> = args.iter().filter_map(|a| a.parse().ok()).collect();
    let sizes = if sizes.is_empty() { vec![50_000, 500_000] } else { sizes };
    for n in sizes {
        run(n.max(5));
    }
}
