%   The runner's self-test (run.sh): a suite that passes; the run must pass.
:- module(selftest_ok, []).
:- use_module(library(plunit)).
run_all:memory_unit(selftest_ok, "the runner's self-test").
:- begin_tests(selftest_ok).
test(passes) :- true.
:- end_tests(selftest_ok).
