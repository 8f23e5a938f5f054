#!/usr/bin/env bash
# check_run.sh WMR_SIM: successful runs of wmr_sim — the default output name
# in the working directory, the exact CSV header and row count, --log-every,
# stdout output, the summary line, bit-identical reruns, and an existing
# output file replaced only by a complete one.
set -eu
sim=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAIL: $*"; exit 1; }

header='t,x_D,y_D,x_P,y_P,x_M,y_M,theta,e1,e2,s1,s2,tau_R,tau_L,phidot_R,phidot_L,gamma_R,gamma_L,eta,fhat1,fhat2,f1,f2,w_norm,status,tau_R_wheel,tau_L_wheel,slip_rate_R,slip_rate_L,slip_rate_lat,load_R,load_L,load_caster,skid_rate,e_along,e_cross'

# Default output name, robot found from the executable (not from this directory).
"$sim" --traj circle --duration 2 2>err.txt || fail "default run failed: $(cat err.txt)"
[ -f circle_asmc.csv ] || fail "circle_asmc.csv not written"
[ "$(head -n1 circle_asmc.csv)" = "$header" ] || fail "header differs: $(head -n1 circle_asmc.csv)"
rows=$(($(wc -l < circle_asmc.csv) - 1))
[ "$rows" -eq 2000 ] || fail "expected 2000 rows (2 s at 1 kHz), got $rows"
# A run shorter than the 5 s window is too-short, its steady error over what exists.
grep -Eq 'circle asmc: too-short, RMS \|e\| .* m, steady error [0-9.e-]+ m \(mean \|e\| over the last 5 s; along [0-9.e-]+ m, across [0-9.e-]+ m\), max \|tau\| .* \(.* after 1 s; limit 5.624 N m, saturated [0-9.e-]+ s\), .* 2000 steps, wall .* ms' err.txt ||
  fail "summary line: $(cat err.txt)"
grep -q '^wmr_sim: torque limit 5.624 N m: what a wheel carries at mu 0.8 (--tau-max auto)$' err.txt ||
  fail "no torque limit line: $(cat err.txt)"
# A run of at least 5 s is judged against the ok threshold (75 mm on the circle).
"$sim" --traj circle --duration 12 --controller fl-i -o twelve.csv 2>err12.txt || fail "12 s run failed"
grep -Eq 'circle fl-i: ok \(settled at [0-9.]+ s below 0.075 m\), RMS .* steady error [0-9.e-]+ m ' err12.txt || fail "12 s summary: $(cat err12.txt)"
"$sim" --traj circle --duration 12 --preset paper -o twelve.csv 2>err12.txt || fail "12 s run failed"
grep -Eq 'circle asmc: lost \(\|e\| not below 0.075 m for the last 5 s\), RMS .* steady error [0-9.e-]+ m ' err12.txt || fail "12 s summary: $(cat err12.txt)"
sed -n 2p circle_asmc.csv | grep -q '^0,2,2,0.5,0,0,0,0,1.5,2,' || fail "first row: $(sed -n 2p circle_asmc.csv)"
awk -F, 'NR==1 {n=NF} NR>1 && NF!=n {bad=1} END {exit bad}' circle_asmc.csv || fail "a row without the header's number of fields"
# No motor model (the default): the wheels get the commanded torque, bit for bit.
awk -F, 'NR>1 && ($26!=$13 || $27!=$14) {bad=1} END {exit bad}' circle_asmc.csv ||
  fail "tau_R_wheel/tau_L_wheel differ from tau_R/tau_L without a motor model"

# Bit-identical rerun.
"$sim" --traj circle --duration 2 -o again.csv 2>/dev/null
cmp -s circle_asmc.csv again.csv || fail "rerun differs"

# A leading zero is decimal (CLI11 alone would read 010 as octal 8).
"$sim" --traj circle --duration 0.1 --log-every 010 -o lead0.csv 2>/dev/null
[ "$(wc -l < lead0.csv)" -eq 11 ] || fail "--log-every 010: expected header + 10 rows, got $(wc -l < lead0.csv) lines"

# --log-every and the baseline; the f columns are 0 for the baseline.
"$sim" --traj line --controller fl --duration 1 --log-every 10 -o fl.csv 2>/dev/null
[ $(($(wc -l < fl.csv) - 1)) -eq 100 ] || fail "--log-every 10 over 1 s should give 100 rows"
awk -F, 'NR>1 && ($22!=0 || $23!=0) {bad=1} END {exit bad}' fl.csv || fail "baseline f columns not 0"

# stdout.
"$sim" --traj figure8 --duration 0.5 -o - 2>/dev/null > stdout.csv
[ $(($(wc -l < stdout.csv) - 1)) -eq 500 ] || fail "stdout output rows"

# An existing file is replaced only by a complete run; no temporary left.
echo "old content" > keep.csv
"$sim" --traj circle --duration 0.2 -o keep.csv 2>/dev/null
[ "$(head -n1 keep.csv)" = "$header" ] || fail "existing file not replaced"
[ -z "$(ls -A | grep '\.tmp\.')" ] || fail "temporary file left: $(ls -A)"

# float arithmetic, more product nodes and the paper's initial weights run too.
"$sim" --traj circle --duration 1 --scalar float --product-nodes 4 -o f.csv 2>/dev/null || fail "float run"
"$sim" --traj line --duration 1 --init paper -o p.csv 2>perr.txt || true
grep -q 'known to diverge' perr.txt || fail "--init paper gives no warning"
# --realtime: tests/embedded/check_realtime_csv.sh.

echo "all wmr_sim run checks passed"
