#!/usr/bin/env bash
# check_determinism.sh WMR_SIM WMR_SIM_O0
#
# Bit-identical CSV: each scenario runs twice with the Release wmr_sim (-O3)
# and once with wmr_sim_O0, the same sources built as a Debug build would
# build them (-O0 -g, NDEBUG undefined, so Eigen's and the project's asserts
# are live). Both builds use -ffp-contract=off and no fast-math, so every
# floating-point operation is the same IEEE operation in the same order; the
# files must be byte for byte equal. Scenarios: both controllers, both scalar
# types, all three trajectories, more product nodes, the start of the
# slippery patch (5-15 s), a torque limit and the encoder zeta_dot.
set -u
rel=$1
dbg=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

scenarios=(
  "--traj circle --duration 7"
  "--traj line --controller fl --duration 6"
  "--traj figure8 --scalar float --product-nodes 4 --duration 3"
  "--traj circle --scalar float --controller fl --duration 3 --tau-max 20"
  "--traj line --scalar float --duration 6 --zeta-dot encoders"
)
i=0
for s in "${scenarios[@]}"; do
  i=$((i + 1))
  # shellcheck disable=SC2086
  "$rel" $s -o "$work/a$i.csv" 2>"$work/err" || fail "wmr_sim $s: $(cat "$work/err")"
  # shellcheck disable=SC2086
  "$rel" $s -o "$work/b$i.csv" 2>/dev/null || fail "wmr_sim rerun $s"
  # shellcheck disable=SC2086
  "$dbg" $s -o "$work/d$i.csv" 2>"$work/err" || fail "wmr_sim_O0 $s: $(cat "$work/err")"
  rows=$(($(wc -l <"$work/a$i.csv") - 1))
  [ "$rows" -gt 1000 ] || fail "wmr_sim $s wrote only $rows rows"
  cmp -s "$work/a$i.csv" "$work/b$i.csv" || fail "two Release runs of '$s' differ: $(cmp "$work/a$i.csv" "$work/b$i.csv")"
  if ! cmp -s "$work/a$i.csv" "$work/d$i.csv"; then
    line=$(cmp "$work/a$i.csv" "$work/d$i.csv" | sed 's/.*line //')
    fail "Release and -O0 runs of '$s' differ at CSV line $line:
  release: $(sed -n "${line}p" "$work/a$i.csv")
  -O0:     $(sed -n "${line}p" "$work/d$i.csv")"
  fi
  echo "bit-identical (2 x Release, 1 x -O0): $s ($rows rows, $(md5sum <"$work/a$i.csv" | cut -c1-12))"
done
# The check must be able to fail: a different seed changes the file.
"$rel" --traj circle --duration 2 --seed 7 -o "$work/seed.csv" 2>/dev/null
"$rel" --traj circle --duration 2 -o "$work/seed1.csv" 2>/dev/null
cmp -s "$work/seed.csv" "$work/seed1.csv" && fail "a different seed gave the same CSV: the comparison proves nothing"
echo "all determinism checks passed"
