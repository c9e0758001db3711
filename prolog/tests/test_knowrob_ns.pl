:- module(test_knowrob_ns, []).
:- use_module(library(plunit)).
:- use_module(prereq).
:- use_module(library(lists)).
:- use_module(library(semweb/rdf_db), [rdf_has/3, rdf_load/2, rdf/4, rdf_unload_graph/1]).
:- use_module('../how_models').
:- use_module(sparql_servers).
:- use_module(gen_segments).

/** <module> The knowrob.org namespace, the alignment file, and AM-EvA's Prediction queries

  - the paper's listing, verbatim, on data written under the paper's namespace, under
    knowrob.org's and a mix (files saved by kb_save/1 in each and loaded together), with the
    knowledge base set to either namespace: the same rules and the same choices, answers in the
    knowledge base's namespace;
  - owl/knowrob-alignment.owl states an equivalence for every class and property of the
    paper-era KnowRob ontology that knowrob-hydro.owl has too;
  - Prediction individuals asked and read with owl_has/3, kb_sparql/2 and rdf_has/3, and kept
    right when the model relearns.
*/

paper_ns('http://ias.cs.tum.edu/kb/knowrob.owl#').
org_ns('http://knowrob.org/kb/knowrob.owl#').

ns_term(paper, NS) :- paper_ns(NS).
ns_term(org, NS) :- org_ns(NS).

%   The generated data set saved as Turtle, written under namespace Which.
data_file(Which, Batch, File) :-
    ns_term(Which, NS),
    test_kb_open([knowrob_namespace(NS)]),
    tmp_file_stream(text, Seg, S), close(S),
    write_reaching_segments(Seg, 10, Batch),
    kb_load_segments(Seg),
    tmp_file_stream(text, F0, S1), close(S1),
    file_name_extension(F0, ttl, File),
    kb_save(File),
    kb_close.

%   The listing on Files in a knowledge base set to Which; Rules sorted.
listing_on(Which, Files, Rules, Choices) :-
    ns_term(Which, NS),
    test_kb_open([knowrob_namespace(NS)]),
    maplist(kb_load, Files),
    paper_listing,
    action_model_status(reachTrajModel, learned),
    findall(Cs-Id, ( action_model_rule(reachTrajModel, Cs0, C), msort(Cs0, Cs), cluster_id(C, Id) ), Rules0),
    msort(Rules0, Rules),
    findall(Id, ( family_context(_, Ctx), select_trajectory(reachTrajModel, Ctx, C, _), cluster_id(C, Id) ), Choices).

cluster_id(C, Id) :-
    action_model_cluster(reachTrajModel, C, Info),
    memberchk(id(Id), Info).

:- begin_tests(knowrob_namespaces, [cleanup(kb_close)]).

test(same_model_under_either_namespace_and_a_mix) :-
    data_file(paper, 0, P0), data_file(paper, 1, P1),
    data_file(org, 0, O0), data_file(org, 1, O1),
    listing_on(paper, [P0, P1], Rules, Choices),
    Rules \== [],
    length(Choices, 3),
    forall(member(Which-Files, [ org-[O0, O1], paper-[O0, O1], org-[P0, P1],
                                 paper-[P0, O1], org-[O0, P1] ]),
           ( listing_on(Which, Files, R, C),
             assertion(R == Rules),
             assertion(C == Choices) )),
    % answers in the knowledge base's namespace; in a mix, each action keeps its own
    findall(X, owl_has(X, type, 'Reaching'), Mixed), length(Mixed, 30),
    listing_on(org, [O0, O1], _, _),
    org_ns(Org), atom_concat(Org, 'Reaching', OrgReaching),
    findall(X, owl_has(X, type, 'Reaching'), Xs), length(Xs, 60),
    forall(member(X, Xs), owl_has(X, 'http://www.w3.org/1999/02/22-rdf-syntax-ns#type', OrgReaching)),
    kb_short(OrgReaching, Short), Short == 'Reaching',
    kb_option(knowrob_namespace(NS)), NS == Org.

