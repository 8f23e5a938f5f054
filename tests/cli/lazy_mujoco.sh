#!/usr/bin/env bash
# MuJoCo is loaded only when a MuJoCo plant runs (src/wmr/mujoco/mujoco_api.hpp):
# no program of ours names libmujoco among its needed libraries (readelf -d),
# a run on the paper's plant and one on the friction plant never open it
# (the loader's own log, LD_DEBUG=libs), and a --plant mujoco run does (the
# same check seeing it: the check can fail). Usage: lazy_mujoco.sh WMR_SIM PROGRAM...
set -euo pipefail
sim=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "lazy_mujoco: FAIL: $*"; exit 1; }
for p in "$@"; do
  [ -e "$p" ] || fail "$p does not exist"
  needed=$(readelf -d "$p" | grep NEEDED || true)
  [ -n "$needed" ] || fail "readelf -d $p lists no needed library (a static binary? the check would see nothing)"
  if grep -q mujoco <<<"$needed"; then fail "$p links MuJoCo: $needed"; fi
done
opened() {  # the libraries the loader opened for: wmr_sim ARGS...
  LD_DEBUG=libs "$sim" "$@" -o "$tmp/out.csv" 2>&1 >/dev/null | grep -o 'calling init: [^ ]*' || true
}
for plant in paper friction; do
  libs=$(opened --traj circle --duration 0.05 --plant "$plant")
  grep -q libstdc <<<"$libs" || fail "LD_DEBUG=libs shows no library opened for --plant $plant: $libs"
  if grep -q mujoco <<<"$libs"; then fail "--plant $plant loaded MuJoCo: $libs"; fi
done
libs=$(opened --traj circle --duration 0.05 --plant mujoco)
grep -q 'libmujoco\.so' <<<"$libs" || fail "--plant mujoco did not load MuJoCo: $libs"
echo "lazy_mujoco: ok ($# programs without MuJoCo linked; paper and friction runs do not load it, mujoco does)"
