:- module(test_mocap_dir, []).
:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).
:- use_module('../how_models').
:- use_module(sparql_servers).
:- use_module(prereq).

/** <module> kb_load_mocap/2,3 on a lab's directory: the usable files load, the others warn

A temporary directory as a lab hands it over: copies of four shared UE_ADL recordings
(`ADL001/`) and three files that cannot be used (`ADL009/`), made from shared recordings as
crates/cli/tests/mocap.rs makes them: two markers of the moving hand's cluster missing for
300 and 200 frames (`ADL009CL1`, which neither the spline nor the rigid-body fit fills), the
resting hand only (`ADL009FR2`: the rest before the movement of a real file, played forward
and back: nothing but the tracking jitter moves) and a copy cut in the middle of a line
(`ADL009DL3`). Each skipped file is a warning howmodels(mocap_skipped(File, Reason)), the
load ends with the summary howmodels(mocap_summary(Dir, Files, Skipped)) (both caught here
with message_hook/3), a skipped file leaves no triple behind, strict(true) raises the first
file's error and leaves the store as it was, and a bad file given on its own raises its
error. Without the shared data the tests are a logged skip, and fail in CI (prereq.pl).
*/

		 /*******************************
		 *   A VICON CSV, ROW BY ROW    *
		 *******************************/

%   csv(Header, Rows): the five header lines of a Vicon Nexus trajectories export as strings,
%   the frames as lists of field strings.
read_vicon(File, csv(Header, Rows)) :-
    read_file_to_string(File, Text, [encoding(utf8)]),   % the byte-order mark is dropped
    split_string(Text, "\n", "\r", Lines0),
    exclude(==(""), Lines0, Lines),
    length(Header, 5),
    append(Header, RowLines, Lines),
    maplist([L, Fs]>>split_string(L, ",", "", Fs), RowLines, Rows).

write_vicon(File, csv(Header, Rows)) :-
    setup_call_cleanup(
        open(File, write, S, [encoding(utf8), bom(true)]),
        ( forall(member(H, Header), format(S, "~s~n", [H])),
          forall(member(R, Rows), ( atomic_list_concat(R, ',', L), format(S, "~w~n", [L]) )) ),
        close(S)).

%   The field of X of Marker (`LHAN1`, as `Subject:LHAN1` names it in the third line).
marker_column(csv([_, _, Names|_], _), Marker, Col) :-
    split_string(Names, ",", "", Fs),
    nth0(Col, Fs, F),
    split_string(F, ":", "", Parts),
    last(Parts, M),
    atom_string(Marker, M),
    !.

%   Marker not seen in the frames (0-based rows) From =< I < To: its three fields empty.
blank(Csv0, Marker, From, To, csv(H, Rows)) :-
    marker_column(Csv0, Marker, Col),
    Csv0 = csv(H, Rows0),
    foldl(blank_row(Col, From, To), Rows0, Rows, 0, _).

blank_row(Col, From, To, R0, R, I, I1) :-
    I1 is I + 1,
    (   I >= From, I < To
    ->  C2 is Col + 2,
        findall(F, ( nth0(K, R0, F0), ( between(Col, C2, K) -> F = "" ; F = F0 ) ), R)
    ;   R = R0
    ).

		 /*******************************
		 *          THE LAB'S DIRECTORY *
		 *******************************/

good_file('ADL001FR1').
good_file('ADL001FL1').
good_file('ADL001AR1').
good_file('ADL001CL2').

shared_file(Name, File) :-
    ue_adl_dir(D),
    sub_atom(Name, 0, 6, _, P),
    format(atom(File), "~w/~w/~w.csv", [D, P, Name]).

%   lab_dir(-Dir): a fresh temporary directory with ADL001/ (four good copies) and ADL009/
%   (the three unusable files of the module documentation).
lab_dir(Dir) :-
    tmp_file(lab, Dir),
    directory_file_path(Dir, 'ADL001', Good),
    directory_file_path(Dir, 'ADL009', Bad),
    make_directory(Dir),
    make_directory(Good),
    forall(good_file(N),
           ( shared_file(N, From), atom_concat(N, '.csv', Base),
             directory_file_path(Good, Base, To), copy_file(From, To) )),
    make_directory(Bad),
    bad_files(Bad).

bad_files(Bad) :-
    % two of the left hand's four markers missing for most of the movement
    shared_file('ADL001CL1', CL1),
    read_vicon(CL1, C0),
    blank(C0, 'LHAN1', 100, 400, C1),
    blank(C1, 'LHAN2', 150, 350, C2),
    directory_file_path(Bad, 'ADL009CL1.csv', Gap),
    write_vicon(Gap, C2),
    % the resting hand: its first 40 frames, forward and back, 600 frames
    shared_file('ADL001FR1', FR1),
    read_vicon(FR1, csv(H, Rows)),
    length(Rest, 40),
    append(Rest, _, Rows),
    reverse(Rest, Back),
    append(Rest, Back, Cycle),
    length(Still0, 600),
    fill_cycle(Still0, Cycle, Cycle),
    numbered(Still0, 1, Still),
    directory_file_path(Bad, 'ADL009FR2.csv', StillFile),
    write_vicon(StillFile, csv(H, Still)),
    % a copy cut in the middle of a line, at 3/5 of its bytes
    shared_file('ADL001DL3', DL3),
    read_file_to_codes(DL3, Codes, [type(binary)]),
    length(Codes, Len),
    Cut0 is Len * 3 // 5,
    cut_inside_line(Codes, Cut0, Cut),
    length(Kept, Cut),
    append(Kept, _, Codes),
    directory_file_path(Bad, 'ADL009DL3.csv', Truncated),
    setup_call_cleanup(open(Truncated, write, S, [type(binary)]), format(S, "~s", [Kept]), close(S)).

