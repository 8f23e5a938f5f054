#!/usr/bin/env bash
# check_realtime_csv.sh WMR_SIM
#
# wmr_sim --realtime paces the same loop on absolute 1 ms deadlines: it must
# write exactly the CSV of the unpaced run and report lateness percentiles and
# missed deadlines.
set -u
sim=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
"$sim" --traj circle --duration 1.5 -o "$work/plain.csv" 2>/dev/null || fail "unpaced run"
"$sim" --traj circle --duration 1.5 --realtime -o "$work/rt.csv" 2>"$work/err" || fail "paced run: $(cat "$work/err")"
cmp -s "$work/plain.csv" "$work/rt.csv" || fail "--realtime changed the CSV: $(cmp "$work/plain.csv" "$work/rt.csv")"
grep -Eq 'p50 [0-9.]+ us, p99 [0-9.]+ us, max [0-9.]+ us, [0-9]+ missed deadline' "$work/err" ||
  fail "no lateness report on stderr: $(cat "$work/err")"
grep -Eq '1500 steps at 1 ms' "$work/err" || fail "the report does not count 1500 paced steps: $(cat "$work/err")"
echo "--realtime: same CSV as the unpaced run; $(grep -Eo '1500 steps at 1 ms.*' "$work/err")"
