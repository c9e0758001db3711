:- module(test_persistence, []).
:- use_module(library(plunit)).
:- use_module(prereq).
:- use_module(library(process)).
:- use_module(library(readutil)).
:- use_module(library(random)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(aggregate)).
:- use_module('../how_models').
:- use_module(gen_segments).
:- use_module(crash_child, []).

/** <module> A persistent knowledge base survives a killed process

  - survives_kill: a process killed (SIGKILL) after its asserts returned keeps them and its
    learned model;
  - kills_inside_loads_and_learns: processes killed at 12 points, each aimed *inside* a big
    file load (kb_load/1 of 20,000 triples, N-Triples or Turtle, or kb_load_segments/1 of
    2,000 segments) or inside a relearn (a query on a model made stale by new training data), while another thread asserts triples one by
    one and acknowledges each; after every kill a fresh process reopens the store and checks
    that every acknowledged assert is there, that each file is there whole or not at all, that
    the model is exactly as a clean learn of the old or of the new training set makes it (its
    learned graph, training size and fingerprint), and that the store works on (a query
    relearns, an assert sticks). The child processes are in crash_child.pl. Twelve kills
    are asserted to land inside the work: after the child's start line and before its done
    line. The parent kills at a random point of the first half of the work's measured
    duration; a kill that lands after the work (the machine ran it faster than when it was
    measured) is checked too, not counted, and retried with half the delay, at most 24
    attempts in all.
    The model is compared by its triples (up to blank node names) with the clean learn's.

Without the cargo feature `rocksdb` the unit does not run: run_all.pl counts that as a failure
in CI (CI=true) and lists it as a skip elsewhere.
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

%   The suite needs the library built with the cargo feature rocksdb (make build does).
rocksdb_built :-
    (   kb_feature(rocksdb)
    ->  true
    ;   missing_prerequisite("test_persistence: the library was built without the cargo feature rocksdb")
    ).

:- begin_tests(persistence, [condition(rocksdb_built)]).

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
    delete_directory_and_contents(Dir),
    delete_file(Seg),
    L2 == "ok".

test(kills_inside_loads_and_learns) :-
    kill_test(Summary),
    format("~n  ~w~n", [Summary]).

:- end_tests(persistence).

		 /*******************************
		 *     KILLS INSIDE WORK        *
		 *******************************/

kill_points(12).                % kills that must land inside the work
max_attempts(24).               % attempts at most: odd ones kill inside a learn, even ones a load
big_subjects(10000).            % 2 triples each: a big RDF file is 20,000 triples
big_segments(2000).             % a big segments file (not reaching: no training data)
base_per_family(50).            % the first training batch: 150 reaching segments
batch_per_family(5).            % each learn point adds 15

%   learn: a relearn; load: kb_load/1 of a big RDF file (Turtle or N-Triples); segments:
%   kb_load_segments/1 of a big segments file.
point_kind(P, learn) :- P mod 2 =:= 1, !.
point_kind(P, load) :- P mod 4 =:= 2, !.
point_kind(_, segments).

big_file(Data, P, File) :-
    (   P mod 8 =:= 2 -> Ext = ttl ; Ext = nt ),
    format(atom(File), '~w/big_~w.~w', [Data, P, Ext]).

seg_file(Data, P, File) :-
    format(atom(File), '~w/grasps_~w.jsonl', [Data, P]).

%   Segments file P: big_segments/1 graspings g_P_I of 20 points (ids with a letter first, so
%   that they are the action individuals inst:g_P_I).
write_grasps(Data, P) :-
    seg_file(Data, P, File),
    big_segments(N),
    setup_call_cleanup(open(File, write, Out),
                       forall(between(1, N, I),
                              ( format(Out, '{"id":"g_~w_~w","action":"Grasping","points":[', [P, I]),
                                forall(between(0, 19, K),
                                       ( X is K/19, Y is I/N,
                                         ( K > 0 -> write(Out, ',') ; true ),
                                         format(Out, '[~4f,~4f,0.1]', [X, Y]) )),
                                format(Out, '],"observables":{"objectActedOn":"Cup"}}~n', []) )),
                       close(Out)).

batch_file(Data, P, File) :-
    format(atom(File), '~w/batch_~w.jsonl', [Data, P]).

%   File P: subjects inst:big_P_I, each with inst:fileOf inst:file_P and an rdfs:label.
write_big(Data, P) :-
    big_file(Data, P, File),
    big_subjects(N),
    setup_call_cleanup(open(File, write, Out), write_big(Out, File, P, N), close(Out)).

