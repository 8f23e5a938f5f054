#!/usr/bin/env bash
# closed_fds.sh WMR_SIM WMR_BATCH: the apps started with fd 0, 1 or 2 closed
# (`2>&-`, `>&-`, `<&-`). Each app opens /dev/null on a closed standard
# descriptor first, so the temporary output file can never become fd 2 (or 1)
# and receive warnings, the realtime report or progress lines: the CSV files
# must hold only CSV (the header and rows of numbers, no "wmr_" text).
set -u
sim=$1 batch=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
status=0
fail() { echo "FAIL: $*"; status=1; }
clean_csv() {  # clean_csv FILE [FIELDS]: every line FIELDS comma-separated fields (default: the trace's), no program text
  local n=${2:-$trace_fields}
  [ -s "$1" ] || { fail "$1 missing or empty"; return; }
  if grep -q 'wmr_sim:\|wmr_batch:\|warning:\|lateness' "$1"; then fail "$1 holds program messages: $(grep -m2 'wmr_' "$1")"; fi
  awk -F, -v n="$n" 'NF != n { bad = 1 } END { exit bad }' "$1" || fail "$1 has a line without $n fields"
}
# The trace's number of columns, from a run of its own (the first line: the header).
trace_fields=$("$sim" --traj line --duration 0.01 -o - 2>/dev/null | head -n1 | awk -F, '{ print NF }')
[ "${trace_fields:-0}" -ge 25 ] || fail "could not read the trace header's columns (got '${trace_fields:-}')"

# wmr_sim: a warning (--init paper) and the realtime report go to stderr.
"$sim" --traj line --init paper --duration 0.2 --realtime -o sim_err.csv 2>&-
echo "wmr_sim 2>&-: exit $?"
clean_csv sim_err.csv
"$sim" --traj line --init paper --duration 0.2 -o sim_out.csv >&- 2>&-
echo "wmr_sim >&- 2>&-: exit $?"
clean_csv sim_out.csv
"$sim" --traj line --init paper --duration 0.2 -o sim_in.csv <&- >&- 2>&-
echo "wmr_sim <&- >&- 2>&-: exit $?"
clean_csv sim_in.csv
# An error with stderr closed: no file, a non-zero exit, nothing written anywhere.
"$sim" --duration -1 -o never.csv 2>&-
rc=$?
[ "$rc" -eq 2 ] || fail "wmr_sim --duration -1 2>&-: exit $rc, expected 2"
[ ! -e never.csv ] || fail "never.csv written"

# wmr_batch: progress lines (every 0.25 s at most), a warning per run, traces.
mkdir traces
"$batch" --seed 1..6 --init paper --duration 3 --jobs 2 --progress 0.01 --trace-dir traces -o sum.csv 2>&-
echo "wmr_batch 2>&-: exit $?"
fields=$(head -n1 sum.csv | awk -F, '{print NF}')
clean_csv sum.csv "$fields"
for f in traces/*.csv; do clean_csv "$f"; done
[ "$(ls traces | wc -l)" -eq 6 ] || fail "expected 6 traces, got $(ls traces)"
"$batch" --seed 1..3 --duration 0.5 -o sum_out.csv >&- 2>&-
echo "wmr_batch >&- 2>&-: exit $?"
clean_csv sum_out.csv "$fields"
left=$(ls -A . traces | grep '\.tmp\.' || true)
[ -z "$left" ] || fail "temporaries left: $left"
[ $status -eq 0 ] && echo "closed standard descriptors never reach the CSV"
exit $status
