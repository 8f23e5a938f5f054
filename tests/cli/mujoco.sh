#!/usr/bin/env bash
# mujoco.sh WMR_SIM: the MuJoCo plant through wmr_sim (docs/MUJOCO.md).
# 1. --plant mujoco --traj circle --controller fl-i --tau-max 6 tracks: ok,
#    steady error (mean |e| over the last 5 s) below 0.05 m (measured 0.0102 m).
# 2. Two runs are byte-identical.
# 3. The CSV has its columns: f1, f2 empty (eq. 23 does not apply), the slip
#    speeds at the end; the slip is measured (the floor's patch makes it move);
#    the normal loads fill (mean sum ~ the weight), the peak pitch is printed.
set -eu
sim=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAIL: $*"; exit 1; }
args="--plant mujoco --traj circle --controller fl-i --tau-max 6 --duration 20 --log-every 10"
# shellcheck disable=SC2086
"$sim" $args -o a.csv 2>a.err || fail "run failed: $(cat a.err)"
# shellcheck disable=SC2086
"$sim" $args -o b.csv 2>/dev/null || fail "second run failed"
cmp -s a.csv b.csv || fail "two runs differ"
grep -q ': ok' a.err || fail "not ok: $(cat a.err)"
steady=$(sed -n 's/.*steady error \([0-9.e+-]*\) m.*/\1/p' a.err)
echo "steady error $steady m"
awk -v e="$steady" 'BEGIN { exit !(e < 0.05) }' || fail "steady error $steady m >= 0.05 m"
head -1 a.csv | grep -q ',f1,f2,' || fail "header lost f1,f2"
head -1 a.csv | grep -q ',status,tau_R_wheel,tau_L_wheel,slip_rate_R,slip_rate_L,slip_rate_lat,load_R,load_L,load_caster,skid_rate' || fail "header lacks the slip speeds after status"
# f1, f2 (columns 22, 23) are empty on every row.
awk -F, 'NR > 1 && ($22 != "" || $23 != "") { bad = 1 } END { exit bad }' a.csv || fail "f1, f2 not empty"
awk -F, 'NR == 1 { n = NF } NR > 1 && NF != n { bad = 1 } END { exit bad }' a.csv || fail "rows without the header's number of fields"
# The patch (default band) makes the wheels slip: some |slip_rate| above 0.05 m/s.
awk -F, 'NR > 1 && ($28 > 0.05 || $28 < -0.05 || $29 > 0.05 || $29 < -0.05) { s = 1 } END { exit !s }' a.csv ||
  fail "no slip speed above 0.05 m/s"
# The normal loads fill on MuJoCo (empty at t = 0, before any MuJoCo step), and sum to about the weight
# (137.3 N for Table 1: 14 kg) on average; the second stderr line has the peak pitch, a small one here.
awk -F, 'NR == 2 && ($31 != "" || $32 != "" || $33 != "") { bad = 1 } NR > 2 && ($31 == "" || $32 == "" || $33 == "") { bad = 1 }
  NR > 2 { s += $31 + $32 + $33; n++ } END { exit bad || !(s / n > 133 && s / n < 142) }' a.csv ||
  fail "load columns not filled on MuJoCo, or their mean sum is not the weight"
pitch=$(sed -n 's/.*max |pitch| \([0-9.e+-]*\) rad.*/\1/p' a.err)
[ -n "$pitch" ] || fail "no max |pitch| in: $(cat a.err)"
awk -v p="$pitch" 'BEGIN { exit !(p > 0 && p < 0.05) }' || fail "max |pitch| $pitch rad not in (0, 0.05)"
echo "mujoco.sh: passed"
