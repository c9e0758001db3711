/*  listing_main/1: one of two processes of test_sparql.pl that run the paper's listing on the
    same server graph at once; prints done.

    reader_main/2: a process that reads the model while another learns it: until StopFile
    exists, asks one SPARQL query at a time for the model's stored JSON and the number of its
    cluster classes, and prints read(Rows) for each answer, Rows the list of hash(JSON)-Count
    rows (a consistent store answers exactly one row: the old model or the new one, whole).

    main/1: the second process of test_sparql.pl: opens the knowledge base on the server that the
    first process learned the paper's model on, and answers from the stored model (swipl -g
    "sparql_child:main('<kb_open options>')" sparql_child.pl). Reports on stdout, one term a
    line: the model's status on opening (action_model_status/2 never learns), the cluster
    selected for each family's context, and the status after.
*/
:- module(sparql_child, [main/1, listing_main/1, reader_main/2]).
:- prolog_load_context(directory, Dir),
   asserta(user:file_search_path(hm_tests, Dir)).
:- use_module(hm_tests('../how_models')).
:- use_module(hm_tests(gen_segments)).

say(T) :-
    format("~q.~n", [T]),
    flush_output.

main(OptionsText) :-
    catch(run(OptionsText), E, ( say(error(E)), halt(1) )),
    halt(0).

run(OptionsText) :-
    term_to_atom(Options, OptionsText),
    kb_open(Options),
    action_model_status(reachTrajModel, S0),
    say(status_at_open(S0)),
    forall(family_context(F, Ctx),
           ( select_trajectory(reachTrajModel, Ctx, C, _), say(selected(F, C)) )),
    action_model_status(reachTrajModel, S1),
    say(status_after(S1)).

listing_main(OptionsText) :-
    catch(( term_to_atom(Options, OptionsText),
            kb_open(Options),
            paper_listing,
            say(done) ),
          E, ( say(error(E)), halt(1) )),
    halt(0).

reader_main(OptionsText, StopFile) :-
    catch(( term_to_atom(Options, OptionsText),
            kb_open(Options),
            say(reading),
            read_loop(StopFile) ),
          E, ( say(error(E)), halt(1) )),
    halt(0).

read_loop(StopFile) :-
    (   exists_file(StopFile)
    ->  true
    ;   findall(H-N,
                ( kb_sparql("SELECT ?j (COUNT(DISTINCT ?c) AS ?n) WHERE { <http://howmodels.org/kb/instance#reachTrajModel> <http://howmodels.org/ontology/howmodels.owl#clusterModelJson> ?j . ?c <http://www.w3.org/2000/01/rdf-schema#subClassOf> <http://howmodels.org/ontology/howmodels.owl#TrajectoryCluster> } GROUP BY ?j",
                            row(J^^_, N^^_)),
                  term_hash(J, H) ),
                Rows),
        say(read(Rows)),
        read_loop(StopFile)
    ).