write_big(Out, File, P, N) :-
    (   file_name_extension(_, ttl, File)
    ->  format(Out, "@prefix inst: <http://howmodels.org/kb/instance#> .~n@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .~n", []),
        forall(between(1, N, I),
               format(Out, 'inst:big_~w_~w inst:fileOf inst:file_~w ;~n    rdfs:label "big ~w ~w" .~n', [P, I, P, P, I]))
    ;   forall(between(1, N, I),
               format(Out, '<http://howmodels.org/kb/instance#big_~w_~w> <http://howmodels.org/kb/instance#fileOf> <http://howmodels.org/kb/instance#file_~w> .~n<http://howmodels.org/kb/instance#big_~w_~w> <http://www.w3.org/2000/01/rdf-schema#label> "big ~w ~w" .~n', [P, I, P, P, I, P, I]))
    ).

%   A child swipl running crash_child:Goal; its pid and output stream.
crash_child(Goal, Pid, Out) :-
    current_prolog_flag(executable, Exe),
    module_dir(Dir),
    format(atom(Full), "use_module('~w/tests/crash_child'), crash_child:(~q), halt", [Dir, Goal]),
    process_create(Exe, ['-q', '-g', Full, '-t', 'halt(1)'], [stdout(pipe(Out)), process(Pid)]).

%   The reported terms up to one unifying with Stop (included; [] at end of file).
read_until(Out, Stop, Terms) :-
    read_line_to_string(Out, L),
    (   L == end_of_file
    ->  Terms = []
    ;   catch(term_string(T, L), _, fail)      % a line cut short by the kill is no report
    ->  Terms = [T|Ts],
        (   T = Stop -> Ts = [] ; read_until(Out, Stop, Ts) )
    ;   read_until(Out, Stop, Terms)
    ).

%   Runs a child to its end; its reports.
run_child(Goal, Terms) :-
    crash_child(Goal, Pid, Out),
    read_until(Out, '$none', Terms),
    close(Out),
    process_wait(Pid, Status),
    ensure(Status == exit(0), Goal, child_status(Status, Terms)).

%   The reference: for k = 0..K learn points, the model learned in memory from the first
%   batch and the first k extra batches, as ref(Instances, Fingerprint, Graph, Size) (see
%   crash_child:model_state/1).
references(Data, Base, Refs) :-
    kb_open([]),
    kb_load_segments(Base),
    paper_listing,
    max_attempts(N),
    findall(P, (between(1, N, P), point_kind(P, learn)), Ps),
    ref_state(R0),
    ref_batches(Ps, Data, Rs),
    Refs = [R0|Rs],
    kb_close.

ref_batches([], _, []).
ref_batches([P|Ps], Data, [R|Rs]) :-
    batch_file(Data, P, F),
    kb_load_segments(F),
    action_model_learn(reachTrajModel),
    ref_state(R),
    ref_batches(Ps, Data, Rs).

ref_state(ref(Inst, FP, G, Size)) :-
    aggregate_all(count, owl_has(_, type, 'Reaching'), Inst),
    crash_child:model_state(state(learned, FP, G, M, Size)),
    length(G, M),
    G \== [].

%   Two lists of rdf(S, P, O) are the same triples up to the names of blank nodes: equal as
%   multisets once every blank node is replaced by one placeholder. Every named triple and every
%   literal (the model's JSON, its trajectories, its rules) must match exactly. (SWI's
%   rdf_equal_graphs/3 rejected, in one run, a relearn whose fingerprint, training size and
%   triple count were the clean learn's; the learned OWL has many structurally alike list and
%   restriction nodes, which its matching of blank nodes may not pair up.)
same_triples(A, B) :-
    length(A, N),
    length(B, N),
    maplist(bnode_free, A, A1),
    maplist(bnode_free, B, B1),
    msort(A1, S),
    msort(B1, S).

bnode_free(rdf(S, P, O), rdf(S1, P1, O1)) :-
    maplist(bnode_placeholder, [S, P, O], [S1, P1, O1]).

bnode_placeholder(X, '_:') :-
    atom(X),
    sub_atom(X, 0, _, _, '_:'),
    !.
bnode_placeholder(X, X).

%   The bookkeeping between kill points: k(Acked, Loaded) with Acked a list of P-MaxJ (the
%   acknowledged marks of point P are 1..MaxJ) and Loaded the points whose file must be there
%   whole (acknowledged, or found whole after the kill). Outcomes: o(P, Kind, Inside, Result), Inside true when the kill came before
%   the operation's done line, Result `none`/`all` for a load, `old`/`new` for a learn.
kill_test(Summary) :-
    tmp_file_stream(text, Base, S), close(S), delete_file(Base),
    atom_concat(Base, '_kb', Dir),
    atom_concat(Base, '_data', Data),
    make_directory(Data),
    setup_call_cleanup(true,
                       kill_test(Dir, Data, Summary),
                       ( delete_directory_and_contents(Data),
                         catch(delete_directory_and_contents(Dir), _, true) )).

