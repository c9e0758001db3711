:- module(test_errors, []).
:- use_module(library(plunit)).
:- use_module(prereq).
:- use_module('../how_models').
:- use_module(sparql_servers).

/** <module> Bad terms and bad input raise exceptions; the process keeps running */

%   The test of the build without RocksDB applies to that build only (a logged skip in the
%   build with it, which test_persistence.pl covers).
built_without_rocksdb :-
    (   kb_feature(rocksdb)
    ->  not_applicable("this library is built with rocksdb; the error of a build without it is not reachable")
    ;   true
    ).

:- begin_tests(errors, [setup(test_kb_open([])), cleanup(kb_close)]).

test(unbound_triple, [throws(error(instantiation_error, context(owl_assert/3, _)))]) :-
    owl_assert(_, type, 'Cup').

test(compound_subject, [throws(error(type_error(rdf_term, f(x)), _))]) :-
    owl_assert(f(x), type, 'Cup').

test(literal_subject, [throws(error(type_error(rdf_resource, "text"), context(owl_assert/3, _)))]) :-
    owl_assert("text", type, 'Cup').

test(bad_language_tag, [throws(error(domain_error(language_tag, 'not a tag'), _))]) :-
    owl_assert(x, label, "a"@'not a tag').

test(unknown_model, [throws(error(howmodels_error(model), _))]) :-
    select_trajectory(noSuchModel, [], _, _).

test(bad_trajectory, [throws(error(type_error(trajectory, _), _))]) :-
    owl_assert(m, type, 'ActionModel'),
    classify_trajectory(m, [[a, b, c]], _).

test(bad_context, [throws(error(type_error(observable_value, foo), _))]) :-
    select_trajectory(m, [foo], _, _).

test(bad_sparql, [throws(error(syntax_error(sparql(_)), string("SELECT WHERE {", _)))]) :-
    kb_sparql("SELECT WHERE {", _).

test(bad_file_format, [throws(error(howmodels_error(kb), _))]) :-
    tmp_file_stream(text, F0, S), close(S),
    atom_concat(F0, '.doc', F),
    kb_save(F).

test(syntax_error_in_file, [throws(error(howmodels_error(kb), _))]) :-
    tmp_file_stream(text, F0, S0), close(S0),
    atom_concat(F0, '.ttl', F),
    setup_call_cleanup(open(F, write, S), format(S, "<a> <b> .~n", []), close(S)),
    kb_load(F).

test(bad_segments_file, [throws(error(howmodels_error(parse), context(_, Msg)))]) :-
    tmp_file_stream(text, F, S0), close(S0),
    setup_call_cleanup(open(F, write, S), format(S, "{\"id\": 3}~n", []), close(S)),
    catch(kb_load_segments(F), E, (E = error(_, context(_, Msg)), string(Msg), throw(E))).

test(persistent_without_feature, [nondet, condition(built_without_rocksdb)]) :-
    tmp_file_stream(text, D, S), close(S), delete_file(D),
    owl_assert(kept, type, 'Cup'),
    kb_location(Where),
    catch(kb_open([directory(D)]), error(howmodels_error(kb), context(_, Msg)), true),
    sub_string(Msg, _, _, _, "rocksdb"),
    owl_has(kept, type, _),                 % the open knowledge base is still there
    kb_location(Still),
    Still == Where.

test(unknown_option, [throws(error(domain_error(kb_option, no_such_option(1)), context(kb_set_option/1, _)))]) :-
    kb_set_option(no_such_option(1)).

test(bad_option_value, [throws(error(howmodels_error(param), _))]) :-
    kb_set_option(confidence_factor(7.0)).

test(options_round_trip, [nondet]) :-
    kb_set_option(cluster_threshold(0.2)),
    kb_option(cluster_threshold(T)),
    T =:= 0.2,
    kb_option(relative_floor(F0)),
    F0 =:= 0.12,
    kb_set_option(relative_floor(0.1)),
    kb_option(relative_floor(F)),
    F =:= 0.1,
    kb_set_option(relative_threshold(0.3)),
    kb_option(relative_threshold(R)),
    R =:= 0.3,
    kb_set_option(resample(none)),
    kb_option(resample(none)),
    kb_set_option(resample(100)),
    kb_option(resample(100)).

test(tum_loader_errors_are_exceptions, [throws(error(howmodels_error(_), _))]) :-
    tmp_file_stream(text, F, S), close(S), delete_file(F),
    make_directory(F),
    kb_load_tum(F).                     % an empty directory is no TUM recording

test(rust_panic_is_an_exception) :-
    catch(how_models:'$hm_panic', E, true),
    E = error(rust_error(panic(_)), _).

%   README, Limits: integers within 64 bits; beyond, an error (never a truncated value).
test(integers_within_64_bits_round_trip, [nondet]) :-
    Max is 2**63 - 1,
    Min is -(2**63),
    owl_assert(int_probe, count, Max),
    owl_assert(int_probe, count, Min),
    owl_has(int_probe, count, Max^^_),
    owl_has(int_probe, count, Min^^_).

test(integers_beyond_64_bits_are_errors, [nondet, forall(member(I, [2**63, -(2**63) - 1, 10**30]))]) :-
    V is I,
    catch(owl_assert(int_probe_big, count, V), error(Formal, context(_, Message)), true),
    nonvar(Formal),
    (   string(Message) ; atom(Message) ),
    \+ owl_has(int_probe_big, count, _).

test(still_running_after_errors) :-
    owl_assert(alive, type, 'Cup'),
    owl_has(alive, type, _).

:- end_tests(errors).
