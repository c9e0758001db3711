#!/bin/sh
# Runs every fuzz target for $1 seconds (default 60), seeded with tests/bad_inputs.
#   fuzz/run.sh [SECONDS]
# Prints one line per target: its executions and whether it found a crash.
set -u
secs=${1:-60}
here=$(cd "$(dirname "$0")" && pwd)
cd "$here" || exit 1
export RUSTC_BOOTSTRAP=1
status=0
for t in segments points trajectory names model_json; do
    mkdir -p "corpus/$t"
    case $t in
        segments) cp ../tests/bad_inputs/segments/* "corpus/$t/" 2>/dev/null ;;
        points) cp ../tests/bad_inputs/points/* "corpus/$t/" 2>/dev/null ;;
        model_json) cp ../tests/bad_inputs/model/*.json "corpus/$t/" 2>/dev/null ;;
    esac
    log="fuzz-$t.log"
    if cargo fuzz run -O "$t" -- -max_total_time="$secs" -rss_limit_mb=2048 >"$log" 2>&1; then
        result=ok
    else
        result="CRASH (see $log and artifacts/$t)"
        status=1
    fi
    execs=$(grep -o 'Done [0-9]* runs' "$log" | grep -o '[0-9]*' | tail -1)
    [ -n "$execs" ] || execs=$(grep -o '^#[0-9]*' "$log" | tail -1 | tr -d '#')
    echo "$t: ${execs:-?} executions, $result"
done
exit $status
