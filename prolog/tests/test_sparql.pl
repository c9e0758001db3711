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

test(the_listing_learns_on_the_server_as_in_memory, [forall(kind(K)), condition(server_options(K, Options))]) :-
    listing_on([], Memory),
    listing_on(Options, Server),
    assertion(Server == Memory),
    kb_location(sparql(_, _)),
    % The training data and the learned classes are on the server.
    aggregate_all(count, owl_has(_, type, 'Reaching'), 36),
    aggregate_all(count, owl_has(_, subClassOf, 'TrajectoryCluster'), N),
    assertion(N >= 3).

test(a_second_process_answers_from_the_stored_model, [forall(kind(K)), condition(server_options(K, Options))]) :-
    listing_on(Options, Selected),
    kb_size(Before),
    child(Options, Terms),
    assertion(memberchk(status_at_open(learned), Terms)),
    findall(F-C, member(selected(F, C), Terms), ChildSelected),
    assertion(ChildSelected == Selected),
    assertion(memberchk(status_after(learned), Terms)),
    kb_size(After),
    assertion(After == Before).           % the child wrote nothing (it did not relearn)

:- end_tests(sparql_listing).

:- begin_tests(sparql_two_writers, [cleanup(kb_close)]).

%   Two processes run the paper's listing on the same graph at once (each asserts the spec and
%   learns at its eighth line). Asserting is idempotent, so the spec is there once; each learn
%   is one replacement request, applied one after the other, so the model is the one of the
%   last request, whole: as many cluster classes as one learn gives, one stored model JSON.
test(two_processes_asserting_the_same_spec_leave_one_whole_model, [forall(kind(K)), condition(server_options(K, Options))]) :-
    listing_on([], _),
    learned_count(OneLearn),
    kb_open(Options),
    tmp_file_stream(text, File, S), close(S),
    write_reaching_segments(File, 12),
    kb_load_segments(File),
    delete_file(File),
    child_start(listing_main, Options, O1, P1),
    child_start(listing_main, Options, O2, P2),
    child_end(O1, P1, T1),
    child_end(O2, P2, T2),
    assertion(T1 == [done]),
    assertion(T2 == [done]),
    aggregate_all(count, owl_has(reachTrajModel, observable, _), Observables),
    assertion(Observables == 2),
    aggregate_all(count, owl_has(reachTrajModel, type, 'ActionModel'), Types),
    assertion(Types == 1),
    learned_count(Classes),
    assertion(Classes == OneLearn),
    aggregate_all(count,
                  kb_sparql("SELECT ?j WHERE { <http://howmodels.org/kb/instance#reachTrajModel> <http://howmodels.org/ontology/howmodels.owl#clusterModelJson> ?j }", _),
                  Jsons),
    assertion(Jsons == 1),
    action_model_status(reachTrajModel, learned).

:- end_tests(sparql_two_writers).

child(Options, Terms) :-
    child_start(main, Options, Out, Pid),
    child_end(Out, Pid, Terms).

child_start(Main, Options, Out, Pid) :-
    module_property(test_sparql, file(F)),
    file_directory_name(F, Tests),
    atom_concat(Tests, '/sparql_child.pl', Child),
    current_prolog_flag(executable, Exe),
    format(atom(OptText), "~q", [Options]),
    (   Main = reader_main(StopFile)
    ->  format(atom(Goal), "sparql_child:reader_main(~q, ~q)", [OptText, StopFile])
    ;   format(atom(Goal), "sparql_child:~w(~q)", [Main, OptText])
    ),
    process_create(Exe, ['-q', '-g', Goal, '-t', 'halt(1)', Child],
                   [stdout(pipe(Out)), process(Pid)]).

child_end(Out, Pid, Terms) :-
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

:- begin_tests(sparql_reader, [cleanup(kb_close)]).

