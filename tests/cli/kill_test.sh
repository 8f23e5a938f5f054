#!/usr/bin/env bash
# kill_test.sh WMR_SIM: output safety when wmr_sim is stopped mid-run.
# A run of --duration 3600 (it writes rows for minutes) is signalled once its
# hidden temporary file has data in it, i.e. truly mid-run, then:
#   SIGINT : exit 130, one "interrupted ... nothing written" message, the
#            target holds the previous complete file (or nothing), no temp left;
#   SIGTERM: terminated by SIGTERM (exit 143), target unchanged, no temp left;
#   SIGKILL: cannot be caught: the target still holds the previous complete
#            file (or nothing); the hidden temp may remain, and a later run
#            to the same target succeeds regardless.
# Every wait is bounded (a hung process fails the test instead of hanging it).
set -u
sim=$1
work=$(mktemp -d)
pids=()
cleanup() { for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null; done; rm -rf "$work"; }
trap cleanup EXIT
cd "$work"
fail() { echo "FAIL: $*"; exit 1; }

# Background jobs of a non-interactive shell start with SIGINT ignored, and
# wmr_sim keeps ignored signals ignored (nohup semantics): restore the default.
if env --default-signal=INT true 2>/dev/null; then
  launch=(env --default-signal=INT,TERM)
else
  set -m  # job control: background jobs keep the default SIGINT disposition
  launch=()
fi

"$sim" --traj circle --duration 0.5 -o reference.csv 2>/dev/null || fail "reference run failed"
[ "$(wc -l < reference.csv)" -eq 501 ] || fail "reference run has $(wc -l < reference.csv) lines"

# wait_for_temp TARGET PID: until the hidden temp of TARGET is non-empty (30 s at most)
wait_for_temp() {
  local base i f
  base=$(basename "$1")
  for ((i = 0; i < 300; i++)); do
    for f in ."$base".tmp.*; do
      [ -s "$f" ] && return 0
    done
    kill -0 "$2" 2>/dev/null || fail "wmr_sim ended before it was signalled: $(cat err.txt)"
    sleep 0.1
  done
  fail "no temporary file with data after 30 s"
}

# wait_exit PID: its exit status (30 s at most)
wait_exit() {
  local i
  for ((i = 0; i < 300; i++)); do
    kill -0 "$1" 2>/dev/null || { wait "$1"; return $?; }
    sleep 0.1
  done
  kill -9 "$1"
  fail "wmr_sim did not stop within 30 s of the signal"
}

n=0
for sig in INT TERM KILL; do
  for previous in yes no; do
    n=$((n + 1))
    target=out$n.csv
    [ $previous = yes ] && cp reference.csv "$target"
    "${launch[@]}" "$sim" --traj circle --duration 3600 -o "$target" 2>err.txt &
    pid=$!
    pids+=("$pid")
    wait_for_temp "$target" "$pid"
    kill -s "$sig" "$pid"
    wait_exit "$pid"
    rc=$?
    echo "SIG$sig, previous file: $previous -> exit $rc; stderr: $(tr '\n' ' ' < err.txt)"
    if [ $previous = yes ]; then
      cmp -s reference.csv "$target" || fail "SIG$sig: $target is not the previous complete file"
    else
      [ ! -e "$target" ] || fail "SIG$sig: $target exists although the run was killed"
    fi
    temps=$(ls -A | grep -F ".$target.tmp." || true)
    case $sig in
      INT)
        [ "$rc" -eq 130 ] || fail "SIGINT: exit $rc, expected 130"
        [ "$(grep -c 'error:\|interrupted' err.txt)" -eq 1 ] || fail "SIGINT: expected one message, got: $(cat err.txt)"
        grep -q "interrupted at t = .* nothing written to $target" err.txt || fail "SIGINT: message: $(cat err.txt)"
        [ -z "$temps" ] || fail "SIGINT: temporary file left: $temps"
        ;;
      TERM)
        [ "$rc" -eq 143 ] || fail "SIGTERM: exit $rc, expected 143 (terminated by SIGTERM)"
        [ -z "$temps" ] || fail "SIGTERM: temporary file left: $temps"
        ;;
      KILL)
        [ "$rc" -eq 137 ] || fail "SIGKILL: exit $rc, expected 137"
        echo "  SIGKILL left ${temps:-no temporary file} (cannot be cleaned up; hidden, never the target)"
        # A later run to the same target is not disturbed by the leftover.
        "$sim" --traj circle --duration 0.5 -o "$target" 2>/dev/null || fail "run after SIGKILL failed"
        cmp -s reference.csv "$target" || fail "run after SIGKILL did not give the complete file"
        ;;
    esac
  done
done
echo "all kill checks passed ($n runs signalled mid-run)"
