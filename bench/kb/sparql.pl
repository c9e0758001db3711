/*  The knowledge base on SPARQL servers next to the embedded store (issue 14), in one run.

    swipl bench/kb/sparql.pl [Asserts [Triples [PerFamily]]]     (defaults: 200 20000 12)

    For each backend -- the embedded in-memory store, Oxigraph server, Virtuoso 7 (started on
    loopback by scripts/sparql-servers.sh, as the tests do; a server that cannot be started is
    left out with a message) -- on a fresh knowledge base:
      assert   Asserts owl_assert/3 of single triples (ms per call: one request each);
      lookup   Asserts owl_has/3 with subject and predicate given (ms per call);
      load     kb_load/1 of an N-Triples file of Triples triples (s: one request);
      learn    the paper's listing on 3 x PerFamily generated reaching segments, then
               action_model_learn/1 once more (s, the relearn alone: the training data read
               from the store, the model written in one request);
      select   select_trajectory/4 from the learned model (ms per call; on a server it checks
               the training set's fingerprint first, another process may have changed it).
    Wall-clock times (the servers are other processes). Prints a Markdown table.
*/

:- use_module(library(lists)).
:- use_module(library(apply)).
:- prolog_load_context(directory, Dir),
   atomic_list_concat([Dir, '/../../prolog/how_models'], HM),
   use_module(HM),
   atomic_list_concat([Dir, '/../../prolog/tests/gen_segments'], GS),
   use_module(GS),
   atomic_list_concat([Dir, '/../../prolog/tests/sparql_servers'], SS),
   use_module(SS).

:- initialization(main, main).

main :-
    current_prolog_flag(argv, Argv),
    maplist([A, N]>>atom_number(A, N), Argv, Ns),
    append(Ns, _, [Asserts, Triples, Per|_]),
    default(Asserts, 200), default(Triples, 20000), default(Per, 12),
    tmp_file_stream(text, NT, S0), close(S0),
    atom_concat(NT, '.nt', File),
    write_nt(File, Triples),
    tmp_file_stream(text, Segs, S1), close(S1),
    write_reaching_segments(Segs, Per),
    format("| backend | assert (ms/call) | lookup (ms/call) | load ~d triples (s) | learn ~d segments (s) | select (ms/call) |~n", [Triples, Per * 3]),
    format("|---|---|---|---|---|---|~n"),
    forall(member(B, [memory, oxigraph, virtuoso]),
           ( bench(B, Asserts, File, Segs) -> true ; format("| ~w | (not run) | | | | |~n", [B]) )),
    delete_file(File), delete_file(Segs).

default(X, D) :- ( var(X) -> X = D ; true ).

open_backend(memory) :- !, kb_open([]).
open_backend(K) :- server_options(K, O), kb_open(O).

bench(B, Asserts, File, Segs) :-
    open_backend(B),
    wall(forall(between(1, Asserts, I), ( atom_concat(x, I, X), owl_assert(X, type, 'Cup') )), TA),
    wall(forall(between(1, Asserts, I), ( atom_concat(x, I, X), owl_has(X, type, _) )), TL),
    kb_open_fresh(B),
    wall(kb_load(File), TLoad),
    kb_open_fresh(B),
    kb_load_segments(Segs),
    paper_listing,
    action_model_status(reachTrajModel, learned),
    wall(action_model_learn(reachTrajModel), TLearn),
    wall(forall(between(1, 10, _), forall(family_context(_, C), select_trajectory(reachTrajModel, C, _, _))), TS),
    A is TA / Asserts * 1000, L is TL / Asserts * 1000, Sel is TS / 30 * 1000,
    format("| ~w | ~3f | ~3f | ~3f | ~3f | ~3f |~n", [B, A, L, TLoad, TLearn, Sel]),
    kb_close.

kb_open_fresh(B) :- kb_close, open_backend(B).

wall(G, T) :-
    get_time(T0), call(G), get_time(T1), T is T1 - T0.

%   Triples triples: subjects with a type, a label and a link each.
write_nt(File, N) :-
    setup_call_cleanup(open(File, write, S),
                       forall(between(1, N, I), nt_line(S, I)),
                       close(S)).

nt_line(S, I) :-
    K is I // 3,
    (   I mod 3 =:= 0
    ->  format(S, "<http://howmodels.org/kb/instance#e~d> <http://www.w3.org/1999/02/22-rdf-syntax-ns#type> <http://howmodels.org/kb/instance#C~d> .~n", [K, K mod 50])
    ;   I mod 3 =:= 1
    ->  format(S, "<http://howmodels.org/kb/instance#e~d> <http://www.w3.org/2000/01/rdf-schema#label> \"entity ~d\" .~n", [K, K])
    ;   K1 is K + 1,
        format(S, "<http://howmodels.org/kb/instance#e~d> <http://howmodels.org/kb/instance#next> <http://howmodels.org/kb/instance#e~d> .~n", [K, K1])
    ).
