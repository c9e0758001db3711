:- module(test_handle_forms, []).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(semweb/rdf_db), [rdf/4]).
:- use_module('../how_models').
:- use_module(sparql_servers).
:- use_module(prereq).
:- use_module(gen_segments).
:- use_module(backends).

/** <module> Every predicate on a handle, with the handle's own namespace and models

Each predicate that reads or writes a knowledge base has a form with a handle first
(owl_assert/4, kb_load_segments/2, kb_load_mocap/3, action_model_status/3,
select_trajectory/5, kb_save/2, kb_set_option/2, kb_to_rdf_db/1, ...). Unit `handle_forms`
runs all of them on a handle opened with `knowrob_namespace('http://knowrob.org/kb/knowrob.owl#')`
while the default knowledge base keeps the paper's namespace: in the memory run on a handle
in memory and on a RocksDB directory, in the server runs on a fresh graph of that server
(HOWMODELS_TEST_BACKEND, sparql_servers.pl). The default knowledge base must be left as it
was. Unit `handles_of_every_backend` (memory run) holds a memory, a RocksDB and both servers'
handles in one process and learns on each.
*/

org('http://knowrob.org/kb/knowrob.owl#').

%   The triples of the default knowledge base, to check that it is left alone.
default_dump(Ts) :-
    findall(t(S, P, O), owl_has(S, P, O), Ts0),
    msort(Ts0, Ts).

%!  vicon_csv(+File) is det.
%
%   A Vicon Nexus trajectories export of one right-hand reach (the UE_ADL marker set
%   R/LHAN1-4, R/LSHO1-4): 2 s at 100 Hz, at rest, a smooth reach of 0.4 m, at rest again.
vicon_csv(File) :-
    Markers = ['RHAN1','RHAN2','RHAN3','RHAN4','LHAN1','LHAN2','LHAN3','LHAN4',
               'RSHO1','RSHO2','RSHO3','RSHO4','LSHO1','LSHO2','LSHO3','LSHO4'],
    setup_call_cleanup(
        open(File, write, S),
        ( format(S, "Trajectories~n100~n,,", []),
          forall(member(M, Markers), format(S, "S:~w,,,", [M])),
          format(S, "~nFrame,Sub Frame", []),
          forall(member(_, Markers), format(S, ",X,Y,Z", [])),
          format(S, "~n,,", []),
          forall(member(_, Markers), format(S, "mm,mm,mm,", [])),
          nl(S),
          forall(between(1, 200, F), vicon_row(S, F, Markers)) ),
        close(S)).

vicon_row(S, F, Markers) :-
    T is max(0.0, min(1.0, (F - 50) / 100)),
    Reach is 400 * (10*T**3 - 15*T**4 + 6*T**5),       % minimum-jerk profile
    format(S, "~w,0", [F]),
    forall(nth0(I, Markers, M),
           ( marker_position(M, I, Reach, X, Y, Z),
             format(S, ",~4f,~4f,~4f", [X, Y, Z]) )),
    nl(S).

marker_position(M, I, Reach, X, Y, Z) :-
    Off is (I mod 4) * 10.0,
    (   sub_atom(M, 0, 4, _, 'RHAN')
    ->  X is 300 + Reach + Off, Y is -200.0, Z is 1000.0 + 0.2*Reach
    ;   sub_atom(M, 0, 4, _, 'LHAN')
    ->  X is 300.0 + Off, Y is 200.0, Z is 1000.0
    ;   sub_atom(M, 0, 4, _, 'RSHO')
    ->  X is 0.0 + Off, Y is -180.0, Z is 1400.0
    ;   X is 0.0 + Off, Y is 180.0, Z is 1400.0
    ).

:- begin_tests(handle_forms, [setup(test_kb_open([])), cleanup(kb_close)]).

%   A backend without which the test does not run: missing_prerequisite/1 (a failure in CI).
available(B) :-
    backend_options(B, _, _).

