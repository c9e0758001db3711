:- module(how_models_kr2,
          [ kr2_relation/1,             % ?Relation
            kr2_triple/3,               % ?Subject, +Relation, ?Object
            kr2_start/1,                % +Options
            kr2_stop/0,
            kr2_sync/0,
            kr2_statistics/1,           % ?Statistic
            kr2_kb/1                    % -KB
          ]).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module(library(error)).
:- use_module(library(semweb/rdf_db)).
:- use_module(how_models).

/** <module> How-models as a KnowRob 2 reasoner: the relations and the mirrored store

The logic of `prolog/knowrob2.pl`, the file a KnowRob 2 settings file names as a `Prolog`
reasoner (KnowRob consults it into the reasoner's module, which cannot be a module file; that
file declares the relations of kr2_relation/1 and answers `triple(S, P, O)` with
kr2_triple/3). It runs in plain SWI-Prolog as well, which is how the plunit tests check it
without KnowRob (`prolog/tests/test_knowrob2.pl` also runs it inside `knowrob-terminal`).

## Where the knowledge base lives

KnowRob's data sources are where data is configured: the files `kb_save/1` and `howmodels learn`
write are loaded by KnowRob into its backends (`Prolog:rdf_db`, `Redland`), where KnowRob's own
queries read them. The reasoner keeps a how-models store (an in-memory knowledge base of the
foreign library, a handle of its own: kr2_kb/1), rebuilt before it answers whenever
`rdf_generation/1` says rdf_db changed since the last build (KnowRob loaded a file, a `tell`
asserted a triple):

  - the files of the option knowledge_base/1 (the reasoner setting `knowledge-base`), loaded
    with kb_load/2 as they are. KnowRob's loader drops every triple whose property is declared
    an owl:AnnotationProperty (the clusters' mean trajectories) and keeps a trajectory literal
    only as a string; kb_load/2 of the file itself keeps them, and does not learn: a saved
    model is read back from its stored state on its first query, not relearned, so the
    cluster classes KnowRob's backend loaded from the same file and the ones the reasoner
    answers are the same model;
  - everything else in the rdf_db of KnowRob's process (the ontologies KnowRob loaded, SOMA's
    hierarchy, what a `tell` asserted), mirrored: written as N-Triples and loaded with
    kb_load/1. The rdf_db graph of a file of knowledge_base/1 (KnowRob names it by the file's
    stem) is left out, since the file itself is loaded. A model read from the mirror alone
    has its stored state (datatype properties, which KnowRob keeps) but not its mean
    trajectories; one without its state is relearned from its training data on its first
    query (with the default learning options).

Training data added later (a `tell`) makes a model stale and the next query relearns it, as in
the how-models store itself; KnowRob's backend keeps the classes of the file it loaded.
KnowRob's blank nodes (atoms of rdf_db that are no absolute IRI: `_<origin><n>`, or a hash for an
`rdf:nodeID`) become blank nodes of the store. A model's training set is
action_model_instance/3's, read once per rebuild.

## Relations

Binary, IRIs in the project's vocabulary `http://howmodels.org/ontology/howmodels.owl#` (hm:)
and AM-EvA's `http://ias.cs.tum.edu/kb/actionmodel.owl#` (am:):

  - hm:trajectoryCluster(Action, Cluster): the learned cluster class of the action's recorded
    trajectory (CLASSIFYTRAJ, classify_trajectory/3), for each learned model whose training
    set the action belongs to; Action may also be a trajectory literal (a string
    `"x y z, x y z, ..."`), classified by every learned model;
  - hm:selectedCluster(Action, Cluster): the cluster class the model's rules choose for the
    action's context (its observable values), as select_trajectory/4 does, for each learned
    model whose training set the action belongs to, with or without a trajectory;
  - hm:trajectory-Mean(Cluster, Mean): the cluster's mean trajectory, the trajectory literal's
    text (a string);
  - rdfs:subClassOf(Class, Super): for every learned cluster and rule class, its named
    superclasses, transitively: a rule class is a subclass of its cluster class, which is a
    subclass of the model's action class (and of that class's superclasses in the mirrored
    data: SOMA's hierarchy, when SOMA is loaded);
  - hm:prediction(Action, Prediction): for each learned model whose training set holds the
    action and the action has a trajectory (a whole or a partial one), an AM-EvA Prediction
    individual `<Action>_prediction_<model>` asking the model about the action's trajectory;
    am:toAction(Prediction, Cluster), am:toSituation(Prediction, Situation) and
    am:withProbability(Prediction, P) are its answers (the cluster, the most probable context
    of that cluster and that context's share of it), and hm:situationValue(Situation, Value)
    the values of that context (the class of each observable's value, e.g. knowrob:Cup and
    knowrob:LeftHand; a literal value as a string). Predictions asserted in the data
    (`P a am:Prediction; am:byActionmodel M; am:forAction A` or `am:forSituation S`) are
    answered the same way. A prediction that has no answer (an unknown model, no rule for the
    context, a trajectory that cannot be read) has hm:predictionError(Prediction, Why), a
    string, instead.

KnowRob 2 (at 0104ed0e) crashes on a query of a relation that is both in its backend and defined
by a reasoner (its query pipeline keeps a reference to a local variable,
KnowledgeBase::createComputationPipeline). So the situation's values are not answered under
the observable properties themselves, which the training data uses. AM-EvA's answer properties
(am:toAction, am:toSituation, am:withProbability, hm:predictionError) are in KnowRob's backend
only when a loaded file holds answered predictions: save a knowledge base for KnowRob without
them (retract the predictions first).

Errors (a malformed trajectory literal, a model that cannot learn) are raised as the
predicates of library(how_models) raise them; KnowRob reports them as a warning and answers
"no". An unknown model or class has no answers.
*/

