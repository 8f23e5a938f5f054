#!/usr/bin/env bash
# slurm_array.sh WMR_BATCH: wmr_batch --shard I/N on Slurm itself. Starts a
# private single-node Slurm (Debian's slurm-wlm, munge for authentication) on
# localhost: a fresh munge key, munged, slurmctld and slurmd with a generated
# slurm.conf, every file under one temporary folder, free ports; submits a
# 4-task job array running `wmr_batch --shard $SLURM_ARRAY_TASK_ID/4 --header
# auto`, waits, and checks that the shards concatenated in order equal the
# one-machine summary byte for byte. The daemons are stopped by PID at the end
# (a trap); no system file is touched (clients find the conf via SLURM_CONF).
#
# Exit 77 (ctest SKIP_RETURN_CODE) when Slurm cannot start here (not installed,
# not root, daemons refuse), with the reason; with CI=true that is a failure (1).
set -uo pipefail
batch=$1
plan=(--traj line,circle --controller asmc,fl --seed 1..3 --duration 2 --jobs 1 -q)  # 12 scenarios, 3 a task

cannot_start() {  # reason: skip here, fail in CI
  if [ "${CI:-}" = true ]; then
    echo "FAIL: Slurm could not start (CI=true): $*"
    exit 1
  fi
  echo "SKIP: Slurm could not start: $* (the test runs, and must pass, with CI=true)"
  exit 77
}
fail() {
  echo "FAIL: $*"
  for f in "$dir"/log/*; do [ -s "$f" ] && { echo "--- $f (last lines)"; tail -n 15 "$f"; }; done
  exit 1
}

for p in munged mungekey slurmctld slurmd sbatch squeue scontrol; do
  command -v "$p" >/dev/null 2>&1 || cannot_start "no '$p' (apt-get install slurm-wlm munge; scripts/install-deps.sh)"
done
[ "$(id -u)" -eq 0 ] || cannot_start "not root (slurmd must start jobs as their user)"

dir=$(mktemp -d /tmp/wmr-slurm.XXXXXX)
pids=()
cleanup() {
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do kill "${pids[i]}" 2>/dev/null; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null
  done
  rm -rf "$dir"
}
trap cleanup EXIT
mkdir -p "$dir"/{log,state,spool,munge,out}
chmod 700 "$dir" "$dir/munge"

# A port pair nobody listens on (two engineers' tests may run at once).
free_port() {
  local p
  for _ in $(seq 100); do
    p=$((20000 + RANDOM % 20000))
    (exec 3<>/dev/tcp/127.0.0.1/$p) 2>/dev/null || { echo $p; return; }
  done
  echo 0
}
ctl_port=$(free_port)
node_port=$(free_port)

# ---- munge: a private key and daemon ------------------------------------------
mungekey --create --keyfile="$dir/munge/munge.key" >/dev/null 2>&1 ||
  dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$dir/munge/munge.key"
sock=$dir/munge/munge.socket
munged -F --force --key-file="$dir/munge/munge.key" --socket="$sock" --pid-file="$dir/munge/munged.pid" \
  --seed-file="$dir/munge/seed" --log-file="$dir/log/munged.log" >"$dir/log/munged.out" 2>&1 &
pids+=($!)
for _ in $(seq 50); do [ -S "$sock" ] && break; sleep 0.1; done
[ -S "$sock" ] || cannot_start "munged did not start: $(tail -n 3 "$dir/log/munged.log" 2>/dev/null)"

# ---- slurm.conf ---------------------------------------------------------------
host=$(hostname -s)
cpus=$(nproc)
export SLURM_CONF=$dir/slurm.conf
cat >"$SLURM_CONF" <<CONF
ClusterName=wmrtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctl_port
SlurmdPort=$node_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$sock
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool/%n
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
SlurmctldTimeout=30
SlurmdTimeout=30
NodeName=wmrnode NodeHostname=$host NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=wmr Nodes=wmrnode Default=YES MaxTime=10 State=UP
CONF

slurmctld -D -i -f "$SLURM_CONF" >"$dir/log/slurmctld.out" 2>&1 &
pids+=($!)
slurmd -D -N wmrnode -f "$SLURM_CONF" >"$dir/log/slurmd.out" 2>&1 &
pids+=($!)
up=""
for _ in $(seq 150); do
  if sinfo -h -o %t 2>/dev/null | grep -qE '^(idle|mix|alloc)'; then up=1; break; fi
  for pid in "${pids[@]}"; do kill -0 "$pid" 2>/dev/null || break 2; done
  sleep 0.2
done
if [ -z "$up" ]; then
  cannot_start "the node did not come up: $(tail -n 2 "$dir"/log/slurmctld.out "$dir"/log/slurmd.out "$dir"/log/slurmctld.log "$dir"/log/slurmd.log 2>/dev/null | tr '\n' ' ' | cut -c1-600)"
fi
echo "slurm: single node up after $SECONDS s (ports $ctl_port, $node_port)"

# ---- the job array and the one-machine reference ---------------------------------
cat >"$dir/array.sbatch" <<JOB
#!/bin/bash
#SBATCH --job-name=wmr-shards
#SBATCH --array=1-4
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --time=5
#SBATCH --output=$dir/out/slurm-%A_%a.log
exec "$batch" ${plan[*]} --shard \$SLURM_ARRAY_TASK_ID/4 --header auto -o "$dir/out/shard_\$SLURM_ARRAY_TASK_ID.csv"
JOB
"$batch" "${plan[@]}" -o "$dir/ref.csv" || fail "wmr_batch (one machine) failed"
t0=$SECONDS
timeout 300 sbatch --wait --parsable "$dir/array.sbatch" >"$dir/jobid" 2>"$dir/log/sbatch.err" ||
  fail "sbatch --wait: exit $? ($(cat "$dir/log/sbatch.err"))"
echo "slurm: job array $(cat "$dir/jobid") done in $((SECONDS - t0)) s"
cat "$dir"/out/shard_{1,2,3,4}.csv >"$dir/joined.csv" || fail "a shard is missing: $(ls "$dir/out")"
cmp "$dir/ref.csv" "$dir/joined.csv" || fail "the concatenated shards differ from the one-machine summary"
rows=$(($(wc -l <"$dir/ref.csv") - 1))
[ "$rows" -eq 12 ] || fail "expected 12 scenarios, got $rows"
header=$(head -n 1 "$dir/ref.csv")
[ "$(head -n 1 "$dir/out/shard_1.csv")" = "$header" ] || fail "shard 1 has no header"
for i in 2 3 4; do
  [ "$(head -n 1 "$dir/out/shard_$i.csv")" = "$header" ] && fail "shard $i has a header too"
  [ -s "$dir/out/shard_$i.csv" ] || fail "shard $i is empty"
done
echo "PASS: 4 array tasks, $rows scenarios, concatenated shards = one-machine summary ($(wc -c <"$dir/ref.csv") bytes), $SECONDS s"
