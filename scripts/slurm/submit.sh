#!/usr/bin/env bash
# Submit a formbench experiment to Slurm as a job array of N shards plus one merge job.
#
#   scripts/slurm/submit.sh CONFIG OUT N [formbench run args...]
#   e.g. scripts/slurm/submit.sh configs/paper.yaml results/paper 16 --set trials=20
#
# Array task K (0..N-1) runs shard K/N into OUT/shard-K (formbench-array.sbatch); the merge job
# (formbench-merge.sbatch) starts only when every task succeeded (--dependency=afterok) and writes
# OUT/tables.{csv,json,md}. It is cancelled, not left pending, when a task fails
# (--kill-on-invalid-dep=yes); resubmit that task with the sbatch line printed below, then the merge.
# Prints `array_job=ID` and `merge_job=ID` on stdout; everything else goes to stderr.
#
# Arguments
#   CONFIG  experiment YAML            OUT  output folder on a file system the nodes share
#   N       number of shards (array tasks); at most the number of runs is useful
#   extra arguments go to every `formbench run` (--set k=v, --force)
# Environment (all optional)
#   FORMBENCH_BIN          formbench binary (default: `formbench` on PATH, else build/apps/formbench/formbench
#                          of the checkout, or PREFIX/bin/formbench when installed in PREFIX/share/formbench)
#   FORMBENCH_CPUS         --cpus-per-task of each array task = its `formbench run --jobs` (default 4)
#   FORMBENCH_PARTITION    --partition of both jobs
#   FORMBENCH_TIME         --time limit of each array task (e.g. 02:00:00)
#   FORMBENCH_ARRAY_LIMIT  at most this many tasks at once (--array=0-(N-1)%LIMIT)
#   FORMBENCH_LOG_DIR      folder of the job logs (default OUT/logs)
#   FORMBENCH_SBATCH_ARGS  more sbatch options for both jobs, split on spaces (e.g. "--account=x --qos=y")
set -euo pipefail

script_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo_root="$(cd "$script_dir/../.." && pwd)"

usage() {
  echo "usage: scripts/slurm/submit.sh CONFIG OUT N [formbench run args...]" >&2
  echo "  (options through FORMBENCH_* variables: see the header of $script_dir/submit.sh)" >&2
  echo "submit.sh: $1" >&2
  exit 2
}

(($# >= 3)) || usage "expected CONFIG OUT N, got $# argument(s)"
config=$1 out=$2 shards=$3
shift 3
[[ -f $config ]] || usage "no config file '$config'"
[[ $shards =~ ^[1-9][0-9]*$ ]] || usage "N must be a positive integer, got '$shards'"
cpus=${FORMBENCH_CPUS:-4}
[[ $cpus =~ ^[1-9][0-9]*$ ]] || usage "FORMBENCH_CPUS must be a positive integer, got '$cpus'"
limit=${FORMBENCH_ARRAY_LIMIT:-}
[[ -z $limit || $limit =~ ^[1-9][0-9]*$ ]] || usage "FORMBENCH_ARRAY_LIMIT must be a positive integer, got '$limit'"
command -v sbatch >/dev/null || usage "sbatch not found: run this on a Slurm login node"

bin=${FORMBENCH_BIN:-}
if [[ -z $bin ]]; then
  if command -v formbench >/dev/null; then
    bin=$(command -v formbench)
  else
    bin=$repo_root/build/apps/formbench/formbench
    # An installed copy (PREFIX/share/formbench/scripts/slurm) has no build/: use PREFIX/bin.
    [[ -f $repo_root/CMakeLists.txt ]] || bin=$(cd "$repo_root/../.." && pwd)/bin/formbench
  fi
fi
[[ -x $bin ]] || bin=$(command -v "$bin" 2>/dev/null) || true
[[ -n $bin && -x $bin ]] || usage "no formbench binary: build it or set FORMBENCH_BIN"

# The jobs run elsewhere, maybe in another directory: hand them absolute paths.
config=$(realpath "$config")
bin=$(realpath "$bin")
mkdir -p "$out"
out=$(realpath "$out")
log_dir=${FORMBENCH_LOG_DIR:-$out/logs}
mkdir -p "$log_dir"
log_dir=$(realpath "$log_dir")

# Options of both jobs (sbatch_opts) and of each array task (task_opts).
# shellcheck disable=SC2054 # the comma belongs to --export=ALL,VAR=value
sbatch_opts=(--export=ALL,FORMBENCH_BIN="$bin")
[[ -n ${FORMBENCH_PARTITION:-} ]] && sbatch_opts+=(--partition="$FORMBENCH_PARTITION")
if [[ -n ${FORMBENCH_SBATCH_ARGS:-} ]]; then
  read -r -a extra_sbatch <<<"$FORMBENCH_SBATCH_ARGS"
  sbatch_opts+=("${extra_sbatch[@]}")
fi
task_opts=(--cpus-per-task="$cpus" --output="$log_dir/shard-%A_%a.out")
[[ -n ${FORMBENCH_TIME:-} ]] && task_opts+=(--time="$FORMBENCH_TIME")
array_cmd=("$script_dir/formbench-array.sbatch" "$config" "$out" "$shards" "$@")
merge_cmd=("$script_dir/formbench-merge.sbatch" "$out" "$shards")

# --parsable prints "jobid" or "jobid;cluster".
array_reply=$(sbatch --parsable "${sbatch_opts[@]}" --array="0-$((shards - 1))${limit:+%$limit}" \
  "${task_opts[@]}" "${array_cmd[@]}")
array_id=${array_reply%%;*}
[[ $array_id =~ ^[0-9]+$ ]] || { echo "submit.sh: sbatch gave no job id for the array: '$array_reply'" >&2; exit 1; }

merge_reply=$(sbatch --parsable "${sbatch_opts[@]}" --dependency="afterok:$array_id" --kill-on-invalid-dep=yes \
  --output="$log_dir/merge-%j.out" "${merge_cmd[@]}")
merge_id=${merge_reply%%;*}
[[ $merge_id =~ ^[0-9]+$ ]] || { echo "submit.sh: sbatch gave no job id for the merge: '$merge_reply'" >&2; exit 1; }

echo "array_job=$array_id"
echo "merge_job=$merge_id"
{
  echo "submit.sh: array job $array_id: $shards task(s) of $cpus CPU(s) -> $out/shard-K"
  echo "submit.sh: merge job $merge_id after afterok:$array_id -> $out/tables.csv; logs in $log_dir"
  echo "submit.sh: if tasks fail, fix the cause, then rerun them (finished runs are kept) and merge:"
  printf '  sbatch --array=K,...'; printf ' %q' "${sbatch_opts[@]}" "${task_opts[@]}" "${array_cmd[@]}"; echo
  printf '  sbatch --dependency=afterok:NEW_ID'; printf ' %q' "${sbatch_opts[@]}" --output="$log_dir/merge-%j.out" "${merge_cmd[@]}"; echo
} >&2