hm(Local, IRI) :-
    atom_concat('http://howmodels.org/ontology/howmodels.owl#', Local, IRI).
am(Local, IRI) :-
    atom_concat('http://ias.cs.tum.edu/kb/actionmodel.owl#', Local, IRI).

rdfs_subclass_of('http://www.w3.org/2000/01/rdf-schema#subClassOf').
rdf_type('http://www.w3.org/1999/02/22-rdf-syntax-ns#type').

%   The fixed relations, by what answers them.
fixed_relation(trajectory_cluster, IRI) :- hm(trajectoryCluster, IRI).
fixed_relation(selected_cluster, IRI)   :- hm(selectedCluster, IRI).
fixed_relation(mean, IRI)               :- hm('trajectory-Mean', IRI).
fixed_relation(subclass_of, IRI)        :- rdfs_subclass_of(IRI).
fixed_relation(prediction, IRI)         :- hm(prediction, IRI).
fixed_relation(to_action, IRI)          :- am(toAction, IRI).
fixed_relation(to_situation, IRI)       :- am(toSituation, IRI).
fixed_relation(with_probability, IRI)   :- am(withProbability, IRI).
fixed_relation(situation_value, IRI)    :- hm(situationValue, IRI).
fixed_relation(prediction_error, IRI)   :- hm(predictionError, IRI).

:- dynamic
    option_value/1,                     % the options of kr2_start/1
    mirrored/1,                         % rdf_generation/1 of rdf_db when last mirrored
    store/1,                            % the knowledge base handle of the current mirror
    trained/2,                          % Model, Individuals: its training set in this store
    asked/3,                            % Prediction, Model, question(Property, Node)
    questions_asked/1,                  % Kind: ensure_questions/1 asked them in this store
    statistic/2.                        % Name, Value

%!  kr2_relation(?Relation) is nondet.
%
%   Relation is an IRI the reasoner answers (see the module doc).

kr2_relation(IRI) :-
    fixed_relation(_, IRI).

