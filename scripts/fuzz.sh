#!/usr/bin/env bash
# Build the loaders' libFuzzer target with clang + ASan + UBSan and fuzz it.
#   scripts/fuzz.sh [SECONDS] [-- libFuzzer args]     default 300 s
# Build dir: build-fuzz. Seeds: environments/, configs/ and tests/bad_inputs/ (each file prefixed
# with the byte that picks its loader, see tests/fuzz/loaders_fuzz.cpp). The growing corpus is
# kept in build-fuzz/corpus; crashes, leaks, timeouts and uncaught exceptions are written to
# build-fuzz/findings/ and make the script exit 1. Reproduce one with:
#   build-fuzz/tests/fuzz/loaders_fuzz build-fuzz/findings/crash-<sha1>
# Builds and fuzzing run under nice -n 10 (and the shared build lock) so other builds stay usable.
set -euo pipefail
cd "$(dirname "$0")/.."
root="$PWD"
seconds=300
if (($#)) && [[ $1 != -- ]]; then seconds="$1"; shift; fi
[[ ${1:-} == -- ]] && shift
[[ $seconds =~ ^[0-9]+$ ]] || { echo "usage: scripts/fuzz.sh [SECONDS] [-- libFuzzer args]" >&2; exit 2; }
command -v clang++ >/dev/null || { echo "fuzz.sh: clang++ not found (apt-get install clang)" >&2; exit 2; }

build="$root/build-fuzz"
if [[ ! -f $build/CMakeCache.txt ]]; then
  nice -n 10 cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
    -DFORMBENCH_FUZZ=ON -DFORMBENCH_SANITIZE=ON -DFORMBENCH_TESTS=OFF >/dev/null
fi
flock /tmp/formbench-build.lock nice -n 10 cmake --build "$build" --target loaders_fuzz -j2
fuzzer="$build/tests/fuzz/loaders_fuzz"

# Seed corpus: selector byte + file content.
seeds="$build/seeds"
rm -rf "$seeds"
mkdir -p "$seeds" "$build/corpus" "$build/findings"
add_seeds() {  # selector-byte-in-octal folder...
  local byte="$1"; shift
  local f
  for f in $(find "$@" -maxdepth 1 -name '*.yaml' -type f 2>/dev/null | sort); do
    { printf "\\$byte"; cat "$f"; } >"$seeds/$(basename "$(dirname "$f")")-$(basename "$f")"
  done
}
add_seeds 000 environments environments/tuning tests/bad_inputs/env
add_seeds 001 configs/methods tests/bad_inputs/method tests/cli/faults
add_seeds 002 configs tests/bad_inputs/experiment
# Overrides on configs/smoke.yaml, one --set a line.
printf '\003steps=50\nmethods.FS.controller.gain_per_s=2\ntrials=3\n' >"$seeds/overrides-1"
printf '\003methods.FP-AW.planner.adam.iterations=7\ntrue_costs=[protection]\n' >"$seeds/overrides-2"
echo "fuzz.sh: $(ls "$seeds" | wc -l) seeds, fuzzing for ${seconds} s"

# Each fuzzing process mirrors the repository in a private sandbox under this folder.
sandbox_parent=/dev/shm
[[ -d $sandbox_parent && -w $sandbox_parent ]] || sandbox_parent="${TMPDIR:-/tmp}"
FORMBENCH_FUZZ_SANDBOX="$(mktemp -d "$sandbox_parent/formbench-fuzz.XXXXXX")"
export FORMBENCH_FUZZ_SANDBOX
trap 'rm -rf "$FORMBENCH_FUZZ_SANDBOX"' EXIT
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
# Fork mode: a finding is written to findings/ and fuzzing goes on for the whole time, so one
# known bug does not hide the next.
findings_before=$(ls "$build/findings" | wc -l)
nice -n 10 "$fuzzer" "$build/corpus" "$seeds" -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 \
  -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 \
  -artifact_prefix="$build/findings/" "$@" || true
new_findings=$(( $(ls "$build/findings" | wc -l) - findings_before ))
if ((new_findings > 0)); then
  echo "fuzz.sh: FINDINGS: $new_findings new file(s) in $build/findings/ (newest first):" >&2
  ls -1t "$build/findings" | head -n "$new_findings" >&2
  exit 1
fi
echo "fuzz.sh: no finding in ${seconds} s; corpus: $(ls "$build/corpus" | wc -l) inputs in $build/corpus"
