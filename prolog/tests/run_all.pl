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

%   Every suite; with HOWMODELS_TEST_BACKEND=oxigraph|virtuoso only those that open their
%   knowledge base with sparql_servers:test_kb_open/1 (they run on a fresh graph of that
%   server, started by the tests).
run_suites :-
    (   getenv('HOWMODELS_TEST_BACKEND', B), B \== memory, B \== ''
    ->  format("plunit suites on the ~w server: test_paper~n", [B]),
        run_tests([paper_listing, paper_listing_lines])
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
