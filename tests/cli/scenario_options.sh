#!/usr/bin/env bash
# scenario_options.sh WMR_SIM: the scenario options of the real-robots work.
# Neutral values are bit-identical to no flag (--traj-scale 1 --traj-rate 1,
# --disturbance-scale 1, a start pose of 0, the exact sensors); the sensor
# noise is deterministic per --noise-seed; the start pose is the first row's
# pose; a user's path through samples of the paper's circle tracks like the
# circle; a bad path file is refused with its line.
set -eu
sim=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAIL: $*"; exit 1; }

for traj in line circle figure8; do
  "$sim" --traj "$traj" --duration 3 -o plain.csv 2>/dev/null
  "$sim" --traj "$traj" --duration 3 --traj-scale 1 --traj-rate 1 --disturbance-scale 1 \
    --start-x 0 --start-y 0 --start-theta 0 -o neutral.csv 2>/dev/null
  cmp -s plain.csv neutral.csv || fail "$traj: neutral scenario options change the run"
  # The exact sensors, spelled out (any noise seed, the default period, any bandwidth).
  "$sim" --traj "$traj" --duration 3 --pose-noise 0 0 --rate-noise 0 0 --pose-rate measured --encoder-counts 0 \
    --delay 0 --noise-seed 12345 --dt 0.001 --pose-rate-bandwidth 40 -o exact.csv 2>/dev/null
  cmp -s plain.csv exact.csv || fail "$traj: the exact sensors' options change the run"
done

# Sensor noise: the same --noise-seed gives the same run, another seed another;
# the noise never reaches the logged truth columns' definition (t is the same).
"$sim" --traj circle --duration 1 --pose-noise 0.001 0.001 --pose-rate estimated --noise-seed 3 --preset paper -o n3.csv 2>/dev/null
"$sim" --traj circle --duration 1 --pose-noise 0.001 0.001 --pose-rate estimated --noise-seed 3 --preset paper -o n3b.csv 2>/dev/null
"$sim" --traj circle --duration 1 --pose-noise 0.001 0.001 --pose-rate estimated --noise-seed 4 --preset paper -o n4.csv 2>/dev/null
cmp -s n3.csv n3b.csv || fail "--noise-seed 3 twice: different runs"
cmp -s n3.csv n4.csv && fail "--noise-seed 3 and 4: the same run"
cmp -s <(cut -d, -f1 n3.csv) <(cut -d, -f1 plain.csv | head -n "$(wc -l < n3.csv)") || fail "noise moved the time column"

"$sim" --traj line --duration 0.01 --start-x 1.5 --start-y -2 --start-theta 0.5 -o start.csv 2>/dev/null
sed -n 2p start.csv | awk -F, '{exit !($6 == 1.5 && $7 == -2 && $8 == 0.5)}' || fail "start pose: $(sed -n 2p start.csv)"

"$sim" --traj circle --duration 0.01 --traj-scale 0.5 -o half.csv 2>/dev/null
sed -n 2p half.csv | awk -F, '{exit !($2 == 1 && $3 == 1)}' || fail "--traj-scale 0.5: p_D(0) should be (1, 1): $(sed -n 2p half.csv)"

# The paper's circle as a user's path: samples every 0.1 s.
awk 'BEGIN {print "t,x,y"; for (i = 0; i <= 400; i++) {t = i / 10; printf "%.17g,%.17g,%.17g\n", t, 5 - 3 * cos(0.25 * t), 2 - 3 * sin(0.25 * t)}}' > circle_path.csv
"$sim" --traj circle -o c.csv 2> c.txt
"$sim" --traj file:circle_path.csv -o f.csv 2> f.txt || fail "user's path run failed: $(cat f.txt)"
sc=$(sed -n 's/.*steady error \([0-9.e+-]*\) m.*/\1/p' c.txt)
sf=$(sed -n 's/.*steady error \([0-9.e+-]*\) m.*/\1/p' f.txt)
awk -v a="$sc" -v b="$sf" 'BEGIN {d = a - b; if (d < 0) d = -d; exit !(d < 0.005)}' ||
  fail "user's circle steady error $sf m vs the circle's $sc m"

printf 't,x,y\n0,0,0\n1,1,1\n1,2,2\n3,3,3\n' > bad_path.csv
set +e
"$sim" --traj file:bad_path.csv -o never.csv 2> err.txt
rc=$?
set -e
[ "$rc" -eq 2 ] || fail "bad path file: exit $rc"
grep -q 'bad_path.csv:4: t = 1 does not increase' err.txt || fail "bad path file: $(cat err.txt)"
[ ! -e never.csv ] || fail "bad path file: an output was written"
echo "scenario option checks passed"
