#!/usr/bin/env bash
# Parameter sweep from the shell: one `formbench run --set KEY=VALUE ...` per point of a grid, each
# into its own folder; then ROOT/sweep.csv (a column per key, a row per point, every method's total
# relative costs from the point's tables.csv) and one line per point on stdout with every method's
# ALL/TOTAL relative cost (the Table 2 "Total Sum": lower is better, 1 per true cost for the best
# method).
#
#   scripts/sweep.sh [-c CONFIG] [-k KEY VALUE...]... [-o ROOT] [-j JOBS] [-- formbench run args...]
#
#   -c CONFIG  experiment YAML                      (default configs/smoke.yaml)
#   -k KEY VALUE...
#              a config key path given to --set and its values (default
#              methods.FP-AW.planner.adam.iterations 25 50 100 200); several -k give the grid of
#              all their combinations (the first key varies slowest). A value belongs to the -k
#              before it, wherever the other options stand; values before any -k belong to the
#              default key when no -k is given. List elements by index or name:
#              'methods.FP-AW.planner.basis[obstacle].zeta_per_m2' (quote it: [...] is a shell pattern)
#   -o ROOT    parent of the per-point folders ROOT/KEY=VALUE (several keys:
#              ROOT/KEY1=VALUE1,KEY2=VALUE2) and of ROOT/sweep.csv (default results/sweep of the
#              checkout; of the working directory for an installed copy)
#   -j JOBS    worker threads of each run           (default: formbench's, all cores)
#   after --   more `formbench run` arguments, e.g. -- --set steps=100 --force
# sweep.csv: the keys' columns (named by the keys, values as given), then for every method M (in
# tables.csv's order) the column M/ALL (its ALL/TOTAL relative cost) and, for every true cost C of
# tables.csv, M/C (its C/TOTAL relative cost, summed over environments). docs/results.md.
# Examples
#   scripts/sweep.sh 10 50 100 -- --set steps=100
#   scripts/sweep.sh -k trials 2 4 8
#   scripts/sweep.sh -k 'methods.FP-AW.planner.basis[obstacle].zeta_per_m2' 5 10 25
#   scripts/sweep.sh -k methods.FP-AW.planner.adam.iterations 25 100 -k methods.FP-AW.adaptive_weights.forgetting 0.95 0.99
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
  echo "usage: scripts/sweep.sh [-c CONFIG] [-k KEY VALUE...]... [-o ROOT] [-j JOBS] [-- formbench run args...]" >&2
  [[ -n ${1:-} ]] && echo "sweep.sh: $1" >&2
  exit 2
}

