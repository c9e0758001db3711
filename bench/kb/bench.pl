/*  The knowledge base against SWI-Prolog's own RDF store (issue 13), in one process.

    swipl bench/kb/bench.pl [Size ...]      (default sizes: 50000 500000 5000000)
    make bench-kb                           (one process per size, see below)
    swipl bench/kb/bench.pl --load File.nt  (loads and queries only; the file as
                                             bench/kb/gen_nt.py writes it)

    For each size N, the same N triples (N/5 subjects with five triples each: a type, an
    object property, a label, an integer, another object property; 2,000 of them of type
    knowrob:Reaching) are asserted into the howmodels store (owl_assert/3, then once more with
    owl_assert_all/1) and into library(semweb/rdf_db) (rdf_assert/3), and queried in both;
    then N-Triples of the same triples are loaded by kb_load/1 and rdf_load/2 into empty
    stores. The triples are built (in chunks of 100,000) before they are timed. The table gives
    user CPU times of the process (seconds, milliseconds or microseconds per call; the query
    rows the best of three runs) and the memory per triple of each store
    (growth of the process's resident set while asserting, so each store counts what it
    allocates: a store freed by an earlier size stays in the allocator, so `make bench-kb` runs
    one process per size for this figure). Prints one Markdown table per size.

    With HOWMODELS_FLOOR naming the `--tsv` output of crates/kb/examples/oxigraph_floor.rs for
    the same size (or for `--load` of the same file), each row also gives what oxigraph's store
    alone costs for the same work and howmodels' ratio to it (make bench-kb does this).
*/

:- use_module(library(semweb/rdf_db)).
:- use_module(library(semweb/rdf_ntriples)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).
:- prolog_load_context(directory, Dir),
   atomic_list_concat([Dir, '/../../prolog/how_models'], HM),
   use_module(HM).

:- initialization(main, main).
:- set_prolog_flag(stack_limit, 8_000_000_000).

main :-
    current_prolog_flag(argv, Argv),
    current_prolog_flag(version, V),
    format("howmodels knowledge base vs SWI-Prolog ~w library(semweb/rdf_db), in-memory stores~n", [V]),
    (   Argv = ['--load', File]
    ->  bench_load(File)
    ;   (   Argv == []
        ->  Sizes = [50000, 500000, 5000000]
        ;   maplist([A, N]>>atom_number(A, N), Argv, Sizes)
        ),
        forall(member(N, Sizes), bench(N))
    ).

inst('http://howmodels.org/kb/instance#').
reaching('http://ias.cs.tum.edu/kb/knowrob.owl#Reaching').
rdf_type('http://www.w3.org/1999/02/22-rdf-syntax-ns#type').
label('http://www.w3.org/2000/01/rdf-schema#label').
xsd_integer('http://www.w3.org/2001/XMLSchema#integer').

iri(Local, IRI) :- inst(NS), atom_concat(NS, Local, IRI).
subject(K, S) :- atom_concat(e, K, L), iri(L, S).

%   triple(+N, -K, -S, -P, -O): the I-th triple of the set of N, O as rdf11 writes it
%   (howmodels), for K in 0..N/5-1.
triple(M, K, S, P, O) :-
    subject(K, S),
    (   P = T, rdf_type(T),
        (   K < 2000 -> reaching(O) ; C is K mod 100, atom_concat('Class', C, CL), iri(CL, O) )
    ;   iri(p1, P), K1 is (K + 1) mod M, subject(K1, O)
    ;   label(P), format(string(O), "label ~d", [K])
    ;   iri(p2, P), xsd_integer(Ty), O = K^^Ty
    ;   iri(p3, P), C3 is K mod 1000, atom_concat(o, C3, L3), iri(L3, O)
    ).

%   The rdf_db form of an object.
db_object(V^^Ty, literal(type(Ty, A))) :- !, atom_number(A, V).
db_object(S, literal(A)) :- string(S), !, atom_string(A, S).
db_object(I, I).

