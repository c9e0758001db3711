:- module(test_paths, []).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../how_models').
:- use_module(gen_segments).
:- use_module(prereq).
:- use_module(sparql_servers).
:- use_module(backends).

/** <module> select_path/6,7: the selected cluster's primitive conditioned on start, goal, via

On the backend `HOWMODELS_TEST_BACKEND` names (memory by default, a fresh graph of that
server otherwise, sparql_servers.pl), and on a RocksDB handle in the memory run (unit
`paths_on_handles`): the generated reaching data set (gen_segments.pl, metres), the paper's
listing, then select_path/6 with goal, start and via-points, its corridor in both forms, the
handle form, a saved and reloaded knowledge base (the primitives read back from the cluster
classes' literals), and every bad option refused with its ISO error.
*/

setup_paths :-
    test_kb_open([]),
    tmp_file_stream(text, File, S), close(S),
    write_reaching_segments(File, 12),
    kb_load_segments(File),
    delete_file(File),
    paper_listing.

cup([objectActedOn='Cup', bodyPartsUsed='LeftHand']).

goal([0.6, 0.3, 0.9]).
start([0.1, -0.1, 0.85]).

dist([X1,Y1,Z1], [X2,Y2,Z2], D) :-
    D is sqrt((X1-X2)**2 + (Y1-Y2)**2 + (Z1-Z2)**2).

max_sd([SX,SY,SZ], M) :-
    M is max(SX, max(SY, SZ)).

%   The formal term of the error Goal raises, and its context.
formal(Goal, Formal, Context) :-
    catch((Goal, Formal = none, Context = none), error(Formal, Context), true).

:- begin_tests(paths, [setup(setup_paths), cleanup(kb_close)]).

test(the_goal_is_met_exactly_and_the_cluster_is_select_trajectorys) :-
    cup(Ctx), goal(G),
    select_path(reachTrajModel, Ctx, [goal(G)], C, Path, Corridor),
    select_trajectory(reachTrajModel, Ctx, C2, Mean),
    assertion(C == C2),
    length(Path, N), length(Corridor, N2), length(Mean, N3),
    assertion(N == N2), assertion(N == N3), assertion(N > 10),
    last(Path, End),
    dist(End, G, D),
    assertion(D < 1.0e-9),
    last(Corridor, SdEnd),
    max_sd(SdEnd, MEnd),
    Corridor = [Sd0|_], max_sd(Sd0, M0),
    % people's hands start in many places and all end at the object
    assertion(MEnd < M0).

test(start_and_goal_are_both_met) :-
    cup(Ctx), goal(G), start(S),
    select_path(reachTrajModel, Ctx, [start(S), target(G)], _, Path, Corridor),
    Path = [First|_], last(Path, End),
    dist(First, S, D0), dist(End, G, D1),
    assertion(D0 < 1.0e-6), assertion(D1 < 1.0e-6),
    % exact ends, a corridor in between
    Corridor = [Sd0|_], last(Corridor, Sd1),
    length(Corridor, N), Mid is N // 2, nth0(Mid, Corridor, SdM),
    max_sd(Sd0, M0), max_sd(Sd1, M1), max_sd(SdM, MM),
    assertion(MM > M0), assertion(MM > M1).

test(a_via_point_pulls_the_path_and_narrows_the_corridor) :-
    cup(Ctx), goal(G), start(S),
    select_path(reachTrajModel, Ctx, [start(S), goal(G)], _, Free, FreeSd),
    length(Free, N), I is N // 2, Phase is I / (N - 1),
    nth0(I, Free, [X,Y,Z]),
    % the Cup family's reaches arc sideways (y) by their scale, and are flat in z
    Y1 is Y + 0.02,
    V = [X, Y1, Z],
    select_path(reachTrajModel, Ctx, [start(S), goal(G), via(Phase, V, 0.001)], _, Path, Sd),
    nth0(I, Path, P),
    dist(P, V, D),
    assertion(D < 0.005),
    nth0(I, FreeSd, F0), nth0(I, Sd, S0),
    max_sd(F0, MF), max_sd(S0, MS),
    assertion(MS < MF),
    % the observation's own spread (plus the primitive's noise) bounds the corridor there
    assertion(MS < 0.001 + MF / 2).

test(an_uncertain_goal_leaves_the_end_a_corridor) :-
    cup(Ctx), goal(G),
    select_path(reachTrajModel, Ctx, [goal(G)], _, _, Exact),
    select_path(reachTrajModel, Ctx, [goal(G, 0.05)], _, _, Loose),
    last(Exact, E), last(Loose, L),
    max_sd(E, ME), max_sd(L, ML),
    % (C^-1 + R^-1)^-1: wider than an exact goal's (the noise alone), at most R's and C's
    assertion(ML > ME),
    assertion(ML =< 0.05 + ME).

