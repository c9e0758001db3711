#!/usr/bin/env bash
# The system prerequisites of the build, checked the way the build itself looks for them, and
# installed with apt-get where they are missing.
#
#   scripts/setup.sh            check; install what is missing (apt-get, as root or with sudo)
#   scripts/setup.sh --check    check only: never installs; exits 1 naming what to install
#                               (the SWI-Prolog pack build uses this: a pack never runs apt-get)
#
# What the build needs, and how each is checked:
#   - a C toolchain (cc) for the crates that build C/C++ (qhull, RocksDB);
#   - cargo (Rust), which this script does not install (https://rustup.rs);
#   - SWI-Prolog for the `swipl` crate: the `swipl` binary, SWI-Prolog.h under its PLBASE and
#     libswipl.so in its PLLIBDIR (swipl-fli's build script reads these from
#     `swipl --dump-runtime-variables`), version < 9.3.11 (swipl-rs 0.3.16's C API);
#   - libclang for bindgen in swipl-fli's build script: clang-sys loads a shared library named
#     libclang.so, libclang-*.so, libclang.so.* or libclang-*.so.* (but not libclang-cpp, the C++
#     library: the machine image ships it and it is not libclang) that exports clang_createIndex,
#     from $LIBCLANG_PATH, `llvm-config --libdir`, /usr/lib/llvm-*/lib or the system library
#     directories; and the clang resource headers (stddef.h, stdarg.h) of the same LLVM version.
# Prints one line per thing it installed, and a summary line of what it found.
set -euo pipefail

mode=install
case "${1:-}" in
  "") ;;
  --check) mode=check ;;
  *) echo "usage: scripts/setup.sh [--check]" >&2; exit 2 ;;
esac

say() { echo "setup: $*" >&2; }

# Debian package names for a missing piece, by LLVM version for libclang.
llvm_version() {
  # The version apt would install for libclang (libclang-dev's dependency), else 14.
  local v
  v=$(apt-cache depends libclang-dev 2>/dev/null | sed -n 's/.*Depends: libclang-\([0-9]*\)-dev.*/\1/p' | head -n1)
  if [ -n "$v" ] && apt-cache show "libclang1-$v" >/dev/null 2>&1; then echo "$v"; else echo 14; fi
}

# Prints the path of a libclang that clang-sys would accept, or nothing.
find_libclang() {
  local dirs=() d f
  if [ -n "${LIBCLANG_PATH:-}" ]; then
    dirs=("$LIBCLANG_PATH")           # clang-sys then searches only there
  else
    command -v llvm-config >/dev/null 2>&1 && dirs+=("$(llvm-config --libdir 2>/dev/null)")
    for d in /usr/lib/llvm-*/lib /usr/local/llvm*/lib; do [ -d "$d" ] && dirs+=("$d"); done
    dirs+=(/usr/lib/x86_64-linux-gnu /usr/lib/aarch64-linux-gnu /usr/lib64 /usr/lib /usr/local/lib)
  fi
  for d in "${dirs[@]}"; do
    [ -d "$d" ] || continue
    for f in "$d"/libclang.so "$d"/libclang-*.so "$d"/libclang.so.* "$d"/libclang-*.so.*; do
      [ -e "$f" ] || continue
      case "$(basename "$f")" in libclang-cpp*) continue ;; esac
      if grep -qa clang_createIndex "$f" 2>/dev/null; then echo "$f"; return 0; fi
    done
  done
  return 0
}

# The clang resource headers bindgen needs, for the LLVM version of a libclang path.
find_clang_headers() {
  local lib=$1 v h
  v=$(echo "$lib" | sed -n 's|.*/llvm-\([0-9]*\)/.*|\1|p')
  [ -n "$v" ] || v=$(basename "$lib" | sed -n 's/^libclang-\([0-9]*\)\..*/\1/p')
  for h in /usr/lib/llvm-"${v:-*}"/lib/clang/*/include/stddef.h /usr/lib/clang/*/include/stddef.h; do
    if [ -e "$h" ] && [ -e "$(dirname "$h")/stdarg.h" ]; then echo "$(dirname "$h")"; return 0; fi
  done
  return 0
}

swipl_var() { swipl --dump-runtime-variables 2>/dev/null | sed -n "s/^$1=\"\\(.*\\)\";\$/\\1/p"; }

