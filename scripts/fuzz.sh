#!/usr/bin/env bash
# scripts/fuzz.sh [SECONDS]: build the libFuzzer harnesses (CMakePresets.json,
# preset fuzz: clang-14, ASan + UBSan, build dir build-fuzz) and run each for
# SECONDS (default 60, or $FUZZ_SECONDS), all four at once (half a core each), from
# the seed corpus (tests/fuzz/corpus/<harness>, the regression inputs, and for
# the URDF loader data/ and tests/data/urdf) with the harness's dictionary.
# New inputs go to a scratch corpus (never the seed corpus). Prints the
# executions reached per harness. A crash, leak, timeout or sanitizer report
# fails the script; the input is kept in build-fuzz/findings/<harness>/: fix
# the bug and add the input to tests/fuzz/regressions/<harness>/ (replayed by
# ctest from then on).
# The preset compiles at -O2 -g1 (RelWithDebInfo's -O2 -g but line tables only:
# a report's stack trace needs no more, and the compile takes about 40% less CPU,
# as measured for the ASan preset in scripts/ci-sanitizers.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
scripts/install-deps.sh clang-14 libclang-rt-14-dev
secs=${1:-${FUZZ_SECONDS:-60}}
seed=${FUZZ_SEED:-1}
cmake --preset fuzz
cmake --build --preset fuzz

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
findings=$root/build-fuzz/findings
declare -A inputs max_len
inputs[urdf]="tests/fuzz/corpus/urdf tests/fuzz/regressions/urdf data tests/data/urdf"
inputs[sim_cli]="tests/fuzz/corpus/sim_cli tests/fuzz/regressions/sim_cli"
inputs[path_csv]="tests/fuzz/corpus/path_csv tests/fuzz/regressions/path_csv"
inputs[scenario_toml]="tests/fuzz/corpus/scenario_toml tests/fuzz/regressions/scenario_toml"
max_len[urdf]=16384
max_len[sim_cli]=512
max_len[path_csv]=4096
max_len[scenario_toml]=4096
harnesses="urdf sim_cli path_csv scenario_toml"

pids=()
for h in $harnesses; do  # all at once: four on two cores, half a core each
  mkdir -p "$work/$h/corpus" "$work/$h/artifacts"
  # shellcheck disable=SC2086
  build-fuzz/bin/fuzz_$h -max_total_time="$secs" -seed="$seed" -dict="tests/fuzz/$h.dict" \
    -max_len="${max_len[$h]}" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix="$work/$h/artifacts/" "$work/$h/corpus" ${inputs[$h]} >"$work/$h/log" 2>&1 &
  pids+=($!)
done

status=0
i=0
for h in $harnesses; do
  rc=0
  wait "${pids[$i]}" || rc=$?
  i=$((i + 1))
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$work/$h/log" | grep -o '[0-9]*$' || true)
  cov=$(grep -o 'cov: [0-9]*' "$work/$h/log" | tail -1 || true)
  units=$(ls "$work/$h/corpus" | wc -l)
  echo "fuzz_$h: ${secs} s, ${execs:-?} executions, ${cov:-cov: ?} edges, $units new corpus units, exit $rc"
  if [ "$rc" -ne 0 ] || [ -n "$(ls -A "$work/$h/artifacts")" ]; then
    status=1
    mkdir -p "$findings/$h"
    cp -a "$work/$h/artifacts/." "$findings/$h/" 2>/dev/null || true
    cp "$work/$h/log" "$findings/$h/fuzz.log"
    echo "fuzz_$h FAILED: inputs and log in $findings/$h:"
    ls -la "$findings/$h"
    grep -E 'ERROR|SUMMARY|contract broken|deadly signal|timeout' "$work/$h/log" | head -20 || true
  fi
done
exit $status
