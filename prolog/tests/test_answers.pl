:- module(test_answers, []).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module('../how_models').
:- use_module(sparql_servers).

/** <module> The answers owl_has/3 builds: every RDF term in its rdf11 form, shared variables

owl_has/3 unifies its answers through SWI-Prolog's C interface, IRIs from a cache of their
atoms (src/prolog/atoms.rs). These tests check what that path gives: each literal form as
library(semweb/rdf11) writes it, answers of a call whose arguments share a variable, and the
same atoms after more distinct IRIs than the cache holds and an atom garbage collection.
*/

xsd(Local, IRI) :- atom_concat('http://www.w3.org/2001/XMLSchema#', Local, IRI).

:- begin_tests(answers, [cleanup(kb_close)]).

test(every_literal_form_as_rdf11_writes_it) :-
    test_kb_open([]),
    owl_assert(s, p_int, 42),
    owl_assert(s, p_neg, -7),
    owl_assert(s, p_float, 2.5),
    owl_assert(s, p_string, "a string"),
    owl_assert(s, p_unicode, "Tür, Größe, 台所"),
    owl_assert(s, p_lang, "Hallo"@de),
    owl_assert(s, p_bool, true^^'http://www.w3.org/2001/XMLSchema#boolean'),
    owl_assert(s, p_custom, "x1"^^'http://example.org/dt#code'),
    owl_assert(s, p_one, "1"^^'http://www.w3.org/2001/XMLSchema#boolean'),
    owl_assert(s, p_iri, 'http://example.org/thing#one'),
    findall(P-O, owl_has(s, P, O), Answers),
    length(Answers, N),
    assertion(N =:= 10),
    xsd(integer, Int), xsd(double, Dbl), xsd(string, Str), xsd(boolean, Bool),
    forall(member(Short-Expected, [ p_int-(42^^Int), p_neg-((-7)^^Int), p_float-(2.5^^Dbl),
                                    p_string-("a string"^^Str), p_unicode-("Tür, Größe, 台所"^^Str),
                                    p_lang-("Hallo"@de), p_bool-(true^^Bool),
                                    p_custom-("x1"^^'http://example.org/dt#code'),
                                    p_one-(true^^Bool),
                                    p_iri-'http://example.org/thing#one' ]),
           (   kb_short(P, Short),
               assertion((member(P0-O, Answers), P0 == P, O == Expected))
           )).

test(a_literal_with_a_bound_datatype_unifies_its_value) :-
    test_kb_open([]),
    owl_assert(s, size, 3),
    xsd(integer, Int),
    findall(V, owl_has(s, size, V^^Int), Vs),
    assertion(Vs == [3]),
    findall(T, owl_has(s, size, 3^^T), Ts),
    assertion(Ts == [Int]).

test(a_variable_shared_by_subject_and_predicate) :-
    test_kb_open([]),
    owl_assert(r, r, o1),
    owl_assert(a, r, o2),
    owl_assert(b, c, o3),
    findall(X-O, owl_has(X, X, O), L),
    kb_short(R, r), kb_short(O1, o1),
    assertion(L == [R-O1]).

test(a_variable_shared_by_subject_and_object) :-
    test_kb_open([]),
    owl_assert(loop, near, loop),
    owl_assert(a, near, b),
    findall(X, owl_has(X, near, X), L),
    kb_short(Loop, loop),
    assertion(L == [Loop]),
    findall(X-Y, owl_has(X, _, Y), All),
    length(All, 2).

test(sparql_rows_in_rdf11_forms_with_null_for_unbound) :-
    test_kb_open([]),
    owl_assert(s, p_int, 42),
    owl_assert(s, p_lang, "Hallo"@de),
    owl_assert(s, p_iri, 'http://example.org/thing#one'),
    owl_assert(s, p_bool, "1"^^'http://www.w3.org/2001/XMLSchema#boolean'),
    kb_short(S, s), kb_short(PInt, p_int), kb_short(PLang, p_lang), kb_short(PIri, p_iri),
    kb_short(PBool, p_bool),
    format(atom(Q), "SELECT ?p ?o ?none WHERE { <~w> ?p ?o OPTIONAL { ?o <http://example.org/no> ?none } } ORDER BY ?p", [S]),
    findall(R, kb_sparql(Q, R), Rows),
    xsd(integer, Int), xsd(boolean, Bool),
    assertion(Rows == [ row(PBool, true^^Bool, '$null$'),
                        row(PInt, 42^^Int, '$null$'),
                        row(PIri, 'http://example.org/thing#one', '$null$'),
                        row(PLang, "Hallo"@de, '$null$') ]).

test(sparql_row_partly_bound_skips_what_does_not_unify) :-
    test_kb_open([]),
    owl_assert(a, near, b),
    owl_assert(c, near, d),
    kb_short(D, d),
    findall(X, kb_sparql("SELECT ?s ?o WHERE { ?s ?p ?o }", row(X, D)), Xs),
    kb_short(C, c),
    assertion(Xs == [C]).

test(sparql_ask_and_no_rows) :-
    test_kb_open([]),
    owl_assert(a, near, b),
    kb_sparql("ASK { ?s ?p ?o }", R1),
    assertion(R1 == row(true^^'http://www.w3.org/2001/XMLSchema#boolean')),
    findall(R, kb_sparql("SELECT * WHERE { ?s ?p ?o } LIMIT 0", R), None),
    assertion(None == []).

test(sparql_a_row_without_variables) :-
    test_kb_open([]),
    owl_assert(a, near, b),
    kb_short(A, a), kb_short(Near, near), kb_short(B, b),
    format(atom(Q), "SELECT * WHERE { <~w> <~w> <~w> }", [A, Near, B]),
    findall(R, kb_sparql(Q, R), Rs),
    assertion(Rs == [row]).

:- end_tests(answers).

:- begin_tests(answer_atoms, [cleanup(kb_close)]).

%   40,000 distinct subjects and objects: more IRIs than the atom cache's 16,384 slots, so
%   most answers evict another IRI's atom; then four threads at once.
test(more_iris_than_the_atom_cache_holds) :-
    kb_open([]),
    numlist(1, 20000, Is),
    maplist([I, t(S, near, O)]>>(atom_concat(e, I, S), atom_concat(o, I, O)), Is, Ts),
    owl_assert_all(Ts),
    maplist([t(S, _, O), SI-OI]>>(kb_short(SI, S), kb_short(OI, O)), Ts, Expected0),
    msort(Expected0, Expected),
    kb_short(Near, near),
    findall(S-O, owl_has(S, Near, O), L1),
    msort(L1, Sorted1),
    assertion(Sorted1 == Expected),
    garbage_collect,
    garbage_collect_atoms,
    findall(S-O, owl_has(S, Near, O), L2),
    msort(L2, Sorted2),
    assertion(Sorted2 == Expected),
    forall(member(S-_, Sorted2), assertion(sub_atom(S, 0, _, _, 'http://'))),
    % four threads at once, each evicting the others' IRIs from the shared cache
    length(Threads, 4),
    maplist([Id]>>thread_create(( findall(S-O, owl_has(S, Near, O), L),
                                  msort(L, Sorted),
                                  Sorted == Expected ), Id, []),
            Threads),
    maplist([Id]>>(thread_join(Id, Status), assertion(Status == true)), Threads).

:- end_tests(answer_atoms).