%   Another process reads the model while this one relearns it (a stale model, a query): every
%   read answers one model whole, the old or the new (its JSON and its number of cluster
%   classes), never a mix or none; the reads after the learn returned answer the new one.
test(a_reader_during_a_learn_sees_the_old_model_or_the_new_whole, [forall(kind(K)), condition(server_options(K, Options))]) :-
    listing_on(Options, _),
    model_now(Old),
    tmp_file_stream(text, File, S), close(S),
    write_reaching_segments(File, 6, 1),
    kb_load_segments(File),
    delete_file(File),
    action_model_status(reachTrajModel, stale),
    tmp_file(stop, StopFile),
    child_start(reader_main(StopFile), Options, Out, Pid),
    read_term(Out, First, []),
    assertion(First == reading),
    action_model_learn(reachTrajModel),
    model_now(New),
    sleep(0.5),                          % reads after the learn returned
    setup_call_cleanup(open(StopFile, write, SS), true, close(SS)),
    child_end(Out, Pid, Terms),
    delete_file(StopFile),
    assertion(\+ memberchk(child_failed(_), Terms)),
    findall(R, member(read(R), Terms), Reads),
    length(Reads, NReads),
    format(user_error, "~w: ~d reads during and after the learn~n", [K, NReads]),
    assertion(NReads >= 2),
    assertion(Old \== New),
    forall(member(R, Reads), assertion(( R = [One], memberchk(One, [Old, New]) ))),
    last(Reads, Last),
    assertion(Last == [New]).

:- end_tests(sparql_reader).

%   The model as a reader sees it: hash(JSON)-Count of its cluster classes.
model_now(H-N) :-
    kb_sparql("SELECT ?j (COUNT(DISTINCT ?c) AS ?n) WHERE { <http://howmodels.org/kb/instance#reachTrajModel> <http://howmodels.org/ontology/howmodels.owl#clusterModelJson> ?j . ?c <http://www.w3.org/2000/01/rdf-schema#subClassOf> <http://howmodels.org/ontology/howmodels.owl#TrajectoryCluster> } GROUP BY ?j",
              row(J^^_, N^^_)),
    term_hash(J, H).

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

%   The authenticated endpoints of both servers: Virtuoso's take HTTP digest, Oxigraph
%   server's nginx front HTTP basic (scripts/sparql-servers.sh). A wrong password is refused
%   naming the endpoint and the 401; the right one opens the knowledge base, and an assert, a
%   load (Graph Store) and a query go through it.
test(refused_credentials_name_the_endpoint_and_the_status, [forall(kind(K)), condition(sparql_server(K, Env))]) :-
    memberchk(auth_query=URL, Env),
    memberchk(auth_update=UU, Env),
    memberchk(auth_store=SU, Env),
    memberchk(user=U, Env),
    catch(kb_open([sparql(URL), update(UU), store(SU), user(U), password('not the password')]), E, true),
    assertion(error_names(E, URL)),
    E = error(_, context(_, Msg)),
    assertion(sub_string(Msg, _, _, _, "401")),
    memberchk(password=P, Env),
    fresh_graph(G),
    kb_open([sparql(URL), update(UU), store(SU), user(U), password(P), graph(G)]),
    owl_assert(with_password, type, 'Cup'),
    assertion(owl_has(with_password, type, 'Cup')),
    tmp_file_stream(text, F0, S0), close(S0),
    atom_concat(F0, '.nt', F),
    setup_call_cleanup(open(F, write, S),
                       format(S, "<http://howmodels.org/kb/instance#loaded_with_password> <http://www.w3.org/2000/01/rdf-schema#label> \"through the front\" .~n", []),
                       close(S)),
    kb_load(F),
    delete_file(F), delete_file(F0),
    assertion(owl_has(loaded_with_password, label, "through the front")).

test(a_server_gone_raises_naming_it_and_the_handle_works_once_it_is_back, [forall(kind(K)), condition(server_options(K, Options))]) :-
    kb_open(Options, KB),
    owl_assert(KB, before, type, 'Cup'),
    memberchk(sparql(URL), Options),
    stop_server(K),
    catch(owl_has(KB, before, type, 'Cup'), E, true),
    assertion(error_names(E, URL)),
    restart_server(K),
    assertion(owl_has(KB, before, type, 'Cup')),
    owl_assert(KB, after, type, 'Cup'),
    assertion(owl_has(KB, after, type, 'Cup')),
    kb_close(KB).

:- end_tests(sparql_faults).

