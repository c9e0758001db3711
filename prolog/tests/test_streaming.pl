:- module(test_streaming, []).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../how_models').
:- use_module(sparql_servers).
:- use_module(gen_segments).

/** <module> owl_has/3 and kb_sparql/2 answer one at a time from a cursor

What streaming means, checked without timings through kb_statistics/1: a first answer decodes
one answer ahead, not the store; a cut, an exception, a failure or the last answer releases
the cursor; the last answer leaves no choice point; a writer (and a compaction) goes on while a
reader is between two answers, and the reader keeps answering from its snapshot.
*/

cursors(N) :- kb_statistics(cursors(N)).
decoded(N) :- kb_statistics(decoded(N)).

%   K triples about K/5 subjects, asserted in batches of 100,000.
fill(K) :-
    M is K // 5,
    Step = 20000,
    forall(between(0, M, B0),
           (   B0 mod Step =:= 0, B0 < M
           ->  B1 is min(M, B0 + Step) - 1,
               findall(T, (between(B0, B1, I), subject_triple(I, T)), Ts),
               owl_assert_all(Ts)
           ;   true
           )).

subject_triple(I, t(S, P, O)) :-
    atom_concat(e, I, S),
    (   P = type, (I < 100 -> O = 'Cup' ; O = 'DinnerPlate')
    ;   P = label, format(string(O), "label ~d", [I])
    ;   P = size, O = I
    ;   P = near, I1 is I + 1, atom_concat(e, I1, O)
    ;   P = colour, O = red
    ).

first_cursors(C) :-
    owl_has(_, _, _),
    cursors(C),
    !.

:- begin_tests(streaming, [setup((kb_open([]), fill(1000000))), cleanup(kb_close)]).

test(filled) :-
    kb_size(N),
    assertion(N =:= 1000000).

test(first_answer_of_a_million_decodes_two) :-
    decoded(D0),
    once(owl_has(_, _, _)),
    decoded(D1),
    D is D1 - D0,
    assertion(D =< 2),
    cursors(C),
    assertion(C =:= 0).

test(first_bound_answer_decodes_two) :-
    decoded(D0),
    once(owl_has(_, type, 'Cup')),
    once(owl_has(e500, _, _)),
    decoded(D1),
    D is D1 - D0,
    assertion(D =< 4).

test(first_sparql_row_of_a_million_decodes_two) :-
    decoded(D0),
    once(kb_sparql("SELECT ?s ?o WHERE { ?s ?p ?o }", Row)),
    decoded(D1),
    D is D1 - D0,
    assertion(D =< 2),
    assertion(Row = row(_, _)),
    cursors(C),
    assertion(C =:= 0).

test(a_cursor_is_open_while_backtracking_and_released_by_the_cut) :-
    first_cursors(C),
    assertion(C =:= 1),
    cursors(After),
    assertion(After =:= 0).

test(two_open_cursors) :-
    once(( owl_has(_, type, 'Cup'), kb_sparql("SELECT ?s WHERE { ?s ?p ?o }", _), cursors(C) )),
    assertion(C =:= 2),
    cursors(After),
    assertion(After =:= 0).

test(an_exception_releases_the_cursor) :-
    catch(( owl_has(_, _, _), throw(stop) ), stop, true),
    catch(( kb_sparql("SELECT ?s WHERE { ?s ?p ?o }", _), throw(stop) ), stop, true),
    cursors(C),
    assertion(C =:= 0).

test(failure_after_the_last_answer_releases_the_cursor) :-
    findall(S, owl_has(S, type, 'Cup'), Ss),
    length(Ss, N),
    assertion(N =:= 100),
    cursors(C),
    assertion(C =:= 0).

test(the_last_answer_leaves_no_choice_point) :-
    owl_has(e7, size, V),
    assertion(V == 7^^'http://www.w3.org/2001/XMLSchema#integer'),
    owl_has(e7, size, _),
    deterministic(Det),
    assertion(Det == true).

