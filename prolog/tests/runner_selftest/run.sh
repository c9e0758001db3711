#!/usr/bin/env bash
# The plunit runner's self-test: each broken case below must make `scripts/test.sh
# --prolog-only` exit non-zero and name the suite at fault, and the passing case must make it
# exit 0, so that a suite plunit skips without counting can never leave `make test` green.
#   prolog/tests/runner_selftest/run.sh FEATURES LIBRARY
# Run by scripts/test.sh (make test). The last line is "N passed, M failed" over the cases.
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../../.." && pwd)"
features="${1:?features}"
lib="${2:?library}"
work="$(mktemp -d "${TMPDIR:-/tmp}/howmodels-selftest.XXXXXX")"
trap 'rm -rf "$work"' EXIT
passed=0
failed=0

# case NAME CI FILES UNITS EXPECT(pass|fail) PATTERN: run the case (FILES: scratch suites of this
# directory, separated by ':'), check its exit status and that its output matches PATTERN.
case_() {
    local name=$1 ci=$2 file=$3 units=$4 expect=$5 pattern=$6 status
    local extra
    extra="$(printf '%s' "$file" | tr ':' '\n' | sed "s#^#$here/#" | paste -sd:)"
    CI=$ci HOWMODELS_TEST_EXTRA="$extra" HOWMODELS_TEST_UNITS="$units" \
        HOWMODELS_SKIP_LOG="$work/skips-$name" \
        bash "$root/scripts/test.sh" --prolog-only "$features" "$lib" > "$work/$name" 2>&1
    status=$?
    local ok=1
    if [ "$expect" = pass ] && [ "$status" -ne 0 ]; then ok=0; fi
    if [ "$expect" = fail ] && [ "$status" -eq 0 ]; then ok=0; fi
    if ! grep -qE -- "$pattern" "$work/$name"; then ok=0; fi
    if [ "$ok" -eq 1 ]; then
        passed=$((passed + 1))
        echo "runner self-test: $name: exit $status as expected ($expect), output names it"
    else
        failed=$((failed + 1))
        echo "runner self-test: FAILED: $name: exit $status, expected $expect with /$pattern/; its output:"
        sed 's/^/    /' "$work/$name" | tail -n 40
    fi
}

case_ passing_suite        false ok.pl                selftest_ok                 pass '^1 passed, 0 failed$'
case_ suite_setup_throws   false ok.pl:setup_throws.pl selftest_ok,selftest_setup_throws fail 'FAILED: selftest_setup_throws:never_runs did not run'
case_ condition_under_ci   true  condition_ci.pl      selftest_condition_ci       fail 'FAILED: selftest_condition_ci:needs_what_is_missing did not run'
case_ condition_skip_local false condition_ci.pl      selftest_condition_ci       pass 'SKIP: selftest_condition_ci:needs_what_is_missing'
case_ condition_unlogged   false condition_silent.pl  selftest_condition_silent   fail 'FAILED: selftest_condition_silent:silently_skipped did not run'
case_ test_setup_fails     false test_setup_fails.pl  selftest_test_setup_fails   fail 'FAILED: selftest_test_setup_fails:setup_fails did not run'
case_ error_printed        false error_printed.pl     selftest_error_printed      fail 'FAILED: selftest_error_printed: an error was printed'
case_ stale_suite_name     false stale_name.pl        selftest_ok                 fail 'no_such_suite\(server_unit,selftest_no_such_suite\)'

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
