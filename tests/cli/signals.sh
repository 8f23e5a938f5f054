#!/usr/bin/env bash
# signals.sh WMR_SIM WMR_BATCH: every terminating signal removes the
# temporary files (issue 13 e). For each of HUP INT QUIT TERM USR1 USR2 ALRM
# PIPE XFSZ VTALRM PROF XCPU, sent mid-run to
#   * wmr_sim writing one CSV, and
#   * wmr_batch with 48 jobs, each writing a --trace-dir trace (more temporary
#     files at once than the old registry's 32 slots),
# the process ends (exit 130 after SIGINT, else killed by that signal: 128 + N),
# no temporary file remains and no output appears. Every wait is bounded.
set -u
sim=$1 batch=$2
work=$(mktemp -d)
pids=()
cleanup() { for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null; done; rm -rf "$work"; }
trap cleanup EXIT
cd "$work"
ulimit -c 0  # QUIT, XFSZ, XCPU dump core by default
status=0
fail() { echo "FAIL: $*"; status=1; }
# Background jobs of a non-interactive shell ignore SIGINT (and the apps keep
# ignored signals ignored): restore the defaults.
launch=(env --default-signal)
env --default-signal true 2>/dev/null || { set -m; launch=(); }

count_temps() { find . -name '.*.tmp.*' -size +0 | wc -l; }
wait_temps() {  # wait_temps N PID: until N non-empty temporaries exist (60 s at most)
  local i
  for ((i = 0; i < 600; i++)); do
    [ "$(count_temps)" -ge "$1" ] && return 0
    kill -0 "$2" 2>/dev/null || return 1
    sleep 0.1
  done
  return 1
}
wait_exit() {  # wait_exit PID: its exit status (30 s at most)
  local i
  for ((i = 0; i < 300; i++)); do
    kill -0 "$1" 2>/dev/null || { wait "$1"; return $?; }
    sleep 0.1
  done
  kill -9 "$1"
  echo "FAIL: pid $1 did not stop within 30 s of the signal" >&2
  return 255
}

for sig in HUP INT QUIT TERM USR1 USR2 ALRM PIPE XFSZ VTALRM PROF XCPU; do
  num=$(kill -l "$sig")
  want=$((128 + num))
  [ "$sig" = INT ] && want=130
  for app in sim batch; do
    rm -rf run && mkdir -p run/traces && cd run
    if [ $app = sim ]; then
      "${launch[@]}" "$sim" --traj circle --duration 3600 -o out.csv 2>err.txt &
      need=1
    else
      "${launch[@]}" "$batch" --seed 1..480 --duration 3600 --jobs 48 --trace-dir traces -o out.csv 2>err.txt &
      need=48
    fi
    pid=$!
    pids+=("$pid")
    if ! wait_temps $need $pid; then
      fail "$app: $(count_temps) of $need temporaries before the signal; stderr: $(tail -c 300 err.txt)"
      kill -9 $pid 2>/dev/null
      cd ..
      continue
    fi
    before=$(count_temps)
    kill -s "$sig" $pid
    wait_exit $pid
    rc=$?
    left=$(find . -name '.*.tmp.*' | wc -l)
    echo "SIG$sig -> $app with $before temporaries: exit $rc (want $want), $left temporaries left"
    [ "$rc" -eq "$want" ] || fail "SIG$sig, $app: exit $rc, expected $want; stderr: $(tail -c 300 err.txt)"
    [ "$left" -eq 0 ] || fail "SIG$sig, $app: $left temporaries left: $(find . -name '.*.tmp.*' | head -3)"
    [ ! -e out.csv ] || fail "SIG$sig, $app: out.csv written"
    [ -z "$(ls traces)" ] || fail "SIG$sig, $app: traces committed: $(ls traces | head -3)"
    cd ..
  done
done
[ $status -eq 0 ] && echo "every terminating signal removed every temporary file"
exit $status
