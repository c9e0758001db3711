:- module(test_knowrob2, []).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(process)).
:- use_module(library(http/json)).
:- use_module(library(readutil)).
:- use_module(library(yall)).
:- use_module(library(pairs)).
:- use_module(library(semweb/rdf_db), [rdf_load/2, rdf_assert/4, rdf_retractall/4, rdf/4, rdf_unload_graph/1]).
:- use_module('../how_models').
:- use_module('../how_models_kr2').
:- use_module(prereq).
:- use_module(gen_segments).
:- use_module(knowrob2_terminal).
:- use_module(soma_data).

/** <module> How-models inside KnowRob 2: the reasoner of prolog/knowrob2.pl

Units:

  - knowrob2_relations: the reasoner's logic (prolog/how_models_kr2.pl) in this process, with
    its data in rdf_db as KnowRob's Prolog backend keeps it: the mirror of rdf_db (KnowRob's
    blank nodes, literals with quotes and new lines, the graph of a knowledge-base file left
    out), a rebuild exactly when rdf_db changed, each relation's answers equal to those of
    library(how_models) on the same data, a model read back from its file and not relearned;
  - knowrob2_simulator: knowrob-terminal with the project's example settings
    (examples/knowrob2/howmodels.json) on the paper's model learned from the simulator's
    episodes (`howmodels synth`, the data of `make demo`): every relation of the reasoner, a
    prediction from a partial trajectory, conjunctive queries of KnowRob's data and the
    reasoner, bad input (an unknown model, a malformed trajectory literal) answered "no" or
    with an error and the terminal going on, and the example's own queries answered;
  - knowrob2_mocap: the same relations through knowrob-terminal on the shared real recordings
    (kb_load_mocap/1).

KnowRob 2 is built by scripts/setup-test.sh (../shared/clients/knowrob2/build.sh, cached); a
missing build, `howmodels` binary or the shared recordings fail in CI and are a logged skip
elsewhere (prereq.pl).
*/

hm(L, IRI) :- atom_concat('http://howmodels.org/ontology/howmodels.owl#', L, IRI).
am(L, IRI) :- atom_concat('http://ias.cs.tum.edu/kb/actionmodel.owl#', L, IRI).
kr(L, IRI) :- atom_concat('http://ias.cs.tum.edu/kb/knowrob.owl#', L, IRI).
inst(L, IRI) :- atom_concat('http://howmodels.org/kb/instance#', L, IRI).
subclass_of('http://www.w3.org/2000/01/rdf-schema#subClassOf').

		 /*******************************
		 *     THE REASONER'S LOGIC     *
		 *******************************/

:- dynamic expected/2.                  % Key, Value

%   The paper's model on the simulator's episodes (the data of `make demo`), saved; what
%   library(how_models) answers for it.
setup_relations :-
    retractall(expected(_, _)),
    tmp_file(kr2_rel, Dir),
    make_directory(Dir),
    assertz(expected(dir, Dir)),
    atom_concat(Dir, '/kb.owl', KB),
    synth_episodes(Dir, Episodes),
    kb_open([]),
    kb_load_tum(Episodes),
    kb_set_option(cluster_seed(5)),     % not the default: a relearned model could differ
    paper_listing,
    inst(reachTrajModel, M),
    forall(owl_has(A, type, 'Reaching'),
           ( classify_trajectory(M, A, C),
             assertz(expected(classify(A), C)),
             context(A, Ctx),
             select_trajectory(M, Ctx, S, _),
             assertz(expected(select(A), S)) )),
    forall(action_model_cluster(M, C, _),
           ( hm('trajectory-Mean', Mean),
             owl_has(C, Mean, L^^_),
             atom_string(L, Text),
             assertz(expected(mean(C), Text)) )),
    kb_save(KB),
    assertz(expected(kb_file, KB)),
    kb_close,
    rdf_retractall(_, _, _, _),
    rdf_load(KB, [graph(kb), silent(true)]).

context(A, Ctx) :-
    findall(O=V, ( member(O, [objectActedOn, bodyPartsUsed]), owl_has(A, O, V) ), Ctx).

cleanup_relations :-
    kr2_stop,
    rdf_retractall(_, _, _, _),
    (   expected(dir, Dir) -> delete_directory_and_contents(Dir) ; true ),
    retractall(expected(_, _)),
    kb_close.

answers(Relation, S, O, List) :-
    hm(Relation, P),
    findall(S-O, kr2_triple(S, P, O), List).

mirrors(N) :-
    once(kr2_statistics(mirrors(N))).

:- begin_tests(knowrob2_relations, [ condition(howmodels_binary(_)),
                                      setup(setup_relations),
                                      cleanup(cleanup_relations) ]).

