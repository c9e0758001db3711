/*  Runs every plunit suite of prolog/tests and prints a last line "N passed, M failed".
    Started by prolog/run_tests.sh.
*/
:- use_module(library(plunit)).


:- prolog_load_context(directory, Dir),
   asserta(user:file_search_path(hm_tests, Dir)).

:- use_module(hm_tests('../how_models')).
:- use_module(hm_tests(prereq)).
:- load_files([ hm_tests(test_names),
                hm_tests(test_paper),
                hm_tests(test_files),
                hm_tests(test_errors),
                hm_tests(test_concurrency),
                hm_tests(test_streaming),
                hm_tests(test_answers),
                hm_tests(test_handles),
                hm_tests(test_persistence),
                hm_tests(test_bad_inputs),
                hm_tests(test_mocap),
                hm_tests(test_reliability),
                hm_tests(test_knowrob_ns),
                hm_tests(test_knowrob),
                hm_tests(test_pack),
                hm_tests(test_sparql)
              ], [if(not_loaded)]).

%   The units that also run on a SPARQL server (HOWMODELS_TEST_BACKEND=oxigraph|virtuoso): they
%   open their knowledge bases with sparql_servers:test_kb_open/1,2 (or test_kb_options/1), on
%   a fresh graph of that server, started by the tests.
server_unit(names).
server_unit(paper_listing).
server_unit(paper_listing_lines).
server_unit(files).
server_unit(errors).
server_unit(concurrency).
server_unit(assert_all).
server_unit(handles).
server_unit(bad_input_files).
server_unit(bad_terms).
server_unit(mocap).
server_unit(panics).
server_unit(stress).
server_unit(big_terms).
server_unit(knowrob_namespaces).
server_unit(predictions).
server_unit(knowrob_client).
server_unit(answers).

%   Tests of server_unit/1 left out on one server, and why: what that server does differently
%   and the knowledge base cannot undo (the unit's other tests run there).
not_on_server(names:hostile_names, virtuoso,
              "Virtuoso 7 cuts an IRI to 1879 characters (a name of 100,000 is kept shorter, silently)").
not_on_server(errors:integers_within_64_bits_round_trip, virtuoso,
              "Virtuoso 7 answers the 19-digit xsd:integer 2^63-1 as an xsd:decimal").
not_on_server(answers:sparql_a_row_without_variables, virtuoso,
              "Virtuoso answers SELECT * of no variables with a column of its own (1^^xsd:integer)").

%   What runs on server Kind: each server unit, whole or as Unit:Tests, its tests but those
%   not_on_server/3 names (in one run of the unit: its setup and cleanup once).
server_spec(Kind, Spec) :-
    server_unit(U),
    (   \+ not_on_server(U:_, Kind, _)
    ->  Spec = U
    ;   findall(T, ( plunit:current_test(U, T, _, _, _), \+ not_on_server(U:T, Kind, _) ), Ts0),
        list_to_set(Ts0, Ts),
        Spec = U:Ts
    ).

%   The units that run on the embedded store only, and why.
memory_unit(persistence,       "RocksDB directories of the embedded store, killed and reopened").
memory_unit(pack,              "installs the pack and runs the listing in a fresh swipl, embedded").
memory_unit(resources,         "resident memory of the process and the compaction of the in-memory store").
memory_unit(streaming,         "decoding of the embedded store's cursors over a million triples (kb_statistics/1)").
memory_unit(answer_atoms,      "40,000 distinct IRIs through the atom cache of the foreign library, the same for every backend").
memory_unit(streaming_writers, "snapshots and compactions of the embedded store while a reader iterates").
memory_unit(knowrob_alignment, "rdf_db only: the alignment file against the two ontologies, no knowledge base").
memory_unit(sparql_listing,    "starts both servers itself, in the memory run").
memory_unit(sparql_two_writers, "starts both servers itself, in the memory run").
memory_unit(sparql_faults,     "starts, stops and restarts both servers itself, in the memory run").
memory_unit(sparql_cut_learn,  "starts both servers itself, in the memory run").

%   Every loaded unit is one or the other: a new suite is not left out of the server runs
%   unseen.
unclassified(Units) :-
    findall(U, ( plunit:current_unit(U, _, _, _),
                 \+ server_unit(U), \+ memory_unit(U, _) ), Units).

%   Every suite; with HOWMODELS_TEST_BACKEND=oxigraph|virtuoso the server units.
run_suites :-
    unclassified(Unclassified),
    (   Unclassified == []
    ->  true
    ;   format("run_all.pl: units neither in server_unit/1 nor in memory_unit/2: ~w~n", [Unclassified]),
        fail
    ),
    (   getenv('HOWMODELS_TEST_BACKEND', B), B \== memory, B \== ''
    ->  atom_string(Kind, B),
        findall(U, server_unit(U), Units),
        format("plunit units on the ~w server: ~w~n", [B, Units]),
        forall(not_on_server(T, Kind, Why), format("  not on ~w: ~w: ~s~n", [Kind, T, Why])),
        forall(memory_unit(U, Why), format("  memory only: ~w: ~s~n", [U, Why])),
        findall(S, server_spec(Kind, S), Specs),
        run_tests(Specs)
    ;   run_tests
    ).

main :-
    \+ catch(how_models:kb_size(_), _, fail),
    !,
    format("the foreign library could not be loaded (see the errors above)~n"),
    format("0 passed, 1 failed~n"),
    halt(1).
main :-
    % Without RocksDB the persistence unit cannot run: a failure in CI, a listed skip elsewhere.
    What = "test_persistence: the library was built without the cargo feature rocksdb",
    (   how_models:kb_feature(rocksdb)
    ->  NoStore = 0
    ;   in_ci
    ->  format("CI: a prerequisite is missing: ~w (counted as a failure)~n", [What]),
        NoStore = 1
    ;   \+ missing_prerequisite(What),                % prints and logs SKIP
        NoStore = 0
    ),
    (   catch(run_suites, E, (print_message(error, E))) -> true ; true ),   % fails when a test failed
    (   catch(plunit:test_summary(_, S), _, fail)   % results of the run above
    ->  Passed = S.passed,
        Failed is S.failed + S.failed_assertions + S.sto + NoStore
    ;   Passed = 0, Failed = 1
    ),
    (   Passed + Failed =:= 0
    ->  format("no tests ran~n"), Failed1 = 1
    ;   Failed1 = Failed
    ),
    format("~d passed, ~d failed~n", [Passed, Failed1]),
    (   Failed1 =:= 0 -> halt(0) ; halt(1) ).
