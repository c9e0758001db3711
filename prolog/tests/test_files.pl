:- module(test_files, []).
:- use_module(library(plunit)).
:- use_module(library(process)).
:- use_module(library(readutil)).
:- use_module(library(semweb/rdf_db)).
:- use_module(library(semweb/turtle)).
:- use_module(library(semweb/rdf_ntriples)).
:- use_module(library(semweb/rdf_compare)).
:- use_module(library(semweb/rdfs), [rdfs_individual_of/2]).
:- use_module('../how_models').
:- use_module(sparql_servers).
:- use_module(gen_segments).
:- use_module(prereq).

/** <module> Files: save / load round trips, rdf_save/2 output, rdf_db, the TBox beside KnowRob */

tmp_with_ext(Ext, File) :-
    tmp_file_stream(text, F0, S), close(S),
    file_name_extension(F0, Ext, File).

%   The triples a fresh swipl finds in File with plain rdf_load/1 (library(semweb/turtle)
%   loaded, which rdf_load/1 needs for Turtle; RDF/XML needs nothing), as rdf(S, P, O) terms
%   that it writes one per line (not through an RDF writer: rdf_save/2 repeats a blank node
%   referenced twice, its Turtle writer abbreviates an xsd:double 1 to an integer).
fresh_swipl_triples(File, Triples) :-
    tmp_with_ext(pl, Out),
    current_prolog_flag(executable, Exe),
    format(atom(Goal), "use_module(library(semweb/rdf_db)), use_module(library(semweb/turtle)), rdf_load(~q), setup_call_cleanup(open(~q, write, S), forall(rdf(X, P, O), format(S, '~~q.~~n', [rdf(X, P, O)])), close(S)), halt", [File, Out]),
    process_create(Exe, ['-q', '-g', Goal, '-t', 'halt(1)'], [process(Pid)]),
    process_wait(Pid, exit(0)),
    read_file_to_terms(Out, Triples, []).

%   The triples of an RDF file as rdf_db reads it: rdf(S, P, O) terms, blank nodes as SWI names
%   them (its own graph, unloaded after).
file_triples(File, Triples) :-
    rdf_load(File, [graph(File)]),
    findall(rdf(S, P, O), rdf(S, P, O, File), Triples),
    rdf_unload_graph(File).

%   Files A and B hold the same graph (the same triples up to blank node names; literals
%   compared whole), not just as many triples.
same_graph(A, B) :-
    file_triples(A, TA),
    file_triples(B, TB),
    same_triples(TA, TB).

same_triples(TA, TB) :-
    length(TA, N), length(TB, N),
    N > 0,
    rdf_equal_graphs(TA, TB, _).

learned_kb :-
    test_kb_open([]),
    tmp_file_stream(text, File, S), close(S),
    write_reaching_segments(File, 8),
    kb_load_segments(File),
    paper_listing,
    action_model_status(reachTrajModel, learned).

:- begin_tests(files, [cleanup(kb_close)]).

test(save_load_round_trip, [forall(member(Ext, [ttl, nt, rdf]))]) :-
    learned_kb,
    kb_size(N),
    tmp_with_ext(nt, Before),
    kb_save(Before),
    tmp_with_ext(Ext, F),
    kb_save(F),
    test_kb_open([]),
    kb_load(F),
    kb_size(N),
    tmp_with_ext(nt, After),
    kb_save(After),
    same_graph(Before, After),                          % the same triples, not just as many
    action_model_status(reachTrajModel, learned),       % from the stored JSON, not relearned
    family_context(0, Ctx),
    select_trajectory(reachTrajModel, Ctx, _, _).

test(fresh_swipl_rdf_load, [forall(member(Ext, [rdf, ttl]))]) :-
    learned_kb,
    tmp_with_ext(nt, Ours),
    kb_save(Ours),
    tmp_with_ext(Ext, F),
    kb_save(F),
    fresh_swipl_triples(F, Theirs),
    file_triples(Ours, OursTriples),
    same_triples(OursTriples, Theirs).

