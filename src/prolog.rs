//! The SWI-Prolog foreign library (feature `prolog`): thin predicates over [`howmodels_kb`].
//!
//! Loaded by `prolog/how_models.pl` (which documents the public API); the predicates here are
//! named `hm_*` and are wrapped there. Every predicate reads its arguments into plain data
//! ([`term::Pl`]), calls the knowledge base, and builds its answer; every error becomes a Prolog
//! exception as SWI-Prolog's own predicates raise it (`fail.rs` lists them).
//!
//! In layers, none importing a file above it (`scripts/check_import_cycles.py`):
//! - `term.rs`: Prolog terms as data, RDF terms as Prolog terms; `atoms.rs`: the answers'
//!   unifications through the C interface;
//! - `fail.rs`: why a predicate failed and the exception it raises;
//! - `args.rs`: arguments read into the knowledge base's types, names resolved with the
//!   knowledge base's own names;
//! - `handle.rs`: knowledge-base handles, the default one among them;
//! - `open.rs`: `kb_open/1,2` (the options read once), `kb_close/0,1`;
//! - `preds.rs`, `stream.rs` (the nondeterministic ones), `mocap.rs`, `path.rs`: the
//!   predicates.
//!
//! SWI-Prolog calls `install_howmodels` (or `install_libhowmodels` / `install`, by file name)
//! when it loads the library.

mod args;
mod atoms;
mod fail;
mod handle;
mod mocap;
mod open;
mod path;
mod preds;
mod stream;
pub mod term;

#[no_mangle]
/// Entry point SWI-Prolog calls for `howmodels.so`.
pub extern "C" fn install_howmodels() {
    register();
}

#[no_mangle]
/// Entry point SWI-Prolog calls for `libhowmodels.so`.
pub extern "C" fn install_libhowmodels() {
    register();
}

#[no_mangle]
/// Generic entry point.
pub extern "C" fn install() {
    register();
}

fn register() {
    preds::register_all();
    stream::register_all();
    open::register_all();
    mocap::register();
    path::register();
}
