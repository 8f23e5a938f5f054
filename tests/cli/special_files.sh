#!/usr/bin/env bash
# special_files.sh CASE WMR_SIM: wmr_sim given a path that is not a regular file.
#   robot-fifo     --robot names a FIFO nobody writes to: refused at once
#                  (not a regular file), no hang (bounded by a 3 s timeout)
#   robot-devzero  --robot /dev/zero (endless): refused, no hang, no memory
#                  exhaustion (address space capped at 512 MiB, 20 s timeout)
#   out-fifo       -o names an existing FIFO nobody reads: refused at once (one
#                  error naming it), and the FIFO is still a FIFO afterwards
#                  (never replaced; with a reader it is written directly:
#                  output_paths.sh)
# Everything lives in a fresh temporary directory: no system file is touched
# (never point these tests at /dev/null: a bug would replace it).
set -u
case_=$1 sim=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
status=0
check_refused() {  # rc, then the regex the single error line must match
  local rc=$1 regex=$2
  echo "--- exit $rc, stderr:"; cat stderr
  [ "$rc" -ne 0 ] || { echo "FAIL: exit code 0"; status=1; }
  [ "$rc" -ne 124 ] || { echo "FAIL: timed out (hang)"; status=1; }
  [ "$(grep -c 'error:' stderr)" -eq 1 ] || { echo "FAIL: expected exactly one 'error:' line"; status=1; }
  grep -Eq -- "$regex" stderr || { echo "FAIL: stderr does not match /$regex/"; status=1; }
  [ ! -e out.csv ] || { echo "FAIL: out.csv was written"; status=1; }
  left=$(ls -A | grep -v -x -e stdout -e stderr -e robot.urdf -e fifo.csv)
  [ -z "$left" ] || { echo "FAIL: files left behind: $left"; status=1; }
}
case $case_ in
  robot-fifo)
    mkfifo robot.urdf
    timeout 3 "$sim" --duration 0.1 -o out.csv --robot robot.urdf >stdout 2>stderr </dev/null
    check_refused $? "robot.urdf: .*(regular|FIFO|fifo|pipe|empty)"
    ;;
  robot-devzero)
    ( ulimit -v 524288; exec timeout 20 "$sim" --duration 0.1 -o out.csv --robot /dev/zero ) >stdout 2>stderr </dev/null
    check_refused $? "/dev/zero: .*(regular|device|too large)"
    ;;
  out-fifo)
    mkfifo fifo.csv
    timeout 10 "$sim" --duration 0.1 -o fifo.csv >stdout 2>stderr </dev/null
    check_refused $? "fifo.csv.*(regular|FIFO|fifo|pipe)"
    [ -p fifo.csv ] || { echo "FAIL: fifo.csv was replaced by a $(stat -c %F fifo.csv 2>/dev/null || echo 'missing file')"; status=1; }
    ;;
  *) echo "unknown case $case_"; exit 2 ;;
esac
exit $status
