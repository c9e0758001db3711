%   The runner's self-test (run.sh): a test whose condition names a missing prerequisite; under
%   CI the run must fail (elsewhere it is a logged skip).
:- module(selftest_condition_ci, []).
:- use_module(library(plunit)).
:- use_module('../prereq').
run_all:memory_unit(selftest_condition_ci, "the runner's self-test").
:- begin_tests(selftest_condition_ci).
test(needs_what_is_missing, [condition(missing_prerequisite("selftest: a prerequisite that is never there"))]) :- true.
:- end_tests(selftest_condition_ci).
