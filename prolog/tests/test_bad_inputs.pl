:- module(test_bad_inputs, []).
:- use_module(library(plunit)).
:- use_module(library(readutil)).
:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module('../how_models').
:- use_module(sparql_servers).
:- use_module(gen_segments).

/** <module> The bad-input corpus and bad terms: specific errors, nothing changed

The files of tests/bad_inputs (listed with the expected error text in CASES.tsv, shared with
tests/bad_inputs.rs) given to kb_load/1, kb_load_segments/1 and kb_load_tum/1, and a table of
bad terms given to every public predicate of how_models.pl. Each case must raise an exception
of the expected shape (and, for the files, with the expected text in its message), and the
store must be exactly as it was (compared as a sorted dump of all triples).
*/

:- prolog_load_context(directory, Dir),
   atomic_list_concat([Dir, '/../../tests/bad_inputs'], Corpus0),
   absolute_file_name(Corpus0, Corpus),
   retractall(corpus_dir(_)),
   assertz(corpus_dir(Corpus)).
:- dynamic corpus_dir/1.

%   case(-Kind, -AbsPath, -Fragment) for each line of CASES.tsv.
corpus_case(Kind, Path, Fragment) :-
    corpus_dir(Dir),
    atomic_list_concat([Dir, '/CASES.tsv'], Manifest),
    read_file_to_string(Manifest, Text, [encoding(utf8)]),
    split_string(Text, "\n", "", Lines),
    member(Line, Lines),
    Line \== "",
    \+ sub_string(Line, 0, 1, _, "#"),
    split_string(Line, "\t", "", [K, Rel, Fragment]),
    atom_string(Kind, K),
    atomic_list_concat([Dir, '/', Rel], Path).

dump(Triples) :-
    findall(t(S, P, O), owl_has(S, P, O), L),
    msort(L, Triples).

%   The loader of each kind of file.
loader(rdf, kb_load).
loader(segments, kb_load_segments).
loader(tum, kb_load_tum).
loader(mocap, kb_load_mocap).

message_of(error(_, context(_, Msg)), S) :-
    (   string(Msg) -> S = Msg
    ;   format(string(S), "~w", [Msg])
    ).

learned :-
    test_kb_open([]),
    tmp_file_stream(text, File, S), close(S),
    write_reaching_segments(File, 6),
    kb_load_segments(File),
    paper_listing,
    owl_assert(kept, label, "kept"@en),
    action_model_status(reachTrajModel, learned).

%   The formal term of a corpus case: a file of a recording that is not there is an ISO
%   existence error (src/prolog/fail.rs), anything else a howmodels_error.
corpus_formal(Fragment, Formal) :-
    (   sub_string(Fragment, _, _, _, "No such file or directory")
    ->  Formal = existence_error(source_sink, _)
    ;   Formal = howmodels_error(_)
    ).

:- begin_tests(bad_input_files, [setup(learned), cleanup(kb_close)]).

test(corpus_is_there) :-
    aggregate_all(count, (corpus_case(K, _, _), loader(K, _)), N),
    N >= 40.

test(file, [forall((corpus_case(Kind, Path, Fragment), loader(Kind, Pred)))]) :-
    dump(Before),
    Goal =.. [Pred, Path],
    catch((Goal, Thrown = none), E, Thrown = E),
    assertion(Thrown \== none),
    corpus_formal(Fragment, Formal),
    assertion(Thrown = error(Formal, context(Pred/1, _))),
    message_of(Thrown, Msg),
    assertion(sub_string(Msg, _, _, _, Fragment)),
    dump(After),
    assertion(After == Before),
    action_model_status(reachTrajModel, Status),
    assertion(Status == learned).

:- end_tests(bad_input_files).

%!  bad_term(-Goal, -Expected) is nondet.
%
%   A call of a public predicate with a bad argument and the exception it must raise (a
%   pattern: subsumes_term/2), or `fails` for queries whose answer cannot match.

