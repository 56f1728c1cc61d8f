#!/usr/bin/env bash
# A sharded sweep on a real Slurm (issue 17): a one-node cluster on this machine (munged,
# slurmctld, slurmd on localhost, from Debian's slurm-wlm and munge, installed if missing),
# the job array of tools/cluster/sweep.sbatch, pilsim merge, and the merged files compared
# with one unsharded sweep, byte for byte; the daemons it started are stopped again.
# When a daemon cannot start here, the same shards run under GNU parallel instead, and the
# test says why. Usage: slurm_test.sh PILSIM (from the source folder)
set -u
pilsim=$(realpath "$1")
tmp=$(mktemp -d)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
  sleep 0.5
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null; done
  rm -rf "$tmp"
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; exit 1; }

# the grid: a few methods and rates, three shards
args=(--methods pil2,reactive,irl1 --rates 0.6,1.0 --reps 4 --seed 5)
"$pilsim" sweep "${args[@]}" --jobs 1 --out "$tmp/whole" -q || fail "the unsharded sweep"

compare() {  # compare MERGED: the merged files equal the unsharded ones
  for f in results.csv summary.json comparison.md learning.csv figure4.png learning.png; do
    cmp "$tmp/whole/$f" "$1/$f" || fail "$f differs from the unsharded sweep"
  done
}

install_slurm() {
  command -v slurmctld >/dev/null && command -v munged >/dev/null && return 0
  [ "$(id -u)" -eq 0 ] && command -v apt-get >/dev/null || return 1
  DEBIAN_FRONTEND=noninteractive apt-get install -y -q slurm-wlm munge > "$tmp/apt.log" 2>&1
}

why=""
start_slurm() {
  install_slurm || { why="slurm-wlm and munge are not installed and cannot be (not root)"; return 1; }
  local host
  host=$(hostname -s)
  mkdir -p "$tmp/slurm/state" "$tmp/slurm/spool" "$tmp/munge"
  # munge: a key of its own, its socket in the test's folder
  dd if=/dev/urandom of="$tmp/munge/munge.key" bs=1024 count=1 2>/dev/null
  chmod 400 "$tmp/munge/munge.key"
  local sock="$tmp/munge/munge.socket"
  munged --key-file="$tmp/munge/munge.key" --socket="$sock" --pid-file="$tmp/munge/munged.pid" \
    --log-file="$tmp/munge/munged.log" --seed-file="$tmp/munge/seed" --force \
    > "$tmp/munge/out" 2>&1 || { why="munged would not start: $(tail -2 "$tmp/munge/out" "$tmp/munge/munged.log" 2>/dev/null | tr '\n' ' ')"; return 1; }
  pids+=("$(cat "$tmp/munge/munged.pid")")
  cat > "$tmp/slurm/slurm.conf" <<EOF
ClusterName=pilsim-test
SlurmctldHost=$host
SlurmUser=$(id -un)
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$sock
CredType=cred/munge
SlurmctldPort=16817
SlurmdPort=16818
StateSaveLocation=$tmp/slurm/state
SlurmdSpoolDir=$tmp/slurm/spool
SlurmctldPidFile=$tmp/slurm/slurmctld.pid
SlurmdPidFile=$tmp/slurm/slurmd.pid
SlurmctldLogFile=$tmp/slurm/slurmctld.log
SlurmdLogFile=$tmp/slurm/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
SchedulerType=sched/backfill
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
  export SLURM_CONF="$tmp/slurm/slurm.conf"
  slurmctld -D -i > "$tmp/slurm/ctld.out" 2>&1 &
  pids+=($!)
  slurmd -D > "$tmp/slurm/d.out" 2>&1 &
  pids+=($!)
  for _ in $(seq 60); do
    sinfo -h -o %t 2>/dev/null | grep -q idle && return 0
    sleep 0.5
  done
  why="the node did not come up: $(tail -3 "$tmp/slurm/slurmctld.log" "$tmp/slurm/slurmd.log" "$tmp/slurm/ctld.out" "$tmp/slurm/d.out" 2>/dev/null | tr '\n' ' ' | cut -c1-600)"
  return 1
}

if start_slurm; then
  echo "slurm: one node ($(hostname -s)) up; submitting a job array of 3 shards"
  OUT="$tmp/cluster" PILSIM="$pilsim" SHARDS=3 SWEEP_ARGS="${args[*]}" \
    sbatch --array=1-3 --wait --output="$tmp/job-%a.log" tools/cluster/sweep.sbatch \
    > "$tmp/sbatch.out" 2>&1 || fail "sbatch: $(cat "$tmp/sbatch.out" "$tmp"/job-*.log 2>/dev/null)"
  for k in 1 2 3; do
    "$pilsim" sweep --status "$tmp/cluster/shard-$k" | grep -q " done, 0 running, 0 failed" \
      || fail "shard $k: $("$pilsim" sweep --status "$tmp/cluster/shard-$k")"
  done
  "$pilsim" merge "$tmp"/cluster/shard-{1,2,3} --out "$tmp/merged" -q || fail "merge"
  compare "$tmp/merged"
  echo "slurm: the merged shards equal the unsharded sweep"
else
  echo "slurm not used: $why"
  echo "the same shards under GNU parallel instead"
  command -v parallel >/dev/null || fail "neither Slurm nor GNU parallel (apt-get install parallel)"
  parallel --will-cite -j 2 "$pilsim" sweep "${args[@]}" --jobs 1 --shard {}/3 \
    --out "$tmp/par/shard-{}" -q ::: 1 2 3 || fail "parallel"
  "$pilsim" merge "$tmp"/par/shard-{1,2,3} --out "$tmp/merged" -q || fail "merge"
  compare "$tmp/merged"
  echo "parallel: the merged shards equal the unsharded sweep"
fi
# a missing shard is an error that names an episode
"$pilsim" merge "$tmp"/*/shard-1 "$tmp"/*/shard-2 --out "$tmp/bad" 2> "$tmp/err" && fail "merge of 2 of 3 shards"
grep -q "is missing" "$tmp/err" || fail "$(cat "$tmp/err")"
exit 0
