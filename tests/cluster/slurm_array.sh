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

sandbox=$(cd "$(dirname "$0")/../.." && pwd)/scripts/slurm-sandbox.sh
dir=$(mktemp -u /tmp/wmr-slurm.XXXXXX)
out=$(mktemp -d /tmp/wmr-slurm-out.XXXXXX)
cleanup() { "$sandbox" stop "$dir" > /dev/null 2>&1; rm -rf "$out"; }
trap cleanup EXIT
"$sandbox" start "$dir" > "$out/start.log" 2>&1
rc=$?
[ $rc -eq 3 ] && cannot_start "$(cat "$dir/why" 2> /dev/null || tail -n 1 "$out/start.log")"
[ $rc -eq 0 ] || fail "slurm-sandbox.sh start: exit $rc: $(tail -n 3 "$out/start.log")"
cat "$out/start.log"
. "$dir/env"
mkdir -p "$out/out" "$out/log"

# ---- the job array and the one-machine reference ---------------------------------
cat >"$out/array.sbatch" <<JOB
#!/bin/bash
#SBATCH --job-name=wmr-shards
#SBATCH --array=1-4
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --time=5
#SBATCH --output=$out/out/slurm-%A_%a.log
exec "$batch" ${plan[*]} --shard \$SLURM_ARRAY_TASK_ID/4 --header auto -o "$out/out/shard_\$SLURM_ARRAY_TASK_ID.csv"
JOB
"$batch" "${plan[@]}" -o "$out/ref.csv" || fail "wmr_batch (one machine) failed"
t0=$SECONDS
timeout 300 sbatch --wait --parsable "$out/array.sbatch" >"$out/jobid" 2>"$out/log/sbatch.err" ||
  fail "sbatch --wait: exit $? ($(cat "$out/log/sbatch.err"))"
echo "slurm: job array $(cat "$out/jobid") done in $((SECONDS - t0)) s"
cat "$out"/out/shard_{1,2,3,4}.csv >"$out/joined.csv" || fail "a shard is missing: $(ls "$out/out")"
cmp "$out/ref.csv" "$out/joined.csv" || fail "the concatenated shards differ from the one-machine summary"
rows=$(($(wc -l <"$out/ref.csv") - 1))
[ "$rows" -eq 12 ] || fail "expected 12 scenarios, got $rows"
header=$(head -n 1 "$out/ref.csv")
[ "$(head -n 1 "$out/out/shard_1.csv")" = "$header" ] || fail "shard 1 has no header"
for i in 2 3 4; do
  [ "$(head -n 1 "$out/out/shard_$i.csv")" = "$header" ] && fail "shard $i has a header too"
  [ -s "$out/out/shard_$i.csv" ] || fail "shard $i is empty"
done
echo "PASS: 4 array tasks, $rows scenarios, concatenated shards = one-machine summary ($(wc -c <"$out/ref.csv") bytes), $SECONDS s"
