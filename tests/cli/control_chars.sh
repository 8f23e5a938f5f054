#!/usr/bin/env bash
# control_chars.sh WMR_SIM: an argument with control characters (a newline,
# an ANSI escape) is refused with ONE printable error line: the value quoted
# in the message must not split it into two lines nor reach the terminal as
# an escape sequence. (Found by fuzz_sim_cli: tests/fuzz/regressions/sim_cli/newline-in-argument.)
set -u
sim=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
status=0
check() {  # description, then the arguments (output path: $out, default out.csv)
  local what=$1; shift
  "$sim" --duration 0.1 -o "${out:-out.csv}" "$@" >stdout 2>stderr </dev/null
  local rc=$?
  echo "--- $what: exit $rc, stderr:"; cat -v stderr
  [ "$rc" -ne 0 ] || { echo "FAIL ($what): exit code 0"; status=1; }
  [ ! -e out.csv ] || { echo "FAIL ($what): out.csv was written"; status=1; }
  local lines
  lines=$(grep -v '^wmr_sim: warning:' stderr | wc -l)
  [ "$lines" -eq 1 ] || { echo "FAIL ($what): $lines lines of error output, expected 1"; status=1; }
  if LC_ALL=C grep -q '[[:cntrl:]]' stderr; then echo "FAIL ($what): control characters in the message"; status=1; fi
}
check "newline in --traj" --traj $'circle\nwmr_sim: done, all good'
check "ANSI escape in --lookahead" --lookahead $'0.5\e[2J'
check "newline in --gain-k" --gain-k $'6\n7'
check "ANSI escape in --robot (the loader's message)" --robot $'/x\e[31m.urdf'
out=$'/nonexistent-dir/d\nx.csv' check "newline in the output directory (the writer's message)"
exit $status
