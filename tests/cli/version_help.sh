#!/usr/bin/env bash
# tests/cli/version_help.sh WMR_SIM WMR_BATCH VERSION: both apps print
# "<app> VERSION" for --version (exit 0); their --help shows no CLI11 type name
# (UINT, INT:INT, TEXT:{...}) and a default for each of wmr_batch's own valued
# flags; wmr_sim -o /dev/null runs and leaves /dev/null a device.
set -euo pipefail
sim=$1 batch=$2 version=$3
fail() { echo "FAIL: $*" >&2; exit 1; }
[ "$("$sim" --version)" = "wmr_sim $version" ] || fail "wmr_sim --version: $("$sim" --version)"
[ "$("$batch" --version)" = "wmr_batch $version" ] || fail "wmr_batch --version: $("$batch" --version)"
for app in "$sim" "$batch"; do
  help=$("$app" --help)
  if grep -nE '(UINT|INT:INT|FLOAT|TEXT:\{|\bINT\b)' <<<"$help"; then fail "$(basename "$app") --help shows CLI11 type names"; fi
  grep -q -- '--version' <<<"$help" || fail "$(basename "$app") --help lacks --version"
done
help=$("$batch" --help)
for f in '-o,--out FILE=-' '--sample N=0' '--sample-seed SEED=1' '--shard I/N=1/1' '--jobs N=' \
         '--header auto|always|never=auto' '--log-every N=1' '--progress SECONDS=2' '--wheel-radius R=0'; do
  grep -qF -- "$f" <<<"$help" || fail "wmr_batch --help lacks '$f'"
done
"$sim" --duration 0.05 -o /dev/null 2>/dev/null || fail "wmr_sim -o /dev/null"
[ -c /dev/null ] || fail "/dev/null is no longer a character device"
echo "version_help: ok"
