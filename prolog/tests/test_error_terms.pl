:- module(test_error_terms, []).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module('../how_models').
:- use_module(sparql_servers).
:- use_module(prereq).

/** <module> Errors as SWI-Prolog users catch them, one test per error term

Files and directories: the formal term SWI-Prolog's own open/3 and make_directory/1 raise for
the same path (existence_error/2, permission_error/3), so that one catch/3 serves both. SPARQL:
syntax_error(sparql(Message)) with the position as SWI's syntax errors in a text have it,
string(Text, CharNo); an update given to kb_sparql/2 and a query given to kb_sparql_update/1
are domain errors naming the predicate to use. Names: existence_error(rdf_prefix, P) as
rdf_global_id/2 raises it, domain errors for what is no IRI, local name, language tag or
KnowRob namespace. howmodels_error/1 remains for what no ISO or SWI error says.
*/

%   The formal term of SWI-Prolog's open(Path, write, _), or `none` when it opens.
swi_open_error(Path, Formal) :-
    catch(( open(Path, write, S), close(S), delete_file(Path), Formal = none ),
          error(Formal, _), true).

%   A path that open/3 cannot write for lack of permission: in a directory without write
%   permission (not for root, whom permissions do not stop), else under /sys (read-only).
:- dynamic unwritable_path/1.

unwritable(Path) :-
    unwritable_path(Path),
    !.
unwritable(Path) :-
    tmp_file(ro, D),
    make_directory(D),
    chmod(D, -w),
    directory_file_path(D, 'kb.ttl', P1),
    (   swi_open_error(P1, permission_error(_, _, _))
    ->  Path = P1
    ;   member(Path, ['/sys/kb.ttl', '/proc/kb.ttl']),
        swi_open_error(Path, permission_error(_, _, _))
    ->  true
    ;   missing_prerequisite("test_error_terms: no path here that open/3 refuses to write for lack of permission")
    ),
    !,
    assertz(unwritable_path(Path)).

%   The library opens RocksDB directories; without, the directory tests do not apply.
rocksdb :-
    (   kb_feature(rocksdb)
    ->  true
    ;   not_applicable("the library is built without rocksdb: kb_open/1 makes no directory")
    ).

%   A directory that make_directory/1 may not make (under /sys, read-only here).
refused_dir('/sys/howmodels_kb').

dir_refused :-
    refused_dir(Dir),
    catch((make_directory(Dir), delete_directory(Dir), Swi = none), error(Swi, _), true),
    (   Swi = permission_error(_, _, _)
    ->  true
    ;   missing_prerequisite("test_error_terms: make_directory/1 is permitted under /sys here")
    ).

formal(Goal, Formal, Context) :-
    catch((Goal, Formal = none, Context = none), error(Formal, Context), true).

:- begin_tests(error_terms, [setup(test_kb_open([])), cleanup(kb_close)]).

test(kb_save_into_a_directory_that_does_not_exist_is_an_existence_error) :-
    File = '/no/such/dir/kb.owl',
    formal(kb_save(File), Formal, context(PI, Msg)),
    assertion(Formal == existence_error(source_sink, File)),
    swi_open_error(File, Swi),
    assertion(Formal == Swi),
    assertion(PI == kb_save/1),
    assertion(sub_string(Msg, _, _, _, File)).

test(kb_save_where_writing_is_not_permitted_is_a_permission_error, [condition(unwritable(_))]) :-
    unwritable(File),
    formal(kb_save(File), Formal, _),
    swi_open_error(File, Swi),
    assertion(Formal == permission_error(open, source_sink, File)),
    assertion(Formal == Swi).

test(a_directory_that_cannot_be_made_is_an_existence_error, [condition(rocksdb)]) :-
    tmp_file_stream(text, F, S), close(S),  % a file: no directory can be made under it
    directory_file_path(F, kb, Dir),
    formal(kb_open([directory(Dir)], _), Formal, context(PI, _)),
    catch(make_directory(Dir), error(Swi, _), true),
    delete_file(F),
    assertion(Formal == existence_error(directory, Dir)),
    assertion(Formal == Swi),
    assertion(PI == kb_open/2).

test(a_directory_not_permitted_is_a_permission_error, [condition((rocksdb, dir_refused))]) :-
    refused_dir(Dir),
    catch(make_directory(Dir), error(Swi, _), true),
    formal(kb_open([directory(Dir)], _), Formal, _),
    assertion(Formal == permission_error(create, directory, Dir)),
    assertion(Formal == Swi).

