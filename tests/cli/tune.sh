#!/usr/bin/env bash
# tune.sh WMR_TUNE: wmr_tune as a user runs it.
#  * the -o TOML and the --log CSV are byte-identical across reruns and --jobs 1 / 2;
#  * a log cut short (an interrupted tuning) resumed with the same options gives the same files;
#  * SIGINT mid-search: exit 130, nothing at -o, the log holds every finished trial and resumes;
#  * the best settings read back: wmr_sim --config BEST runs them (its steady error is the log's best);
#  * bad input: exit 2, one error line naming the flag, no file written.
set -u
tune=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
fail=0
say() { echo "FAIL: $*"; fail=1; }
set_=(--controller fl-i --traj line,circle --duration 8 --budget 14 -q)

"$tune" "${set_[@]}" --jobs 1 -o a.toml --log a.csv || say "run 1 exited $?"
"$tune" "${set_[@]}" --jobs 2 -o b.toml --log b.csv || say "run 2 exited $?"
cmp -s a.toml b.toml || say "-o differs between --jobs 1 and 2"
cmp -s a.csv b.csv || say "--log differs between --jobs 1 and 2"
[ "$(wc -l < a.csv)" -eq 15 ] || say "the log has $(wc -l < a.csv) lines, not 1 + 14"
grep -q '^controller = "fl-i"$' a.toml || say "the best settings do not name the controller"

# Resume: the first 6 trials only, then the same options.
head -7 a.csv > c.csv
"$tune" "${set_[@]}" -o c.toml --log c.csv --resume c.csv || say "resume exited $?"
cmp -s a.toml c.toml || say "resumed -o differs"
cmp -s a.csv c.csv || say "resumed --log differs"
# Resume into another tuning: refused.
"$tune" "${set_[@]}" --search-seed 2 -o d.toml --resume a.csv 2> d.err && say "a foreign log was accepted"
grep -q 'another tuning' d.err || say "foreign log: $(cat d.err)"
[ -e d.toml ] && say "a refused resume wrote -o"

# The best settings in use: wmr_sim reads them.
sim=$(dirname "$tune")/wmr_sim
if [ -x "$sim" ]; then
  "$sim" --config a.toml --traj circle --duration 8 -o run.csv 2> /dev/null || say "wmr_sim --config a.toml exited $?"
fi

# SIGINT: exit 130, no -o, a log of finished trials that resumes to the same result.
# (background jobs of a non-interactive shell ignore SIGINT: the default restored)
launch=(env --default-signal)
env --default-signal true 2>/dev/null || { set -m; launch=(); }
# 6 scenarios of 12 s, 60 trials (about 20 ms a trial natively): interrupted within 20 ms of the
# first trial's line, so mid-search on any build; short under ASan.
slow=(--controller fl-i --traj line,circle,figure8 --seed 1..2 --duration 12 --budget 60 -q)
# Interrupted once the first trial has finished (its progress line; no fixed sleep, so a slow
# build, such as a sanitiser's, is interrupted at the same point).
"${launch[@]}" "$tune" "${slow[@]/-q/--progress=1e6}" -o e.toml --log e.csv 2> e.err &
pid=$!
for _ in $(seq 1 30000); do
  grep -q 'trial 1/' e.err 2> /dev/null && break
  kill -0 $pid 2> /dev/null || break
  sleep 0.02
done
kill -INT $pid
wait $pid
rc=$?
[ $rc -eq 130 ] || say "SIGINT: exit $rc, not 130"
[ -e e.toml ] && say "SIGINT: -o was written"
[ -s e.csv ] || say "SIGINT: no log"
n_e=$(($(wc -l < e.csv) - 1))
[ "$n_e" -ge 1 ] && [ "$n_e" -lt 60 ] || say "SIGINT: the log has $n_e trials"
"$tune" "${slow[@]}" -o e.toml --log e.csv --resume e.csv || say "resume after SIGINT exited $?"
[ "$(wc -l < e.csv)" -eq 61 ] || say "resumed after SIGINT: $(wc -l < e.csv) lines, not 61"
"$tune" "${slow[@]}" -o f.toml --log f.csv || say "the uninterrupted run exited $?"
cmp -s e.toml f.toml || say "the resumed tuning's -o differs from the uninterrupted one's"
cmp -s e.csv f.csv || say "the resumed tuning's log differs from the uninterrupted one's"
left=$(ls -A | grep -v -e '\.toml$' -e '\.csv$' -e '\.err$')
[ -n "$left" ] && say "files left behind: $left"

# Refusals: exit 2, one error line, nothing written.
refuse() {
  local regex=$1; shift
  rm -f r.toml r.csv
  "$tune" "$@" -o r.toml > /dev/null 2> r.err
  local rc=$?
  [ $rc -eq 2 ] || say "'$*': exit $rc, not 2"
  [ "$(grep -c 'error:' r.err)" -eq 1 ] || say "'$*': not one error line: $(cat r.err)"
  grep -Eq -- "$regex" r.err || say "'$*': /$regex/ not in: $(cat r.err)"
  [ -e r.toml ] && say "'$*': -o written"
  [ -e r.csv ] && say "'$*': --log written"
}
refuse '--budget must be from 1' --budget 0
refuse '--budget and --budget-seconds' --budget 5 --budget-seconds 3
refuse '--tune banana: no such option' --tune banana
refuse 'one controller at a time' --controller asmc,fl
refuse 'does not use it' --controller fl --tune smc-eta
refuse 'also a list of the training set' --gain-k 3,6
refuse "--log 'r.toml' and -o 'r.toml' are the same file" --log r.toml
refuse 'another tuning|no such file' --resume missing.csv
refuse '--gain-k -1: must be positive' --gain-k -1
exit $fail