bad_term(kb_open(foo),                         error(type_error(list, foo), _)).
bad_term(kb_open(_),                           error(instantiation_error, _)).
bad_term(kb_open([directory(f(x))]),           error(type_error(atomic, f(x)), _)).
bad_term(kb_open([dirctory('/tmp/kb')]),       error(domain_error(kb_open_option, dirctory('/tmp/kb')), _)).
bad_term(kb_open([sparql(f(x))]),               error(type_error(atomic, f(x)), _)).
bad_term(kb_open([sparql('http://127.0.0.1:1/q'), timeout(-1)]), error(domain_error(positive_number, -1), _)).
bad_term(kb_open([sparql('https://ex.org/q')]), error(howmodels_error(sparql), context(kb_open/1, _))).
bad_term(kb_open([sparql('http://127.0.0.1:1/q')]), error(howmodels_error(sparql), context(kb_open/1, _))).
bad_term(kb_open([memory, _]),                 error(instantiation_error, _)).
bad_term(kb_feature(f(x)),                     fails).
bad_term(kb_open([dirctory(x)], _),            error(domain_error(kb_open_option, dirctory(x)), _)).
bad_term(kb_open(foo, _),                      error(type_error(list, foo), _)).
bad_term(kb_open([], already),                 error(uninstantiation_error(already), _)).
bad_term(kb_close(_),                          error(instantiation_error, _)).
bad_term(kb_close(foo),                        error(type_error(kb, foo), _)).
bad_term(kb_size(foo, _),                      error(type_error(kb, foo), _)).
bad_term(kb_statistics(_, _),                  error(instantiation_error, _)).
bad_term(owl_assert(foo, a, type, 'Cup'),      error(type_error(kb, foo), _)).
bad_term(owl_retract(_, a, type, 'Cup'),       error(instantiation_error, _)).
bad_term(owl_assert_all(42, []),               error(type_error(kb, 42), _)).
bad_term(owl_has(f(x), _, _, _),               error(type_error(kb, f(x)), _)).
bad_term(kb_load(foo, 'x.ttl'),                error(type_error(kb, foo), _)).
bad_term(kb_sparql(foo, "SELECT * WHERE { ?s ?p ?o }", _), error(type_error(kb, foo), _)).
bad_term(kb_location(nowhere),                 fails).
bad_term(kb_size(foo),                         fails).
bad_term(kb_set_option(_),                     error(instantiation_error, _)).
bad_term(kb_set_option(foo),                   error(type_error(compound, foo), _)).
bad_term(kb_set_option(cluster_threshold(1, 2)), error(domain_error(option, cluster_threshold(1, 2)), _)).
bad_term(kb_set_option(cluster_threshold(abc)), error(type_error(option_value, abc), context(kb_set_option/1, _))).
bad_term(kb_set_option(resample("x")),         error(type_error(option_value, "x"), _)).
bad_term(kb_set_option(cluster_threshold(-1.0)), error(howmodels_error(param), context(kb_set_option/1, _))).
bad_term(kb_set_option(no_such_option(1)),     error(domain_error(kb_option, no_such_option(1)), context(kb_set_option/1, _))).
bad_term(kb_set_option(cluster_threshold(_)),  error(instantiation_error, context(kb_set_option/1, _))).
bad_term(kb_set_option(cluster_dims(x)),       error(type_error(option_value, x), _)).
bad_term(kb_set_option(f(x)),                  error(domain_error(kb_option, f(x)), _)).
bad_term(kb_option(f(x, y)),                   fails).
bad_term(kb_statistics(f(x, y)),               fails).
bad_term(owl_assert(_, type, 'Cup'),           error(instantiation_error, context(owl_assert/3, _))).
bad_term(owl_assert(a, _, 'Cup'),              error(instantiation_error, context(owl_assert/3, _))).
bad_term(owl_assert(a, type, _),               error(instantiation_error, context(owl_assert/3, _))).
bad_term(owl_assert(a, label, _^^xsd:string),  error(instantiation_error, context(owl_assert/3, _))).
bad_term(owl_assert(f(x), type, 'Cup'),        error(type_error(rdf_term, f(x)), context(owl_assert/3, _))).
bad_term(owl_assert(a, type, [1, 2]),          error(type_error(rdf_term, [1, 2]), _)).
bad_term(owl_assert(a, "type", b),             error(type_error(rdf_resource, "type"), context(owl_assert/3, _))).
bad_term(owl_assert(a, 42, b),                 error(type_error(rdf_resource, 42), _)).
bad_term(owl_assert("s", type, b),             error(type_error(rdf_resource, "s"), _)).
bad_term(owl_assert('a b', type, 'Cup'),       error(domain_error(rdf_local_name, 'a b'), context(owl_assert/3, _))).
bad_term(owl_assert(a, label, f(x)^^xsd:string), error(type_error(rdf_term, _), _)).
bad_term(owl_assert(a, label, "x"@f(y)),       error(type_error(rdf_term, _), _)).
bad_term(owl_assert(a, label, "x"@'not a tag'), error(domain_error(language_tag, 'not a tag'), _)).
bad_term(owl_assert(a, label, literal(f(x))),  error(type_error(rdf_term, literal(f(x))), _)).
bad_term(owl_assert(nope:thing, type, 'Cup'),  error(existence_error(rdf_prefix, nope), context(owl_assert/3, _))).
bad_term(owl_assert(a, type, 'http://ex.org/a b'), error(domain_error(iri, 'http://ex.org/a b'), _)).
bad_term(owl_retract(_, _, _),                 error(instantiation_error, context(owl_retract/3, _))).
bad_term(owl_assert_all(_),                    error(instantiation_error, context(owl_assert_all/1, _))).
bad_term(owl_assert_all(foo),                  error(type_error(list, foo), context(owl_assert_all/1, _))).
bad_term(owl_assert_all([t(b, type, 'Cup')|_]), error(instantiation_error, _)).
bad_term(owl_assert_all([t(b, type, 'Cup'), f(x)]), error(type_error(triple, f(x)), context(owl_assert_all/1, _))).
bad_term(owl_assert_all([t(b, type, 'Cup'), t(c, _, 'Cup')]), error(instantiation_error, _)).
bad_term(owl_assert_all([t(b, type, 'Cup'), t(c, type, f(x))]), error(type_error(rdf_term, f(x)), _)).
bad_term(owl_retract(f(x), type, 'Cup'),       error(type_error(rdf_term, f(x)), context(owl_retract/3, _))).
bad_term(owl_has(f(x), _, _),                  error(type_error(rdf_term, f(x)), context(owl_has/3, _))).
bad_term(owl_has(_, "type", _),                error(type_error(rdf_resource, "type"), context(owl_has/3, _))).
bad_term(owl_has(_, _, g(1)),                  error(type_error(rdf_term, g(1)), _)).
bad_term(kb_short(_, _),                       error(instantiation_error, _)).
bad_term(kb_short(f(x), _),                    error(type_error(iri, f(x)), context(kb_short/2, _))).
bad_term(kb_short(_, f(x)),                    error(type_error(rdf_term, f(x)), context(kb_short/2, _))).
bad_term(kb_load(_),                           error(instantiation_error, _)).
bad_term(kb_load(f(x)),                        error(_, _)).
bad_term(kb_load('/no/such/file.ttl'),         error(existence_error(source_sink, _), _)).
bad_term(kb_save(_),                           error(instantiation_error, _)).
bad_term(kb_save('/no/such/dir/x.ttl'),        error(existence_error(source_sink, '/no/such/dir/x.ttl'), context(kb_save/1, _))).
bad_term(kb_save('/tmp/x.doc'),                error(howmodels_error(kb), context(kb_save/1, _))).
bad_term(kb_sparql(f(x), _),                   error(type_error(text, f(x)), context(kb_sparql/2, _))).
bad_term(kb_sparql(_, _),                      error(instantiation_error, context(kb_sparql/2, _))).
bad_term(kb_sparql("SELECT * WHERE { ?s ?p", _), error(syntax_error(sparql(_)), string("SELECT * WHERE { ?s ?p", _))).
bad_term(kb_sparql("INSERT DATA { <http://a> <http://b> <http://c> }", _), error(domain_error(sparql_query, _), context(kb_sparql/2, _))).
bad_term(kb_load_segments(_),                  error(instantiation_error, _)).
bad_term(kb_load_segments('/no/such/file.jsonl'), error(existence_error(source_sink, _), _)).
bad_term(kb_load_tum('/no/such/dir'),          error(existence_error(source_sink, '/no/such/dir'), _)).
bad_term(kb_load_tum(f(x)),                    error(_, _)).
bad_term(kb_load_mocap('/no/such/file.csv'),   error(existence_error(source_sink, _), _)).
bad_term(kb_load_mocap(f(x)),                  error(_, _)).
bad_term(kb_load_mocap('/no/such/file.csv', foo), error(type_error(list, foo), _)).
bad_term(kb_load_mocap('tests/bad_inputs/mocap', [speed(1)]), error(domain_error(mocap_option, speed(1)), context(kb_load_mocap/2, _))).
bad_term(kb_load_mocap('tests/bad_inputs/mocap', [max_gap(x)]), error(type_error(nonneg, x), _)).
bad_term(action_model(f(x)),                   error(type_error(rdf_term, f(x)), context(action_model/1, _))).
bad_term(action_model(noSuchModel),            fails).
bad_term(action_model_status(f(x), _),         error(type_error(rdf_term, f(x)), context(action_model_status/2, _))).
bad_term(action_model_status(_, _),            error(_, context(action_model_status/2, _))).
bad_term(action_model_learn(f(x)),             error(type_error(rdf_term, f(x)), context(action_model_learn/1, _))).
bad_term(action_model_learn(noSuchModel),      error(howmodels_error(_), context(action_model_learn/1, _))).
bad_term(action_model_rule(f(x), _, _),        error(type_error(rdf_term, f(x)), context(action_model_rule/3, _))).
bad_term(action_model_rule(noSuchModel, _, _), error(howmodels_error(model), _)).
bad_term(action_model_cluster(reachTrajModel, f(x), _), error(type_error(rdf_term, f(x)), context(action_model_cluster/3, _))).
bad_term(action_model_cluster(noSuchModel, _, _), error(howmodels_error(model), _)).
bad_term(action_model_instance(f(x), _),        error(type_error(rdf_term, f(x)), context(action_model_instance/2, _))).
bad_term(action_model_instance(reachTrajModel, f(x)), error(type_error(rdf_term, f(x)), context(action_model_instance/2, _))).
bad_term(action_model_instance(noSuchModel, _), error(howmodels_error(model), _)).
bad_term(select_trajectory(reachTrajModel, foo, _, _), error(type_error(list, foo), _)).
bad_term(select_trajectory(reachTrajModel, [a=b|_], _, _), error(instantiation_error, _)).
bad_term(select_trajectory(reachTrajModel, [foo], _, _), error(type_error(observable_value, foo), context(select_trajectory/4, _))).
bad_term(select_trajectory(reachTrajModel, [objectActedOn=f(x)], _, _), error(type_error(rdf_term, f(x)), _)).
bad_term(select_trajectory(reachTrajModel, [f(x)='Cup'], _, _), error(type_error(rdf_term, f(x)), _)).
bad_term(select_trajectory(noSuchModel, [], _, _), error(howmodels_error(model), context(select_trajectory/4, _))).
bad_term(select_trajectory(f(x), [], _, _),    error(type_error(rdf_term, f(x)), _)).
bad_term(select_path(reachTrajModel, [], foo, _, _, _), error(type_error(list, foo), _)).
bad_term(select_path(reachTrajModel, [], [goal([1, 2])], _, _, _), error(type_error(point, [1, 2]), context(select_path/6, _))).
bad_term(select_path(reachTrajModel, [], [goal([0, 0, 0]), speed(1)], _, _, _), error(domain_error(select_path_option, speed(1)), context(select_path/6, _))).
bad_term(select_path(reachTrajModel, [], [], _, _, _), error(domain_error(select_path_options, []), _)).
bad_term(select_path(noSuchModel, [], [goal([0, 0, 0])], _, _, _), error(howmodels_error(model), context(select_path/6, _))).
bad_term(classify_trajectory(reachTrajModel, [[a, b, c]], _), error(type_error(trajectory, _), context(classify_trajectory/3, _))).
bad_term(classify_trajectory(reachTrajModel, [[1, 2]], _), error(type_error(trajectory, _), _)).
bad_term(classify_trajectory(reachTrajModel, 42, _), error(type_error(trajectory, 42), _)).
bad_term(classify_trajectory(reachTrajModel, "x", _), error(type_error(trajectory, "x"), _)).
bad_term(classify_trajectory(reachTrajModel, [[1, 2, 3]], _), error(howmodels_error(_), context(classify_trajectory/3, _))).
bad_term(classify_trajectory(reachTrajModel, [[1, 2, 3]|_], _), error(type_error(trajectory, [[1, 2, 3]|_]), context(classify_trajectory/3, _))).
bad_term(classify_trajectory(reachTrajModel, "1 2"^^hm:trajectory, _), error(howmodels_error(_), _)).
bad_term(classify_trajectory(reachTrajModel, f(1)^^hm:trajectory, _), error(type_error(trajectory, _), _)).
bad_term(classify_trajectory(reachTrajModel, kept, _), error(type_error(trajectory, kept), _)).
bad_term(classify_trajectory(noSuchModel, [[1, 2, 3]], _), error(howmodels_error(model), _)).
bad_term(predict_context(reachTrajModel, foo(1), _), error(type_error(_, _), context(predict_context/3, _))).
bad_term(predict_context(reachTrajModel, [[1, 2, 3], [x, 2, 3]], _), error(type_error(trajectory, _), _)).
bad_term(predict_context(noSuchModel, [[1, 2, 3]], _), error(howmodels_error(model), _)).

