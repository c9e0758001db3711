/*  Runs every plunit suite of prolog/tests and prints a last line "N passed, M failed".
    Started by prolog/run_tests.sh.
*/
:- use_module(library(plunit)).


:- prolog_load_context(directory, Dir),
   asserta(user:file_search_path(hm_tests, Dir)).

:- use_module(hm_tests('../how_models')).
:- load_files([ hm_tests(test_names),
                hm_tests(test_paper),
                hm_tests(test_files),
                hm_tests(test_errors),
                hm_tests(test_concurrency),
                hm_tests(test_persistence)
              ], [if(not_loaded)]).

main :-
    (   how_models:kb_feature(rocksdb)
    ->  true
    ;   format("NOTE: the library was built without the cargo feature rocksdb: the persistence tests are skipped~n")
    ),
    catch(run_tests, E, (print_message(error, E))),
    (   catch(plunit:test_summary(_, S), _, fail)   % results of the run above
    ->  Passed = S.passed,
        Failed is S.failed + S.failed_assertions + S.sto
    ;   Passed = 0, Failed = 1
    ),
    format("~d passed, ~d failed~n", [Passed, Failed]),
    (   Failed =:= 0 -> halt(0) ; halt(1) ).
