%   The runner's self-test (run.sh): a test whose own set-up fails; the run must fail.
:- module(selftest_test_setup_fails, []).
:- use_module(library(plunit)).
run_all:memory_unit(selftest_test_setup_fails, "the runner's self-test").
:- begin_tests(selftest_test_setup_fails).
test(setup_fails, [setup(fail)]) :- true.
:- end_tests(selftest_test_setup_fails).