kill_test(Dir, Data, Summary) :-
    max_attempts(M),
    base_per_family(PB), batch_per_family(PF),
    format(atom(Seg0), '~w/batch_0.jsonl', [Data]),
    write_reaching_segments(Seg0, PB, 0),
    write_big(Data, 0),
    write_grasps(Data, 0),
    forall(between(1, M, P),
           (   point_kind(P, learn) -> batch_file(Data, P, F), write_reaching_segments(F, PF, P)
           ;   point_kind(P, load) -> write_big(Data, P)
           ;   write_grasps(Data, P)
           )),
    references(Data, Seg0, Refs),
    big_file(Data, 0, Big0),
    seg_file(Data, 0, Grasps0),
    run_child(setup_kb(Dir, Seg0, Big0, Grasps0), Setup),
    findall(K-D, member(took(K, D), Setup), Took),
    findall(K, member(K-_, Took), Ks),
    ensure(subtract([learn, load, segments], Ks, []), 0, durations(Took)),
    ensure(( memberchk(done(load, 0), Setup), memberchk(done(segments, 0), Setup) ), 0, setup(Setup)),
    set_random(seed(2024)),
    kill_loop(1, 0, Dir, Data, Refs, Took, [learn-1.0, load-1.0, segments-1.0],
              k([], [load-0, segments-0]), Outcomes),
    kill_points(N),
    aggregate_all(count, member(o(_, _, true, _), Outcomes), Inside),
    ensure(Inside =:= N, 0, too_few_kills_inside_the_work(Inside, N, Outcomes)),
    summary(Outcomes, Took, Summary).

%   kill_loop(+P, +Inside, ..., +Factors, +State, -Outcomes): kill points P, P+1, ... until
%   kill_points/1 of them have landed inside the work (or max_attempts/1 were made). A kill
%   aims at a random point of the first half of the work's duration measured at set-up, scaled
%   by its kind's factor; one that lands after the work (a machine running the work faster than
%   when it was measured) is checked too (the work must then be there whole), is not counted
%   as inside, and halves the factor of its kind, so that the next kills of that kind come
%   sooner.
kill_loop(P, Inside, _, _, _, _, _, _, []) :-
    (   kill_points(Inside)
    ->  true
    ;   max_attempts(M), P > M
    ),
    !.
kill_loop(P, Inside0, Dir, Data, Refs, Took, Factors0, State0, [O|Os]) :-
    point_kind(P, Kind),
    memberchk(Kind-F, Factors0),
    kill_point(Dir, Data, Refs, Took, F, P, O, State0, State),
    O = o(P, Kind, In, _),
    (   In == true
    ->  Inside is Inside0 + 1, Factors = Factors0
    ;   Inside = Inside0,
        F1 is F / 2,
        selectchk(Kind-F, Factors0, Kind-F1, Factors)
    ),
    P1 is P + 1,
    kill_loop(P1, Inside, Dir, Data, Refs, Took, Factors, State, Os).

kill_point(Dir, Data, Refs, Took, Factor, P, o(P, Kind, Inside, Result), k(Acked0, Loaded0), k(Acked, Loaded)) :-
    point_kind(P, Kind),
    (   Kind == load -> big_file(Data, P, File)
    ;   Kind == segments -> seg_file(Data, P, File)
    ;   batch_file(Data, P, File)
    ),
    memberchk(Kind-D, Took),
    random(R),
    Delay is (0.05 + 0.45*R) * D * Factor,   % in the first half: the work takes about D
    crash_child(work(Dir, P, Kind, File), Pid, Out),
    read_until(Out, start(Kind, P), Before),
    ensure(memberchk(start(Kind, P), Before), P, no_start_line(Before)),
    sleep(Delay),
    process_kill(Pid, kill),
    read_until(Out, '$none', After),
    close(Out),
    process_wait(Pid, Status),
    ensure(Status == killed(9), P, child_status(Status)),
    append(Before, After, Reports),
    aggregate_all(max(J), member(ack(P, J), Reports), MaxJ0),
    ( MaxJ0 == -inf -> MaxJ = 0 ; MaxJ = MaxJ0 ),
    Acked = [P-MaxJ|Acked0],
    (   memberchk(done(Kind, P), Reports) -> Inside = false ; Inside = true ),
    % A kill after the done line is checked as well (the work must then be there whole);
    % kill_loop/9 retries with a shorter delay.
    (   Inside == false
    ->  format(user_error, "kill point ~w: the kill landed after the work (~w, delay ~3f s of ~3f s measured); retried sooner~n",
               [P, Kind, Delay, D])
    ;   true
    ),
    (   Kind \== learn, Inside == false -> Loaded1 = [Kind-P|Loaded0] ; Loaded1 = Loaded0 ),
    max_attempts(N),
    run_child(check_kb(Dir, N), Check),
    check(P, Kind, Inside, Check, Refs, Acked, Loaded1, Result),
    (   Result == all -> Loaded = [Kind-P|Loaded0] ; Loaded = Loaded0 ).   % whole from now on

