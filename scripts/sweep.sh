#!/usr/bin/env bash
# Parameter sweep from the shell: one `formbench run --set KEY=VALUE` per value, each into its own
# folder, then one line per value with every method's ALL/TOTAL relative cost from tables.csv
# (the Table 2 "Total Sum": lower is better, 1 per true cost for the best method).
#
#   scripts/sweep.sh [-c CONFIG] [-k KEY] [-o ROOT] [-j JOBS] [VALUE...] [-- formbench run args...]
#
#   -c CONFIG  experiment YAML                      (default configs/smoke.yaml)
#   -k KEY     config key path given to --set       (default methods.FP-AW.planner.adam.iterations);
#              list elements by index or name: 'methods.FP-AW.planner.basis[obstacle].zeta_per_m2'
#              (quote it: [...] is a shell pattern)
#   -o ROOT    parent of the per-value folders ROOT/KEY=VALUE (default results/sweep of the
#              checkout; of the working directory for an installed copy)
#   -j JOBS    worker threads of each run           (default: formbench's, all cores)
#   VALUE...   values of KEY                        (default 25 50 100 200)
#   after --   more `formbench run` arguments, e.g. -- --set steps=100 --force
# Examples
#   scripts/sweep.sh 10 50 100 -- --set steps=100
#   scripts/sweep.sh -k trials 2 4 8
#   scripts/sweep.sh -k 'methods.FP-AW.planner.basis[obstacle].zeta_per_m2' 5 10 25
# Environment: FORMBENCH_BIN, the formbench binary (default: `formbench` on PATH, else
# build/apps/formbench/formbench of the checkout, or PREFIX/bin/formbench for a copy installed in
# PREFIX/share/formbench/scripts). A rerun reuses finished runs of the same config.
set -euo pipefail

repo_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [[ -f $repo_root/CMakeLists.txt ]]; then
  default_bin=$repo_root/build/apps/formbench/formbench
  default_root=$repo_root/results/sweep
else  # installed: repo_root is PREFIX/share/formbench, read-only for most users
  default_bin=$(cd "$repo_root/../.." && pwd)/bin/formbench
  default_root=results/sweep
fi

usage() {
  echo "usage: scripts/sweep.sh [-c CONFIG] [-k KEY] [-o ROOT] [-j JOBS] [VALUE...] [-- formbench run args...]" >&2
  [[ -n ${1:-} ]] && echo "sweep.sh: $1" >&2
  exit 2
}

config=$repo_root/configs/smoke.yaml
key=methods.FP-AW.planner.adam.iterations
root=$default_root
jobs=
values=()
run_args=()
while (($#)); do
  case "$1" in
    -c|-k|-o|-j) (($# >= 2)) || usage "$1 needs a value" ;;&
    -c) config=$2; shift 2 ;;
    -k) key=$2; shift 2 ;;
    -o) root=$2; shift 2 ;;
    -j) jobs=$2; shift 2 ;;
    -h|--help) usage ;;
    --) shift; run_args=("$@"); break ;;
    -*) usage "unknown option '$1'" ;;
    *) values+=("$1"); shift ;;
  esac
done
((${#values[@]})) || values=(25 50 100 200)
[[ -f $config ]] || usage "no config file '$config'"
[[ -n $key && $key != *=* ]] || usage "KEY must be a key path like trials or methods.FP.planner.adam.iterations"
[[ -z $jobs || $jobs =~ ^[1-9][0-9]*$ ]] || usage "-j needs a positive integer, got '$jobs'"

bin=${FORMBENCH_BIN:-}
if [[ -z $bin ]]; then
  bin=$(command -v formbench || echo "$default_bin")
fi
command -v "$bin" >/dev/null || usage "no formbench binary at '$bin': build it or set FORMBENCH_BIN"

for value in "${values[@]}"; do
  out=$root/$key=$value
  echo "sweep.sh: $key=$value -> $out" >&2
  "$bin" run "$config" --set "$key=$value" --out "$out" --quiet ${jobs:+--jobs "$jobs"} "${run_args[@]}"
done

width=0
for value in "${values[@]}"; do
  label="$key=$value"
  ((${#label} > width)) && width=${#label}
done
echo "ALL/TOTAL relative cost (sum over true costs and environments; lower is better) of $(basename "$config"):"
for value in "${values[@]}"; do
  awk -F, -v label="$key=$value" -v width="$width" '
    $1 == "ALL" && $2 == "TOTAL" { line = line sprintf("  %s=%.3f", $3, $6); ++n }
    END {
      if (n == 0) { print "sweep.sh: no ALL,TOTAL rows in " FILENAME > "/dev/stderr"; exit 1 }
      printf "%-*s%s\n", width, label, line
    }' "$root/$key=$value/tables.csv"
done