test(the_corridor_as_covariances) :-
    cup(Ctx), goal(G), start(S),
    select_path(reachTrajModel, Ctx, [start(S), goal(G), corridor(sd)], _, P1, Sd),
    select_path(reachTrajModel, Ctx, [start(S), goal(G), corridor(covariance)], _, P2, Cov),
    assertion(P1 == P2),
    maplist([[SX,SY,SZ], [[Cxx,Cxy,Cxz],[Cyx,Cyy,Cyz],[Czx,Czy,Czz]]]>>(
                abs(sqrt(max(0.0, Cxx)) - SX) < 1.0e-12,
                abs(sqrt(max(0.0, Cyy)) - SY) < 1.0e-12,
                abs(sqrt(max(0.0, Czz)) - SZ) < 1.0e-12,
                abs(Cxy - Cyx) < 1.0e-12, abs(Cxz - Czx) < 1.0e-12, abs(Cyz - Czy) < 1.0e-12),
            Sd, Cov).

test(a_full_covariance_and_shoulders_are_taken) :-
    cup(Ctx), goal(G), start(S),
    select_path(reachTrajModel, Ctx,
                [start(S, [[0.0001,0,0],[0,0.0004,0],[0,0,0.0001]]), goal(G),
                 shoulders([0,0.2,1.4], [0,-0.2,1.4])], _, Path, _),
    last(Path, End),
    dist(End, G, D),
    assertion(D < 1.0e-9).

test(the_handle_form_answers_as_the_plain_one) :-
    cup(Ctx), goal(G), start(S),
    kb_default(KB),
    select_path(KB, reachTrajModel, Ctx, [start(S), goal(G)], C1, P1, S1),
    select_path(reachTrajModel, Ctx, [start(S), goal(G)], C2, P2, S2),
    assertion(C1-P1-S1 == C2-P2-S2).

test(a_saved_knowledge_base_has_its_primitives_on_the_cluster_classes) :-
    cup(Ctx), goal(G), start(S),
    select_path(reachTrajModel, Ctx, [start(S), goal(G)], C, P, Sd),
    assertion(owl_has(C, movementPrimitive, _)),
    tmp_file_stream(text, F0, S0), close(S0), delete_file(F0),
    atom_concat(F0, '.ttl', File),
    kb_save(File),
    setup_call_cleanup(
        kb_open([memory], KB),
        ( kb_load(KB, File),
          % read back from the stored model, not learned again
          assertion(action_model_status(KB, reachTrajModel, learned)),
          select_path(KB, reachTrajModel, Ctx, [start(S), goal(G)], C2, P2, Sd2) ),
        ( kb_close(KB), delete_file(File) )),
    assertion(C2 == C),
    maplist([[X,Y,Z], [X2,Y2,Z2]]>>(abs(X-X2) + abs(Y-Y2) + abs(Z-Z2) < 1.0e-12), P, P2),
    maplist([[X,Y,Z], [X2,Y2,Z2]]>>(abs(X-X2) + abs(Y-Y2) + abs(Z-Z2) < 1.0e-12), Sd, Sd2).

%   bad(Options, Formal): select_path/6 with Options raises error(Formal, _).
bad(foo, type_error(list, foo)).
bad([goal(G)|_], instantiation_error) :- goal(G).
bad([_], instantiation_error).
bad([goal(_)], instantiation_error).
bad([goal([1,_,3])], instantiation_error).
bad([goal([1,2])], type_error(point, [1,2])).
bad([goal([a,b,c])], type_error(point, [a,b,c])).
bad([goal(there)], type_error(point, there)).
bad([], domain_error(select_path_options, [])).
bad([start(G)], domain_error(select_path_options, [start(G)])) :- goal(G).
bad([goal(G), goal(G)], domain_error(select_path_option, goal(G))) :- goal(G).
bad([goal(G), target(G)], domain_error(select_path_option, target(G))) :- goal(G).
bad([goal(G), start(G), start(G)], domain_error(select_path_option, start(G))) :- goal(G).
bad([goal(G), speed(3)], domain_error(select_path_option, speed(3))) :- goal(G).
bad([goal(G), foo], domain_error(select_path_option, foo)) :- goal(G).
bad([goal(G), via(G)], domain_error(select_path_option, via(G))) :- goal(G).
bad([goal(G), via(1.5, G)], domain_error(select_path_option, via(1.5, G))) :- goal(G).
bad([goal(G), via(-0.1, G)], domain_error(select_path_option, via(-0.1, G))) :- goal(G).
bad([goal(G), via(x, G)], type_error(number, x)) :- goal(G).
bad([goal(G), via(_, G)], instantiation_error) :- goal(G).
bad([goal(G, -1)], domain_error(select_path_option, goal(G, -1))) :- goal(G).
bad([goal(G, wide)], type_error(covariance, wide)) :- goal(G).
bad([goal(G, [[1,0],[0,1]])], type_error(covariance, [[1,0],[0,1]])) :- goal(G).
bad([goal(G, [[1,0,0],[0,1,0],[0,0,-1]])], domain_error(select_path_option, goal(G, [[1,0,0],[0,1,0],[0,0,-1]]))) :-
    goal(G).