%   ensure(+Goal, +Point, +What): Goal (once, keeping its bindings), or a message naming the
%   kill point and a failure.
ensure(Goal, P, What) :-
    (   catch(Goal, E, (print_message(error, E), fail))
    ->  true
    ;   format(user_error, "kill point ~w: ~w~n", [P, What]),
        fail
    ).

check(P, Kind, Inside, Check, Refs, Acked, Loaded, Result) :-
    % every acknowledged assert is there, and at most the one in flight besides
    forall(member(Q-MaxJ, Acked),
           ( ensure(memberchk(acks(Q, Js), Check), P, no_acks_reported(Q)),
             numlist(1, MaxJ, Must),
             ensure(subtract(Must, Js, []), P, acknowledged_asserts_lost(Q, MaxJ, Js)),
             Extra is MaxJ + 1,
             ensure(subtract(Js, [Extra|Must], []), P, unexpected_asserts(Q, MaxJ, Js)) )),
    % every file whole or not at all; acknowledged ones whole
    forall(member(file(K, Q, C), Check),
           (   whole(K, Whole),
               (   memberchk(K-Q, Loaded) -> ensure(C =:= Whole, P, acknowledged_file_incomplete(K, Q, C))
               ;   K-Q == Kind-P -> ensure(memberchk(C, [0, Whole]), P, file_half_loaded(K, Q, C))
               ;   ensure(C =:= 0, P, file_never_loaded_is_there(K, Q, C))
               ) )),
    % the training set: the first batch and every acknowledged extra batch
    ensure(memberchk(reaching(Inst), Check), P, no_reaching_count),
    ensure(memberchk(ref(Inst, FPNow, GNow, SNow), Refs), P, training_set_size(Inst)),
    % the model as found: what a clean learn of the current or an earlier training set makes,
    % triple for triple, and all of it in the default graph too
    ensure(memberchk(model(state(Status, FP, G, M, Size)), Check), P, no_model_state),
    ensure(( member(ref(_, FP, RG, Size), Refs), same_triples(G, RG), length(G, M) ), P,
           model_half_written(Status, FP, Size, M, G)),
    (   FP == FPNow
    ->  ensure(Status == learned, P, fresh_model_status(Status))
    ;   ensure(Status == stale, P, old_model_status(Status))
    ),
    % after a query (relearning when stale): the clean learn of the current training set
    ensure(memberchk(after(After), Check), P, no_state_after_query),
    ensure(( After = state(learned, FPNow, GA, MA, SNow), same_triples(GA, GNow), length(GA, MA) ), P,
           relearned(After, FPNow, SNow)),
    ensure(memberchk(usable, Check), P, not_usable),
    (   Kind \== learn
    ->  memberchk(file(Kind, P, CP), Check),
        ( CP =:= 0 -> Result = none ; Result = all ),
        ensure(Status == learned, P, model_after_load(Status))
    ;   ( FP == FPNow -> Result = new ; Result = old ),
        ( Inside == false -> ensure(Result == new, P, acknowledged_learn_lost) ; true )
    ).

%   The RDF files have 2 triples per subject; the segments files are counted in segments.
whole(load, W) :- big_subjects(N), W is 2*N.
whole(segments, W) :- big_segments(W).

summary(Os, Took, Summary) :-
    aggregate_all(count, member(o(_, _, true, _), Os), N),
    length(Os, Attempts),
    findall(Part,
            ( member(K-What, [load-'an RDF load', segments-'a segments load', learn-'a relearn']),
              memberchk(K-D, Took),
              aggregate_all(bag(R), member(o(_, K, true, R), Os), Rs0),
              msort(Rs0, Rs), length(Rs, I),
              format(atom(Part), "~d inside ~w of ~3f s: ~w", [I, What, D, Rs]) ),
            Parts),
    atomic_list_concat(Parts, '; ', Ps),
    format(atom(Summary), "kills inside the work survived: ~d of ~d attempts (~w)", [N, Attempts, Ps]).
