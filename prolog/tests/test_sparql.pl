:- module(test_sparql, []).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(process)).
:- use_module(library(readutil)).
:- use_module(library(socket)).
:- use_module('../how_models').
:- use_module(gen_segments).
:- use_module(prereq).
:- use_module(sparql_servers).

/** <module> The knowledge base on SPARQL 1.1 servers (issue 14)

Against Oxigraph server and Virtuoso 7, started by the tests on loopback (sparql_servers.pl):
the paper's listing end to end, a second process answering from the stored model, and the
faults: a server not reachable at kb_open, one that never answers (time-out), refused
credentials, a server that goes away and comes back. A server that cannot be started is a
skip with a message (a failure in CI).
*/

kind(oxigraph).
kind(virtuoso).

%   The paper's listing on a fresh knowledge base opened with Options; Selected: the cluster
%   selected for each family's context.
listing_on(Options, Selected) :-
    kb_open(Options),
    tmp_file_stream(text, File, S), close(S),
    write_reaching_segments(File, 12),
    kb_load_segments(File),
    delete_file(File),
    paper_listing,
    action_model_status(reachTrajModel, learned),
    findall(F-C, ( family_context(F, Ctx), select_trajectory(reachTrajModel, Ctx, C, _) ), Selected).

error_names(E, URL) :-
    E = error(howmodels_error(sparql), context(_, Msg)),
    sub_string(Msg, _, _, _, URL).

:- begin_tests(sparql_listing, [cleanup(kb_close)]).

test(the_listing_learns_on_the_server_as_in_memory, [forall(kind(K))]) :-
    listing_on([], Memory),
    (   server_options(K, Options)
    ->  listing_on(Options, Server),
        assertion(Server == Memory),
        kb_location(sparql(_, _)),
        % The training data and the learned classes are on the server.
        aggregate_all(count, owl_has(_, type, 'Reaching'), 36),
        aggregate_all(count, owl_has(_, subClassOf, 'TrajectoryCluster'), N),
        assertion(N >= 3)
    ;   true
    ).

test(a_second_process_answers_from_the_stored_model, [forall(kind(K))]) :-
    (   server_options(K, Options)
    ->  listing_on(Options, Selected),
        kb_size(Before),
        child(Options, Terms),
        assertion(memberchk(status_at_open(learned), Terms)),
        findall(F-C, member(selected(F, C), Terms), ChildSelected),
        assertion(ChildSelected == Selected),
        assertion(memberchk(status_after(learned), Terms)),
        kb_size(After),
        assertion(After == Before)            % the child wrote nothing (it did not relearn)
    ;   true
    ).

:- end_tests(sparql_listing).

child(Options, Terms) :-
    module_property(test_sparql, file(F)),
    file_directory_name(F, Tests),
    atom_concat(Tests, '/sparql_child.pl', Child),
    current_prolog_flag(executable, Exe),
    format(atom(OptText), "~q", [Options]),
    format(atom(Goal), "sparql_child:main(~q)", [OptText]),
    process_create(Exe, ['-q', '-g', Goal, '-t', 'halt(1)', Child],
                   [stdout(pipe(Out)), process(Pid)]),
    read_string(Out, _, Text),
    close(Out),
    process_wait(Pid, Exit),
    split_string(Text, "\n", "", Lines),
    findall(T, ( member(L, Lines), L \== "", term_string(T, L) ), Terms0),
    (   Exit == exit(0)
    ->  Terms = Terms0
    ;   format(user_error, "sparql_child: ~w~n~s~n", [Exit, Text]),
        Terms = [child_failed(Exit)|Terms0]
    ).

:- begin_tests(sparql_faults, [cleanup(kb_close)]).

%   A loopback port where nothing listens.
dead_port(Port) :-
    tcp_socket(S),
    tcp_bind(S, '127.0.0.1':Port),
    tcp_close_socket(S).

test(unreachable_at_kb_open_names_the_endpoint_and_keeps_the_current_kb) :-
    kb_open([]),
    owl_assert(kept, type, 'Cup'),
    dead_port(Port),
    format(atom(URL), 'http://127.0.0.1:~w/query', [Port]),
    catch(kb_open([sparql(URL)]), E, true),
    assertion(error_names(E, URL)),
    assertion(owl_has(kept, type, 'Cup')),
    assertion(kb_location(memory)).

test(a_server_that_never_answers_times_out, [setup(listening(S, Port)), cleanup(tcp_close_socket(S))]) :-
    format(atom(URL), 'http://127.0.0.1:~w/query', [Port]),
    catch(kb_open([sparql(URL), timeout(0.5)]), E, true),
    assertion(error_names(E, URL)),
    E = error(_, context(_, Msg)),
    assertion(sub_string(Msg, _, _, _, "did not answer within")).

test(bad_options_are_refused_before_anything_opens, [error(domain_error(positive_number, 0))]) :-
    kb_open([sparql('http://127.0.0.1:1/query'), timeout(0)]).

test(refused_credentials_name_the_endpoint_and_the_status) :-
    (   sparql_server(virtuoso, Env)
    ->  memberchk(auth_query=URL, Env),
        memberchk(user=U, Env),
        catch(kb_open([sparql(URL), user(U), password('not the password')]), E, true),
        assertion(error_names(E, URL)),
        E = error(_, context(_, Msg)),
        assertion(sub_string(Msg, _, _, _, "401")),
        memberchk(password=P, Env),
        fresh_graph(G),
        kb_open([sparql(URL), user(U), password(P), graph(G)]),
        owl_assert(with_password, type, 'Cup'),
        assertion(owl_has(with_password, type, 'Cup'))
    ;   true
    ).

test(a_server_gone_raises_naming_it_and_the_handle_works_once_it_is_back, [forall(kind(K))]) :-
    (   server_options(K, Options)
    ->  kb_open(Options, KB),
        owl_assert(KB, before, type, 'Cup'),
        memberchk(sparql(URL), Options),
        stop_server(K),
        catch(owl_has(KB, before, type, 'Cup'), E, true),
        assertion(error_names(E, URL)),
        restart_server(K),
        assertion(owl_has(KB, before, type, 'Cup')),
        owl_assert(KB, after, type, 'Cup'),
        assertion(owl_has(KB, after, type, 'Cup')),
        kb_close(KB)
    ;   true
    ).

:- end_tests(sparql_faults).

%   A socket that listens on a loopback port and never accepts: a connection is made (the
%   kernel's backlog), no answer ever comes.
listening(S, Port) :-
    tcp_socket(S),
    tcp_bind(S, '127.0.0.1':Port),
    tcp_listen(S, 5).