test(data_in_the_other_namespace_and_contexts_as_iris) :-
    data_file(org, 0, O0),
    test_kb_open([]),                                 % the paper's namespace
    kb_option(knowrob_namespace(NS)), paper_ns(NS),
    kb_load(O0),
    paper_listing,
    action_model_status(reachTrajModel, learned),
    org_ns(Org), atom_concat(Org, 'Cup', OrgCup), atom_concat(Org, 'objectActedOn', OrgObj),
    atom_concat(NS, 'Cup', PaperCup),
    select_trajectory(reachTrajModel, [objectActedOn='Cup', bodyPartsUsed='LeftHand'], C1, _),
    select_trajectory(reachTrajModel, [OrgObj=OrgCup, bodyPartsUsed='LeftHand'], C2, _),
    select_trajectory(reachTrajModel, [objectActedOn=PaperCup, bodyPartsUsed='LeftHand'], C3, _),
    C1 == C2, C2 == C3,
    % the learned OWL speaks the knowledge base's namespace
    kb_sparql("SELECT (COUNT(?r) AS ?n) WHERE { ?r owl:someValuesFrom knowrob:Cup }", row(N^^_)),
    N > 0.

test(bad_namespace, [throws(error(domain_error(knowrob_namespace, 'http://example.org/kb#'), _))]) :-
    kb_set_option(knowrob_namespace('http://example.org/kb#')).

test(bad_namespace_leaves_the_open_store) :-
    test_kb_open([]),
    owl_assert(kept_1, type, 'Cup'),
    catch(kb_open([knowrob_namespace('http://example.org/kb#')]), E, true),
    assertion(subsumes_term(error(domain_error(_, 'http://example.org/kb#'), _), E)),
    owl_has(kept_1, type, 'Cup').

:- end_tests(knowrob_namespaces).

%   The alignment file against the two ontologies (../shared/ontologies).
shared_file(Rel, File) :-
    module_property(test_knowrob_ns, file(F)),
    file_directory_name(F, Tests),
    atomic_list_concat([Tests, '/../../../shared/ontologies/', Rel], F0),
    absolute_file_name(F0, File).

alignment_runnable :-
    shared_file('knowrob.owl', A), shared_file('knowrob-hydro.owl', B),
    (   exists_file(A), exists_file(B)
    ->  true
    ;   format(string(What), "test_knowrob_ns: the KnowRob ontologies ~w and ~w", [A, B]),
        missing_prerequisite(What)
    ).

declared(G, NS, Type, L) :-
    rdf(I, 'http://www.w3.org/1999/02/22-rdf-syntax-ns#type', Type, G),
    atom(I), atom_concat(NS, L, I), L \== ''.

kind('http://www.w3.org/2002/07/owl#Class', 'http://www.w3.org/2002/07/owl#equivalentClass').
kind('http://www.w3.org/2002/07/owl#ObjectProperty', 'http://www.w3.org/2002/07/owl#equivalentProperty').
kind('http://www.w3.org/2002/07/owl#DatatypeProperty', 'http://www.w3.org/2002/07/owl#equivalentProperty').

:- begin_tests(knowrob_alignment, [condition(alignment_runnable),
                                   cleanup(forall(member(G, [kr_paper, kr_org, kr_align]), rdf_unload_graph(G)))]).