# The SWI-Prolog pieces swipl-fli needs; prints what is missing (empty when complete).
swipl_missing() {
  if ! command -v swipl >/dev/null 2>&1; then echo "the swipl binary"; return 0; fi
  local base libdir libswipl d found=""
  base=$(swipl_var PLBASE); libdir=$(swipl_var PLLIBDIR); libswipl=$(swipl_var PLLIBSWIPL)
  [ -e "$base/include/SWI-Prolog.h" ] || echo "SWI-Prolog.h (looked in $base/include)"
  # The linker's -lswipl needs the unversioned libswipl.so: in PLLIBDIR (swipl-fli's search
  # path), next to PLLIBSWIPL, or in a system library directory.
  for d in "$libdir" "$(dirname "${libswipl:-/nonexistent/x}")" /usr/lib/x86_64-linux-gnu /usr/lib/aarch64-linux-gnu /usr/lib64 /usr/lib /usr/local/lib; do
    [ -e "$d/libswipl.so" ] && { found=$d; break; }
  done
  [ -n "$found" ] || echo "libswipl.so (looked in $libdir and the system library directories)"
}

need=()    # Debian packages to install
why=()     # what each is for
check_all() {
  need=(); why=()
  if ! command -v cc >/dev/null 2>&1; then need+=(build-essential); why+=("no C compiler (cc)"); fi
  local m
  m=$(swipl_missing)
  if [ -n "$m" ]; then need+=(swi-prolog-nox); why+=("SWI-Prolog: missing $(echo "$m" | paste -sd, -)"); fi
  local lib v
  lib=$(find_libclang)
  if [ -z "$lib" ]; then
    v=$(llvm_version)
    need+=("libclang1-$v"); why+=("no libclang shared library that clang-sys accepts (libclang-cpp is not one)")
    [ -n "$(find_clang_headers "/usr/lib/llvm-$v/lib/libclang.so.1")" ] ||
      { need+=("libclang-common-$v-dev"); why+=("no clang resource headers (stddef.h) for LLVM $v"); }
  elif [ -z "$(find_clang_headers "$lib")" ]; then
    v=$(echo "$lib" | sed -n 's|.*/llvm-\([0-9]*\)/.*|\1|p')
    [ -n "$v" ] || v=$(llvm_version)
    need+=("libclang-common-$v-dev"); why+=("no clang resource headers (stddef.h) for $lib")
  fi
  return 0
}

check_all
if [ ${#need[@]} -gt 0 ]; then
  for i in "${!need[@]}"; do say "missing: ${why[$i]} -> Debian package ${need[$i]}"; done
  if [ $mode = check ]; then
    say "install them first, e.g.: sudo apt-get install -y ${need[*]}"
    exit 1
  fi
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null 2>&1 || { say "not root and no sudo: run as root: apt-get install -y ${need[*]}"; exit 1; }
    SUDO="sudo"
  fi
  command -v apt-get >/dev/null 2>&1 || { say "no apt-get here: install the equivalents of ${need[*]} and rerun"; exit 1; }
  export DEBIAN_FRONTEND=noninteractive
  # A fresh machine often runs another apt-get (unattended upgrades, a second set-up): wait up to
  # 10 minutes for dpkg's lock rather than fail at once (as every apt-get of the scripts does).
  say "installing ${need[*]} (apt-get)"
  $SUDO apt-get -o DPkg::Lock::Timeout=600 update -qq
  $SUDO apt-get -o DPkg::Lock::Timeout=600 install -y -qq "${need[@]}" >/dev/null
  for p in "${need[@]}"; do say "installed $p"; done
  check_all
  if [ ${#need[@]} -gt 0 ]; then
    for i in "${!need[@]}"; do say "still missing after the install: ${why[$i]}"; done
    exit 1
  fi
fi

command -v cargo >/dev/null 2>&1 || { say "cargo is not on the PATH: install Rust (https://rustup.rs), then rerun"; exit 1; }

ver=$(swipl_var PLVERSION)
if [ -n "$ver" ] && [ "$ver" -ge 90311 ]; then
  say "SWI-Prolog $ver is too new for the swipl crate 0.3.16 (needs < 9.3.11); install Debian's swi-prolog-nox 9.0.x"
  exit 1
fi
lib=$(find_libclang)
say "ok: SWI-Prolog $ver ($(swipl_var PLBASE)), libclang $lib, clang headers $(find_clang_headers "$lib")"
