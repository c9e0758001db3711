:- module(test_sparql_update, []).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(readutil)).
:- use_module('../how_models').
:- use_module(sparql_servers).
:- use_module(prereq).
:- use_module(gen_segments).
:- use_module(backends).

/** <module> kb_sparql_update/1,2 on every backend, the model trigger seeing what it changed

On a handle of each backend (memory and RocksDB in the memory run, the server of a server
run, see backends.pl): the update forms change the knowledge base's default graph (on a server
its graph); an update that completes a spec learns the model, one that changes a spec
relearns it, one that adds training data makes it stale and the next query relearns it, one
that adds a prediction answers it, as owl_assert/3 does.
*/

%   Runs Goal on a fresh handle of each backend, closed and removed after.
:- meta_predicate on_each(1).
on_each(Goal) :-
    forall(handle_backend(B),
           (   backend_options(B, Options, Cleanup)
           ->  setup_call_cleanup(kb_open(Options, KB),
                                  call(Goal, KB),
                                  ( catch(kb_close(KB), _, true), Cleanup ))
           ;   true                     % RocksDB missing: logged, or a failure in CI
           )).

segments(KB, Per, Batch) :-
    tmp_file_stream(text, F, S), close(S),
    write_reaching_segments(F, Per, Batch),
    kb_load_segments(KB, F),
    delete_file(F).

instances(KB, N) :-
    kb_sparql(KB, "SELECT ?n WHERE { inst:reachTrajModel hm:trainingSize ?n }", row(N^^_)).

:- begin_tests(sparql_update, [setup(test_kb_open([])), cleanup(kb_close)]).

test(insert_delete_and_modify) :-
    on_each(insert_delete_modify).

insert_delete_modify(KB) :-
    kb_sparql_update(KB, "INSERT DATA { inst:c1 a knowrob:Cup . inst:c1 rdfs:label \"one\" . inst:c2 a knowrob:Cup }"),
    kb_size(KB, 3),
    assertion(owl_has(KB, c1, label, "one"^^_)),
    kb_sparql_update(KB, "DELETE DATA { inst:c2 a knowrob:Cup }"),
    kb_size(KB, 2),
    assertion(\+ owl_has(KB, c2, _, _)),
    kb_sparql_update(KB, "DELETE { ?c rdfs:label ?l } INSERT { ?c rdfs:label \"renamed\" } WHERE { ?c rdfs:label ?l }"),
    assertion(owl_has(KB, c1, label, "renamed"^^_)),
    assertion(\+ owl_has(KB, c1, label, "one"^^_)),
    % two operations in one call, DELETE WHERE among them
    kb_sparql_update(KB, "INSERT DATA { inst:c3 a knowrob:Cup } ; DELETE WHERE { inst:c1 ?p ?o }"),
    findall(S, owl_has(KB, S, _, _), Ss),
    assertion(Ss == ['http://howmodels.org/kb/instance#c3']),
    kb_sparql_update(KB, "CLEAR DEFAULT"),
    kb_size(KB, 0).

test(an_update_that_completes_a_spec_learns_it) :-
    on_each(completes_a_spec).

completes_a_spec(KB) :-
    segments(KB, 12, 0),
    kb_sparql_update(KB, "INSERT DATA {
        inst:reachTrajModel a am:ActionModel ; am:forAction inst:reachTraj ;
            am:observable knowrob:objectActedOn, knowrob:bodyPartsUsed ;
            am:predictable hm:trajectory-Mean .
        inst:reachTraj a owl:Restriction ; owl:onProperty rdf:type ; owl:hasValue knowrob:Reaching }"),
    % learned by the update itself: the stored model is there before any query
    assertion(instances(KB, 36)),
    assertion(action_model_status(KB, reachTrajModel, learned)).

test(an_update_that_changes_a_spec_relearns_it) :-
    on_each(changes_a_spec).

changes_a_spec(KB) :-
    segments(KB, 12, 0),
    listing_on(KB),
    Json = "SELECT ?j WHERE { inst:reachTrajModel hm:actionModelJson ?j }",
    kb_sparql(KB, Json, row(J0^^_)),
    assertion(sub_string(J0, _, _, _, "bodyPartsUsed")),
    kb_sparql_update(KB, "DELETE DATA { inst:reachTrajModel am:observable knowrob:bodyPartsUsed }"),
    % relearned by the update: the stored rules name objectActedOn only
    kb_sparql(KB, Json, row(J^^_)),
    assertion(\+ sub_string(J, _, _, _, "bodyPartsUsed")),
    assertion(sub_string(J, _, _, _, "objectActedOn")),
    assertion(action_model_status(KB, reachTrajModel, learned)).

test(an_update_that_adds_training_data_makes_the_model_stale) :-
    on_each(adds_training_data).

adds_training_data(KB) :-
    segments(KB, 12, 0),
    listing_on(KB),
    assertion(instances(KB, 36)),
    tmp_file_stream(text, F, S), close(S),
    write_reaching_segments(F, 2, 1),
    % six more action individuals, as N-Triples lines in one INSERT DATA
    tmp_file(nt, Nt0), atom_concat(Nt0, '.nt', Nt),
    setup_call_cleanup(kb_open([memory], Scratch),
                       ( kb_load_segments(Scratch, F), kb_save(Scratch, Nt) ),
                       kb_close(Scratch)),
    delete_file(F),
    read_file_to_string(Nt, Data, []),
    delete_file(Nt),
    format(string(U), "INSERT DATA { ~w }", [Data]),
    kb_sparql_update(KB, U),
    assertion(action_model_status(KB, reachTrajModel, stale)),
    select_trajectory(KB, reachTrajModel, [objectActedOn='Cup', bodyPartsUsed='LeftHand'], _, _),
    assertion(instances(KB, 42)),
    assertion(action_model_status(KB, reachTrajModel, learned)).

test(an_update_that_adds_a_prediction_answers_it) :-
    on_each(adds_a_prediction).

adds_a_prediction(KB) :-
    segments(KB, 12, 0),
    listing_on(KB),
    select_trajectory(KB, reachTrajModel, [objectActedOn='Cup', bodyPartsUsed='LeftHand'], Cluster, _),
    kb_sparql_update(KB, "INSERT DATA {
        inst:sit1 knowrob:objectActedOn knowrob:Cup ; knowrob:bodyPartsUsed knowrob:LeftHand .
        inst:pred1 a am:Prediction ; am:byActionmodel inst:reachTrajModel ; am:forSituation inst:sit1 }"),
    assertion(owl_has(KB, pred1, toAction, Cluster)),
    assertion(owl_has(KB, pred1, withProbability, _)).

test(kb_sparql_update_on_the_default_knowledge_base) :-
    kb_sparql_update("INSERT DATA { inst:d1 a knowrob:Cup }"),
    assertion(owl_has(d1, type, 'http://ias.cs.tum.edu/kb/knowrob.owl#Cup')),
    kb_sparql_update("DELETE DATA { inst:d1 a knowrob:Cup }"),
    assertion(\+ owl_has(d1, _, _)).

:- end_tests(sparql_update).
