:- module(test_handles, []).
:- use_module(library(plunit)).
:- use_module('../how_models').
:- use_module(sparql_servers).

/** <module> Several knowledge bases in one process, as handles (kb_open/2)

Handles are independent of each other and of the default knowledge base; a closed handle is an
existence error; closing a handle while a query iterates over it is a permission error (the
query goes on), and closing it afterwards works. The default knowledge base and the handles
other than the one opened with `[memory]` are on the test backend (sparql_servers.pl).
*/

:- begin_tests(handles, [setup(test_kb_open([])), cleanup(kb_close)]).

test(two_handles_and_the_default_are_independent) :-
    test_kb_open([], A),
    kb_open([memory], B),
    owl_assert(A, x, type, 'Cup'),
    owl_assert_all(B, [t(y, type, 'Cup'), t(z, type, 'Cup')]),
    owl_assert(w, type, 'Cup'),
    kb_size(A, NA), kb_size(B, NB), kb_size(ND),
    assertion(NA-NB-ND == 1-2-1),
    findall(S, owl_has(A, S, type, 'Cup'), SA),
    assertion(SA == ['http://howmodels.org/kb/instance#x']),
    assertion(\+ owl_has(B, x, _, _)),
    assertion(\+ owl_has(x, _, _)),
    findall(R, kb_sparql(B, "SELECT ?s WHERE { ?s a knowrob:Cup }", R), Rows),
    length(Rows, NR),
    assertion(NR =:= 2),
    owl_retract(B, y, type, 'Cup'),
    kb_size(B, NB1),
    assertion(NB1 =:= 1),
    kb_close(A),
    kb_close(B).

test(a_closed_handle_is_an_existence_error) :-
    test_kb_open([], A),
    kb_close(A),
    catch(owl_has(A, _, _, _), E1, true),
    assertion(subsumes_term(error(existence_error(kb, A), _), E1)),
    catch(owl_assert(A, x, type, 'Cup'), E2, true),
    assertion(subsumes_term(error(existence_error(kb, A), _), E2)),
    catch(kb_close(A), E3, true),
    assertion(subsumes_term(error(existence_error(kb, A), _), E3)).

test(closing_while_a_query_iterates_is_a_permission_error) :-
    test_kb_open([], A),
    owl_assert_all(A, [t(x, type, 'Cup'), t(y, type, 'Cup'), t(z, type, 'Cup')]),
    findall(S-E,
            ( owl_has(A, S, type, 'Cup'),
              catch((kb_close(A), E = closed), E0, E = E0)
            ),
            Seen),
    % the first two answers leave the query open; the last one releases its cursor
    assertion(length(Seen, 3)),
    Seen = [_-E1, _-E2, _-E3],
    assertion(subsumes_term(error(permission_error(close, kb, A), _), E1)),
    assertion(subsumes_term(error(permission_error(close, kb, A), _), E2)),
    assertion(E3 == closed),
    catch(kb_size(A, _), E4, true),
    assertion(subsumes_term(error(existence_error(kb, A), _), E4)).

test(an_open_sparql_query_also_blocks_the_close) :-
    test_kb_open([], A),
    owl_assert_all(A, [t(x, type, 'Cup'), t(y, type, 'Cup')]),
    once(( kb_sparql(A, "SELECT ?s WHERE { ?s ?p ?o }", _),
           catch(kb_close(A), E, true) )),
    assertion(subsumes_term(error(permission_error(close, kb, A), _), E)),
    kb_close(A).

:- end_tests(handles).
