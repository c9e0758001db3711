:- module(sparql_servers,
          [ sparql_server/2,            % +Kind, -Env
            server_options/2,           % +Kind, -Options
            server_options/3,           % +Kind, +Graph, -Options
            fresh_graph/1,              % -IRI
            restart_server/1,           % +Kind
            stop_server/1,              % +Kind
            test_backend/1,             % -Kind
            test_kb_options/1,          % -Options
            test_kb_open/1,             % +Options
            test_kb_open/2              % +Options, -KB
          ]).
:- use_module(library(process)).
:- use_module(library(readutil)).
:- use_module(library(lists)).
:- use_module('../how_models').
:- use_module(prereq).

/** <module> SPARQL servers for the plunit suites, started by the tests themselves

sparql_server/2 starts a private instance of Oxigraph server or Virtuoso 7 on loopback with
`scripts/sparql-servers.sh start Kind Dir` (installing it first where it can), once per process
and kind; halting stops it. A server that cannot be started is missing_prerequisite/1: a
failure in CI, a skip with a message elsewhere.

test_kb_open/1 is kb_open/1 on the backend that `HOWMODELS_TEST_BACKEND` names (`memory`, the
default, or `oxigraph` / `virtuoso`: a fresh graph on that server), so a suite that opens its
knowledge base with it runs unchanged against the servers.
*/

:- dynamic started/3.                   % Kind, Dir, Env

script(Script) :-
    module_property(sparql_servers, file(F)),
    file_directory_name(F, Tests),
    atom_concat(Tests, '/../../scripts/sparql-servers.sh', Script0),
    absolute_file_name(Script0, Script).

%!  sparql_server(+Kind, -Env) is semidet.
%
%   Env: the server's Key=Value pairs (kind, pid, query, update, store, and for Virtuoso user,
%   password, auth_query, auth_update, auth_store).
sparql_server(Kind, Env) :-
    started(Kind, _, Env), !.
sparql_server(Kind, Env) :-
    must_be(oneof([oxigraph, virtuoso]), Kind),
    tmp_file(sparql, Dir),
    make_directory(Dir),
    run_script([start, Kind, Dir], Status, Out, Err),
    (   Status == 0
    ->  parse_env(Out, Env),
        assertz(started(Kind, Dir, Env))
    ;   format(string(What), "test_sparql: the ~w server could not be started: ~s~s",
               [Kind, Out, Err]),
        missing_prerequisite(What)
    ).

run_script(Args, Status, Out, Err) :-
    script(Script),
    catch(( process_create(path(bash), [Script|Args],
                           [stdout(pipe(O)), stderr(pipe(E)), process(Pid)]),
            read_string(O, _, Out), read_string(E, _, Err),
            close(O), close(E),
            process_wait(Pid, exit(Status)) ),
          X, ( message_to_string(X, Out), Err = "", Status = 1 )).

message_to_string(X, S) :-
    format(string(S), "~q", [X]).

%   The script's line of Key=Value words, split at the first "=" of each (URLs hold others).
parse_env(Out, Env) :-
    split_string(Out, " \n", " \n", Parts),
    findall(K=V,
            ( member(P, Parts),
              once(sub_string(P, B, 1, A, "=")),
              sub_atom(P, 0, B, _, K),
              B1 is B + 1,
              sub_atom(P, B1, A, 0, V)
            ),
            Env).

%!  server_options(+Kind, -Options) is semidet.
%!  server_options(+Kind, +Graph, -Options) is semidet.
%
%   kb_open/1 options for the running server of Kind, on a fresh graph or on Graph. Fails
%   only where sparql_server/2 does (a server that cannot be started: a logged skip, or an
%   error in CI); a started server whose start line lacks an endpoint raises an error naming
%   it, so that no test passes without its server.
server_options(Kind, Options) :-
    fresh_graph(G),
    server_options(Kind, G, Options).
server_options(Kind, Graph, [sparql(Q), update(U), store(S), graph(Graph)]) :-
    sparql_server(Kind, Env),
    env_value(Kind, Env, query, Q),
    env_value(Kind, Env, update, U),
    env_value(Kind, Env, store, S).

env_value(Kind, Env, Key, Value) :-
    (   memberchk(Key=Value, Env)
    ->  true
    ;   format(string(Msg), "the ~w server's start line (scripts/sparql-servers.sh) has no ~w endpoint: ~q",
               [Kind, Key, Env]),
        throw(error(existence_error(sparql_endpoint, Key), context(server_options/2, Msg)))
    ).

%!  fresh_graph(-IRI) is det.
fresh_graph(IRI) :-
    flag(sparql_graph, N, N + 1),
    current_prolog_flag(pid, Pid),
    get_time(T), Ms is round(T * 1000),
    format(atom(IRI), 'http://howmodels.org/test/graph/~w-~w-~w', [Pid, Ms, N]).

%!  stop_server(+Kind) is det.
stop_server(Kind) :-
    (   started(Kind, Dir, _)
    ->  run_script([stop, Dir], _, _, _)
    ;   true
    ).

%!  restart_server(+Kind) is det.
%
%   Starts the stopped server of Kind again, on the same directory and ports.
restart_server(Kind) :-
    started(Kind, Dir, _),
    run_script([start, Kind, Dir], 0, Out, _),
    parse_env(Out, Env),
    retractall(started(Kind, _, _)),
    assertz(started(Kind, Dir, Env)).

stop_all :-
    forall(started(_, Dir, _), run_script([stop, Dir], _, _, _)),
    forall(started(_, Dir, _), catch(delete_directory_and_contents(Dir), _, true)).

:- at_halt(stop_all).

%!  test_backend(-Kind) is det.
%
%   The backend `HOWMODELS_TEST_BACKEND` names: `memory` (the default), `oxigraph` or
%   `virtuoso`.
test_backend(Kind) :-
    (   getenv('HOWMODELS_TEST_BACKEND', B),
        B \== memory, B \== ''
    ->  atom_string(Kind, B)
    ;   Kind = memory
    ).

%!  test_kb_options(-Options) is det.
%
%   The kb_open/1 options that put a knowledge base on the test backend: `[]` for memory, the
%   server's options on a fresh graph otherwise (the server started if need be).
test_kb_options(Options) :-
    test_backend(Kind),
    (   Kind == memory
    ->  Options = []
    ;   server_options(Kind, Options)
    ->  true
    ;   throw(error(existence_error(sparql_server, Kind), _))
    ).

%!  test_kb_open(+Options) is det.
%!  test_kb_open(+Options, -KB) is det.
%
%   kb_open/1,2 with Options on the test backend (test_kb_options/1 appended).
test_kb_open(Options) :-
    test_kb_options(Server),
    append(Options, Server, All),
    kb_open(All).

test_kb_open(Options, KB) :-
    test_kb_options(Server),
    append(Options, Server, All),
    kb_open(All, KB).