bad([goal(G, [[1,0.5,0],[0,1,0],[0,0,1]])], domain_error(select_path_option, goal(G, [[1,0.5,0],[0,1,0],[0,0,1]]))) :-
    goal(G).
bad([goal(G), corridor(wide)], domain_error(select_path_option, corridor(wide))) :- goal(G).
bad([goal(G), corridor(_)], instantiation_error) :- goal(G).
bad([goal(G), shoulders([0,0,0], left)], type_error(point, left)) :- goal(G).

test(bad_options_are_iso_errors, [forall(bad(Options, Want))]) :-
    cup(Ctx),
    formal(select_path(reachTrajModel, Ctx, Options, _, _, _), Formal, _),
    assertion(Formal =@= Want).

test(bad_option_errors_name_the_predicate) :-
    cup(Ctx), goal(G),
    formal(select_path(reachTrajModel, Ctx, [goal(G), speed(3)], _, _, _), _, context(PI, Msg)),
    assertion(PI == select_path/6),
    assertion(sub_string(Msg, _, _, _, "speed(3)")),
    kb_default(KB),
    formal(select_path(KB, reachTrajModel, Ctx, [goal(G), speed(3)], _, _, _), _, context(PI2, _)),
    assertion(PI2 == select_path/7).

test(bad_models_and_contexts) :-
    cup(Ctx), goal(G),
    formal(select_path(noSuchModel, Ctx, [goal(G)], _, _, _), F1, context(PI, _)),
    assertion(F1 == howmodels_error(model)), assertion(PI == select_path/6),
    formal(select_path(reachTrajModel, foo, [goal(G)], _, _, _), F2, _),
    assertion(F2 == type_error(list, foo)),
    formal(select_path(reachTrajModel, [foo], [goal(G)], _, _, _), F3, _),
    assertion(F3 == type_error(observable_value, foo)),
    formal(select_path(foo, reachTrajModel, Ctx, [goal(G)], _, _, _), F4, _),
    assertion(F4 == type_error(kb, foo)).

test(a_model_without_primitives_says_so) :-
    cup(Ctx), goal(G),
    once(kb_option(promp_basis(J))),
    setup_call_cleanup(
        kb_set_option(promp_basis(0)),
        ( action_model_learn(reachTrajModel),
          select_trajectory(reachTrajModel, Ctx, _, _),
          formal(select_path(reachTrajModel, Ctx, [goal(G)], _, _, _), F, context(_, Msg)) ),
        ( kb_set_option(promp_basis(J)), action_model_learn(reachTrajModel) )),
    assertion(F == howmodels_error(model)),
    assertion(sub_string(Msg, _, _, _, "primitives")).

:- end_tests(paths).

%   The handle form on the memory run's other backends (RocksDB); the server runs open their
%   handles on the server (backends.pl).
:- begin_tests(paths_on_handles, [cleanup(kb_close)]).

available(B) :-
    backend_options(B, _, _).

test(start_goal_via_on_a_handle, [nondet, forall(handle_backend(B)), condition(available(B))]) :-
    backend_options(B, Options, Cleanup),
    setup_call_cleanup(
        kb_open(Options, KB),
        on_handle(KB),
        ( catch(kb_close(KB), _, true), Cleanup )).

on_handle(KB) :-
    tmp_file_stream(text, File, S0), close(S0),
    write_reaching_segments(File, 12),
    kb_load_segments(KB, File),
    delete_file(File),
    listing_on(KB),
    cup(Ctx), goal(G), start(S),
    select_path(KB, reachTrajModel, Ctx, [start(S), goal(G), via(0.5, [0.3, 0.1, 0.9])], _, Path, Sd),
    Path = [First|_], last(Path, End),
    dist(First, S, D0), dist(End, G, D1),
    assertion(D0 < 1.0e-6), assertion(D1 < 1.0e-6),
    length(Sd, N), length(Path, N).

:- end_tests(paths_on_handles).
