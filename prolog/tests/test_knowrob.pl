:- module(test_knowrob, []).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(readutil)).
:- use_module(library(process)).
:- use_module(sparql_servers).

/** <module> KnowRob's own code (hydro era) as a client of the learned models

Runs knowrob_child.pl in a fresh swipl (KnowRob's owl_parser.pl, owl.pl and rdfs_computable.pl
next to library how_models; see there), its knowledge base on the test backend (a fresh graph
of the test's server, sparql_servers.pl), and checks what KnowRob's predicates answer:

  - owl_subclass_of/2 sees every learned cluster class under knowrob:Reaching;
  - owl_individual_of(A, Cluster) finds the training actions of each cluster class (its
    CLASSIFYTRAJ cluster), at least 80% of them overall, with the model saved by kb_save/1
    and owl_parsed, and copied by kb_to_rdf_db/0; the share is printed. The data: 45
    generated actions of three families with distinct contexts, and 5 whose trajectory is one
    family's and context another's (the rules cannot place those in their own cluster: the
    expected share is 45 of 50), each action an individual of exactly one cluster class;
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

%   True when the test can run; locally a missing prerequisite skips it with a note, under
%   CI=true the test runs and fails naming it.
runnable :-
    shared_dir(Shared),
    prerequisites_missing(Shared, Missing),
    (   Missing == []
    ->  true
    ;   getenv('CI', true)
    ->  true
    ;   format(user_error, "NOTE: test_knowrob skipped, missing: ~w~n", [Missing]),
        fail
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
    prerequisites_missing(Shared, Missing),
    (   Missing == []
    ->  true
    ;   format(user_error, "test_knowrob: missing prerequisites (CI=true): ~w~n", [Missing]),
        fail
    ),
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
             assertion(N >= 45),
             assertion(Share >= 80),
             assertion(memberchk(not_in_exactly_one(How, 0), Terms)),   % one class each
             forall(member(F, [0, 1, 2]),
                    ( memberchk(new_action(How, F, Selected, Of), Terms),
                      assertion(Of == [Selected]) )) )).

:- end_tests(knowrob_client).
