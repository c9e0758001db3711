%   The runner's self-test (run.sh): a test that passes but prints an error; the run must fail.
:- module(selftest_error_printed, []).
:- use_module(library(plunit)).
run_all:memory_unit(selftest_error_printed, "the runner's self-test").
:- begin_tests(selftest_error_printed).
test(prints_an_error) :- print_message(error, format("selftest: an error message", [])).
:- end_tests(selftest_error_printed).