config=$repo_root/configs/smoke.yaml
default_key=methods.FP-AW.planner.adam.iterations
root=$default_root
jobs=
# The grid: keys[k] has the values values[first[k]] ... values[first[k] + count[k] - 1].
keys=()
first=()
count=()
values=()
loose=()  # values before any -k
run_args=()
while (($#)); do
  case "$1" in
    -c|-k|-o|-j) (($# >= 2)) || usage "$1 needs a value" ;;&
    -c) config=$2; shift 2 ;;
    -k) keys+=("$2"); first+=("${#values[@]}"); count+=(0); shift 2 ;;
    -o) root=$2; shift 2 ;;
    -j) jobs=$2; shift 2 ;;
    -h|--help) usage ;;
    --) shift; run_args=("$@"); break ;;
    -*) usage "unknown option '$1'" ;;
    *)
      if ((${#keys[@]})); then
        values+=("$1"); count[-1]=$((count[-1] + 1))
      else
        loose+=("$1")
      fi
      shift ;;
  esac
done
if ((${#keys[@]} == 0)); then
  keys=("$default_key"); first=(0)
  if ((${#loose[@]})); then values=("${loose[@]}"); else values=(25 50 100 200); fi
  count=("${#values[@]}")
elif ((${#loose[@]})); then
  usage "values '${loose[*]}' come before the first -k: put them after the -k KEY they belong to"
fi
[[ -f $config ]] || usage "no config file '$config'"
for ((k = 0; k < ${#keys[@]}; k++)); do
  key=${keys[k]}
  [[ -n $key && $key != *=* && $key != */* ]] ||
    usage "KEY must be a key path like trials or methods.FP.planner.adam.iterations, got '$key'"
  ((count[k] > 0)) || usage "-k $key has no values"
  for ((j = k + 1; j < ${#keys[@]}; j++)); do
    [[ ${keys[j]} != "$key" ]] || usage "-k $key is given twice"
  done
  for ((v = first[k]; v < first[k] + count[k]; v++)); do
    [[ -n ${values[v]} && ${values[v]} != */* ]] ||
      usage "value '${values[v]}' of $key must be non-empty and without '/' (it names a folder)"
  done
done
[[ -z $jobs || $jobs =~ ^[1-9][0-9]*$ ]] || usage "-j needs a positive integer, got '$jobs'"

bin=${FORMBENCH_BIN:-}
if [[ -z $bin ]]; then
  bin=$(command -v formbench || echo "$default_bin")
fi
command -v "$bin" >/dev/null || usage "no formbench binary at '$bin': build it or set FORMBENCH_BIN"

# The grid points, the last key varying fastest: labels ("k1=v1,k2=v2", also the folder name) and
# the values of each point, one line of tab-separated values per point.
labels=()
points=()
total=1
for c in "${count[@]}"; do total=$((total * c)); done
for ((p = 0; p < total; p++)); do
  rest=$p label="" row=""
  for ((k = ${#keys[@]} - 1; k >= 0; k--)); do
    value=${values[first[k] + rest % count[k]]}
    rest=$((rest / count[k]))
    label="${keys[k]}=$value${label:+,$label}"
    row="$value${row:+$'\t'$row}"
  done
  labels+=("$label")
  points+=("$row")
done

for ((p = 0; p < total; p++)); do
  out=$root/${labels[p]}
  sets=()
  IFS=$'\t' read -r -a point <<<"${points[p]}"
  for ((k = 0; k < ${#keys[@]}; k++)); do sets+=(--set "${keys[k]}=${point[k]}"); done
  echo "sweep.sh: ${labels[p]} -> $out" >&2
  "$bin" run "$config" "${sets[@]}" --out "$out" --quiet ${jobs:+--jobs "$jobs"} "${run_args[@]}"
done

# sweep.csv: the columns come from the first point's tables.csv; every point must have the same.
csv_quote() {  # one CSV cell: quoted when it holds a comma, a quote or a space
  local cell=$1
  if [[ $cell == *[,\"\ ]* ]]; then cell=\"${cell//\"/\"\"}\"; fi
  printf '%s' "$cell"
}
totals() {  # "header<TAB>cells" of one tables.csv: M/ALL, M/C... per method, in the file's order
  awk -F, '
    NR > 1 && $2 == "TOTAL" {
      if (!($3 in seen)) { seen[$3] = 1; methods[++nm] = $3 }
      if ($1 != "ALL" && !($1 in cost_seen)) { cost_seen[$1] = 1; costs[++nc] = $1 }
      value[$3 "/" $1] = $6
    }
    END {
      if (nm == 0) { print "sweep.sh: no TOTAL rows in " FILENAME > "/dev/stderr"; exit 1 }
      for (m = 1; m <= nm; ++m) {
        names = names sep methods[m] "/ALL"; cells = cells sep value[methods[m] "/ALL"]; sep = ","
        for (c = 1; c <= nc; ++c) {
          names = names sep methods[m] "/" costs[c]; cells = cells sep value[methods[m] "/" costs[c]]
        }
      }
      print names "\t" cells
    }' "$1"
}
header=""
for key in "${keys[@]}"; do header+="$(csv_quote "$key"),"; done
rows=()
columns=""
for ((p = 0; p < total; p++)); do
  tables=$root/${labels[p]}/tables.csv
  [[ -f $tables ]] || { echo "sweep.sh: no $tables (did the run fail?)" >&2; exit 1; }
  line=$(totals "$tables")
  names=${line%%$'\t'*}
  if [[ -z $columns ]]; then
    columns=$names
  elif [[ $names != "$columns" ]]; then
    echo "sweep.sh: $tables has the totals $names, the first point has $columns: they cannot share sweep.csv" >&2
    exit 1
  fi
  row=""
  IFS=$'\t' read -r -a point <<<"${points[p]}"
  for value in "${point[@]}"; do row+="$(csv_quote "$value"),"; done
  rows+=("$row${line#*$'\t'}")
done
sweep_csv=$root/sweep.csv
{
  echo "$header$columns"
  printf '%s\n' "${rows[@]}"
} >"$sweep_csv.tmp.$$"
mv "$sweep_csv.tmp.$$" "$sweep_csv"
echo "sweep.sh: wrote $sweep_csv (${#rows[@]} point(s))" >&2

width=0
for label in "${labels[@]}"; do
  ((${#label} > width)) && width=${#label}
done
echo "ALL/TOTAL relative cost (sum over true costs and environments; lower is better) of $(basename "$config"):"
for label in "${labels[@]}"; do
  awk -F, -v label="$label" -v width="$width" '
    $1 == "ALL" && $2 == "TOTAL" { line = line sprintf("  %s=%.3f", $3, $6); ++n }
    END {
      if (n == 0) { print "sweep.sh: no ALL,TOTAL rows in " FILENAME > "/dev/stderr"; exit 1 }
      printf "%-*s%s\n", width, label, line
    }' "$root/$label/tables.csv"
done
