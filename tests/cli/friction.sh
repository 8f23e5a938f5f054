#!/usr/bin/env bash
# friction.sh WMR_SIM: the friction-limited plant through wmr_sim (docs/MODEL.md 13).
# 1. --plant friction --traj circle (traction control on by default there)
#    tracks: ok, steady error below 0.04 m, slip speed after 1 s below 1 m/s and
#    after 5 s below 0.3 m/s, every normal load positive; two runs byte-identical.
# 2. The CSV: f1, f2 empty, the normal loads in the last three columns, all > 0.
# 3. --traction off --tau-max inf: the paper's first torques (62 N m) rear the
#    robot up: tipped (exit 3) at the first step, and the message says why; so
#    does --controller asmc-paper, which never runs traction control and has no
#    default torque limit.
# 4. --traction off with the default torque limit (what a wheel carries at
#    mu 0.8, docs/MODEL.md 14): the limit alone keeps the robot on its wheels.
# 5. --friction-integrator, --friction-substeps (below).
set -eu
sim=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAIL: $*"; exit 1; }
args="--plant friction --traj circle --log-every 10"
# shellcheck disable=SC2086
"$sim" $args -o a.csv 2>a.err || fail "run failed: $(cat a.err)"
# shellcheck disable=SC2086
"$sim" $args -o b.csv 2>/dev/null || fail "second run failed"
cmp -s a.csv b.csv || fail "two runs differ"
grep -q 'circle asmc: ok' a.err || fail "not ok: $(cat a.err)"
steady=$(sed -n 's/.*steady error \([0-9.e+-]*\) m.*/\1/p' a.err)
slip=$(sed -n 's/.*slip speed after 1 s: max \([0-9.e+-]*\) m\/s.*/\1/p' a.err)
load=$(sed -n 's/.*min normal load \([0-9.e+-]*\) N.*/\1/p' a.err)
echo "steady error $steady m, max slip speed after 1 s $slip m/s, min normal load $load N"
awk -v e="$steady" 'BEGIN { exit !(e < 0.04) }' || fail "steady error $steady m >= 0.04 m"
# The default asmc (its tuned gains, issue 23) spins a wheel up to 0.73 m/s in the approach at the torque
# limit (1.6-2.8 s); past the approach (t >= 5 s, the low-friction band included) below 0.3 m/s (0.15 measured).
awk -v e="$slip" 'BEGIN { exit !(e < 1.0) }' || fail "slip speed $slip m/s >= 1 m/s after 1 s"
late=$(awk -F, 'NR > 1 && $1 >= 5 { a = $28 < 0 ? -$28 : $28; b = $29 < 0 ? -$29 : $29; if (a > m) m = a; if (b > m) m = b }
                END { print m + 0 }' a.csv)
awk -v e="$late" 'BEGIN { exit !(e < 0.3) }' || fail "slip speed $late m/s >= 0.3 m/s after 5 s"
awk -v e="$load" 'BEGIN { exit !(e > 0) }' || fail "a normal load reached $load N"
grep -q 'traction control on' a.err || fail "traction control not reported on"
awk -F, 'NR > 1 && ($22 != "" || $23 != "") { bad = 1 } END { exit bad }' a.csv || fail "f1, f2 not empty"
awk -F, 'NR == 1 { n = NF } NR > 1 && (NF != n || !($31 > 0) || !($32 > 0) || !($33 > 0)) { bad = 1 } END { exit bad }' a.csv ||
  fail "a row without the header's number of fields or with a normal load <= 0 (load_R, load_L, load_caster: columns 31-33)"
for extra in "--traction off --tau-max inf" "--controller asmc-paper"; do
  rc=0
  # shellcheck disable=SC2086
  "$sim" $args $extra -o c.csv 2>c.err || rc=$?
  [ "$rc" = 3 ] || fail "$extra: exit $rc, expected 3 (tipped, the run stopped): $(cat c.err)"
  grep -q 'TIPPED at t = 0.001 s: the robot reared up' c.err || fail "$extra: no rear-up message: $(cat c.err)"
done
# shellcheck disable=SC2086
"$sim" $args --traction off -o d.csv 2>d.err || fail "--traction off with the default torque limit failed: $(cat d.err)"
# Without traction control the default torque limit still keeps the robot down (the loads below); the
# tuned asmc (issue 23, tuned with traction control on) then spins its wheels and is lost (docs/MODEL.md 16).
grep -Eq 'circle asmc: (ok|lost)' d.err || fail "--traction off with the default torque limit: $(cat d.err)"
grep -q 'limit 5.624 N m' d.err || fail "--traction off: the default limit is not Table 1's 5.624 N m: $(cat d.err)"
load=$(sed -n 's/.*min normal load \([0-9.e+-]*\) N.*/\1/p' d.err)
awk -v e="$load" 'BEGIN { exit !(e > 5) }' || fail "--traction off, default limit: a normal load reached $load N"
# 5. The integrator options (docs/MODEL.md 13.1): Table 1's robot steps with RK4 at 3 substeps, so
#    --friction-integrator rk4 and --friction-substeps 3 give the default's bytes; ROS2 at 4 substeps
#    and RK4 at 12 are other integrations of the same ODE: the steady error within 1% of the default's;
#    a count past 65536 and an unknown method are refused (exit 2, the flag named).
short="--plant friction --traj circle --duration 12 --log-every 100"
# shellcheck disable=SC2086
"$sim" $short -o i0.csv 2>i0.err || fail "integrator: default run failed"
# shellcheck disable=SC2086
"$sim" $short --friction-integrator rk4 --friction-substeps 3 -o i1.csv 2>/dev/null || fail "rk4, 3 substeps failed"
cmp -s i0.csv i1.csv || fail "--friction-integrator rk4 --friction-substeps 3 differs from the default (RK4, 3)"
e0=$(sed -n 's/.*steady error \([0-9.e+-]*\) m.*/\1/p' i0.err)
for extra in "--friction-integrator ros2" "--friction-substeps 12"; do
  # shellcheck disable=SC2086
  "$sim" $short $extra -o i2.csv 2>i2.err || fail "$extra failed: $(cat i2.err)"
  cmp -s i0.csv i2.csv && fail "$extra gave the default's bytes (the option did not reach the plant)"
  e2=$(sed -n 's/.*steady error \([0-9.e+-]*\) m.*/\1/p' i2.err)
  awk -v a="$e0" -v b="$e2" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= 0.01 * a) }' ||
    fail "$extra: steady error $e2 m, the default's $e0 m (more than 1% apart)"
  echo "$extra: steady error $e2 m (default $e0 m)"
done
for bad in "--friction-substeps 65537" "--friction-integrator euler" "--friction-substeps -1"; do
  rc=0
  # shellcheck disable=SC2086
  "$sim" $short $bad -o never.csv 2>bad.err || rc=$?
  [ "$rc" = 2 ] || fail "$bad: exit $rc, expected 2"
  grep -q -- "${bad%% *}" bad.err || fail "$bad: the message does not name the flag: $(cat bad.err)"
  [ ! -e never.csv ] || fail "$bad: never.csv written"
done
echo "friction.sh: passed"
