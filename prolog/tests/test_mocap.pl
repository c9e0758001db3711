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

%   smooth_frames (missing from Prolog before its options went through the command line's
%   parser) and min_peak_speed take effect: a wider moving average moves the onsets and
%   offsets of some movements; a peak speed no recording reaches finds no movement at all.
test(smooth_frames_and_min_peak_speed_take_effect, [condition(ue_adl_dir(_))]) :-
    ue_adl_dir(D),
    atomic_list_concat([D, '/ADL001'], D1),
    load_summary(D1, [], Default),
    load_summary(D1, [smooth_frames(25)], Smooth),
    findall(E-S-F, member(E-S-F-_, Default), B0),
    findall(E-S-F, member(E-S-F-_, Smooth), B1),
    length(B1, N1),
    assertion(N1 == 40),
    assertion(B1 \== B0),
    test_kb_open([]),
    catch(kb_load_mocap(D1, [min_peak_speed(100000)]), E, true),
    kb_size(Left),
    kb_close,
    assertion(E = error(howmodels_error(_), context(kb_load_mocap/2, _))),
    E = error(_, context(_, Msg)),
    assertion(sub_string(Msg, _, _, _, "no usable motion-capture file")),
    assertion(Left == 0).

%   Every option of the command line (howmodels cluster --help), all in one load: the marker
%   map and markers naming the built-in markers, the default label pattern and skip written
%   out, the defaults of the rest. The manifest (which excludes a label pattern) in a second
%   load, naming two recordings.
test(every_option_of_the_command_line_is_taken, [condition(ue_adl_dir(_))]) :-
    ue_adl_dir(D),
    atomic_list_concat([D, '/ADL001'], D1),
    tmp_file(markers, Map),
    setup_call_cleanup(open(Map, write, S), format(S, "right_hand = RHAN1 RHAN2 RHAN3 RHAN4~n", []), close(S)),
    Options = [ marker_map(Map), markers('left_hand=LHAN1+LHAN2+LHAN3+LHAN4'),
                label_pattern('^(?P<participant>ADL\\d+)_?(?P<task>[FADC])(?P<arm>[LR])(?P<trial>\\d+)$'),
                unlabelled(false), skip("_static$"), action('Reaching'), max_gap(10),
                speed_share(0.05), min_peak_speed(100.0), smooth_frames(5), min_rest(1.5),
                min_peak_share(0.2), keep_incomplete(false), segment(true), bvh_unit_mm(10),
                strict(true) ],
    load_summary(D1, Options, All),
    delete_file(Map),
    length(All, N),
    assertion(N == 40),
    tmp_file(manifest, M0), atom_concat(M0, '.csv', Manifest),
    format(atom(Line1), "~w/ADL001FR1.csv,,,Reaching,bodyPartsUsed=RightHand,objectActedOn=Target", [D1]),
    format(atom(Line2), "~w/ADL001FL1.csv,40,200,Reaching,bodyPartsUsed=LeftHand,objectActedOn=Target", [D1]),
    setup_call_cleanup(open(Manifest, write, S2),
                       format(S2, "file,start,end,action,observables~n~w~n~w~n", [Line1, Line2]),
                       close(S2)),
    load_summary(D1, [manifest(Manifest)], FromManifest),
    delete_file(Manifest),
    length(FromManifest, NM),
    assertion(NM == 2),
    assertion(memberchk(_-40-200-_, FromManifest)).

%   The options' errors, as must_be/2 and SWI's option lists raise them (the options are
%   read before the recording, an empty file here).
test(option_errors_are_iso_errors, [setup(tmp_file_stream(text, File, S)), cleanup(delete_file(File))]) :-
    close(S),
    Cases = [ max_gap(2.5)          - type_error(nonneg, 2.5),
              max_gap(-1)           - type_error(nonneg, -1),
              strict(yes)           - type_error(bool, yes),
              speed_share(fast)     - type_error(number, fast),
              action(f(x))          - type_error(text, f(x)),
              speed_share(1.5)      - domain_error(mocap_option, speed_share(1.5)),
              smooth_frames(0)      - domain_error(mocap_option, smooth_frames(0)),
              skip('(')             - domain_error(mocap_option, skip('(')),
              speed                 - domain_error(mocap_option, speed),
              speed(1)              - domain_error(mocap_option, speed(1)),
              max_gap(_)            - instantiation_error,
              marker_map('/no/such/map.txt') - existence_error(source_sink, '/no/such/map.txt') ],
    forall(member(O-Expected, Cases),
           ( catch(kb_load_mocap(File, [O]), error(Formal, _), true),
             assertion(O-Formal =@= O-Expected) )),
    catch(kb_load_mocap(File, [manifest('m.csv'), label_pattern('(?P<x>.)')]), error(F2, _), true),
    assertion(F2 = domain_error(mocap_option, _)).

test(bad_option, [condition(ue_adl_dir(_)),
                  throws(error(domain_error(mocap_option, speed(1)), context(kb_load_mocap/2, _)))]) :-
    ue_adl_dir(D),
    kb_load_mocap(D, [speed(1)]).

:- end_tests(mocap).
