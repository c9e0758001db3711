:- module(knowrob2_terminal,
          [ knowrob2_built/0,
            knowrob2_run/4,             % +Settings, +Queries, -Blocks, -Exit
            knowrob2_run/5,             % +Settings, +Queries, -Blocks, -Exit, -Preamble
            knowrob2_settings/3,        % +KB, +ExtraSources, -SettingsFile
            knowrob2_settings/5,        % +KB, +First, +ExtraSources, +ReasonerSettings, -File
            knowrob2_data_settings/3,   % +Sources, +Backend, -SettingsFile
            block_answers/2,            % +Block, -Answers
            block_yes/2,                % +Block, -NumberOfYes
            block_errors/2,             % +Block, -Errors
            repo_dir/1,                 % -Dir
            howmodels_binary/1,         % -Command
            synth_episodes/2,           % +Dir, -EpisodesDir
            shared_dir/1                % -Dir
          ]).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(process)).
:- use_module(library(readutil)).
:- use_module(library(http/json)).
:- use_module(library(yall)).
:- use_module(prereq).

/** <module> Driving KnowRob 2's knowrob-terminal from the tests

knowrob-terminal of `../shared/clients/knowrob2/build.sh` (in `$KNOWROB2_HOME`, default
`$HOME/.cache/knowrob2`; `scripts/setup-test.sh` builds it), run with a settings file and one
query a line from KnowRob's source directory, as `scripts/knowrob2.sh` runs it, with
HOWMODELS_FOREIGN naming the foreign library the tests load. Its output (stdout and stderr, in
order) is cut into one block per query (`?- Query`), each with its answers as the terminal
prints them:

  - yes(Lines): `[reasoner] yes, because:` or `yes, because:` (a conjunction) or `yes.` (a
    ground query), Lines the grounded literals printed under it;
  - no: `no`, `probably no` (KnowRob's answer when no reasoner proves the literal) or
    `don't know`;
  - error(Line): a line KnowRob printed about a failed query (`an exception occurred`, a
    `QueryError`, `[error]`).

KnowRob prints numbers with one significant digit, so the tests check an answer by asking the
query with the expected value bound (KnowRob passes a bound number to the reasoner with six
decimals), and count the answers of the open query.
*/

repo_dir(Dir) :-
    module_property(knowrob2_terminal, file(F)),
    file_directory_name(F, Tests),
    file_directory_name(Tests, Prolog),
    file_directory_name(Prolog, Dir).

shared_dir(Dir) :-
    repo_dir(Repo),
    atom_concat(Repo, '/../shared', D0),
    absolute_file_name(D0, Dir).

knowrob2_home(Home) :-
    (   getenv('KNOWROB2_HOME', Home), Home \== ''
    ->  true
    ;   getenv('HOME', H),
        atom_concat(H, '/.cache/knowrob2', Home)
    ).

terminal(Terminal, Source) :-
    knowrob2_home(Home),
    atom_concat(Home, '/build/knowrob-terminal', Terminal),
    atom_concat(Home, '/knowrob', Source).

%!  knowrob2_built is semidet.
%
%   True when knowrob-terminal and KnowRob's source directory are there; otherwise a missing
%   prerequisite (prereq.pl: a failure in CI, a logged skip elsewhere).

knowrob2_built :-
    terminal(Terminal, Source),
    (   exists_file(Terminal), exists_directory(Source)
    ->  true
    ;   format(string(What),
               "KnowRob 2 is not built (no ~w): scripts/setup-test.sh builds it with ../shared/clients/knowrob2/build.sh",
               [Terminal]),
        missing_prerequisite(What)
    ).

%!  knowrob2_settings(+KB, +ExtraSources, -File) is det.
%
%   The example settings examples/knowrob2/howmodels.json with this checkout and the knowledge
%   base KB in place of `@HOWMODELS@` and `@KB@`, ExtraSources (a list of Path-Format) as
%   further data sources, written to a temporary file.

knowrob2_settings(KB, Extra, File) :-
    knowrob2_settings(KB, [], Extra, [], File).

