:- module(test_mocap, []).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module('../how_models').
:- use_module(sparql_servers).
:- use_module(prereq).

/** <module> kb_load_mocap/1,2 on the shared real recordings

The paper's owl_assert listing on the 160 UE_ADL movements (../shared/data/ue_adl from the
repository root), with the observable `knowrob:task` in place of `objectActedOn` (these
recordings name the task, not an object; the loader asserts file-name observables as KnowRob
properties, and a bare `task` is not a name the knowledge base knows), and the options of
kb_load_mocap/2 taking effect. Without the shared data the tests are a logged skip, and fail
in CI (prereq.pl).
*/

%   Per recording of Dir loaded with Options into a fresh knowledge base: its file id, the
%   first and last frame of its movement and the hand trajectory literal, sorted.
load_summary(Dir, Options, Summary) :-
    test_kb_open([]),
    kb_load_mocap(Dir, Options),
    findall(Episode-Start-End-Traj,
            ( owl_has(A, type, 'Reaching'),
              owl_has(A, startTime, TS), owl_has(TS, hm:episode, Episode^^_), owl_has(TS, hm:frame, Start^^_),
              owl_has(A, endTime, TE), owl_has(TE, hm:frame, End^^_),
              owl_has(A, hm:trajectory, Traj^^_) ),
            Summary0),
    msort(Summary0, Summary),
    kb_close.

:- begin_tests(mocap, [cleanup(kb_close)]).

test(paper_listing_on_real_movements, [condition(ue_adl_dir(_)), true(N-Status-Len == 160-learned-100)]) :-
    test_kb_open([]),
    ue_adl_dir(D),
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

%   Each option of kb_load_mocap/2 changes what is loaded, against the defaults on the same
%   ten recordings of one person: other markers for the hand give another trajectory for every
%   movement; a higher speed share (10% of the peak instead of 5%) starts every movement no
%   earlier and ends it no later, and at least one strictly so.
test(options_change_the_load, [condition(ue_adl_dir(_))]) :-
    ue_adl_dir(D),
    atomic_list_concat([D, '/ADL001'], D1),
    load_summary(D1, [], Default),
    length(Default, N),
    assertion(N == 40),
    load_summary(D1, [markers('right_hand=RFTP,left_hand=LFTP')], Markers),
    length(Markers, NM),
    assertion(NM == 40),
    findall(T, member(_-_-_-T, Default), DT),
    findall(T, ( member(_-_-_-T, Markers), memberchk(T, DT) ), Same),
    assertion(Same == []),
    load_summary(D1, [speed_share(0.1)], Speed),
    findall(E, member(E-_-_-_, Default), Es),
    findall(E, member(E-_-_-_, Speed), Es2),
    assertion(Es2 == Es),
    forall(( member(E-S0-E0-_, Default), member(E-S1-E1-_, Speed) ),
           assertion((S1 >= S0, E1 =< E0))),
    assertion(( member(E-S0-E0-_, Default), member(E-S1-E1-_, Speed), (S1 > S0 ; E1 < E0) )).

test(bad_option, [condition(ue_adl_dir(_)),
                  throws(error(type_error(mocap_option, speed(1)), context(kb_load_mocap/2, _)))]) :-
    ue_adl_dir(D),
    kb_load_mocap(D, [speed(1)]).

:- end_tests(mocap).
