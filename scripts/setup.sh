#!/usr/bin/env bash
# Installs what a fresh machine lacks to build and test howmodels: SWI-Prolog (headers and
# libswipl for the `swipl` crate) and libclang (its bindgen step). Idempotent; quiet when all
# is there. Fails with a clear message on an SWI-Prolog the `swipl` crate cannot build against.
set -euo pipefail

need=()
command -v swipl >/dev/null 2>&1 || need+=(swi-prolog-nox)
ls /usr/lib/llvm-14/lib/libclang*.so* >/dev/null 2>&1 || ls /usr/lib/x86_64-linux-gnu/libclang*.so* >/dev/null 2>&1 || need+=(libclang1-14)
ls /usr/lib/llvm-14/lib/clang/*/include/stdarg.h >/dev/null 2>&1 || need+=(libclang-common-14-dev)
command -v cc >/dev/null 2>&1 || need+=(build-essential)

if [ ${#need[@]} -gt 0 ]; then
  echo "setup: installing ${need[*]}" >&2
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq "${need[@]}" >/dev/null
fi

# swipl-rs 0.3.16 does not compile against SWI-Prolog >= 9.3.11 (its C API changed int -> bool).
ver=$(swipl --dump-runtime-variables 2>/dev/null | sed -n 's/^PLVERSION="\([0-9]*\)";$/\1/p')
if [ -n "$ver" ] && [ "$ver" -ge 90311 ]; then
  echo "setup: SWI-Prolog $ver is too new for the swipl crate 0.3.16 (needs < 9.3.11); install Debian's swi-prolog-nox 9.0.x" >&2
  exit 1
fi
