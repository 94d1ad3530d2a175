#!/usr/bin/env bash
# End-to-end test of scripts/slurm on a real single-node Slurm cluster started here.
#
#   tests/slurm/slurm_test.sh FORMBENCH_BINARY SOURCE_DIR
#
# Installs slurm-wlm + munge when missing (needs root; fails otherwise), starts a private munged,
# slurmctld and slurmd on 127.0.0.1 with a throw-away slurm.conf (free ports, state under a temp
# dir, nothing in /etc touched), submits the smoke experiment as a 3-task array plus merge job
# through scripts/slurm/submit.sh, and asserts that
#   - every array task and the merge job COMPLETED with exit code 0,
#   - the runs really were split (each shard holds some but not all runs, together all of them),
#   - the merged tables.csv is byte-identical to an unsharded local `formbench run`,
#   - `formbench compare` of the two exits 0.
# Daemons and temp files are removed on every exit (FORMBENCH_KEEP_SLURM_TMP=1 keeps the files).
set -euo pipefail

if (($# != 2)); then
  echo "usage: tests/slurm/slurm_test.sh FORMBENCH_BINARY SOURCE_DIR" >&2
  exit 2
fi
bin=$(realpath "$1")
src=$(realpath "$2")
[[ -x $bin ]] || { echo "slurm_test: no formbench binary at $bin" >&2; exit 2; }
[[ -x $src/scripts/slurm/submit.sh ]] || { echo "slurm_test: $src has no scripts/slurm/submit.sh" >&2; exit 2; }

readonly shards=3
readonly wait_timeout_s=180
readonly config=$src/configs/smoke.yaml
readonly run_args=(--set steps=100)

log() { echo "slurm_test: $*"; }
fail() { echo "slurm_test: FAIL: $*" >&2; exit 1; }

# --- packages ---------------------------------------------------------------------------------
# The daemons live in /usr/sbin, which a normal user's PATH may lack.
export PATH=$PATH:/usr/sbin:/sbin
needed_commands=(munged mungekey slurmctld slurmd sbatch squeue sinfo scontrol scancel)
missing_commands() {
  local c
  for c in "${needed_commands[@]}"; do
    command -v "$c" >/dev/null || echo "$c"
  done
}
if [[ -n $(missing_commands) ]]; then
  if [[ $(id -u) -ne 0 ]]; then
    fail "Slurm/munge commands missing ($(missing_commands | tr '\n' ' ')) and not root;" \
         "install them with: sudo apt-get install slurm-wlm munge"
  fi
  log "installing slurm-wlm and munge"
  # Without systemd the packages' service start would only fail or start system daemons we do
  # not use: deny it for the install like Debian's container images do.
  own_policy=0
  if [[ ! -e /usr/sbin/policy-rc.d ]]; then
    printf '#!/bin/sh\nexit 101\n' >/usr/sbin/policy-rc.d
    chmod +x /usr/sbin/policy-rc.d
    own_policy=1
  fi
  export DEBIAN_FRONTEND=noninteractive
  install_rc=0
  { apt-get update -q && apt-get install -y -q --no-install-recommends slurm-wlm munge; } \
    >/tmp/formbench-slurm-apt.log 2>&1 || install_rc=$?
  ((own_policy)) && rm -f /usr/sbin/policy-rc.d
  if ((install_rc != 0)); then
    tail -n 20 /tmp/formbench-slurm-apt.log >&2
    fail "apt-get install slurm-wlm munge failed (full log: /tmp/formbench-slurm-apt.log)"
  fi
  rm -f /tmp/formbench-slurm-apt.log
  [[ -z $(missing_commands) ]] || fail "still missing after install: $(missing_commands | tr '\n' ' ')"
fi

# --- private cluster --------------------------------------------------------------------------
work=$(mktemp -d /tmp/formbench-slurm.XXXXXX)
daemon_pids=()
job_ids=()

dump_logs() {
  local f
  for f in "$work"/log/*.log "$work"/out/logs/*; do
    [[ -f $f ]] || continue
    echo "----- $f (last 15 lines)" >&2
    tail -n 15 "$f" >&2
  done
}

cleanup() {
  local rc=$?
  trap - EXIT INT TERM
  if ((rc != 0)); then
    dump_logs
  fi
  # Cancel our jobs first so slurmd takes their processes down before it stops itself.
  if ((${#job_ids[@]})) && [[ -n $(squeue -h -j "$(IFS=,; echo "${job_ids[*]}")" -o %i 2>/dev/null) ]]; then
    scancel "${job_ids[@]}" 2>/dev/null || true
    sleep 2
  fi
  local pid
  for ((i = ${#daemon_pids[@]} - 1; i >= 0; --i)); do
    pid=${daemon_pids[i]}
    kill "$pid" 2>/dev/null || true
    for _ in $(seq 50); do
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.1
    done
    kill -9 "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
  done
  if [[ ${FORMBENCH_KEEP_SLURM_TMP:-0} == 1 ]]; then
    echo "slurm_test: kept $work" >&2
  else
    rm -rf "$work"
  fi
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

mkdir -p "$work"/{munge,log,state,spool,out}
# munged wants its socket reachable by every user; the key itself stays 0600.
chmod 755 "$work" "$work/munge"

free_port() {
  python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}
ctld_port=$(free_port)
slurmd_port=$(free_port)
while [[ $slurmd_port == "$ctld_port" ]]; do slurmd_port=$(free_port); done

munge_socket=$work/munge/munge.socket
mungekey --create --keyfile="$work/munge/munge.key"
munged --foreground --force --socket="$munge_socket" --key-file="$work/munge/munge.key" \
  --pid-file="$work/munge/munged.pid" --seed-file="$work/munge/munged.seed" \
  --log-file="$work/log/munged.log" >"$work/log/munged.out" 2>&1 &
daemon_pids+=($!)

# The node as this machine reports it, renamed to localhost.
hardware=$(slurmd -C | head -n 1)
[[ $hardware == NodeName=* ]] || fail "slurmd -C printed '$hardware'"
hardware=${hardware#NodeName=* }
user=$(id -un)

export SLURM_CONF=$work/slurm.conf
cat >"$SLURM_CONF" <<EOF
ClusterName=formbench-test
SlurmctldHost=localhost
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$munge_socket
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
# Schedule batch jobs at once instead of up to 3 s later (the default): the test waits less.
SchedulerParameters=batch_sched_delay=0
MpiDefault=none
MailProg=/bin/true
ReturnToService=2
MinJobAge=600
NodeName=localhost NodeAddr=127.0.0.1 $hardware State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF

for _ in $(seq 50); do
  [[ -S $munge_socket ]] && break
  sleep 0.1
done
[[ -S $munge_socket ]] || fail "munged did not create $munge_socket"

slurmctld -D -f "$SLURM_CONF" >"$work/log/slurmctld.out" 2>&1 &
daemon_pids+=($!)
slurmd -D -f "$SLURM_CONF" -N localhost >"$work/log/slurmd.out" 2>&1 &
daemon_pids+=($!)

log "waiting for the node (slurmctld :$ctld_port, slurmd :$slurmd_port)"
state=
for _ in $(seq 120); do
  state=$(sinfo -h -n localhost -o %t 2>/dev/null || true)
  [[ $state == idle ]] && break
  for pid in "${daemon_pids[@]}"; do
    kill -0 "$pid" 2>/dev/null || fail "a daemon (pid $pid) exited during start-up"
  done
  sleep 0.5
done
[[ $state == idle ]] || fail "node not idle after 60 s (sinfo state '$state')"

# --- the experiment through Slurm ---------------------------------------------------------------
started=$SECONDS
submit_out=$(FORMBENCH_BIN=$bin FORMBENCH_CPUS=1 \
  "$src/scripts/slurm/submit.sh" "$config" "$work/out" "$shards" "${run_args[@]}")
array_id=$(sed -n 's/^array_job=\([0-9]\+\)$/\1/p' <<<"$submit_out")
merge_id=$(sed -n 's/^merge_job=\([0-9]\+\)$/\1/p' <<<"$submit_out")
[[ -n $array_id && -n $merge_id ]] || fail "submit.sh printed no job ids: '$submit_out'"
job_ids=("$array_id" "$merge_id")
log "array job $array_id, merge job $merge_id"

while [[ -n $(squeue -h -j "$array_id,$merge_id" -o %i 2>/dev/null) ]]; do
  ((SECONDS - started < wait_timeout_s)) || fail "jobs still queued after $wait_timeout_s s: $(squeue -j "$array_id,$merge_id")"
  sleep 0.5
done
log "jobs left the queue after $((SECONDS - started)) s"

# Every array task and the merge job must have COMPLETED with exit code 0:0.
job_states() {
  scontrol -o show job "$1" | awk '{ s = ""
    for (i = 1; i <= NF; ++i) if ($i ~ /^(JobId|ArrayTaskId|JobState|ExitCode)=/) s = s " " $i
    print substr(s, 2) }'
}
array_states=$(job_states "$array_id")
merge_state=$(job_states "$merge_id")
completed_tasks=$(grep -c 'JobState=COMPLETED .*ExitCode=0:0' <<<"$array_states" || true)
((completed_tasks == shards)) || fail "expected $shards completed array tasks, got $completed_tasks:"$'\n'"$array_states"
grep -q 'JobState=COMPLETED .*ExitCode=0:0' <<<"$merge_state" || fail "merge job did not complete: $merge_state"

# --- the same experiment without Slurm ------------------------------------------------------------
"$bin" run "$config" "${run_args[@]}" --out "$work/local" --quiet --jobs 1

total_runs=$(find "$work/local/runs" -name '*.json' | wc -l)
sum_runs=0
for ((k = 0; k < shards; ++k)); do
  n=$(find "$work/out/shard-$k/runs" -name '*.json' | wc -l)
  ((n > 0 && n < total_runs)) || fail "shard $k holds $n of $total_runs runs"
  sum_runs=$((sum_runs + n))
done
((sum_runs == total_runs)) || fail "the shards hold $sum_runs runs, the local run $total_runs"

cmp "$work/out/tables.csv" "$work/local/tables.csv" || fail "merged tables.csv differs from the local run"
"$bin" compare "$work/out" "$work/local" || fail "formbench compare reported drift (exit $?)"

log "PASS: $shards shards ($total_runs runs) through Slurm match the local run in $((SECONDS - started)) s"
