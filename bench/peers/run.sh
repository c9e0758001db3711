#!/usr/bin/env bash
# The peer comparison of bench/peers (see README.md): sets up a virtual environment with the
# peers, builds the release CLI and runs run.py, passing on every argument, e.g.
#   bash bench/peers/run.sh --sizes 1000 --hopkins-sizes 1000       # a quick look
#   bash bench/peers/run.sh --results bench/peers/RESULTS.md        # the full measurement
# Environment: PEERS_VENV (default ~/.cache/howmodels/peers-venv), CARGO_TARGET_DIR (where the
# release binary is built, default ./target), HOWMODELS_BIN (use this binary, skip the build).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"

if [ ! -x /usr/bin/time ]; then
    echo "run.sh: /usr/bin/time (GNU time) is needed to measure peak memory: apt-get install time" >&2
    exit 2
fi

# The virtual environment, (re)installed when requirements.txt changes.
python="$(bash "$here/venv.sh")"

# The release CLI.
if [ -z "${HOWMODELS_BIN:-}" ]; then
    (cd "$root" && cargo build --release --quiet --bin howmodels)
    target="${CARGO_TARGET_DIR:-target}"
    case "$target" in /*) ;; *) target="$root/$target" ;; esac
    export HOWMODELS_BIN="$target/release/howmodels"
fi

exec "$python" "$here/run.py" "$@"