%   A socket that listens on a loopback port and never accepts: a connection is made (the
%   kernel's backlog), no answer ever comes.
listening(S, Port) :-
    tcp_socket(S),
    tcp_bind(S, '127.0.0.1':Port),
    tcp_listen(S, 5).

		 /*******************************
		 *     A LEARN CUT MID-REQUEST  *
		 *******************************/

%   cutting_proxy(+TargetPort, +Marker, -Port, -Listener): a proxy on a free loopback port to
%   the server on TargetPort that passes every byte both ways, except that once the bytes a
%   client sent on a connection contain Marker, it passes those before Marker, then closes the
%   connection both ways: the server gets a request cut in its body, as when the learning
%   process dies while sending it (or the network breaks), and the client no answer.
cutting_proxy(TargetPort, Marker, Port, Listener) :-
    tcp_socket(Listener),
    tcp_bind(Listener, '127.0.0.1':Port),
    tcp_listen(Listener, 5),
    tcp_open_socket(Listener, Accept, _),
    thread_create(catch(accept_loop(Accept, TargetPort, Marker), _, true), _, [detached(true)]).

accept_loop(Accept, TargetPort, Marker) :-
    tcp_accept(Accept, Client, _),
    tcp_open_socket(Client, CS),
    tcp_connect('127.0.0.1':TargetPort, SS, []),
    stream_pair(CS, CIn, COut),
    stream_pair(SS, SIn, SOut),
    maplist([S]>>set_stream(S, type(binary)), [CIn, COut, SIn, SOut]),
    thread_create(catch(pass(SIn, COut), _, true), _, [detached(true)]),
    thread_create(catch(pass_until(CIn, SOut, Marker, [], CS, SS), _, true), _, [detached(true)]),
    accept_loop(Accept, TargetPort, Marker).

pass(In, Out) :-
    read_pending_codes(In, Bytes, []),
    (   Bytes == []
    ->  close(Out, [force(true)])
    ;   put_bytes(Out, Bytes),
        pass(In, Out)
    ).

put_bytes(Out, Bytes) :-
    forall(member(B, Bytes), put_byte(Out, B)),
    flush_output(Out).

pass_until(In, Out, Marker, Seen, CS, SS) :-
    read_pending_codes(In, Bytes, []),
    (   Bytes == []
    ->  close(Out, [force(true)])
    ;   append(Seen, Bytes, All),
        (   append(Before, MarkerAndAfter, All),
            append(Marker, _, MarkerAndAfter)
        ->  length(Seen, NSeen),
            length(Prefix, NSeen), append(Prefix, New, Before),
            put_bytes(Out, New),
            close(SS, [force(true)]),
            close(CS, [force(true)])
        ;   put_bytes(Out, Bytes),
            pass_until(In, Out, Marker, All, CS, SS)
        )
    ).

port_of(URL, Port) :-
    sub_atom(URL, B, _, _, '127.0.0.1:'), !,
    B1 is B + 10,
    sub_atom(URL, B1, _, 0, Rest),
    atomic_list_concat([P|_], '/', Rest),
    atom_number(P, Port).

via(Port, URL0, URL) :-
    port_of(URL0, P0),
    format(atom(From), '127.0.0.1:~w', [P0]),
    format(atom(To), '127.0.0.1:~w', [Port]),
    atomic_list_concat(Parts, From, URL0),
    atomic_list_concat(Parts, To, URL).

learned_count(N) :-
    aggregate_all(count, owl_has(_, subClassOf, 'TrajectoryCluster'), N).

:- begin_tests(sparql_cut_learn, [cleanup(kb_close)]).

%   The relearn of a stale model is sent through the proxy, which cuts its update request in
%   the body (at its CLEAR operation, after the DELETE operation it would run first): the
%   learn raises an error naming the endpoint, and the server holds the old model whole (its
%   classes, the same triples), not the old model's DELETE applied; a relearn on the server
%   itself then succeeds. (Learning runs on the default knowledge base, so that is reopened on
%   the same graph through the proxy, then directly.)
test(a_learn_cut_mid_request_leaves_the_old_model_whole, [forall(kind(K)), condition(server_options(K, Options))]) :-
    listing_on(Options, _),
    tmp_file_stream(text, File, S), close(S),
    write_reaching_segments(File, 4, 1),
    kb_load_segments(File),
    delete_file(File),
    action_model_status(reachTrajModel, stale),
    learned_count(Before),
    kb_size(SizeBefore),
    memberchk(update(U), Options),
    port_of(U, UPort),
    atom_codes('CLEAR%20SILENT%20GRAPH', Marker),
    cutting_proxy(UPort, Marker, Port, Listener),
    via(Port, U, UCut),
    selectchk(update(U), Options, Rest),
    kb_open([update(UCut)|Rest]),
    catch(action_model_learn(reachTrajModel), E, true),
    tcp_close_socket(Listener),
    assertion(error_names(E, UCut)),
    kb_open(Options),
    kb_size(SizeAfter),
    assertion(SizeAfter == SizeBefore),
    learned_count(After),
    assertion(After == Before),
    action_model_status(reachTrajModel, stale),
    action_model_learn(reachTrajModel),
    action_model_status(reachTrajModel, learned).

:- end_tests(sparql_cut_learn).
