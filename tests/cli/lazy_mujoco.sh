#!/usr/bin/env bash
# MuJoCo is loaded only when a MuJoCo plant runs (src/wmr/mujoco/mujoco_api.hpp):
# no program of ours names libmujoco among its needed libraries (readelf -d),
# a run on the paper's plant and one on the friction plant never open it
# (the loader's own log, LD_DEBUG=files), and a --plant mujoco run does (the
# same check seeing it: the check can fail). Usage: lazy_mujoco.sh WMR_SIM PROGRAM...
set -euo pipefail
sim=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "lazy_mujoco: FAIL: $*" >&2; exit 1; }
for p in "$@"; do
  [ -e "$p" ] || fail "$p does not exist"
  needed=$(readelf -d "$p" | grep NEEDED || true)
  [ -n "$needed" ] || fail "readelf -d $p lists no needed library (a static binary? the check would see nothing)"
  if grep -q mujoco <<<"$needed"; then fail "$p links MuJoCo: $needed"; fi
done
opened() {  # the files the loader opened for a successful run of: wmr_sim ARGS... (LD_DEBUG=files)
  rm -f "$tmp"/ld.*
  LD_DEBUG=files LD_DEBUG_OUTPUT="$tmp/ld" "$sim" "$@" -o "$tmp/out.csv" >/dev/null 2>"$tmp/err" ||
    fail "wmr_sim $* failed: $(cat "$tmp/err")"
  cat "$tmp"/ld.* 2>/dev/null | sed -n 's/^[[:space:]]*[0-9]*:[[:space:]]*file=\([^ ]*\) .*/\1/p' | sort -u
}
for plant in paper friction; do
  libs=$(opened --traj circle --duration 0.05 --plant "$plant") || exit 1
  grep -q libstdc <<<"$libs" || fail "LD_DEBUG=files shows no library opened for --plant $plant: $libs"
  if grep -q mujoco <<<"$libs"; then fail "--plant $plant loaded MuJoCo: $libs"; fi
done
libs=$(opened --traj circle --duration 0.05 --plant mujoco) || exit 1
grep -q 'libmujoco\.so' <<<"$libs" || fail "--plant mujoco did not load MuJoCo: $libs"
echo "lazy_mujoco: ok ($# programs without MuJoCo linked; paper and friction runs do not load it, mujoco does)"