test(every_predicate_on_a_handle_in_its_own_namespace,
     [nondet, forall(handle_backend(B)), condition(available(B))]) :-
    backend_options(B, Options, Cleanup),
    org(Org),
    default_dump(Default0),
    kb_option(knowrob_namespace(DefaultNS)),
    setup_call_cleanup(
        kb_open([knowrob_namespace(Org)|Options], KB),
        every_predicate(B, KB),
        ( catch(kb_close(KB), _, true), Cleanup )),
    % the default knowledge base saw none of it
    default_dump(Default),
    assertion(Default == Default0),
    assertion(kb_option(knowrob_namespace(DefaultNS))).

every_predicate(B, KB) :-
    org(Org),
    atom_concat(Org, 'Reaching', OrgReaching),
    % the issue's example: a name on the handle resolves in the handle's namespace
    owl_assert(KB, a1, type, 'Reaching'),
    assertion(owl_has(KB, a1, type, OrgReaching)),
    assertion(kb_option(KB, knowrob_namespace(Org))),
    kb_short(KB, OrgReaching, Short),
    assertion(Short == 'Reaching'),
    kb_short(KB, IRI, 'Cup'),
    assertion(atom_concat(Org, 'Cup', IRI)),
    kb_location(KB, Loc),
    assertion(location_of(B, Loc)),
    kb_size(KB, 1),
    assertion(kb_statistics(KB, cursors(0))),
    owl_retract(KB, a1, type, 'Reaching'),
    kb_size(KB, 0),
    owl_assert_all(KB, [t(a2, type, 'Reaching'), t(a2, label, "two")]),
    kb_size(KB, 2),
    % training data, the listing, learning
    tmp_file_stream(text, Segs, S0), close(S0),
    write_reaching_segments(Segs, 12),
    kb_load_segments(KB, Segs),
    delete_file(Segs),
    % the handle's options are its own
    kb_option(KB, cluster_seed(Seed)),
    Seed1 is Seed + 1,
    kb_set_option(KB, cluster_seed(Seed1)),
    assertion(kb_option(KB, cluster_seed(Seed1))),
    assertion(kb_option(cluster_seed(Seed))),
    kb_set_option(KB, cluster_seed(Seed)),
    listing_on(KB),
    assertion(action_model_status(KB, reachTrajModel, learned)),
    assertion(action_model(KB, reachTrajModel)),
    findall(M, action_model(KB, M), Ms),
    assertion(Ms = [_]),
    action_model_learn(KB, reachTrajModel),
    findall(C-Cl, action_model_rule(KB, reachTrajModel, C, Cl), Rules),
    assertion(Rules \== []),
    findall(Cl-Info, action_model_cluster(KB, reachTrajModel, Cl, Info), Clusters),
    length(Clusters, NC),
    assertion(NC >= 3),
    select_trajectory(KB, reachTrajModel, [objectActedOn='Cup', bodyPartsUsed='LeftHand'], Cluster, Traj),
    assertion(is_list(Traj)),
    classify_trajectory(KB, reachTrajModel, Traj, Cluster2),
    assertion(atom(Cluster2)),
    family_points(0, Pts),
    classify_trajectory(KB, reachTrajModel, Pts, Cluster3),
    assertion(Cluster3 == Cluster),
    predict_context(KB, reachTrajModel, Pts, Dist),
    assertion(memberchk(objectActedOn=_, Dist)),
    % the learned OWL speaks the handle's namespace
    kb_sparql(KB, "ASK { ?r owl:someValuesFrom knowrob:Cup }", row(Ask)),
    assertion(Ask = true^^_),
    format(atom(Q), "ASK { ?r owl:someValuesFrom <~wCup> }", [Org]),
    kb_sparql(KB, Q, row(Ask2)),
    assertion(Ask2 = true^^_),
    % SPARQL Update on the handle, in its namespace
    kb_sparql_update(KB, "INSERT DATA { inst:u1 a knowrob:Cup }"),
    atom_concat(Org, 'Cup', OrgCup),
    assertion(owl_has(KB, u1, type, OrgCup)),
    % save, load into another handle, copy to rdf_db
    kb_size(KB, Size),
    tmp_file(kb_save, F0), atom_concat(F0, '.ttl', File),
    kb_save(KB, File),
    setup_call_cleanup(kb_open([memory], Other), ( kb_load(Other, File), kb_size(Other, OtherSize) ), kb_close(Other)),
    delete_file(File),
    assertion(OtherSize =:= Size),
    kb_to_rdf_db(KB),
    aggregate_all(count, rdf(_, _, _, howmodels), InDb),
    assertion(InDb =:= Size),
    % motion capture and the TUM layout
    tmp_file(mocap, D), make_directory(D),
    directory_file_path(D, 'ADL001FR1.csv', Csv),
    vicon_csv(Csv),
    kb_size(KB, Before),
    kb_load_mocap(KB, Csv, []),
    kb_size(KB, After),
    assertion(After > Before),
    delete_directory_and_contents(D),
    assertion(( owl_has(KB, Mv, type, OrgReaching), owl_has(KB, Mv, 'http://howmodels.org/ontology/howmodels.owl#segmentId', _) )),
    tum_episode(Tum),
    kb_load_tum(KB, Tum),
    kb_size(KB, AfterTum),
    assertion(AfterTum > After).

