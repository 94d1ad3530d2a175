#!/usr/bin/env bash
# The regression check users asked for: run configs/smoke.yaml and compare its tables with the
# committed baseline (tests/baselines/smoke/tables.csv). Also proves compare fails on real drift.
set -euo pipefail
bin=$1
src=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$bin" run "$src/configs/smoke.yaml" --jobs 2 --quiet --out "$out/smoke"
"$bin" compare "$out/smoke" "$src/tests/baselines/smoke" --tolerance 0.05
# A moved cell must make compare exit 1.
"$bin" run "$src/configs/smoke.yaml" --jobs 2 --quiet --out "$out/drift" \
  --set methods.FS.box.half_length_m=0.4 --set methods.FS.box.half_width_m=0.4
if "$bin" compare "$out/drift" "$src/tests/baselines/smoke" --tolerance 0.05 >/dev/null; then
  echo "compare did not report the drift of a changed box size" >&2
  exit 1
fi
echo "smoke regression: ok"
