/*  Runs every plunit suite of prolog/tests, counts what ran, and prints a last line
    "N passed, M failed". Started by prolog/run_tests.sh.

    plunit (9.0) skips a suite whose set-up fails or throws, and a test whose own set-up or
    condition fails, without counting either: it only prints a message. This runner does not
    rely on plunit's summary for that. Before anything runs it checks that every suite named in
    server_unit/1, memory_unit/2 and not_on_server/3 exists and that every loaded suite is
    named in one of the first two. Then it runs one suite at a time and, for each, compares the
    tests defined (minus those left out by name, with the reason, and those plunit's own
    blocked/1 option blocks) with the tests that ran: a test that passed counts as passed; one
    that failed, failed an assertion or gave different answers under occurs check (sto) as
    failed; one that did not run counts as failed too, unless prereq.pl recorded it as skipped
    (outside CI, a missing prerequisite; anywhere, a test that does not apply to this build).
    Every error message printed while a suite runs that is not the report of a failed test
    counted above (a set-up that threw, an uncaught error) is one more failure, and so is an
    exception out of a suite. It prints one line per suite with its counts.

    Environment:
      HOWMODELS_TEST_BACKEND=oxigraph|virtuoso   the server units on a fresh graph of that server
      HOWMODELS_TEST_UNITS=u1,u2                 only these suites (each must exist)
      HOWMODELS_TEST_EXTRA=f1.pl:f2.pl           test files loaded too (the runner's self-test,
                                                 prolog/tests/runner_selftest/)
*/
:- module(run_all, [main/0]).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).

:- prolog_load_context(directory, Dir),
   asserta(user:file_search_path(hm_tests, Dir)).

:- use_module(hm_tests('../how_models')).
:- use_module(hm_tests(prereq)).
:- use_module(hm_tests(sparql_servers)).

%   The units that also run on a SPARQL server (HOWMODELS_TEST_BACKEND=oxigraph|virtuoso): they
%   open their knowledge bases with sparql_servers:test_kb_open/1,2 (or test_kb_options/1), on
%   a fresh graph of that server, started by the tests.
:- multifile server_unit/1, memory_unit/2, not_on_server/3.
:- dynamic server_unit/1, memory_unit/2, not_on_server/3.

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
server_unit(mocap_directory).
server_unit(panics).
server_unit(stress).
server_unit(big_terms).
server_unit(knowrob_namespaces).
server_unit(predictions).
server_unit(knowrob_client).
server_unit(answers).
server_unit(handle_forms).
server_unit(sparql_update).
server_unit(error_terms).
server_unit(paths).
server_unit(paths_on_handles).

%   Tests of server_unit/1 left out on one server, and why: what that server does differently
%   and the knowledge base cannot undo (the unit's other tests run there).
not_on_server(names:hostile_names, virtuoso,
              "Virtuoso 7 cuts an IRI to 1879 characters (a name of 100,000 is kept shorter, silently)").
not_on_server(names:accepted_names_are_their_subjects, virtuoso,
              "Virtuoso 7 cuts an IRI to 1879 characters (a name of 100,000 is kept shorter, silently)").
not_on_server(errors:integers_within_64_bits_round_trip, virtuoso,
              "Virtuoso 7 answers the 19-digit xsd:integer 2^63-1 as an xsd:decimal").
not_on_server(answers:sparql_a_row_without_variables, virtuoso,
              "Virtuoso answers SELECT * of no variables with a column of its own (1^^xsd:integer)").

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
memory_unit(sparql_reader,     "starts both servers itself, in the memory run").
memory_unit(sparql_faults,     "starts, stops and restarts both servers itself, in the memory run").
memory_unit(sparql_cut_learn,  "starts both servers itself, in the memory run").
memory_unit(handles_of_every_backend, "a memory, a RocksDB and both servers' handles in one process; starts the servers itself, in the memory run").
memory_unit(knowrob2_relations, "the KnowRob 2 reasoner's store: a mirror of rdf_db in the embedded store").
memory_unit(knowrob2_simulator, "knowrob-terminal, its reasoner's store embedded in KnowRob's process").
memory_unit(knowrob2_mocap,     "knowrob-terminal, its reasoner's store embedded in KnowRob's process").
memory_unit(soma,               "a SOMA/DUL-described training set against the paper's vocabulary, the learner's reading of it; the backends run the paper's units").
memory_unit(knowrob2_soma,       "knowrob-terminal, its reasoner's store embedded in KnowRob's process").
memory_unit(knowrob2_backends,  "KnowRob 2's own backends (rdf_db, Redland) loading files, no knowledge base").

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
                hm_tests(test_mocap_dir),
                hm_tests(test_reliability),
                hm_tests(test_knowrob_ns),
                hm_tests(test_knowrob),
                hm_tests(test_knowrob2),
                hm_tests(test_soma),
                hm_tests(test_pack),
                hm_tests(test_sparql),
                hm_tests(test_handle_forms),
                hm_tests(test_sparql_update),
                hm_tests(test_error_terms),
                hm_tests(test_paths)
              ], [if(not_loaded)]).