%!  kr2_start(+Options) is det.
%
%   Sets the reasoner up (the next query mirrors rdf_db anew). Options:
%
%     - knowledge_base(+Files): RDF files (what kb_save/1 writes) loaded into the store as
%       they are, their rdf_db graphs not mirrored (see the module doc);
%     - knowrob_namespace(+IRI): the store's KnowRob namespace (kb_set_option/1), for KnowRob
%       2's `http://knowrob.org/kb/knowrob.owl#` data; the default is the paper's.

kr2_start(Options) :-
    must_be(list, Options),
    with_mutex(how_models_kr2,
               ( retractall(option_value(_)),
                 forall(member(O, Options), assertz(option_value(O))),
                 retractall(mirrored(_)) )).

%!  kr2_stop is det.
%
%   Closes the reasoner's store (the next query mirrors anew).

kr2_stop :-
    with_mutex(how_models_kr2,
               ( (   retract(store(KB)) -> kb_close(KB) ; true ),
                 retractall(mirrored(_)),
                 retractall(asked(_, _, _)),
                 retractall(questions_asked(_)),
                 retractall(trained(_, _)) )).

%!  kr2_statistics(?Statistic) is nondet.
%
%   mirrors(N): how often the store was rebuilt from rdf_db; mirrored_triples(N): the triples of
%   the last mirror; mirror_seconds(S): the wall time it took (writing and kb_load/1).

kr2_statistics(S) :-
    statistic(Name, Value),
    S =.. [Name, Value].

set_statistic(Name, Value) :-
    retractall(statistic(Name, _)),
    assertz(statistic(Name, Value)).

		 /*******************************
		 *          THE MIRROR          *
		 *******************************/

%!  kr2_sync is det.
%
%   Mirrors rdf_db into a fresh how-models store when rdf_db changed since the last mirror (see
%   the module doc), then asks the predictions the reasoner created before again.

kr2_sync :-
    with_mutex(how_models_kr2, sync_locked).

sync_locked :-
    rdf_generation(G),
    (   mirrored(G)
    ->  true
    ;   mirror,
        retractall(mirrored(_)),
        assertz(mirrored(G))
    ).

mirror :-
    get_time(T0),
    tmp_file(kr2_mirror, Base),
    atom_concat(Base, '.nt', File),
    setup_call_cleanup(
        open(File, write, Out, [encoding(utf8)]),
        write_rdf_db(Out, Count),
        close(Out)),
    (   retract(store(Old)) -> kb_close(Old) ; true ),
    kb_open([], KB),
    assertz(store(KB)),
    forall(option_value(knowrob_namespace(NS)), kb_set_option(KB, knowrob_namespace(NS))),
    call_cleanup(kb_load(KB, File), delete_file(File)),
    forall(own_file(F), kb_load(KB, F)),
    % The reasoner asks its questions anew in the new store (ensure_questions/1). Every
    % prediction of the data is asserted anew: kb_load/1 does not answer predictions, an
    % assert that touches one does.
    retractall(asked(_, _, _)),
    retractall(questions_asked(_)),
    retractall(trained(_, _)),
    findall(t(P, type, 'Prediction'), distinct(P, has(P, rdf:type, am:'Prediction')), Ts),
    (   Ts == [] -> true ; assert_all(Ts) ),
    get_time(T1_),
    Seconds is T1_ - T0,
    flag(kr2_mirrors, N0, N0 + 1),
    N is N0 + 1,
    set_statistic(mirrors, N),
    set_statistic(mirrored_triples, Count),
    set_statistic(mirror_seconds, Seconds).

%   The files of knowledge_base/1 and the rdf_db graphs KnowRob loaded them into.
own_file(F) :-
    option_value(knowledge_base(Files)),
    member(F, Files).

own_graph(G) :-
    own_file(F),
    file_base_name(F, Base),
    file_name_extension(G, _, Base).

%   Every triple of rdf_db but those of own_graph/1 as N-Triples; Count is their number.
write_rdf_db(Out, Count) :-
    State = count(0),
    findall(G, own_graph(G), Own),
    forall(( rdf(S, P, O, G0), graph_name(G0, G), \+ memberchk(G, Own) ),
           ( nt_resource(Out, S), put_char(Out, ' '),
             nt_resource(Out, P), put_char(Out, ' '),
             nt_object(Out, O), write(Out, ' .\n'),
             arg(1, State, C0), C is C0 + 1, nb_setarg(1, State, C) )),
    arg(1, State, Count).

