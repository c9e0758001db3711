:- module(test_knowrob, []).
:- use_module(library(plunit)).
:- use_module(prereq).
:- use_module(library(lists)).
:- use_module(library(pairs)).
:- use_module(library(apply)).
:- use_module(library(yall)).
:- use_module(library(readutil)).
:- use_module(library(process)).
:- use_module(sparql_servers).

/** <module> KnowRob's own code (hydro era) as a client of the learned models

Runs knowrob_child.pl in a fresh swipl (KnowRob's owl_parser.pl, owl.pl and rdfs_computable.pl
next to library how_models; see there), its knowledge base on the test backend (a fresh graph
of the test's server, sparql_servers.pl), and checks what KnowRob's predicates answer:

  - owl_subclass_of/2 sees every learned cluster class under knowrob:Reaching;
  - owl_individual_of(A, Cluster) finds the training actions of each cluster class (its
    CLASSIFYTRAJ cluster): 45 of the 50, with the model saved by kb_save/1 and owl_parsed,
    and copied by kb_to_rdf_db/0; the share is printed. The data: 45 generated actions of
    three families with distinct contexts, and 5 (ids 901-905) whose trajectory is family 0's
    and context family 2's: the rules cannot place those in their own cluster, and each of
    the 5 is found in exactly one other class, the one the rules give family 2's context;
    every action is an individual of exactly one cluster class;
  - a new action individual with only its context (asserted into rdf_db) is an individual of
    the cluster class select_trajectory/4 gives, and of no other.

Needs ../shared/clients/knowrob-hydro and ../shared/ontologies/knowrob-hydro.owl: without them
the test is skipped with a note, and fails under CI=true.
*/

shared_dir(Shared) :-
    module_property(test_knowrob, file(F)),
    file_directory_name(F, Tests),
    atomic_list_concat([Tests, '/../../../shared'], S0),
    absolute_file_name(S0, Shared).

prerequisites_missing(Shared, Missing) :-
    findall(P,
            ( member(Rel, [ '/clients/knowrob-hydro/prolog/owl.pl',
                            '/clients/knowrob-hydro/prolog/owl_parser.pl',
                            '/clients/knowrob-hydro/prolog/rdfs_computable.pl',
                            '/clients/knowrob-hydro/owl/owl.owl',
                            '/ontologies/knowrob-hydro.owl' ]),
              atom_concat(Shared, Rel, P),
              \+ exists_file(P) ),
            Missing).

%   True when the test can run; a missing prerequisite is a logged skip, a failure in CI
%   (prereq.pl).
runnable :-
    shared_dir(Shared),
    prerequisites_missing(Shared, Missing),
    (   Missing == []
    ->  true
    ;   format(string(What), "test_knowrob: KnowRob's hydro code and ontology: missing ~w", [Missing]),
        missing_prerequisite(What)
    ).

child_terms(Shared, Terms) :-
    test_kb_options(Options),
    format(atom(OptionsText), "~q", [Options]),
    current_prolog_flag(executable, Exe),
    module_property(test_knowrob, file(F)),
    file_directory_name(F, Tests),
    atom_concat(Tests, '/knowrob_child.pl', Child),
    format(atom(Goal), "knowrob_child:main(~q, ~q)", [Shared, OptionsText]),
    process_create(Exe, ['-q', '-g', Goal, '-t', 'halt(1)', Child],
                   [stdout(pipe(Out)), process(Pid)]),
    read_string(Out, _, Text),
    close(Out),
    process_wait(Pid, Exit),
    split_string(Text, "\n", "", Lines),
    findall(T, ( member(L, Lines), L \== "", term_string(T, L) ), Terms0),
    (   Exit == exit(0)
    ->  Terms = Terms0
    ;   format(user_error, "knowrob_child: ~w~n~s~n", [Exit, Text]),
        Terms = [child_failed(Exit)|Terms0]
    ).

:- begin_tests(knowrob_client, [condition(runnable)]).

test(knowrob_hydro_reads_the_learned_model) :-
    shared_dir(Shared),
    child_terms(Shared, Terms),
    assertion(\+ memberchk(child_failed(_), Terms)),
    assertion(\+ memberchk(error(_), Terms)),
    assertion(memberchk(ontology(ok), Terms)),
    assertion(memberchk(status(learned), Terms)),
    forall(member(How, [kb_save, kb_to_rdf_db]),
           ( assertion(( memberchk(subclasses(How, NSub, NC), Terms), NC >= 3, NSub =:= NC )),
             memberchk(share(How, Found, N, Elsewhere), Terms),
             Share is 100*Found/N,
             format(user_error, "KnowRob owl_individual_of/2 (~w): ~d of ~d training actions found in their cluster class (~1f%), ~d in another one only~n",
                    [How, Found, N, Share, Elsewhere]),
             % 45 of the 50 in their own cluster class; the 5 mislabelled ones (ids 901-905)
             % in exactly one other: the class the rules give their (family 2's) context
             assertion(N == 50),
             assertion(Found == 45),
             assertion(Elsewhere == 5),
             assertion(Share >= 90),
             assertion(memberchk(not_in_exactly_one(How, 0), Terms)),   % one class each
             memberchk(elsewhere(How, Else, Family2), Terms),
             assertion(forall(member(_-Of, Else), Of == [Family2])),
             pairs_keys(Else, ElseIds),
             assertion(ElseIds == ['901', '902', '903', '904', '905']),
             forall(member(F, [0, 1, 2]),
                    ( memberchk(new_action(How, F, Selected, Of), Terms),
                      assertion(Of == [Selected]) )) )).

:- end_tests(knowrob_client).
