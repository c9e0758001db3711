#!/usr/bin/env bash
# `make test`: installs the test prerequisites (scripts/setup-test.sh), runs the lint gate, the
# docs check, the Rust tests, the plunit runner's self-test and the plunit suites (embedded, then
# on both SPARQL servers), and prints one summary: what ran, what failed, what was skipped and
# why, the plunit counts per suite. The last line is "N passed, M failed" over all of it; the
# exit status is non-zero on any failure.
#   scripts/test.sh FEATURES LIBRARY                 (CARGO overrides the cargo command)
#   scripts/test.sh --prolog-only FEATURES LIBRARY   the plunit suites alone, with the same
#                                                    counting and summary (the self-test uses it)
# With CI set (to anything but empty, false or 0: .ci/run sets CI=true) a test whose prerequisite
# is missing fails instead of skipping. Tests report their skips as `SKIP: <test>: <reason>`
# lines in $HOWMODELS_SKIP_LOG (tests/common, prolog/tests/prereq.pl).
set -uo pipefail
cd "$(dirname "$0")/.."
mode=all
if [ "${1:-}" = --prolog-only ]; then mode=prolog; shift; fi
features="${1:?features}"
lib="${2:?library}"
cargo="${CARGO:-cargo}"
work="$(mktemp -d "${TMPDIR:-/tmp}/howmodels-test.XXXXXX")"
trap 'rm -rf "$work"' EXIT
export HOWMODELS_SKIP_LOG="$work/skips"
: > "$HOWMODELS_SKIP_LOG"

in_ci() {
    local v
    v="$(printf '%s' "${CI:-}" | tr '[:upper:]' '[:lower:]')"
    [ -n "$v" ] && [ "$v" != false ] && [ "$v" != 0 ]
}

setup_failed=0
lint_failed=0
docs_failed=0
cycles_failed=0
selftest_failed=0
rp=0 rf=0 ri=0 tp=0 tf=0
knowrob2_build=
if [ "$mode" = all ]; then
    bash scripts/setup-test.sh --no-knowrob2-build || { setup_failed=1; echo "test: scripts/setup-test.sh failed (see above)"; }
    # KnowRob 2's first build (15-20 minutes on 2 cores; seconds once cached) runs niced in the
    # background, on what the lint gate and the Rust tests leave of the cores; the plunit suites
    # (test_knowrob2.pl) wait for it.
    nice -n 10 bash scripts/setup-test.sh --knowrob2 > "$work/knowrob2-build" 2>&1 &
    knowrob2_build=$!

    # The lint gate: rustfmt's style (rustfmt.toml), clippy and rustdoc with every warning an
    # error, on every crate and target of the workspace.
    if ! $cargo fmt --all --check > "$work/fmt" 2>&1; then
        lint_failed=$((lint_failed + 1))
        echo "test: cargo fmt --all --check: these files are not formatted (run cargo fmt --all):"
        grep '^Diff in' "$work/fmt" | sed 's/^Diff in \([^ ]*\).*/  \1/' | sort -u
    fi
    if ! $cargo clippy --release --workspace --all-targets --features "$features" -- -D warnings > "$work/clippy" 2>&1; then
        lint_failed=$((lint_failed + 1))
        echo "test: cargo clippy -- -D warnings failed:"
        grep -E '^(error|warning)|^ *--> ' "$work/clippy" | head -40
    fi
    if ! RUSTDOCFLAGS="-D warnings" $cargo doc --release --workspace --no-deps --features "$features" > "$work/doc" 2>&1; then
        lint_failed=$((lint_failed + 1))
        echo "test: cargo doc (warnings as errors) failed:"
        grep -E '^(error|warning)|^ *--> ' "$work/doc" | head -40
    fi

    # Every path and module that README.md and docs/ name exists (scripts/check_doc_paths.py).
    python3 scripts/check_doc_paths.py > "$work/docs" 2>&1 || docs_failed=1
    cat "$work/docs"

    # No import circle between the files of the knowledge base and of the Prolog layer
    # (scripts/check_import_cycles.py, with its self-test).
    python3 scripts/check_import_cycles.py > "$work/cycles" 2>&1 || cycles_failed=1
    cat "$work/cycles"

    $cargo test --release --no-fail-fast --features "$features" 2>&1 | tee "$work/rust"
    rust_status=${PIPESTATUS[0]}
    # cargo: the sum of its "test result:" lines; ignored tests by name.
    read -r rp rf ri < <(sed -n 's/^test result: [a-zA-Z]*\. \([0-9]*\) passed; \([0-9]*\) failed; \([0-9]*\) ignored.*/\1 \2 \3/p' "$work/rust" |
        awk '{p += $1; f += $2; i += $3} END {print p + 0, f + 0, i + 0}')
    # a cargo failure that no test result shows (a build error) is one failure
    if [ "$rust_status" -ne 0 ] && [ "$rf" -eq 0 ]; then rf=1; fi

    # The plunit runner's self-test: a suite whose set-up throws, a test whose condition fails
    # under CI, a stale suite name, ... each fail a run of this script (--prolog-only).
    bash prolog/tests/runner_selftest/run.sh "$features" "$lib" 2>&1 | tee "$work/selftest"
    st_status=${PIPESTATUS[0]}
    read -r tp tf < <(tail -n 1 "$work/selftest" | sed -n 's/^\([0-9]*\) passed, \([0-9]*\) failed$/\1 \2/p')
    tp="${tp:-0}"; tf="${tf:-1}"
    if [ "$st_status" -ne 0 ] && [ "$tf" -eq 0 ]; then tf=1; fi