test(mirror_keeps_blank_nodes_and_literals) :-
    kr2_start([]),
    rdf_assert('_kb12', 'http://example.org/t#p', literal('a "quoted"\nline \\ end'), extra),
    rdf_assert('_:b7', 'http://example.org/t#q', '_kb12', extra),
    rdf_assert('http://example.org/t#x', 'http://example.org/t#r', literal(lang(en, 'text')), extra),
    kr2_sync,
    kb_has(B, 'http://example.org/t#p', Lit),
    assertion(sub_atom(B, 0, 2, _, '_:')),
    assertion(Lit == "a \"quoted\"\nline \\ end"^^'http://www.w3.org/2001/XMLSchema#string'),
    kb_has(B2, 'http://example.org/t#q', B3),
    assertion(( sub_atom(B2, 0, 2, _, '_:'), B3 == B )),
    kb_has('http://example.org/t#x', 'http://example.org/t#r', Lang),
    assertion(Lang == "text"@en),
    rdf_retractall(_, _, _, extra).

test(a_rebuild_exactly_when_rdf_db_changed) :-
    kr2_start([]),
    hm(trajectoryCluster, P),
    forall(kr2_triple(_, P, _), true),
    mirrors(N0),
    forall(kr2_triple(_, P, _), true),
    mirrors(N1),
    assertion(N1 == N0),
    rdf_assert('http://example.org/t#y', 'http://example.org/t#s', literal(v), extra),
    forall(kr2_triple(_, P, _), true),
    mirrors(N2),
    assertion(N2 =:= N0 + 1),
    assertion(kb_has('http://example.org/t#y', 'http://example.org/t#s', _)),
    rdf_retractall(_, _, _, extra).

test(relations_answer_as_how_models, [forall(member(Opts, [mirror, file]))]) :-
    start(Opts),
    answers(trajectoryCluster, A, C, Classified),
    once(kr2_statistics(mirrored_triples(NT))),
    once(kr2_statistics(mirror_seconds(Secs))),
    format(user_error, "knowrob2: the reasoner's store rebuilt (~w) in ~3f s, ~D triples mirrored from rdf_db~n",
           [Opts, Secs, NT]),
    findall(A-C, expected(classify(A), C), Expected),
    msort(Expected, Exp),
    assertion(Classified == Exp),
    answers(selectedCluster, A2, C2, Selected),
    findall(A2-C2, expected(select(A2), C2), ExpectedS),
    msort(ExpectedS, ExpS),
    assertion(Selected == ExpS),
    forall(expected(mean(C3), Text),
           ( answers('trajectory-Mean', C3, _, Means),
             assertion(Means == [C3-Text]) )).

test(the_file_s_model_is_read_back_not_relearned) :-
    % learned with cluster_seed(5) and saved. Loaded from the file, or mirrored from an rdf_db
    % that holds the whole file, the model keeps its stored state; mirrored from an rdf_db
    % without that state (a file whose state properties were annotations, which KnowRob's
    % loader drops), it is relearned, with the default seed
    inst(reachTrajModel, M),
    hm(trajectoryCluster, P),
    forall(member(Mode-Seed, [file-5, mirror-5]),
           ( start(Mode),
             forall(kr2_triple(_, P, _), true),
             assertion(( kr2_kb(KB), action_model_status(KB, M, learned) )),
             stored_seed(M, S),
             assertion(S-Mode == Seed-Mode) )),
    forall(member(L, [clusterModelJson, actionModelJson, trainingFingerprint, trainingSize]),
           ( hm(L, A), rdf_retractall(_, A, _, kb) )),
    start(mirror),
    forall(kr2_triple(_, P, _), true),
    stored_seed(M, S0),
    assertion(S0 == 0),
    expected(kb_file, KB),
    rdf_unload_graph(kb),
    rdf_load(KB, [graph(kb), silent(true)]).

test(learned_classes_as_subclasses) :-
    start(file),
    subclass_of(Sub),
    kr('Reaching', Reaching),
    forall(expected(mean(C), _),
           ( findall(S, kr2_triple(C, Sub, S), Supers),
             assertion(memberchk(Reaching, Supers)) )),
    findall(R-S, ( kr2_triple(R, Sub, S), expected(mean(S), _) ), RuleOf),
    assertion(RuleOf \== []),
    forall(member(R-S, RuleOf),
           ( hm(ofModel, OfModel),
             assertion(kb_has(R, OfModel, _)),
             assertion(kr2_triple(R, Sub, Reaching)) )).

test(predictions_of_recorded_actions) :-
    start(file),
    hm(prediction, Pred),
    am(toAction, ToAction),
    findall(A-C, limit(4, expected(classify(A), C)), Sample),
    forall(member(A-C, Sample),
           ( findall(P-C2, ( kr2_triple(A, Pred, P), kr2_triple(P, ToAction, C2) ), Ps),
             assertion(Ps = [_-C]) )).

test(bound_literals_from_knowrob) :-
    start(file),
    expected(mean(C), Text),
    !,
    hm('trajectory-Mean', P),
    atom_string(TA, Text),
    assertion(kr2_triple(C, P, literal(type('http://www.w3.org/2001/XMLSchema#string', TA)))),
    assertion(\+ kr2_triple(C, P, literal(type('http://www.w3.org/2001/XMLSchema#string', x)))).

