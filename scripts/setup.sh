#!/usr/bin/env bash
# Shared set-up for ./scripts/test and ./scripts/reproduce: install missing Debian packages
# (when root), configure and build. Idempotent: a second run does almost nothing.
# Usage: source scripts/setup.sh [--sanitize]; sets FORMBENCH_BUILD_DIR.
set -euo pipefail
FORMBENCH_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
FORMBENCH_SANITIZE=OFF
for arg in "$@"; do
  case "$arg" in
    --sanitize) FORMBENCH_SANITIZE=ON ;;
  esac
done

# libxml2-utils: xmllint checks the JUnit reports (tests/ci); help2man writes the man page at
# build time; lintian and python3-debian check the Debian package (tests/install); libfiu-dev and
# fiu-utils fail system calls for the I/O fault test (tests/cli); chromium-headless-shell loads
# the HTML report in the browser test (tests/report).
packages=(build-essential cmake pkg-config libeigen3-dev coinor-libipopt-dev libyaml-cpp-dev
          nlohmann-json3-dev libcli11-dev catch2 python3 python3-matplotlib python3-numpy
          python3-yaml libxml2-utils help2man lintian python3-debian libfiu-dev fiu-utils
          chromium-headless-shell)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  if [[ $(id -u) -eq 0 ]]; then
    echo "formbench setup: installing ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -q >/dev/null || true
    apt-get install -y -q --no-install-recommends "${missing[@]}" >/dev/null
  else
    echo "formbench setup: missing Debian packages: ${missing[*]}" >&2
    echo "  run as root, or: sudo apt-get install ${missing[*]}" >&2
    exit 1
  fi
fi

if [[ $FORMBENCH_SANITIZE == ON ]]; then
  FORMBENCH_BUILD_DIR="$FORMBENCH_ROOT/build-sanitize"
else
  FORMBENCH_BUILD_DIR="$FORMBENCH_ROOT/build"
fi
jobs=$(nproc 2>/dev/null || echo 2)
# What makes a cold build fast (cmake/BuildSpeed.cmake; a build configured by hand keeps -g and
# one object per file): line tables only (-g1), which keep file:line in backtraces and sanitizer
# reports; a unity build; and Ninja when it is installed (it compiles the objects of a target
# while the libraries it links are still being built, which Make does not).
if [[ ! -f "$FORMBENCH_BUILD_DIR/CMakeCache.txt" ]]; then
  generator=()
  command -v ninja >/dev/null && generator=(-G Ninja)
  cmake -S "$FORMBENCH_ROOT" -B "$FORMBENCH_BUILD_DIR" "${generator[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
        -DFORMBENCH_DEBUG_INFO=lines -DFORMBENCH_UNITY=ON -DFORMBENCH_SANITIZE="$FORMBENCH_SANITIZE" >/dev/null
fi
cmake --build "$FORMBENCH_BUILD_DIR" -j "$jobs"
export FORMBENCH_BUILD_DIR
FORMBENCH_BIN="$FORMBENCH_BUILD_DIR/apps/formbench/formbench"
export FORMBENCH_BIN
