:- module(test_names, []).
:- use_module(library(plunit)).
:- use_module('../how_models').

/** <module> Name resolution, literals and injection attempts */

rdf(L, I)  :- atom_concat('http://www.w3.org/1999/02/22-rdf-syntax-ns#', L, I).
kr(L, I)   :- atom_concat('http://ias.cs.tum.edu/kb/knowrob.owl#', L, I).
inst(L, I) :- atom_concat('http://howmodels.org/kb/instance#', L, I).
xsd(L, I)  :- atom_concat('http://www.w3.org/2001/XMLSchema#', L, I).

:- begin_tests(names, [setup(kb_open([])), cleanup(kb_close)]).

test(short_names_resolve) :-
    owl_assert(cup_1, type, 'Cup'),
    inst(cup_1, C), rdf(type, T), kr('Cup', K),
    owl_has(C, T, K),
    owl_has(cup_1, type, knowrob:'Cup'),
    owl_has(cup_1, rdf:type, 'knowrob:Cup'),
    owl_has('inst:cup_1', 'http://www.w3.org/1999/02/22-rdf-syntax-ns#type', K).

test(answers_are_full_iris) :-
    owl_assert(cup_2, type, 'Cup'),
    findall(P-O, owl_has(cup_2, P, O), L),
    rdf(type, T), kr('Cup', K),
    L == [T-K].

test(kb_short_both_ways) :-
    rdf(type, T),
    kb_short(T, type),
    kb_short(I, trajectory-'Mean'),
    I == 'http://howmodels.org/ontology/howmodels.owl#trajectory-Mean',
    kb_short(R, reachTraj), inst(reachTraj, R),
    kr('Mug', M), kb_short(M, S), S == knowrob:'Mug',
    kb_short('http://example.org/x', X), X == 'http://example.org/x'.

test(paper_dash_term_is_a_short_name) :-
    owl_assert(m1, predictable, trajectory-'Mean'),
    owl_has(m1, predictable, O),
    O == 'http://howmodels.org/ontology/howmodels.owl#trajectory-Mean'.

test(verbatim_listing_variable_reads_as_mean) :-
    owl_assert(m2, predictable, trajectory-Mean),
    var(Mean),
    owl_has(m2, predictable, O),
    O == 'http://howmodels.org/ontology/howmodels.owl#trajectory-Mean',
    owl_has(m2, predictable, trajectory-_).

test(literals_round_trip) :-
    owl_assert(lit, label, "hello"),
    owl_assert(lit, comment, "chat"@fr),
    owl_assert(lit, clusterId, 42),
    owl_assert(lit, hm:cohesion, 0.25),
    owl_assert(lit, hm:frame, '2020'^^xsd:gYear),
    owl_assert(lit, hm:episode, literal(type(xsd:string, '0-3'))),
    xsd(string, XS), xsd(integer, XI), xsd(double, XD), xsd(gYear, XY),
    owl_has(lit, label, L1), L1 == "hello"^^XS,
    owl_has(lit, label, "hello"),
    owl_has(lit, comment, C), C == "chat"@fr,
    owl_has(lit, clusterId, N), N == 42^^XI,
    owl_has(lit, clusterId, 42),
    owl_has(lit, hm:cohesion, D), D == 0.25^^XD,
    owl_has(lit, hm:frame, Y), Y == "2020"^^XY,
    owl_has(lit, hm:episode, E), E == "0-3"^^XS.

test(partial_object_pattern) :-
    owl_assert(lit2, clusterId, 7),
    owl_has(lit2, clusterId, V^^T),
    V == 7,
    xsd(integer, T).

test(retract) :-
    owl_assert(gone, type, 'Cup'),
    owl_retract(gone, type, 'Cup'),
    \+ owl_has(gone, _, _).

test(bad_names_rejected, [forall(member(Bad, ['a b', 'x>y', 'http://ex.org/a> <http://x> <http://y',
                                             'http://ex.org/a b', 'nope:thing', 'knowrob:a}b',
                                             'x"y', '']))]) :-
    catch((owl_assert(Bad, type, 'Cup'), Thrown = false), error(howmodels_error(kb), _), Thrown = true),
    Thrown == true.

test(literal_text_is_not_syntax) :-
    Evil = "\" . <http://x> <http://y> <http://z> . } ; DROP ALL ; #",
    owl_assert(evil, label, Evil),
    owl_has(evil, label, L),
    L = S^^_, S == Evil,
    kb_sparql("SELECT (COUNT(*) AS ?n) WHERE { ?s ?p ?o }", row(Count^^_)),
    kb_size(Count).

test(sparql_is_read_only, [nondet]) :-
    kb_size(N),
    catch(kb_sparql("DELETE WHERE { ?s ?p ?o }", _), error(howmodels_error(kb), _), true),
    catch(kb_sparql("CLEAR ALL", _), error(howmodels_error(kb), _), true),
    kb_size(N),
    N > 0.

:- end_tests(names).