test(bad_input, [error(howmodels_error(_), _)]) :-
    start(file),
    hm(trajectoryCluster, P),
    kr2_triple("1 2 x", P, _).

test(unknown_relation, [error(domain_error(how_models_relation, 'http://example.org/t#nope'), _)]) :-
    kr2_triple(_, 'http://example.org/t#nope', _).

:- end_tests(knowrob2_relations).

start(mirror) :-
    kr2_start([]).
start(file) :-
    expected(kb_file, KB),
    kr2_start([knowledge_base([KB])]).

%   owl_has/3 on the reasoner's store.
kb_has(S, P, O) :-
    kr2_kb(KB),
    owl_has(KB, S, P, O).

%   The cluster seed the model was learned with (the parameters in its stored cluster tree).
stored_seed(M, Seed) :-
    hm(clusterModelJson, P),
    kb_has(M, P, Json),
    (   Json = J^^_ -> true ; J = Json ),
    atom_json_dict(J, Dict, []),
    Seed = Dict.params.seed.

		 /*******************************
		 *      THROUGH KNOWROB 2       *
		 *******************************/

:- dynamic
    scenario/2,                         % Name, Fact
    block/3.                            % Name, Key, Block

%   A scenario: a knowledge base learned and saved in Dir, what library(how_models) answers
%   for it (scenario/2 facts), the terminal run on the example settings with the queries of
%   queries/2 (block/3).
run_scenario(Name) :-
    retractall(scenario(Name, _)),
    retractall(block(Name, _, _)),
    tmp_file(kr2_scenario, Dir),
    make_directory(Dir),
    add(Name, dir(Dir)),
    kb_open([]),
    load_data(Name, Dir),
    listing(Name),
    scenario_model(Name, M),
    add(Name, model(M)),
    action_model_status(M, learned),
    model_action_class(M, AC),
    add(Name, action_class(AC)),
    atom_concat(Dir, '/kb.owl', KB),
    kb_save(KB),
    add(Name, kb(KB)),
    expectations(Name, M),
    observation(Name, M, Dir),
    bad_data(Name, Dir),
    kb_close,
    scenario(Name, observation_file(Obs)),
    scenario(Name, bad_file(Bad)),
    findall(F-'rdf-xml', scenario(Name, ontology(F)), First),
    findall(K-V, scenario(Name, reasoner_setting(K, V)), RS),
    knowrob2_settings(KB, First, [Obs-turtle, Bad-turtle], RS, Settings),
    findall(Key-Q, query(Name, Key, Q), KQs),
    pairs_values(KQs, Qs),
    get_time(T0),
    knowrob2_run(Settings, Qs, Blocks, Exit, Preamble),
    get_time(T1),
    include(load_problem, Preamble, Problems),
    add(Name, load_problems(Problems)),
    Secs is T1 - T0,
    length(Qs, NQ),
    format(user_error, "knowrob2 (~w): knowrob-terminal answered ~D queries, two runs in ~2f s (each loading the data)~n",
           [Name, NQ, Secs]),
    delete_file(Settings),
    add(Name, exit(Exit)),
    length(Blocks, NB),
    add(Name, blocks(NB)),
    (   NB == NQ
    ->  forall(nth1(I, KQs, Key-_), ( nth1(I, Blocks, B), assertz(block(Name, Key, B)) ))
    ;   forall(member(B, Blocks), ( B = block(Q, Lines), format(user_error, "?- ~w~n~w~n", [Q, Lines]) ))
    ).

add(Name, Fact) :-
    assertz(scenario(Name, Fact)).

cleanup_scenario(Name) :-
    (   scenario(Name, dir(Dir)) -> delete_directory_and_contents(Dir) ; true ),
    retractall(scenario(Name, _)),
    retractall(block(Name, _, _)),
    kb_close.

%   The data of a scenario in the default knowledge base.
load_data(simulator, Dir) :-
    synth_episodes(Dir, Episodes),
    kb_load_tum(Episodes).
load_data(mocap, _) :-
    ue_adl_dir(D),
    kb_load_mocap(D).
load_data(soma, Dir) :-
    % the simulator's Reaching actions described the SOMA way, SOMA and DUL loaded (soma_data.pl)
    soma_ontologies(Files),
    synth_episodes(Dir, Episodes),
    kb_load_tum(Episodes),
    paper_actions(Acts),
    kb_close,
    kb_open([knowrob_namespace('http://knowrob.org/kb/knowrob.owl#')]),   % KnowRob 2's
    add(soma, reasoner_setting('knowrob-namespace', 'http://knowrob.org/kb/knowrob.owl#')),
    forall(member(F, Files), ( kb_load(F), add(soma, ontology(F)) )),
    assert_soma_actions(Acts),
    dul('Event', Event),                % dul:Action's superclass in DUL, through the mirror
    add(soma, super_of_action(Event)).

%   The model of a scenario.
scenario_model(soma, M) :-
    !,
    inst(somaReachModel, M).
