#!/usr/bin/env bash
# Installs what `make test` needs beyond the build (scripts/setup.sh): java and javac (the
# OWL API check), python3 with venv, and the Python venv of tests/owl_external with rdflib and
# owlready2 (HermiT, the OWL API jar), and the SPARQL servers of the shared knowledge base
# (scripts/sparql-servers.sh install: Oxigraph server in its venv, Virtuoso Open Source 7). Idempotent; quiet when all is there. What it cannot
# install (the KnowRob ontology in ../shared) is reported by the tests themselves: a failure in
# CI, a skip in the summary elsewhere.
#   scripts/setup-test.sh          everything
#   scripts/setup-test.sh --venv   only the venv (tests/owl_external/run.sh calls this)
# Environment: HOWMODELS_OWL_VENV, the venv (default $HOME/.cache/howmodels/owl-venv).
set -euo pipefail

venv="${HOWMODELS_OWL_VENV:-$HOME/.cache/howmodels/owl-venv}"

if [ "${1:-}" != "--venv" ]; then
  need=()
  command -v java >/dev/null 2>&1 && command -v javac >/dev/null 2>&1 || need+=(openjdk-17-jdk-headless)
  command -v python3 >/dev/null 2>&1 || need+=(python3)
  python3 -c 'import ensurepip, venv' >/dev/null 2>&1 || need+=(python3-venv)
  if [ ${#need[@]} -gt 0 ]; then
    echo "setup-test: installing ${need[*]}" >&2
    SUDO=""
    [ "$(id -u)" -eq 0 ] || SUDO="sudo"
    export DEBIAN_FRONTEND=noninteractive
    $SUDO apt-get update -qq
    $SUDO apt-get install -y -qq "${need[@]}" >/dev/null
  fi
  bash "$(dirname "$0")/sparql-servers.sh" install all
fi

if ! "$venv/bin/python" -c 'import rdflib, owlready2' >/dev/null 2>&1; then
  echo "setup-test: setting up $venv (pip install rdflib owlready2)" >&2
  python3 -m venv "$venv"
  "$venv/bin/pip" install --quiet rdflib owlready2
fi