rss(KB) :-
    read_file_to_string('/proc/self/status', S, []),
    sub_string(S, B, _, _, "VmRSS:"),
    sub_string(S, B, 40, _, Line),
    split_string(Line, " \t\n", " \t\n", Parts),
    include([X]>>(X \== ""), Parts, [_, V|_]),
    number_string(KB, V).

%   User CPU time of the process (SWI-Prolog's and the foreign library's work, and rdf_db's
%   background threads), not wall time: the figures do not depend on the machine's load.
cpu_time(G, T) :- cpu(T0), call(G), cpu(T1), T is T1 - T0.

cpu(T) :- statistics(process_cputime, T).

repeat_n(N, G) :- forall(between(1, N, _), G).

%   chunks(+M, -Lists): the triples of the set of 5*M, in chunks of 100,000 (20,000
%   subjects): both stores' forms, t(S, P, O) for howmodels and rdf(S, P, O) for rdf_db.
chunk(M, C0, Ts, Ds) :-
    C1 is min(M, C0 + 20000) - 1,
    findall(t(S, P, O), (between(C0, C1, K), triple(M, K, S, P, O)), Ts),
    maplist([t(S, P, O), rdf(S, P, D)]>>db_object(O, D), Ts, Ds).

chunk_start(M, C0) :-
    Last is M - 1,
    between(0, Last, C0),
    C0 mod 20000 =:= 0.

%   timed(:Goal, !Time): Goal, adding its wall time to the accumulator Time = t(T).
timed(G, Acc) :-
    cpu(T0), call(G), cpu(T1),
    arg(1, Acc, T), T2 is T + T1 - T0, nb_setarg(1, Acc, T2).

bench(N) :-
    M is N // 5,
    kb_open([]),
    rdf_reset_db,
    garbage_collect,
    format("~n## ~D triples~n~n", [N]),
    % asserts, one at a time; the triples are built before each chunk is timed
    A = t(0), D = t(0), RK = t(0), RD = t(0),
    forall(chunk_start(M, C0),
           ( chunk(M, C0, Ts, Ds),
             garbage_collect,
             rss(R0),
             timed(forall(member(t(S, P, O), Ts), owl_assert(S, P, O)), A),
             rss(R1),
             timed(forall(member(rdf(S, P, O), Ds), rdf_assert(S, P, O)), D),
             rss(R2),
             arg(1, RK, K0), K1 is K0 + R1 - R0, nb_setarg(1, RK, K1),
             arg(1, RD, D0), D1 is D0 + R2 - R1, nb_setarg(1, RD, D1)
           )),
    A = t(TA), D = t(TD), RK = t(MK), RD = t(MD),
    kb_size(NK), rdf_statistics(triples(ND)),
    must_equal(NK, ND, N),
    MemK is MK * 1024 / N, MemD is MD * 1024 / N,
    query_times(kb, M, [TL, UF, TR, TP]),
    query_times(db, M, [TLD, UFD, TRD, TPD]),
    % the batch form: one owl_assert_all/1 per chunk of 100,000
    kb_open([]),
    B = t(0),
    forall(chunk_start(M, C0), (chunk(M, C0, Ts, _), timed(owl_assert_all(Ts), B))),
    B = t(TBA),
    % loads
    tmp_file_stream(text, NT, Out),
    forall(( chunk_start(M, C0), chunk(M, C0, _, Ds), member(rdf(S, P, O), Ds) ),
           write_nt(Out, S, P, O)),
    close(Out),
    atom_concat(NT, '.nt', NTF), rename_file(NT, NTF),
    kb_open([]), rdf_reset_db, garbage_collect,
    cpu_time(kb_load(NTF), TK),
    cpu_time(rdf_load(NTF, [format(ntriples), graph(g), silent(true)]), TKD),
    delete_file(NTF),
    header,
    row("~D asserts (`owl_assert/3` vs `rdf_assert/3`)"-[N], s(TA), s(TD), insert_s),
    row("~D asserts, `owl_assert_all/1` of 100,000 at a time vs `rdf_assert/3`"-[N], s(TBA), s(TD), insert_s),
    row("5,000 lookups with the subject bound, first answer"-[], s(TL), s(TLD), bound_s),
    row("first answer of `owl_has(_,_,_)` over ~D triples, per call"-[N], us(UF), us(UFD), ahead_us),
    row("100 x `once(owl_has(_, type, 'Reaching'))` with 2,000 matches"-[], s(TR), s(TRD), once_type_s),
    row("10 x all 2,000 answers of `owl_has(_, type, 'Reaching')`"-[], s(TP), s(TPD), all_s),
    row("load ~D N-Triples (`kb_load/1` vs `rdf_load/2`)"-[N], s(TK), s(TKD), load_s),
    row("memory per triple (resident set growth while asserting)"-[], bytes(MemK), bytes(MemD), insert_bytes),
    kb_open([]), rdf_reset_db.