test(every_shared_term_is_aligned) :-
    shared_file('knowrob.owl', A), shared_file('knowrob-hydro.owl', B),
    module_property(test_knowrob_ns, file(F)), file_directory_name(F, Tests),
    atom_concat(Tests, '/../../owl/knowrob-alignment.owl', Al0), absolute_file_name(Al0, Al),
    rdf_load(A, [graph(kr_paper), silent(true)]),
    rdf_load(B, [graph(kr_org), silent(true)]),
    rdf_load(Al, [graph(kr_align), silent(true)]),
    paper_ns(P), org_ns(O),
    findall(Rel-L, ( kind(T, Rel), declared(kr_paper, P, T, L), declared(kr_org, O, T, L) ), Want0),
    sort(Want0, Want),
    length(Want, NW), NW > 1000,
    findall(Rel-L, ( kind(_, Rel), rdf(X, Rel, Y, kr_align), atom_concat(P, L, X), atom_concat(O, L, Y) ), Have0),
    sort(Have0, Have),
    aggregate_all(count, ( member(Rel, ['http://www.w3.org/2002/07/owl#equivalentClass',
                                        'http://www.w3.org/2002/07/owl#equivalentProperty']),
                           rdf(_, Rel, _, kr_align) ), NAll),
    length(Have, NH),
    assertion(Have == Want),
    assertion(NAll =:= NH),                            % nothing but same-name equivalences
    forall(member(L, ['Reaching', 'Cup', 'LeftHand', 'TimePoint']),
           assertion(memberchk('http://www.w3.org/2002/07/owl#equivalentClass'-L, Have))),
    forall(member(L, [objectActedOn, bodyPartsUsed, startTime]),
           assertion(memberchk('http://www.w3.org/2002/07/owl#equivalentProperty'-L, Have))).

:- end_tests(knowrob_alignment).

		 /*******************************
		 *   AM-EvA'S PREDICTIONS       *
		 *******************************/

am(L, I) :- atom_concat('http://ias.cs.tum.edu/kb/actionmodel.owl#', L, I).

setup_predictions :-
    test_kb_open([]),
    tmp_file_stream(text, File, S), close(S),
    write_reaching_segments(File, 12),
    kb_load_segments(File),
    paper_listing.

%   Pred a Prediction asking reachTrajModel for Node (Prop: forSituation or forAction).
ask(Pred, Model, Prop, Node) :-
    owl_assert(Pred, type, 'Prediction'),
    owl_assert(Pred, byActionmodel, Model),
    owl_assert(Pred, Prop, Node).

:- begin_tests(predictions, [setup(setup_predictions), cleanup(kb_close)]).

test(for_situation_gives_the_selected_cluster_and_its_mean) :-
    select_trajectory(reachTrajModel, [objectActedOn='Cup', bodyPartsUsed='LeftHand'], C, Mean),
    owl_assert(sit_cup, objectActedOn, 'Cup'),
    owl_assert(sit_cup, bodyPartsUsed, 'LeftHand'),
    ask(pred_cup, reachTrajModel, forSituation, sit_cup),
    owl_has(pred_cup, toAction, C1),
    C1 == C,
    owl_has(pred_cup, withProbability, P^^_), P > 0.5, P =< 1.0,
    owl_has(C1, 'trajectory-Mean', Lex^^_),                 % the mean through the literal
    split_string(Lex, ",", " ", Points),
    length(Mean, NM), length(Points, NM),
    % SPARQL
    kb_sparql("SELECT ?c ?p WHERE { inst:pred_cup am:toAction ?c ; am:withProbability ?p }", row(C2, P2^^_)),
    C2 == C, P2 =:= P,
    kb_sparql("SELECT ?m WHERE { ?pr a am:Prediction ; am:toAction ?c . ?c hm:trajectory-Mean ?m }", row(M^^_)),
    M == Lex,
    % rdf_db, as KnowRob code reads it
    kb_to_rdf_db,
    am(toAction, TA), am(withProbability, WP),
    kb_short(PredIRI, pred_cup),
    rdf_has(PredIRI, TA, C3), C3 == C,
    rdf_has(PredIRI, WP, literal(type(_, PA))), atom_number(PA, P3), P3 =:= P.

test(for_action_with_a_context) :-
    select_trajectory(reachTrajModel, [objectActedOn='DinnerPlate', bodyPartsUsed='RightHand'], C, _),
    owl_assert(plate_9, type, 'DinnerPlate'),
    owl_assert(hand_9, type, 'RightHand'),
    owl_assert(new_reach_9, type, 'Reaching'),
    owl_assert(new_reach_9, objectActedOn, plate_9),
    owl_assert(new_reach_9, bodyPartsUsed, hand_9),
    ask(pred_9, reachTrajModel, forAction, new_reach_9),
    owl_has(pred_9, toAction, C1),
    C1 == C.

