#!/usr/bin/env bash
# One Slurm array task = one shard of a formbench experiment.
#
#   sbatch --array=0-$((N-1)) --cpus-per-task=C formbench-array.sbatch CONFIG OUT N [formbench run args...]
#   (scripts/slurm/submit.sh does this and queues the merge job after it.)
#
# Task K runs `formbench run CONFIG --shard K/N --out OUT/shard-K --jobs $SLURM_CPUS_PER_TASK`
# (runs K, K+N, K+2N, ...). Extra arguments (e.g. --set steps=100, --force) go to `formbench run`.
# A resubmitted task skips the runs its shard folder already holds, so re-running failed shards
# (sbatch --array=3,7 ...) is cheap.
#
# Arguments
#   CONFIG  experiment YAML; use an absolute path or one relative to the submit directory
#   OUT     output folder (shared file system); the shards go to OUT/shard-K
#   N       number of shards; every task id must be in 0..N-1
# Environment
#   FORMBENCH_BIN         formbench binary (default: `formbench` on PATH)
#   SLURM_ARRAY_TASK_ID   set by Slurm: the shard index K
#   SLURM_CPUS_PER_TASK   set by Slurm from --cpus-per-task: worker threads (default 1)
#SBATCH --job-name=formbench-shard
#SBATCH --nodes=1
#SBATCH --ntasks=1
set -euo pipefail

usage() {
  echo "usage: sbatch --array=0-<N-1> [--cpus-per-task=C] formbench-array.sbatch CONFIG OUT N [formbench run args...]" >&2
  echo "formbench-array: $1" >&2
  exit 2
}

(($# >= 3)) || usage "expected CONFIG OUT N, got $# argument(s)"
config=$1 out=$2 shards=$3
shift 3
[[ $shards =~ ^[1-9][0-9]*$ ]] || usage "N must be a positive integer, got '$shards'"
[[ -n ${SLURM_ARRAY_TASK_ID:-} ]] || usage "SLURM_ARRAY_TASK_ID is unset: submit with sbatch --array=0-$((shards - 1))"
task=$SLURM_ARRAY_TASK_ID
((task < shards)) || usage "array task $task is outside the $shards shard(s) 0..$((shards - 1))"
[[ -f $config ]] || usage "no config file '$config' (working directory $(pwd))"

bin=${FORMBENCH_BIN:-formbench}
command -v "$bin" >/dev/null || usage "formbench binary '$bin' not found: set FORMBENCH_BIN"
jobs=${SLURM_CPUS_PER_TASK:-1}

echo "formbench-array: shard $task/$shards of $config on $(hostname) with $jobs thread(s) -> $out/shard-$task"
exec "$bin" run "$config" --shard "$task/$shards" --out "$out/shard-$task" --jobs "$jobs" --quiet "$@"