:- (   getenv('HOWMODELS_TEST_EXTRA', Extra), Extra \== ''
   ->  atomic_list_concat(Files, ':', Extra),
       forall(member(F, Files), load_files(user:F, [if(not_loaded)]))
   ;   true
   ).

                 /*******************************
                 *        WHAT IS DEFINED       *
                 *******************************/

backend(Kind) :-
    (   getenv('HOWMODELS_TEST_BACKEND', B), B \== memory, B \== ''
    ->  atom_string(Kind, B)
    ;   Kind = memory
    ).

unit_exists(U) :-
    plunit:current_unit(U, _, _, _).

%   Problems with the names the lists above give; [] when every one names a loaded suite, every
%   loaded suite is in one list, and HOWMODELS_TEST_UNITS names loaded suites.
name_problems(Problems) :-
    findall(P, name_problem(P), Problems).

name_problem(no_such_suite(server_unit, U)) :-
    server_unit(U), \+ unit_exists(U).
name_problem(no_such_suite(memory_unit, U)) :-
    memory_unit(U, _), \+ unit_exists(U).
name_problem(no_such_test(not_on_server, U:T)) :-
    not_on_server(U:T, _, _),
    \+ ( unit_exists(U), defined_test(U, T, _) ).
name_problem(in_both_lists(U)) :-
    server_unit(U), memory_unit(U, _).
name_problem(unclassified(U)) :-
    unit_exists(U), \+ server_unit(U), \+ memory_unit(U, _).
name_problem(no_such_suite('HOWMODELS_TEST_UNITS', U)) :-
    selected_units(Us), member(U, Us), \+ unit_exists(U).

%   The tests unit U defines: Name and its plunit options (a test with forall/1 is one name).
defined_test(U, Name, Options) :-
    plunit:current_unit(U, Module, _, _),
    Module:'unit test'(Name, _Line, Options, _Body).

member_of(List, X) :-
    memberchk(X, List).

selected_units(Us) :-
    getenv('HOWMODELS_TEST_UNITS', S), S \== '',
    !,
    atomic_list_concat(Us, ',', S).

%   The suites of this run, in order, as Unit-LeftOut: the tests of Unit that are left out by
%   name on this backend, as Test-Why.
run_plan(Plan) :-
    backend(Kind),
    (   Kind == memory
    ->  findall(U, unit_exists(U), Us0)
    ;   findall(U, server_unit(U), Us0)
    ),
    (   selected_units(Sel) -> include(member_of(Sel), Us0, Us) ; Us = Us0 ),
    findall(U-LeftOut,
            ( member(U, Us),
              findall(T-Why, not_on_server(U:T, Kind, Why), LeftOut) ),
            Plan).

                 /*******************************
                 *          RUNNING ONE         *
                 *******************************/

:- dynamic error_message/2.             % Unit, Message

%   Error messages while a suite runs, but the reports of failed tests (counted as such).
:- multifile user:message_hook/3.
user:message_hook(Term, error, _Lines) :-
    nb_current(hm_current_unit, Unit),
    Unit \== [],
    \+ counted_report(Term),
    assertz(error_message(Unit, Term)),
    fail.

