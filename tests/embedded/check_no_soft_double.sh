#!/usr/bin/env bash
# check_no_soft_double.sh NM OBJECT...
#
# The float controllers link no soft double on a CPU without a double FPU (the
# Cortex-M0+ build, firmware-m0plus/): each object named (the float ASMC's and
# the baselines' translation units) may reference no double-precision helper
# of the ARM run-time ABI (__aeabi_d*, the conversions to and from double) and
# no 64-bit integer to float conversion (__aeabi_l2f, __aeabi_ul2f: libgcc's
# are written in soft double). A failure names the object and the symbols.
set -u
nm=$1
shift
status=0
for obj in "$@"; do
  [ -f "$obj" ] || { echo "FAIL: $obj was not built"; exit 1; }
  bad=$("$nm" -u "$obj" | awk '{print $NF}' |
        grep -E '^__aeabi_(d[a-z0-9]*|[iu]?i2d|[u]?l2[fd]|f2d)$' || true)
  if [ -n "$bad" ]; then
    echo "FAIL: $(basename "$obj") references soft double: $(echo "$bad" | tr '\n' ' ')"
    status=1
  else
    echo "$(basename "$obj"): no soft double (references: $("$nm" -u "$obj" | awk '{print $NF}' | grep '^__aeabi' | tr '\n' ' '))"
  fi
done
exit $status
