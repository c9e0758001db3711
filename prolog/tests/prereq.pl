:- module(prereq,
          [ in_ci/0,
            missing_prerequisite/1,     % +What
            not_applicable/1,           % +What
            knowrob_file/2,             % +Test, -File
            ue_adl_dir/1                % -Dir
          ]).

/** <module> Missing prerequisites of the plunit suites: a failure in CI, a listed skip elsewhere

The one CI check of the project's tests: CI is on when the environment variable `CI` is set to
anything but the empty string, `false` or `0` (case-insensitive), as `tests/common/mod.rs`
checks it for the Rust tests and `scripts/test.sh` for the summary.

In CI a test whose prerequisite is missing fails with a message naming it. Elsewhere it prints
`SKIP: Unit:Test: <what>`, appends that line to `$HOWMODELS_SKIP_LOG` (which `scripts/test.sh`
collects into the summary of `make test`) and records the skip for the runner
(`prolog/tests/run_all.pl`), which counts the test as skipped. A test that plunit did not run
and that no such record explains is a failure there.
*/

:- dynamic skipped/3.                   % Unit, Test ('*' for the whole unit), What

%!  in_ci is semidet.
%
%   True when `CI` is set to anything but empty, `false` or `0`.
in_ci :-
    getenv('CI', V),
    downcase_atom(V, L),
    \+ memberchk(L, ['', false, '0']).

%!  missing_prerequisite(+What) is failure.
%
%   In CI: prints `CI: a prerequisite is missing: What` and throws
%   `error(existence_error(prerequisite, What), _)` (the test, or the unit when called from its
%   set-up or condition, fails). Elsewhere: prints and logs `SKIP: Unit:Test: What`, records the
%   skip and fails (the caller's condition fails and plunit skips the test).
missing_prerequisite(What) :-
    (   in_ci
    ->  format(user_error, "CI: a prerequisite is missing: ~w~n", [What]),
        throw(error(existence_error(prerequisite, What), _))
    ;   log_skip(What),
        fail
    ).

%!  not_applicable(+What) is failure.
%
%   The calling test does not apply to this build or machine (What says why, e.g. a test of
%   the build without RocksDB in a build with it). Logged and recorded as a skip, in CI too:
%   nothing is missing.
not_applicable(What) :-
    log_skip(What),
    fail.

log_skip(What) :-
    current_test(Unit, Test),
    format(atom(Line), "SKIP: ~w:~w: ~w", [Unit, Test, What]),
    format(user_error, "~w~n", [Line]),
    assertz(skipped(Unit, Test, What)),
    (   getenv('HOWMODELS_SKIP_LOG', Log)
    ->  setup_call_cleanup(open(Log, append, S), format(S, "~w~n", [Line]), close(S))
    ;   true
    ).

%   The unit and test plunit runs in this thread (plunit asserts running/5 before a test's
%   condition and set-up); in a unit's own condition or set-up, the unit the runner started
%   (run_all.pl sets the global current_unit) and '*'.
current_test(Unit, Test) :-
    thread_self(Me),
    catch(plunit:running(Unit, Test0, _, _, Me), _, fail),
    !,
    (   Test0 = @(Test, _) -> true ; Test = Test0 ).
current_test(Unit, '*') :-
    nb_current(hm_current_unit, Unit),
    Unit \== [],
    !.
current_test(unknown, '*').

%!  knowrob_file(+Test, -File) is semidet.
%
%   For the test named Test: the KnowRob ontology, `../shared/ontologies/knowrob.owl` beside the repository (or
%   `$HOWMODELS_KNOWROB`); when it is not readable, missing_prerequisite/1.
knowrob_file(Test, File) :-
    (   getenv('HOWMODELS_KNOWROB', File0)
    ->  true
    ;   module_property(prereq, file(Me)),
        file_directory_name(Me, Tests),
        atomic_list_concat([Tests, '../../../shared/ontologies/knowrob.owl'], /, File1),
        absolute_file_name(File1, File0)
    ),
    (   access_file(File0, read), exists_file(File0)
    ->  File = File0
    ;   format(atom(What), "~w: cannot read the KnowRob ontology ~w", [Test, File0]),
        missing_prerequisite(What)
    ).

%!  ue_adl_dir(-Dir) is semidet.
%
%   The shared real recordings, `../shared/data/ue_adl` beside the repository; when it is not
%   a directory, missing_prerequisite/1.
ue_adl_dir(Dir) :-
    module_property(prereq, file(Me)),
    file_directory_name(Me, Tests),
    atomic_list_concat([Tests, '../../../shared/data/ue_adl'], /, D0),
    absolute_file_name(D0, D),
    (   exists_directory(D)
    ->  Dir = D
    ;   format(string(What), "the shared UE_ADL recordings are not at ~w", [D]),
        missing_prerequisite(What)
    ).
