name(howmodels).
version('0.1.0').
title('How-models of human reaching movements: trajectory clusters and action models in an RDF knowledge base').
keywords([knowrob, robotics, trajectories, clustering, owl, rdf, oxigraph, rust]).
author('howmodels contributors', 'howmodels@howmodels.org').
maintainer('howmodels contributors', 'howmodels@howmodels.org').
packager('howmodels contributors', 'howmodels@howmodels.org').
home('https://howmodels.org').
download('https://howmodels.org/download/howmodels-*.tgz').
% The foreign library is Rust: pack_install/1 runs the Makefile at the pack root, which calls
% `cargo build --release --features prolog` and copies the library to lib/<arch>/howmodels.so,
% where prolog/how_models.pl finds it as foreign(howmodels). Needs cargo and libclang.
