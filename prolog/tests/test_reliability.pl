:- module(test_reliability, []).
:- use_module(library(plunit)).
:- use_module(prereq).
:- use_module(library(thread)).
:- use_module(library(readutil)).
:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module('../how_models').
:- use_module(sparql_servers).
:- use_module(gen_segments).

/** <module> Faults and load: panics, many threads, many calls

  - a Rust panic inside a foreign predicate is a Prolog exception, 1000 times in a row, and the
    library keeps working (between panics and after them);
  - 8 threads x 500 operations assert, retract, query and trigger learning at once: no deadlock
    (the workers report to a message queue; a generous timeout turns a hang into a failure, not
    a stuck test run), no lost triple, exact counts at the end;
  - long lists (100,000 points) are read, deeply nested terms are refused with an error;
  - 100,000 foreign calls do not grow the resident memory by more than a leak of one small
    term or blob per call would, and 200,000 assert/retract pairs do not grow it by what the
    removed triples would hold (the in-memory store is compacted).
*/

:- begin_tests(panics, [setup(test_kb_open([])), cleanup(kb_close)]).

test(thousand_panics_in_a_row) :-
    owl_assert(before_panics, type, 'Cup'),
    forall(between(1, 1000, I),
           ( catch(how_models:'$hm_panic_quiet', E, true),
             assertion(subsumes_term(error(rust_error(panic(_)), _), E)),
             (   I mod 100 =:= 0                     % the library still answers in between
             ->  format(atom(X), 'after_panic_~w', [I]),
                 owl_assert(X, type, 'Cup'),
                 once(owl_has(X, type, _))
             ;   true
             ))),
    aggregate_all(count, owl_has(_, type, 'Cup'), N),
    N =:= 11,
    kb_size(N).

test(panics_in_threads) :-
    concurrent_forall(between(1, 200, _),
                      ( catch(how_models:'$hm_panic_quiet', E, true),
                        subsumes_term(error(rust_error(panic(_)), _), E)
                      ),
                      [threads(4)]),
    owl_assert(after_thread_panics, type, 'Cup'),
    owl_has(after_thread_panics, type, _).

:- end_tests(panics).

		 /*******************************
		 *          STRESS              *
		 *******************************/

threads(8).
ops(500).

