%   The runner's self-test (run.sh): a suite whose set-up throws, next to a passing one; the run
%   must fail (plunit 9 skips such a suite without counting it).
:- module(selftest_setup_throws, []).
:- use_module(library(plunit)).
run_all:memory_unit(selftest_setup_throws, "the runner's self-test").
:- begin_tests(selftest_setup_throws, [setup(throw(boom))]).
test(never_runs) :- true.
:- end_tests(selftest_setup_throws).