location_of(memory, memory).
location_of(rocksdb, directory(_)).
location_of(oxigraph, sparql(_, _)).
location_of(virtuoso, sparql(_, _)).

%   A TUM Kitchen episode of the fuzz seeds (fuzz/seeds/tum/valid_episode).
tum_episode(Dir) :-
    module_property(test_handle_forms, file(F)),
    file_directory_name(F, Tests),
    atomic_list_concat([Tests, '/../../fuzz/seeds/tum/valid_episode'], D0),
    absolute_file_name(D0, Dir).

test(the_default_knowledge_base_is_a_handle) :-
    kb_default(D),
    owl_assert(D, via_handle, type, 'Cup'),
    assertion(owl_has(via_handle, type, _)),
    owl_assert(via_plain, type, 'Cup'),
    assertion(owl_has(D, via_plain, type, _)),
    kb_default(D2),
    assertion(D2 == D),
    kb_size(N), kb_size(D, N2),
    assertion(N =:= N2).

:- end_tests(handle_forms).

%   A knowledge base on each backend in one process, each learning.
:- begin_tests(handles_of_every_backend, [cleanup(kb_close)]).

backend(memory).
backend(rocksdb).
backend(oxigraph).
backend(virtuoso).

open_all(Open) :-
    findall(B-Options-Cleanup, ( backend(B), backend_options(B, Options, Cleanup) ), Open).

every_backend :-
    open_all(Specs),
    length(Specs, 4).

test(learning_on_a_handle_of_each_backend_in_one_process, [condition(every_backend)]) :-
    open_all(Specs),
    tmp_file_stream(text, Segs, S0), close(S0),
    write_reaching_segments(Segs, 12),
    findall(B-KB-Cleanup,
            ( member(B-Options-Cleanup, Specs),
              kb_open(Options, KB),
              kb_load_segments(KB, Segs),
              listing_on(KB) ),
            Open),
    delete_file(Segs),
    forall(member(B-KB-_, Open),
           ( action_model_status(KB, reachTrajModel, Status),
             assertion(B-Status == B-learned),
             select_trajectory(KB, reachTrajModel, [objectActedOn='Cup', bodyPartsUsed='LeftHand'], C, _),
             assertion(atom(C)) )),
    % the same data and parameters learn the same model on every backend
    findall(Rs, ( member(_-KB-_, Open),
                  findall(Cs-Cl, action_model_rule(KB, reachTrajModel, Cs, Cl), Rs0),
                  msort(Rs0, Rs) ), AllRules),
    AllRules = [First|Rest],
    forall(member(R, Rest), assertion(R == First)),
    forall(member(_-KB-Cleanup, Open), ( kb_close(KB), Cleanup )).

:- end_tests(handles_of_every_backend).