scenario_model(_, M) :-
    inst(reachTrajModel, M).

%   The action class a model's cluster classes are subclasses of (its forAction's, or the
%   domain of a someValuesFrom restriction's property: dul:Action for SOMA), read from the
%   learned classes.
model_action_class(M, AC) :-
    once(action_model_cluster(M, C, _)),
    once(( owl_has(C, rdfs:subClassOf, AC), atom(AC), \+ sub_atom(AC, 0, 2, _, '_:'),
           \+ sub_atom(AC, 0, _, _, 'http://howmodels.org/') )).

%   The paper's listing; on the real recordings with the observable knowrob:task in place of
%   objectActedOn (they name the task, not an object; as test_mocap.pl).
listing(simulator) :-
    paper_listing.
listing(soma) :-
    soma_listing.
listing(mocap) :-
    owl_assert(reachTrajModel, type, 'ActionModel'),
    owl_assert(reachTrajModel, forAction, reachTraj),
    owl_assert(reachTraj, type, 'Restriction'),
    owl_assert(reachTraj, onProperty, type),
    owl_assert(reachTraj, hasValue, 'Reaching'),
    owl_assert(reachTrajModel, observable, knowrob:task),
    owl_assert(reachTrajModel, observable, bodyPartsUsed),
    owl_assert(reachTrajModel, predictable, trajectory-'Mean').

%   What library(how_models) answers: per sample action (two of each cluster, by CLASSIFYTRAJ)
%   its cluster, the cluster the rules select for its context, the clusters' means, the rule
%   classes and their superclasses, the number of training actions, the number whose context
%   selects the first cluster.
expectations(Name, M) :-
    findall(A, ( action_model_instance(M, A), once(owl_has(A, hm:trajectory, _)) ), As0),
    sort(As0, As),
    length(As, NA),
    add(Name, n_actions(NA)),
    model_observables(M, Obs),
    add(Name, observables(Obs)),
    forall(member(A, As),
           ( classify_trajectory(M, A, C),
             context(A, Obs, Ctx),
             select_trajectory(M, Ctx, S, _),
             add(Name, action(A, C, S)) )),
    findall(C, action_model_cluster(M, C, _), Cs),
    add(Name, clusters(Cs)),
    forall(member(C, Cs),
           ( hm('trajectory-Mean', MeanP),
             owl_has(C, MeanP, L^^_),
             atom_string(L, Text),
             add(Name, mean(C, Text)),
             findall(A, scenario(Name, action(A, C, _)), InC),
             (   InC = [A1, A2|_] -> add(Name, sample(A1)), add(Name, sample(A2))
             ;   InC = [A1] -> add(Name, sample(A1))
             ;   true
             ) )),
    hm(ofModel, OfModel),
    subclass_of(Sub),
    forall(( member(C, Cs), owl_has(R, Sub, C), owl_has(R, OfModel, M) ),
           add(Name, rule(R, C))),
    Cs = [First|_],
    aggregate_all(count, scenario(Name, action(_, _, First)), NFirst),
    add(Name, n_selecting(First, NFirst)).

model_observables(M, Obs) :-
    findall(O, owl_has(M, am:observable, O), Obs0),
    sort(Obs0, Obs).

context(A, Obs, Ctx) :-
    findall(O=V, ( member(O, Obs), once(owl_has(A, O, V)) ), Ctx).