%   Worker W, operation I: asserts mark(W, I) and reads it back; retracts it again when
%   I mod 5 =:= 0; every 50th operation reads all marks and the store size; every 250th selects
%   a trajectory and then relearns the model (even workers) or classifies a trajectory (odd
%   workers), while the others keep writing.
op(W, I) :-
    format(atom(X), 'stress_~w_~w', [W, I]),
    owl_assert(X, stressedBy, W),
    assertion(once(owl_has(X, stressedBy, _))),
    (   I mod 5 =:= 0
    ->  owl_retract(X, stressedBy, W),
        assertion(\+ owl_has(X, stressedBy, _))
    ;   true
    ),
    (   I mod 50 =:= 0
    ->  aggregate_all(count, owl_has(_, stressedBy, W), Mine),
        assertion(Mine =:= I - I // 5),
        kb_size(_)
    ;   true
    ),
    (   I mod 250 =:= 0
    ->  F is W mod 3,
        family_context(F, Ctx),
        select_trajectory(reachTrajModel, Ctx, _, _),
        (   W mod 2 =:= 0
        ->  action_model_learn(reachTrajModel)
        ;   family_points(F, Pts),
            classify_trajectory(reachTrajModel, Pts, _)
        )
    ;   true
    ).

worker(Q, W) :-
    ops(N),
    catch(( forall(between(1, N, I), op(W, I)), R = ok ), E, R = error(E)),
    thread_send_message(Q, done(W, R)).

collect(_, 0, []) :- !.
collect(Q, K, [W-R|Rs]) :-
    (   thread_get_message(Q, done(W, R), [timeout(600)])
    ->  K1 is K - 1,
        collect(Q, K1, Rs)
    ;   Rs = [], W = timeout, R = timeout
    ).

:- begin_tests(stress, [cleanup(kb_close)]).

test(threads_assert_query_learn) :-
    test_kb_open([]),
    tmp_file_stream(text, File, S), close(S),
    write_reaching_segments(File, 6),
    kb_load_segments(File),
    paper_listing,
    action_model_status(reachTrajModel, learned),
    threads(T), ops(N),
    message_queue_create(Q),
    findall(Id, (between(1, T, W), thread_create(worker(Q, W), Id, [])), Ids),
    collect(Q, T, Results),
    message_queue_destroy(Q),
    assertion(\+ memberchk(timeout-_, Results)),
    maplist([Id]>>thread_join(Id, _), Ids),
    forall(member(W-R, Results), assertion(R == ok)),
    % exact counts: each worker keeps the 4 of 5 marks it did not retract
    Kept is T * (N - N // 5),
    aggregate_all(count, owl_has(_, stressedBy, _), Marks),
    assertion(Marks =:= Kept),
    forall(between(1, T, W),
           ( aggregate_all(count, owl_has(_, stressedBy, W), MW),
             assertion(MW =:= N - N // 5))),
    kb_sparql("SELECT (COUNT(*) AS ?n) WHERE { ?s ?p ?o }", row(Size^^_)),
    kb_size(Size),
    select_trajectory(reachTrajModel, [objectActedOn='Cup'], _, _),
    action_model_status(reachTrajModel, learned).

:- end_tests(stress).

		 /*******************************
		 *          BIG TERMS           *
		 *******************************/

%   Terms are read into Rust without recursion on list tails, and compounds nested deeper than
%   1000 levels are refused: before, a 100,000-point list crashed the process (C stack).

nested(0, x) :- !.
nested(N, f(T)) :- N1 is N - 1, nested(N1, T).

long_trajectory(N, Pts) :-
    numlist(1, N, Is),
    maplist([I, [X, Y, 0.0]]>>(X is I / N, Y is sin(pi * I / N) * 0.4), Is, Pts).

:- begin_tests(big_terms, [cleanup(kb_close)]).

test(long_lists_are_read) :-
    test_kb_open([]),
    tmp_file_stream(text, File, S), close(S),
    write_reaching_segments(File, 6),
    kb_load_segments(File),
    paper_listing,
    long_trajectory(100000, Pts),
    classify_trajectory(reachTrajModel, Pts, C),
    atom(C),
    predict_context(reachTrajModel, Pts, D),
    D = [_|_].

test(deep_terms_are_refused) :-
    nested(100000, T),
    kb_size(N),
    catch(owl_assert(T, type, 'Cup'), error(type_error(rdf_term, _), context(owl_assert/3, Msg)), true),
    once(sub_string(Msg, _, _, _, "nested deeper than 1000 levels")),
    catch(( classify_trajectory(reachTrajModel, [T], _), Raised = false ),
          error(type_error(trajectory, _), _), Raised = true),
    assertion(Raised == true),
    kb_size(N).

test(cyclic_lists_are_refused) :-
    kb_size(N),
    L = [t(a, type, 'Cup')|L],
    catch(owl_assert_all(L), error(type_error(list, _), context(owl_assert_all/1, Msg)), true),
    once(sub_string(Msg, _, _, _, "a cyclic list")),
    M = [[1, 2, 3]|M],
    catch(classify_trajectory(reachTrajModel, M, _), error(type_error(_, _), context(_, Msg2)), true),
    once(sub_string(Msg2, _, _, _, "a cyclic list")),
    catch(owl_assert(a, label, M), error(type_error(rdf_term, _), context(owl_assert/3, Msg3)), true),
    once(sub_string(Msg3, _, _, _, "a cyclic list")),
    kb_size(N).

test(long_atoms_and_strings) :-
    length(Cs, 1000000), maplist(=(0'a), Cs),
    string_codes(Str, Cs),
    owl_assert(big_literal, comment, Str),
    owl_has(big_literal, comment, V^^_),
    V == Str,
    owl_retract(big_literal, comment, Str).

:- end_tests(big_terms).

		 /*******************************
		 *          RESOURCES           *
		 *******************************/

rss_kb(KB) :-
    read_file_to_string('/proc/self/status', S, []),
    split_string(S, "\n", "", Lines),
    member(L, Lines),
    sub_string(L, 0, _, _, "VmRSS:"), !,
    split_string(L, " \t", " \t", Parts),
    include([X]>>(X \== ""), Parts, [_, V|_]),
    number_string(KB, V).

calls(N) :-
    forall(between(1, N, I),
           ( K is I mod 8,
             call_kind(K, I)
           )).

call_kind(0, _) :- kb_size(_).
call_kind(1, _) :- once(owl_has(leak_probe, type, _)).
call_kind(2, _) :- kb_short('http://ias.cs.tum.edu/kb/knowrob.owl#Cup', _).
call_kind(3, _) :- catch(owl_assert(f(x), type, 'Cup'), error(type_error(_, _), _), true).
call_kind(4, _) :- owl_assert(leak_probe, type, 'Cup').              % already there: no change
call_kind(6, _) :- kb_sparql("SELECT ?o WHERE { ?s ?p ?o }", _).
call_kind(7, _) :- catch(classify_trajectory(leak_probe, [[1, 2, 3]], _), error(howmodels_error(_), _), true).
call_kind(5, _) :- action_model_status(leak_probe, _).

settle :-
    garbage_collect,
    garbage_collect_atoms,
    garbage_collect_clauses.

%   The resident set size is read from /proc/self/status (Linux).
proc_status :-
    (   exists_file('/proc/self/status')
    ->  true
    ;   missing_prerequisite("test_reliability: /proc/self/status (Linux) to read the resident set size")
    ).

:- begin_tests(resources, [setup(kb_open([])), cleanup(kb_close)]).

test(no_growth_over_100000_calls, [condition(proc_status)]) :-
    owl_assert(leak_probe, type, 'Cup'),
    calls(20000),                            % warm-up: allocator pools, atom table, caches
    settle,
    rss_kb(Before),
    calls(100000),
    settle,
    rss_kb(After),
    Growth is After - Before,
    % a leak of one 48-byte blob per call is 4,800 KB over 100,000 calls
    assertion(Growth < 4096),
    kb_size(1).

%   oxigraph 0.5's in-memory store keeps every removed triple (with its version history: "TODO:
%   garbage collection" in oxigraph/src/storage/memory.rs), about 350 bytes per assert/retract
%   pair of distinct triples and 90 per pair of the same triple: 200,000 pairs of this test grew
%   the resident memory by about 44 MB. The knowledge base now rebuilds the in-memory store
%   after every max(10,000, live triples) removals (howmodels::kb::store), so the growth is
%   bounded by what 10,000 removals leave behind (at most about 3.5 MB) plus allocator slack.
churn(From, To) :-
    forall(between(From, To, I),
           (   I mod 2 =:= 0
           ->  J is I mod 50,                % the same 50 triples again and again
               owl_assert(leak_probe, label, J), owl_retract(leak_probe, label, J)
           ;   owl_assert(leak_probe, label, I), owl_retract(leak_probe, label, I)   % distinct
           )).

test(assert_retract_churn_is_freed, [condition(proc_status)]) :-
    owl_assert(leak_probe, type, 'Cup'),
    churn(1, 20000),                         % warm-up
    settle, rss_kb(Before),
    churn(20001, 220000),                    % 200,000 pairs
    settle, rss_kb(After),
    Growth is After - Before,
    assertion(Growth < 8192),
    kb_size(1),
    \+ owl_has(leak_probe, label, _).

:- end_tests(resources).
