%   The runner's self-test (run.sh): a suite list names a suite that does not exist; the run
%   must fail before any suite runs.
:- module(selftest_stale_name, []).
run_all:server_unit(selftest_no_such_suite).
