#!/usr/bin/env bash
# batch_stream.sh WMR_BATCH WMR_SIM: plans of any size the CLI accepts stream
# (issue 13 b): memory does not grow with the number of scenarios, rows come
# in scenario order as they finish, and values the machine cannot serve are
# refused up front with the limit.
#   * max RSS (/usr/bin/time; without it the comparison is skipped, and with
#     CI=true that is a failure; not in a sanitized build) of 10^4 and 10^5
#     scenarios (--duration 0.001, a grid and a sample) differ by < 8 MiB
#     (all rows held in memory cost ~630 B each: 10^5 rows were +60 MB);
#   * --seed 0..99999999 --dry-run and --sample 10000000 --dry-run are instant;
#   * the summary's index column is 0..n-1 in order with 4 threads;
#   * --jobs 100000 is refused naming the limit;
#   * wmr_sim --realtime --duration 1e7 starts in bounded memory (1 GiB of
#     address space) and stops cleanly on SIGINT.
set -u
batch=$1 sim=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
status=0
fail() { echo "FAIL: $*"; status=1; }
sanitized=${WMR_SANITIZED:-0}

rss() {  # rss ARGS...: max RSS in kB of wmr_batch ARGS
  /usr/bin/time -f '%M' -o rss.txt "$batch" "$@" 2>/dev/null || { echo -1; return; }
  cat rss.txt
}
if [ -x /usr/bin/time ] && [ "$sanitized" != 1 ]; then
  for mode in grid sample; do
    if [ $mode = grid ]; then a=(--seed 0..9999); b=(--seed 0..99999); else a=(--sample 10000 --gain-k 2:50:log); b=(--sample 100000 --gain-k 2:50:log); fi
    small=$(rss "${a[@]}" --duration 0.001 -q -o small.csv)
    big=$(rss "${b[@]}" --duration 0.001 -q -o big.csv)
    echo "$mode: max RSS 10^4 scenarios $small kB, 10^5 scenarios $big kB"
    [ "$small" -gt 0 ] && [ "$big" -gt 0 ] || fail "$mode: a run failed"
    [ $((big - small)) -lt 8192 ] || fail "$mode: memory grows with the plan: $small kB -> $big kB"
    [ "$(wc -l < big.csv)" -eq 100001 ] || fail "$mode: big.csv has $(wc -l < big.csv) lines"
  done
elif [ "$sanitized" = 1 ]; then
  echo "SKIP the RSS comparison (sanitized build: the sanitizer's shadow memory is not the program's)"
elif [ "${CI:-}" = true ]; then
  fail "no /usr/bin/time (Debian's time package): the RSS comparison cannot run, and with CI=true it must"
else
  echo "SKIP the RSS comparison (no /usr/bin/time: install Debian's time package)"
fi

t0=$(date +%s%N)
"$batch" --seed 0..99999999 --dry-run > dry.txt || fail "--seed 0..99999999 --dry-run"
"$batch" --sample 10000000 --gain-k 2:50 --dry-run >> dry.txt || fail "--sample 10000000 --dry-run"
ms=$((($(date +%s%N) - t0) / 1000000))
echo "dry runs of 10^8 and 10^7 scenarios: $ms ms: $(tr '\n' ' ' < dry.txt)"
# What this bounds: a dry run checks at most kMaxPrechecked scenarios, never all 10^8 (that
# would take minutes). Natively about 0.4 s; a sanitized build runs the same checks about 10
# times slower (3.9 s measured alone, more on a loaded machine): its bound is 30 s.
limit=5000
[ "$sanitized" = 1 ] && limit=30000
[ "$ms" -lt "$limit" ] || fail "dry runs took $ms ms (bound $limit ms)"
grep -q '^100000000 scenarios' dry.txt || fail "dry run of 10^8: $(cat dry.txt)"

"$batch" --seed 0..999 --duration 0.01 --jobs 4 -q -o order.csv || fail "ordered run"
awk -F, 'NR > 1 && $1 != NR - 2 { bad = 1 } END { exit bad || NR != 1001 }' order.csv || fail "rows not in scenario order"

"$batch" --jobs 100000 --seed 1..2 -o never.csv 2>err.txt
rc=$?
[ "$rc" -eq 2 ] && grep -q 'at most 1024' err.txt || fail "--jobs 100000: exit $rc, $(cat err.txt)"
[ ! -e never.csv ] || fail "never.csv written"

if env --default-signal true 2>/dev/null; then launch=(env --default-signal); else set -m; launch=(); fi
if [ "$sanitized" = 1 ]; then vm=unlimited; else vm=1048576; fi
( ulimit -v $vm; exec "${launch[@]}" "$sim" --realtime --duration 1e7 -o rt.csv ) 2>rt_err.txt &
pid=$!
sleep 1
kill -INT $pid
wait $pid
rc=$?
echo "wmr_sim --realtime --duration 1e7, SIGINT after 1 s: exit $rc: $(grep -v warning rt_err.txt | tr '\n' ' ')"
[ "$rc" -eq 130 ] || fail "--realtime --duration 1e7: exit $rc, expected 130 (interrupted)"
grep -q 'interrupted at t = ' rt_err.txt || fail "no 'interrupted' message"
[ $status -eq 0 ] && echo "batches stream; the realtime pacer's memory is bounded"
exit $status
