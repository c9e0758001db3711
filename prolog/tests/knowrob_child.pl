/*  KnowRob's own code as a client of the learned models: run in a fresh swipl by
    test_knowrob.pl (swipl -g "knowrob_child:main('<shared dir>', '<kb_open options>')"
    knowrob_child.pl; the options put the knowledge base on the test backend, see
    sparql_servers:test_kb_options/1).

    Loads KnowRob's hydro-era owl_parser.pl, owl.pl and rdfs_computable.pl (from
    ../shared/clients/knowrob-hydro/prolog, unchanged) into `user`, next to library how_models,
    owl_parses the KnowRob ontology (knowrob-hydro.owl, as KnowRob's start-up did, through a
    package:// URL) and asks KnowRob's own predicates about a model learned with the paper's
    listing on data in the knowrob.org namespace: once with the model saved by kb_save/1 and
    owl_parsed, once copied with kb_to_rdf_db/0. Reports on stdout, one term per line (~q.).

    Both modules export owl_has/3: how_models is imported into `user` without it
    (`except([owl_has/3 as kb_owl_has])`, the knowledge base's owl_has/3 then being
    kb_owl_has/3 there), so that KnowRob's owl_has/3 is `user`'s, as KnowRob code expects.
*/
:- module(knowrob_child, [main/2]).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(semweb/rdf_db)).
:- use_module(library(semweb/rdfs)).
:- use_module(library(readutil)).

:- prolog_load_context(directory, Dir),
   asserta(user:file_search_path(hm_tests, Dir)).
:- user:use_module(hm_tests('../how_models'), except([owl_has/3 as kb_owl_has])).
:- use_module(hm_tests(gen_segments)).

kr(Local, IRI) :- atom_concat('http://knowrob.org/kb/knowrob.owl#', Local, IRI).

say(T) :-
    format("~q.~n", [T]),
    flush_output.

main(Shared, OptionsText) :-
    term_to_atom(Options, OptionsText),
    catch(run(Shared, Options), E,
          ( message_to_codes(E, Text), say(error(Text)), halt(1) )),
    halt(0).

message_to_codes(E, Text) :-
    catch(message_to_codes(E, [], Codes), _, fail), !,
    atom_codes(Text, Codes).
message_to_codes(E, Text) :-
    format(atom(Text), "~q", [E]).

%   KnowRob's modules into `user`, as KnowRob loads them: owl_parser.pl and rdfs_computable.pl
%   as they are, owl.pl from a patched copy (see patched_owl/2).
load_knowrob(Shared) :-
    atom_concat(Shared, '/clients/knowrob-hydro/prolog/', P),
    atom_concat(P, 'owl_parser.pl', Parser),
    atom_concat(P, 'owl.pl', Owl),
    atom_concat(P, 'rdfs_computable.pl', Computable),
    patched_owl(Owl, OwlCopy),
    style_check(-singleton),            % rdfs_computable.pl has a singleton warning: not ours
    forall(member(F, [Parser, OwlCopy, Computable]), user:use_module(F)),
    style_check(+singleton),
    say(loaded(knowrob_hydro)).

%   A temporary copy of KnowRob's owl.pl with one change, the one its README names: on
%   SWI-Prolog 7 and later rdf_has/3 with an unbound predicate also yields inverse_of(P), which
%   owl_individual_from_range/2 passes on to rdf_has/3 as a predicate (a type error in
%   owl_individual_of/2); the copy adds atom(P) after that call. Nothing else is changed.
patched_owl(Owl, Copy) :-
    read_file_to_string(Owl, Text, []),
    Old = "\trdf_has(_, P, Resource),\n\trdf_has(P, rdfs:range, Class), !.",
    New = "\trdf_has(_, P, Resource),\n\tatom(P),\t% howmodels test: inverse_of(P) on SWI >= 7\n\trdf_has(P, rdfs:range, Class), !.",
    (   sub_string(Text, B, _, A, Old)
    ->  sub_string(Text, 0, B, _, Before),
        sub_string(Text, _, A, 0, After),
        atomics_to_string([Before, New, After], Patched)
    ;   throw(error(existence_error(text, Old), context(patched_owl/2, 'owl.pl changed: the patch does not apply')))
    ),
    tmp_file(owl_patched, Dir),
    make_directory(Dir),
    atom_concat(Dir, '/owl.pl', Copy),
    setup_call_cleanup(open(Copy, write, S), write(S, Patched), close(S)),
    say(patched(owl_pl, 'atom(P) after rdf_has(_, P, Resource) in owl_individual_from_range/2')).

%   A package directory knowrob_common/owl/ with KnowRob's OWL files, for package:// URLs.
package_dir(Shared, Pkg) :-
    tmp_file(knowrob_common, Pkg),
    atom_concat(Pkg, '/owl', Owl),
    make_directory_path(Owl),
    forall(member(Link-Target, [ 'knowrob.owl'-'/ontologies/knowrob-hydro.owl',
                                 'owl.owl'-'/clients/knowrob-hydro/owl/owl.owl',
                                 'rdf-schema.xml'-'/clients/knowrob-hydro/owl/rdf-schema.xml' ]),
           ( atomic_list_concat([Owl, '/', Link], L),
             atom_concat(Shared, Target, T),
             link_file(T, L, symbolic) )).

:- dynamic user:rospack_package_path/2.
:- multifile user:rospack_package_path/2.

