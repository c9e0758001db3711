:- module(test_names, []).
:- use_module(library(plunit)).
:- use_module('../how_models').
:- use_module(sparql_servers).

/** <module> Name resolution, literals and injection attempts */

rdf(L, I)  :- atom_concat('http://www.w3.org/1999/02/22-rdf-syntax-ns#', L, I).
kr(L, I)   :- atom_concat('http://ias.cs.tum.edu/kb/knowrob.owl#', L, I).
inst(L, I) :- atom_concat('http://howmodels.org/kb/instance#', L, I).
xsd(L, I)  :- atom_concat('http://www.w3.org/2001/XMLSchema#', L, I).

:- begin_tests(names, [setup(test_kb_open([])), cleanup(kb_close)]).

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


%   Hostile texts: syntax of N-Triples, Turtle and SPARQL, control characters, unicode, length.
hostile('a> <b').
hostile('"x" .').
hostile('}').
hostile('a\nb').
hostile('a\rb').
hostile('a\tb').
hostile('x\u0000y').
hostile('ünïcödé').
hostile('名前').
hostile('a;b').
hostile('a#b').
hostile('<http://x>').
hostile('_:b0').
hostile('?s').
hostile('a\\u003eb').
hostile('\' .').
hostile('') .
hostile(' ').
hostile(Long) :- length(L, 100000), maplist(=(0'a), L), atom_codes(Long, L).
hostile(LongEvil) :- length(L, 5000), maplist(=(0'>), L), atom_codes(LongEvil, L).

dump_all(D) :- findall(t(S, P, O), owl_has(S, P, O), L), msort(L, D).

%   As a name: refused with howmodels_error(kb) and nothing changed, or accepted as exactly
%   one new triple whose subject is the name's resolution.
test(hostile_names, [forall(hostile(H))]) :-
    dump_all(Before),
    length(Before, N0),
    catch(( owl_assert(H, type, 'Cup'), R = ok ), E, R = E),
    dump_all(After),
    (   R == ok
    ->  kb_short(I, H),
        atom(I),
        owl_has(I, _, _),
        length(After, N1), N1 =:= N0 + 1,
        subtract(After, Before, [t(S, _, _)]), S == I,
        owl_retract(H, type, 'Cup')
    ;   assertion(subsumes_term(error(howmodels_error(kb), _), R)),
        assertion(After == Before)
    ).

%   As an IRI's tail or a prefixed name's local part: the same.
test(hostile_iris, [forall((hostile(H), member(Make, [iri, prefixed])))]) :-
    (   Make == iri -> atom_concat('http://example.org/', H, X) ; X = knowrob:H ),
    dump_all(Before),
    catch(( owl_assert(probe, seeAlso, X), R = ok ), E, R = E),
    dump_all(After),
    (   R == ok
    ->  length(Before, N0), length(After, N1), N1 =:= N0 + 1,
        owl_retract(probe, seeAlso, X)
    ;   assertion(subsumes_term(error(howmodels_error(kb), _), R)),
        assertion(After == Before)
    ).

%   As literal text (and language-tagged text): always kept, byte for byte, as one triple.
test(hostile_literals, [forall(hostile(H))]) :-
    atom_string(H, Str),
    kb_size(N0),
    owl_assert(lit_probe, comment, Str),
    kb_size(N1), N1 =:= N0 + 1,
    owl_has(lit_probe, comment, V^^_), V == Str,
    kb_sparql("SELECT (COUNT(*) AS ?n) WHERE { ?s ?p ?o }", row(Count^^_)),
    Count =:= N1,
    owl_retract(lit_probe, comment, Str),
    kb_size(N0).

test(hostile_language_tags, [forall(hostile(H))]) :-
    kb_size(N0),
    catch(( owl_assert(lit_probe, comment, "x"@H), R = ok ), E, R = E),
    (   R == ok
    ->  kb_size(N1), N1 =:= N0 + 1, owl_retract(lit_probe, comment, "x"@H)
    ;   assertion(subsumes_term(error(howmodels_error(kb), _), R))
    ),
    kb_size(N0).

%   Blank nodes written together in one owl_assert_all/1 are one node (on a SPARQL server too:
%   one request); a single owl_assert/3 of a blank node on a server is refused, see
%   hostile_names ('_:b0').
test(blank_nodes_written_in_one_batch, [nondet]) :-
    kb_size(N0),
    owl_assert_all([t('_:x', type, 'Cup'), t('_:x', label, "in a batch"), t(batch_probe, near, '_:x')]),
    kb_size(N1),
    assertion(N1 =:= N0 + 3),
    owl_has(batch_probe, near, X),
    assertion(sub_atom(X, 0, _, _, '_:')),
    owl_has(B, label, "in a batch"),
    assertion(sub_atom(B, 0, _, _, '_:')),
    findall(C, owl_has(C, type, 'Cup'), Cups),
    assertion(memberchk(B, Cups)).

%   File names are used as given: nothing in them is run by a shell.
test(file_names_are_not_commands) :-
    tmp_file_stream(text, T, S), close(S), delete_file(T),
    atom_concat(T, '_pwned', Marker),
    format(atom(Evil), '~w; touch ~w.ttl', [T, Marker]),
    catch(kb_load(Evil), _, true),
    catch(kb_save(Evil), _, true),
    format(atom(Evil2), '$(touch ~w).ttl', [Marker]),
    catch(kb_save(Evil2), _, true),
    atom_concat(Marker, '.ttl', M1),
    assertion(\+ exists_file(M1)),
    assertion(\+ exists_file(Marker)),
    (   exists_file(Evil2) -> delete_file(Evil2) ; true ).

:- end_tests(names).