graph_name(G:_, G) :- !.
graph_name(G, G).

nt_resource(Out, R) :-
    (   blank_label(R, Label)
    ->  format(Out, '_:~w', [Label])
    ;   format(Out, '<~w>', [R])
    ).

nt_object(Out, literal(L)) :-
    !,
    nt_literal(Out, L).
nt_object(Out, R) :-
    nt_resource(Out, R).

nt_literal(Out, type(Type, V)) :-
    !,
    nt_string(Out, V),
    format(Out, '^^<~w>', [Type]).
nt_literal(Out, lang(Lang, V)) :-
    !,
    nt_string(Out, V),
    format(Out, '@~w', [Lang]).
nt_literal(Out, V) :-
    nt_string(Out, V).

nt_string(Out, V) :-
    format(atom(A), '~w', [V]),
    put_char(Out, '"'),
    (   \+ ( member(E, ['\\', '"', '\n', '\r']), sub_atom(A, _, _, _, E) )
    ->  write(Out, A)                   % nothing to escape (trajectory literals)
    ;   atom_codes(A, Codes),
        forall(member(C, Codes), nt_char(Out, C))
    ),
    put_char(Out, '"').

nt_char(Out, 0'\\) :- !, write(Out, '\\\\').
nt_char(Out, 0'") :- !, write(Out, '\\"').
nt_char(Out, 0'\n) :- !, write(Out, '\\n').
nt_char(Out, 0'\r) :- !, write(Out, '\\r').
nt_char(Out, C) :- put_code(Out, C).

%   A blank node of rdf_db and its N-Triples label: SWI-Prolog's own (`_:id`, prefixed `b`) and
%   KnowRob's (an atom that is no absolute IRI, as KnowRob names blank nodes: `_<origin><n>` for
%   its own ontologies, a hash for rdf:nodeID, prefixed `k`), with every character outside
%   [A-Za-z0-9-] written as `_xHH`.
blank_label(R, Label) :-
    atom(R),
    (   sub_atom(R, 0, 2, After, '_:')
    ->  sub_atom(R, 2, After, 0, Id),
        Prefix = b
    ;   \+ iri_scheme(R),
        Id = R,
        Prefix = k
    ),
    atom_codes(Id, Codes),
    foldl(label_code, Codes, Parts, []),
    atomic_list_concat([Prefix|Parts], Label).

%   R starts with a URI scheme and a colon (RFC 3986: a letter, then letters, digits, + - .).
iri_scheme(R) :-
    sub_atom(R, B, 1, _, ':'),
    B > 0,
    !,
    sub_atom(R, 0, B, _, Scheme),
    atom_codes(Scheme, [C0|Cs]),
    code_type(C0, alpha), C0 < 128,
    forall(member(C, Cs), ( code_type(C, alnum), C < 128 ; memberchk(C, `+-.`) )).

label_code(C, [A|T], T) :-
    (   code_type(C, alnum), C < 128
    ;   C == 0'-
    ),
    !,
    char_code(A, C).
label_code(C, [A|T], T) :-
    format(atom(A), '_x~|~`0t~16r~2+', [C]).

%!  kr2_kb(-KB) is semidet.
%
%   The handle of the reasoner's how-models store (a knowledge base of its own, see
%   kb_open/2: the process's default knowledge base is left alone); fails before the first
%   mirror.

kr2_kb(KB) :-
    store(KB).

%   The store's predicates on the current mirror's handle.
has(S, P, O) :-
    store(KB),
    owl_has(KB, S, P, O).

assert_all(Ts) :-
    store(KB),
    owl_assert_all(KB, Ts).

model(M) :-
    store(KB),
    action_model(KB, M).

cluster(M, C, Info) :-
    store(KB),
    action_model_cluster(KB, M, C, Info).

classify(M, T, C) :-
    store(KB),
    classify_trajectory(KB, M, T, C).

%   A is in the training set of model M (action_model_instance/3, read once per mirror).
training(M, A) :-
    store(KB),
    (   trained(M, As)
    ->  true
    ;   findall(X, action_model_instance(KB, M, X), As0),
        sort(As0, As),
        assertz(trained(M, As))
    ),
    (   var(A) -> member(A, As) ; memberchk(A, As) ).

		 /*******************************
		 *          RELATIONS           *
		 *******************************/

%!  kr2_triple(?Subject, +Relation, ?Object) is nondet.
%
%   Answers Relation (one of kr2_relation/1) after kr2_sync/0. The answers are computed at
%   once, under the mirror's lock, then given one by one (no store cursor stays open between
%   KnowRob's calls, which a later mirror could close). A bound literal argument arrives from
%   KnowRob as rdf_db's `literal(type(Type, Text))`: a string is matched as that text, a number
%   (KnowRob writes it with six decimals) as an answer that reads the same at six decimals.

kr2_triple(S0, P, O0) :-
    must_be(atom, P),
    (   fixed_relation(Kind, P)
    ->  true
    ;   domain_error(how_models_relation, P)
    ),
    incoming(S0, S, SM),
    incoming(O0, O, OM),
    with_mutex(how_models_kr2,
               ( sync_locked,
                 findall(S-O, answer(Kind, P, S, O), Pairs0) )),
    sort(Pairs0, Pairs),
    member(S-O, Pairs),
    matches(SM, S),
    matches(OM, O).

%   incoming(+Argument, -Pattern, -Match): the pattern an argument from KnowRob stands for, and
%   how an answer must match it beyond unification.
incoming(X, X, any) :-
    var(X),
    !.
incoming(literal(type(T, V)), _, number(N)) :-
    xsd_numeric(T),
    atom_number(V, N),
    !.
incoming(literal(type(_, V)), S, any) :-
    !,
    atom_string(V, S).
incoming(literal(lang(_, V)), S, any) :-
    !,
    atom_string(V, S).
incoming(literal(V), S, any) :-
    !,
    atom_string(V, S).
incoming(X, X, any).

xsd_numeric(T) :-
    atom_concat('http://www.w3.org/2001/XMLSchema#', L, T),
    memberchk(L, [double, float, decimal, integer, int, long, short, nonNegativeInteger]).

matches(any, _).
matches(number(N), V) :-
    number(V),
    format(atom(A), '~6f', [V]),
    format(atom(B), '~6f', [N]),
    A == B.

answer(trajectory_cluster, _, A, C) :-
    (   string(A)
    ->  hm(trajectory, Type),
        model(M),
        classify(M, A^^Type, C)
    ;   action_with_trajectory(A),
        covering_model(A, M),
        classify(M, A, C)
    ).
answer(selected_cluster, _, A, C) :-
    ensure_questions(selection),
    asked(P, _, question(forSituation, A)),
    has(P, am:toAction, C).
answer(mean, P, C, Mean) :-
    learned_cluster(C, _),
    has(C, P, Lex^^_),
    atom_string(Lex, Mean).
answer(subclass_of, _, C, Super) :-
    learned_class(C),
    superclass(C, Super).
answer(prediction, _, A, P) :-
    ensure_questions(prediction),
    asked(P, _, question(forAction, A)).
answer(to_action, P, Q, C) :-
    prediction_answer(Q, P, C).
answer(to_situation, P, Q, S) :-
    prediction_answer(Q, P, S).
answer(with_probability, P, Q, V) :-
    prediction_answer(Q, P, V0),
    literal_value(V0, V).
answer(prediction_error, P, Q, Why) :-
    prediction_answer(Q, P, W0),
    literal_value(W0, W),
    atom_string(W, Why).
answer(situation_value, _, S, V) :-
    distinct(S, has(_, am:toSituation, S)),
    has(S, P, V0),
    \+ rdf_type(P),
    literal_value(V0, V1),
    (   number(V1) -> V = V1 ; atom(V1), iri_scheme(V1) -> V = V1 ; atom_string(V1, V) ).

prediction_answer(Q, P, O) :-
    prediction_node(Q),
    has(Q, P, O).

%   Q is a prediction: one of the data, or one of hm:prediction/2's, which exists whether or
%   not hm:prediction/2 was asked first (KnowRob orders a conjunction's literals itself). The
%   reasoner's questions for hm:selectedCluster/2 are not among them.
prediction_node(Q) :-
    ensure_questions(prediction),
    (   atom(Q)
    ->  true
    ;   distinct(Q, has(Q, rdf:type, am:'Prediction'))
    ),
    \+ asked(Q, _, question(forSituation, _)).

literal_value(V^^_, V) :- !.
literal_value(V, V).

%   ensure_questions(+Kind): the reasoner's questions of Kind asked in the current store, all in
%   one owl_assert_all/1 (the knowledge base answers them in one pass): for `prediction`, one
%   `<Action>_prediction_<model>` (am:forAction) for each action with a trajectory of each
%   model's training set; for `selection`, one `<Action>_selection_<model>`
%   (am:forSituation, the context question) for each individual of a training set that has a
%   value of one of the model's observables.
ensure_questions(Kind) :-
    questions_asked(Kind),
    !.
ensure_questions(Kind) :-
    question(Kind, Property),
    findall(A-M, candidate(Kind, A, M), Pairs),
    findall(Ts, ( member(A-M, Pairs), question_triples(Kind, Property, A, M, Ts) ), TTs),
    append(TTs, Triples),
    (   Triples == [] -> true ; assert_all(Triples) ),
    assertz(questions_asked(Kind)).

question(prediction, forAction).
question(selection, forSituation).

candidate(prediction, A, M) :-
    action_with_trajectory(A),
    covering_model(A, M).
candidate(selection, A, M) :-
    model(M),
    findall(O, has(M, am:observable, O), Os),
    distinct(A, ( member(O, Os), has(A, O, _) )),
    training(M, A).

question_triples(Kind, Property, A, M, [t(P, type, 'Prediction'), t(P, byActionmodel, M), t(P, Property, A)]) :-
    local_name(M, ML),
    atomic_list_concat([A, '_', Kind, '_', ML], P),
    assertz(asked(P, M, question(Property, A))).

local_name(IRI, Local) :-
    (   sub_atom(IRI, B, 1, _, '#')
    ->  true
    ;   sub_atom(IRI, B, 1, _, '/'), \+ ( sub_atom(IRI, B2, 1, _, '/'), B2 > B )
    ),
    !,
    B1 is B + 1,
    sub_atom(IRI, B1, _, 0, Local).
local_name(IRI, IRI).

action_with_trajectory(A) :-
    (   atom(A)
    ->  once(has(A, hm:trajectory, _))
    ;   var(A)
    ->  distinct(A, has(A, hm:trajectory, _))
    ).

%   A model whose training set holds A.
covering_model(A, M) :-
    model(M),
    training(M, A).

%   A learned cluster class C of model M, or a rule class of one.
learned_cluster(C, M) :-
    model(M),
    cluster(M, C, _).

learned_class(C) :-
    learned_cluster(C, _).
learned_class(R) :-
    learned_cluster(C, _),
    has(R, rdfs:subClassOf, C),
    has(R, hm:ofModel, _).

%   The named superclasses of C, transitively, each once.
superclass(C, Super) :-
    superclasses([C], [C], Supers),
    member(Super, Supers),
    Super \== C.

superclasses([], _, []).
superclasses([C|Cs], Seen, Out) :-
    findall(S, ( has(C, rdfs:subClassOf, S), atom(S), \+ sub_atom(S, 0, 2, _, '_:'),
                 \+ memberchk(S, Seen) ), New0),
    sort(New0, New),
    append(Seen, New, Seen1),
    append(Cs, New, Queue),
    superclasses(Queue, Seen1, Rest),
    append(New, Rest, Out).

