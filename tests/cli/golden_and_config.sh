#!/usr/bin/env bash
# golden_and_config.sh WMR_SIM:
# 1. The golden circle CSV: `wmr_sim --traj circle` (the paper's Example 2 with
#    the paper's settings) writes exactly these bytes in its first 25 columns
#    (t .. status; columns appended after status do not move the hash). Only a
#    deliberate, documented numerical change may move it (docs/PERFORMANCE.md
#    lists each with its measured deviation); then this hash changes in the
#    same commit.
# 2. --write-config FILE writes the complete effective scenario, and
#    `wmr_sim --config FILE` reproduces the run byte for byte (the sensor
#    options and their noise seed included); a written file read back and
#    written again is the same file.
set -eu
sim=$1
golden=13469824bc718bf8f881aac506cbdd7f5bec5ae6586a57caed6089ae2a2471f5
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "FAIL: $*"; exit 1; }

# --preset paper: the paper's settings for every option, whatever the defaults
# become. The hash covers the first 25 columns (t .. status): the columns added
# at the end since (tau_R_wheel, tau_L_wheel, ...) do not move it.
"$sim" --traj circle --preset paper -o circle.csv 2>/dev/null || fail "wmr_sim --traj circle --preset paper failed"
got=$(cut -d, -f1-25 circle.csv | sha256sum | cut -d' ' -f1)
[ "$got" = "$golden" ] || fail "golden circle CSV (--preset paper) moved: sha256 $got, expected $golden"
# The preset wins over a default, never over an option given: a given gain changes the run.
"$sim" --traj circle --preset paper --duration 1 --gain-k 7 -o k7.csv 2>/dev/null || fail "--preset paper --gain-k 7 failed"
"$sim" --traj circle --preset paper --duration 1 -o k6.csv 2>/dev/null || fail "--preset paper --duration 1 failed"
! cmp -s k6.csv k7.csv || fail "--preset paper overrode the --gain-k given"
# The defaults that moved off the paper's values (CHANGELOG.md): --tau-max auto
# (the robot's limit, issue 22) and asmc's own tuned gains (issue 23,
# docs/CONTEST.md). With those set back, the default run is the paper's run,
# byte for byte (every column).
paper_gains=(--tau-max inf --gain-k 6 --lambda 2 --gamma 0.005 --sigma 0.15 --input-scale 1)
"$sim" --traj circle "${paper_gains[@]}" -o default.csv 2>/dev/null || fail "wmr_sim --traj circle ${paper_gains[*]} failed"
cmp -s default.csv circle.csv || fail "the default run with ${paper_gains[*]} differs from --preset paper (a default moved: document it here and in CHANGELOG.md)"
"$sim" --traj circle -o default_auto.csv 2>/dev/null || fail "wmr_sim --traj circle failed"
! cmp -s default_auto.csv circle.csv || fail "the default run equals --preset paper: --tau-max auto did nothing"

i=0
while IFS= read -r args; do
  i=$((i + 1))
  # shellcheck disable=SC2086
  "$sim" $args --write-config "w$i.toml" -o "a$i.csv" 2>/dev/null || fail "run $i ($args) failed"
  grep -q '^gain-k = ' "w$i.toml" || fail "w$i.toml lacks gain-k: $(cat "w$i.toml")"
  [ "$(grep -c ' = ' "w$i.toml")" -ge 21 ] || fail "w$i.toml does not hold every option"
  "$sim" --config "w$i.toml" -o "b$i.csv" 2>/dev/null || fail "--config w$i.toml failed"
  cmp -s "a$i.csv" "b$i.csv" || fail "--config w$i.toml does not reproduce the run of: $args"
  "$sim" --config "w$i.toml" --write-config "again$i.toml" --dry-run 2>/dev/null || fail "--dry-run failed"
  cmp -s "w$i.toml" "again$i.toml" || fail "w$i.toml written again differs"
done <<'RUNS'
--traj line --duration 3 --gain-k 24 --lambda 1 --gamma 5 --sigma 3 --input-scale 1 1 0.01 0.01 --tau-max 20
--traj figure8 --duration 2 --controller fl --gain-k 6 9 --mhat-ratio 1.2345678901234567
--traj circle --duration 2 --scalar float --product-nodes 4 --seed 18446744073709551615 --log-every 7
--traj line --duration 1 --slip none --disturbance none --zeta-dot encoders --lookahead 0.7 --slip-scale 0.3
--traj circle --duration 1 --pose-noise 0.001 0.002 --rate-noise 0.01 0.02 --encoder-counts 4096 --delay 3 --noise-seed 18446744073709551615 --dt 0.002
--traj figure8 --duration 1 --pose-noise 0.001 --pose-rate estimated --pose-rate-bandwidth 30.5 --delay 2 --noise-seed 7
--traj line --duration 1 --preset paper --controller fl-i
--traj circle --duration 1 --tau-max auto --settle-threshold auto --controller smc
--traj circle --duration 1 --settle-threshold 0.05 --motor-stall-torque 3 --motor-no-load-speed 8
RUNS

# --dry-run writes no CSV.
"$sim" --duration 1 --dry-run -o never.csv 2>/dev/null || fail "--dry-run failed"
[ ! -e never.csv ] || fail "--dry-run wrote the CSV"
[ -z "$(ls -A | grep '\.tmp\.')" ] || fail "temporary file left: $(ls -A)"
echo "golden CSV and scenario-file round trips passed"
