#!/usr/bin/env bash
# Installs what `make test` needs beyond the build (scripts/setup.sh): java and javac (the
# OWL API check), python3 with venv, and the Python venv of tests/owl_external with rdflib and
# owlready2 (HermiT, the OWL API jar), and the SPARQL servers of the shared knowledge base
# (scripts/sparql-servers.sh install: Oxigraph server in its venv, Virtuoso Open Source 7), and
# the browser of the report's test (tests/browser): Debian's chromium and a venv with Playwright
# for Python, which drives that chromium (Playwright's own browser download is never used),
# the peers' venv (bench/peers/venv.sh: scikit-learn & co., for the real-data comparison
# of crates/cli/tests/mocap_experiment.rs), and KnowRob 2 (prolog/tests/test_knowrob2.pl):
# ../shared/clients/knowrob2/build.sh installs its Debian packages and builds knowrob-terminal,
# 15-20 minutes on 2 cores the first time, cached in $HOME/.cache/knowrob2 ($KNOWROB2_HOME).
# Idempotent; quiet when all is there. What it cannot
# install (the KnowRob ontology in ../shared) is reported by the tests themselves: a failure in
# CI, a skip in the summary elsewhere.
#   scripts/setup-test.sh            everything
#   scripts/setup-test.sh --venv     only the OWL venv (tests/owl_external/run.sh calls this)
#   scripts/setup-test.sh --browser  only chromium and the browser venv
#   scripts/setup-test.sh --knowrob2 only KnowRob 2 (its packages and its build)
#   scripts/setup-test.sh --no-knowrob2-build
#                                    everything but the KnowRob 2 build (its packages included;
#                                    scripts/test.sh builds it in the background meanwhile)
# Environment: HOWMODELS_OWL_VENV, the OWL venv (default $HOME/.cache/howmodels/owl-venv);
# HOWMODELS_BROWSER_VENV, the browser venv (default $HOME/.cache/howmodels/browser-venv).
set -euo pipefail

venv="${HOWMODELS_OWL_VENV:-$HOME/.cache/howmodels/owl-venv}"
browser_venv="${HOWMODELS_BROWSER_VENV:-$HOME/.cache/howmodels/browser-venv}"

apt_install() {
  echo "setup-test: installing $*" >&2
  local sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $sudo apt-get -o DPkg::Lock::Timeout=600 update -qq
  $sudo apt-get -o DPkg::Lock::Timeout=600 install -y -qq "$@" >/dev/null
}

# Debian's chromium (the report's browser test drives /usr/bin/chromium) and Playwright for
# Python in its own venv, outside the clone.
browser() {
  local need=()
  command -v chromium >/dev/null 2>&1 || need+=(chromium)
  command -v python3 >/dev/null 2>&1 || need+=(python3)
  python3 -c 'import ensurepip, venv' >/dev/null 2>&1 || need+=(python3-venv)
  [ ${#need[@]} -eq 0 ] || apt_install "${need[@]}"
  if ! "$browser_venv/bin/python" -c 'import playwright.sync_api' >/dev/null 2>&1; then
    echo "setup-test: setting up $browser_venv (pip install playwright)" >&2
    python3 -m venv "$browser_venv"
    "$browser_venv/bin/pip" install --quiet "playwright>=1.40"
  fi
}

# KnowRob 2 through the script beside its sources; without ../shared the tests report it.
knowrob2() {
  local script
  script="$(cd "$(dirname "$0")/.." && pwd)/../shared/clients/knowrob2/build.sh"
  if [ ! -f "$script" ]; then
    echo "setup-test: no $script: the KnowRob 2 tests report it missing" >&2
    return 0
  fi
  bash "$script" "$@" > /dev/null
}

if [ "${1:-}" = "--browser" ]; then
  browser
  exit 0
fi
if [ "${1:-}" = "--knowrob2" ]; then
  knowrob2
  exit 0
fi

if [ "${1:-}" != "--venv" ]; then
  need=()
  command -v java >/dev/null 2>&1 && command -v javac >/dev/null 2>&1 || need+=(openjdk-17-jdk-headless)
  command -v python3 >/dev/null 2>&1 || need+=(python3)
  python3 -c 'import ensurepip, venv' >/dev/null 2>&1 || need+=(python3-venv)
  [ ${#need[@]} -eq 0 ] || apt_install "${need[@]}"
  bash "$(dirname "$0")/sparql-servers.sh" install all
  browser
  bash "$(dirname "$0")/../bench/peers/venv.sh" >/dev/null
  if [ "${1:-}" = "--no-knowrob2-build" ]; then knowrob2 --deps-only; else knowrob2; fi
fi

if ! "$venv/bin/python" -c 'import rdflib, owlready2' >/dev/null 2>&1; then
  echo "setup-test: setting up $venv (pip install rdflib owlready2)" >&2
  python3 -m venv "$venv"
  "$venv/bin/pip" install --quiet rdflib owlready2
fi
