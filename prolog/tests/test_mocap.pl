:- module(test_mocap, []).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module('../how_models').
:- use_module(sparql_servers).

/** <module> kb_load_mocap/1,2 on the shared real recordings

The paper's owl_assert listing on the 160 UE_ADL movements (../shared/data/ue_adl from the
repository root), with the observable `knowrob:task` in place of `objectActedOn` (these
recordings name the task, not an object; the loader asserts file-name observables as KnowRob
properties, and a bare `task` is not a name the knowledge base knows). Without the shared data the tests are skipped with a message, and
fail under CI=true.
*/

:- prolog_load_context(directory, Dir),
   atomic_list_concat([Dir, '/../../../shared/data/ue_adl'], D0),
   absolute_file_name(D0, D),
   retractall(ue_adl(_)),
   assertz(ue_adl(D)).
:- dynamic ue_adl/1.

present :-
    ue_adl(D),
    (   exists_directory(D)
    ->  true
    ;   getenv('CI', true)
    ->  format(user_error, "the shared UE_ADL recordings are not at ~w~n", [D]), fail
    ;   format(user_error, "skipped: the shared UE_ADL recordings are not at ~w~n", [D]), fail
    ).

:- (   ue_adl(D), \+ exists_directory(D), \+ getenv('CI', true)
   ->  format(user_error, "test_mocap: skipped: the shared UE_ADL recordings are not at ~w~n", [D])
   ;   true
   ).

:- begin_tests(mocap, [cleanup(kb_close)]).

test(shared_data_present, [condition(\+ ((\+ exists_directory_ue), \+ getenv('CI', true)))]) :-
    present.

test(paper_listing_on_real_movements, [condition(exists_directory_ue), true(N-Status-Len == 160-learned-100)]) :-
    test_kb_open([]),
    ue_adl(D),
    kb_load_mocap(D),
    findall(A, owl_has(A, type, 'Reaching'), As),
    length(As, N),
    owl_assert(reachTrajModel, type, 'ActionModel'),
    owl_assert(reachTrajModel, forAction, reachTraj),
    owl_assert(reachTraj, type, 'Restriction'),
    owl_assert(reachTraj, onProperty, type),
    owl_assert(reachTraj, hasValue, 'Reaching'),
    owl_assert(reachTrajModel, observable, knowrob:task),
    owl_assert(reachTrajModel, observable, bodyPartsUsed),
    owl_assert(reachTrajModel, predictable, trajectory-_Mean),
    action_model_status(reachTrajModel, Status),
    select_trajectory(reachTrajModel, [task='ReachForward', bodyPartsUsed='RightHand'], _Cluster, Traj),
    length(Traj, Len),
    kb_close.

test(options_change_the_load, [condition(exists_directory_ue), true(N == 40)]) :-
    test_kb_open([]),
    ue_adl(D),
    atomic_list_concat([D, '/ADL001'], D1),
    kb_load_mocap(D1, [markers('right_hand=RFTP,left_hand=LFTP'), speed_share(0.1)]),
    findall(A, owl_has(A, type, 'Reaching'), As),
    length(As, N),
    kb_close.

test(bad_option, [condition(exists_directory_ue),
                  throws(error(type_error(mocap_option, speed(1)), context(kb_load_mocap/2, _)))]) :-
    ue_adl(D),
    kb_load_mocap(D, [speed(1)]).

:- end_tests(mocap).

exists_directory_ue :-
    ue_adl(D),
    exists_directory(D).