fi

# plunit, embedded and then on each SPARQL server (prolog/tests/sparql_servers.pl): the last
# line of each run is "N passed, M failed"; a run that exits non-zero without saying how many
# failed counts one failure.
if [ -n "$knowrob2_build" ] && ! wait "$knowrob2_build"; then
    setup_failed=1
    echo "test: building KnowRob 2 (scripts/setup-test.sh --knowrob2) failed:"
    tail -n 20 "$work/knowrob2-build"
fi
: > "$work/backends"
for backend in memory oxigraph virtuoso; do
    HOWMODELS_TEST_BACKEND=$backend prolog/run_tests.sh "$lib" 2>&1 | tee "$work/prolog-$backend"
    s=${PIPESTATUS[0]}
    read -r bp bf < <(tail -n 1 "$work/prolog-$backend" | sed -n 's/^\([0-9]*\) passed, \([0-9]*\) failed$/\1 \2/p')
    bp="${bp:-0}"; bf="${bf:-1}"
    if [ "$s" -ne 0 ] && [ "$bf" -eq 0 ]; then bf=1; fi
    echo "$backend $bp $bf" >> "$work/backends"
done
read -r pp pf < <(awk '{p += $2; f += $3} END {print p + 0, f + 0}' "$work/backends")

echo
echo "== make test: summary =="
if [ "$mode" = all ]; then
    echo "rust (cargo test --features $features): $rp passed, $rf failed, $ri ignored"
    sed -n 's/^test \(.*\) \.\.\. ignored.*/  ignored: \1/p' "$work/rust" | sort -u
    grep -h '^test .* \.\.\. FAILED$' "$work/rust" | sed 's/^test \(.*\) \.\.\. FAILED$/  FAILED: \1/' | sort -u
    echo "plunit runner self-test (prolog/tests/runner_selftest/run.sh): $tp passed, $tf failed"
    grep -h 'runner self-test: FAILED' "$work/selftest" | sed 's/^/  /'
fi
echo "prolog (prolog/run_tests.sh): $pp passed, $pf failed"
while read -r backend bp bf; do
    echo "  on $backend: $bp passed, $bf failed"
    # the per-suite counts of the runner, and what failed
    sed -n '/^== plunit: per suite/,$p' "$work/prolog-$backend" | grep -E '^suite |^  (FAILED|left out)' | sed 's/^/    /'
done < "$work/backends"
if [ "$mode" = all ]; then
    if [ "$lint_failed" -eq 0 ]; then echo "lint (cargo fmt --check, clippy and doc -D warnings): passed"; else echo "  FAILED: lint ($lint_failed of cargo fmt --check, clippy, doc -D warnings)"; fi
    [ "$setup_failed" -eq 0 ] || echo "  FAILED: scripts/setup-test.sh"
    if [ "$docs_failed" -eq 0 ]; then echo "docs (scripts/check_doc_paths.py): passed"; else echo "  FAILED: docs: a path or module named in README.md or docs/ does not exist"; fi
    if [ "$cycles_failed" -eq 0 ]; then echo "imports (scripts/check_import_cycles.py): no circle"; else echo "  FAILED: imports: a circle between files (scripts/check_import_cycles.py, see above)"; fi
fi
skips="$(sort -u "$HOWMODELS_SKIP_LOG")"
if [ -n "$skips" ]; then
    echo "skipped ($(printf '%s\n' "$skips" | wc -l)):"
    printf '%s\n' "$skips" | sed 's/^/  /'
else
    echo "skipped: none"
fi
in_ci && echo "CI=${CI}: a missing prerequisite is a failure, not a skip"
passed=$((rp + pp + tp))
failed=$((rf + pf + tf + setup_failed + lint_failed + docs_failed + cycles_failed))
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