test(a_sparql_syntax_error_is_a_syntax_error_with_its_position) :-
    Q = "SELECT ?s\nWHERE { ?s ?p ?o } LIMIT x",
    formal(kb_sparql(Q, _), Formal, Context),
    assertion(Formal = syntax_error(sparql(_))),
    Formal = syntax_error(sparql(Message)),
    assertion(string(Message)),
    assertion(sub_string(Message, _, _, _, "line 2")),
    assertion(Context = string(Q, _)),
    Context = string(_, CharNo),
    sub_string(Q, CharNo, 1, _, At),
    assertion(At == "x"),
    % print_message/2 shows where, as for a syntax error of read_term/2
    message_text(error(Formal, Context), Text),
    assertion(sub_string(Text, _, _, _, "** here **")).

message_text(E, Text) :-
    '$messages':translate_message(E, Lines, []),
    with_output_to(string(Text), print_message_lines(current_output, '', Lines)).

test(a_sparql_update_syntax_error_is_a_syntax_error_with_its_position) :-
    U = "INSERT DATA { inst:x a }",
    formal(kb_sparql_update(U), Formal, Context),
    assertion(Formal = syntax_error(sparql(_))),
    assertion(Context = string(U, _)).

test(kb_sparql_given_an_update_names_kb_sparql_update) :-
    U = "INSERT DATA { <http://a> <http://b> <http://c> }",
    formal(kb_sparql(U, _), Formal, context(PI, Msg)),
    assertion(Formal == domain_error(sparql_query, U)),
    assertion(PI == kb_sparql/2),
    assertion(sub_string(Msg, _, _, _, "kb_sparql_update")),
    assertion(\+ owl_has('http://a', _, _)).

test(kb_sparql_update_given_a_query_names_kb_sparql) :-
    Q = "SELECT * WHERE { ?s ?p ?o }",
    formal(kb_sparql_update(Q), Formal, context(PI, Msg)),
    assertion(Formal == domain_error(sparql_update, Q)),
    assertion(PI == kb_sparql_update/1),
    assertion(sub_string(Msg, _, _, _, "kb_sparql")).

test(a_construct_query_is_a_domain_error) :-
    Q = "CONSTRUCT { ?s ?p ?o } WHERE { ?s ?p ?o }",
    formal(kb_sparql(Q, _), Formal, _),
    assertion(Formal == domain_error(sparql_query, Q)).

test(kb_sparql_update_arguments_are_type_checked) :-
    formal(kb_sparql_update(f(x)), F1, context(PI, _)),
    assertion(F1 == type_error(text, f(x))),
    assertion(PI == kb_sparql_update/1),
    formal(kb_sparql_update(_), F2, _),
    assertion(F2 == instantiation_error).

test(an_unknown_prefix_is_an_existence_error_as_rdf_global_id_raises_it) :-
    formal(owl_assert(nope:thing, type, 'Cup'), F1, context(owl_assert/3, _)),
    assertion(F1 == existence_error(rdf_prefix, nope)),
    formal(owl_has('nope:thing', _, _), F2, _),
    assertion(F2 == existence_error(rdf_prefix, nope)).

test(a_name_that_is_no_iri_is_a_domain_error) :-
    formal(owl_assert(a, type, 'http://ex.org/a b'), F, _),
    assertion(F == domain_error(iri, 'http://ex.org/a b')).

test(a_name_that_is_no_local_name_is_a_domain_error) :-
    formal(owl_assert('a b', type, 'Cup'), F, _),
    assertion(F == domain_error(rdf_local_name, 'a b')).

test(a_language_tag_that_is_none_is_a_domain_error) :-
    formal(owl_assert(a, label, "x"@'not a tag'), F, _),
    assertion(F == domain_error(language_tag, 'not a tag')).

test(a_namespace_that_is_not_knowrob_is_a_domain_error) :-
    NS = 'http://example.org/kb#',
    formal(kb_set_option(knowrob_namespace(NS)), F1, context(kb_set_option/1, _)),
    assertion(F1 == domain_error(knowrob_namespace, NS)),
    formal(kb_open([knowrob_namespace(NS)], _), F2, _),
    assertion(F2 == domain_error(knowrob_namespace, NS)).

test(a_handle_form_names_its_own_arity) :-
    test_kb_open([], KB),
    formal(owl_assert(KB, nope:x, type, 'Cup'), _, context(PI1, _)),
    formal(kb_sparql(KB, "SELECT", _), _, string(_, _)),
    formal(kb_save(KB, '/no/such/dir/kb.owl'), F, context(PI2, _)),
    kb_close(KB),
    assertion(PI1 == owl_assert/4),
    assertion(PI2 == kb_save/2),
    assertion(F = existence_error(source_sink, _)).

test(what_no_iso_error_says_stays_a_howmodels_error) :-
    formal(select_trajectory(noSuchModel, [], _, _), F, _),
    assertion(F == howmodels_error(model)).

:- end_tests(error_terms).
