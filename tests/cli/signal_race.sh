#!/usr/bin/env bash
# signal_race.sh WMR_BATCH [TRIALS]: a terminating signal while 100 worker threads
# create and rename trace temporaries leaves none behind (issue 26 E: before the
# handler waited for creations in flight, 8 of 40 SIGHUPs left 13-60 temporaries).
# Each trial: a batch of short traced runs on 100 threads, SIGHUP or SIGTERM at a
# random moment within its first 0.5 s, then no hidden .*.tmp.* file anywhere.
set -u
batch=$1 trials=${2:-24}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
fail=0 hits=0
[ -x "$batch" ] || { echo "FAIL: $batch is not an executable"; exit 1; }
RANDOM=26  # the moments are the same on every run
for i in $(seq 1 "$trials"); do
  rm -rf tr && mkdir tr
  "$batch" --seed 1..20000 --duration 0.3 --jobs 100 --trace-dir tr -q -o s.csv &
  pid=$!
  sleep "0.$((RANDOM % 5 + 1))"
  sig=$([ $((i % 2)) -eq 0 ] && echo HUP || echo TERM)
  kill -"$sig" "$pid" 2> /dev/null
  wait "$pid" 2> /dev/null
  rc=$?
  case $rc in
    129 | 143) hits=$((hits + 1)) ;;  # killed by the signal mid-run
    0) ;;                              # finished before it
    *) echo "FAIL: trial $i: exit $rc"; fail=1 ;;
  esac
  left=$(find . -name '.*.tmp.*' | wc -l)
  [ "$left" -eq 0 ] || { echo "FAIL: trial $i (SIG$sig): $left temporaries left"; fail=1; }
done
# The test means something only if most signals arrived mid-run.
[ $((hits * 2)) -ge "$trials" ] || { echo "FAIL: only $hits of $trials signals arrived mid-run"; fail=1; }
[ $fail -eq 0 ] && echo "$hits of $trials signals mid-run, on 100 threads writing traces: no temporary left"
exit $fail
