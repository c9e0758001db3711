:- module(gen_segments,
          [ write_reaching_segments/2,  % +File, +PerFamily
            write_reaching_segments/3,  % +File, +PerFamily, +Batch
            family_points/2,            % +Family, -Points
            family_context/2,           % ?Family, -Context
            paper_listing/0
          ]).
:- use_module('../how_models').

/** <module> A small generated reaching data set for the tests

Three clearly distinct families of reaching trajectories (40 points each, noisy, scaled):

  | Family | Shape                      | objectActedOn | bodyPartsUsed |
  | 0      | forward with a sideways arc | Cup           | LeftHand      |
  | 1      | upward with a backward arc  | DinnerPlate   | RightHand     |
  | 2      | sideways with an arc        | Napkin        | LeftHand      |

Deterministic: the random generator is seeded.
*/

family(0, 'Cup', 'LeftHand').
family(1, 'DinnerPlate', 'RightHand').
family(2, 'Napkin', 'LeftHand').

%!  family_context(?Family, -Context) is nondet.
family_context(F, [objectActedOn=O, bodyPartsUsed=H]) :-
    family(F, O, H).

%!  write_reaching_segments(+File, +PerFamily) is det.
write_reaching_segments(File, Per) :-
    write_reaching_segments(File, Per, 0).

%!  write_reaching_segments(+File, +PerFamily, +Batch) is det.
%
%   Batch 0 is write_reaching_segments/2's data set (ids 100*Family + I, PerFamily < 100);
%   batch B > 0 has other trajectories (seed 7 + B) and ids 1000*B + 100*Family + I, so that
%   loading several batches adds training instances.
write_reaching_segments(File, Per, Batch) :-
    Seed is 7 + Batch,
    set_random(seed(Seed)),
    setup_call_cleanup(
        open(File, write, Out),
        forall(( between(0, 2, F), between(1, Per, I) ),
               write_segment(Out, Batch, F, I)),
        close(Out)).

write_segment(Out, Batch, F, I) :-
    family(F, Obj, Hand),
    family_points(F, Pts),
    Id is 1000*Batch + 100*F + I,
    format(Out, '{"id":"~w","action":"Reaching","points":[', [Id]),
    write_points(Out, Pts),
    format(Out, '],"observables":{"objectActedOn":"~w","bodyPartsUsed":"~w"}}~n', [Obj, Hand]).

write_points(Out, [P|Ps]) :-
    write_point(Out, P),
    forall(member(Q, Ps), (write(Out, ','), write_point(Out, Q))).

write_point(Out, [X,Y,Z]) :-
    format(Out, '[~6f,~6f,~6f]', [X,Y,Z]).

%!  family_points(+Family, -Points) is det.
%
%   A fresh noisy trajectory of Family (a list of 40 [X,Y,Z]).
family_points(F, Pts) :-
    random(R),
    Scale is 0.8 + 0.4*R,
    findall([X,Y,Z],
            ( between(0, 39, K),
              T is K/39,
              S is sin(pi*T),
              shape(F, T, S, X0, Y0, Z0),
              noisy(X0, Scale, X),
              noisy(Y0, Scale, Y),
              noisy(Z0, Scale, Z)
            ),
            Pts).

shape(0, T, S, T, Y, 0.0) :- Y is 0.4*S.
shape(1, T, S, X, Y, T) :- X is 0.1*T, Y is -0.4*S.
shape(2, T, S, X, T, Z) :- X is -0.4*S, Z is 0.1*T.

noisy(V, Scale, W) :-
    random(R),
    W is Scale*V + 0.005*R.

%!  paper_listing is det.
%
%   The eight owl_assert/3 lines of the paper's section V, verbatim and in order (so `Mean` is
%   a variable, as it would be for anyone typing the listing).

:- style_check(-singleton).
paper_listing :-
    owl_assert(reachTrajModel, type, 'ActionModel'),
    owl_assert(reachTrajModel, forAction, reachTraj),

    owl_assert(reachTraj, type, 'Restriction'),
    owl_assert(reachTraj, onProperty, type),
    owl_assert(reachTraj, hasValue, 'Reaching'),

    owl_assert(reachTrajModel, observable, objectActedOn),
    owl_assert(reachTrajModel, observable, bodyPartsUsed),

    owl_assert(reachTrajModel, predictable, trajectory-Mean).

:- style_check(+singleton).
