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

%   The errors of a name that makes no RDF term (src/prolog/fail.rs): an unknown prefix, a
%   value outside the names' domains (IRI, local name, language tag, blank node), or what only
%   this library can say.
name_error(error(existence_error(rdf_prefix, _), _)).
name_error(error(domain_error(_, _), _)).
name_error(error(howmodels_error(kb), _)).

test(bad_names_rejected, [forall(member(Bad, ['a b', 'x>y', 'http://ex.org/a> <http://x> <http://y',
                                             'http://ex.org/a b', 'nope:thing', 'knowrob:a}b',
                                             'x"y', '']))]) :-
    catch((owl_assert(Bad, type, 'Cup'), Thrown = false), E, (name_error(E) -> Thrown = true ; throw(E))),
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
    catch(kb_sparql("DELETE WHERE { ?s ?p ?o }", _), error(domain_error(sparql_query, _), _), true),
    catch(kb_sparql("CLEAR ALL", _), error(domain_error(sparql_query, _), _), true),
    kb_size(N),
    N > 0.


%   Hostile texts: syntax of N-Triples, Turtle and SPARQL, control characters, unicode, length.
%   hostile(Key, Text).
hostile(Key, H) :- hostile_text(Key, H).

hostile_text(ntriples, 'a> <b').
hostile_text(quoted, '"x" .').
hostile_text(brace, '}').
hostile_text(newline, 'a\nb').
hostile_text(return, 'a\rb').
hostile_text(tab, 'a\tb').
hostile_text(nul, 'x\u0000y').
hostile_text(latin, 'ünïcödé').
hostile_text(cjk, '名前').
hostile_text(semicolon, 'a;b').
hostile_text(hash, 'a#b').
hostile_text(iri, '<http://x>').
hostile_text(blank, '_:b0').
hostile_text(variable, '?s').
hostile_text(escape, 'a\\u003eb').
hostile_text(quote_dot, '\' .').
hostile_text(empty, '').
hostile_text(space, ' ').
hostile_text(long, Long) :- length(L, 100000), maplist(=(0'a), L), atom_codes(Long, L).
hostile_text(long_evil, LongEvil) :- length(L, 5000), maplist(=(0'>), L), atom_codes(LongEvil, L).

hostile(H) :- hostile(_, H).

%   What each hostile text is, as a subject name, as the tail of an IRI and as the local part
%   of a prefixed name: accepted (one new triple) or refused with name_refusal/2 and a message
%   holding Text. Accepted: what is a valid IRI or local name (unicode letters, a long name);
%   as a subject, `_:b0` is a blank node in the embedded store and refused on a SPARQL server
%   before anything is written (a label there names a fresh node no later request can name).
expect(name, Key, E) :-
    (   memberchk(Key, [latin, cjk, long]) -> E = accepted
    ;   Key == blank -> E = blank
    ;   Key == iri -> E = refused("invalid IRI")
    ;   Key == empty -> E = refused("empty name")
    ;   E = refused("invalid local name")
    ).
expect(iri, Key, E) :-
    (   memberchk(Key, [latin, cjk, long, semicolon, hash, blank, variable, empty]) -> E = accepted
    ;   E = refused("invalid IRI")
    ).
expect(prefixed, Key, E) :-
    (   memberchk(Key, [latin, cjk, long]) -> E = accepted
    ;   E = refused("invalid local name")
    ).

%   The error a bad name raises, by the message it holds: the domain errors of
%   src/prolog/fail.rs for what is no IRI or no local name, howmodels_error(kb) for the rest
%   (an empty name, a blank node a server cannot name).
name_refusal("invalid IRI", domain_error(iri, _)) :- !.
name_refusal("invalid local name", domain_error(rdf_local_name, _)) :- !.
name_refusal(_, howmodels_error(kb)).

dump_all(D) :- findall(t(S, P, O), owl_has(S, P, O), L), msort(L, D).

%   Asserting Triple (built from the hostile text) raised or not as Expect says; nothing
%   changed when refused, exactly one new triple when accepted.
check_hostile(Expect, Assert, Retract) :-
    dump_all(Before),
    length(Before, N0),
    catch(( call(Assert), R = ok ), E, R = E),
    dump_all(After),
    (   Expect = refused(Text)
    ->  name_refusal(Text, Formal),
        assertion(subsumes_term(error(Formal, context(_, _)), R)),
        R = error(_, context(_, Msg)),
        assertion(sub_string(Msg, _, _, _, Text)),
        assertion(After == Before)
    ;   assertion(R == ok),
        length(After, N1),
        assertion(N1 =:= N0 + 1),
        call(Retract)
    ).

%   As a subject name.
test(hostile_names, [forall(hostile(Key, H))]) :-
    expect(name, Key, Expect0),
    test_backend(Kind),
    (   Expect0 == blank
    ->  (   Kind == memory
        ->  Expect = accepted
        ;   Expect = refused("cannot be named in a request")
        )
    ;   Expect = Expect0
    ),
    check_hostile(Expect, owl_assert(H, type, 'Cup'), owl_retract(H, type, 'Cup')),
    (   Expect == accepted, Expect0 \== blank
    ->  kb_short(I, H),                 % the subject of the triple is the name's resolution
        assertion(atom(I)),
        assertion(\+ owl_has(I, type, 'Cup'))
    ;   true
    ).

%   As an IRI's tail or a prefixed name's local part.
test(hostile_iris, [forall((hostile(Key, H), member(Make, [iri, prefixed])))]) :-
    (   Make == iri -> atom_concat('http://example.org/', H, X) ; X = knowrob:H ),
    expect(Make, Key, Expect),
    check_hostile(Expect, owl_assert(probe, seeAlso, X), owl_retract(probe, seeAlso, X)).

%   An accepted name resolves to the subject of the one triple it adds.
test(accepted_names_are_their_subjects, [forall(( hostile(Key, H), expect(name, Key, accepted) ))]) :-
    owl_assert(H, type, 'Cup'),
    kb_short(I, H),
    assertion(owl_has(I, type, 'Cup')),
    owl_retract(H, type, 'Cup').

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
    ;   assertion(name_error(R))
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

%   A blank node read back names its node again in the embedded store; on a SPARQL server it
%   cannot (a label in a request is a fresh node there): a pattern or a retraction naming it
%   raises an error that says so, and nothing changes.
test(blank_nodes_read_back, [nondet]) :-
    owl_assert_all([t('_:rb', label, "read back"), t('_:rb', type, 'Cup')]),
    owl_has(B, label, "read back"),
    assertion(sub_atom(B, 0, _, _, '_:')),
    kb_size(N0),
    test_backend(Kind),
    (   Kind == memory
    ->  assertion(owl_has(B, type, 'Cup')),
        owl_retract(B, type, 'Cup'),
        kb_size(N1),
        assertion(N1 =:= N0 - 1)
    ;   catch(( owl_has(B, type, 'Cup'), R1 = answered ), E1, R1 = E1),
        assertion(blank_node_refused(R1)),
        catch(( owl_retract(B, type, 'Cup'), R2 = retracted ), E2, R2 = E2),
        assertion(blank_node_refused(R2)),
        kb_size(N1),
        assertion(N1 =:= N0)
    ).

blank_node_refused(error(_, context(_, Msg))) :-
    sub_string(Msg, _, _, _, "of a knowledge base on a SPARQL server cannot be named in a request").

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
