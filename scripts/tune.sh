#!/usr/bin/env bash
# The documented procedure that chose the defaults of configs/methods/fp-aw.yaml and fp.yaml
# (docs/reproduction.md, "How the defaults were chosen"): a small sweep on the tuning
# environments (environments/tuning/, never reported), scored by ALL/TOTAL relative cost.
#   scripts/tune.sh [OUT_ROOT]      (default results/tuning-sweep)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-results/tuning-sweep}
bin=${FORMBENCH_BIN:-build/apps/formbench/formbench}
basis() {  # basis list with one zeta for the three exponential terms
  echo "[{name: proximity}, {name: protection}, {name: obstacle, zeta_per_m2: $1}, {name: agent_avoidance, zeta_per_m2: $1}, {name: payload_avoidance, zeta_per_m2: $1}]"
}
for fit in simplex scaled affine; do
  for zeta in 10 25; do
    dir="$out/fit=$fit,zeta=$zeta"
    "$bin" run configs/tuning.yaml --quiet --out "$dir" \
      --set "methods.FP-AW.adaptive_weights.fit=$fit" \
      --set "methods.FP-AW.planner.basis=$(basis $zeta)" \
      --set "methods.FP.planner.basis=$(basis $zeta)" || true
    printf '%-28s' "fit=$fit zeta=$zeta"
    awk -F, '$1=="ALL" {printf "  %s=%.3f", $3, $6} END {print ""}' "$dir/tables.csv"
  done
done
