:- module(backends,
          [ handle_backend/1,           % -Backend
            backend_options/3,          % +Backend, -Options, -Cleanup
            listing_on/1                % +KB
          ]).
:- use_module(library(lists)).
:- use_module('../how_models').
:- use_module(sparql_servers).
:- use_module(prereq).

/** <module> The backends a suite runs its handles on

handle_backend/1 enumerates the backends of the handles a suite opens: `memory` and `rocksdb`
in the memory run, the server of a server run (`HOWMODELS_TEST_BACKEND=oxigraph|virtuoso`,
sparql_servers.pl). backend_options/3 gives the kb_open/2 options of a backend.
*/

%!  handle_backend(-Backend) is nondet.
handle_backend(B) :-
    test_backend(Kind),
    (   Kind == memory
    ->  member(B, [memory, rocksdb])
    ;   B = Kind
    ).

%!  backend_options(+Backend, -Options, -Cleanup) is semidet.
%
%   kb_open/2 options on Backend (`memory`, `rocksdb`, `oxigraph`, `virtuoso`); Cleanup is the
%   goal that removes what they made. Without RocksDB in this build, or a server that cannot be
%   started: missing_prerequisite/1 (a failure in CI, a logged skip elsewhere).
backend_options(memory, [memory], true).
backend_options(rocksdb, [directory(D)], delete_directory_and_contents(D)) :-
    (   kb_feature(rocksdb)
    ->  tmp_file(kb_handle, D)
    ;   missing_prerequisite("a RocksDB handle: the library was built without the cargo feature rocksdb")
    ).
backend_options(Kind, Options, true) :-
    memberchk(Kind, [oxigraph, virtuoso]),
    server_options(Kind, Options).

%!  listing_on(+KB) is det.
%
%   The paper's listing (section V) on handle KB.
listing_on(KB) :-
    owl_assert(KB, reachTrajModel, type, 'ActionModel'),
    owl_assert(KB, reachTrajModel, forAction, reachTraj),
    owl_assert(KB, reachTraj, type, 'Restriction'),
    owl_assert(KB, reachTraj, onProperty, type),
    owl_assert(KB, reachTraj, hasValue, 'Reaching'),
    owl_assert(KB, reachTrajModel, observable, objectActedOn),
    owl_assert(KB, reachTrajModel, observable, bodyPartsUsed),
    owl_assert(KB, reachTrajModel, predictable, 'trajectory-Mean').