run(Shared, Options) :-
    load_knowrob(Shared),
    package_dir(Shared, Pkg),
    assertz(user:rospack_package_path(knowrob_common, Pkg)),
    % KnowRob's start-up parsed the OWL vocabularies first (owl:Restriction is an owl:Class
    % only through them); nothing is fetched: the imports they name are marked loaded.
    forall(member(I, [ 'http://www.w3.org/2002/07/owl', 'http://www.w3.org/2000/01/rdf-schema',
                       'http://www.w3.org/1999/02/22-rdf-syntax-ns' ]),
           assertz(owl_parser:owl_file_loaded(I))),
    forall(member(F, ['owl.owl', 'rdf-schema.xml', 'knowrob.owl']),
           ( atom_concat('package://knowrob_common/owl/', F, URL),
             owl_parse(URL) )),
    kr('Reaching', Reaching), kr('Action', Action),
    ( owl_subclass_of(Reaching, Action) -> say(ontology(ok)) ; say(ontology(no_reaching_action)) ),
    % The model: the paper's listing on data in the knowrob.org namespace.
    kb_open([knowrob_namespace('http://knowrob.org/kb/knowrob.owl#')|Options]),
    tmp_file_stream(text, Seg, S0), close(S0),
    write_reaching_segments(Seg, 15),
    mislabelled(Seg, 5),
    kb_load_segments(Seg),
    paper_listing,
    action_model_status(reachTrajModel, Status),
    say(status(Status)),
    tmp_file_stream(text, Base, S1), close(S1),
    file_name_extension(Base, owl, Saved),
    kb_save(Saved),
    % 1. the model saved with kb_save/1 and owl_parsed
    owl_parse(Saved),
    ask(kb_save),
    rdf_unload(Saved),
    % 2. the model copied with kb_to_rdf_db/0
    kb_to_rdf_db,
    ask(kb_to_rdf_db).

%   Appends N reaching segments whose trajectory is family 0's (Cup, LeftHand) but whose
%   context is family 2's (Napkin, LeftHand): the rules send that context to family 2's
%   cluster, so owl_individual_of/2 cannot find these N in their own (CLASSIFYTRAJ) cluster.
mislabelled(File, N) :-
    setup_call_cleanup(
        open(File, append, Out),
        forall(between(1, N, I),
               ( family_points(0, Pts),
                 Id is 900 + I,
                 maplist([[X,Y,Z], T]>>format(atom(T), '[~6f,~6f,~6f]', [X,Y,Z]), Pts, Ts),
                 atomic_list_concat(Ts, ',', Points),
                 format(Out, '{"id":"~w","action":"Reaching","points":[~w],"observables":{"objectActedOn":"Napkin","bodyPartsUsed":"LeftHand"}}~n',
                        [Id, Points]) )),
        close(Out)).

literal_text(V^^_, T) :- !, atom_string(T0, V), T = T0.
literal_text(V, T) :- atom_string(T, V).

%   Asks KnowRob's predicates about the learned model now in rdf_db.
ask(How) :-
    kr('Reaching', Reaching),
    findall(C, action_model_cluster(reachTrajModel, C, _), Clusters),
    length(Clusters, NC),
    include([C]>>owl_subclass_of(C, Reaching), Clusters, Sub),
    length(Sub, NSub),
    say(subclasses(How, NSub, NC)),
    % The training actions: each is found by owl_individual_of/2 as an individual of its own
    % cluster class (CLASSIFYTRAJ's), from its context through the class definitions.
    findall(A, kb_owl_has(A, 'http://www.w3.org/1999/02/22-rdf-syntax-ns#type', Reaching), As),
    length(As, N),
    findall(A-K-Of,
            ( member(A, As),
              classify_trajectory(reachTrajModel, A, K),
              include([C]>>once(owl_individual_of(A, C)), Clusters, Of) ),
            Answers),
    aggregate_all(count, ( member(_-K-Of, Answers), memberchk(K, Of) ), Found),
    aggregate_all(count, ( member(_-K-Of, Answers), Of \== [], \+ memberchk(K, Of) ), Elsewhere),
    aggregate_all(count, ( member(_-_-Of, Answers), \+ length(Of, 1) ), NotOne),
    say(share(How, Found, N, Elsewhere)),
    say(not_in_exactly_one(How, NotOne)),
    % The actions found elsewhere: their segment ids and the classes they are found in, with
    % the class the rules give their context (family 2's: Napkin, LeftHand).
    findall(Id-Of,
            ( member(A-K-Of, Answers), \+ memberchk(K, Of),
              kb_owl_has(A, 'http://howmodels.org/ontology/howmodels.owl#segmentId', Id0),
              literal_text(Id0, Id) ),
            Else0),
    msort(Else0, Else),
    family_context(2, Ctx2),
    select_trajectory(reachTrajModel, Ctx2, Family2, _),
    say(elsewhere(How, Else, Family2)),
    % A new action with only its context is an individual of the class select_trajectory/4 gives.
    forall(family_context(F, Ctx),
           new_action(How, F, Ctx, Clusters)).

new_action(How, F, Ctx, Clusters) :-
    select_trajectory(reachTrajModel, Ctx, Selected, _),
    kr('Reaching', Reaching),
    format(atom(A), 'http://example.org/test#newReach~w', [F]),
    rdf_assert(A, rdf:type, Reaching, knowrob_child),
    forall(member(O=V, Ctx),
           ( kr(O, P), kr(V, Class),
             format(atom(X), 'http://example.org/test#~w_of_~w', [V, F]),
             rdf_assert(X, rdf:type, Class, knowrob_child),
             rdf_assert(A, P, X, knowrob_child) )),
    include([C]>>once(owl_individual_of(A, C)), Clusters, Of),
    say(new_action(How, F, Selected, Of)),
    rdf_retractall(_, _, _, knowrob_child).
