#!/usr/bin/env bash
# check_batch.sh WMR_BATCH WMR_SIM: the wmr_batch command line — shards
# concatenate to the unsharded file (header only in shard 1), the thread count
# changes nothing, a row's metrics are wmr_sim's, a diverging scenario is a row,
# traces, --dry-run, and every refused input gives one error line, exit 2 and
# no output file.
set -eu
batch=$1
sim=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAIL: $*"; exit 1; }

plan=(--traj line,circle --controller asmc,fl --seed 1..3 --duration 0.3)

"$batch" "${plan[@]}" --jobs 2 -o whole.csv 2>err.txt || fail "unsharded run: $(cat err.txt)"
[ "$(wc -l < whole.csv)" -eq 13 ] || fail "expected header + 12 rows, got $(wc -l < whole.csv) lines"
head -n1 whole.csv | grep -q '^index,tag,traj,controller,' || fail "header: $(head -n1 whole.csv)"
grep -q '12 scenarios in .* s on 2 threads: [0-9]* ok, [0-9]* lost, 0 diverged, 0 tipped, 0 infeasible, [0-9]* too-short, 0 refused; steady error median .* mm, 95th percentile .* mm (of 12) -> whole.csv' err.txt ||
  fail "summary line: $(cat err.txt)"
# The counts add up to the rows, and the median is the summary's (recomputed here).
counts=$(tail -1 err.txt | grep -o '[0-9]* \(ok\|lost\|diverged\|tipped\|infeasible\|too-short\|refused\)' | awk '{s += $1} END {print s}')
[ "$counts" -eq 12 ] || fail "the outcome counts add up to $counts, not 12"
col=$(head -1 whole.csv | tr ',' '\n' | grep -n '^steady_error$' | cut -d: -f1)
median=$(tail -n +2 whole.csv | cut -d, -f"$col" | sort -g | awk '{v[NR] = $1} END {print v[int((NR + 1) / 2)] * 1000}')
said=$(tail -1 err.txt | sed 's/.*median \([0-9.e+-]*\) mm.*/\1/')
awk -v a="$median" -v b="$said" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= 0.006 * (a > 0 ? a : 1)) }' ||
  fail "the line's median $said mm is not the rows' $median mm"

# Shards: N = 1, 3, 5 and 20 (more shards than scenarios: some are empty files).
for n in 1 3 5 20; do
  rm -f part_*.csv
  for i in $(seq 1 "$n"); do
    "$batch" "${plan[@]}" --jobs 1 --shard "$i/$n" -q -o "part_$i.csv" || fail "shard $i/$n"
  done
  for i in $(seq 1 "$n"); do cat "part_$i.csv"; done > joined.csv
  cmp -s whole.csv joined.csv || fail "shards 1..$n concatenated differ from the unsharded file"
done
"$batch" "${plan[@]}" --shard 2/3 --header always -q -o h.csv
head -n1 h.csv | grep -q '^index,' || fail "--header always"
"$batch" "${plan[@]}" --header never -q -o n.csv
[ "$(wc -l < n.csv)" -eq 12 ] || fail "--header never"

# Threads change nothing.
"$batch" "${plan[@]}" --jobs 3 -q -o j3.csv
cmp -s whole.csv j3.csv || fail "--jobs 3 differs from --jobs 2"

# A row carries wmr_sim's metrics (wmr_sim loads the robot from data/wmr.urdf).
"$sim" --traj circle --controller asmc --duration 11 --gain-k 12 -o sim.csv 2>sim.txt
"$batch" --traj circle --controller asmc --duration 11 --gain-k 12 -q -o row.csv
# field NAME FILE LINE: the value of column NAME (by the header) on line LINE.
field() { awk -F, -v name="$1" -v line="$3" 'NR==1 {for (i = 1; i <= NF; i++) if ($i == name) c = i} NR==line {print $c}' "$2"; }
rms=$(field rms_error row.csv 2)
tail5=$(field steady_error row.csv 2)
grep -q "RMS |e| $(printf '%.4g' "$rms") m, steady error $(printf '%.4g' "$tail5") m" sim.txt ||
  fail "row metrics ($rms, $tail5) differ from wmr_sim's: $(cat sim.txt)"

# A run shorter than the 5 s window is too-short, its metrics over what exists; a
# metric that does not exist is an empty field, never 0: a 2 s run has nothing after 5 s.
"$batch" --traj circle --duration 2 -q -o short.csv
[ "$(field status short.csv 2)" = too-short ] || fail "a 2 s run is not too-short: $(sed -n 2p short.csv)"
[ -n "$(field steady_error short.csv 2)" ] || fail "a 2 s run has no steady error over what exists: $(sed -n 2p short.csv)"
[ -z "$(field max_error_after short.csv 2)" ] || fail "a 2 s run has a max error after 5 s: $(sed -n 2p short.csv)"
[ "$(field tau_max short.csv 2)" = auto ] || fail "the default tau_max is not written auto: $(sed -n 2p short.csv)"

# A diverging scenario is a row, and the run succeeds.
"$batch" --traj circle --controller asmc-paper --init paper --seed 7,8 --duration 1 -q -o div.csv || fail "a diverging scenario failed the batch"
[ "$(field status div.csv 2)" = diverged ] && awk "BEGIN {exit !($(field diverged_at div.csv 2) > 0)}" ||
  fail "diverged row: $(sed -n 2p div.csv)"
