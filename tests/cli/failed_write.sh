#!/usr/bin/env bash
# failed_write.sh WMR_SIM WMR_BATCH: the first failed write stops the run
# (issue 13 f): a full device (/dev/full: ENOSPC), a file-size limit
# (`ulimit -f`: EFBIG; the kernel's SIGXFSZ does not kill the program), a
# closed pipe (SIGPIPE, or EPIPE when SIGPIPE is ignored). Each must end
# within seconds although the run would take minutes, with exit 1 and one
# error line naming the file, no temporary file left and nothing (or the
# previous complete file) at the destination.
set -u
sim=$1 batch=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
status=0
fail() { echo "FAIL: $*"; status=1; }
# check NAME RC SECONDS REGEX: exit 1 within 10 s, one error line matching REGEX
check() {
  echo "$1: exit $2 after $3 s: $(grep 'error:' stderr | head -c 300)"
  [ "$2" -eq 1 ] || fail "$1: exit $2, expected 1"
  [ "$(echo "$3 < 10" | bc)" -eq 1 ] || fail "$1: took $3 s (the run did not stop at the first failed write)"
  [ "$(grep -c 'error:' stderr)" -eq 1 ] || fail "$1: not exactly one error line: $(cat stderr)"
  grep -Eq -- "$4" stderr || fail "$1: stderr does not match /$4/"
  local t; t=$(find . -name '.*.tmp.*')
  [ -z "$t" ] || fail "$1: temporaries left: $t"
}
timed() { local t0 t1; t0=$(date +%s.%N); "$@" 2>stderr; rc=$?; t1=$(date +%s.%N); secs=$(echo "$t1 - $t0" | bc); }

# wmr_sim, 3000 s of simulation (minutes of work, hundreds of MB of CSV).
timed "$sim" --duration 3000 -o /dev/full
check "wmr_sim -o /dev/full" $rc "$secs" "cannot write '/dev/full': write failed: No space left on device"
timed bash -c "ulimit -f 200; exec \"$sim\" --duration 3000 -o out.csv"
check "wmr_sim, ulimit -f 200" $rc "$secs" "cannot write 'out.csv': write failed: File too large"
[ ! -e out.csv ] || fail "out.csv exists after a failed write"
echo previous > keep.csv
timed bash -c "ulimit -f 200; exec \"$sim\" --duration 3000 -o keep.csv"
check "wmr_sim, ulimit -f 200, previous file" $rc "$secs" "cannot write 'keep.csv': write failed: File too large"
[ "$(cat keep.csv)" = previous ] || fail "keep.csv is not the previous file"
timed bash -c "ulimit -f 200; exec \"$sim\" --duration 3000 --realtime -o rt.csv"
# (paced at 1 kHz: 200 KiB of rows take about 1 s)
check "wmr_sim --realtime, ulimit -f 200" $rc "$secs" "cannot write 'rt.csv': write failed: File too large"
# A closed pipe: SIGPIPE (the default) ends the program at once (exit 141)...
t0=$(date +%s.%N)
"$sim" --duration 3000 -o - 2>/dev/null | head -c 1000 >/dev/null
rc=${PIPESTATUS[0]}
secs=$(echo "$(date +%s.%N) - $t0" | bc)
echo "wmr_sim -o - | head: exit $rc after $secs s"
[ "$rc" -eq 141 ] || fail "closed pipe: exit $rc, expected 141 (SIGPIPE)"
# ... and with SIGPIPE ignored the write fails with EPIPE: exit 1, one line.
t0=$(date +%s.%N)
(trap '' PIPE; exec "$sim" --duration 3000 -o - 2>stderr) | head -c 1000 >/dev/null
rc=${PIPESTATUS[0]}
secs=$(echo "$(date +%s.%N) - $t0" | bc)
check "wmr_sim -o - | head, SIGPIPE ignored" $rc "$secs" "cannot write '-': write failed: Broken pipe"

# wmr_batch: the summary on a full device, a trace beyond the size limit.
timed "$batch" --seed 1..1000000 --duration 0.01 -q -o /dev/full
check "wmr_batch -o /dev/full (10^6 scenarios)" $rc "$secs" "cannot write '/dev/full': write failed: No space left on device"
mkdir traces
timed bash -c "ulimit -f 200; exec \"$batch\" --seed 1..40 --duration 100 --jobs 4 -q --trace-dir traces -o sum.csv"
check "wmr_batch --trace-dir, ulimit -f 200" $rc "$secs" "cannot write 'traces/scenario_[0-9]+.csv': write failed: File too large; the batch was stopped"
[ ! -e sum.csv ] || fail "sum.csv written although a trace failed"
timed bash -c "ulimit -f 20; exec \"$batch\" --seed 1..100000 --duration 0.001 -q -o sum.csv"
check "wmr_batch, summary beyond ulimit -f 20" $rc "$secs" "cannot write 'sum.csv': write failed: File too large"
[ ! -e sum.csv ] || fail "sum.csv written"
[ $status -eq 0 ] && echo "every failed write stopped the run at once"
exit $status
