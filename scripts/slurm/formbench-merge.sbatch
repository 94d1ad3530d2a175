#!/usr/bin/env bash
# Join the N shard folders OUT/shard-0 .. OUT/shard-(N-1) written by formbench-array.sbatch
# into OUT (manifest.json, runs/, tables.{csv,json,md}).
#
#   sbatch --dependency=afterok:<array job id> formbench-merge.sbatch OUT N
#   (scripts/slurm/submit.sh does this.)
#
# `formbench merge` fails when a run is missing from every shard or when the shards come from
# different configs, so a merged OUT/tables.csv always covers the whole experiment.
#
# Arguments
#   OUT  output folder holding shard-0 .. shard-(N-1)
#   N    number of shards
# Environment
#   FORMBENCH_BIN  formbench binary (default: `formbench` on PATH)
#SBATCH --job-name=formbench-merge
#SBATCH --nodes=1
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
set -euo pipefail

usage() {
  echo "usage: sbatch [--dependency=afterok:<array id>] formbench-merge.sbatch OUT N" >&2
  echo "formbench-merge: $1" >&2
  exit 2
}

(($# == 2)) || usage "expected OUT N, got $# argument(s)"
out=$1 shards=$2
[[ $shards =~ ^[1-9][0-9]*$ ]] || usage "N must be a positive integer, got '$shards'"
bin=${FORMBENCH_BIN:-formbench}
command -v "$bin" >/dev/null || usage "formbench binary '$bin' not found: set FORMBENCH_BIN"

shard_dirs=()
for ((k = 0; k < shards; ++k)); do
  [[ -d $out/shard-$k ]] || usage "missing shard folder $out/shard-$k (did array task $k run?)"
  shard_dirs+=("$out/shard-$k")
done

echo "formbench-merge: joining $shards shard(s) into $out"
"$bin" merge "${shard_dirs[@]}" --out "$out"
echo "formbench-merge: wrote $out/tables.csv"