fill_cycle([], _, _).
fill_cycle([X|Xs], [], Cycle) :-
    !,
    fill_cycle([X|Xs], Cycle, Cycle).
fill_cycle([X|Xs], [X|Cs], Cycle) :-
    fill_cycle(Xs, Cs, Cycle).

numbered([], _, []).
numbered([[_|Fs]|Rs], I, [[N|Fs]|Ns]) :-
    number_string(I, N),
    I1 is I + 1,
    numbered(Rs, I1, Ns).

%   The first cut at or after Cut0 with neither the byte before nor the byte at a newline.
cut_inside_line(Codes, Cut0, Cut) :-
    between(Cut0, inf, Cut),
    nth0(Cut, Codes, C), C \== 0'\n,
    Prev is Cut - 1, nth0(Prev, Codes, P), P \== 0'\n,
    !.

copy_file(From, To) :-
    read_file_to_codes(From, Codes, [type(binary)]),
    setup_call_cleanup(open(To, write, S, [type(binary)]), format(S, "~s", [Codes]), close(S)).

		 /*******************************
		 *     THE WARNINGS, CAUGHT     *
		 *******************************/

:- dynamic caught/1.

:- multifile user:message_hook/3.
user:message_hook(howmodels(M), warning, _) :-
    thread_self(Me),
    nb_current(test_mocap_dir_catching, Me),
    assertz(caught(M)).

%   Runs Goal, Messages the howmodels(_) warnings it printed, in order.
with_warnings(Goal, Messages) :-
    retractall(caught(_)),
    thread_self(Me),
    setup_call_cleanup(b_setval(test_mocap_dir_catching, Me),
                       Goal,
                       b_setval(test_mocap_dir_catching, [])),
    findall(M, retract(caught(M)), Messages).

%   The movements in the knowledge base: their segment ids (`ADL001/ADL001FR1`), sorted.
movement_ids(Ids) :-
    findall(Id, ( owl_has(A, type, 'Reaching'), owl_has(A, hm:segmentId, Id^^_) ), Ids0),
    msort(Ids0, Ids).

triples(Ts) :-
    findall(t(S, P, O), owl_has(S, P, O), Ts0),
    msort(Ts0, Ts).

:- begin_tests(mocap_directory, [condition(ue_adl_dir(_)), cleanup(kb_close)]).

test(the_usable_files_load_and_each_skipped_file_is_a_warning) :-
    lab_dir(Dir),
    test_kb_open([]),
    with_warnings(kb_load_mocap(Dir, []), Ms),
    movement_ids(Ids),
    directory_file_path(Dir, 'ADL009', Bad),
    delete_directory_and_contents(Dir),
    assertion(Ids == ["ADL001/ADL001AR1", "ADL001/ADL001CL2", "ADL001/ADL001FL1", "ADL001/ADL001FR1"]),
    findall(F-R, member(mocap_skipped(F, R), Ms), Skipped),
    assertion(length(Skipped, 3)),
    maplist([B-K, F-R]>>( directory_file_path(Bad, B, F), R =.. [K, Msg],
                          assertion(string(Msg)),
                          assertion(sub_atom(Msg, _, _, _, B)) ),
            ['ADL009CL1.csv'-gap, 'ADL009DL3.csv'-unreadable, 'ADL009FR2.csv'-no_movement],
            Skipped),
    Skipped = [_-gap(GapMsg), _-unreadable(CutMsg), _-no_movement(StillMsg)],
    assertion(sub_string(GapMsg, _, _, _, "marker `LHAN1` is missing in frames")),
    assertion(sub_string(CutMsg, _, _, _, "truncated")),
    assertion(sub_string(StillMsg, _, _, _, "no movement found")),
    % the summary comes last: how many of how many, per reason the files
    assertion(last(Ms, mocap_summary(Dir, 7, [_, _, _]))),
    last(Ms, mocap_summary(_, _, Sum)),
    assertion(Sum == ['ADL009/ADL009CL1.csv'-gap, 'ADL009/ADL009DL3.csv'-unreadable,
                      'ADL009/ADL009FR2.csv'-no_movement]),
    kb_close.