%!  knowrob2_settings(+KB, +First, +ExtraSources, +ReasonerSettings, -File) is det.
%
%   As knowrob2_settings/3, with First before the example's data sources (ontologies whose
%   properties KnowRob must know before it loads data), ExtraSources after them, and
%   ReasonerSettings (a list of Key-Value) added to the reasoner's settings.

knowrob2_settings(KB, First, Extra, RS, File) :-
    repo_dir(Repo),
    atom_concat(Repo, '/examples/knowrob2/howmodels.json', Template),
    read_file_to_string(Template, Text0, []),
    replace_all(Text0, "@HOWMODELS@", Repo, Text1),
    replace_all(Text1, "@KB@", KB, Text2),
    atom_json_dict(Text2, Dict0, []),
    findall(_{path: P, format: F}, member(P-F, First), Before),
    findall(_{path: P, format: F}, member(P-F, Extra), New),
    append([Before, Dict0.'data-sources', New], Sources),
    [R0] = Dict0.reasoner,
    foldl(put_setting, RS, R0, R),
    Dict = Dict0.put('data-sources', Sources).put(reasoner, [R]),
    write_settings(Dict, File).

%!  knowrob2_data_settings(+Sources, +Backend, -File) is det.
%
%   Settings of KnowRob with no reasoner: the data sources Sources (a list of Path-Format) in one
%   backend of type Backend (`'Prolog:rdf_db'` or `'Redland'`), the prefixes of the example
%   settings, written to a temporary file.

knowrob2_data_settings(Sources, Backend, File) :-
    repo_dir(Repo),
    atom_concat(Repo, '/examples/knowrob2/howmodels.json', Template),
    read_file_to_string(Template, Text, []),
    atom_json_dict(Text, Example, []),
    findall(_{path: P, format: F}, member(P-F, Sources), DS),
    Dict = _{ logging: Example.logging,
              'semantic-web': Example.'semantic-web',
              'data-sources': DS,
              'data-backends': [_{type: Backend, name: data}],
              reasoner: [] },
    write_settings(Dict, File).

write_settings(Dict, File) :-
    tmp_file(knowrob2_settings, Base),
    atom_concat(Base, '.json', File),
    setup_call_cleanup(open(File, write, Out),
                       json_write_dict(Out, Dict, [width(0)]),
                       close(Out)).

put_setting(K-V, D0, D) :-
    put_dict(K, D0, V, D).

replace_all(Text, From, To, Out) :-
    atomic_list_concat(Parts, From, Text),
    atomic_list_concat(Parts, To, Out0),
    atom_string(Out0, Out).

