/*  Instructions per call of the knowledge base's read predicates against rdf_db's, under
    callgrind (instruction counts do not follow the machine's load, unlike times):

        valgrind --tool=callgrind swipl bench/kb/calls.pl Case [Times]

    Case is one of: first (100,000 x once(owl_has(_,_,_))), all (50 x all 2,000 answers of
    owl_has(_, type, 'Reaching')), bound (20,000 x once(owl_has(S, _, _))), sparql (5 x all
    rows of SELECT ?s ?p ?o), and dfirst, dall, dbound (the same with rdf/3 of rdf_db). Both
    stores hold the same 30,003 triples (10,001 subjects: a type, an object property, a label).
    Times (default 1) repeats the case. Instructions per call = (total with Times = 3 - total
    with Times = 1) / (2 x calls), callgrind printing the totals ("Collected"): the difference
    of two runs of the same set-up, not a run of the set-up alone, whose garbage collections
    fall elsewhere. Without valgrind the script prints the CPU time of the case.
*/

:- use_module(library(semweb/rdf_db)).
:- prolog_load_context(directory, Dir),
   atomic_list_concat([Dir, '/../../prolog/how_models'], HM),
   use_module(HM).
:- initialization(main, main).

inst('http://howmodels.org/kb/instance#').
iri(L, I) :- inst(NS), atom_concat(NS, L, I).
subject(K, S) :- atom_concat(e, K, L), iri(L, S).
reaching('http://ias.cs.tum.edu/kb/knowrob.owl#Reaching').

main :-
    current_prolog_flag(argv, [Case|Rest]),
    (   Rest = [A|_] -> atom_number(A, Times) ; Times = 1 ),
    kb_open([]),
    M = 10000,
    reaching(R),
    forall(between(0, M, K),
           ( subject(K, S), K1 is (K + 1) mod M, subject(K1, O), iri(p1, P),
             ( K < 2000 -> T = R ; T = 'http://ias.cs.tum.edu/kb/knowrob.owl#Other' ),
             format(string(Lb), "label ~d", [K]), atom_string(LA, Lb),
             owl_assert(S, P, O), owl_assert(S, rdf:type, T), owl_assert(S, rdfs:label, Lb),
             rdf_assert(S, P, O), rdf_assert(S, rdf:type, T), rdf_assert(S, rdfs:label, literal(LA))
           )),
    statistics(process_cputime, T0),
    (   forall(between(1, Times, _), run(Case))
    ->  true
    ;   format(user_error, "calls.pl: no such case, or it failed: ~w~n", [Case]), halt(1)
    ),
    statistics(process_cputime, T1),
    D is T1 - T0,
    format("~w: ~3f s~n", [Case, D]).

subjects(Ss) :- findall(S, (between(1, 5000, I), K is (I * 7919) mod 10000, subject(K, S)), Ss).

run(first) :- forall(between(1, 100000, _), once(owl_has(_, _, _))).
run(all) :- forall(between(1, 50, _), aggregate_all(count, owl_has(_, type, 'Reaching'), 2000)).
run(bound) :- subjects(Ss), forall(between(1, 4, _), forall(member(S, Ss), once(owl_has(S, _, _)))).
run(sparql) :- forall(between(1, 5, _), aggregate_all(count, kb_sparql("SELECT ?s ?p ?o WHERE { ?s ?p ?o }", _), 30003)).
run(dfirst) :- forall(between(1, 100000, _), once(rdf(_, _, _))).
run(dall) :- reaching(R), rdf_equal(rdf:type, Ty), forall(between(1, 50, _), aggregate_all(count, rdf(_, Ty, R), 2000)).
run(dbound) :- subjects(Ss), forall(between(1, 4, _), forall(member(S, Ss), once(rdf(S, _, _)))).