test(for_action_with_a_trajectory_gives_the_situation) :-
    classify_trajectory(reachTrajModel, 'Reaching_101', C),
    ask(pred_traj, reachTrajModel, forAction, 'Reaching_101'),
    owl_has(pred_traj, toAction, C1), C1 == C,
    owl_has(pred_traj, toSituation, Sit),
    owl_has(Sit, objectActedOn, O), kb_short(O, OS), OS == 'DinnerPlate',
    owl_has(Sit, bodyPartsUsed, H), kb_short(H, HS), HS == 'RightHand',
    owl_has(pred_traj, withProbability, P^^_), P > 0.5,
    kb_sparql("SELECT ?o WHERE { inst:pred_traj am:toSituation ?s . ?s knowrob:objectActedOn ?o }", row(O2)),
    O2 == O.

test(answers_follow_a_relearn) :-
    owl_assert(sit_n, objectActedOn, 'Napkin'),
    ask(pred_n, reachTrajModel, forSituation, sit_n),
    owl_has(pred_n, toAction, C0),
    select_trajectory(reachTrajModel, [objectActedOn='Napkin'], C0, _),
    % one cluster only: every answer is now that cluster
    kb_set_option(relative_floor(10.0)),
    action_model_learn(reachTrajModel),
    aggregate_all(count, action_model_cluster(reachTrajModel, _, _), 1),
    action_model_cluster(reachTrajModel, Only, _),
    findall(C, owl_has(pred_n, toAction, C), Cs), Cs == [Only],
    findall(C, owl_has(pred_traj, toAction, C), Ct), Ct == [Only],
    findall(P, owl_has(pred_n, withProbability, P), [_]),
    kb_sparql("SELECT (COUNT(?c) AS ?n) WHERE { ?p am:toAction ?c }", row(N^^_)),
    aggregate_all(count, owl_has(_, type, 'Prediction'), N),
    % back to the default floor: the answers come back
    kb_set_option(relative_floor(0.12)),
    action_model_learn(reachTrajModel),
    owl_has(pred_n, toAction, C2),
    select_trajectory(reachTrajModel, [objectActedOn='Napkin'], C2, _),
    aggregate_all(count, action_model_cluster(reachTrajModel, _, _), K), K >= 3,
    findall(C, owl_has(pred_traj, toAction, C), [Ct2]),
    classify_trajectory(reachTrajModel, 'Reaching_101', Ct2).

test(a_failed_learning_replaces_the_answers_by_why, [nondet]) :-
    owl_has(pred_n, toAction, _),
    owl_retract(reachTraj, hasValue, 'Reaching'),           % the spec changes: relearn ...
    owl_assert(reachTraj, hasValue, 'LoweringAnObject'),   % ... on no data: it fails
    action_model_status(reachTrajModel, failed(_)),
    \+ owl_has(pred_n, toAction, _),
    \+ owl_has(pred_n, withProbability, _),
    owl_has(pred_n, predictionError, Why^^_),
    sub_string(Why, _, _, _, "no training instances"),
    owl_retract(reachTraj, hasValue, 'LoweringAnObject'),
    owl_assert(reachTraj, hasValue, 'Reaching'),           % learned again: answered again
    action_model_status(reachTrajModel, learned),
    owl_has(pred_n, toAction, C),
    select_trajectory(reachTrajModel, [objectActedOn='Napkin'], C, _),
    \+ owl_has(pred_n, predictionError, _).

test(no_answer_says_why, [nondet]) :-
    ask(pred_x, noSuchModel, forSituation, sit_n),
    \+ owl_has(pred_x, toAction, _),
    owl_has(pred_x, predictionError, Why^^_),
    sub_string(Why, _, _, _, "noSuchModel"),
    owl_retract(pred_x, type, 'Prediction'),
    \+ owl_has(pred_x, predictionError, _).

:- end_tests(predictions).