%   The handle forms (each knowledge-base predicate with a handle first) and what came with them.
bad_term(kb_default(foo),                      fails).
bad_term(kb_location(foo, _),                  error(type_error(kb, foo), _)).
bad_term(kb_set_option(foo, cluster_seed(1)),  error(type_error(kb, foo), _)).
bad_term(kb_option(_, _),                      error(instantiation_error, _)).
bad_term(kb_short(foo, _, 'Cup'),              error(type_error(kb, foo), _)).
bad_term(kb_save(foo, 'x.ttl'),                error(type_error(kb, foo), _)).
bad_term(kb_sparql_update(_),                  error(instantiation_error, context(kb_sparql_update/1, _))).
bad_term(kb_sparql_update(f(x)),               error(type_error(text, f(x)), context(kb_sparql_update/1, _))).
bad_term(kb_sparql_update("INSERT DATA {"),    error(syntax_error(sparql(_)), string("INSERT DATA {", _))).
bad_term(kb_sparql_update("SELECT * WHERE { ?s ?p ?o }"), error(domain_error(sparql_update, _), context(kb_sparql_update/1, _))).
bad_term(kb_sparql_update(foo, "CLEAR DEFAULT"), error(type_error(kb, foo), _)).
bad_term(kb_to_rdf_db(foo),                    error(type_error(kb, foo), _)).
bad_term(kb_load_segments(foo, 'x.jsonl'),     error(type_error(kb, foo), _)).
bad_term(kb_load_tum(foo, '/tmp'),             error(type_error(kb, foo), _)).
bad_term(kb_load_mocap(foo, 'x.csv', []),      error(type_error(kb, foo), _)).
bad_term(action_model(foo, _),                 error(type_error(kb, foo), _)).
bad_term(action_model_status(foo, m, _),       error(type_error(kb, foo), _)).
bad_term(action_model_learn(_, m),             error(instantiation_error, _)).
bad_term(action_model_rule(foo, m, _, _),      error(type_error(kb, foo), _)).
bad_term(action_model_cluster(foo, m, _, _),   error(type_error(kb, foo), _)).
bad_term(action_model_instance(foo, m, _),     error(type_error(kb, foo), _)).
bad_term(select_trajectory(foo, m, [], _, _),  error(type_error(kb, foo), _)).
bad_term(select_path(foo, m, [], [goal([0, 0, 0])], _, _, _), error(type_error(kb, foo), _)).
bad_term(classify_trajectory(foo, m, [[1, 2, 3]], _), error(type_error(kb, foo), _)).
bad_term(predict_context(foo, m, [[1, 2, 3]], _), error(type_error(kb, foo), _)).

:- begin_tests(bad_terms, [setup(learned), cleanup(kb_close)]).

test(every_public_predicate_is_covered) :-
    module_property(how_models, exports(Exports)),
    forall(( member(Name/Arity, Exports), Arity > 0 ),
           ( functor(G, Name, Arity),
             (   bad_term(G, _) -> true
             ;   print_message(error, format("no bad-term case for ~w/~w", [Name, Arity])), fail
             ))).

test(term, [forall(bad_term(Goal, Expected))]) :-
    dump(Before),
    catch((call(Goal) -> Outcome = succeeded ; Outcome = fails), E, Outcome = E),
    (   Expected == fails
    ->  assertion(Outcome == fails)
    ;   assertion(subsumes_term(Expected, Outcome))
    ),
    dump(After),
    assertion(After == Before).

:- end_tests(bad_terms).
