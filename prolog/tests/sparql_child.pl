/*  listing_main/1: one of two processes of test_sparql.pl that run the paper's listing on the
    same server graph at once; prints done.

    main/1: the second process of test_sparql.pl: opens the knowledge base on the server that the
    first process learned the paper's model on, and answers from the stored model (swipl -g
    "sparql_child:main('<kb_open options>')" sparql_child.pl). Reports on stdout, one term a
    line: the model's status on opening (action_model_status/2 never learns), the cluster
    selected for each family's context, and the status after.
*/
:- module(sparql_child, [main/1, listing_main/1]).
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
