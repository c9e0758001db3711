:- module(test_soma, []).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module('../how_models').
:- use_module(prereq).
:- use_module(gen_segments).
:- use_module(soma_data).
:- use_module(knowrob2_terminal, [howmodels_binary/1, synth_episodes/2]).

/** <module> SOMA's vocabulary: a SOMA/DUL-described training set

The simulator's episodes (`howmodels synth`, the data of `make demo`) learned twice: with the
paper's listing on the paper's vocabulary (`knowrob:Reaching`, `objectActedOn`,
`bodyPartsUsed`), and with the real DUL, SOMA and SOMA-HOME loaded, on the same Reaching actions
described the SOMA way (soma_data.pl: a `dul:Action` that `dul:executesTask` a `soma:Reaching`,
`soma:involvesArtifact` the object, `soma:involvesEffector` the hand) with the model's
`forAction` the restriction `dul:executesTask some soma:Reaching` and SOMA's properties as
observables. Both learn the same clusters and the same rules (observables mapped); the SOMA
model's learned OWL is written with SOMA's classes (its cluster classes under `dul:Action` and
the restriction, its rules' values SOMA's classes where the data used them) and selects for a
SOMA context what the paper's model selects for the same context.
*/

:- dynamic paper/2.                     % Key, Value

setup_soma :-
    retractall(paper(_, _)),
    soma_ontologies(Ontologies),
    tmp_file(soma, Dir),
    make_directory(Dir),
    assertz(paper(dir, Dir)),
    synth_episodes(Dir, Episodes),
    kb_open([]),
    kb_load_tum(Episodes),
    paper_listing,
    model_rules(reachTrajModel, Rules),
    assertz(paper(rules, Rules)),
    model_clusters(reachTrajModel, Clusters),
    assertz(paper(clusters, Clusters)),
    forall(( member(O, ['Cup', 'DinnerPlate', 'Drawer', 'SilverwarePiece']), member(H, ['LeftHand', 'RightHand']) ),
           ( select_trajectory(reachTrajModel, [objectActedOn=O, bodyPartsUsed=H], C, _),
             cluster_id(reachTrajModel, C, Id),
             assertz(paper(select(O, H), Id)) )),
    paper_actions(Acts),
    length(Acts, N),
    assertz(paper(actions, N)),
    kb_open([knowrob_namespace('http://knowrob.org/kb/knowrob.owl#')]),   % KnowRob 2's
    forall(member(F, Ontologies), kb_load(F)),
    assert_soma_actions(Acts),
    soma_listing.

cleanup_soma :-
    (   paper(dir, Dir) -> delete_directory_and_contents(Dir) ; true ),
    retractall(paper(_, _)),
    kb_close.

%   The rules as sorted Conditions-ClusterId, conditions sorted and named by the paper's
%   observables.
model_rules(M, Rules) :-
    findall(Cs-Id,
            ( action_model_rule(M, Cs0, C),
              maplist(paper_condition, Cs0, Cs1),
              msort(Cs1, Cs),
              cluster_id(M, C, Id) ),
            Rules0),
    msort(Rules0, Rules).

paper_condition(O0=V, O=V) :-
    (   soma_observable(P, O), soma(O0, P)
    ->  true
    ;   O = O0
    ).

model_clusters(M, Clusters) :-
    findall(Id-Size, ( action_model_cluster(M, _, Info), memberchk(id(Id), Info), memberchk(size(Size), Info) ), C0),
    msort(C0, Clusters).

cluster_id(M, C, Id) :-
    action_model_cluster(M, C, Info),
    memberchk(id(Id), Info),
    !.

:- begin_tests(soma, [ condition((soma_ontologies(_), howmodels_binary(_))),
                       setup(setup_soma),
                       cleanup(cleanup_soma) ]).

test(the_soma_described_training_set) :-
    action_model_status(somaReachModel, Status),
    assertion(Status == learned),
    paper(actions, N),
    aggregate_all(sum(I), ( action_model_cluster(somaReachModel, _, Info), memberchk(instances(I), Info) ), NI),
    assertion(NI == N),
    soma('Reaching', Reaching),
    assertion(owl_has(Reaching, rdfs:subClassOf, _)).     % SOMA's own hierarchy is loaded

test(same_clusters_and_rules_as_the_paper_vocabulary) :-
    model_clusters(somaReachModel, Clusters),
    paper(clusters, PaperClusters),
    assertion(Clusters == PaperClusters),
    model_rules(somaReachModel, Rules),
    paper(rules, PaperRules),
    assertion(Rules == PaperRules).

test(learned_owl_in_soma_classes) :-
    dul('Action', Action),
    dul(executesTask, Executes),
    soma('Reaching', Reaching),
    forall(action_model_cluster(somaReachModel, C, _),
           ( assertion(owl_has(C, rdfs:subClassOf, Action)),
             assertion(( owl_has(C, rdfs:subClassOf, R), owl_has(R, owl:onProperty, Executes),
                         owl_has(R, owl:someValuesFrom, Reaching) )) )),
    % a rule on the object: SOMA's Cup, the class the data's objects have
    soma('Cup', Cup),
    soma(involvesArtifact, Artifact),
    once(( action_model_rule(somaReachModel, Cs, Cluster), memberchk(_='Cup', Cs) )),
    format(atom(Q), "ASK { ?rule rdfs:subClassOf <~w> ; owl:equivalentClass/owl:intersectionOf/rdf:rest*/rdf:first ?r . ?r owl:onProperty <~w> ; owl:someValuesFrom <~w> }",
           [Cluster, Artifact, Cup]),
    kb_sparql(Q, row(Yes)),
    assertion(Yes == true^^'http://www.w3.org/2001/XMLSchema#boolean').

test(select_from_a_soma_context, [forall(paper(select(O, H), Id))]) :-
    soma(involvesArtifact, Artifact),
    soma(involvesEffector, Effector),
    (   soma(O, SO), owl_has(SO, type, 'Class') -> true ; atom_concat('http://knowrob.org/kb/knowrob.owl#', O, SO) ),
    atom_concat('http://knowrob.org/kb/knowrob.owl#', H, SH),
    select_trajectory(somaReachModel, [Artifact=SO, Effector=SH], C, _),
    cluster_id(somaReachModel, C, Id2),
    assertion(Id2 == Id).

:- end_tests(soma).
