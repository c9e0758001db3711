:- module(test_persistence, []).
:- use_module(library(plunit)).
:- use_module(library(process)).
:- use_module(library(readutil)).
:- use_module('../how_models').
:- use_module(gen_segments).

/** <module> A persistent knowledge base survives a killed process

Skipped (with a note printed by run_all.pl) when the library was built without the cargo
feature `rocksdb`.
*/

module_dir(Dir) :-
    module_property(how_models, file(F)),
    file_directory_name(F, Dir).

%   Runs Goal (text) in a fresh swipl that has loaded how_models and gen_segments; returns
%   its first output line and its pid.
child(Goal, Line, Pid) :-
    current_prolog_flag(executable, Exe),
    module_dir(Dir),
    format(atom(Full), "use_module('~w/how_models'), use_module('~w/tests/gen_segments'), ~w", [Dir, Dir, Goal]),
    process_create(Exe, ['-q', '-g', Full, '-t', 'halt(1)'], [stdout(pipe(Out)), process(Pid)]),
    read_line_to_string(Out, Line),
    close(Out).

:- begin_tests(persistence, [condition(kb_feature(rocksdb))]).

test(survives_kill) :-
    tmp_file_stream(text, Base, S), close(S), delete_file(Base),
    atom_concat(Base, '_kb', Dir),
    atom_concat(Base, '.jsonl', Seg),
    write_reaching_segments(Seg, 8),
    format(atom(G1),
           "kb_open([directory('~w')]), kb_load_segments('~w'), paper_listing, owl_assert(last_one, type, 'Cup'), writeln(ready), flush_output, sleep(60)",
           [Dir, Seg]),
    child(G1, L1, P1),
    L1 == "ready",
    process_kill(P1, kill),
    process_wait(P1, _),
    format(atom(G2),
           "kb_open([directory('~w')]), ( owl_has(last_one, type, 'Cup'), action_model_status(reachTrajModel, learned), family_context(0, C), select_trajectory(reachTrajModel, C, _, _) -> writeln(ok) ; writeln(missing) ), kb_close, halt",
           [Dir]),
    child(G2, L2, P2),
    process_wait(P2, _),
    L2 == "ok".

:- end_tests(persistence).
