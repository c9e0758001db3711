:- module(test_paper, []).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module('../how_models').
:- use_module(gen_segments).
:- use_module(prereq).
:- use_module(sparql_servers).

/** <module> The paper's listing (section V), verbatim, on a generated data set

On the backend `HOWMODELS_TEST_BACKEND` names (memory by default; `oxigraph` or `virtuoso`: a
fresh graph on that server, see sparql_servers.pl).
*/

setup_paper :-
    test_kb_open([]),
    tmp_file_stream(text, File, S), close(S),
    write_reaching_segments(File, 12),
    kb_load_segments(File),
    paper_listing.

:- begin_tests(paper_listing, [setup(setup_paper), cleanup(kb_close)]).

test(learned_after_the_listing) :-
    action_model_status(reachTrajModel, learned),
    action_model(M),
    M == 'http://howmodels.org/kb/instance#reachTrajModel'.

test(training_set_from_the_restriction, [nondet]) :-
    findall(X, owl_has(X, type, 'Reaching'), Xs),
    length(Xs, 36),
    action_model_cluster(reachTrajModel, _, Info),
    memberchk(id(_), Info).

test(rules_in_short_names) :-
    findall(Cs-C, action_model_rule(reachTrajModel, Cs, C), Rules),
    Rules \== [],
    forall(member(Cs-C, Rules),
           ( forall(member(O=V, Cs), (atom(O), atom(V))),
             owl_has(C, subClassOf, 'TrajectoryCluster') )),
    once(( member(Cs-_, Rules), memberchk(objectActedOn='Cup', Cs) ; member(Cs-_, Rules), memberchk(bodyPartsUsed='RightHand', Cs) )).

test(three_contexts_three_clusters) :-
    findall(C, ( family_context(_, Ctx), select_trajectory(reachTrajModel, Ctx, C, _) ), Cs),
    sort(Cs, Distinct),
    length(Distinct, 3).

test(select_agrees_with_classify, [forall(between(0, 2, F))]) :-
    family_context(F, Ctx),
    select_trajectory(reachTrajModel, Ctx, C, Mean),
    length(Mean, N), N > 10,
    Mean = [[X,_,_]|_], float(X),
    family_points(F, Pts),
    classify_trajectory(reachTrajModel, Pts, C2),
    C2 == C.

test(context_with_prefixed_names) :-
    select_trajectory(reachTrajModel, [objectActedOn='Cup', bodyPartsUsed='LeftHand'], C1, _),
    select_trajectory(reachTrajModel, [knowrob:objectActedOn=knowrob:'Cup'], C2, _),
    C1 == C2.

test(context_by_individual) :-
    select_trajectory(reachTrajModel, [objectActedOn='Cup', bodyPartsUsed='LeftHand'], C1, _),
    owl_assert(my_cup, type, 'Cup'),
    owl_assert(my_hand, type, 'LeftHand'),
    select_trajectory(reachTrajModel, [objectActedOn=my_cup, bodyPartsUsed=my_hand], C2, _),
    C1 == C2.

test(predict_context) :-
    family_points(1, Pts),
    predict_context(reachTrajModel, Pts, D),
    memberchk(objectActedOn=Vs, D),
    memberchk('DinnerPlate'-P, Vs),
    P > 0.5.

test(classify_an_individual) :-
    select_trajectory(reachTrajModel, [objectActedOn='Cup', bodyPartsUsed='LeftHand'], C, _),
    classify_trajectory(reachTrajModel, 'Reaching_1', C2),
    C2 == C.

test(learned_classes_are_triples) :-
    aggregate_all(count, action_model_cluster(reachTrajModel, _, _), N),
    N >= 3,
    aggregate_all(count, owl_has(_, subClassOf, 'TrajectoryCluster'), N),
    aggregate_all(count,
                  kb_sparql("SELECT ?c WHERE { ?c <http://www.w3.org/2000/01/rdf-schema#subClassOf> <http://howmodels.org/ontology/howmodels.owl#TrajectoryCluster> }", _),
                  N),
    aggregate_all(count, kb_sparql("SELECT ?c WHERE { ?c rdfs:subClassOf hm:TrajectoryCluster }", _), N),
    kb_sparql("SELECT ?x ?o WHERE { ?x a knowrob:Reaching ; knowrob:objectActedOn ?o } LIMIT 1", row(X, O)),
    atom(X), atom(O).

test(new_data_makes_stale_then_relearns) :-
    family_points(0, Pts),
    points_lex(Pts, Lex),
    owl_assert(extra_reach, type, 'Reaching'),
    owl_assert(extra_reach, trajectory, Lex^^hm:trajectory),
    owl_assert(extra_reach, objectActedOn, knowrob:'Cup'),
    action_model_status(reachTrajModel, stale),
    select_trajectory(reachTrajModel, [objectActedOn='Cup'], _, _),
    action_model_status(reachTrajModel, learned),
    (   knowrob_file(new_data_makes_stale_then_relearns, KnowRob)
    ->  kb_load(KnowRob),                                % classes typed owl:Class now
        select_trajectory(reachTrajModel, [objectActedOn='Cup'], _, _),
        action_model_status(reachTrajModel, learned)     % values still read as class names
    ;   true
    ),
    findall(X, owl_has(X, type, 'Reaching'), Xs),
    length(Xs, 37).

:- end_tests(paper_listing).

setup_data :-
    test_kb_open([]),
    tmp_file_stream(text, File, S), close(S),
    write_reaching_segments(File, 12),
    kb_load_segments(File).

conj_list((A, B), [A|Bs]) :- !, conj_list(B, Bs).
conj_list(A, [A]).

:- begin_tests(paper_listing_lines, [setup(setup_data), cleanup(kb_close)]).

%   The listing's own lines (gen_segments:paper_listing/0, verbatim), one by one: after each of
%   the first seven the model is not learned (after the seventh it lacks only its
%   predictable), after the eighth it is.
test(learned_at_the_eighth_line, [nondet]) :-
    clause(gen_segments:paper_listing, Body),
    conj_list(Body, Lines),
    length(Lines, 8),
    append(Seven, [Eighth], Lines),
    forall(nth1(I, Seven, Line),
           ( call(gen_segments:Line),
             action_model_status(reachTrajModel, S),
             (   S \== learned
             ->  true
             ;   format(user_error, "learned after line ~d: ~q~n", [I, Line]), fail
             ) )),
    action_model_status(reachTrajModel, incomplete(Missing)),
    Missing \== [],
    Eighth = owl_assert(_, predictable, _),
    call(gen_segments:Eighth),
    action_model_status(reachTrajModel, learned).

:- end_tests(paper_listing_lines).

points_lex(Pts, Lex) :-
    maplist([[X,Y,Z], S]>>format(string(S), "~w ~w ~w", [X,Y,Z]), Pts, Ss),
    atomic_list_concat(Ss, ', ', A),
    atom_string(A, Lex).
