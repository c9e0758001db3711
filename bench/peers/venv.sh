#!/usr/bin/env bash
# The virtual environment of the peers (requirements.txt), created or reinstalled when that
# file changes; prints its python. Used by run.sh, by scripts/setup-test.sh (the real-data
# test crates/cli/tests/mocap_experiment.rs compares howmodels with the peers through it).
# Environment: PEERS_VENV (default ~/.cache/howmodels/peers-venv).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
venv="${PEERS_VENV:-$HOME/.cache/howmodels/peers-venv}"

if [ ! -x "$venv/bin/python" ]; then
    python3 -m venv "$venv"
fi
want="$(sha256sum "$here/requirements.txt" | cut -d' ' -f1)"
if [ "$(cat "$venv/.howmodels-requirements" 2>/dev/null || true)" != "$want" ]; then
    echo "peers: installing requirements.txt into $venv" >&2
    "$venv/bin/python" -m pip install --quiet --upgrade pip
    "$venv/bin/python" -m pip install --quiet -r "$here/requirements.txt"
    echo "$want" > "$venv/.howmodels-requirements"
fi
echo "$venv/bin/python"