%   query_times(+Store, +M, -Times): the query rows of the table on Store (kb: howmodels, db:
%   rdf_db) holding the triples of 5*M: 5,000 subject-bound first answers, the first answer of
%   the open pattern (microseconds per call), 100 first answers and 10 x all answers of the
%   2,000 of type Reaching. Every query, the subject-bound lookups included, runs once before
%   it is timed (rdf_db builds and resizes some indexes on first use), and each row is the
%   best of three runs (single runs move by 10-40% on a loaded machine).
query_times(Store, M, [TL, UF, TR, TP]) :-
    forall(member(G, [any(_, _, _), any(_, type, _), any(_, _, reaching)]),
           aggregate_all(count, limit(3000, q(Store, G)), _)),
    findall(S, (between(1, 5000, I), K is (I * 7919) mod M, subject(K, S)), Subjects),
    forall(member(S, Subjects), once(q(Store, any(S, _, _)))),
    best_time(forall(member(S, Subjects), once(q(Store, any(S, _, _)))), TL),
    best_time(repeat_n(1000, once(q(Store, any(_, _, _)))), TF),
    UF is TF / 1000 * 1e6,
    best_time(repeat_n(100, once(q(Store, any(_, type, reaching)))), TR),
    best_time(repeat_n(10, aggregate_all(count, q(Store, any(_, type, reaching)), 2000)), TP).

%   best_time(:Goal, -T): the least CPU time of three runs of Goal.
best_time(G, T) :-
    findall(T1, (between(1, 3, _), cpu_time(G, T1)), Ts),
    min_list(Ts, T).

%   The same query on either store: `type` and `reaching` as each store names them.
q(kb, any(S, P0, O0)) :- kb_name(P0, P), kb_name(O0, O), owl_has(S, P, O).
q(db, any(S, P0, O0)) :- db_name(P0, P), db_name(O0, O), rdf(S, P, O).

kb_name(X, X) :- var(X), !.
kb_name(type, type) :- !.
kb_name(reaching, 'Reaching') :- !.
kb_name(X, X).

db_name(X, X) :- var(X), !.
db_name(type, T) :- !, rdf_type(T).
db_name(reaching, R) :- !, reaching(R).
db_name(X, X).

%   bench_load(+File): kb_load/1 and rdf_load/2 of an N-Triples file of this benchmark's
%   triples (any size), then the query rows on each; howmodels' rows are printed before rdf_db
%   loads, so a slow rdf_load still leaves them.
bench_load(File) :-
    kb_open([]),
    rss(R0),
    cpu_time(kb_load(File), TK),
    rss(R1),
    kb_size(N),
    M is N // 5,
    MemK is (R1 - R0) * 1024 / N,
    format("~n## ~D triples from ~w~n~n", [N, File]),
    query_times(kb, M, [TL, UF, TR, TP]),
    format("howmodels: load ~3f s (~0f bytes a triple), 5,000 subject lookups ~3f s, first answer of owl_has(_,_,_) ~2f us, 100 x once(type Reaching) ~3f s, 10 x all 2,000 ~3f s~n",
           [TK, MemK, TL, UF, TR, TP]),
    flush_output,
    cpu_time(rdf_load(File, [format(ntriples), graph(g), silent(true)]), TKD),
    rss(R2),
    MemD is (R2 - R1) * 1024 / N,
    query_times(db, M, [TLD, UFD, TRD, TPD]),
    header,
    row("load ~D N-Triples (`kb_load/1` vs `rdf_load/2`)"-[N], s(TK), s(TKD), load_s),
    row("5,000 lookups with the subject bound, first answer"-[], s(TL), s(TLD), bound_s),
    row("first answer of `owl_has(_,_,_)` over ~D triples, per call"-[N], us(UF), us(UFD), ahead_us),
    row("100 x `once(owl_has(_, type, 'Reaching'))` with 2,000 matches"-[], s(TR), s(TRD), once_type_s),
    row("10 x all 2,000 answers of `owl_has(_, type, 'Reaching')`"-[], s(TP), s(TPD), all_s),
    row("memory per triple (resident set growth while loading)"-[], bytes(MemK), bytes(MemD), load_bytes).

