#!/usr/bin/env bash
# KnowRob 2 with the how-models reasoner: the example of docs/knowrob.md, on the knowledge base
# `make demo` saves.
#   scripts/knowrob2.sh [KB] [QUERIES]
# KB: a knowledge base kb_save/1 wrote (default out/kb.owl); QUERIES: one query a line, then
# `exit` (default examples/knowrob2/queries.txt). Builds KnowRob 2 first when it is not built
# (../shared/clients/knowrob2/build.sh: 15-20 minutes once, cached in $HOME/.cache/knowrob2 or
# $KNOWROB2_HOME), writes the settings examples/knowrob2/howmodels.json with this checkout's
# paths to a temporary file and runs knowrob-terminal with them from KnowRob's source directory.
# The foreign library: $HOWMODELS_FOREIGN, else target/release/libhowmodels.so (`make build`).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
kb=${1:-$root/out/kb.owl}
queries=${2:-$root/examples/knowrob2/queries.txt}
[ -f "$kb" ] || { echo "knowrob2.sh: no knowledge base $kb (make demo writes out/kb.owl)" >&2; exit 1; }
[ -f "$queries" ] || { echo "knowrob2.sh: no queries file $queries" >&2; exit 1; }
kb=$(cd "$(dirname "$kb")" && pwd)/$(basename "$kb")
queries=$(cd "$(dirname "$queries")" && pwd)/$(basename "$queries")
lib=${HOWMODELS_FOREIGN:-$root/target/release/libhowmodels.so}
[ -f "$lib" ] || { echo "knowrob2.sh: no foreign library $lib (make build)" >&2; exit 1; }
terminal=$(bash "$root/../shared/clients/knowrob2/build.sh" | tail -n 1)
settings=$(mktemp "${TMPDIR:-/tmp}/howmodels-knowrob2.XXXXXX.json")
trap 'rm -f "$settings"' EXIT
sed -e "s|@HOWMODELS@|$root|g" -e "s|@KB@|$kb|g" "$root/examples/knowrob2/howmodels.json" > "$settings"
cd "$(dirname "$(dirname "$terminal")")/knowrob"
HOWMODELS_FOREIGN=$lib "$terminal" --config-file "$settings" < "$queries"
