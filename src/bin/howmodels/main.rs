//! The `howmodels` command line: thin over the library.

fn main() {}