test(the_warnings_read_as_the_command_line_says_them) :-
    message_string(howmodels(mocap_skipped('/d/ADL009/ADL009FR2.csv',
                                             no_movement("/d/ADL009/ADL009FR2.csv:0: no movement found"))),
                     Skip),
    assertion(sub_string(Skip, _, _, _, "kb_load_mocap: skipped /d/ADL009/ADL009FR2.csv:0: no movement found")),
    message_string(howmodels(mocap_summary('/d', 7, ['ADL009/ADL009CL1.csv'-gap,
                                                     'ADL009/ADL009DL3.csv'-unreadable,
                                                     'ADL009/ADL009FR2.csv'-gap])),
                     Sum),
    assertion(sub_string(Sum, _, _, _, "kb_load_mocap: /d: skipped 3 of 7 file(s): 1 unreadable or malformed (ADL009/ADL009DL3.csv); 2 marker gap not filled (ADL009/ADL009CL1.csv, ADL009/ADL009FR2.csv)")).

message_string(Term, String) :-
    '$messages':translate_message(Term, Lines, []),
    with_output_to(string(String), print_message_lines(current_output, '', Lines)).

%   The same directory loaded with the bad files and, into a fresh knowledge base, without
%   them (the same layout, so the same segment ids): the same triples.
test(a_skipped_file_leaves_no_triple_behind) :-
    lab_dir(Dir),
    test_kb_open([]),
    with_warnings(kb_load_mocap(Dir, []), Warned),
    triples(WithBad),
    kb_close,
    directory_file_path(Dir, 'ADL009', Bad),
    delete_directory_and_contents(Bad),
    test_kb_open([]),
    with_warnings(kb_load_mocap(Dir, []), Quiet),
    triples(Alone),
    kb_close,
    delete_directory_and_contents(Dir),
    assertion(Warned \== []),
    assertion(Quiet == []),
    assertion(Alone \== []),
    subtract(WithBad, Alone, Extra),
    subtract(Alone, WithBad, Missing),
    assertion(Extra == []),
    assertion(Missing == []).

%   kb_load_mocap(Path, Options) into a fresh knowledge base holding one triple of its own: E
%   the exception it raised (unbound when none), Ms the warnings, Added the triples it added.
load_catching(Path, Options, E, Ms, Added) :-
    test_kb_open([]),
    owl_assert(before, type, 'Cup'),
    triples(Before),
    with_warnings(catch(kb_load_mocap(Path, Options), E, true), Ms),
    triples(After),
    kb_close,
    subtract(After, Before, Added).

%   E is kb_load_mocap/2's error about a file's content, Msg its message.
content_error(E, Msg) :-
    assertion(E = error(howmodels_error(_), context(kb_load_mocap/2, _))),
    E = error(_, context(_, Msg)).

%   The message of the warning of the directory Dir's load that skipped Name (`ADL009CL1`).
skip_message(Dir, Name, Message) :-
    test_kb_open([]),
    with_warnings(kb_load_mocap(Dir, []), Ms),
    kb_close,
    member(mocap_skipped(File, Reason), Ms),
    file_base_name(File, Base),
    file_name_extension(Name, csv, Base),
    !,
    arg(1, Reason, Message).

test(strict_raises_the_first_files_error_and_leaves_the_store_as_it_was) :-
    lab_dir(Dir),
    load_catching(Dir, [strict(true)], E, Ms, Added),
    skip_message(Dir, 'ADL009CL1', First),
    delete_directory_and_contents(Dir),
    content_error(E, Msg),
    assertion(Msg == First),
    assertion(Ms == []),
    assertion(Added == []).

test(a_bad_file_on_its_own_raises_the_error_its_warning_said,
     [forall(member(Name, ['ADL009CL1', 'ADL009DL3', 'ADL009FR2']))]) :-
    lab_dir(Dir),
    format(atom(File), "~w/ADL009/~w.csv", [Dir, Name]),
    load_catching(File, [], E, Ms, Added),
    skip_message(Dir, Name, Warned),
    delete_directory_and_contents(Dir),
    content_error(E, Msg),
    assertion(Msg == Warned),
    assertion(Ms == []),
    assertion(Added == []).

test(a_directory_without_a_usable_file_raises_naming_each) :-
    lab_dir(Dir),
    directory_file_path(Dir, 'ADL009', Bad),
    load_catching(Bad, [], E, Ms, Added),
    delete_directory_and_contents(Dir),
    content_error(E, Msg),
    assertion(sub_string(Msg, _, _, _, "no usable motion-capture file")),
    forall(member(F, ['ADL009CL1', 'ADL009DL3', 'ADL009FR2']), assertion(sub_atom(Msg, _, _, _, F))),
    assertion(Ms == []),
    assertion(Added == []).

test(a_handle_warns_as_the_default_does) :-
    lab_dir(Dir),
    test_kb_open([], KB),
    with_warnings(kb_load_mocap(KB, Dir, []), Ms),
    kb_size(KB, N),
    kb_close(KB),
    delete_directory_and_contents(Dir),
    assertion(N > 0),
    findall(F, member(mocap_skipped(F, _), Ms), Fs),
    assertion(length(Fs, 3)),
    assertion(last(Ms, mocap_summary(Dir, 7, _))).

:- end_tests(mocap_directory).
