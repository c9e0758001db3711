%   The runner's self-test (run.sh): a test whose condition fails without logging a skip; the
%   run must fail anywhere.
:- module(selftest_condition_silent, []).
:- use_module(library(plunit)).
run_all:memory_unit(selftest_condition_silent, "the runner's self-test").
:- begin_tests(selftest_condition_silent).
test(silently_skipped, [condition(fail)]) :- true.
test(passes) :- true.
:- end_tests(selftest_condition_silent).