counted_report(plunit(failed(_, _, _, _))).
counted_report(plunit(failed_assertion(_, _, _, _, _, _, _))).
counted_report(plunit(sto(_, _, _))).
counted_report(plunit(sto(_, _))).

%   run_unit(+Unit, +LeftOut, -Counts): runs the suite and counts it (see the header).
run_unit(Unit, LeftOut, counts(Unit, Defined, Passed, Failed, Skipped, Out, Problems)) :-
    findall(T, defined_test(Unit, T, _), Ts0),
    list_to_set(Ts0, AllTests),
    findall(T-blocked(Why), ( defined_test(Unit, T, O), memberchk(blocked(Why), O) ), Blocked),
    findall(T-left_out(Why), member(T-Why, LeftOut), LeftOut1),
    append(Blocked, LeftOut1, Out),
    pairs_keys(Out, OutNames),
    subtract(AllTests, OutNames, ToRun),
    length(ToRun, Defined),
    (   LeftOut == [] -> Spec = Unit ; Spec = Unit:ToRun ),
    retractall(error_message(Unit, _)),
    retractall(prereq:skipped(Unit, _, _)),
    nb_setval(hm_current_unit, Unit),
    (   ToRun == []
    ->  Raised = none
    ;   catch(( run_tests(Spec) -> Raised = none ; Raised = none ), E, Raised = raised(E))
    ),
    nb_setval(hm_current_unit, []),
    (   Raised = raised(Err) -> print_message(error, Err) ; true ),
    classify_tests(Unit, ToRun, Results),
    count_results(Results, Passed, Failed0, Skipped, NotRun),
    findall(M, error_message(Unit, M), Errors),
    length(Errors, NErrors),
    (   Raised = raised(_) -> NRaised = 1 ; NRaised = 0 ),
    Failed is Failed0 + NErrors + NRaised,
    findall(P, ( member(T, NotRun), P = did_not_run(T) ), P1),
    findall(error_message(M), member(M, Errors), P2),
    (   Raised = raised(E2) -> P3 = [raised(E2)] ; P3 = [] ),
    findall(failed(T), member(T-failed, Results), P4),
    append([P4, P1, P2, P3], Problems).

%   Each test of ToRun as Name-passed / failed / skipped / not_run, from what plunit recorded
%   (passed/5, failed/4, failed_assertion/7, sto/4) and what prereq.pl recorded as skipped.
classify_tests(Unit, ToRun, Results) :-
    maplist(classify_test(Unit), ToRun, Results).

classify_test(Unit, T, T-R) :-
    (   ran_as(Unit, T, failed)
    ->  R = failed
    ;   ran_as(Unit, T, passed)
    ->  R = passed
    ;   ( prereq:skipped(Unit, T, _) ; prereq:skipped(Unit, '*', _) )
    ->  R = skipped
    ;   R = not_run
    ).

ran_as(Unit, T, failed) :-
    (   plunit:failed(Unit, N, _, _)
    ;   plunit:failed_assertion(Unit, N, _, _, _, _, _)
    ;   plunit:sto(Unit, N, _, _)
    ),
    test_name(N, T),
    !.
ran_as(Unit, T, passed) :-
    plunit:passed(Unit, N, _, _, _),
    test_name(N, T),
    !.

test_name(@(T, _), T) :- !.
test_name(T, T).

count_results(Results, Passed, Failed, Skipped, NotRun) :-
    aggregate_all(count, member(_-passed, Results), Passed),
    aggregate_all(count, member(_-skipped, Results), Skipped),
    findall(T, member(T-not_run, Results), NotRun),
    aggregate_all(count, member(_-failed, Results), NFailed),
    length(NotRun, NNotRun),
    Failed is NFailed + NNotRun.

                 /*******************************
                 *            REPORT            *
                 *******************************/

report_unit(counts(Unit, Defined, Passed, Failed, Skipped, Out, Problems)) :-
    length(Out, NOut),
    format("suite ~w: ~d defined, ~d passed, ~d failed, ~d skipped, ~d left out~n",
           [Unit, Defined, Passed, Failed, Skipped, NOut]),
    forall(member(T-Why, Out), format("  left out: ~w:~w: ~w~n", [Unit, T, Why])),
    forall(member(P, Problems), report_problem(Unit, P)).

