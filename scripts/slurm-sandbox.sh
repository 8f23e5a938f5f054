#!/usr/bin/env bash
# scripts/slurm-sandbox.sh start DIR | stop DIR: a throwaway single-node Slurm on
# this machine, for trying docs/CLUSTER.md's route by hand (and for the ctest
# tests/cluster/slurm_array.sh). Debian's slurm-wlm and munge (scripts/install-deps.sh);
# run as root (slurmd starts jobs as their user).
#   start: a fresh munge key and munged, a generated slurm.conf, slurmctld and
#          slurmd on free localhost ports, every file under DIR (created; must not
#          exist); waits for the node; writes DIR/env (". DIR/env" sets SLURM_CONF
#          for sbatch, squeue, sinfo) and DIR/pids. No system file is touched.
#   stop:  stops the daemons by PID and removes DIR.
# Exit 0; 3 when Slurm cannot start here, with the reason on stderr and in DIR/why.
#
#   sudo scripts/slurm-sandbox.sh start /tmp/wmr-slurm && . /tmp/wmr-slurm/env
#   sbatch --wait sweep.sbatch; cat shards/shard_*.csv > summary.csv
#   sudo scripts/slurm-sandbox.sh stop /tmp/wmr-slurm
set -uo pipefail
cmd=${1:-} dir=${2:-}
[ -n "$cmd" ] && [ -n "$dir" ] || { echo "usage: $0 start DIR | stop DIR" >&2; exit 2; }

stop() {
  [ -f "$dir/pids" ] || { echo "slurm-sandbox: $dir/pids: no sandbox there" >&2; return 2; }
  mapfile -t pids < "$dir/pids"
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do kill "${pids[i]}" 2> /dev/null; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2> /dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2> /dev/null
  done
  rm -rf "$dir"
}
if [ "$cmd" = stop ]; then
  stop
  exit $?
fi
[ "$cmd" = start ] || { echo "usage: $0 start DIR | stop DIR" >&2; exit 2; }
[ -e "$dir" ] && { echo "slurm-sandbox: $dir exists: give a new folder" >&2; exit 2; }

pids=()
cannot_start() {  # reason
  echo "$*" > "$dir/why" 2> /dev/null
  echo "slurm-sandbox: cannot start: $*" >&2
  printf '%s\n' "${pids[@]}" > "$dir/pids" 2> /dev/null
  [ ${#pids[@]} -gt 0 ] && { for p in "${pids[@]}"; do kill "$p" 2> /dev/null; done; }
  exit 3
}
mkdir -p "$dir" || { echo "slurm-sandbox: cannot create $dir" >&2; exit 2; }
for p in munged mungekey slurmctld slurmd sbatch squeue scontrol sinfo; do
  command -v "$p" > /dev/null 2>&1 || cannot_start "no '$p' (apt-get install slurm-wlm munge; scripts/install-deps.sh)"
done
[ "$(id -u)" -eq 0 ] || cannot_start "not root (slurmd must start jobs as their user)"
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

printf '%s\n' "${pids[@]}" > "$dir/pids"
echo "export SLURM_CONF=$SLURM_CONF" > "$dir/env"