test(reads_rdf_save_output, [nondet]) :-
    rdf_retractall(_, _, _, swi_written),
    rdf_assert('http://ias.cs.tum.edu/kb/knowrob.owl#cup_3',
               'http://www.w3.org/1999/02/22-rdf-syntax-ns#type',
               'http://ias.cs.tum.edu/kb/knowrob.owl#Cup', swi_written),
    rdf_assert('http://ias.cs.tum.edu/kb/knowrob.owl#cup_3',
               'http://www.w3.org/2000/01/rdf-schema#label',
               literal(lang(en, 'a cup & a "quote"')), swi_written),
    tmp_with_ext(rdf, F),
    rdf_save(F, [graph(swi_written)]),
    rdf_retractall(_, _, _, swi_written),
    read_file_to_string(F, Text, []),
    sub_string(Text, _, _, _, "<!ENTITY"),
    test_kb_open([]),
    kb_load(F),
    owl_has(knowrob:cup_3, type, 'Cup'),
    owl_has(knowrob:cup_3, label, L),
    L == "a cup & a \"quote\""@en.

test(kb_to_rdf_db, [nondet]) :-
    learned_kb,
    kb_to_rdf_db,
    rdf_has('http://howmodels.org/kb/instance#Reaching_1',
            'http://www.w3.org/1999/02/22-rdf-syntax-ns#type',
            'http://ias.cs.tum.edu/kb/knowrob.owl#Reaching'),
    rdf_has(M, 'http://ias.cs.tum.edu/kb/actionmodel.owl#observable',
            'http://ias.cs.tum.edu/kb/knowrob.owl#objectActedOn'),
    M == 'http://howmodels.org/kb/instance#reachTrajModel',
    rdf_has(C, 'http://www.w3.org/2000/01/rdf-schema#subClassOf',
            'http://howmodels.org/ontology/howmodels.owl#TrajectoryCluster'),
    atom(C),
    rdf_has('http://howmodels.org/kb/instance#Reaching_1',
            'http://howmodels.org/ontology/howmodels.owl#trajectory',
            literal(type('http://howmodels.org/ontology/howmodels.owl#trajectory', _))),
    kb_size(N),
    rdf_statistics(triples_by_graph(howmodels, N)).

test(tbox_loads_beside_knowrob, [nondet]) :-
    (   knowrob_file(tbox_loads_beside_knowrob, KnowRob)
    ->  tbox_beside_knowrob(KnowRob)
    ;   true
    ).

test(knowrob_reasoning_over_the_copy, [nondet]) :-
    (   knowrob_file(knowrob_reasoning_over_the_copy, KnowRob)
    ->  knowrob_reasoning(KnowRob)
    ;   true
    ).

:- end_tests(files).

tbox_beside_knowrob(KnowRob) :-
    module_property(how_models, file(ModFile)),
    file_directory_name(ModFile, PlDir),
    file_directory_name(PlDir, Root),
    atomic_list_concat([Root, owl, 'howmodels.owl'], /, TBox),
    rdf_load(TBox, [graph(hm_tbox)]),
    rdf_load(KnowRob, [graph(knowrob)]),
    rdf_has('http://ias.cs.tum.edu/kb/actionmodel.owl#ActionModel',
            'http://www.w3.org/1999/02/22-rdf-syntax-ns#type',
            'http://www.w3.org/2002/07/owl#Class'),
    rdf_has('http://ias.cs.tum.edu/kb/knowrob.owl#Reaching',
            'http://www.w3.org/2000/01/rdf-schema#subClassOf', _),
    test_kb_open([]),
    kb_load(TBox),
    kb_load(KnowRob),
    owl_has('Reaching', subClassOf, _),
    owl_has('ActionModel', type, 'Class').

knowrob_reasoning(KnowRob) :-
    learned_kb,
    kb_load(KnowRob),
    kb_to_rdf_db,
    rdfs_individual_of('http://howmodels.org/kb/instance#Reaching_1',
                       'http://ias.cs.tum.edu/kb/knowrob.owl#VoluntaryBodyMovement'),
    rdfs_individual_of('http://howmodels.org/kb/instance#Cup_Reaching_1',
                       'http://ias.cs.tum.edu/kb/knowrob.owl#DrinkingVessel').