must_equal(A, B, N) :-
    (   A =:= N, B =:= N -> true
    ;   format(user_error, "bench: the stores hold ~w and ~w triples, not ~w~n", [A, B, N]), halt(1)
    ).

%   The table's header: with the floor (HOWMODELS_FLOOR, see floor/2) two more columns, what
%   oxigraph's store alone costs for the same work and howmodels' ratio to it.
header :-
    (   floor_file(_)
    ->  format("| operation | howmodels | rdf_db | ratio | oxigraph's Store alone | vs Store |~n|---|---:|---:|---:|---:|---:|~n")
    ;   format("| operation | howmodels | rdf_db | ratio |~n|---|---:|---:|---:|~n")
    ).

%   row(+Op, +Howmodels, +RdfDb, +FloorKey): a row of the table, with the floor's figure of
%   FloorKey when there is one.
row(Fmt-Args, A, B, Key) :-
    format(string(Op), Fmt, Args),
    val(A, VA, XA), val(B, VB, XB),
    Ratio is XA / max(XB, 1.0e-9),
    (   floor_file(_)
    ->  (   floor(Key, F)
        ->  A =.. [U, _], FT =.. [U, F], val(FT, VF, XF),
            RF is XA / max(XF, 1.0e-9),
            format("| ~s | ~s | ~s | ~2fx | ~s | ~2fx |~n", [Op, VA, VB, Ratio, VF, RF])
        ;   format("| ~s | ~s | ~s | ~2fx | - | - |~n", [Op, VA, VB, Ratio])
        )
    ;   format("| ~s | ~s | ~s | ~2fx |~n", [Op, VA, VB, Ratio])
    ).

%   floor_file(-File): HOWMODELS_FLOOR, the `name<TAB>value` lines of
%   `cargo run --release -p howmodels-kb --example oxigraph_floor -- --tsv N` (or `--load File`)
%   for the same triples (make bench-kb writes them).
floor_file(File) :-
    getenv('HOWMODELS_FLOOR', File),
    File \== ''.

:- dynamic floor_cache/2.

floor(Key, V) :-
    (   floor_cache(_, _)
    ->  true
    ;   floor_file(File),
        read_file_to_string(File, Text, []),
        split_string(Text, "\n", "", Lines),
        forall(( member(L, Lines), split_string(L, "\t", " ", [K, VS]), number_string(N, VS) ),
               ( atom_string(KA, K), assertz(floor_cache(KA, N)) ))
    ),
    floor_cache(Key, V).

val(s(T), S, T) :-
    (   T >= 1 -> format(string(S), "~3f s", [T])
    ;   Ms is T * 1000, format(string(S), "~3f ms", [Ms])
    ).
val(us(T), S, T) :- format(string(S), "~2f us", [T]).
val(bytes(B), S, B) :- format(string(S), "~0f bytes", [B]).

write_nt(Out, S, P, O) :-
    format(Out, "<~w> <~w> ", [S, P]),
    (   O = literal(type(T, V)) -> format(Out, "\"~w\"^^<~w>", [V, T])
    ;   O = literal(V) -> format(Out, "\"~w\"", [V])
    ;   format(Out, "<~w>", [O])
    ),
    format(Out, " .~n", []).
