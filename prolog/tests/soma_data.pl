:- module(soma_data,
          [ soma/2,                     % ?Local, ?IRI
            dul/2,                      % ?Local, ?IRI
            soma_ontologies/1,          % -Files
            paper_actions/1,            % -Descriptions
            assert_soma_actions/1,      % +Descriptions
            soma_listing/0,
            soma_observable/2           % ?SomaProperty, ?PaperObservable
          ]).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../how_models').
:- use_module(prereq).

/** <module> Reaching actions described the SOMA/DUL way, for the tests

KnowRob 2 describes an action with SOMA on DUL: a `dul:Action` that `dul:executesTask` a task
individual of a SOMA task class (`soma:Reaching`), its participants linked by SOMA's
subproperties of `dul:hasParticipant`: the object by `soma:involvesArtifact`, the hand by
`soma:involvesEffector`. paper_actions/1 reads the Reaching actions of the current knowledge base
(the paper's vocabulary: `knowrob:objectActedOn`, `knowrob:bodyPartsUsed`), and
assert_soma_actions/1 asserts the same actions, same individuals and trajectories, the SOMA way
into the current one: the object an individual of SOMA's class of that name where SOMA (with
SOMA-HOME) has one (`soma:Cup`, `soma:DinnerPlate`, `soma:Drawer`, `soma:Cupboard`), else of
KnowRob 2's (`http://knowrob.org/kb/knowrob.owl#`: `Napkin`, `PlaceMat`, ...), the hand of
KnowRob 2's `LeftHand` / `RightHand` (subclasses of `soma:Hand` in KnowRob 2's knowrob.owl).
soma_listing/0 is the paper's listing for them: `forAction` the restriction
`dul:executesTask some soma:Reaching`, the observables SOMA's properties.

The ontologies are the real SOMA, SOMA-HOME and DUL of `../shared/clients/knowrob2/ontologies`;
missing, a missing prerequisite (prereq.pl).
*/

soma(L, IRI) :- atom_concat('http://www.ease-crc.org/ont/SOMA.owl#', L, IRI).
dul(L, IRI) :- atom_concat('http://www.ontologydesignpatterns.org/ont/dul/DUL.owl#', L, IRI).
knowrob2(L, IRI) :- atom_concat('http://knowrob.org/kb/knowrob.owl#', L, IRI).
hm(L, IRI) :- atom_concat('http://howmodels.org/ontology/howmodels.owl#', L, IRI).

%!  soma_observable(?SomaProperty, ?PaperObservable) is nondet.
soma_observable(P, objectActedOn) :- soma(involvesArtifact, P).
soma_observable(P, bodyPartsUsed) :- soma(involvesEffector, P).

%!  soma_ontologies(-Files) is semidet.
%
%   DUL.owl, SOMA.owl and SOMA-HOME.owl of ../shared/clients/knowrob2/ontologies.
soma_ontologies(Files) :-
    module_property(soma_data, file(F)),
    file_directory_name(F, Tests),
    atomic_list_concat([Tests, '/../../../shared/clients/knowrob2/ontologies'], D0),
    absolute_file_name(D0, Dir),
    findall(File, ( member(N, ['DUL.owl', 'SOMA.owl', 'SOMA-HOME.owl']),
                    atomic_list_concat([Dir, N], /, File) ), Files),
    (   forall(member(File, Files), exists_file(File))
    ->  true
    ;   format(string(What), "SOMA, SOMA-HOME and DUL are not in ~w", [Dir]),
        missing_prerequisite(What)
    ).

%!  paper_actions(-Descriptions) is det.
%
%   act(Action, ObjectClassLocal, HandClassLocal, Literals) for each Reaching action of the
%   current knowledge base, Literals its trajectory literals as Property-Literal.
paper_actions(Acts) :-
    findall(act(A, OL, HL, Ls),
            ( owl_has(A, type, 'Reaching'),
              value_local(A, objectActedOn, OL),
              value_local(A, bodyPartsUsed, HL),
              findall(P-L, ( member(PL, [trajectory, leftShoulderTrajectory, rightShoulderTrajectory, segmentId]),
                             hm(PL, P), owl_has(A, P, L) ), Ls) ),
            Acts).

value_local(A, Observable, Local) :-
    owl_has(A, Observable, O),
    owl_has(O, type, C),
    sub_atom(C, B, 1, _, '#'),
    B1 is B + 1,
    sub_atom(C, B1, _, 0, Local),
    !.

%!  assert_soma_actions(+Descriptions) is det.
assert_soma_actions(Acts) :-
    foldl(soma_action, Acts, Ts, []),
    owl_assert_all(Ts).

soma_action(act(A, OL, HL, Ls)) -->
    { atom_concat(A, '_task', Task), atom_concat(A, '_object', Obj), atom_concat(A, '_hand', Hand),
      dul('Action', Action), dul(executesTask, Executes), soma('Reaching', Reaching),
      soma(involvesArtifact, Artifact), soma(involvesEffector, Effector),
      object_class(OL, OC), knowrob2(HL, HC) },
    [ t(A, type, Action), t(A, Executes, Task), t(Task, type, Reaching),
      t(A, Artifact, Obj), t(Obj, type, OC), t(A, Effector, Hand), t(Hand, type, HC) ],
    literals(A, Ls).

literals(_, []) --> [].
literals(A, [P-L|Ls]) --> [t(A, P, L)], literals(A, Ls).

%   SOMA's class of that name when the knowledge base (with SOMA loaded) declares one.
object_class(L, C) :-
    soma(L, S),
    (   owl_has(S, type, 'Class') -> C = S ; knowrob2(L, C) ).

%!  soma_listing is det.
%
%   The paper's listing for the SOMA-described actions: model somaReachModel.
soma_listing :-
    dul(executesTask, Executes),
    soma('Reaching', Reaching),
    owl_assert(somaReachModel, type, 'ActionModel'),
    owl_assert(somaReachModel, forAction, somaReach),
    owl_assert(somaReach, type, 'Restriction'),
    owl_assert(somaReach, onProperty, Executes),
    owl_assert(somaReach, someValuesFrom, Reaching),
    forall(soma_observable(P, _), owl_assert(somaReachModel, observable, P)),
    owl_assert(somaReachModel, predictable, 'trajectory-Mean').
