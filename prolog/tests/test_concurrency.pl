:- module(test_concurrency, []).
:- use_module(library(plunit)).
:- use_module(library(thread)).
:- use_module('../how_models').
:- use_module(sparql_servers).
:- use_module(gen_segments).

/** <module> Several Prolog threads assert and query while a model learns */

writer(W) :-
    forall(between(1, 40, I),
           ( format(atom(X), 'cup_~w_~w', [W, I]),
             owl_assert(X, type, 'Cup'),
             once(owl_has(X, type, _)),
             once(owl_has(_, type, 'Cup'))
           )).

:- begin_tests(concurrency, [cleanup(kb_close)]).

test(threads_while_learning) :-
    test_kb_open([]),
    tmp_file_stream(text, File, S), close(S),
    write_reaching_segments(File, 10),
    kb_load_segments(File),
    findall(Id, (between(1, 4, W), thread_create(writer(W), Id, [])), Ids),
    thread_create(paper_listing, L, []),
    maplist([Id]>>thread_join(Id, true), [L|Ids]),
    aggregate_all(count, owl_has(_, type, 'Cup'), NCups),
    NCups >= 160,
    action_model_status(reachTrajModel, Status),
    memberchk(Status, [learned, stale]),
    select_trajectory(reachTrajModel, [objectActedOn='Cup'], _, _).

test(queries_in_threads_on_a_learned_model) :-
    concurrent_forall(between(1, 8, I),
                      ( F is I mod 3,
                        family_context(F, Ctx),
                        select_trajectory(reachTrajModel, Ctx, C, _),
                        family_points(F, Pts),
                        classify_trajectory(reachTrajModel, Pts, C)
                      ),
                      [threads(4)]).

:- end_tests(concurrency).