%   A human observed for the first 40% of a sample action's trajectory, not typed (so no
%   training instance), and an AM-EvA prediction about it; the answers how_models gives.
observation(Name, M, Dir) :-
    once(scenario(Name, sample(A))),
    hm(trajectory, TP),
    owl_has(A, TP, Lit^^_),
    atomic_list_concat(Points, ', ', Lit),
    length(Points, N),
    K is max(3, N * 2 // 5),
    length(Prefix, K),
    append(Prefix, _, Points),
    atomic_list_concat(Prefix, ', ', Partial),
    inst(observed_reach, O),
    inst(observed_reach_prediction, P),
    atom_concat(Dir, '/observation.ttl', File),
    setup_call_cleanup(
        open(File, write, S),
        format(S, "<~w> <~w> \"~w\"^^<~w> .~n<~w> a <~w> ; <~w> <~w> ; <~w> <~w> .~n",
               [O, TP, Partial, TP, P, 'http://ias.cs.tum.edu/kb/actionmodel.owl#Prediction',
                'http://ias.cs.tum.edu/kb/actionmodel.owl#byActionmodel', M,
                'http://ias.cs.tum.edu/kb/actionmodel.owl#forAction', O]),
        close(S)),
    add(Name, observation_file(File)),
    classify_trajectory(M, Partial^^TP, CP),
    add(Name, partial_cluster(CP)),
    kb_load(File),
    owl_assert(P, type, 'Prediction'),         % kb_load/1 does not answer predictions
    owl_has(P, am:toAction, C),
    owl_has(P, am:withProbability, X^^_),
    owl_has(P, am:toSituation, Sit),
    findall(V, ( owl_has(Sit, Prop, V0), Prop \== 'http://www.w3.org/1999/02/22-rdf-syntax-ns#type',
                 ( V0 = V1^^_ -> atom_string(V1, V) ; V = V0 ) ), Vs),
    add(Name, prediction(P, C, X, Vs)).

%   A prediction of a model that does not exist and one about a malformed trajectory literal.
bad_data(Name, Dir) :-
    atom_concat(Dir, '/bad.ttl', File),
    inst(no_such_model, NoModel),
    inst(bad_prediction, BadP),
    inst(bad_observation, BadO),
    inst(bad_trajectory_prediction, BadTP),
    scenario(Name, model(M)),
    hm(trajectory, TP),
    am('Prediction', PC), am(byActionmodel, By), am(forAction, For),
    once(scenario(Name, sample(A))),
    setup_call_cleanup(
        open(File, write, S),
        format(S, "<~w> a <~w> ; <~w> <~w> ; <~w> <~w> .~n<~w> <~w> \"1 2 x, 4 5 6\" .~n<~w> a <~w> ; <~w> <~w> ; <~w> <~w> .~n",
               [BadP, PC, By, NoModel, For, A, BadO, TP, BadTP, PC, By, M, For, BadO]),
        close(S)),
    add(Name, bad_file(File)).

%   The queries, each with its key, in the order they are asked.
query(Name, Key, Q) :-
    query0(Name, Key, Q0),
    format(string(Q), "~w", [Q0]).

query0(Name, cluster(A), Q) :-
    scenario(Name, sample(A)),
    hm(trajectoryCluster, P),
    format(string(Q), "'~w'('~w', C)", [P, A]).
query0(Name, cluster_is(A, C), Q) :-
    scenario(Name, sample(A)),
    scenario(Name, clusters(Cs)),
    member(C, Cs),
    hm(trajectoryCluster, P),
    format(string(Q), "'~w'('~w', '~w')", [P, A, C]).
query0(Name, selected(A), Q) :-
    scenario(Name, sample(A)),
    hm(selectedCluster, P),
    format(string(Q), "'~w'('~w', C)", [P, A]).
query0(Name, selected_is(A, C), Q) :-
    scenario(Name, sample(A)),
    scenario(Name, action(A, _, C)),
    hm(selectedCluster, P),
    format(string(Q), "'~w'('~w', '~w')", [P, A, C]).
query0(_, all_clusters, Q) :-
    hm(trajectoryCluster, P),
    format(string(Q), "'~w'(A, C)", [P]).
query0(Name, mean(C), Q) :-
    scenario(Name, clusters(Cs)),
    member(C, Cs),
    hm('trajectory-Mean', P),
    format(string(Q), "'~w'('~w', M)", [P, C]).
query0(Name, mean_is(C), Q) :-
    scenario(Name, mean(C, Text)),
    hm('trajectory-Mean', P),
    format(string(Q), "'~w'('~w', \"~w\")", [P, C, Text]).
query0(Name, rule_super(R, S), Q) :-
    scenario(Name, rule(R, C)),
    scenario(Name, action_class(Reaching)),
    member(S, [C, Reaching]),
    subclass_of(Sub),
    format(string(Q), "'~w'('~w', '~w')", [Sub, R, S]).
query0(Name, cluster_super(C), Q) :-
    scenario(Name, clusters(Cs)),
    member(C, Cs),
    scenario(Name, action_class(Reaching)),
    subclass_of(Sub),
    format(string(Q), "'~w'('~w', '~w')", [Sub, C, Reaching]).
query0(Name, action_super(S), Q) :-
    scenario(Name, clusters([C|_])),
    scenario(Name, super_of_action(S)),
    subclass_of(Sub),
    format(string(Q), "'~w'('~w', '~w')", [Sub, C, S]).
query0(Name, prediction(A, C), Q) :-
    once(scenario(Name, sample(A))),
    scenario(Name, action(A, C, _)),
    hm(prediction, P), am(toAction, T),
    format(string(Q), "'~w'('~w', P), '~w'(P, '~w')", [P, A, T, C]).
query0(Name, partial(to_action), Q) :-
    scenario(Name, prediction(P, C, _, _)),
    am(toAction, T),
    format(string(Q), "'~w'('~w', '~w')", [T, P, C]).
query0(Name, partial(probability), Q) :-
    scenario(Name, prediction(P, _, X, _)),
    am(withProbability, W),
    format(string(Q), "'~w'('~w', ~6f)", [W, P, X]).
query0(Name, partial(wrong_probability), Q) :-
    scenario(Name, prediction(P, _, X, _)),
    am(withProbability, W),
    Y is X / 2,
    format(string(Q), "'~w'('~w', ~6f)", [W, P, Y]).
query0(Name, partial(value(V)), Q) :-
    scenario(Name, prediction(P, _, _, Vs)),
    member(V, Vs),
    am(toSituation, T), hm(situationValue, SV),
    (   string(V) -> format(string(VT), "\"~w\"", [V]) ; format(string(VT), "'~w'", [V]) ),
    format(string(Q), "'~w'('~w', S), '~w'(S, ~w)", [T, P, SV, VT]).
query0(Name, partial(values), Q) :-
    scenario(Name, prediction(P, _, _, _)),
    am(toSituation, T), hm(situationValue, SV),
    format(string(Q), "'~w'('~w', S), '~w'(S, V)", [T, P, SV]).
query0(Name, conjunction(selecting(C)), Q) :-
    scenario(Name, n_selecting(C, _)),
    scenario(Name, observables([O|_])),
    hm(selectedCluster, P),
    format(string(Q), "'~w'(A, X), '~w'(A, '~w')", [O, P, C]).
query0(_, bad(malformed_literal), Q) :-
    hm(trajectoryCluster, P),
    format(string(Q), "'~w'(\"1 2 x, 4 5 6\", C)", [P]).
query0(_, bad(unknown_model), Q) :-
    inst(bad_prediction, BadP),
    am(toAction, T),
    format(string(Q), "'~w'('~w', C)", [T, BadP]).
query0(_, bad(unknown_model_error), Q) :-
    inst(bad_prediction, BadP),
    hm(predictionError, E),
    format(string(Q), "'~w'('~w', Why)", [E, BadP]).
query0(_, bad(bad_trajectory_error), Q) :-
    inst(bad_trajectory_prediction, BadP),
    hm(predictionError, E),
    format(string(Q), "'~w'('~w', Why)", [E, BadP]).
query0(_, bad(bad_trajectory_answer), Q) :-
    inst(bad_trajectory_prediction, BadP),
    am(toAction, T),
    format(string(Q), "'~w'('~w', C)", [T, BadP]).
query0(Name, after_bad, Q) :-
    once(scenario(Name, sample(A))),
    hm(trajectoryCluster, P),
    format(string(Q), "'~w'('~w', C)", [P, A]).

blk(Name, Key, B) :-
    block(Name, Key, B),
    !.
blk(Name, Key, _) :-
    format(user_error, "knowrob2 (~w): no block for ~q~n", [Name, Key]),
    fail.

yes_count(Name, Key, N) :-
    blk(Name, Key, B),
    block_yes(B, N).

%   The checks of both scenarios.
check_terminal(Name) :-
    assertion(scenario(Name, exit(exit(0)))),
    assertion(scenario(Name, load_problems([]))),       % the saved knowledge base loads as it is
    scenario(Name, blocks(NB)),
    aggregate_all(count, query(Name, _, _), NQ),
    assertion(NB == NQ).

check_clusters(Name) :-
    forall(scenario(Name, sample(A)),
           ( scenario(Name, action(A, C, _)),
             assertion(yes_count(Name, cluster(A), 1)),
             assertion(yes_count(Name, cluster_is(A, C), 1)),
             forall(( scenario(Name, clusters(Cs)), member(C2, Cs), C2 \== C ),
                    assertion(yes_count(Name, cluster_is(A, C2), 0))) )),
    scenario(Name, n_actions(N)),
    assertion(yes_count(Name, all_clusters, N)).

check_selected(Name) :-
    forall(scenario(Name, sample(A)),
           ( assertion(yes_count(Name, selected(A), 1)),
             scenario(Name, action(A, _, S)),
             assertion(yes_count(Name, selected_is(A, S), 1)) )).

check_means(Name) :-
    forall(scenario(Name, mean(C, _)),
           ( assertion(yes_count(Name, mean(C), 1)),
             assertion(yes_count(Name, mean_is(C), 1)) )).

check_subclasses(Name) :-
    assertion(scenario(Name, rule(_, _))),
    scenario(Name, action_class(Reaching)),
    forall(scenario(Name, rule(R, C)),
           (
             assertion(yes_count(Name, rule_super(R, C), 1)),
             assertion(yes_count(Name, rule_super(R, Reaching), 1)) )),
    forall(( scenario(Name, clusters(Cs)), member(C, Cs) ),
           assertion(yes_count(Name, cluster_super(C), 1))),
    forall(scenario(Name, super_of_action(S)),
           assertion(yes_count(Name, action_super(S), 1))).

check_predictions(Name) :-
    once(scenario(Name, sample(A))),
    scenario(Name, action(A, C, _)),
    assertion(yes_count(Name, prediction(A, C), 1)),
    scenario(Name, prediction(_, CP, X, Vs)),
    scenario(Name, partial_cluster(CP2)),
    assertion(CP == CP2),                        % the prediction's cluster is CLASSIFYTRAJ's
    format(user_error, "knowrob2 (~w): a partial trajectory (40%) predicts ~w with probability ~4f: ~w~n",
           [Name, CP, X, Vs]),
    assertion(yes_count(Name, partial(to_action), 1)),
    assertion(yes_count(Name, partial(probability), 1)),
    assertion(yes_count(Name, partial(wrong_probability), 0)),
    length(Vs, NV),
    assertion(NV > 0),
    assertion(yes_count(Name, partial(values), NV)),
    forall(member(V, Vs), assertion(yes_count(Name, partial(value(V)), 1))).

check_conjunction(Name) :-
    scenario(Name, n_selecting(C, N)),
    assertion(N > 0),
    assertion(yes_count(Name, conjunction(selecting(C)), N)).

check_bad_input(Name) :-
    blk(Name, bad(malformed_literal), B),
    block_errors(B, Errors),
    assertion(( member(E, Errors), sub_atom(E, _, _, _, 'not a number') )),
    assertion(yes_count(Name, bad(malformed_literal), 0)),
    assertion(yes_count(Name, bad(unknown_model), 0)),
    assertion(yes_count(Name, bad(unknown_model_error), 1)),
    assertion(yes_count(Name, bad(bad_trajectory_error), 1)),
    assertion(yes_count(Name, bad(bad_trajectory_answer), 0)),
    assertion(yes_count(Name, after_bad, 1)),    % the terminal goes on
    assertion(scenario(Name, exit(exit(0)))).

:- begin_tests(knowrob2_simulator, [ condition((knowrob2_built, howmodels_binary(_))),
                                     setup(run_scenario(simulator)),
                                     cleanup(cleanup_scenario(simulator)) ]).

test(the_terminal_answered_every_query) :-
    check_terminal(simulator).
test(learned_cluster_of_recorded_actions) :-
    check_clusters(simulator).
test(cluster_selected_from_the_context) :-
    check_selected(simulator).
test(mean_trajectory_of_each_cluster) :-
    check_means(simulator).
test(learned_rules_as_subclasses) :-
    check_subclasses(simulator).
test(predictions_from_whole_and_partial_trajectories) :-
    check_predictions(simulator).
test(conjunction_of_knowrob_data_and_the_reasoner) :-
    check_conjunction(simulator).
test(bad_input_no_and_errors_no_crash) :-
    check_bad_input(simulator).
test(the_example_queries_are_answered) :-
    % examples/knowrob2: its settings and queries, on this scenario's knowledge base (the data
    % of `make demo`, so the example's observation names its actions)
    scenario(simulator, kb(KB)),
    knowrob2_settings(KB, [], Settings),
    repo_dir(Repo),
    atom_concat(Repo, '/examples/knowrob2/queries.txt', QFile),
    read_file_to_string(QFile, Text, []),
    split_string(Text, "\n", " ", Lines),
    exclude([L]>>memberchk(L, ["", "exit"]), Lines, Queries),
    knowrob2_run(Settings, Queries, Blocks, Exit),
    delete_file(Settings),
    assertion(Exit == exit(0)),
    length(Queries, NQ),
    assertion(length(Blocks, NQ)),
    forall(member(B, Blocks),
           ( block_yes(B, NY), block_errors(B, Es), B = block(Q, _),
             assertion(Es-Q == []-Q),
             assertion(NY-Q \= 0-Q) )).

:- end_tests(knowrob2_simulator).

		 /*******************************
		 *   THE LEARNED OWL AS DATA    *
		 *******************************/

:- dynamic backend_file/3.              % File, Format, Facts

%   The simulator's model saved by kb_save/1 (RDF/XML, Turtle) and written by `howmodels learn`
%   (its .owl and .ttl); per file what it holds, counted by library(how_models) on the file.
setup_backends :-
    retractall(backend_file(_, _, _)),
    howmodels_binary(Bin),
    tmp_file(kr2_backends, Dir),
    make_directory(Dir),
    synth_episodes(Dir, Episodes),
    atom_concat(Dir, '/model', ModelDir),
    process_create(Bin, [learn, Episodes, '--observables', 'objectActedOn,bodyPartsUsed', '--out', ModelDir],
                   [stdout(null), stderr(null), process(P2)]),
    process_wait(P2, exit(0)),
    kb_open([]),
    kb_load_tum(Episodes),
    paper_listing,
    atom_concat(Dir, '/kb.owl', KBO),
    atom_concat(Dir, '/kb.ttl', KBT),
    kb_save(KBO),
    kb_save(KBT),
    kb_close,
    atom_concat(ModelDir, '/reachingTrajModel.owl', MO),
    atom_concat(ModelDir, '/reachingTrajModel.ttl', MT),
    forall(member(F-Fmt, [KBO-'rdf-xml', KBT-turtle, MO-'rdf-xml', MT-turtle]),
           ( file_facts(F, Facts), assertz(backend_file(F, Fmt, Facts)) )),
    assertz(backend_file(dir, Dir, [])).

cleanup_backends :-
    (   backend_file(dir, Dir, _) -> delete_directory_and_contents(Dir) ; true ),
    retractall(backend_file(_, _, _)),
    kb_close.

%   The predicates KnowRob is asked about, and how many triples of each the file holds.
file_facts(File, Facts) :-
    kb_open([]),
    kb_load(File),
    findall(P-N, ( backend_property(P), aggregate_all(count, owl_has(_, P, _), N) ), Facts),
    kb_close.

backend_property(P) :- am(forAction, P).
backend_property(P) :- am(observable, P).
backend_property(P) :- am(predictable, P).
backend_property(P) :- kr(objectActedOn, P).
backend_property(P) :- hm(trajectory, P).
backend_property(P) :- hm(hasCluster, P).
backend_property(P) :- hm(ofModel, P).
backend_property(P) :- hm(clusterId, P).

:- begin_tests(knowrob2_backends, [ condition((knowrob2_built, howmodels_binary(_))),
                                    setup(setup_backends),
                                    cleanup(cleanup_backends) ]).

%   Each file into each backend (after owl/howmodels.owl, which declares the project's
%   properties): no error while loading, and each predicate answers from the backend with as
%   many triples as the file holds, which for the model files includes the cluster membership
%   (hm:hasCluster, hm:ofModel, hm:clusterId) and the model's spec.
test(learned_owl_loads_and_answers,
     [forall(( backend_file(File, Fmt, Facts), File \== dir, member(Backend, ['Prolog:rdf_db', 'Redland']) ))]) :-
    repo_dir(Repo),
    atom_concat(Repo, '/owl/howmodels.owl', TBox),
    knowrob2_data_settings([TBox-'rdf-xml', File-Fmt], Backend, Settings),
    get_time(T0),
    knowrob2_run(Settings, [], _, Exit0, _),
    get_time(T1),
    Load is T1 - T0,
    findall(Q, ( member(P-_, Facts), format(string(Q), "'~w'(S, O)", [P]) ), Queries),
    knowrob2_run(Settings, Queries, Blocks, Exit, Preamble),
    delete_file(Settings),
    file_base_name(File, Base),
    size_file(File, Bytes),
    format(user_error, "knowrob2: ~w (~D bytes) into ~w: ~2f s to load and exit~n", [Base, Bytes, Backend, Load]),
    assertion(Exit0 == exit(0)),
    assertion(Exit == exit(0)),
    forall(( member(L, Preamble), load_problem(L) ), assertion(L == no_problem)),
    forall(nth1(I, Facts, P-N),
           ( nth1(I, Blocks, B),
             block_yes(B, Yes),
             assertion(Yes-P == N-P) )).

:- end_tests(knowrob2_backends).

%   What KnowRob prints when it cannot load a file as it is.
load_problem(L) :-
    (   sub_string(L, _, _, _, "[error]")
    ;   sub_string(L, _, _, _, "raptor")
    ;   sub_string(L, _, _, _, "Failed")
    ),
    !.

		 /*******************************
		 *     THE REAL RECORDINGS      *
		 *******************************/

:- begin_tests(knowrob2_mocap, [ condition((knowrob2_built, ue_adl_dir(_))),
                                 setup(run_scenario(mocap)),
                                 cleanup(cleanup_scenario(mocap)) ]).

test(the_terminal_answered_every_query) :-
    check_terminal(mocap).
test(learned_cluster_of_recorded_movements) :-
    check_clusters(mocap).
test(cluster_selected_from_the_context) :-
    check_selected(mocap).
test(mean_trajectory_of_each_cluster) :-
    check_means(mocap).
test(learned_rules_as_subclasses) :-
    check_subclasses(mocap).
test(predictions_from_whole_and_partial_trajectories) :-
    check_predictions(mocap).
test(conjunction_of_knowrob_data_and_the_reasoner) :-
    check_conjunction(mocap).
test(bad_input_no_and_errors_no_crash) :-
    check_bad_input(mocap).

:- end_tests(knowrob2_mocap).

		 /*******************************
		 *        SOMA'S VOCABULARY     *
		 *******************************/

%   The simulator's Reaching actions described the SOMA way (soma_data.pl), with DUL, SOMA and
%   SOMA-HOME loaded before the knowledge base into KnowRob too: the model learned from them
%   answers every relation, its cluster classes under dul:Action and, through the mirrored DUL
%   hierarchy, dul:Event, and a conjunction of KnowRob's data (soma:involvesArtifact) and the
%   reasoner.
:- begin_tests(knowrob2_soma, [ condition((knowrob2_built, howmodels_binary(_), soma_ontologies(_))),
                                setup(run_scenario(soma)),
                                cleanup(cleanup_scenario(soma)) ]).

test(the_terminal_answered_every_query) :-
    check_terminal(soma).
test(learned_cluster_of_recorded_actions) :-
    check_clusters(soma).
test(cluster_selected_from_the_context) :-
    check_selected(soma).
test(mean_trajectory_of_each_cluster) :-
    check_means(soma).
test(learned_rules_as_subclasses_of_soma_classes) :-
    check_subclasses(soma).
test(predictions_from_whole_and_partial_trajectories) :-
    check_predictions(soma).
test(conjunction_of_knowrob_data_and_the_reasoner) :-
    check_conjunction(soma).
test(bad_input_no_and_errors_no_crash) :-
    check_bad_input(soma).

:- end_tests(knowrob2_soma).
