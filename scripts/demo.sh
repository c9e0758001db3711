#!/usr/bin/env bash
# The main job: the paper's experiment end to end (see README).
#   scripts/demo.sh RELEASE_DIR OUT_DIR
# 1. howmodels experiment: simulate 20 table-setting episodes in the TUM layout, cluster Reaching
#    and LoweringAnObject, learn the models, print the tree (Fig. 8) and Table I with the
#    adjusted Rand index, write models, OWL and figures (OUT_DIR/index.html).
# 2. SWI-Prolog: the same episodes into the knowledge base, the paper's owl_assert listing
#    verbatim, the learned rules and selections queried from Prolog, the KB saved as OWL.
set -euo pipefail
release=${1:?release dir}
out=${2:-out}
cd "$(dirname "$0")/.."
"$release/howmodels" experiment --out "$out"
HOWMODELS_FOREIGN="$(cd "$release" && pwd)/libhowmodels.so" swipl prolog/demo.pl "$out/data" "$out"
echo
echo "Open $out/index.html for the figures."