report_problem(Unit, failed(T)) :-
    format("  FAILED: ~w:~w~n", [Unit, T]).
report_problem(Unit, did_not_run(T)) :-
    format("  FAILED: ~w:~w did not run (its set-up or condition failed or threw; see above)~n", [Unit, T]).
report_problem(Unit, error_message(M)) :-
    message_to_codes(M, Text),
    format("  FAILED: ~w: an error was printed: ~s~n", [Unit, Text]).
report_problem(Unit, raised(E)) :-
    message_to_codes(E, Text),
    format("  FAILED: ~w: the suite raised: ~s~n", [Unit, Text]).

%   The text print_message/2 would print for M, on one line.
message_to_codes(M, Text) :-
    (   catch(( '$messages':translate_message(M, Lines, []),
                with_output_to(codes(Text0), print_message_lines(current_output, '', Lines)) ),
              _, fail)
    ->  maplist([C0, C]>>(C0 == 0'\n -> C = 0'\s ; C = C0), Text0, Text)
    ;   format(codes(Text), "~q", [M])
    ).

                 /*******************************
                 *             MAIN             *
                 *******************************/

halt_failed(E) :-
    format("run_all.pl: the test server could not be started: ~q~n", [E]),
    format("0 passed, 1 failed~n"),
    halt(1).

main :-
    \+ catch(how_models:kb_size(_), _, fail),
    !,
    format("the foreign library could not be loaded (see the errors above)~n"),
    format("0 passed, 1 failed~n"),
    halt(1).
main :-
    name_problems(Problems),
    Problems \== [],
    !,
    format("run_all.pl: the suite lists do not match the loaded suites; nothing was run:~n"),
    forall(member(P, Problems), format("  ~q~n", [P])),
    length(Problems, N),
    format("0 passed, ~d failed~n", [N]),
    halt(1).
main :-
    backend(Kind),
    run_plan([]),
    selected_units(_),
    !,
    format("none of the suites of HOWMODELS_TEST_UNITS runs on the ~w backend~n", [Kind]),
    format("0 passed, 0 failed~n"),
    halt(0).
main :-
    % A server backend that cannot be started: outside CI every suite of the run is a logged
    % skip (sparql_servers:sparql_server/2 logs it); in CI it raised above, a failure.
    backend(Kind),
    Kind \== memory,
    \+ catch(sparql_servers:sparql_server(Kind, _), E, (print_message(error, E), halt_failed(E))),
    !,
    run_plan(Plan),
    aggregate_all(count, ( member(U-_, Plan), defined_test(U, _, _) ), N),
    format("the ~w server is not available: the ~d tests of its suites are skipped~n", [Kind, N]),
    format("skipped: ~d (see the SKIP lines)~n", [N]),
    format("0 passed, 0 failed~n"),
    halt(0).
main :-
    backend(Kind),
    run_plan(Plan),
    pairs_keys(Plan, Units),
    format("plunit suites on the ~w backend: ~w~n", [Kind, Units]),
    (   Kind \== memory
    ->  forall(memory_unit(U, Why), format("  memory only: ~w: ~s~n", [U, Why]))
    ;   true
    ),
    findall(C, ( member(U-LeftOut, Plan), run_unit(U, LeftOut, C) ), Counts),
    format("~n== plunit: per suite (~w) ==~n", [Kind]),
    maplist(report_unit, Counts),
    aggregate_all(sum(P), member(counts(_, _, P, _, _, _, _), Counts), Passed),
    aggregate_all(sum(F), member(counts(_, _, _, F, _, _, _), Counts), Failed0),
    aggregate_all(sum(S), member(counts(_, _, _, _, S, _, _), Counts), Skipped),
    (   Passed + Failed0 + Skipped =:= 0
    ->  format("no tests ran~n"), Failed = 1
    ;   Failed = Failed0
    ),
    format("skipped: ~d (see the SKIP lines)~n", [Skipped]),
    format("~d passed, ~d failed~n", [Passed, Failed]),
    (   Failed =:= 0 -> halt(0) ; halt(1) ).