test(a_partly_bound_object_skips_what_does_not_unify) :-
    findall(V, owl_has(e9, _, V^^'http://www.w3.org/2001/XMLSchema#integer'), Vs),
    assertion(Vs == [9]),
    \+ owl_has(e9, label, _^^'http://www.w3.org/2001/XMLSchema#integer'),
    cursors(C),
    assertion(C =:= 0).

test(sparql_rows_one_at_a_time_in_order) :-
    findall(O, kb_sparql("SELECT ?o WHERE { inst:e3 ?p ?o }", row(O)), Os),
    findall(O, owl_has(e3, _, O), Hs),
    msort(Os, S1), msort(Hs, S2),
    assertion(S1 == S2),
    length(Os, N),
    assertion(N =:= 5).

:- end_tests(streaming).

%   The reader: iterates owl_has(_, type, 'Cup'), tells Main after its first answer and waits
%   for `go` before backtracking on; then reports how many answers it saw.
reader(Main) :-
    thread_self(Me),
    State = state(first),
    aggregate_all(count, ( owl_has(_, type, 'Cup'), pause_once(State, Main, Me) ), N),
    thread_send_message(Main, saw(Me, N)).

pause_once(State, Main, Me) :-
    (   arg(1, State, first)
    ->  nb_setarg(1, State, later),
        thread_send_message(Main, started(Me)),
        thread_get_message(go)
    ;   true
    ).

:- begin_tests(streaming_writers, [setup(kb_open([])), cleanup(kb_close)]).

test(a_writer_and_a_compaction_go_on_while_a_reader_iterates) :-
    forall(between(1, 50, I), (atom_concat(cup, I, X), owl_assert(X, type, 'Cup'))),
    findall(t(X, label, "x"), (between(1, 12000, I), atom_concat(junk, I, X)), Junk),
    owl_assert_all(Junk),
    kb_statistics(cursors(0)),
    kb_statistics(compactions(K0)),
    thread_self(Main),
    thread_create(reader(Main), R, []),
    thread_get_message(started(R)),
    % the reader holds its cursor between two answers: these must all complete now
    forall(between(51, 80, I), (atom_concat(cup, I, X), owl_assert(X, type, 'Cup'))),
    forall(member(t(X, P, O), Junk), owl_retract(X, P, O)),     % 12,000 removals: a compaction
    owl_retract(cup1, type, 'Cup'),
    cursors(Open),
    kb_statistics(compactions(K1)),
    thread_send_message(R, go),
    thread_get_message(saw(R, N)),
    thread_join(R, true),
    assertion(Open =:= 1),
    assertion(K1 > K0),
    assertion(N =:= 50),                 % the snapshot taken at the call
    aggregate_all(count, owl_has(_, type, 'Cup'), Now),
    assertion(Now =:= 79),
    cursors(C),
    assertion(C =:= 0).

:- end_tests(streaming_writers).

%   owl_assert_all/1 as the knowledge base's API, on every test backend (sparql_servers.pl).
:- begin_tests(assert_all, [cleanup(kb_close)]).

test(owl_assert_all_learns_the_listing_in_one_batch) :-
    test_kb_open([]),
    tmp_file_stream(text, File, S), close(S),
    write_reaching_segments(File, 6),
    kb_load_segments(File),
    owl_assert_all([ t(reachTrajModel, type, 'ActionModel'),
                     t(reachTrajModel, forAction, reachTraj),
                     t(reachTraj, type, 'Restriction'),
                     t(reachTraj, onProperty, type),
                     t(reachTraj, hasValue, 'Reaching'),
                     t(reachTrajModel, observable, objectActedOn),
                     t(reachTrajModel, observable, bodyPartsUsed),
                     t(reachTrajModel, predictable, trajectory-_)
                   ]),
    action_model_status(reachTrajModel, Status),
    assertion(Status == learned),
    delete_file(File).

test(owl_assert_all_is_all_or_nothing) :-
    test_kb_open([]),
    catch(owl_assert_all([t(a, type, 'Cup'), t(b, type, f(x))]), error(type_error(rdf_term, f(x)), _), true),
    kb_size(N),
    assertion(N =:= 0).

:- end_tests(assert_all).