%!  knowrob2_run(+Settings, +Queries, -Blocks, -Exit) is det.
%!  knowrob2_run(+Settings, +Queries, -Blocks, -Exit, -Preamble) is det.
%
%   Runs knowrob-terminal with the settings file and the queries (strings, `exit` appended);
%   Blocks is a list of block(Query, Lines) in the order of the queries, Exit the process's
%   exit status (exit(0) when it ended normally), Preamble the lines before the first query
%   (what KnowRob printed while loading).
%
%   KnowRob 2 (at 0104ed0e) can lose answers of a query: its TokenBuffer hands the tokens a
%   worker pushed before the terminal subscribed to the subscriber without a lock
%   (TokenBuffer::push against TokenBuffer::stopBuffering), so on a busy machine a query now and
%   then prints fewer answers than it has (seen: 769 of 803). It never adds one. So the terminal
%   runs twice, and each block is the run's with more yes answers; a difference between the
%   two runs is reported.
%
%   KnowRob 2 itself also now and then crashes or hangs on a busy machine: with no reasoner
%   configured at all it dies of a segmentation fault while it loads the data sources, in about
%   2% of the runs (raptor's URI tree freed from a worker thread; docs/knowrob.md has the stack);
%   with this project's reasoner, runs abort on heap corruption, die of SIGSEGV or hang at
%   conjunctions of its relations (cause not settled: docs/knowrob.md). A run that takes longer
%   than run_timeout/1 seconds is killed (exit status 124 of `timeout`); a run that ends by a
%   signal or is killed so is run again, at most run_attempts/1 times in all, each such run
%   reported on user_error with its status and its last lines of output. A run that ends with
%   another status, or fails that often, is the run's result: the tests assert exit(0).

knowrob2_run(Settings, Queries, Blocks, Exit) :-
    knowrob2_run(Settings, Queries, Blocks, Exit, _).

knowrob2_run(Settings, Queries, Blocks, Exit, Preamble) :-
    run_once(Settings, Queries, B1, E1, Preamble),
    run_once(Settings, Queries, B2, E2, _),
    (   E1 \== exit(0) -> Exit = E1 ; Exit = E2 ),
    (   length(B1, N), length(B2, N)
    ->  maplist(fuller_block, B1, B2, Blocks)
    ;   Blocks = B1
    ).

fuller_block(B1, B2, B) :-
    block_yes(B1, Y1),
    block_yes(B2, Y2),
    (   Y1 >= Y2 -> B = B1 ; B = B2 ),
    (   Y1 =:= Y2
    ->  true
    ;   B1 = block(Q, _),
        format(user_error, "knowrob2: KnowRob printed ~d and ~d answers of ~w in two runs (its TokenBuffer race)~n",
               [Y1, Y2, Q])
    ).

run_timeout(180).
run_attempts(5).

run_once(Settings, Queries, Blocks, Exit, Preamble) :-
    run_attempts(N),
    run_attempt(1, N, Settings, Queries, Blocks, Exit, Preamble).

run_attempt(I, N, Settings, Queries, Blocks, Exit, Preamble) :-
    run_terminal(Settings, Queries, Lines, Exit0),
    (   I < N,
        crashed_or_hung(Exit0)
    ->  length(Lines, NL),
        Skip is max(0, NL - 8),
        length(Skipped, Skip),
        append(Skipped, Last, Lines),
        atomic_list_concat(Last, '\n    ', LastText),
        format(user_error, "knowrob2: knowrob-terminal ended with ~q (run ~d of at most ~d), run again; its last lines:~n    ~w~n",
               [Exit0, I, N, LastText]),
        I1 is I + 1,
        run_attempt(I1, N, Settings, Queries, Blocks, Exit, Preamble)
    ;   Exit = Exit0,
        take_block(Lines, Preamble, _),
        blocks(Lines, Blocks0),
        exclude([block(Q, _)]>>(Q == "exit"), Blocks0, Blocks)
    ).

%   A run ended by a signal, or killed by `timeout` (its status 124).
crashed_or_hung(killed(_)).
crashed_or_hung(exit(124)).

run_terminal(Settings, Queries, Lines, Exit) :-
    terminal(Terminal, Source),
    tmp_file(knowrob2_queries, QFile),
    tmp_file(knowrob2_output, OFile),
    setup_call_cleanup(open(QFile, write, Q),
                       ( forall(member(L, Queries), format(Q, "~w~n", [L])), format(Q, "exit~n", []) ),
                       close(Q)),
    foreign_library(Lib),
    run_timeout(Secs),
    format(atom(Cmd), 'exec timeout ~d "$0" --config-file "$1" < "$2" > "$3" 2>&1', [Secs]),
    process_create(path(sh),
                   ['-c', Cmd, Terminal, Settings, QFile, OFile],
                   [cwd(Source), environment(['HOWMODELS_FOREIGN'=Lib]), process(Pid)]),
    process_wait(Pid, Exit),
    read_file_to_string(OFile, Text, [encoding(iso_latin_1)]),   % KnowRob may print bytes of no encoding
    delete_file(QFile),
    delete_file(OFile),
    split_string(Text, "\n", "", Lines).

%   The library this process loaded, for KnowRob's Prolog to load as well.
foreign_library(Lib) :-
    (   getenv('HOWMODELS_FOREIGN', Lib0), Lib0 \== ''
    ->  true
    ;   how_models:foreign_loaded(Lib0)
    ),
    absolute_file_name(Lib0, Lib).

%   Lines after each `?- ` line, up to the next.
blocks([], []).
blocks([L|Ls], Blocks) :-
    (   sub_string(L, 0, 3, _, "?- ")
    ->  sub_string(L, 3, _, 0, Query),
        take_block(Ls, Body, Rest),
        Blocks = [block(Query, Body)|Blocks1],
        blocks(Rest, Blocks1)
    ;   blocks(Ls, Blocks)
    ).

take_block([], [], []).
take_block([L|Ls], Body, Rest) :-
    (   sub_string(L, 0, 3, _, "?- ")
    ->  Body = [],
        Rest = [L|Ls]
    ;   Body = [L|Body1],
        take_block(Ls, Body1, Rest)
    ).

%!  block_answers(+Block, -Answers) is det.
%
%   The answers of a block (see the module doc), in order.

block_answers(block(_, Lines), Answers) :-
    answers(Lines, Answers).

answers([], []).
answers([L|Ls], Answers) :-
    split_string(L, "", " \t", [T]),
    (   yes_line(T)
    ->  grounded(Ls, Gs, Rest),
        Answers = [yes(Gs)|As],
        answers(Rest, As)
    ;   no_line(T)
    ->  Answers = [no|As],
        answers(Ls, As)
    ;   error_line(T)
    ->  Answers = [error(T)|As],
        answers(Ls, As)
    ;   answers(Ls, Answers)
    ).

yes_line(T) :-
    (   sub_string(T, _, _, 0, "yes, because:")
    ;   sub_string(T, _, _, 0, "yes.")
    ),
    !.

no_line(T) :-
    member(S, ["no", "probably no", "don't know"]),
    (   T == S
    ;   sub_string(T, _, _, 0, S), sub_string(T, 0, 1, _, "[")         % [reasoner] no
    ;   string_concat(S, ", because:", E), sub_string(T, _, _, 0, E)
    ),
    !.

error_line(T) :-
    (   sub_string(T, _, _, _, "an exception occurred")
    ;   sub_string(T, _, _, _, "QueryError")
    ;   sub_string(T, _, _, _, "[error]")
    ),
    !.

grounded([L|Ls], [G|Gs], Rest) :-
    sub_string(L, 0, 1, _, "\t"),
    !,
    split_string(L, "", " \t", [G]),
    grounded(Ls, Gs, Rest).
grounded(Ls, [], Ls).

%!  block_yes(+Block, -N) is det.
%
%   The number of yes answers of the block.

block_yes(Block, N) :-
    block_answers(Block, As),
    aggregate_all(count, member(yes(_), As), N).

%!  block_errors(+Block, -Errors) is det.

block_errors(Block, Errors) :-
    block_answers(Block, As),
    findall(E, member(error(E), As), Errors).

%!  howmodels_binary(-Command) is semidet.
%
%   The `howmodels` command beside the foreign library (both in the cargo target's release
%   directory); missing, a missing prerequisite.

howmodels_binary(Bin) :-
    foreign_library(Lib),
    file_directory_name(Lib, Dir),
    atom_concat(Dir, '/howmodels', Bin0),
    (   exists_file(Bin0)
    ->  Bin = Bin0
    ;   format(string(What), "no howmodels command beside the foreign library (~w; make build)", [Bin0]),
        missing_prerequisite(What)
    ).

%!  synth_episodes(+Dir, -Episodes) is det.
%
%   The simulator's default data set (`howmodels synth`, the data of `make demo`) in
%   Dir/episodes.

synth_episodes(Dir, Episodes) :-
    howmodels_binary(Bin),
    atom_concat(Dir, '/episodes', Episodes),
    process_create(Bin, [synth, '--out', Episodes], [stdout(null), stderr(null), process(Pid)]),
    process_wait(Pid, Exit),
    (   Exit == exit(0) -> true ; throw(error(synth_failed(Exit), _)) ).