[ "$(field status div.csv 3)" = too-short ] || fail "finite row of 1 s (too short to judge): $(sed -n 3p div.csv)"

# Random sample: deterministic; a shard of it is a slice of it.
"$batch" --sample 6 --sample-seed 9 --gain-k 2:40:log --traj line,circle --duration 0.2 -q -o s1.csv
"$batch" --sample 6 --sample-seed 9 --gain-k 2:40:log --traj line,circle --duration 0.2 -q --shard 2/2 -o s2.csv
[ "$(sed -n 5,7p s1.csv)" = "$(cat s2.csv)" ] || fail "sample shard 2/2 is not rows 4..6 of the sample"

# Traces.
mkdir traces
"$batch" --traj line,circle --duration 0.5 --trace-dir traces --log-every 5 -q -o t.csv
[ "$(wc -l < traces/scenario_000001.csv)" -eq 101 ] || fail "trace rows"
[ -z "$(ls -A traces | grep -v '^scenario_00000[01].csv$')" ] || fail "stray files in traces: $(ls -A traces)"

# A trace that cannot be written (its path is a directory) fails the run (exit 1,
# one line) but does not cost the summary: every row is there.
mkdir -p badtraces/scenario_000001.csv
set +e
"$batch" --traj line,circle --duration 0.2 --trace-dir badtraces -q -o kept.csv 2> err.txt
rc=$?
set -e
[ "$rc" -eq 1 ] || fail "a failed trace exited $rc, expected 1"
[ "$(wc -l < err.txt)" -eq 1 ] && grep -q "scenario 1: .*the summary was written" err.txt ||
  fail "failed trace message: $(cat err.txt)"
[ "$(wc -l < kept.csv)" -eq 3 ] || fail "summary after a failed trace: $(wc -l < kept.csv) lines, expected 3"

# --dry-run runs nothing.
out=$("$batch" "${plan[@]}" --shard 2/5 --dry-run)
[ "$out" = "12 scenarios; shard 2/5 runs indices [2, 4): 2 scenarios" ] || fail "--dry-run: $out"

# Refusals: exit 2, one line naming the problem, no file.
refuse() {  # regex args...   (output: $out_file, default bad.csv)
  local regex=$1
  shift
  rm -f bad.csv
  set +e
  "$batch" "$@" -o "${out_file:-bad.csv}" > out.txt 2> err.txt
  local rc=$?
  set -e
  [ "$rc" -eq 2 ] || fail "'$*' exited $rc, expected 2"
  [ "$(wc -l < err.txt)" -eq 1 ] || fail "'$*' printed $(wc -l < err.txt) lines: $(cat err.txt)"
  grep -Eq "^wmr_batch: error: .*$regex" err.txt || fail "'$*': '$(cat err.txt)' does not match '$regex'"
  [ ! -e bad.csv ] || fail "'$*' wrote an output file"
}
refuse "--shard" --shard 0/3
refuse "--shard" --shard 4/3
refuse "--shard" --shard x
refuse "--traj: 'square'" --traj line,square
refuse "--gain-k -1: must be positive" --gain-k 3,-1
refuse "--gain-k is given more than once" --gain-k 3 --gain-k 6
mesh="$(dirname "$0")/../data/urdf/xacro_shaped/mesh_wheels.urdf"
refuse "a mesh has no radius.*give --wheel-radius" --robot "$mesh"
refuse "--wheel-radius: must be a number from 0 to 10, got -1" --robot "$mesh" --wheel-radius -1
"$batch" --robot "$mesh" --wheel-radius 0.033 --duration 0.1 -q -o mesh.csv || fail "--wheel-radius with mesh wheels"
refuse "--jobs must be at most 1024" --jobs 100000
# log-every is not a batch axis: one value, in a batch's TOML file as on its command line.
mkdir -p lt
"$batch" --config "$(dirname "$0")/../data/config/batch_log_every.toml" --duration 0.5 --trace-dir lt -q -o lt.csv ||
  fail "log-every in a batch's TOML file"
[ "$(wc -l < lt/scenario_000000.csv)" -eq 51 ] || fail "log-every = 10 from the TOML file: $(wc -l < lt/scenario_000000.csv) lines"
refuse "--log-every: '1,2' is not a whole number" --log-every 1,2
refuse "batch_bad.toml:2: gain-k: --gain-k -2: must be positive" --config "$(dirname "$0")/../data/config/batch_bad.toml"
refuse "needs --sample N" --gamma 0.01:0.1
refuse "--seed" --seed 5..1
refuse "--jobs" --jobs 0
refuse "--jobs: '0x10' is not a whole number" --jobs 0x10
refuse "--sample-seed: '-1' is not a whole number" --sample-seed -1 --sample 3 --gamma 1:2
refuse "--bogus" --bogus 1
refuse "--trace-dir" --trace-dir /nonexistent-dir
out_file=/nonexistent-dir/x.csv refuse "does not exist" --duration 0.1
refuse "--robot: empty file name" --robot ""
refuse "robot.x1b.31m[.]urdf" --robot "$(printf 'robot\033[31m.urdf')"   # ESC quoted, not sent
echo "all wmr_batch checks passed"
