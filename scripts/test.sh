#!/usr/bin/env bash
# `make test`: installs the test prerequisites (scripts/setup-test.sh), runs the Rust tests and
# the plunit suites, and prints one summary: what ran, what failed, what was skipped and why.
# The last line is "N passed, M failed" over both; the exit status is non-zero on any failure.
#   scripts/test.sh FEATURES LIBRARY      (CARGO overrides the cargo command)
# With CI=true (.ci/run) a test whose prerequisite is missing fails instead of skipping. Tests
# report their skips as `SKIP: <test>: <reason>` lines in $HOWMODELS_SKIP_LOG (tests/common,
# prolog/tests/prereq.pl).
set -uo pipefail
cd "$(dirname "$0")/.."
features="${1:?features}"
lib="${2:?library}"
cargo="${CARGO:-cargo}"
work="$(mktemp -d "${TMPDIR:-/tmp}/howmodels-test.XXXXXX")"
trap 'rm -rf "$work"' EXIT
export HOWMODELS_SKIP_LOG="$work/skips"
: > "$HOWMODELS_SKIP_LOG"

setup_failed=0
bash scripts/setup-test.sh || { setup_failed=1; echo "test: scripts/setup-test.sh failed (see above)"; }

# The lint gate: rustfmt's style (rustfmt.toml), clippy and rustdoc with every warning an
# error, on every crate and target of the workspace.
lint_failed=0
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
docs_failed=0
python3 scripts/check_doc_paths.py > "$work/docs" 2>&1 || docs_failed=1
cat "$work/docs"

$cargo test --release --no-fail-fast --features "$features" 2>&1 | tee "$work/rust"
rust_status=${PIPESTATUS[0]}
prolog/run_tests.sh "$lib" 2>&1 | tee "$work/prolog"
prolog_status=${PIPESTATUS[0]}
# The suites that run on a SPARQL server too (prolog/tests/sparql_servers.pl), on each server.
for backend in oxigraph virtuoso; do
    HOWMODELS_TEST_BACKEND=$backend prolog/run_tests.sh "$lib" 2>&1 | tee "$work/prolog-$backend"
    s=${PIPESTATUS[0]}
    read -r bp bf < <(tail -n 1 "$work/prolog-$backend" | sed -n 's/^\([0-9]*\) passed, \([0-9]*\) failed$/\1 \2/p')
    bp="${bp:-0}"; bf="${bf:-1}"
    if [ "$s" -ne 0 ] && [ "$bf" -eq 0 ]; then bf=1; fi
    echo "prolog on $backend: $bp passed, $bf failed" >> "$work/backends"
done

# cargo: the sum of its "test result:" lines; ignored tests by name.
read -r rp rf ri < <(sed -n 's/^test result: [a-zA-Z]*\. \([0-9]*\) passed; \([0-9]*\) failed; \([0-9]*\) ignored.*/\1 \2 \3/p' "$work/rust" |
    awk '{p += $1; f += $2; i += $3} END {print p + 0, f + 0, i + 0}')
# a cargo failure that no test result shows (a build error) is one failure
if [ "$rust_status" -ne 0 ] && [ "$rf" -eq 0 ]; then rf=1; fi
# plunit: run_tests.sh's last line
read -r pp pf < <(tail -n 1 "$work/prolog" | sed -n 's/^\([0-9]*\) passed, \([0-9]*\) failed$/\1 \2/p')
pp="${pp:-0}"; pf="${pf:-1}"
if [ "$prolog_status" -ne 0 ] && [ "$pf" -eq 0 ]; then pf=1; fi
read -r sp sf < <(sed -n 's/^prolog on [a-z]*: \([0-9]*\) passed, \([0-9]*\) failed$/\1 \2/p' "$work/backends" |
    awk '{p += $1; f += $2} END {print p + 0, f + 0}')

echo
echo "== make test: summary =="
echo "rust (cargo test --features $features): $rp passed, $rf failed, $ri ignored"
sed -n 's/^test \(.*\) \.\.\. ignored.*/  ignored: \1/p' "$work/rust" | sort -u
grep -h '^test .* \.\.\. FAILED$' "$work/rust" | sed 's/^test \(.*\) \.\.\. FAILED$/  FAILED: \1/' | sort -u
echo "prolog (prolog/run_tests.sh): $pp passed, $pf failed"
sed 's/^/  /' "$work/backends"
if [ "$lint_failed" -eq 0 ]; then echo "lint (cargo fmt --check, clippy and doc -D warnings): passed"; else echo "  FAILED: lint ($lint_failed of cargo fmt --check, clippy, doc -D warnings)"; fi
[ "$setup_failed" -eq 0 ] || echo "  FAILED: scripts/setup-test.sh"
if [ "$docs_failed" -eq 0 ]; then echo "docs (scripts/check_doc_paths.py): passed"; else echo "  FAILED: docs: a path or module named in README.md or docs/ does not exist"; fi
skips="$(sort -u "$HOWMODELS_SKIP_LOG")"
if [ -n "$skips" ]; then
    echo "skipped ($(printf '%s\n' "$skips" | wc -l)):"
    printf '%s\n' "$skips" | sed 's/^/  /'
else
    echo "skipped: none"
fi
[ "${CI:-}" = true ] && echo "CI=true: a missing prerequisite is a failure, not a skip"
passed=$((rp + pp + sp))
failed=$((rf + pf + sf + setup_failed + lint_failed + docs_failed))
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
