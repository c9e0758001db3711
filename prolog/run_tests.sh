#!/bin/sh
# Runs the plunit suites of prolog/tests against a built foreign library.
#   prolog/run_tests.sh [path/to/libhowmodels.so]
# Without an argument the library is looked up as prolog/how_models.pl does
# ($HOWMODELS_FOREIGN, target/{release,debug}, $CARGO_TARGET_DIR/{release,debug}).
# The last line of the output is "N passed, M failed"; the exit status is non-zero on failure.
set -u
here=$(cd "$(dirname "$0")" && pwd)
if [ $# -ge 1 ]; then
    case "$1" in
        /*) HOWMODELS_FOREIGN="$1" ;;
        *) HOWMODELS_FOREIGN="$(pwd)/$1" ;;
    esac
    export HOWMODELS_FOREIGN
    if [ ! -f "$HOWMODELS_FOREIGN" ]; then
        echo "run_tests.sh: no such file: $HOWMODELS_FOREIGN" >&2
        echo "0 passed, 1 failed"
        exit 1
    fi
fi
cd "$here/.." || exit 1
swipl -q -g main -t "halt(1)" "$here/tests/run_all.pl" 2>&1
status=$?
exit $status
