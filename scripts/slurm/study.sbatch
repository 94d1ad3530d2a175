#!/usr/bin/env bash
# One Slurm array task = one shard of the factorial study's runs (scripts/study.py --shard).
#
#   sbatch --array=0-$((N-1)) --cpus-per-task=C scripts/slurm/study.sbatch N [scripts/study args...]
#   then, once every task has succeeded, on any node or the login node:
#   scripts/study [same args]     (reads every run from the shared cache and writes the verdicts)
#
# Task K runs shard K/N of every cell of the plan into OUT/cache (and OUT/shards/K-of-N/, which is
# never reported). Extra arguments (--plan FILE, --out DIR) go to scripts/study; OUT, the default
# results/study, must be on a file system the nodes share. The final unsharded call gives the
# same claims.json byte for byte as one machine (tests/scripts/study_test.py).
# Environment: FORMBENCH_BIN (default build/apps/formbench/formbench of this checkout),
# SLURM_ARRAY_TASK_ID and SLURM_CPUS_PER_TASK (set by Slurm).
#SBATCH --job-name=formbench-study
#SBATCH --nodes=1
#SBATCH --ntasks=1
set -euo pipefail

usage() {
  echo "usage: sbatch --array=0-<N-1> [--cpus-per-task=C] study.sbatch N [scripts/study args...]" >&2
  echo "study.sbatch: $1" >&2
  exit 2
}
(($# >= 1)) || usage "expected N"
shards=$1
shift
[[ $shards =~ ^[1-9][0-9]*$ ]] || usage "N must be a positive integer, got '$shards'"
[[ -n ${SLURM_ARRAY_TASK_ID:-} ]] || usage "SLURM_ARRAY_TASK_ID is unset: submit with sbatch --array=0-$((shards - 1))"
task=$SLURM_ARRAY_TASK_ID
((task < shards)) || usage "array task $task is outside the $shards shard(s) 0..$((shards - 1))"
# sbatch runs a copy of this script from the spool: find the checkout from the submit directory.
root=${FORMBENCH_ROOT:-$(pwd)}
[[ -f $root/scripts/study.py ]] || usage "no scripts/study.py under '$root': submit from the checkout or set FORMBENCH_ROOT"
echo "study.sbatch: shard $task/$shards on $(hostname) with ${SLURM_CPUS_PER_TASK:-1} thread(s)"
exec python3 "$root/scripts/study.py" --shard "$task/$shards" --jobs "${SLURM_CPUS_PER_TASK:-1}" "$@"
